"""``divesim run`` checks without python-control (numpy, no margins): the same
warnings as the full analysis of ``divesim check``; the numpy SISO helpers
against python-control."""
import json
import subprocess
import sys
from pathlib import Path

import control
import numpy as np
import pytest

from blocks.core.analysis import siso
from blocks.core.load.loader import load
from blocks.app.runner import run_checks

REPO = Path(__file__).resolve().parents[1]
SAMPLED_LOOP = """
blocks:
  ref: {type: step, final: 1.0}
  err: {type: sum, signs: "+-"}
  k: {type: gain, k: 100.0}
  h: {type: zoh, period: 0.05}
  g: {type: transfer_fcn, num: [1.0], den: [1.0, 1.0]}
wires: [ref.y -> err.u1, g.y -> err.u2, err.y -> k.u, k.y -> h.u, h.y -> g.u]
simulation: {t_end: 1.0, dt: 0.01, solver: rk4}
"""
CASES = [("diagrams/anfsmc_dive_5m.yaml", []),
         ("diagrams/anfsmc_dive_5m.yaml", ["ctrl.surface=paper"]),
         ("diagrams/fsmc_sine_paper.yaml", []),
         ("tests/data/small.yaml", ["k.k=-2", "sat.upper=100", "sat.lower=-100"]),
         ("SAMPLED", []), ("SAMPLED", ["k.k=5"])]


@pytest.mark.parametrize("path,sets", CASES, ids=[f"{p}{s}" for p, s in CASES])
def test_run_mode_gives_the_warnings_of_the_full_analysis(path, sets, tmp_path):
    if path == "SAMPLED":
        path = tmp_path / "sampled.yaml"
        path.write_text(SAMPLED_LOOP)
    else:
        path = REPO / path
    quick = run_checks(load(path, sets), full=False)
    full = run_checks(load(path, sets))
    assert quick.warnings == full.warnings
    assert not any("margin" in n for n in quick.notes)


def test_the_sampled_loop_case_warns_about_the_delay(tmp_path):
    path = tmp_path / "sampled.yaml"
    path.write_text(SAMPLED_LOOP)
    (w,) = run_checks(load(path), full=False).warnings
    assert "UNSTABLE once the sampling delay of h" in w


def test_run_mode_does_not_import_python_control():
    code = ("import sys, json, blocks\nfrom blocks.core.load.loader import load\n"
            "from blocks.app.runner import run_checks\n"
            "run_checks(load('diagrams/anfsmc_dive_5m.yaml'), full=False)\n"
            "print(json.dumps('control' in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=REPO, env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin",
                                        "DIVESIM_CACHE": "off"}, check=True).stdout
    assert json.loads(out.splitlines()[-1]) is False


def _random_system(rng, n):
    A = rng.normal(size=(n, n)) - 2 * np.eye(n)
    return siso.ss(A, rng.normal(size=(n, 1)), rng.normal(size=(1, n)), rng.normal())


@pytest.mark.parametrize("seed", range(8))
def test_zeros_and_delayed_feedback_poles_match_python_control(seed):
    rng = np.random.default_rng(seed)
    sys_ = _random_system(rng, 1 + seed % 4)
    ref = control.ss(*sys_)
    np.testing.assert_allclose(np.sort_complex(siso.zeros(sys_)),
                               np.sort_complex(np.atleast_1d(control.zeros(ref))),
                               rtol=1e-7, atol=1e-9)
    delay = 0.01 + 0.1 * rng.random()
    num, den = control.pade(delay, 2)
    closed = control.feedback(ref * control.ss(control.tf(num, den)), 1).poles()
    mine = siso.feedback_poles(siso.series(sys_, siso.pade(delay)))
    np.testing.assert_allclose(np.sort_complex(mine), np.sort_complex(closed),
                               rtol=1e-7, atol=1e-9)
