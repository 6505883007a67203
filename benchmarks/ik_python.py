"""Success rate and solve time of tripgen's Python IK solvers on random reachable targets.

Run (from the repository root, in a venv with tripgen installed):

    python benchmarks/ik_python.py                          # N = 500 targets per row
    python benchmarks/ik_python.py --n 20                   # quick look
    python benchmarks/ik_python.py --smoke                  # 2 targets, the UR5 (CI)
    python benchmarks/ik_python.py --solvers newton,ccd --robots ur5,panda --out ik.md

For every solver (NewtonSolver, CCDSolver, SimpleInvKinSolver), robot / end effector and target
kind (``position``; ``pose`` for the serial arms, with the solver built ``orientation=True`` and
given the 4×4 pose) it draws N actuated states uniformly inside ``robot.actuated_limits``
(``[-π, π]`` where unbounded; states a closed chain cannot take are drawn again), takes their
forward kinematics on a second robot instance as the
targets (so every target is reachable), and solves each from the one fixed seed ``seed=None``
(zeros clamped into the limits).  The targets depend only on ``--seed`` and the robot, not on
which solvers or robots are selected.

A solve counts as a success only if ``result.converged`` is true AND an independent check passes:
a fresh copy of the robot is set to ``result.actuated_state`` and ``tripgen.forward_kinematics``
must put the end effector within 1e-6 m of the target (and within 1e-6 rad for a pose).  A
``converged`` result that fails the check is a *false claim*; a result with an actuated coordinate
outside ``actuated_limits`` is a *limits violation*; an exception is an *error* (and a failure).
False claims and limit violations must be 0: the script says so loudly and exits with status 1 if
not.  Times (``time.perf_counter`` around ``solver.solve`` only) and iterations are over all N
solves, successful or not; one untimed warm-up solve per row builds the casadi functions first
(its wall time is the ``setup s`` column, with the solver's construction).

Nothing is asserted as a test; the table is printed (and written to ``--out`` as Markdown).
"""
import argparse
import copy
import math
import os
import platform
import subprocess
import sys
import time
import zlib

import casadi
import numpy as np

import tripgen
from tripgen import (CCDSolver, ClosureError, NewtonSolver, SimpleInvKinSolver, Transformation,
                     forward_kinematics)
from tripgen.robots import closure_excavator, geometric_excavator, panda, triped_leg, ur5

TOL_POSITION = 1e-6      # m, independent check
TOL_ORIENTATION = 1e-6   # rad, independent check

SOLVERS = {"newton": NewtonSolver, "ccd": CCDSolver, "simple": SimpleInvKinSolver}


def planar_3r():
    """A planar 3R arm: rz joints, links 0.5 / 0.4 / 0.3 m along x, limits ±π; tip ``tip``."""
    limits = {"rz": (-math.pi, math.pi)}
    j1 = Transformation("j1", {"rz": 0.0}, ["rz"], limits=limits)
    l1 = Transformation("l1", {"tx": 0.5}, parent=j1)
    j2 = Transformation("j2", {"rz": 0.0}, ["rz"], parent=l1, limits=limits)
    l2 = Transformation("l2", {"tx": 0.4}, parent=j2)
    j3 = Transformation("j3", {"rz": 0.0}, ["rz"], parent=l2, limits=limits)
    tip = Transformation("tip", {"tx": 0.3}, parent=j3)
    return tripgen.Robot([j1, l1, j2, l2, j3, tip])


# name: (builder, end effector, target kinds)
ROBOTS = {
    "planar_3r": (planar_3r, "tip", ("position", "pose")),
    "ur5": (ur5, "tool0", ("position", "pose")),
    "panda": (panda, "panda_hand_tcp", ("position", "pose")),
    "triped_leg": (triped_leg, "A_LL_Joint_FCS", ("position",)),
    "geometric_excavator": (geometric_excavator, "link_2", ("position",)),
    "closure_excavator": (closure_excavator, "link_2", ("position",)),
}


def sampling_bounds(robot):
    names = robot.actuated_names
    limits = robot.actuated_limits
    lo = np.array([limits[n][0] if math.isfinite(limits[n][0]) else -math.pi for n in names])
    hi = np.array([limits[n][1] if math.isfinite(limits[n][1]) else math.pi for n in names])
    return names, lo, hi


def make_targets(name, n, seed):
    """N (actuated state, 4×4 pose) pairs of robot ``name``, from its own generator."""
    builder, ee, _ = ROBOTS[name]
    pristine = builder()                 # a second instance: the solver's robot is untouched
    names, lo, hi = sampling_bounds(pristine)
    rng = np.random.default_rng([seed, zlib.crc32(name.encode())])
    targets = []
    while len(targets) < n:
        state = dict(zip(names, (float(v) for v in rng.uniform(lo, hi))))
        robot = copy.deepcopy(pristine)
        try:
            robot.set_actuated_state(state)
        except ClosureError:   # a state of the limits box the mechanism cannot take: no target
            continue
        targets.append((state, np.array(forward_kinematics(robot, ee), dtype=float)))
    return targets


