"""The ``tripgen`` command line.

Exit codes: 0 success, 1 stale (check) or failed validation, 2 usage error (a bad ``--name`` or an
output directory that cannot be written included), 3 model error, 130 interrupted (Ctrl-C), 141
the reader of the output went away.  Errors are one line on stderr, never a
traceback.
"""
import argparse
import math
import os
import re
import shlex
import sys

import numpy as np

from . import __version__
from .codegen.api import generate
from .constants import MODEL_FILE_SUFFIXES
from .codegen.naming import NamingError, c_headers, c_sources, check_prefix, kernel_source
from .codegen.write import stale_files, write_files
from .errors import (EXIT_BROKEN_PIPE, EXIT_INTERRUPTED, EXIT_MODEL, EXIT_OK, EXIT_STALE,
                     EXIT_USAGE, TripgenError, UsageError)
from .readers.loading import load_robot, reference_from
from .model import forward_kinematics

MANY_LEAVES = 6   # more leaf end effectors than this by default: say so


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.print_usage(sys.stderr)
        print(f"tripgen: error: {message}", file=sys.stderr)
        sys.exit(EXIT_USAGE)


def _bound(value):
    return "-inf" if value == -math.inf else "inf" if value == math.inf else f"{value:.6g}"


def describe(robot, title):
    """Human-readable summary: coordinates, limits, end effectors and their current poses."""
    lines = [f"{title}", f"  actuated coordinates ({len(robot.actuated_names)}), "
             f"virtual coordinates ({len(robot.virtual_keys)})"]
    state = robot.get_actuated_state()
    outside = {}
    for name, (lower, upper) in robot.actuated_limits.items():
        flag = ""
        if not lower <= state[name] <= upper:
            outside[name] = min(max(state[name], lower), upper)
            flag = "   OUTSIDE its limits"
        lines.append(f"    {name:<28} = {state[name]: .6f}   limits [{_bound(lower)}, "
                     f"{_bound(upper)}]{flag}")
    if outside:
        lines.append(f"  warning: the reference state lies outside the limits "
                     f"({', '.join(outside)}); the poses below are at the nearest state inside "
                     f"them ({', '.join(f'{n} = {v:.6f}' for n, v in outside.items())})")
    lines.append(f"  end effectors (leaf frames): {', '.join(robot.leaf_frames)}")
    from .closed_form import families
    lines.append(f"  closed-form IK (axes parallel within {families.ANGLE_TOLERANCE:g} rad, "
                 f"meeting within {families.DISTANCE_TOLERANCE:g} m per metre of the chain):")
    for ee in robot.leaf_frames:
        family = families.classify(robot, ee)
        text = family.describe()
        if family.closed_form or family.given:
            try:
                g = families.closed_form_geometry(robot, ee)
                given = f" with {g.names[g.given]} given" if g.given >= 0 else ""
                text += (f"; every solution{given} in closed form: <p>_ik_all_<ee> in the "
                         f"generated C, tripgen.ClosedFormSolver in Python")
            except families.NoClosedForm as error:
                # (the family's part of the reason is already in the text)
                why = error.why.split(", but ", 1)[-1]
                text += f"; but {why}: the generated C solves it numerically"
        elif family.reason == families.NO_JOINT:
            text += " (its pose is fixed: the generated C has FK and Jacobian, no IK)"
        else:
            text += " (the generated C solves it numerically)"
        lines.append(f"    {ee}: {text}")
    lines.append(f"  all frames: {len(robot.get_endeffectors())}")
    if outside:
        import copy
        robot = copy.deepcopy(robot)
        robot.set_actuated_state(outside)
    for ee in robot.leaf_frames:
        pose = np.round(forward_kinematics(robot, ee), 6) + 0.0   # + 0.0 turns -0.0 into 0.0
        lines.append(f"  pose of {ee} at {'the nearest state inside' if outside else 'this state'}"
                     f" (4x4, metres):")
        lines.extend("    " + " ".join(f"{x: .6f}" for x in row) for row in pose)
    return "\n".join(lines)


def _info(args):
    robot = load_robot(args.model, args.model_args)
    print(describe(robot, f"model {args.model}"))
    return EXIT_OK


