"""Sweep specifications: which block parameters vary, and the variants they make.

A sweep is a list of :class:`Axis` (one swept ``BLOCK.PARAM``, or a named
parameter ``params.NAME`` of the diagram's ``parameters:``, each) plus how
the axes combine. Axes come from the diagram's ``sweep:`` section or from
``--sweep`` arguments, written in one syntax::

    plant.u0=1.2:1.8:7          grid: start:stop:count (np.linspace)
    plant.k_Mds=[0.8,1,1.2]     list
    plant.k_Mq=uniform(0.8,1.2) random draws (needs samples)
    plant.k_B=normal(1,0.1)     random draws (mean, standard deviation)

Numbers may be arithmetic (``-25*deg``, ``pi/6``). All random axes together
form one *sample axis* of ``samples`` points (each axis drawn independently
from its own seeded stream). ``combine: grid`` (default) takes the
Cartesian product of the list/grid axes and the sample axis, first axis
slowest; ``combine: zip`` pairs them element by element (equal lengths).
``samples`` without any random axis makes a sample axis of that many
replicas, which differ only in their seed (Monte Carlo over the noise).

Every variant ``i`` has its own simulation seed, :func:`variant_seed`
``(simulation.seed, i)``, a function of the base seed and ``i`` only, so a
variant's numbers do not depend on how many variants there are, nor on the
chunk it ran in, and ``divesim run --set simulation.seed=S`` reproduces it.
"""
from __future__ import annotations

import copy
import hashlib
import json
import re
import zlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..core.errors import DiagramError, Loc, UserError, did_you_mean
from ..core.expr import ExpressionError, evaluate
from ..core.workspace import PREFIX as PARAMS, check_target

KINDS = ("grid", "list", "uniform", "normal")
COMBINE = ("grid", "zip")
SYNTAX = ("write BLOCK.PARAM=START:STOP:COUNT, BLOCK.PARAM=[V1,V2,...], "
          "BLOCK.PARAM=uniform(LOW,HIGH) or BLOCK.PARAM=normal(MEAN,STD), "
          "e.g. plant.u0=1.2:1.8:7")
_RANDOM = re.compile(r"^(uniform|normal)\s*\((.*)\)$", re.S)
MAX_VARIANTS = 10_000_000


@dataclass(frozen=True)
class Axis:
    """One swept parameter: ``values`` for grid/list, ``args`` for random draws."""
    block: str
    param: str
    kind: str
    values: tuple[float, ...] = ()
    args: tuple[float, ...] = ()
    text: str = ""

    @property
    def target(self) -> str:
        return f"{self.block}.{self.param}"

    @property
    def random(self) -> bool:
        return self.kind in ("uniform", "normal")

    def describe(self) -> str:
        if self.kind == "grid":
            return f"{self.target}={self.values[0]:g}:{self.values[-1]:g}:{len(self.values)}"
        if self.kind == "list":
            return f"{self.target}=[{','.join(f'{v:g}' for v in self.values)}]"
        return f"{self.target}={self.kind}({self.args[0]:g},{self.args[1]:g})"


def _num(text: str, what: str, loc: Loc | None) -> float:
    if isinstance(text, bool):
        raise UserError(f"{what}: expected a number, got {text!r}", loc)
    if isinstance(text, (int, float)):
        return float(text)
    try:
        value = evaluate(str(text).strip())
    except ExpressionError as exc:
        raise UserError(f"{what}: {exc}", loc) from None
    if not np.isfinite(value):
        raise UserError(f"{what}: {text!r} is not a finite number", loc)
    return value


def _target(key: str, what: str, loc: Loc | None) -> tuple[str, str]:
    parts = key.strip().split(".")
    if len(parts) != 2 or not all(p.strip() for p in parts):
        raise UserError(f"{what}: '{key}' is not BLOCK.PARAM; {SYNTAX}", loc)
    return parts[0].strip(), parts[1].strip()


def _grid(start, stop, count, what, loc) -> tuple[float, ...]:
    a, b = _num(start, what, loc), _num(stop, what, loc)
    try:
        n = _num(count, what, loc)
    except UserError:
        n = float("nan")
    if not (n == int(n) if np.isfinite(n) else False) or n < 1:
        raise UserError(f"{what}: the count of START:STOP:COUNT must be a whole number >= 1, "
                        f"got {count!r}", loc)
    if n == 1 and a != b:
        raise UserError(f"{what}: a grid of 1 point needs START == STOP; "
                        "use a list [V] for one value", loc)
    return tuple(float(v) for v in np.linspace(a, b, int(n)))


