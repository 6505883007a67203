"""The TriPed leg and the three-legged TriPed of TriP's manual (tutorial 1.3.1).

Each leg's closed chain is a gimbal (virtual ``rx, ry, rz``) pushed by two swing motors through two
rods of length ``RADIUS`` with ball joints at both ends: each rod gives one closure equation
``|c_i(gimbal) - p_i(swing)|² - RADIUS² = 0`` (the pairing of sphere centres and lever tips is the
manual's).  Two equations do not fix three gimbal angles, so the model needs a rule for the third:

* ``closure_rule="cardan"`` (default): the gimbal is a Cardan joint, ``rz = 0``; the three
  equations are solved by tripgen's Gauss–Newton from the warm start (``ClosureEquation``), which
  C can be generated for.  It reproduces TriP where both swings are 0; elsewhere TriP's arbitrary
  pick on the one-dimensional solution set puts the foot 4 cm away (median; up to 0.5 m).
* ``closure_rule="trip"``: TriP 1.0.4's own choice, the point IPOPT reaches from the gimbal at zero
  on the least-squares closure; reproduces TriP's numbers exactly but is Python only.

The virtual chain has 4 coordinates (gimbal and knee), the mechanism 3 (two swings and the knee
``extend_joint``).  Angles in radians, lengths in metres.
"""
from math import radians

import casadi
import numpy as np

from ..model import ClosureEquation, KinematicGroup, Robot, Transformation
from ..utility import (get_translation, hom_rotation, hom_translation_matrix,
                       x_axis_rotation_matrix, y_axis_rotation_matrix, z_axis_rotation_matrix)

RADIUS = 0.11
# Each lever turns away from its dead point (rod and lever in line): the right lever's lies at
# swing_right = -0.57 (swing_left = 0) to -0.415 (swing_left = 0.3), the left's mirrors it, so
# inside these limits the swings are a function of the gimbal; they cover TriP's reference motion
# (swing_left -1.02...-0.04, swing_right 0.01...0.90, extend -0.33...-0.19).  Near the far corner
# (both swings large) the rods cannot reach: such states are closure errors.
SWING_LEFT_LIMITS = (-1.1, 0.3)
SWING_RIGHT_LIMITS = (-0.3, 1.1)
EXTEND_LIMITS = (-0.5, 1.2)
CLOSURE_RULES = ("cardan", "trip")


def sphere_centers(r_x, r_y, r_z):
    """The rods' ball centres on the gimbal body, in the leg's base frame."""
    gimbal = hom_translation_matrix(t_x=0.265, t_y=0, t_z=0.014) @ hom_rotation(
        x_axis_rotation_matrix(r_x) @ y_axis_rotation_matrix(r_y) @ z_axis_rotation_matrix(r_z))
    c_1 = gimbal @ hom_translation_matrix(t_x=0.015, t_y=0.029, t_z=-0.0965)
    c_2 = gimbal @ hom_translation_matrix(t_x=0.015, t_y=-0.029, t_z=-0.0965)
    return get_translation(c_1), get_translation(c_2)


def _lever_tip(theta, y_offset, mount_degrees):
    mount = hom_translation_matrix(t_x=0.139807669447128, t_y=y_offset, t_z=-0.051) @ \
        hom_rotation(z_axis_rotation_matrix(radians(mount_degrees)))
    return get_translation(mount @ hom_rotation(z_axis_rotation_matrix(theta))
                           @ hom_translation_matrix(t_x=0.085, t_y=0, t_z=-0.0245))


def intersection_left(theta):
    """The left lever's tip for swing angle ``theta``."""
    return _lever_tip(theta, 0.0549998406976098, -345.0)


def intersection_right(theta):
    """The right lever's tip for swing angle ``theta``."""
    return _lever_tip(theta, -0.0549998406976098, -15.0)


def rod_residuals(rx, ry, rz, swing_left, swing_right):
    """The two rod closure equations (m²); zero where the rods fit."""
    c_1, c_2 = sphere_centers(rx, ry, rz)
    d_1 = c_1 - intersection_left(swing_right)
    d_2 = c_2 - intersection_right(swing_left)
    return [d_1.T @ d_1 - RADIUS ** 2, d_2.T @ d_2 - RADIUS ** 2]


def _cardan_closure(gimbal, left, right):
    def residual(virtual, actuated):
        g = virtual[gimbal]
        return rod_residuals(g["rx"], g["ry"], g["rz"], actuated[left], actuated[right]) + [g["rz"]]
    return ClosureEquation(residual)


