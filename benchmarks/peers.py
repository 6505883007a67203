"""tripgen beside its peers: FK / Jacobian time, IK success and time, generation time and size.

Run from the repository root (``make bench`` sets up ``.venv-bench`` with the peers and runs it):

    python benchmarks/peers.py                               # writes benchmarks/RESULTS.md + PNG
    python benchmarks/peers.py --smoke --tools tripgen --no-plot --out /tmp/r.md   # quick look

Tools (``--tools``, comma-separated, default all): ``tripgen`` (generated C timed in a C loop,
generated C through cffi, tripgen's Python model and Python IK solvers), ``trip`` (TriP 1.0.4,
``trip-kinematics``), ``ikpy`` and ``pinocchio`` (PyPI ``pin``).  A peer that is not installed is
an error unless it is left out of ``--tools``.

Robots: the 6-DOF UR5-like arm (``tool0``), the 7-DOF Panda-like arm (``panda_hand_tcp``), both
loaded by every tool from the same URDF file shipped with tripgen, and the TriPed leg
(``A_LL_Joint_FCS``, a closed chain), which only tripgen and TriP can model.

Method.

* Targets: ``--n`` actuated states drawn uniformly inside the joint limits (numpy seed ``--seed``,
  ``[-pi, pi]`` where unbounded) by ``ik_c.sample_targets``; the targets are tripgen's FK of those
  states, so every target is reachable.  Position-only targets are their positions.  A tool that
  is run on fewer targets gets the first ones of the same list (the count is in the table).
  TriP models the TriPed leg with its own closure rule (the gimbal's third angle is wherever IPOPT
  stops), which tripgen reproduces as ``triped_leg(closure_rule="trip")``; TriP's leg targets are
  that model's FK at the same actuated states, and its answers are checked with that model.
* Seed: every solver starts from the same configuration, zeros clamped into the limits.
* Check: every answer is checked independently with tripgen's FK (``ik_python.check``): success
  means position error < 1e-6 m (and, for full pose, orientation error < 1e-6 rad) with every
  joint inside its limits, whatever the tool claims.  A tool that claims success (tripgen's C
  status, tripgen's ``converged``, the Pinocchio loop's own test) on an answer that fails the
  check is a *false claim*.  An exception is a failure.
* Before any timing the script checks that every tool models the same robot: FK of tripgen,
  ikpy and Pinocchio (and Pinocchio's Jacobian) must agree to 1e-9 at random states, or the script
  stops; TriP is left out of a robot (and RESULTS.md says so) if its FK disagrees.
* FK / Jacobian: microseconds per call from an actuated vector ``q`` to a 4x4 pose (6xN
  Jacobian, base frame), the median over 5 batches cycling through 64 random states: the C loop
  (``clock_gettime`` around a batch), and from Python ``time.perf_counter`` around a batch.  The
  stateful Python models (tripgen, TriP) are timed as ``set_actuated_state(q)`` + FK, which is
  what turns a ``q`` into a pose there; for the TriPed leg that includes the closure solve.
* IK: per-solve time (``perf_counter`` around the solve call; the C loop times each call in C).
  Pinocchio has no generic IK: the benchmark runs the standard damped least-squares loop on
  Pinocchio's kernels (see ``pinocchio_dls``), with the same iteration budget, stall test and
  restart count as tripgen's Newton solver (restarts from uniform random states drawn from a
  stream of their own, not the targets').
  ikpy runs its default ``inverse_kinematics`` (scipy ``least_squares``, bounds from the URDF).
* Generation: ``tripgen.codegen.api.generate`` per example of ``tripgen/robots/examples.py``
  (median of 3 runs on a freshly loaded model) and the bytes / lines of what it generates.

Figures are printed and written to ``--out``; nothing here is asserted by the tests.
"""
import argparse
import contextlib
import copy
import math
import os
import platform
import subprocess
import sys
import tempfile
import time
import warnings
import xml.etree.ElementTree as ET
from importlib import metadata

import numpy as np

from tripgen import (CCDSolver, ClosureError, NewtonSolver, SimpleInvKinSolver,
                     forward_kinematics)
from tripgen.codegen.api import build_spec, generate
from tripgen.codegen.write import write_files
from tripgen.codegen.naming import c_sources
from tripgen.readers.loading import load_robot
from tripgen.robots import panda, triped_leg, ur5, urdf_path
from tripgen.robots.examples import EXAMPLES
from tripgen.validate.compare import Generated

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ik_c import CLOCK, sample_targets  # noqa: E402  (the same target sampling as the C benchmark)
from ik_python import check, limits_violated, source_version  # noqa: E402

TOL_POSITION = 1e-6      # m
TOL_ORIENTATION = 1e-6   # rad
AGREEMENT = 1e-9         # FK agreement demanded between the tools' models
TOOLS = ("tripgen", "trip", "ikpy", "pinocchio")

# name: builder, end effector, C prefix, URDF (None: not a URDF robot), target kinds
ROBOTS = {
    "ur5": (ur5, "tool0", "ur5", "ur5", ("position", "pose")),
    "panda": (panda, "panda_hand_tcp", "panda", "panda", ("position", "pose")),
    "triped_leg": (triped_leg, "A_LL_Joint_FCS", "leg", None, ("position",)),
}

# Display names, in table order
C_LOOP = "tripgen C (C loop)"
CFFI = "tripgen C via cffi"
PY_MODEL = "tripgen Python"
TRIP = "TriP 1.0.4"
IKPY = "ikpy"
PIN = "Pinocchio"
TRIPGEN_IK = {C_LOOP: None, "tripgen Newton (Python)": NewtonSolver,
              "tripgen CCD (Python)": CCDSolver,
              "tripgen SimpleInvKin (Python)": SimpleInvKinSolver}


def log(message):
    print(f"[{time.strftime('%H:%M:%S')}] {message}", file=sys.stderr, flush=True)


# --- environment ----------------------------------------------------------------------------
def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as handle:
            for line in handle:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def version(package):
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return "not installed"


def gcc_version():
    try:
        return subprocess.run(["gcc", "--version"], capture_output=True, text=True,
                              check=True).stdout.splitlines()[0]
    except (OSError, subprocess.CalledProcessError, IndexError):
        return "unknown"


def environment():
    packages = ["tripgen", "casadi", "numpy", "scipy", "cffi", "ikpy", "pin", "trip-kinematics",
                "matplotlib"]
    return [f"- machine: {platform.platform()}, CPU {cpu_model()}, {os.cpu_count()} cores",
            f"- Python {platform.python_version()} ({platform.python_implementation()}); "
            f"{gcc_version()} (generated C built with -std=c99 {OPT[0]})",
            "- packages: " + ", ".join(f"{p} {version(p)}" for p in packages),
            f"- tripgen source: {source_version()}"]


