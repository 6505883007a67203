"""TriP's ``trip_kinematics.Robot``: the Robot and forward kinematics."""
from ..model import Robot, forward_kinematics

__all__ = ["Robot", "forward_kinematics"]
