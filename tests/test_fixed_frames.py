"""A frame no coordinate moves (issue 27, item 4): a published UR description's leaf 'base',
fixed to base_link, gets FK and a Jacobian but no IK -- not in the table, the header (which
says why), validation, the fuzz harness, the firmware tests or the kit -- and the arm's other
end effectors keep theirs."""
import os
import re
import shutil
import sys

import numpy as np
import pytest

import tripgen
from tripgen.cli import main
from tripgen.codegen.api import build_spec
from tripgen.errors import ModelKeyError

from conftest import need_tools

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODEL = os.path.join(ROOT, "tests", "data", "arms", "ur5_base_frame.urdf")
sys.path.insert(0, os.path.join(ROOT, "firmware_tests"))
import build as firmware  # noqa: E402


@pytest.fixture(scope="module")
def project(tmp_path_factory):
    """A project (a Makefile marks it) holding the model and the folder generated from it."""
    root = tmp_path_factory.mktemp("project")
    (root / "Makefile").write_text("all:\n")
    shutil.copy(MODEL, root / "ur5_base_frame.urdf")
    assert main(["generate", str(root / "ur5_base_frame.urdf"), "--name", "ur", "--out",
                 str(root / "gen" / "ur_base")]) == 0
    return root


def kinds(spec, owner):
    return {row.kind for row in spec.entry_points if row.owner == owner}


def test_the_table_gives_a_fixed_frame_fk_and_jacobian_only():
    spec, _ = build_spec(tripgen.Robot(tripgen.from_urdf(MODEL)), "ur")
    assert kinds(spec, "base") == {"fk", "jacobian"}
    assert {"ik", "ik_step", "ik_all", "ik_nearest", "jacobian_compact"} <= kinds(spec, "tool0")
    assert {"ik", "ik_step"} <= kinds(spec, "flange")


def test_the_header_says_why_and_declares_no_ik(project):
    header = (project / "gen" / "ur_base" / "ur.h").read_text()
    assert "int ur_fk_base(" in header and "int ur_jacobian_base(" in header
    assert "ur_ik_base" not in header and "ur_ik_step_base" not in header
    assert "No IK: no coordinate moves this frame" in header
    assert "No closed-form IK: no joint moves it" not in header
    assert "int ur_ik_tool0(" in header


def test_the_loader_names_why_a_fixed_frame_has_no_ik(project):
    arm = tripgen.load(str(project / "gen" / "ur_base"), str(project / "cache"))
    assert np.allclose(arm.fk("base", np.zeros(6))[:3, :3], np.diag([-1.0, -1.0, 1.0]))
    with pytest.raises(ModelKeyError, match="'base' has no ik function: no coordinate moves it"):
        arm.ik("base", np.eye(4))
    q, reached = arm.ik_nearest("tool0", arm.fk("tool0", np.full(6, 0.3)), np.full(6, 0.25))
    assert reached


def test_info_says_a_fixed_frame_has_no_ik(capsys):
    assert main(["info", MODEL]) == 0
    line = next(line for line in capsys.readouterr().out.splitlines()
                if line.strip().startswith("base:"))
    assert "no joint moves it" in line and "no IK" in line and "numerically" not in line


def test_validation_fuzz_and_firmware_tests_pass_without_it(project, tmp_path):
    need_tools("gcc")
    assert main(["validate", str(project / "gen" / "ur_base"), "--samples", "20"]) == 0
    code, output = firmware.fuzz(str(tmp_path), calls=20000, robots={"ur_base": "ur"},
                                 generated=str(project / "gen"), harness=str(project / "gen"))
    assert code == 0, output[-3000:]
    assert "entry ur ur_fk_base" in output and "ur_ik_base" not in output
    assert re.search(r"\b0 functions uncalled", output)
    code, output = firmware.host(str(tmp_path), robots={"ur_base": "ur"},
                                 generated=str(project / "gen"))
    assert code == 0 and re.search(r"\b0 failed", output), output[-3000:]


def test_the_kit_solves_for_a_frame_a_coordinate_moves(tmp_path, capsys):
    assert main(["init", "firmware", str(tmp_path / "kit"), "--model", MODEL, "--target",
                 "host", "--endeffector", "base,tool0"]) == 0
    source = (tmp_path / "kit" / "main.c").read_text()
    assert "_ik_tool0(" in source and "_ik_base(" not in source
    capsys.readouterr()
    # a fixed frame alone: a model error (exit 3) that names it, and no folder
    assert main(["init", "firmware", str(tmp_path / "only"), "--model", MODEL, "--target",
                 "host", "--endeffector", "base"]) == 3
    err = capsys.readouterr().err
    assert "no actuated coordinate moves the end effectors ['base']" in err
    assert not (tmp_path / "only").exists()
