"""MISRA C:2012 findings of cppcheck's MISRA addon on the C that tripgen writes
-> firmware_tests/MISRA.md, counted per rule and per writer, with the deviations.

    python firmware_tests/misra.py [--out firmware_tests/MISRA.md]      (make misra)
    python firmware_tests/misra.py --check                             (CI)

Needs cppcheck (Debian: apt-get install cppcheck; its addon misra.py).  cppcheck ships no rule
texts (MISRA's are licensed), so findings are named by rule number; the category of each rule
(Mandatory, Required, Advisory) is MISRA C:2012's.  Writers:
- the hand-written runtime (templates/runtime: the same code in every folder, each finding
  counted once),
- the API glue rendered from templates/c (per robot of generated/),
- the firmware kit of `tripgen init firmware` (main.c, startup.c, semihost.c, for a serial and a
  closed-chain robot: counted once per file and line),
- casadi's kernels (*_kernels.c, per robot).
Every Mandatory or Required finding must fall under a deviation below; --check fails where one
does not, and where the committed report is not what this run writes.
"""
import argparse
import collections
import concurrent.futures
import dataclasses
import fnmatch
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
GENERATED = os.path.join(ROOT, "generated")
REPORT = os.path.join(HERE, "MISRA.md")

# MISRA C:2012 (with amendments 1 and 2): the rules that are not Required
MANDATORY = {"9.1", "12.5", "13.6", "17.3", "17.4", "17.6", "19.1", "21.13", "21.17", "21.18",
             "21.19", "21.20", "22.2", "22.4", "22.5", "22.6"}
ADVISORY = {"1.2", "2.3", "2.4", "2.5", "2.6", "2.7", "4.2", "5.9", "8.7", "8.9", "8.11", "8.13",
            "10.5", "11.4", "11.5", "12.1", "12.3", "12.4", "13.3", "13.4", "15.1", "15.4", "15.5",
            "17.5", "17.8", "18.4", "18.5", "19.2", "20.1", "20.5", "20.10", "21.12"}
FINDING = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+): misra-c2012-(?P<rule>[\d.]+)$")
CPPCHECK = ["cppcheck", "--addon=misra", "--std=c99", "--enable=style", "-q",
            "--template={file}:{line}: {id}"]
# a generated folder is analysed in the one preprocessor configuration gcc compiles (the
# toolchains of embedded-notes.md are gcc's): casadi's kernels hold branches for Windows DLLs and
# other compilers, each of which cppcheck would analyse again (the same findings in all 9 folders,
# in 0.6 of the time); the kit's sources are analysed in every configuration
GCC_CONFIGURATION = ["-D__GNUC__"]

RUNTIME, API, KIT, KERNELS = "tripgen runtime", "tripgen API", "firmware kit", "casadi kernels"
WRITERS = (RUNTIME, API, KIT, KERNELS)
# the firmware kits analysed: (robot of tripgen.robots, target)
KITS = (("tripgen.robots:ur5", "m4f"), ("tripgen.robots:triped_leg", "m7"))
KIT_SOURCES = ("main.c", "startup.c", "semihost.c")


@dataclasses.dataclass(frozen=True)
class Deviation:
    """Findings of one rule by one writer (in the files matching ``files``) that stay, and why."""
    rule: str
    writer: str
    reason: str
    files: str = "*"

    def covers(self, writer, rule, name):
        return (self.writer == writer and self.rule == rule
                and fnmatch.fnmatch(name, self.files))


