"""The hydraulic excavator arm of TriP's manual, two ways.

Two groups, each a hinge driven by a hydraulic cylinder of length ``a_i`` that closes a triangle:

* group 1: sides ``l_1`` (along the boom) and ``l_2`` (down from the hinge), with the triangle
  angle ``π/2 − q_1`` between them, so ``a_1² = l_1² + l_2² − 2·l_1·l_2·sin(q_1)``;
* group 2: sides ``l_3`` (back along the boom) and ``l_4`` (along the stick), with the angle
  ``−q_2``, so ``a_2² = l_3² + l_4² − 2·l_3·l_4·cos(q_2)``.

``geometric_excavator`` writes both mappings from these triangles (true inverses of each other,
unlike the manual's, which miss the ``π/2 −`` of group 1); ``closure_excavator`` states the same
triangles as closure equations (anchor-point distance minus cylinder length) and lets tripgen solve
them.  Both mappings are casadi-traceable.  Cylinder lengths are limited to a range where the
triangles exist; angles in radians, lengths in metres.
"""
from math import radians

import numpy as np

from ..model import ClosureEquation, KinematicGroup, Robot, Transformation
from ..utility import get_translation, hom_rotation, hom_translation_matrix, y_axis_rotation_matrix

L_1, L_2, L_3, L_4, L_5 = 1.0, 0.7, 1.2, 0.4, 1.7
A_1_LIMITS = (0.45, 1.6)
A_2_LIMITS = (0.85, 1.55)


def _chain():
    joint_1 = Transformation("q_1", {"ry": 0.0}, ["ry"])
    link_1 = Transformation("link_1", {"tx": L_1 + L_3 + 0.4}, parent=joint_1)
    joint_2 = Transformation("q_2", {"ry": radians(-90)}, ["ry"])
    link_2 = Transformation("link_2", {"tx": L_5}, parent=joint_2)
    return [joint_1, link_1], [joint_2, link_2]


def _initial():
    # the cylinder lengths of the chain's initial angles q_1 = 0, q_2 = -π/2
    return {"a_1": float(np.sqrt(L_1 ** 2 + L_2 ** 2))}, \
           {"a_2": float(np.sqrt(L_3 ** 2 + L_4 ** 2))}


def q_to_a_1(state, tips=None):
    return {"a_1": np.sqrt(L_1 ** 2 + L_2 ** 2 - 2 * L_1 * L_2 * np.sin(state["q_1"]["ry"]))}


def a_to_q_1(state, tips=None):
    triangle = np.arccos((L_1 ** 2 + L_2 ** 2 - state["a_1"] ** 2) / (2 * L_1 * L_2))
    return {"q_1": {"ry": np.pi / 2 - triangle}}


def q_to_a_2(state, tips=None):
    return {"a_2": np.sqrt(L_3 ** 2 + L_4 ** 2 - 2 * L_3 * L_4 * np.cos(state["q_2"]["ry"]))}


def a_to_q_2(state, tips=None):
    return {"q_2": {"ry": -np.arccos((L_3 ** 2 + L_4 ** 2 - state["a_2"] ** 2) / (2 * L_3 * L_4))}}


def geometric_excavator():
    """The excavator with closed-form triangle mappings."""
    (chain_1, chain_2), (a_1, a_2) = _chain(), _initial()
    group_1 = KinematicGroup("geometric group 1", chain_1, a_1, a_to_q_1, q_to_a_1,
                             actuated_limits={"a_1": A_1_LIMITS})
    group_2 = KinematicGroup("geometric group 2", chain_2, a_2, a_to_q_2, q_to_a_2,
                             parent=group_1, actuated_limits={"a_2": A_2_LIMITS})
    return Robot([group_1, group_2])


def _closure_1(virtual, actuated):
    # boom anchor l_1 along the rotated boom, base anchor l_2 below the hinge
    boom = get_translation(hom_rotation(y_axis_rotation_matrix(virtual["q_1"]["ry"]))
                           @ hom_translation_matrix(t_x=L_1))
    gap = boom - np.array([0.0, 0.0, -L_2])
    return [gap.T @ gap - actuated["a_1"] ** 2]


def _closure_2(virtual, actuated):
    # stick anchor l_4 along the rotated stick, boom anchor l_3 along the boom's x axis
    stick = get_translation(hom_rotation(y_axis_rotation_matrix(virtual["q_2"]["ry"]))
                            @ hom_translation_matrix(t_x=L_4))
    gap = stick - np.array([L_3, 0.0, 0.0])
    return [gap.T @ gap - actuated["a_2"] ** 2]


def closure_excavator():
    """The excavator whose mappings tripgen derives from the triangles' closure equations."""
    (chain_1, chain_2), (a_1, a_2) = _chain(), _initial()
    group_1 = KinematicGroup("closure group 1", chain_1, a_1, closure=ClosureEquation(_closure_1),
                             actuated_limits={"a_1": A_1_LIMITS})
    group_2 = KinematicGroup("closure group 2", chain_2, a_2, closure=ClosureEquation(_closure_2),
                             parent=group_1, actuated_limits={"a_2": A_2_LIMITS})
    return Robot([group_1, group_2])
