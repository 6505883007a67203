"""Scalar maths that works on floats and on casadi symbols alike.

The model computes every matrix entry with these functions, so one code path yields numpy float64
numbers for the Python reference and casadi SX expressions for code generation.
"""
import math

import casadi
import numpy as np

_SYMBOLIC = (casadi.SX, casadi.MX)


def is_symbolic(*values):
    """True if any value is a casadi symbol or expression."""
    return any(isinstance(v, _SYMBOLIC) for v in values)


def sin(x):
    return casadi.sin(x) if is_symbolic(x) else math.sin(x)


def cos(x):
    return casadi.cos(x) if is_symbolic(x) else math.cos(x)


def sqrt(x):
    return casadi.sqrt(x) if is_symbolic(x) else math.sqrt(x)


def matrix(rows):
    """A matrix from nested lists of entries: numpy float64, or casadi SX if any entry is symbolic."""
    if any(is_symbolic(*row) for row in rows):
        return casadi.vertcat(*[casadi.horzcat(*row) for row in rows])
    return np.array(rows, dtype=float)

