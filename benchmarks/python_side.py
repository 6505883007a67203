"""The Python side, side by side: per call of FK and Jacobian from Python -- tripgen's Python model
(the stateful TriP path and the quick path at a given q), the generated C through tripgen.load
(single calls, a batch of 10,000 states, and the C loop itself), Pinocchio and ikpy.

    python benchmarks/python_side.py [--out benchmarks/python_side.md] [--rounds 5]
    (make bench sets up .venv-bench with the peers: pip install -e '.[bench]')

Method: every case of a robot is timed in each of ``--rounds`` interleaved rounds (timeit, the
best of 3 repeats per round), and the median over the rounds is reported, so that the machine's
noise hits every case alike; ratios are to Pinocchio's call of the same kind, in the same run.
States: 64 random states within the limits, cycled. Every tool's FK is first checked against
tripgen's Python model (to 1e-9). Nothing here is asserted by tests.
"""
import argparse
import os
import platform
import sys
import tempfile
import timeit
import warnings

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import peers  # noqa: E402  (the peers' adapters: one place for how each tool is driven)
from ik_python import source_version  # noqa: E402

import tripgen  # noqa: E402
from tripgen import forward_kinematics  # noqa: E402
from tripgen.codegen.api import generate  # noqa: E402
from tripgen.codegen.write import write_files  # noqa: E402

ROBOTS = {"ur5": ("ur5.urdf", "tool0", "base_link"), "panda": ("panda.urdf", "panda_hand_tcp",
                                                               "panda_link0")}
BATCH = 10000


def per_call(statement, number, repeat=3):
    return min(timeit.repeat(statement, number=number, repeat=repeat)) / number * 1e6


