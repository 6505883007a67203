"""Build and run the firmware tests of the generated example robots.

    python firmware_tests/build.py host      # gcc, -fsanitize=address,undefined
    python firmware_tests/build.py valgrind  # gcc, under valgrind memcheck
    python firmware_tests/build.py m4f       # Cortex-M4F (float robots) under qemu mps2-an386
    python firmware_tests/build.py m7        # Cortex-M7 (double robots) under qemu mps2-an500
    python firmware_tests/build.py fuzz [--calls N] [--seed S]   # random and hostile inputs, ASan/UBSan
    python firmware_tests/build.py all       # host, valgrind, m4f, m7 and fuzz

Each run prints the harness's output, which ends with "N passed, N failed"; the exit status is
non-zero if a test failed or a tool is missing.  Missing tools are named with the package that
provides them.  Everything is built in --build (default build/firmware), never in the source tree.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys

from tripgen.robots.examples import PREFIXES

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
GENERATED = os.path.join(ROOT, "generated")
# startup code, semihosting and linker scripts: those `tripgen init firmware` ships
FIRMWARE = os.path.join(ROOT, "templates", "firmware")

# generated folder -> prefix: every example of tripgen.robots.examples
HOST_ROBOTS = dict(PREFIXES)
TARGETS = {
    # two different robots linked into one image per target (CPU flags and qemu board:
    # tripgen.firmware.targets)
    # (and the Panda: the closed-form IK of a 7R arm with one joint given, on both)
    "m4f": {"robots": {f: PREFIXES[f] for f in ("ur5_float", "triped_leg_float", "panda_float")}},
    "m7": {"robots": {f: PREFIXES[f] for f in ("ur5", "triped_leg", "excavator_closure",
                                               "panda")}},
}
TOOLS = {"gcc": "gcc", "valgrind": "valgrind", "arm-none-eabi-gcc": "gcc-arm-none-eabi",
         "qemu-system-arm": "qemu-system-arm"}
WARNINGS = ["-std=c99", "-Wall", "-Wextra", "-Wno-unused-parameter", "-Werror"]
SANITIZE = ["-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer"]


class MissingTool(RuntimeError):
    pass


def require(*tools):
    missing = [t for t in tools if shutil.which(t) is None]
    if missing:
        packages = " ".join(sorted({TOOLS[t] for t in missing}))
        raise MissingTool(f"missing {', '.join(missing)}: install with `apt-get install {packages}`"
                          f" (libnewlib-arm-none-eabi too for the Cortex-M runs)")


def prepare(build, robots, generated=GENERATED):
    """Write each robot's vectors and test source into build/<folder>; returns the C sources."""
    from tripgen.validate.vectors import test_sources
    sources = []
    for folder, prefix in robots.items():
        out = os.path.join(build, folder)
        os.makedirs(out, exist_ok=True)
        for name, text in test_sources(os.path.join(generated, folder)).items():
            with open(os.path.join(out, name), "w", encoding="utf-8") as handle:
                handle.write(text)
        sources += [os.path.join(out, f"{prefix}_test.c"), *robot_sources(generated, folder, prefix)]
    return sources


# the object files of generated folders' C, kept by what they are compiled from
# (tripgen.validate.objects, the store the cffi builds use): the host tests and the fuzz harness
# compile the same files under the same sanitizer flags, so a fresh CI machine compiles each once
OBJECTS_ROOT = os.path.join(ROOT, "build")


def link(flags, generated_sources, other_sources, defines, exe):
    """``(code, output)`` of building ``exe``: the generated folders' sources with ``flags`` (and
    their own folder's headers: one object serves every build of these flags), the others
    (harness, tests) with ``defines`` too (include folders, macros), each through the object
    store, in parallel."""
    from tripgen.validate import objects
    out = os.path.join(os.path.dirname(exe), "objects")
    os.makedirs(out, exist_ok=True)
    compiled = []
    for sources, extra in ((generated_sources, []), (other_sources, defines)):
        # (anywhere: an edited copy of a folder compiles only the files that differ)
        results = objects.compile_all(["gcc"], [*flags, *extra], sources, OBJECTS_ROOT, out,
                                      lambda message: print(message, file=sys.stderr),
                                      anywhere=True)
        for source, (obj, _, result) in zip(sources, results):
            if result is not None and result.returncode:
                return result.returncode, \
                    f"$ gcc ... -c {source}\n{result.stdout}{result.stderr}"
            compiled.append(obj)
    return run(["gcc", *flags, *compiled, "-lm", "-o", exe])


