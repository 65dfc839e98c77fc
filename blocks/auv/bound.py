"""The open-loop optimum of a dive diagram: the best stern-plane history.

Direct optimal control of the diagram's own nonlinear ``auv_plant`` from its
initial state: the stern plane is piecewise constant on cells of ``cell``
seconds, inside the box of the saturation that feeds ``plant.delta``, and
minimises the ISE (or the IAE) of the true depth error ``z - z_ref`` over
``[0, t_end]``, where ``z_ref`` is the signal the controller's ``z_d`` reads.

* The cost and its exact gradient come from the RK4 map of the plant and its
  discrete adjoint (:mod:`blocks.auv.adjoint`), at ``substeps`` RK4 steps per
  cell; scipy's L-BFGS-B minimises it inside the box.
* The IAE is not differentiable at e = 0: it is minimised as the quadrature
  of ``sqrt(e^2 + eps^2)``, with eps lowered stage by stage (continuation,
  each stage warm-started from the last), and the stage with the lowest true
  IAE is kept.
* Several starts (zero, a sampled bang-bang law, the diagram's own controller
  history averaged per cell, and for the IAE the ISE optimum); the best wins.
* The best history is re-simulated by the diagram's own simulator at the
  diagram's ``dt`` and solver; the reported ISE and IAE come from that run.

This is a *local* optimum of the direct (open-loop, full-knowledge) problem:
the true infimum can only be lower, and no causal controller can beat the
infimum; a controller's ratio to this figure is >= 1 only up to that caveat.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np

from ..core.model.block import Block
from ..core.model.diagram import Diagram
from ..core.errors import DiagramError, SimulationError, UserError, did_you_mean
from ..core.run.simulator import Simulator
from . import adjoint
from . import metrics as M
from .envelope import VEHICLE, Envelope
from .plant import AUVPlant

COSTS = ("ise", "iae")
STARTS = ("zero", "bangbang", "controller")
#: IAE continuation: eps of sqrt(e^2 + eps^2), in m.
IAE_EPS = (1e-1, 1e-2, 1e-3, 1e-4)
#: Pitch (and pitch-rate) limits: weights of the quadratic penalty, raised in turn;
#: at the last weight the penalised limit is then shifted inwards by the remaining
#: violation, at most ``PENALTY_SHIFTS`` times, until the optimum's largest
#: |theta| (|q|) is within ``LIMIT_TOL`` of its limit.
PENALTY_MU = (1e2, 1e3, 1e4)
PENALTY_SHIFTS = 8
#: Accepted distance of the largest |theta| (rad) or |q| (rad/s) from its limit.
LIMIT_TOL = 1e-3
CAVEAT = ("This is a local optimum of a direct (open-loop, full-knowledge) optimal control "
          "problem, so the true infimum can only be lower; no causal controller can beat the "
          "infimum, and a controller's ratio to this figure is >= 1 only up to that caveat.")


# ---------------------------------------------------------------- the problem
@dataclass
class Problem:
    """What the optimiser needs from a diagram (see :func:`problem_from`)."""
    name: str
    diagram: Diagram
    plant: AUVPlant
    saturation: str
    lower: float
    upper: float
    reference: str  # "block.port" of z_ref
    disturbance: str  # "block.port" feeding plant.d_q
    t_end: float
    dt: float
    solver: str
    cell: float
    substeps: int
    delta_signal: str  # "block.port" feeding plant.delta in the diagram
    envelope: Envelope = VEHICLE  # the state limits the optimum must respect

    @property
    def n_cells(self) -> int:
        return round(self.t_end / self.cell)

    @property
    def h(self) -> float:
        return self.cell / self.substeps

    def to_delta(self, v):
        """Normalised [-1, 1] variables to stern-plane angles (rad)."""
        return 0.5 * (self.upper + self.lower) + 0.5 * (self.upper - self.lower) * np.asarray(v)

    def to_unit(self, delta):
        mid, half = 0.5 * (self.upper + self.lower), 0.5 * (self.upper - self.lower)
        return np.clip((np.asarray(delta, dtype=float) - mid) / half, -1.0, 1.0)


def _source(diagram: Diagram, block: str, port: str):
    for w in diagram.wires:
        if w.dst == (block, port):
            return w.src
    return None


def upstream(diagram: Diagram, names) -> set[str]:
    """The blocks whose outputs reach any of ``names`` (``names`` included)."""
    seen, todo = set(), list(names)
    while todo:
        b = todo.pop()
        if b in seen:
            continue
        seen.add(b)
        todo.extend(w.src[0] for w in diagram.wires if w.dst[0] == b)
    return seen


def problem_from(diagram: Diagram, t_end: float, dt: float, solver: str = "rk4",
                 name: str = "diagram", cell: float = 0.02, substeps: int | None = None,
                 reference: str | None = None, max_step: float = 0.02,
                 envelope: Envelope = VEHICLE) -> Problem:
    """Read the optimal control problem off a diagram.

    Parameters
    ----------
    diagram : Diagram
        One ``auv_plant`` whose ``delta`` input is fed by a ``saturation``.
    t_end, dt, solver : the diagram's run settings (the re-simulation uses them).
    name : str
        What error messages call the diagram (its file name).
    cell : float
        Width (s) of the cells the stern plane is constant on; a multiple of ``dt``
        that divides ``t_end``.
    substeps : int, optional
        RK4 steps per cell during the optimisation (default: the fewest with a
        step <= ``max_step``).
    reference : str, optional
        ``block.port`` of the reference (default: the source of the input ``z_d``).
    envelope : Envelope
        The pitch and pitch-rate limits of the optimum (default the vehicle's,
        :data:`blocks.auv.envelope.VEHICLE`; ``UNCONSTRAINED`` for none).
    """
    from ..std.math import Saturation
    plants = [b for b in diagram.blocks.values() if isinstance(b, AUVPlant)]
    if len(plants) != 1:
        raise UserError(f"{name}: bound needs exactly one auv_plant block, found {len(plants)}")
    plant = plants[0]
    src = _source(diagram, plant.name, "delta")
    sat = diagram.blocks[src[0]] if src else None
    if not isinstance(sat, Saturation):
        feeder = f"block '{sat.name}' ({sat.type_name})" if sat is not None else "nothing"
        where = diagram.block_locs.get(plant.name)
        raise UserError(
            f"{'' if where else name + ': '}bound needs a saturation feeding {plant.name}.delta (its lower and upper "
            f"limits are the stern plane's box), but {plant.name}.delta is fed by {feeder}; add "
            f"one, e.g. 'stern: {{type: saturation, lower: -25*deg, upper: 25*deg}}' wired "
            f"'... -> stern.u' and 'stern.y -> {plant.name}.delta'", where)
    lower, upper = float(np.asarray(sat.lower)), float(np.asarray(sat.upper))
    if not (math.isfinite(lower) and math.isfinite(upper) and lower < upper):
        raise UserError(f"{name}: saturation '{sat.name}' must have finite limits lower < "
                        f"upper for bound, got [{lower:g}, {upper:g}]",
                        diagram.block_locs.get(sat.name))
    if reference is None:
        refs = [w.src for w in diagram.wires if w.dst[1] == "z_d"]
        if not refs:
            raise UserError(f"{name}: no block has a z_d input to read the depth reference "
                            "from; name it with --ref BLOCK.PORT (e.g. --ref ref.y)")
        reference = f"{refs[0][0]}.{refs[0][1]}"
    ref_block = reference.rpartition(".")[0]
    if ref_block not in diagram.blocks:
        raise UserError(f"{name}: --ref {reference}: no block '{ref_block}'")
    dist = _source(diagram, plant.name, "d_q")
    disturbance = f"{dist[0]}.{dist[1]}"
    for what, sig in (("reference", reference), (f"{plant.name}.d_q", disturbance)):
        if plant.name in upstream(diagram, [sig.rpartition(".")[0]]):
            raise UserError(f"{name}: the {what} '{sig}' depends on the plant; bound needs it "
                            "to be a function of time only (an open-loop problem)")
    ratio = cell / dt
    if not (cell > 0 and abs(ratio - round(ratio)) < 1e-9 * max(1.0, ratio) and ratio >= 1):
        raise UserError(f"{name}: --cell {cell:g} s must be a whole multiple of the diagram's "
                        f"dt = {dt:g} s")
    n = t_end / cell
    if abs(n - round(n)) > 1e-9 * max(1.0, n) or round(n) < 1:
        raise UserError(f"{name}: --cell {cell:g} s must divide t_end = {t_end:g} s")
    if substeps is None:
        substeps = max(1, math.ceil(cell / max_step - 1e-9))
    if substeps < 1:
        raise UserError(f"substeps must be >= 1, got {substeps}")
    return Problem(name, diagram, plant, sat.name, lower, upper, reference, disturbance,
                   float(t_end), float(dt), solver, float(cell), int(substeps),
                   f"{src[0]}.{src[1]}", envelope)


def problem_from_file(df, **kw) -> Problem:
    """:func:`problem_from` with a loaded diagram file's settings."""
    from pathlib import Path
    sim = df.simulation
    return problem_from(df.diagram, sim["t_end"], sim["dt"], sim["solver"],
                        Path(df.path).name, **kw)


