"""Validation of IK targets, weights and seeds: errors name what is wrong."""
import math

import numpy as np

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
        rotation = pose[:3, :3]
        if not np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-6) or \
                np.linalg.det(rotation) < 0 or not np.allclose(pose[3], [0, 0, 0, 1]):
            raise ModelError(f"{owner}: the target's upper-left 3x3 block is not a rotation "
                             f"(or its last row is not 0 0 0 1)")
    return pose, has_orientation


def parse_weights(weights, orientation, owner):
    """Six non-negative finite weights; default full pose or position only."""
    if weights is None:
        return np.array(FULL_POSE if orientation else POSITION_ONLY)
    try:
        array = np.array(weights, dtype=float).reshape(6)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}: weights must be six numbers (vx vy vz wx wy wz), got "
                         f"{weights!r}") from None
    if not np.all(np.isfinite(array)) or np.any(array < 0) or not np.any(array > 0):
        raise ModelError(f"{owner}: weights must be finite, non-negative and not all zero, got "
                         f"{array.tolist()}")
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
    """Finite box for restart seeds: the limits, with [-π, π] where unbounded."""
    lo = np.where(np.isfinite(lower), lower, -math.pi)
    hi = np.where(np.isfinite(upper), upper, math.pi)
    return lo, np.maximum(hi, lo)
