"""``tripgen budget``: per generated function, its code bytes, worst-case stack and instructions
per call on a Cortex-M under qemu, and whether a float build pulls in double-precision runtime.

How each figure is measured:

* code bytes: the growth of a minimal image (``-Os``, ``-ffunction-sections``,
  ``--gc-sections``, newlib nano) when the function is referenced, so it includes its kernels and
  the libm it pulls in;
* stack bytes: the stack painted before one call, the deepest word it changed after it;
* instructions: SysTick ticks of that call under ``qemu -icount shift=0`` (one tick of the
  virtual clock per instruction), converted with the ticks of a loop of known length: exact to
  one SysTick tick (40 instructions on the mps2 boards);
* their distribution: the same call at each of ``vectors.BUDGET_SAMPLES`` seeded states within
  the limits that the mechanism takes (its ``actuated_to_virtual`` OK; an IK, ik_all, ik_nearest
  at the FK of the state, the IK from zeros; a tracked call as the third sample of a loop there;
  virtual_to_actuated at the state's virtual state) -- median, p99 (nearest rank) and maximum;
* the numeric IK's worst-case bound under the default options, from the runtime's loops
  (tgrt_ik.c): every attempt (1 + restarts) evaluates its step up to max_iterations + 1 times
  and, on a closed chain, in up to max_iterations of them closes the mechanism at up to
  max_halvings + 1 step lengths (each at most an FK's work):
  ``(1 + R) * ((I + 1) * ik_step + I * (H + 1) * fk)``, the last term on closed chains only,
  ik_step and fk each their largest count measured.

The image runs sandboxed, semihosting off, printing over the board's UART
(:mod:`tripgen.firmware.emulator`): a folder from elsewhere cannot reach the host through it.

Inputs: the reference state 1 and IK target 0 of the robot's vectors (from the Python model),
seed zeros, default options; a tracking call (closed chains) is the third sample of a control
loop.  The C support files are ``templates/firmware/`` (shipped in the wheel).
"""
import json
import os
import re
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor

from ..codegen.naming import c_sources
from ..errors import TripgenError
from .emulator import EmulatorError, run_image, uart_define
from .kit import linker_script, support_file
from .targets import TARGETS

DOUBLE_RUNTIME = re.compile(r"^(__aeabi_d\w+|__(add|sub|mul|div)df3|__(extendsf|truncdf)\w+|"
                            r"sin|cos|tan|atan2|atan|asin|acos|sqrt|fmin|fmax|floor|fmod|exp|log|"
                            r"pow|fabs)$")
BUDGET_TARGETS = ("m4f", "m7", "m0plus")
TOOLS = {"arm-none-eabi-gcc": "gcc-arm-none-eabi libnewlib-arm-none-eabi",
         "arm-none-eabi-size": "binutils-arm-none-eabi",
         "arm-none-eabi-nm": "binutils-arm-none-eabi", "qemu-system-arm": "qemu-system-arm"}
SUPPORT = ("startup.c", "semihost.c", "measure.c", "budget_main.c")
WARNINGS = ("-std=c99", "-Wall", "-Wextra", "-Wno-unused-parameter", "-Werror")


class BudgetError(TripgenError):
    """A budget cannot be measured: a tool is missing, or an image does not build or run."""


def require_tools():
    missing = [t for t in TOOLS if shutil.which(t) is None]
    if missing:
        packages = " ".join(sorted({p for t in missing for p in TOOLS[t].split()}))
        raise BudgetError(f"tripgen budget needs {', '.join(missing)}: apt-get install {packages}")


def measure(directory, target, build_dir=None, robot=None, allow_edited=False):
    """The budget rows (dicts) of every function of the generated ``directory`` on ``target``
    (``robot``: its model, if not the one its tripgen.json names). The folder must be what
    tripgen generates from the model (:mod:`tripgen.validate.trusted`; ``allow_edited``: build
    its C as it is)."""
    if target not in BUDGET_TARGETS:
        raise BudgetError(f"budget target must be one of {list(BUDGET_TARGETS)}, got {target!r}")
    require_tools()
    from ..validate.trusted import trusted_folder
    from ..validate.vectors import test_sources
    folder = trusted_folder(directory, robot, allow_edited)
    spec = folder.spec
    sources = test_sources(directory, folder=folder)
    with folder.sources() as generated:
        if build_dir is None:
            with tempfile.TemporaryDirectory(prefix=f"tripgen_budget_{spec.prefix}_") as scratch:
                return _measure(generated, target, spec, sources, scratch)
        os.makedirs(build_dir, exist_ok=True)
        return _measure(generated, target, spec, sources, build_dir)


