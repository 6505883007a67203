"""The generated closed-form IK (<p>_ik_all_<ee>, <p>_ik_nearest_<ee>) through cffi: every
solution's FK (the generated FK) equals the target, the set equals the Python reference's
branch for branch and holds every solution a dense numeric search finds, within the limits,
and the statuses of unreachable, singular and bad targets."""
import math
import os
import re

import numpy as np
import pytest

import tripgen
from tripgen import NewtonSolver
from tripgen.cli import main
from tripgen.constants import CLOSED_FORM, Status
from tripgen.errors import GeneratedCError, ModelKeyError
from tripgen.robots import EXAMPLES, urdf_path
from tripgen.closed_form import ClosedFormSolver
from test_families import spherical_wrist_arm, tilted

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ARMS_DIR = os.path.join(ROOT, "tests", "data", "arms")
# (model, end effector, real): the shipped UR5 in both precisions and two arms shaped like
# published ones (a spherical wrist with negative axes; a wall-mounted arm with a reversed elbow
# and joints that span two turns)
ARMS = {"ur5": ("tripgen.robots:ur5", "tool0", "double"),
        "ur5 float": ("tripgen.robots:ur5", "tool0", "float"),
        "kr6": (os.path.join(ARMS_DIR, "kr6_r900.urdf"), "tool0", "double"),
        "wall cobot": (os.path.join(ARMS_DIR, "wall_cobot.urdf"), "tcp", "double"),
        "wall cobot float": (os.path.join(ARMS_DIR, "wall_cobot.urdf"), "tcp", "float"),
        # 7R arms with one joint given: the Panda (its last; seen from the tool) in both
        # precisions, an iiwa-shaped arm (its A3, in the middle)
        "panda": ("tripgen.robots:panda", "panda_hand_tcp", "double"),
        "panda float": ("tripgen.robots:panda", "panda_hand_tcp", "float"),
        "iiwa": (os.path.join(ARMS_DIR, "iiwa14.urdf"), "iiwa_link_ee", "double"),
        "iiwa float": (os.path.join(ARMS_DIR, "iiwa14.urdf"), "iiwa_link_ee", "float"),
        # a SCARA shaped like an Epson LS6 (a quill down, a tool roll, fingertips off its axis)
        "scara": (os.path.join(ARMS_DIR, "scara_ls6.urdf"), "tcp", "double"),
        "scara float": (os.path.join(ARMS_DIR, "scara_ls6.urdf"), "tcp", "float"),
        # the UR5, the KR6 and the SCARA on a base mounted at an odd angle: no axis is a
        # coordinate axis, so the C turns by Rodrigues' formula rather than in a plane
        "ur5 tilted": ("tilted:" + str(urdf_path("ur5")), "tool0", "double"),
        "kr6 tilted": ("tilted:" + os.path.join(ARMS_DIR, "kr6_r900.urdf"), "tool0", "double"),
        "scara tilted": ("tilted:" + os.path.join(ARMS_DIR, "scara_ls6.urdf"), "tcp",
                         "double")}
SIX = ["kr6", "ur5", "ur5 float", "wall cobot", "scara", "scara float", "ur5 tilted",
       "kr6 tilted", "scara tilted"]
SEVEN = {"panda": "panda_joint7", "panda float": "panda_joint7", "iiwa": "iiwa_joint_3"}
TOLERANCE = {"double": 1e-10, "float": 1e-4}


def robot_of(model):
    if model.startswith("tripgen.robots:"):
        return EXAMPLES[model.split(":")[1]]()
    return tripgen.Robot(tripgen.from_urdf(model))


@pytest.fixture(scope="module")
def compiled(tmp_path_factory):
    built = {}

    def build(arm):
        if arm not in built:
            model, ee, real = ARMS[arm]
            if model.startswith("tilted:"):
                model = tilted(model[len("tilted:"):], tmp_path_factory.mktemp("tilted"))
            out = tmp_path_factory.mktemp("cf") / arm.replace(" ", "_")
            assert main(["generate", model, "--out", str(out), "--name", "arm",
                         "--real", real]) == 0
            built[arm] = tripgen.load(str(out)), robot_of(model), ee, real
        return built[arm]
    return build


def wrapped(a, b):
    d = np.asarray(a) - np.asarray(b)
    return float(np.max(np.abs(np.arctan2(np.sin(d), np.cos(d)))))


def sample(arm, robot, rng):
    lower = np.maximum(arm.lower, -math.pi)
    upper = np.minimum(arm.upper, math.pi)
    return rng.uniform(lower, upper)


def pose_error(arm, ee, q, target):
    pose = arm.fk(ee, q)
    return max(np.abs(pose[:3, 3] - target[:3, 3]).max(), np.abs(pose[:3, :3] -
                                                              target[:3, :3]).max())


