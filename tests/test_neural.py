"""The 2-4-1 network: forward pass, gradients and training steps vs finite differences."""
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from blocks.core.model import ops
from blocks.auv import neural as nn


def ref_forward(W, x, k_eq):
    """Independent numpy forward pass with the paper's sigmoid 2/(1+e^-s) - 1."""
    f = lambda s: 2.0 / (1.0 + np.exp(-s)) - 1.0  # noqa: E731
    w = np.asarray(W[:8]).reshape(4, 2)
    v = np.asarray(W[8:12])
    b = np.asarray(W[12:16])
    c = W[16]
    h = f(w @ np.asarray(x) + b)
    return k_eq * f(v @ h + c)


def fd_grad(fun, W, eps=1e-6):
    W = np.asarray(W, dtype=float)
    g = np.zeros_like(W)
    for i in range(len(W)):
        Wp, Wm = W.copy(), W.copy()
        Wp[i] += eps
        Wm[i] -= eps
        g[i] = (fun(Wp) - fun(Wm)) / (2 * eps)
    return g


weights = st.lists(st.floats(-3, 3), min_size=17, max_size=17)
inputs = st.tuples(st.floats(-5, 5), st.floats(-5, 5))


@settings(max_examples=150, deadline=None)
@given(W=weights, x=inputs, k_eq=st.floats(0.05, 3.0))
def test_forward_matches_reference(W, x, k_eq):
    u, hidden, o = nn.forward(ops.SCALAR, W, x[0], x[1], k_eq)
    assert u == pytest.approx(ref_forward(W, x, k_eq), abs=1e-12)
    assert abs(u) <= k_eq


@settings(max_examples=150, deadline=None)
@given(W=weights, x=inputs, k_eq=st.floats(0.05, 3.0))
def test_jacobian_matches_central_differences(W, x, k_eq):
    u, hidden, o = nn.forward(ops.SCALAR, W, x[0], x[1], k_eq)
    J = np.array(nn.jacobian(ops.SCALAR, W, x[0], x[1], k_eq, hidden, o, bias=True))
    g = fd_grad(lambda Wv: ref_forward(Wv, x, k_eq), W)
    assert np.allclose(J, g, atol=1e-7 * (1 + k_eq), rtol=1e-5)
    # without biases the bias entries are not trained
    J0 = nn.jacobian(ops.SCALAR, W, x[0], x[1], k_eq, hidden, o, bias=False)
    assert all(v == 0.0 for v in J0[12:])
    assert np.allclose(J0[:12], g[:12], atol=1e-7 * (1 + k_eq), rtol=1e-5)


@settings(max_examples=100, deadline=None)
@given(W=weights, x=inputs, k_eq=st.floats(0.05, 3.0), s=st.floats(-5, 5))
def test_paper_eqs_29_30_are_the_gradient_of_E(W, x, k_eq, s):
    """dE/dW of E = (u_eq - u_hat)^2 / 2 with u_eq - u_hat = S at W (eqs 27-30)."""
    W = list(W)
    W[12:] = [0.0] * 5  # the paper has no biases
    u0 = ref_forward(W, x, k_eq)
    target = u0 + s
    g = fd_grad(lambda Wv: 0.5 * (target - ref_forward(Wv, x, k_eq)) ** 2, W)
    paper = nn.paper_gradients(W, x[0], x[1], k_eq, s)
    for i, name in enumerate(nn.WEIGHT_NAMES[:12]):
        assert paper[name] == pytest.approx(g[i], abs=1e-7 * (1 + abs(s)) * (1 + k_eq))


@settings(max_examples=100, deadline=None)
@given(W=weights, x=inputs, k_eq=st.floats(0.05, 3.0), err=st.floats(-5, 5),
       alpha=st.floats(0.0, 2.0))
def test_fixed_rate_step_is_minus_alpha_grad_E(W, x, k_eq, err, alpha):
    u0 = ref_forward(W, x, k_eq)
    target = u0 + err
    g = fd_grad(lambda Wv: 0.5 * (target - ref_forward(Wv, x, k_eq)) ** 2, W)
    new, rate, u_hat = nn.train_step(ops.SCALAR, W, x[0], x[1], k_eq, err, mode="fixed",
                                     alpha=alpha, bias=True)
    assert rate == alpha and u_hat == pytest.approx(u0, abs=1e-12)
    step = np.asarray(new) - np.asarray(W)
    assert np.allclose(step, -alpha * g, atol=1e-7 * (1 + abs(err)) * (1 + alpha) * (1 + k_eq))


