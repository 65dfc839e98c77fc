"""Design optimisation of any diagram: tune float parameters to minimise a cost.

A :class:`Problem` is a set of scenarios (loaded diagrams), the tuned
parameters with their bounds (:class:`Tuned`), optional parameter corners
(every combination of the ``corners`` values, the same for every
scenario), a :class:`~blocks.batch.cost.Cost` (one for all scenarios, or one
per scenario) and how its values combine:
over the corners of a scenario by ``over`` (``worst``: the largest, or
``mean``), then over the scenarios by ``aggregate`` (``sum`` or ``max``).
With ``nominal`` each scenario also runs at the diagram's own values of the
corner parameters, and its cost is that nominal cost plus the corners'
combination. The cost then knows the name ``NOMINAL``: 1 in the nominal
run, 0 at the corners, so that a design can be judged at the nominal plant
and only penalised at the corners (``NOMINAL*ISE + 10*max(0, overshoot - 8)``).
A candidate whose run diverges in any scenario or corner costs ``inf``.

:func:`optimize` searches with scipy's differential evolution
(``vectorized=True``: a whole population is one call) in the unit cube of
the bounds (linear, or logarithmic for ``:log`` ranges), then polishes
the best point with L-BFGS-B whose gradient is a central difference; the
points of a gradient go together too. Every call becomes one batch: all
candidates x corners of a scenario are lanes of one compiled diagram
(:func:`blocks.batch.batch.batch_run`), split into chunks of at most
``chunk`` lanes that run in this process or on dask like a sweep's.

Every evaluation is appended to a cache on disk keyed by the candidate's
exact float values (``optimize.cache.jsonl`` in the output folder, tied to
the problem's fingerprint). The search is deterministic given its seed and
the costs, so a run started again after an interruption replays the same
candidates, reads their costs from the cache and goes on where it stopped,
with the same history as a run never interrupted.
"""
from __future__ import annotations

import contextlib
import hashlib
import itertools
import json
import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from ..core.errors import UserError, did_you_mean, shorten
from ..core.io.results import write_bytes
from ..core.model.parameters import PREFIX as PARAMS
from .batch import batch_run, dask_client, diagram_digest, execute, resolve_scheduler
from .cost import Cost, default_hint
from .signals import metric_signals
from .variants import Axis, check_axes, check_buildable, parse_value

#: Name of the cost's per-lane flag of the nominal run (``--nominal``).
NOMINAL = "NOMINAL"

OVER = ("worst", "mean")
AGGREGATE = ("sum", "max")
#: the value the optimiser sees for a candidate whose cost is not finite (recorded as is)
PENALTY = 1e12
PARAM_SYNTAX = "write BLOCK.PARAM=LOW:HIGH or BLOCK.PARAM=LOW:HIGH:log, e.g. ctrl.Kp=0.2:3"
CACHE = "optimize.cache.jsonl"


# ---------------------------------------------------------------- specifications
@dataclass(frozen=True)
class Tuned:
    """One tuned float parameter, searched in ``[low, high]`` (on a log scale if ``log``)."""
    block: str
    param: str
    low: float
    high: float
    log: bool = False

    @property
    def target(self) -> str:
        return f"{self.block}.{self.param}"

    def to_value(self, u):
        """The parameter value at ``u`` in [0, 1]."""
        u = np.asarray(u, dtype=float)
        if self.log:
            x = np.exp(np.log(self.low) + u * (np.log(self.high) - np.log(self.low)))
        else:
            x = self.low + u * (self.high - self.low)
        return np.clip(x, self.low, self.high)

    def to_unit(self, x):
        x = np.asarray(x, dtype=float)
        if self.log:
            return (np.log(x) - np.log(self.low)) / (np.log(self.high) - np.log(self.low))
        return (x - self.low) / (self.high - self.low)

    def describe(self) -> str:
        return f"{self.target}={self.low:g}:{self.high:g}{':log' if self.log else ''}"


def _split_target(key: str, what: str) -> tuple[str, str]:
    parts = key.strip().split(".")
    if len(parts) != 2 or not all(p.strip() for p in parts):
        raise UserError(f"{what}: '{key.strip()}' is not BLOCK.PARAM; {PARAM_SYNTAX}")
    return parts[0].strip(), parts[1].strip()


