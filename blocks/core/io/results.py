"""Result files: CSV, NPZ and a metadata JSON, written as a set.

A run's files are written through a :class:`~blocks.core.io.resultset.ResultSet`
(locked, staged beside the output folder, swapped in as a unit, the JSON
holding every file's SHA-256). :func:`atomic_path` and :func:`write_bytes`
write a single file atomically (a temporary name, then a rename).
"""
from __future__ import annotations

import contextlib
import io
import json
import os
import platform
import sys
import tempfile
from pathlib import Path

import numpy as np

from ..util.interrupts import check_interrupted
from .resultset import ResultSet

__all__ = ["PACKAGES", "package_versions", "atomic_path", "write_bytes", "write_csv",
           "FAST_VALUES", "csv_text", "expected_size", "write_run", "write_result"]

PACKAGES = ("divesim", "numpy", "scipy", "control", "fmpy", "PyYAML", "matplotlib", "pyarrow")


def package_versions() -> dict[str, str]:
    """Python's and :data:`PACKAGES`' versions. Looking them up costs 30-70 ms, so they
    are kept in the user cache, keyed by the folders of ``sys.path`` and their
    modification times (installing or removing a package changes its folder's)."""
    from ..util import usercache
    stamps = []
    for entry in sys.path:
        try:
            stamps.append((entry, os.stat(entry or ".").st_mtime_ns))
        except OSError:
            stamps.append((entry, None))
    name = usercache.key(sys.executable, platform.python_version(), PACKAGES, stamps) + ".json"
    raw = usercache.read("versions", name)
    if raw is not None:
        try:
            out = json.loads(raw)
            if isinstance(out, dict) and set(out) == {"python", *PACKAGES}:
                return out
        except ValueError:
            pass
    from importlib import metadata
    out = {"python": platform.python_version()}
    for pkg in PACKAGES:
        try:
            out[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            out[pkg] = "not installed"
    usercache.write("versions", name, json.dumps(out).encode())
    return out


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(path: str | Path, mode: int = 0o666):
    """Yield a temporary path beside ``path``; rename it onto ``path`` on success.

    The one way divesim writes a single file (``draw -o``, ``linearize --json``,
    ``fmu build``, ``fmu export``, ...): the file is written as
    ``.NAME.XXXX.part`` in the same folder, flushed to disk, and
    ``os.replace``d onto ``path``, so a reader sees the old file or the new
    one, never half of one. On any failure (including an interrupt) the
    temporary file is removed and the previous ``path`` is left as it was.
    ``mode`` (less the umask) is the new file's permission bits.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, mode & ~_umask())  # mkstemp makes 0600; results are ordinary files
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)  # the data is on disk before the name points at it
        finally:
            os.close(fd)
        check_interrupted()  # an interrupt not yet raised: the old file stays
        os.replace(tmp, path)
    except BaseException as exc:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        if isinstance(exc, OSError) and exc.errno and exc.filename in (None, tmp):
            # name the file the user asked for, not the temporary one (now gone)
            raise OSError(exc.errno, exc.strerror or str(exc), str(path)) from None
        raise


def write_bytes(path: str | Path, data: bytes) -> None:
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)


# Above this many values (rows x columns) a CSV is formatted by pyarrow: its import
# (~40 ms) then costs less than it saves (pyarrow ~90-130 ns a value, % 360-490 ns; they
# cross near 100,000 values in a new process, docs/performance.md).
FAST_VALUES = 250_000


def write_csv(fh, t: np.ndarray, signals: dict[str, np.ndarray], rows: int = 50_000,
              fast: bool | None = None) -> None:
    """Write ``t`` and the signals as CSV to ``fh`` (text or binary), ``rows`` rows at a
    time (the text of a long run is never held in memory as a whole).

    Every value is written as text that reads back as the same double (NaN as
    ``nan``, infinities as ``inf``/``-inf``). Up to :data:`FAST_VALUES` values
    (``fast=None``) or with ``fast=False`` that text is ``%.17g``, as
    ``numpy.savetxt(fmt="%.17g")`` writes it, a chunk formatted by one ``%`` of a
    row pattern; above (or with ``fast=True``) it is the shortest text that reads
    back as the same double, as pyarrow's CSV writer formats it (5x faster; the
    ``%.17g`` writer if pyarrow cannot be imported).
    """
    names = list(signals)
    binary = not isinstance(fh, io.TextIOBase)
    fh.write(_encoded(",".join(["t"] + names) + "\n", binary))
    if fast is None:
        fast = len(t) * (1 + len(names)) > FAST_VALUES
    chunks = _arrow_chunks if fast and _arrow() is not None else _percent_chunks
    for text in chunks(t, [signals[n] for n in names], rows):
        fh.write(text if binary else text.decode("ascii"))
        check_interrupted()


def _percent_chunks(t, cols: list, rows: int):
    row = (",".join(["%.17g"] * (1 + len(cols))) + "\n").encode()
    for a in range(0, len(t), rows):
        b = a + rows
        chunk = (np.column_stack([t[a:b]] + [c[a:b] for c in cols]) if cols
                 else np.asarray(t[a:b], dtype=float)[:, None])
        yield row * len(chunk) % tuple(chunk.astype(float).ravel().tolist())


def _arrow():
    """pyarrow and pyarrow.csv, imported on first use; None if not installed."""
    try:
        import pyarrow
        import pyarrow.csv
    except ImportError:
        return None
    return pyarrow


def _arrow_chunks(t, cols: list, rows: int):
    pa = _arrow()
    # from_buffers, not pa.array: pa.array imports pandas (0.25 s) to look for a Series
    options = pa.csv.WriteOptions(include_header=False, batch_size=rows)
    names = [str(i) for i in range(1 + len(cols))]
    for a in range(0, len(t), rows):
        b = a + rows
        arrays = []
        for c in [t] + cols:
            v = np.ascontiguousarray(c[a:b], dtype=np.float64)
            arrays.append(pa.Array.from_buffers(pa.float64(), len(v), [None, pa.py_buffer(v)]))
        sink = pa.BufferOutputStream()
        pa.csv.write_csv(pa.Table.from_arrays(arrays, names=names), sink, options)
        yield sink.getvalue().to_pybytes()


def _encoded(text: str, binary: bool):
    return text.encode("latin-1") if binary else text


def csv_text(t: np.ndarray, signals: dict[str, np.ndarray]) -> str:
    buf = io.StringIO()
    write_csv(buf, t, signals)
    return buf.getvalue()


def expected_size(samples: int, columns: int, png: bool = False) -> int:
    """A generous estimate of a run's result set in bytes (CSV + NPZ + PNG + JSON)."""
    return int(samples) * (int(columns) + 1) * (25 + 8) + (500_000 if png else 0) + 16_384


