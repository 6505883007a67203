"""Example mechanisms: the excavator arm, the TriPed leg and TriPed, and two serial arms.

Each builder returns a fresh :class:`tripgen.Robot`.  The URDF files of the arms ship inside the
package beside this module.
"""
from importlib import resources

from ..model import Robot
from ..readers.urdf import from_urdf
from .excavator import closure_excavator, geometric_excavator
from .triped import triped, triped_leg


def urdf_path(name):
    """Path of a shipped URDF file (``'ur5'`` or ``'panda'``)."""
    return resources.files(__name__).joinpath(f"{name}.urdf")


def ur5():
    """A 6-DOF arm like the UR5 (from its published DH parameters), with joint limits."""
    return Robot(from_urdf(urdf_path("ur5")))


def panda():
    """A 7-DOF arm like the Franka Panda (from its published parameters), with joint limits."""
    return Robot(from_urdf(urdf_path("panda")))


EXAMPLES = {
    "triped_leg": triped_leg,
    "triped": triped,
    "excavator": geometric_excavator,
    "excavator_closure": closure_excavator,
    "ur5": ur5,
    "panda": panda,
}

__all__ = ["EXAMPLES", "closure_excavator", "geometric_excavator", "panda", "triped",
           "triped_leg", "ur5", "urdf_path"]
