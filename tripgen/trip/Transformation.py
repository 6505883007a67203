"""TriP's ``trip_kinematics.Transformation``."""
from ..model import Transformation, array_find

__all__ = ["Transformation", "array_find"]
