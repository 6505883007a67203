"""Generated C: byte-reproducible, strictly compilable, prefixed, float-clean, equal to Python."""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from tripgen import KinematicGroup, ModelError, Robot, Transformation
from tripgen.cli import main
from tripgen.codegen import write
from tripgen.codegen.api import generate
from tripgen.robots.examples import PREFIXES
from tripgen.codegen.naming import (RUNTIME_FILES, NamingError, c_comment, c_identifier,
                                    c_sources, c_string, check_prefix, runtime_file_name)
from tripgen.robots import examples, geometric_excavator, panda, ur5
from tripgen.readers.loading import load_robot
from tripgen.validate.compare import validate_directory

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GENERATED = os.path.join(ROOT, "generated")
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow",
          "-Wdouble-promotion", "-Werror"]
DOUBLE_RUNTIME = {"sin", "cos", "tan", "atan2", "sqrt", "fmin", "fmax", "floor", "fmod", "fabs",
                  "exp", "log", "pow", "acos", "asin", "atan"}


def run(command, **kwargs):
    return subprocess.run(command, check=True, capture_output=True, text=True, **kwargs)


def write_tree(files, directory):
    os.makedirs(directory, exist_ok=True)
    for name, text in files.items():
        with open(os.path.join(directory, name), "w") as handle:
            handle.write(text)
    return directory


def compile_objects(directory, prefix, out_dir):
    objects = []
    for source in c_sources(prefix):
        extra = ["-Wno-unused-parameter"] if source.endswith("_kernels.c") else []
        obj = os.path.join(out_dir, source.replace(".c", ".o"))
        run(["gcc", *STRICT, *extra, "-O2", "-c", os.path.join(directory, source), "-o", obj])
        objects.append(obj)
    return objects


def test_generated_folder_is_byte_identical_to_a_fresh_generation():
    for folder, files in examples.render_all().items():
        for name, text in files.items():
            with open(os.path.join(GENERATED, folder, name), encoding="utf-8") as handle:
                assert handle.read() == text, f"generated/{folder}/{name} is stale: make generate"


def test_two_runs_are_byte_identical_across_processes():
    script = ("import hashlib, json; from tripgen.codegen.api import generate; "
              "from tripgen.robots import panda; f = generate(panda(), 'p', real='float'); "
              "print(hashlib.sha256(json.dumps(f, sort_keys=True).encode()).hexdigest())")
    digests = {run([sys.executable, "-c", script], env={**os.environ, "PYTHONHASHSEED": seed}).stdout
               for seed in ("1", "2")}
    assert len(digests) == 1
    assert generate(panda(), "p", real="float") == generate(panda(), "p", real="float")


@pytest.mark.slow   # (every shipped example compiled: a whole corpus, as below)
@pytest.mark.parametrize("folder,prefix", [(f, n) for _, n, _, f in examples.EXAMPLES])
def test_examples_compile_strictly_and_float_has_no_double_runtime(folder, prefix, tmp_path):
    objects = compile_objects(os.path.join(GENERATED, folder), prefix, str(tmp_path))
    undefined = {line.split()[-1] for line in run(["nm", "-u", *objects]).stdout.splitlines()
                 if line.strip().startswith("U ")}
    if prefix.endswith("f"):
        assert not undefined & DOUBLE_RUNTIME, undefined & DOUBLE_RUNTIME
        assert not any(s.startswith("__aeabi_d") for s in undefined)
    symbols = [line.split()[2] for line in
               run(["nm", "-g", "--defined-only", *objects]).stdout.splitlines()
               if len(line.split()) == 3]
    if prefix.endswith("f"):
        # float kernels take a joint's sine and cosine from the runtime, one call for both
        assert f"{prefix}_rt_sincos" in symbols and not undefined & {"sin", "cos", "sincos"}
        kernels = open(os.path.join(GENERATED, folder, f"{prefix}_kernels.c")).read()
        assert f"{prefix}_rt_sincos(" in kernels
    assert symbols and all(s.startswith(prefix + "_") for s in symbols), symbols


def test_two_robots_link_into_one_binary_and_agree_with_python(tmp_path):
    main_c = tmp_path / "main.c"
    main_c.write_text("""
#include <stdio.h>
#include "ur5.h"
#include "panda.h"
int main(void) {
    ur5_real_t q[UR5_NQ] = {0.1, -0.2, 0.3, -0.4, 0.5, -0.6}, pose[16];
    panda_real_t qp[PANDA_NQ] = {0.1, -0.2, 0.3, -1.4, 0.5, 0.6, 0.7}, posep[16];
    int a = ur5_fk_tool0(q, pose), b = panda_fk_panda_hand_tcp(qp, posep);
    printf("%d %d %.17g %.17g %.17g %.17g\\n", a, b, pose[12], pose[13], posep[12], posep[14]);
    return a || b;
}
""")
    objects = compile_objects(os.path.join(GENERATED, "ur5"), "ur5", str(tmp_path)) + \
        compile_objects(os.path.join(GENERATED, "panda"), "panda", str(tmp_path))
    exe = str(tmp_path / "both")
    run(["gcc", *STRICT, "-I", os.path.join(GENERATED, "ur5"), "-I", os.path.join(GENERATED, "panda"),
         str(main_c), *objects, "-lm", "-o", exe])
    values = run([exe]).stdout.split()
    from tripgen import forward_kinematics
    arm, franka = ur5(), panda()
    arm.set_actuated_state(dict(zip(arm.actuated_names, [0.1, -0.2, 0.3, -0.4, 0.5, -0.6])))
    franka.set_actuated_state(dict(zip(franka.actuated_names, [0.1, -0.2, 0.3, -1.4, 0.5, 0.6, 0.7])))
    assert values[:2] == ["0", "0"]
    np.testing.assert_allclose([float(v) for v in values[2:]],
                               [*forward_kinematics(arm, "tool0")[:2, 3],
                                forward_kinematics(franka, "panda_hand_tcp")[0, 3],
                                forward_kinematics(franka, "panda_hand_tcp")[2, 3]], atol=1e-14)


