"""Generated C: do the tracked calls give the untracked functions' answers, whatever the jump?

Run: python benchmarks/tracking_c.py [--calls 100000] [--robot leg|triped|all] [--seed 1]
     [--dir FOLDER ...] [--cost]

A tracking state (``<p>_track_t``) only accelerates: ``track_fk`` / ``track_jacobian`` at q must
give what ``fk`` / ``jacobian`` give at q (within the precision's tolerance) or a status that is not
OK, and an OK ``track_ik`` must reach its target by the untracked FK at its answer.  This script
generates the TriPed leg (double and float) and the whole TriPed (three legs, double) from this
checkout's templates into a temporary folder (or loads the generated folders given by ``--dir``),
builds them through ``tripgen.load`` (cffi) and counts, per class of motion and precision:

* ``pairs``: ``track_init`` at a random state, then one call after a jump of a random size (log-
  uniform from 1e-4 of the limits' width to all of it, random direction), then one small step;
* ``walks``: ``track_init``, then small random steps (1e-4 to 1e-2 of the width: a control loop);
* ``jumps``: a warm-up of small steps, then one jump of any size, then small steps again;
* ``ik``: a tracked state warmed up at a random state, then ``track_ik`` to the untracked FK of a
  state a jump away (seeded from the tracked state, or for a third of the calls from a state a jump
  away from it), then a ``track_fk`` at its answer.

With ``--cost``, instructions per call under valgrind's callgrind (``-O2``) of a C loop on the
same folders: ``track_fk`` and ``track_jacobian`` along a 1 kHz path (each coordinate
``0.2 sin(5 t + phase)`` about the middle of its limits: steps up to 1e-3 rad), their untracked
counterparts, and ``track_fk`` where every call is a jump between two far states.

Each tracked FK or Jacobian is compared with the untracked one at the same q (a Jacobian relative
to its largest entry, which grows without bound where the rods cannot reach further).  ``branch``
counts OK answers more than 0.1 away (another branch of the mechanism: the gimbal tipped over
moves the foot by decimetres) or OK where the untracked call fails, ``beyond`` OK answers beyond
the precision's tolerance -- the two figures that must be 0.  ``refused`` counts non-OK statuses
where the untracked call is OK (honest, but a tracked call that could not help), ``as untracked``
answers bit for bit the untracked one (the tracked call solved as the untracked one does: a jump,
or a step its prediction could not follow), ``max dev`` the largest deviation of the agreeing
answers.  Figures are printed, not asserted.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

import tripgen
from tripgen.codegen.api import generate
from tripgen.codegen.write import write_files

# (model, --name, --real): what --robot selects
ROBOTS = {"leg": [("tripgen.robots:triped_leg", "leg", "double"),
                  ("tripgen.robots:triped_leg", "legf", "float")],
          "triped": [("tripgen.robots:triped", "triped", "double")]}
ROBOTS["all"] = ROBOTS["leg"] + ROBOTS["triped"]
# agreement of a tracked pose (m) / Jacobian (relative to its largest entry) with the untracked
# one. Both are closure solutions to the closure tolerance, |g| <= 1e-12 (m^2) in double and 1e-6
# in float; the untracked one is polished to rounding, the tracked one may stop at the tolerance
# (a prediction that closes as it is), which in float moves the foot by up to ~1e-3 m where the
# rods reach their limit and the Jacobian's d vc / d q grows without bound (there by up to a few
# per cent of its largest entry). Another branch moves the foot by decimetres.
TOLERANCE = {"double": {"fk": 1e-7, "jacobian": 1e-7}, "float": {"fk": 2e-3, "jacobian": 5e-2}}
BRANCH = 0.1   # a deviation beyond this is another branch of the mechanism
IK_TOLERANCE = {"double": 1e-6, "float": 2e-3}


class Tracked:
    """One generated robot loaded, with preallocated buffers for fast calls."""

    def __init__(self, folder, cache):
        self.robot = tripgen.load(folder, cache)
        r = self.robot
        self.ffi, self.lib, self.p, self.real = r.ffi, r.lib, r.name, r.real
        self.nq = r.nq
        self.lower, self.upper = r.lower.copy(), r.upper.copy()
        self.ees = [r.ident(e) for e in r.endeffectors
                    if hasattr(self.lib, f"{self.p}_track_fk_{r.ident(e)}")
                    and hasattr(self.lib, f"{self.p}_track_ik_{r.ident(e)}")]
        ct = self.real
        self.track = self.ffi.new(f"{self.p}_track_t *")
        self.q = self.ffi.new(f"{ct}[{self.nq}]")
        self.pose = self.ffi.new(f"{ct}[16]")
        self.pose_ref = self.ffi.new(f"{ct}[16]")
        self.jac = self.ffi.new(f"{ct}[{6 * self.nq}]")
        self.jac_ref = self.ffi.new(f"{ct}[{6 * self.nq}]")
        self.target = self.ffi.new(f"{ct}[16]")
        self.q_out = self.ffi.new(f"{ct}[{self.nq}]")
        self.result = self.ffi.new(f"{self.p}_ik_result_t *")
        f = lambda kind, e: getattr(self.lib, f"{self.p}_{kind}_{e}")   # noqa: E731
        self.fn = {e: {k: f(k, e) for k in ("fk", "jacobian", "track_fk", "track_jacobian",
                                            "track_ik")} for e in self.ees}
        self.init = getattr(self.lib, f"{self.p}_track_init")

    def set_q(self, q):
        self.q[0:self.nq] = [float(v) for v in q]

    def track_init(self, q):
        self.set_q(q)
        return self.init(self.track, self.q)

    def compare(self, kind, ee, q):
        """(untracked status, tracked status, deviation) of one tracked FK or Jacobian at q."""
        self.set_q(q)
        fn = self.fn[ee]
        if kind == "fk":
            tracked = fn["track_fk"](self.track, self.q, self.pose)
            plain = fn["fk"](self.q, self.pose_ref)
            a, b, n = self.pose, self.pose_ref, 16
        else:
            tracked = fn["track_jacobian"](self.track, self.q, self.jac)
            plain = fn["jacobian"](self.q, self.jac_ref)
            a, b, n = self.jac, self.jac_ref, 6 * self.nq
        deviation = 0.0
        if tracked == 0 and plain == 0:
            # a Jacobian relative to its largest entry: near the rods' dead point d vc / d q,
            # and so the Jacobian, grows without bound
            scale = 1.0 if kind == "fk" else max(1.0, max(abs(b[i]) for i in range(n)))
            deviation = max(abs(a[i] - b[i]) for i in range(n)) / scale
        return plain, tracked, deviation


class Counts:
    """Per class of motion: calls; tracked answers on another branch (or OK where the untracked
    call fails), beyond the tolerance on the same branch, refused (not OK where the untracked
    call is OK), both failing; bit for bit the untracked answer (the tracked call solved as the
    untracked one does); the largest deviation of the agreeing answers."""

    COLUMNS = ("calls", "branch", "beyond", "refused", "both_fail", "as_untracked")

    def __init__(self):
        self.rows = {}

    def add(self, name, plain, tracked, deviation, tolerance):
        row = self.rows.setdefault(name, dict.fromkeys(self.COLUMNS, 0))
        row.setdefault("max_dev", 0.0)
        row.setdefault("devs", [])
        row["calls"] += 1
        if tracked == 0 and plain != 0:
            row["branch"] += 1
        elif tracked == 0 and not deviation <= BRANCH:
            row["branch"] += 1
        elif tracked == 0 and not deviation <= tolerance:
            row["beyond"] += 1
        elif tracked != 0 and plain == 0:
            row["refused"] += 1
        elif tracked != 0:
            row["both_fail"] += 1
        if tracked == 0 and plain == 0 and deviation <= BRANCH:
            row["devs"].append(deviation)
            row["max_dev"] = max(row["max_dev"], deviation)
            row["as_untracked"] += deviation == 0.0


def uniform(t, rng):
    return t.lower + rng.random(t.nq) * (t.upper - t.lower)


def jumped(t, rng, q, low=-4.0, high=0.0):
    """q moved in a random direction by a log-uniform fraction 10^[low, high] of the limits'
    width (per coordinate), then clipped into the limits."""
    direction = rng.normal(size=t.nq)
    direction /= np.linalg.norm(direction)
    size = 10.0 ** rng.uniform(low, high)
    return np.clip(q + size * direction * (t.upper - t.lower) * math.sqrt(t.nq), t.lower, t.upper)


def small(t, rng, q):
    return jumped(t, rng, q, -4.0, -2.0)


def reachable(t, rng):
    """A random state the untracked FK closes at."""
    while True:
        q = uniform(t, rng)
        t.set_q(q)
        if t.fn[t.ees[0]]["fk"](t.q, t.pose_ref) == 0 and all(
                t.fn[e]["fk"](t.q, t.pose_ref) == 0 for e in t.ees):
            return q


def call(t, counts, name, rng, q, tolerance):
    ee = t.ees[int(rng.integers(len(t.ees)))]
    kind = "fk" if rng.random() < 0.75 else "jacobian"
    plain, tracked, deviation = t.compare(kind, ee, q)
    counts.add(name, plain, tracked, deviation, tolerance[kind])
    counts.add(f"  of which {kind}", plain, tracked, deviation, tolerance[kind])


def run_robot(t, calls, seed):
    rng = np.random.default_rng(seed)
    tolerance = TOLERANCE[t.real]
    counts = Counts()
    # pairs: init, one jump, one small step
    for _ in range(calls * 4 // 10 // 2):
        q = reachable(t, rng)
        t.track_init(q)
        q1 = jumped(t, rng, q)
        call(t, counts, "pairs (jump)", rng, q1, tolerance)
        call(t, counts, "pairs (next small step)", rng, small(t, rng, q1), tolerance)
    # walks: init, then small steps
    steps = 200
    for _ in range(calls * 3 // 10 // steps):
        q = reachable(t, rng)
        t.track_init(q)
        for _ in range(steps):
            q = small(t, rng, q)
            call(t, counts, "walks", rng, q, tolerance)
    # jumps after a warm-up
    for _ in range(calls * 3 // 10 // 26):
        q = reachable(t, rng)
        t.track_init(q)
        for _ in range(20):
            q = small(t, rng, q)
            call(t, counts, "jumps (warm-up)", rng, q, tolerance)
        q = jumped(t, rng, q)
        call(t, counts, "jumps (jump)", rng, q, tolerance)
        for _ in range(5):
            q = small(t, rng, q)
            call(t, counts, "jumps (after)", rng, q, tolerance)
    return counts


def run_ik(t, count, seed):
    """track_ik after a warm-up: OK answers must reach the target by the untracked FK."""
    rng = np.random.default_rng(seed + 1)
    counts = {"calls": 0, "ok": 0, "false_ok": 0, "not_ok": 0, "next_fk_differs": 0}
    tolerance = IK_TOLERANCE[t.real]
    for _ in range(count):
        q = reachable(t, rng)
        t.track_init(q)
        ee = t.ees[int(rng.integers(len(t.ees)))]
        fn = t.fn[ee]
        for _ in range(5):
            q = small(t, rng, q)
            t.set_q(q)
            fn["track_fk"](t.track, t.q, t.pose)
        goal = jumped(t, rng, q)
        t.set_q(goal)
        if fn["fk"](t.q, t.target) != 0:
            continue
        # seeded from the tracked state, or (a third of the calls) from a state a jump away
        t.set_q(q if rng.random() < 2.0 / 3.0 else jumped(t, rng, q))
        status = fn["track_ik"](t.track, t.target, t.q, t.ffi.NULL, t.q_out, t.result)
        counts["calls"] += 1
        if status != 0:
            counts["not_ok"] += 1
            continue
        counts["ok"] += 1
        q_out = np.array(list(t.q_out))
        t.set_q(q_out)
        plain = fn["fk"](t.q, t.pose_ref)
        miss = math.inf if plain != 0 else max(abs(t.pose_ref[12 + i] - t.target[12 + i])
                                               for i in range(3))
        if not miss <= tolerance:
            counts["false_ok"] += 1
        plain, tracked, deviation = t.compare("fk", ee, q_out)
        if tracked == 0 and (plain != 0 or not deviation <= TOLERANCE[t.real]["fk"]):
            counts["next_fk_differs"] += 1
    return counts


COST_HARNESS = r"""
#include <math.h>
#include <stdlib.h>
#include "{p}.h"

