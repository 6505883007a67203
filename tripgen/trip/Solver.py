"""TriP's ``trip_kinematics.Solver``: its two solvers, and tripgen's Newton solver."""
from ..solvers import CCDSolver, NewtonSolver, SimpleInvKinSolver

__all__ = ["CCDSolver", "NewtonSolver", "SimpleInvKinSolver"]
