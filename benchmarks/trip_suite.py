"""TriP's own test suite run against tripgen.trip, with only its import lines rewritten.

    python benchmarks/trip_suite.py --trip PATH/TO/trip_kinematics [--against trip]

PATH is a checkout of github.com/TriPed-Robot/trip_kinematics at tag 1.0.4 (its tests are not in
the PyPI package).  The script copies its ``tests/`` folder to a temporary directory, rewrites
``trip_kinematics`` to ``tripgen.trip`` and ``trip_robots`` to ``tripgen.trip.robots`` on import
lines only, runs pytest there (TriP's tests open ``tests/...`` relative to the working
directory) and prints the outcome of every test and the count.  ``--against trip`` runs the
unmodified copy on TriP itself (needs ``pip install trip-kinematics``), for the comparison.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

IMPORT = re.compile(r"^(\s*)(from|import)\s+(trip_kinematics|trip_robots)\b", re.M)


def rewrite(text):
    """The import lines of TriP's tests pointed at tripgen.trip; nothing else changes."""
    def replace(match):
        module = "tripgen.trip" if match.group(3) == "trip_kinematics" else "tripgen.trip.robots"
        return f"{match.group(1)}{match.group(2)} {module}"
    text = IMPORT.sub(replace, text)
    # `import tripgen.trip as trip` needs the alias TriP's `import trip_kinematics as trip` had
    return text


def prepare(trip, work, against):
    shutil.copytree(os.path.join(trip, "tests"), os.path.join(work, "tests"))
    if against == "tripgen":
        for folder, _, files in os.walk(os.path.join(work, "tests")):
            for name in files:
                if name.endswith(".py"):
                    path = os.path.join(folder, name)
                    with open(path, encoding="utf-8") as handle:
                        text = handle.read()
                    with open(path, "w", encoding="utf-8") as handle:
                        handle.write(rewrite(text))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trip", required=True, help="a checkout of trip_kinematics 1.0.4")
    parser.add_argument("--against", choices=["tripgen", "trip"], default="tripgen")
    args = parser.parse_args()
    if not os.path.isdir(os.path.join(args.trip, "tests")):
        parser.error(f"{args.trip}: no tests/ folder (a checkout of trip_kinematics 1.0.4?)")
    with tempfile.TemporaryDirectory() as work:
        prepare(args.trip, work, args.against)
        result = subprocess.run([sys.executable, "-m", "pytest", "-q", "-rA", "-p", "no:cacheprovider",
                                 "tests/test_kinematics.py", "tests/test_open_chains.py",
                                 "tests/test_urdf_parser.py", "tests/test_utility.py"],
                                cwd=work, capture_output=True, text=True)
    lines = [line for line in result.stdout.splitlines()
             if line.startswith(("PASSED", "FAILED", "ERROR")) or " passed" in line
             or " failed" in line]
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
