"""Validation of IK targets, weights and seeds: errors name what is wrong."""
import math

import numpy as np

from ..constants import MAX_WEIGHT, RIGID_TOLERANCE, SAMPLING_BOUND
from ..errors import ModelError

FULL_POSE = (1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
POSITION_ONLY = (1.0, 1.0, 1.0, 0.0, 0.0, 0.0)


def parse_target(target, orientation, owner):
    """A 4×4 numpy target and whether it specifies orientation.

    A 3-vector is a position target; a 4×4 homogeneous matrix is a pose, of which only the
    position is used unless ``orientation`` is true.
    """
    try:
        array = np.array(target, dtype=float)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}: the target must be a 3-vector or a 4x4 matrix of numbers, "
                         f"got {target!r}") from None
    if array.shape == (3,):
        if orientation:
            raise ModelError(f"{owner}: orientation=True needs a 4x4 target pose, got a "
                             f"3-vector")
        pose = np.eye(4)
        pose[:3, 3] = array
        has_orientation = False
    elif array.shape == (4, 4):
        pose = array
        has_orientation = True
    else:
        raise ModelError(f"{owner}: the target must be a 3-vector or a 4x4 matrix, got shape "
                         f"{array.shape}")
    if not np.all(np.isfinite(pose)):
        raise ModelError(f"{owner}: the target contains NaN or infinity")
    if has_orientation:
        problem = rigid_problem(pose, RIGID_TOLERANCE["double"])
        if problem:
            raise ModelError(f"{owner}: the target is not a rigid transform: {problem}")
    return pose, has_orientation


def rigid_problem(pose, tolerance):
    """Why the 4×4 ``pose`` is not a rigid transform to ``tolerance`` (the rule the generated C
    applies: RᵀR = I and det R = 1 entry by entry, last row 0 0 0 1), or None if it is one."""
    rotation = pose[:3, :3]
    if np.max(np.abs(pose[3] - [0.0, 0.0, 0.0, 1.0])) > tolerance:
        return f"its last row is {pose[3].tolist()}, not 0 0 0 1"
    if np.max(np.abs(rotation.T @ rotation - np.eye(3))) > tolerance:
        return f"its rotation block is not orthonormal (|RᵀR - I| > {tolerance:g})"
    if abs(np.linalg.det(rotation) - 1.0) > tolerance:
        return "its rotation block is a reflection (determinant -1)"
    return None


def parse_weights(weights, orientation, owner):
    """Six non-negative finite weights; default full pose or position only."""
    if weights is None:
        return np.array(FULL_POSE if orientation else POSITION_ONLY)
    try:
        array = np.array(weights, dtype=float).reshape(6)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}: weights must be six numbers (vx vy vz wx wy wz), got "
                         f"{weights!r}") from None
    if not np.all(np.isfinite(array)) or np.any(array < 0) or not np.any(array > 0) or \
            np.any(array > MAX_WEIGHT):
        raise ModelError(f"{owner}: weights must be finite, non-negative, at most {MAX_WEIGHT:g} "
                         f"and not all zero, got {array.tolist()}")
    return array


def parse_seed(seed, names, owner):
    """A seed vector over ``names`` from a dict (missing names are 0) or a sequence."""
    if seed is None:
        return np.zeros(len(names))
    if isinstance(seed, dict):
        unknown = [k for k in seed if k not in names]
        if unknown:
            raise ModelError(f"{owner}: seed names {unknown} are not solved coordinates "
                             f"{names}")
        values = [seed.get(n, 0.0) for n in names]
    else:
        values = list(np.asarray(seed, dtype=float).ravel())
        if len(values) != len(names):
            raise ModelError(f"{owner}: the seed has {len(values)} values for {len(names)} "
                             f"coordinates {names}")
    try:
        vector = np.array(values, dtype=float)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}: the seed must hold numbers, got {seed!r}") from None
    if not np.all(np.isfinite(vector)):
        raise ModelError(f"{owner}: the seed contains NaN or infinity")
    return vector


def halton(index, dimensions):
    """Point ``index`` (≥ 1) of the Halton sequence in [0, 1)^dimensions: deterministic restarts
    that cover the box evenly."""
    primes = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71]
    point = []
    for d in range(dimensions):
        base, f, r, i = primes[d % len(primes)], 1.0, 0.0, index
        while i > 0:
            f /= base
            r += f * (i % base)
            i //= base
        point.append(r)
    return np.array(point)


def sampling_box(lower, upper):
    """Finite box for restart seeds: the limits, with [-π, π] where unbounded.  A bound beyond
    ±SAMPLING_BOUND (URDF files write ±1e16 for "no limit") counts as unbounded here."""
    lower, upper = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
    lo = np.where(np.abs(lower) <= SAMPLING_BOUND, lower, -math.pi)
    hi = np.where(np.abs(upper) <= SAMPLING_BOUND, upper, math.pi)
    lo = np.minimum(np.maximum(lo, lower), upper)
    hi = np.maximum(np.minimum(hi, upper), lo)
    return lo, hi


def box_point(lo, hi, unit):
    """The point of the box [lo, hi] at ``unit`` ∈ [0, 1)^n."""
    return lo + unit * (hi - lo)
