"""The manual's excavator and TriPed programs, run with only their import lines changed.

Contract (tripgen.md §1): "The manual's excavator and TriPed programs run with only their import
lines changed."  Each program below is transcribed from trip-documentation.md into a helper
function (so that its module-level code runs when a test asks for it, not at collection) with
``trip_kinematics.*`` imports replaced by tripgen's:

    from trip_kinematics.Utility import X               ->  from tripgen.utility import X
    from trip_kinematics.KinematicGroup import ...      ->  from tripgen import KinematicGroup
    (the same for Transformation, Robot, forward_kinematics)

Everything else is the manual's text, bugs included.  Solvers (``trip_kinematics.Solver``) are
out of scope.  Reference values for the TriPed leg are the table in trip-notes.md, measured by
running TriP 1.0.4.
"""
import math
import warnings
from types import SimpleNamespace

import casadi
import numpy as np
import pytest

from tripgen import ModelWarning


def _rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def _rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _trans_x(x):
    m = np.eye(4)
    m[0, 3] = x
    return m


# =================================================================================================
# 1. The geometric excavator (manual §1.1.2 "Kinematic Groups", "The full code for the excavator")
# =================================================================================================
def geometric_excavator_program():
    # --- the manual's program; only the import lines are changed -------------------------------
    from typing import Dict
    from math import radians
    import casadi
    import numpy as np

    from tripgen.utility import hom_rotation, get_translation
    from tripgen.utility import hom_translation_matrix, y_axis_rotation_matrix
    from tripgen import KinematicGroup
    from tripgen import Transformation
    from tripgen import Robot

    l_1 = 1
    l_2 = 0.7
    l_3 = 1.2
    l_4 = 0.4
    l_5 = 1.7

    # zero conventions for the actuated joints
    a_1_offset = 0
    a_2_offset = 0

    virtual_joint_1 = Transformation(name="q_1",
                                     values={'ry': 0},
                                     state_variables=['ry'])
    link_1 = Transformation(name="link_1",
                            values={'tx': l_1+l_3+0.4},
                            parent=virtual_joint_1)
    virtual_joint_2 = Transformation(name="q_2",
                                     values={'ry': radians(-90)},
                                     state_variables=['ry'])
    link_2 = Transformation(name="link_2",
                            values={'tx': l_5},
                            parent=virtual_joint_2)

    #####
    # Direct mappings using geometric calculations #
    #####

    def geometric_q_to_a_group_1(state: Dict[str, float], tips: Dict[str, float] = None):
        # convert joint angle to triangle angle
        q_1 = radians(90) - state['q_1']['ry']
        return {'a_1': np.sqrt(l_1**2+l_2**2-2*l_1*l_2*np.cos(q_1))}

    def geometric_a_to_q_group_1(state: Dict[str, float], tips: Dict[str, float] = None):
        a_1 = state['a_1'] + a_1_offset
        return {'q_1': {'ry': np.arccos((l_1**2+l_2**2-a_1**2)/(2*l_1*l_2))}}

    def geometric_q_to_a_group_2(state: Dict[str, float], tips: Dict[str, float] = None):
        q_2 = -1 * state['q_2']['ry']  # convert joint angle to triangle angle
        return {'a_2': np.sqrt(l_3**2+l_4**2-2*l_3*l_4*np.cos(q_2))}

    def geometric_a_to_q_group_2(state: Dict[str, float], tips: Dict[str, float] = None):
        a_2 = state['a_2'] + a_2_offset
        return {'q_2': {'ry': np.arccos((l_3**2+l_4**2-a_2**2)/(2*l_3*l_4))}}

    geometric_group_1 = KinematicGroup(name="geometric group 1",
                                       virtual_chain=[virtual_joint_1, link_1],
                                       actuated_state={'a_1': 0},
                                       actuated_to_virtual=geometric_a_to_q_group_1,
                                       virtual_to_actuated=geometric_q_to_a_group_1)

    geometric_group_2 = KinematicGroup(name="geometric group 2",
                                       virtual_chain=[virtual_joint_2, link_2],
                                       actuated_state={'a_2': 0},
                                       actuated_to_virtual=geometric_a_to_q_group_2,
                                       virtual_to_actuated=geometric_q_to_a_group_2,
                                       parent=geometric_group_1)

    geometric_excavator = Robot([geometric_group_1, geometric_group_2])
    # --- end of the manual's program -------------------------------------------------------------
    return SimpleNamespace(**locals())