def rotation_angle(a, b):
    """Angle (rad) of the rotation between 3×3 rotations ``a`` and ``b``; accurate near 0."""
    chord = np.linalg.norm(a - b) / (2.0 * math.sqrt(2.0))   # ‖A − B‖_F = 2√2 sin(θ/2)
    return 2.0 * math.asin(min(1.0, chord))


def check(pristine, ee, actuated_state, target_pose, kind):
    """Independent errors (m, rad) of ``actuated_state`` on a fresh copy of the robot."""
    robot = copy.deepcopy(pristine)
    robot.set_actuated_state(dict(actuated_state))
    pose = np.array(forward_kinematics(robot, ee), dtype=float)
    p_err = float(np.linalg.norm(pose[:3, 3] - target_pose[:3, 3]))
    o_err = rotation_angle(pose[:3, :3], target_pose[:3, :3]) if kind == "pose" else 0.0
    return p_err, o_err


def limits_violated(state, limits):
    return any(not (limits[n][0] <= v <= limits[n][1]) for n, v in state.items())


def run_row(solver_name, robot_name, kind, targets):
    builder, ee, _ = ROBOTS[robot_name]
    pristine = builder()
    limits = pristine.actuated_limits
    start = time.perf_counter()
    robot = builder()
    before = robot.get_actuated_state()
    solver = SOLVERS[solver_name](robot, ee, orientation=(kind == "pose"))
    # warm-up (untimed in the table): the midpoint of the sampling box
    names, lo, hi = sampling_bounds(pristine)
    warm = copy.deepcopy(pristine)
    warm.set_actuated_state(dict(zip(names, (float(v) for v in 0.5 * (lo + hi)))))
    warm_pose = np.array(forward_kinematics(warm, ee), dtype=float)
    try:
        solver.solve(warm_pose if kind == "pose" else warm_pose[:3, 3])
    except Exception:   # noqa: BLE001 -- a failing warm-up shows up again in the timed solves
        pass
    setup = time.perf_counter() - start

    row = {"solver": solver_name, "robot": f"{robot_name} '{ee}'", "kind": kind,
           "n": len(targets), "setup": setup, "times": [], "iterations": [], "success": 0,
           "false_claims": 0, "limits": 0, "errors": 0, "error_messages": [],
           "statuses": {}, "near": 0, "fail_p": [], "fail_o": []}
    for _state, pose in targets:
        target = pose if kind == "pose" else pose[:3, 3].copy()
        try:
            t0 = time.perf_counter()
            result = solver.solve(target)
            row["times"].append(time.perf_counter() - t0)
        except Exception as exc:   # noqa: BLE001 -- an exception is a failure of this solve
            row["times"].append(time.perf_counter() - t0)
            row["errors"] += 1
            if len(row["error_messages"]) < 3:
                row["error_messages"].append(f"{type(exc).__name__}: {exc}"[:300])
            continue
        row["iterations"].append(result.iterations)
        row["statuses"][result.status] = row["statuses"].get(result.status, 0) + 1
        if limits_violated(result.actuated_state, limits):
            row["limits"] += 1
        try:
            p_err, o_err = check(pristine, ee, result.actuated_state, pose, kind)
        except Exception:   # noqa: BLE001 -- the state cannot even be set: the check fails
            p_err = o_err = math.inf
        ok = p_err < TOL_POSITION and o_err < TOL_ORIENTATION
        if result.converged and ok:
            row["success"] += 1
        else:
            if result.converged:
                row["false_claims"] += 1
            elif ok:
                row["near"] += 1
            row["fail_p"].append(p_err)
            row["fail_o"].append(o_err)
    if robot.get_actuated_state() != before:
        row["error_messages"].append("the solver moved its robot although update_robot=False")
        row["errors"] += 1
    return row


def fmt_row(row):
    times = np.array(row["times"]) * 1e3
    iters = np.array(row["iterations"]) if row["iterations"] else np.array([np.nan])
    n = row["n"]
    flag = lambda v: f"**{v}**" if v else "0"   # noqa: E731
    return (f"| {row['solver']} | {row['robot']} | {row['kind']} | {n} | "
            f"{100.0 * row['success'] / n:.1f} | {np.median(times):.3f} | "
            f"{np.percentile(times, 95):.3f} | {np.median(iters):g} | "
            f"{flag(row['false_claims'])} | {flag(row['limits'])} | {row['errors']} | "
            f"{row['setup']:.2f} |")


HEADER = ("| solver | robot / end effector | target | N | success % | median ms | p95 ms | "
          "median iters | false claims | limits violated | errors | setup s |\n"
          "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")


