"""Closed chains in generated C: mappings, round trips, failures as statuses, IK that lands."""
import math
import os

import numpy as np
import pytest

from tripgen import ClosureError, forward_kinematics
from tripgen.codegen.api import build_spec
from tripgen.robots import closure_excavator, triped, triped_leg
from tripgen.robots.excavator import L_1, L_2

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NO_CLOSURE, NOT_CONVERGED = 5, 3


def load(folder, build, name, real):
    from tripgen.validate.compare import Generated
    spec, _ = build_spec(build(), name, None, real)
    # (built into the content-keyed cache: every test of a folder shares one build)
    return Generated(os.path.join(ROOT, "generated", folder), spec)


@pytest.fixture(scope="module")
def leg():
    return load("triped_leg", triped_leg, "leg", "double")


@pytest.fixture(scope="module")
def leg_float():
    return load("triped_leg_float", triped_leg, "legf", "float")


@pytest.mark.parametrize("swings", [(0.3, 0.2), (-0.3, -0.25), (0.25, -0.3), (-0.3, 0.3), (0.0, 0.33)])
def test_leg_round_trips_same_and_opposite_sign_swings(leg, leg_float, swings):
    q = np.array([*swings, 0.4])
    reference = triped_leg()
    reference.set_actuated_state(dict(zip(reference.actuated_names, q)))
    gimbal = reference.get_virtual_state()["gimbal_joint"]
    for generated, tolerance in ((leg, 1e-9), (leg_float, 2e-4)):
        status, v = generated.actuated_to_virtual(q)
        assert status == 0
        np.testing.assert_allclose(v[:3], [gimbal["rx"], gimbal["ry"], gimbal["rz"]], atol=tolerance)
        status, back = generated.virtual_to_actuated(v)
        assert status == 0
        np.testing.assert_allclose(back, q, atol=tolerance)
        # the group's own mappings, with and without a warm start
        a = generated.array(swings)
        v_group = generated.ffi.new(f"{generated.ctype}[3]")
        assert getattr(generated.lib, f"{generated.p}_closed_chain_actuated_to_virtual")(
            a, generated.ffi.NULL, v_group) == 0
        np.testing.assert_allclose(list(v_group), v[:3], atol=tolerance)
        a_out = generated.ffi.new(f"{generated.ctype}[2]")
        assert getattr(generated.lib, f"{generated.p}_closed_chain_virtual_to_actuated")(
            v_group, a, a_out) == 0
        np.testing.assert_allclose(list(a_out), swings, atol=tolerance)


def test_unreachable_states_are_statuses_not_garbage(leg, tmp_path):
    # swings the rods cannot reach
    status, pose = leg.fk("a_ll_joint_fcs", [1.2, -1.2, 0.0])
    assert status == NO_CLOSURE
    status, _ = leg.actuated_to_virtual([1.2, -1.2, 0.0])
    assert status == NO_CLOSURE
    status, _ = leg.jacobian("a_ll_joint_fcs", [1.2, -1.2, 0.0])
    assert status == NO_CLOSURE
    # a gimbal the mechanism cannot take (rz must be 0 for this Cardan gimbal)
    status, _ = leg.virtual_to_actuated([0.05, -0.3, 0.2, 0.0])
    assert status == NO_CLOSURE
    # a cylinder longer than the triangle allows
    excavator = load("excavator_closure", closure_excavator, "excavator_closure", "double")
    status, _ = excavator.fk("link_2", [L_1 + L_2 + 0.2, 1.2])
    assert status == NO_CLOSURE
    status, _ = excavator.fk("link_2", [1.0, 1.2])
    assert status == 0


def test_leg_ik_lands_on_targets_and_reports_misses(leg):
    rng = np.random.default_rng(5)
    robot = triped_leg()
    lower, upper = np.array(list(leg.lib.leg_actuated_lower)), np.array(list(leg.lib.leg_actuated_upper))
    landed = 0
    tried = 0
    while tried < 100:
        q = lower + rng.random(3) * (upper - lower)
        reference = triped_leg()
        try:
            reference.set_actuated_state(dict(zip(robot.actuated_names, q)))
        except ClosureError:   # near the box's far corner the rods cannot reach
            continue
        tried += 1
        target = forward_kinematics(reference, "A_LL_Joint_FCS")
        status, q_out, result = leg.ik("a_ll_joint_fcs", target, np.zeros(3))
        check = triped_leg()
        check.set_actuated_state(dict(zip(robot.actuated_names, q_out)))
        miss = np.linalg.norm(forward_kinematics(check, "A_LL_Joint_FCS")[:3, 3] - target[:3, 3])
        assert np.all(q_out >= lower) and np.all(q_out <= upper)
        if status == 0:
            assert miss < 1e-8
            landed += 1
        else:
            assert status == NOT_CONVERGED and miss > 1e-9
    assert landed >= 99
    # far out of reach: not converged, best pose, still a state of the mechanism
    far = np.eye(4)
    far[:3, 3] = [3.0, 0.0, 0.0]
    status, q_out, result = leg.ik("a_ll_joint_fcs", far, np.zeros(3))
    assert status == NOT_CONVERGED and math.isfinite(result.position_error)
    assert leg.fk("a_ll_joint_fcs", q_out)[0] == 0


