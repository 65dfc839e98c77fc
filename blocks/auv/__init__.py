"""The AUV library: the diving plant and its controllers.

The block types are registered by name, as in :mod:`blocks.std` (their modules
are imported when a diagram first uses them); the checks and the metrics are
registered when ``blocks`` is imported (``divesim run`` needs them for any diagram).
"""
from ..core.model.block import REGISTRY as _REGISTRY

#: module -> the block types it registers
TYPES = {"plant": ("auv_plant",), "controllers": ("anfsmc", "fsmc"),
         "observer": ("depth_observer",)}

for _module, _names in TYPES.items():
    for _name in _names:
        _REGISTRY.lazy(_name, f"{__name__}.{_module}")

from . import checks  # noqa: F401,E402  (registers the gain sanity checks)
from . import metrics  # noqa: F401,E402  (registers the metrics for outputs.metrics)

from fmu.hints import BUILD_COMMANDS as _FMU_BUILD_COMMANDS  # noqa: E402

#: a missing plant FMU is reported with the command that builds it
_FMU_BUILD_COMMANDS["AUVDiving.fmu"] = "divesim fmu build --out {folder}"
