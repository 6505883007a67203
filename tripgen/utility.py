"""TriP's utility functions and the Rotation class.

Each matrix function accepts floats or casadi symbols: with floats it returns numpy float64 arrays,
with a casadi symbol among its inputs a casadi SX matrix, so closure equations written with them
can be traced for code generation.
"""
import math

import casadi
import numpy as np

from .errors import ModelError
from .model import backend
from .model.transformation import euler_rotation, quaternion_rotation


def x_axis_rotation_matrix(theta):
    """3×3 rotation about x by ``theta`` radians."""
    c, s = backend.cos(theta), backend.sin(theta)
    return backend.matrix([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def y_axis_rotation_matrix(theta):
    """3×3 rotation about y by ``theta`` radians."""
    c, s = backend.cos(theta), backend.sin(theta)
    return backend.matrix([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def z_axis_rotation_matrix(theta):
    """3×3 rotation about z by ``theta`` radians."""
    c, s = backend.cos(theta), backend.sin(theta)
    return backend.matrix([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def quat_rotation_matrix(q_w, q_x, q_y, q_z):
    """3×3 rotation of the quaternion ``(q_w, q_x, q_y, q_z)`` (normalised first)."""
    return backend.matrix(quaternion_rotation(q_w, q_x, q_y, q_z))


def hom_translation_matrix(t_x=0, t_y=0, t_z=0):
    """4×4 homogeneous translation."""
    return backend.matrix([[1.0, 0.0, 0.0, t_x], [0.0, 1.0, 0.0, t_y], [0.0, 0.0, 1.0, t_z],
                           [0.0, 0.0, 0.0, 1.0]])


def hom_rotation(rotation_matrix):
    """4×4 homogeneous matrix of a 3×3 rotation (numpy or casadi)."""
    if backend.is_symbolic(rotation_matrix):
        r = rotation_matrix
        return casadi.vertcat(casadi.horzcat(r, casadi.SX.zeros(3, 1)),
                              casadi.SX(np.array([[0.0, 0.0, 0.0, 1.0]])))
    m = np.eye(4)
    m[:3, :3] = np.asarray(rotation_matrix, dtype=float)
    return m


def identity_transformation():
    """4×4 identity."""
    return np.eye(4)


def get_translation(matrix):
    """The translation column of a 4×4 matrix (numpy (3,) or casadi 3×1)."""
    return matrix[0:3, 3] if backend.is_symbolic(matrix) else np.asarray(matrix)[:3, 3].copy()


def get_rotation(matrix):
    """The 3×3 rotation block of a 4×4 matrix."""
    return matrix[0:3, 0:3] if backend.is_symbolic(matrix) else np.asarray(matrix)[:3, :3].copy()


def euler_xyz_matrix(rx, ry, rz):
    """3×3 ``Rx(rx)·Ry(ry)·Rz(rz)``: the rotation of a Transformation's Euler keys."""
    return backend.matrix(euler_rotation(rx, ry, rz))


def matrix_to_euler_xyz(rotation):
    """Angles ``(rx, ry, rz)`` with ``Rx(rx)·Ry(ry)·Rz(rz) = rotation`` (numpy 3×3).

    At gimbal lock (``|ry| = π/2``) ``rz`` is set to 0.
    """
    r = np.asarray(rotation, dtype=float)
    ry = math.atan2(r[0, 2], math.hypot(r[0, 0], r[0, 1]))
    if math.hypot(r[0, 0], r[0, 1]) < 1e-12:
        return math.atan2(r[2, 1], r[1, 1]), ry, 0.0
    return math.atan2(-r[1, 2], r[2, 2]), ry, math.atan2(-r[0, 1], r[0, 0])


def rotation_error(actual, desired):
    """Axis-angle vector ``ω`` (radians, base frame) with ``exp([ω]) · actual = desired``."""
    return Rotation.from_matrix(np.asarray(desired)[:3, :3] @ np.asarray(actual)[:3, :3].T) \
        .as_rotvec()


def _quat_product(a, b):
    """The Hamilton product a·b of two scalar-first quaternions."""
    return np.array([a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                     a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                     a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                     a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]])


class Rotation:
    """A 3D rotation, stored as a unit quaternion (scalar first).

    Create it with ``from_quat``, ``from_matrix`` or ``from_euler``.  ``from_euler('xyz', angles)``
    follows SciPy: extrinsic x, then y, then z, i.e. ``R = Rz·Ry·Rx`` (URDF's rpy); ``'XYZ'`` is
    intrinsic, ``R = Rx·Ry·Rz``, the convention of a Transformation's Euler keys.
    """

    def __init__(self, quat):
        q = np.asarray(quat, dtype=float).reshape(4)
        norm = np.linalg.norm(q)
        if not np.isfinite(norm) or norm == 0.0:
            raise ModelError(f"Rotation: quaternion {q} has no direction")
        self._quat = q / norm

    @classmethod
    def from_quat(cls, xyzw, scalar_first=True):
        q = np.asarray(xyzw, dtype=float).reshape(4)
        return cls(q if scalar_first else np.roll(q, 1))

    @classmethod
    def from_matrix(cls, matrix):
        """From a 3×3 rotation matrix (Shepperd's method: the largest of the pivots m00, m11, m22,
        trace, the first on a tie). The sign is the computation's, as in TriP and SciPy: the
        pivot's component is positive (w where the trace is the pivot), w may be negative."""
        m = np.asarray(matrix, dtype=float)[:3, :3]
        trace = np.trace(m)
        k = int(np.argmax([m[0, 0], m[1, 1], m[2, 2], trace]))
        if k == 3:
            w = math.sqrt(1.0 + trace) / 2.0
            q = [w, (m[2, 1] - m[1, 2]) / (4 * w), (m[0, 2] - m[2, 0]) / (4 * w),
                 (m[1, 0] - m[0, 1]) / (4 * w)]
        else:
            i, j, l = [(0, 1, 2), (1, 2, 0), (2, 0, 1)][k]
            s = math.sqrt(max(1.0 + m[i, i] - m[j, j] - m[l, l], 0.0)) * 2.0
            v = [0.0, 0.0, 0.0]
            v[i] = s / 4.0
            v[j] = (m[j, i] + m[i, j]) / s
            v[l] = (m[l, i] + m[i, l]) / s
            q = [(m[l, j] - m[j, l]) / s] + v
        return cls(np.array(q))

    @classmethod
    def from_euler(cls, seq, rpy, degrees=False):
        """From Euler angles: 'xyz' extrinsic (R = Rz·Ry·Rx, TriP's and SciPy's lower case),
        'XYZ' intrinsic (R = Rx·Ry·Rz); the quaternion is the product of the three axis
        quaternions, its sign the computation's (w may be negative, as in TriP)."""
        angles = np.asarray(rpy, dtype=float).reshape(3)
        if degrees:
            angles = np.radians(angles)
        about = [np.concatenate([[math.cos(a / 2)], math.sin(a / 2) * axis])
                 for a, axis in zip(angles, np.eye(3))]
        if seq == "xyz":
            return cls(_quat_product(_quat_product(about[2], about[1]), about[0]))
        if seq == "XYZ":
            return cls(_quat_product(_quat_product(about[0], about[1]), about[2]))
        raise ModelError(f"Rotation.from_euler: sequence must be 'xyz' (extrinsic, Rz·Ry·Rx) or "
                         f"'XYZ' (intrinsic, Rx·Ry·Rz), got {seq!r}")

    @classmethod
    def from_rotvec(cls, rotvec):
        v = np.asarray(rotvec, dtype=float).reshape(3)
        angle = np.linalg.norm(v)
        if angle < 1e-12:
            return cls([1.0, *(v / 2.0)])
        return cls([math.cos(angle / 2), *(math.sin(angle / 2) * v / angle)])

    def as_quat(self, scalar_first=True):
        return self._quat.copy() if scalar_first else np.roll(self._quat, -1)

    def as_matrix(self):
        return quat_rotation_matrix(*self._quat)

    def as_rotvec(self):
        w, v = self._quat[0], self._quat[1:]
        if w < 0:
            w, v = -w, -v
        s = np.linalg.norm(v)
        if s < 1e-12:
            return 2.0 * v
        return 2.0 * math.atan2(s, w) * v / s

    def __repr__(self):
        return f"Rotation(quat={self._quat.tolist()})"
