"""What a newcomer hits in the first hour (issue 27): --endeffector never swallows the model,
argparse names only what is missing, tripgen info flags a reference state outside the limits,
the kit's regenerate line names only the end effectors the user named."""
import json
import os

import pytest

from tripgen.cli import main

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
UR5 = os.path.join(ROOT, "tripgen", "robots", "ur5.urdf")


def test_endeffector_takes_one_word_and_never_the_model(tmp_path, capsys):
    out = tmp_path / "x"
    assert main(["generate", "--endeffector", "tool0", UR5, "--name", "x", "--out",
                 str(out)]) == 0
    assert json.loads((out / "tripgen.json").read_text())["endeffectors"] == ["tool0"]
    both = tmp_path / "both"
    assert main(["generate", UR5, "--endeffector", "tool0,wrist_3_link", "--name", "x",
                 "--out", str(both)]) == 0
    assert json.loads((both / "tripgen.json").read_text())["endeffectors"] == \
        ["tool0", "wrist_3_link"]
    capsys.readouterr()
    with pytest.raises(SystemExit) as info:
        main(["generate", UR5, "--endeffector", "tool0,", "--name", "x", "--out", str(both)])
    assert info.value.code == 2
    assert "holds an empty end-effector name" in capsys.readouterr().err


def test_a_missing_model_is_named_alone(capsys):
    with pytest.raises(SystemExit) as info:
        main(["generate", "--name", "x", "--out", "somewhere"])
    assert info.value.code == 2
    err = capsys.readouterr().err
    assert "the following arguments are required: model" in err and "NAME:=VALUE" not in \
        err.splitlines()[-1]


def test_several_words_after_endeffector_say_how_to_name_several(tmp_path, capsys):
    with pytest.raises(SystemExit) as info:
        main(["generate", UR5, "--endeffector", "tool0", "wrist_3_link", "--name", "x",
              "--out", str(tmp_path / "x")])
    assert info.value.code == 2
    assert "--endeffector a,b" in capsys.readouterr().err


OUTSIDE = """<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/><link name="tip"/>
  <joint name="j2" type="revolute"><parent link="base"/><child link="tip"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0.820305" upper="5.46288" effort="1" velocity="1"/></joint>
</robot>
"""


def test_info_flags_a_reference_state_outside_the_limits(tmp_path, capsys):
    model = tmp_path / "arm.urdf"
    model.write_text(OUTSIDE)
    assert main(["info", str(model)]) == 0
    out = capsys.readouterr().out
    assert "OUTSIDE its limits" in out and "j2 = 0.820305" in out
    assert "pose of tip at the nearest state inside" in out
    # the pose printed is the one at the lower limit: its rotation's cos(0.820305)
    assert "0.681998 -0.731354" in out


def test_the_kits_regenerate_line_names_only_the_end_effectors_named(tmp_path):
    assert main(["init", "firmware", str(tmp_path / "all"), "--model", "tripgen.robots:ur5",
                 "--target", "host"]) == 0
    line = next(line for line in (tmp_path / "all" / "README.md").read_text().splitlines()
                if line.startswith("tripgen generate"))
    assert "--endeffector" not in line
    assert main(["init", "firmware", str(tmp_path / "one"), "--model", "tripgen.robots:ur5",
                 "--target", "host", "--endeffector", "tool0"]) == 0
    line = next(line for line in (tmp_path / "one" / "README.md").read_text().splitlines()
                if line.startswith("tripgen generate"))
    assert line.endswith("--endeffector tool0")


def test_the_readme_says_what_ik_nearest_returns_and_it_does():
    import numpy as np
    import tripgen
    readme = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    assert "`ik_nearest(ee, target, q_near)` returns a pair `(q, reached)`" in readme
    arm = tripgen.load(os.path.join(ROOT, "generated", "ur5"))
    q, reached = arm.ik_nearest("tool0", arm.fk("tool0", np.full(6, 0.4)), np.full(6, 0.3))
    assert reached is True and q.shape == (6,)
    far = np.eye(4)
    far[:3, 3] = 10.0
    q, reached = arm.ik_nearest("tool0", far, np.zeros(6))
    assert reached is False


@pytest.mark.slow
def test_the_budget_gives_a_distribution_and_the_numeric_iks_worst_case(tmp_path):
    """`tripgen budget --target m4f` on the UR5: median, p99 and maximum over seeded states for
    FK, Jacobian, numeric IK and ik_all, the numeric IK's worst-case bound from the limits in
    force, and a footer that says what the counts are."""
    import subprocess
    import sys
    from conftest import need_tools
    need_tools("arm-none-eabi-gcc", "qemu-system-arm")
    from tripgen.constants import IK_DEFAULTS
    rows_json = tmp_path / "rows.json"
    result = subprocess.run([sys.executable, "-m", "tripgen", "budget",
                             os.path.join(ROOT, "generated", "ur5_float"), "--target", "m4f",
                             "--json", str(rows_json)], capture_output=True, text=True,
                            timeout=600)
    assert result.returncode == 0, result.stderr
    header = result.stdout.splitlines()[0].split()
    assert ["median", "p99", "max", "bound"] == header[header.index("median"):][:4]
    rows = {r["function"]: r for r in json.loads(rows_json.read_text())}
    for name in ("fk_tool0", "jacobian_tool0", "ik_tool0", "ik_all_tool0"):
        row = rows[f"ur5f_{name}"]
        assert row["samples"] >= 90 and 0 < row["median"] <= row["p99"] <= row["max"], row
    ik, step = rows["ur5f_ik_tool0"], rows["ur5f_ik_step_tool0"]
    defaults = IK_DEFAULTS["float"]
    largest = lambda row: max(row["instructions"], row["max"])  # noqa: E731
    # an open chain: no closure halvings
    assert ik["bound"] == (1 + defaults["max_restarts"]) * (defaults["max_iterations"] + 1) * \
        largest(step)
    assert ik["max"] < ik["bound"] and rows["ur5f_fk_tool0"]["bound"] is None
    footer = result.stdout.strip().splitlines()[-1]
    assert "qemu -icount" in footer and "SysTick ticks of 40 (m4f)" in footer and \
        "p99" in footer and "worst-case bound" in footer


def test_a_script_beside_a_clone_named_tripgen_imports_the_package(tmp_path):
    """`git clone …/tripgen` makes a folder named tripgen; a script beside it must still get the
    installed package (make venv puts its editable finder first), not the clone's folder
    as a namespace package without load."""
    import subprocess
    import sys
    clone = tmp_path / "tripgen"
    (clone / "tripgen").mkdir(parents=True)
    (clone / "README.md").write_text("a clone\n")
    (clone / "pyproject.toml").write_text("[project]\nname = 'tripgen'\n")
    (tmp_path / "script.py").write_text("import tripgen\nprint(callable(tripgen.load))\n")
    result = subprocess.run([sys.executable, "script.py"], cwd=tmp_path, capture_output=True,
                            text=True)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "True"
