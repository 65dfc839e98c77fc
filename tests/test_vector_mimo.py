"""Acceptance: the MIMO state-feedback example (vector signals) equals python-control.

The closed loop of ``examples/mimo_state_feedback.yaml`` is rebuilt independently
from the matrices in the file: x' = (A - B K) x + B N r, with r = (1, 0.5 sin(w t))
generated exactly by extra states (a constant and an oscillator), so that
``control.forced_response`` (matrix exponential) is exact up to round-off. The
divesim result must be within RK4's error of it, measured honestly: the error at
dt must be close to 16x the error at dt/2 (fourth order), and at most 16/15 of the
difference between the two runs (Richardson's estimate of the error at dt) plus
round-off.
"""
from __future__ import annotations

from pathlib import Path

import control
import numpy as np
import pytest

from blocks.core import Simulator
from blocks.core.load.loader import load

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "mimo_state_feedback.yaml"


pytestmark = pytest.mark.usefixtures("private_c_cache")


def _reference(data, t):
    """Positions (x1, x3) of the closed loop, by python-control."""
    b = data["blocks"]
    A, B = np.array(b["plant"]["A"], float), np.array(b["plant"]["B"], float)
    K, N = np.array(b["K"]["k"], float), np.array(b["N"]["k"], float)
    amp, w = float(b["r2"]["amplitude"]), 2 * np.pi * float(b["r2"]["frequency"])
    # z = (x, c, s1, s2): c' = 0 (r1 = c = 1), [s1, s2]' = [[0, w], [-w, 0]] [s1, s2],
    # s1 = amp sin(w t) with s1(0) = 0, s2(0) = amp
    R = np.zeros((2, 3))
    R[0, 0], R[1, 1] = 1.0, 1.0  # r = (c, s1)
    Az = np.zeros((7, 7))
    Az[:4, :4] = A - B @ K
    Az[:4, 4:] = B @ N @ R
    Az[5, 6], Az[6, 5] = w, -w
    Cz = np.zeros((2, 7))
    Cz[0, 0], Cz[1, 2] = 1.0, 1.0
    sys = control.ss(Az, np.zeros((7, 1)), Cz, np.zeros((2, 1)))
    x0 = np.array([0, 0, 0, 0, 1.0, 0.0, amp])
    resp = control.forced_response(sys, T=t, U=np.zeros_like(t), X0=x0)
    return np.asarray(resp.outputs).T  # time x 2


def _positions(df, dt, backend):
    sim = Simulator(df.diagram, dt, 10.0, backend=backend)
    r = sim.run()
    if backend == "c":
        assert not sim.c_python_only, sim.c_python_only  # every block generated as C
    return r.t, np.column_stack([r["split.y1"], r["split.y2"]]), r


@pytest.mark.parametrize("backend", ["python", "c"])
def test_mimo_state_feedback_equals_python_control(backend):
    df = load(EXAMPLE)
    dt = 0.05
    t, y, r = _positions(df, dt, backend)
    t2, y2, _ = _positions(load(EXAMPLE), dt / 2, backend)
    ref, ref2 = _reference(df.data, t), _reference(df.data, t2)
    err, err2 = np.max(np.abs(y - ref)), np.max(np.abs(y2 - ref2))
    richardson = np.max(np.abs(y - y2[::2])) * 16 / 15
    assert 1e-7 < err < 1e-4  # the loop really moves, and RK4 at 0.05 s is close
    assert 10 < err / err2 < 22, (err, err2)  # fourth order: halving dt divides by ~16
    assert err <= 1.2 * richardson + 1e-12, (err, richardson)
    # the vector signals are logged by element and as time x width arrays
    assert r["plant.y"].shape == (t.size, 4)
    np.testing.assert_array_equal(r["plant.y"][:, 0], r["plant.y[1]"])
    np.testing.assert_array_equal(r["pos.y"], r["plant.y"][:, [0, 2]])
