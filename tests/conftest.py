import os
import numpy as np
import pytest

# the tests' cffi builds (and the tripgen runs they start) go to one content-keyed cache in the
# checkout's build/ folder, shared by the workers and kept between runs -- not the user's
# ~/.cache/tripgen (a test that is about the cache sets its own)
os.environ.setdefault("TRIPGEN_CACHE_DIR", os.path.join(
    os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "build", "test-cache"))
# ... compiled at -O0: on x86-64 (SSE2, no contraction into FMA, no fast-math) C99 gives the
# same results at every level, and gcc's optimisers are most of the suite's compile time while
# the C it runs through cffi is a small part of its run time. The C as shipped is compiled at
# -O2 (-Werror) by test_codegen's strict build, at -O1 under sanitizers and valgrind by the
# firmware tests, and at -Os for the Cortex-M targets
os.environ.setdefault("TRIPGEN_CFLAGS", "-O0")


def rot_x(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def hom(rotation=np.eye(3), translation=(0, 0, 0)):
    m = np.eye(4)
    m[:3, :3] = rotation
    m[:3, 3] = translation
    return m


@pytest.fixture
def rng():
    return np.random.default_rng(20261212)


# the full suite is `make test` (CI); `make test-quick` leaves out what builds firmware, runs
# qemu, cppcheck, installs wheels or generates and validates whole corpora (test_closed_form_c:
# the closed forms of ten arm variants in C, both precisions): tests marked slow, by module here
# or one by one with @pytest.mark.slow
SLOW_MODULES = {"test_firmware", "test_firmware_kit", "test_misra", "test_bench_smoke",
                "test_build_glue", "test_corpus", "test_xacro", "test_mjcf", "test_dh",
                "test_readme", "test_fixed_frames", "test_closed_form_c"}


def need_tools(*tools):
    """Fail (under CI) or skip (elsewhere), naming them, where these programs are missing."""
    import shutil
    missing = [t for t in tools if shutil.which(t) is None]
    if missing:
        message = f"missing {', '.join(missing)} (.ci/run installs them)"
        if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
            pytest.fail(message)
        pytest.skip(message)


# the longest tests (measured from a clean clone, longest first) run first: each worker takes
# the next test when it is free, so a long test started last would end the run alone
LONGEST_FIRST = (
    "test_misra.py::test_misra_report_is_current_and_every_required_finding_deviated",
    "test_firmware.py::test_host[asan-ubsan]",
    "test_firmware.py::test_fuzz_harness_finds_no_false_ok_on_any_example",
    "test_firmware.py::test_budget_report_is_current",
    "test_build_glue.py::test_wheel_installs_and_generates_outside_the_source_tree",
    "test_readme.py::test_the_commands_and_python_run_in_a_fresh_folder",
    "test_bench_smoke.py::test_peers_smoke_tripgen_only",
    "test_bench_smoke.py::test_smoke_mode[scale_c.py]",
    "test_firmware.py::test_host[valgrind]",
    "test_fixed_frames.py::test_validation_fuzz_and_firmware_tests_pass_without_it",
    "test_readme.py::test_make_demo_generates_and_validates_the_shipped_arm",
    "test_cli_contract.py::test_validate_uses_a_recorded_model_inside_the_project",
    "test_untrusted_folders.py::test_the_cache_is_private_and_a_planted_or_corrupt_entry_is_built_again",
    "test_closed_chains_c.py::test_open_end_effectors_of_a_closed_robot_and_shared_kernels_by_coordinates",
    "test_runtime.py::test_runtime_c_tests_pass_under_sanitizers",
)


def pytest_collection_modifyitems(items):
    for item in items:
        if item.module.__name__.rsplit(".", 1)[-1] in SLOW_MODULES:
            item.add_marker(pytest.mark.slow)
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.nodeid.rsplit("/", 1)[-1], len(rank)))


@pytest.fixture(scope="session")
def fresh_legs(tmp_path_factory):
    """The TriPed leg generated now from this checkout's templates (not the committed
    ``generated/``), double and float, loaded through cffi: {real: Generated}."""
    from tripgen.codegen.api import build_spec, generate
    from tripgen.codegen.write import write_files
    from tripgen.robots import triped_leg
    from tripgen.validate.compare import Generated
    legs = {}
    for name, real in (("leg", "double"), ("legf", "float")):
        out = tmp_path_factory.mktemp(f"fresh_{name}")
        write_files(generate(triped_leg(), name, None, real), str(out / name))
        spec, _ = build_spec(triped_leg(), name, None, real)
        legs[real] = Generated(str(out / name), spec)   # (through the content-keyed cache)
    return legs
