"""Compare a generated directory, loaded through cffi, with the Python model.

``validate_directory`` checks every generated function: FK and Jacobians on seeded random states
and degenerate ones (zeros, ±π/2, π, the limits), IK against the Python reference solver (the same
algorithm: in double the same iterations and the same answer), and the status codes of bad input.
"""
import copy
import math

import numpy as np

from ..errors import ClosureError
from ..model import forward_kinematics
from ..progress import silent
from ..solvers import NewtonSolver
from ..utility import Rotation
from .build import BuildError
from .compiled import CompiledRobot
from . import entry_checks
from .trusted import trusted_folder
from .report import FLOAT_IK_SLACK, MAX_CONDITION_SCALE, MIN_IK_RATE, Check, Report

TOLERANCE = {"double": 1e-12, "float": 1e-5}
# random states per FK, Jacobian and mapping check; targets per IK check
SAMPLES, IK_SAMPLES = 200, 100
IK_STATE_TOLERANCE = {"double": 1e-9, "float": None}


class Generated:
    """A generated directory loaded through cffi, with numpy-friendly calls."""

    def __init__(self, directory, spec, build_dir=None):
        self.spec = spec
        # the object tripgen.load returns: validation loads the generated C as users do; the
        # calls below keep C's statuses and pointers (NULL, aliasing) for the checks
        self.compiled = CompiledRobot(directory, build_dir)
        self.ffi, self.lib = self.compiled.ffi, self.compiled.lib
        self.real = spec.real
        self.ctype = spec.real
        self.p = spec.prefix

    def array(self, values, n=None):
        values = list(np.asarray(values, dtype=float).ravel())
        return self.ffi.new(f"{self.ctype}[{n or len(values)}]", values)

    def call(self, kind, ee, *args):
        """The end effector ``ee``'s (C identifier) function of ``kind``, by the table."""
        owner = next(e.name for e in self.spec.endeffectors if e.ident == ee)
        return getattr(self.lib, self.spec.entry(kind, owner).name)(*args)

    def fk(self, ee, q):
        pose = self.ffi.new(f"{self.ctype}[16]")
        status = self.call("fk", ee, self.array(q), pose)
        return status, np.array(list(pose)).reshape(4, 4, order="F")

    def jacobian(self, ee, q):
        jac = self.ffi.new(f"{self.ctype}[{6 * self.spec.nq}]")
        status = self.call("jacobian", ee, self.array(q), jac)
        return status, np.array(list(jac)).reshape(6, self.spec.nq, order="F")

    def jacobian_compact(self, ee, q):
        """(status, 6 x NC Jacobian, the NC coordinate indices) of an end effector moved by
        some coordinate."""
        n = len(next(e for e in self.spec.endeffectors if e.ident == ee).indices)
        jac = self.ffi.new(f"{self.ctype}[{6 * n}]")
        status = self.call("jacobian_compact", ee, self.array(q), jac)
        indices = list(getattr(self.lib, f"{self.p}_coordinates_{ee}"))
        return status, np.array(list(jac)).reshape(6, n, order="F"), indices

    def actuated_to_virtual(self, q, v_warm=None):
        out = self.ffi.new(f"{self.ctype}[{self.spec.nv}]")
        warm = self.ffi.NULL if v_warm is None else self.array(v_warm)
        status = getattr(self.lib, self.spec.entry("actuated_to_virtual").name)(
            self.array(q), warm, out)
        return status, np.array(list(out))

    def virtual_to_actuated(self, v, q_warm=None):
        out = self.ffi.new(f"{self.ctype}[{self.spec.nq}]")
        warm = self.ffi.NULL if q_warm is None else self.array(q_warm)
        status = getattr(self.lib, self.spec.entry("virtual_to_actuated").name)(
            self.array(v), warm, out)
        return status, np.array(list(out))

    def options(self):
        opts = self.ffi.new(f"{self.p}_ik_options_t *")
        getattr(self.lib, self.spec.entry("ik_options_default").name)(opts)
        return opts

    def ik(self, ee, target, seed, options=None):
        out = self.ffi.new(f"{self.ctype}[{self.spec.nq}]")
        result = self.ffi.new(f"{self.p}_ik_result_t *")
        status = self.call("ik", ee, self.array(target.ravel(order="F")), self.array(seed),
                           options if options is not None else self.ffi.NULL, out, result)
        return status, np.array(list(out)), result