def _state_arguments(words, robot):
    """``--state NAME=VALUE ...`` as an actuated state of ``robot``."""
    state = {}
    for word in words or ():
        name, equals, value = word.partition("=")
        if not equals:
            raise UsageError(f"--state takes NAME=VALUE, got {word!r}")
        if name not in robot.actuated_names:
            raise UsageError(f"--state {word}: {name!r} is not an actuated coordinate; they are "
                             f"{', '.join(robot.actuated_names)}")
        if name in state:
            raise UsageError(f"--state gives {name!r} twice")
        try:
            state[name] = float(value)
        except ValueError:
            raise UsageError(f"--state {word}: {value!r} is not a number") from None
    return state


def _plot(args):
    from .plot import PlotError, check_output, save_tree
    try:
        check_output(args.output)
    except PlotError as exc:
        raise UsageError(str(exc)) from None
    robot = load_robot(args.model, args.model_args)
    state = _state_arguments(args.state, robot)
    robot.set_actuated_state(state)
    label = ", ".join(f"{k}={v:g}" for k, v in state.items()) or "its initial state"
    try:
        what = save_tree(robot, args.output, f"{args.model} at {label}")
    except PlotError as exc:
        raise UsageError(str(exc)) from None
    print(f"tripgen: {args.output}: {what['segments']} links, {what['joint_axes']} joint axes, "
          f"{what['triads']} frames drawn")
    return EXIT_OK


def _render(args):
    check_prefix(args.name)        # a bad --name is a usage error, before the model is loaded
    if not args.out:
        raise UsageError("--out must name a directory")
    endeffectors = args.endeffector or None
    if endeffectors and len(set(endeffectors)) != len(endeffectors):
        raise UsageError(f"--endeffector names {endeffectors} more than once")
    robot = load_robot(args.model, args.model_args)
    if endeffectors is None and len(robot.leaf_frames) > MANY_LEAVES:
        print(f"tripgen: note: generating all {len(robot.leaf_frames)} leaf frames as end "
              f"effectors ({', '.join(robot.leaf_frames)}); pick fewer with --endeffector "
              f"EE[,EE...]",
              file=sys.stderr)
    from .progress import Progress
    # check runs the same generation, silently: its output is the list of stale files
    with Progress(f"generating {args.name}", show=None if args.verb == "generate" else False) \
            as progress:
        return generate(robot, args.name, endeffectors, args.real, args.model,
                        reference_from(args.model, args.out), model_args=args.model_args,
                        progress=progress)


def _generate(args):
    _check_sampling(args)
    files = _render(args)
    changed = write_files(files, args.out)
    written = [f for f in changed if f in files]
    removed = [f for f in changed if f not in files]
    print(f"tripgen: {args.out}: {len(written)} of {len(files)} files written"
          + (f" ({', '.join(written)})" if written else ", all up to date")
          + (f"; removed {', '.join(removed)} of an earlier generation" if removed else ""))
    if args.validate:
        return _run_validation(args.out, args, args.model, model_args=args.model_args)
    return EXIT_OK


def _check(args):
    files = _render(args)
    stale = stale_files(files, args.out)
    if stale:
        print(f"tripgen: {args.out} is stale; regenerate it. Files that would change:")
        for name in stale:
            print(f"  {name}")
        return EXIT_STALE
    print(f"tripgen: {args.out} is up to date ({len(files)} files)")
    return EXIT_OK


def _validate(args):
    _check_sampling(args)
    model_args = None
    if args.model and args.model.lower().endswith(".xacro"):   # the arguments it was generated with
        from .validate.build import read_manifest
        model_args = read_manifest(args.directory).get("model_args")
    return _run_validation(args.directory, args, args.model, model_args,
                           allow_edited=args.allow_edited)