def time_signals(p: Problem, names: list[str], dt: float) -> dict[str, np.ndarray]:
    """Signals that depend on time only, sampled every ``dt`` by the diagram's simulator.

    The blocks upstream of them run alone in a diagram of their own.
    """
    sub = Diagram(f"{p.name}:signals")
    keep = upstream(p.diagram, [n.rpartition(".")[0] for n in names])
    for b in p.diagram.blocks.values():
        if b.name in keep:
            sub.add(b)
    sub.wires = [w for w in p.diagram.wires if w.dst[0] in keep]
    try:
        sim = Simulator(sub, dt, p.t_end, p.solver, list(names), 1)
    except DiagramError as exc:
        raise UserError(f"{p.name}: cannot sample the reference and disturbance every "
                        f"{dt:g} s ({exc.message}); choose --cell or --substeps so that "
                        "half an RK4 step fits their sample periods") from None
    res = sim.run()
    return {n: np.asarray(res[n], dtype=float) for n in names}


def horizon(p: Problem) -> adjoint.Horizon:
    """The discretised problem: reference at the RK4 nodes, d_q at the half nodes."""
    sig = time_signals(p, [p.reference, p.disturbance], 0.5 * p.h)
    x0 = tuple(float(np.asarray(v)) for v in p.plant.continuous.initial)
    return adjoint.Horizon(adjoint.PlantModel.of(p.plant), x0, p.h, p.substeps, p.n_cells,
                           tuple(sig[p.reference][::2].tolist()),
                           tuple(sig[p.disturbance].tolist()))