def test_full_triped_feet_move_independently(tmp_path):
    generated = load("triped", triped, "triped", "double")
    robot = triped()
    assert generated.spec.nq == 9
    q = np.array([0.1, -0.2, 0.3, -0.25, 0.2, 0.5, 0.3, 0.3, -0.1])
    robot.set_actuated_state(dict(zip(robot.actuated_names, q)))
    for leg_number in range(3):
        status, pose = generated.fk(f"leg_{leg_number}_a_ll_joint_fcs", q)
        assert status == 0
        np.testing.assert_allclose(pose, forward_kinematics(robot, f"leg_{leg_number}_A_LL_Joint_FCS"),
                                   atol=1e-12)
        # firmware maps a foot's coordinates by this table, not by name; its compact Jacobian
        # is 6 x 3 where the full one is 6 x 9 with six zero columns
        ee = f"leg_{leg_number}_a_ll_joint_fcs"
        status, compact, indices = generated.jacobian_compact(ee, q)
        assert status == 0 and indices == [3 * leg_number, 3 * leg_number + 1, 3 * leg_number + 2]
        assert [robot.actuated_names[i] for i in indices] == [
            f"leg_{leg_number}_swing_left", f"leg_{leg_number}_swing_right",
            f"leg_{leg_number}_extend_joint_ry"]
        full = generated.jacobian(ee, q)[1]
        np.testing.assert_array_equal(compact, full[:, indices])
        assert not np.any(np.delete(full, indices, axis=1))
        np.testing.assert_allclose(compact, robot.jacobian(f"leg_{leg_number}_A_LL_Joint_FCS")[
            :, indices], atol=1e-12)
        assert generated.call("jacobian_compact", ee, generated.ffi.NULL,
                              generated.ffi.new("double[18]")) == 1   # ERR_NULL
    target = forward_kinematics(robot, "leg_1_A_LL_Joint_FCS")
    seed = np.zeros(9)
    status, q_out, _ = generated.ik("leg_1_a_ll_joint_fcs", target, seed)
    assert status == 0
    np.testing.assert_array_equal(q_out[[0, 1, 2, 6, 7, 8]], 0.0)   # other legs keep the seed