def parse_param(text: str) -> Tuned:
    """A :class:`Tuned` from ``--param BLOCK.PARAM=LOW:HIGH[:log]``."""
    from ..core.model.arithmetic import ExpressionError, evaluate
    what = f"--param '{text}'"
    key, eq, value = text.partition("=")
    if not eq or not value.strip():
        raise UserError(f"{what}: {PARAM_SYNTAX}")
    block, param = _split_target(key, what)
    parts = [p.strip() for p in value.split(":")]
    log = len(parts) == 3 and parts[2].lower() == "log"
    if len(parts) != 2 and not log:
        raise UserError(f"{what}: '{value.strip()}' is not a range LOW:HIGH; {PARAM_SYNTAX}")
    try:
        low, high = (evaluate(p) for p in parts[:2])
    except ExpressionError as exc:
        raise UserError(f"{what}: {exc}") from None
    if not (math.isfinite(low) and math.isfinite(high)):
        raise UserError(f"{what}: the bounds must be finite numbers")
    if not low < high:
        kind = "empty" if low == high else "inverted"
        raise UserError(f"{what}: the range {low:g}:{high:g} is {kind}; write LOW:HIGH with "
                        "LOW < HIGH")
    if log and not low > 0:
        raise UserError(f"{what}: a :log range needs LOW > 0, got {low:g}")
    return Tuned(block, param, float(low), float(high), log)


def parse_corner(text: str) -> Axis:
    """An axis of corner values from ``--corners BLOCK.PARAM=V1,V2,...`` (or ``[V1,V2]``)."""
    what = f"--corners '{text}'"
    key, eq, value = text.partition("=")
    if not eq or not value.strip():
        raise UserError(f"{what}: write BLOCK.PARAM=V1,V2,..., e.g. plant.k_Mq=0.8,1.2")
    block, param = _split_target(key, what)
    value = value.strip()
    if not value.startswith("["):
        value = f"[{value}]"
    axis = parse_value(block, param, value, what)
    if axis.kind != "list":
        raise UserError(f"{what}: corners are a list of values V1,V2,...")
    return axis


def parse_define(text: str) -> tuple[str, list[float]]:
    """``NAME=V`` or ``NAME=V1,V2,...`` (one value per scenario)."""
    from ..core.model.arithmetic import ExpressionError, evaluate
    what = f"--define '{text}'"
    name, eq, value = text.partition("=")
    name = name.strip()
    if not eq or not name.isidentifier() or not value.strip():
        raise UserError(f"{what}: write NAME=VALUE or NAME=V1,V2,... (one value per diagram), "
                        "e.g. --define ISE0=1.78,27.8")
    try:
        values = [evaluate(v) for v in value.split(",")]
    except ExpressionError as exc:
        raise UserError(f"{what}: {exc}") from None
    return name, values


# ---------------------------------------------------------------- the problem
@dataclass
class Scenario:
    """One diagram of a problem, with the signals its cost reads."""
    df: object
    label: str
    defaults: dict            # Y, R, U -> BLOCK.PORT
    log: list                 # signals to log
    constants: dict           # defines -> this scenario's value
    cost: Cost = None
    nominal: dict = field(default_factory=dict)   # corner target -> the diagram's own value


@dataclass
class Problem:
    """What to minimise (see the module docstring); built and checked by :func:`problem`."""
    scenarios: list[Scenario]
    params: list[Tuned]
    corners: list[Axis]
    over: str = "worst"
    aggregate: str = "sum"
    chunk: int = 1024
    corner_values: dict = field(default_factory=dict)   # target -> (n_corners,)
    nominal: bool = False

    @property
    def n_corners(self) -> int:
        return len(next(iter(self.corner_values.values()))) if self.corner_values else 1

    @property
    def lanes_per_candidate(self) -> int:
        """Corners, plus the nominal run with ``nominal``."""
        return self.n_corners + int(self.nominal)

    def columns(self) -> list[str]:
        """Names of the per-evaluation values after the total cost: for every scenario its
        cost and the cost's terms (at the worst corner, or their mean over the corners),
        then with ``nominal`` the terms at the nominal values (``LABEL:nominal:TERM``)."""
        out = []
        for s in self.scenarios:
            out.append(f"{s.label}:cost")
            out.extend(f"{s.label}:{t}" for t in s.cost.terms())
            if self.nominal:
                out.extend(f"{s.label}:nominal:{t}" for t in s.cost.terms())
        return out

    def fingerprint(self) -> str:
        """A hash of everything that decides a candidate's cost."""
        from ..core import __version__
        h = hashlib.sha256()
        h.update(json.dumps({
            "version": __version__,
            "scenarios": [[diagram_digest(s.df), s.label, s.defaults, s.constants,
                           s.cost.text] for s in self.scenarios],
            "params": [p.target for p in self.params],
            "corners": {k: v.tolist() for k, v in self.corner_values.items()},
            "over": self.over, "aggregate": self.aggregate,
            "nominal": [s.nominal for s in self.scenarios] if self.nominal else False,
            "chunk": self.chunk}, sort_keys=True, default=str).encode())
        return h.hexdigest()