# ---------------------------------------------------------------- starts
def start_zero(p: Problem, hz) -> np.ndarray:
    return np.clip(np.zeros(p.n_cells), p.lower, p.upper)


def start_bangbang(p: Problem, hz, theta_max: float = 0.8, depth_band: float = 1.0,
                   lead: float = 0.5) -> np.ndarray:
    """A sampled bang-bang law on the pitch: the stern plane at a limit in every cell.

    Pitch command ``-theta_max sat((z_ref - z)/depth_band)``; each cell takes
    the limit that drives ``theta - theta_cmd + lead q`` towards zero.
    """
    m, h, dq, ref = hz.model, hz.h, hz.dq, hz.ref
    push = p.upper if m.c < 0 else p.lower  # the limit that pitches the nose down
    pull = p.lower if m.c < 0 else p.upper
    z, th, q = hz.x0
    out, k = [], 0
    for _ in range(p.n_cells):
        cmd = -theta_max * max(-1.0, min(1.0, (ref[k] - z) / depth_band))
        u = push if th - cmd + lead * q > 0 else pull
        out.append(u)
        for _ in range(hz.substeps):
            z, th, q, *_ = adjoint.rk4_step(m, h, z, th, q, u, dq[2 * k], dq[2 * k + 1],
                                            dq[2 * k + 2])
            k += 1
    return np.array(out)


def controller_run(p: Problem):
    """The diagram run as it is (its controller), every step logged: a Result."""
    sim = Simulator(p.diagram, p.dt, p.t_end, p.solver,
                    [p.delta_signal, p.reference, f"{p.plant.name}.z"], 1)
    return sim.run()