def _distribution(kind: str, args: list, what: str, loc) -> tuple[float, ...]:
    if len(args) != 2:
        name = "uniform(LOW,HIGH)" if kind == "uniform" else "normal(MEAN,STD)"
        raise UserError(f"{what}: write {name} with two numbers", loc)
    a, b = (_num(v, what, loc) for v in args)
    if kind == "uniform" and not a < b:
        raise UserError(f"{what}: uniform(LOW,HIGH) needs LOW < HIGH, got {a:g}, {b:g}", loc)
    if kind == "normal" and not b > 0:
        raise UserError(f"{what}: normal(MEAN,STD) needs STD > 0, got {b:g}", loc)
    return (a, b)


def parse_value(block: str, param: str, value: Any, what: str, loc: Loc | None = None) -> Axis:
    """An :class:`Axis` from a value: a string in the sweep syntax, a list or a mapping."""
    if isinstance(value, dict):  # YAML {grid: [a, b, n]}, {values: [...]}, {uniform: [a, b]}
        if len(value) != 1 or next(iter(value)) not in ("grid", "values", "uniform", "normal"):
            raise UserError(f"{what}: a mapping must have one key: grid: [START, STOP, COUNT], "
                            "values: [...], uniform: [LOW, HIGH] or normal: [MEAN, STD]", loc)
        key, args = next(iter(value.items()))
        if not isinstance(args, list):
            raise UserError(f"{what}: '{key}' takes a list, e.g. {key}: [1, 2"
                            f"{', 3' if key == 'grid' else ''}]", loc)
        if key == "values":
            value = args
        elif key == "grid":
            if len(args) != 3:
                raise UserError(f"{what}: grid: [START, STOP, COUNT] takes three numbers", loc)
            return Axis(block, param, "grid", _grid(*args, what, loc), text=str(value))
        else:
            return Axis(block, param, key, args=_distribution(key, args, what, loc),
                        text=str(value))
    if isinstance(value, list):
        if not value:
            raise UserError(f"{what}: the list of values is empty", loc)
        return Axis(block, param, "list", tuple(_num(v, what, loc) for v in value),
                    text=str(value))
    if not isinstance(value, str) or isinstance(value, bool):
        hint = ("; a grid START:STOP:COUNT of whole numbers must be quoted in YAML "
                "('1:10:5' reads as the base-60 integer 4205)" if isinstance(value, int) else "")
        raise UserError(f"{what}: {value!r} is one value, not a sweep (use --set for one "
                        f"value); {SYNTAX}{hint}", loc)
    text = value.strip()
    m = _RANDOM.match(text)
    if m:
        kind = m.group(1)
        return Axis(block, param, kind, args=_distribution(kind, m.group(2).split(","), what, loc),
                    text=text)
    if text.startswith("[") and text.endswith("]"):
        items = [s for s in (p.strip() for p in text[1:-1].split(","))]
        if not items or items == [""] or "" in items:
            raise UserError(f"{what}: '{text}' is not a list of numbers like [0.8,1,1.2]", loc)
        return Axis(block, param, "list", tuple(_num(v, what, loc) for v in items), text=text)
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise UserError(f"{what}: '{text}' is not START:STOP:COUNT; {SYNTAX}", loc)
        return Axis(block, param, "grid", _grid(*parts, what, loc), text=text)
    raise UserError(f"{what}: '{text}' is not a sweep (use --set for one value); {SYNTAX}", loc)


def parse_arg(text: str) -> Axis:
    """An axis from one ``--sweep BLOCK.PARAM=SPEC`` argument."""
    key, eq, value = text.partition("=")
    what = f"--sweep '{text}'"
    if not eq or not value.strip():
        raise UserError(f"{what}: {SYNTAX}")
    block, param = _target(key, what, None)
    return parse_value(block, param, value.strip(), what)


