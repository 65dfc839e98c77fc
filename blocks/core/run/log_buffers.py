"""The log of a run: preallocated arrays filled chunk by chunk, in memory or on disk.

The generated loop appends one row ``(t, signal, ...)`` per logged step to a
list that the simulator hands over here after every chunk of steps and then
empties. A chunk is at most :func:`chunk_steps` steps, so the list never holds
more than about :data:`BUFFER_BYTES`; a run's memory is its logged arrays plus
that bounded buffer.

:class:`MemoryLog` keeps the arrays in memory (a single run: ``t`` and one
array of shape (samples,) per signal; a batch run: (lanes, samples)).
:class:`StreamLog` appends each chunk to one raw file per signal beside the
target and, when the run ends, writes them into an uncompressed NPZ (the file
``np.savez`` writes, readable by ``np.load``); the result's arrays are then
read-only memory maps of that NPZ (:func:`npz_memmap`).
"""
from __future__ import annotations

import contextlib
import itertools
import os
import shutil
import struct
import tempfile
import zipfile
from pathlib import Path

import numpy as np

__all__ = ["BUFFER_BYTES", "row_bytes", "chunk_steps", "columns", "MemoryLog", "StreamLog",
           "npz_memmap", "opened"]

#: Bytes the rows of one chunk may take before they are copied into the log arrays.
BUFFER_BYTES = 8 << 20


def row_bytes(n_signals: int, lanes: int | None) -> int:
    """Memory of one appended row: a tuple of floats, or of arrays of ``lanes`` values."""
    if lanes is None:
        return 56 + 8 * (n_signals + 1) + 24 * (n_signals + 1)
    return 56 + 8 * (n_signals + 1) + 24 + n_signals * (112 + 8 * lanes)