def sample_states(spec, rng, count):
    lower = np.array([-math.inf if v is None else v for v in spec.lower])
    upper = np.array([math.inf if v is None else v for v in spec.upper])
    lo = np.where(np.isfinite(lower), lower, -math.pi)
    hi = np.where(np.isfinite(upper), upper, math.pi)
    states = [lo + rng.random(spec.nq) * (hi - lo) for _ in range(count)]
    # degenerate states, clamped into the limits: a mechanism's mappings may not exist outside
    degenerate = [np.clip(q, lo, hi) for q in
                  (np.zeros(spec.nq), np.full(spec.nq, math.pi / 2), np.full(spec.nq, -math.pi / 2),
                   np.full(spec.nq, math.pi), lo.copy(), hi.copy())]
    return states, degenerate


def validate_directory(directory, robot=None, samples=SAMPLES, ik_samples=IK_SAMPLES, seed=0,
                       build_dir=None, min_ik_rate=MIN_IK_RATE, progress=None,
                       allow_edited=False):
    """Build ``directory`` and compare it with its model; returns a :class:`Report`.

    ``samples``: random states per FK/Jacobian and mapping check (plus degenerate ones);
    ``ik_samples``: targets per IK check, which fails below ``min_ik_rate`` converged;
    ``progress``: a :class:`tripgen.progress.Progress` (default: silent). The reference for every
    sample is a fresh copy of the model in the state it was generated in, which is where the
    generated closure solves start from too. The folder must be what tripgen generates from the
    model (:mod:`tripgen.validate.trusted`; ``allow_edited``: build its C as it is).
    """
    if samples < 1 or ik_samples < 1:
        raise BuildError(f"{directory}: samples and ik_samples must be at least 1, got "
                         f"{samples} and {ik_samples}")
    if not 0.0 <= min_ik_rate <= 1.0:
        raise BuildError(f"{directory}: min_ik_rate must be within [0, 1], got {min_ik_rate}")
    progress = progress or silent()
    folder = trusted_folder(directory, robot, allow_edited)
    # built into the cache (build_dir, else tripgen.validate.build.cache_root()): a folder
    # validated again loads without a compile
    with folder.sources() as sources:
        return _validate(directory, sources, folder.robot, folder.spec, samples, ik_samples,
                         seed, build_dir, min_ik_rate, progress)


def require_current(directory, manifest, spec):
    """A folder generated from another model (or an edited one) is stale: say so, not compare."""
    if spec.model_hash != manifest["model_hash"]:
        raise BuildError(f"{directory}: the generated code is stale: it was generated from a "
                         f"different model (hash {manifest['model_hash'][:12]}, the model "
                         f"now hashes to {spec.model_hash[:12]}); regenerate it")


def _validate(directory, sources, robot, spec, samples, ik_samples, seed, build_dir,
              min_ik_rate, progress):
    rng = np.random.default_rng(seed)
    states, degenerate = sample_states(spec, rng, samples)
    progress.add(1 + len(spec.endeffectors) * (len(states) + len(degenerate) + ik_samples + 1)
                 + len(states) + len(spec.entry_points))
    generated = Generated(sources, spec, build_dir)
    progress.step("built")
    report = Report(directory, spec.real, min_ik_rate=min_ik_rate)
    tolerance = TOLERANCE[spec.real]
    pristine = copy.deepcopy(robot)
    ctx = Context(spec, generated, generated.compiled, pristine, rng, progress)
    for ee in spec.endeffectors:
        _check_fk_and_jacobian(report, generated, pristine, spec, ee, states + degenerate,
                               tolerance, progress)
        if spec.has("jacobian_compact", ee.name):
            entry_checks.check_jacobian_compact(report, ctx, ee, states + degenerate)
        if spec.has("ik", ee.name):
            _check_ik(report, generated, pristine, spec, ee, rng, ik_samples, min_ik_rate,
                      progress)
            entry_checks.check_ik_step(report, ctx, ee, ik_samples)
        if ee.closed_form is not None:
            entry_checks.check_closed_form(report, ctx, ee, ik_samples)
            entry_checks.check_nearest(report, ctx, ee, ik_samples)
        _check_bad_input(report, generated, spec, ee)
        progress.step(f"{ee.name}: bad input")
    _check_mappings(report, generated, pristine, spec, states, tolerance, progress)
    for group in spec.groups:
        entry_checks.check_group_mappings(report, ctx, group, states)
    entry_checks.check_limits(report, ctx, states)
    entry_checks.check_options_default(report, ctx)
    if spec.has("track_init"):
        entry_checks.check_tracking(report, ctx, states, samples)
    # every row of the table of entry points has its validation row
    unchecked = [row.name for row in spec.entry_points
                 if row.name not in {c.entry for c in report.checks}]
    if unchecked:
        report.checks.append(Check("functions without a check", len(unchecked), 0.0, 0.0, False,
                                   ", ".join(unchecked)))
    return report


