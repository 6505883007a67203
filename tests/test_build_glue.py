"""Build glue and packaging: CMake and Make projects regenerate through tripgen; the wheel works
outside the source tree."""
import glob
import os
import shutil
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TRIPGEN = os.path.join(os.path.dirname(sys.executable), "tripgen")
UR5 = os.path.join(ROOT, "tripgen", "robots", "ur5.urdf")


def run(command, **kwargs):
    result = subprocess.run(command, capture_output=True, text=True, **kwargs)
    assert result.returncode == 0, f"{command} failed:\n{result.stdout}\n{result.stderr}"
    return result.stdout + result.stderr


def test_the_glue_asks_tripgen_for_the_files_generation_writes(tmp_path):
    """The CMake function and the Make fragment spell no generated file name and no model
    suffix: they ask `tripgen glue sources|headers|model-suffixes`, whose lists are exactly the
    .c and .h files generation writes (a runtime file added later joins the build by itself)."""
    from tripgen.codegen.api import generate
    from tripgen.codegen.write import write_files
    from tripgen.constants import MODEL_FILE_SUFFIXES
    from tripgen.readers.loading import load_robot
    for glue in ("tripgen.cmake", "tripgen.mk"):
        text = open(os.path.join(ROOT, "templates", "glue", glue)).read()
        code = "\n".join(line for line in text.splitlines() if not line.startswith("#"))
        for spelled in ("_rt_util", "_kernels.c", "_rt_config.h", "dh\\\\.json", "xacro|"):
            assert spelled not in code, (glue, spelled)
    listed = {what: run([TRIPGEN, "glue", what]).split() for what in
              ("sources", "kernel-sources", "headers", "model-suffixes")}
    assert set(listed["kernel-sources"]) < set(listed["sources"])
    assert tuple(listed["model-suffixes"]) == MODEL_FILE_SUFFIXES
    robot = load_robot(UR5)
    write_files(generate(robot, "arm", ["tool0"], "double"), str(tmp_path / "arm"))
    written = sorted(n for n in os.listdir(tmp_path / "arm") if n.endswith((".c", ".h")))
    assert written == sorted(n.replace("PREFIX", "arm") for n in
                             listed["sources"] + listed["headers"])


def test_cmake_example_builds_runs_and_regenerates_when_the_model_changes(tmp_path):
    if shutil.which("cmake") is None:
        pytest.fail("cmake is not installed (apt-get install cmake)")
    model = tmp_path / "arm.urdf"
    shutil.copy(UR5, model)
    build = tmp_path / "build"
    package = run([TRIPGEN, "glue", "cmake-dir"]).strip()
    assert os.path.isfile(os.path.join(package, "tripgenConfig.cmake"))
    run(["cmake", "-S", os.path.join(ROOT, "examples", "firmware-cmake"), "-B", str(build),
         f"-Dtripgen_DIR={package}", f"-DTRIPGEN_EXECUTABLE={TRIPGEN}", f"-DARM_MODEL={model}"])
    first = run(["cmake", "--build", str(build)])
    assert "tripgen: generating arm" in first
    output = run([str(build / "arm_firmware")])
    assert "ik status 0" in output
    again = run(["cmake", "--build", str(build)])
    assert "tripgen: generating" not in again
    model.write_text(model.read_text().replace('xyz="0 0 0.0823"', 'xyz="0 0 0.2"'))
    third = run(["cmake", "--build", str(build)])
    assert "tripgen: generating arm" in third
    assert run([str(build / "arm_firmware")]) != output


def test_the_venv_make_creates_serves_find_package_from_a_fresh_shell(tmp_path):
    """`make venv` installs tripgen editable, which installs no package config; make writes one,
    so the README's -DCMAKE_PREFIX_PATH=<clone>/.venv works with the venv not active."""
    if shutil.which("cmake") is None:
        pytest.fail("cmake is not installed (apt-get install cmake)")
    config = os.path.join(sys.prefix, "share", "tripgen", "cmake", "tripgenConfig.cmake")
    assert os.path.isfile(config), f"{config} missing: set the venv up with make venv"
    fresh = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp")}
    build = tmp_path / "build"
    run(["cmake", "-S", os.path.join(ROOT, "examples", "firmware-cmake"), "-B", str(build),
         f"-DCMAKE_PREFIX_PATH={sys.prefix}"], env=fresh)
    assert "tripgen: generating arm" in run(["cmake", "--build", str(build)], env=fresh)


def readme_block(language, after):
    """The first ```language block of the README after the line starting with ``after``."""
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    text = text[text.index(after):]
    start = text.index(f"```{language}\n") + len(language) + 4
    return text[start:text.index("```", start)]


# the README's Make lines as written (its first two: the TRIPGEN default and the include)
MAKE_INCLUDE = "".join(readme_block("make", "Make (tripgen on PATH").splitlines(True)[:2])


