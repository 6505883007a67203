"""The numeric IK's cost in instructions (issue 29, item 2): per full-pose solve from a zero seed,
per iteration, and per iteration over the Jacobian kernel, on the UR5 and the Panda in double.

Run: python benchmarks/ik_cost.py [--n 1000] [--out benchmarks/ik_cost.md]

Each arm is generated (double, its tool frame), and a C harness solves N targets (ik_c.py's
sampler: FK of uniform random states within the limits, numpy seed 29) from q = 0 with the default options. Valgrind's
callgrind counts, exactly, the instructions inside the IK call and inside the arm's Jacobian
kernel (``<p>_k_jacobian_<ee>``, the casadi function every iteration evaluates once, sine and
cosine included); the iterations are the results' own counts. Python checks every answer on a
fresh model: a success is status OK with the pose within 1e-6 m and 1e-6 rad; status OK outside
that is a false OK. The targets of issue 29 are printed beside the figures; nothing is asserted.
"""
import argparse
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np

import casadi
from tripgen import forward_kinematics
from tripgen.codegen.api import generate
from tripgen.codegen.naming import c_identifier, c_sources
from tripgen.codegen.write import write_files
from tripgen.robots import panda, ur5
from tripgen.utility import Rotation

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ik_c import sample_targets  # noqa: E402
from ik_python import source_version  # noqa: E402

# (build, prefix, end effector, solve target, per-iteration target over the Jacobian kernel)
ARMS = ((ur5, "ur5", "tool0", 60000, 2.5), (panda, "panda", "panda_hand_tcp", 120000, 2.5))

HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include "{p}.h"

/* argv: targets (16 doubles each, column-major), results out, count */
int main(int argc, char **argv) {{
    FILE *in = fopen(argv[1], "rb"), *out = fopen(argv[2], "wb");
    int n = atoi(argv[3]), k, i;
    {p}_real_t target[16], seed[{P}_NQ] = {{0}}, q[{P}_NQ];
    {p}_ik_result_t result;
    (void)argc;
    for (k = 0; k < n; ++k) {{
        double buffer[16], record[3 + {P}_NQ];
        if (fread(buffer, sizeof(double), 16, in) != 16) return 2;
        for (i = 0; i < 16; ++i) target[i] = ({p}_real_t)buffer[i];
        record[0] = {p}_ik_{ee}(target, seed, NULL, q, &result);
        record[1] = result.iterations;
        record[2] = result.restarts;
        for (i = 0; i < {P}_NQ; ++i) record[3 + i] = (double)q[i];
        fwrite(record, sizeof(double), 3 + {P}_NQ, out);
    }}
    fclose(out);
    return 0;
}}
"""


def run(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode:
        raise SystemExit(f"ik_cost: {' '.join(command[:3])} ... failed:\n{result.stderr[-3000:]}")
    return result


def inclusive(log, function):
    """Instructions inside ``function`` (callgrind_annotate's inclusive count)."""
    text = run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", log]).stdout
    for line in text.splitlines():
        match = re.match(r"\s*([\d,]+)\s+(?:\([^)]*\)\s+)?\S*:" + re.escape(function) + r"\b",
                         line)
        if match:
            return int(match.group(1).replace(",", ""))
    raise SystemExit(f"ik_cost: callgrind counted no call of {function}")


def measure(build, prefix, ee, n, workdir):
    folder = os.path.join(workdir, prefix)
    write_files(generate(build(), prefix, [ee], "double"), folder)
    ident = c_identifier(ee)
    source = os.path.join(workdir, f"{prefix}_cost.c")
    with open(source, "w", encoding="utf-8") as handle:
        handle.write(HARNESS.format(p=prefix, P=prefix.upper(), ee=ident))
    exe = os.path.join(workdir, f"{prefix}_cost")
    run(["gcc", "-std=c99", OPT[0], "-g", "-I", folder, source,
         *[os.path.join(folder, f) for f in c_sources(prefix)], "-lm", "-o", exe])
    targets = [np.asarray(t, dtype=float)
               for t in sample_targets(build, ee, n, np.random.default_rng(29))]
    data, results = os.path.join(workdir, f"{prefix}.bin"), os.path.join(workdir, f"{prefix}.out")
    np.array([t.ravel(order="F") for t in targets]).tofile(data)
    log = os.path.join(workdir, f"{prefix}.callgrind")
    run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={log}", exe, data, results,
         str(n)])
    solve = inclusive(log, f"{prefix}_ik_{ident}") / n
    kernel_total = inclusive(log, f"{prefix}_k_jacobian_{ident}")
    robot = build()
    names = robot.actuated_names
    records = np.fromfile(results).reshape(n, 3 + len(names))
    iterations = records[:, 1].sum()
    # every kernel call is one iteration's or an attempt's first evaluation (an open chain's
    # attempt always starts)
    kernel_calls = iterations + n + records[:, 2].sum()
    ok = false_ok = 0
    for target, record in zip(targets, records):
        check = build()
        check.set_actuated_state(dict(zip(names, record[3:])))
        pose = np.array(forward_kinematics(check, ee), dtype=float)
        reached = (np.linalg.norm(pose[:3, 3] - target[:3, 3]) < 1e-6 and np.linalg.norm(
            Rotation.from_matrix(target[:3, :3] @ pose[:3, :3].T).as_rotvec()) < 1e-6)
        if record[0] == 0:
            ok += reached
            false_ok += not reached
    per_iteration = solve * n / iterations
    kernel = kernel_total / kernel_calls
    return {"arm": prefix, "n": n, "solve": solve, "iterations": iterations / n,
            "restarts": records[:, 2].mean(),
            "per iteration": per_iteration, "kernel": kernel, "ratio": per_iteration / kernel,
            "ok": 100.0 * ok / n, "false ok": false_ok}


