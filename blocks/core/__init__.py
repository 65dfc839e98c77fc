"""The divesim framework core: blocks, diagrams, compilation and simulation.

It knows nothing about AUVs; block libraries live in sibling packages.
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