def test_make_fragment_builds_and_regenerates(tmp_path):
    model = tmp_path / "arm.urdf"
    shutil.copy(UR5, model)
    (tmp_path / "main.c").write_text(
        '#include "arm.h"\nint main(void) { arm_real_t q[ARM_NQ] = {0}, pose[16];\n'
        'return arm_fk_tool0(q, pose); }\n')
    # the README's lines as written; the fragment's rules must not become the default goal
    assert MAKE_INCLUDE.startswith("TRIPGEN ?= tripgen\ninclude $(or $(shell $(TRIPGEN) glue make")
    (tmp_path / "Makefile").write_text(
        MAKE_INCLUDE +
        "$(eval $(call tripgen_generate,arm,arm.urdf,gen/arm,--endeffector tool0,arm.urdf))\n"
        "app: main.c $(arm_SOURCES)\n"
        "\t$(CC) -std=c99 -I$(arm_INCLUDE) main.c $(arm_SOURCES) -lm -o $@\n")
    first = run(["make", f"TRIPGEN={TRIPGEN}"], cwd=tmp_path)
    assert "generate arm.urdf" in first and os.path.exists(tmp_path / "app")
    run([str(tmp_path / "app")])
    assert "generate" not in run(["make", f"TRIPGEN={TRIPGEN}", "app"], cwd=tmp_path)
    os.utime(model, None)
    model.write_text(model.read_text() + "\n")
    assert "generate arm.urdf" in run(["make", f"TRIPGEN={TRIPGEN}", "app"], cwd=tmp_path)
    # without tripgen on PATH: one line that says what to do, and nothing built
    missing = subprocess.run(["make", "-C", str(tmp_path), "app"], capture_output=True, text=True,
                             env={"PATH": "/usr/bin:/bin"})
    lines = [line for line in missing.stderr.splitlines() if line.strip()]
    assert missing.returncode != 0 and len(lines) == 1, missing.stderr
    assert "tripgen: 'tripgen' not found: pip install tripgen" in lines[0]


def test_wheel_installs_and_generates_outside_the_source_tree(tmp_path):
    dist = tmp_path / "dist"
    run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-w", str(dist),
         ROOT])
    wheel = glob.glob(str(dist / "tripgen-*.whl"))[0]
    listing = run([sys.executable, "-m", "zipfile", "-l", wheel])
    assert "tripgen/templates/c/PREFIX.c.j2" in listing and "tripgen/robots/ur5.urdf" in listing
    for shipped in ("startup.c", "semihost.c", "measure.c", "budget_main.c", "main.c.j2",
                    "linker.ld.j2", "CMakeLists.txt.j2", "arm-none-eabi.cmake.j2"):
        assert f"tripgen/templates/firmware/{shipped}" in listing, shipped
    venv = tmp_path / "venv"
    run([sys.executable, "-m", "venv", str(venv)])
    run([str(venv / "bin" / "python"), "-m", "pip", "install", "--quiet", wheel])
    work = tmp_path / "elsewhere"
    work.mkdir()
    run([str(venv / "bin" / "tripgen"), "generate", "tripgen.robots:panda", "--name", "arm",
         "--out", "out", "--real", "float"], cwd=work)
    run(["gcc", "-std=c99", "-c", "out/arm.c", "-o", "arm.o"], cwd=work)
    assert os.path.exists(work / "out" / "arm_kernels.c")
    # find_package(tripgen) from a fresh shell: the venv is not on PATH, only named to CMake
    package = venv / "share" / "tripgen" / "cmake"
    assert (package / "tripgenConfig.cmake").is_file() and (package / "tripgen.cmake").is_file()
    assert run([str(venv / "bin" / "tripgen"), "glue", "cmake-dir"]).strip() == str(package)
    if shutil.which("cmake") is None:
        pytest.fail("cmake is not installed (apt-get install cmake)")
    fresh = {"PATH": "/usr/local/bin:/usr/bin:/bin", "HOME": str(tmp_path)}
    build = tmp_path / "cmake-build"
    run(["cmake", "-S", os.path.join(ROOT, "examples", "firmware-cmake"), "-B", str(build),
         f"-DCMAKE_PREFIX_PATH={venv}", f"-DARM_MODEL={UR5}"], env=fresh)
    assert "tripgen: generating arm" in run(["cmake", "--build", str(build)], env=fresh)
    assert "ik status 0" in run([str(build / "arm_firmware")])
    # without it, one clear message
    missing = subprocess.run(["cmake", "-S", os.path.join(ROOT, "examples", "firmware-cmake"),
                              "-B", str(tmp_path / "no-tripgen")], env=fresh,
                             capture_output=True, text=True)
    assert missing.returncode != 0 and "tripgen not found: pip install tripgen" in missing.stderr
    # the README's CMake block as written, with the wheel's venv
    from test_readme import build_readme_cmake_project
    build_readme_cmake_project(tmp_path, venv)
    # the firmware kit from the wheel alone (host target: no cross tools needed here)
    run([str(venv / "bin" / "tripgen"), "init", "firmware", "kit", "--model", UR5, "--target",
         "host"], cwd=work)
    run(["cmake", "-S", "kit", "-B", "kit/build"], cwd=work, env=fresh)
    assert "misses the target by" in run(["cmake", "--build", "kit/build", "--target", "run"],
                                         cwd=work, env=fresh)
