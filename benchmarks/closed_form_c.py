"""Closed-form IK in the generated C (<p>_ik_all_<ee>) beside the numeric IK (<p>_ik_<ee>), side by
side in one C program per arm, on the shipped UR5, two 6R arms shaped like published ones, two
7R arms with one joint given (the shipped Panda; an iiwa-shaped arm) and a SCARA.

Run: python benchmarks/closed_form_c.py [--n 10000] [--dense 1000] [--out benchmarks/closed_form_c.md]

Per arm, N random reachable targets (FK of uniform random states within the limits, capped at
±π; fixed seed); a 7R arm's given joint at the target's state. Checked through tripgen.load (the
generated C from Python):
- solved: at least one solution, and the state the target came from among them (up to turns);
- every solution's FK (the generated FK) against the target: position and rotation-matrix error;
- completeness: for --dense targets, a dense numeric search (the generated numeric IK from 32
  random seeds each, no restarts, to 1e-12 m and rad) -- every solution it converges to must be
  in the set (within 1e-6 rad). A 7R arm
  draws these targets with its given joint at HELD and searches with the generated IK of the model
  whose limits for that joint are closed there (it then holds the joint).
Timed in a C loop (CLOCK_MONOTONIC around each call, gcc -O2): every solution per call, and the
numeric IK from the zero seed (options NULL: full pose; on a 7R arm all seven joints free),
alternating call by call so that the machine's noise hits both alike, in 5 passes over the
targets, with a block of 10 reference solves (the shipped UR5's numeric IK) timed call after call
as benchmarks/ik_c.md times them before every 100 targets; the table's times are of the pass
in which the reference ran fastest (on a shared machine the least disturbed one, judged by
neither of the two compared), and the all-solutions median is also given at the speed at which
ik_c.md measured the reference. Instructions per call
counted by valgrind's callgrind (exact, repeatable) on the first 1,000 targets. Figures are
printed, not asserted.
"""
import argparse
import math
import os
import platform
import re
import subprocess
import sys
import tempfile

import numpy as np

import casadi
import tripgen
from tripgen.codegen.api import generate
from tripgen.codegen.naming import c_sources
from tripgen.codegen.write import write_files
from tripgen.robots import ur5

HERE = os.path.dirname(os.path.abspath(__file__))
ARMS_DIR = os.path.join(os.path.dirname(HERE), "tests", "data", "arms")
PANDA = os.path.join(os.path.dirname(HERE), "tripgen", "robots", "panda.urdf")
IIWA = os.path.join(ARMS_DIR, "iiwa14.urdf")
ARMS = [("ur5", lambda: ur5(), "tool0"),
        ("kr6_r900", lambda: tripgen.Robot(tripgen.from_urdf(os.path.join(ARMS_DIR, "kr6_r900.urdf"))),
         "tool0"),
        ("wall_cobot", lambda: tripgen.Robot(tripgen.from_urdf(os.path.join(ARMS_DIR,
                                                                             "wall_cobot.urdf"))),
         "tcp"),
        # 7R arms with one joint given (the generator's choice: the Panda's joint 7, the iiwa's
        # A3), each target's at the state it came from
        ("panda", lambda: tripgen.Robot(tripgen.from_urdf(PANDA)), "panda_hand_tcp"),
        ("iiwa14", lambda: tripgen.Robot(tripgen.from_urdf(IIWA)), "iiwa_link_ee"),
        # a SCARA (its numeric IK, options NULL, solves the position only: four joints)
        ("scara_ls6", lambda: tripgen.Robot(tripgen.from_urdf(os.path.join(ARMS_DIR,
                                                                            "scara_ls6.urdf"))),
         "tcp")]
HELD = 0.7   # rad: a 7R arm's given joint in the dense search (its limits closed there)
COUNTED = 1000   # targets under callgrind
PASSES = 5       # timed passes over the targets
CHUNK = 100      # targets between blocks of reference solves ...
REFERENCE_CALLS = 10   # ... of this many solves

