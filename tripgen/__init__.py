"""tripgen: model rigid mechanisms with TriP's semantics and generate dependency-free C."""
import os as _os
import sys as _sys

# `python -m tripgen` imports this package (and numpy, casadi ...) with the current folder first
# on sys.path, while sys.argv[0] is "-m": a casadi.py there would run. Drop it now, before any
# import; the console script has no such entry.
if _sys.argv[:1] == ["-m"] and _sys.path and \
        _os.path.realpath(_sys.path[0] or _os.curdir) == _os.path.realpath(_os.getcwd()):
    del _sys.path[0]
from . import symbolic, utility  # noqa: F401  (symbolic installs itself into the model)
from .errors import (ClosureError, ModelError, NotTraceableError, TripgenError, URDFError)
from .model import (ClosureEquation, KinematicGroup, MimicGroup, ModelWarning, OpenKinematicGroup,
                    Robot, Transformation, array_find, forward_kinematics)
from .solvers import CCDSolver, ClosedFormSolver, IKResult, IKSolution, NewtonSolver, SimpleInvKinSolver
from .readers import from_dh, from_mjcf, from_urdf
from .validate.compiled import BatchIKResult, CompiledRobot, load
from .utility import (Rotation, get_rotation, get_translation, hom_rotation,
                      hom_translation_matrix, identity_transformation, quat_rotation_matrix,
                      x_axis_rotation_matrix, y_axis_rotation_matrix, z_axis_rotation_matrix)

__version__ = "0.1.0"

__all__ = [
    "BatchIKResult", "CompiledRobot", "load", "CCDSolver", "ClosedFormSolver", "IKResult", "IKSolution", "NewtonSolver", "SimpleInvKinSolver", "ClosureEquation", "ClosureError", "KinematicGroup", "MimicGroup", "ModelError",
    "ModelWarning", "NotTraceableError", "OpenKinematicGroup", "Robot", "Rotation",
    "Transformation", "TripgenError", "URDFError", "array_find", "forward_kinematics",
    "from_dh", "from_mjcf", "from_urdf", "get_rotation", "get_translation", "hom_rotation", "hom_translation_matrix",
    "identity_transformation", "quat_rotation_matrix", "utility", "x_axis_rotation_matrix",
    "y_axis_rotation_matrix", "z_axis_rotation_matrix",
]