def per_cell(p: Problem, t, delta) -> np.ndarray:
    """A history sampled at ``t`` averaged over each cell, inside the box."""
    idx = np.minimum((np.asarray(t) / p.cell + 1e-9).astype(int), p.n_cells - 1)
    t_last = np.asarray(t) >= p.t_end - 1e-9 * max(1.0, p.t_end)
    idx, d = idx[~t_last], np.asarray(delta, dtype=float)[~t_last]
    sums = np.bincount(idx, weights=d, minlength=p.n_cells)
    counts = np.bincount(idx, minlength=p.n_cells)
    return np.clip(sums / np.maximum(counts, 1), p.lower, p.upper)


# ---------------------------------------------------------------- optimising
#: Runs whose costs agree to this relative tolerance found the same optimum.
TIE_RTOL = 1e-9


def _better(run, best) -> bool:
    """Whether ``run`` beats ``best``: a lower cost, or the same optimum (to ``TIE_RTOL``)
    reached by a converged run where ``best`` stopped abnormally (e.g. a line search that
    fails at a point already optimal to the last digits)."""
    tol = TIE_RTOL * max(abs(best.value), 1e-300)
    if abs(run.value - best.value) <= tol:
        return run.status == 0 and best.status != 0
    return run.value < best.value


@dataclass
class Run:
    """One L-BFGS-B run (or IAE continuation) from one start."""
    start: str
    cost: str
    delta: np.ndarray
    value: float  # the discrete cost (true |e| for the IAE)
    status: int
    message: str
    iterations: int
    evaluations: int
    pg_norm: float  # inf-norm of the projected gradient, cost per rad
    at_limit: float  # share of cells at a limit
    seconds: float
    stages: list = field(default_factory=list)  # IAE: one dict per eps
    penalty: list = field(default_factory=list)  # ISE: the penalty stages of the limits


def projected_gradient(p: Problem, delta, grad) -> np.ndarray:
    tol = 1e-9 * (p.upper - p.lower)
    g = np.array(grad, dtype=float)
    lo, hi = delta <= p.lower + tol, delta >= p.upper - tol
    g[lo] = np.minimum(g[lo], 0.0)
    g[hi] = np.maximum(g[hi], 0.0)
    return g


def at_limit(p: Problem, delta) -> float:
    tol = 1e-6 * (p.upper - p.lower)
    d = np.asarray(delta)
    return float(np.mean((d <= p.lower + tol) | (d >= p.upper - tol)))


def _within(viol, shift) -> bool:
    """Every limit met to ``LIMIT_TOL``, and an active (shifted) limit reached to it."""
    return all(v <= LIMIT_TOL and (s == 0.0 or v >= -LIMIT_TOL) for v, s in zip(viol, shift))


def _lbfgsb(p: Problem, hz, delta0, kind, eps, maxiter, gtol, warm=None):
    """L-BFGS-B on the normalised variables; the state limits by penalty continuation.

    The problem is first solved without the limits. If that optimum violates
    one by more than ``LIMIT_TOL``, it is solved again with the quadratic penalty
    of :func:`blocks.auv.adjoint.state_penalty`, weight raised through
    ``PENALTY_MU`` (each stage warm-started from the last) until the violation
    is within ``LIMIT_TOL``. Returns ``(result, delta, record)``; ``record`` lists
    the penalty stages (empty if the limits were not active). At the last
    weight the violation left is of order 1/weight; shifting the penalised limit
    inwards by it (a global shift, the pitch limit being active on one glide)
    brings the optimum's largest |theta| onto the limit without the
    ill-conditioning of ever larger weights. ``warm`` (the last stage of an earlier
    record, e.g. the previous eps of the IAE) starts at its weight and shift.
    """
    from scipy.optimize import minimize
    from threadpoolctl import threadpool_limits
    half = 0.5 * (p.upper - p.lower)
    limits = p.envelope.limits

    def solve(v0, mu, lim):
        def fun(v):
            J, g = adjoint.cost_and_gradient(hz, p.to_delta(v), kind, eps, lim, mu)
            return J, g * half
        # L-BFGS-B makes many tiny BLAS calls: BLAS threads only cost time (10x measured)
        with threadpool_limits(1):
            return minimize(fun, v0, jac=True, method="L-BFGS-B",
                            bounds=[(-1.0, 1.0)] * p.n_cells,
                            options={"maxiter": maxiter, "ftol": 1e-13, "gtol": gtol,
                                     "maxcor": 20})
    record = []
    first, shift = 0, [0.0, 0.0]
    if warm and p.envelope.constrained:  # the limit was active: stay with its penalty
        first, shift = PENALTY_MU.index(warm["mu"]) + 1, list(warm["shift"])
        res = solve(p.to_unit(delta0), warm["mu"], [lim - s for lim, s in zip(limits, shift)])
        record.append({"mu": warm["mu"], "shift": list(shift), "warm": True,
                       "violation": [_finite(v) for v in
                                     adjoint.violations(hz, p.to_delta(res.x), limits)],
                       "status": int(res.status), "iterations": int(res.nit)})
    else:
        res = solve(p.to_unit(delta0), 0.0, limits)
    if p.envelope.constrained:
        viol = adjoint.violations(hz, p.to_delta(res.x), limits)
        nit, nfev = int(res.nit), int(res.nfev)
        for i in range(first, len(PENALTY_MU) + PENALTY_SHIFTS):
            if _within(viol, shift):
                break
            mu = PENALTY_MU[min(i, len(PENALTY_MU) - 1)]
            if i >= len(PENALTY_MU):  # shift the penalised limits by what is left over
                shift = [max(0.0, s + v) if math.isfinite(v) else 0.0
                         for s, v in zip(shift, viol)]
            res = solve(res.x, mu, [lim - s for lim, s in zip(limits, shift)])
            nit, nfev = nit + int(res.nit), nfev + int(res.nfev)
            viol = adjoint.violations(hz, p.to_delta(res.x), limits)
            record.append({"mu": mu, "shift": list(shift), "violation": [_finite(v) for v in viol],
                           "status": int(res.status), "iterations": int(res.nit)})
        res.nit, res.nfev = nit, nfev
    return res, p.to_delta(res.x), record


