"""Validation rows of the functions beyond FK, Jacobian, numeric IK and the robot's mappings:
the compact Jacobian, the Newton step, the closed-form IK, the groups' mappings, the limits
check, the IK defaults and the tracked calls.

Each check compares the C with what does not share its algorithm -- the model's FK, the limits,
the model's mappings, the untracked function -- and, for the closed forms, also with the Python
mirror of the C solver (tripgen.closed_form) and for completeness: the state a target
was made from is among the solutions (up to whole turns) wherever the arm is not singular there.
"""
import math

import numpy as np

from ..constants import CLOSED_FORM, IK_DEFAULTS, Status
from ..model import forward_kinematics
from ..closed_form import ClosedFormSolver
from ..utility import Rotation
from ..errors import GeneratedCError
from .report import Check

# closed forms: a solution reaches its target (the model's FK) within the header's tolerance
# plus the rounding of a check in the real type, relative to the target's distance from the base
CHECK_ROUNDING = {"double": 1e-11, "float": 5e-6}
# completeness: the source state among the solutions, per joint, times (1 + 1/manipulability),
# checked where the manipulability (sqrt det JᵀJ of the solved columns) exceeds the floor
SOURCE_TOLERANCE = {"double": 1e-9, "float": 1e-3}
MANIPULABILITY_FLOOR = {"double": 1e-7, "float": 1e-3}
# tracked answers against the untracked function at the same q (relative beyond 1): FK, Jacobian
# (a float prediction closes to the closure tolerance without the untracked solve's polish, which
# near the rods' reach shows in the pose and more in the Jacobian; another branch is off by 0.1)
TRACK_TOLERANCE = {"double": {"track_fk": 1e-7, "track_jacobian": 1e-7},
                   "float": {"track_fk": 2e-3, "track_jacobian": 5e-2}}
# ik_nearest against the nearest solution of ik_all (squared distance, relative)
NEAREST_TOLERANCE = {"double": 1e-9, "float": 1e-4}


def pose_error(pose, target):
    """(position error, rotation angle) between two 4x4 poses."""
    position = float(np.linalg.norm(pose[:3, 3] - target[:3, 3]))
    rotation = target[:3, :3] @ pose[:3, :3].T
    angle = float(np.linalg.norm(Rotation.from_matrix(_orthonormal(rotation)).as_rotvec()))
    return position, angle


def _orthonormal(m):
    u, _, vt = np.linalg.svd(m)
    r = u @ vt
    return r if np.linalg.det(r) > 0 else u @ np.diag([1, 1, -1]) @ vt