# ---------------------------------------------------------------- the plan
@dataclass
class SweepSpec:
    """What to sweep, before it is checked against a diagram."""
    axes: list[Axis] = field(default_factory=list)
    combine: str = "grid"
    samples: int | None = None
    seed: int | None = None              # seed of the random draws (default simulation.seed)
    chunk: int | None = None
    metrics: dict = field(default_factory=dict)  # output/reference/control signal names
    locs: dict = field(default_factory=dict)     # target -> Loc (YAML axes)


def spec_from_file(df) -> SweepSpec:
    """The :class:`SweepSpec` of a diagram's ``sweep:`` section (empty if none)."""
    raw = df.sweep
    spec = SweepSpec()
    if raw is None:
        return spec
    from ..core.loader import _where
    file = df.path

    def loc(*path):
        return _where(df.locs, ("sweep",) + path, file)

    allowed = ("params", "combine", "samples", "seed", "chunk", "metrics")
    for key in raw:
        if key not in allowed:
            raise UserError(f"unknown key '{key}' in 'sweep'{did_you_mean(key, allowed)}; "
                            "swept parameters go under 'params'", loc(key, "__key__"))
    params = raw.get("params") or {}
    if not isinstance(params, dict):
        raise UserError("sweep.params must map BLOCK.PARAM to a sweep, e.g. "
                        "plant.u0: '1.2:1.8:7'", loc("params"))
    for key, value in params.items():
        block, param = _target(key, f"sweep.params.{key}", loc("params", key, "__key__"))
        axis = parse_value(block, param, value, f"sweep.params.{key}", loc("params", key))
        spec.axes.append(axis)
        spec.locs[axis.target] = loc("params", key)
    if "combine" in raw:
        spec.combine = raw["combine"]
        if spec.combine not in COMBINE:
            raise UserError(f"sweep.combine must be grid or zip, got {spec.combine!r}",
                            loc("combine"))
    for key in ("samples", "seed", "chunk"):
        if key in raw:
            v = raw[key]
            lo = 0 if key == "seed" else 1
            if isinstance(v, bool) or not isinstance(v, int) or v < lo:
                raise UserError(f"sweep.{key} must be a whole number >= {lo}, got {v!r}",
                                loc(key))
            setattr(spec, key, v)
    metrics = raw.get("metrics") or {}
    if not isinstance(metrics, dict) or set(metrics) - {"output", "reference", "control"}:
        raise UserError("sweep.metrics takes output, reference and control signals "
                        "(BLOCK.PORT), e.g. {output: plant.z, reference: ref.y, "
                        "control: stern.y}", loc("metrics"))
    spec.metrics = {k: str(v) for k, v in metrics.items()}
    return spec


@dataclass
class Plan:
    """The variants of a sweep: one value per variant for every swept parameter."""
    axes: list[Axis]
    combine: str
    samples: int | None
    values: dict[str, np.ndarray]   # target -> (N,) float array
    seeds: np.ndarray                # (N,) int64: the simulation seed of each variant
    base_seed: int
    draw_seed: int
    chunk: int

    @property
    def n(self) -> int:
        return int(self.seeds.size)

    def chunks(self) -> list[tuple[int, int]]:
        return [(a, min(a + self.chunk, self.n)) for a in range(0, self.n, self.chunk)]

    def fingerprint(self, diagram_sha: str, signals: list[str]) -> str:
        """A hash of everything that decides the results: parts from another plan never mix."""
        h = hashlib.sha256()
        h.update(json.dumps({"diagram": diagram_sha, "chunk": self.chunk, "signals": signals,
                             "targets": list(self.values)}).encode())
        for v in self.values.values():
            h.update(np.ascontiguousarray(v, dtype=float).tobytes())
        h.update(np.ascontiguousarray(self.seeds, dtype=np.int64).tobytes())
        return h.hexdigest()


def variant_seed(base: int, index: int) -> int:
    """The simulation seed of variant ``index``: a 63-bit integer from SeedSequence.

    ``SeedSequence(base, spawn_key=(index,))`` is ``SeedSequence(base).spawn(n)[index]``,
    the same whatever n is (how many variants there are).
    """
    state = np.random.SeedSequence(int(base), spawn_key=(int(index),)).generate_state(
        1, np.uint64)
    return int(state[0] >> np.uint64(1))


def variant_seeds(base: int, n: int) -> np.ndarray:
    return np.array([variant_seed(base, i) for i in range(n)], dtype=np.int64)


