"""divesim: a block-diagram co-simulation framework (first job: an AUV diving autopilot).

``blocks.core`` is the framework, ``blocks.std`` the standard library and
``blocks.auv`` the AUV library. Importing ``blocks`` registers all block types.
"""
import time as _time

_IMPORT_START = _time.perf_counter()  # where DIVESIM_PROFILE's "import" phase begins

from .core import *  # noqa: F401,F403,E402
from .core import __all__ as _core_all  # noqa: E402
from . import std  # noqa: F401,E402
from . import auv  # noqa: F401,E402
from . import batch  # noqa: F401,E402  (registers the sweep: section check)
import fmu.block  # noqa: F401,E402  (registers the 'fmu' block type)

from .core import phases as _phases  # noqa: E402

_phases.START = _IMPORT_START
__version__ = "0.1.0"
__all__ = list(_core_all)
