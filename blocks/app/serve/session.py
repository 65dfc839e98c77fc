"""What the page of ``divesim serve`` shows, computed from the diagram file and the
changed parameters: the picture, the parameters, a run, the loop margins, a band.

Every function takes the diagram file and the changed parameters as ``--set``
overrides (``BLOCK.PARAM=VALUE``, ``params.NAME=VALUE``), checks them as the
command line's loader does (so a bad value is refused with the CLI's message) and
returns plain JSON-ready data. :func:`rerun` is the one function a parameter
change calls; it keeps one simulator and changes its parameters
(:meth:`Session.simulator`).
"""
from __future__ import annotations

import contextlib
import io
import json
import math
import tempfile
import threading
from pathlib import Path

import numpy as np

from ...core.errors import SimulationError, UserError

__all__ = ["Cancelled", "Session", "rerun", "save_text"]


class Cancelled(Exception):
    """A run given up because a newer change (or the user) asked for it."""


def _finite(values) -> list:
    """A list of floats for JSON, non-finite values as None."""
    a = np.asarray(values, dtype=float)
    return [float(v) if math.isfinite(v) else None for v in a.tolist()]


class Session:
    """One diagram file served: its path, backend, and the values it started from."""

    def __init__(self, path: str, base: list[str] | None = None, backend: str | None = None):
        self.path = str(path)
        self.base = list(base or [])
        self.backend = backend
        # linearize prints (redirect_stdout is process-wide): one at a time; runs need no lock
        self.lin_lock = threading.Lock()
        self.df = self.load([])       # a broken diagram stops ``serve`` before it listens
        # the kept simulator (see :meth:`simulator`): one run or change at a time
        self.run_lock = threading.Lock()
        self._live = None             # (df, simulator) kept between changes
        self.reloads = 0              # loads and simulators built by rerun (for the tests)

    def load(self, changes: list[str]):
        import blocks  # noqa: F401  (registers the block libraries)
        from ...core.load.loader import load
        df = load(self.path, self.base + list(changes))
        if self.backend:
            df.simulation["backend"] = self.backend
        return df

    def simulator(self, changes: list[str]):
        """``(df, simulator)`` for ``changes``; hold :attr:`run_lock` while using them.

        Changes of block parameters and named parameters (``BLOCK.PARAM=VALUE``,
        ``params.NAME=VALUE``): the simulator kept from the last call, given the
        values a load with the changes would give (:meth:`_rebuilt_from_data`; the
        compiled loop is kept when only floats change). Anything else
        (``simulation.KEY``, a value that changes a block's ports or states): the file
        loaded again with the changes and a new simulator.
        """
        from ...core.load.overrides import parse_override
        blocks, named = self.df.data.get("blocks") or {}, self.df.data.get("parameters") or {}
        for text in changes:
            parts, _ = parse_override(text)
            if len(parts) != 2 or not (
                    (parts[0] == "params" and parts[1] in named)
                    or (parts[0] in blocks and parts[0] in self.df.diagram.blocks
                        and parts[1] != "type")):
                return self._reload(changes)
        if self._live is None:
            self._reload([])
        if not hasattr(self._live[1], "set_parameters"):  # a variable-step run: no loop kept
            if not changes:
                return self._live
            from ..runner import simulator_for
            self.reloads += 1
            df = self.load(changes)
            return df, simulator_for(df)
        return self._rebuilt_from_data(changes)

    def _rebuilt_from_data(self, changes: list[str]):
        """The kept simulator given the block values a load with ``changes`` would give.

        The loaded data (subsystems read into it) with the changes applied as the
        loader applies them is built again, and every block parameter whose given
        value differs from the kept simulator's is set with ``set_parameters``; a
        named parameter is so evaluated by the loader's own code, with every
        expression and subsystem that uses it. An error is the loader's.
        """
        import copy
        from ...core.errors import DiagramError
        from ...core.load.loader import apply_overrides, build
        from ...core.model.vectors import resolve_widths
        from ...core.run.parameter_updates import StructureChange, same_value
        df, sim = self._live
        data, locs = copy.deepcopy(self.df.data), dict(self.df.locs)
        try:
            apply_overrides(data, list(changes), self.path, locs)
            target = build(data, locs, self.path)
            resolve_widths(target)
        except (UserError, DiagramError):
            self.load(changes)  # the loader's own message
            raise
        if list(target.blocks) != list(sim.diagram.blocks) or any(
                type(b) is not type(sim.diagram.blocks[n]) for n, b in target.blocks.items()):
            return self._reload(changes)
        values = {}
        for name, blk in target.blocks.items():
            have = sim.diagram.blocks[name].given_values
            for k in dict.fromkeys([*have, *blk.given_values]):
                if not same_value(have.get(k), blk.given_values.get(k)):
                    values[f"{name}.{k}"] = blk.given_values.get(k)
        try:
            sim.set_parameters(values)
        except StructureChange:
            return self._reload(changes)
        self._live = (df, sim)
        return df, sim

    def _reload(self, changes: list[str]):
        from ..runner import simulator_for
        self._live = None
        self.reloads += 1
        df = self.load(changes)
        sim = simulator_for(df)
        if not changes:
            self._live = (df, sim)
        return df, sim

    # ------------------------------------------------------------ the picture
    def info(self) -> dict:
        """The picture, the parameters, the plot panels and the loops of the diagram."""
        from ..draw_command import draw, svg
        from ..runner import panels_for
        df = self.df
        lay, boxes = draw(df.diagram)
        title = f"{df.name} ({Path(df.path).name})"
        names = df.diagram.signal_names()
        return {"name": df.name, "file": df.path, "svg": svg(lay, title, boxes),
                "boxes": {n.name: [n.x, n.y, n.w, n.h] for n in lay.nodes.values()},
                "blocks": block_params(df), "parameters": named_params(df),
                "panels": panels_for(df, names), "metrics": df.outputs.get("metrics", []),
                "points": opening_points(df), "backend": df.simulation.get("backend", "python"),
                "base": self.base}