def optimise(p: Problem, hz, kind: str, start: str, delta0, maxiter: int = 3000,
             gtol: float = 1e-9, eps_schedule=IAE_EPS, warm=None) -> Run:
    """Minimise ``kind`` from ``delta0``; the IAE through its eps continuation (each eps
    warm-started from the last, with its penalty stage: ``warm``)."""
    t0 = time.perf_counter()
    if kind == "ise":
        res, delta, record = _lbfgsb(p, hz, delta0, "ise", 0.0, maxiter, gtol)
        J, g = adjoint.cost_and_gradient(hz, delta, "ise")
        pg = projected_gradient(p, delta, g)
        return Run(start, kind, delta, J, int(res.status), str(res.message), int(res.nit),
                   int(res.nfev), float(np.max(np.abs(pg))), at_limit(p, delta),
                   time.perf_counter() - t0, penalty=record)
    stages, best, delta = [], None, np.asarray(delta0, dtype=float)
    for eps in eps_schedule:
        res, delta, record = _lbfgsb(p, hz, delta, "iae", eps, maxiter, gtol, warm)
        warm = record[-1] if record else warm
        true = adjoint.cost_and_gradient(hz, delta, "iae")[0]
        _, g = adjoint.cost_and_gradient(hz, delta, "iae", eps)
        pg = float(np.max(np.abs(projected_gradient(p, delta, g))))
        stage = {"eps": eps, "smoothed": float(res.fun), "iae": true, "status": int(res.status),
                 "message": str(res.message), "iterations": int(res.nit),
                 "evaluations": int(res.nfev), "pg_norm": pg, "penalty": record}
        stages.append(stage)
        if best is None or true < best[0]["iae"]:
            best = (stage, delta.copy())
    stage, delta = best
    return Run(start, kind, delta, stage["iae"], stage["status"], stage["message"],
               sum(s["iterations"] for s in stages), sum(s["evaluations"] for s in stages),
               stage["pg_norm"], at_limit(p, delta), time.perf_counter() - t0, stages,
               stage.get("penalty", []))


# ---------------------------------------------------------------- re-simulating
class _History(Block):
    """The stern-plane history: ``values[i]`` held over cell i (not a library block)."""
    type_name = "bound_history"
    params = {}

    def __init__(self, name, values, period):
        self._values = [float(v) for v in values]
        self._period = float(period)
        super().__init__(name)

    def setup(self):
        self.declare_output("y", "rad", feedthrough=False)
        self.declare_discrete_state((0,), self._period, names=("cell",))

    def output(self, t, x, u):
        return (self._values[min(int(x[0]), len(self._values) - 1)],)

    def update(self, t, x, u):
        return (x[0] + 1,)