def build_geometric_excavator():
    """Run the program; a_1 = a_2 = 0 is outside both triangles (arccos of > 1 is NaN), so each
    group warns with a ModelWarning at construction and keeps its chain's initial state."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with np.errstate(invalid="ignore"):          # numpy's own "invalid value in arccos"
            program = geometric_excavator_program()
    model_warnings = [w for w in caught if issubclass(w.category, ModelWarning)]
    return program, model_warnings


# The manual's triangle formulas, written out independently of the program.
L1, L2, L3, L4, L5 = 1, 0.7, 1.2, 0.4, 1.7


def manual_q_1_of_a_1(a_1):
    return math.acos((L1**2 + L2**2 - a_1**2) / (2 * L1 * L2))


def manual_q_2_of_a_2(a_2):
    return math.acos((L3**2 + L4**2 - a_2**2) / (2 * L3 * L4))


def manual_a_1_of_q_1(q_1):
    return math.sqrt(L1**2 + L2**2 - 2 * L1 * L2 * math.cos(math.radians(90) - q_1))


def test_geometric_excavator_builds_with_a_model_warning_per_group():
    program, model_warnings = build_geometric_excavator()
    messages = " | ".join(str(w.message) for w in model_warnings)
    assert len(model_warnings) == 2, messages
    assert "geometric group 1" in messages and "geometric group 2" in messages
    with pytest.warns(ModelWarning):                  # the same, the pytest way
        with np.errstate(invalid="ignore"):
            geometric_excavator_program()

    robot = program.geometric_excavator
    assert robot.get_actuated_state() == {'a_1': 0.0, 'a_2': 0.0}
    # The NaN from a = 0 was not written: the chain keeps its initial values.
    virtual = robot.get_virtual_state()
    assert virtual == {'q_1': {'ry': 0.0}, 'q_2': {'ry': pytest.approx(math.radians(-90))}}
    assert {'q_1', 'link_1', 'q_2', 'link_2'} <= set(robot.get_endeffectors())
    # The caller's objects are not modified by building the Robot.
    assert program.geometric_group_1.get_actuated_state() == {'a_1': 0.0}


def test_geometric_excavator_actuated_to_virtual_follows_the_manual_formulas():
    program, _ = build_geometric_excavator()
    robot = program.geometric_excavator
    from tripgen import forward_kinematics
    robot.set_actuated_state({'a_1': 1.0, 'a_2': 1.2})
    q_1, q_2 = manual_q_1_of_a_1(1.0), manual_q_2_of_a_2(1.2)
    assert robot.get_actuated_state() == {'a_1': 1.0, 'a_2': 1.2}
    virtual = robot.get_virtual_state()
    assert virtual['q_1']['ry'] == pytest.approx(q_1, abs=1e-12)
    assert virtual['q_2']['ry'] == pytest.approx(q_2, abs=1e-12)
    assert q_1 == pytest.approx(1.2132252231493863)   # trip-notes: a = 1.0 maps to q = 1.21323

    pose = forward_kinematics(robot, 'link_2')
    assert isinstance(pose, np.ndarray) and pose.shape == (4, 4)
    assert np.all(np.isfinite(pose))
    expected = _rot_y(q_1) @ _trans_x(L1 + L3 + 0.4) @ _rot_y(q_2) @ _trans_x(L5)
    np.testing.assert_allclose(pose, expected, atol=1e-12)
    # A group's name is an end effector too: the end of its chain.
    np.testing.assert_allclose(forward_kinematics(robot, 'geometric group 2'), pose, atol=1e-15)


def test_geometric_excavator_mappings_are_not_inverses_as_written():
    # trip-notes: "a = 1.0 maps to q = 1.21323 and back to a = 0.4226".  tripgen runs the
    # manual's mappings as given; it does not (and should not) repair them.
    program, _ = build_geometric_excavator()
    robot = program.geometric_excavator
    q_1 = manual_q_1_of_a_1(1.0)
    robot.set_virtual_state({'q_1': {'ry': q_1}})
    a_1 = robot.get_actuated_state()['a_1']
    assert a_1 == pytest.approx(manual_a_1_of_q_1(q_1), abs=1e-12)
    assert a_1 == pytest.approx(0.4226, abs=1e-4)


# =================================================================================================
# 2. The closure-equation excavator (manual §1.1.2 "Using closure equations")
# =================================================================================================
def closure_excavator_program():
    # --- the manual's program; only the import lines are changed -------------------------------
    from typing import Dict
    from math import radians
    import casadi
    import numpy as np

    from tripgen.utility import hom_rotation, get_translation
    from tripgen.utility import hom_translation_matrix, y_axis_rotation_matrix
    from tripgen import KinematicGroup
    from tripgen import Transformation
    from tripgen import Robot

    l_1 = 1
    l_2 = 0.7
    l_3 = 1.2
    l_4 = 0.4
    l_5 = 1.7

    # zero conventions for the actuated joints
    a_1_offset = 0
    a_2_offset = 0

    virtual_joint_1 = Transformation(name="q_1",
                                     values={'ry': 0},
                                     state_variables=['ry'])
    link_1 = Transformation(name="link_1",
                            values={'tx': l_1+l_3+0.4},
                            parent=virtual_joint_1)
    virtual_joint_2 = Transformation(name="q_2",
                                     values={'ry': radians(-90)},
                                     state_variables=['ry'])
    link_2 = Transformation(name="link_2",
                            values={'tx': l_5},
                            parent=virtual_joint_2)

    #####
    # mappings using colsure equation solution geometric calculations #
    #####
    opts = {'ipopt.print_level': 0, 'print_time': 0}

    closure_1_state = casadi.SX.sym('cls_1_q', 3)

    cls_q_1 = hom_rotation(y_axis_rotation_matrix(closure_1_state[0]))
    cls_l_1 = hom_translation_matrix(t_x=l_1)
    cls_qs_2 = hom_rotation(y_axis_rotation_matrix(closure_1_state[1]))
    cls_a_1 = hom_translation_matrix(t_x=closure_1_state[2])
    cls_a_lz = hom_translation_matrix(t_x=a_1_offset)
    cls_1_trafo = cls_q_1 * cls_l_1 * cls_qs_2 * cls_a_1 * cls_a_lz

    cls_1_trafo_pos = get_translation(cls_1_trafo)

    c_1 = (cls_1_trafo_pos[0]-l_2)**2 + \
        cls_1_trafo_pos[1]**2 + cls_1_trafo_pos[2]**2

    def closure_q_to_a_group_1(state: Dict[str, float]):
        nlp = {'x': closure_1_state[1:], 'f': c_1, 'p': closure_1_state[0]}
        nlp_solver = casadi.nlpsol('q_to_a', 'ipopt', nlp, opts)
        solution = nlp_solver(x0=[0, 0], p=[state['q_1']['ry']])
        sol_vector = np.array(solution['x'])
        return {'a_1': sol_vector[1]}

    def closure_a_to_q_group_1(state: Dict[str, float]):
        nlp = {'x': closure_1_state[:1], 'f': c_1, 'p': closure_1_state[2]}
        nlp_solver = casadi.nlpsol('a_to_q', 'ipopt', nlp, opts)
        solution = nlp_solver(x0=[0, 0], p=[state['a_1']])
        sol_vector = np.array(solution['x'])
        return {'q_1': {'ry': sol_vector[0]}}

    closure_2_state = casadi.SX.sym('cls_2_q', 3)

    cls_q_2 = hom_rotation(y_axis_rotation_matrix(closure_2_state[0]))
    cls_l_4 = hom_translation_matrix(t_x=l_4)
    cls_qs_4 = hom_rotation(y_axis_rotation_matrix(closure_2_state[1]))
    cls_a_2 = hom_translation_matrix(t_x=closure_2_state[2])
    cls_a_2z = hom_translation_matrix(t_x=a_1_offset)
    cls_2_trafo = cls_q_2 * cls_l_4 * cls_qs_4 * cls_a_2 * cls_a_2z

    cls_2_trafo_pos = get_translation(cls_1_trafo)

    c_2 = (cls_2_trafo_pos[0]+l_3)**2 + \
        cls_2_trafo_pos[1]**2 + cls_2_trafo_pos[2]**2

    def closure_q_to_a_group_1(state: Dict[str, float]):  # noqa: F811  (the manual's name)
        nlp = {'x': closure_2_state[1:], 'f': c_2, 'p': closure_2_state[0]}
        nlp_solver = casadi.nlpsol('q_to_a', 'ipopt', nlp, opts)
        solution = nlp_solver(x0=[0, 0], p=[state['q_1']['ry']])
        sol_vector = np.array(solution['x'])
        return {'a_2': sol_vector[1]}

    def closure_a_to_q_group_1(state: Dict[str, float]):  # noqa: F811  (the manual's name)
        nlp = {'x': closure_2_state[:1], 'f': c_2, 'p': closure_2_state[2]}
        nlp_solver = casadi.nlpsol('a_to_q', 'ipopt', nlp, opts)
        solution = nlp_solver(x0=[0, 0], p=[state['a_1']])
        sol_vector = np.array(solution['x'])
        return {'q_2': {'ry': sol_vector[0]}}
    # --- end of the manual's program (it never builds a group from these mappings) -------------
    return SimpleNamespace(**locals())


def test_closure_excavator_program_defines_and_fails_only_where_the_manual_is_wrong():
    # The whole program text runs under tripgen: the utility functions accept casadi symbols.
    program = closure_excavator_program()
    assert isinstance(program.cls_1_trafo, casadi.SX) and program.cls_1_trafo.shape == (4, 4)

    # The manual composes with '*', which is casadi's ELEMENTWISE product, not a matrix product:
    # the translation column of the rotation factor is (0, 0, 0), so every translation vanishes
    # and the closure "equations" are constants (c_1 = l_2**2, c_2 = l_3**2) that cannot
    # constrain anything.  This is the manual's bug (trip-notes: "composes matrices elementwise").
    q = [0.3, -0.2, 1.1]
    elementwise = casadi.Function('f', [program.closure_1_state], [program.cls_1_trafo])(q)
    product = casadi.Function('g', [program.closure_1_state], [casadi.mtimes([
        program.cls_q_1, casadi.SX(program.cls_l_1), program.cls_qs_2, program.cls_a_1,
        casadi.SX(program.cls_a_lz)])])(q)
    np.testing.assert_allclose(np.array(elementwise)[:3, 3], 0.0)
    assert np.linalg.norm(np.array(product)[:3, 3]) > 0.5
    assert casadi.SX(program.c_1).is_constant() and float(program.c_1) == pytest.approx(0.49)
    assert casadi.SX(program.c_2).is_constant() and float(program.c_2) == pytest.approx(1.44)

    # The duplicate names: group 2's mappings overwrite group 1's (the manual's bug).
    surviving_q_to_a = program.closure_q_to_a_group_1(state={'q_1': {'ry': 0.3}})
    assert set(surviving_q_to_a) == {'a_2'}
    assert np.all(np.isfinite(np.asarray(surviving_q_to_a['a_2'], dtype=float)))

    # The reverse mapping passes a 2-element initial guess for a 1-element unknown: casadi
    # refuses it.  This is where the manual's own code fails (trip-notes: "passes wrong initial
    # guesses"), independent of tripgen.
    with pytest.raises(RuntimeError, match="x0"):
        program.closure_a_to_q_group_1({'a_1': 1.0})


# =================================================================================================
# 3. The TriPed leg (manual tutorial 1.3.1), in the order the manual's warning asks for:
#    imports + the group's virtual chain, the mappings, the group, the open chain, the Robot.
# =================================================================================================
def triped_leg_program():
    # --- the manual's program; only the import lines are changed -------------------------------
    from math import radians
    from typing import Dict
    from casadi import SX, nlpsol, vertcat
    import numpy as np

    from tripgen import KinematicGroup
    from tripgen import Transformation
    from tripgen import Robot
    from tripgen.utility import hom_translation_matrix, x_axis_rotation_matrix
    from tripgen.utility import y_axis_rotation_matrix, z_axis_rotation_matrix
    from tripgen.utility import hom_rotation, get_translation
    a_ccs_p_trans = Transformation(name='A_ccs_P_trans',
                                   values={'tx': 0.265, 'tz': 0.014})
    a_ccs_p_rot = Transformation(name='gimbal_joint',
                                 values={'rx': 0, 'ry': 0, 'rz': 0},
                                 state_variables=['rx', 'ry', 'rz'],
                                 parent=a_ccs_p_trans)

    def sphere_centers(r_x, r_y, r_z):
        """Generates the centers of the spheres used for the geometric closure equation

        Args:
            r_x (float): gimbal joint state rx
            r_y (float): gimbal joint state ry
            r_z (float): gimbal joint state rz

        Returns:
            numpy array, numpy array: Two 3D arrays containing the sphere centers
        """
        a_ccs_p_trans_m = hom_translation_matrix(
            t_x=0.265, t_y=0, t_z=0.014)
        a_ccs_p_rot_m = hom_rotation(x_axis_rotation_matrix(r_x) @
                                     y_axis_rotation_matrix(r_y) @
                                     z_axis_rotation_matrix(r_z))
        a_p_sph_1_2 = hom_translation_matrix(
            t_x=0.015, t_y=0.029, t_z=-0.0965)
        a_p_sph_2_2 = hom_translation_matrix(
            t_x=0.015, t_y=-0.029, t_z=-0.0965)

        a_ccs_ = a_ccs_p_trans_m @ a_ccs_p_rot_m
        a_c1 = a_ccs_ @ a_p_sph_1_2
        a_c2 = a_ccs_ @ a_p_sph_2_2

        return get_translation(a_c1), get_translation(a_c2)

    def intersection_left(theta):
        """calculates the desired sphere intersection point based on the left swing joint

        Args:
        theta (float): angle of the left swing joint

        Returns:
        numpy array: the sphere intersection
        """
        a_ccs_lsm_trans = hom_translation_matrix(
            t_x=0.139807669447128, t_y=0.0549998406976098, t_z=-0.051)
        a_ccs_lsm_rot = hom_rotation(z_axis_rotation_matrix(radians(-345.0)))
        a_mcs_1_joint = hom_rotation(z_axis_rotation_matrix(theta))
        a_mcs_1_sp_1_1 = hom_translation_matrix(
            t_x=0.085, t_y=0, t_z=-0.0245)

        a_ccs_sp_1_1 = a_ccs_lsm_trans @ a_ccs_lsm_rot @ a_mcs_1_joint @ a_mcs_1_sp_1_1
        return get_translation(a_ccs_sp_1_1)

    def intersection_right(theta):
        """calculates the desired sphere intersection point based on the right swing joint

        Args:
        theta (float): angle of the right swing joint

        Returns:
        numpy array: the sphere intersection
        """
        a_ccs_rsm_tran = hom_translation_matrix(
            t_x=0.139807669447128, t_y=-0.0549998406976098, t_z=-0.051)
        a_ccs_rsm_rot = hom_rotation(z_axis_rotation_matrix(radians(-15.0)))
        a_mcs_2_joint = hom_rotation(z_axis_rotation_matrix(theta))
        a_mcs_2_sp_2_1 = hom_translation_matrix(
            t_x=0.085, t_y=0, t_z=-0.0245)

        a_ccs_sp_2_1 = a_ccs_rsm_tran @ a_ccs_rsm_rot @ a_mcs_2_joint @ a_mcs_2_sp_2_1
        return get_translation(a_ccs_sp_2_1)

    def swing_to_gimbal(state: Dict[str, float], tips: Dict[str, float] = None):
        """Actuated to virtual state mapping for the TriPed legss closed subchain

        Args:
            state (Dict[str, float]): actuated state of the TriPed leg closed subchain
            tips (Dict[str, float], optional): Initial state for the closure equation solver.
                Defaults to None in which case [0,0,0] is used.

        Returns:
            Dict[str, Dict[str, float]]: the correspondding state of the virtual chain
        """
        x_0 = [0, 0, 0]
        if tips:
            x_0[2] = tips['rx']
            x_0[3] = tips['ry']
            x_0[4] = tips['rz']

        nlp = {'x': virtual_state, 'f': closing_equation, 'p': actuated_state}
        nlp_solver = nlpsol('swing_to_gimbal', 'ipopt', nlp, opts)
        solution = nlp_solver(x0=x_0,
                              p=[state['swing_left'], state['swing_right']])
        sol_vector = np.array(solution['x'])
        return {'gimbal_joint': {'rx': sol_vector[0][0],
                                 'ry': sol_vector[1][0],
                                 'rz': sol_vector[2][0]}}

    def gimbal_to_swing(state: Dict[str, Dict[str, float]], tips: Dict[str, float] = None):
        """Virtual to actuated state mapping for the TriPed legss closed subchain

        Args:
            state (Dict[str, Dict[str, float]]): virtual state of the TriPed leg closed subchain
            tips (Dict[str, float], optional): Initial state for the closure equation solver.
                Defaults to None in which case [0,0] is used.

        Returns:
            Dict[str, float]: the correspondding actuated state
        """
        x_0 = [0, 0]
        continuity = 0
        if tips:
            x_0[0] = tips['swing_left']
            x_0[1] = tips['swing_right']
            continuity = (x_0-actuated_state).T @ (x_0-actuated_state)

        nlp = {'x': actuated_state, 'f': closing_equation+continuity, 'p': virtual_state,
               'g': actuated_state[0]*actuated_state[1]}
        nlp_solver = nlpsol('gimbal_to_swing', 'ipopt', nlp, opts)
        solution = nlp_solver(x0=x_0,
                              p=[state['gimbal_joint']['rx'],
                                 state['gimbal_joint']['ry'],
                                 state['gimbal_joint']['rz']],
                              ubg=0)
        sol_vector = np.array(solution['x'])
        return {'swing_left': sol_vector[0][0], 'swing_right': sol_vector[1][0]}

    theta_left = SX.sym('theta_left')
    theta_right = SX.sym('theta_right')
    gimbal_x = SX.sym('gimbal_x')
    gimbal_y = SX.sym('gimbal_y')
    gimbal_z = SX.sym('gimbal_z')

    virtual_state = vertcat(gimbal_x, gimbal_y, gimbal_z)
    actuated_state = vertcat(theta_left, theta_right)

    opts = {'ipopt.print_level': 0, 'print_time': 0}
    RADIUS = 0.11
    c1, c2 = sphere_centers(r_x=gimbal_x, r_y=gimbal_y, r_z=gimbal_z)
    closing_equation = (((c1-intersection_left(theta_right)).T @ (c1-intersection_left(theta_right))) -
                        RADIUS**2)**2 + \
                       (((c2-intersection_right(theta_left)).T @ (c2-intersection_right(theta_left))) -
                        RADIUS**2)**2

    closed_chain = KinematicGroup(name='closed_chain',
                                  virtual_chain=[a_ccs_p_trans, a_ccs_p_rot],
                                  actuated_state={
                                      'swing_left': 0, 'swing_right': 0},
                                  actuated_to_virtual=swing_to_gimbal,
                                  virtual_to_actuated=gimbal_to_swing)

    a_p_ll = Transformation(name='A_P_LL',
                            values={'tx': 1.640, 'tz': -0.037, },
                            parent=closed_chain)
    a_ll_zero = Transformation(name='zero_angle_convention',
                               values={'ry': radians(-3)},
                               parent=a_p_ll)
    a_ll_zero_ll_joint = Transformation(name='extend_joint',
                                        values={'ry': 0},
                                        state_variables=['ry'],
                                        parent=a_ll_zero)
    a_ll_joint_fcs = Transformation(name='A_LL_Joint_FCS',
                                    values={'tx': -1.5},
                                    parent=a_ll_zero_ll_joint)

    triped_leg = Robot([closed_chain, a_p_ll, a_ll_zero, a_ll_zero_ll_joint, a_ll_joint_fcs])
    # --- end of the manual's program -------------------------------------------------------------
    return SimpleNamespace(**locals())


# trip-notes.md: TriP 1.0.4 on the TriPed leg, actuated (swing_left, swing_right, extend_joint_ry)
TRIPED_TABLE = [
    ((0.0, 0.0, 0.0), (0.0, -0.449805, 0.0), (0.443146, 0.0, -0.028251)),
    ((-0.3, 0.5, -0.2), (0.098644, -0.036579, 0.050122), (0.467200, 0.049177, -0.387519)),
    ((0.0, 0.0, 0.5), (0.0, -0.449805, 0.0), (0.257963, 0.0, 0.690489)),
]
FOOT_ROTATION_AT_ZERO = [[0.876543, 0, -0.481324], [0, 1, 0], [0.481324, 0, 0.876543]]
LEG_ACTUATED = ['swing_left', 'swing_right', 'extend_joint_ry']
TOL = 1e-5      # the table has 6 decimals and IPOPT converges loosely


@pytest.fixture(scope="module")
def leg():
    return triped_leg_program()


def gimbal_of(robot, name='gimbal_joint'):
    g = robot.get_virtual_state()[name]
    return [g['rx'], g['ry'], g['rz']]


def test_triped_leg_builds():
    robot = triped_leg_program().triped_leg          # fresh: independent of the other tests
    assert list(robot.get_actuated_state()) == LEG_ACTUATED
    assert robot.get_actuated_state() == {n: 0.0 for n in LEG_ACTUATED}
    assert {'A_ccs_P_trans', 'gimbal_joint', 'A_P_LL', 'zero_angle_convention', 'extend_joint',
            'A_LL_Joint_FCS'} <= set(robot.get_endeffectors())
    # Building the group ran swing_to_gimbal at swing = (0, 0): the table's first row.
    np.testing.assert_allclose(gimbal_of(robot), TRIPED_TABLE[0][1], atol=TOL)


@pytest.mark.parametrize("actuated, gimbal, foot", TRIPED_TABLE)
def test_triped_leg_matches_trip(leg, actuated, gimbal, foot):
    from tripgen import forward_kinematics
    robot = leg.triped_leg
    robot.set_actuated_state(dict(zip(LEG_ACTUATED, actuated)))
    assert robot.get_actuated_state() == dict(zip(LEG_ACTUATED, actuated))
    np.testing.assert_allclose(gimbal_of(robot), gimbal, atol=TOL)
    assert robot.get_virtual_state()['extend_joint'] == {'ry': actuated[2]}
    pose = forward_kinematics(robot, 'A_LL_Joint_FCS')
    assert isinstance(pose, np.ndarray) and pose.shape == (4, 4)
    np.testing.assert_allclose(pose[:3, 3], foot, atol=TOL)


def test_triped_leg_foot_rotation_at_zero(leg):
    from tripgen import forward_kinematics
    robot = leg.triped_leg
    robot.set_actuated_state({n: 0.0 for n in LEG_ACTUATED})
    pose = forward_kinematics(robot, 'A_LL_Joint_FCS')
    np.testing.assert_allclose(pose[:3, :3], FOOT_ROTATION_AT_ZERO, atol=TOL)
    np.testing.assert_allclose(pose[3], [0, 0, 0, 1])


def test_triped_leg_gimbal_to_swing_opposite_signs(leg):
    # The manual's reverse mapping constrains swing_left * swing_right <= 0, so only an
    # opposite-sign state round-trips; (-0.3, 0.5) is one.
    actuated, gimbal, _ = TRIPED_TABLE[1]
    virtual = {'gimbal_joint': dict(zip(['rx', 'ry', 'rz'], gimbal))}
    swing = leg.gimbal_to_swing(virtual)
    assert set(swing) == {'swing_left', 'swing_right'}
    np.testing.assert_allclose([swing['swing_left'], swing['swing_right']], actuated[:2],
                               atol=1e-4)     # the table's gimbal is rounded to 1e-6

    # The same through the Robot: setting the virtual gimbal state updates the actuated state.
    robot = leg.triped_leg
    robot.set_virtual_state(virtual)
    state = robot.get_actuated_state()
    np.testing.assert_allclose([state['swing_left'], state['swing_right']], actuated[:2],
                               atol=1e-4)
    np.testing.assert_allclose(gimbal_of(robot), gimbal, atol=1e-12)


# =================================================================================================
# 4. The full TriPed (manual "Building the complete robot")
# =================================================================================================
def triped_program(swing_to_gimbal, gimbal_to_swing):
    """``swing_to_gimbal`` / ``gimbal_to_swing`` stand in for TriP's
    ``from trip_robots.triped_leg import swing_to_gimbal, gimbal_to_swing``."""
    # --- the manual's program; only the import lines are changed -------------------------------
    from copy import deepcopy
    from typing import Dict
    from math import radians

    from tripgen import KinematicGroup, Transformation
    from tripgen import Robot

    def leg_model(leg_number: str):
        """Helper function that constructs each TriPed leg as a list of Transformations.

        Args:
            leg_number (str): The leg number which determines the orientation.
                                Acceptable values [0,1,2]
        """
        def rename_swing_to_gimbal(swing: Dict[str, float], tips: Dict[str, float] = None):
            swing = deepcopy(swing)
            swing['swing_left'] = swing[leg_name+'swing_left']
            swing['swing_right'] = swing[leg_name+'swing_right']
            del swing[leg_name+'swing_left']
            del swing[leg_name+'swing_right']

            if tips is not None:
                tips = deepcopy(tips)
                tips['gimbal_joint'] = tips[leg_name+'gimbal_joint']
                del tips[leg_name+'gimbal_joint']

            gimbal = swing_to_gimbal(swing, tips)

            gimbal[leg_name+'gimbal_joint'] = gimbal['gimbal_joint']
            del gimbal['gimbal_joint']

            return gimbal

        def rename_gimbal_to_swing(gimbal: Dict[str, float], tips: Dict[str, float] = None):
            gimbal = deepcopy(gimbal)
            gimbal['gimbal_joint'] = gimbal[leg_name+'gimbal_joint']
            del gimbal[leg_name+'gimbal_joint']

            if tips is not None:
                tips = deepcopy(tips)
                tips['swing_left'] = tips[leg_name+'swing_left']
                tips['swing_right'] = tips[leg_name+'swing_right']
                del tips[leg_name+'swing_left']
                del tips[leg_name+'swing_right']

            swing = gimbal_to_swing(gimbal, tips)

            swing[leg_name+'swing_left'] = swing['swing_left']
            swing[leg_name+'swing_right'] = swing['swing_right']
            del swing['swing_left']
            del swing['swing_right']

            return swing

        leg_name = 'leg_'+str(leg_number)+'_'

        leg_rotation = Transformation(name=leg_name+'leg_rotation',
                                      values={'rz': -1*radians(120)*leg_number})
        a_ccs_p_trans = Transformation(name=leg_name+'A_ccs_P_trans',
                                       values={'tx': 0.265, 'tz': 0.014},
                                       parent=leg_rotation)
        a_ccs_p_rot = Transformation(name=leg_name+'gimbal_joint',
                                     values={'rx': 0, 'ry': 0, 'rz': 0},
                                     state_variables=['rx', 'ry', 'rz'],
                                     parent=a_ccs_p_trans)

        closed_chain = KinematicGroup(name=leg_name+'closed_chain',
                                      virtual_chain=[leg_rotation,
                                                     a_ccs_p_trans, a_ccs_p_rot],
                                      actuated_state={
                                          leg_name+'swing_left': 0, leg_name+'swing_right': 0},
                                      actuated_to_virtual=rename_swing_to_gimbal,
                                      virtual_to_actuated=rename_gimbal_to_swing)

        a_p_ll = Transformation(name=leg_name+'A_P_LL',
                                values={'tx': 1.640, 'tz': -0.037, },
                                parent=closed_chain)
        a_ll_zero = Transformation(name=leg_name+'zero_angle_convention',
                                   values={'ry': radians(-3)},
                                   parent=a_p_ll)
        a_ll_zero_ll_joint = Transformation(name=leg_name+'extend_joint',
                                            values={'ry': 0},
                                            state_variables=['ry'],
                                            parent=a_ll_zero)
        a_ll_joint_fcs = Transformation(name=leg_name+'A_LL_Joint_FCS',
                                        values={'tx': -1.5},
                                        parent=a_ll_zero_ll_joint)

        return [closed_chain, a_ll_zero_ll_joint, a_ll_joint_fcs, a_p_ll, a_ll_zero]

    triped = Robot(leg_model(0)+leg_model(1)+leg_model(2))
    # --- end of the manual's program -------------------------------------------------------------
    return SimpleNamespace(**locals())


@pytest.fixture(scope="module")
def triped(leg):
    return triped_program(leg.swing_to_gimbal, leg.gimbal_to_swing).triped


def test_triped_builds_with_nine_actuated_coordinates(leg):
    triped = triped_program(leg.swing_to_gimbal, leg.gimbal_to_swing).triped   # fresh
    state = triped.get_actuated_state()
    expected = {f'leg_{n}_{joint}' for n in range(3)
                for joint in ('swing_left', 'swing_right', 'extend_joint_ry')}
    assert len(state) == 9
    assert set(state) == expected
    assert all(v == 0.0 for v in state.values())
    assert {f'leg_{n}_A_LL_Joint_FCS' for n in range(3)} <= set(triped.get_endeffectors())


def test_triped_leg_0_foot_equals_the_single_leg_foot(triped, leg):
    from tripgen import forward_kinematics
    triped.set_actuated_state({f'leg_{n}_{j}': 0.0 for n in range(3) for j in LEG_ACTUATED})
    leg.triped_leg.set_actuated_state({n: 0.0 for n in LEG_ACTUATED})
    single = forward_kinematics(leg.triped_leg, 'A_LL_Joint_FCS')
    foot_0 = forward_kinematics(triped, 'leg_0_A_LL_Joint_FCS')
    np.testing.assert_allclose(foot_0, single, atol=1e-9)
    np.testing.assert_allclose(foot_0[:3, 3], TRIPED_TABLE[0][2], atol=TOL)
    # The other legs are the same leg turned by -120° and -240° about the base z axis.
    for n in (1, 2):
        np.testing.assert_allclose(forward_kinematics(triped, f'leg_{n}_A_LL_Joint_FCS'),
                                   _rot_z(-math.radians(120) * n) @ single, atol=1e-9)


def test_triped_legs_move_independently(triped):
    from tripgen import forward_kinematics
    actuated, gimbal, foot = TRIPED_TABLE[1]
    before_1 = forward_kinematics(triped, 'leg_1_A_LL_Joint_FCS')
    triped.set_actuated_state({'leg_0_' + n: v for n, v in zip(LEG_ACTUATED, actuated)})
    np.testing.assert_allclose(gimbal_of(triped, 'leg_0_gimbal_joint'), gimbal, atol=TOL)
    np.testing.assert_allclose(forward_kinematics(triped, 'leg_0_A_LL_Joint_FCS')[:3, 3], foot,
                               atol=TOL)
    np.testing.assert_allclose(forward_kinematics(triped, 'leg_1_A_LL_Joint_FCS'), before_1,
                               atol=1e-15)
    triped.set_actuated_state({'leg_0_' + n: 0.0 for n in LEG_ACTUATED})
