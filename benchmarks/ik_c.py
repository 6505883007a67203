"""Generated C: IK success rate and time per solve, timed in a C loop; FK and Jacobian time.

Run: python benchmarks/ik_c.py [--n 1000] [--out benchmarks/ik_c.md]

For each robot and precision, N random reachable targets (FK of uniform random states inside the
limits, fixed seed) are solved from one fixed seed configuration (all zeros) with the default
options (options NULL): full pose for the 6- and 7-DOF arms, position only for the TriPed leg and
the excavators, whose feet have fewer than 6 coordinates.  The C program times every call with CLOCK_MONOTONIC;
Python then checks each answer with its own model: a solve counts as a success only if its status
is OK and the pose really is within 1e-6 m / 1e-6 rad (double; float: within the float defaults).
Figures are printed, not asserted.
"""
import argparse
import math
import os
import platform
import subprocess
import sys
import tempfile

import numpy as np

import casadi
from tripgen import forward_kinematics
from tripgen.codegen.api import generate
from tripgen.codegen.write import write_files
from tripgen.codegen.naming import c_identifier, c_sources
from tripgen.errors import ClosureError
from tripgen.robots import closure_excavator, geometric_excavator, panda, triped_leg, ur5
from tripgen.utility import Rotation

# the C harnesses' head: the robot's header and a monotonic clock (peers.py's harness too)
CLOCK = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "{p}.h"

static double now(void) {{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}}
"""

HARNESS = CLOCK + r"""