class Context:
    """What every check reads: the IR, the loaded C, the pristine model, the random stream."""

    def __init__(self, spec, generated, compiled, pristine, rng, progress):
        self.spec, self.generated, self.compiled = spec, generated, compiled
        self.pristine, self.rng, self.progress = pristine, rng, progress

    def fresh(self, q):
        """The model at the generation state moved to ``q``; None where it cannot close."""
        return fresh_robot(self.pristine, self.spec, q)


def fresh_robot(pristine, spec, q, only=None):
    """A copy of the model at the generation state, moved to ``q``; None if it cannot close.

    ``only``: the indices of ``q`` to apply (the coordinates that move one end effector); the
    others keep their generation state, so that a closure elsewhere on the robot that cannot
    close at ``q`` does not hide this end effector's reference."""
    robot = copy.deepcopy(pristine)
    names = spec.actuated_names if only is None else [spec.actuated_names[i] for i in only]
    values = q if only is None else [q[i] for i in only]
    try:
        robot.set_actuated_state(dict(zip(names, (float(v) for v in values))))
    except ClosureError:
        return None
    return robot


def closure_condition(robot, frame):
    """The largest condition number of ``∂g/∂v`` over the closure groups that move ``frame``
    (1 without closures).  Rounding in a closure solve and in its implicit-function derivative
    grows with it, so the tolerance of FK and Jacobians grows with it too."""
    owners = {robot.group_of(t.get_name()) for t in robot.chain_to(frame)}
    condition = 1.0
    for group in robot.groups:
        if group not in owners or group.closure is None:
            continue
        virtual = group.get_virtual_state()
        actuated = group.get_actuated_state()
        v = [virtual[t][k] for t, k in group.virtual_keys]
        a = [actuated[n] for n in group.actuated_names]
        g_v = group.closure.system.derivatives(v, a)[0]
        condition = max(condition, float(np.linalg.cond(g_v)))
    return condition


def _check_fk_and_jacobian(report, generated, pristine, spec, ee, states, tolerance, progress):
    columns = [pristine.actuated_names.index(n) for n in spec.actuated_names]
    fk_error = jac_error = 0.0
    fk_errors, jac_errors = [], []
    wrong_status = 0
    reference_condition = closure_condition(pristine, ee.frame)
    widest = fk_ok = jac_ok = 1.0
    for q in states:
        progress.step(f"{ee.name}: FK and Jacobian")
        if spec.real == "float":
            q = q.astype(np.float32).astype(float)   # compare at the inputs C really sees
        robot = fresh_robot(pristine, spec, q, ee.indices)
        status, pose = generated.fk(ee.ident, q)
        status_j, jac = generated.jacobian(ee.ident, q)
        if ee.indices:   # the compact variant: the same columns, at the coordinates it lists
            status_c, compact, indices = generated.jacobian_compact(ee.ident, q)
            wrong_status += status_c != status_j or indices != list(ee.indices)
            if status_c == 0 and status_j == 0 and not np.array_equal(compact, jac[:, indices]):
                wrong_status += 1
        if robot is None:           # the mechanism cannot take q: C must say so
            wrong_status += (status != 5) + (status_j != 5)
            continue
        wrong_status += (status != 0) + (status_j != 0)
        # as ill-conditioned as the generation state: the plain tolerance; worse: proportionally,
        # up to MAX_CONDITION_SCALE (beyond, near a singularity, the tolerance stops growing)
        scale = min(MAX_CONDITION_SCALE,
                    max(1.0, closure_condition(robot, ee.frame) / reference_condition))
        widest = max(widest, scale)
        error = _relative(pose, forward_kinematics(robot, ee.frame))
        fk_error, fk_ok = np.fmax(fk_error, error), _worse(fk_ok, error / (tolerance * scale))
        fk_errors.append(error)
        error = _relative(jac, robot.jacobian(ee.frame)[:, columns])
        jac_error, jac_ok = np.fmax(jac_error, error), _worse(jac_ok, error / (tolerance * scale))
        jac_errors.append(error)
    notes = [f"{wrong_status} wrong statuses"] if wrong_status else []
    if widest > 1.0:
        notes.append(f"tolerance scaled by closure conditioning, up to x{widest:.3g}")
    note = "; ".join(notes)
    fk, jacobian = spec.entry("fk", ee.name).name, spec.entry("jacobian", ee.name).name
    report.checks.append(Check(fk, len(states), fk_error, tolerance,
                               not wrong_status and fk_ok <= 1.0, note, errors=fk_errors,
                               entry=fk))
    report.checks.append(Check(jacobian, len(states), jac_error, tolerance,
                               not wrong_status and jac_ok <= 1.0, note, errors=jac_errors,
                               entry=jacobian))