def block_params(df) -> dict:
    """For each block of the file: its type and its parameters (value, kind, range, unit)."""
    raw = df.data.get("blocks") or {}
    out = {}
    for name, blk in df.diagram.blocks.items():
        top = name.split(".")[0]
        entry = {"type": blk.type_name, "editable": name in raw, "params": []}
        for key, spec in type(blk).params.items():
            value = blk.param_values.get(key, spec.default)
            item = {"name": key, "kind": spec.kind, "unit": spec.unit, "doc": spec.doc,
                    "min": spec.min, "max": spec.max, "choices": spec.choices}
            if spec.kind == "float" and isinstance(value, (int, float)) and math.isfinite(value):
                item["value"] = float(value)
                lo, hi = (spec.min, spec.max)
                span = abs(float(value)) * 0.5 or 1.0
                item["lo"] = float(lo) if lo is not None and math.isfinite(lo) else value - span
                item["hi"] = float(hi) if hi is not None and math.isfinite(hi) else value + span
            else:
                item["text"] = json.dumps(value, default=_plain)
            entry["params"].append(item)
        if name not in raw:
            entry["note"] = (f"inside subsystem '{top}': change it in the subsystem's file")
        out[name] = entry
    return out


def _plain(v):
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, tuple):
        return list(v)
    return str(v)


def named_params(df) -> list[dict]:
    """The diagram's named ``parameters:`` (a number gets a slider, the rest a field)."""
    out = []
    for name, value in (df.data.get("parameters") or {}).items():
        if isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value):
            span = abs(float(value)) * 0.5 or 1.0
            out.append({"name": name, "kind": "float", "value": float(value),
                        "lo": value - span, "hi": value + span})
        else:
            out.append({"name": name, "kind": "expr", "text": json.dumps(value, default=_plain)})
    return out


def opening_points(df) -> list[str]:
    """Where a loop of the diagram can be opened: the default (check's) point first,
    then the other inputs of the blocks in the loops."""
    from ...core.analysis import stability
    from ...core.analysis.loops import feedback_loops
    from ...core.analysis.surrogate import for_analysis
    try:
        diagram, _ = for_analysis(df.diagram)
        loops = feedback_loops(diagram)
    except (UserError, ValueError, ArithmeticError):
        return []
    if not loops:
        return []
    first = stability.opening_point(diagram, loops[0])
    others = [f"{w.dst[0]}.{w.dst[1]}" for w in diagram.wires
              if any(w.dst[0] in loop and w.src[0] in loop for loop in loops)]
    return list(dict.fromkeys([first] + sorted(others)))