def robot_sources(generated, folder, prefix):
    """The .c files of one generated folder."""
    from tripgen.codegen.naming import c_sources
    return [os.path.join(generated, folder, name) for name in c_sources(prefix)]


def includes(build, robots, generated=GENERATED):
    flags = ["-I", HERE, "-I", FIRMWARE]
    for folder in robots:
        flags += ["-I", os.path.join(generated, folder), "-I", os.path.join(build, folder)]
    return flags


def robots_macro(robots):
    return "-DROBOTS=" + " ".join(f"X({prefix})" for prefix in robots.values())


def run(command, timeout=600):
    print("$ " + " ".join(command), flush=True)
    result = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    output = result.stdout + result.stderr
    return result.returncode, output


def host(build, sanitize=True, robots=None, generated=GENERATED):
    """The firmware tests on the host (``robots``: ``{folder: prefix}`` in ``generated``;
    default the example robots), under ASan/UBSan or valgrind."""
    require("gcc", *([] if sanitize else ["valgrind"]))
    build = os.path.join(build, "host" if sanitize else "valgrind")
    robots = robots or HOST_ROBOTS
    sources = prepare(build, robots, generated)
    exe = os.path.join(build, "tests")
    flags = [*WARNINGS, "-O1", "-g", *(SANITIZE if sanitize else [])]
    ours = [s for s in sources if s.startswith(os.path.join(generated, ""))]
    code, output = link(flags, ours, [os.path.join(HERE, "main.c"), os.path.join(HERE, "harness.c"),
                                      os.path.join(FIRMWARE, "semihost.c"),
                                      *(s for s in sources if s not in ours)],
                        [*includes(build, robots, generated), robots_macro(robots)], exe)
    if code:
        return code, output
    command = [exe] if sanitize else ["valgrind", "--error-exitcode=99", "--leak-check=full",
                                      "--track-origins=yes", "-q", exe]
    return run(command)


def cross_compile(build, target, robots, main_sources, extra_flags=(), name="tests"):
    from tripgen.firmware.kit import linker_script
    from tripgen.firmware.targets import TARGETS as CPUS
    require("arm-none-eabi-gcc")
    os.makedirs(build, exist_ok=True)
    linker = os.path.join(build, f"{target}.ld")
    with open(linker, "w", encoding="utf-8") as handle:
        handle.write(linker_script(target))
    from tripgen.firmware.emulator import uart_define
    exe = os.path.join(build, f"{name}.elf")
    command = ["arm-none-eabi-gcc", *WARNINGS, "-Os", *CPUS[target].flags, "-ffunction-sections",
               "-fdata-sections", uart_define(CPUS[target]), *extra_flags,
               *includes(build, robots), *main_sources,
               os.path.join(FIRMWARE, "startup.c"), os.path.join(FIRMWARE, "semihost.c"),
               os.path.join(HERE, "harness.c"), "-nostartfiles", "--specs=nano.specs",
               "-T", linker, "-Wl,--gc-sections", "-lm", "-lc", "-o", exe]
    code, output = run(command)
    return code, output, exe


def qemu(target, elf, icount=False):
    """``(exit status, output)`` of an image on ``target``'s board, sandboxed
    (tripgen.firmware.emulator: semihosting off, text over the UART)."""
    from tripgen.firmware.emulator import EmulatorError, command, run_image
    from tripgen.firmware.targets import TARGETS as CPUS
    require("qemu-system-arm")
    print("$ " + " ".join(command(CPUS[target], elf, icount)), flush=True)
    try:
        return run_image(CPUS[target], elf, icount, timeout=120)
    except EmulatorError as exc:
        return 1, str(exc)