def _labels(dfs) -> list[str]:
    stems = [Path(df.path).stem for df in dfs]
    return [s if stems.count(s) == 1 else f"{s}#{i + 1}" for i, s in enumerate(stems)]


def problem(dfs, params: list[Tuned], cost, corners: list[Axis] = (), over: str = "worst",
            aggregate: str = "sum", defines: dict | None = None, track: str | None = None,
            actuator: str | None = None, chunk: int = 1024, nominal: bool = False) -> Problem:
    """The checked :class:`Problem` (every mistake is a :class:`UserError`; nothing runs).

    ``cost`` is one expression for every diagram, or a list of one or one per diagram.
    """
    dfs = list(dfs)
    costs = [cost] if isinstance(cost, str) else list(cost)
    if len(costs) not in (1, len(dfs)):
        raise UserError(f"--cost: give one cost for every diagram or one per diagram "
                        f"({len(dfs)}), got {len(costs)}")
    if not dfs:
        raise UserError("divesim optimize: give at least one diagram")
    if not params:
        raise UserError("divesim optimize: nothing to tune; give --param BLOCK.PARAM=LOW:HIGH")
    if over not in OVER:
        raise UserError(f"--over must be worst or mean, got '{over}'")
    if aggregate not in AGGREGATE:
        raise UserError(f"--aggregate must be sum or max, got '{aggregate}'")
    if chunk < 1:
        raise UserError(f"--chunk must be >= 1, got {chunk}")
    if nominal and not corners:
        raise UserError("--nominal adds the nominal run to the corners' cost; give --corners "
                        "too (without corners every run is nominal already)")
    defines = dict(defines or {})
    for name, values in defines.items():
        if len(values) not in (1, len(dfs)):
            raise UserError(f"--define {name}: give one value or one per diagram ({len(dfs)}), "
                            f"got {len(values)}")
    if nominal and NOMINAL in defines:
        raise UserError(f"--define {NOMINAL}: the name is taken by --nominal (1 in the "
                        "nominal run, 0 at the corners); choose another")
    parsed = [Cost(text, tuple(defines) + ((NOMINAL,) if nominal else ())) for text in costs]
    axes = [Axis(p.block, p.param, "list", (p.low, p.high)) for p in params]
    tuned = {p.target for p in params}
    for a in corners:
        if a.target in tuned:
            raise UserError(f"--corners '{a.target}': the parameter is tuned (--param); a "
                            "parameter is either tuned or a corner")
    ys, rs = (None, None)
    if track:
        y, colon, r = track.partition(":")
        if not colon or "." not in y or "." not in r:
            raise UserError(f"--track '{track}': write OUTPUT:REFERENCE as BLOCK.PORT:BLOCK.PORT,"
                            " e.g. --track plant.z:ref.y")
        ys, rs = y.strip(), r.strip()
    options = {"output": "--track Y:R (e.g. --track plant.z:ref.y)",
               "reference": "--track Y:R (e.g. --track plant.z:ref.y)",
               "control": "--actuator U (e.g. --actuator stern.y)"}
    grid = list(itertools.product(*[a.values for a in corners]))
    corner_values = {a.target: np.array([g[i] for g in grid], dtype=float)
                     for i, a in enumerate(corners)}
    scenarios = []
    for i, (df, label) in enumerate(zip(dfs, _labels(dfs))):
        c = parsed[0] if len(parsed) == 1 else parsed[i]
        need = c.defaults()
        wanted = tuple(k for k, d in (("output", "Y"), ("reference", "R"), ("control", "U"))
                       if d in need)
        check_axes(df, axes, label="--param")
        check_axes(df, list(corners), label="--corners")
        names = df.diagram.compile().signal_names
        for s in c.signals():
            if s not in names:
                raise UserError(f"--cost: no signal '{s}' in {df.path}{did_you_mean(s, names)}")
        # a subsystem's port (an alias) names its leaf signal
        chosen = {"output": ys, "reference": rs, "control": actuator}
        chosen = {k: v and df.diagram.signal(v) for k, v in chosen.items()}
        for key, opt in (("output", "--track"), ("reference", "--track"),
                         ("control", "--actuator")):
            if chosen[key] and chosen[key] not in names:
                raise UserError(f"{opt}: no signal '{chosen[key]}' in {df.path}"
                                f"{did_you_mean(chosen[key], names)}")
        try:
            y, r, u = metric_signals(df, chosen, need=wanted, options=options)
        except UserError as exc:
            raise UserError(f"--cost '{c.text}' uses metrics of the default signals: "
                            f"{exc.message} ({default_hint(need)})") from None
        defaults = {k: v for k, v in (("Y", y), ("R", r), ("U", u)) if v and k in need}
        log = list(dict.fromkeys(c.signals() + list(defaults.values())))
        constants = {k: float(v[0] if len(v) == 1 else v[i]) for k, v in defines.items()}
        if nominal:
            constants[NOMINAL] = 1.0          # a lane array at run time (Evaluator.tasks)
        plan = _PlanValues({**{p.target: np.array([p.low, p.high]) for p in params},
                            **{k: v for k, v in corner_values.items()}})
        check_buildable(df, plan, log, label="--param")
        t_end = float(df.simulation["t_end"])
        _check_cost(c, defaults, t_end, df.path)
        own = {a.target: _own_value(df, a) for a in corners} if nominal else {}
        scenarios.append(Scenario(df, label, defaults, log, constants, c, own))
    return Problem(scenarios, list(params), list(corners), over, aggregate, int(chunk),
                   corner_values, bool(nominal))