def chunk_steps(longest: int, n_signals: int, lanes: int | None, log_every: int) -> int:
    """Steps per chunk: at most ``longest``, and few enough that the rows of one chunk
    (one every ``log_every`` steps) fit in :data:`BUFFER_BYTES`."""
    rows = max(1, BUFFER_BYTES // row_bytes(n_signals, lanes))
    return max(1, min(longest, rows * log_every))


def columns(rows: list, n_signals: int, lanes: int | None):
    """``t`` of a chunk's rows, then each signal's block: (m,) or (lanes, m), one at a time
    (a batch block is a view of one reused buffer: copy it before taking the next)."""
    m = len(rows)
    if lanes is None:  # fromiter over the floats: the same values, 5x faster than np.array
        width = n_signals + 1
        data = np.fromiter(itertools.chain.from_iterable(rows), float, m * width).reshape(m, width)
        yield data[:, 0]
        for i in range(n_signals):
            yield data[:, i + 1]
        return
    yield np.array([r[0] for r in rows], dtype=float)
    buf = np.empty((m, lanes))
    for i in range(n_signals):
        for k, r in enumerate(rows):
            buf[k] = r[i + 1]  # a scalar or an array of variants
        yield buf.T


class MemoryLog:
    """``samples`` logged rows of ``names`` in preallocated arrays."""

    def __init__(self, names: list[str], samples: int, lanes: int | None):
        self.names, self.lanes, self.pos = list(names), lanes, 0
        self.finite = True  # no NaN or inf logged so far
        self.t = np.empty(samples)
        shape = (samples,) if lanes is None else (lanes, samples)
        self.signals = {n: np.empty(shape) for n in self.names}

    def add(self, rows: list) -> None:
        """Copy one chunk's rows in (the caller then empties ``rows``)."""
        if not rows:
            return
        a, b = self.pos, self.pos + len(rows)
        it = columns(rows, len(self.names), self.lanes)
        self.t[a:b] = next(it)
        for name, block in zip(self.names, it):
            self.signals[name][..., a:b] = block
            self.finite = self.finite and bool(np.isfinite(block).all())
        self.pos = b

    def finish(self) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """``t`` and the signals, cut to the rows written (all of them after a full run)."""
        n = self.pos
        if n == self.t.size:
            return self.t, self.signals
        return self.t[:n], {k: v[..., :n] for k, v in self.signals.items()}

    def close(self) -> None:
        pass


class StreamLog:
    """A log written to disk chunk by chunk and assembled into the NPZ ``path``.

    The raw chunk files live in a hidden folder beside ``path`` until
    :meth:`finish`, which writes the NPZ (members ``t.npy`` and
    ``NAME.npy``, as ``np.savez``) and removes them; :meth:`close` removes
    them in any case (a failed run leaves no raw files).
    """

    def __init__(self, names: list[str], samples: int, lanes: int | None, path: str | Path):
        self.names, self.lanes, self.samples, self.pos = list(names), lanes, samples, 0
        self.finite = True
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.dir = Path(tempfile.mkdtemp(prefix=f".{self.path.name}.parts-",
                                         dir=self.path.parent))
        self.files = [open(self.dir / f"{i}.raw", "wb") for i in range(len(self.names) + 1)]
        self.sizes: list[int] = []  # rows of each chunk

    def add(self, rows: list) -> None:
        if not rows:
            return
        it = columns(rows, len(self.names), self.lanes)
        self.files[0].write(np.ascontiguousarray(next(it)).tobytes())
        for fh, block in zip(self.files[1:], it):
            fh.write(np.ascontiguousarray(block).tobytes())  # (lanes, m) rows, in order
            self.finite = self.finite and bool(np.isfinite(block).all())
        self.sizes.append(len(rows))
        self.pos += len(rows)

    def add_arrays(self, t: np.ndarray, signals: dict[str, np.ndarray]) -> None:
        """Append whole arrays as one chunk (a log that was kept in memory)."""
        self.files[0].write(np.ascontiguousarray(t, dtype=float).tobytes())
        for fh, name in zip(self.files[1:], self.names):
            fh.write(np.ascontiguousarray(signals[name], dtype=float).tobytes())
            self.finite = self.finite and bool(np.isfinite(signals[name]).all())
        self.sizes.append(len(t))
        self.pos += len(t)

    def finish(self) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """Write the NPZ and return memory maps of its ``t`` and signals."""
        for fh in self.files:
            fh.close()
        tmp = self.dir / "out.npz"
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_STORED, allowZip64=True) as zf:
            self._member(zf, "t", 0, None)
            for i, name in enumerate(self.names):
                self._member(zf, name, i + 1, self.lanes)
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, self.path)
        self.close()
        arrays = npz_memmap(self.path)
        return arrays["t"], {n: arrays[n] for n in self.names}

    def _member(self, zf, name: str, i: int, lanes: int | None) -> None:
        n = self.pos
        shape = (n,) if lanes is None else (lanes, n)
        header = {"descr": np.lib.format.dtype_to_descr(np.dtype(float)),
                  "fortran_order": False, "shape": shape}
        raw = self.dir / f"{i}.raw"
        with zf.open(f"{name}.npy", "w", force_zip64=True) as out:
            np.lib.format.write_array_header_1_0(out, header)
            if lanes is None:
                with open(raw, "rb") as src:
                    shutil.copyfileobj(src, out, 1 << 20)
                return
            # chunk c holds a (lanes, m_c) block; write whole lanes, a band at a time
            band = max(1, BUFFER_BYTES // (8 * max(1, n)))
            with open(raw, "rb") as src:
                for l0 in range(0, lanes, band):
                    l1 = min(lanes, l0 + band)
                    parts, offset = [], 0
                    for m in self.sizes:
                        src.seek(offset + l0 * m * 8)
                        parts.append(np.fromfile(src, count=(l1 - l0) * m).reshape(l1 - l0, m))
                        offset += lanes * m * 8
                    out.write(np.concatenate(parts, axis=1).tobytes())

    def close(self) -> None:
        for fh in self.files:
            fh.close()
        shutil.rmtree(self.dir, ignore_errors=True)


def npz_memmap(path: str | Path) -> dict[str, np.ndarray]:
    """Read-only memory maps of the arrays of an uncompressed NPZ (as ``np.savez`` writes)."""
    out = {}
    with zipfile.ZipFile(path) as zf, open(path, "rb") as fh:
        for info in zf.infolist():
            if info.compress_type != zipfile.ZIP_STORED or not info.filename.endswith(".npy"):
                raise ValueError(f"{path}: {info.filename} is not a stored .npy member")
            fh.seek(info.header_offset)
            local = fh.read(30)
            name_len, extra_len = struct.unpack("<HH", local[26:30])
            fh.seek(info.header_offset + 30 + name_len + extra_len)
            version = np.lib.format.read_magic(fh)
            read = (np.lib.format.read_array_header_1_0 if version == (1, 0)
                    else np.lib.format.read_array_header_2_0)
            shape, fortran, dtype = read(fh)
            order = "F" if fortran else "C"
            key = info.filename[:-4]
            if int(np.prod(shape)) == 0:
                out[key] = np.zeros(shape, dtype=dtype, order=order)
            else:
                out[key] = np.memmap(path, dtype=dtype, mode="r", offset=fh.tell(),
                                     shape=shape, order=order).view(np.ndarray)
    return out


@contextlib.contextmanager
def opened(log):
    """Close ``log`` (remove a stream's raw files) however the run ends."""
    try:
        yield log
    finally:
        log.close()