def test_tracking_follows_a_trajectory_like_the_plain_functions(leg, leg_float):
    # a control loop: the tracked state warm-starts each call; FK, Jacobian and IK mean what the
    # plain functions mean, and the state records what was solved
    reference = triped_leg()
    names = reference.actuated_names
    # coarse samples, then a millisecond control loop (where float predictions close as they are)
    times = [*np.linspace(0.0, 3.0, 40), *(3.0 + 0.001 * k for k in range(1, 31))]
    path = [np.array([0.25 * math.sin(t), 0.2 * math.cos(1.3 * t), 0.3 + 0.1 * math.sin(0.7 * t)])
            for t in times]
    for generated, tolerance in ((leg, 1e-9), (leg_float, 2e-4)):
        lib, ffi, p = generated.lib, generated.ffi, generated.p
        closure_q = list(generated.spec.closure_groups[0].q_index)   # what the state tracks
        track = ffi.new(f"{p}_track_t *")
        getattr(lib, f"{p}_track_reset")(track)
        assert list(track.solved) == [0]
        states = []
        for q in path:
            pose = ffi.new(f"{generated.ctype}[16]")
            assert generated.call("track_fk", "a_ll_joint_fcs", track, generated.array(q), pose) == 0
            # q, vc, assembly mode and slope; 3: it closed at its prediction
            assert list(track.solved) in ([2], [3])
            states.append(track.solved[0])
            np.testing.assert_allclose([track.q[i] for i in closure_q], q[closure_q], atol=1e-6)
            status, plain = generated.fk("a_ll_joint_fcs", q)
            assert status == 0
            np.testing.assert_allclose(np.array(list(pose)).reshape(4, 4, order="F"), plain,
                                       atol=tolerance)
            reference.set_actuated_state(dict(zip(names, q)))
            np.testing.assert_allclose(plain, forward_kinematics(reference, "A_LL_Joint_FCS"),
                                       atol=tolerance)
            jac = ffi.new(f"{generated.ctype}[{6 * generated.spec.nq}]")
            assert generated.call("track_jacobian", "a_ll_joint_fcs", track, generated.array(q),
                                  jac) == 0
            np.testing.assert_allclose(list(jac), list(generated.jacobian("a_ll_joint_fcs", q)[1]
                                                        .ravel(order="F")), atol=tolerance * 10)
        if generated.spec.real == "float":
            # the control loop's FK took the shortcut (its pose checked above like every other)
            assert states[-20:] == [3] * 20
        # IK from the tracked state lands on a nearby target and records its answer
        target = generated.fk("a_ll_joint_fcs", path[-1] + 0.01)[1]
        q_out = ffi.new(f"{generated.ctype}[{generated.spec.nq}]")
        result = ffi.new(f"{p}_ik_result_t *")
        status = generated.call("track_ik", "a_ll_joint_fcs", track,
                                generated.array(target.ravel(order="F")),
                                generated.array(path[-1]), ffi.NULL, q_out, result)
        assert status == 0 and result.position_error < (1e-8 if tolerance < 1e-6 else 1e-4)
        np.testing.assert_allclose([track.q[i] for i in closure_q], [q_out[i] for i in closure_q],
                                   atol=1e-12)
        assert list(track.solved) == [1]   # an IK records no slope: the next call finds it
        # track_init's slope is d vc / d a at the state, by the implicit function theorem
        q = path[7]
        assert getattr(lib, f"{p}_track_init")(track, generated.array(q)) == 0
        group = reference.get_groups()["closed_chain"]
        nv, na = len(group.virtual_keys), len(closure_q)
        slope = np.array([track.slope[i] for i in range(nv * na)]).reshape(nv, na, order="F")
        expected = group.closure.virtual_derivative(np.array([track.vc[i] for i in range(nv)]),
                                                    q[closure_q])
        np.testing.assert_allclose(slope, expected, atol=tolerance * 10)
        # a NULL track is a NULL input
        assert generated.call("track_fk", "a_ll_joint_fcs", ffi.NULL, generated.array(path[0]),
                              pose) == 1


def _leg_with_an_arm():
    """A TriPed leg and, beside it, a one-joint arm with two frames on its moving link."""
    from tripgen import Robot, Transformation
    from tripgen.robots.triped import leg_model
    base = Transformation("arm_base", {"tx": 0.1})
    joint = Transformation("arm_joint", {"rz": 0}, ["rz"], parent=base, limits={"rz": (-1, 1)})
    tip = Transformation("arm_tip", {"tx": 0.3}, parent=joint)
    camera = Transformation("arm_camera", {"ty": 0.2, "rx": 0.5}, parent=joint)
    return Robot(leg_model(None) + [base, joint, tip, camera])


def _leg_on_a_leg():
    """Leg 1's closed chain hung on leg 0's: its fixed first frames follow leg 0's gimbal, but
    carry leg 1's coordinates and closure too (the same last moving frame, other kernels)."""
    from tripgen import Robot
    from tripgen.robots.triped import leg_model
    leg0, leg1 = leg_model(0), leg_model(1)
    leg1[0].get_virtual_chain()[0].parent = leg0[0]
    leg1[0].parent = leg0[0]
    return Robot(leg0 + leg1)


def test_open_end_effectors_of_a_closed_robot_and_shared_kernels_by_coordinates(tmp_path):
    from tripgen.codegen.api import generate
    from tripgen.codegen.write import write_files
    from tripgen.validate.compare import Generated, validate_directory
    robot = _leg_with_an_arm()
    out = str(tmp_path / "mixed")
    write_files(generate(robot, "mx"), out)
    report = validate_directory(out, robot=robot, samples=20, ik_samples=10)
    assert report.passed, report.table()
    spec, _ = build_spec(_leg_with_an_arm(), "mx")
    shares = {ee.name: ee.shares for ee in spec.endeffectors}
    assert shares["arm_camera"] == "arm_tip" and shares["A_LL_Joint_FCS"] == ""
    generated = Generated(out, spec, str(tmp_path / "build"))
    track = generated.ffi.new("mx_track_t *")
    q = np.array([0.1, -0.05, 0.3, 0.4])
    assert generated.lib.mx_track_init(track, generated.array(q)) == 0
    for ee in ("arm_tip", "arm_camera", "a_ll_joint_fcs"):
        pose = generated.ffi.new("double[16]")
        assert generated.call("track_fk", ee, track, generated.array(q), pose) == 0
        np.testing.assert_allclose(np.array(list(pose)).reshape(4, 4, order="F"),
                                   generated.fk(ee, q)[1], atol=1e-12)
    # frames on one moving frame whose coordinates differ do not share kernels
    spec, _ = build_spec(_leg_on_a_leg(), "s2",
                         ["leg_0_A_P_LL", "leg_1_A_ccs_P_trans", "leg_1_A_LL_Joint_FCS"])
    ees = {ee.name: ee for ee in spec.endeffectors}
    assert ees["leg_1_A_ccs_P_trans"].shares == ""
    assert len(ees["leg_1_A_ccs_P_trans"].indices) == 4 and len(ees["leg_0_A_P_LL"].indices) == 2


