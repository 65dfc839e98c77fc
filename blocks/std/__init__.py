"""The standard block library: sources, math, dynamics and sinks."""
from . import dynamic, math, reference, sources  # noqa: F401  (registers the block types)