@pytest.mark.parametrize("name", SIX)
def test_every_solution_reaches_the_target_and_the_original_is_among_them(name, compiled):
    arm, robot, ee, real = compiled(name)
    assert arm.has_closed_form(ee)
    reference = ClosedFormSolver(robot, ee)
    rng = np.random.default_rng(16)
    counts = []
    for _ in range(150):
        q = sample(arm, robot, rng)
        target = arm.fk(ee, q)
        solutions = arm.ik_all(ee, target)
        counts.append(len(solutions))
        assert len(solutions) >= 1
        for s in solutions:
            assert np.all(s >= arm.lower) and np.all(s <= arm.upper)
            assert pose_error(arm, ee, s, target) < TOLERANCE[real] * 10
        assert any(wrapped(s, q) < (1e-6 if real == "double" else 1e-2) for s in solutions)
        if real == "double":
            # the Python reference, branch for branch (same order, same turns)
            python = np.array(reference.solve_all(target))
            assert python.shape == solutions.shape
            assert np.abs(python - solutions).max() < 1e-9
        # the nearest solution to the state the target came from is that state
        nearest, reached = arm.ik_nearest(ee, target, q)
        assert reached and np.abs(nearest - q).max() < (1e-7 if real == "double" else 1e-2)
    # the arms have several branches over their workspace (a SCARA: its two elbows)
    assert max(counts) >= (2 if name.startswith("scara") else 4)


@pytest.mark.parametrize("name", ["ur5", "kr6", "wall cobot", "scara", "ur5 tilted"])
def test_a_dense_numeric_search_finds_no_solution_the_closed_form_lacks(name, compiled):
    arm, robot, ee, _ = compiled(name)
    rng = np.random.default_rng(3)
    converged = 0
    for _ in range(6):
        target = arm.fk(ee, sample(arm, robot, rng))
        solutions = arm.ik_all(ee, target)
        for _ in range(40):
            # (full pose: a SCARA's numeric IK defaults to the position, four joints for three)
            found = arm.ik(ee, target, seed=rng.uniform(np.maximum(arm.lower, -7),
                                                        np.minimum(arm.upper, 7)),
                           max_restarts=0, weights=[1.0] * 6)
            if found.converged:
                converged += 1
                assert min(wrapped(found.vector, s) for s in solutions) < 1e-6
    assert converged >= 40     # the search did search


def held_robot(model, joint, value, tmp_path):
    """The model with ``joint``'s limits closed at ``value``: the numeric IK then holds it."""
    path = model if not model.startswith("tripgen.robots:") else \
        os.path.join(ROOT, "tripgen", "robots", model.split(":")[1] + ".urdf")
    text = open(path).read()
    start = text.index(f'<joint name="{joint}"')
    end = text.index("</joint>", start)
    block = re.sub(r'(lower|upper)="[^"]*"', rf'\1="{value!r}"', text[start:end])
    held = tmp_path / os.path.basename(path)
    held.write_text(text[:start] + block + text[end:])
    return tripgen.Robot(tripgen.from_urdf(str(held)))


@pytest.mark.parametrize("name", sorted(SEVEN))
def test_a_7r_arm_with_its_given_joint(name, compiled, tmp_path):
    """Every solution lands with the given joint at its angle, the state the target came from is
    among them, the set is the Python reference's branch for branch, the nearest is that state;
    and a dense numeric search with that joint held finds nothing the set lacks."""
    arm, robot, ee, real = compiled(name)
    held = arm.closed_form_given(ee)
    assert robot.actuated_names[held] == SEVEN[name]
    reference = ClosedFormSolver(robot, ee)
    assert reference.given_name == SEVEN[name]
    rng = np.random.default_rng(12)
    counts = []
    for _ in range(120):
        q = sample(arm, robot, rng)
        target = arm.fk(ee, q)
        solutions = arm.ik_all(ee, target, given=q[held])
        counts.append(len(solutions))
        assert len(solutions) >= 1
        for s in solutions:
            assert s[held] == arm._out(np.array([q[held]], arm._dtype))[0]
            assert np.all(s >= arm.lower) and np.all(s <= arm.upper)
            assert pose_error(arm, ee, s, target) < TOLERANCE[real] * 10
        assert any(wrapped(s, q) < (1e-6 if real == "double" else 1e-2) for s in solutions)
        if real == "double":
            python = np.array(reference.solve_all(target, given=q[held]))
            assert python.shape == solutions.shape and np.abs(python - solutions).max() < 1e-9
        nearest, reached = arm.ik_nearest(ee, target, q)
        assert reached and np.abs(nearest - q).max() < (1e-7 if real == "double" else 1e-2)
    assert max(counts) >= 4
    name_held = SEVEN[name]
    with pytest.raises(tripgen.TripgenError, match=f"given {name_held} = .* outside its limits"):
        arm.ik_all(ee, target, given=arm.upper[held] + 0.1)
    beyond = q.copy()
    beyond[held] = arm.upper[held] + 0.1
    with pytest.raises(tripgen.TripgenError, match=f"q_near's {name_held} = .* outside"):
        arm.ik_nearest(ee, target, beyond)
    # the four-argument form: the given joint at the generation state's value
    default = float(np.clip(0.0, arm.lower[held], arm.upper[held]))
    assert np.array_equal(arm.ik_all(ee, target), arm.ik_all(ee, target, given=default))
    if real == "double":
        value = 0.7
        model = ARMS[name][0]
        newton = NewtonSolver(held_robot(model, SEVEN[name], value, tmp_path), ee,
                              orientation=True, options={"max_restarts": 0})
        converged = 0
        for _ in range(4):
            q = sample(arm, robot, rng)
            q[held] = value
            target = arm.fk(ee, q)
            solutions = arm.ik_all(ee, target, given=value)
            for _ in range(25):
                found = newton.solve(target, rng.uniform(arm.lower, arm.upper))
                if found.converged:
                    converged += 1
                    assert min(wrapped(found.vector, s) for s in solutions) < 1e-6
        assert converged >= 20     # the search did search


