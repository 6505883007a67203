"""tripgen: model rigid mechanisms with TriP's semantics and generate dependency-free C."""
from . import utility
from .errors import (ClosureError, ModelError, NotTraceableError, TripgenError, URDFError)
from .model import (ClosureEquation, KinematicGroup, MimicGroup, ModelWarning, OpenKinematicGroup,
                    Robot, Transformation, array_find, forward_kinematics)
from .solvers import CCDSolver, ClosedFormSolver, IKResult, IKSolution, NewtonSolver, SimpleInvKinSolver
from .dh import from_dh
from .mjcf import from_mjcf
from .urdf import from_urdf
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