def describe_failures(row):
    n_fail = row["n"] - row["success"]
    if not n_fail:
        return None
    parts = [f"- {row['solver']} / {row['robot']} / {row['kind']}: {n_fail} failed"]
    parts.append("statuses " + ", ".join(f"{k} {v}" for k, v in sorted(row["statuses"].items())))
    if row["near"]:
        parts.append(f"{row['near']} within the check's 1e-6 but not claimed converged")
    finite = [p for p in row["fail_p"] if math.isfinite(p)]
    if finite:
        parts.append(f"position miss of failures median {np.median(finite):.3g} m, "
                     f"max {np.max(finite):.3g} m")
    if row["kind"] == "pose" and row["fail_o"]:
        parts.append(f"orientation miss median {np.median(row['fail_o']):.3g} rad")
    if row["errors"]:
        parts.append(f"{row['errors']} exceptions, e.g. {row['error_messages'][:1]}")
    return "; ".join(parts)


def source_version():
    """The tripgen checkout's commit and whether its solver/model sources have local changes."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(tripgen.__file__)))
    try:
        commit = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, check=True).stdout.strip()
        changed = subprocess.run(["git", "-C", root, "status", "--porcelain", "--", "tripgen"],
                                 capture_output=True, text=True, check=True).stdout.split("\n")
    except (OSError, subprocess.CalledProcessError):
        return "unknown (not a git checkout)"
    changed = [line[3:] for line in changed if line.strip()]
    return f"commit {commit}" + (f" + uncommitted changes in {', '.join(changed)}" if changed
                                 else "")


def environment():
    return [f"- machine: {platform.platform()}, {platform.machine()}, "
            f"{os.cpu_count()} CPUs ({platform.processor() or 'processor unknown'})",
            f"- python {platform.python_version()} ({platform.python_implementation()}), "
            f"numpy {np.__version__}, casadi {casadi.__version__}, tripgen {tripgen.__version__}",
            f"- tripgen source: {source_version()}"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=500, help="targets per row (default 500)")
    parser.add_argument("--seed", type=int, default=20240601, help="numpy seed of the targets")
    parser.add_argument("--solvers", default=",".join(SOLVERS),
                        help=f"comma-separated subset of {','.join(SOLVERS)}")
    parser.add_argument("--robots", default=",".join(ROBOTS),
                        help=f"comma-separated subset of {','.join(ROBOTS)}")
    parser.add_argument("--rows", help="comma-separated solver:kind pairs to run (e.g. "
                                       "simple:pose,ccd:position); default: every pair")
    parser.add_argument("--out", help="also write the report to this Markdown file")
    parser.add_argument("--smoke", action="store_true",
                        help="2 targets on the UR5, figures meaningless (CI)")
    args = parser.parse_args(argv)
    if args.smoke:
        args.n, args.robots = 2, "ur5"
    chosen = {tuple(r.strip().split(":", 1)) for r in args.rows.split(",")} if args.rows else None
    solvers = [s.strip() for s in args.solvers.split(",") if s.strip()]
    robots = [r.strip() for r in args.robots.split(",") if r.strip()]
    unknown = [s for s in solvers if s not in SOLVERS] + [r for r in robots if r not in ROBOTS]
    if unknown or args.n < 1:
        parser.error(f"unknown solvers/robots {unknown}" if unknown else "--n must be >= 1")

    lines = ["# tripgen Python IK benchmark", ""] + environment() + [
        f"- N = {args.n} random reachable targets per row (numpy seed {args.seed}), seed=None "
        f"(zeros clamped into the limits); success = converged AND independent FK check "
        f"< {TOL_POSITION:g} m (and < {TOL_ORIENTATION:g} rad for pose)", ""]
    print("\n".join(lines), flush=True)
    table = [HEADER]
    print(HEADER, flush=True)
    rows = []
    for robot_name in robots:
        targets = make_targets(robot_name, args.n, args.seed)
        for kind in ROBOTS[robot_name][2]:
            for solver_name in solvers:
                if chosen is not None and (solver_name, kind) not in chosen:
                    continue
                row = run_row(solver_name, robot_name, kind, targets)
                rows.append(row)
                table.append(fmt_row(row))
                print(table[-1], flush=True)
    notes = [d for d in (describe_failures(r) for r in rows) if d]
    tail = [""]
    if notes:
        tail += ["Failures:", ""] + notes + [""]
    bad = [r for r in rows if r["false_claims"] or r["limits"]]
    if bad:
        tail += ["**!!! CORRECTNESS PROBLEM: "
                 + "; ".join(f"{r['solver']} / {r['robot']} / {r['kind']}: "
                             f"{r['false_claims']} false claims, {r['limits']} limit violations"
                             for r in bad) + " !!!**", ""]
    else:
        tail += ["No false claims and no limit violations.", ""]
    print("\n".join(tail), flush=True)
    if bad:
        print("!!! FALSE CLAIMS OR LIMIT VIOLATIONS — see above !!!", file=sys.stderr)
    if args.out:
        with open(args.out, "w", encoding="utf-8") as handle:
            handle.write("\n".join(lines + table + tail))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