# casadi's kernels are adopted code (MISRA Compliance:2020): tripgen does not edit their
# statements, it checks them (generated C against the Python reference through cffi, fuzzing,
# firmware tests). Most findings are in the per-kernel queries (work sizes, names, sparsity) that
# tripgen's C never calls, which an image built with -ffunction-sections and --gc-sections drops.
KERNEL_REASON = {
    "2.2": "`0*sizeof(...)` in the work-size queries of kernels without work arrays",
    "8.4": "its helper `casadi_sq` is defined with external linkage and no declaration (the "
           "kernels' entry points are declared in `<p>_kernels.h`, which the file includes)",
    "10.4": "`int` constants times `sizeof` in the work-size queries",
    "11.9": "`0` as the null pointer in the output guards (`if (res[0]!=0) res[0][0]=a0;`)",
    "14.4": "pointers as conditions in the work-size queries (`if (sz_arg) *sz_arg = 1;`)",
    "16.6": "`switch (i) { default: return 0; }` in the name and sparsity queries of kernels "
            "without inputs or outputs of that kind",
}
DEVIATIONS = [Deviation(rule, KERNELS, f"casadi's generated code: {reason}.")
              for rule, reason in KERNEL_REASON.items()] + [
    Deviation("21.6", KIT, "semihost.c on a host (the kit's `host` target, not an MCU): its "
                           "output goes through stdio.", "semihost.c"),
    Deviation("21.8", KIT, "semihost.c on a host (the kit's `host` target, not an MCU): the "
                           "test program's status is returned with exit().", "semihost.c"),
]


def category(rule):
    return "Mandatory" if rule in MANDATORY else "Advisory" if rule in ADVISORY else "Required"


def rule_key(rule):
    return tuple(int(part) for part in rule.split("."))


def cppcheck(sources, include=None, flags=()):
    """``[(path, line, rule)]`` of cppcheck's MISRA addon on ``sources``."""
    result = subprocess.run(CPPCHECK + list(flags) + ([f"-I{include}"] if include else [])
                            + list(sources),
                            capture_output=True, text=True)
    if result.returncode != 0 or "Traceback" in result.stderr or "Bailing out" in result.stderr:
        raise SystemExit(f"misra: cppcheck failed on {sources[0]} ...:\n{result.stderr[-2000:]}")
    out = []
    for line in result.stderr.splitlines():
        match = FINDING.match(line.strip())
        if match:
            out.append((match["file"], int(match["line"]), match["rule"]))
    return out


def _manifest(folder):
    with open(os.path.join(folder, "tripgen.json"), encoding="utf-8") as handle:
        return json.load(handle)


def folder_findings(folder, runtime=True):
    """``[(writer, rule, file, line)]`` of one generated folder; runtime files are named without
    the robot's prefix (the same finding in every folder).

    ``runtime=False``: the runtime's sources are not analysed (another folder of the same
    precision analyses the same runtime) and none of its findings is kept. The one rule that
    spans files and reaches the folder's own files, 2.5 (a macro no file uses), is then decided
    as cppcheck decides it with the runtime: a macro of the folder's headers that a runtime file
    names is used."""
    prefix = _manifest(folder)["name"]
    # (on a copy: cppcheck writes its .dump and .ctu-info files beside the sources, and a
    # generated folder must hold what tripgen wrote only)
    with tempfile.TemporaryDirectory(prefix="misra_") as copy:
        for name in os.listdir(folder):
            if name.endswith((".c", ".h")):
                shutil.copy(os.path.join(folder, name), copy)
        own = {n for n in os.listdir(copy) if n.endswith(".c")
               and (runtime or not n.startswith(f"{prefix}_rt"))}
        findings = cppcheck(sorted(os.path.join(copy, n) for n in own), flags=GCC_CONFIGURATION)
        used = set()
        if not runtime:
            for name in os.listdir(copy):
                if name.startswith(f"{prefix}_rt") and name not in own:
                    with open(os.path.join(copy, name), encoding="utf-8") as handle:
                        used.update(re.findall(r"\b[A-Za-z_]\w*\b", handle.read()))
        headers = {}
        out = []
        for path, line, rule in findings:
            name = os.path.basename(path)
            if name == f"{prefix}_kernels.c":
                who, shown = KERNELS, name
            elif name.startswith(f"{prefix}_rt"):
                who, shown = RUNTIME, "tgrt" + name[len(prefix) + 3:]
            else:
                who, shown = API, name
            if not runtime and (who == RUNTIME or (rule == "2.5" and _defines(
                    headers, path, line) in used)):
                continue
            out.append((who, rule, shown, line))
        return out


