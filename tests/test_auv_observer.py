"""The depth observer: its Kalman gain against python-control, its noise attenuation
against the analytic variance of a first-order filter driven by held noise samples."""
from __future__ import annotations

import math

import control
import numpy as np
import pytest
from scipy import linalg

import blocks  # noqa: F401
from blocks.auv.observer import DepthObserver, kalman_gain
from blocks.auv.plant import AUVPlant
from blocks.batch.variants import variant_seeds
from blocks.core import Diagram, DiagramError, Simulator, simulate
from blocks.core.errors import ParamError
from blocks.std.math import Sum
from blocks.std.sources import Constant, GaussianNoise, Sine

SIGMA, T = 0.1, 0.1  # the noisy scenario: 0.1 m at 10 Hz


@pytest.mark.parametrize("q, r, period", [(1e-3, 0.01, 0.1), (0.05, 0.04, 0.2),
                                          (1e-5, 1e-3, 0.01)])
def test_kalman_gain_is_python_controls(q, r, period):
    # z' = 0 z + w (density q), y = z + v (density r * period: samples held for period)
    L, P, _ = control.lqe(np.zeros((1, 1)), np.eye(1), np.eye(1), [[q]], [[r * period]])
    assert kalman_gain(q, r, period) == pytest.approx(float(L[0, 0]), rel=1e-10)
    # the same from scipy's continuous Riccati solver
    P2 = linalg.solve_continuous_are(np.zeros((1, 1)), np.eye(1), [[q]], [[r * period]])
    assert kalman_gain(q, r, period) == pytest.approx(float(P2[0, 0]) / (r * period))
    blk = DepthObserver("o", method="kalman", q=q, r=r, period=period)
    assert blk.gain == pytest.approx(float(L[0, 0]), rel=1e-10)


def test_complementary_gain_is_one_over_tau():
    assert DepthObserver("o", tau=2.5).gain == pytest.approx(0.4)


def held_noise_variance(L, sigma, period):
    """Time-averaged variance of e' = L (n - e), n held samples of variance sigma^2.

    Over a period e(s) = a(s) e_k + (1 - a(s)) n_k with a(s) = exp(-L s) and
    e_k independent of n_k; at the samples V = sigma^2 (1 - a)/(1 + a)."""
    a = math.exp(-L * period)
    V = sigma ** 2 * (1 - a) / (1 + a)
    int_a2 = (1 - a * a) / (2 * L)
    int_1ma2 = period - 2 * (1 - a) / L + int_a2
    return (V * int_a2 + sigma ** 2 * int_1ma2) / period


def noisy_dive(lanes, **observer):
    """The AUV with a swinging stern plane, its depth measured with held noise."""
    d = Diagram("obs")
    d.add(Sine("swing", amplitude=0.2, frequency=0.05))
    d.add(Constant("dq", value=0.0))
    d.add(AUVPlant("plant"))
    d.add(GaussianNoise("noise", std=SIGMA, period=T))
    d.add(Sum("zmeas", signs="++"))
    d.add(DepthObserver("obs", **observer))
    for src, dst in [("swing.y", "plant.delta"), ("dq.y", "plant.d_q"), ("plant.z", "zmeas.u1"),
                     ("noise.y", "zmeas.u2"), ("zmeas.y", "obs.z_meas"),
                     ("plant.theta", "obs.theta")]:
        d.connect(src, dst)
    return d


@pytest.mark.parametrize("observer", [{"method": "complementary", "tau": 1.0},
                                      {"method": "kalman", "q": 4e-3, "r": SIGMA ** 2}])
def test_noise_attenuation_matches_the_analytic_variance(observer):
    lanes, t_end, dt = 40, 100.0, 0.01
    sim = Simulator(noisy_dive(lanes, **observer), dt, t_end, lanes=lanes,
                    log=["plant.z", "obs.z_hat", "zmeas.y", "plant.zdot", "obs.z_dot_hat"])
    res = sim.run(seeds=variant_seeds(3, lanes))
    L = sim.schedule.blocks[-1].gain
    keep = res.t >= 10.0 / L  # past the start-up transient
    err = (res["obs.z_hat"] - res["plant.z"])[:, keep]
    assert np.ptp(res["plant.z"]) > 10.0  # the vehicle moves a lot ...
    assert abs(err.mean()) < 0.1 * SIGMA  # ... and the estimate does not lag it
    expected = held_noise_variance(L, SIGMA, T)
    assert err.var() == pytest.approx(expected, rel=0.06)
    raw = (res["zmeas.y"] - res["plant.z"])[:, keep]
    assert raw.var() == pytest.approx(SIGMA ** 2, rel=0.05)
    assert err.var() < 0.1 * raw.var()  # attenuated by more than 10x in variance
    assert np.allclose(res["obs.z_dot_hat"], res["plant.zdot"], atol=1e-12)


def test_without_noise_the_estimate_converges_from_a_wrong_start():
    d = noisy_dive(None, tau=0.5, initial=3.0)
    d.blocks["noise"].std = 0.0
    res = simulate(d, t_end=10.0, dt=0.01)
    err = res["obs.z_hat"] - res["plant.z"]
    # e' = -e / tau exactly, whatever the vehicle does
    assert np.allclose(err, 3.0 * np.exp(-res.t / 0.5), atol=1e-8)


def test_bad_parameters_are_user_errors():
    with pytest.raises(ParamError, match="method"):
        DepthObserver("o", method="kalmann")
    with pytest.raises(ParamError, match="'r'"):
        DepthObserver("o", method="kalman", r=0.0)
    assert issubclass(ParamError, DiagramError)
