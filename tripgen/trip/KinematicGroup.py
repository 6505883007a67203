"""TriP's ``trip_kinematics.KinematicGroup`` (which also exports Transformation, as TriP's does);
tripgen adds the closure-equation group and the mimic group."""
from ..model import (ClosureEquation, KinematicGroup, MimicGroup, OpenKinematicGroup,
                     Transformation)

__all__ = ["ClosureEquation", "KinematicGroup", "MimicGroup", "OpenKinematicGroup",
           "Transformation"]