def _worse(ratio, new):
    """The larger error-to-tolerance ratio; a non-finite error (NaN from an OK call) fails."""
    return max(ratio, new) if np.isfinite(new) else np.inf


def _relative(actual, reference):
    """Absolute error for entries up to 1, relative beyond."""
    scale = np.maximum(1.0, np.abs(reference))
    return float(np.max(np.abs(actual - reference) / scale))


def _check_mappings(report, generated, pristine, spec, states, tolerance, progress):
    """actuated_to_virtual and virtual_to_actuated against the model, and a→v→a round trips."""
    error = round_trip = 0.0
    wrong = cases = 0
    errors, round_trips = [], []
    for q in states:
        progress.step("mappings")
        if spec.real == "float":
            q = q.astype(np.float32).astype(float)
        robot = fresh_robot(pristine, spec, q)
        status, v = generated.actuated_to_virtual(q)
        cases += 1
        if robot is None:
            wrong += status != 5
            continue
        if status != 0:
            wrong += 1
            continue
        state = robot.get_virtual_state()
        reference = np.array([state[t][k] for t, k in (n.rsplit(".", 1)
                                                       for n in spec.virtual_names)])
        errors.append(_relative(v, reference))
        error = max(error, errors[-1])
        status, back = generated.virtual_to_actuated(v)
        wrong += status != 0
        if status == 0:
            round_trips.append(float(np.max(np.abs(back - q))))
            round_trip = max(round_trip, round_trips[-1])
    tolerance_v = 1e-9 if spec.real == "double" else 1e-4
    a2v, v2a = (spec.entry(k).name for k in ("actuated_to_virtual", "virtual_to_actuated"))
    report.checks.append(Check(a2v, cases, error, tolerance_v,
                               wrong == 0 and error <= tolerance_v,
                               f"{wrong} wrong statuses" if wrong else "", errors=errors,
                               entry=a2v))
    report.checks.append(Check(f"{v2a} (a->v->a)", cases, round_trip,
                               tolerance_v, wrong == 0 and round_trip <= tolerance_v,
                               errors=round_trips, entry=v2a))


