"""divesim: a block-diagram co-simulation framework (first job: an AUV diving autopilot).

``blocks.core`` is the framework, ``blocks.std`` the standard library and
``blocks.auv`` the AUV library. Importing ``blocks`` registers all block types,
by name: a type's module is imported when the type is first looked up.
"""
import time as _time

_IMPORT_START = _time.perf_counter()  # where DIVESIM_PROFILE's "import" phase begins

from .core import *  # noqa: F401,F403,E402
from .core import __all__ as _core_all, __version__  # noqa: E402
from . import std  # noqa: F401,E402
from . import auv  # noqa: F401,E402
from . import batch  # noqa: F401,E402  (registers the sweep: section check)
from .core.model.block import REGISTRY as _REGISTRY  # noqa: E402

_REGISTRY.lazy("fmu", "fmu.block")  # its module is imported when a diagram uses it
from .core.util import phases as _phases  # noqa: E402

_phases.START = _IMPORT_START
__all__ = list(_core_all)
