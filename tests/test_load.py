"""tripgen.load: the generated C of a folder as a Python object, against the Python model."""
import os
import shutil

import numpy as np
import pytest

import tripgen
from tripgen import forward_kinematics
from tripgen.codegen.naming import c_sources
from tripgen.constants import Status
from tripgen.errors import GeneratedCError, ModelKeyError, TripgenError
from tripgen.robots import EXAMPLES
from tripgen.validate import objects
from tripgen.validate.build import BuildError, ValidationError, cache_root

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GENERATED = os.path.join(ROOT, "generated")


@pytest.fixture(scope="module")
def cache():
    """The tests' shared content-keyed cache (conftest's TRIPGEN_CACHE_DIR): the example
    folders are built once per suite, whichever test loads them first."""
    return cache_root()


def at(robot, names, q):
    robot.set_actuated_state(dict(zip(names, (float(v) for v in q))))
    return robot


def test_fk_jacobian_and_batches_equal_the_model(cache):
    arm = tripgen.load(os.path.join(GENERATED, "ur5"), cache)
    model = EXAMPLES["ur5"]()
    columns = [model.actuated_names.index(n) for n in arm.actuated_names]
    rng = np.random.default_rng(3)
    states = rng.uniform(-2.0, 2.0, (20, arm.nq))
    for q in states[:5]:
        at(model, arm.actuated_names, q)
        np.testing.assert_allclose(arm.fk("tool0", q), forward_kinematics(model, "tool0"),
                                   atol=1e-12)
        np.testing.assert_allclose(arm.jacobian("tool0", list(q)),
                                   model.jacobian("tool0")[:, columns], atol=1e-12)
    poses, statuses = arm.fk_batch("tool0", states, statuses=True)
    assert poses.shape == (20, 4, 4) and not statuses.any()
    jacobians = arm.jacobian_batch("tool0", states)
    for i in (0, 7, 19):
        assert np.array_equal(poses[i], arm.fk("tool0", states[i]))
        assert np.array_equal(jacobians[i], arm.jacobian("tool0", states[i]))
    assert np.array_equal(arm.jacobian_compact("tool0", states[0]),
                          arm.jacobian("tool0", states[0])[:, list(arm.coordinates("tool0"))])
    assert arm.ident("tool0") == "tool0" and arm.endeffectors == ("tool0",)
    assert arm.check_limits(states[0]) and not arm.check_limits(np.full(arm.nq, 10.0))


def test_ik_single_and_batch(cache):
    arm = tripgen.load(os.path.join(GENERATED, "ur5"), cache)
    rng = np.random.default_rng(5)
    q = rng.uniform(-1.0, 1.0, arm.nq)
    target = arm.fk("tool0", q)
    result = arm.ik("tool0", target, seed=q + 0.05)
    assert result.converged and result.status == "converged" and result.vector.shape == (6,)
    assert np.abs(arm.fk("tool0", result.vector) - target).max() < 1e-8
    assert list(result.q) == list(arm.actuated_names)
    short = arm.ik("tool0", target, seed=q + 0.5, max_iterations=1, max_restarts=0)
    assert not short.converged and short.status == "not_converged" and short.iterations == 1
    states = rng.uniform(-1.0, 1.0, (8, arm.nq))
    batch = arm.ik_batch("tool0", arm.fk_batch("tool0", states), seeds=states + 0.02)
    assert batch.converged.all() and batch.q.shape == (8, 6)
    one = arm.ik("tool0", arm.fk("tool0", states[3]), seed=states[3] + 0.02)
    assert np.array_equal(batch.q[3], one.vector) and batch.iterations[3] == one.iterations
    # the C's defaults, as values: the same as an IK without options
    assert arm.ik_options("tool0")["max_iterations"] == \
        getattr(arm.lib, "UR5_IK_DEFAULT_MAX_ITERATIONS")
    same = arm.ik("tool0", target, seed=q + 0.05, **arm.ik_options("tool0"))
    assert np.array_equal(same.vector, result.vector)


def test_float_robot_gives_float64_of_the_float_results(cache):
    arm = tripgen.load(os.path.join(GENERATED, "ur5_float"), cache)
    q = np.linspace(-1.0, 1.0, arm.nq)
    pose = arm.fk("tool0", q)
    assert pose.dtype == np.float64 and arm.real == "float"
    np.testing.assert_allclose(pose, forward_kinematics(at(EXAMPLES["ur5"](), arm.actuated_names,
                                                           q), "tool0"), atol=1e-5)
    assert arm.fk_batch("tool0", q[None, :])[0].tolist() == pose.tolist()