def cortex(build, target):
    require("arm-none-eabi-gcc", "qemu-system-arm")
    build = os.path.join(build, target)
    robots = TARGETS[target]["robots"]
    sources = prepare(build, robots)
    code, output, elf = cross_compile(build, target, robots,
                                      [robots_macro(robots), os.path.join(HERE, "main.c"),
                                       *sources])
    if code:
        return code, output
    return qemu(target, elf)


FUZZ_CALLS = 100000   # per robot; CI runs this many, `make fuzz` more


def fuzz(build, calls=FUZZ_CALLS, seed=1, robots=None, generated=GENERATED, harness=GENERATED):
    """The fuzzing harness of the example robots (default: all; or a list of their folders, or
    ``{folder: prefix}`` of others) under ASan/UBSan (see fuzz.h): the C of the folders in
    ``generated``, the harness rendered from those in ``harness`` (the folders as tripgen wrote
    them, where ``generated`` holds edited copies)."""
    from tripgen.validate.vectors import fuzz_source
    require("gcc")
    build = os.path.join(build, "fuzz")
    if not isinstance(robots, dict):
        robots = {f: HOST_ROBOTS[f] for f in (robots or HOST_ROBOTS)}
    harnesses, ours = [], []
    for folder, prefix in robots.items():
        out = os.path.join(build, folder)
        os.makedirs(out, exist_ok=True)
        name, text = fuzz_source(os.path.join(harness, folder))
        with open(os.path.join(out, name), "w", encoding="utf-8") as handle:
            handle.write(text)
        harnesses.append(os.path.join(out, name))
        ours += robot_sources(generated, folder, prefix)
    exe = os.path.join(build, "fuzz")
    code, output = link([*WARNINGS, "-O1", "-g", *SANITIZE], ours,
                        [os.path.join(HERE, "fuzz_main.c"), os.path.join(HERE, "fuzz.c"),
                         *harnesses],
                        [*includes(build, robots, generated), robots_macro(robots)], exe)
    if code:
        return code, output
    return run([exe, str(calls), str(seed)], timeout=3600)


def calls_per_kind(output, generated=GENERATED):
    """``{kind: [calls, OK]}`` over the robots of a fuzz run's output (its per-function lines,
    each function's kind from its folder's table of entry points)."""
    kinds = {}
    for folder, prefix in HOST_ROBOTS.items():
        manifest = os.path.join(generated, folder, "tripgen.json")
        if os.path.exists(manifest):
            with open(manifest, encoding="utf-8") as handle:
                kinds.update({row["name"]: row["kind"]
                              for row in json.load(handle)["entry_points"]})
    totals = {}
    for function, calls, ok in re.findall(r"^  entry \S+ (\S+) (\d+) calls (\d+) OK$", output,
                                          re.M):
        total = totals.setdefault(kinds.get(function, "?"), [0, 0])
        total[0] += int(calls)
        total[1] += int(ok)
    return totals


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("what", choices=["host", "valgrind", "m4f", "m7", "fuzz", "all"])
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "firmware"))
    parser.add_argument("--calls", type=int, default=FUZZ_CALLS,
                        help="fuzz: generated-function calls per robot")
    parser.add_argument("--seed", type=int, default=1, help="fuzz: the random seed")
    parser.add_argument("--robot", action="append", choices=sorted(HOST_ROBOTS),
                        help="fuzz: only this example (repeatable)")
    args = parser.parse_args(argv)
    steps = ["host", "valgrind", "m4f", "m7", "fuzz"] if args.what == "all" else [args.what]
    status = 0
    for step in steps:
        try:
            if step in ("host", "valgrind"):
                code, output = host(args.build, sanitize=step == "host")
            elif step == "fuzz":
                code, output = fuzz(args.build, args.calls, args.seed, args.robot)
            else:
                code, output = cortex(args.build, step)
        except MissingTool as exc:
            print(f"{step}: {exc}")
            status = status or 2
            continue
        print(output, end="" if output.endswith("\n") else "\n")
        if step == "fuzz":
            print("calls per kind of function (all robots):")
            for kind, (calls, ok) in sorted(calls_per_kind(output).items()):
                print(f"  {kind:<26} {calls:>10} calls {ok:>10} OK")
        print(f"{step}: {'ok' if code == 0 else f'FAILED (exit {code})'}")
        status = status or code
    return status


if __name__ == "__main__":
    sys.exit(main())
