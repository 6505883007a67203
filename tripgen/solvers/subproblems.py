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

# relative residual below which a solution counts as exact (tgrt_closed.c's, in double)
EXACT = CLOSED_FORM["exact"]["double"]


def rotation(k, theta):
    return axis_rotation(k, theta)


def sp1(p1, p2, k):
    """``(θ, exact)`` with ``R(k, θ) p1`` closest to ``p2``."""
    a = p1 - np.dot(k, p1) * k
    b = p2 - np.dot(k, p2) * k
    theta = math.atan2(float(np.dot(k, np.cross(a, b))), float(np.dot(a, b)))
    scale = max(1.0, float(np.linalg.norm(p1)), float(np.linalg.norm(p2)))
    exact = np.linalg.norm(rotation(k, theta) @ p1 - p2) <= EXACT * scale
    return theta, bool(exact)


def sp4(h, p, k, d):
    """``([θ ...], exact)`` with ``hᵀ R(k, θ) p = d``: two (or one at the tangent), else the θ
    nearest to it."""
    kp = float(np.dot(k, p))
    perpendicular = p - kp * k
    a = float(np.dot(h, perpendicular))
    b = float(np.dot(h, np.cross(k, p)))
    c = float(np.dot(h, k)) * kp
    r = math.hypot(a, b)
    target = d - c
    base = math.atan2(b, a)
    scale = max(1.0, abs(d), r + abs(c))
    if r <= EXACT * scale:
        return [0.0], abs(target) <= EXACT * scale
    if abs(target) >= r:     # (tgrt_closed.c's rule: at the tangent, one angle)
        return [base if target > 0 else base + math.pi], abs(abs(target) - r) <= EXACT * scale
    # acos(target / r), as atan2 (well conditioned near the tangent; tgrt_closed.c's form)
    spread = math.atan2(math.sqrt((r - target) * (r + target)), target)
    if spread <= EXACT:
        return [base], True
    return [base + spread, base - spread], True


def sp3(p1, p2, k, d):
    """``([θ ...], exact)`` with ``|R(k, θ) p1 - p2| = d``."""
    # |R p1 - p2|² = |p1|² + |p2|² - 2 p2ᵀ R p1
    return sp4(p2, p1, k, 0.5 * (float(np.dot(p1, p1)) + float(np.dot(p2, p2)) - d * d))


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
