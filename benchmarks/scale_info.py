"""How `tripgen info` and loading grow with the number of links (URDF chains of fixed joints and
of revolute joints), side by side in one run.

    python benchmarks/scale_info.py [--sizes 1000 2000 4000 8000 16000]
    python benchmarks/scale_info.py --smoke      # two tiny sizes, figures meaningless (CI)

Prints seconds per run and the log-log slope between the smallest and largest size (1.0 is
linear); nothing is asserted.
"""
import argparse
import contextlib
import io
import math
import os
import tempfile
import time

from tripgen.cli import main


def chain(path, links, kind):
    parts = ['<robot name="long"><link name="l0"/>']
    for i in range(1, links + 1):
        extra = '<axis xyz="0 0 1"/><limit lower="-1" upper="1"/>' if kind == "revolute" else ""
        parts.append(f'<link name="l{i}"/><joint name="j{i}" type="{kind}"><parent link="l{i - 1}"/>'
                     f'<child link="l{i}"/><origin xyz="0.01 0 0"/>{extra}</joint>')
    with open(path, "w") as handle:
        handle.write("".join(parts) + "</robot>")


def seconds(path):
    start = time.perf_counter()
    with contextlib.redirect_stdout(io.StringIO()):
        assert main(["info", path]) == 0
    return time.perf_counter() - start


def run(sizes):
    with tempfile.TemporaryDirectory() as tmp:
        print(f"{'links':>8} {'fixed s':>9} {'revolute s':>11}")
        rows = []
        for n in sizes:
            times = []
            for kind in ("fixed", "revolute"):
                path = os.path.join(tmp, f"{kind}{n}.urdf")
                chain(path, n, kind)
                times.append(seconds(path))
            rows.append((n, *times))
            print(f"{n:>8} {times[0]:>9.2f} {times[1]:>11.2f}")
        (n0, f0, r0), (n1, f1, r1) = rows[0], rows[-1]
        slope = lambda a, b: math.log(b / a) / math.log(n1 / n0)  # noqa: E731
        print(f"slope (log-log, {n0} to {n1} links): fixed {slope(f0, f1):.2f}, "
              f"revolute {slope(r0, r1):.2f}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 2000, 4000, 8000, 16000])
    parser.add_argument("--smoke", action="store_true", help="sizes 20 and 40 (CI)")
    arguments = parser.parse_args()
    run([20, 40] if arguments.smoke else arguments.sizes)
