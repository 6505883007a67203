"""tripgen init firmware: the CMake project it writes builds with strict warnings in C99 and the
compiler's default (GNU) dialect and its image runs -- under qemu for the Cortex-M targets -- and
exits 0 after FK and IK of the robot, for a model that tripgen does not ship."""
import json
import os
import re
import shutil
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TRIPGEN = os.path.join(os.path.dirname(sys.executable), "tripgen")
CELL_ARM = os.path.join(ROOT, "tests", "corpus", "cell_arm.urdf")   # not in the wheel
TOOLS = {"cmake": "cmake", "arm-none-eabi-gcc": "gcc-arm-none-eabi libnewlib-arm-none-eabi",
         "qemu-system-arm": "qemu-system-arm"}


def require(*tools):
    missing = [t for t in tools if shutil.which(t) is None]
    if missing:
        pytest.fail(f"missing {missing}: apt-get install {' '.join(TOOLS[t] for t in missing)}")


def init(tmp_path, *arguments):
    folder = tmp_path / "firmware"
    result = subprocess.run([TRIPGEN, "init", "firmware", str(folder), *arguments],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return folder


def build_and_run(folder, build, *options):
    configure = subprocess.run(["cmake", "-S", str(folder), "-B", str(build), *options],
                               capture_output=True, text=True)
    assert configure.returncode == 0, configure.stdout + configure.stderr
    run = subprocess.run(["cmake", "--build", str(build), "--target", "run"],
                         capture_output=True, text=True, timeout=300)
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    assert "warning" not in output.lower(), output
    return output


@pytest.mark.parametrize("target, model, name, real", [
    ("m4f", CELL_ARM, "cell_arm", "float"),
    ("m7", "tripgen.robots:triped_leg", "triped_leg", "double"),
    # ARMv6-M code: cross-compiled for the M0+, run on qemu's micro:bit (a Cortex-M0)
    ("m0plus", CELL_ARM, "cell_arm", "float"),
    ("host", "tripgen.robots:triped_leg", "triped_leg", "double"),
])
def test_the_project_builds_in_both_dialects_and_its_image_runs(tmp_path, target, model, name,
                                                                real):
    require("cmake", *(["arm-none-eabi-gcc", "qemu-system-arm"] if target != "host" else []))
    folder = init(tmp_path, "--model", model, "--target", target)
    assert (folder / "kinematics" / f"{name}.h").is_file()
    assert f"--real {real}" in (folder / "README.md").read_text()
    for dialect, options in (("c99", ["-DCMAKE_C_STANDARD=99", "-DCMAKE_C_EXTENSIONS=OFF"]),
                             ("default", [])):
        output = build_and_run(folder, tmp_path / f"build-{dialect}", *options)
        assert "ik " in output and "status 0" in output and "misses the target by" in output
    if target != "host":
        elf = tmp_path / "build-c99" / "firmware.elf"
        header = subprocess.run(["arm-none-eabi-readelf", "-h", "-A", str(elf)],
                                capture_output=True, text=True).stdout
        assert "ARM" in header
        if target == "m0plus":
            assert "v6S-M" in header or "v6-M" in header, header   # Tag_CPU_arch: no FPU code


@pytest.mark.parametrize("model, given", [("tripgen.robots:ur5", False),
                                          ("tripgen.robots:panda", True)])
def test_the_kits_main_runs_the_closed_form_where_the_arm_has_one(tmp_path, model, given):
    require("cmake")
    folder = init(tmp_path, "--model", model, "--target", "host")
    text = (folder / "main.c").read_text()
    assert ("_ik_all_given_" in text) == given
    output = build_and_run(folder, tmp_path / "build")
    ee = "panda_hand_tcp" if given else "tool0"
    for line in (f"ik {ee}: status 0", f"ik_all {ee}: status 0", f"ik_nearest {ee}: status 0",
                 "fk of the nearest solution misses the target by"):
        assert line in output, output


def test_an_image_that_fails_exits_non_zero_under_qemu(tmp_path):
    require("cmake", "arm-none-eabi-gcc", "qemu-system-arm")
    folder = init(tmp_path, "--model", CELL_ARM, "--target", "m4f")
    main = folder / "main.c"
    # an IK target out of reach: the image must report it through qemu's exit status
    main.write_text(main.read_text().replace(
        "status = cell_arm_fk_tool0(reference_state, target);",
        "status = cell_arm_fk_tool0(reference_state, target);\n    target[12] += 100.0f;"))
    subprocess.run(["cmake", "-S", str(folder), "-B", str(tmp_path / "build")], check=True,
                   capture_output=True)
    run = subprocess.run(["cmake", "--build", str(tmp_path / "build"), "--target", "run"],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode != 0 and "ik tool0: status 3" in run.stdout + run.stderr


def test_init_again_with_force_replaces_the_kinematics_and_keeps_flags(tmp_path):
    require("cmake", "arm-none-eabi-gcc")
    work = tmp_path / "work"
    work.mkdir()
    shutil.copy(CELL_ARM, work / "my--arm.urdf")
    # a relative model: the README's commands name it from inside the project
    result = subprocess.run([TRIPGEN, "init", "firmware", "fw", "--model", "my--arm.urdf"],
                            cwd=work, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    folder = work / "fw"
    assert (folder / "kinematics" / "my_arm.h").is_file()        # the prefix from the file name
    readme = (folder / "README.md").read_text()
    assert "tripgen generate ../my--arm.urdf --name my_arm --out kinematics" in readme
    result = subprocess.run([TRIPGEN, "init", "firmware", "fw", "--model", "my--arm.urdf",
                             "--name", "arm", "--force"], cwd=work, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    left = sorted(p.name for p in (folder / "kinematics").iterdir())
    assert not [name for name in left if name.startswith("my_arm")], left
    # the user's own flags do not replace the CPU's (and -Wpedantic passes: no object pointer
    # becomes a function pointer in the vector table)
    configure = subprocess.run(["cmake", "-S", str(folder), "-B", str(tmp_path / "b"),
                                "-DCMAKE_C_FLAGS=-Wpedantic"],
                               capture_output=True, text=True)
    assert configure.returncode == 0, configure.stderr
    built = subprocess.run(["cmake", "--build", str(tmp_path / "b")], capture_output=True,
                           text=True, timeout=300)
    assert built.returncode == 0, built.stdout + built.stderr
    # a prefix made from a file name that cannot be one: says so, and which option helps
    shutil.copy(CELL_ARM, work / "math.urdf")
    result = subprocess.run([TRIPGEN, "init", "firmware", "m", "--model", "math.urdf"],
                            cwd=work, capture_output=True, text=True)
    assert result.returncode == 2 and "made from the model's name" in result.stderr
    assert "--name" in result.stderr and not (work / "m").exists()


def test_init_refuses_a_folder_that_is_not_empty_and_names_bad_arguments(tmp_path):
    (tmp_path / "firmware").mkdir()
    (tmp_path / "firmware" / "notes.txt").write_text("mine")
    result = subprocess.run([TRIPGEN, "init", "firmware", str(tmp_path / "firmware"), "--model",
                             CELL_ARM], capture_output=True, text=True)
    assert result.returncode == 2 and "not empty; pass --force" in result.stderr
    assert (tmp_path / "firmware" / "notes.txt").read_text() == "mine"
    result = subprocess.run([TRIPGEN, "init", "firmware", str(tmp_path / "other"), "--model",
                             CELL_ARM, "--target", "m3"], capture_output=True, text=True)
    assert result.returncode == 2 and "m3" in result.stderr
    result = subprocess.run([TRIPGEN, "init", "firmware", str(tmp_path / "other"), "--model",
                             str(tmp_path / "missing.urdf")], capture_output=True, text=True)
    assert result.returncode == 3 and "missing.urdf" in result.stderr
    assert not (tmp_path / "other").exists()


def test_budget_of_a_users_own_robot(tmp_path):
    require("arm-none-eabi-gcc", "qemu-system-arm")
    out = tmp_path / "cell"
    subprocess.run([TRIPGEN, "generate", CELL_ARM, "--name", "cell", "--out", str(out),
                    "--real", "float", "--endeffector", "tool0"], check=True,
                   capture_output=True)
    markdown, rows_json = tmp_path / "budget.md", tmp_path / "budget.json"
    # outside any project, the manifest's model path is not followed: --model names it
    refused = subprocess.run([TRIPGEN, "budget", str(out), "--target", "m0plus"],
                             capture_output=True, text=True)
    assert refused.returncode == 3 and "give the model with --model" in refused.stderr
    # another robot's model (a link 1 mm longer) is no budget of this one: the folder is stale
    other = tmp_path / "other.urdf"
    text = open(CELL_ARM).read()
    other.write_text(re.sub(r'xyz="([-\d.]+) ', lambda m: f'xyz="{float(m[1]) + 0.001} ', text,
                            count=1))
    assert other.read_text() != text
    stale = subprocess.run([TRIPGEN, "budget", str(out), "--target", "m0plus", "--model",
                            str(other)], capture_output=True, text=True)
    assert stale.returncode == 1 and "the generated code is stale" in stale.stderr
    result = subprocess.run([TRIPGEN, "budget", str(out), "--target", "m0plus", "--model",
                             CELL_ARM, "--markdown", str(markdown), "--json", str(rows_json)],
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    rows = json.loads(rows_json.read_text())
    functions = [r["function"] for r in rows]
    # a row of every function of the folder's table of entry points, in its order
    table = json.loads((out / "tripgen.json").read_text())["entry_points"]
    assert functions == [row["name"] for row in table]
    assert {"cell_fk_tool0", "cell_ik_all_tool0", "cell_ik_nearest_tool0"} <= set(functions)
    assert all(r["code"] > 0 and r["status"] == 0 and r["double"] == [] for r in rows)
    by_name = {r["function"]: r for r in rows}
    # float in software: an IK solve costs many FK's, an FK far more than the M4F's ~800
    assert by_name["cell_ik_tool0"]["instructions"] > 10 * by_name["cell_fk_tool0"]["instructions"]
    assert by_name["cell_fk_tool0"]["instructions"] > 5000 and by_name["cell_fk_tool0"]["stack"] > 0
    assert "cell_ik_tool0" in result.stdout and "no double-precision runtime" in result.stdout
    # every closed-form solution costs less than one numeric solve
    assert by_name["cell_ik_all_tool0"]["instructions"] < by_name["cell_ik_tool0"]["instructions"]
    assert markdown.read_text().count("| m0plus | `cell_") == len(table)
    # the kinematics of `tripgen init firmware`, with the command its README gives
    kit = init(tmp_path, "--model", CELL_ARM, "--target", "m4f", "--endeffector", "tool0")
    command = next(line for line in (kit / "README.md").read_text().splitlines()
                   if line.startswith("tripgen budget "))
    assert command == ("tripgen budget kinematics --target m4f --model "
                       f"{os.path.relpath(CELL_ARM, kit)}")   # as seen from the project
    result = subprocess.run([TRIPGEN, *command.split()[1:]], cwd=kit, capture_output=True,
                            text=True, timeout=600)
    assert result.returncode == 0 and "cell_arm_ik_tool0" in result.stdout, result.stderr
    # a directory tripgen did not generate: one clear line
    bad = subprocess.run([TRIPGEN, "budget", str(tmp_path), "--target", "m4f"],
                         capture_output=True, text=True)
    assert bad.returncode != 0 and "no tripgen.json" in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1