def test_the_nearest_follows_the_turn_of_q_near_and_may_alias_it(compiled):
    """The wall cobot's joints span two turns: a q_near a turn away gets the solution at its
    turn; q_out may be q_near's own buffer."""
    arm, robot, ee, _ = compiled("wall cobot")
    q = np.array([0.4, -0.9, 1.2, 0.3, -0.7, 0.5])
    target = arm.fk(ee, q)
    near = q.copy()
    near[0] -= 2 * math.pi - 0.01
    near[5] -= 2 * math.pi - 0.02
    found, reached = arm.ik_nearest(ee, target, near)
    assert reached and np.allclose(found, q - [2 * math.pi, 0, 0, 0, 0, 2 * math.pi], atol=1e-9)
    assert np.all(found >= arm.lower) and np.all(found <= arm.upper)
    # the C with q_out aliasing q_near (through its own buffers)
    buffer = arm.ffi.new(f"{arm._cdecl[:-2]}[{arm.nq}]", list(near))
    pose = arm.ffi.new(f"{arm._cdecl[:-2]}[16]", list(target.ravel(order="F")))
    status = arm._function("ik_nearest", ee)(pose, buffer, buffer)
    assert status == Status.OK and np.allclose(list(buffer), found, atol=1e-12)


def test_limits_narrower_than_a_turn_drop_the_branches_outside(compiled):
    arm, robot, ee, _ = compiled("kr6")
    rng = np.random.default_rng(5)
    dropped = 0
    reference = ClosedFormSolver(robot, ee)
    for _ in range(100):
        target = arm.fk(ee, sample(arm, robot, rng))
        solutions = arm.ik_all(ee, target)
        # every branch the subproblems give, before the limits
        branches = reference.branches(target)
        dropped += len(branches) - len(solutions)
        for s in solutions:
            assert np.all(s >= arm.lower) and np.all(s <= arm.upper)
    assert dropped > 0   # the KR6's A2, A3 and A5 ranges do cut branches


def test_the_order_is_fixed_and_max_solutions_truncates_it(compiled):
    arm, _, ee, _ = compiled("ur5")
    target = arm.fk(ee, np.array([0.3, -1.1, 1.2, -0.4, 0.9, 0.2]))
    every = arm.ik_all(ee, target)
    assert len(every) == 8
    assert np.array_equal(arm.ik_all(ee, target, max_solutions=3), every[:3])
    assert arm.ik_all(ee, target, max_solutions=0).shape == (0, arm.nq)
    with pytest.raises(tripgen.TripgenError, match="max_solutions"):
        arm.ik_all(ee, target, max_solutions=-1)


def test_unreachable_targets_give_the_status_and_the_closest_pose(compiled):
    arm, _, ee, _ = compiled("ur5")
    far = np.eye(4)
    far[:3, 3] = [3.0, 0.5, 0.2]
    solutions, closest = arm.ik_all(ee, far, closest=True)
    assert solutions.shape == (0, arm.nq)
    assert closest is not None and np.all(np.isfinite(closest))
    reached = arm.fk(ee, closest)[:3, 3]
    # stretched towards the target: nearer to it than any random state
    assert np.linalg.norm(reached - far[:3, 3]) < 3.0 - 0.8
    q, ok = arm.ik_nearest(ee, far, np.zeros(arm.nq))
    assert not ok and np.all(np.isfinite(q))