def _check_sampling(args):
    """The sampling options, their defaults filled in from the validation's own."""
    from .validate import compare
    given = [o for o, v in (("--samples", args.samples), ("--ik-samples", args.ik_samples),
                            ("--min-ik-rate", args.min_ik_rate)) if v is not None]
    if given and not getattr(args, "validate", True):
        raise UsageError(f"{', '.join(given)} only take effect with --validate")
    if args.samples is None:
        args.samples = compare.SAMPLES
    if args.ik_samples is None:
        args.ik_samples = compare.IK_SAMPLES
    if args.min_ik_rate is None:
        args.min_ik_rate = 100.0 * compare.MIN_IK_RATE
    for option, value in (("--samples", args.samples), ("--ik-samples", args.ik_samples)):
        if value < 1:
            raise UsageError(f"{option} must be at least 1, got {value}")
    if not 0.0 <= args.min_ik_rate <= 100.0:
        raise UsageError(f"--min-ik-rate is a percentage within [0, 100], got "
                         f"{args.min_ik_rate:g}")
    if getattr(args, "plot", None):   # before the work, not after it
        from .plot import PlotError, check_matplotlib
        try:
            check_matplotlib()
        except PlotError as exc:
            raise UsageError(str(exc)) from None


def _run_validation(directory, args, model=None, model_args=None, allow_edited=False):
    from .progress import Progress
    from .validate.compare import validate_directory
    robot = load_robot(model, model_args) if model else None
    with Progress(f"validating {directory}") as progress:
        report = validate_directory(directory, robot=robot, samples=args.samples,
                                    ik_samples=args.ik_samples,
                                    min_ik_rate=args.min_ik_rate / 100.0, progress=progress,
                                    allow_edited=allow_edited)
    print(report.table())
    if getattr(args, "plot", None):
        from .plot import PlotError, validation
        try:
            written = validation(report, args.plot)
        except PlotError as exc:
            raise UsageError(str(exc)) from None
        print(f"tripgen: histograms in {', '.join(written)}")
    return EXIT_OK if report.passed else EXIT_STALE


GLUE_LISTS = {"sources": lambda: c_sources("PREFIX"), "headers": lambda: c_headers("PREFIX"),
              "kernel-sources": lambda: [kernel_source("PREFIX")],
              "model-suffixes": lambda: MODEL_FILE_SUFFIXES}


def _glue(args):
    from importlib import resources
    if args.what == "deps":
        # every file of tripgen that shapes its output: a build regenerates when one changes
        import tripgen
        roots = [os.path.dirname(tripgen.__file__), str(resources.files("tripgen.templates"))]
        paths = set()
        for root in roots:
            for folder, _, names in os.walk(root):
                paths.update(os.path.join(folder, n) for n in names
                             if n.endswith((".py", ".j2", ".urdf", ".cmake", ".mk", ".c", ".h")))
        print("\n".join(sorted(paths)))
    elif args.what == "cmake-dir":
        print(_cmake_package_dir())
    elif args.what in GLUE_LISTS:
        # the glue asks for these instead of spelling them (PREFIX: the --name it generates with)
        print("\n".join(GLUE_LISTS[args.what]()))
    else:
        name = {"cmake": "tripgen.cmake", "make": "tripgen.mk"}[args.what]
        print(resources.files("tripgen.templates").joinpath("glue", name))
    return EXIT_OK


def _init(args):
    from .firmware.kit import firmware_files
    name = args.name or _prefix_from_model(args.model)
    try:
        check_prefix(name)
    except NamingError as exc:
        if args.name:
            raise
        raise UsageError(f"the C prefix {name!r} made from the model's name cannot be used "
                         f"({exc}); give one with --name") from None
    if name in KIT_NAMES:
        raise UsageError(f"the C prefix {name!r} would name the kit's own {name}.c and {name}.h "
                         f"(the kinematics' header would shadow the kit's); give another with "
                         f"--name")
    endeffectors = args.endeffector or None
    if os.path.isdir(args.directory) and os.listdir(args.directory) and not args.force:
        raise UsageError(f"{args.directory} exists and is not empty; pass --force to overwrite "
                         f"the files tripgen init writes there")
    robot = load_robot(args.model, args.model_args)
    files = firmware_files(robot, name, args.model, args.target, args.real, endeffectors,
                           args.model_args, args.directory)
    # the kinematics in their own write: its tripgen.json lists them, so files of an earlier
    # generation (another --name) go, and a firmware build compiles every .c there
    kinematics = {k[len("kinematics/"):]: v for k, v in files.items()
                  if k.startswith("kinematics/")}
    changed = write_files(kinematics, os.path.join(args.directory, "kinematics"))
    changed += write_files({k: v for k, v in files.items() if not k.startswith("kinematics/")},
                           args.directory)
    source, build = shlex.quote(args.directory), shlex.quote(os.path.join(args.directory,
                                                                            "build"))
    print(f"tripgen: {args.directory}: firmware project for {args.target} ({len(changed)} of "
          f"{len(files)} files written); build and run it with\n"
          f"  cmake -S {source} -B {build} && cmake --build {build} --target run")
    return EXIT_OK