def write_run(rs: ResultSet, result, stem: str, meta: dict,
              extra: dict[str, bytes] | None = None, npz_written: bool = False,
              csv: bool = True) -> dict[str, Path]:
    """Write ``stem.csv``, ``stem.npz`` and extra files into ``rs`` and commit it.

    ``npz_written``: the run was streamed into ``rs.path(stem + ".npz")`` already.
    ``csv=False`` leaves the CSV out (the NPZ holds the same arrays, bit for bit;
    formatting text is most of the writing time of a long run).
    """
    keys = {"csv": f"{stem}.csv", "npz": f"{stem}.npz"} if csv else {"npz": f"{stem}.npz"}
    if csv:
        with rs.open(keys["csv"]) as fh:
            write_csv(fh, result.t, result.signals)
    if not npz_written:
        with rs.open(keys["npz"]) as fh:
            np.savez(fh, t=result.t, **result.signals)
    for name, data in (extra or {}).items():
        keys[name] = name
        rs.write_bytes(name, data)
    full = dict(meta)
    full.update({"solver": result.solver, "dt": result.dt, "seed": result.seed,
                 "versions": package_versions(), "files": keys,
                 "signals": list(result.signals), "samples": int(result.t.size)})
    final = rs.commit(full)
    paths = {k: final[name] for k, name in keys.items()}
    paths["json"] = final[rs.json_name]
    return paths


def write_result(result, out_dir: str | Path, stem: str, meta: dict,
                 extra: dict[str, bytes] | None = None) -> dict[str, Path]:
    """Write the result set ``stem.{csv,npz,json}`` (and extra files) into ``out_dir``
    as a unit (see :class:`~blocks.core.io.resultset.ResultSet`)."""
    with ResultSet(out_dir, f"{stem}.json") as rs:
        return write_run(rs, result, stem, meta, extra)