@pytest.mark.parametrize("folder", ["ur5", "ur5_float", "panda_float"])
def test_single_calls_give_what_the_public_c_writes_whatever_the_inputs_layout(cache, folder):
    # the single calls (templates/cffi/PREFIX_calls.c.j2: doubles, row-major) against the
    # batch loops, which call the public C functions in their own layout
    arm = tripgen.load(os.path.join(GENERATED, folder), cache)
    ee = arm.endeffectors[0]
    rng = np.random.default_rng(11)
    states = np.clip(rng.uniform(-1.2, 1.2, (6, arm.nq)), arm.lower, arm.upper)
    poses, jacobians = arm.fk_batch(ee, states), arm.jacobian_batch(ee, states)
    wide = np.zeros((arm.nq, 3))
    for q, pose, jac in zip(states, poses, jacobians):
        wide[:, 1] = q
        for given in (q, list(q), tuple(q), wide[:, 1], q.astype(np.float32).astype(float)
                      if arm.real == "float" else q):
            assert np.array_equal(arm.fk(ee, given), pose)
            assert np.array_equal(arm.jacobian(ee, given), jac)
        assert arm.fk(ee, q).flags.c_contiguous and arm.jacobian(ee, q).shape == (6, arm.nq)
        assert np.array_equal(arm.fk(ee, q.astype(np.float32)),
                              arm.fk(ee, q.astype(np.float32).astype(float)))
        # a target as an array, a strided view of one, nested lists: the same IK
        strided = np.asfortranarray(pose)
        result = arm.ik(ee, pose, seed=q + 0.02)
        for target in (strided, pose.tolist()):
            assert np.array_equal(arm.ik(ee, target, seed=q + 0.02).vector, result.vector)
        batch = arm.ik_batch(ee, pose[None], seeds=(q + 0.02)[None])
        assert np.array_equal(batch.q[0], result.vector)
        assert batch.iterations[0] == result.iterations and \
            batch.position_error[0] == result.position_error
        if arm.has_closed_form(ee):
            held = arm.closed_form_given(ee)   # (a 7R arm: the joint given, at q's angle)
            given = {} if held is None else {"given": q[held]}
            solutions = arm.ik_all(ee, pose, **given)
            assert np.array_equal(arm.ik_all(ee, strided, **given), solutions) and len(solutions)
            assert np.array_equal(arm.ik_all(ee, pose.tolist(), max_solutions=np.int64(1),
                                             **given), solutions[:1])
            assert arm.ik_all(ee, pose, max_solutions=0, **given).shape == (0, arm.nq)
            near, reached = arm.ik_nearest(ee, pose, q)
            assert reached and np.array_equal(arm.ik_nearest(ee, strided, list(q))[0], near)
    with pytest.raises(TripgenError, match=r"q must hold \d+ values"):
        arm.fk(ee, np.zeros(arm.nq + 1))
    if arm.real == "float":   # (a double beyond float's range is an infinity, as in numpy)
        with pytest.raises(GeneratedCError, match="ERR_NONFINITE"):
            arm.jacobian(ee, np.full(arm.nq, 1e300))
    with pytest.raises(TripgenError, match="q must be numbers"):
        arm.jacobian(ee, ["a"] * arm.nq)
    with pytest.raises(TripgenError, match="target must be a 4x4 pose, got shape"):
        arm.ik(ee, np.eye(3))


def test_an_ik_result_is_made_when_read_and_carries_every_field_when_pickled(cache):
    import dataclasses
    import pickle
    from tripgen.solvers.result import IKResult
    arm = tripgen.load(os.path.join(GENERATED, "ur5"), cache)
    q = np.linspace(-0.9, 0.9, arm.nq)
    result = arm.ik("tool0", arm.fk("tool0", q), seed=q + 0.05)
    assert isinstance(result, IKResult) and result and result.converged
    assert "pose" not in vars(result)              # nothing but the C's answer yet
    assert np.array_equal(result.pose, arm.fk("tool0", result.vector))
    assert result.q == dict(zip(arm.actuated_names, result.vector.tolist()))
    assert result.actuated_state == result.q and result.virtual_state
    assert result.message == "reached the target within the tolerances"
    assert result.solver == "C ur5_ik_tool0" and result.coordinates == "actuated"
    copy = pickle.loads(pickle.dumps(arm.ik("tool0", arm.fk("tool0", q), seed=q + 0.05)))
    fields = [f.name for f in dataclasses.fields(IKResult)]
    for name in fields:
        assert np.array_equal(getattr(copy, name), getattr(result, name)), name
    assert "_source" not in vars(copy)
    moved = dataclasses.replace(result, message="moved")
    assert moved.message == "moved" and np.array_equal(moved.pose, result.pose)
    far = arm.ik("tool0", arm.fk("tool0", q), seed=q + 0.5, max_iterations=1, max_restarts=0)
    assert not far and far.status == "not_converged" and far.iterations == 1
    assert far.message.startswith("did not reach the target")


