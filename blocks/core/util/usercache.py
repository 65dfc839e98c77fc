"""divesim's folder in the user's cache: results that are costly to compute and
depend only on their inputs (compiled C, fuzzy tables, check reports, the
rewritten Python loops).

The root is ``$DIVESIM_CACHE_DIR`` if set, else ``$XDG_CACHE_HOME/divesim``
(default ``~/.cache/divesim``); each kind of entry has a subfolder. Entries
are named by a hash of everything they depend on and written atomically (a
temporary file renamed into place), so concurrent runs may share the cache.
A cache that cannot be read or written is ignored: the value is computed.
``DIVESIM_CACHE=off`` turns the fuzzy and check caches off (the C backend
always needs a folder for its libraries).
"""
from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

__all__ = ["root", "folder", "enabled", "key", "read", "write", "source_stamp"]


def root() -> Path:
    env = os.environ.get("DIVESIM_CACHE_DIR")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "divesim"


def folder(kind: str) -> Path:
    """The subfolder of one kind of entry (not created)."""
    return root() / kind


def enabled() -> bool:
    return os.environ.get("DIVESIM_CACHE", "").lower() not in ("off", "0", "no", "false")


def key(*parts) -> str:
    """A hex SHA-256 of ``parts`` (their ``repr``, separated)."""
    return hashlib.sha256("\0".join(map(repr, parts)).encode()).hexdigest()


def read(kind: str, name: str) -> bytes | None:
    """The bytes of entry ``name``, or None (absent, unreadable or caching off)."""
    if not enabled():
        return None
    try:
        return (folder(kind) / name).read_bytes()
    except OSError:
        return None


def write(kind: str, name: str, data: bytes) -> None:
    """Store entry ``name`` atomically; a failure (read-only, full disk) is ignored."""
    if not enabled():
        return
    target = folder(kind) / name
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=".tmp_")
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(data)
            os.replace(tmp, target)
        except BaseException:
            try:
                os.unlink(tmp)
            except OSError:
                pass
            raise
    except OSError:
        pass


def source_stamp(*paths) -> str:
    """A fingerprint of source files' contents: a cache entry computed by other code
    is not reused after the code changes."""
    h = hashlib.sha256()
    for path in paths:
        try:
            h.update(Path(path).read_bytes())
        except (OSError, TypeError):
            h.update(b"\0missing\0")
        h.update(b"\0")
    return h.hexdigest()