# the firmware kit's own C files (tripgen.firmware.kit): a prefix equal to one collides
KIT_NAMES = ("main", "semihost", "startup", "measure")


def _budget(args):
    from .firmware import budget
    for option, path in (("--markdown", args.markdown), ("--json", args.json)):
        folder = os.path.dirname(os.path.abspath(path)) if path else None
        if folder and not os.path.isdir(folder):
            raise UsageError(f"{option} {path}: the folder {folder} does not exist")
        if path and os.path.isdir(path):
            raise UsageError(f"{option} {path}: is a folder; name the file to write")
    if args.build and os.path.exists(args.build) and not os.path.isdir(args.build):
        raise UsageError(f"--build {args.build} is a file, not a folder")
    robot = None
    if args.model:
        from .validate.build import read_manifest
        robot = load_robot(args.model, read_manifest(args.directory).get("model_args"))
    rows = budget.measure(args.directory, args.target, args.build, robot, args.allow_edited)
    print(budget.text_table(rows))
    print(budget.summary(rows))
    if args.markdown:
        with open(args.markdown, "w", encoding="utf-8") as handle:
            handle.write(budget.markdown(rows) + "\n\n" + budget.summary(rows) + "\n")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as handle:
            handle.write(budget.to_json(rows))
    return EXIT_STALE if budget.float_pulls_double(rows) else EXIT_OK


def _prefix_from_model(model):
    """A C prefix from the model's name: its file stem or attribute, lower case, other characters
    as ``_`` (``UR5e-arm.urdf`` → ``ur5e_arm``)."""
    stem = model.rpartition(":")[2] if ":" in model and not model.lower().endswith(
        MODEL_FILE_SUFFIXES) else os.path.basename(model)
    for suffix in MODEL_FILE_SUFFIXES:
        if stem.lower().endswith(suffix):
            stem = stem[:-len(suffix)]
            break
    name = re.sub(r"[^a-z0-9]+", "_", stem.lower()).strip("_") or "robot"
    return name if name[0].isalpha() else f"robot_{name}"


def _cmake_package_dir():
    """The folder of tripgenConfig.cmake for find_package(tripgen): where pip installed it
    (<prefix>/share/tripgen/cmake beside this program's <prefix>/bin), else the package's own
    copy (a source checkout run with ``python -m tripgen``)."""
    from importlib import resources
    prefix = os.path.dirname(os.path.dirname(os.path.abspath(sys.argv[0] or sys.executable)))
    for base in (prefix, sys.prefix):
        folder = os.path.join(base, "share", "tripgen", "cmake")
        if os.path.isfile(os.path.join(folder, "tripgenConfig.cmake")):
            return folder
    return str(resources.files("tripgen.templates").joinpath("glue"))


# (the folder's C is compiled and run: only tripgen's own text, unless this is given)
ALLOW_EDITED_HELP = ("build and run DIR's C as it is, even where its files are not what tripgen "
                     "generates from the model (edited, added or missing): that C is then code "
                     "of whoever wrote the folder, run with your rights")
MODEL_HELP = ("a .urdf, .urdf.xacro, MuJoCo .xml or .dh.json file, path/to/file.py:attribute "
              "or package.module:attribute (a .py model and a .xacro file are programs: loading "
              "them runs their code)")


def _add_model_arguments(parser):
    parser.add_argument("model", help=MODEL_HELP)
    # (a default: argparse counts a '*' positional without one as required in its message)
    parser.add_argument("model_args", nargs="*", metavar="NAME:=VALUE", default=[],
                        help="arguments of a .xacro model")


