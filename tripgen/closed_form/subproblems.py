"""The canonical geometric subproblems of closed-form inverse kinematics (Paden-Kahan; the
numbering of IK-Geo, Elias and Wen), on unit axes ``k`` through the origin, with ``R(k, θ)`` the
rotation by ``θ`` about ``k``. Each returns every solution; where none exists exactly, the
least-squares one, marked inexact.

1. ``R(k, θ) p1 = p2``                          -- one θ
2. ``R(k1, θ1) p1 = R(k2, θ2) p2``              -- up to two (θ1, θ2)
3. ``|R(k, θ) p1 - p2| = d``                    -- up to two θ
4. ``hᵀ R(k, θ) p = d``                         -- up to two θ
"""
import math

import numpy as np

from ..constants import CLOSED_FORM
from ..frames import axis_rotation

# relative residual below which a solution counts as exact, the motion below which an angle is free
# and the miss below which two angles are the tangent's one (the C runtime's, in double)
EXACT = CLOSED_FORM["exact"]["double"]
FREE = CLOSED_FORM["free"]["double"]
TANGENT = CLOSED_FORM["tangent"]["double"]
# below this a vector's length is no direction (TGRT_CF_TINY of tgrt_closed_internal.h)
TINY = 1e-30


def rotation(k, theta):
    return axis_rotation(k, theta)


def sp1(p1, p2, k):
    """``(θ, exact)`` with ``R(k, θ) p1`` closest to ``p2``; θ = 0 where either lies on the axis
    (every angle is as close: atan2 of ±0 would give ±π)."""
    a = p1 - np.dot(k, p1) * k
    b = p2 - np.dot(k, p2) * k
    y, x = float(np.dot(k, np.cross(a, b))), float(np.dot(a, b))
    theta = math.atan2(y, x) if math.hypot(x, y) > TINY else 0.0
    scale = max(1.0, float(np.linalg.norm(p1)), float(np.linalg.norm(p2)))
    exact = np.linalg.norm(rotation(k, theta) @ p1 - p2) <= EXACT * scale
    return theta, bool(exact)


def harmonic(h, p, k):
    """``(a, b, c)`` with ``hᵀ R(k, θ) p = a cos θ + b sin θ + c`` (tgrt_cf_harmonic)."""
    kp = float(np.dot(k, p))
    return (float(np.dot(h, p - kp * k)), float(np.dot(h, np.cross(k, p))),
            float(np.dot(h, k)) * kp)


def _size(v):
    """|v| bounded from above within √3 (tgrt_cf_size)."""
    return abs(float(v[0])) + abs(float(v[1])) + abs(float(v[2]))


def sp4_branches(h, p, k, d, d_size=0.0):
    """``([θ ...], exact, free)`` with ``hᵀ R(k, θ) p = d``: two, or one at the tangent (also
    where the two lie closer than rounding decides: their middle misses by at most TANGENT of the
    terms it is rounded from, ``d_size`` those of d), else the θ nearest to it; ``free``:
    ``hᵀ R p`` moves by at most FREE as θ turns, so any θ solves it as well (a singular branch,
    θ = 0; the caller chooses). tgrt_sp4's rules."""
    a, b, c = harmonic(h, p, k)
    r = math.hypot(a, b)
    target = d - c
    scale = max(1.0, abs(d), r + abs(c))
    if r <= FREE * scale:
        return [0.0], abs(target) <= EXACT * scale, True
    base = math.atan2(b / r, a / r)
    if r - abs(target) <= TANGENT * max(_size(h) * _size(p), abs(d), d_size):
        return ([base if target > 0 else base + math.pi], abs(target) - r <= EXACT * scale,
                False)
    # acos(target / r), as atan2 (well conditioned near the tangent; tgrt_subproblems.c's form)
    spread = math.atan2(math.sqrt((r - target) * (r + target)) / r, target / r)
    return [base + spread, base - spread], True, False


def sp4(h, p, k, d, d_size=0.0):
    """``([θ ...], exact)`` with ``hᵀ R(k, θ) p = d``: two (or one at the tangent), else the θ
    nearest to it (:func:`sp4_branches` without its ``free``)."""
    angles, exact, _ = sp4_branches(h, p, k, d, d_size)
    return angles, exact


def sp3(p1, p2, k, d, squared=False):
    """``([θ ...], exact)`` with ``|R(k, θ) p1 - p2| = d`` (``squared``: d is d², as
    tgrt_sp3 takes it)."""
    # |R p1 - p2|² = |p1|² + |p2|² - 2 p2ᵀ R p1
    d2 = d if squared else d * d
    squares = float(np.dot(p1, p1)) + float(np.dot(p2, p2))
    return sp4(p2, p1, k, 0.5 * (squares - d2), 0.5 * (squares + d2))


def sp2(p1, p2, k1, k2):
    """``([(θ1, θ2) ...], exact)`` with ``R(k1, θ1) p1 = R(k2, θ2) p2`` (k1, k2 not parallel):
    the common vector x has k1ᵀx = k1ᵀp1, k2ᵀx = k2ᵀp2 and |x| = |p1|."""
    c = float(np.dot(k1, k2))
    cross = np.cross(k1, k2)
    s2 = float(np.dot(cross, cross))
    u1, u2 = float(np.dot(k1, p1)), float(np.dot(k2, p2))
    alpha = (u1 - c * u2) / s2
    beta = (u2 - c * u1) / s2
    base = alpha * k1 + beta * k2
    rest = 0.5 * (float(np.dot(p1, p1)) + float(np.dot(p2, p2))) - float(np.dot(base, base))
    scale = max(1.0, float(np.dot(p1, p1)))
    exact = rest >= -EXACT * scale
    gammas = [0.0] if rest <= EXACT * scale else [math.sqrt(rest / s2), -math.sqrt(rest / s2)]
    solutions = []
    for gamma in gammas:
        x = base + gamma * cross
        solutions.append((sp1(p1, x, k1)[0], sp1(p2, x, k2)[0]))
    return solutions, exact and abs(np.linalg.norm(p1) - np.linalg.norm(p2)) <= EXACT * scale
