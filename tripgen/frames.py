"""Numeric frame helpers the importers (URDF, MJCF, DH) and the CCD solver share."""
import math

import numpy as np

from .utility import matrix_to_euler_xyz


def axis_rotation(axis, angle):
    """Rodrigues: the 3×3 rotation by ``angle`` about the unit vector ``axis``."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1.0 - math.cos(angle)) * (k @ k)


def align_z_to(axis):
    """The shortest rotation A with A·z = ``axis`` (unit); exact for ±z (π about x for −z)."""
    z = np.array([0.0, 0.0, 1.0])
    c = float(np.dot(axis, z))
    if c > 1 - 1e-15:
        return np.eye(3)
    if c < -1 + 1e-15:
        return np.diag([1.0, -1.0, -1.0])
    v = np.cross(z, axis)
    s = np.linalg.norm(v)
    return axis_rotation(v / s, math.atan2(s, c))


def rpy_matrix(roll, pitch, yaw):
    """URDF's rpy: ``Rz(yaw)·Ry(pitch)·Rx(roll)``."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def transformation_values(rotation, translation):
    """The ``values`` of a Transformation (Euler keys, ``Rx·Ry·Rz``) for a rotation and a
    translation."""
    rx, ry, rz = matrix_to_euler_xyz(rotation)
    values = {"tx": translation[0], "ty": translation[1], "tz": translation[2],
              "rx": rx, "ry": ry, "rz": rz}
    return {k: float(v) for k, v in values.items()}
