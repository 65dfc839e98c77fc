"""Ports: the scalar ports of a block, and the declared (possibly vector) ports they form."""
from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Port", "PortGroup", "element_names"]


@dataclass
class Port:
    name: str
    unit: str = ""
    doc: str = ""
    feedthrough: tuple[str, ...] = ()  # inputs this output depends on directly
    default: float | None = None  # inputs: the value read when left unwired (None: must be wired)


@dataclass(frozen=True)
class PortGroup:
    """A declared port as a whole: its width and its scalar element ports.

    A port of width 1 is one scalar port of its own name; a port of width
    ``n > 1`` is ``n`` scalar ports ``name[1]`` ... ``name[n]`` (1-based).
    ``inherited`` marks an input whose width comes from the wire feeding it.
    """
    name: str
    width: int
    inherited: bool = False

    @property
    def names(self) -> tuple[str, ...]:
        return element_names(self.name, self.width)


def element_names(name: str, width: int) -> tuple[str, ...]:
    """The scalar ports of a port ``name`` of ``width``: ``(name,)`` or ``name[1]``, ..."""
    return (name,) if width == 1 else tuple(f"{name}[{i + 1}]" for i in range(width))