# --- sampling -------------------------------------------------------------------------------
def bounds(robot):
    names = robot.actuated_names
    limits = robot.actuated_limits
    lo = np.array([limits[n][0] for n in names], dtype=float)
    hi = np.array([limits[n][1] for n in names], dtype=float)
    return names, lo, hi


def random_states(robot, count, rng):
    """``count`` states uniformly inside the limits ([-pi, pi] where unbounded) that the mechanism
    can take (a closed chain's limits are a box around a reachable set that need not be one:
    states where it cannot close are drawn again)."""
    names, lo, hi = bounds(robot)
    lo, hi = np.where(np.isfinite(lo), lo, -math.pi), np.where(np.isfinite(hi), hi, math.pi)
    closed = any(g.kind == "closure" for g in robot.groups)
    states = []
    while len(states) < count:
        q = lo + rng.random(lo.size) * (hi - lo)
        if closed:
            try:
                copy.deepcopy(robot).set_actuated_state(dict(zip(names, (float(v) for v in q))))
            except ClosureError:
                continue
        states.append(q)
    return states


def seed_state(robot):
    _, lo, hi = bounds(robot)
    return np.clip(np.zeros(lo.size), lo, hi)


def urdf_endeffector_joint(path, link):
    """The URDF joint whose child is ``link`` (TriP names its frames after joints)."""
    for joint in ET.parse(path).getroot().findall("joint"):
        if joint.find("child").get("link") == link:
            return joint.get("name")
    raise SystemExit(f"{path}: no joint has child link {link!r}")


def urdf_root_link(path):
    root = ET.parse(path).getroot()
    children = {j.find("child").get("link") for j in root.findall("joint")}
    return [lk.get("name") for lk in root.findall("link") if lk.get("name") not in children][0]


def fk_of(robot, names, q, ee):
    robot.set_actuated_state(dict(zip(names, (float(v) for v in q))))
    return np.array(forward_kinematics(robot, ee), dtype=float)


