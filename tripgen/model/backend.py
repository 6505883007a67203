"""Scalar maths that works on floats and on the symbolic layer's symbols alike, and the one
door through which the model reaches that layer.

The model computes every matrix entry with these functions, so one code path yields numpy
float64 numbers for the Python reference and symbolic expressions for code generation.  The
model imports neither casadi nor ``tripgen.symbolic``: the symbolic layer installs itself here
when it is imported (``tripgen/__init__`` imports it), and the model asks it, through
:func:`layer`, for what only it can build -- a robot's kernels and a closure equation's system.
"""
import math

import numpy as np

from ..errors import ModelError

_LAYER = None      # the installed symbolic layer (tripgen.symbolic.layer)
_SYMBOL_TYPES = ()


def install(layer):
    """Called once by the symbolic layer: its symbol types, maths and factories."""
    global _LAYER, _SYMBOL_TYPES
    _LAYER, _SYMBOL_TYPES = layer, tuple(layer.SYMBOL_TYPES)


def layer():
    """The symbolic layer: ``kernels(robot)`` and ``closure_system(equation, residual)``."""
    if _LAYER is None:  # only if tripgen.model was loaded without the tripgen package
        raise ModelError("tripgen's symbolic layer is not installed: import tripgen")
    return _LAYER


def is_symbolic(*values):
    """True if any value is a symbol or expression of the symbolic layer."""
    return any(isinstance(v, _SYMBOL_TYPES) for v in values)


def sin(x):
    return _LAYER.sin(x) if is_symbolic(x) else math.sin(x)


def cos(x):
    return _LAYER.cos(x) if is_symbolic(x) else math.cos(x)


def sqrt(x):
    return _LAYER.sqrt(x) if is_symbolic(x) else math.sqrt(x)


def matrix(rows):
    """A matrix from nested lists of entries: numpy float64, or a symbolic matrix if any entry
    is symbolic."""
    if any(is_symbolic(*row) for row in rows):
        return _LAYER.matrix(rows)
    return np.array(rows, dtype=float)