int main(int argc, char **argv) {{
    FILE *in = fopen(argv[1], "rb"), *out = fopen(argv[2], "wb");
    int n = atoi(argv[3]), k, i, status;
    {p}_real_t target[16], seed[{P}_NQ] = {{0}}, q[{P}_NQ], pose[16], jac[6 * {P}_NQ];
    {p}_ik_result_t result;
    double t0, t1, fk_time, jac_time;
    (void)argc;
    for (k = 0; k < n; ++k) {{
        double buffer[16];
        if (fread(buffer, sizeof(double), 16, in) != 16) return 2;
        for (i = 0; i < 16; ++i) target[i] = ({p}_real_t)buffer[i];
        t0 = now();
        status = {p}_ik_{ee}(target, seed, NULL, q, &result);
        t1 = now();
        {{
            double record[3 + {P}_NQ];
            record[0] = status; record[1] = t1 - t0; record[2] = result.iterations;
            for (i = 0; i < {P}_NQ; ++i) record[3 + i] = (double)q[i];
            fwrite(record, sizeof(double), 3 + {P}_NQ, out);
        }}
    }}
    {{
        /* states near the last solution: reachable, so closed chains time a real solve */
        {p}_real_t q0 = q[0];
        t0 = now();
        for (k = 0; k < 100000; ++k) {{ q[0] = q0 + ({p}_real_t)(k % 7) * ({p}_real_t)1e-3; {p}_fk_{ee}(q, pose); }}
        fk_time = (now() - t0) / 100000;
        t0 = now();
        for (k = 0; k < 100000; ++k) {{ q[0] = q0 + ({p}_real_t)(k % 7) * ({p}_real_t)1e-3; {p}_jacobian_{ee}(q, jac); }}
        jac_time = (now() - t0) / 100000;
    }}
    fwrite(&fk_time, sizeof(double), 1, out);
    fwrite(&jac_time, sizeof(double), 1, out);
    fclose(out);
    return pose[0] > 1e30 || jac[0] > 1e30;
}}
"""

CASES = [(ur5, "ur5", "tool0", True), (panda, "panda", "panda_hand_tcp", True),
         (triped_leg, "leg", "A_LL_Joint_FCS", False), (geometric_excavator, "exc", "link_2", False),
         (closure_excavator, "excc", "link_2", False)]


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ik_python import source_version  # noqa: E402


def sample_targets(build, ee, n, rng):
    """FK of n uniform states within the limits; a state a closed chain cannot take (the
    TriPed's limits hold some its rods cannot reach) is drawn again."""
    names = build().actuated_names
    targets, draws = [], 0
    while len(targets) < n:
        draws += 1
        if draws > 100 * n:
            raise SystemExit(f"ik_c: fewer than {n} of {draws} states of {ee}'s robot can be "
                             f"taken")
        robot = build()     # a fresh model: closure solves start where the C's do
        state = {}
        for name in names:
            lo, hi = robot.actuated_limits[name]
            state[name] = rng.uniform(max(lo, -math.pi), min(hi, math.pi)) \
                if math.isinf(lo) or math.isinf(hi) else rng.uniform(lo, hi)
        try:
            robot.set_actuated_state(state)
        except ClosureError:
            continue
        targets.append(forward_kinematics(robot, ee))
    return targets


# the harness's optimisation level; the smoke run builds at -O0 (its figures mean nothing)
OPT = ["-O2"]


def run_case(build, prefix, ee, full, real, n, workdir):
    name = prefix + ("f" if real == "float" else "")
    out = os.path.join(workdir, name)
    write_files(generate(build(), name, [ee], real), out)
    harness = os.path.join(workdir, f"{name}_bench.c")
    with open(harness, "w") as handle:
        handle.write(HARNESS.format(p=name, P=name.upper(), ee=c_identifier(ee)))
    exe = os.path.join(workdir, f"{name}_bench")
    subprocess.run(["gcc", "-std=c99", OPT[0], "-I", out, harness,
                    *[os.path.join(out, f) for f in c_sources(name)], "-lm", "-o", exe],
                   check=True)
    rng = np.random.default_rng(2026)
    targets = sample_targets(build, ee, n, rng)
    target_file = os.path.join(workdir, f"{name}_targets.bin")
    np.array([t.ravel(order="F") for t in targets]).tofile(target_file)
    result_file = os.path.join(workdir, f"{name}_results.bin")
    subprocess.run([exe, target_file, result_file, str(n)], check=True)
    robot = build()
    nq = len(robot.actuated_names)
    raw = np.fromfile(result_file)
    records = raw[:-2].reshape(n, 3 + nq)
    fk_time, jac_time = raw[-2:]
    limits = np.array([robot.actuated_limits[k] for k in robot.actuated_names])
    tol = 1e-6 if real == "double" else 1e-4
    success = false_claims = outside = 0
    for target, record in zip(targets, records):
        q = record[3:]
        # (a fresh model for each check, as for each target: a closed chain's closure solve
        # starts where the C's does, not on the branch the previous answer left it on)
        check = build()
        try:
            check.set_actuated_state(dict(zip(check.actuated_names, q)))
            pose = forward_kinematics(check, ee)
        except ClosureError:    # (an answer the model cannot take: not reached)
            pose = np.full((4, 4), np.nan)
        p_err = np.linalg.norm(pose[:3, 3] - target[:3, 3])
        o_err = np.linalg.norm(Rotation.from_matrix(target[:3, :3] @ pose[:3, :3].T).as_rotvec())
        reached = p_err < tol and (o_err < tol or not full)
        slack = 1e-6 if real == "float" else 0.0
        if np.any(q < limits[:, 0] - slack) or np.any(q > limits[:, 1] + slack):
            outside += 1
        if record[0] == 0:
            success += reached
            false_claims += not reached
    times = records[:, 1] * 1e6
    return {"robot": prefix, "real": real, "kind": "pose" if full else "position", "n": n, "success": 100.0 * success / n,
            "false": false_claims, "outside": outside, "median": float(np.median(times)),
            "p95": float(np.percentile(times, 95)), "max": float(np.max(times)),
            "iterations": float(np.median(records[:, 2])), "fk": fk_time * 1e9,
            "jacobian": jac_time * 1e9}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--n", type=int, default=1000)
    parser.add_argument("--out", help="also write the table to this Markdown file")
    parser.add_argument("--smoke", action="store_true",
                        help="the UR5 and the TriPed leg (a closed chain) in double, 3 targets, "
                             "built at -O0 (CI)")
    args = parser.parse_args()
    cases, reals = ([CASES[0], CASES[2]], ("double",)) if args.smoke else \
        (CASES, ("double", "float"))
    if args.smoke:
        args.n = 3
        OPT[0] = "-O0"
    lines = [f"machine: {platform.platform()}, {os.cpu_count()} cpus; gcc {OPT[0]}; "
             f"python {platform.python_version()}, casadi {casadi.__version__}; tripgen "
             f"source: {source_version()}", "",
             "| robot | target | real | targets | success % | false OK | outside limits | "
             "median µs | p95 µs | max µs | median iterations | FK ns | Jacobian ns |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as workdir:
        for build, prefix, ee, full in cases:
            for real in reals:
                r = run_case(build, prefix, ee, full, real, args.n, workdir)
                lines.append(f"| {r['robot']} | {r['kind']} | {r['real']} | {r['n']} | "
                             f"{r['success']:.1f} | "
                             f"{r['false']} | {r['outside']} | {r['median']:.1f} | "
                             f"{r['p95']:.1f} | {r['max']:.0f} | {r['iterations']:.0f} | "
                             f"{r['fk']:.0f} | {r['jacobian']:.0f} |")
                print(lines[-1], file=sys.stderr)
    text = "\n".join(lines)
    print(text)
    if args.out:
        with open(args.out, "w") as handle:
            handle.write(text + "\n")


if __name__ == "__main__":
    main()