# the harness's optimisation level; the smoke run builds at -O0 (its figures mean nothing)
OPT = ["-O2"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=1000)
    parser.add_argument("--out", help="also write the table to this Markdown file")
    parser.add_argument("--smoke", action="store_true", help="5 targets, built at -O0 (CI)")
    args = parser.parse_args(argv)
    if args.smoke:
        args.n, OPT[0] = 5, "-O0"
    for tool in ("gcc", "valgrind", "callgrind_annotate"):
        if shutil.which(tool) is None:
            raise SystemExit(f"ik_cost.py needs {tool}")
    with tempfile.TemporaryDirectory(prefix="tripgen_ik_cost_") as workdir:
        rows = [(measure(build, prefix, ee, args.n, workdir), solve_target, ratio_target)
                for build, prefix, ee, solve_target, ratio_target in ARMS]
    lines = [f"machine: {platform.platform()}, {os.cpu_count()} cpus; gcc {OPT[0]}, double; "
             f"python {platform.python_version()}, casadi {casadi.__version__}; tripgen source: "
             f"{source_version()}", "",
             "| arm | targets | success % | false OK | iterations per solve | restarts per solve | "
             "instructions per "
             "solve | target | instructions per iteration | Jacobian kernel | iteration / "
             "kernel | target |", "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r, solve_target, ratio_target in rows:
        lines.append(f"| {r['arm']} | {r['n']} | {r['ok']:.1f} | {r['false ok']} | "
                     f"{r['iterations']:.2f} | {r['restarts']:.3f} | {r['solve']:,.0f} | "
                     f"{solve_target:,} | "
                     f"{r['per iteration']:,.0f} | {r['kernel']:,.0f} | {r['ratio']:.2f}× | "
                     f"{ratio_target}× |")
    lines += ["", "Full pose from q = 0, default options. The Jacobian kernel's count is per "
              "call (sine and cosine included); an iteration is one trial step and the kernel "
              "call at its state. Instructions per iteration include the restarts' first "
              "evaluations."]
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        with open(args.out, "w", encoding="utf-8") as handle:
            handle.write("# The numeric IK's cost in instructions\n\n"
                         f"Generated by `python benchmarks/ik_cost.py --n {args.n}` (method: its "
                         "docstring).\n\n" + text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
