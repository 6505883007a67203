"""The README is a front door that stays true (issue 27): at most about 250 lines; every command
block runs in a fresh folder (with the shipped UR5's description as the user's arm.urdf) and its
Python block after them; its CMake block builds with this checkout's editable install (and, in
test_build_glue, with a wheel); every figure is quoted from the file it names; the guide's C API
page is the table's; each message of the troubleshooting page is one tripgen still prints."""
import os
import re
import shutil
import subprocess
import sys

from conftest import need_tools

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
README = os.path.join(ROOT, "README.md")
UR5 = os.path.join(ROOT, "tripgen", "robots", "ur5.urdf")
BLOCK = re.compile(r"(<!-- readme-test: skip[^>]*-->\n)?```(\w+)\n(.*?)```", re.S)


def readme():
    with open(README, encoding="utf-8") as handle:
        return handle.read()


def blocks(language):
    """The README's ```language blocks, without those marked <!-- readme-test: skip ... -->."""
    return [body for skip, lang, body in BLOCK.findall(readme()) if lang == language and not skip]


def fresh_env(tmp_path):
    """A newcomer's shell: a fresh HOME and nothing of ours but the tests' build cache and its
    flags (conftest), so the extensions of the shipped examples are built once per suite."""
    return {"PATH": f"{os.path.dirname(sys.executable)}:/usr/local/bin:/usr/bin:/bin",
            "HOME": str(tmp_path), "LANG": "C.UTF-8",
            **{name: os.environ[name] for name in ("TRIPGEN_CACHE_DIR", "TRIPGEN_CFLAGS")}}


def run(command, cwd, env, timeout=900):
    result = subprocess.run(["bash", "-euo", "pipefail", "-c", command], cwd=cwd, env=env,
                            capture_output=True, text=True, timeout=timeout)
    assert result.returncode == 0, f"$ {command}\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}"
    return result.stdout + result.stderr


def test_the_readme_is_a_front_door_with_its_guide():
    text = readme()
    assert len(text.splitlines()) <= 250
    for page in re.findall(r"\]\((docs/[\w.-]+\.md)\)", text):
        assert os.path.isfile(os.path.join(ROOT, page)), page
    index = open(os.path.join(ROOT, "docs", "README.md"), encoding="utf-8").read()
    for page in os.listdir(os.path.join(ROOT, "docs")):
        assert page == "README.md" or f"]({page})" in index, f"docs/{page} not in the guide's index"


def test_every_relative_link_of_the_readme_and_the_guide_resolves():
    pages = [README] + [os.path.join(ROOT, "docs", name)
                        for name in os.listdir(os.path.join(ROOT, "docs"))]
    for page in pages:
        text = open(page, encoding="utf-8").read()
        for link in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
            if "://" in link:
                continue
            target = os.path.normpath(os.path.join(os.path.dirname(page), link))
            assert os.path.exists(target), f"{os.path.relpath(page, ROOT)}: {link}"


def test_every_figure_is_quoted_from_the_file_it_names():
    text = readme()
    table = text[text.index("<!-- readme-figures -->"):text.index("<!-- /readme-figures -->")]
    rows = [line for line in table.splitlines() if line.startswith("| ") and "](" in line]
    assert len(rows) >= 5
    for row in rows:
        what, figure, source = [cell.strip() for cell in row.strip("|").split("|")]
        path = re.search(r"\]\(([^)]+)\)", source).group(1)
        content = open(os.path.join(ROOT, path), encoding="utf-8").read()
        name = re.search(r"`(\w+)`", what)
        if name and name.group(1) in content:   # a function's row: the figure is in that row
            line = next(line for line in content.splitlines() if f"`{name.group(1)}`" in line)
            assert re.search(rf"\|\s*{re.escape(figure)}\s*\|", line), (row, line)
        else:
            assert re.search(rf"\|\s*{re.escape(figure)}\s*\|", content), row