def resimulate(p: Problem, delta):
    """Run the plant under the history with the diagram's simulator, dt and solver.

    Returns a Result logging ``t``, the reference, ``z``, ``theta``, ``q`` and
    the stern plane (``bound.delta``) at every step.
    """
    keep = upstream(p.diagram, [p.reference.rpartition(".")[0],
                                p.disturbance.rpartition(".")[0]])
    d = Diagram(f"{p.name}:bound")
    for b in p.diagram.blocks.values():
        if b.name in keep:
            d.add(b)
    d.add(p.plant)
    name = "bound"
    while name in d.blocks:
        name += "_"
    d.add(_History(name, delta, p.cell))
    d.wires = [w for w in p.diagram.wires if w.dst[0] in keep]
    pl = p.plant.name
    d.connect(f"{name}.y", f"{pl}.delta")
    d.connect(p.disturbance, f"{pl}.d_q")
    log = [p.reference, f"{pl}.z", f"{pl}.theta", f"{pl}.q", f"{name}.y"]
    res = Simulator(d, p.dt, p.t_end, p.solver, log, 1).run()
    res.signals["bound.delta"] = res.signals.pop(f"{name}.y")
    return res


def errors_of(p: Problem, res) -> dict:
    """ISE and IAE of ``z - z_ref`` (trapezoidal, on the logged samples)."""
    e = M.tracking_error(res[p.reference], res[f"{p.plant.name}.z"])
    out = {"ISE": M.ise(res.t, e), "IAE": M.iae(res.t, e)}
    for key, sig in (("max_abs_theta", "theta"), ("max_abs_q", "q")):
        name = f"{p.plant.name}.{sig}"
        if name in res.signals:
            out[key] = float(np.max(np.abs(np.asarray(res[name], dtype=float))))
    return out


def _finite(v):
    """A limit for JSON: None for no limit."""
    return float(v) if math.isfinite(v) else None


# ---------------------------------------------------------------- the whole job
@dataclass
class Bound:
    """Everything :func:`bound` found; ``best[cost]`` is the winning :class:`Run`."""
    problem: Problem
    runs: list
    best: dict
    figures: dict  # cost -> {"ISE", "IAE"} re-simulated at the diagram's dt
    resimulated: dict  # cost -> Result
    controller: dict | None  # the diagram's own controller: {"ISE", "IAE"}
    controller_result: object
    notes: list
    seconds: float
    eps_schedule: tuple = IAE_EPS

    def summary(self) -> dict:
        """A JSON-ready summary (no arrays)."""
        p = self.problem
        out = {"diagram": p.name, "plant": p.plant.name, "saturation": p.saturation,
               "box_rad": [p.lower, p.upper], "reference": p.reference,
               "disturbance": p.disturbance, "t_end": p.t_end, "dt": p.dt, "solver": p.solver,
               "cell": p.cell, "n_cells": p.n_cells, "substeps": p.substeps,
               "optimisation_step": p.h, "iae_eps": list(self.eps_schedule), "caveat": CAVEAT,
               "envelope": {"text": p.envelope.text(), "theta_max_rad": _finite(p.envelope.limits[0]),
                            "q_max_rad_s": _finite(p.envelope.limits[1]), "penalty_mu": list(PENALTY_MU),
                            "limit_tol": LIMIT_TOL},
               "controller": self.controller, "notes": self.notes,
               "seconds": round(self.seconds, 3), "costs": {}}
        for cost, run in self.best.items():
            fig = self.figures[cost]
            entry = {"ISE": fig["ISE"], "IAE": fig["IAE"], "discrete_value": run.value,
                     "best_start": run.start, "status": run.status, "message": run.message,
                     "iterations": run.iterations, "evaluations": run.evaluations,
                     "projected_gradient_inf_norm": run.pg_norm,
                     "share_at_limit": run.at_limit, "stages": run.stages,
                     "max_abs_theta": fig.get("max_abs_theta"),
                     "max_abs_q": fig.get("max_abs_q"), "penalty": run.penalty}
            if self.controller:
                key = cost.upper()
                entry["controller_ratio"] = self.controller[key] / fig[key]
            out["costs"][cost] = entry
        out["runs"] = [{"start": r.start, "cost": r.cost, "value": r.value, "status": r.status,
                        "message": r.message, "iterations": r.iterations,
                        "evaluations": r.evaluations, "pg_norm": r.pg_norm,
                        "share_at_limit": r.at_limit, "seconds": round(r.seconds, 3),
                        "eps": [st["eps"] for st in r.stages]}
                       for r in self.runs]
        return out


