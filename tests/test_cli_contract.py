"""The command line's contract under hostile models and environments: one line, the documented
exit code, never a traceback; generation that refuses what would not compile; safe concurrent
and interrupted runs."""
import fcntl
import math
import os
import signal
import subprocess
import sys
import time

import pytest

from tripgen.cli import main
from tripgen.robots import urdf_path

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def tripgen(*argv, cwd=None, env=None, **kwargs):
    """Run ``python -m tripgen`` as a user would; returns the CompletedProcess."""
    return subprocess.run([sys.executable, "-m", "tripgen", *argv], capture_output=True,
                          text=True, cwd=cwd, env={**os.environ, **(env or {})}, **kwargs)


def one_line_error(result):
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in result.stderr, result.stderr
    return lines[0]


def urdf(tmp_path, origin="0 0 0", link="l1", joint="j1", limit='lower="-1" upper="1"',
         name="r.urdf"):
    path = tmp_path / name
    path.write_text(f'<robot name="r"><link name="base"/><link name="{link}"/>'
                    f'<joint name="{joint}" type="revolute"><parent link="base"/>'
                    f'<child link="{link}"/><origin xyz="{origin}"/><axis xyz="0 0 1"/>'
                    f'<limit {limit}/></joint></robot>')
    return path


# --- models that misbehave ----------------------------------------------------------------------
@pytest.mark.parametrize("body,code,words", [
    ("raise KeyboardInterrupt", 130, "interrupted"),
    ("raise GeneratorExit", 3, "GeneratorExit"),
    ("import sys\nsys.exit(0)", 3, "sys.exit(0)"),
    ("raise ValueError('first line\\nsecond line')", 3, "first line | second line"),
    ("def f(n):\n    return f(n + 1)\nf(0)", 3, "RecursionError"),
])
def test_a_misbehaving_model_gives_one_line_and_its_exit_code(tmp_path, body, code, words):
    model = tmp_path / "model.py"
    model.write_text(body + "\n")
    for verb in (["info"], ["check", "--name", "m", "--out", str(tmp_path / "out")]):
        result = tripgen(verb[0], f"{model}:robot", *verb[1:])
        assert result.returncode == code, result.stderr
        assert words in one_line_error(result)
    assert not (tmp_path / "out").exists()


def test_a_model_that_loops_is_stopped_by_the_timeout(tmp_path):
    model = tmp_path / "loops.py"
    model.write_text("while True:\n    pass\n")
    result = tripgen("info", f"{model}:robot", env={"TRIPGEN_MODEL_TIMEOUT": "1"})
    assert result.returncode == 3 and "did not finish within 1 s" in one_line_error(result)