def _current_value(df, block: str, param: str):
    """A parameter's value in the diagram: a named parameter's only if it is a plain number
    (else None), a block parameter's as the block holds it."""
    if block == PARAMS:
        return (df.data.get("parameters") or {}).get(param)
    return df.diagram.blocks[block].param_values.get(param)


def _own_value(df, axis: Axis) -> float:
    """The diagram's own value of a corner parameter (the nominal run's)."""
    value = _current_value(df, axis.block, axis.param)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or \
            not math.isfinite(value):
        raise UserError(f"--nominal: '{axis.target}' is {value!r} in {df.path}; the nominal "
                        "run needs one finite number (set it with --set)")
    return float(value)


@dataclass
class _PlanValues:
    values: dict


def _check_cost(c: Cost, defaults: dict, t_end: float, path: str) -> None:
    t = np.linspace(0.0, t_end, 7)
    sig = {n: np.ones((1, t.size)) for n in set(c.signals()) | set(defaults.values())}
    try:
        c.evaluate(t, sig, defaults, {k: 1.0 for k in c.defines})
    except UserError as exc:
        raise UserError(f"{exc.message} (in {path}, t_end = {t_end:g} s)") from None


# ---------------------------------------------------------------- one chunk of lanes
@dataclass
class OptTask:
    """One chunk of lanes of one scenario (plain, picklable data for a worker)."""
    index: int
    start: int
    stop: int
    scenario: int
    data: dict
    file: str
    simulation: dict
    values: dict
    log: list
    cost: Cost
    defaults: dict
    constants: dict
    fingerprint: str = ""


def run_task(task: OptTask, progress: Callable[[float], None] | None = None) -> dict:
    """Run a chunk; the cost and the terms of every lane (inf / NaN where it diverged)."""
    n = task.stop - task.start
    seed = int(task.simulation.get("seed", 0))
    res = batch_run(task.data, task.file, task.simulation, task.values, [seed] * n, task.log,
                    seed, progress)
    sig = {s: np.broadcast_to(res[s], (n, res.t.size)) for s in task.log}
    cost, terms = task.cost.evaluate(res.t, sig, task.defaults, task.constants)
    bad = ~np.isnan(np.asarray(res.diverged, dtype=float))
    cost[bad] = np.inf
    table = np.column_stack([terms[k] for k in task.cost.terms()]) if terms else \
        np.zeros((n, 0))
    table[bad] = np.nan
    return {"index": task.index, "start": task.start, "stop": task.stop,
            "scenario": task.scenario, "cost": cost, "terms": table}


