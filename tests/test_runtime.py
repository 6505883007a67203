"""The hand-written C runtime on its own: its C tests on hand-made kernels (sanitizers on), the
test configuration against tripgen.constants, and the prefix renaming of the copies."""
import os
import re
import subprocess

from tripgen.codegen.naming import RUNTIME_FILES
from tripgen.codegen.runtime import renamed, runtime_source
from tripgen.constants import CLOSED_FORM, MAX_WEIGHT, RIGID_TOLERANCE, Status, runtime_constants

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RUNTIME = os.path.join(ROOT, "templates", "runtime")
TESTS = os.path.join(ROOT, "tests", "runtime")


def test_runtime_c_tests_pass_under_sanitizers(tmp_path):
    exe = str(tmp_path / "test_runtime")
    sources = [os.path.join(RUNTIME, n) for n in RUNTIME_FILES if n.endswith(".c")]
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wshadow",
                    "-Wdouble-promotion", "-Werror", "-O1", "-g", "-fsanitize=address,undefined",
                    "-fno-sanitize-recover=all", "-I", TESTS, "-I", RUNTIME,
                    os.path.join(TESTS, "test_runtime.c"), *sources, "-lm", "-o", exe],
                   check=True)
    result = subprocess.run([exe], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "runtime tests passed" in result.stdout


def test_float_sine_and_cosine_are_accurate(tmp_path):
    # the runtime's float sin/cos (tgrt_math.c), built as a float robot builds it
    config = open(os.path.join(TESTS, "tgrt_config.h")).read()
    config = config.replace("typedef double tgrt_real_t;", "typedef float tgrt_real_t;")
    config = config.replace("#define TGRT_FAST_TRIG 0", "#define TGRT_FAST_TRIG 1")
    (tmp_path / "tgrt_config.h").write_text(config)
    exe = str(tmp_path / "test_trig")
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O2",
                    "-I", str(tmp_path), "-I", RUNTIME, os.path.join(TESTS, "test_trig.c"),
                    os.path.join(RUNTIME, "tgrt_math.c"), "-lm", "-o", exe], check=True)
    result = subprocess.run([exe], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout


def test_double_atan2_is_within_ulps_of_libm(tmp_path):
    # the runtime's double atan2 (tgrt_math.c), built as a double robot builds it
    exe = str(tmp_path / "test_atan2")
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O2",
                    "-I", TESTS, "-I", RUNTIME, os.path.join(TESTS, "test_atan2.c"),
                    os.path.join(RUNTIME, "tgrt_math.c"), "-lm", "-o", exe], check=True)
    result = subprocess.run([exe], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout


def test_the_test_configuration_has_the_constants_of_tripgen():
    text = open(os.path.join(TESTS, "tgrt_config.h")).read()
    defined = dict(re.findall(r"#define TGRT_(\w+) (\S+)", text))
    for status in Status:
        assert int(defined[status.name]) == int(status)
    assert float(defined["RIGID_TOLERANCE"]) == RIGID_TOLERANCE["double"]
    assert float(defined["MAX_WEIGHT"]) == MAX_WEIGHT
    # every constant of the table the generated <p>_rt_config.h is written from
    for name, value, form in runtime_constants("double"):
        if form == "header":
            value = {"IK_ALL_MAX": CLOSED_FORM["max_solutions"]}[value]
        assert float(defined[name]) == value, name


def test_copies_rename_every_runtime_identifier():
    for name in RUNTIME_FILES:
        text = renamed(runtime_source(name), "arm")
        assert not re.search(r"\btgrt|TGRT_", text), name
        assert "arm_rt_" in text or "ARM_RT_" in text
    assert '#include "arm_rt_config.h"' in renamed(runtime_source("tgrt.h"), "arm")
