"""TriP's conventions that TriP code relies on (issue: TriP code ports by changing imports):
quaternions keep the sign of their computation as in TriP and SciPy, and every group lists its
children by name. Reference figures are those of TriP 1.0.4's own tests."""
import numpy as np
import pytest

from tripgen import Transformation, KinematicGroup
from tripgen.robots import triped
from tripgen.utility import Rotation

# (extrinsic xyz Euler angles, scalar-first quaternion), from SciPy via TriP's tests
FROM_EULER = [
    ([1, 2, 3], [0.4359528440735657, -0.7182870182434115, 0.3106224510657039, 0.44443511344300074]),
    ([1, 0, 0], [0.8775825618903728, 0.479425538604203, 0.0, 0.0]),
    ([-2.018987322821037, -2.477643741973166, -1.7329756283622468],
     [-0.4975785988500945, -0.562138163026927, -0.1155880687282515, -0.6504272611159234]),
    ([1.7518638481261277, -1.4762648402511551, 2.783050177056892],
     [-0.4241491835815902, 0.5252649613496548, 0.482281714511987, 0.5582101201991901]),
]
# (rotation matrix, scalar-first quaternion): a negative w where the pivot is a diagonal entry
FROM_MATRIX = [
    ([[0.41198224566568303, -0.8337376517741568, -0.3676304629248995],
      [-0.058726644927620864, -0.4269176212762076, 0.902381585483331],
      [-0.9092974268256819, -0.35017548837401474, -0.2248450953661529]],
     [-0.43595284407356566, 0.7182870182434113, -0.31062245106570385, -0.4444351134430007]),
    ([[1., 0., 0.], [0., 0.54030231, -0.84147098], [0., 0.84147098, 0.54030231]],
     [0.8775825618903726, 0.47942553860420295, 0.0, 0.0]),
    ([[0.80573183, 0.00708378, -0.59223816], [-0.59170947, -0.0342715, -0.80542248],
      [-0.02600233, 0.99938745, -0.02342209]],
     [0.6610669854921286, 0.6825367059399726, -0.2141370877143812, -0.22644953831298634]),
]


@pytest.mark.parametrize("angles, quat", FROM_EULER)
def test_euler_quaternions_keep_the_sign_of_their_computation(angles, quat):
    assert np.allclose(Rotation.from_euler("xyz", angles).as_quat(), quat)
    assert np.allclose(Rotation.from_euler("xyz", np.degrees(angles), degrees=True).as_quat(), quat)


@pytest.mark.parametrize("matrix, quat", FROM_MATRIX)
def test_matrix_quaternions_keep_the_sign_of_their_pivot(matrix, quat):
    rotation = Rotation.from_matrix(np.array(matrix))
    assert np.allclose(rotation.as_quat(), quat)
    assert np.allclose(rotation.as_matrix(), matrix, atol=1e-7)


def test_intrinsic_euler_is_the_product_in_the_other_order():
    angles = [0.3, -0.5, 0.7]
    intrinsic = Rotation.from_euler("XYZ", angles).as_matrix()
    extrinsic_reversed = Rotation.from_euler("xyz", angles[::-1]).as_matrix()
    x, y, z = (Rotation.from_euler("xyz", [a if i == k else 0.0 for i in range(3)]).as_matrix()
               for k, a in enumerate(angles))
    assert np.allclose(intrinsic, x @ y @ z) and not np.allclose(intrinsic, extrinsic_reversed)


def test_every_group_of_the_triped_lists_its_children_as_trip_does():
    children = sorted(group.children for group in triped().get_groups().values())
    expected = sorted(names for leg in range(3) for names in (
        [f"leg_{leg}_A_P_LL"], [f"leg_{leg}_A_LL_Joint_FCS"], [],
        [f"leg_{leg}_zero_angle_convention"], [f"leg_{leg}_extend_joint"]))
    assert children == expected


def test_a_group_given_a_parent_is_its_child():
    base = Transformation("base", {"tz": 1.0})
    joint = Transformation("joint", {"rz": 0.0}, ["rz"])
    KinematicGroup("arm", [joint], {"q": 0.0},
                   actuated_to_virtual=lambda a: {"joint": {"rz": a["q"]}},
                   virtual_to_actuated=lambda v: {"q": v["joint"]["rz"]}, parent=base)
    tip = Transformation("tip", {"tx": 0.5}, parent=joint)
    assert base.children == ["arm"] and joint.children == ["tip"] and tip.children == []