# ---------------------------------------------------------------- the evaluation cache
class Cache:
    """Evaluations of one problem on disk: a JSON header line, then one line per batch.

    A batch is one line, written at once: a line cut short by an interruption is
    dropped whole, so a resumed run computes that batch again with the same lanes.
    """

    def __init__(self, path: Path, fingerprint: str, columns: list[str], restart: bool = False):
        self.path, self.fingerprint, self.columns = path, fingerprint, columns
        self.values: dict[tuple, list] = {}
        if path.exists():
            text = path.read_text()
            if not text.endswith("\n"):  # a batch cut short: drop it, so appends stay lines
                text = text[:text.rfind("\n") + 1]
                write_bytes(path, text.encode())  # atomic: never lose the whole journal
            lines = text.splitlines()
            if not lines:
                path.unlink()  # cut short before its header: nothing in it
        if path.exists():
            header = None
            with contextlib.suppress(ValueError, IndexError):
                header = json.loads(lines[0])
            if not header or header.get("fingerprint") != fingerprint:
                if not restart:
                    raise UserError(f"{path} holds evaluations of a different problem (other "
                                    "diagrams, parameters, corners or cost); use another --out, "
                                    "or --restart to discard them")
                path.unlink()
            else:
                for line in lines[1:]:
                    try:
                        entries = json.loads(line)
                    except ValueError:
                        continue  # a batch cut short by an interruption
                    for key, vals in entries:
                        self.values[tuple(key)] = vals
        self.created = not path.exists()
        if self.created:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps({"fingerprint": fingerprint, "columns": columns}) + "\n")

    @staticmethod
    def key(x) -> tuple:
        return tuple(float(v).hex() for v in x)

    def add(self, entries: list[tuple[tuple, list]]) -> None:
        line = json.dumps([[list(key), vals] for key, vals in entries]) + "\n"
        with open(self.path, "a") as fh:
            fh.write(line)
            fh.flush()
            os.fsync(fh.fileno())
        self.values.update(entries)


# ---------------------------------------------------------------- evaluating candidates
class StopSearch(Exception):
    """The evaluation budget (``max_evals``) is spent."""