def _draw(axis: Axis, draw_seed: int, n: int) -> np.ndarray:
    """``n`` draws of a random axis from its own stream (seed and parameter name)."""
    ss = np.random.SeedSequence(int(draw_seed), spawn_key=(1, zlib.crc32(axis.target.encode())))
    rng = np.random.default_rng(ss)
    a, b = axis.args
    return rng.uniform(a, b, n) if axis.kind == "uniform" else rng.normal(a, b, n)


def check_axes(df, axes: list[Axis], locs: dict | None = None, label: str = "sweep") -> None:
    """Every axis must name a block of the diagram and one of its float parameters.

    ``label`` starts the messages (the option that named the axes, e.g. ``--param``).
    """
    blocks = df.diagram.blocks
    seen = set()
    for axis in axes:
        loc = (locs or {}).get(axis.target)
        what = f"{label} '{axis.target}'"
        if axis.target in seen:
            raise UserError(f"{what}: '{axis.target}' is "
                            f"{'swept' if label == 'sweep' else 'given'} twice", loc)
        seen.add(axis.target)
        if axis.block == PARAMS:
            parameters = df.data.get("parameters")
            check_target(parameters, axis.param, what, loc)
            if isinstance(parameters[axis.param], list):
                raise UserError(f"{what}: '{axis.param}' is a list parameter; only a number "
                                "can be swept", loc)
            continue
        if axis.block not in blocks:
            raise UserError(f"{what}: no block named '{axis.block}' in {df.path}"
                            f"{did_you_mean(axis.block, blocks)}", loc)
        block = blocks[axis.block]
        params = type(block).params
        if axis.param not in params:
            raise UserError(f"{what}: block '{axis.block}' ({block.type_name}) has no parameter "
                            f"'{axis.param}'{did_you_mean(axis.param, params)}", loc)
        kind = params[axis.param].kind
        if kind != "float":
            raise UserError(f"{what}: '{axis.target}' is a {kind} parameter; only float "
                            f"parameters can {'be swept' if label == 'sweep' else 'vary'} "
                            "(run one diagram per value with --set)", loc)


def make_plan(df, spec: SweepSpec, chunk: int | None = None) -> Plan:
    """The variants of ``spec`` on the diagram ``df`` (checked; values in variant order)."""
    axes = list(spec.axes)
    check_axes(df, axes, spec.locs)
    fixed = [a for a in axes if not a.random]
    rand = [a for a in axes if a.random]
    samples = spec.samples
    if rand and samples is None:
        if spec.combine == "zip" and fixed:
            samples = len(fixed[0].values)
        else:
            raise UserError(f"random draws ({', '.join(a.target for a in rand)}) need a number "
                            "of samples: --samples N (or sweep.samples)")
    if not axes and samples is None:
        raise UserError("nothing to sweep: give --sweep BLOCK.PARAM=SPEC, --samples N, or a "
                        "'sweep:' section in the diagram (docs/diagram-format.md, Sweeps)")
    base = int(df.simulation.get("seed", 0))
    draw_seed = base if spec.seed is None else int(spec.seed)
    # columns: one per fixed axis, and the sample axis (the random draws) at the place of
    # the first random axis (or last, for replicas without random axes)
    columns: list[tuple[str, Any]] = []
    sample_at = axes.index(rand[0]) if rand else len(axes)
    for i, a in enumerate(axes):
        if i == sample_at:
            columns.append(("sample", None))
        if not a.random:
            columns.append(("fixed", a))
    if samples is not None and sample_at == len(axes):
        columns.append(("sample", None))
    lengths = [len(a.values) if kind == "fixed" else samples for kind, a in columns]
    if spec.combine == "zip":
        if len(set(lengths)) > 1:
            desc = ", ".join(f"{a.target if a else 'samples'}: {n}"
                             for (k, a), n in zip(columns, lengths))
            raise UserError(f"combine zip needs axes of one length, got {desc}")
        n = lengths[0]
        index = [np.arange(n)] * len(columns)
    else:
        n = int(np.prod(lengths, dtype=np.int64))
        if n > MAX_VARIANTS:
            raise UserError(f"the sweep has {n} variants (more than {MAX_VARIANTS}); "
                            "use fewer points or combine zip")
        grids = np.meshgrid(*[np.arange(m) for m in lengths], indexing="ij")
        index = [g.reshape(-1) for g in grids]
    values: dict[str, np.ndarray] = {}
    draws = {a.target: _draw(a, draw_seed, samples) for a in rand}
    for (kind, a), idx in zip(columns, index):
        if kind == "fixed":
            values[a.target] = np.asarray(a.values, dtype=float)[idx]
        else:
            for r in rand:
                values[r.target] = draws[r.target][idx]
    values = {a.target: values[a.target] for a in axes}  # the user's order
    chunk = chunk or spec.chunk or default_chunk(n)
    if chunk < 1:
        raise UserError(f"--chunk must be >= 1, got {chunk}")
    return Plan(axes, spec.combine, samples, values, variant_seeds(base, n), base, draw_seed,
                int(chunk))