/* argv[1]: f track_fk, j track_jacobian, F fk, J jacobian, x track_fk jumping; argv[2]: calls */
int main(int argc, char **argv)
{{
    static {p}_track_t track;
    {p}_real_t q[{P}_NQ], middle[{P}_NQ], pose[16], jac[6 * {P}_NQ];
    int i, k, n = argc > 2 ? atoi(argv[2]) : 1000, status = 0;
    char mode = argc > 1 ? argv[1][0] : 'f';
    for (i = 0; i < {P}_NQ; ++i) {{
        middle[i] = ({p}_real_t)(0.5 * ((double){p}_actuated_lower[i] +
                                         (double){p}_actuated_upper[i]));
        q[i] = middle[i];
    }}
    status |= {p}_track_init(&track, q);
    for (k = 1; k <= n; ++k) {{
        for (i = 0; i < {P}_NQ; ++i) {{
            double t = 1e-3 * (double)k, phase = (double)i;
            q[i] = ({p}_real_t)((double)middle[i] + (mode == 'x' ? ((k % 2) ? 0.35 : -0.35)
                                                    : 0.2 * sin(5.0 * t + phase)));
        }}
        switch (mode) {{
        case 'j': status |= {p}_track_jacobian_{ee}(&track, q, jac); break;
        case 'F': status |= {p}_fk_{ee}(q, pose); break;
        case 'J': status |= {p}_jacobian_{ee}(q, jac); break;
        default: status |= {p}_track_fk_{ee}(&track, q, pose); break;
        }}
    }}
    return status;
}}
"""
COST_MODES = (("f", "track_fk", "track_fk small steps"), ("j", "track_jacobian",
              "track_jacobian small steps"), ("F", "fk", "fk"), ("J", "jacobian", "jacobian"),
              ("x", "track_fk", "track_fk jumps"))


def callgrind_costs(folder, work, calls=1000):
    """{row: instructions per call} of the tracked and untracked calls (see COST_HARNESS) of
    the first end effector of a generated folder."""
    with open(os.path.join(folder, "tripgen.json"), encoding="utf-8") as handle:
        manifest = json.load(handle)
    p = manifest["name"]
    robot = tripgen.load(folder)   # (the build cache)
    ee = robot.ident(robot.endeffectors[0])
    source = os.path.join(work, f"{p}_cost.c")
    with open(source, "w", encoding="utf-8") as handle:
        handle.write(COST_HARNESS.format(p=p, P=p.upper(), ee=ee))
    exe = os.path.join(work, f"{p}_cost")
    sources = sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".c"))
    subprocess.run(["gcc", "-std=c99", "-O2", "-g", "-I", folder, source, *sources, "-lm", "-o",
                    exe], check=True)
    costs = {}
    for mode, function, row in COST_MODES:
        out = os.path.join(work, f"{p}_{mode}.callgrind")
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", exe, mode,
                        str(calls)], check=True, capture_output=True)
        text = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--threshold=100", out],
                              check=True, capture_output=True, text=True).stdout
        name = f"{p}_{function}_{ee}"
        for line in text.splitlines():
            match = re.match(r"\s*([\d,]+)\s+(?:\([^)]*\)\s+)?\S*:" + name + r"\b", line)
            if match:
                costs[row] = int(match.group(1).replace(",", "")) / calls
    return p, costs


def build(folder, model, name, real):
    from tripgen.readers.loading import load_robot
    write_files(generate(load_robot(model), name, None, real, model), folder)
    return folder


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--calls", type=int, default=100000,
                        help="tracked FK/Jacobian calls per robot (the TriPed: a tenth)")
    parser.add_argument("--ik", type=int, default=2000, help="track_ik calls per robot")
    parser.add_argument("--robot", choices=sorted(ROBOTS), default="all")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--dir", nargs="*", default=None,
                        help="generated folders to load instead of generating")
    parser.add_argument("--cost", action="store_true",
                        help="instructions per call under callgrind instead of the counts")
    parser.add_argument("--smoke", action="store_true",
                        help="the first robot, 50 calls and 5 IK calls (CI)")
    args = parser.parse_args(argv)
    if args.smoke:
        args.calls, args.ik = 50, 5
        args.robot = next(name for name in sorted(ROBOTS) if name != "all")
    with tempfile.TemporaryDirectory(prefix="tracking_c_") as work:
        cache = None   # (the build cache)
        if args.dir:
            folders = [(d, None) for d in args.dir]
        else:
            folders = [(build(os.path.join(work, name), model, name, real), model)
                       for model, name, real in ROBOTS[args.robot]]
        if args.cost:
            rows = [callgrind_costs(folder, work) for folder, _ in folders]
            print(f"\ninstructions per call (callgrind, -O2, 1000 calls)")
            print(f"  {'call':28s}" + "".join(f" {p:>10s}" for p, _ in rows))
            for _, _, row in COST_MODES:
                print(f"  {row:28s}" + "".join(f" {c.get(row, math.nan):10.0f}" for _, c in rows))
            return 0
        failures = 0
        for folder, model in folders:
            t = Tracked(folder, cache)
            calls = args.calls if t.nq <= 3 else args.calls // 10
            ik = args.ik if t.nq <= 3 else args.ik // 10
            start = time.perf_counter()
            counts = run_robot(t, calls, args.seed)
            ik_counts = run_ik(t, ik, args.seed)
            seconds = time.perf_counter() - start
            print(f"\n{t.p} ({t.real}, {t.nq} coordinates, end effectors {', '.join(t.ees)}; "
                  f"{seconds:.0f} s)")
            print(f"  {'class':26s} {'calls':>7s} {'branch':>7s} {'beyond':>7s} {'refused':>7s} "
                  f"{'both fail':>9s} {'as untracked':>12s} {'max dev':>8s} {'99.9 %':>8s}")
            total = dict.fromkeys(Counts.COLUMNS, 0)
            for name, row in sorted(counts.rows.items(), key=lambda i: i[0].startswith(" ")):
                print(f"  {name:26s} {row['calls']:7d} {row['branch']:7d} {row['beyond']:7d} "
                      f"{row['refused']:7d} {row['both_fail']:9d} {row['as_untracked']:12d} "
                      f"{row['max_dev']:8.1e} "
                      f"{np.quantile(row['devs'], 0.999) if row['devs'] else 0.0:8.1e}")
                if not name.startswith(" "):
                    for k in total:
                        total[k] += row[k]
                if name == "jumps (after)":
                    print(f"  {'all tracked FK/Jacobian':26s} {total['calls']:7d} "
                          f"{total['branch']:7d} {total['beyond']:7d} {total['refused']:7d} "
                          f"{total['both_fail']:9d} {total['as_untracked']:12d}")
            print(f"  track_ik: {ik_counts['calls']} calls, {ik_counts['ok']} OK, "
                  f"{ik_counts['false_ok']} OK whose untracked FK misses the target, "
                  f"{ik_counts['not_ok']} not OK; track_fk at the answer differs "
                  f"{ik_counts['next_fk_differs']} times")
            failures += total["branch"] + total["beyond"] + ik_counts["false_ok"] + \
                ik_counts["next_fk_differs"]
        print(f"\n{failures} tracked answers differ from the untracked functions")
    return 0


if __name__ == "__main__":
    sys.exit(main())
