"""The modelling front end: Transformation, KinematicGroup, Robot (numeric and symbolic alike)."""
from .closure import ClosureEquation
from .group import KinematicGroup, MimicGroup, ModelWarning, OpenKinematicGroup
from .robot import Robot, forward_kinematics
from .transformation import Transformation, array_find

__all__ = ["ClosureEquation", "KinematicGroup", "MimicGroup", "ModelWarning",
           "OpenKinematicGroup", "Robot", "Transformation", "array_find", "forward_kinematics"]