def default_chunk(n: int) -> int:
    """Variants per chunk: a function of the sweep size only (never of the machine),
    so that a sweep gives the same arrays wherever its chunks run."""
    return max(1, min(n, 500))


# ---------------------------------------------------------------- diagrams of a chunk
def chunk_data(data: dict, values: dict[str, np.ndarray]) -> dict:
    """A copy of a diagram's data with array values for the swept parameters."""
    out = dict(data)
    out["blocks"] = copy.deepcopy(data["blocks"])
    out["parameters"] = dict(data.get("parameters") or {})
    for target, v in values.items():
        block, param = target.split(".")
        section = out["parameters"] if block == PARAMS else out["blocks"][block]
        section[param] = np.asarray(v, dtype=float)
    return out


def build_chunk(data: dict, file: str, values: dict[str, np.ndarray]):
    """The :class:`Diagram` whose blocks hold one value per variant of a chunk."""
    from ..core.loader import build
    try:
        return build(chunk_data(data, values), {}, file)
    except UserError as exc:
        raise UserError(f"sweep: {exc.message}") from None
    except (TypeError, ValueError) as exc:
        names = ", ".join(values)
        raise UserError(f"sweep: a swept parameter ({names}) cannot vary between variants: "
                        f"{exc}") from None


def check_buildable(df, plan: Plan, log: list[str], label: str = "sweep") -> None:
    """Build and compile the diagram with two distinct variants of every swept parameter.

    Range errors of any variant are reported with the parameter; a float parameter
    that must be one number (e.g. a sample period) gives a clear error here,
    before anything runs.
    """
    from ..core.simulate import Simulator
    blocks = df.diagram.blocks
    if any(t.split(".")[0] == PARAMS for t in plan.values):
        # a named parameter flows into expressions: build every variant to check their ranges
        build_chunk(df.data, df.path, plan.values)
    for target, v in plan.values.items():
        block, param = target.split(".")
        if block == PARAMS:
            continue
        spec = type(blocks[block]).params[param]
        try:
            spec.coerce(v, f"parameter '{param}' of block '{block}'")
        except ValueError as exc:
            raise UserError(f"{label} '{target}': {exc}", None) from None
    if not plan.values:
        return
    # two lanes, the extremes of each parameter (equal values still make arrays of 2)
    pick = {t: v[[int(np.argmin(v)), int(np.argmax(v))]] for t, v in plan.values.items()}
    try:
        diagram = build_chunk(df.data, df.path, pick)
        sim = df.simulation
        Simulator(diagram, sim["dt"], sim["t_end"], sim["solver"], log, sim["log_every"],
                  lanes=2)
    except UserError as exc:
        if exc.message.startswith("sweep:"):
            if label == "sweep":
                raise
            raise UserError(label + exc.message[len("sweep"):], exc.loc) from None
        raise UserError(f"{label}: {exc.message}") from None
    except (TypeError, ValueError, DiagramError) as exc:
        what = "a swept parameter" if label == "sweep" else "a parameter"
        raise UserError(f"{label}: {what} ({', '.join(plan.values)}) cannot vary "
                        f"between variants (it must be one number, e.g. a sample period): "
                        f"{exc}") from None


__all__ = ["Axis", "SweepSpec", "Plan", "parse_arg", "parse_value", "spec_from_file",
           "make_plan", "variant_seed", "variant_seeds", "check_axes", "build_chunk",
           "check_buildable", "default_chunk", "KINDS", "COMBINE"]
