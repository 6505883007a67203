"""Pure functions from a model to casadi expressions and Functions.

Importing this package installs it into the model (``tripgen.model.backend``), which imports no
casadi itself.
"""
from . import layer  # noqa: F401  (installs the symbolic layer)
