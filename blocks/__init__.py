"""divesim: a block-diagram co-simulation framework (first job: an AUV diving autopilot).

This package is the public surface: what a user's script or user block
imports. Everything else is internal (``docs/architecture.md`` maps the
layers). Importing ``blocks`` registers every block type by name (the
standard library, the AUV library and the FMU block); a type's module is
imported when the type is first looked up.

>>> import blocks
>>> df = blocks.load("diagrams/anfsmc_dive_5m.yaml")       # doctest: +SKIP
>>> result = blocks.Simulator(df.diagram, dt=0.001, t_end=30).run()  # doctest: +SKIP
"""
import time as _time

_IMPORT_START = _time.perf_counter()  # where DIVESIM_PROFILE's "import" phase begins

from .core import __version__  # noqa: E402
from .core.errors import DiagramError, Loc, SimulationError, UserError  # noqa: E402
from .core.model import ops  # noqa: E402
from .core.model.block import REGISTRY, Block, Param, register  # noqa: E402
from .core.model.diagram import Diagram  # noqa: E402
from .core.run.simulator import Divergence, Result, Simulator, simulate  # noqa: E402
from . import std  # noqa: F401,E402
from . import auv  # noqa: F401,E402
from . import batch  # noqa: F401,E402  (registers the sweep: section check)

REGISTRY.lazy("fmu", "fmu.block")  # its module is imported when a diagram uses it
from .core.util import phases as _phases  # noqa: E402

_phases.START = _IMPORT_START
__all__ = ["load", "Simulator", "simulate", "Result", "Divergence", "Diagram", "Block",
           "Param", "register", "REGISTRY", "ops", "DiagramError", "SimulationError",
           "UserError", "Loc"]


def load(path, overrides=None, check_wiring: bool = True, allow_imports: bool = True):
    """Load, check and build a diagram file; see :func:`blocks.core.load.loader.load`.

    Parameters
    ----------
    path : str or Path
        The YAML diagram.
    overrides : list of str, optional
        ``--set`` style overrides, e.g. ``["plant.u0=1.8", "simulation.dt=0.01"]``.
    check_wiring : bool
        False skips compiling the diagram (unconnected inputs allowed).
    allow_imports : bool
        Whether the diagram's ``imports:`` (and its subsystem files') may run
        their Python code. True by default here: a Python caller runs code
        anyway. The ``divesim`` command refuses them unless told (docs/security.md).

    Returns
    -------
    DiagramFile
        ``.diagram`` (a :class:`Diagram`), ``.simulation`` (dt, t_end, solver...),
        ``.outputs`` and the file's data and locations.
    """
    from .core.load.loader import load as _load  # YAML and user blocks only when used
    return _load(path, overrides, check_wiring, allow_imports=allow_imports)