def _tracked_differs(generated, track, kind, q, tolerances):
    """True if a tracked FK / Jacobian at q is OK but not the untracked one (a Jacobian relative
    to its largest entry; tolerances by kind), or OK where the untracked call is not."""
    n = 16 if kind == "fk" else 6 * generated.spec.nq
    out = generated.ffi.new(f"{generated.ctype}[{n}]")
    status = generated.call(f"track_{kind}", "a_ll_joint_fcs", track, generated.array(q), out)
    plain_status, plain = getattr(generated, kind)("a_ll_joint_fcs", q)
    if status != 0:
        return False
    plain = plain.ravel(order="F")
    scale = 1.0 if kind == "fk" else max(1.0, np.abs(plain).max())
    return plain_status != 0 or \
        not np.abs(np.array(list(out)) - plain).max() <= tolerances[kind] * scale


def test_tracking_after_large_jumps_gives_the_untracked_answers(fresh_legs):
    # jumps of every size up to the limits' width, from a fresh track and after a warm-up, each
    # followed by small steps: the tracked calls give what the untracked ones give (or an
    # error); before the fix about 1 in 700 jumps landed on another branch. The float tolerance
    # is what the closure tolerance admits where the rods reach their limit (a tracked answer
    # may stop there, the untracked one is polished); another branch is decimetres away
    for real, generated in fresh_legs.items():
        tolerance = {"fk": 1e-8, "jacobian": 1e-8} if real == "double" else \
            {"fk": 2e-3, "jacobian": 5e-2}
        lib, p = generated.lib, generated.p
        rng = np.random.default_rng(25)
        lower = np.array(list(getattr(lib, f"{p}_actuated_lower")))
        upper = np.array(list(getattr(lib, f"{p}_actuated_upper")))
        track = generated.ffi.new(f"{p}_track_t *")
        differ, jumps = [], 0
        while jumps < 3000:
            q = rng.uniform(lower, upper)
            if getattr(lib, f"{p}_track_init")(track, generated.array(q)) != 0:
                continue   # near the box's far corner the rods cannot reach
            if jumps % 10 == 0:   # a warm-up: a control loop's small steps
                for _ in range(10):
                    q = np.clip(q + rng.normal(scale=2e-3, size=3), lower, upper)
                    if _tracked_differs(generated, track, "fk", q, tolerance):
                        differ.append(("warm-up", q))
            q = rng.uniform(lower, upper)
            jumps += 1
            for step, kind in enumerate(("fk", "jacobian", "fk")):   # the jump, small steps
                if _tracked_differs(generated, track, kind, q, tolerance):
                    differ.append(("after the jump" if step else "the jump", kind, q))
                q = np.clip(q + rng.normal(scale=2e-3, size=3), lower, upper)
        assert not differ, (real, len(differ), differ[:5])


@pytest.mark.slow
def test_tracking_gives_the_untracked_answers_over_many_calls(tmp_path):
    # benchmarks/tracking_c.py on a twentieth of its calls: pairs, walks, jumps after a warm-up and
    # track_ik, on the leg (double, float) and the whole TriPed
    import importlib.util
    path = os.path.join(ROOT, "benchmarks", "tracking_c.py")
    spec = importlib.util.spec_from_file_location("tracking_c", path)
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    for model, name, real in bench.ROBOTS["all"]:
        folder = bench.build(str(tmp_path / name), model, name, real)
        tracked = bench.Tracked(folder, str(tmp_path / "cache"))
        calls = 5000 if tracked.nq <= 3 else 1000
        counts = bench.run_robot(tracked, calls, 3)
        for row in counts.rows.values():
            assert row["branch"] == 0 and row["beyond"] == 0, (name, counts.rows)
            assert row["refused"] == 0, (name, counts.rows)
        ik = bench.run_ik(tracked, 100 if tracked.nq <= 3 else 20, 3)
        assert ik["false_ok"] == 0 and ik["next_fk_differs"] == 0, (name, ik)
