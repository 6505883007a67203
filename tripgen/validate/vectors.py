"""Reference vectors for the firmware tests: what the Python model says the generated C returns.

``test_sources(directory)`` renders, for a generated directory, ``<p>_vectors.h`` (inputs in the
generated precision, expected outputs in double) and ``<p>_test.c`` (a test function that runs
every generated function against them and on bad input), from templates in ``templates/tests``.
"""
import copy

import numpy as np

from ..codegen import emit
from ..constants import Status
from ..model import forward_kinematics
from .compare import fresh_robot, sample_states
from .trusted import trusted_folder

STATES, IK_TARGETS = 6, 4
TOLERANCE = {"double": 1e-9, "float": 1e-4}


def reference_vectors(directory, seed=7, robot=None, folder=None):
    """The spec and ``{name: data}`` the vector template needs (``robot``: the model, if not the
    one the directory's tripgen.json names; ``folder``: the directory already checked, a
    :class:`tripgen.validate.trusted.TrustedFolder`)."""
    # (vectors of another model would mislead: the folder must be what the model generates)
    folder = folder or trusted_folder(directory, robot)
    spec, robot = folder.spec, folder.robot
    pristine = copy.deepcopy(robot)
    rng = np.random.default_rng(seed)
    random_states, degenerate = sample_states(spec, rng, 4 * STATES)
    states, robots = [], []
    for q in degenerate[:1] + random_states:
        if spec.real == "float":
            q = q.astype(np.float32).astype(float)
        model = fresh_robot(pristine, spec, q)
        if model is not None:
            states.append(q)
            robots.append(model)
        if len(states) == STATES:
            break
    columns = [robot.actuated_names.index(n) for n in spec.actuated_names]
    endeffectors = []
    for ee in spec.endeffectors:
        poses = [forward_kinematics(m, ee.frame).ravel(order="F") for m in robots]
        jacobians = [m.jacobian(ee.frame)[:, columns].ravel(order="F") for m in robots]
        targets = [forward_kinematics(m, ee.frame).ravel(order="F")
                   for m in robots[1:IK_TARGETS + 1]]
        entry = {"name": ee.name, "ident": ee.ident, "poses": poses, "jacobians": jacobians,
                 "targets": targets, "full": not ee.position_only_default, "closed": False}
        if ee.closed_form is not None:
            entry.update(closed_form_vectors(pristine, spec, ee, targets,
                                             states[1:IK_TARGETS + 1]))
        endeffectors.append(entry)
    virtual = []
    for m in robots:
        state = m.get_virtual_state()
        virtual.append([state[t][k] for t, k in (n.rsplit(".", 1) for n in spec.virtual_names)])
    data = {"states": states, "endeffectors": endeffectors, "virtual": virtual,
            "tolerance": TOLERANCE[spec.real],
            "far": [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 50.0, 50.0, 50.0, 1.0],
            "beyond": [(u if u is not None else 1.0) + 1.0 for u in spec.upper]}
    return spec, data


def closed_form_vectors(robot, spec, ee, targets, states):
    """Every closed-form solution of each target (the Python reference, tripgen.solvers.
    closed_form, in the C's order; q vectors of the C, their other coordinates 0 clamped into
    the limits) and, for a 7R arm, the given joint at the target's state."""
    from ..closed_form import ClosedFormSolver
    g = ee.closed_form
    solver = ClosedFormSolver(robot, ee.name, given=g.given_name or None)
    lower = np.array([-np.inf if x is None else x for x in spec.lower])
    upper = np.array([np.inf if x is None else x for x in spec.upper])
    rest = np.clip(0.0, lower, upper)
    columns = [spec.actuated_names.index(n) for n in solver.names]
    solutions = []
    for target, state in zip(targets, states):
        # (float: the C sees the target rounded, which no state reaches to the reference's
        # 1e-8; its solutions are those of the target to the float tolerance)
        pose = np.array(target, dtype=float).reshape(4, 4, order="F")
        given = float(state[g.given_index]) if g.given_index >= 0 else None
        rows = []
        for s in solver.solve_all(pose, given=given):
            q = rest.copy()
            q[columns] = s
            rows.append(q)
        solutions.append(rows)
    return {"closed": True, "given_index": g.given_index, "solutions": solutions}


# the budget's distribution: seeded states within the limits (unbounded: [-pi, pi]), each call
# measured at each that the mechanism takes (its actuated_to_virtual OK: a closed chain's state
# may not close; an IK at the FK of the state, from zeros)
BUDGET_SAMPLES = 100
BUDGET_SEED = 11


