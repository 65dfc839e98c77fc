"""Pause Python's cyclic garbage collector over a bounded phase that builds many
long-lived objects (loading and compiling a large diagram).

During such a phase each full collection traverses the whole growing heap,
so the collector's share grows faster than the diagram: about 40 % of
loading a 10,000-block chain. Nothing is lost: cycles made meanwhile are
collected once the phase ends and the collector runs again.
"""
from __future__ import annotations

import functools
import gc

__all__ = ["gc_paused"]


def gc_paused(fn):
    """Decorator: run ``fn`` with the cyclic collector off (restored after, even on error)."""
    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        if not gc.isenabled():
            return fn(*args, **kwargs)
        gc.disable()
        try:
            return fn(*args, **kwargs)
        finally:
            gc.enable()
    return wrapper
