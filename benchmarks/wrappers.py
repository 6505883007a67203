"""What tripgen.load's Python calls cost beyond the C they call: each wrapper beside the raw cffi
call of the same C function with ready buffers, in one run, and beside the peers' Python calls
where they are installed (EAIK and ik-geo for the closed-form IK, Pinocchio for FK and the
Jacobian).

    python benchmarks/wrappers.py [--out benchmarks/wrappers.md] [--rounds 7]
    python benchmarks/wrappers.py --smoke      # tiny counts, figures meaningless (CI)

Method: each case is timed in each of ``--rounds`` interleaved rounds (timeit, best of 3
repeats per round) and the median over the rounds is reported; "over C" is the wrapper's time
minus the raw call's in the same run. Targets (issue 29): at most 1 µs over the raw call for
``fk``, ``jacobian``, ``ik_all`` and ``ik_nearest``; ``ik`` at most 3 µs over its C solve;
``ik_all`` at most 0.5x EAIK's and ik-geo's Python calls; ``jacobian`` at most Pinocchio's.
Every answer is checked first: each wrapper returns what the raw call writes.
"""
import argparse
import os
import platform
import statistics
import sys
import timeit

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

import tripgen  # noqa: E402
from tripgen.validate.build import compile_args  # noqa: E402
from ik_python import source_version  # noqa: E402

TARGETS = {"fk": 1.0, "jacobian": 1.0, "ik_all": 1.0, "ik_nearest": 1.0, "ik": 3.0}


def per_call(function, number, repeat=3):
    return min(timeit.repeat(function, number=number, repeat=repeat)) / number * 1e6


class Raw:
    """The raw cffi calls of one loaded folder, with their buffers made once."""

    def __init__(self, robot, ee, q, target):
        self.robot, ffi, lib, p = robot, robot.ffi, robot.lib, robot.name
        ident = robot.ident(ee)
        real = robot.real
        self.q = np.ascontiguousarray(q, dtype=robot._dtype)
        self.pose = np.empty(16, dtype=robot._dtype)
        self.jac = np.empty(6 * robot.nq, dtype=robot._dtype)
        self.target = np.ascontiguousarray(np.asarray(target).ravel(order="F"),
                                           dtype=robot._dtype)
        self.rows = np.empty((robot.ik_all_max, robot.nq), dtype=robot._dtype)
        self.out = np.empty(robot.nq, dtype=robot._dtype)
        buf = lambda a: ffi.from_buffer(f"{real}[]", a)   # noqa: E731
        self.bq, self.bpose, self.bjac = buf(self.q), buf(self.pose), buf(self.jac)
        self.btarget, self.bout = buf(self.target), buf(self.out)
        self.brows = ffi.from_buffer(f"{real}(*)[{robot.nq}]", self.rows)
        self.count = ffi.new("int *")
        self.result = ffi.new(f"{p}_ik_result_t *")
        self.seed = buf(np.ascontiguousarray(np.clip(np.zeros(robot.nq), robot.lower,
                                                     robot.upper), dtype=robot._dtype))
        self.fk_c = getattr(lib, f"{p}_fk_{ident}")
        self.jac_c = getattr(lib, f"{p}_jacobian_{ident}")
        self.ik_c = getattr(lib, f"{p}_ik_{ident}")
        self.closed = robot.has_closed_form(ee)
        if self.closed:
            self.all_c = getattr(lib, f"{p}_ik_all_{ident}")
            self.near_c = getattr(lib, f"{p}_ik_nearest_{ident}")

    def fk(self):
        return self.fk_c(self.bq, self.bpose)

    def jacobian(self):
        return self.jac_c(self.bq, self.bjac)

    def ik_all(self):
        return self.all_c(self.btarget, self.brows, self.robot.ik_all_max, self.count)

    def ik_nearest(self):
        return self.near_c(self.btarget, self.bq, self.bout)

    def ik(self):
        return self.ik_c(self.btarget, self.seed, self.robot.ffi.NULL, self.bout, self.result)


def check(robot, raw, ee, q, target):
    """Each wrapper's answer equals what the raw call writes."""
    raw.fk()
    assert np.array_equal(robot.fk(ee, q), raw.pose.reshape(4, 4).T.astype(float))
    raw.jacobian()
    assert np.array_equal(robot.jacobian(ee, q), raw.jac.reshape(robot.nq, 6).T.astype(float))
    raw.ik()
    assert np.array_equal(robot.ik(ee, target).vector, raw.out.astype(float))
    if raw.closed:
        raw.ik_all()
        assert np.array_equal(robot.ik_all(ee, target), raw.rows[:raw.count[0]].astype(float))
        raw.ik_nearest()
        q_near, reached = robot.ik_nearest(ee, target, q)
        assert reached and np.array_equal(q_near, raw.out.astype(float))


