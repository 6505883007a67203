"""``tripgen init firmware``: a minimal CMake project around a robot's generated C.

The project holds the generated kinematics (``kinematics/``), a ``main.c`` that calls FK and IK of
the robot, and for a Cortex-M target its startup code, linker script, toolchain file and
semihosting output, so that ``cmake -S DIR -B BUILD && cmake --build BUILD --target run`` builds
it with the user's arm-none-eabi-gcc and runs it under qemu-system-arm, exiting 0 on success.
Everything comes from ``templates/firmware/`` (shipped in the wheel).
"""
import copy
import shlex
from importlib import resources

import numpy as np

from ..codegen import emit
from ..codegen.api import build_spec, generate
from ..errors import ClosureError, ModelError
from ..readers.loading import reference_from
from ..solvers.targets import box_point, halton, sampling_box
from .targets import TARGETS

STATIC_FILES = ("semihost.c", "semihost.h")
CROSS_FILES = ("startup.c",)


def firmware_files(robot, name, model, target="m4f", real=None, endeffectors=None,
                   model_args=(), out_dir="."):
    """``{relative path: text}`` of the firmware project for ``robot`` on ``target``."""
    if target not in TARGETS:
        raise ModelError(f"firmware target must be one of {sorted(TARGETS)}, got {target!r}")
    info = TARGETS[target]
    real = real or info.real
    kinematics = f"{out_dir}/kinematics"
    files = {f"kinematics/{path}": text for path, text in generate(
        robot, name, endeffectors, real, model, reference_from(model, kinematics),
        model_args=model_args).items()}
    spec, _ = build_spec(robot, name, endeffectors, real, model)
    # the example solves for the first end effector a coordinate moves (a fixed frame has no
    # IK; generate refuses a robot none of whose end effectors moves)
    first = next(ee for ee in spec.endeffectors if spec.has("ik", ee.name))
    # the README's commands run in the project: a model file named relative to it
    from_project = reference_from(str(model), out_dir)
    context = {
        "target": info, "target_name": target, "real": real, "p": spec.prefix, "P": spec.macro,
        "first": first, "model_comment": " ".join(str(model).split()),
        "build_state": [emit.c_real(v, real) for v in _build_state(robot, spec)],
        "reference_state": [emit.c_real(v, real) for v in _reference_state(robot, spec)],
        "budget_command": " ".join(["tripgen", "budget", "kinematics", "--target",
                                    target if info.cross else "m4f", "--model",
                                    shlex.quote(from_project)]),
        "regenerate_command": " ".join(
            ["tripgen", "generate", shlex.quote(from_project), *map(shlex.quote, model_args),
             "--name", spec.prefix, "--out", "kinematics", "--real", real,
             # (the end effectors the user named: none stands for every leaf, as it did)
             *[part for ee in endeffectors or () for part in ("--endeffector",
                                                             shlex.quote(ee))]]),
    }
    templates = ["CMakeLists.txt", "main.c", "README.md"]
    if info.cross:
        files["linker.ld"] = linker_script(target)
        files["cmake/arm-none-eabi.cmake"] = emit.render("firmware/arm-none-eabi.cmake.j2", spec,
                                                         **context)
    for path in templates:
        files[path] = emit.render(f"firmware/{path}.j2", spec, **context)
    for path in STATIC_FILES + (CROSS_FILES if info.cross else ()):
        files[path] = support_file(path)
    return files


def linker_script(target):
    """The linker script of a Cortex-M target (its board's flash, RAM and stack)."""
    return emit.environment().get_template("firmware/linker.ld.j2").render(target=TARGETS[target])


def support_file(name):
    """A C file of templates/firmware/ (startup.c, semihost.c ...), as text."""
    return resources.files("tripgen.templates").joinpath("firmware", name).read_text(
        encoding="utf-8")


def _build_state(robot, spec):
    state = robot.get_actuated_state()
    return [state[n] for n in spec.actuated_names]


def _reference_state(robot, spec):
    """A state inside the limits that the mechanism takes, away from the build state: a quarter
    of the way to a Halton point of the limits box (an eighth, a sixteenth ... where a closed
    chain cannot take it)."""
    limits = robot.actuated_limits
    lower, upper = (np.array([limits[n][i] for n in spec.actuated_names]) for i in (0, 1))
    box_lo, box_hi = sampling_box(lower, upper)
    start = np.array(_build_state(robot, spec), dtype=float)
    for index in range(1, 9):
        goal = box_point(box_lo, box_hi, halton(index, len(start)))
        for fraction in (0.25, 0.125, 0.0625):
            q = np.clip(start + fraction * (goal - start), lower, upper)
            try:
                copy.deepcopy(robot).set_actuated_state(dict(zip(spec.actuated_names, q)))
            except ClosureError:
                continue
            return [float(v) for v in q]
    return [float(v) for v in start]