def test_singular_targets_have_finite_solutions(compiled):
    arm, _, ee, _ = compiled("ur5")
    # wrist 2 at zero (axes 4 and 6 parallel), shoulder over the wrist, elbow stretched
    for q in ([0.4, -1.0, 1.1, 0.3, 0.0, 0.5], [0.0, -1.5707963, 0.0, 0.0, 1.0, 0.0],
              [0.2, -0.8, 0.0, -0.6, 0.7, 1.0]):
        target = arm.fk(ee, np.array(q))
        solutions = arm.ik_all(ee, target)
        assert len(solutions) >= 1 and np.all(np.isfinite(solutions))
        for s in solutions:
            assert pose_error(arm, ee, s, target) < 1e-9


# a straight wrist or shoulder (two of its axes aligned: only their sum counts), the pose many
# arms start in: (arm, q) with that joint at zero
SINGULAR = [("kr6", [0.3, -1.2, 0.8, 0.4, 0.0, -0.6]), ("kr6", [0.0, -1.5, 0.0, 0.0, 0.0, 0.0]),
            ("panda", [0.4, 0.0, 0.3, -1.8, 0.2, 1.6, 0.5]),     # shoulder: axes 1 and 3
            ("iiwa", [0.2, 0.7, 0.1, -1.1, 0.3, 0.0, 0.4]),      # wrist: axes 5 and 7
            ("iiwa", [0.2, 0.0, 0.1, -1.1, 0.3, 0.8, 0.4])]      # shoulder: axes 1 and 3


@pytest.mark.parametrize("name, q", SINGULAR)
def test_a_straight_wrist_or_shoulder_has_solutions(name, q, compiled):
    arm, robot, ee, _ = compiled(name)
    q = np.array(q)
    target = arm.fk(ee, q)
    held = arm.closed_form_given(ee)
    given = None if held is None else q[held]
    solutions = arm.ik_all(ee, target, given=given)
    assert len(solutions) >= 1 and np.all(np.isfinite(solutions))
    for s in solutions:
        assert pose_error(arm, ee, s, target) < 1e-9
    # (the Python reference may differ here: the branches meet at a tangent, where rounding
    # decides between one angle and two, and the C polishes a branch that misses by rounding)


def test_bad_targets_are_errors_with_their_status(compiled):
    arm, _, ee, _ = compiled("ur5")
    skew = np.eye(4)
    skew[0, 1] = 0.3
    with pytest.raises(GeneratedCError) as error:
        arm.ik_all(ee, skew)
    assert error.value.status == Status.ERR_NOT_RIGID
    nan = np.eye(4)
    nan[0, 3] = np.nan
    with pytest.raises(GeneratedCError) as error:
        arm.ik_all(ee, nan)
    assert error.value.status == Status.ERR_NONFINITE
    with pytest.raises(GeneratedCError) as error:
        arm.ik_nearest(ee, np.eye(4), np.full(arm.nq, np.inf))
    assert error.value.status == Status.ERR_NONFINITE


def test_arms_without_a_closed_form_say_why_and_keep_the_numeric_ik(tmp_path):
    spherical_wrist_arm(tmp_path, 1e-6)     # the wrist's axes a micrometre apart
    out = tmp_path / "near"
    assert main(["generate", str(tmp_path / "kr.urdf"), "--out", str(out), "--name", "p6"]) == 0
    header = (out / "p6.h").read_text()
    assert "No closed-form IK: none: neither the last three axes nor the first three meet" in header
    assert "p6_ik_all_" not in header and "p6_ik_flange(" in header
    near = tripgen.load(str(out))
    assert not near.has_closed_form("flange")
    with pytest.raises(ModelKeyError, match="no closed-form IK"):
        near.ik_all("flange", np.eye(4))


# --- issue 25: singular branches, joints at their limits, aliased buffers ----------------------
# (each answer checked by the model's FK, not by the closed form's own check)
# the state whose target gave two solutions with q6 = -pi, rotated 180 degrees from it
UR5_STRAIGHT_WRIST = [1.11571834, 1.54188562, -1.40290753, 0.41866062, 0.0, 1.43166183]
# the Panda (joint 7 given) with its joint 4 at the lower limit: no solution in C, two in Python
PANDA_AT_LIMIT = [0.38810999130484536, 1.4845585102286978, -1.7049159055321275, -3.0718,
                  -1.9180861257840662, 3.618128607771434, 0.7167498822839069]
# the double build of each float arm: the FK that checks it
DOUBLE = {"ur5 float": "ur5", "panda float": "panda", "scara float": "scara",
          "wall cobot float": "wall cobot", "iiwa float": "iiwa"}


def model_pose_errors(robot, ee, q, target):
    from tripgen.validate.edges import pose_errors
    return pose_errors(tripgen.forward_kinematics(robot, ee, np.asarray(q, float)), target)


