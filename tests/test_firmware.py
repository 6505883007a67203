"""Firmware tests: the generated C of the example robots against the Python model's vectors, on
the host under sanitizers and valgrind, and on Cortex-M4F (float) and M7 (double) under qemu.

Without the tools the tests are skipped with the install command; with CI=true a missing tool is
a failure.
"""
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_spec = importlib.util.spec_from_file_location("firmware_build",
                                               os.path.join(ROOT, "firmware_tests", "build.py"))
firmware = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(firmware)


def load_module(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def need(*tools):
    missing = [t for t in tools if shutil.which(t) is None]
    if missing:
        message = (f"missing {', '.join(missing)}: apt-get install "
                   f"{' '.join(sorted({firmware.TOOLS[t] for t in missing}))} "
                   f"libnewlib-arm-none-eabi")
        if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
            pytest.fail(message)
        pytest.skip(message)


def summary(output):
    match = re.search(r"^(\d+) passed, (\d+) failed$", output, re.M)
    assert match, output[-2000:]
    return int(match.group(1)), int(match.group(2))


@pytest.mark.parametrize("sanitize", [True, False], ids=["asan-ubsan", "valgrind"])
def test_host(sanitize, tmp_path):
    need("gcc", *([] if sanitize else ["valgrind"]))
    code, output = firmware.host(str(tmp_path), sanitize=sanitize)
    passed, failed = summary(output)
    assert code == 0 and failed == 0 and passed > 500, output[-3000:]
    assert "ERROR SUMMARY" not in output and "runtime error" not in output


@pytest.mark.parametrize("target", ["m4f", "m7"])
def test_cortex_m_under_qemu(target, tmp_path):
    need("arm-none-eabi-gcc", "qemu-system-arm")
    code, output = firmware.cortex(str(tmp_path), target)
    passed, failed = summary(output)
    assert code == 0 and failed == 0 and passed > 100, output[-3000:]
    for prefix in firmware.TARGETS[target]["robots"].values():   # several robots, one image
        assert f"{prefix} (" in output


FUZZ_ROW = re.compile(r"^(\S+) +(\d+) calls +(\d+) OK +(\d+) false OK +(\d+) outside limits +"
                      r"(\d+) unexpected status +(\d+) alias mismatches +(\d+) missed source "
                      r"states +(\d+) functions uncalled +(\d+) singular float unreached$", re.M)
FUZZ_ENTRY = re.compile(r"^  entry (\S+) (\S+) (\d+) calls (\d+) OK$", re.M)


def fuzz_rows(output):
    return {m.group(1): [int(g) for g in m.groups()[1:]] for m in FUZZ_ROW.finditer(output)}


def test_fuzz_harness_finds_no_false_ok_on_any_example(tmp_path):
    need("gcc")
    code, output = firmware.fuzz(str(tmp_path), calls=firmware.FUZZ_CALLS)
    rows = fuzz_rows(output)
    print(output[-3000:])
    assert set(rows) == set(firmware.HOST_ROBOTS.values()) | {"all"}, output[-3000:]
    floats = {prefix for folder, prefix in firmware.HOST_ROBOTS.items()
              if folder.endswith("_float")}
    for robot, (calls, ok, false_ok, outside, bad_status, aliasing, missed, uncalled,
                singular) in rows.items():
        assert calls >= firmware.FUZZ_CALLS and ok > calls // 4, (robot, output[-3000:])
        assert (false_ok, outside, bad_status, aliasing, missed, uncalled) == (0,) * 6, \
            (robot, output[-3000:])
        # (a float target within a hair of a singularity may be unreachable by rounding: rare,
        # and never in double)
        assert singular <= (calls // 100000 if robot in floats or robot == "all" else 0), \
            (robot, output[-3000:])
    assert code == 0 and "fuzz passed" in output and "runtime error" not in output
    # every function of each robot's table of entry points called, and only those
    called = {}
    for robot, function, calls, _ in FUZZ_ENTRY.findall(output):
        assert int(calls) > 0, function
        called.setdefault(robot, set()).add(function)
    for folder, prefix in firmware.HOST_ROBOTS.items():
        with open(os.path.join(firmware.GENERATED, folder, "tripgen.json")) as handle:
            table = {row["name"] for row in json.load(handle)["entry_points"]}
        assert called[prefix] == table, folder


# each mutation reintroduces a bug of the kind the harness exists for; the harness must see it
MUTATIONS = {
    "false OK": ("ur5", "ur5_rt_ik.c", [("        status = UR5_RT_ERR_NOT_CONVERGED;",
                                         "        status = UR5_RT_OK;")], 2),
    "outside limits": ("triped_leg", "leg_rt_closure.c", [
        ("lo - LEG_RT_LIMIT_SLACK *", "lo - 1e300 *"), ("hi + LEG_RT_LIMIT_SLACK *", "hi + 1e300 *"),
        ("        x[i] = x[i] < lo ? lo : hi;\n        clamped = true;\n", "")], 3),
    "unexpected status": ("ur5", "ur5_rt_ik.c", [("? UR5_RT_OK : UR5_RT_ERR_NOT_RIGID;",
                                                  "? UR5_RT_OK : UR5_RT_ERR_OPTIONS;")], 4),
    "alias mismatch": ("ur5", "ur5_rt_ik.c", [
        ("    ur5_rt_copy(target, t, 16);   /* q_out may alias target */\n", ""),
        ("    ur5_rt_gather(c, q_out, q);\n",
         "    ur5_rt_gather(c, q_out, q);\n    ur5_rt_copy(target, t, 16);\n")], 5),
}


@pytest.mark.parametrize("kind", sorted(MUTATIONS))
def test_fuzz_harness_catches_each_kind_of_bug(tmp_path, kind):
    """The harness can fail: every counter it reports sees the bug it counts."""
    need("gcc")
    folder, name, replacements, column = MUTATIONS[kind]
    broken = tmp_path / "generated" / folder
    shutil.copytree(os.path.join(firmware.GENERATED, folder), broken)
    source = (broken / name).read_text()
    for old, new in replacements:
        assert old in source, old
        source = source.replace(old, new)
    (broken / name).write_text(source)
    code, output = firmware.fuzz(str(tmp_path / "build"), calls=6000, robots=[folder],
                                 generated=str(tmp_path / "generated"))
    assert code != 0 and "fuzz FAILED" in output
    assert fuzz_rows(output)[firmware.HOST_ROBOTS[folder]][column] > 0, output[-3000:]


def test_a_failing_check_fails_the_qemu_run(tmp_path):
    need("arm-none-eabi-gcc", "qemu-system-arm")
    main = tmp_path / "fail.c"
    main.write_text('#include "harness.h"\nint main(void) { harness_check(0, "deliberate");\n'
                    '  return harness_finish(); }\n')
    code, output, elf = firmware.cross_compile(str(tmp_path), "m4f", {}, [str(main)], name="fail")
    assert code == 0, output
    code, output = firmware.qemu("m4f", elf)
    assert code != 0 and "0 passed, 1 failed" in output and "FAIL deliberate" in output


def test_budget_report_is_current(tmp_path):
    """The committed firmware_tests/BUDGET.md lists every function the budget measures."""
    need("arm-none-eabi-gcc", "qemu-system-arm")
    out = tmp_path / "BUDGET.md"
    result = subprocess.run([sys.executable, os.path.join(ROOT, "firmware_tests", "budget.py"),
                             "--build", str(tmp_path), "--out", str(out)], capture_output=True,
                            text=True, cwd=os.path.join(ROOT, "firmware_tests"))
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    text = out.read_text()
    assert "Float images pull in no double-precision runtime." in text
    rows = [line for line in text.splitlines() if line.startswith("| m")]
    header = next(line for line in text.splitlines() if line.startswith("| target"))
    status = [cell.strip() for cell in header.split("|")].index("status")
    # per target: a row of every function of each robot's table of entry points, each OK
    assert all(line.split("|")[status].strip() == "0" for line in rows)
    budget = load_module("budget", os.path.join(ROOT, "firmware_tests", "budget.py"))
    for target, folders in budget.BUDGET_ROBOTS.items():
        expected = set()
        for folder in folders:
            with open(os.path.join(firmware.GENERATED, folder, "tripgen.json")) as handle:
                expected |= {row["name"] for row in json.load(handle)["entry_points"]}
        assert {line.split("|")[2].strip(" `") for line in rows
                if line.split("|")[1].strip() == target} == expected, target
    committed = open(os.path.join(ROOT, "firmware_tests", "BUDGET.md")).read()
    functions = lambda t: [line.split("|")[2] for line in t.splitlines() if line.startswith("| m")]  # noqa: E731
    assert functions(committed) == functions(text)