def _defines(cache, path, line):
    """The macro that line ``line`` of ``path`` defines (None if it defines none)."""
    if path not in cache:
        with open(path, encoding="utf-8") as handle:
            cache[path] = handle.read().splitlines()
    match = re.match(r"\s*#\s*define\s+(\w+)", cache[path][line - 1])
    return match.group(1) if match else None


def kit_findings(model, target):
    """``[(writer, rule, file, line)]`` of the firmware kit's own sources for one robot."""
    with tempfile.TemporaryDirectory() as project:
        made = subprocess.run([sys.executable, "-m", "tripgen", "init", "firmware", project,
                               "--model", model, "--target", target, "--force"],
                              capture_output=True, text=True, cwd=ROOT)
        if made.returncode != 0:
            raise SystemExit(f"misra: tripgen init firmware failed:\n{made.stderr}")
        sources = [os.path.join(project, n) for n in KIT_SOURCES
                   if os.path.exists(os.path.join(project, n))]
        return [(KIT, rule, os.path.basename(path), line) for path, line, rule
                in cppcheck(sources, include=os.path.join(project, "kinematics"))
                if os.path.basename(path) in KIT_SOURCES]


def collect(folders, kits=KITS, full=False):
    """Every finding, the runtime's and the kit's once per file and line.

    The runtime is analysed in one folder per precision (``full``: in every folder): each
    folder holds the same runtime under its own prefix, and only its config header's sizes
    differ, which change none of its findings (all 9 folders of generated/ gave one set per
    precision when this was introduced, and the report was the same: `make misra` writes it
    from the full analysis, `--check` from this one, and a difference fails the check)."""
    first_of = {}
    for folder in folders:
        first_of.setdefault(_manifest(folder)["real"], folder)
    jobs = [(folder_findings, (folder, full or folder in first_of.values()))
            for folder in folders]
    jobs += [(kit_findings, kit) for kit in kits]
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        results = list(pool.map(lambda job: job[0](*job[1]), jobs))
    seen, out = set(), []
    for finding in (f for result in results for f in result):
        if finding[0] in (RUNTIME, KIT):
            if finding in seen:
                continue
            seen.add(finding)
        out.append(finding)
    return out


def deviation_of(writer, rule, name):
    for number, deviation in enumerate(DEVIATIONS, 1):
        if deviation.covers(writer, rule, name):
            return number
    return None


def uncovered(findings):
    """The Mandatory and Required findings no deviation covers."""
    return [f for f in findings if category(f[1]) != "Advisory"
            and deviation_of(f[0], f[1], f[2]) is None]


def unused(findings):
    """The deviations that cover no finding: stale, they would hide a future one unseen."""
    used = {deviation_of(who, rule, name) for who, rule, name, _ in findings}
    return [(n, d) for n, d in enumerate(DEVIATIONS, 1) if n not in used]