@pytest.mark.parametrize("name", ["ur5", "ur5 float"])
def test_a_straight_wrist_has_no_solution_turned_half_a_turn(name, compiled):
    arm, robot, ee, real = compiled(name)
    q = np.array(UR5_STRAIGHT_WRIST)
    target = tripgen.forward_kinematics(robot, ee, q)
    received = target.astype(np.float32).astype(float) if real == "float" else target
    tolerance = CLOSED_FORM["tolerance"][real]
    solutions = arm.ik_all(ee, target)
    assert len(solutions) == 6
    for s in solutions:
        position, rotation = model_pose_errors(robot, ee, s, received)
        assert position <= tolerance and rotation <= tolerance
    # q6 free: ik_nearest keeps q_near's, so the state itself comes back
    nearest, reached = arm.ik_nearest(ee, target, q)
    assert reached and wrapped(nearest, q) < (1e-9 if real == "double" else 1e-4)
    # the Python reference: every solution reaches the target too
    for s in ClosedFormSolver(robot, ee).solve_all(target):
        position, rotation = model_pose_errors(robot, ee, s, target)
        assert position <= 1e-12 and rotation <= 1e-12


@pytest.mark.parametrize("name", ["panda", "panda float"])
def test_a_joint_at_its_limit_is_inside(name, compiled):
    arm, robot, ee, real = compiled(name)
    q = np.array(PANDA_AT_LIMIT)
    held = arm.closed_form_given(ee)
    target = tripgen.forward_kinematics(robot, ee, q)
    solutions = arm.ik_all(ee, target, given=q[held])
    assert len(solutions) >= 1
    assert min(wrapped(s, q) for s in solutions) < (1e-6 if real == "double" else 1e-2)
    for s in solutions:
        assert np.all(s >= arm.lower) and np.all(s <= arm.upper)
    if real == "double":
        python = ClosedFormSolver(robot, ee).solve_all(target, given=q[held])
        assert min(wrapped(s, q) for s in python) < 1e-6


EDGE_ARMS = ["ur5", "ur5 float", "wall cobot", "kr6", "iiwa", "panda", "panda float", "scara"]


@pytest.mark.parametrize("name", EDGE_ARMS)
def test_edge_targets_get_no_false_solution_and_keep_their_state(name, compiled):
    """A few states of every edge class (tripgen.validate.edges: straight wrists and states near
    them, the stretched and folded elbow, a singular shoulder, each joint at each limit, the reach
    boundary and a hair beyond it): no false solution or false OK, and the state among the
    solutions (up to a singularity's self-motion) and, in double, ik_nearest's answer from it.
    (In float a wrist within about 1e-4 rad of straight has its branches where rounding puts them:
    ik_nearest may then answer with another branch.) The states combining several edges ("mixed")
    must get no false answer; benchmarks/closed_form_edges.py counts them all, 500 per class."""
    from tripgen.validate.edges import EdgeStates, check_targets
    arm, robot, ee, real = compiled(name)
    reference = compiled(DOUBLE.get(name, name))[0]
    edges = EdgeStates(robot, ee)
    rng = np.random.default_rng(25)
    for cls in edges.classes(arm.lower, arm.upper, real, CLOSED_FORM["tolerance"][real]):
        counts = check_targets(arm, reference, ee, edges, cls, cls.states(rng, 6), real)
        assert counts.false == 0 and counts.nearest_false == 0, cls.name
        if cls.name != "mixed":
            assert counts.missed == 0, cls.name
            assert real == "float" or counts.nearest_missed == 0, cls.name


def test_a_branch_that_misses_by_rounding_is_polished_though_others_land(compiled):
    """The wall cobot in float with its elbow stretched (q3 = 1e-5) under a nearly straight
    wrist (q5 = 0.018): the own branch's elbow misses by rounding, the other shoulder branch
    lands. The rescue polishes the missed one too, so the state is among the solutions (it
    used to be lost: 2 solutions, both on the other branch). Its radial miss at the stretched
    elbow needs the damped try: a nearly undamped step alone leaves it."""
    from tripgen.validate.edges import wrapped
    arm, _, ee, _ = compiled("wall cobot float")
    reference = compiled("wall cobot")[0]
    q = np.array([0.69322273880987506, -1.4057055557184206, 1.0000000000000001e-05,
                  0.47295961176919699, 0.018197502582782743, -1.0343749712127606])
    solutions = arm.ik_all(ee, reference.fk(ee, q))
    assert len(solutions) == 3
    assert wrapped(solutions, q).min() < 1e-3
    nearest, reached = arm.ik_nearest(ee, reference.fk(ee, q), q)
    assert reached and wrapped(nearest, q) < 1e-3