def _ticker(progress, cancelled):
    """A run's progress report: tells ``progress(fraction)``; raises :class:`Cancelled`
    once ``cancelled()`` is True."""
    def tick(fraction):
        if cancelled is not None and cancelled():
            raise Cancelled()
        if progress is not None:
            progress(fraction)
    return tick


# ------------------------------------------------------------------ one run
def rerun(session: Session, changes: list[str], progress=None, cancelled=None) -> dict:
    """Run the diagram with ``changes`` (``--set`` overrides); the plotted signals and
    the metrics, or the error the CLI would print.

    ``progress(fraction)`` is told how far the run is; ``cancelled()`` returning True
    stops it (:class:`Cancelled` is raised).
    """
    from ...core.analysis.metric_table import compute_metrics, metric_units
    from ...core.io.plot import panel_signals
    from ...core.model.diagram import with_aliases
    from ..runner import panels_for
    tick = _ticker(progress, cancelled)
    with session.run_lock:  # an older run still going gives up at its next report
        tick(0.0)
        df, sim = session.simulator(changes)
        result = sim.run(seed=int(df.simulation["seed"]), progress=tick)
    signals = with_aliases(result.signals, df.diagram.aliases)
    panels = panels_for(df, list(signals))
    entries = df.outputs.get("metrics", [])
    metrics = compute_metrics(entries, result.t, signals)
    units = metric_units(entries, lambda name: _unit(df, name))
    plotted = {name: _finite(signals[name]) for p in panels for name, _ in panel_signals(p)}
    return {"t": _finite(result.t), "signals": plotted,
            "metrics": {k: (float(v) if v is not None and math.isfinite(v) else None)
                        for k, v in metrics.items()},
            "units": units, "changes": list(changes)}


def _unit(df, name: str) -> str:
    from ...batch.signals import signal_unit
    try:
        return signal_unit(df, name)
    except (KeyError, ValueError):
        return ""


# ------------------------------------------------------------ loop margins
def linearize(session: Session, changes: list[str], opening: str | None = None) -> dict:
    """``divesim linearize FILE --set ... [--open POINT]``, run as on the command line: its
    printed lines, its JSON (margins, L), and the Bode curve of L (with the sampling delay)."""
    from ...core.analysis import stability
    from ..linearize_command import cmd_linearize
    argv = [session.path] + [f"--set={c}" for c in session.base + list(changes)]
    if opening:
        argv += ["--input", opening]
    with tempfile.TemporaryDirectory(prefix="divesim-serve-") as tmp:
        out = Path(tmp) / "lin.json"
        text = io.StringIO()
        with session.lin_lock, contextlib.redirect_stdout(text):
            cmd_linearize(argv + ["--json", str(out)])
        data = json.loads(out.read_text())
    lg = data.get("loop_gain") or {}
    answer = {"text": text.getvalue(), "argv": argv, "open": lg.get("open"),
              "margins": {k: lg.get(k) for k in ("gain_margin_db", "phase_margin_deg",
                                                  "gain_crossover", "phase_crossover")
                          if k in lg}}
    if "A" in lg and "gain_margin_db" in lg:
        import control
        L0 = control.ss(np.array(lg["A"]), np.array(lg["B"]), np.array(lg["C"]),
                        np.array(lg["D"]))
        L = stability.with_delay(L0, float(lg.get("delay", 0.0)))
        w = _frequencies(L)
        resp = np.asarray(L(1j * w)).reshape(-1)
        answer["bode"] = {"w": _finite(w),
                          "mag_db": _finite(20 * np.log10(np.maximum(np.abs(resp), 1e-300))),
                          "phase_deg": _finite(np.degrees(np.unwrap(np.angle(resp))))}
    return answer


def _frequencies(sys_) -> np.ndarray:
    """From a decade below the slowest pole or zero to a decade above the fastest."""
    speeds = np.abs(np.concatenate([sys_.poles(), np.atleast_1d(sys_.zeros())]))
    speeds = speeds[speeds > 1e-9]
    lo = min(0.1 * speeds.min(), 1e-2) if speeds.size else 1e-2
    hi = max(10 * speeds.max(), 1e1) if speeds.size else 1e2
    return np.logspace(np.log10(lo), np.log10(hi), 600)