def _measure(directory, target, spec, sources, build):
    info = TARGETS[target]
    p = spec.prefix
    for name, text in sources.items():
        _write(os.path.join(build, name), text)
    _write(os.path.join(build, "linker.ld"), linker_script(target))
    for name in SUPPORT + ("semihost.h", "measure.h"):
        _write(os.path.join(build, name), support_file(name))
    generated = [os.path.join(directory, name) for name in c_sources(p)]
    budget_c = os.path.join(build, f"{p}_budget.c")
    compile_flags = [*WARNINGS, "-Os", *info.flags, "-ffunction-sections", "-fdata-sections",
                     "-I", build, "-I", directory, f"-DROBOTS=X({p})", uart_define(info),
                     "--specs=nano.specs"]
    link_flags = [*info.flags, "-nostartfiles", "--specs=nano.specs", "-T",
                  os.path.join(build, "linker.ld"), "-Wl,--gc-sections"]
    # the support code and the generated C compiled once; each image differs in its budget.c
    # only (-DMEASURE), compiled and linked on every core
    # (budget_main.c: measuring all, -2, or referencing one function, any other value)
    main_c = os.path.join(build, "budget_main.c")
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        common = list(pool.map(lambda source: _object(build, compile_flags, source),
                               [os.path.join(build, name) for name in SUPPORT
                                if name != "budget_main.c"] + generated))
        mains = {mode: _object(build, [*compile_flags, f"-DMEASURE={mode}"], main_c,
                               f"budget_main_{-mode}.o") for mode in (-2, -1)}

        def image(index, name):
            measured = _object(build, [*compile_flags, f"-DMEASURE={index}"], budget_c,
                               f"{p}_budget_{name}.o")
            return _link(build, link_flags, [measured, mains[-2 if index == -2 else -1],
                                             *common], name)

        elf = image(-2, "budget")
    output = _run(info, elf)
    calibration = re.search(r"CALIBRATE (\d+) (\d+)", output)
    if not calibration:
        raise BudgetError(f"{directory}: the budget image printed no calibration:\n{output}")
    ticks, instructions = map(int, calibration.groups())
    if ticks == 0:
        raise BudgetError(f"qemu {info.machine}: SysTick did not count during the calibration "
                          f"loop; no instruction counts can be made there")
    per_tick = instructions / ticks
    measured = {m[0]: (int(m[1]), int(m[2]), int(m[3]))
                for m in re.findall(rf"BUDGET {p} (\w+) (\d+) (\d+) (-?\d+)", output)}
    samples = {}
    for name, count in re.findall(rf"SAMPLE {p} (\w+) (\d+)", output):
        samples.setdefault(name, []).append(round(int(count) * per_tick))
    names = re.findall(r'\bEND\("([^"]+)"\)', sources[f"{p}_budget.c"])
    sizes, symbols = {}, {}
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        images = dict(zip(range(-1, len(names)), pool.map(
            lambda index: image(index, f"size_{index}"), range(-1, len(names)))))
    for index, elf_of in images.items():
        sizes[index], symbols[index] = _text_size(elf_of), _defined_symbols(elf_of)
    rows = []
    for index, name in enumerate(names):
        if name not in measured:
            raise BudgetError(f"{directory}: the budget image did not measure {name}:\n{output}")
        ticks_call, stack, status = measured[name]
        double = sorted(s for s in symbols[index] - symbols[-1] if DOUBLE_RUNTIME.match(s))
        rows.append({"target": target, "robot": p, "real": spec.real, "function": f"{p}_{name}",
                     "code": sizes[index] - sizes[-1], "stack": stack,
                     "instructions": round(ticks_call * per_tick), "status": status,
                     "double": double, "resolution": per_tick,
                     **distribution(samples.get(name, []))})
    _bounds(rows, spec)
    return rows