@pytest.mark.slow
# every committed example (panda_float's code is panda's in float: its runtime and closed form are
# validated through the float fixtures of test_closed_form_c)
@pytest.mark.parametrize("folder", [f for f in PREFIXES if f != "panda_float"])
def test_validation_of_examples_passes(folder):
    # (built into the tests' shared content-keyed cache, where test_load's builds of these
    # folders are too)
    report = validate_directory(os.path.join(GENERATED, folder), samples=60, ik_samples=30)
    assert report.passed, report.table()
    assert "0 false claims" in report.table()
    # every row of the table of entry points validated, and nothing else
    with open(os.path.join(GENERATED, folder, "tripgen.json")) as handle:
        table = {row["name"] for row in json.load(handle)["entry_points"]}
    assert {c.entry for c in report.checks if c.entry} == table


# --- names -------------------------------------------------------------------------------------
def test_prefix_rules():
    for bad in ["Arm", "1arm", "my-arm", "int", "arm_", "", "a" * 33, "__x", "casadi_x"]:
        with pytest.raises(NamingError):
            check_prefix(bad)
    assert check_prefix("my_arm2") == "my_arm2"


def test_identifiers_strings_and_comments_are_safe():
    assert c_identifier("*/ x /*") == "x"
    assert c_identifier("int") == "ee_int"
    assert c_identifier("3rd Link") == "ee_3rd_link"
    assert c_identifier("Tool-0") == "tool_0"
    assert c_string('a"b\\c??=\n') == '"a\\"b\\\\c\\?\\?=\\012"'
    assert "*/" not in c_comment("evil */ comment /* here") and "/*" not in c_comment("x/*")


def evil_robot():
    j = Transformation('a"b\\c', {"rz": 0}, ["rz"], limits={"rz": (-1, 1)})
    link = Transformation("*/ x /*", {"tx": 1}, parent=j)
    k = Transformation("int", {"ry": 0, "tx": 1}, ["ry"], parent=j)
    tool = Transformation("*/ X /*", {"tx": 0.5}, parent=k)     # collides with '*/ x /*'
    return Robot([j, link, k, tool])


def test_hostile_names_generate_compilable_code(tmp_path):
    robot = evil_robot()
    files = generate(robot, "evil")
    header = files["evil.h"]
    assert "int evil_fk_x(" in header and "int evil_fk_x_2(" in header
    compile_objects(write_tree(files, str(tmp_path / "evil")), "evil", str(tmp_path))
    assert '"a\\"b\\\\c_rz"' in files["evil.c"]


def test_unknown_endeffector_and_untraceable_mappings_are_model_errors():
    with pytest.raises(ModelError, match="'hand' is not an end effector"):
        generate(ur5(), "ur5", ["hand"])
    joint = Transformation("j", {"rz": 0}, ["rz"])
    group = KinematicGroup("g", [joint, Transformation("t", {"tx": 1}, parent=joint)], {"a": 0.0},
                           lambda s, t=None: {"j": {"rz": math.atan(s["a"])}},
                           lambda s, t=None: {"a": math.tan(s["j"]["rz"])})
    with pytest.raises(ModelError, match="'g'.*cannot be evaluated on casadi symbols.*numpy"):
        generate(Robot([group]), "g")


# --- writing -------------------------------------------------------------------------------------
def test_write_only_what_changed_and_never_half_written(tmp_path, monkeypatch):
    out = str(tmp_path / "gen")
    files = generate(geometric_excavator(), "exc")
    assert write.write_files(files, out) == sorted(files)
    assert write.write_files(files, out) == []
    before = {name: open(os.path.join(out, name)).read() for name in files}
    changed = {name: text + "/* changed */\n" for name, text in files.items()}
    calls = []
    real_replace = os.replace

    def failing_replace(src, dst):
        calls.append(dst)
        if len(calls) == 3:
            raise OSError(28, "No space left on device", dst)
        return real_replace(src, dst)

    monkeypatch.setattr(write.os, "replace", failing_replace)
    with pytest.raises(write.OutputError, match="No space left"):
        write.write_files(changed, out)
    monkeypatch.setattr(write.os, "replace", real_replace)
    assert {name: open(os.path.join(out, name)).read() for name in files} == before
    assert sorted(os.listdir(out)) == sorted(files)       # no temporary left behind


