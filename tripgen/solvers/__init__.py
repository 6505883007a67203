"""Inverse-kinematics solvers: TriP's two, and the damped Newton solver the C runs."""
from .newton import NewtonSolver
from .result import IKResult, IKSolution

__all__ = ["IKResult", "IKSolution", "NewtonSolver"]