HARNESS = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "arm.h"
#include "ref.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* kept out of line: callgrind counts the instructions inside each */
__attribute__((noinline)) void run_all(const double *targets, const double *given, int n,
                                       double (*out)[ARM_NQ])
{
    int k, count;
    for (k = 0; k < n; ++k) {
        (void)given;
        (void)CALL_ALL(targets + 16 * k, given[k], out, &count);
    }
}

__attribute__((noinline)) void run_numeric(const double *targets, int n, double *q)
{
    static const double seed[ARM_NQ] = {0};
    int k;
    for (k = 0; k < n; ++k) {
        (void)arm_ik_EE(targets + 16 * k, seed, NULL, q, NULL);
    }
}

#define CHUNK @CHUNK@           /* pairs between blocks of reference solves */
#define REFERENCE_CALLS @CALLS@   /* reference solves per block */

/* the reference: the shipped UR5's numeric IK, the solve benchmarks/ik_c.md times */
__attribute__((noinline)) void run_reference(const double *target)
{
    static const double seed[REF_NQ] = {0};
    double q[REF_NQ];
    (void)ref_ik_tool0(target, seed, NULL, q, NULL);
}

int main(int argc, char **argv)
{
    FILE *in = fopen(argv[1], "rb"), *out = fopen(argv[2], "wb"), *in_ref = fopen(argv[5], "rb");
    int n = atoi(argv[3]), counted = argc > 7, passes = atoi(argv[4]), n_ref = atoi(argv[6]), k;
    int pass;
    double *targets = malloc(sizeof(double) * 17 * (size_t)n), solutions[ARM_IK_ALL_MAX][ARM_NQ];
    double *given = targets + 16 * (size_t)n, q[ARM_NQ], times[2], t0;
    double *reference = malloc(sizeof(double) * 16 * (size_t)n_ref);
    if (in == NULL || out == NULL || in_ref == NULL || targets == NULL || reference == NULL ||
        fread(targets, sizeof(double), 17 * (size_t)n, in) != 17 * (size_t)n ||
        fread(reference, sizeof(double), 16 * (size_t)n_ref, in_ref) != 16 * (size_t)n_ref) {
        return 2;
    }
    if (counted) {
        run_all(targets, given, n, solutions);
        run_numeric(targets, n, q);
        return 0;
    }
    for (pass = 0; pass < passes; ++pass) {
        for (k = 0; k < n; ++k) {
            if ((k % CHUNK) == 0) {
                /* the reference as ik_c.md times it, call after call, before every CHUNK pairs */
                int j;
                for (j = 0; j < REFERENCE_CALLS; ++j) {
                    t0 = now();
                    run_reference(reference + 16 * (((k / CHUNK) * REFERENCE_CALLS + j) % n_ref));
                    times[0] = now() - t0;
                    fwrite(times, sizeof(double), 1, out);
                }
            }
            t0 = now();
            run_all(targets + 16 * k, given + k, 1, solutions);
            times[0] = now() - t0;
            t0 = now();
            run_numeric(targets + 16 * k, 1, q);
            times[1] = now() - t0;
            fwrite(times, sizeof(double), 2, out);
        }
    }
    fclose(out);
    return 0;
}
"""


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ik_python import source_version  # noqa: E402


def sample_targets(arm, ee, n, rng):
    lower, upper = np.maximum(arm.lower, -math.pi), np.minimum(arm.upper, math.pi)
    states = rng.uniform(lower, upper, size=(n, arm.nq))
    return states, np.array([arm.fk(ee, q) for q in states])


def wrapped(a, b):
    d = np.asarray(a) - np.asarray(b)
    return np.max(np.abs(np.arctan2(np.sin(d), np.cos(d))), axis=-1)


def held_arm(model, joint, value, workdir, ee):
    """The generated C of the model with ``joint``'s limits closed at ``value``: its numeric IK
    holds that joint (the dense search of a 7R arm with the joint given)."""
    text = open(model).read()
    start = text.index(f'<joint name="{joint}"')
    end = text.index("</joint>", start)
    block = re.sub(r'(lower|upper)="[^"]*"', rf'\1="{value!r}"', text[start:end])
    os.makedirs(workdir, exist_ok=True)
    path = os.path.join(workdir, "held.urdf")
    with open(path, "w") as f:
        f.write(text[:start] + block + text[end:])
    folder = os.path.join(workdir, "held")
    write_files(generate(tripgen.Robot(tripgen.from_urdf(path)), "arm", [ee], "double"), folder)
    return tripgen.load(folder)   # (the build cache: one compile per folder ever)


def check(arm, ee, states, targets, dense, rng, held=None, search=None):
    """Solved, solution count, worst FK errors over the targets; branches the dense search finds
    that the set lacks over the first ``dense`` (a 7R arm: ``held`` is its given joint's position
    and ``search`` the arm holding it at HELD, whose targets are drawn anew with it there)."""
    solved = missing = counts = 0
    worst_position = worst_rotation = 0.0
    for k, (q, target) in enumerate(zip(states, targets)):
        given = None if held is None else q[held]
        solutions = arm.ik_all(ee, target, given=given)
        counts += len(solutions)
        if len(solutions) and wrapped(solutions, q).min() < 1e-6:
            solved += 1
        for s in solutions:
            pose = arm.fk(ee, s)
            worst_position = max(worst_position, float(np.abs(pose[:3, 3] - target[:3, 3]).max()))
            worst_rotation = max(worst_rotation, float(np.abs(pose[:3, :3] -
                                                              target[:3, :3]).max()))
        if k < dense:
            numeric = arm
            if held is not None:
                q = rng.uniform(np.maximum(arm.lower, -math.pi), np.minimum(arm.upper, math.pi))
                q[held] = HELD
                target = arm.fk(ee, q)
                solutions = arm.ik_all(ee, target, given=HELD)
                numeric = search
            seeds = rng.uniform(np.maximum(numeric.lower, -7), np.minimum(numeric.upper, 7),
                                size=(32, arm.nq))
            for seed in seeds:
                # (to 1e-12: near a singularity a solve to the default 1e-9 lies up to 1e-5 rad
                # from the exact solution, too far to tell it from another branch)
                found = numeric.ik(ee, target, seed=seed, max_restarts=0, weights=[1.0] * 6,
                                   tolerance_position=1e-12, tolerance_orientation=1e-12)
                if found.converged and (not len(solutions) or
                                        wrapped(solutions, found.vector).min() > 1e-6):
                    missing += 1
    return solved, counts, worst_position, worst_rotation, missing


# the harness's optimisation level; the smoke run builds at -O0 (its figures mean nothing)
OPT = ["-O2"]


def timed(folder, targets, given, reference, workdir):
    """Per-call times (µs) of the pass the reference ran fastest in: all solutions and the numeric
    IK (n x 2), the reference's calls; instructions per call of the first two."""
    files = [os.path.join(folder, f) for f in c_sources("arm")]
    files += [os.path.join(reference, f) for f in c_sources("ref")]
    harness = os.path.join(workdir, "harness.c")
    ee = re.search(r"int arm_ik_all_((?!given_)\w+)\(",
                   open(os.path.join(folder, "arm.h")).read()).group(1)
    call = (f"#define CALL_ALL(t, g, out, count) arm_ik_all_{ee}(t, out, ARM_IK_ALL_MAX, count)"
            if given is None else
            f"#define CALL_ALL(t, g, out, count) arm_ik_all_given_{ee}(t, g, out, ARM_IK_ALL_MAX, "
            f"count)")
    with open(harness, "w") as f:
        f.write(HARNESS.replace("_EE", "_" + ee).replace("@CHUNK@", str(CHUNK))
                .replace("@CALLS@", str(REFERENCE_CALLS))
                .replace('#include "arm.h"\n', '#include "arm.h"\n' + call + "\n"))
    exe = os.path.join(workdir, "harness")
    subprocess.run(["gcc", "-std=c99", OPT[0], "-I", folder, "-I", reference, harness, *files, "-lm",
                    "-o", exe], check=True)
    data, times_file = os.path.join(workdir, "targets.bin"), os.path.join(workdir, "times.bin")
    np.concatenate([np.ascontiguousarray(targets.transpose(0, 2, 1)).reshape(-1),
                    np.zeros(len(targets)) if given is None else given]).astype(np.float64).tofile(data)
    reference_data = os.path.join(reference, "targets.bin")
    n_reference = os.path.getsize(reference_data) // (16 * 8)
    subprocess.run([exe, data, times_file, str(len(targets)), str(PASSES), reference_data,
                    str(n_reference)], check=True)
    # per pass and chunk of CHUNK targets: the reference's times, then the chunk's pairs; the
    # pass in which the reference ran fastest (the machine least disturbed by its other load,
    # judged by neither of the two compared)
    chunks = -(-len(targets) // CHUNK)
    flat = np.fromfile(times_file) * 1e6
    reference_times, pairs = [], []
    at = 0
    for _ in range(PASSES):
        reference_pass, pairs_pass = [], []
        for c in range(chunks):
            size = min(CHUNK, len(targets) - CHUNK * c)
            reference_pass.append(flat[at:at + REFERENCE_CALLS])
            pairs_pass.append(flat[at + REFERENCE_CALLS:at + REFERENCE_CALLS + 2 * size])
            at += REFERENCE_CALLS + 2 * size
        reference_times.append(np.concatenate(reference_pass))
        pairs.append(np.concatenate(pairs_pass).reshape(-1, 2))
    best = int(np.argmin([np.median(r) for r in reference_times]))
    times = pairs[best]
    counts = {}
    for function in ("run_all", "run_numeric"):
        log = os.path.join(workdir, f"{function}.out")
        subprocess.run(["valgrind", "--tool=callgrind", f"--toggle-collect={function}",
                        f"--callgrind-out-file={log}", exe, data, times_file,
                        str(min(COUNTED, len(targets))), "1", reference_data, str(n_reference),
                        "count"], check=True,
                       capture_output=True)
        summary = next(line for line in open(log) if line.startswith("summary:"))
        counts[function] = int(summary.split()[1]) / min(COUNTED, len(targets))
    return times, reference_times[best], counts


def reference_speed():
    """The UR5's numeric-IK median in benchmarks/ik_c.md (double, pose), µs."""
    text = open(os.path.join(HERE, "ik_c.md"), encoding="utf-8").read()
    match = re.search(r"^\| ur5 \| pose \| double \|(?:[^|]*\|){4} ([\d.]+) \|", text, re.M)
    if match is None:
        raise SystemExit("closed_form_c: benchmarks/ik_c.md has no row 'ur5 | pose | double'")
    return float(match.group(1))


def reference_folder(workdir):
    """The shipped UR5 generated as 'ref', with 1,000 random targets (targets.bin)."""
    folder = os.path.join(workdir, "ref")
    write_files(generate(ur5(), "ref", ["tool0"], "double"), folder)
    arm = tripgen.load(folder)   # (the build cache: one compile per folder ever)
    _, targets = sample_targets(arm, "tool0", 1000, np.random.default_rng(7))
    np.ascontiguousarray(targets.transpose(0, 2, 1)).astype(np.float64).tofile(
        os.path.join(folder, "targets.bin"))
    return folder


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10000)
    parser.add_argument("--dense", type=int, default=1000)
    parser.add_argument("--out", help="write the table (markdown) here too")
    parser.add_argument("--smoke", action="store_true",
                        help="the first arm, 20 targets, 2 dense searches, built at -O0 (CI)")
    args = parser.parse_args()
    arms = ARMS[:1] if args.smoke else ARMS
    if args.smoke:
        args.n, args.dense = 20, 2
        OPT[0] = "-O0"
    rows = []
    speed = reference_speed()
    with tempfile.TemporaryDirectory() as workdir:
        reference = reference_folder(workdir)
        for name, build, ee in arms:
            robot = build()
            folder = os.path.join(workdir, name)
            write_files(generate(robot, "arm", [ee], "double"), folder)
            arm = tripgen.load(folder)   # (the build cache: one compile per folder ever)
            rng = np.random.default_rng(16)
            states, targets = sample_targets(arm, ee, args.n, rng)
            held = arm.closed_form_given(ee)
            search = None if held is None else held_arm(
                PANDA if name == "panda" else IIWA, robot.actuated_names[held], HELD,
                os.path.join(workdir, name + "_held"), ee)
            solved, counts, position, rotation, missing = check(
                arm, ee, states, targets, min(args.dense, args.n), rng, held, search)
            times, reference_times, instructions = timed(folder, targets,
                                        None if held is None else states[:, held], reference,
                                        os.path.join(workdir, name))
            if held is not None:
                ee = f"{ee} ({robot.actuated_names[held]} given)"
            median_all, median_numeric = np.median(times, axis=0)
            median_reference = float(np.median(reference_times))
            rows.append((name, ee, args.n, 100.0 * solved / args.n, counts / args.n, position,
                         rotation, min(args.dense, args.n), missing, median_all,
                         float(np.percentile(times[:, 0], 95)), median_numeric,
                         float(np.percentile(times[:, 1], 95)), median_numeric / median_all,
                         median_reference, median_all * speed / median_reference,
                         instructions["run_all"], instructions["run_numeric"]))
            print(f"{name}: done", file=sys.stderr)
    header = (f"machine: {platform.platform()}, {os.cpu_count()} cpus; gcc {OPT[0]}, double; python "
              f"{platform.python_version()}, casadi {casadi.__version__}; tripgen source: "
              f"{source_version()}\n\n"
              "| arm | ee | targets | solved % | solutions per target | max FK error m | "
              "max FK error (rotation) | dense-search targets | missed branches | all solutions "
              "median µs | p95 µs | numeric IK median µs | p95 µs | numeric / closed form | "
              "reference median µs | all solutions at ik_c.md's speed, µs | "
              "instructions, all solutions | instructions, numeric IK |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    lines = [f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.2f} | {r[4]:.2f} | {r[5]:.1e} | {r[6]:.1e} | "
             f"{r[7]} | {r[8]} | {r[9]:.2f} | {r[10]:.2f} | {r[11]:.2f} | {r[12]:.2f} | "
             f"{r[13]:.1f}× | {r[14]:.2f} | {r[15]:.2f} | {r[16]:,.0f} | {r[17]:,.0f} |"
             for r in rows]
    notes = (f"\nThe reference is the shipped UR5's numeric IK (zero seed, full pose), 10 solves "
             f"timed call after call before every 100 targets; benchmarks/ik_c.md measured its "
             f"median at {speed} µs. "
             f"'At ik_c.md's speed' is the all-solutions median times {speed} µs over the "
             f"reference median of the same pass: the machine's speed taken out.\n")
    text = header + "\n".join(lines) + "\n" + notes
    print(text)
    if args.out:
        with open(args.out, "w") as f:
            f.write("# Closed-form IK beside the numeric IK, generated C on the host\n\n"
                    f"Generated by `python benchmarks/closed_form_c.py --n {args.n} --dense "
                    f"{args.dense}` (method: its docstring).\n\n" + text)


if __name__ == "__main__":
    main()
