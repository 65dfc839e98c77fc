"""The divesim framework core: blocks, diagrams, compilation and simulation.

It knows nothing about AUVs; block libraries live in sibling packages.
"""
from .model.block import REGISTRY, Block, Param, register
from .model.diagram import Diagram, Schedule
from .errors import DiagramError, Loc, SimulationError, UserError
from .run.simulator import Divergence, Result, Simulator, simulate

__all__ = ["Block", "Param", "register", "REGISTRY", "Diagram", "Schedule", "simulate",
           "Simulator", "Result", "Divergence", "DiagramError", "SimulationError",
           "UserError", "Loc"]

#: divesim's version (``blocks.__version__``; part of what optimisation caches are keyed by)
__version__ = "0.1.0"