def source_states(spec, ee, rng, count):
    """States for closed-form targets: uniform within the limits, and built on purpose with
    each of the chain's joints in turn at its lower and its upper limit and at the angles where
    arms turn singular (0, ±π/2, ±π, tiny)."""
    lower = np.array([-math.pi if v is None else v for v in spec.lower])
    upper = np.array([math.pi if v is None else v for v in spec.upper])
    special = (0.0, 1e-9, -1e-7, 1e-5, math.pi / 2, -math.pi / 2, math.pi, -math.pi)
    states = []
    for n in range(count):
        q = lower + rng.random(spec.nq) * (upper - lower)
        if n % 3 and ee.indices:
            k = ee.indices[(n // 3) % len(ee.indices)]
            choice = (n // (3 * len(ee.indices))) % (2 + len(special))
            value = (lower[k], upper[k])[choice] if choice < 2 else special[choice - 2]
            if lower[k] <= value <= upper[k]:
                q[k] = value
        states.append(q)
    return states


def _real(spec, x):
    return np.asarray(x, dtype=np.float32).astype(float) if spec.real == "float" else \
        np.asarray(x, dtype=float)


def within_limits(spec, q):
    """Within the limits as the generated code stores them (rounded to its precision); NaN is
    outside."""
    real = np.float32 if spec.real == "float" else float
    return all((lo is None or v >= float(real(lo))) and (hi is None or v <= float(real(hi)))
               for v, lo, hi in zip(q, spec.lower, spec.upper))


def _turn_distance(a, b, revolute):
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    return np.where(revolute, np.abs(np.remainder(d + math.pi, 2 * math.pi) - math.pi),
                    np.abs(d))


def _manipulability(ctx, robot, ee, solved):
    """sqrt det(JᵀJ) of the model's Jacobian at ``robot``'s state over the ``solved`` columns
    (position rows only for a position-only closed form): 0 at a singularity."""
    jac = robot.jacobian(ee.frame)[:, [ctx.pristine.actuated_names.index(
        ctx.spec.actuated_names[c]) for c in solved]]
    if ee.closed_form.position_only:
        jac = jac[:3]
    return math.sqrt(max(float(np.linalg.det(jac.T @ jac)), 0.0))


def _targets(ctx, ee, count, at_default=False):
    """``(q, model at q, target)`` of the source states the model can take (``at_default``: a
    7R arm's given joint at its default, as ik_all takes it)."""
    for q in source_states(ctx.spec, ee, ctx.rng, count):
        if at_default:
            q[ee.closed_form.given_index] = ee.closed_form.given_default
        q = _real(ctx.spec, q)
        robot = ctx.fresh(q)
        if robot is not None:
            yield q, robot, forward_kinematics(robot, ee.frame)


def check_closed_form(report, ctx, ee, count):
    """ik_all (and ik_all_given) of a closed-form end effector: every solution by the model's FK
    and the limits, the source state among them where the arm is not singular, the same
    solutions as the Python mirror (double), and out-of-reach targets unreachable."""
    spec, compiled, pristine = ctx.spec, ctx.compiled, ctx.pristine
    g = ee.closed_form
    solver = ClosedFormSolver(pristine, ee.name)
    columns = [spec.actuated_names.index(n) for n in solver.names]
    solved = [c for c in columns if c != g.given_index]
    revolute = np.array([i != (g.joint[g.prismatic] if g.prismatic >= 0 else -1)
                         for i in range(spec.nq)])
    kinds = ["ik_all_given", "ik_all"] if g.given >= 0 else ["ik_all"]
    tol = CLOSED_FORM["tolerance"][spec.real]
    for kind in kinds:
        row = spec.entry(kind, ee.name)
        false, missed, unreachable, mirror, worst, singular, cases = 0, 0, 0, 0, 0.0, 0, 0
        for q, robot, target in _targets(ctx, ee, count, kind == "ik_all" and g.given >= 0):
            cases += 1
            given = float(q[g.given_index]) if kind == "ik_all_given" else None
            solutions = compiled.ik_all(ee.name, target, given=given)
            if len(solutions) == 0:
                unreachable += 1
                continue
            scale = 1.0 + float(np.linalg.norm(target[:3, 3]))
            bound = tol * scale + CHECK_ROUNDING[spec.real] * scale
            for s in solutions:
                check = ctx.fresh(s)
                if check is None or not within_limits(spec, s):
                    false += 1
                    continue
                position, angle = pose_error(forward_kinematics(check, ee.frame), target)
                if g.position_only:
                    angle = 0.0
                worst = max(worst, position, angle)
                false += position > bound or angle > bound
            manipulability = _manipulability(ctx, robot, ee, solved)
            if manipulability > MANIPULABILITY_FLOOR[spec.real]:
                allowed = SOURCE_TOLERANCE[spec.real] * (1.0 + 1.0 / manipulability)
                if len(solutions) < CLOSED_FORM["max_solutions"] and not any(
                        np.all(_turn_distance(s[solved], q[solved], revolute[solved]) <= allowed)
                        for s in solutions):
                    missed += 1
            else:
                singular += 1
            if spec.real == "double":
                python = solver.solve_all(target, given=given if g.given >= 0 else None) \
                    if kind == "ik_all_given" else solver.solve_all(
                        target, **({"given": g.given_default} if g.given >= 0 else {}))
                mirror += len(python) != len(solutions)
        note = (f"{false} false solutions, {missed} source states missed, {unreachable} "
                f"reachable targets unreachable, {singular} singular sources (no completeness "
                f"check)" + (f", {mirror} counts differ from Python" if spec.real == "double"
                             else ""))
        report.checks.append(Check(row.name, cases, worst, tol, false == missed == unreachable
                                   == mirror == 0 and cases > 0, note, entry=row.name))
        ctx.progress.step(f"{ee.name}: {kind}")


def check_nearest(report, ctx, ee, count):
    """ik_nearest: OK exactly where ik_all is, reaches its target (model FK) within the limits,
    no solution of ik_all nearer q_near (each angle at its turn nearest within the limits; at a
    singular target its free joint is q_near's instead), unsolved coordinates q_near's."""
    spec, compiled = ctx.spec, ctx.compiled
    g = ee.closed_form
    row = spec.entry("ik_nearest", ee.name)
    tol = CLOSED_FORM["tolerance"][spec.real]
    chain = list(ee.indices)
    solved = [c for c in chain if c != g.given_index]
    others = [i for i in range(spec.nq) if i not in solved]
    prismatic = g.joint[g.prismatic] if g.prismatic >= 0 else -1
    wrong = cases = 0
    lower = np.array([-math.inf if v is None else v for v in spec.lower])
    upper = np.array([math.inf if v is None else v for v in spec.upper])

    def distance(s, near):
        total = 0.0
        for i in solved:
            best = s[i]
            if i != prismatic:
                for m in range(-3, 4):
                    y = s[i] + 2 * math.pi * (round((near[i] - s[i]) / (2 * math.pi)) + m)
                    if lower[i] <= y <= upper[i] and abs(y - near[i]) < abs(best - near[i]):
                        best = y
            total += (best - near[i]) ** 2
        return total

    for q, robot, target in _targets(ctx, ee, count):
        cases += 1
        near = _real(spec, q + ctx.rng.uniform(-0.5, 0.5, spec.nq))
        near = np.clip(near, np.maximum(lower, -1e3), np.minimum(upper, 1e3))
        near = _real(spec, near)
        given = {"given": float(near[g.given_index])} if g.given >= 0 else {}
        out, reached = compiled.ik_nearest(ee.name, target, near)
        solutions = compiled.ik_all(ee.name, target, **given)
        if reached != (len(solutions) > 0):
            wrong += 1
            continue
        if not reached:
            continue
        check = ctx.fresh(out)
        position, angle = pose_error(forward_kinematics(check, ee.frame), target) \
            if check is not None else (math.inf, math.inf)
        scale = 1.0 + float(np.linalg.norm(target[:3, 3]))
        bound = (tol + CHECK_ROUNDING[spec.real]) * scale
        best = min(distance(s, near) for s in solutions)
        # at a singular target the free joint is q_near's, not ik_all's representative
        singular = _manipulability(ctx, robot, ee, solved) <= MANIPULABILITY_FLOOR[spec.real]
        wrong += (not within_limits(spec, out) or position > bound or
                  (angle > bound and not g.position_only) or
                  (distance(out, near) > best + NEAREST_TOLERANCE[spec.real] * (1 + best)
                   and not singular) or
                  not np.array_equal(out[others], near[others]))
    report.checks.append(Check(row.name, cases, float(wrong), 0.0, wrong == 0 and cases > 0,
                               f"{wrong} answers not the nearest valid solution",
                               entry=row.name))


def check_jacobian_compact(report, ctx, ee, states):
    spec = ctx.spec
    row = spec.entry("jacobian_compact", ee.name)
    wrong = 0
    for q in states:
        q = _real(spec, q)
        status_c, compact, indices = ctx.generated.jacobian_compact(ee.ident, q)
        status_j, jac = ctx.generated.jacobian(ee.ident, q)
        wrong += status_c != status_j or indices != list(ee.indices) or (
            status_c == 0 and not np.array_equal(compact, jac[:, indices]))
    report.checks.append(Check(row.name, len(states), float(wrong), 0.0, wrong == 0,
                               "bit for bit the full Jacobian's columns" if not wrong else
                               f"{wrong} differ from the full Jacobian", entry=row.name))


def check_ik_step(report, ctx, ee, count):
    """One Newton step: its residuals are the model's pose error at q, q_next within the
    limits."""
    spec, compiled = ctx.spec, ctx.compiled
    row = spec.entry("ik_step", ee.name)
    full = not ee.position_only_default
    worst, wrong, cases = 0.0, 0, 0
    tolerance = 1e-9 if spec.real == "double" else 1e-3
    states = source_states(spec, ee, ctx.rng, 2 * count)
    for q, q_target in zip(states[:count], states[count:]):
        q, q_target = _real(spec, q), _real(spec, q_target)
        robot, goal = ctx.fresh(q), ctx.fresh(q_target)
        if robot is None or goal is None:
            continue
        cases += 1
        target = forward_kinematics(goal, ee.frame)
        try:
            q_next, residuals = compiled.ik_step(ee.name, q, target)
        except GeneratedCError:    # an error status where the model closes: wrong
            wrong += 1
            continue
        position, angle = pose_error(forward_kinematics(robot, ee.frame), target)
        error = max(abs(residuals[0] - position),
                    abs(residuals[1] - angle) if full else 0.0) / (1 + position)
        worst = max(worst, error)
        wrong += error > tolerance or not within_limits(spec, q_next)
    report.checks.append(Check(row.name, cases, worst, tolerance, wrong == 0 and cases > 0,
                               f"residuals against the model's pose error; {wrong} wrong",
                               entry=row.name))


def check_group_mappings(report, ctx, group, states):
    """A group's own mappings against the model's virtual state, and a -> v -> a."""
    spec, compiled = ctx.spec, ctx.compiled
    a2v = spec.entry("group_actuated_to_virtual", group.name)
    v2a = spec.entry("group_virtual_to_actuated", group.name)
    tolerance = 1e-9 if spec.real == "double" else 1e-4
    error = round_trip = 0.0
    wrong = cases = 0
    for q in states:
        q = _real(spec, q)
        robot = ctx.fresh(q)
        a = q[list(group.q_index)]
        cases += 1
        try:
            v = compiled.group_actuated_to_virtual(group.name, a)
        except GeneratedCError:
            wrong += robot is not None      # the model closes there: so must the C
            continue
        if robot is None:
            continue
        state = robot.get_virtual_state()
        reference = np.array([state[t][k] for t, k in (n.rsplit(".", 1)
                                                       for n in group.virtual_names)])
        error = max(error, float(np.max(np.abs(v - reference) /
                                        np.maximum(1.0, np.abs(reference)))))
        try:
            back = compiled.group_virtual_to_actuated(group.name, v)
            round_trip = max(round_trip, float(np.max(np.abs(back - a))))
        except GeneratedCError:
            wrong += 1
    report.checks.append(Check(a2v.name, cases, error, tolerance,
                               wrong == 0 and error <= tolerance,
                               f"{wrong} wrong statuses" if wrong else "", entry=a2v.name))
    report.checks.append(Check(f"{v2a.name} (a->v->a)", cases, round_trip, tolerance,
                               wrong == 0 and round_trip <= tolerance, entry=v2a.name))


def check_limits(report, ctx, states):
    """check_limits against the limits, inside, at and beyond them."""
    spec, compiled = ctx.spec, ctx.compiled
    row = spec.entry("check_limits")
    wrong = 0
    lower = np.array([-math.inf if v is None else v for v in spec.lower])
    upper = np.array([math.inf if v is None else v for v in spec.upper])
    probes = list(states)
    for i in range(spec.nq):
        for value in (lower[i], upper[i], lower[i] - 1e-3, upper[i] + 1e-3):
            if math.isfinite(value):
                q = np.clip(np.zeros(spec.nq), lower, upper)
                q[i] = value
                probes.append(q)
    for q in probes:
        q = _real(spec, q)
        wrong += compiled.check_limits(q) != within_limits(spec, q)
    report.checks.append(Check(row.name, len(probes), float(wrong), 0.0, wrong == 0,
                               f"{wrong} wrong answers" if wrong else "", entry=row.name))


def check_options_default(report, ctx):
    """The defaults the C writes are the IK defaults of tripgen.constants."""
    spec, compiled = ctx.spec, ctx.compiled
    row = spec.entry("ik_options_default")
    written = compiled.ik_options()
    expected = dict(IK_DEFAULTS[spec.real], weights=[1.0] * 6)
    real = np.float32 if spec.real == "float" else float
    wrong = sum(not np.array_equal(np.asarray(written[k], dtype=float),
                                   np.asarray(expected[k], dtype=real).astype(float))
                for k in expected)
    report.checks.append(Check(row.name, len(expected), float(wrong), 0.0, wrong == 0,
                               f"{wrong} defaults differ" if wrong else "", entry=row.name))


def check_tracking(report, ctx, states, count):
    """The tracked calls along random walks with jumps of every size (up to the limits'
    width): track_fk and track_jacobian against the untracked functions at the same q (the
    Jacobian's tolerance scaled by its growth over the build state's), track_ik's
    answers by the untracked FK, track_init against actuated_to_virtual."""
    spec, generated = ctx.spec, ctx.generated
    ffi, lib = generated.ffi, generated.lib
    track = ffi.new(f"{spec.prefix}_track_t *")
    init, reset = spec.entry("track_init"), spec.entry("track_reset")
    lower = np.array([-math.pi if v is None else v for v in spec.lower])
    upper = np.array([math.pi if v is None else v for v in spec.upper])
    tolerances = TRACK_TOLERANCE[spec.real]
    counts = {row.name: [0, 0, 0.0] for row in spec.entry_points
              if row.kind in ("track_fk", "track_jacobian", "track_ik", "track_init",
                              "track_reset")}
    jumps = (1e-6, 1e-3, 0.05, 0.5, None)
    built = {ee.name: max(float(np.linalg.norm(generated.jacobian(ee.ident, spec.initial_q)[1])),
                          1e-9) for ee in spec.endeffectors}
    q = _real(spec, states[0])
    init_status = getattr(lib, init.name)(track, generated.array(q))
    counts[init.name][0] += 1
    counts[init.name][1] += init_status != generated.actuated_to_virtual(q)[0]
    for n in range(count):
        jump = jumps[n % len(jumps)]
        if n % 50 == 49 or n == count // 2:
            getattr(lib, reset.name)(track)
            counts[reset.name][0] += 1
        step = lower + ctx.rng.random(spec.nq) * (upper - lower) if jump is None else \
            np.clip(q + ctx.rng.uniform(-jump, jump, spec.nq), lower, upper)
        step = _real(spec, step)
        for ee in spec.endeffectors:
            for kind in ("track_fk", "track_jacobian"):
                row = spec.entry(kind, ee.name)
                size = 16 if kind == "track_fk" else 6 * spec.nq
                out = ffi.new(f"{generated.ctype}[{size}]")
                status = getattr(lib, row.name)(track, generated.array(step), out)
                reference_status, reference = (generated.fk if kind == "track_fk" else
                                               generated.jacobian)(ee.ident, step)
                counts[row.name][0] += 1
                if status == Status.OK and reference_status == Status.OK:
                    got = np.array(list(out)).reshape(reference.shape, order="F")
                    error = float(np.max(np.abs(got - reference) /
                                         np.maximum(1.0, np.abs(reference))))
                    # a Jacobian's rounding grows with the closure's ill-conditioning: with its
                    # growth over the build state's
                    if kind == "track_jacobian":
                        error /= max(1.0, float(np.linalg.norm(reference)) / built[ee.name])
                    counts[row.name][2] = max(counts[row.name][2], error)
                    counts[row.name][1] += error > tolerances[kind]
            if n % 5 == 0 and spec.has("track_ik", ee.name):
                row = spec.entry("track_ik", ee.name)
                status_t, goal = generated.fk(ee.ident, step)
                if status_t != Status.OK:
                    continue
                out = ffi.new(f"{generated.ctype}[{spec.nq}]")
                result = ffi.new(f"{spec.prefix}_ik_result_t *")
                status = getattr(lib, row.name)(track, generated.array(goal.ravel(order="F")),
                                                generated.array(q), ffi.NULL, out, result)
                counts[row.name][0] += 1
                if status == Status.OK:
                    reached_status, pose = generated.fk(ee.ident, np.array(list(out)))
                    options = dict(spec.defaults)
                    position, angle = pose_error(pose, goal) if reached_status == 0 else \
                        (math.inf, math.inf)
                    if ee.position_only_default:
                        angle = 0.0
                    slack = 10.0 if spec.real == "float" else 1.0 + 1e-6
                    counts[row.name][1] += position > slack * options["tolerance_position"] \
                        or angle > slack * options["tolerance_orientation"]
        q = step
    for row in spec.entry_points:
        if row.name in counts:
            calls, wrong, error = counts[row.name]
            report.checks.append(Check(row.name, calls, error,
                                       tolerances.get(row.kind, tolerances["track_fk"]),
                                       wrong == 0 and calls > 0,
                                       f"{wrong} differ from the untracked function",
                                       entry=row.name))