def test_a_reachable_target_at_a_limit_and_two_edges_is_reached_in_float(compiled):
    """The iiwa in float with its A3 given at q2 = 0 (axes 1 and 3 aligned), the elbow nearly
    stretched (q4 = 0.0034) and A6 exactly at its limit: every branch's A6 comes out beyond the
    limit by rounding and is clamped onto it, and the damped polish creeps along the nearly free
    q1. The nearly undamped second try reaches it (it used to be ERR_UNREACHABLE)."""
    from tripgen.validate.edges import pose_errors
    arm, _, ee, _ = compiled("iiwa float")
    reference = compiled("iiwa")[0]
    q = np.array([0.0, 0.0, -1.6472128018607357, 0.00344630808997248, 0.0, -2.0943949222564697,
                  0.6630616624094836])
    target = reference.fk(ee, q)
    solutions = arm.ik_all(ee, target, given=q[2])
    assert len(solutions) >= 1
    for s in solutions:
        position, rotation = pose_errors(reference.fk(ee, s), target.astype(np.float32))
        assert position <= 2e-5 and rotation <= 2e-5
        assert np.all(s >= arm.lower) and np.all(s <= arm.upper)


def test_an_elbow_near_stretched_keeps_both_angles_in_float(compiled):
    """The Panda in float with its elbow 1.6e-3 rad from stretched (q4 = -0.4686, stretched at
    -0.4670): subproblem 3's two elbow angles miss their middle by 1.6e-7, within the tangent
    zone as it was relative to a 1 m arm, but 10 times its terms' rounding (squared lengths of
    about 0.1). It used to return the middle, whose wrist then landed 0.06 rad from the state
    (4 solutions, none of them it); the split angles keep the state's branch."""
    from tripgen.validate.edges import wrapped
    arm, _, ee, _ = compiled("panda float")
    reference = compiled("panda")[0]
    q = np.array([-1.0693, -1.5847, -0.9957, -0.4686, -1.6570, 2.4542, -1.6555])
    solutions = arm.ik_all(ee, reference.fk(ee, q), given=q[6])
    assert wrapped(solutions, q).min() < 1e-2


def test_joined_tells_a_near_singular_self_motion_from_another_branch(compiled):
    """check_targets' path test: the Panda at q2 = 1e-9 (joints 1 and 3 nearly aligned) reaches
    its target along q1 + q3 = const, so a solution 2e-3 rad away on q1 and q3 is joined to the
    state; the elbow's other branch, though it reaches the same target, is not."""
    from tripgen.constants import CLOSED_FORM
    from tripgen.validate.edges import EdgeStates, joined, wrapped
    arm, robot, ee, _ = compiled("panda")
    solved = [EdgeStates(robot, ee).joint[i] for i in EdgeStates(robot, ee).solved]
    q = np.array([0.593998818, 1e-9, 1.18295754, -0.227302626, -1.56961711, 3.0229328,
                  -1.56522159])
    target = arm.fk(ee, q)
    tolerance = CLOSED_FORM["tolerance"]["double"]
    moved = q.copy()
    moved[0] += 2e-3
    moved[2] -= 2e-3
    assert joined(arm, ee, q, moved, target, tolerance, tolerance, solved)
    others = [s for s in arm.ik_all(ee, target, given=q[6]) if wrapped(s, q) > 0.3]
    assert others and not any(joined(arm, ee, q, s, target, tolerance, tolerance, solved)
                              for s in others)


