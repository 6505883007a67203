"""How well TriP 1.0.4's own sequential closed-chain IK lands on its TriPed leg's targets.

TriP's ``solve_actuated`` solves the *virtual* (open) chain for the target and then maps the
virtual state to the actuated one with the group's mapping; on the TriPed leg that mapping is a
least-squares IPOPT fit of the swing angles to the gimbal, so the actuated state it returns need
not put the foot on the target.  This script measures by how much: it samples N actuated states
(``swing_left, swing_right`` in [-0.35, 0.35], a box about the zero state where the rods always
close; ``extend_joint_ry`` in [-0.2, 1.2]; fixed numpy seed), takes TriP's own forward kinematics of ``A_LL_Joint_FCS`` as the targets, calls
``solve_actuated(target)`` of TriP's SimpleInvKinSolver (and CCDSolver on the first ``--n-ccd``
targets: it takes up to seconds per solve) from its default initial state, sets the returned
actuated state on the leg, recomputes TriP's forward kinematics and reports the miss distance.

It must run where TriP is installed, NOT in tripgen's venv (tripgen is not needed).  From the
repository root:

    python3 -m venv .venv-trip
    .venv-trip/bin/pip install --no-deps trip-kinematics==1.0.4
    .venv-trip/bin/pip install importlib_metadata defusedxml 'casadi>=3.8.2,<3.9' numpy
    .venv-trip/bin/python benchmarks/trip_sequential.py                 # N = 500, 20 for CCD
    .venv-trip/bin/python benchmarks/trip_sequential.py --n 500 --n-ccd 20 --out trip.md

An exception raised by TriP for a target counts as a failure (and is counted).  IPOPT's banner and
TriP's own prints go to stdout from C and Python; they are captured at the file-descriptor level
around every TriP call and only counted, so the report stays clean.  Times are
``time.perf_counter`` around ``solve_actuated`` only.
"""
import argparse
import contextlib
import ctypes
import os
import platform
import sys
import tempfile
import time

import numpy as np

RANGES = {"swing_left": (-0.35, 0.35), "swing_right": (-0.35, 0.35),
          "extend_joint_ry": (-0.2, 1.2)}
ENDEFFECTOR = "A_LL_Joint_FCS"

_LIBC = ctypes.CDLL(None)
CAPTURED = []   # everything TriP / IPOPT printed


@contextlib.contextmanager
def quiet():
    """Send fd 1 (C and Python stdout) to a temporary file for the duration; keep its text."""
    sys.stdout.flush()
    _LIBC.fflush(None)
    saved = os.dup(1)
    with tempfile.TemporaryFile(mode="w+b") as sink:
        os.dup2(sink.fileno(), 1)
        try:
            yield
        finally:
            sys.stdout.flush()
            _LIBC.fflush(None)
            os.dup2(saved, 1)
            os.close(saved)
            sink.seek(0)
            CAPTURED.append(sink.read().decode("utf-8", "replace"))


with quiet():   # trip_kinematics prints at import, the leg's mapping starts IPOPT (banner)
    import casadi
    from trip_kinematics.Robot import forward_kinematics
    from trip_kinematics.Solver import CCDSolver, SimpleInvKinSolver
    from trip_robots.triped_leg import triped_leg


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ik_python import source_version  # noqa: E402


def foot(state):
    """TriP's foot position for an actuated state (TriP's FK returns an object array)."""
    with quiet():
        triped_leg.set_actuated_state(dict(state))
        pose = forward_kinematics(triped_leg, ENDEFFECTOR)
    return np.array(pose, dtype=float)[:3, 3]


def outside(state):
    return any(not (RANGES[k][0] <= float(v) <= RANGES[k][1]) for k, v in state.items()
               if k in RANGES)


def run(name, solver, states, targets):
    misses, times, errors, messages, limits = [], [], 0, [], 0
    for state, target in zip(states, targets):
        try:
            with quiet():
                t0 = time.perf_counter()
                actuated = solver.solve_actuated(target)
                times.append(time.perf_counter() - t0)
            actuated = {k: float(np.asarray(v, dtype=float).ravel()[0]) for k, v in
                        actuated.items()}
            limits += outside(actuated)
            miss = float(np.linalg.norm(foot(actuated) - target))
            misses.append(miss if np.isfinite(miss) else np.inf)
        except Exception as exc:   # noqa: BLE001 -- TriP failing on a target is a failure
            errors += 1
            misses.append(np.inf)
            if len(messages) < 3:
                messages.append(f"{type(exc).__name__}: {exc}"[:200])
    return {"name": name, "n": len(states), "misses": np.array(misses), "times": np.array(times),
            "errors": errors, "messages": messages, "limits": limits,
            "same_sign": np.array([s["swing_left"] * s["swing_right"] > 0 for s in states])}


