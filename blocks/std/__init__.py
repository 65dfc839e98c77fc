"""The standard block library: sources, math, dynamics and sinks.

Its block types are registered by name (:meth:`~blocks.core.model.block.Registry.lazy`):
a module is imported when a diagram first uses one of its types, or when the
registry is listed (``divesim blocks``). ``tests/test_startup.py`` checks that
:data:`TYPES` names exactly the types each module registers.
"""
from ..core.model.block import REGISTRY as _REGISTRY

#: module -> the block types it registers
TYPES = {
    "dynamic": ("state_space", "transfer_fcn", "integrator", "pid", "unit_delay", "zoh", "scope"),
    "math": ("sum", "gain", "product", "saturation", "dead_zone", "rate_limiter"),
    "reference": ("reference_model",),
    "lookup": ("lookup_1d", "lookup_2d"),
    "logic": ("switch", "compare_to_constant", "relational_operator", "logic"),
    "nonlinear": ("quantizer", "min_max", "backlash"),
    "discrete": ("discrete_state_space", "discrete_transfer_fcn", "discrete_pid"),
    "delays": ("transport_delay",),
    "sources": ("constant", "step", "sine", "ramp", "staircase", "clock", "noise"),
    "vector": ("mux", "demux", "selector"),
    "switching": ("relay", "bouncing_ball"),
}

for _module, _names in TYPES.items():
    for _name in _names:
        _REGISTRY.lazy(_name, f"{__name__}.{_module}")