def test_the_commands_and_python_run_in_a_fresh_folder(tmp_path):
    need_tools("gcc", "cmake", "arm-none-eabi-gcc", "qemu-system-arm")
    work = tmp_path / "work"
    work.mkdir()
    shutil.copy(UR5, work / "arm.urdf")
    env = fresh_env(tmp_path)
    commands = blocks("sh")
    assert len(commands) >= 2
    output = "".join(run(block, work, env) for block in commands)
    assert re.search(r"\b0 failed", output) and "ik tool0: status 0" in output
    (work / "readme.py").write_text(blocks("python")[0] + "\nassert reached and len(solutions) >= 1 and result.converged"
                                    "\nprint('python ok')\n")
    assert "python ok" in run(f"{sys.executable} readme.py", work, env)


def test_make_demo_generates_and_validates_the_shipped_arm(tmp_path):
    """The quick start's first command (its second, make test, is what CI runs)."""
    skipped = BLOCK.findall(readme())[0]
    assert skipped[0] and "make demo" in skipped[2] and "make test" in skipped[2]
    output = run(f"make demo BIN={os.path.dirname(sys.executable)}", ROOT, fresh_env(tmp_path))
    assert "shoulder_pan_joint" in output and re.search(r"\b0 failed", output)


def test_the_cmake_block_builds_with_the_editable_install(tmp_path):
    need_tools("gcc", "cmake")
    build_readme_cmake_project(tmp_path, sys.prefix)


def build_readme_cmake_project(tmp_path, venv):
    """The README's CMakeLists.txt as written, with the shipped UR5 as arm.urdf and a main.c
    that calls its FK, configured from a fresh shell with -DCMAKE_PREFIX_PATH=venv."""
    project = tmp_path / "readme-cmake"
    project.mkdir()
    (project / "CMakeLists.txt").write_text(blocks("cmake")[0])
    shutil.copy(UR5, project / "arm.urdf")
    (project / "main.c").write_text(
        '#include <stdio.h>\n#include "arm.h"\nint main(void) {\n'
        '    arm_real_t q[ARM_NQ] = {0}, pose[16];\n'
        '    int status = arm_fk_tool0(q, pose);\n'
        '    printf("fk status %d x %.3f\\n", status, (double)pose[12]);\n'
        '    return status;\n}\n')
    env = {"PATH": "/usr/local/bin:/usr/bin:/bin", "HOME": str(tmp_path)}
    run(f"cmake -S . -B build -DCMAKE_PREFIX_PATH={venv}", project, env)
    assert "tripgen: generating arm" in run("cmake --build build", project, env)
    assert "fk status 0 x -0.817" in run("./build/my_firmware", project, env)


def test_the_c_api_page_is_the_table():
    from tripgen.codegen.api_doc import render
    with open(os.path.join(ROOT, "docs", "c-api.md"), encoding="utf-8") as handle:
        assert handle.read() == render(), \
            "docs/c-api.md is stale: python -m tripgen.codegen.api_doc docs/c-api.md"


def test_the_troubleshooting_messages_are_tripgens():
    from tripgen.constants import Status
    page = open(os.path.join(ROOT, "docs", "troubleshooting.md"), encoding="utf-8").read()
    messages = re.findall(r"^### `(.+)`$", page, re.M)
    assert len(messages) >= 10
    sources = ""
    for folder in ("tripgen", "templates"):
        for dirpath, _, names in os.walk(os.path.join(ROOT, folder)):
            for name in names:
                if name.endswith((".py", ".j2", ".cmake", ".mk", ".c", ".h")):
                    with open(os.path.join(dirpath, name), encoding="utf-8") as handle:
                        sources += handle.read()
    sources = re.sub(r'"\s*\n\s*f?"', "", sources)   # Python's adjacent string literals joined
    for message in messages:
        if message.startswith("ERR_"):
            assert message in Status.__members__, message
        elif message == "the following arguments are required: model":   # argparse's words
            result = subprocess.run([sys.executable, "-m", "tripgen", "generate"],
                                    capture_output=True, text=True)
            assert message in result.stderr
        elif message == "module 'tripgen' has no attribute 'load'":       # Python's words
            continue
        else:
            plain = re.sub(r"\{[^}]*\}", "", message)
            assert plain in re.sub(r"\{[^}]*\}", "", sources), message