def bound(p: Problem, costs=COSTS, starts=STARTS, extra_starts: dict | None = None,
          maxiter: int = 3000, gtol: float = 1e-9, progress=None,
          eps_schedule=IAE_EPS) -> Bound:
    """Solve the open-loop problem for each cost from each start; keep the best.

    Parameters
    ----------
    p : Problem
    costs : iterable of "ise", "iae"
    starts : iterable of "zero", "bangbang", "controller"
    extra_starts : dict name -> history per cell (rad), optional
        More starts, e.g. other controllers' histories.
    maxiter, gtol : L-BFGS-B's limits (per eps stage for the IAE); ``gtol`` is
        on the gradient with respect to the normalised variables.
    progress : callable(str), optional
        Told about each run as it starts.
    eps_schedule : decreasing eps (m) of the IAE continuation.
    """
    t0 = time.perf_counter()
    for what, names, valid in (("cost", costs, COSTS), ("start", starts, STARTS)):
        for name in names:
            if name not in valid:
                raise UserError(f"unknown {what} '{name}'{did_you_mean(name, valid)}")
    hz = horizon(p)
    notes, inits = [], {}
    ctrl, ctrl_res = None, None
    if "controller" in starts:
        try:
            ctrl_res = controller_run(p)
        except SimulationError as exc:
            notes.append(f"the diagram's own run failed ({exc}); no controller start")
        else:
            e = M.tracking_error(ctrl_res[p.reference], ctrl_res[f"{p.plant.name}.z"])
            ctrl = {"ISE": M.ise(ctrl_res.t, e), "IAE": M.iae(ctrl_res.t, e)}
            inits["controller"] = per_cell(p, ctrl_res.t, ctrl_res[p.delta_signal])
    if "zero" in starts:
        inits["zero"] = start_zero(p, hz)
    if "bangbang" in starts:
        inits["bangbang"] = start_bangbang(p, hz)
    for name, hist in (extra_starts or {}).items():
        hist = np.asarray(hist, dtype=float)
        if hist.shape != (p.n_cells,):
            raise UserError(f"start '{name}': need {p.n_cells} cells, got {hist.shape}")
        inits[name] = np.clip(hist, p.lower, p.upper)
    if not inits:
        raise UserError("bound needs at least one start")
    runs, best = [], {}
    for cost in costs:
        todo = dict(inits)
        if cost == "iae" and "ise" in best:
            todo["ise optimum"] = best["ise"].delta
        # the IAE: every start at the first eps, then the best one down the schedule
        schedule = tuple(eps_schedule)[:1]
        for name, d0 in todo.items():
            if progress:
                progress(f"{cost.upper()} from {name}")
            run = optimise(p, hz, cost, name, d0, maxiter, gtol, schedule)
            runs.append(run)
            if cost not in best or _better(run, best[cost]):
                best[cost] = run
        if cost == "iae" and len(eps_schedule) > 1:
            first = best[cost]
            if progress:
                progress(f"IAE from {first.start}: eps continuation")
            last = first.stages[-1].get("penalty") if first.stages else None
            run = optimise(p, hz, cost, first.start, first.delta, maxiter, gtol,
                           tuple(eps_schedule)[1:], last[-1] if last else None)
            run.iterations += first.iterations
            run.evaluations += first.evaluations
            run.seconds += first.seconds
            run.stages = first.stages + run.stages
            if run.value < first.value:
                best[cost] = run
            else:  # no later stage beat the first: keep it, with the whole record
                first.stages = run.stages
            runs.append(run)
    figures, resim = {}, {}
    for cost, run in best.items():
        resim[cost] = resimulate(p, run.delta)
        figures[cost] = errors_of(p, resim[cost])
    return Bound(p, runs, best, figures, resim, ctrl, ctrl_res, notes,
                 time.perf_counter() - t0, tuple(eps_schedule))
