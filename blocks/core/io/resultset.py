"""A folder of results written as a unit: locked, written aside, swapped into place.

:class:`ResultSet` is the one writer of every command's results (``run``,
``compare``, ``sweep``, ``tune``, ``fmu build``). For an output folder
``OUT`` with parent ``P`` it

1. takes an exclusive OS lock, ``fcntl.flock`` on ``P/.OUT.lock`` (the
   holder's pid is written into it). A second writer fails at once with a
   message naming the folder and the pid. The kernel drops the lock of a
   process that dies, so a lock file left by a killed run is simply reused
   (and the next run cleans up that run's temporary folders);
2. refuses ``OUT`` or ``P`` if its owner's write bit is off (even as root),
   creates ``P/.OUT.new-*`` (a staging folder), writes a probe file into it
   and checks the free space, all before the caller simulates anything; any
   problem is an :class:`~blocks.core.errors.OutputError` (exit 2);
3. receives every file of the set in the staging folder (fsynced), then a
   metadata JSON recording the SHA-256 and size of every file of the set;
4. copies into the staging folder, as hard links, every entry of the old
   ``OUT`` that belongs to no set being replaced (other sets, a sweep's
   finished chunks, the user's own files), and swaps the staging folder into
   place with one ``renameat2(RENAME_EXCHANGE)``: at every instant the path
   ``OUT`` names either the complete old folder or the complete new one.
   Where the exchange is not supported (not Linux, some network file systems)
   the old folder is renamed to ``P/.OUT.old-*`` and the new one renamed into
   place: ``OUT`` is then missing for the moment between the two renames, and
   a crash in that moment leaves the old folder at ``.OUT.old-*``, put back
   by the next writer. SIGINT, SIGTERM and SIGHUP wait until the swap is done.

A failure (an exception, an interrupt) before the swap removes the staging
folder and leaves ``OUT`` as it was. A reader that opens several files of a
set at different times could still straddle a swap; ``divesim verify OUT``
(:func:`verify`) checks the files against the JSON's SHA-256s. The lock is
advisory and local: it does not protect against writers that are not
divesim, nor across machines on NFS.
"""
from __future__ import annotations

import contextlib
import ctypes
import errno
import fcntl
import hashlib
import json
import os
import shutil
import stat
import sys
import tempfile
import time
from pathlib import Path

from ..util.interrupts import check_interrupted, deferred_signals
from ..errors import OutputError

__all__ = ["SPACE_MARGIN", "OutputLock", "sha256_file", "inside", "ResultSet", "verify"]

#: Bytes kept free beyond the expected size of a set.
SPACE_MARGIN = 1 << 20


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _why(exc: OSError) -> str:
    return exc.strerror or str(exc)


# ---------------------------------------------------------------- the lock
def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class OutputLock:
    """An exclusive ``flock`` on ``P/.OUT.lock`` holding the owner's pid."""

    def __init__(self, target: Path, shown: str):
        self.path = target.parent / f".{target.name}.lock"
        self.shown = shown
        self.fd: int | None = None
        self.stale_pid: int | None = None  # the dead holder whose lock file we took over

    def acquire(self) -> None:
        while True:
            try:
                fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
            except OSError as exc:
                raise OutputError(f"cannot write into the output folder {self.shown}: "
                                  f"{_why(exc)} (creating {self.path.name} beside it)") from None
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                # the holder writes its pid just after it locks: give it a moment
                pid = None
                for _ in range(50):
                    pid = _read_pid(fd)
                    if pid:
                        break
                    time.sleep(0.01)
                os.close(fd)
                who = f"pid {pid}" if pid else "a process that is starting"
                raise OutputError(f"the output folder {self.shown} is being written by another "
                                  f"divesim run ({who}); wait for it to finish or choose "
                                  "another --out") from None
            # The previous holder unlinks the file before unlocking: if we locked
            # an unlinked file, try again with the current one.
            try:
                same = os.stat(self.path).st_ino == os.fstat(fd).st_ino
            except FileNotFoundError:
                same = False
            if same:
                break
            os.close(fd)
        old = _read_pid(fd)
        if old and old != os.getpid() and not _pid_alive(old):
            self.stale_pid = old
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        self.fd = fd

    def release(self) -> None:
        if self.fd is None:
            return
        with contextlib.suppress(OSError):
            os.unlink(self.path)
        os.close(self.fd)
        self.fd = None


