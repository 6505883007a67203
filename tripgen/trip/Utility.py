"""TriP's ``trip_kinematics.Utility``: rotations and homogeneous matrices."""
from ..utility import (Rotation, get_rotation, get_translation, hom_rotation,
                       hom_translation_matrix, identity_transformation, quat_rotation_matrix,
                       x_axis_rotation_matrix, y_axis_rotation_matrix, z_axis_rotation_matrix)

__all__ = ["Rotation", "get_rotation", "get_translation", "hom_rotation", "hom_translation_matrix",
           "identity_transformation", "quat_rotation_matrix", "x_axis_rotation_matrix",
           "y_axis_rotation_matrix", "z_axis_rotation_matrix"]
