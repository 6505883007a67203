"""Inverse-kinematics solvers: TriP's two, the damped Newton solver the C runs, and every solution
in closed form where the arm has one."""
from .ccd import CCDSolver
from ..closed_form import ClosedFormSolver
from .newton import NewtonSolver
from .result import IKResult, IKSolution
from .simple import SimpleInvKinSolver

__all__ = ["ClosedFormSolver", "CCDSolver", "IKResult", "IKSolution", "NewtonSolver",
           "SimpleInvKinSolver"]