def test_ik_nearest_reads_its_inputs_before_writing_its_output(compiled):
    """q_out over the target (the issue's cases: the whole buffer, and q_out = buf + 12 with
    q_near[3] = 1), and q_out over q_near over the target: the answer of the same inputs apart."""
    arm, robot, ee, _ = compiled("ur5")
    ffi, nq, base = arm.ffi, arm.nq, arm._cdecl[:-2]
    function = arm._function("ik_nearest", ee)
    q = np.array([0.3, -1.1, 1.2, -0.4, 0.9, 0.2])
    target = list(arm.fk(ee, q).ravel(order="F"))

    def apart(target_values, near_values):
        out = ffi.new(f"{base}[{nq}]")
        status = function(ffi.new(f"{base}[16]", target_values),
                          ffi.new(f"{base}[{nq}]", near_values), out)
        return status, list(out)

    near = list(q + 0.01)
    for offset in range(17):
        buffer = ffi.new(f"{base}[{16 + nq}]", target + [0.0] * nq)
        status = function(buffer, ffi.new(f"{base}[{nq}]", near), buffer + offset)
        assert (status, list(buffer)[offset:offset + nq]) == apart(target, near), offset
    near3 = [0.0] * nq
    near3[3] = 1.0
    buffer = ffi.new(f"{base}[{16 + nq}]", target + [0.0] * nq)
    status = function(buffer, ffi.new(f"{base}[{nq}]", near3), buffer + 12)
    assert status == Status.OK and (status, list(buffer)[12:12 + nq]) == apart(target, near3)
    reached = arm.fk(ee, np.array(list(buffer)[12:12 + nq]))
    assert np.abs(reached - np.array(target).reshape(4, 4, order="F")).max() < 1e-10
    for offset in range(17 - nq):
        buffer = ffi.new(f"{base}[16]", target)
        want = apart(target, list(buffer)[offset:offset + nq])
        status = function(buffer, buffer + offset, buffer + offset)
        assert (status, list(buffer)[offset:offset + nq]) == want, offset


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_ik_all_may_write_its_solutions_over_the_target(name, compiled):
    arm, robot, ee, _ = compiled(name)
    ffi, nq, base = arm.ffi, arm.nq, arm._cdecl[:-2]
    most = CLOSED_FORM["max_solutions"]
    held = arm.closed_form_given(ee)
    kind = "ik_all_given" if held is not None else "ik_all"
    function = arm._function(kind, ee)
    rng = np.random.default_rng(4)
    q = sample(arm, robot, rng)
    target = list(arm.fk(ee, q).ravel(order="F"))
    head = (lambda t: (t, float(q[held]))) if held is not None else (lambda t: (t,))
    rows, count = ffi.new(f"{base}[{most * nq}]"), ffi.new("int *")
    want_status = function(*head(ffi.new(f"{base}[16]", target)),
                           ffi.cast(f"{base}(*)[{nq}]", rows), most, count)
    want = list(rows)[:count[0] * nq]
    assert want_status == Status.OK and count[0] >= 1
    for offset in range(17):
        buffer = ffi.new(f"{base}[{16 + most * nq}]", target + [0.0] * (most * nq))
        status = function(*head(buffer), ffi.cast(f"{base}(*)[{nq}]", buffer + offset), most,
                          count)
        assert status == want_status and list(buffer)[offset:offset + count[0] * nq] == want


# the fuzz harness's states where two singularities meet (a nearly stretched elbow with a nearly
# straight wrist; a Panda's straight shoulder, seen from its tool a wrist, with float rounding):
# ik_all unreachable before, though made by the FK from a state within the limits
TWO_SINGULARITIES = [
    ("ur5", [-5.134738480208609, -0.28799759090822175, 1e-07, -2.8067170194740374, 1e-12,
             -2.574722813177888]),
    ("ur5", [-4.041834665355197, -5.579619330204492, 1e-07, 3.898406952780242, 1e-12,
             2.0036438254228575]),
    ("ur5", [-4.243457348200242, -5.870218798586822, -0.0, 5.573801955544596, 3.141592652589793,
             4.259343534513741]),
    ("panda float", [0.22466230392456055, 0.0, 2.8604140281677246, -0.5017464756965637,
                     0.0010000000474974513, 2.542322874069214, 2.5209779739379883]),
    # (float: a shoulder at its tangent, q1 good to the square root of the precision, under a
    # nearly stretched elbow or a nearly straight wrist: every branch missed, the rescue's
    # polish lands)
    ("ur5 float", [5.1284399032592773, -1.6688029766082764, -9.9999997473787516e-06,
                   5.8194818496704102, 5.8229832649230957, 0.11461460590362549]),
    ("ur5 float", [1.5707963705062866, -1.4074620008468628, -0.098911002278327942,
                   -3.1415927410125732, 0.010048055090010166, 1.6849429607391357]),
    ("ur5 float", [-1.2180733680725098, -4.8278322219848633, 9.999999960041972e-13, 0.0,
                   3.261347770690918, -5.5206794738769531]),
    ("panda float", [1.1895279884338379, 0.69920808076858521, -1.8598823547363281,
                     -0.46851292252540588, 1.5707963705062866, 3.289680004119873, 0.0]),
    # (float: joint 6 at its limit where the arm is ill-conditioned: its angle computed 8e-3
    # beyond the limit, within the float slack, clamped and polished)
    ("panda float", [-0.67991268634796143, 1.1320557594299316, 0.70681470632553101,
                     -0.46920514106750488, 1.4322233200073242, -0.017500000074505806, 0.0])]
