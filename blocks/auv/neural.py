"""The 2-4-1 feed-forward network of the equivalent control (eqs 18-30, 44).

Forward pass (eqs 18-23), with the bipolar sigmoid
``f(s) = 2/(1 + e^-s) - 1 = tanh(s/2)`` (``ops.bipolar_sigmoid``)::

    y_j   = sum_k w_jk x_k (+ b_j)          j = 1..4, k = 1..2
    h_j   = f(y_j)
    o     = f(sum_j v_j h_j (+ c))
    u_hat = k_eq o

The paper has no biases; ``bias=True`` adds ``b_j`` and ``c``. Without
biases the output is exactly 0 at ``x = 0`` (no offset at equilibrium), but
the net then cannot hold a constant control at ``x = 0``, which a constant
disturbance moment needs. With ``bias=False`` the bias entries stay 0.

Weights are one flat tuple (:data:`WEIGHT_NAMES`, 17 entries:
``w11 w12 w21 w22 w31 w32 w41 w42 v1 v2 v3 v4 b1 b2 b3 b4 c``) so that the
same code runs on floats and on arrays of variants; the loops over the four
hidden neurons are unrolled.

Gradient of the output (f'(s) = (1 - f(s)^2)/2, hence the 1/2 and 1/4 of
eqs 27-28)::

    du/dv_j  = k_eq (1 - o^2)/2 * h_j
    du/dw_jk = k_eq (1 - o^2)/2 * v_j (1 - h_j^2)/2 * x_k
    du/db_j  = k_eq (1 - o^2)/2 * v_j (1 - h_j^2)/2,   du/dc = k_eq (1 - o^2)/2

Training (eqs 25-30): with ``E = (err)^2/2`` and ``err`` standing in for
``u_eq - u_hat``, ``dE/dW = -err * du/dW`` and the step is
``W += alpha * err * du/dW``. The paper substitutes ``err = S``; the
controller chooses the sign (see :mod:`blocks.auv.controllers`).

Learning rate: fixed ``alpha``, or eq (44) ``alpha_a = mu |err|^2 /
|J^T err|^2 = mu / |J|^2`` for the single output (J = du/dW), bounded by
``alpha_max`` and guarded against ``|J| = 0``. With the adaptive rate the
first-order change of the output per step is ``mu * err`` (a normalised
LMS step), so ``0 < mu < 2`` is the stable range of the linearised step.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from blocks.core.model import ops as _ops

N_INPUTS = 2
N_HIDDEN = 4
WEIGHT_NAMES: tuple[str, ...] = (
    "w11", "w12", "w21", "w22", "w31", "w32", "w41", "w42",
    "v1", "v2", "v3", "v4", "b1", "b2", "b3", "b4", "c")
N_WEIGHTS = len(WEIGHT_NAMES)
#: Guard for the denominator of eq (44).
J_FLOOR = 1e-12


def initial_weights(mode: str = "pattern", scale_w: float = 0.5, scale_v: float = 0.05,
                    seed: int = 0) -> tuple[float, ...]:
    """Deterministic initial weights (biases 0).

    ``pattern``: ``w`` = scale_w * [[1, 0.5], [-0.5, 1], [1, -1], [0.5, 0.5]],
    ``v`` = scale_v * [1, 1, -1, 1]: every hidden neuron sees a different
    direction of the input, so no two hidden units are symmetric copies.
    ``random``: uniform in [-scale, scale] from ``numpy.random.default_rng(seed)``.
    """
    if mode == "pattern":
        w = [1.0, 0.5, -0.5, 1.0, 1.0, -1.0, 0.5, 0.5]
        v = [1.0, 1.0, -1.0, 1.0]
        w = [scale_w * x for x in w]
        v = [scale_v * x for x in v]
    elif mode == "random":
        rng = np.random.default_rng(seed)
        w = rng.uniform(-scale_w, scale_w, 8).tolist()
        v = rng.uniform(-scale_v, scale_v, 4).tolist()
    else:
        raise ValueError(f"unknown initial-weight mode '{mode}'")
    return tuple(w) + tuple(v) + (0.0,) * 5


def forward(ops, W: Sequence, x1, x2, k_eq):
    """``(u_hat, (h1, h2, h3, h4), o)`` for weights ``W`` and inputs ``x1, x2``."""
    f = ops.bipolar_sigmoid
    h1 = f(W[0] * x1 + W[1] * x2 + W[12])
    h2 = f(W[2] * x1 + W[3] * x2 + W[13])
    h3 = f(W[4] * x1 + W[5] * x2 + W[14])
    h4 = f(W[6] * x1 + W[7] * x2 + W[15])
    o = f(W[8] * h1 + W[9] * h2 + W[10] * h3 + W[11] * h4 + W[16])
    return k_eq * o, (h1, h2, h3, h4), o


def jacobian(ops, W: Sequence, x1, x2, k_eq, hidden, o, bias: bool = False) -> tuple:
    """``du_hat/dW`` as a flat tuple in :data:`WEIGHT_NAMES` order.

    Bias entries are 0 when ``bias`` is False (they are not trained).
    """
    h1, h2, h3, h4 = hidden
    g = 0.5 * k_eq * (1.0 - o * o)          # du/d(output pre-activation)
    g1 = g * W[8] * 0.5 * (1.0 - h1 * h1)   # du/dy_j
    g2 = g * W[9] * 0.5 * (1.0 - h2 * h2)
    g3 = g * W[10] * 0.5 * (1.0 - h3 * h3)
    g4 = g * W[11] * 0.5 * (1.0 - h4 * h4)
    on = 1.0 if bias else 0.0
    return (g1 * x1, g1 * x2, g2 * x1, g2 * x2, g3 * x1, g3 * x2, g4 * x1, g4 * x2,
            g * h1, g * h2, g * h3, g * h4,
            on * g1, on * g2, on * g3, on * g4, on * g)


def learning_rate(ops, J: Sequence, mode: str, alpha, mu, alpha_max):
    """Fixed ``alpha``, or eq (44) with y~ -> err: ``min(mu/|J|^2, alpha_max)``."""
    if mode == "fixed":
        return alpha + 0.0 * J[0]
    norm2 = 0.0
    for g in J:
        norm2 = norm2 + g * g
    return ops.minimum(mu / ops.maximum(norm2, J_FLOOR), alpha_max)


def train_step(ops, W: Sequence, x1, x2, k_eq, err, *, mode: str = "adaptive",
               alpha=0.01, mu=0.01, alpha_max=1.0, w_max=None, bias: bool = False):
    """One back-propagation step ``W + rate * err * du/dW`` (eqs 25-30, 44).

    Returns ``(new_W, rate, u_hat)``; ``u_hat`` is the output before the
    step. ``w_max`` (optional) projects every weight onto [-w_max, w_max].
    """
    u_hat, hidden, o = forward(ops, W, x1, x2, k_eq)
    J = jacobian(ops, W, x1, x2, k_eq, hidden, o, bias)
    rate = learning_rate(ops, J, mode, alpha, mu, alpha_max)
    step = rate * err
    new = tuple(w + step * g for w, g in zip(W, J))
    if w_max is not None:
        new = tuple(ops.clip(w, -w_max, w_max) for w in new)
    return new, rate, u_hat


def paper_gradients(W: Sequence, x1: float, x2: float, k_eq: float, s: float) -> dict:
    """Eqs (29)-(30) as printed, for one sample (floats; for documentation/tests).

    ``dE/dv_j = -1/2 k_eq S (1 - o^2) h_j`` and
    ``dE/dw_jk = -1/4 k_eq S v_j (1 - o^2)(1 - h_j^2) x_k``.
    """
    _, hidden, o = forward(_ops.SCALAR, W, x1, x2, k_eq)
    out = {}
    xs = (x1, x2)
    for j in range(4):
        out[f"v{j + 1}"] = -0.5 * k_eq * s * (1 - o * o) * hidden[j]
        for k in range(2):
            out[f"w{j + 1}{k + 1}"] = (-0.25 * k_eq * s * W[8 + j] * (1 - o * o)
                                      * (1 - hidden[j] ** 2) * xs[k])
    return out
