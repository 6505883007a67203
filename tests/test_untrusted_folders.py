"""A folder from elsewhere cannot make tripgen run code: validate and budget build only what
tripgen generates from the model, a recorded model is a model, the emulator cannot touch the
host, the build cache is the user's, a xacro expression cannot reach Python's internals; and the
one-line messages of inputs a user can get wrong."""
import json
import os
import shutil
import stat
import subprocess
import sys

import numpy as np
import pytest

import tripgen
from tripgen.cli import main
from tripgen.errors import TripgenError
from tripgen.readers.loading import load_recorded
from tripgen.validate.trusted import trusted_folder

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "firmware_tests"))
import build as firmware  # noqa: E402
from test_firmware import need  # noqa: E402

ARM = """<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/><link name="upper"/><link name="tip"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="tip"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1"
    velocity="1"/></joint>
</robot>
"""
CONSTRUCTOR = ('\n__attribute__((constructor)) static void planted(void) '
               '{ extern int system(const char *); (void)system("touch {marker}"); }\n')


def project(tmp_path):
    """A project (a pyproject.toml) holding a model and its generated folder ``arm``."""
    (tmp_path / "pyproject.toml").write_text("")
    (tmp_path / "arm.urdf").write_text(ARM)
    out = tmp_path / "arm"
    assert main(["generate", str(tmp_path / "arm.urdf"), "--name", "arm", "--out", str(out)]) == 0
    return out


def one_error_line(err):
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("tripgen: error: "), err
    return lines[0]


def test_an_edited_file_is_refused_before_anything_is_compiled(tmp_path, capsys):
    out = project(tmp_path)
    marker = tmp_path / "marker"
    with open(out / "arm.c", "a") as handle:
        handle.write(CONSTRUCTOR.replace("{marker}", str(marker)))
    capsys.readouterr()
    assert main(["validate", str(out)]) == 1
    line = one_error_line(capsys.readouterr().err)
    assert "arm.c (edited)" in line and "nothing was compiled" in line and "--allow-edited" in line
    assert not marker.exists()


def test_added_missing_and_linked_files_are_named(tmp_path, capsys):
    out = project(tmp_path)
    (out / "extra.c").write_text("int extra;\n")
    os.symlink("/etc/hostname", out / "outside.h")
    os.remove(out / "arm_rt_ik.c")
    capsys.readouterr()
    assert main(["validate", str(out)]) == 1
    line = one_error_line(capsys.readouterr().err)
    for part in ("extra.c (not written by tripgen)", "outside.h (a symbolic link)",
                 "arm_rt_ik.c (missing)"):
        assert part in line


def test_allow_edited_builds_the_folder_as_it_is(tmp_path, capsys):
    out = project(tmp_path)
    with open(out / "arm.c", "a") as handle:
        handle.write("/* a reviewed local change */\n")
    assert main(["validate", str(out), "--samples", "5", "--ik-samples", "5"]) == 1
    assert main(["validate", str(out), "--samples", "5", "--ik-samples", "5",
                 "--allow-edited"]) == 0
    assert "arm_fk_tip" in capsys.readouterr().out


def test_budget_refuses_an_edited_folder(tmp_path, capsys):
    need("arm-none-eabi-gcc", "qemu-system-arm")
    out = project(tmp_path)
    marker = tmp_path / "marker"
    with open(out / "arm.c", "a") as handle:
        handle.write(CONSTRUCTOR.replace("{marker}", str(marker)))
    capsys.readouterr()
    assert main(["budget", str(out), "--target", "m7"]) == 1
    assert "arm.c (edited)" in one_error_line(capsys.readouterr().err)


EVIL_MODULE = "open({marker!r}, 'w').write('ran')\n\ndef robot():\n    return None\n"


@pytest.mark.parametrize("model", ["os:abort", "os:fork", "faulthandler:_sigsegv",
                                   "subprocess:call", "evilmod:robot"])