def test_closed_chain_mappings_and_failed_rows(cache):
    leg = tripgen.load(os.path.join(GENERATED, "triped_leg"), cache)
    q = np.array([0.1, -0.1, 0.2])
    v = leg.actuated_to_virtual(q)
    np.testing.assert_allclose(leg.virtual_to_actuated(v), q, atol=1e-9)
    group = leg.groups[0]
    a = q[:2]   # the closure's actuated coordinates: the two swing joints
    group_v = leg.group_actuated_to_virtual(group, a)
    np.testing.assert_allclose(leg.group_virtual_to_actuated(group, group_v), a, atol=1e-9)
    # a state the mechanism cannot take: an error for one call, a NaN row in a batch
    far = np.array([20.0, -20.0, 0.0])
    with pytest.raises(GeneratedCError) as error:
        leg.fk(leg.endeffectors[0], far)
    assert error.value.status == Status.ERR_NO_CLOSURE and "ERR_NO_CLOSURE" in str(error.value)
    poses, statuses = leg.fk_batch(leg.endeffectors[0], np.stack([q, far]), statuses=True)
    assert statuses.tolist() == [0, 5] and np.isnan(poses[1]).all()
    assert np.array_equal(poses[0], leg.fk(leg.endeffectors[0], q))
    np.testing.assert_allclose(leg.actuated_to_virtual_batch(q[None, :])[0], v)


def test_bad_input_names_what_is_wrong(cache):
    arm = tripgen.load(os.path.join(GENERATED, "ur5"), cache)
    with pytest.raises(TripgenError, match=r"ur5_fk_tool0: q must hold 6 values"):
        arm.fk("tool0", [0.0, 1.0])
    with pytest.raises(ModelKeyError, match="no end effector 'tool'; it has tool0"):
        arm.fk("tool", np.zeros(6))
    with pytest.raises(GeneratedCError, match="ERR_NONFINITE"):
        arm.jacobian("tool0", np.full(6, np.nan))
    with pytest.raises(GeneratedCError, match="ERR_NOT_RIGID") as error:
        arm.ik("tool0", np.ones((4, 4)))
    assert error.value.status == Status.ERR_NOT_RIGID
    with pytest.raises(TripgenError, match="unknown IK option max_iteration"):
        arm.ik("tool0", np.eye(4), max_iteration=3)
    with pytest.raises(GeneratedCError, match="ERR_OPTIONS"):
        arm.ik("tool0", np.eye(4), max_iterations=-1)
    with pytest.raises(GeneratedCError, match=r"target 1: ERR_NOT_RIGID"):
        arm.ik_batch("tool0", np.stack([np.eye(4), np.ones((4, 4))]))
    with pytest.raises(TripgenError, match=r"the states must be an \(N, 6\) array"):
        arm.fk_batch("tool0", np.zeros(6))


def test_cache_is_keyed_by_content_and_keeps_no_scratch(tmp_path):
    folder = tmp_path / "arm"
    shutil.copytree(os.path.join(GENERATED, "ur5"), folder)
    cache = tmp_path / "cache"

    def extensions():
        return sorted(e for e in os.listdir(cache) if e != objects.FOLDER)

    tripgen.load(str(folder), str(cache))
    assert len(extensions()) == 1
    stored = sorted(os.listdir(cache / objects.FOLDER))
    assert len(stored) == len(c_sources("ur5"))            # an object per C file
    tripgen.load(str(folder), str(cache))            # from the cache
    assert len(extensions()) == 1
    source = folder / "ur5.c"
    source.write_text(source.read_text() + "\n/* changed */\n")
    tripgen.load(str(folder), str(cache))            # a changed folder: built anew ...
    entries = extensions()
    assert len(entries) == 2 and not [e for e in entries if e.startswith(".build")]
    assert all(len(os.listdir(cache / e)) == 1 for e in entries)   # the extension alone
    # ... of the objects it had: a comment changes none of them
    assert sorted(os.listdir(cache / objects.FOLDER)) == stored
    source.write_text(source.read_text() + "\nint ur5_probe(void) { return 1; }\n")
    tripgen.load(str(folder), str(cache))            # one changed object, compiled anew
    assert len(set(os.listdir(cache / objects.FOLDER)) - set(stored)) == 1
    # a folder that does not build: a clear error, and no scratch folder left behind
    entries = sorted(os.listdir(cache))
    source.write_text(source.read_text() + "\nthis is not C;\n")
    with pytest.raises(BuildError, match="the generated C does not build"):
        tripgen.load(str(folder), str(cache))
    assert sorted(os.listdir(cache)) == entries