def _read_pid(fd: int) -> int | None:
    try:
        text = os.pread(fd, 32, 0).decode("ascii", "replace").strip()
        return int(text) if text else None
    except (OSError, ValueError):
        return None


# ---------------------------------------------------------------- the swap
_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


def _exchange(a: Path, b: Path) -> bool:
    """Atomically exchange two paths; False where the system cannot."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    if fn(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.EINVAL, errno.ENOSYS, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(err, os.strerror(err), str(b))


def _fsync_dir(path: Path) -> None:
    with contextlib.suppress(OSError):
        fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def _link_or_copy(src: str, dst: str) -> None:
    try:
        os.link(src, dst, follow_symlinks=False)
    except OSError:
        shutil.copy2(src, dst, follow_symlinks=False)


def _remove(folder: Path) -> None:
    """Remove our folder tree, also where its folders are read-only (kept from an old set)."""
    with contextlib.suppress(OSError):
        for root, _, _ in os.walk(folder):
            os.chmod(root, stat.S_IRWXU)
    shutil.rmtree(folder, ignore_errors=True)


def _old_set_files(folder: Path, json_name: str) -> set[str]:
    """Names of the files of the set described by ``folder/json_name`` (if any)."""
    try:
        meta = json.loads((folder / json_name).read_text())
    except (OSError, ValueError):
        return set()
    names: set[str] = set()
    if isinstance(meta, dict):
        if isinstance(meta.get("manifest"), dict):
            names.update(meta["manifest"])
        files = meta.get("files")
        if isinstance(files, dict):
            names.update(v for v in files.values() if isinstance(v, str))
        elif isinstance(files, list):
            names.update(v for v in files if isinstance(v, str))
    return {n for n in names if "/" not in n}


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def inside(folder: Path) -> bool:
    """True if the current directory is ``folder`` or below it."""
    try:
        return Path.cwd().resolve().is_relative_to(folder)
    except OSError:
        return False


# ---------------------------------------------------------------- the writer
class ResultSet:
    """The files of one command's results in folder ``out``, written as a unit.

    Parameters
    ----------
    out : the output folder (created with its parents, empty, if missing).
    json_name : the metadata file of the set, e.g. ``"run.json"``.
    expected_bytes : the expected size of the set, checked against the free space.
    probe_target : also check that ``out`` itself can be written now (a sweep
        keeps its finished chunks there while it runs).

    Examples
    --------
    >>> with ResultSet("results/x", "x.json", expected_bytes=10_000) as rs:
    ...     data = simulate()                      # the folder was checked first
    ...     rs.write_bytes("x.csv", data)
    ...     rs.commit({"diagram": "x.yaml"})       # JSON, then the swap
    """

    def __init__(self, out: str | Path, json_name: str, expected_bytes: int = 0,
                 probe_target: bool = False):
        self.shown = str(out)
        self.json_name = json_name
        self.expected_bytes = int(expected_bytes)
        self.probe_target = probe_target
        self.target = Path(os.path.realpath(out))
        self.staging: Path | None = None
        self.committed = False
        self.created = False
        self.lock = OutputLock(self.target, self.shown)

    # ------------------------------------------------------------ opening
    def __enter__(self) -> "ResultSet":
        t = self.target
        if t.exists() and not t.is_dir():
            what = "a file" if t.is_file() else "not a folder"
            raise OutputError(f"--out {self.shown} is {what}; name a folder "
                              "(it is created if missing)")
        self._refuse_protected()
        if t.parent == t or inside(t):
            raise OutputError(f"--out {self.shown} is this folder or one above it; results "
                              "replace their folder as a unit, so name a folder of their own "
                              "(e.g. results/NAME)")
        try:
            t.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OutputError(f"cannot create the output folder {self.shown}: "
                              f"{_why(exc)}") from None
        try:
            with deferred_signals():  # an interrupt never leaves a lock file behind
                self.lock.acquire()
        except BaseException:
            self.lock.release()
            raise
        try:
            if self.lock.stale_pid:
                print(f"note: {self.shown}: took over the lock of pid {self.lock.stale_pid}, "
                      "which is no longer running", file=sys.stderr)
            self._recover()
            self.created = not t.exists()
            t.mkdir(exist_ok=True)
            self.staging = Path(tempfile.mkdtemp(prefix=f".{t.name}.new-", dir=t.parent))
            os.chmod(self.staging, 0o777 & ~_umask())  # mkdtemp makes 0700
            self._probe(self.staging)
            if self.probe_target:
                self._probe(t)
            self._check_space()
        except OSError as exc:
            self._abandon()
            raise OutputError(f"cannot write into the output folder {self.shown}: "
                              f"{_why(exc)}") from None
        except BaseException:
            self._abandon()
            raise
        return self

    def _refuse_protected(self) -> None:
        """Refuse ``OUT``, or the folder its lock and staging go into, if its owner may not
        write there (root could, but a write-protected folder is not meant to change)."""
        above = self.target.parent
        while not os.path.lexists(above) and above.parent != above:
            above = above.parent  # the folder the missing parents are created in
        for folder in (self.target, above):
            try:
                mode = os.stat(folder).st_mode
            except OSError:
                continue  # missing (created later) or unreadable: the probe reports it
            if not mode & stat.S_IWUSR:
                where = "is" if folder == self.target else f"is in {folder}, which is"
                raise OutputError(f"the output folder {self.shown} {where} write-protected "
                                  f"(mode {stat.S_IMODE(mode):o}: its owner may not write); "
                                  f"make it writable (chmod u+w {folder}) or choose another "
                                  "--out")

    def _probe(self, folder: Path) -> None:
        probe = folder / f".probe-{os.getpid()}"
        try:
            with open(probe, "wb") as fh:
                fh.write(b"divesim probe\n")
                fh.flush()
                os.fsync(fh.fileno())
        finally:
            with contextlib.suppress(OSError):
                probe.unlink()

    def _check_space(self) -> None:
        if self.expected_bytes <= 0:
            return
        free = shutil.disk_usage(self.target.parent).free
        if free < self.expected_bytes + SPACE_MARGIN:
            raise OutputError(f"the output folder {self.shown} has {free / 1e6:.2f} MB free; "
                              f"the results need about {self.expected_bytes / 1e6:.2f} MB "
                              f"(+{SPACE_MARGIN / 1e6:.1f} MB margin): free some space or "
                              "choose another --out")

    def _siblings(self, kind: str) -> list[Path]:
        prefix = f".{self.target.name}.{kind}-"
        with contextlib.suppress(OSError):
            return sorted(self.target.parent / n for n in os.listdir(self.target.parent)
                          if n.startswith(prefix))
        return []

    def _recover(self) -> None:
        """Under the lock: put back an old folder a crashed swap left aside; clean up."""
        olds = self._siblings("old")
        if olds and not os.path.lexists(self.target):
            os.rename(olds.pop(), self.target)
        for p in olds + [p for p in self._siblings("new") if p != self.staging]:
            _remove(p)

    # ------------------------------------------------------------ writing
    def path(self, name: str) -> Path:
        """Where file ``name`` of the set is staged (write it, then it is committed)."""
        if not name or "/" in name or name in (".", "..") or name.startswith("."):
            raise ValueError(f"bad result file name {name!r}")
        if self.staging is None:
            raise RuntimeError("ResultSet used outside its with-block")
        return self.staging / name

    @contextlib.contextmanager
    def open(self, name: str):
        """A binary file handle for ``name``; write errors name the output folder."""
        try:
            with open(self.path(name), "wb") as fh:
                yield fh
                fh.flush()
                os.fsync(fh.fileno())
        except OSError as exc:
            raise OutputError(f"cannot write {name} into the output folder {self.shown}: "
                              f"{_why(exc)}; the previous results there are kept") from None

    def write_bytes(self, name: str, data: bytes) -> Path:
        with self.open(name) as fh:
            fh.write(data)
        return Path(self.shown) / name

    def commit(self, meta: dict) -> dict[str, Path]:
        """Write the JSON (with every file's SHA-256 and size) and swap the set in.

        Returns the final path of every file of the set, the JSON last.
        """
        staging = self.staging
        names = sorted(n for n in os.listdir(staging) if n != self.json_name)
        manifest = {n: {"sha256": sha256_file(staging / n), "size": (staging / n).stat().st_size}
                    for n in names}
        full = dict(meta)
        full["manifest"] = manifest
        self.write_bytes(self.json_name, (json.dumps(full, indent=2, default=str)
                                          + "\n").encode())
        try:
            self._carry_over(names)
            _fsync_dir(staging)
            check_interrupted()  # an interrupt some library swallowed: no swap
            with deferred_signals():  # an interrupt waits for the swap to finish
                self._swap()
                self.committed = True
        except OSError as exc:
            raise OutputError(f"cannot move the results into the output folder {self.shown}: "
                              f"{_why(exc)}; the previous results there are kept") from None
        _fsync_dir(self.target.parent)
        return {n: Path(self.shown) / n for n in names + [self.json_name]}

    def _carry_over(self, names: list[str]) -> None:
        """Hard-link the old folder's entries that no replaced set owns into the staging."""
        if not self.target.is_dir():
            return
        drop = set(names) | {self.json_name} | _old_set_files(self.target, self.json_name)
        for entry in os.scandir(self.target):
            if entry.name in drop or (entry.name.startswith(".") and
                                      entry.name.endswith(".part")):
                continue
            dst = self.staging / entry.name
            if entry.is_dir(follow_symlinks=False):
                shutil.copytree(entry.path, dst, symlinks=True, copy_function=_link_or_copy)
            elif entry.is_symlink():
                os.symlink(os.readlink(entry.path), dst)
            else:
                _link_or_copy(entry.path, str(dst))
        with contextlib.suppress(OSError):  # keep the folder's own mode (once filled)
            os.chmod(self.staging, os.stat(self.target).st_mode & 0o7777)

    def _swap(self) -> None:
        staging, target = self.staging, self.target
        if not os.path.lexists(target):
            os.rename(staging, target)
            self.staging = None
            return
        if _exchange(staging, target):
            return  # the staging path now holds the old folder; __exit__ removes it
        old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=target.parent))
        os.rename(target, old)  # onto the empty folder just made
        try:
            os.rename(staging, target)
        except OSError:
            os.rename(old, target)
            raise
        self.staging = None
        _remove(old)

    # ------------------------------------------------------------ closing
    def _abandon(self) -> None:
        try:
            if self.staging is not None:
                _remove(self.staging)
                self.staging = None
            with contextlib.suppress(OSError):
                self._recover()
                if self.created and not self.committed:
                    self.target.rmdir()  # made for this run and still empty: a failure leaves none
        finally:
            self.lock.release()

    def __exit__(self, *exc) -> None:
        self._abandon()