class Evaluator:
    """Costs of candidates, one batch per call, through the cache; keeps the history."""

    def __init__(self, prob: Problem, cache: Cache, scheduler: str = "none", client=None,
                 workers: int | None = None, on_batch: Callable | None = None,
                 max_evals: int | None = None, runner: Callable | None = None):
        self.prob, self.cache, self.scheduler, self.client = prob, cache, scheduler, client
        self.workers, self.on_batch, self.max_evals = workers, on_batch, max_evals
        self.runner = runner or run_task
        self.history: list[dict] = []
        self.batches = 0
        self.cached = 0
        self.computed = 0
        self.phase = "de"
        self.fingerprint = prob.fingerprint()

    def tasks(self, X: np.ndarray) -> list[OptTask]:
        prob = self.prob
        nc = prob.lanes_per_candidate
        tuned = {p.target: np.repeat(X[:, j], nc) for j, p in enumerate(prob.params)}
        lanes = X.shape[0] * nc
        # chunks of at most prob.chunk lanes, of (nearly) equal size
        cuts = np.linspace(0, lanes, -(-lanes // prob.chunk) + 1).round().astype(int)
        out = []
        for s, sc in enumerate(prob.scenarios):
            values = dict(tuned)
            for k, v in prob.corner_values.items():   # the nominal run is a candidate's last lane
                values[k] = np.tile(np.append(v, sc.nominal[k]) if prob.nominal else v,
                                    X.shape[0])
            data = {k: v for k, v in sc.df.data.items() if k != "sweep"}
            flag = np.tile(np.arange(nc) == nc - 1, X.shape[0]).astype(float)
            for a, b in zip(cuts[:-1].tolist(), cuts[1:].tolist()):
                constants = dict(sc.constants)
                if prob.nominal:
                    constants[NOMINAL] = flag[a:b]
                out.append(OptTask(len(out), a, b, s, data, sc.df.path, dict(sc.df.simulation),
                                   {k: v[a:b] for k, v in values.items()}, sc.log, sc.cost,
                                   sc.defaults, constants, self.fingerprint))
        return out

    def compute(self, X: np.ndarray) -> np.ndarray:
        """(n, 1 + columns) values of new candidates ``X`` (real parameter values)."""
        prob = self.prob
        n, nc = X.shape[0], prob.lanes_per_candidate
        cost = [np.empty(n * nc) for _ in prob.scenarios]
        terms = [np.empty((n * nc, len(s.cost.terms()))) for s in prob.scenarios]

        def on_done(part):
            s, a, b = int(part["scenario"]), int(part["start"]), int(part["stop"])
            cost[s][a:b] = part["cost"]
            terms[s][a:b] = part["terms"]
        execute(self.tasks(X), self.scheduler, on_done, None, self.workers, self.runner,
                self.client)
        per, cols = [], []
        for c, t in zip(cost, terms):
            c, t = c.reshape(n, nc), t.reshape(n, nc, -1)
            if prob.nominal:
                c, c_nom = c[:, :-1], c[:, -1]
                t, t_nom = t[:, :-1], t[:, -1]
            if prob.over == "worst":
                # NaN (not computable) counts as the worst
                pick = np.argmax(np.where(np.isnan(c), np.inf, c), axis=1)
                pc = c[np.arange(n), pick]
                pt = t[np.arange(n), pick]
            else:
                pc = c.mean(axis=1)
                with np.errstate(all="ignore"):
                    pt = t.mean(axis=1)
            if prob.nominal:
                pc = pc + c_nom
            per.append(pc)
            cols.append(pc)
            cols.extend(pt.T)
            if prob.nominal:
                cols.extend(t_nom.T)
        per = np.array(per)
        total = per.sum(axis=0) if prob.aggregate == "sum" else per.max(axis=0)
        return np.column_stack([total] + cols)

    def __call__(self, X: np.ndarray) -> np.ndarray:
        """The costs of candidates ``X`` (n, params) as one batch; each joins the history."""
        X = np.atleast_2d(np.asarray(X, dtype=float))
        keys = [Cache.key(x) for x in X]
        new = [k for k in dict.fromkeys(keys) if k not in self.cache.values]
        if self.max_evals is not None and len(self.history) + X.shape[0] > self.max_evals:
            raise StopSearch
        if new:
            rows = [X[keys.index(k)] for k in new]
            vals = self.compute(np.array(rows))
            self.cache.add([(k, [float(v) for v in row]) for k, row in zip(new, vals)])
            self.computed += len(new)
        self.cached += X.shape[0] - len(new)
        out = np.empty((X.shape[0], 1 + len(self.cache.columns)))
        for i, k in enumerate(keys):
            out[i] = self.cache.values[k]
        for i, x in enumerate(X):
            self.history.append({"eval": len(self.history), "batch": self.batches,
                                 "phase": self.phase, "x": x.copy(), "values": out[i].copy()})
        self.batches += 1
        if self.on_batch is not None:
            self.on_batch(self)
        return out[:, 0]

    def best(self) -> dict | None:
        finite = [h for h in self.history if np.isfinite(h["values"][0])]
        return min(finite, key=lambda h: h["values"][0]) if finite else None


def _penalised(c: np.ndarray) -> np.ndarray:
    return np.where(np.isfinite(c), c, PENALTY)


# ---------------------------------------------------------------- the search
@dataclass
class OptimizeResult:
    """A finished (or stopped) optimisation."""
    problem: Problem
    history: list[dict]
    best: dict | None
    status: str
    de: dict
    polish: dict
    scheduler: str
    computed: int
    cached: int
    batches: int
    elapsed: float
    settings: dict
    paths: dict = field(default_factory=dict)

    @property
    def best_params(self) -> dict[str, float]:
        if self.best is None:
            return {}
        return {p.target: float(v) for p, v in zip(self.problem.params, self.best["x"])}


def _x0(prob: Problem) -> np.ndarray | None:
    """The first diagram's current values, in the unit cube, if all are within the bounds."""
    df = prob.scenarios[0].df
    u = []
    for p in prob.params:
        v = _current_value(df, p.block, p.param)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or \
                not p.low <= float(v) <= p.high:
            return None
        u.append(float(p.to_unit(float(v))))
    return np.clip(np.array(u), 0.0, 1.0)


def optimize(prob: Problem, out: str | Path, seed: int = 0, popsize: int = 15,
             maxiter: int = 50, tol: float = 0.01, polish: bool = True, polish_iter: int = 20,
             fd_step: float = 1e-4, scheduler: str = "auto", workers: int | None = None,
             restart: bool = False, max_evals: int | None = None,
             progress: Callable | None = None, on_batch: Callable | None = None,
             plot: bool = True, runner: Callable | None = None) -> OptimizeResult:
    """Minimise ``prob``'s cost and write the results into ``out`` (see the module docstring).

    ``popsize``, ``maxiter``, ``tol`` and ``seed`` go to
    :func:`scipy.optimize.differential_evolution`; ``polish_iter`` bounds the
    L-BFGS-B iterations, whose gradient is a central difference of step
    ``fd_step`` in the unit cube. ``max_evals`` stops the search (status
    ``stopped``) before an evaluation beyond that many; ``on_batch(evaluator)``
    is called after every batch. ``progress(fraction, note)`` gets the
    fraction of the generation budget done and the best cost so far.
    """
    from scipy.optimize import differential_evolution
    out = Path(out)
    for name, v, lo in (("popsize", popsize, 1), ("maxiter", maxiter, 0),
                        ("polish-iter", polish_iter, 0)):
        if isinstance(v, bool) or int(v) != v or v < lo:
            raise UserError(f"--{name} must be a whole number >= {lo}, got {v}")
    if not tol >= 0:
        raise UserError(f"--tol must be >= 0, got {tol}")
    n = len(prob.params)
    pop = max(5, popsize * n)  # scipy's population size
    if max_evals is not None and max_evals < pop:
        raise UserError(f"--max-evals must be at least the first population ({pop} "
                        f"candidates: --popsize {popsize} x {n} parameters, at least 5), "
                        f"got {max_evals}")
    resolve_scheduler(scheduler, 1)
    started = time.monotonic()
    lanes = pop * prob.lanes_per_candidate
    chunks = sum(math.ceil(lanes / prob.chunk) for _ in prob.scenarios)
    steps = sum(round(s.df.simulation["t_end"] / s.df.simulation["dt"]) + 1
                for s in prob.scenarios)
    sched = resolve_scheduler(scheduler, chunks, lanes * steps)  # work of one generation
    from ..core.io.resultset import ResultSet
    from .optimize_report import FILES
    # the folder is locked and checked before any evaluation; the cache lives in it
    with ResultSet(out, FILES["json"], expected_bytes=2_000_000, probe_target=True) as rs:
        cache = Cache(out / CACHE, prob.fingerprint(), prob.columns(), restart)
        settings = {"seed": int(seed), "popsize": int(popsize), "maxiter": int(maxiter),
                    "tol": float(tol), "polish": bool(polish), "polish_iter": int(polish_iter),
                    "fd_step": float(fd_step), "max_evals": max_evals, "penalty": PENALTY,
                    "strategy": "best1bin", "init": "latinhypercube", "population": pop}
        total_batches = maxiter + 1 + (polish_iter if polish else 0)

        def report(ev):
            if progress is not None:
                b = ev.best()
                progress(min(1.0, ev.batches / total_batches),
                         f"best {b['values'][0]:.6g}" if b else "")
            if on_batch is not None:
                on_batch(ev)

        to_x = (lambda U: np.column_stack([p.to_value(U[:, j]) for j, p in enumerate(prob.params)]))
        status, de_info, polish_info = "converged", {}, {}
        client_cm = dask_client(sched, workers, chunks) if sched != "none" else \
            contextlib.nullcontext(None)
        with client_cm as client:
            ev = Evaluator(prob, cache, sched, client, workers, report, max_evals, runner)
            first = {"done": False}

            def f_de(U):  # U: (params, population)
                c = ev(to_x(np.asarray(U).T))
                if not first["done"]:
                    first["done"] = True
                    try:
                        _check_first(ev, prob)
                    except UserError:
                        if cache.created:  # evaluations of a cost that means nothing
                            cache.path.unlink()
                        raise
                return _penalised(c)

            # scipy >= 1.15 takes rng=, older versions the same Generator as seed=
            import inspect
            key = "rng" if "rng" in inspect.signature(differential_evolution).parameters else "seed"
            try:
                res = differential_evolution(
                    f_de, [(0.0, 1.0)] * n, popsize=popsize, maxiter=maxiter, tol=tol,
                    polish=False, init="latinhypercube", updating="deferred", vectorized=True,
                    x0=_x0(prob), **{key: np.random.default_rng(int(seed))})
                de_info = {"message": str(res.message), "success": bool(res.success),
                           "generations": int(res.nit), "evaluations": int(res.nfev)}
                status = "converged" if res.success else "maxiter"
                if polish and polish_iter > 0:
                    ev.phase = "polish"
                    polish_info = _polish(ev, prob, to_x, polish_iter, fd_step)
            except StopSearch:
                status = "stopped"
        best = ev.best()
        if best is None:  # the first population's check stops this before: no result then
            raise UserError("no candidate had a finite cost; nothing is written")
        result = OptimizeResult(prob, ev.history, best, status, de_info, polish_info, sched,
                                ev.computed, ev.cached, ev.batches, time.monotonic() - started,
                                settings)
        from .optimize_report import write_outputs
        result.paths = write_outputs(result, rs, plot)
    return result


def _check_first(ev: Evaluator, prob: Problem) -> None:
    """A cost that is NaN or inf for every candidate of the first population is a user
    error: the search has nothing to compare (and no result is written)."""
    vals = np.array([h["values"] for h in ev.history])
    cost = vals[:, 0]
    if np.isfinite(cost).any():
        return
    cols = prob.columns()
    terms = [j for j, c in enumerate(cols) if not c.endswith(":cost")]
    nan_terms = [cols[j] for j in terms if np.isnan(vals[:, 1 + j]).all()]
    texts = shorten(" / ".join(dict.fromkeys(s.cost.text for s in prob.scenarios)))
    what = f"--cost '{texts}' is {{}} for every candidate of the first population"
    if np.isnan(cost).all():
        hint = (f"; NaN for every candidate: {', '.join(nan_terms)}" if nan_terms else "")
        raise UserError(what.format("NaN") + f"{hint} (an overshoot or settling time of a "
                        "reference that does not step? a log or sqrt of a negative number?)")
    if len(nan_terms) == len(terms):  # a diverged run's terms are NaN, its cost inf
        raise UserError(what.format("inf") + ": every run diverged (a NaN or inf in a "
                        "signal); narrow the --param ranges, or run the diagram with "
                        "divesim run to see where it diverges")
    raise UserError(what.format("NaN or inf" if np.isnan(cost).any() else "inf") +
                    " (a division by zero? inf in the cost? a metric that overflows?)")


def _polish(ev: Evaluator, prob: Problem, to_x, maxiter: int, h: float) -> dict:
    """L-BFGS-B from the best point so far; value and central-difference gradient in one batch."""
    from scipy.optimize import minimize
    best = ev.best()
    if best is None:
        return {"message": "no finite cost to polish from", "success": False}
    u0 = np.clip(np.array([p.to_unit(v) for p, v in zip(prob.params, best["x"])]), 0.0, 1.0)
    n = u0.size

    def fg(u):
        u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
        up = np.clip(u + h * np.eye(n), 0.0, 1.0)
        dn = np.clip(u - h * np.eye(n), 0.0, 1.0)
        c = ev(to_x(np.vstack([u[None], up, dn])))
        f0, cp, cm = c[0], c[1:n + 1], c[n + 1:]
        if not np.isfinite(f0):
            return PENALTY, np.zeros(n)
        span = up.diagonal() - dn.diagonal()
        g = np.where(np.isfinite(cp) & np.isfinite(cm), (cp - cm) / span, 0.0)
        return float(f0), g

    res = minimize(fg, u0, jac=True, method="L-BFGS-B", bounds=[(0.0, 1.0)] * n,
                   options={"maxiter": maxiter})
    return {"message": str(res.message), "success": bool(res.success),
            "iterations": int(res.nit), "evaluations": int(res.nfev)}


__all__ = ["Tuned", "Problem", "Scenario", "OptimizeResult", "parse_param", "parse_corner",
           "parse_define", "problem", "optimize", "run_task", "Evaluator", "Cache",
           "PENALTY", "OVER", "AGGREGATE"]
