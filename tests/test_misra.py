"""The MISRA C:2012 report (firmware_tests/misra.py): it sees violations, deviations cover only
what they name, and the committed firmware_tests/MISRA.md is current with no Mandatory or
Required finding outside a deviation.

Needs cppcheck (skipped without it; with CI=true a failure).
"""
import importlib.util
import os
import shutil
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_spec = importlib.util.spec_from_file_location("firmware_misra",
                                               os.path.join(ROOT, "firmware_tests", "misra.py"))
misra = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(misra)

# a null pointer written 0 (11.9, Required), an int as a condition (14.4, Required)
VIOLATIONS = """int *first_null(int x);
int *first_null(int x)
{
    int *p = 0;
    if (x) {
        return p;
    }
    return p;
}
"""


def need_cppcheck():
    if shutil.which("cppcheck") is None:
        message = "missing cppcheck: apt-get install cppcheck"
        if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
            pytest.fail(message)
        pytest.skip(message)


def test_violations_are_found_and_only_named_deviations_cover_them(tmp_path):
    need_cppcheck()
    source = tmp_path / "bad.c"
    source.write_text(VIOLATIONS)
    rules = {rule for _, _, rule in misra.cppcheck([str(source)])}
    assert {"11.9", "14.4"} <= rules
    as_runtime = [(misra.RUNTIME, rule, "tgrt_ik.c", 4) for rule in sorted(rules)]
    assert {f[1] for f in misra.uncovered(as_runtime)} >= {"11.9", "14.4"}
    # the kernels' deviations cover these rules in the kernels, and nowhere else
    as_kernels = [(misra.KERNELS, rule, "x_kernels.c", 4) for rule in ("11.9", "14.4")]
    assert misra.uncovered(as_kernels) == []
    assert misra.uncovered([(misra.KIT, "11.9", "main.c", 4)]) != []
    # a kit deviation names its file
    assert misra.uncovered([(misra.KIT, "21.6", "semihost.c", 1)]) == []
    assert misra.uncovered([(misra.KIT, "21.6", "main.c", 1)]) != []
    assert misra.category("15.5") == "Advisory" and misra.category("22.2") == "Mandatory"


def test_a_deviation_that_covers_nothing_is_reported():
    findings = [(misra.KERNELS, "11.9", "x_kernels.c", 1)]
    stale = {d.rule for _, d in misra.unused(findings)}
    assert "11.9" not in stale and "14.4" in stale


def test_misra_report_is_current_and_every_required_finding_deviated():
    """`misra.py --check`: what CI runs on generated/ and the firmware kit."""
    need_cppcheck()
    result = subprocess.run([sys.executable, os.path.join(ROOT, "firmware_tests", "misra.py"),
                             "--check"], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-4000:]
    report = open(os.path.join(ROOT, "firmware_tests", "MISRA.md"), encoding="utf-8").read()
    assert "Mandatory and Required findings in the runtime and the API glue: 0." in report
