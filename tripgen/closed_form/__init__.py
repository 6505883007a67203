"""Closed-form IK: the families of arms it solves (found from the axes at the zero state), the
canonical subproblems, and the Python solver that mirrors the C runtime's tgrt_closed.c."""
from .solver import ClosedFormSolver

__all__ = ["ClosedFormSolver"]