def budget_samples(spec, count=BUDGET_SAMPLES, seed=BUDGET_SEED):
    states, _ = sample_states(spec, np.random.default_rng(seed), count)
    return [[float(x) for x in (q.astype(np.float32) if spec.real == "float" else q)]
            for q in states]


def test_sources(directory, robot=None, folder=None):
    """``{file name: text}``: the vectors header, the test source and the budget source of a
    generated directory (``folder``: as :func:`reference_vectors` takes it)."""
    spec, data = reference_vectors(directory, robot=robot, folder=folder)
    data = dict(data, budget_samples=budget_samples(spec))
    return {f"{spec.prefix}_{kind}": emit.render(f"tests/PREFIX_{kind}.j2", spec, data=data,
                                                 budget_calls=budget_calls(spec))
            for kind in ("vectors.h", "test.c", "budget.c")}


# How the budget image calls each kind of entry point ({n}: its C name; {t}: the reference
# target of its end effector; {g}: the given joint's index; {a2v}/{init}: the C names of the
# group's and the robot's first solve, which set up the inputs), and what it does just before
# (not measured): tracked calls are the third sample of a control loop.
BUDGET_CALLS = {
    "ik_options_default": ("", "{n}(&options)"),
    "check_limits": ("", "{n}(q)"),
    "actuated_to_virtual": ("", "{n}(q, 0, v)"),
    "virtual_to_actuated": ("", "{n}({p}_budget_v, 0, out)"),
    "track_reset": ("", "{n}(&track)"),
    "track_init": ("", "{n}(&track, q)"),
    "group_actuated_to_virtual": ("{gather}", "{n}(ga, 0, gv)"),
    "group_virtual_to_actuated": ("{gather} (void){a2v}(ga, 0, gv);", "{n}(gv, 0, ga)"),
    "fk": ("", "{n}(q, pose)"),
    "jacobian": ("", "{n}(q, jac)"),
    "jacobian_compact": ("", "{n}(q, jac)"),
    "ik": ("", "{n}({t}, zeros, 0, out, &result)"),
    "ik_step": ("", "{n}(q, {t}, 0, out, residuals)"),
    "ik_all_given": ("", "{n}({t}, q[{g}], solutions, {P}_IK_ALL_MAX, &count)"),
    "ik_all": ("", "{n}({t}, solutions, {P}_IK_ALL_MAX, &count)"),
    "ik_nearest": ("", "{n}({t}, q, out)"),
    "track_fk": ("(void){init}(&track, near); (void){n}(&track, nearer, pose);",
                 "{n}(&track, q, pose)"),
    "track_jacobian": ("(void){init}(&track, near); (void){n}(&track, nearer, jac);",
                       "{n}(&track, q, jac)"),
    "track_ik": ("(void){init}(&track, near);", "{n}(&track, {t}, nearer, 0, out, &result)"),
}


def budget_calls(spec):
    """``[{"name", "setup", "call", "void"}]``: the budget image's call of every row of the table
    of entry points ("name" without the prefix, as the budget rows print it)."""
    p, calls = spec.prefix, []
    groups = {g.name: g for g in spec.groups}
    owners = {ee.name: ee for ee in spec.endeffectors}
    for row in spec.entry_points:
        setup, call = BUDGET_CALLS[row.kind]
        ee, group = owners.get(row.owner), groups.get(row.owner)
        fields = {"n": row.name, "p": p, "P": spec.macro,
                  "t": f"{p}_budget_target_{ee.ident}" if ee else "",
                  "g": ee.closed_form.given_index if ee and ee.closed_form else -1,
                  "init": spec.entry("track_init").name if spec.has("track_init") else "",
                  "a2v": spec.entry("group_actuated_to_virtual", group.name).name
                  if group else "",
                  "gather": " ".join(f"ga[{k}] = q[{i}];" for k, i in enumerate(group.q_index))
                  if group else ""}
        calls.append({"name": row.name[len(p) + 1:], "setup": setup.format(**fields),
                      "call": call.format(**fields), "void": row.returns == "void",
                      # a sample's target: the FK of its state (not measured)
                      "target_fk": spec.entry("fk", ee.name).name
                      if ee and "{t}" in call else "", "target": fields["t"],
                      "reference": f"{p}_vec_target_{ee.ident}" if ee else ""})
    return calls



def fuzz_source(directory):
    """``(file name, text)`` of the fuzzing harness of a generated directory (see
    ``firmware_tests/fuzz.h``)."""
    folder = trusted_folder(directory)
    spec, robot = folder.spec, folder.robot
    index = {(row.kind, row.owner): i for i, row in enumerate(spec.entry_points)}
    return f"{spec.prefix}_fuzz.c", emit.render(
        "tests/PREFIX_fuzz.c.j2", spec, box_closes=box_closes(robot),
        jacobian_norms={ee.ident: jacobian_norms(robot, ee) for ee in spec.endeffectors},
        scenarios=fuzz_scenarios(spec),
        entry_index=lambda kind, owner="": index[(kind, owner)],
        status_mask=lambda row: 1 | sum(1 << int(Status[name]) for name in row.statuses))


