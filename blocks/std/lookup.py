"""Lookup tables: linear interpolation in 1-D and 2-D tables of breakpoints.

The tables are given in the diagram (``breakpoints``/``table``) or read from a
CSV file beside it (``file``, relative to the diagram's folder). Outside the
breakpoints a table is held at its edge (``extrapolation: clip``) or continued
along its edge segment (``linear``). Linearisation uses the slope of the
segment the input is in; on a breakpoint the slope is not defined there and
``kink`` names it.
"""
from __future__ import annotations

import csv
import math

import numpy as np

from ..core.errors import ParamError
from ..core.model.block import Block, Param, register

__all__ = ["Lookup1D", "Lookup2D"]

EXTRAPOLATION = ("clip", "linear")


def _strictly_increasing(block: Block, key: str, values, where: str = "") -> tuple:
    bp = tuple(float(v) for v in values)
    if len(bp) < 2:
        raise ParamError(f"block '{block.name}': {key}{where} needs at least 2 breakpoints, "
                         f"got {len(bp)}", key)
    for i in range(1, len(bp)):
        if not bp[i] > bp[i - 1]:
            raise ParamError(f"block '{block.name}': {key}{where} must be strictly increasing, "
                             f"but entry {i} ({bp[i]:g}) is not above entry {i - 1} "
                             f"({bp[i - 1]:g})", key)
    return bp


def _read_csv(block: Block, path: str) -> list[tuple[int, list[str]]]:
    """The rows of a CSV file as (line number, cells); blank and ``#`` lines skipped."""
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            rows = [(i, [c.strip() for c in row]) for i, row in enumerate(csv.reader(fh), 1)]
    except OSError as exc:
        raise ParamError(f"block '{block.name}': cannot read its table file {path}: "
                         f"{exc.strerror or exc} (a relative path is read from the "
                         "diagram's folder)", "file") from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise ParamError(f"block '{block.name}': its table file {path} is not a CSV "
                         f"text file ({exc})", "file") from None
    return [(i, r) for i, r in rows if any(r) and not r[0].startswith("#")]


