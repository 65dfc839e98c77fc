"""The divesim framework core, in layers (each imports only those below it):

``errors`` < ``util`` < ``io`` < ``model`` < ``load`` | ``compile`` < ``run`` < ``analysis``.

It speaks of signals, blocks and loops only; the block libraries live in
sibling packages (``blocks.std`` and others). Users import the public
surface, :mod:`blocks`; ``docs/architecture.md`` says what each layer holds.
"""
from .model.block import REGISTRY, Block, Param, register
from .model.diagram import Diagram, Schedule
from .errors import DiagramError, Loc, SimulationError, UserError
from .run.failures import Divergence
from .run.result import Result
from .run.simulator import Simulator, simulate

__all__ = ["Block", "Param", "register", "REGISTRY", "Diagram", "Schedule", "simulate",
           "Simulator", "Result", "Divergence", "DiagramError", "SimulationError",
           "UserError", "Loc"]

#: divesim's version (``blocks.__version__``; part of what optimisation caches are keyed by)
__version__ = "0.1.0"