def cases(name, workdir):
    """``{case: (callable, calls per timing, states per call)}`` of one robot, after checking
    every tool's FK against the model."""
    file, ee, base = ROBOTS[name]
    path = os.path.join(os.path.dirname(tripgen.__file__), "robots", file)
    build = peers.ROBOTS[name][0]
    model, stateful = build(), build()
    names = model.actuated_names
    limits = model.actuated_limits
    rng = np.random.default_rng(7)
    states = [np.array([rng.uniform(max(limits[n][0], -2.5), min(limits[n][1], 2.5))
                        for n in names]) for _ in range(64)]
    dicts = [dict(zip(names, q)) for q in states]
    out = os.path.join(workdir, name)
    write_files(generate(model, name, [ee], "double"), out)
    compiled = tripgen.load(out, os.path.join(workdir, "cache"))
    order_c = [names.index(n) for n in compiled.actuated_names]
    states_c = [q[order_c] for q in states]
    pin = peers.PinocchioArm(path, ee, names)
    states_pin = [pin.q(q) for q in states]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ik = peers.IkpyArm(path, base, names)
    states_ikpy = [ik.full(q) for q in states]
    for i in range(5):   # agreement before timing
        reference = forward_kinematics(model, ee, states[i])
        others = {"tripgen.load": compiled.fk(ee, states_c[i]),
                  "Pinocchio": pin.fk(states_pin[i]).homogeneous,
                  "ikpy": ik.chain.forward_kinematics(states_ikpy[i])}
        for tool, pose in others.items():
            if np.max(np.abs(pose - reference)) > 1e-9:
                raise SystemExit(f"{name}: {tool}'s FK differs from tripgen's model by "
                                 f"{np.max(np.abs(pose - reference)):.3g}")
    batch = np.array([states_c[i % 64] for i in range(BATCH)])
    lib, ffi = compiled.lib, compiled.ffi
    raw_q = ffi.new(f"double[{BATCH * compiled.nq}]", list(batch.ravel()))
    raw_pose = ffi.new(f"double[{BATCH * 16}]")
    raw_status = ffi.new(f"int[{BATCH}]")
    raw = getattr(lib, f"{compiled.name}_batch_fk_{compiled.ident(ee)}")
    counter = iter(range(10 ** 12))

    def cycle(values):
        return lambda: values[next(counter) % 64]

    s_model, s_dict, s_c, s_pin, s_ikpy = (cycle(v) for v in (states, dicts, states_c,
                                                               states_pin, states_ikpy))
    return {
        ("FK", "tripgen Python, set_actuated_state + forward_kinematics"):
            (lambda: (stateful.set_actuated_state(s_dict()), forward_kinematics(stateful, ee)),
             300, 1),
        ("FK", "tripgen Python, forward_kinematics(robot, ee, q)"):
            (lambda: forward_kinematics(model, ee, s_model()), 3000, 1),
        ("FK", "tripgen C, tripgen.load fk"): (lambda: compiled.fk(ee, s_c()), 10000, 1),
        ("FK", f"tripgen C, tripgen.load fk_batch of {BATCH:,} (per state)"):
            (lambda: compiled.fk_batch(ee, batch), 5, BATCH),
        ("FK", f"tripgen C, the C loop of the batch (per state)"):
            (lambda: raw(BATCH, raw_q, raw_pose, raw_status), 5, BATCH),
        ("FK", "Pinocchio"): (lambda: pin.fk(s_pin()).homogeneous, 10000, 1),
        ("FK", "ikpy"): (lambda: ik.chain.forward_kinematics(s_ikpy()), 1000, 1),
        ("Jacobian", "tripgen Python, set_actuated_state + jacobian"):
            (lambda: (stateful.set_actuated_state(s_dict()), stateful.jacobian(ee)), 300, 1),
        ("Jacobian", "tripgen Python, jacobian(ee, q=q)"):
            (lambda: model.jacobian(ee, q=s_model()), 3000, 1),
        ("Jacobian", "tripgen C, tripgen.load jacobian"):
            (lambda: compiled.jacobian(ee, s_c()), 10000, 1),
        ("Jacobian", "Pinocchio"): (lambda: pin.jacobian(s_pin()), 10000, 1),
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(HERE, "python_side.md"))
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as workdir:
        for name in ROBOTS:
            timed = cases(name, workdir)
            samples = {key: [] for key in timed}
            for _ in range(args.rounds):
                for key, (call, number, states) in timed.items():
                    samples[key].append(per_call(call, number) / states)
            medians = {key: float(np.median(v)) for key, v in samples.items()}
            for (kind, tool), value in medians.items():
                rows.append((name, kind, tool, value, value / medians[(kind, "Pinocchio")]))
            loop = medians[("FK", "tripgen C, the C loop of the batch (per state)")]
            batch = medians[("FK", f"tripgen C, tripgen.load fk_batch of {BATCH:,} "
                                   f"(per state)")]
            rows.append((name, "FK", "fk_batch / the C loop", batch / loop, float("nan")))
    import casadi
    import cffi
    lines = ["# The Python side beside Pinocchio and ikpy", "",
             f"Generated by `python benchmarks/python_side.py` (method: its docstring). "
             f"{platform.platform()}, {os.cpu_count()} cores; Python "
             f"{platform.python_version()}, numpy {np.__version__}, casadi {casadi.__version__}, "
             f"cffi {cffi.__version__}; generated C built with -std=c99 -O2; tripgen source: "
             f"{source_version()}. "
             f"{args.rounds} interleaved rounds; µs per call (per state for batches), median.",
             "", "| robot | call | tool | µs | × Pinocchio |", "|---|---|---|---:|---:|"]
    for name, kind, tool, value, ratio in rows:
        if tool == "fk_batch / the C loop":
            lines.append(f"| {name} | {kind} | **fk_batch of {BATCH:,} / the C loop** | "
                         f"{value:.2f}× | |")
        else:
            lines.append(f"| {name} | {kind} | {tool} | {value:.3g} | {ratio:.2f} |")
    text = "\n".join(lines) + "\n"
    with open(args.out, "w", encoding="utf-8") as handle:
        handle.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