def test_cli_generate_check_and_errors(tmp_path, capsys):
    out = str(tmp_path / "ur5")
    args = ["tripgen.robots:ur5", "--name", "ur5", "--out", out]
    assert main(["generate", *args]) == 0
    assert main(["check", *args]) == 0
    with open(os.path.join(out, "ur5.c"), "a") as handle:
        handle.write("\n")
    assert main(["check", *args]) == 1
    assert "ur5.c" in capsys.readouterr().out
    assert main(["generate", "tripgen.robots:ur5", "--name", "Bad-Name", "--out", out]) == 2
    afile = tmp_path / "file"
    afile.write_text("x")
    assert main(["generate", "tripgen.robots:ur5", "--name", "ur5", "--out", str(afile)]) == 2
    assert main(["generate", "tripgen.robots:ur5", "--name", "ur5", "--out", str(afile / "sub")]) == 2
    assert main(["generate", *args, "--endeffector", "nowhere"]) == 3
    err = capsys.readouterr().err
    assert "is a file" in err and "'nowhere' is not an end effector" in err
    assert "Traceback" not in err


def test_mapping_outside_its_domain_is_no_closure_not_nan():
    from tripgen.validate.compare import Generated
    from tripgen.codegen.api import build_spec
    spec, _ = build_spec(geometric_excavator(), "excavator")
    generated = Generated(os.path.join(GENERATED, "excavator"), spec)
    status, _ = generated.fk("link_2", [5.0, 1.0])      # the triangle of a_1 = 5 cannot close
    assert status == 5
    assert generated.jacobian("link_2", [5.0, 1.0])[0] == 5
    assert generated.fk("link_2", [1.0, 1.2])[0] == 0


def test_names_that_would_clash_with_the_api_are_renamed(tmp_path):
    j = Transformation("j", {"rz": 0}, ["rz"])
    tips = [Transformation(n, {"tx": 1}, parent=j) for n in ("tool0", "step_tool0", "options_default",
                                                              "***", "+++")]
    files = generate(Robot([j, *tips]), "c")
    header = files["c.h"]
    for ident in ("tool0", "ee_step_tool0", "ee_options_default", "ee", "ee_2"):
        assert f"int c_fk_{ident}(" in header
    compile_objects(write_tree(files, str(tmp_path / "c")), "c", str(tmp_path))


def test_output_does_not_depend_on_how_the_model_path_is_spelled(tmp_path, monkeypatch):
    urdf = os.path.join(ROOT, "tripgen", "robots", "ur5.urdf")
    monkeypatch.chdir(os.path.join(ROOT, "tripgen"))
    assert main(["generate", urdf, "--name", "ur5", "--out", str(tmp_path / "a")]) == 0
    assert main(["generate", os.path.join("robots", "ur5.urdf"), "--name", "ur5",
                 "--out", str(tmp_path / "a2")]) == 0
    for name in ("ur5.h", "ur5.c", "ur5_kernels.c", "ur5_kernels.h", "tripgen.json"):
        assert (tmp_path / "a" / name).read_text() == (tmp_path / "a2" / name).read_text()
    # the recorded model lies outside tmp_path's (missing) project: validate is given it
    assert validate_directory(str(tmp_path / "a"), robot=load_robot(urdf), samples=5,
                              ik_samples=3).passed


def test_regenerating_with_another_name_removes_the_old_files(tmp_path, capsys):
    out = str(tmp_path / "gen")
    assert main(["generate", "tripgen.robots:ur5", "--name", "old", "--out", out]) == 0
    assert main(["check", "tripgen.robots:ur5", "--name", "new", "--out", out]) == 1
    assert "old.c" in capsys.readouterr().out
    assert main(["generate", "tripgen.robots:ur5", "--name", "new", "--out", out]) == 0
    runtime = [runtime_file_name(name, "new") for name in RUNTIME_FILES]
    assert sorted(os.listdir(out)) == sorted(["new.c", "new.h", "new_kernels.c", "new_kernels.h",
                                              "new_rt_config.h", "tripgen.json", *runtime])
    assert "new_rt_closed.c" in runtime and "new_rt.h" in runtime


def test_more_usage_errors(tmp_path, capsys):
    out = str(tmp_path / "x")
    assert main(["generate", "tripgen.robots:ur5", "--name", "ur5", "--out", out,
                 "--endeffector", "tool0", "--endeffector", "wrist_3_link"]) == 0
    assert main(["generate", "tripgen.robots:ur5", "--name", "ur5", "--out", ""]) == 2
    assert main(["generate", "tripgen.robots:ur5", "--name", "my__arm", "--out", out]) == 2
    assert main(["validate", out, "--samples", "0"]) == 2
    afile = tmp_path / "f"
    afile.write_text("x")
    assert main(["check", "tripgen.robots:ur5", "--name", "ur5", "--out", str(afile)]) == 2
    (tmp_path / "x" / "tripgen.json").write_text("[]")
    assert main(["validate", out]) == 3
    assert "not a tripgen manifest" in capsys.readouterr().err