def _add_sampling_arguments(parser):
    # defaults None: the validation's own (tripgen.validate.compare), filled in by _check_sampling
    parser.add_argument("--samples", type=int,
                        help="random states per FK, Jacobian and mapping check (default 200)")
    parser.add_argument("--ik-samples", type=int, help="targets per IK check (default 100)")
    parser.add_argument("--min-ik-rate", type=float, metavar="PERCENT",
                        help="an IK check fails below this share of converged targets "
                             "(default 95)")


ENDEFFECTOR_HELP = ("an end effector to generate: repeat the option, or separate names with "
                    "commas (it takes one word, never the model after it); default: every leaf "
                    "frame")


def _endeffector_names(text):
    names = [name.strip() for name in text.split(",")]
    if not all(names):
        raise argparse.ArgumentTypeError(f"{text!r} holds an empty end-effector name")
    return names


def _add_generation_arguments(parser):
    _add_model_arguments(parser)
    parser.add_argument("--name", required=True, help="C prefix <p>: a lower-case C identifier")
    parser.add_argument("--out", required=True, help="output directory")
    parser.add_argument("--endeffector", action="extend", type=_endeffector_names,
                        metavar="EE[,EE...]", help=ENDEFFECTOR_HELP)
    parser.add_argument("--real", choices=("float", "double"), default="double",
                        help="the C floating-point type (default double)")


def build_parser():
    parser = _Parser(prog="tripgen", description="Kinematics of rigid mechanisms as "
                                                 "dependency-free C.")
    parser.add_argument("--version", action="version", version=f"tripgen {__version__}")
    verbs = parser.add_subparsers(dest="verb", required=True, parser_class=_Parser)
    info = verbs.add_parser("info", help="print joints, limits, end effectors and sizes")
    _add_model_arguments(info)
    info.set_defaults(run=_info)
    gen = verbs.add_parser("generate", help="generate C for a model (atomic, only what changed)")
    _add_generation_arguments(gen)
    gen.add_argument("--validate", action="store_true",
                     help="then build the output through cffi and compare it with the model")
    _add_sampling_arguments(gen)
    gen.set_defaults(run=_generate)
    check = verbs.add_parser("check", help="exit 1, listing the files, if generate would change "
                                           "the output directory")
    _add_generation_arguments(check)
    check.set_defaults(run=_check)
    validate = verbs.add_parser("validate", help="build a generated directory through cffi and "
                                                 "compare every function with the model",
                                description="Build DIR through cffi and compare every function "
                                            "with the model. DIR must be exactly what tripgen "
                                            "generates from the model: an edited, added or "
                                            "missing file is refused before anything is "
                                            "compiled (see --allow-edited).")
    validate.add_argument("directory")
    validate.add_argument("--model", help="the model (default: the one recorded in "
                                          "DIR/tripgen.json)")
    _add_sampling_arguments(validate)
    validate.add_argument("--allow-edited", action="store_true", help=ALLOW_EDITED_HELP)
    validate.add_argument("--plot", metavar="DIR",
                          help="also write histograms of the errors and IK iterations into DIR "
                               "(needs matplotlib: pip install 'tripgen[plot]')")
    validate.set_defaults(run=_validate)
    plot = verbs.add_parser("plot", help="draw the kinematic tree with frames and joint axes "
                                         "(needs matplotlib: pip install 'tripgen[plot]')")
    _add_model_arguments(plot)
    plot.add_argument("--state", nargs="+", action="extend", metavar="NAME=VALUE",
                      help="actuated coordinates to draw the robot at (radians, metres)")
    plot.add_argument("-o", "--output", required=True, metavar="FILE",
                      help="the picture (.png, .svg or .pdf)")
    plot.set_defaults(run=_plot)
    init = verbs.add_parser("init", help="write a project around a robot's generated C: "
                                         "'firmware', a CMake project for a microcontroller")
    init.add_argument("kind", choices=("firmware",))
    init.add_argument("directory")
    init.add_argument("--model", required=True, help=MODEL_HELP)
    init.add_argument("--target", choices=("m4f", "m7", "m0plus", "host"), default="m4f",
                      help="Cortex-M4F (float), Cortex-M7 (double), Cortex-M0+ (float in "
                           "software) or the host (double); default m4f")
    init.add_argument("--name", help="C prefix <p> (default: from the model's name)")
    init.add_argument("--real", choices=("float", "double"),
                      help="the C floating-point type (default: the target's)")
    init.add_argument("--endeffector", action="extend", type=_endeffector_names,
                      metavar="EE[,EE...]", help=ENDEFFECTOR_HELP)
    init.add_argument("--force", action="store_true",
                      help="write into a directory that is not empty")
    init.set_defaults(run=_init, model_args=[])
    budget = verbs.add_parser("budget", help="code bytes, stack bytes and instructions per call of "
                                             "every function of a generated directory on a "
                                             "Cortex-M under qemu")
    budget.add_argument("directory", help="a directory tripgen generated")
    budget.add_argument("--target", choices=("m4f", "m7", "m0plus"), required=True)
    budget.add_argument("--model", help="the model (default: the one recorded in "
                                        "DIR/tripgen.json)")
    budget.add_argument("--markdown", metavar="FILE", help="also write the table as Markdown")
    budget.add_argument("--json", metavar="FILE", help="also write the rows as JSON")
    budget.add_argument("--build", metavar="DIR",
                        help="keep the images in DIR (default: a temporary folder)")
    budget.add_argument("--allow-edited", action="store_true", help=ALLOW_EDITED_HELP)
    budget.set_defaults(run=_budget)
    glue = verbs.add_parser("glue", help="print the path of the CMake or Make build glue, the "
                                         "folder of tripgenConfig.cmake (cmake-dir), (deps) "
                                         "the files a build should depend on, or the names of "
                                         "a generated folder's sources and headers (PREFIX for "
                                         "its --name) and of the model files' suffixes")
    glue.add_argument("what", choices=("cmake", "make", "deps", "cmake-dir", *GLUE_LISTS))
    glue.set_defaults(run=_glue)
    return parser


