"""Inverse-kinematics solvers: TriP's two, and the damped Newton solver the C runs."""
from .ccd import CCDSolver
from .newton import NewtonSolver
from .result import IKResult, IKSolution
from .simple import SimpleInvKinSolver

__all__ = ["CCDSolver", "IKResult", "IKSolution", "NewtonSolver", "SimpleInvKinSolver"]