# ------------------------------------------------------------ a band of variants
def band(session: Session, changes: list[str], target: str, spread: float, samples: int,
         progress=None, cancelled=None) -> dict:
    """``samples`` variants with ``target`` drawn from normal(value, spread x |value|), as
    ``divesim sweep --sweep TARGET=normal(...) --samples N`` plans them, run as one batch:
    the mean, min and max of every plotted signal."""
    from ...batch.batch import batch_run
    from ...batch.variants import SweepSpec, make_plan, parse_arg
    from ...core.io.plot import panel_signals
    from ..runner import panels_for
    if not (math.isfinite(spread) and spread > 0):
        raise UserError(f"spread must be > 0 (a fraction of the value), got {spread:g}")
    if not 2 <= samples <= 500:
        raise UserError(f"samples must be between 2 and 500, got {samples}")
    df = session.load(changes)
    value = _current(df, target)
    sd = spread * abs(value) or spread
    spec = SweepSpec(axes=[parse_arg(f"{target}=normal({value!r},{sd!r})")], samples=samples)
    plan = make_plan(df, spec)
    names = [n for p in panels_for(df, df.diagram.signal_names()) for n, _ in panel_signals(p)]
    names = list(dict.fromkeys(names))
    tick = _ticker(progress, cancelled)
    res = batch_run(df.data, df.path, df.simulation, plan.values, plan.seeds,
                    [df.diagram.signal(n) for n in names], plan.base_seed, tick)
    bad = ~np.isnan(np.asarray(res.diverged, dtype=float))
    out = {}
    for n in names:
        y = np.broadcast_to(res[df.diagram.signal(n)], (plan.n, res.t.size))[~bad]
        if not y.size:
            continue
        out[n] = {"mean": _finite(y.mean(axis=0)), "min": _finite(y.min(axis=0)),
                  "max": _finite(y.max(axis=0))}
    return {"t": _finite(res.t), "bands": out, "target": target, "value": value, "sd": sd,
            "samples": samples, "diverged": int(bad.sum()),
            "values": _finite(plan.values[target]),
            "command": f"divesim sweep {session.path} --sweep '{target}=normal({value:g},"
                       f"{sd:g})' --samples {samples}"}


def _current(df, target: str) -> float:
    """The value of ``BLOCK.PARAM`` or ``params.NAME`` in the loaded diagram."""
    head, _, key = target.partition(".")
    if head == "params":
        from ...core.model.parameters import parameter_value
        raw = (df.data.get("parameters") or {}).get(key)
        if raw is None:
            raise UserError(f"sweep: no named parameter '{key}'")
        value = parameter_value(raw, {}, f"params.{key}")
    else:
        blk = df.diagram.blocks.get(head)
        if blk is None or key not in type(blk).params:
            raise UserError(f"sweep: no float parameter '{target}' (write BLOCK.PARAM)")
        value = blk.param_values.get(key)
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        raise UserError(f"sweep: '{target}' is not a number here ({value!r})")
    return float(value)


# ------------------------------------------------------------------- save
def save_text(session: Session, changes: list[str], file: str) -> tuple[str, str]:
    """The values changed from the diagram file (the ``serve`` command line's ``--set``
    and the page's changes) as a ``--set-file`` YAML to be written to ``file``, and the
    ``divesim run`` command that runs them; refused as the CLI refuses them."""
    import shlex
    import yaml
    from ...core.load.overrides import parse_override
    session.load(changes)
    blocks_, named, sim = {}, {}, {}
    for text in session.base + list(changes):
        parts, value = parse_override(text)
        if parts[0] == "params":
            named[parts[1]] = value
        elif parts[0] == "simulation":
            sim[".".join(parts[1:])] = value
        else:
            blocks_.setdefault(parts[0], {})[".".join(parts[1:])] = value
    data = {k: v for k, v in (("blocks", blocks_), ("parameters", named),
                              ("simulation", sim)) if v}
    if not data:
        raise UserError("nothing to save: no parameter was changed from the diagram file")
    body = ("# divesim serve: the changed parameters; divesim run FILE --set-file THIS\n"
            + yaml.safe_dump(data, sort_keys=False))
    argv = ["divesim", "run", session.path, "--set-file", file]
    if session.backend:
        argv += ["--backend", session.backend]
    return body, " ".join(shlex.quote(a) for a in argv)