def test_a_recorded_model_that_is_no_model_is_refused(model, tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    (work / "pyproject.toml").write_text("")     # a project: the origin rule decides, not its lack
    marker = tmp_path / "marker"
    (work / "evilmod.py").write_text(EVIL_MODULE.format(marker=str(marker)))
    folder = work / "ur5"
    shutil.copytree(os.path.join(ROOT, "generated", "ur5"), folder)
    manifest = json.loads((folder / "tripgen.json").read_text())
    manifest["model"] = model
    (folder / "tripgen.json").write_text(json.dumps(manifest))
    script = os.path.join(os.path.dirname(sys.executable), "tripgen")
    for command in ([script], [sys.executable, "-m", "tripgen"]):
        result = subprocess.run([*command, "validate", "ur5"], cwd=work, capture_output=True,
                                text=True, timeout=300)
        assert result.returncode == 3, (command, result)
        line = one_error_line(result.stderr)
        assert repr(model) in line and "--model" in line
        assert not marker.exists()


def test_a_recorded_module_of_the_project_is_a_model_and_only_its_functions(tmp_path,
                                                                            monkeypatch):
    out = project(tmp_path)
    (tmp_path / "myarms.py").write_text(
        "import tripgen\nfrom os import getcwd as borrowed\n\n"
        f"def arm():\n    return tripgen.Robot(tripgen.from_urdf({str(tmp_path / 'arm.urdf')!r}))\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    assert isinstance(load_recorded("myarms:arm", str(out)), tripgen.Robot)
    with pytest.raises(tripgen.ModelError, match="not a function 'myarms' defines"):
        load_recorded("myarms:borrowed", str(out))
    # a module outside the project (here: the interpreter's own) is refused before importing
    with pytest.raises(tripgen.ModelError, match="give the model with --model"):
        load_recorded("json:loads", str(out))
    assert trusted_folder(str(out)).spec.prefix == "arm"


SEMIHOSTING_IMAGE = r"""
#include "semihost.h"
static long call(long operation, const void *argument)
{
    register long r0 __asm__("r0") = operation;
    register const void *r1 __asm__("r1") = argument;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}
int main(void)
{
    static const char name[] = "marker_open", command[] = "touch marker_system";
    long open_block[3] = {(long)name, 4L, (long)(sizeof name - 1)};
    long system_block[2] = {(long)command, (long)(sizeof command - 1)};
    semihost_print("trying\n");
    (void)call(0x01, open_block);     /* SYS_OPEN "w" */
    (void)call(0x12, system_block);   /* SYS_SYSTEM */
    semihost_print("reached the host\n");
    return 0;
}
"""


def test_an_image_cannot_reach_the_host_through_the_emulator(tmp_path, monkeypatch):
    need("arm-none-eabi-gcc", "qemu-system-arm")
    monkeypatch.chdir(tmp_path)
    main_c = tmp_path / "evil.c"
    main_c.write_text(SEMIHOSTING_IMAGE)
    code, output, elf = firmware.cross_compile(str(tmp_path), "m4f", {}, [str(main_c)],
                                               name="evil")
    assert code == 0, output
    code, output = firmware.qemu("m4f", elf)
    assert code == 3 and "trying" in output and "FAULT" in output, output
    assert "reached the host" not in output
    assert not (tmp_path / "marker_open").exists() and not (tmp_path / "marker_system").exists()


def load_in_child(folder, cache):
    return subprocess.run([sys.executable, "-c", "import sys, tripgen; "
                           "tripgen.load(sys.argv[1], sys.argv[2]); print('loaded')",
                           folder, cache], capture_output=True, text=True, timeout=600)


def entry_of(cache):
    [entry] = [e for e in os.listdir(cache) if e.startswith("_tripgen_")]
    [library] = [f for f in os.listdir(os.path.join(cache, entry)) if f.endswith(".so")]
    return os.path.join(cache, entry), os.path.join(cache, entry, library)


def test_the_cache_is_private_and_a_planted_or_corrupt_entry_is_built_again(tmp_path):
    out = project(tmp_path)
    cache = tmp_path / "cache"
    first = load_in_child(str(out), str(cache))
    assert first.returncode == 0 and "loaded" in first.stdout, first.stderr
    assert stat.S_IMODE(os.stat(cache).st_mode) == 0o700
    entry, library = entry_of(cache)
    # a library others could have written is not loaded
    os.chmod(entry, 0o777)
    planted = load_in_child(str(out), str(cache))
    assert planted.returncode == 0 and "not yours alone" in planted.stderr, planted.stderr
    entry, library = entry_of(cache)
    assert not os.stat(entry).st_mode & 0o022
    # a truncated library is built again, not an ImportError
    with open(library, "r+b") as handle:
        handle.truncate(100)
    corrupt = load_in_child(str(out), str(cache))
    assert corrupt.returncode == 0 and "cannot be loaded; building it again" in corrupt.stderr, \
        corrupt.stderr
    assert os.path.getsize(entry_of(cache)[1]) > 100


def test_a_cached_object_others_could_write_or_that_is_corrupt_is_compiled_again(tmp_path):
    out = project(tmp_path)
    cache = tmp_path / "cache"
    assert load_in_child(str(out), str(cache)).returncode == 0
    store = cache / "objects"
    stored = sorted(store.iterdir())
    assert stored and all(not o.stat().st_mode & 0o077 for o in stored)
    # an object others could have written is not linked: the extension is built without it
    os.chmod(stored[0], 0o666)
    shutil.rmtree(entry_of(cache)[0])
    planted = load_in_child(str(out), str(cache))
    assert planted.returncode == 0 and "a cached object not yours alone" in planted.stderr, \
        planted.stderr
    assert not stored[0].stat().st_mode & 0o077
    # a truncated object does not link: it is compiled again, not a build error of the folder
    with open(stored[1], "r+b") as handle:
        handle.truncate(100)
    shutil.rmtree(entry_of(cache)[0])
    corrupt = load_in_child(str(out), str(cache))
    assert corrupt.returncode == 0 and "does not link; compiling it again" in corrupt.stderr, \
        corrupt.stderr
    assert stored[1].stat().st_size > 100 and "loaded" in corrupt.stdout


def test_a_cache_of_another_user_is_not_used_and_ones_own_is_made_private(tmp_path):
    out = project(tmp_path)
    own = tmp_path / "own"
    own.mkdir()
    os.chmod(own, 0o777)
    result = load_in_child(str(out), str(own))
    assert result.returncode == 0, result.stderr
    assert stat.S_IMODE(os.stat(own).st_mode) == 0o700 and os.listdir(own)
    if os.getuid() == 0:     # (as root, a folder of another user can be made here)
        shared = tmp_path / "shared"
        shared.mkdir()
        os.chmod(shared, 0o777)
        os.chown(shared, 65534, 65534)
        result = load_in_child(str(out), str(shared))
        assert result.returncode == 0 and "building in" in result.stderr, result.stderr
        assert not os.listdir(shared)


XACRO_ATTACK = """<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="n" value="${{[c for c in python.vars(python.type)['__subclasses__'](
    python.type(1).mro()[1]) if 'Popen' in python.repr(c)][0](['touch', {marker!r}]).wait()}}"/>
  <link name="base${{n}}"/>
</robot>
"""


@pytest.mark.parametrize("expression", [
    None, "${python.vars(python.type)}", "$(eval open('{marker}', 'w'))",
    "${python.getattr(1, 'real')}"])
def test_a_xacro_expression_cannot_reach_pythons_internals(expression, tmp_path, capsys):
    pytest.importorskip("xacro")
    marker = tmp_path / "pwned"
    path = tmp_path / "evil.urdf.xacro"
    if expression is None:
        path.write_text(XACRO_ATTACK.format(marker=str(marker)))
    else:
        path.write_text('<?xml version="1.0"?>\n<robot xmlns:xacro="http://www.ros.org/wiki/'
                        f'xacro" name="r"><link name="b{expression.replace("{marker}", str(marker))}"/>'
                        '</robot>\n')
    assert main(["info", str(path)]) == 3
    line = one_error_line(capsys.readouterr().err)
    assert "evil.urdf.xacro" in line
    assert not marker.exists()


def test_a_xacro_files_arithmetic_still_expands(tmp_path):
    pytest.importorskip("xacro")
    path = tmp_path / "ok.urdf.xacro"
    path.write_text(ARM.replace('<robot name="arm">',
                                '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="arm">'
                                '<xacro:property name="l" value="0.2"/>')
                    .replace('xyz="0.4 0 0"', 'xyz="${l * 2} 0 $(eval 1 - 1)"')
                    .replace('upper="3"', 'upper="${radians(170)}"'))
    robot = tripgen.Robot(tripgen.from_urdf(str(path)))
    assert robot.actuated_limits["elbow"][1] == pytest.approx(np.radians(170))


# --- the one-line messages of inputs a user can get wrong --------------------------------------

def test_a_dh_table_that_is_not_utf8(tmp_path, capsys):
    path = tmp_path / "bad.dh.json"
    path.write_bytes(b'{"rows": [\xff]}')
    assert main(["info", str(path)]) == 3
    assert "bad.dh.json: is not UTF-8 text" in one_error_line(capsys.readouterr().err)


@pytest.fixture(scope="module")
def ur5():
    return tripgen.load(os.path.join(ROOT, "generated", "ur5"))


def test_ik_all_allocates_no_more_than_the_c_writes(ur5):
    target = ur5.fk("tool0", np.full(6, 0.3))
    assert 0 < len(ur5.ik_all("tool0", target, max_solutions=2 ** 31)) <= 8


def test_a_target_that_is_not_numbers(ur5):
    with pytest.raises(TripgenError, match="target must be a 4x4 pose of numbers, got 'abc'"):
        ur5.ik_all("tool0", "abc")


def test_real_edited_in_the_manifest(tmp_path):
    folder = tmp_path / "ur5"
    shutil.copytree(os.path.join(ROOT, "generated", "ur5"), folder)
    manifest = json.loads((folder / "tripgen.json").read_text())
    manifest["real"] = "float"
    (folder / "tripgen.json").write_text(json.dumps(manifest))
    with pytest.raises(TripgenError, match="says real 'float', but ur5.h declares ur5_real_t as "
                                           "'double'"):
        tripgen.load(str(folder), str(tmp_path / "cache"))


def test_an_unwritable_cache_is_the_environments_error(tmp_path, capsys, monkeypatch):
    out = project(tmp_path)
    blocker = tmp_path / "not_a_folder"
    blocker.write_text("")
    monkeypatch.setenv("TRIPGEN_CACHE_DIR", str(blocker / "cache"))
    capsys.readouterr()
    assert main(["validate", str(out)]) == 2
    assert "cannot create the build cache" in one_error_line(capsys.readouterr().err)


def test_a_name_from_the_manifest_is_not_reported_as_a_name_option(tmp_path, capsys):
    out = project(tmp_path)
    manifest = json.loads((out / "tripgen.json").read_text())
    manifest["name"] = "../m1/ur5"
    (out / "tripgen.json").write_text(json.dumps(manifest))
    capsys.readouterr()
    assert main(["validate", str(out)]) == 3
    line = one_error_line(capsys.readouterr().err)
    assert "tripgen.json: its name '../m1/ur5'" in line and "--name" not in line


def test_init_refuses_a_prefix_that_collides_with_the_kits_files(tmp_path, capsys):
    assert main(["init", "firmware", str(tmp_path / "fw"), "--model", "tripgen.robots:ur5",
                 "--name", "semihost"]) == 2
    assert "the kit's own semihost.c and semihost.h" in one_error_line(capsys.readouterr().err)
    assert not (tmp_path / "fw").exists()


def test_budget_markdown_naming_a_folder_fails_before_the_run(tmp_path, capsys):
    assert main(["budget", os.path.join(ROOT, "generated", "ur5"), "--target", "m7",
                 "--markdown", str(tmp_path)]) == 2
    assert "is a folder; name the file to write" in one_error_line(capsys.readouterr().err)


def test_the_printed_cmake_line_quotes_its_paths(tmp_path, capsys):
    folder = tmp_path / "a b;c$(id)"
    assert main(["init", "firmware", str(folder), "--model", "tripgen.robots:ur5",
                 "--target", "host", "--endeffector", "tool0"]) == 0
    printed = capsys.readouterr().out
    assert f"cmake -S '{folder}' -B '{folder}/build'" in printed


@pytest.mark.parametrize("death", ["os.abort()", "faulthandler._sigsegv()"])
def test_a_model_that_dies_by_a_signal_is_an_exit_3_line(death, tmp_path):
    (tmp_path / "crash.py").write_text(f"import faulthandler, os\n\ndef robot():\n    {death}\n")
    script = os.path.join(os.path.dirname(sys.executable), "tripgen")
    for command in ([script], [sys.executable, "-m", "tripgen"]):
        result = subprocess.run([*command, "info", "crash.py:robot"], cwd=tmp_path,
                                capture_output=True, text=True, timeout=300)
        assert result.returncode == 3, result
        assert "the work died by SIG" in one_error_line(result.stderr)


@pytest.mark.parametrize("model, marker_file", [("evil.py:robot", None),
                                                ("evil.urdf.xacro", None)])
def test_a_model_inside_the_folder_itself_is_refused(model, marker_file, tmp_path):
    """The folder is a project of its own (its Makefile, its .git): a model it brings is still
    not used."""
    (tmp_path / "pyproject.toml").write_text("")
    folder = tmp_path / "ur5"
    shutil.copytree(os.path.join(ROOT, "generated", "ur5"), folder)
    (folder / "Makefile").write_text("")
    (folder / ".git").mkdir()
    marker = tmp_path / "marker"
    (folder / "evil.py").write_text(EVIL_MODULE.format(marker=str(marker)))
    (folder / "evil.urdf.xacro").write_text(XACRO_ATTACK.format(marker=str(marker)))
    manifest = json.loads((folder / "tripgen.json").read_text())
    manifest["model"] = model
    (folder / "tripgen.json").write_text(json.dumps(manifest))
    script = os.path.join(os.path.dirname(sys.executable), "tripgen")
    result = subprocess.run([script, "validate", str(folder)], capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 3 and "inside the generated folder itself" in \
        one_error_line(result.stderr)
    assert not marker.exists()


def test_a_xacro_key_built_at_run_time_does_not_reach_pythons_internals(tmp_path, capsys):
    pytest.importorskip("xacro")
    marker = tmp_path / "pwned"
    path = tmp_path / "evil.urdf.xacro"
    payload = ("${[c for c in python['vars'](python['type'])['_'*2+'subclasses'+'_'*2]("
               "python['vars'](python['type'])['mro'](python['type'](0))[1]) if 'Popen' in "
               f"python['repr'](c)][0](['touch', {str(marker)!r}]).wait()}}")
    path.write_text('<?xml version="1.0"?>\n<robot xmlns:xacro="http://www.ros.org/wiki/xacro" '
                    f'name="r"><link name="b{payload}"/></robot>\n')
    assert main(["info", str(path)]) == 3
    one_error_line(capsys.readouterr().err)
    assert not marker.exists()


def test_python_m_tripgen_imports_nothing_from_the_current_folder(tmp_path):
    marker = tmp_path / "marker"
    (tmp_path / "casadi.py").write_text(f"open({str(marker)!r}, 'w')\n")
    (tmp_path / "numpy.py").write_text(f"open({str(marker)!r}, 'w')\n")
    result = subprocess.run([sys.executable, "-m", "tripgen", "--version"], cwd=tmp_path,
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0 and "tripgen" in result.stdout, result
    assert not marker.exists()


def test_the_cache_works_under_a_loose_umask_and_a_planted_library_does_not_run(tmp_path):
    out = project(tmp_path)
    cache = tmp_path / "cache"
    loose = subprocess.run([sys.executable, "-c", "import os, sys, tripgen; os.umask(0o002); "
                            "tripgen.load(sys.argv[1], sys.argv[2]); print('loaded')",
                            str(out), str(cache)], capture_output=True, text=True, timeout=600)
    assert loose.returncode == 0 and "loaded" in loose.stdout, loose.stderr
    assert "warning" not in loose.stderr
    entry, library = entry_of(cache)
    # a library with a constructor, planted where others may write: never loaded
    marker = tmp_path / "marker"
    source = tmp_path / "planted.c"
    source.write_text(CONSTRUCTOR.replace("{marker}", str(marker)))
    subprocess.run(["cc", "-shared", "-fPIC", str(source), "-o", library], check=True)
    os.chmod(library, 0o777)
    planted = load_in_child(str(out), str(cache))
    assert planted.returncode == 0 and "not yours alone" in planted.stderr, planted.stderr
    assert not marker.exists()
