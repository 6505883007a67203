"""Smoke test of the peer benchmark: ``benchmarks/peers.py`` runs with tripgen's own tools only
(no peer package needed) on a handful of targets and writes its Markdown tables.

No figure is asserted: the numbers are for RESULTS.md (``make bench``), not for tests.
"""
import os
import shutil
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def test_peers_smoke_tripgen_only(tmp_path):
    if shutil.which("gcc") is None:
        message = "missing gcc: apt-get install gcc"
        if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
            pytest.fail(message)
        pytest.skip(message)
    out = tmp_path / "RESULTS.md"
    run = subprocess.run([sys.executable, os.path.join(ROOT, "benchmarks", "peers.py"),
                          "--smoke", "--n", "5", "--tools", "tripgen", "--no-plot",
                          "--out", str(out)],
                         cwd=str(tmp_path), capture_output=True, text=True, timeout=1200)
    assert run.returncode == 0, run.stderr[-4000:]
    text = out.read_text(encoding="utf-8")
    for heading in ("## Machine", "## 1. FK and Jacobian", "## 2. Inverse kinematics",
                    "## 3. Generation", "## Where tripgen is not ahead"):
        assert heading in text, heading
    for robot in ("ur5", "panda", "triped_leg"):
        assert f"| {robot} | tripgen C (C loop) |" in text
        assert f"| {robot} | position | tripgen C (C loop) | 5 |" in text
    assert "| ur5 | pose | tripgen Newton (Python) | 5 |" in text
    assert "| triped | `tripgen.robots:triped` |" in text
    assert not (tmp_path / "ik_times.png").exists()


def test_wrappers_smoke_checks_every_call_against_its_raw_c_call():
    # benchmarks/wrappers.py first checks that each tripgen.load call returns what its raw cffi
    # call writes (an assert), then times them: the smoke run does both with tiny counts
    run = subprocess.run([sys.executable, os.path.join(ROOT, "benchmarks", "wrappers.py"),
                          "--smoke"], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-4000:]
    for robot in ("ur5", "panda"):
        for call in ("fk", "jacobian", "ik", "ik_all", "ik_nearest"):
            assert f"| {robot} | {call} |" in run.stdout, (robot, call)