def _cell(block: Block, path: str, line: int, col: int, text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise ParamError(f"block '{block.name}': {path} line {line}, column {col}: "
                         f"'{text[:40]}' is not a number", "file") from None
    if not math.isfinite(v):
        raise ParamError(f"block '{block.name}': {path} line {line}, column {col}: "
                         f"the value must be finite, got {text[:40]}", "file")
    return v


def _is_header(row: list[str]) -> bool:
    """A row of names: no cell is a number (a row with one is data, checked cell by cell)."""
    for c in row:
        try:
            float(c)
            return False
        except ValueError:
            continue
    return True


def _segment(bp: tuple, v: float, linear: bool) -> tuple[int, float, float]:
    """``(i, w, dw/dv)``: ``v`` lies at ``(1 - w) bp[i] + w bp[i + 1]`` (the value of
    a table is ``(1 - w) f[i] + w f[i + 1]``); ``w`` is held in [0, 1] unless ``linear``."""
    n = len(bp)
    i = int(np.clip(np.searchsorted(bp, v, side="right") - 1, 0, n - 2))
    h = bp[i + 1] - bp[i]
    w = (v - bp[i]) / h
    if not linear and (w < 0.0 or w > 1.0):
        return i, min(max(w, 0.0), 1.0), 0.0
    return i, w, 1.0 / h


def _interp(ops, v, xp, fp, slopes):
    """Linear interpolation of the table ``fp`` at ``v``; ``slopes`` (first and last
    segment) continue it beyond the breakpoints, or are None to hold its edges."""
    y = ops.interp(v, xp, fp)
    if slopes is not None:
        s0, s1 = slopes
        if s0 != 0.0:
            y = y + s0 * ops.minimum(v - xp[0], 0.0)
        if s1 != 0.0:
            y = y + s1 * ops.maximum(v - xp[-1], 0.0)
    return y


def _edge_slopes(bp, f) -> tuple[float, float]:
    return (f[1] - f[0]) / (bp[1] - bp[0]), (f[-1] - f[-2]) / (bp[-1] - bp[-2])


def _near(a: float, b: float) -> bool:
    return abs(a - b) <= 1e-9 * max(1.0, abs(b))


def _where_on(bp: tuple, v: float, linear: bool, port: str) -> str | None:
    """Why the slope of a table in ``v`` is not defined (on a breakpoint) or is 0
    (beyond the table, held), else None."""
    v = float(v)
    for j, b in enumerate(bp):
        if _near(v, b) and (0 < j < len(bp) - 1 or not linear):
            return (f"has input {port} = {v:.6g} on its breakpoint {j} ({b:g}): "
                    "the slope differs on the two sides")
    if not linear and (v < bp[0] or v > bp[-1]):
        side, edge = ("below the first", bp[0]) if v < bp[0] else ("above the last", bp[-1])
        return (f"has input {port} = {v:.6g} {side} breakpoint {edge:g}: the table is held "
                "there (extrapolation clip), its slope is 0")
    return None


class _Table(Block):
    """Shared parameter handling of the lookup blocks."""

    file_params = ("file",)

    def _tables(self, *tables) -> None:
        """Keep ``tables`` (tuples of floats) as tuples, for scalar runs, and as
        arrays, for batches and the C tracer (one array object per table: the
        tracer passes each to C once)."""
        self._as_array = {id(t): np.asarray(t, dtype=float) for t in tables}

    def _lists(self, *tables):
        """The tables as tuples for scalar runs, arrays otherwise (``ops.interp``)."""
        if self.ops.name == "scalar":
            return tables
        return tuple(self._as_array[id(t)] for t in tables)

    def _no_inline(self, keys) -> None:
        given = [k for k in keys if getattr(self, k) is not None]
        if given:
            raise ParamError(f"block '{self.name}': give either file or {' and '.join(keys)}, "
                             f"not both ({', '.join(given)} given with file '{self.file}')",
                             given[0])


@register
class Lookup1D(_Table):
    """y = table(u), linearly interpolated between breakpoints.

    ``breakpoints`` (strictly increasing) and ``table`` (one value per breakpoint)
    are given in the diagram or read from ``file``: a CSV file of two columns,
    breakpoint and value, one row per breakpoint (a first row of names and rows
    starting with ``#`` are skipped). Outside the breakpoints the table is held
    at its edge value (``extrapolation: clip``, as ``numpy.interp``) or continued
    along its first or last segment (``linear``).
    """
    type_name = "lookup_1d"
    ports_note = "input u, output y"
    params = {"breakpoints": Param(None, "input values, strictly increasing", kind="floats"),
              "table": Param(None, "output value at each breakpoint", kind="floats"),
              "file": Param("", "CSV file of breakpoint,value rows instead of breakpoints "
                            "and table (relative to the diagram)", kind="str"),
              "extrapolation": Param("clip", "beyond the breakpoints: clip (hold the edge "
                                     "value) or linear (continue the edge segment)",
                                     kind="str", choices=EXTRAPOLATION)}

    def setup(self):
        if self.file:
            self._no_inline(("breakpoints", "table"))
            bp, f = self._from_csv(self.file)
        else:
            for key in ("breakpoints", "table"):
                if getattr(self, key) is None:
                    raise ParamError(f"block '{self.name}': {key} is missing (give "
                                     "breakpoints and table, or a CSV file)", key)
            bp, f = self.breakpoints, tuple(float(v) for v in self.table)
        self.bp = _strictly_increasing(self, "breakpoints", bp)
        if len(f) != len(self.bp):
            raise ParamError(f"block '{self.name}': table has {len(f)} values but there are "
                             f"{len(self.bp)} breakpoints; give one value per breakpoint",
                             "table")
        self.fp = f
        self.linear = self.extrapolation == "linear"
        self.slopes = _edge_slopes(self.bp, f) if self.linear else None
        self._tables(self.bp, self.fp)
        self.declare_input("u")
        self.declare_output("y")

    def _from_csv(self, path: str):
        rows = _read_csv(self, path)
        if rows and _is_header(rows[0][1]):
            rows = rows[1:]  # a header
        bp, f = [], []
        for line, row in rows:
            if len(row) != 2:
                raise ParamError(f"block '{self.name}': {path} line {line}: expected 2 columns "
                                 f"(breakpoint, value), got {len(row)}", "file")
            bp.append(_cell(self, path, line, 1, row[0]))
            f.append(_cell(self, path, line, 2, row[1]))
        try:
            _strictly_increasing(self, "breakpoints", bp, f" (column 1 of {path})")
        except ParamError as exc:
            raise ParamError(exc.message, "file") from None
        return tuple(bp), tuple(f)

    def output(self, t, x, u):
        xp, fp = self._lists(self.bp, self.fp)
        return (_interp(self.ops, u[0], xp, fp, self.slopes),)

    def jacobian(self, t, x, u):
        i, _, dw = _segment(self.bp, float(u[0]), self.linear)
        slope = (self.fp[i + 1] - self.fp[i]) * dw
        return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.array([[slope]])

    def kink(self, t, x, u):
        """On a breakpoint (slope undefined) or beyond a clipped table (slope 0), else None."""
        return _where_on(self.bp, u[0], self.linear, "u")


@register
class Lookup2D(_Table):
    """y = table(u1, u2), bilinear interpolation in a table over two sets of breakpoints.

    ``table`` has one row per entry of ``breakpoints1`` (input u1) and one column
    per entry of ``breakpoints2`` (input u2). From ``file``: a CSV file whose first
    row holds ``breakpoints2`` (after one empty or name cell) and whose other rows
    each hold a breakpoint of u1 then that row of the table. Outside the
    breakpoints the table is held at its edges (``clip``) or continued along its
    edge cells (``linear``, as scipy's ``RegularGridInterpolator`` with
    ``fill_value=None``).
    """
    type_name = "lookup_2d"
    ports_note = "inputs u1 (rows), u2 (columns), output y"
    params = {"breakpoints1": Param(None, "values of input u1 (table rows), strictly "
                                    "increasing", kind="floats"),
              "breakpoints2": Param(None, "values of input u2 (table columns), strictly "
                                    "increasing", kind="floats"),
              "table": Param(None, "output values: one row per breakpoints1 entry, one "
                             "column per breakpoints2 entry", kind="matrix"),
              "file": Param("", "CSV file instead of breakpoints1, breakpoints2 and table: "
                            "first row breakpoints2, then rows of a breakpoints1 value and "
                            "the table row (relative to the diagram)", kind="str"),
              "extrapolation": Param("clip", "beyond the breakpoints: clip (hold the edge) "
                                     "or linear (continue the edge cells)", kind="str",
                                     choices=EXTRAPOLATION)}

    def setup(self):
        keys = ("breakpoints1", "breakpoints2", "table")
        if self.file:
            self._no_inline(keys)
            bp1, bp2, table = self._from_csv(self.file)
        else:
            for key in keys:
                if getattr(self, key) is None:
                    raise ParamError(f"block '{self.name}': {key} is missing (give "
                                     "breakpoints1, breakpoints2 and table, or a CSV file)", key)
            bp1, bp2, table = self.breakpoints1, self.breakpoints2, self.table
        self.bp1 = _strictly_increasing(self, "breakpoints1", bp1)
        self.bp2 = _strictly_increasing(self, "breakpoints2", bp2)
        shape = (len(table), len(table[0]) if table else 0)
        if shape != (len(self.bp1), len(self.bp2)):
            raise ParamError(f"block '{self.name}': table is {shape[0]}x{shape[1]} but the "
                             f"breakpoints make it {len(self.bp1)}x{len(self.bp2)} (one row "
                             "per breakpoints1 entry, one column per breakpoints2 entry)",
                             "table")
        self.grid = tuple(tuple(float(v) for v in r) for r in table)
        self.linear = self.extrapolation == "linear"
        n1 = len(self.bp1)
        # y = sum_i hat_i(u1) row_i(u2): hat_i interpolates the i-th unit vector
        self.hats = tuple(tuple(1.0 if j == i else 0.0 for j in range(n1)) for i in range(n1))
        self.hat_slopes = tuple(_edge_slopes(self.bp1, h) if self.linear else None
                                for h in self.hats)
        self.row_slopes = tuple(_edge_slopes(self.bp2, r) if self.linear else None
                                for r in self.grid)
        self._tables(self.bp1, self.bp2, *self.hats, *self.grid)
        self.declare_input("u1")
        self.declare_input("u2")
        self.declare_output("y")

    def _from_csv(self, path: str):
        rows = _read_csv(self, path)
        if len(rows) < 3:
            raise ParamError(f"block '{self.name}': {path} must have a first row of "
                             "breakpoints2 and at least 2 rows of the table, got "
                             f"{len(rows)} rows", "file")
        line, head = rows[0]
        bp2 = [_cell(self, path, line, j + 1, c) for j, c in enumerate(head) if j > 0]
        bp1, table = [], []
        for line, row in rows[1:]:
            if len(row) != len(head):
                raise ParamError(f"block '{self.name}': {path} line {line}: expected "
                                 f"{len(head)} columns (a breakpoints1 value and "
                                 f"{len(head) - 1} table values, as the first row), got "
                                 f"{len(row)}", "file")
            bp1.append(_cell(self, path, line, 1, row[0]))
            table.append(tuple(_cell(self, path, line, j + 1, c) for j, c in enumerate(row)
                               if j > 0))
        try:
            _strictly_increasing(self, "breakpoints1", bp1, f" (column 1 of {path})")
            _strictly_increasing(self, "breakpoints2", bp2, f" (row 1 of {path})")
        except ParamError as exc:
            raise ParamError(exc.message, "file") from None
        return tuple(bp1), tuple(bp2), tuple(table)

    def output(self, t, x, u):
        ops = self.ops
        bp1, bp2 = self._lists(self.bp1, self.bp2)
        y = 0.0
        for hat, hs, row, rs in zip(self.hats, self.hat_slopes, self.grid, self.row_slopes):
            h, r = self._lists(hat, row)
            y = y + _interp(ops, u[0], bp1, h, hs) * _interp(ops, u[1], bp2, r, rs)
        return (y,)

    def jacobian(self, t, x, u):
        i, w1, d1 = _segment(self.bp1, float(u[0]), self.linear)
        j, w2, d2 = _segment(self.bp2, float(u[1]), self.linear)
        T = np.asarray(self.grid)
        c = T[i:i + 2, j:j + 2]
        a = np.array([1.0 - w1, w1])
        b = np.array([1.0 - w2, w2])
        dy1 = float(np.array([-d1, d1]) @ c @ b)
        dy2 = float(a @ c @ np.array([-d2, d2]))
        return np.zeros((0, 0)), np.zeros((0, 2)), np.zeros((1, 0)), np.array([[dy1, dy2]])

    def kink(self, t, x, u):
        """An input on a breakpoint (slope undefined) or beyond a clipped table, else None."""
        return (_where_on(self.bp1, u[0], self.linear, "u1")
                or _where_on(self.bp2, u[1], self.linear, "u2"))
