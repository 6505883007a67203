"""The firmware budget: per generated function, code size and stack on the Cortex-M4F (float) and
the Cortex-M7 (double), instructions per call under qemu -icount, and a check that float images
pull in no double-precision runtime.

    python firmware_tests/budget.py [--out firmware_tests/BUDGET.md]

Code size is measured as the growth of a minimal image (-Os, -ffunction-sections, --gc-sections)
when the function is referenced, so it includes its kernels and the libm it pulls in.  Stack is
measured by painting the stack before one call and finding the deepest word it changed.  The
instruction count is SysTick ticks of that call under `qemu -icount shift=0`, converted with the
ticks of a loop of known length.  Inputs are the reference state 1 and IK target 0 of the robot's
vectors, seed zeros, default options; a tracking call (closed chains) is the third sample of a
control loop, its state tracked at 0.002 and then 0.001 rad (or m) from its q.
"""
import argparse
import os
import re
import subprocess
import sys

import build as firmware   # firmware_tests/build.py

HERE = firmware.HERE
BUDGET_ROBOTS = {"m4f": {"ur5_float": "ur5f", "triped_leg_float": "legf"},
                 "m7": {"ur5": "ur5", "triped_leg": "leg"}}
DOUBLE_RUNTIME = re.compile(r"^(__aeabi_d\w+|__(add|sub|mul|div)df3|__(extendsf|truncdf)\w+|"
                            r"sin|cos|tan|atan2|atan|asin|acos|sqrt|fmin|fmax|floor|fmod|exp|log|"
                            r"pow|fabs)$")


def text_size(elf):
    output = subprocess.run(["arm-none-eabi-size", "-A", elf], capture_output=True, text=True,
                            check=True).stdout
    return sum(int(line.split()[1]) for line in output.splitlines()
               if line.startswith((".text", ".ARM.exidx", ".data")))


def defined_symbols(elf):
    output = subprocess.run(["arm-none-eabi-nm", "--defined-only", elf], capture_output=True,
                            text=True, check=True).stdout
    return {line.split()[-1] for line in output.splitlines() if line.strip()}


def function_names(budget_source):
    return re.findall(r'END\("([^"]+)"\)', open(budget_source).read())


def measure(target, build):
    robots = BUDGET_ROBOTS[target]
    build = os.path.join(build, f"budget_{target}")
    firmware.prepare(build, robots)
    common = [os.path.join(HERE, "budget_main.c")]
    rows = []
    # stack and instructions: one image running everything
    sources = [os.path.join(build, folder, f"{p}_budget.c") for folder, p in robots.items()]
    generated = [source for folder, p in robots.items()
                 for source in firmware.robot_sources(firmware.GENERATED, folder, p)]
    code, output, elf = firmware.cross_compile(build, target, robots,
                                               [firmware.robots_macro(robots), *common, *sources,
                                                *generated], name="budget")
    if code:
        raise RuntimeError(output)
    code, output = firmware.qemu(target, elf, icount=True)
    if code:
        raise RuntimeError(output)
    ticks, instructions = map(int, re.search(r"CALIBRATE (\d+) (\d+)", output).groups())
    per_tick = instructions / ticks
    measured = {(m[0], m[1]): (int(m[2]), int(m[3]), int(m[4]))
                for m in re.findall(r"BUDGET (\w+) (\w+) (\d+) (\d+) (-?\d+)", output)}
    # code size: the growth of a minimal image when one function is referenced
    for folder, p in robots.items():
        single = {folder: p}
        budget_c = os.path.join(build, folder, f"{p}_budget.c")
        own = firmware.robot_sources(firmware.GENERATED, folder, p)
        sizes, symbols = {}, {}
        names = function_names(budget_c)
        for index in range(-1, len(names)):
            code, output, image = firmware.cross_compile(
                build, target, single, [firmware.robots_macro(single), f"-DMEASURE={index}",
                                        *common, budget_c, *own], name=f"size_{p}_{index}")
            if code:
                raise RuntimeError(output)
            sizes[index] = text_size(image)
            symbols[index] = defined_symbols(image)
        for index, name in enumerate(names):
            ticks_call, stack, status = measured[(p, name)]
            double = sorted(s for s in symbols[index] - symbols[-1] if DOUBLE_RUNTIME.match(s))
            rows.append({"target": target, "robot": p, "function": f"{p}_{name}",
                         "code": sizes[index] - sizes[-1], "stack": stack,
                         "instructions": round(ticks_call * per_tick), "status": status,
                         "double": double})
    return rows


def table(rows):
    lines = ["| target | function | code bytes | stack bytes | instructions per call | status | "
             "double-precision runtime (none allowed in float) |", "|---|---|---|---|---|---|---|"]
    for r in rows:
        double = ", ".join(r["double"]) if r["double"] else "none"
        stack = r["stack"] if r["stack"] else "< 48"
        lines.append(f"| {r['target']} | `{r['function']}` | {r['code']} | {stack} | "
                     f"{r['instructions']} | {r['status']} | {double} |")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(firmware.ROOT, "build", "firmware"))
    parser.add_argument("--out", default=os.path.join(HERE, "BUDGET.md"))
    args = parser.parse_args(argv)
    firmware.require("arm-none-eabi-gcc", "qemu-system-arm")
    rows = []
    for target in BUDGET_ROBOTS:
        rows += measure(target, args.build)
    float_double = [r for r in rows if r["target"] == "m4f" and r["double"]]
    text = ("# Firmware budget\n\n"
            "Generated by `python firmware_tests/budget.py` (see its docstring for how each figure "
            "is measured). M4F: `-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard`, float "
            "robots, qemu `mps2-an386`; M7: `-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard`, "
            "double robots, qemu `mps2-an500`; arm-none-eabi-gcc `-Os`, newlib nano.\n\n"
            + table(rows) + "\n\n"
            + ("Float images pull in no double-precision runtime.\n" if not float_double else
               f"**Float images pull in double-precision runtime: "
               f"{', '.join(r['function'] for r in float_double)}.**\n"))
    with open(args.out, "w", encoding="utf-8") as handle:
        handle.write(text)
    print(text)
    return 1 if float_double else 0


if __name__ == "__main__":
    sys.exit(main())
