"""Numeric frame helpers the importers (URDF, MJCF, DH), the CCD solver and the plots share."""
import math

import numpy as np

from .utility import (matrix_to_euler_xyz, x_axis_rotation_matrix, y_axis_rotation_matrix,
                      z_axis_rotation_matrix)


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


def euler_axis(values, key, parent_rotation):
    """World axis of the Euler coordinate ``key`` (rx, ry, rz) of a transformation whose rotation
    is ``Rx·Ry·Rz`` with ``values`` (its constants and state), after ``parent_rotation`` (3×3)."""
    rx, ry = float(values.get("rx", 0.0)), float(values.get("ry", 0.0))
    if key == "rx":
        return parent_rotation[:, 0]
    after_x = parent_rotation @ x_axis_rotation_matrix(rx)
    if key == "ry":
        return after_x[:, 1]
    return (after_x @ y_axis_rotation_matrix(ry))[:, 2]


def rigid_inverse(pose):
    """The inverse of a rigid 4×4 transform: ``[Rᵀ, −Rᵀ t]``."""
    out = np.eye(4)
    out[:3, :3] = pose[:3, :3].T
    out[:3, 3] = -pose[:3, :3].T @ pose[:3, 3]
    return out


def align_vectors(target, to_align):
    """TriP's ``urdf_parser.align_vectors``: the 3×3 rotation R with ``to_align @ R`` parallel to
    ``target`` (row vectors; R is the transpose of the shortest rotation taking ``to_align``
    onto ``target``).  For opposite vectors that is a half turn about an axis perpendicular to
    them -- a rotation, where TriP returns -I (a reflection)."""
    b = np.asarray(target, dtype=float).reshape(3)
    a = np.asarray(to_align, dtype=float).reshape(3)
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if not (np.isfinite(na) and np.isfinite(nb)) or na == 0.0 or nb == 0.0:
        raise ValueError(f"align_vectors: {target} and {to_align} must be non-zero and finite")
    a, b = a / na, b / nb
    axis = np.cross(a, b)
    s, c = float(np.linalg.norm(axis)), float(np.dot(a, b))
    if s < 1e-12 and c > 0.0:
        return np.eye(3)
    if s < 1e-12:   # opposite: about the unit axis perpendicular to a nearest a coordinate axis
        helper = np.eye(3)[int(np.argmin(np.abs(a)))]
        axis = np.cross(a, helper)
        axis /= np.linalg.norm(axis)
        return (2.0 * np.outer(axis, axis) - np.eye(3)).T
    return axis_rotation(axis / s, math.atan2(s, c)).T


def rpy_matrix(roll, pitch, yaw):
    """URDF's rpy: ``Rz(yaw)·Ry(pitch)·Rx(roll)``."""
    return (z_axis_rotation_matrix(float(yaw)) @ y_axis_rotation_matrix(float(pitch))
            @ x_axis_rotation_matrix(float(roll)))


def transformation_values(rotation, translation):
    """The ``values`` of a Transformation (Euler keys, ``Rx·Ry·Rz``) for a rotation and a
    translation."""
    rx, ry, rz = matrix_to_euler_xyz(rotation)
    values = {"tx": translation[0], "ty": translation[1], "tz": translation[2],
              "rx": rx, "ry": ry, "rz": rz}
    return {k: float(v) for k, v in values.items()}