def one_line(text):
    """An error message on one line: line breaks of a multi-line message become ' | '."""
    return " | ".join(part.strip() for part in str(text).splitlines() if part.strip())


def _fail(message, code):
    print(f"tripgen: {one_line(message)}", file=sys.stderr)
    return code


def main(argv=None):
    """The command line; run as the program (``argv`` None, on POSIX) the work runs in a forked
    child (:mod:`tripgen.supervise`), so that a model that kills its process by a signal
    (``os.abort``, a segfault in an extension) ends in the contract's one line, exit 3, rather
    than a dead process."""
    if argv is None and hasattr(os, "fork") and not os.environ.get("TRIPGEN_NO_FORK"):
        from .supervise import supervised
        return supervised(lambda: _main(None), _fail)
    return _main(argv)


def _main(argv=None):
    try:
        parser = build_parser()
        args, extra = parser.parse_known_args(argv)
        # a .xacro model's name:=value arguments may also follow the options
        for word in extra:
            if ":=" not in word or not hasattr(args, "model_args"):
                hint = " (several end effectors: --endeffector a,b or --endeffector a " \
                    "--endeffector b)" if getattr(args, "endeffector", None) else ""
                parser.error(f"unrecognized arguments: {' '.join(extra)}{hint}")
            args.model_args.append(word)
        code = args.run(args)
        sys.stdout.flush()    # a closed pipe shows here, not as a message at exit
        return code
    except KeyboardInterrupt:
        return _fail("interrupted", EXIT_INTERRUPTED)
    except BrokenPipeError:
        # the reader went away (tripgen info | head): no traceback, no message into the pipe
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        except OSError:
            pass
        return EXIT_BROKEN_PIPE
    except TripgenError as exc:   # its class says whose fault it is (errors.py)
        return _fail(f"error: {exc}", exc.exit_code)
    except RecursionError as exc:
        return _fail(f"error: the model is nested too deeply for Python ({exc})", EXIT_MODEL)
    except Exception as exc:  # a bug in tripgen: one line, not a traceback (TRIPGEN_DEBUG=1 shows it)
        if os.environ.get("TRIPGEN_DEBUG"):
            raise
        return _fail(f"internal error: {type(exc).__name__}: {exc} (please report it; "
                     f"TRIPGEN_DEBUG=1 shows the traceback)", EXIT_MODEL)


if __name__ == "__main__":
    sys.exit(main())