def _check_ik(report, generated, pristine, spec, ee, rng, count, min_rate, progress):
    options = dict(spec.defaults)
    full = not ee.position_only_default
    solver = NewtonSolver(copy.deepcopy(pristine), ee.frame, orientation=full,
                          options={k: options[k] for k in NewtonSolver.default_options
                                   if k in options})
    states, _ = sample_states(spec, rng, 3 * count)
    seed = np.zeros(spec.nq)
    converged = false_claims = tried = 0
    iteration_mismatch = 0
    state_error = claimed_error = 0.0
    iterations = []
    tol_p, tol_o = options["tolerance_position"], options["tolerance_orientation"]
    slack = FLOAT_IK_SLACK if spec.real == "float" else 1.0 + 1e-6
    for q in states:
        robot = fresh_robot(pristine, spec, q)
        if robot is None:           # not a state of the mechanism: no target from it
            continue
        tried += 1
        if tried > count:
            break
        progress.step(f"{ee.name}: IK")
        target = forward_kinematics(robot, ee.frame)
        status, q_out, result = generated.ik(ee.ident, target, seed)
        iterations.append(int(result.iterations))
        ok = status == 0
        converged += ok
        check = fresh_robot(pristine, spec, q_out)
        if check is None:
            false_claims += ok
        else:
            pose = forward_kinematics(check, ee.frame)
            position = np.linalg.norm(pose[:3, 3] - target[:3, 3])
            orientation = np.linalg.norm(Rotation.from_matrix(target[:3, :3] @ pose[:3, :3].T)
                                         .as_rotvec()) if full else 0.0
            if ok:
                # the claimed answer's error, as a share of its tolerance, in metres
                claimed_error = max(claimed_error, position, orientation * tol_p / tol_o)
                if position > slack * tol_p or orientation > slack * tol_o:
                    false_claims += 1
        if not entry_checks.within_limits(spec, q_out):
            false_claims += 1
        if spec.real == "double":
            local_seed = seed[list(ee.indices)]
            reference = solver.solve(target if full else target[:3, 3], local_seed)
            if reference.iterations != result.iterations or reference.converged != ok:
                iteration_mismatch += 1
            if ee.indices:   # a frame fixed to the base has no coordinates to compare
                state_error = max(state_error, float(np.max(np.abs(
                    q_out[list(ee.indices)] - np.array(list(reference.q.values()))))))
    progress.step(steps=count - min(tried, count))   # targets the mechanism could not take
    count = min(tried, count)
    rate = converged / max(count, 1)
    note = (f"{100 * rate:.1f}% converged (at least {100 * min_rate:g}%), "
            f"{false_claims} false claims")
    if spec.real == "double":
        # the row's error: the state against the Python reference's
        note += f", {iteration_mismatch} iteration mismatches vs Python"
        error, tolerance = state_error, IK_STATE_TOLERANCE["double"]
        passed = state_error <= tolerance and iteration_mismatch == 0
    else:
        # the row's error: the claimed answers' pose error (orientation scaled to metres by
        # the tolerances' ratio) against the claim's bound
        error, tolerance, passed = claimed_error, slack * tol_p, True
    passed = passed and count > 0 and false_claims == 0 and rate >= min_rate
    ik = spec.entry("ik", ee.name).name
    report.checks.append(Check(ik, count, error, tolerance, passed, note, iterations=iterations,
                               entry=ik))


def _check_bad_input(report, generated, spec, ee):
    ffi, nq = generated.ffi, spec.nq
    nan_q = generated.array([math.nan] * nq)
    good_q = generated.array([0.0] * nq)
    pose = ffi.new(f"{generated.ctype}[16]")
    expect = [
        (generated.call("fk", ee.ident, ffi.NULL, pose), 1),
        (generated.call("fk", ee.ident, good_q, ffi.NULL), 1),
        (generated.call("fk", ee.ident, nan_q, pose), 2),
        (generated.call("jacobian", ee.ident, nan_q,
                        ffi.new(f"{generated.ctype}[{6 * nq}]")), 2),
    ]
    if spec.has("ik", ee.name):
        target = generated.array(np.eye(4).ravel())
        out = ffi.new(f"{generated.ctype}[{nq}]")
        expect.append((generated.call("ik", ee.ident, target, ffi.NULL, ffi.NULL, out, ffi.NULL),
                       1))
        expect.append((generated.call("ik", ee.ident, generated.array([math.inf] * 16), good_q,
                                      ffi.NULL, out, ffi.NULL), 2))
        options = generated.options()
        options.max_iterations = -1
        expect.append((generated.call("ik", ee.ident, target, good_q, options, out, ffi.NULL),
                       6))
        options = generated.options()
        options.tolerance_position = math.nan
        expect.append((generated.call("ik", ee.ident, target, good_q, options, out, ffi.NULL),
                       2))
    wrong = sum(status != code for status, code in expect)
    report.checks.append(Check(f"{spec.prefix}_* bad input statuses", len(expect), float(wrong),
                               0.0, wrong == 0))
