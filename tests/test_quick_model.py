"""The Python model's quick path -- pose and Jacobian at a given q without setting it -- and the
TriP solvers with restarts and a Newton finish."""
import numpy as np
import pytest

from tripgen import CCDSolver, SimpleInvKinSolver, forward_kinematics
from tripgen.errors import ClosureError, ModelError, ModelRuntimeError
from tripgen.robots import EXAMPLES
from tripgen.utility import Rotation

CASES = [("ur5", "tool0"), ("panda", "panda_hand_tcp"), ("excavator", "link_2"),
         ("triped_leg", "A_LL_Joint_FCS"), ("excavator_closure", "link_2")]


@pytest.mark.parametrize("name, ee", CASES)
def test_pose_and_jacobian_at_q_equal_the_stateful_model(name, ee):
    robot = EXAMPLES[name]()
    before = robot.get_actuated_state()
    rng = np.random.default_rng(11)
    for _ in range(3):
        q = robot.actuated_vector(before) + rng.uniform(-0.05, 0.05, len(before))
        reference = EXAMPLES[name]()
        reference.set_actuated_state(dict(zip(reference.actuated_names, q)))
        np.testing.assert_allclose(forward_kinematics(robot, ee, q),
                                   forward_kinematics(reference, ee), atol=1e-12)
        np.testing.assert_allclose(robot.jacobian(ee, q=q), reference.jacobian(ee),
                                   atol=1e-10)
        np.testing.assert_allclose(robot.jacobian(ee, kind="position", q=list(q)),
                                   reference.jacobian(ee, kind="position"), atol=1e-10)
    assert robot.get_actuated_state() == before          # the robot's own state is untouched
    partial = {robot.actuated_names[0]: before[robot.actuated_names[0]] + 0.01}
    reference = EXAMPLES[name]()
    reference.set_actuated_state(partial)
    np.testing.assert_allclose(forward_kinematics(robot, ee, partial),
                               forward_kinematics(reference, ee), atol=1e-12)


def _error(call):
    try:
        call()
    except ModelError as exc:
        return type(exc), str(exc)
    raise AssertionError("no error")


@pytest.mark.parametrize("bad", [np.nan, np.inf, "a", True])
def test_bad_values_give_the_errors_of_set_actuated_state(bad):
    robot = EXAMPLES["ur5"]()
    name = robot.actuated_names[2]
    q = [0.0] * 6
    q[2] = bad
    expected = _error(lambda: EXAMPLES["ur5"]().set_actuated_state({name: bad}))
    assert _error(lambda: forward_kinematics(robot, "tool0", q)) == expected
    assert _error(lambda: robot.jacobian("tool0", q=q)) == expected
    assert _error(lambda: forward_kinematics(robot, "tool0", {name: bad})) == expected
    assert _error(lambda: EXAMPLES["ur5"]().set_actuated_state({"nope": 1.0}))[0] == \
        _error(lambda: forward_kinematics(robot, "tool0", {"nope": 1.0}))[0]
    with pytest.raises(ModelError, match="q must hold 6 values"):
        forward_kinematics(robot, "tool0", [0.0, 1.0])


def test_states_the_mechanism_cannot_take_raise():
    leg = EXAMPLES["triped_leg"]()
    with pytest.raises(ClosureError, match="does not close"):
        forward_kinematics(leg, "A_LL_Joint_FCS", [1.5, -1.5, 0.0])
    excavator = EXAMPLES["excavator"]()   # a triangle that cannot close: NaN from arccos
    with pytest.raises(ModelRuntimeError, match="not finite"), \
            np.errstate(invalid="ignore"):
        forward_kinematics(excavator, "link_2", np.full(len(excavator.actuated_names), 50.0))
    with pytest.raises(ModelError, match="coordinates must be 'actuated'"):
        leg.jacobian("A_LL_Joint_FCS", coordinates="virtual", q=[0.0, 0.0, 0.0])


def _targets(name, ee, count, seed):
    robot = EXAMPLES[name]()
    rng = np.random.default_rng(seed)
    limits = robot.actuated_limits
    targets = []
    for _ in range(count):
        q = [rng.uniform(max(limits[n][0], -3.0), min(limits[n][1], 3.0))
             for n in robot.actuated_names]
        targets.append(forward_kinematics(robot, ee, q))
    return robot, targets


def _lands(robot, ee, result, target, full):
    pose = forward_kinematics(robot, ee, result.actuated_state)
    position = np.linalg.norm(pose[:3, 3] - target[:3, 3])
    rotation = np.linalg.norm(Rotation.from_matrix(target[:3, :3] @ pose[:3, :3].T).as_rotvec())
    return position <= 1e-8 and (not full or rotation <= 1e-8)


@pytest.mark.parametrize("name, ee", [("ur5", "tool0"), ("panda", "panda_hand_tcp")])
def test_simple_and_ccd_restart_and_finish_until_they_land(name, ee):
    robot, targets = _targets(name, ee, 12, seed=4)
    results = []
    for solver, full in ((SimpleInvKinSolver(robot, ee, orientation=True), True),
                         (CCDSolver(robot, ee), False)):
        for target in targets:
            result = solver.solve(target if full else target[:3, 3])
            assert result.converged and _lands(robot, ee, result, target, full), result.message
            results.append(result)
    # one attempt each (finished by Newton steps, no restarts) misses some of these targets: the
    # restarts are what lands them
    single = [SimpleInvKinSolver(robot, ee, orientation=True, options={"max_restarts": 0})
              .solve(t) for t in targets]
    single += [CCDSolver(robot, ee, options={"max_restarts": 0}).solve(t[:3, 3])
               for t in targets]
    assert all(r.restarts == 0 for r in single)
    assert all(r.converged == _lands(robot, ee, r, t, full)
               for r, t, full in zip(single, targets + targets, [True] * 12 + [False] * 12))
    missed = sum(not r.converged for r in single)
    assert missed > 0 and sum(r.restarts > 0 for r in results) >= missed


def test_a_finished_attempt_says_so_and_counts_its_iterations():
    robot, targets = _targets("panda", "panda_hand_tcp", 12, seed=4)
    solver = SimpleInvKinSolver(robot, "panda_hand_tcp", orientation=True,
                                options={"max_iterations": 5})   # IPOPT alone cannot land
    result = solver.solve(targets[0])
    assert result.converged and result.solver == "ipopt+newton" and result.iterations > 5