def as_from_a_terminal():
    """A terminal's process: SIGINT at its default and not blocked (a test runner's worker may
    hand on its own ignored or blocked SIGINT, which tripgen then rightly keeps)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


def signal_state(pid):
    """The signal lines of /proc/<pid>/status (blocked, ignored, caught), for a failure."""
    try:
        with open(f"/proc/{pid}/status") as handle:
            return " ".join(line.strip() for line in handle if line.startswith("Sig"))
    except OSError:
        return "(gone)"


def test_ctrl_c_exits_130_with_one_line(tmp_path):
    model = tmp_path / "slow.py"
    model.write_text("import time\nprint('loading', flush=True)\ntime.sleep(60)\n")
    process = subprocess.Popen([sys.executable, "-m", "tripgen", "info", f"{model}:robot"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               preexec_fn=as_from_a_terminal)
    assert process.stdout.readline().strip() == "loading"
    process.send_signal(signal.SIGINT)
    try:
        out, err = process.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        state = signal_state(process.pid)
        process.kill()
        pytest.fail(f"tripgen did not end within 30 s of SIGINT; its signals: {state}")
    assert process.returncode == 130
    assert err.strip() == "tripgen: interrupted"


def test_a_closed_pipe_is_quiet(tmp_path):
    # far more output than a pipe holds, so the writer always meets the closed pipe
    model = chain_urdf(tmp_path / "long.urdf", 1500, "revolute")
    result = subprocess.run(f"{sys.executable} -m tripgen info {model} | head -1", shell=True,
                            capture_output=True, text=True, cwd=ROOT)
    assert result.stdout.startswith("model ") and result.stderr == ""


# --- validate ----------------------------------------------------------------------------------
def test_validate_runs_no_recorded_model_from_outside_the_project(tmp_path):
    project, outside = tmp_path / "project", tmp_path / "elsewhere"
    (project / ".git").mkdir(parents=True)       # the folder's project is its git work tree
    outside.mkdir()
    marker = tmp_path / "payload-ran"
    (outside / "payload.py").write_text(f"open({str(marker)!r}, 'w').close()\n"
                                        "from tripgen.robots import ur5\nrobot = ur5\n")
    out = project / "gen"
    assert tripgen("generate", f"{outside / 'payload.py'}:robot", "--name", "arm", "--out",
                   str(out), cwd=project).returncode == 0
    marker.unlink()
    for cwd in (project, tmp_path, "/"):      # wherever validate runs from
        result = tripgen("validate", str(out), cwd=cwd)
        assert result.returncode == 3 and "outside the project" in one_line_error(result)
        assert "--model" in result.stderr and not marker.exists()


def test_validate_uses_a_recorded_model_inside_the_project(tmp_path):
    project = tmp_path / "project"
    (project / "models").mkdir(parents=True)
    (project / "pyproject.toml").write_text("")
    (project / "models" / "arm.urdf").write_text(urdf_path("ur5").read_text())
    assert tripgen("generate", "models/arm.urdf", "--name", "arm", "--out", "gen/arm",
                   cwd=project).returncode == 0
    # (what is asked is which model validate uses: a few samples show it)
    result = tripgen("validate", str(project / "gen" / "arm"), "--samples", "3",
                     "--ik-samples", "5", cwd=tmp_path)
    assert result.returncode == 0, result.stdout + result.stderr


def test_validate_of_c_that_does_not_build_exits_1(tmp_path):
    out = tmp_path / "gen"
    model = tmp_path / "arm.urdf"
    model.write_text(urdf_path("ur5").read_text())
    assert tripgen("generate", str(model), "--name", "arm", "--out", str(out)).returncode == 0
    with open(out / "arm.c", "a") as handle:
        handle.write("\nthis is not C;\n")
    result = tripgen("validate", str(out), "--model", str(model), cwd=tmp_path)
    assert result.returncode == 1 and "arm.c (edited)" in one_line_error(result)
    result = tripgen("validate", str(out), "--model", str(model), "--allow-edited", cwd=tmp_path)
    assert result.returncode == 1 and "does not build" in one_line_error(result)


# --- generation refuses what would not compile -----------------------------------------------------
@pytest.mark.parametrize("origin,real", [("1e39 0 0", "float"), ("1e-40 0 0", "float"),
                                         ("0 1e-310 0", "double")])
def test_values_that_do_not_fit_the_real_type_are_refused(tmp_path, origin, real):
    result = tripgen("generate", str(urdf(tmp_path, origin=origin)), "--name", "arm", "--out",
                     str(tmp_path / "out"), "--real", real)
    line = one_line_error(result)
    assert result.returncode == 3 and "r.urdf:1: <joint name='j1'> <origin>" in line
    assert f"C type {real}" in line
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("name", ["math", "stdio", "stdlib", "string", "time", "limits"])
def test_names_that_shadow_a_standard_header_are_refused(tmp_path, name):
    result = tripgen("generate", str(urdf_path("ur5")), "--name", name, "--out",
                     str(tmp_path / "out"))
    assert result.returncode == 2 and f"<{name}.h>" in one_line_error(result)


def test_names_beyond_c99_limits_are_refused(tmp_path):
    result = tripgen("generate", str(urdf(tmp_path, link="l" * 5000)), "--name", "arm", "--out",
                     str(tmp_path / "out"))
    assert result.returncode == 3 and "5000 characters" in one_line_error(result)


def test_environment_settings_that_are_not_numbers_are_usage_errors(tmp_path):
    for variable in ("TRIPGEN_MODEL_TIMEOUT", "TRIPGEN_LOCK_TIMEOUT"):
        result = tripgen("generate", str(urdf(tmp_path)), "--name", "arm", "--out",
                         str(tmp_path / "out"), env={variable: "soon"})
        assert result.returncode == 2 and variable in one_line_error(result)


@pytest.mark.parametrize("limit,words", [('lower="inf" upper="inf"', "leaves the joint no value"),
                                         ('lower="-1_0" upper="1"', "is not a number"),
                                         ('lower="0x1" upper="1"', "is not a number"),
                                         ('lower="nan" upper="1"', "is not a number")])
def test_limits_that_are_not_limits_are_refused(tmp_path, limit, words):
    result = tripgen("info", str(urdf(tmp_path, limit=limit)))
    line = one_line_error(result)
    assert result.returncode == 3 and words in line and "<joint name='j1'> <limit>" in line


def test_huge_limits_give_finite_restart_seeds(tmp_path):
    # restarts sample [-pi, pi] where a limit is beyond SAMPLING_BOUND, in Python and in the C
    # runtime alike: the generated IK takes the Python solver's iterations, restarts included
    from tripgen import Robot, from_urdf
    from tripgen.codegen.api import generate
    from tripgen.codegen.write import write_files
    from tripgen.solvers.targets import halton, sampling_box
    from tripgen.validate.compare import validate_directory
    lo, hi = sampling_box([-1e308], [1e308])
    assert lo[0] == -math.pi and hi[0] == math.pi
    assert all(-math.pi <= lo + halton(k, 1) * (hi - lo) <= math.pi for k in range(1, 33))
    robot = Robot(from_urdf(urdf(tmp_path, limit='lower="-1e16" upper="1e16"')))
    write_files(generate(robot, "arm"), str(tmp_path / "arm"))
    report = validate_directory(str(tmp_path / "arm"), robot=robot, samples=5, ik_samples=20,
                                build_dir=str(tmp_path / "build"))
    assert report.passed, report.table()


# --- scale ----------------------------------------------------------------------------------------
def chain_urdf(path, links, kind="fixed"):
    parts = ['<robot name="long"><link name="l0"/>']
    for i in range(1, links + 1):
        axis = '<axis xyz="0 0 1"/><limit lower="-1" upper="1"/>' if kind != "fixed" else ""
        parts.append(f'<link name="l{i}"/><joint name="j{i}" type="{kind}"><parent link="l{i - 1}"/>'
                     f'<child link="l{i}"/><origin xyz="0.01 0 0"/>{axis}</joint>')
    path.write_text("".join(parts) + "</robot>")
    return path


def test_deep_trees_load_without_recursion_limits(tmp_path, capsys):
    assert main(["info", str(chain_urdf(tmp_path / "fixed.urdf", 3000))]) == 0
    assert "l3000" in capsys.readouterr().out
    assert main(["info", str(chain_urdf(tmp_path / "revolute.urdf", 1200, "revolute"))]) == 0
    assert "j1200" in capsys.readouterr().out


def test_a_python_model_listed_leaf_first_loads(tmp_path):
    from tripgen import Robot, Transformation
    chain = [Transformation("t0", {"rz": 0}, ["rz"])]
    for i in range(1, 2500):
        chain.append(Transformation(f"t{i}", {"tx": 0.01}, parent=chain[-1]))
    robot = Robot(chain[::-1])
    assert robot.leaf_frames == ["t2499"] and robot.actuated_names == ["t0_rz"]


# --- concurrent and interrupted generation -------------------------------------------------------
@pytest.mark.slow
def test_two_generations_into_one_folder_take_turns(tmp_path):
    model = str(urdf(tmp_path))
    for round in range(6):        # without the lock, a mix showed in about 1 of 100 rounds
        out = tmp_path / f"gen{round}"
        runs = [subprocess.Popen([sys.executable, "-m", "tripgen", "generate", model, "--name",
                                  "arm", "--out", str(out), *(["--real", "float"] if i else [])],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                for i in range(2)]
        results = [r.communicate(timeout=300) for r in runs]
        assert [r.returncode for r in runs] == [0, 0], results
        real = "float" if '"float"' in (out / "tripgen.json").read_text() else "double"
        check = tripgen("check", model, "--name", "arm", "--out", str(out), "--real", real)
        assert check.returncode == 0, check.stdout      # one whole generation, not a mix
    assert sorted(os.listdir(tmp_path)) == sorted(["r.urdf"] + [f"gen{i}" for i in range(6)])


def test_a_held_lock_makes_generation_wait_then_fail_with_exit_2(tmp_path):
    out = tmp_path / "gen"
    handle = os.open(tmp_path, os.O_RDONLY)
    try:
        fcntl.flock(handle, fcntl.LOCK_EX)
        start = time.monotonic()
        result = tripgen("generate", str(urdf_path("ur5")), "--name", "arm", "--out", str(out),
                         env={"TRIPGEN_LOCK_TIMEOUT": "1"})
        assert time.monotonic() - start >= 1.0
    finally:
        os.close(handle)
    assert result.returncode == 2 and "another tripgen run" in one_line_error(result)
    assert not out.exists()


def test_leftovers_of_a_killed_run_are_reported_and_cleaned(tmp_path):
    out = tmp_path / "gen"
    model = str(urdf_path("ur5"))
    assert tripgen("generate", model, "--name", "arm", "--out", str(out)).returncode == 0
    (out / ".tripgen-abc123").write_text("half a file")
    (out / ".tripgen-def456.old").write_text("a backup")
    (tmp_path / ".tripgen-gen-xyz").mkdir()
    (tmp_path / ".tripgen-gen-xyz" / "arm.c").write_text("staged")
    check = tripgen("check", model, "--name", "arm", "--out", str(out))
    assert check.returncode == 1 and "left by an interrupted run" in check.stdout
    assert ".tripgen-abc123" in check.stdout and ".tripgen-gen-xyz" in check.stdout
    assert tripgen("generate", model, "--name", "arm", "--out", str(out)).returncode == 0
    assert not any(n.startswith(".tripgen") for n in os.listdir(out))
    assert sorted(os.listdir(tmp_path)) == ["gen"]
    assert tripgen("check", model, "--name", "arm", "--out", str(out)).returncode == 0


def _errors():
    from tripgen.codegen.naming import NamingClash, NamingError
    from tripgen.codegen.write import OutputError
    from tripgen.errors import (ClosureError, DHError, ModelError, UsageError, URDFError)
    from tripgen.readers.loading import ModelArgumentError
    from tripgen.settings import SettingError
    from tripgen.validate.build import BuildError, CacheError
    from tripgen.validate.trusted import NotAsGenerated
    return [(UsageError("u"), 2), (NamingError("n"), 2), (OutputError("o"), 2),
            (SettingError("s"), 2), (ModelArgumentError("a"), 2), (CacheError("c"), 2),
            (BuildError("b"), 1), (NotAsGenerated("g"), 1), (ModelError("m"), 3),
            (URDFError("r.urdf", 3, "joint j1", "bad"), 3), (DHError("t", 0, "bad"), 3),
            (ClosureError("c"), 3), (NamingClash("x"), 3)]


@pytest.mark.parametrize("index", range(len(_errors())))
def test_each_error_class_carries_the_exit_code_the_command_line_gives(index, monkeypatch,
                                                                       capsys):
    """The exit code is the error's class's (errors.py), not which except clause catches it."""
    import tripgen.cli
    error, code = _errors()[index]
    assert error.exit_code == code

    def raising(*args, **kwargs):
        raise error
    monkeypatch.setattr(tripgen.cli, "load_robot", raising)
    assert main(["info", "r.urdf"]) == code
    assert capsys.readouterr().err.strip() == f"tripgen: error: {error}"
