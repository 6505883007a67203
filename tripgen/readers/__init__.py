"""The readers of robot descriptions: URDF (and xacro, expanded with its expressions kept from
Python's internals), MuJoCo's MJCF and Denavit-Hartenberg tables. Each returns the
Transformations of a :class:`tripgen.Robot`; errors name the file, line and element."""
from .dh import from_dh
from .mjcf import from_mjcf
from .urdf import from_urdf

__all__ = ["from_dh", "from_mjcf", "from_urdf"]
