"""The symbolic layer as the model sees it: installed into ``tripgen.model.backend`` on import.

The model computes with these maths when a coordinate is a casadi symbol, and asks this layer for
a robot's :class:`~tripgen.symbolic.kernels.Kernels` and a closure equation's
:class:`~tripgen.symbolic.closure_system.ClosureSystem`; nothing else of casadi reaches it.
"""
import sys

import casadi

from ..model import backend
from .closure_system import ClosureSystem
from .kernels import Kernels

SYMBOL_TYPES = (casadi.SX, casadi.MX)
sin, cos, sqrt = casadi.sin, casadi.cos, casadi.sqrt


def matrix(rows):
    return casadi.vertcat(*[casadi.horzcat(*row) for row in rows])


def kernels(robot):
    return Kernels(robot)


def closure_system(equation, residual):
    return ClosureSystem(equation, residual)


backend.install(sys.modules[__name__])