# and where ik_all reaches but q_near's turn of an angle lay within the slack beyond a limit
# (clamped off the angle checked, at a stretched elbow the polish could not mend it)
NEAREST_AT_A_LIMIT = [
    ("ur5", [1.119311849149371, 1.0284836861699427, 0.0, -0.44014146603191495, -1.7514287943303595,
             1e-07],
     [3.39166416755244, 0.6620750750892954, -4.222453690263063, 3.948391149490604,
      -5.7621399491408845, 5.417705327337941]),
    ("ur5", [6.047882901254491, 2.350712954756224, -1e-09, -1.4381263856508903, 1e-07,
             2.64180905707164],
     [-1.7034049530129858, -4.481431016969885, -5.2943349591804685, -1.5061242623417082,
      4.485371806018742, -2.124800458398318]),
    ("ur5 float", [-4.212653160095215, -3.7895889282226562, 0.0010000000474974513,
                   -0.783615231513977, 4.087846755981445, -0.029782434925436974],
     [2.6405365467071533, 4.441131591796875, 1.064391016960144, -5.820464611053467,
      -0.5125433206558228, -5.877670764923096]),
    # (a stretched elbow placed at -2 pi, its lower limit, nearest q_near: the polish that lands
    # from ik_all's 0 was blocked there; now placed as ik_all, then turned nearest q_near)
    ("ur5 float", [4.2036824226379395, -0.52195978164672852, 6.1946649551391602,
                   -1.561408519744873, 6.2831854820251465, 6.183718204498291],
     [6.0597071647644043, 0.82439631223678589, -5.5786828994750977, -1.6046342849731445,
      4.6625709533691406, -6.0702242851257324])]


def valid_answers(arm, ee, real, target, answers):
    for s in answers:
        assert np.all(s >= arm.lower) and np.all(s <= arm.upper)
        assert pose_error(arm, ee, s, target) < TOLERANCE[real] * 10


@pytest.mark.parametrize("name, q", TWO_SINGULARITIES)
def test_where_two_singularities_meet_a_state_within_the_limits_is_reached(name, q, compiled):
    arm, robot, ee, real = compiled(name)
    q = np.array(q)
    held = arm.closed_form_given(ee)
    given = {} if held is None else {"given": q[held]}
    target = arm.fk(ee, q)
    solutions = arm.ik_all(ee, target, **given)
    assert len(solutions) >= 1
    valid_answers(arm, ee, real, target, solutions)
    found, reached = arm.ik_nearest(ee, target, q)
    assert reached
    valid_answers(arm, ee, real, target, [found])


@pytest.mark.parametrize("name, q, near", NEAREST_AT_A_LIMIT)
def test_ik_nearest_reaches_where_ik_all_does(name, q, near, compiled):
    arm, robot, ee, real = compiled(name)
    target = arm.fk(ee, np.array(q))
    solutions = arm.ik_all(ee, target)
    assert len(solutions) >= 1
    found, reached = arm.ik_nearest(ee, target, np.array(near))
    assert reached
    valid_answers(arm, ee, real, target, [found])


# (the fuzz harness's: a polished solution, joint 7 given as -0.0)
GIVEN_MINUS_ZERO = [
    ([1.143769383430481, 1.5707963705062866, -1.2572258710861206, -0.93166285753250122,
      -0.46900925040245056, 3.5210511684417725],
     [1.3433945178985596, 1.6428314447402954, -1.3914247751235962, -1.2150158882141113,
      -0.27840703725814819, 3.7581517696380615]),
    ([-1.5266604423522949, 0.0010000000474974513, 2.1810691356658936, -0.45879319310188293,
      2.6183631420135498, 3.4938058853149414],
     [0.82503557205200195, 1.1761319637298584, -2.3066370487213135, -0.17195494472980499,
      -1.1248998641967773, 0.19012078642845154])]


@pytest.mark.parametrize("q, near", GIVEN_MINUS_ZERO)
def test_ik_nearest_returns_the_given_joint_of_q_near_bit_for_bit(q, near, compiled):
    # (-0.0 came back +0.0 where the polish added its zero step to the held joint)
    arm, robot, ee, real = compiled("panda float")
    q, near = np.array(q + [-0.0]), np.array(near + [-0.0])
    target = arm.fk(ee, q)
    found, reached = arm.ik_nearest(ee, target, near)
    assert reached
    valid_answers(arm, ee, real, target, [found])
    assert math.copysign(1.0, found[arm.closed_form_given(ee)]) == -1.0


def test_the_python_mirror_keeps_only_what_reaches_the_tolerance(compiled):
    # (validation's: a nearly straight wrist, q5 = 1e-9; the mirror's check at 1e-8 kept two
    # branches of the flipped wrist that miss by 3.6e-10 and no Newton step mends: 8 against
    # the C's 6)
    arm, robot, ee, real = compiled("ur5")
    q = np.array([-4.256453629634743, -3.728742114182604, 1.2123652421651672,
                  3.5564343447165125, 1e-09, 0.7280104062091706])
    target = arm.fk(ee, q)
    python = ClosedFormSolver(robot, ee).solve_all(target)
    assert len(python) == len(arm.ik_all(ee, target)) == 6
    for s in python:
        assert pose_error(arm, ee, s, target) <= CLOSED_FORM["tolerance"]["double"]