# ---------------------------------------------------------------- verify
def verify(folder: str | Path) -> tuple[int, list[str]]:
    """Check a result folder against its JSON(s): (exit code, report lines).

    0: every file of every set matches its recorded SHA-256 and size; 1: a file
    is missing or differs (named); 2: ``folder`` holds no result set.
    """
    folder = Path(folder)
    if not folder.is_dir():
        return 2, [f"{folder}: not a folder"]
    sets = []
    for p in sorted(folder.glob("*.json")):
        with contextlib.suppress(OSError, ValueError):
            meta = json.loads(p.read_text())
            if isinstance(meta, dict) and isinstance(meta.get("manifest"), dict):
                sets.append((p, meta["manifest"]))
    if not sets:
        return 2, [f"{folder}: not a result folder (no JSON with a manifest of SHA-256s)"]
    code, lines = 0, []
    for p, manifest in sets:
        bad = []
        for name, rec in manifest.items():
            f = folder / name
            if not isinstance(rec, dict) or "/" in str(name):
                bad.append(f"{f}: malformed entry in {p.name}")
            elif not f.is_file():
                bad.append(f"{f}: missing (listed in {p.name})")
            elif f.stat().st_size != rec.get("size"):
                bad.append(f"{f}: {f.stat().st_size} bytes, {p.name} records {rec.get('size')}")
            elif sha256_file(f) != rec.get("sha256"):
                bad.append(f"{f}: SHA-256 differs from the one {p.name} records")
        if bad:
            code = 1
            lines.extend(f"mismatch: {b}" for b in bad)
        else:
            lines.append(f"ok: {p} ({len(manifest)} files match)")
    return code, lines