def row(r):
    m, t, n = r["misses"], r["times"] * 1e3, r["n"]
    stat = (lambda f, a: f"{f(a):.3g}" if a.size else "n/a")   # noqa: E731
    return (f"| {r['name']} | {n} | {100.0 * np.mean(m < 1e-6):.1f} | "
            f"{100.0 * np.mean(m < 1e-3):.1f} | {stat(np.median, m)} | "
            f"{stat(lambda a: np.percentile(a, 95), m)} | {stat(np.max, m)} | "
            f"{stat(np.median, t)} | {stat(lambda a: np.percentile(a, 95), t)} | "
            f"{r['errors']} | {r['limits']} |")


HEADER = ("| TriP 1.0.4 solver | N | success % (< 1e-6 m) | success % (< 1e-3 m) | median miss m | "
          "p95 miss m | max miss m | median ms | p95 ms | exceptions | outside limits |\n"
          "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=500, help="targets for SimpleInvKinSolver")
    parser.add_argument("--n-ccd", type=int, default=20,
                        help="targets for CCDSolver (the first of the same targets; 0 skips)")
    parser.add_argument("--seed", type=int, default=20240601, help="numpy seed of the states")
    parser.add_argument("--out", help="also write the report to this Markdown file")
    args = parser.parse_args(argv)
    if args.n < 1 or args.n_ccd < 0:
        parser.error("--n must be >= 1 and --n-ccd >= 0")

    rng = np.random.default_rng(args.seed)
    count = max(args.n, args.n_ccd)
    states = [{k: float(rng.uniform(lo, hi)) for k, (lo, hi) in RANGES.items()}
              for _ in range(count)]
    targets = [foot(s) for s in states]

    with quiet():
        simple = SimpleInvKinSolver(triped_leg, ENDEFFECTOR)
        ccd = CCDSolver(triped_leg, ENDEFFECTOR)
    start = time.perf_counter()
    results = [run("SimpleInvKinSolver", simple, states[:args.n], targets[:args.n])]
    if args.n_ccd:
        results.append(run("CCDSolver", ccd, states[:args.n_ccd], targets[:args.n_ccd]))
    wall = time.perf_counter() - start

    noise = "".join(CAPTURED)
    try:
        from importlib.metadata import version
        trip_version = version("trip-kinematics")
    except Exception:   # noqa: BLE001
        trip_version = "unknown"
    lines = ["# TriP sequential closed-chain IK on the TriPed leg", "",
             f"- machine: {platform.platform()}, {platform.machine()}, {os.cpu_count()} CPUs",
             f"- python {platform.python_version()}, numpy {np.__version__}, casadi "
             f"{casadi.__version__}, trip-kinematics {trip_version}",
             f"- tripgen source: {source_version()}",
             f"- targets: TriP's FK of '{ENDEFFECTOR}' at uniform random actuated states "
             f"(numpy seed {args.seed}); solve_actuated(target) from TriP's default initial "
             f"state; miss = |FK(returned actuated state) - target|", "", HEADER]
    lines += [row(r) for r in results]
    lines.append("")
    for r in results:
        m, same = r["misses"], r["same_sign"]
        lines.append(f"- {r['name']}: median miss {np.median(m[same]) if same.any() else float('nan'):.3g} m "
                     f"over the {int(same.sum())} targets whose swings have the same sign, "
                     f"{np.median(m[~same]) if (~same).any() else float('nan'):.3g} m over the "
                     f"{int((~same).sum())} with opposite signs")
        if r["messages"]:
            lines.append(f"- {r['name']} exceptions, e.g.: {r['messages']}")
    lines += [f"- solving wall time {wall:.1f} s; captured TriP/IPOPT stdout: "
              f"{noise.count('This program contains Ipopt')} IPOPT banner(s), "
              f"{noise.count('do not match')} TriP 'Calculated state values do not match' "
              f"warning(s), {len(noise.splitlines())} lines in all", ""]
    print("\n".join(lines))
    if args.out:
        with open(args.out, "w", encoding="utf-8") as handle:
            handle.write("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