def test_trip_code_ports_by_its_import_prefix():
    import tripgen.trip as trip
    from tripgen.trip import Robot, Utility, forward_kinematics, urdf_parser
    from tripgen.trip.KinematicGroup import KinematicGroup as Group, Transformation as Trafo
    from tripgen.trip.Solver import CCDSolver, SimpleInvKinSolver
    from tripgen.trip.Utility import Rotation as R, get_translation
    from tripgen.trip.robots.excavator_rr import closure_excavator, geometric_excavator
    from tripgen.trip.robots.triped import triped as three_legs
    from tripgen.trip.robots.triped_leg import triped_leg
    # as in TriP's package: Robot is the class, Utility and urdf_parser are modules
    assert isinstance(Robot, type) and Utility.Rotation is R and callable(urdf_parser.from_urdf)
    assert trip.Transformation is Trafo and trip.KinematicGroup is Group
    assert trip.SimpleInvKinSolver is SimpleInvKinSolver and trip.CCDSolver is CCDSolver
    assert len(three_legs.actuated_names) == 9 and len(triped_leg.actuated_names) == 3
    assert geometric_excavator.actuated_names and closure_excavator.actuated_names
    first = trip.Transformation(name="first", values={"tx": 0}, state_variables=["tx"])
    second = trip.Transformation(name="second", parent=first, values={"ty": 0},
                                 state_variables=["ty"])
    robot = trip.Robot([first, second])
    assert robot.get_actuated_state() == {"first_tx": 0, "second_ty": 0}
    robot.set_actuated_state({"first_tx": 1.0, "second_ty": 2.0})
    assert np.allclose(get_translation(forward_kinematics(robot, "second")), [1.0, 2.0, 0.0])


@pytest.mark.parametrize("target, to_align", [
    ([1, 2, 3], [4, 5, 6]), ([1, 0, 0], [0, 1, 0]), ([1, 0, 0], [-1, 0, 0]),
    ([0, 0, 1], [0, 0, -1]), ([0, 1, 4], [0, -1, -4]), ([-3, 1, 4], [3, -1, -4]),
    ([8, 9, 3], [8, 9, 3])])
def test_align_vectors_turns_a_row_vector_onto_another_by_a_rotation(target, to_align):
    from tripgen.trip.urdf_parser import align_vectors
    target = np.array(target, float) / np.linalg.norm(target)
    to_align = np.array(to_align, float) / np.linalg.norm(to_align)
    rotation = align_vectors(target, to_align)
    assert np.allclose(to_align @ rotation, target)
    # a rotation also for opposite vectors (TriP returns -I there, a reflection)
    assert np.allclose(rotation @ rotation.T, np.eye(3)) and np.isclose(np.linalg.det(rotation), 1)


def test_xml_that_is_not_well_formed_is_also_elementtrees_parse_error(tmp_path):
    from xml.etree.ElementTree import ParseError
    from tripgen.errors import URDFError
    from tripgen.trip.urdf_parser import from_urdf
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="r">\n  <link name="a">\n</robot>\n')
    with pytest.raises(ParseError) as caught:
        from_urdf(str(bad))
    assert isinstance(caught.value, URDFError) and f"{bad}:3" in str(caught.value)
    invalid = tmp_path / "invalid.urdf"
    invalid.write_text('<robot name="r"><link name="a"/><link name="b"/><joint type="revolute">'
                       '<parent link="a"/><child link="b"/></joint></robot>')
    with pytest.raises(ValueError) as caught:
        from_urdf(str(invalid))
    assert not isinstance(caught.value, ParseError)


# TriP 1.0.4's own mappings on states of its reference motion: (swings, TriP's gimbal, TriP's
# gimbal -> swing without a tip, with the swings as the tip); without a tip its least squares
# may land a whole number of turns away (0.86101 -> 32.27693), which the rule reproduces
TRIP_LEG_MAPPINGS = [
    ([-0.30789, 0.53685], [0.11327162004049142, -0.006356450329461131, 0.05156454923493244],
     [-0.30790226403486, 0.536856618167822], [-0.3078900041269559, 0.5368500023184397]),
    ([-0.69661, 0.86101], [0.07536445154948172, 0.5241858676326, -0.018424737652901067],
     [-0.6966159282804385, 32.27693498314641], [-0.6966100014496872, 0.8610100010551166]),
    ([-0.28673, 0.01218], [-0.1524926877574788, -0.31311849180068396, -0.08336413796848108],
     [-0.2867316866132019, 0.012415019559578105], [-0.28673000324285547, 0.012180104480339588]),
    ([-0.66028, 0.77869], [0.056832757540628165, 0.42169340949496836, -0.01244267706891715],
     [-0.6602868638395116, 4.568101612638907], [-0.6602800018981431, 0.7786900016081795]),
]


@pytest.mark.parametrize("swings, gimbal, back, back_from_tip", TRIP_LEG_MAPPINGS)
def test_the_trip_closure_rule_reproduces_trips_mappings_both_ways(swings, gimbal, back,
                                                                   back_from_tip):
    robot = triped(closure_rule="trip")
    group = robot.get_groups()["leg_0_closed_chain"]
    names = ["leg_0_swing_left", "leg_0_swing_right"]
    group.set_actuated_state(dict(zip(names, swings)))
    found = group.get_virtual_state()["leg_0_gimbal_joint"]
    assert np.allclose([found["rx"], found["ry"], found["rz"]], gimbal, atol=1e-12)
    virtual = {"leg_0_gimbal_joint": dict(zip(("rx", "ry", "rz"), gimbal))}
    group.set_virtual_state(virtual)
    assert np.allclose([group.get_actuated_state()[n] for n in names], back, atol=1e-9)
    # the tip as TriP passes it: mapping_argument {group: [tip]}
    robot.pass_group_arg_v_to_a({"leg_0_closed_chain": [dict(zip(names, swings))]})
    group = robot.get_groups()["leg_0_closed_chain"]
    group.set_virtual_state(virtual)
    assert np.allclose([group.get_actuated_state()[n] for n in names], back_from_tip, atol=1e-9)
