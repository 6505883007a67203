"""Closed-form IK: the families of arms it solves (found from the axes at the zero state), the
canonical subproblems, and the Python solver that mirrors the C runtime's closed-form IK
(tgrt_closed.c and the files tgrt_closed_internal.h lists)."""
from .solver import ClosedFormSolver

__all__ = ["ClosedFormSolver"]