def report(findings, version, n_folders):
    counts = collections.defaultdict(collections.Counter)   # rule -> writer -> count
    used = collections.defaultdict(set)                      # rule -> deviation numbers
    for who, rule, name, _ in findings:
        counts[rule][who] += 1
        number = deviation_of(who, rule, name)
        if number is not None:
            used[rule].add(number)
    totals = collections.Counter()
    rows = ["| rule | category | " + " | ".join(WRITERS) + " | deviation |",
            "|---|---|" + "---|" * (len(WRITERS) + 1)]
    for rule in sorted(counts, key=rule_key):
        for who in WRITERS:
            totals[(category(rule), who)] += counts[rule][who]
        marks = ", ".join(f"D{n}" for n in sorted(used[rule]))
        rows.append(f"| {rule} | {category(rule)} | "
                    + " | ".join(str(counts[rule][w]) for w in WRITERS) + f" | {marks} |")
    summary = ["| category | " + " | ".join(WRITERS) + " |", "|---|" + "---|" * len(WRITERS)]
    for cat in ("Mandatory", "Required", "Advisory"):
        summary.append(f"| {cat} | " + " | ".join(str(totals[(cat, w)]) for w in WRITERS)
                       + " |")
    open_findings = uncovered(findings)
    deviations = ["| | rule | writer | files | reason |", "|---|---|---|---|---|"]
    for number, d in enumerate(DEVIATIONS, 1):
        deviations.append(f"| D{number} | {d.rule} | {d.writer} | {d.files} | {d.reason} |")
    own = sum(totals[(cat, w)] for cat in ("Mandatory", "Required") for w in (RUNTIME, API))
    status = (f"Mandatory and Required findings in the runtime and the API glue: {own}. Every "
              f"Mandatory and Required finding falls under a deviation below."
              if not open_findings else
              f"{len(open_findings)} Mandatory or Required findings fall under no deviation "
              f"(`python firmware_tests/misra.py --check` lists them).")
    return (f"# MISRA C:2012 findings\n\n"
            f"Generated by `python firmware_tests/misra.py` (`make misra`; CI runs it with "
            f"`--check`): {version} with its MISRA addon (`--addon=misra --std=c99 "
            f"--enable=style`) on the generated C of the {n_folders} folders in `generated/` "
            f"(in gcc's preprocessor configuration, `-D__GNUC__`) and on the firmware kit (`tripgen init firmware`: "
            + ", ".join(f"`{name}`" for name in KIT_SOURCES) + " for "
            + " and ".join(f"`{model.split(':')[1]}` on {target}" for model, target in KITS)
            + "). Runtime and kit findings are counted once per file and line (the same code "
              "in every folder); API glue and kernels per robot. Rule categories are MISRA "
              "C:2012's (amendments 1 and 2); cppcheck names rules by number only. A check "
              "tool finds what it can: this is the tool's evidence, not a compliance claim.\n\n"
            f"{status}\n\n## Per category\n\n" + "\n".join(summary)
            + "\n\n## Per rule\n\n" + "\n".join(rows)
            + "\n\n## Deviations\n\n" + "\n".join(deviations) + "\n")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=REPORT)
    parser.add_argument("--check", action="store_true",
                        help="fail on a Mandatory or Required finding no deviation covers, and "
                             "where the committed report is stale (nothing is written)")
    args = parser.parse_args(argv)
    if shutil.which("cppcheck") is None:
        print("misra: cppcheck not found: apt-get install cppcheck", file=sys.stderr)
        return 2
    version = subprocess.run(["cppcheck", "--version"], capture_output=True,
                             text=True).stdout.strip()
    folders = sorted(os.path.join(GENERATED, n) for n in os.listdir(GENERATED)
                     if os.path.isfile(os.path.join(GENERATED, n, "tripgen.json")))
    findings = collect(folders, full=not args.check)
    text = report(findings, version, len(folders))
    if not args.check:
        with open(args.out, "w", encoding="utf-8") as handle:
            handle.write(text)
        print(text)
        return 0
    failed = False
    for who, rule, name, line in uncovered(findings):
        print(f"misra: {who}: {name}:{line}: rule {rule} ({category(rule)}) under no deviation",
              file=sys.stderr)
        failed = True
    for number, deviation in unused(findings):
        print(f"misra: deviation D{number} (rule {deviation.rule}, {deviation.writer}) covers "
              f"no finding: remove it", file=sys.stderr)
        failed = True
    committed = open(args.out, encoding="utf-8").read() if os.path.exists(args.out) else ""
    if committed != text:
        print(f"misra: {os.path.relpath(args.out, ROOT)} is not what this run writes "
              f"({version}): run `make misra` and commit it", file=sys.stderr)
        failed = True
    if not failed:
        print(f"misra: {len(findings)} findings, every Mandatory and Required one under a "
              f"deviation; {os.path.relpath(args.out, ROOT)} is current")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
