"""Validation reports and progress: sample counts, the pass rule, alignment, float IK, the
minimum convergence rate, progress bars only where asked for."""
import copy
import json
import os
import re
import subprocess
import sys

import numpy as np

from tripgen.cli import main
from tripgen.codegen.api import build_spec
from tripgen.robots import EXAMPLES
from tripgen.validate import compare

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GENERATED = os.path.join(ROOT, "generated")


def run(args, **env):
    return subprocess.run([sys.executable, "-m", "tripgen", *args], capture_output=True,
                          text=True, cwd=ROOT, env={**os.environ, **env})


def test_progress_bars_show_only_where_asked(tmp_path):
    args = ["generate", "tripgen/robots/ur5.urdf", "--name", "arm", "--out", str(tmp_path / "a"),
            "--validate", "--samples", "5", "--ik-samples", "3"]
    quiet = run(args, TRIPGEN_PROGRESS="")          # stderr is a pipe: no bars
    assert quiet.returncode == 0 and quiet.stderr == "", quiet.stderr
    shown = run(args, TRIPGEN_PROGRESS="1")
    assert shown.returncode == 0
    assert "generating arm" in shown.stderr and "validating" in shown.stderr
    assert re.search(r"\d+%\|.*\| \d+/\d+ \[", shown.stderr)      # a bar: 40%|####  | 4/10 [
    assert shown.stdout.splitlines()[1:] == quiet.stdout.splitlines()[1:]   # same report


def test_sample_options_are_checked(capsys):
    for option, value in (("--samples", "0"), ("--ik-samples", "-1"), ("--min-ik-rate", "101")):
        assert main(["validate", os.path.join(GENERATED, "ur5"), option, value]) == 2
        assert option in capsys.readouterr().err


def test_table_aligns_states_its_rule_and_gives_float_ik_its_tolerance(capsys):
    code = main(["validate", os.path.join(GENERATED, "ur5_float"), "--samples", "10",
                 "--ik-samples", "10"])
    out = capsys.readouterr().out
    assert code == 0, out
    rows = [line for line in out.splitlines() if re.search(r"  (ok|FAIL)", line)]
    with open(os.path.join(GENERATED, "ur5_float", "tripgen.json")) as handle:
        table = json.load(handle)["entry_points"]
    # a row per function of the table, and the bad input's
    assert len(rows) == len(table) + 1 and len({line.index("  ok") for line in rows}) == 1
    ik = next(line for line in rows if line.startswith("ur5f_ik_tool0"))
    error, tolerance = (float(v) for v in ik.split()[2:4])
    assert tolerance == 2e-4 and 0.0 < error <= tolerance          # 10x the float tolerance
    assert "pass rule:" in out and "at least 95% of sampled targets" in out
    long = compare.Report("d", "double", [compare.Check("x" * 60, 1, 0.0, 1.0, True),
                                          compare.Check("y", 1, 0.0, 1.0, False)])
    lines = long.table().splitlines()
    assert lines[3].index("  ok") == lines[4].index("  FAIL")


class HalfConverged:
    """The generated C, with every other IK call reporting not converged."""

    def __init__(self, generated):
        self.generated, self.calls = generated, 0

    def ik(self, ee, target, seed, options=None):
        status, q, result = self.generated.ik(ee, target, seed, options)
        self.calls += 1
        return (3 if self.calls % 2 else status), q, result


def test_an_ik_row_fails_below_the_minimum_rate():
    robot = EXAMPLES["ur5"]()
    spec, _ = build_spec(robot, "ur5f", ["tool0"], "float")
    generated = HalfConverged(compare.Generated(os.path.join(GENERATED, "ur5_float"), spec))
    for rate, passes in ((0.95, False), (0.4, True)):
        report = compare.Report("ur5_float", "float", min_ik_rate=rate)
        compare._check_ik(report, generated, copy.deepcopy(robot), spec, spec.endeffectors[0],
                          np.random.default_rng(1), 10, rate, compare.silent())
        check = report.checks[0]
        assert check.passed == passes and "50.0% converged" in check.note, check.note
        assert len(check.iterations) == 10