class _TripMappings:
    """TriP 1.0.4's IPOPT mappings (Python only): least squares of the squared rod residuals.

    As TriP's: swing → gimbal starts from the gimbal at zero; gimbal → swing starts from the tip
    (``tips``: the group's swing names → values, TriP's ``mapping_argument``) or from zero,
    adds the continuity term |tip − swing|² where a tip is given, and keeps
    ``swing_left · swing_right <= 0`` -- so, as in TriP, a state whose swings share a sign does
    not round-trip (tripgen's Cardan rule has neither restriction)."""

    def __init__(self, gimbal, left, right):
        self.gimbal, self.left, self.right = gimbal, left, right
        v, a = casadi.SX.sym("v", 3), casadi.SX.sym("a", 2)
        tip, weight = casadi.SX.sym("tip", 2), casadi.SX.sym("weight")
        r = rod_residuals(v[0], v[1], v[2], a[0], a[1])
        objective = r[0] ** 2 + r[1] ** 2
        opts = {"ipopt.print_level": 0, "print_time": 0, "ipopt.sb": "yes"}
        self._to_virtual = casadi.nlpsol("swing_to_gimbal", "ipopt",
                                         {"x": v, "f": objective, "p": a}, opts)
        self._to_actuated = casadi.nlpsol(
            "gimbal_to_swing", "ipopt",
            {"x": a, "f": objective + weight * casadi.sumsqr(tip - a),
             "p": casadi.vertcat(v, tip, weight), "g": a[0] * a[1]}, opts)

    def __deepcopy__(self, memo):
        return self

    def swing_to_gimbal(self, state, tips=None):
        x = self._to_virtual(x0=[0, 0, 0], p=[state[self.left], state[self.right]])["x"]
        x = np.array(x).ravel()
        return {self.gimbal: {"rx": x[0], "ry": x[1], "rz": x[2]}}

    def gimbal_to_swing(self, state, tips=None):
        g = state[self.gimbal]
        tip = [float(tips[self.left]), float(tips[self.right])] if tips else [0.0, 0.0]
        x = self._to_actuated(x0=tip, p=[g["rx"], g["ry"], g["rz"], *tip, 1.0 if tips else 0.0],
                              ubg=0)["x"]
        x = np.array(x).ravel()
        return {self.left: x[0], self.right: x[1]}


def leg_model(leg_number=None, closure_rule="cardan"):
    """The objects of one leg; ``leg_number`` 0, 1, 2 prefixes names with ``leg_N_`` and turns
    the leg by ``-120°·N`` about z (the full TriPed), None gives the manual's single leg."""
    if closure_rule not in CLOSURE_RULES:
        raise ValueError(f"triped: closure_rule must be one of {CLOSURE_RULES}, got "
                         f"{closure_rule!r}")
    prefix = "" if leg_number is None else f"leg_{leg_number}_"
    chain = []
    if leg_number is not None:
        chain.append(Transformation(prefix + "leg_rotation", {"rz": -radians(120) * leg_number}))
    a_ccs_p_trans = Transformation(prefix + "A_ccs_P_trans", {"tx": 0.265, "tz": 0.014},
                                   parent=chain[-1] if chain else None)
    gimbal = Transformation(prefix + "gimbal_joint", {"rx": 0, "ry": 0, "rz": 0},
                            ["rx", "ry", "rz"], parent=a_ccs_p_trans)
    chain += [a_ccs_p_trans, gimbal]
    left, right = prefix + "swing_left", prefix + "swing_right"
    swing = {left: 0.0, right: 0.0}
    limits = {left: SWING_LEFT_LIMITS, right: SWING_RIGHT_LIMITS}
    if closure_rule == "cardan":
        closed_chain = KinematicGroup(prefix + "closed_chain", chain, swing,
                                      closure=_cardan_closure(gimbal.get_name(), left, right),
                                      actuated_limits=limits)
    else:
        maps = _TripMappings(gimbal.get_name(), left, right)
        closed_chain = KinematicGroup(prefix + "closed_chain", chain, swing, maps.swing_to_gimbal,
                                      maps.gimbal_to_swing, actuated_limits=limits)
    a_p_ll = Transformation(prefix + "A_P_LL", {"tx": 1.640, "tz": -0.037}, parent=closed_chain)
    zero = Transformation(prefix + "zero_angle_convention", {"ry": radians(-3)}, parent=a_p_ll)
    extend = Transformation(prefix + "extend_joint", {"ry": 0}, ["ry"], parent=zero,
                            limits={"ry": EXTEND_LIMITS})
    foot = Transformation(prefix + "A_LL_Joint_FCS", {"tx": -1.5}, parent=extend)
    return [closed_chain, a_p_ll, zero, extend, foot]


def triped_leg(closure_rule="cardan"):
    """One TriPed leg: actuated ``swing_left, swing_right, extend_joint_ry``; foot
    ``A_LL_Joint_FCS``."""
    return Robot(leg_model(None, closure_rule))


def triped(closure_rule="cardan"):
    """The three-legged TriPed: 9 actuated coordinates, feet ``leg_N_A_LL_Joint_FCS``."""
    return Robot(leg_model(0, closure_rule) + leg_model(1, closure_rule)
                 + leg_model(2, closure_rule))


__all__ = ["RADIUS", "leg_model", "rod_residuals", "triped", "triped_leg"]