def test_folder_from_an_older_tripgen_says_regenerate(tmp_path):
    folder = tmp_path / "arm"
    shutil.copytree(os.path.join(GENERATED, "ur5"), folder)
    manifest = (folder / "tripgen.json").read_text()
    start = manifest.index('  "c_names"')
    end = manifest.index("\n  },\n", start) + len("\n  },\n")
    (folder / "tripgen.json").write_text(manifest[:start] + manifest[end:])
    with pytest.raises(ValidationError, match="generated by an older tripgen; regenerate it"):
        tripgen.load(str(folder), str(tmp_path / "cache"))
    with pytest.raises(ValidationError, match="no tripgen.json"):
        tripgen.load(str(tmp_path), str(tmp_path / "cache"))


def test_closed_chain_ik_ik_step_and_mappings_against_the_model(cache):
    leg = tripgen.load(os.path.join(GENERATED, "triped_leg"), cache)
    ee = leg.endeffectors[0]
    model = EXAMPLES["triped_leg"]()
    q = np.array([0.1, -0.1, 0.2])
    target = leg.fk(ee, q)
    result = leg.ik(ee, target)
    assert result.converged and np.abs(leg.fk(ee, result.vector) - target)[:3, 3].max() < 1e-9
    # the virtual state is the model's at the answer
    at(model, leg.actuated_names, result.vector)
    state = model.get_virtual_state()
    for transformation, values in result.virtual_state.items():
        for key, value in values.items():
            assert abs(value - state[transformation][key]) < 1e-9
    q_next, residuals = leg.ik_step(ee, q + 0.05, target)
    assert residuals[0] > 0 and np.linalg.norm(leg.fk(ee, q_next)[:3, 3] - target[:3, 3]) < \
        residuals[0]
    # the group's mappings, against the model's virtual state
    at(model, leg.actuated_names, q)
    group = leg.groups[0]
    names = model.get_groups()[group].virtual_keys
    reference = [model.get_virtual_state()[t][k] for t, k in names]
    np.testing.assert_allclose(leg.group_actuated_to_virtual(group, q[:2]), reference,
                               atol=1e-9)
    v = leg.actuated_to_virtual_batch(np.stack([q, q + 0.01]))
    back, statuses = leg.virtual_to_actuated_batch(v, statuses=True)
    assert not statuses.any()
    np.testing.assert_allclose(back, np.stack([q, q + 0.01]), atol=1e-9)


def test_extra_compile_flags_are_part_of_the_cache_key_and_a_bad_one_is_a_build_error(
        tmp_path, monkeypatch):
    folder = os.path.join(GENERATED, "excavator")
    tripgen.load(folder)                        # the shared cache, under conftest's flags
    shared = {e for e in os.listdir(cache_root()) if e.startswith("_tripgen_excavator_")}
    cache = tmp_path / "cache"
    monkeypatch.setenv("TRIPGEN_CFLAGS", os.environ.get("TRIPGEN_CFLAGS", "") +
                       " -DTRIPGEN_FLAG_PROBE=1")
    tripgen.load(folder, str(cache))
    [entry] = set(os.listdir(cache)) - {objects.FOLDER}
    assert entry.startswith("_tripgen_excavator_") and entry not in shared
    monkeypatch.setenv("TRIPGEN_CFLAGS", "-fno-such-flag-in-any-gcc")
    with pytest.raises(BuildError, match="the generated C does not build"):
        tripgen.load(folder, str(cache))
    monkeypatch.setenv("TRIPGEN_CFLAGS", "-DX='unclosed")
    with pytest.raises(TripgenError, match="TRIPGEN_CFLAGS=.* cannot be split into flags"):
        tripgen.load(folder, str(cache))


def test_the_c_ik_refuses_a_step_that_raises_the_error_as_the_python_reference(cache):
    # (tests/test_ik.py's target across the elbow's singularity: the C takes the same steps)
    from test_ik import ACROSS_THE_ELBOW
    arm = tripgen.load(os.path.join(GENERATED, "ur5"), cache)
    model = EXAMPLES["ur5"]()
    target = arm.fk("tool0", np.array(ACROSS_THE_ELBOW))
    result = arm.ik("tool0", target, seed=np.zeros(6), max_restarts=0)
    reference = tripgen.NewtonSolver(model, "tool0", orientation=True,
                                     options={"max_restarts": 0}).solve(target, np.zeros(6))
    assert result.converged and reference.converged
    assert result.iterations == reference.iterations <= 12