# --- timing ---------------------------------------------------------------------------------
def per_call_us(function, arguments, calls, batches=5, budget=3.0):
    """Median over ``batches`` of the mean time per call (µs), cycling through ``arguments``.

    Slow tools get fewer calls per batch so that a measurement takes about ``budget`` seconds.
    Returns (µs per call, calls timed).
    """
    function(arguments[0])       # warm-up: builds caches
    t0 = time.perf_counter()
    function(arguments[1 % len(arguments)])
    estimate = time.perf_counter() - t0
    per_batch = max(1, calls // batches)
    if estimate * per_batch * batches > budget:
        per_batch = max(2, int(budget / batches / max(estimate, 1e-9)))
    results = []
    count = len(arguments)
    for b in range(batches):
        selection = [arguments[(b * per_batch + k) % count] for k in range(per_batch)]
        t0 = time.perf_counter()
        for argument in selection:
            function(argument)
        results.append((time.perf_counter() - t0) / per_batch)
    return float(np.median(results)) * 1e6, per_batch * batches


@contextlib.contextmanager
def trip_quiet():
    """TriP and IPOPT print to fd 1: capture it (benchmarks/trip_sequential.py's ``quiet``)."""
    from trip_sequential import quiet   # imports TriP: only when TriP is benchmarked
    with quiet():
        yield


# --- generated C ----------------------------------------------------------------------------
HARNESS = CLOCK + r"""

/* ik TARGETS OUT N POSITION_ONLY: one record (status, seconds, iterations, q) per target
 * time STATES NSTATES CALLS BATCHES OUT: seconds per FK call and per Jacobian call, per batch */
int main(int argc, char **argv) {{
    int i, k, b, status, bad = 0;
    double sink = 0.0;
    if (argc == 6 && strcmp(argv[1], "ik") == 0) {{
        FILE *in = fopen(argv[2], "rb"), *out = fopen(argv[3], "wb");
        int n = atoi(argv[4]);
        {p}_real_t target[16], seed[{P}_NQ] = {{0}}, q[{P}_NQ];
        {p}_ik_options_t options;
        {p}_ik_result_t result;
        double t0, t1;
        if (!in || !out) return 2;
        {p}_ik_options_default(&options);
        if (atoi(argv[5])) options.weights[3] = options.weights[4] = options.weights[5] = 0.0;
        for (k = 0; k < n; ++k) {{
            double record[3 + {P}_NQ];
            if (fread(target, sizeof(double), 16, in) != 16) return 2;
            t0 = now();
            status = {p}_ik_{ee}(target, seed, &options, q, &result);
            t1 = now();
            record[0] = status; record[1] = t1 - t0; record[2] = result.iterations;
            for (i = 0; i < {P}_NQ; ++i) record[3 + i] = q[i];
            fwrite(record, sizeof(double), 3 + {P}_NQ, out);
        }}
        fclose(in);
        fclose(out);
        return 0;
    }}
    if (argc == 7 && strcmp(argv[1], "time") == 0) {{
        FILE *in = fopen(argv[2], "rb"), *out = fopen(argv[6], "wb");
        int ns = atoi(argv[3]), calls = atoi(argv[4]), batches = atoi(argv[5]);
        double *states = malloc(sizeof(double) * (size_t)ns * {P}_NQ), t0;
        {p}_real_t pose[16], jac[6 * {P}_NQ];
        if (!in || !out || !states) return 2;
        if (fread(states, sizeof(double), (size_t)ns * {P}_NQ, in) != (size_t)ns * {P}_NQ) return 2;
        for (b = 0; b < batches; ++b) {{
            double t;
            t0 = now();
            for (k = 0; k < calls; ++k) {{
                bad |= {p}_fk_{ee}(states + (k % ns) * {P}_NQ, pose);
                sink += pose[12];
            }}
            t = (now() - t0) / calls;
            fwrite(&t, sizeof(double), 1, out);
        }}
        for (b = 0; b < batches; ++b) {{
            double t;
            t0 = now();
            for (k = 0; k < calls; ++k) {{
                bad |= {p}_jacobian_{ee}(states + (k % ns) * {P}_NQ, jac);
                sink += jac[0];
            }}
            t = (now() - t0) / calls;
            fwrite(&t, sizeof(double), 1, out);
        }}
        fclose(in);
        fclose(out);
        free(states);
        return bad ? 3 : (sink == 1e300);
    }}
    return 2;
}}
"""


# the C-loop harness's optimisation level; the smoke run builds at -O0 (its figures mean nothing)
OPT = ["-O2"]


class GeneratedRobot:
    """One robot's generated C (double): the C-loop harness and the cffi module."""

    def __init__(self, name, workdir):
        build, ee, prefix, _, _ = ROBOTS[name]
        self.name, self.ee, self.prefix = name, ee, prefix
        self.workdir = workdir
        robot = build()
        self.out = os.path.join(workdir, prefix)
        write_files(generate(robot, prefix, [ee], "double"), self.out)
        self.spec, _ = build_spec(robot, prefix, [ee], "double")
        self.ident = self.spec.endeffectors[0].ident
        self.names = list(self.spec.actuated_names)
        source = os.path.join(workdir, f"{prefix}_bench.c")
        with open(source, "w", encoding="utf-8") as handle:
            handle.write(HARNESS.format(p=prefix, P=prefix.upper(), ee=self.ident))
        self.exe = os.path.join(workdir, f"{prefix}_bench")
        subprocess.run(["gcc", "-std=c99", OPT[0], "-I", self.out, source,
                        *[os.path.join(self.out, f) for f in c_sources(prefix)], "-lm", "-o",
                        self.exe], check=True)
        self.cffi = Generated(self.out, self.spec)   # (the build cache)

    def ik(self, targets, position_only):
        """[(status, seconds, q in model order)] for the 4x4 targets."""
        tag = "position" if position_only else "pose"
        target_file = os.path.join(self.workdir, f"{self.prefix}_{tag}_targets.bin")
        result_file = os.path.join(self.workdir, f"{self.prefix}_{tag}_results.bin")
        np.array([t.ravel(order="F") for t in targets], dtype=float).tofile(target_file)
        subprocess.run([self.exe, "ik", target_file, result_file, str(len(targets)),
                        "1" if position_only else "0"], check=True)
        records = np.fromfile(result_file).reshape(len(targets), 3 + len(self.names))
        return [(int(r[0]), float(r[1]), dict(zip(self.names, (float(v) for v in r[3:]))))
                for r in records]

    def time_loop(self, states, calls, batches=5):
        """(FK µs, Jacobian µs) per call in the C loop, median over the batches."""
        state_file = os.path.join(self.workdir, f"{self.prefix}_states.bin")
        time_file = os.path.join(self.workdir, f"{self.prefix}_times.bin")
        np.array(states, dtype=float).tofile(state_file)
        subprocess.run([self.exe, "time", state_file, str(len(states)), str(calls), str(batches),
                        time_file], check=True)
        times = np.fromfile(time_file)
        return float(np.median(times[:batches])) * 1e6, float(np.median(times[batches:])) * 1e6


# --- peers: models --------------------------------------------------------------------------
class PinocchioArm:
    def __init__(self, path, ee, names):
        import pinocchio
        self.pin = pinocchio
        self.model = pinocchio.buildModelFromUrdf(path)
        self.data = self.model.createData()
        self.frame = self.model.getFrameId(ee)
        if self.frame >= self.model.nframes:
            raise SystemExit(f"Pinocchio: no frame {ee!r} in {path}")
        joint_names = [self.model.names[i] for i in range(1, self.model.njoints)]
        if sorted(joint_names) != sorted(names) or self.model.nq != len(names):
            raise SystemExit(f"Pinocchio's joints {joint_names} are not tripgen's {names}")
        self.order = [names.index(n) for n in joint_names]     # pin q[i] = tripgen q[order[i]]
        self.names = joint_names
        self.lower = np.array(self.model.lowerPositionLimit, dtype=float)
        self.upper = np.array(self.model.upperPositionLimit, dtype=float)

    def q(self, q_model):
        return np.asarray(q_model, dtype=float)[self.order]

    def fk(self, q):
        self.pin.forwardKinematics(self.model, self.data, q)
        self.pin.updateFramePlacement(self.model, self.data, self.frame)
        return self.data.oMf[self.frame]

    def jacobian(self, q):   # base-frame axes at the frame's origin, as tripgen's
        return self.pin.computeFrameJacobian(self.model, self.data, q, self.frame,
                                             self.pin.LOCAL_WORLD_ALIGNED)


class IkpyArm:
    def __init__(self, path, base, names):
        from ikpy.chain import Chain
        probe = Chain.from_urdf_file(path, base_elements=[base], active_links_mask=None)
        mask = [link.joint_type != "fixed" for link in probe.links]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self.chain = Chain.from_urdf_file(path, base_elements=[base], active_links_mask=mask)
        self.mask = np.array(mask)
        active = [link.name for link, m in zip(self.chain.links, mask) if m]
        if sorted(active) != sorted(names):
            raise SystemExit(f"ikpy's active links {active} are not tripgen's joints {names}")
        self.active = active
        self.order = [names.index(n) for n in active]

    def full(self, q_model):
        full = np.zeros(len(self.chain.links))
        full[self.mask] = np.asarray(q_model, dtype=float)[self.order]
        return full

    def model_state(self, full):
        return {n: float(v) for n, v in zip(self.active, np.asarray(full)[self.mask])}


class TripArm:
    def __init__(self, path, ee_link):
        with trip_quiet():
            from trip_kinematics.Robot import Robot, forward_kinematics as trip_fk
            from trip_kinematics.urdf_parser import from_urdf
            self.robot = Robot(from_urdf(path))
        self.trip_fk = trip_fk
        self.ee = urdf_endeffector_joint(path, ee_link)

    @staticmethod
    def key(name):
        return f"{name}_mov_rz"

    def state(self, names, q):
        return {self.key(n): float(v) for n, v in zip(names, q)}

    def fk(self, state):
        self.robot.set_actuated_state(state)
        return self.trip_fk(self.robot, self.ee)


class TripLeg:
    def __init__(self):
        with trip_quiet():
            from trip_kinematics.Robot import forward_kinematics as trip_fk
            from trip_robots.triped_leg import triped_leg as leg
        self.robot, self.trip_fk, self.ee = leg, trip_fk, ROBOTS["triped_leg"][1]

    @staticmethod
    def key(name):
        return name

    def state(self, names, q):
        return {n: float(v) for n, v in zip(names, q)}

    def fk(self, state):
        self.robot.set_actuated_state(state)
        return self.trip_fk(self.robot, self.ee)


# --- Pinocchio damped least squares ---------------------------------------------------------
PIN_DAMPING = 1e-4          # λ of (J Jᵀ + λ I)
PIN_MAX_ITERATIONS = 100    # per attempt, like tripgen's NewtonSolver
PIN_RESTARTS = 20           # like tripgen's NewtonSolver
PIN_TOLERANCE = 1e-9        # m / rad, like tripgen's defaults
PIN_STALL = (10, 0.01)      # restart when the error has not fallen by 1 % in 10 steps


def pinocchio_dls(arm, target, full, q0, rng):
    """The textbook DLS loop on Pinocchio's kernels; returns (pin q, claimed converged).

    Full pose: error = log6(oMf⁻¹ · target) in the LOCAL frame, J = -Jlog6 · J_local (as in
    Pinocchio's own IK example); position only: error = p - p_target and the position rows of the
    LOCAL_WORLD_ALIGNED Jacobian.  Step dq = -Jᵀ (J Jᵀ + λI)⁻¹ e (a full step),
    q = integrate(q, dq) clamped into the limits.  Attempt 0 starts at q0, each restart at a
    uniform random state inside the limits; the best state over all attempts is returned.
    """
    pin = arm.pin
    goal = pin.SE3(np.ascontiguousarray(target[:3, :3]), np.ascontiguousarray(target[:3, 3]))
    eye = np.eye(6 if full else 3)
    best_error, best_q = math.inf, q0
    for attempt in range(PIN_RESTARTS + 1):
        q = q0.copy() if attempt == 0 else rng.uniform(arm.lower, arm.upper)
        stall_best, stall = math.inf, 0
        for iteration in range(PIN_MAX_ITERATIONS + 1):
            placement = arm.fk(q)
            if full:
                local = placement.actInv(goal)
                error = pin.log6(local).vector
                position = np.linalg.norm(placement.translation - goal.translation)
                orientation = np.linalg.norm(error[3:])
            else:
                error = placement.translation - goal.translation
                position, orientation = np.linalg.norm(error), 0.0
            size = float(np.linalg.norm(error))
            if size < best_error:
                best_error, best_q = size, q.copy()
            if position < PIN_TOLERANCE and orientation < PIN_TOLERANCE:
                return q, True
            if size < (1.0 - PIN_STALL[1]) * stall_best:
                stall_best, stall = size, 0
            else:
                stall += 1
                if stall >= PIN_STALL[0]:
                    break
            if iteration == PIN_MAX_ITERATIONS:
                break
            if full:
                jac = pin.computeFrameJacobian(arm.model, arm.data, q, arm.frame, pin.LOCAL)
                jac = -pin.Jlog6(local.inverse()) @ jac
            else:
                jac = arm.jacobian(q)[:3]
            step = -jac.T @ np.linalg.solve(jac @ jac.T + PIN_DAMPING * eye, error)
            q = np.clip(pin.integrate(arm.model, q, step), arm.lower, arm.upper)
    return best_q, False


# --- checks ---------------------------------------------------------------------------------
def verify_models(name, peers, states, log_notes):
    """FK (and Jacobian) agreement of every peer with tripgen at ``states``; stops on a mismatch
    of ikpy or Pinocchio, leaves TriP out (with a note) on one."""
    build, ee, _, _, _ = ROBOTS[name]
    robot = build()
    names = robot.actuated_names
    agreement = {}
    for q in states:
        reference = fk_of(robot, names, q, ee)
        jac_reference = robot.jacobian(ee)
        if "cffi" in peers:
            generated = peers["cffi"]
            q_c = [q[names.index(n)] for n in generated.names]
            status, pose = generated.cffi.fk(generated.ident, q_c)
            status_j, jac = generated.cffi.jacobian(generated.ident, q_c)
            columns = [names.index(n) for n in generated.names]
            diff = max(np.abs(pose - reference).max(),
                       np.abs(jac - jac_reference[:, columns]).max())
            if status or status_j or diff > AGREEMENT:
                raise SystemExit(f"{name}: generated C disagrees with tripgen's model by {diff:g}")
            agreement[CFFI] = max(agreement.get(CFFI, 0.0), diff)
        if "pinocchio" in peers:
            arm = peers["pinocchio"]
            qp = arm.q(q)
            pose = arm.fk(qp).homogeneous
            jac = arm.jacobian(qp)
            diff = max(np.abs(pose - reference).max(),
                       np.abs(jac - jac_reference[:, arm.order]).max())
            if diff > AGREEMENT:
                raise SystemExit(f"{name}: Pinocchio's FK/Jacobian differ from tripgen's by "
                                 f"{diff:g} (> {AGREEMENT:g}): joint order or model mismatch")
            agreement[PIN] = max(agreement.get(PIN, 0.0), diff)
        if "ikpy" in peers:
            arm = peers["ikpy"]
            diff = np.abs(arm.chain.forward_kinematics(arm.full(q)) - reference).max()
            if diff > AGREEMENT:
                raise SystemExit(f"{name}: ikpy's FK differs from tripgen's by {diff:g} "
                                 f"(> {AGREEMENT:g}): joint order or model mismatch")
            agreement[IKPY] = max(agreement.get(IKPY, 0.0), diff)
    if "trip" in peers:
        trip = peers["trip"]
        compare = build() if name != "triped_leg" else triped_leg(closure_rule="trip")
        diff = 0.0
        try:
            for q in states:
                with trip_quiet():
                    pose = np.array(trip.fk(trip.state(names, q)), dtype=float)
                diff = max(diff, float(np.abs(pose - fk_of(compare, names, q, ee)).max()))
        except Exception as exc:   # noqa: BLE001 -- TriP failing on its own model
            diff = math.inf
            log_notes.append(f"TriP raised on {name}'s FK ({type(exc).__name__}: {exc}); "
                             f"TriP is left out for {name}.")
        label = TRIP + (" (vs tripgen closure_rule='trip')" if name == "triped_leg" else "")
        agreement[label] = diff
        if not diff <= AGREEMENT:
            if math.isfinite(diff):
                log_notes.append(f"TriP's model of {name} disagrees with tripgen's FK by {diff:.3g}"
                                 f" (> {AGREEMENT:g}); TriP is left out for {name}.")
            del peers["trip"]
        if name == "triped_leg":
            cardan = build()
            foot = max(np.linalg.norm(fk_of(cardan, names, q, ee)[:3, 3]
                                      - fk_of(compare, names, q, ee)[:3, 3]) for q in states)
            agreement["tripgen closure_rule='trip' vs 'cardan' (foot position, m)"] = foot
    return agreement


# --- FK / Jacobian timing -------------------------------------------------------------------
def time_fk(name, peers, states, calls):
    build, ee, _, _, _ = ROBOTS[name]
    rows = []   # (tool, fk µs, jac µs or None, calls, note)
    robot = build()
    names = robot.actuated_names
    if "cffi" in peers:
        generated = peers["cffi"]
        c_states = [[q[names.index(n)] for n in generated.names] for q in states]
        fk_us, jac_us = generated.time_loop(c_states, max(1000, 20 * calls))
        rows.append((C_LOOP, fk_us, jac_us, 5 * max(1000, 20 * calls),
                     f"gcc {OPT[0]}, clock_gettime around a batch"))
        fk_c = per_call_us(lambda q: generated.cffi.fk(generated.ident, q), c_states, calls)
        jac_c = per_call_us(lambda q: generated.cffi.jacobian(generated.ident, q), c_states, calls)
        rows.append((CFFI, fk_c[0], jac_c[0], fk_c[1], "validate.compare.Generated: numpy in/out"))
        dicts = [dict(zip(names, (float(v) for v in q))) for q in states]

        def model_fk(state):
            robot.set_actuated_state(state)
            return forward_kinematics(robot, ee)

        def model_jac(state):
            robot.set_actuated_state(state)
            return robot.jacobian(ee)
        fk_p = per_call_us(model_fk, dicts, calls)
        jac_p = per_call_us(model_jac, dicts, calls)
        rows.append((PY_MODEL, fk_p[0], jac_p[0], fk_p[1], "set_actuated_state + FK / jacobian"))
    if "trip" in peers:
        trip = peers["trip"]
        trip_states = [trip.state(names, q) for q in states]
        with trip_quiet():
            fk_t = per_call_us(trip.fk, trip_states, calls)
        note = "set_actuated_state + forward_kinematics; no Jacobian API"
        if name == "triped_leg":
            note += "; TriP's own closure rule (IPOPT per state)"
        rows.append((TRIP, fk_t[0], None, fk_t[1], note))
    if "ikpy" in peers:
        arm = peers["ikpy"]
        fulls = [arm.full(q) for q in states]
        fk_i = per_call_us(arm.chain.forward_kinematics, fulls, calls)
        rows.append((IKPY, fk_i[0], None, fk_i[1], "Chain.forward_kinematics; no Jacobian API"))
    if "pinocchio" in peers:
        arm = peers["pinocchio"]
        qs = [arm.q(q) for q in states]
        fk_n = per_call_us(arm.fk, qs, calls)
        jac_n = per_call_us(arm.jacobian, qs, calls)
        rows.append((PIN, fk_n[0], jac_n[0], fk_n[1],
                     "forwardKinematics + updateFramePlacement; computeFrameJacobian"))
    return rows


# --- IK -------------------------------------------------------------------------------------
def new_row(tool, name, kind, n, note=""):
    return {"tool": tool, "robot": name, "kind": kind, "n": n, "times": [], "success": 0,
            "false": 0, "limits": 0, "errors": 0, "p_errors": [], "messages": [], "note": note,
            "unsupported": None}


def score(row, pristine, ee, kind, state, target, claimed):
    """Check one answer with tripgen's FK and book it in ``row``."""
    try:
        p_err, o_err = check(pristine, ee, state, target, kind)
    except Exception:   # noqa: BLE001 -- the state cannot even be set: a failure
        p_err = o_err = math.inf
    outside = limits_violated(state, pristine.actuated_limits)
    row["limits"] += outside
    row["p_errors"].append(p_err)
    ok = p_err < TOL_POSITION and o_err < TOL_ORIENTATION and not outside
    row["success"] += ok
    if claimed and not ok:
        row["false"] += 1


def run_solver(row, solve, convert, targets, pristine, ee, kind):
    """Time ``solve(target)`` per target, check ``convert(answer) -> (state, claimed)``."""
    for target in targets:
        goal = target if kind == "pose" else target[:3, 3].copy()
        try:
            t0 = time.perf_counter()
            answer = solve(goal)
            row["times"].append(time.perf_counter() - t0)
            state, claimed = convert(answer)
        except Exception as exc:   # noqa: BLE001 -- an exception is a failure of this solve
            row["times"].append(time.perf_counter() - t0)
            row["errors"] += 1
            row["p_errors"].append(math.inf)
            if len(row["messages"]) < 2:
                row["messages"].append(f"{type(exc).__name__}: {exc}"[:160])
            continue
        score(row, pristine, ee, kind, state, target, claimed)
    return row


def ik_rows(name, kind, peers, targets, trip_targets, counts):
    build, ee, _, _, _ = ROBOTS[name]
    rows = []
    pristine = build()
    seed = seed_state(pristine)
    names = pristine.actuated_names
    full = kind == "pose"
    if "cffi" in peers:
        generated = peers["cffi"]
        row = new_row(C_LOOP, name, kind, len(targets))
        log(f"  {name} {kind}: {C_LOOP}")
        for (status, seconds, state), target in zip(generated.ik(targets, not full), targets):
            row["times"].append(seconds)
            score(row, pristine, ee, kind, state, target, status == 0)
        rows.append(row)
        for tool, cls in TRIPGEN_IK.items():
            if cls is None:
                continue
            n = counts["slow"] if cls is not NewtonSolver else counts["n"]
            if cls is CCDSolver and full:
                n = counts["ccd_pose"]
            n = min(n, len(targets))
            log(f"  {name} {kind}: {tool} on {n} targets")
            solver = cls(build(), ee, orientation=full)
            warm = fk_of(build(), names, random_states(
                pristine, 1, np.random.default_rng(counts["seed"] + 99))[0], ee)
            try:     # untimed warm-up: builds the casadi functions
                solver.solve(warm if full else warm[:3, 3], seed)
            except Exception:   # noqa: BLE001 -- shows up again in the timed solves
                pass
            rows.append(run_solver(new_row(tool, name, kind, n),
                                   lambda goal, s=solver: s.solve(goal, seed),
                                   lambda result: (result.actuated_state, result.converged),
                                   targets[:n], pristine, ee, kind))
    if "trip" in peers:
        trip = peers["trip"]
        trip_pristine = triped_leg(closure_rule="trip") if name == "triped_leg" else pristine
        trip_goal = trip_targets if name == "triped_leg" else targets
        note = ("TriP's own leg model: targets and check by tripgen's closure_rule='trip' at the "
                "same states; TriP's solve_actuated solves the open virtual chain, then fits the "
                "swings to the gimbal (see benchmarks/trip_sequential.py)"
                if name == "triped_leg" else "")
        with trip_quiet():
            from trip_kinematics.Solver import CCDSolver as TripCCD
            from trip_kinematics.Solver import SimpleInvKinSolver as TripSimple
        for tool, cls, n in (("TriP SimpleInvKin", TripSimple, counts["trip"]),
                             ("TriP CCD", TripCCD, counts["trip_ccd"])):
            n = min(n, len(targets))
            row = new_row(tool, name, kind, n, note)
            log(f"  {name} {kind}: {tool} on {n} targets")
            if name == "triped_leg":
                tip = None   # TriP's default: the virtual chain at zero (= actuated zero)
            else:
                tip = {f"{j}_mov": {"rz": float(v)} for j, v in zip(names, seed)}
            try:
                with trip_quiet():
                    solver = cls(trip.robot, trip.ee, orientation=full)
                    solver.solve_actuated(trip_goal[0] if full else trip_goal[0][:3, 3],
                                          initial_tip=tip)
            except Exception as exc:   # noqa: BLE001 -- TriP 1.0.4 solvers are position only
                row["unsupported"] = f"{type(exc).__name__}: {exc}"[:120]
                rows.append(row)
                continue

            def solve(goal, s=solver, tip=tip):
                return s.solve_actuated(goal, initial_tip=tip)

            def convert(answer):
                return {n: float(np.asarray(answer[trip.key(n)], dtype=float).ravel()[0])
                        for n in names}, None
            with trip_quiet():   # one capture around the row: no per-solve redirect cost
                rows.append(run_solver(row, solve, convert, trip_goal[:n], trip_pristine, ee,
                                       kind))
    if "ikpy" in peers:
        arm = peers["ikpy"]
        n = min(counts["n"], len(targets))
        log(f"  {name} {kind}: ikpy on {n} targets")
        start = arm.full(seed)

        def solve(goal):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                if full:
                    return arm.chain.inverse_kinematics(
                        target_position=goal[:3, 3], target_orientation=goal[:3, :3],
                        orientation_mode="all", initial_position=start)
                return arm.chain.inverse_kinematics(target_position=goal, initial_position=start)
        rows.append(run_solver(new_row(IKPY, name, kind, n), solve,
                               lambda answer: (arm.model_state(answer), None),
                               targets[:n], pristine, ee, kind))
    if "pinocchio" in peers:
        arm = peers["pinocchio"]
        n = min(counts["n"], len(targets))
        log(f"  {name} {kind}: Pinocchio DLS on {n} targets")
        # its own stream: restarts drawn from the targets' stream would land on target states
        rng = np.random.default_rng([counts["seed"], 2])
        q0 = np.clip(arm.q(seed), arm.lower, arm.upper)

        def solve(goal):
            target = goal if full else np.block([[np.eye(3), goal.reshape(3, 1)],
                                                 [np.zeros((1, 3)), np.ones((1, 1))]])
            return pinocchio_dls(arm, target, full, q0, rng)
        rows.append(run_solver(new_row("Pinocchio DLS (Python loop)", name, kind, n), solve,
                               lambda answer: ({n_: float(v) for n_, v in
                                                zip(arm.names, answer[0])}, answer[1]),
                               targets[:n], pristine, ee, kind))
    return rows


# --- generation -----------------------------------------------------------------------------
def generation_rows(repeats):
    rows = []
    for model, name, real, folder in EXAMPLES:
        times = []
        for _ in range(repeats):
            robot = load_robot(model)
            t0 = time.perf_counter()
            files = generate(robot, name, None, real, model)
            times.append(time.perf_counter() - t0)
        data = [text.encode("utf-8") for text in files.values()]
        rows.append({"folder": folder, "model": model, "real": real,
                     "seconds": float(np.median(times)), "files": len(files),
                     "bytes": sum(len(d) for d in data),
                     "lines": sum(d.count(b"\n") for d in data)})
        log(f"  generated {folder}: {rows[-1]['seconds']:.3f} s, {rows[-1]['bytes']} bytes")
    return rows


# --- report ---------------------------------------------------------------------------------
def fmt(value):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    if value >= 100:
        return f"{value:,.0f}"
    if value >= 10:
        return f"{value:.1f}"
    if value >= 1:
        return f"{value:.2f}"
    return f"{value:.3f}"


def ratio(value, reference):
    if value is None or reference is None or not reference:
        return "n/a"
    return f"{value / reference:,.1f}×" if value / reference < 1000 else \
        f"{value / reference:,.0f}×"


def ik_stats(row):
    times = np.array(row["times"]) * 1e6
    if row["unsupported"] or not times.size:
        return None
    errors = np.array(row["p_errors"])
    return {"success": 100.0 * row["success"] / row["n"], "median": float(np.median(times)),
            "p95": float(np.percentile(times, 95)),
            "p_error": float(np.median(errors)) if errors.size else math.nan}


def report(args, env, agreements, fk_rows, ik_all, gen_rows, notes, elapsed):
    lines = ["# tripgen beside its peers", "",
             f"Regenerate with `make bench` from a fresh clone (this run: "
             f"`python benchmarks/peers.py {' '.join(args.argv)}`, {elapsed / 60:.1f} min wall "
             f"time). Method: the docstring of `benchmarks/peers.py`. Nothing here is asserted "
             f"by tests; CI runs only `tests/test_bench_smoke.py`.", "", "## Machine", ""] + env
    lines += ["", "Robots: `ur5` (6-DOF UR5-like arm, `tool0`) and `panda` (7-DOF Panda-like arm, "
              "`panda_hand_tcp`), loaded by every tool from tripgen's URDF files; `triped_leg` "
              "(the TriPed leg, a closed chain with 3 actuated joints, foot `A_LL_Joint_FCS`), "
              "which ikpy and Pinocchio cannot model (no closed chains).", ""]
    lines += ["## Model agreement (checked before timing)", "",
              "Largest absolute difference of FK (and Jacobian where the tool has one) from "
              "tripgen's Python model at 5 random states; ikpy and Pinocchio must agree to "
              f"{AGREEMENT:g} or the run stops.", "",
              "| robot | compared | max difference |", "|---|---|---:|"]
    for name, agreement in agreements.items():
        for tool, diff in agreement.items():
            lines.append(f"| {name} | {tool} | {diff:.2g} |")
    lines += ["", "## 1. FK and Jacobian, µs per call", "",
              "Median of 5 batches cycling through 64 random states inside the limits; "
              "× C = time / generated C's time in the C loop.", "",
              "| robot | tool | FK µs | FK × C | Jacobian µs | Jacobian × C | calls timed "
              "| how |",
              "|---|---|---:|---:|---:|---:|---:|---|"]
    for name, rows in fk_rows.items():
        c_row = next((r for r in rows if r[0] == C_LOOP), None)
        for tool, fk_us, jac_us, calls, note in rows:
            lines.append(f"| {name} | {tool} | {fmt(fk_us)} | "
                         f"{ratio(fk_us, c_row[1] if c_row else None)} | {fmt(jac_us)} | "
                         f"{ratio(jac_us, c_row[2] if c_row else None)} | {calls} | {note} |")
    lines += ["", "## 2. Inverse kinematics", "",
              f"Success = independent check with tripgen's FK: position < {TOL_POSITION:g} m "
              f"(full pose also orientation < {TOL_ORIENTATION:g} rad) and inside the joint "
              "limits. Every solver starts from zeros clamped into the limits. × C = median "
              "time / tripgen C's median on the same robot and target kind. Position error: "
              "median over all N answers. False claims: the tool reported success but the check "
              "failed.", "",
              "| robot | target | tool | N | success % | median µs | p95 µs | × C | median "
              "position error m | false claims | outside limits | exceptions |",
              "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for (name, kind), rows in ik_all.items():
        c_stats = next((ik_stats(r) for r in rows if r["tool"] == C_LOOP), None)
        for row in rows:
            stats = ik_stats(row)
            if stats is None:
                lines.append(f"| {name} | {kind} | {row['tool']} | – | not supported | | | | | | "
                             f"| {row['unsupported'] or 'no result'} |")
                continue
            lines.append(
                f"| {name} | {kind} | {row['tool']} | {row['n']} | {stats['success']:.1f} | "
                f"{fmt(stats['median'])} | {fmt(stats['p95'])} | "
                f"{ratio(stats['median'], c_stats['median'] if c_stats else None)} | "
                f"{stats['p_error']:.1e} | {row['false']} | {row['limits']} | {row['errors']} |")
    ik_notes = [f"- {r['robot']} {r['kind']} {r['tool']}: {r['note']}"
                for rows in ik_all.values() for r in rows if r["note"]]
    ik_notes += [f"- {r['robot']} {r['kind']} {r['tool']}: exceptions, e.g. {r['messages'][0]}"
                 for rows in ik_all.values() for r in rows if r["messages"]]
    if ik_notes:
        lines += [""] + sorted(set(ik_notes))
    lines += ["", f"Pinocchio DLS loop (written in this benchmark): damping λ = {PIN_DAMPING:g}, "
              f"full steps, at most {PIN_MAX_ITERATIONS} iterations per attempt and "
              f"{PIN_RESTARTS} restarts from seeded uniform random states (stall: error not down "
              f"{100 * PIN_STALL[1]:g} % in {PIN_STALL[0]} steps), tolerance {PIN_TOLERANCE:g}; "
              "its loop runs in Python, its kernels in C++. ikpy: default `inverse_kinematics` "
              "(scipy least_squares, no restarts). TriP 1.0.4: its URDF import carries no joint "
              "limits and its solvers take position targets only.", ""]
    if gen_rows:
        lines += ["## 3. Generation", "",
                  "`tripgen.codegen.api.generate` for each example of "
                  "`tripgen/robots/examples.py` (median of the runs), and what it generates "
                  "(`.h`, `.c`, kernels, `tripgen.json`).", "",
                  "| example | model | real | generate s | files | bytes | lines |",
                  "|---|---|---|---:|---:|---:|---:|"]
        for r in gen_rows:
            lines.append(f"| {r['folder']} | `{r['model']}` | {r['real']} | {r['seconds']:.3f} | "
                         f"{r['files']} | {r['bytes']:,} | {r['lines']:,} |")
        lines.append("")
    lines += ["## Where tripgen is not ahead", ""] + not_ahead(fk_rows, ik_all)
    if notes:
        lines += ["", "## Notes", ""] + [f"- {n}" for n in notes]
    return "\n".join(lines) + "\n"


FK_REASONS = {
    (PIN, CFFI): "Pinocchio's binding hands numpy arrays straight to C++, while the cffi path "
                 "(`validate.compare.Generated`) allocates cffi buffers and builds numpy arrays "
                 "from Python lists on every call, which costs more than the kinematics itself "
                 "(see the C loop)",
    (PIN, PY_MODEL): "Pinocchio computes in compiled C++; tripgen's Python model stores and checks "
                     "the state and builds every Transformation's matrix in Python (its Jacobian "
                     "is a casadi call from Python)",
    (IKPY, PY_MODEL): "ikpy multiplies one numpy matrix per link; tripgen's Python model also "
                      "stores and checks the state and builds every Transformation's matrix in "
                      "Python",
}
IK_REASONS = {
    "Pinocchio DLS (Python loop)": "an iteration of that loop is two C++ calls and a small "
                                   "linear solve; an iteration of tripgen's Python solvers is "
                                   "casadi Function calls from Python (their call overhead "
                                   "is tens of µs each) plus limit, stall and restart "
                                   "bookkeeping",
    "TriP SimpleInvKin": "TriP's solver is one IPOPT solve of the position error alone, without "
                         "bounds (it never sees the joint limits), restarts or residual checks",
    "ikpy": "ikpy's scipy least_squares evaluates its numpy FK directly",
    "TriP CCD": "TriP's CCD is a fixed-step gradient descent",
}


def c_loop_fastest(fk_rows, ik_all):
    """True if tripgen's C loop has the smallest time of every FK, Jacobian and IK group."""
    for rows in fk_rows.values():
        c_row = next((r for r in rows if r[0] == C_LOOP), None)
        for index in (1, 2):
            values = [r[index] for r in rows if r[index] is not None]
            if c_row is None or not values or min(values) < c_row[index]:
                return False
    for rows in ik_all.values():
        medians = {r["tool"]: ik_stats(r)["median"] for r in rows if ik_stats(r)}
        if C_LOOP not in medians or min(medians.values()) < medians[C_LOOP]:
            return False
    return bool(fk_rows or ik_all)


def not_ahead(fk_rows, ik_all):
    """Bullets, computed from the numbers, for every place a peer beats a tripgen variant.

    FK / Jacobian: a peer faster than a tripgen variant.  IK: a peer faster than a tripgen solver
    at an equal or higher success rate, or a peer succeeding more often than every tripgen solver.
    """
    out = []
    tripgen_fk = (C_LOOP, CFFI, PY_MODEL)
    beaten = {}     # (peer, tripgen variant) -> ["ur5 FK 1.8 vs 6.1 µs", ...]
    for name, rows in fk_rows.items():
        ours = {r[0]: r for r in rows if r[0] in tripgen_fk}
        for tool, fk_us, jac_us, _, _ in rows:
            if tool in tripgen_fk:
                continue
            for what, index, value in (("FK", 1, fk_us), ("Jacobian", 2, jac_us)):
                for variant, r in ours.items():
                    if value is not None and r[index] is not None and value < r[index]:
                        beaten.setdefault((tool, variant), []).append(
                            f"{name} {what} {fmt(value)} vs {fmt(r[index])} µs")
    for (tool, variant), cases in beaten.items():
        why = FK_REASONS.get((tool, variant), "")
        out.append(f"- {tool} is faster than {variant}: {'; '.join(cases)}."
                   + (f" Why: {why}." if why else ""))
    ik_beaten, ik_more = {}, []
    for (name, kind), rows in ik_all.items():
        ours = [(r, ik_stats(r)) for r in rows if r["tool"] in TRIPGEN_IK]
        ours = [(r, st) for r, st in ours if st]
        best = max((st["success"] for _, st in ours), default=None)
        for row in rows:
            stats = ik_stats(row)
            if row["tool"] in TRIPGEN_IK or stats is None:
                continue
            for r, st in ours:
                if stats["median"] < st["median"] and stats["success"] >= st["success"]:
                    ik_beaten.setdefault((row["tool"], r["tool"]), []).append(
                        f"{name} {kind} ({fmt(stats['median'])} vs {fmt(st['median'])} µs, "
                        f"{stats['success']:.1f} vs {st['success']:.1f} %)")
            if best is not None and stats["success"] > best:
                ik_more.append(f"- {name} {kind} IK: {row['tool']} succeeds more often "
                               f"({stats['success']:.1f} %, N = {row['n']}) than every tripgen "
                               f"solver (best {best:.1f} %).")
    for tool in dict.fromkeys(peer for peer, _ in ik_beaten):
        parts = [f"than {ours_tool} on {', '.join(cases)}"
                 for (peer, ours_tool), cases in ik_beaten.items() if peer == tool]
        why = IK_REASONS.get(tool, "")
        out.append(f"- IK: {tool} is faster, at an equal or higher success rate, "
                   f"{'; '.join(parts)}." + (f" Why: {why}." if why else ""))
    out += ik_more
    if c_loop_fastest(fk_rows, ik_all):
        out.append("- Nowhere does a peer beat the generated C in a C loop: it is the fastest in "
                   "every FK, Jacobian and IK row of this run.")
    if not out:
        out.append("- Nowhere in this run.")
    return out


# --- plot -----------------------------------------------------------------------------------
def plot(ik_all, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = list(ik_all)
    fig, axes = plt.subplots(len(panels), 1, figsize=(11, 3.2 * len(panels)), squeeze=False)
    for ax, key in zip(axes[:, 0], panels):
        rows = [r for r in ik_all[key] if r["times"] and not r["unsupported"]]
        data = [np.array(r["times"]) * 1e6 for r in rows]
        labels = [r["tool"].replace(" (", "\n(") + f"\nN={r['n']}, "
                  f"{100.0 * r['success'] / r['n']:.0f} %" for r in rows]
        ax.boxplot(data, whis=(5, 95), showfliers=True, flierprops={"markersize": 2})
        ax.set_xticks(range(1, len(labels) + 1), labels, fontsize=7)
        ax.set_yscale("log")
        ax.set_ylabel("solve time µs")
        ax.set_title(f"{key[0]}, {key[1]} targets (box: quartiles, whiskers: 5-95 %)",
                     fontsize=9)
        ax.grid(True, axis="y", which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# --- main -----------------------------------------------------------------------------------
def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tools", default=",".join(TOOLS),
                        help=f"comma-separated subset of {','.join(TOOLS)}")
    parser.add_argument("--robots", default=",".join(ROBOTS),
                        help=f"comma-separated subset of {','.join(ROBOTS)}")
    parser.add_argument("--smoke", action="store_true",
                        help="tiny counts (the defaults of every count below become small), "
                             "the C built at -O0")
    parser.add_argument("--n", type=int, help="IK targets (default 1000; smoke 20)")
    parser.add_argument("--n-slow", type=int,
                        help="targets for tripgen's CCD and SimpleInvKin (default N; smoke 3)")
    parser.add_argument("--n-ccd-pose", type=int,
                        help="targets for tripgen's CCD on full pose (default 20; smoke 1)")
    parser.add_argument("--n-trip", type=int, help="targets for TriP's SimpleInvKin (default N; "
                                                   "smoke 3)")
    parser.add_argument("--n-trip-ccd", type=int, help="targets for TriP's CCD (default 50; "
                                                       "smoke 1)")
    parser.add_argument("--fk-calls", type=int,
                        help="FK/Jacobian calls per Python measurement (default 2000; smoke 200)")
    parser.add_argument("--seed", type=int, default=2026, help="numpy seed of targets and states")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                      "RESULTS.md"))
    parser.add_argument("--plot", default=None, help="PNG path (default: ik_times.png beside "
                                                     "--out)")
    parser.add_argument("--no-plot", action="store_true", help="do not draw the PNG")
    args = parser.parse_args(argv)
    args.argv = argv
    small = args.smoke
    if small:
        OPT[0] = "-O0"
    counts = {"n": args.n or (20 if small else 1000), "seed": args.seed}
    counts["slow"] = args.n_slow or (3 if small else counts["n"])
    counts["ccd_pose"] = args.n_ccd_pose or (1 if small else 20)
    counts["trip"] = args.n_trip or (3 if small else counts["n"])
    counts["trip_ccd"] = args.n_trip_ccd or (1 if small else 50)
    fk_calls = args.fk_calls or (200 if small else 2000)
    tools = [t.strip() for t in args.tools.split(",") if t.strip()]
    robots = [r.strip() for r in args.robots.split(",") if r.strip()]
    unknown = [t for t in tools if t not in TOOLS] + [r for r in robots if r not in ROBOTS]
    if unknown:
        parser.error(f"unknown tools/robots {unknown}")
    if min(counts.values()) < 1 or fk_calls < 5:
        parser.error("counts must be >= 1 and --fk-calls >= 5")
    plot_path = None if args.no_plot else (args.plot or os.path.join(
        os.path.dirname(os.path.abspath(args.out)), "ik_times.png"))
    if plot_path:
        import matplotlib  # noqa: F401  -- fail now, not after the run
    start = time.perf_counter()
    env = environment()
    log("\n".join(env))
    notes, agreements, fk_rows, ik_all = [], {}, {}, {}
    with tempfile.TemporaryDirectory(prefix="tripgen_peers_") as workdir:
        for name in robots:
            build, ee, _, urdf, kinds = ROBOTS[name]
            log(f"{name}: setting up tools")
            peers = {}
            if "tripgen" in tools:
                peers["cffi"] = GeneratedRobot(name, workdir)
            path = str(urdf_path(urdf)) if urdf else None
            names = build().actuated_names
            if "trip" in tools:
                peers["trip"] = TripArm(path, ee) if path else TripLeg()
            if path and "ikpy" in tools:
                peers["ikpy"] = IkpyArm(path, urdf_root_link(path), names)
            if path and "pinocchio" in tools:
                peers["pinocchio"] = PinocchioArm(path, ee, names)
            for tool in ("ikpy", "pinocchio"):
                if tool in tools and not path:
                    notes.append(f"{tool} cannot model {name} (a closed chain): left out.")
            robot = build()
            agreements[name] = verify_models(name, peers, random_states(
                robot, 5, np.random.default_rng(args.seed + 7)), notes)
            log(f"{name}: models agree: {agreements[name]}")
            log(f"{name}: FK / Jacobian timing")
            fk_rows[name] = time_fk(name, peers, random_states(
                robot, 64, np.random.default_rng(args.seed + 1)), fk_calls)
            log(f"{name}: sampling {counts['n']} targets")
            targets = sample_targets(build, ee, counts["n"], np.random.default_rng(args.seed))
            trip_targets = None
            if name == "triped_leg" and "trip" in peers:
                trip_model = lambda: triped_leg(closure_rule="trip")   # noqa: E731
                if trip_model().actuated_limits != robot.actuated_limits:
                    raise SystemExit("the 'trip' leg has other limits: its states would differ")
                trip_targets = sample_targets(trip_model, ee, min(counts["n"], max(
                    counts["trip"], counts["trip_ccd"])), np.random.default_rng(args.seed))
            for kind in kinds:
                ik_all[(name, kind)] = ik_rows(name, kind, peers, targets, trip_targets, counts)
                for row in ik_all[(name, kind)]:
                    stats = ik_stats(row)
                    log(f"    {row['tool']}: " + (f"{stats['success']:.1f} %, median "
                                                  f"{fmt(stats['median'])} µs" if stats else
                                                  f"unsupported: {row['unsupported']}"))
    gen_rows = []
    if "tripgen" in tools:
        log("generation")
        gen_rows = generation_rows(1 if small else 3)
    text = report(args, env, agreements, fk_rows, ik_all, gen_rows, notes,
                  time.perf_counter() - start)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as handle:
        handle.write(text)
    if plot_path:
        plot(ik_all, plot_path)
    print(text)
    log(f"wrote {args.out}" + (f" and {plot_path}" if plot_path else "") +
        f" in {(time.perf_counter() - start) / 60:.1f} min")
    return 0


if __name__ == "__main__":
    sys.exit(main())