def peers_of(name, q):
    """``{case: callable}`` of the closed-form peers installed here that solve this arm from
    Python, each on a target of its own kinematics at the same q (ik-geo's UR5 is its own DH
    arm; EAIK reads the same URDF)."""
    out = {}
    if name != "ur5":
        return out
    try:
        import ik_geo
        solver = ik_geo.Robot.ur5()
        rotation, position = solver.forward_kinematics(list(q))
        out["ik-geo 1.0 Robot.ur5().get_ik"] = lambda: solver.get_ik(rotation, position)
    except ImportError:
        pass
    try:
        from eaik.IK_URDF import UrdfRobot
        arm = UrdfRobot(os.path.join(ROOT, "tripgen", "robots", "ur5.urdf"))
        pose = arm.fwdKin(np.asarray(q, dtype=float))
        out["EAIK 1.2 UrdfRobot.IK"] = lambda: arm.IK(pose)
    except ImportError:
        pass
    return out


def pinocchio_jacobian(name, ee, q):
    try:
        import pinocchio as pin
    except ImportError:
        return None
    path = os.path.join(ROOT, "tripgen", "robots", f"{name}.urdf")
    model = pin.buildModelFromUrdf(path)
    data = model.createData()
    frame = model.getFrameId(ee)
    q = np.asarray(q, dtype=float)

    def call():
        pin.computeFrameJacobian(model, data, q, frame, pin.LOCAL_WORLD_ALIGNED)
    return call


def measure(name, ee, rounds, number):
    robot = tripgen.load(os.path.join(ROOT, "generated", name))   # (the user's build cache)
    rng = np.random.default_rng(29)
    q = np.clip(rng.uniform(-1.5, 1.5, robot.nq), robot.lower, robot.upper)
    target = robot.fk(ee, q)
    raw = Raw(robot, ee, q, target)
    check(robot, raw, ee, q, target)
    cases = {("fk", "wrapper"): lambda: robot.fk(ee, q), ("fk", "raw"): raw.fk,
             ("jacobian", "wrapper"): lambda: robot.jacobian(ee, q),
             ("jacobian", "raw"): raw.jacobian,
             ("ik", "wrapper"): lambda: robot.ik(ee, target), ("ik", "raw"): raw.ik}
    if raw.closed:
        cases.update({("ik_all", "wrapper"): lambda: robot.ik_all(ee, target),
                      ("ik_all", "raw"): raw.ik_all,
                      ("ik_nearest", "wrapper"): lambda: robot.ik_nearest(ee, target, q),
                      ("ik_nearest", "raw"): raw.ik_nearest})
    for case, call in peers_of(name, q).items():
        cases[("ik_all", case)] = call
    # (timed only: for these arms Pinocchio's joint order is the URDF's, as tripgen's)
    pin_call = pinocchio_jacobian(name, ee, q)
    if pin_call is not None:
        cases[("jacobian", "Pinocchio computeFrameJacobian")] = pin_call
    times = {case: [] for case in cases}
    for _ in range(rounds):
        for case, call in cases.items():
            times[case].append(per_call(call, number // (20 if case[0] == "ik" else 1)))
    return {case: statistics.median(values) for case, values in times.items()}


def report(results, args):
    lines = ["# What the Python calls cost beyond the C", "",
             f"Generated by `python benchmarks/wrappers.py {' '.join(args.argv)}` (method: its "
             f"docstring). {platform.platform()}, {os.cpu_count()} cores; Python "
             f"{platform.python_version()}, numpy {np.__version__}; the generated C built "
             f"with {' '.join(compile_args())}; tripgen source: {source_version()}. µs per call, "
             f"median of {args.rounds} rounds.",
             "",
             "| robot | call | wrapper | raw cffi call | over C | target | ok |",
             "|---|---|---:|---:|---:|---:|:-:|"]
    verdicts = []
    for name, times in results.items():
        for kind, limit in TARGETS.items():
            if (kind, "wrapper") not in times:
                continue
            wrapper, raw = times[(kind, "wrapper")], times[(kind, "raw")]
            ok = wrapper - raw <= limit
            verdicts.append(ok)
            lines.append(f"| {name} | {kind} | {wrapper:.2f} | {raw:.2f} | {wrapper - raw:.2f} "
                         f"| {limit:g} | {'yes' if ok else 'NO'} |")
    lines += ["", "| robot | call | peer | peer µs | tripgen wrapper µs | × peer | target |",
              "|---|---|---|---:|---:|---:|---:|"]
    for name, times in results.items():
        for (kind, case), value in times.items():
            if case in ("wrapper", "raw"):
                continue
            target = 1.0 if kind == "jacobian" else 0.5
            ratio = times[(kind, "wrapper")] / value
            verdicts.append(ratio <= target)
            lines.append(f"| {name} | {kind} | {case} | {value:.2f} | "
                         f"{times[(kind, 'wrapper')]:.2f} | {ratio:.2f} | {target:g} |")
    return "\n".join(lines) + "\n", all(verdicts)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out")
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--number", type=int, default=20000, help="calls per timing")
    parser.add_argument("--smoke", action="store_true", help="tiny counts (CI)")
    args = parser.parse_args(argv)
    args.argv = argv if argv is not None else sys.argv[1:]
    if args.smoke:
        args.rounds, args.number = 1, 40
    results = {name: measure(name, ee, args.rounds, args.number)
               for name, ee in (("ur5", "tool0"), ("panda", "panda_hand_tcp"))}
    text, met = report(results, args)
    print(text, end="")
    if args.out:
        with open(args.out, "w", encoding="utf-8") as handle:
            handle.write(text)
    print("every target met" if met else "some target not met")
    return 0


if __name__ == "__main__":
    sys.exit(main())
