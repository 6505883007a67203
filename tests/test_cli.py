"""The command line: info output, exit codes and one-line errors."""
import os
import subprocess
import sys

import pytest

from tripgen.cli import main
from tripgen.robots import urdf_path


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_info_on_module_attribute(capsys):
    code, out, err = run(capsys, "info", "tripgen.robots:triped_leg")
    assert code == 0 and err == ""
    assert "swing_left" in out and "limits [-1.1, 0.3]" in out
    assert "end effectors (leaf frames): A_LL_Joint_FCS" in out
    assert " 0.443146" in out and "-0.028251" in out


def test_info_on_urdf_and_python_file(capsys, tmp_path):
    code, out, _ = run(capsys, "info", str(urdf_path("ur5")))
    assert code == 0 and "shoulder_pan_joint" in out and "tool0" in out
    model = tmp_path / "my_robot.py"
    model.write_text("from tripgen import Robot, Transformation\n"
                     "j = Transformation('j', {'rz': 0}, ['rz'])\n"
                     "ROBOT = Robot([j, Transformation('tip', {'tx': 2}, parent=j)])\n")
    code, out, _ = run(capsys, "info", f"{model}:ROBOT")
    assert code == 0 and "j_rz" in out and "limits [-inf, inf]" in out


@pytest.mark.parametrize("spec,message", [
    ("missing.urdf", "no such URDF file"),
    ("tripgen.robots:nothing", "has no attribute 'nothing'"),
    ("no_such_package.mod:robot", "cannot import 'no_such_package'"),
    ("tripgen.robots:EXAMPLES", "is a dict, not a Robot"),
    ("just_a_name", "expected a .urdf or .dh.json file"),
])
def test_model_errors_exit_3_with_one_line(capsys, spec, message):
    code, out, err = run(capsys, "info", spec)
    assert code == 3 and out == ""
    assert message in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_broken_model_file_is_a_model_error(capsys, tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot><link name='a'/><joint name='j' type='planar'/></robot>")
    code, _, err = run(capsys, "info", str(bad))
    assert code == 3 and "bad.urdf:1: <joint name='j'>: type 'planar' is not supported" in err
    script = tmp_path / "boom.py"
    script.write_text("raise RuntimeError('oops')\n")
    code, _, err = run(capsys, "info", f"{script}:robot")
    assert code == 3 and "RuntimeError: oops" in err


def test_usage_errors_exit_2(capsys):
    with pytest.raises(SystemExit) as info:
        main(["frobnicate"])
    assert info.value.code == 2
    with pytest.raises(SystemExit) as info:
        main([])
    assert info.value.code == 2


def test_python_dash_m_is_the_same_program():
    result = subprocess.run([sys.executable, "-m", "tripgen", "info", "tripgen.robots:geometric_excavator"],
                            capture_output=True, text=True, check=False)
    assert result.returncode == 0, result.stderr
    assert "a_1" in result.stdout and "link_2" in result.stdout


def test_glue_deps_lists_every_file_that_shapes_the_output(capsys):
    """A build regenerates when any of them changes: the Python, the templates and the C
    runtime copied into every folder."""
    assert main(["glue", "deps"]) == 0
    listed = {os.path.relpath(p, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
              for p in capsys.readouterr().out.split()}
    for path in ("tripgen/codegen/api.py", "templates/c/PREFIX.c.j2",
                 "templates/runtime/tgrt_ik.c", "templates/runtime/tgrt.h"):
        assert path in listed, path