def test_adaptive_rate_is_eq_44():
    """alpha_a = mu |y~|^2 / |J^T y~|^2 with J from finite differences."""
    W = nn.initial_weights()
    x = (0.7, -0.3)
    k_eq, mu, err = 0.8, 0.05, 0.4
    J = fd_grad(lambda Wv: ref_forward(Wv, x, k_eq), W)
    J[12:] = 0.0  # biases off
    want = mu * err ** 2 / float(np.sum((J * err) ** 2))
    new, rate, _ = nn.train_step(ops.SCALAR, W, x[0], x[1], k_eq, err, mode="adaptive",
                                 mu=mu, alpha_max=1e9)
    assert rate == pytest.approx(want, rel=1e-6)
    # the output then moves by mu*err to first order (normalised LMS step)
    du = ref_forward(new, x, k_eq) - ref_forward(W, x, k_eq)
    assert du == pytest.approx(mu * err, rel=0.05)


def test_adaptive_rate_bounded_and_guarded():
    W = nn.initial_weights()
    # x = 0: every input weight gradient and h_j vanish -> |J| = 0
    new, rate, u = nn.train_step(ops.SCALAR, W, 0.0, 0.0, 0.5, 1.0, mode="adaptive",
                                 mu=0.1, alpha_max=3.0)
    assert rate == 3.0 and all(math.isfinite(w) for w in new) and u == 0.0
    new, rate, _ = nn.train_step(ops.SCALAR, W, 1e-8, 0.0, 0.5, 1.0, mode="adaptive",
                                 mu=0.1, alpha_max=3.0)
    assert rate == 3.0


def test_weight_projection():
    W = (19.9,) * 12 + (0.0,) * 5
    new, _, _ = nn.train_step(ops.SCALAR, W, 1.0, 1.0, 1.0, 100.0, mode="fixed",
                              alpha=100.0, w_max=20.0)
    assert max(abs(v) for v in new) <= 20.0


def test_array_ops_match_scalar_lanes():
    rng = np.random.default_rng(3)
    W = nn.initial_weights("random", 1.0, 1.0, seed=5)
    x1, x2, err = rng.normal(size=4), rng.normal(size=4), rng.normal(size=4)
    newA, rateA, uA = nn.train_step(ops.ARRAY, W, x1, x2, 0.7, err, mu=0.1, alpha_max=2.0)
    for i in range(4):
        newS, rateS, uS = nn.train_step(ops.SCALAR, W, float(x1[i]), float(x2[i]), 0.7,
                                        float(err[i]), mu=0.1, alpha_max=2.0)
        assert uA[i] == pytest.approx(uS, abs=1e-14)
        assert rateA[i] == pytest.approx(rateS, rel=1e-12)
        assert [w[i] for w in newA] == pytest.approx(list(newS), abs=1e-14)


def test_bipolar_sigmoid_and_derivative():
    s = np.linspace(-30, 30, 121)
    f = 2.0 / (1.0 + np.exp(-s)) - 1.0
    assert np.allclose(ops.ARRAY.bipolar_sigmoid(s), f, atol=1e-14)
    # f'(s) = (1 - f^2)/2, the source of the 1/2 and 1/4 in eqs (27)-(28)
    h = 1e-6
    fd = (ops.ARRAY.bipolar_sigmoid(s + h) - ops.ARRAY.bipolar_sigmoid(s - h)) / (2 * h)
    assert np.allclose(fd, (1 - f ** 2) / 2, atol=1e-8)


def test_initial_weights_deterministic():
    assert nn.initial_weights() == nn.initial_weights()
    assert nn.initial_weights("random", seed=1) == nn.initial_weights("random", seed=1)
    assert nn.initial_weights("random", seed=1) != nn.initial_weights("random", seed=2)
    assert len(nn.initial_weights()) == nn.N_WEIGHTS == 17
    assert nn.initial_weights()[12:] == (0.0,) * 5
