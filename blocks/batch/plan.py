"""A sweep's plan: how its axes combine into variants, their seeds and their chunks
(see :mod:`blocks.batch.variants`).
"""
from __future__ import annotations

import hashlib
import json
import zlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..core.errors import UserError, did_you_mean
from ..core.model.parameters import PREFIX as PARAMS, check_target
from .axes import COMBINE, MAX_VARIANTS, Axis, parse_value, split_target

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
    raw = df.sections.get("sweep")
    spec = SweepSpec()
    if raw is None:
        return spec
    from ..core.errors import where as _where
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
        block, param = split_target(key, f"sweep.params.{key}", loc("params", key, "__key__"))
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
            verb = "sweep" if label == "sweep" else "vary"
            fix = (f"write its entries with a named parameter of parameters: and {verb} "
                   "params.NAME" if kind in ("floats", "matrix") and block.lane_lists
                   else "run one diagram per value with --set")
            raise UserError(f"{what}: '{axis.target}' is a {kind} parameter; only float "
                            f"parameters can {'be swept' if label == 'sweep' else 'vary'} "
                            f"({fix})", loc)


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