def distribution(counts):
    """``{"samples", "median", "p99", "max"}`` of instruction counts (p99: nearest rank)."""
    if not counts:
        return {"samples": 0, "median": None, "p99": None, "max": None}
    ordered = sorted(counts)
    n = len(ordered)
    median = ordered[n // 2] if n % 2 else (ordered[n // 2 - 1] + ordered[n // 2]) // 2
    return {"samples": n, "median": median, "p99": ordered[max(0, -(-99 * n // 100) - 1)],
            "max": ordered[-1]}


def _bounds(rows, spec):
    """Each numeric IK row's worst-case bound under the default options (``None`` elsewhere)."""
    from ..constants import IK_DEFAULTS
    defaults = IK_DEFAULTS[spec.real]
    by_function = {row["function"]: row for row in rows}
    closes = {ee.name: ee.nvc > 0 for ee in spec.endeffectors}
    for row in rows:
        row["bound"] = None
    for entry in spec.entry_points:
        if entry.kind not in ("ik", "track_ik"):
            continue
        step = by_function.get(spec.entry("ik_step", entry.owner).name)
        fk = by_function.get(spec.entry("fk", entry.owner).name)
        if step is None or fk is None:
            continue
        largest = lambda row: max(row["instructions"], row["max"] or 0)  # noqa: E731
        iterations, halvings = defaults["max_iterations"], defaults["max_halvings"]
        by_function[entry.name]["bound"] = (1 + defaults["max_restarts"]) * (
            (iterations + 1) * largest(step) +
            (iterations * (halvings + 1) * largest(fk) if closes[entry.owner] else 0))


def _write(path, text):
    with open(path, "w", encoding="utf-8") as handle:
        handle.write(text)


def _object(build, flags, source, name=None):
    obj = os.path.join(build, name or os.path.basename(source) + ".o")
    result = subprocess.run(["arm-none-eabi-gcc", *flags, "-c", source, "-o", obj],
                            capture_output=True, text=True)
    if result.returncode:
        raise BudgetError(f"{source} does not build for the budget image:\n"
                          f"{result.stderr[-3000:]}")
    return obj


def _link(build, flags, objects, name):
    elf = os.path.join(build, f"{name}.elf")
    result = subprocess.run(["arm-none-eabi-gcc", *flags, *objects, "-lm", "-lc", "-o", elf],
                            capture_output=True, text=True)
    if result.returncode:
        raise BudgetError(f"the budget image {name} does not link:\n{result.stderr[-3000:]}")
    return elf


def _run(info, elf):
    try:
        status, output = run_image(info, elf, icount=True, timeout=300)
    except EmulatorError as exc:
        raise BudgetError(str(exc)) from None
    if status:
        raise BudgetError(f"{elf}: the budget image failed on qemu {info.machine} (exit "
                          f"{status}):\n{output[-3000:]}")
    return output


def _text_size(elf):
    output = subprocess.run(["arm-none-eabi-size", "-A", elf], capture_output=True, text=True,
                            check=True).stdout
    return sum(int(line.split()[1]) for line in output.splitlines()
               if line.startswith((".text", ".ARM.exidx", ".data")))


def _defined_symbols(elf):
    output = subprocess.run(["arm-none-eabi-nm", "--defined-only", elf], capture_output=True,
                            text=True, check=True).stdout
    return {line.split()[-1] for line in output.splitlines() if line.strip()}


COLUMNS = ("target", "function", "code bytes", "stack bytes", "instructions (reference)",
           "median", "p99", "max", "worst-case bound", "status",
           "double-precision runtime (none allowed in float)")


def _count(value):
    return "-" if value is None else str(value)


def _cells(row):
    return [row["target"], row["function"], str(row["code"]),
            str(row["stack"]) if row["stack"] else "< 48", str(row["instructions"]),
            _count(row.get("median")), _count(row.get("p99")), _count(row.get("max")),
            _count(row.get("bound")), str(row["status"]),
            ", ".join(row["double"]) if row["double"] else "none"]


def markdown(rows):
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    for row in rows:
        cells = _cells(row)
        cells[1] = f"`{cells[1]}`"
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def text_table(rows):
    cells = [["target", "function", "code bytes", "stack bytes", "reference", "median", "p99",
              "max", "bound", "status", "double runtime"]] + [_cells(r) for r in rows]
    widths = [max(len(line[i]) for line in cells) for i in range(len(cells[0]))]
    right = set(range(2, 10))
    return "\n".join("  ".join(c.rjust(w) if i in right else c.ljust(w)
                               for i, (c, w) in enumerate(zip(line, widths))).rstrip()
                     for line in cells)


def float_pulls_double(rows):
    """The functions of float builds that pull in double-precision runtime."""
    return [r["function"] for r in rows if r["real"] == "float" and r["double"]]


def resolution(rows):
    """What the counts are, in one sentence: instructions executed (qemu -icount), read in
    SysTick ticks (40 instructions on the mps2 boards, 62.5 on the micro:bit), at the reference
    inputs and over the seeded samples; the numeric IK's bound from the limits in force."""
    per_target = {}
    for row in rows:
        per_target[row["target"]] = row["resolution"]
    from ..constants import IK_DEFAULTS
    samples = max((row.get("samples") or 0 for row in rows), default=0)
    defaults = IK_DEFAULTS["double"]
    return ("Instructions are those executed under qemu -icount, read in SysTick ticks of " +
            ", ".join(f"{value:g} ({target})" for target, value in per_target.items()) +
            " instructions: once at the reference state and target (IK from zeros), and as "
            f"median, p99 and maximum over up to {samples} seeded states within the limits "
            "that the mechanism takes; the numeric IK's worst-case bound is (1 + restarts) x "
            "((iterations + 1) x its largest step, plus on a closed chain iterations x "
            "(halvings + 1) x the largest FK) at the default limits "
            f"({defaults['max_iterations']} iterations, "
            f"{defaults['max_restarts']} restarts, {defaults['max_halvings']} halvings).")


def summary(rows):
    pulled = float_pulls_double(rows)
    if not any(r["real"] == "float" for r in rows):
        text = "Double builds: the double-precision runtime is theirs to use."
    elif not pulled:
        text = "Float images pull in no double-precision runtime."
    else:
        text = f"**Float images pull in double-precision runtime: {', '.join(pulled)}.**"
    return f"{text} {resolution(rows)}" if rows else text


def to_json(rows):
    return json.dumps(rows, indent=1, sort_keys=True) + "\n"
