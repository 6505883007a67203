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
                          "--smoke", "--n", "5", "--n-slow", "1", "--tools", "tripgen", "--no-plot",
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


# every script in benchmarks/ runs here in its smoke mode (tiny counts: the figures mean nothing,
# the script's whole path runs), except those that need a peer CI does not install, each named
# with what it needs
SMOKED = ("closed_form_c.py", "closed_form_edges.py", "fk_python.py", "ik_c.py", "ik_cost.py",
          "ik_python.py", "scale_c.py", "scale_info.py", "tracking_c.py")
OWN_TEST = ("peers.py", "wrappers.py")   # (the tests above)
NEEDS_PEERS = {"python_side.py": "Pinocchio and ikpy (make bench)",
               "trip_sequential.py": "TriP 1.0.4 (make bench)",
               "trip_suite.py": "a checkout of TriP 1.0.4's tests"}


def test_every_benchmark_script_is_smoked_or_named_with_what_it_needs():
    scripts = sorted(n for n in os.listdir(os.path.join(ROOT, "benchmarks")) if n.endswith(".py"))
    assert scripts == sorted(SMOKED + OWN_TEST + tuple(NEEDS_PEERS)), scripts


# what each needs besides Python (skipped without it, a failure under CI)
TOOLS = {"closed_form_c.py": ("gcc", "valgrind", "callgrind_annotate"),
         "scale_c.py": ("gcc", "valgrind", "callgrind_annotate"), "ik_c.py": ("gcc",),
         "ik_cost.py": ("gcc", "valgrind", "callgrind_annotate"),
         "tracking_c.py": ("gcc",), "closed_form_edges.py": ("gcc",)}


@pytest.mark.parametrize("script", SMOKED)
def test_smoke_mode(script):
    from conftest import need_tools
    need_tools(*TOOLS.get(script, ()))
    run = subprocess.run([sys.executable, os.path.join(ROOT, "benchmarks", script), "--smoke"],
                         capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stderr[-4000:]
    assert run.stdout.strip(), f"{script} --smoke printed nothing"