# The fuzzing harness's scenario that calls each kind of entry point ({i}: the owner's C
# identifier), and how many times it is drawn per round; robot-wide tracking is called by the
# end effectors' tracking scenarios.  The harness counts the calls of every row of the table
# and fails on a row never called.
FUZZ_SCENARIOS = {
    "ik_options_default": ("fuzz_limits", 1), "check_limits": ("fuzz_limits", 1),
    "actuated_to_virtual": ("fuzz_robot_mappings", 1),
    "virtual_to_actuated": ("fuzz_robot_mappings", 1),
    "track_reset": (None, 0), "track_init": (None, 0),
    "group_actuated_to_virtual": ("fuzz_group_{i}", 1),
    "group_virtual_to_actuated": ("fuzz_group_{i}", 1),
    "fk": ("fuzz_fk_{i}", 2), "jacobian": ("fuzz_jacobian_{i}", 1),
    "jacobian_compact": ("fuzz_jacobian_compact_{i}", 1), "ik": ("fuzz_ik_{i}", 1),
    "ik_step": ("fuzz_ik_step_{i}", 1), "ik_all_given": ("fuzz_ik_all_{i}", 4),
    "ik_all": ("fuzz_ik_all_{i}", 4), "ik_nearest": ("fuzz_ik_nearest_{i}", 2),
    "track_fk": ("fuzz_track_{i}", 4), "track_jacobian": ("fuzz_track_{i}", 0),
    "track_ik": ("fuzz_track_{i}", 0),
}


def fuzz_scenarios(spec):
    """The harness's draw of scenarios: each scenario of the table's rows, as often as its
    weight (a 7R arm's ik_all beside ik_all_given has a scenario of its own)."""
    drawn, seen = [], set()
    for row in spec.entry_points:
        pattern, weight = FUZZ_SCENARIOS[row.kind]
        if row.kind == "ik_all" and spec.has("ik_all_given", row.owner):
            pattern, weight = "fuzz_ik_all_default_{i}", 1
        if pattern is None:
            continue
        name = pattern.format(i=row.ident)
        if name not in seen:
            seen.add(name)
            drawn += [name] * weight
    return drawn


def jacobian_norms(robot, ee):
    """Frobenius norms of the linear and the angular rows of an end effector's Jacobian (its own
    coordinates) at the build state, and of the whole.  Where closures lose rank (near the edge
    of what the rods reach) the Jacobian grows with the closure's ill-conditioning, and so does
    the spread between two closure solves that both meet the tolerance -- an IK's internal one and
    its q_out's FK, a tracked and an untracked Jacobian: the harness scales its slack by the
    Jacobian's growth over these."""
    jac = robot.jacobian(ee.frame)[:, [robot.actuated_names.index(n)
                                       for n in ee.coordinate_names]]
    linear, angular = float(np.linalg.norm(jac[:3])), float(np.linalg.norm(jac[3:]))
    # a block that vanishes at the build state (a tip on an axis) must not make growth unbounded
    floor = 1e-3 * max(linear, angular, 1e-9)
    linear, angular = max(linear, floor), max(angular, floor)
    return linear, angular, float(np.hypot(linear, angular))


def box_closes(robot, samples=400):
    """``{closure group name: whether the model closes it at every one of ``samples`` Halton
    points of its actuated limits box}``, each solved from the build state as the generated C
    does without a warm start.  A box of limits around a reachable set that is not a box (the
    TriPed's far corner) has states the mechanism cannot take."""
    from ..errors import ClosureError
    from ..solvers.targets import box_point, halton, sampling_box
    result = {}
    for group in robot.groups:
        if group.closure is None:
            continue
        closure = group.closure
        limits = group.actuated_limits
        state = group.get_virtual_state()
        start_v = [state[t][key] for t, key in group.virtual_keys]
        start_a = [group.get_actuated_state()[n] for n in group.actuated_names]
        lower, upper = sampling_box(np.array([limits[n][0] for n in group.actuated_names]),
                                    np.array([limits[n][1] for n in group.actuated_names]))
        closes = True
        for k in range(1, samples + 1):
            a = box_point(lower, upper, halton(k, len(group.actuated_names)))
            try:
                closure.solve_virtual(a, start_v, start_a)
            except ClosureError:
                closes = False
                break
        result[group.get_name()] = closes
    return result
