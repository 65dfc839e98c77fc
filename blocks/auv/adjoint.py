"""The AUV plant's RK4 map, its exact discrete adjoint, and a depth cost over a history.

The plant (:mod:`blocks.auv.plant`) is::

    z' = -u0 sin(theta),   theta' = q,   q' = a sin(theta) + b q + c delta + e d_q

One classical RK4 step of length ``h`` with ``delta`` held over the step is
:func:`rk4_step`; :func:`rk4_vjp` is the transposed Jacobian of that step
applied to a cotangent (reverse mode, so the gradient of a cost over ``N``
steps costs one backward sweep, whatever the number of decision variables).
:func:`cost_and_gradient` runs both over a piecewise-constant stern-plane
history. Everything is plain Python floats: for three states a scalar loop is
several times faster than numpy.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PlantModel:
    """``q' = a sin(theta) + b q + c delta + e d_q`` and ``z' = -u0 sin(theta)``."""
    u0: float
    a: float
    b: float
    c: float
    e: float

    @classmethod
    def of(cls, plant) -> "PlantModel":
        """The coefficients of an ``auv_plant`` block (after its setup)."""
        return cls(*(float(np.asarray(getattr(plant, k))) for k in ("u0", "a", "b", "c", "e")))


def rk4_step(m: PlantModel, h: float, z, th, q, delta, d0, dm, d1):
    """One RK4 step with ``delta`` held and ``d_q`` = d0, dm, d1 at t, t + h/2, t + h.

    Returns ``(z1, th1, q1, th_2, th_3, th_4)``: the new state and the pitch
    at stages 2-4 (what :func:`rk4_vjp` needs; stage 1 is ``th``).
    """
    u0, a, b = m.u0, m.a, m.b
    sin = math.sin
    hh = 0.5 * h
    f = m.c * delta
    s1 = sin(th)
    k1q = a * s1 + b * q + f + m.e * d0
    t2 = th + hh * q
    q2 = q + hh * k1q
    s2 = sin(t2)
    k2q = a * s2 + b * q2 + f + m.e * dm
    t3 = th + hh * q2
    q3 = q + hh * k2q
    s3 = sin(t3)
    k3q = a * s3 + b * q3 + f + m.e * dm
    t4 = th + h * q3
    q4 = q + h * k3q
    s4 = sin(t4)
    k4q = a * s4 + b * q4 + f + m.e * d1
    h6 = h / 6.0
    z1 = z - u0 * h6 * (s1 + 2.0 * s2 + 2.0 * s3 + s4)
    th1 = th + h6 * (q + 2.0 * q2 + 2.0 * q3 + q4)
    q1 = q + h6 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q)
    return z1, th1, q1, t2, t3, t4


def rk4_vjp(m: PlantModel, h: float, th, t2, t3, t4, lz, lt, lq):
    """The transposed Jacobian of :func:`rk4_step` applied to ``(lz, lt, lq)``.

    ``th, t2, t3, t4`` are the pitch at the four stages of the step. Returns
    ``(gz, gt, gq, gdelta)``: ``J_x^T l`` for the state ``(z, theta, q)`` at the
    start of the step and ``J_delta^T l`` for the held stern plane.
    """
    u0, a, b = m.u0, m.a, m.b
    cos = math.cos
    hh, h3, h6 = 0.5 * h, h / 3.0, h / 6.0
    # stage 4 reads x + h k3; its cotangent is h/6 l
    vt, vq = h6 * lt, h6 * lq
    w = -u0 * h6 * lz
    g4t = (w + a * vq) * cos(t4)
    g4q = vt + b * vq
    dsum = vq
    # stage 3 reads x + h/2 k2; cotangent h/3 l + h (stage-4 input cotangent)
    w = -u0 * h3 * lz
    vt, vq = h3 * lt + h * g4t, h3 * lq + h * g4q
    g3t = (w + a * vq) * cos(t3)
    g3q = vt + b * vq
    dsum += vq
    # stage 2 reads x + h/2 k1
    vt, vq = h3 * lt + hh * g3t, h3 * lq + hh * g3q
    g2t = (w + a * vq) * cos(t2)
    g2q = vt + b * vq
    dsum += vq
    # stage 1 reads x
    w = -u0 * h6 * lz
    vt, vq = h6 * lt + hh * g2t, h6 * lq + hh * g2q
    g1t = (w + a * vq) * cos(th)
    g1q = vt + b * vq
    dsum += vq
    return (lz, lt + g1t + g2t + g3t + g4t, lq + g1q + g2q + g3q + g4q, m.c * dsum)


def step_jacobian(m: PlantModel, h: float, x, delta, d=(0.0, 0.0, 0.0)):
    """``(J_x, J_delta)`` of one RK4 step, built from :func:`rk4_vjp` (3 x 3 and 3)."""
    out = rk4_step(m, h, *x, delta, *d)
    jx, jd = np.zeros((3, 3)), np.zeros(3)
    for i in range(3):
        l = [0.0, 0.0, 0.0]
        l[i] = 1.0
        gz, gt, gq, gd = rk4_vjp(m, h, x[1], *out[3:], *l)
        jx[i] = (gz, gt, gq)
        jd[i] = gd
    return jx, jd


@dataclass(frozen=True)
class Horizon:
    """A discretised open-loop problem: ``n_cells`` cells of ``substeps`` RK4 steps each.

    ``ref`` holds the reference at the ``N + 1`` nodes, ``dq`` the disturbance
    at the ``2N + 1`` half nodes (t = 0, h/2, h, ...), ``weights`` the
    trapezoidal quadrature weights of the nodes.
    """
    model: PlantModel
    x0: tuple
    h: float
    substeps: int
    n_cells: int
    ref: tuple
    dq: tuple

    @property
    def n_steps(self) -> int:
        return self.n_cells * self.substeps

    @property
    def weights(self) -> np.ndarray:
        w = np.full(self.n_steps + 1, self.h)
        w[0] = w[-1] = 0.5 * self.h
        return w


def penalty(kind: str, eps: float = 0.0):
    """``(phi, dphi)`` of the running cost of the error: e^2, or sqrt(e^2 + eps^2)."""
    if kind == "ise":
        return (lambda e: e * e), (lambda e: 2.0 * e)
    if kind == "iae":
        if eps <= 0.0:
            return abs, (lambda e: math.copysign(1.0, e) if e else 0.0)
        e2 = eps * eps
        return (lambda e: math.sqrt(e * e + e2)), (lambda e: e / math.sqrt(e * e + e2))
    raise ValueError(f"unknown cost '{kind}' (ise or iae)")


def simulate(hz: Horizon, delta) -> np.ndarray:
    """States ``(N + 1, 3)`` at the nodes for a stern-plane history per cell."""
    m, h, ns, dq = hz.model, hz.h, hz.substeps, hz.dq
    z, th, q = hz.x0
    out = [(z, th, q)]
    k = 0
    for u in np.asarray(delta, dtype=float).tolist():
        for _ in range(ns):
            z, th, q, _, _, _ = rk4_step(m, h, z, th, q, u, dq[2 * k], dq[2 * k + 1],
                                         dq[2 * k + 2])
            out.append((z, th, q))
            k += 1
    return np.array(out)


def state_penalty(limits=(math.inf, math.inf), mu: float = 0.0):
    """``(psi, dpsi_th, dpsi_q)`` of the running state penalty
    ``mu (max(0, |theta| - theta_max)^2 + max(0, |q| - q_max)^2)``, or None if
    ``mu`` is 0 or both limits are infinite."""
    th_max, q_max = (float(v) for v in limits)
    if mu <= 0.0 or not (math.isfinite(th_max) or math.isfinite(q_max)):
        return None

    def over(v, lim):
        x = abs(v) - lim
        return x if x > 0.0 else 0.0

    def psi(th, q):
        a, b = over(th, th_max), over(q, q_max)
        return mu * (a * a + b * b)

    def dpsi(th, q):
        return (2.0 * mu * math.copysign(over(th, th_max), th),
                2.0 * mu * math.copysign(over(q, q_max), q))
    return psi, dpsi


def cost_and_gradient(hz: Horizon, delta, kind: str = "ise", eps: float = 0.0,
                      limits=(math.inf, math.inf), mu: float = 0.0):
    """Quadrature of phi(z - ref) over the nodes and its exact gradient per cell.

    Parameters
    ----------
    hz : Horizon
    delta : array_like, shape (n_cells,)
        Stern-plane angle (rad) held over each cell.
    kind, eps : see :func:`penalty`.
    limits, mu : ``(theta_max, q_max)`` and the weight of the quadratic penalty on
        their violation (:func:`state_penalty`), added to the running cost.

    Returns
    -------
    (float, numpy.ndarray)
        The cost and d cost / d delta (shape (n_cells,)).
    """
    m, h, ns, dq, ref = hz.model, hz.h, hz.substeps, hz.dq, hz.ref
    phi, dphi = penalty(kind, eps)
    pen = state_penalty(limits, mu)
    w = hz.weights.tolist()
    z, th, q = hz.x0
    stages, dcost, dstate = [], [], []
    e = z - ref[0]
    J = w[0] * phi(e)
    dcost.append(w[0] * dphi(e))
    if pen:
        J += w[0] * pen[0](th, q)
        gt, gq = pen[1](th, q)
        dstate.append((w[0] * gt, w[0] * gq))
    k = 0
    cells = np.asarray(delta, dtype=float).tolist()
    for u in cells:
        for _ in range(ns):
            th0 = th
            z, th, q, t2, t3, t4 = rk4_step(m, h, z, th, q, u, dq[2 * k], dq[2 * k + 1],
                                            dq[2 * k + 2])
            stages.append((th0, t2, t3, t4))
            k += 1
            e = z - ref[k]
            J += w[k] * phi(e)
            dcost.append(w[k] * dphi(e))
            if pen:
                J += w[k] * pen[0](th, q)
                gt, gq = pen[1](th, q)
                dstate.append((w[k] * gt, w[k] * gq))
    grad = [0.0] * len(cells)
    lz, lt, lq = dcost[k], 0.0, 0.0
    if pen:
        lt, lq = dstate[k]
    for i in range(len(cells) - 1, -1, -1):
        g = 0.0
        for _ in range(ns):
            k -= 1
            lz, lt, lq, gd = rk4_vjp(m, h, *stages[k], lz, lt, lq)
            g += gd
            lz += dcost[k]
            if pen:
                lt += dstate[k][0]
                lq += dstate[k][1]
        grad[i] = g
    return J, np.array(grad)


def violations(hz: Horizon, delta, limits=(math.inf, math.inf)) -> tuple[float, float]:
    """``(max |theta| - theta_max, max |q| - q_max)`` at the nodes (<= 0: inside; -inf
    for an absent limit)."""
    x = simulate(hz, delta)
    out = []
    for col, lim in zip((1, 2), limits):
        lim = float(lim)
        out.append(float(np.max(np.abs(x[:, col]))) - lim if math.isfinite(lim) else -math.inf)
    return out[0], out[1]
