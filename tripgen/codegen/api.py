"""``generate``: a Robot → ``{relative path: text}``.  Pure: nothing here touches the disk."""
import json
import math

import numpy as np
import os
from dataclasses import replace

import casadi

from .. import __version__
from ..closed_form import families
from ..constants import (CLOSED_FORM, FULL_POSE_COORDINATES, IK_DEFAULTS, MAX_WEIGHT,
                         MODEL_FILE_SUFFIXES, RIGID_TOLERANCE, STATUS_MEANINGS, Status,
                         runtime_constants)
from ..errors import ModelError
from ..frames import rigid_inverse
from ..progress import silent
from ..symbolic.codegen_functions import KernelSet
from ..symbolic.group_kinds import kind_of
from ..symbolic.kinematics import moving_frame
from . import casadi_text, emit, entry_points, fit, ir
from .naming import Names, c_sources, check_unique
from .runtime import runtime_files

REALS = ("float", "double")


def default_endeffectors(robot):
    return robot.leaf_frames


def _kernel_specs(function_set, functions):
    """Densify, collect and describe a ``{kind: Function}`` set."""
    specs = []
    for kind, function in function_set.items():
        function = _dense(function)
        # the runtime hands a kernel pointer arrays of exactly its inputs and outputs
        assert function.sz_arg() == function.n_in() and \
            function.sz_res() == function.n_out(), function.name()
        functions.append(function)
        specs.append(ir.KernelSpec(kind, function.name(), function.sz_arg(), function.sz_res(),
                                   function.sz_iw(), function.sz_w()))
    return tuple(specs)


def build_spec(robot, name, endeffectors=None, real="double", model="", progress=None):
    """The IR and the casadi Functions of the kernels (``model``: the label for the banner;
    ``progress``: a :class:`tripgen.progress.Progress` stepped per group and end effector)."""
    progress = progress or silent()
    if real not in REALS:
        raise ModelError(f"real type must be 'float' or 'double', got {real!r}")
    endeffectors = list(endeffectors or default_endeffectors(robot))
    frames = [robot.resolve_endeffector(ee) for ee in endeffectors]
    if len(set(endeffectors)) != len(endeffectors):
        raise ModelError(f"end effectors {endeffectors} are given more than once")
    fit.check_names(endeffectors, "end effector")
    fit.check_model_values(robot, real)
    kernels = KernelSet(robot, endeffectors)
    generated = [g for g in kernels.groups if kind_of(g).generated]
    names = Names(name, endeffectors, [g.get_name() for g in generated])
    fit.check_names(kernels.names, "actuated coordinate")
    fit.check_names([f"{t}.{k}" for t, k in kernels.virtual_keys], "virtual coordinate")
    fit.check_names([g.get_name() for g in kernels.groups], "group")
    fit.check_names(frames, "frame")
    if not kernels.names:
        raise ModelError(f"no actuated coordinate moves the end effectors {endeffectors}; "
                         f"there is nothing to generate")
    limits = robot.actuated_limits
    actuated = robot.get_actuated_state()
    virtual = robot.get_virtual_state()
    functions = []
    progress.add(len(generated) + len(endeffectors) + 1)
    group_specs, offset, mode_offset, slope_offset, number = [], 0, 0, 0, 0
    for g in generated:
        kind = kind_of(g)
        kernel_name = lambda kind, g=g: names.group_kernel(kind, g.get_name())  # noqa: E731
        fset = kind.kernel_functions(kernels, g, kernel_name)
        solve = kind.closure(g, real)
        closure = None
        if solve is not None:
            # its place in the robot's closure state (vc, the signs, the slopes): after those
            # of the closure groups before it
            closure = ir.ClosureSpec(
                tolerance=solve.tolerance, max_iterations=solve.max_iterations,
                mode_v=solve.mode_v, mode_a=solve.mode_a, equations=solve.equations,
                fallback_a=solve.fallback_a, fallback_v=solve.fallback_v, slopes=solve.slopes,
                number=number, vc_start=offset, mode_start=mode_offset, slope_start=slope_offset)
            offset += len(g.virtual_keys)
            mode_offset += solve.mode_v
            slope_offset += solve.slopes
            number += 1
        group_specs.append(ir.GroupSpec(
            name=g.get_name(), ident=names.groups[g.get_name()], label=kind.label,
            q_index=tuple(kernels.names.index(n) for n in g.actuated_names),
            v_index=tuple(kernels.virtual_keys.index(vk) for vk in g.virtual_keys),
            actuated_names=tuple(g.actuated_names),
            virtual_names=tuple(f"{t}.{k}" for t, k in g.virtual_keys),
            initial_a=tuple(float(actuated[n]) for n in g.actuated_names),
            initial_v=tuple(float(virtual[t][k]) for t, k in g.virtual_keys),
            kernels=_kernel_specs(fset, functions),
            a_lower=tuple(ir.bound(g.actuated_limits[n][0]) for n in g.actuated_names),
            a_upper=tuple(ir.bound(g.actuated_limits[n][1]) for n in g.actuated_names),
            v_lower=tuple(ir.bound(robot.virtual_limits[vk][0]) for vk in g.virtual_keys),
            v_upper=tuple(ir.bound(robot.virtual_limits[vk][1]) for vk in g.virtual_keys),
            closure=closure))
        progress.step(f"group {g.get_name()}")
    solves = {g.name: g.closure for g in group_specs if g.closure}
    ee_specs = []
    # end effectors fixed to one moving frame share the kernels of the first of them; the
    # runtime applies each other's fixed transform from it (kernel code grows with the moving
    # frames, not with the leaves hung on them)
    owners = {}
    for ee, frame in zip(endeffectors, frames):
        moving, fixed = moving_frame(robot, ee)
        # the same moving frame with the same coordinates and closures: a group whose chain
        # starts with fixed frames may hang on a moving frame and add coordinates of its own
        key = None if moving is None else (
            id(moving), tuple(kernels.problems[ee].names),
            tuple((g.get_name(), start, tuple(a_index))
                  for g, start, a_index in kernels.closure_layout(ee)))
        owner = owners.get(key) if key is not None else None
        if owner is None:
            fset = kernels.functions(ee, lambda kind, ee=ee: names.kernel(kind, ee))
            ee_kernels, tool, shares = _kernel_specs(fset, functions), (), ""
            if key is not None:
                owners[key] = (ee_kernels, fixed, ee)
        else:
            ee_kernels, tool, shares = owner[0], _tool(owner[1], fixed), owner[2]
        problem = kernels.problems[ee]
        closures, nmode, nslope = [], 0, 0
        for g, start, a_index in kernels.closure_layout(ee):
            solve = solves[g.get_name()]
            closures.append(ir.ClosureUse(names.groups[g.get_name()], start, tuple(a_index),
                                          solve.vc_start, nmode, solve.mode_start, nslope,
                                          solve.slope_start))
            nmode += solve.mode_v
            nslope += solve.slopes
        ee_specs.append(ir.EndEffectorSpec(
            name=ee, ident=names.endeffectors[ee], frame=frame,
            indices=tuple(kernels.indices(ee)), coordinate_names=tuple(problem.names),
            position_only_default=len(problem.names) < FULL_POSE_COORDINATES,
            has_project=any(k.kind == "project" for k in ee_kernels), kernels=ee_kernels,
            tool=tool, shares=shares,
            nvc=int(problem.vc.numel()), nmode=nmode, nslope=nslope, closures=tuple(closures),
            initial_vc=tuple(float(v) for v in problem.initial_vc()),
            initial_q=tuple(float(actuated[n]) for n in problem.names),
            mapped=problem.mapped,
            contiguous=list(kernels.indices(ee)) == list(range(len(kernels.names))),
            explicit_mappings=problem.explicit_mappings,
            check_all=problem.explicit_mappings or bool(problem.quaternions),
            **_closed_form(robot, ee, kernels.names, problem)))
        progress.step(f"end effector {ee}")
    robot_kernels = _kernel_specs(kernels.robot_functions(names.robot_kernel), functions)
    progress.step("mappings")
    spec = ir.GenSpec(
        prefix=names.prefix, macro=names.macro, real=real, model=model_label(model),
        nq=len(kernels.names),
        nv=len(kernels.virtual_keys), actuated_names=tuple(kernels.names),
        lower=tuple(None if math.isinf(limits[n][0]) else float(limits[n][0])
                    for n in kernels.names),
        upper=tuple(ir.bound(limits[n][1]) for n in kernels.names),
        endeffectors=tuple(ee_specs),
        defaults=tuple(IK_DEFAULTS[real].items()),
        virtual_names=tuple(f"{t}.{k}" for t, k in kernels.virtual_keys),
        nvc=offset, nmode=mode_offset, nslope=slope_offset,
        initial_q=tuple(float(actuated[n]) for n in kernels.names),
        groups=tuple(group_specs), robot_kernels=robot_kernels,
        statuses=tuple((status.name, int(status), STATUS_MEANINGS[status]) for status in Status),
        rigid_tolerance=RIGID_TOLERANCE[real], max_weight=MAX_WEIGHT,
        closed_max=CLOSED_FORM["max_solutions"], runtime_constants=runtime_constants(real),
        runtime=_runtime_bounds(ee_specs, group_specs, len(kernels.names), functions),
        runtime_files=tuple(c_sources(names.prefix)),
        tripgen_version=__version__, casadi_version=casadi.__version__,
        files=tuple(sorted(names.files.items())))
    entries = entry_points.table(spec)
    check_unique(names.prefix, entries, names.endeffectors, names.groups)
    fit.check_identifiers([row.name for row in entries])
    # (its model_hash is the generated files': generate_with_spec)
    return replace(spec, entry_points=entries), functions


def _closed_form(robot, endeffector, names, problem):
    """The end effector's closed-form IK fields: its geometry (``closed_form``), or why it has
    none (``no_closed_form``)."""
    if problem.mapped or int(problem.vc.numel()) > 0:
        return {"no_closed_form": "a mapping or closure on its chain (the closed forms here are "
                                  "of serial chains)"}
    try:
        g = families.closed_form_geometry(robot, endeffector)
    except families.NoClosedForm as error:
        return {"no_closed_form": error.why}
    rows = lambda m, n: tuple(tuple(float(x) for x in row) for row in m) + \
        ((0.0, 0.0, 0.0),) * (n - len(m))  # noqa: E731
    vector = lambda v: tuple(float(x) for x in v)  # noqa: E731
    joint = tuple(names.index(n) for n in g.names)
    six = [n for i, n in enumerate(g.names) if i != g.given]
    revolute = [i for i in range(len(g.names)) if i != g.prismatic]
    order = {"three_parallel": (0, 5, 2), "spherical_wrist": (0, 2, 3),
             "spherical_wrist_meet": (2, 0, 3), "planar": (revolute[1],)}[g.method]
    return {"closed_form": ir.ClosedFormSpec(
        method=g.method, family=g.family, reversed=g.reversed, given=g.given,
        joint=joint + (-1,) * (7 - len(joint)), h=rows(g.h, 7),
        axis=tuple(families.axis_code(h) for h in rows(g.h, 7)), p01=vector(g.p01),
        p=rows(g.p, 6), p6t=vector(g.p6t),
        tool_rotation=vector(g.tool_rotation.reshape(-1)), centre=vector(g.centre),
        meet=vector(g.meet), centre_moves=g.centre_moves, meet_moves=g.meet_moves,
        sign3=g.sign3, sign4=g.sign4, order=tuple(six[i] for i in order),
        given_name=g.names[g.given] if g.given >= 0 else "",
        given_index=joint[g.given] if g.given >= 0 else -1,
        given_default=float(np.clip(robot.get_actuated_state()[g.names[g.given]], g.lower[g.given],
                                    g.upper[g.given])) if g.given >= 0 else 0.0,
        n=len(g.names), prismatic=g.prismatic, position_only=g.position_only)}


def _runtime_bounds(ee_specs, group_specs, nq, functions):
    """The runtime's array bounds for this robot (its arrays live on the stack)."""
    closures = [g.closure for g in group_specs if g.closure]
    equations = {g.ident: g.closure.equations for g in group_specs if g.closure}
    return (("MAX_N", max(len(e.indices) for e in ee_specs)), ("MAX_NQ", nq),
            # a chain's closure state: vc, signs, slopes, a flag per closure group
            ("MAX_VC", max(e.nvc + e.nmode + e.nslope + len(e.closures) for e in ee_specs)),
            ("MAX_CLOSURE", max([max(len(g.q_index), len(g.v_index)) for g in group_specs
                                 if g.closure], default=0)),
            ("MAX_EQUATIONS", max([g.equations for g in closures], default=0)),
            ("MAX_CHAIN_EQUATIONS", max(sum(equations[use.group] for use in e.closures)
                                        for e in ee_specs)),
            ("MAX_MODE", max([max(g.mode_v, g.mode_a) for g in closures], default=0)),
            ("MAX_W", max(f.sz_w() for f in functions)),
            ("MAX_IW", max(f.sz_iw() for f in functions)))


def model_label(model):
    """How the banner names a model: a file by its name only (no directories, so the output does
    not depend on where the checkout lives), a module attribute as given."""
    if not model:
        return ""
    target, sep, attribute = model.rpartition(":")
    if model.lower().endswith(MODEL_FILE_SUFFIXES):
        return os.path.basename(model)
    if sep and target.endswith(".py"):
        return f"{os.path.basename(target)}:{attribute}"
    return model


def _tool(owner_fixed, fixed):
    """An end effector's pose in the frame of the end effector whose kernels it shares, 4×4
    column-major: ``owner_fixed⁻¹ · fixed`` (both rigid, from the same moving frame)."""
    return tuple(float(v) for v in (rigid_inverse(owner_fixed) @ fixed).ravel(order="F"))


def _dense(function):
    """The same Function with dense outputs (C callers get full arrays, not sparse ones)."""
    inputs = function.sx_in()
    outputs = [casadi.densify(o) for o in function.call(inputs)]
    return casadi.Function(function.name(), inputs, outputs)


def generate(robot, name, endeffectors=None, real="double", model="", model_reference=None,
             model_args=(), progress=None):
    """``{relative path: text}`` of the generated C for ``robot`` under the prefix ``name``.

    ``model`` is how the model was named; ``model_reference`` how ``tripgen validate`` finds it
    again, recorded in ``tripgen.json`` (file models relative to the output directory);
    ``progress``: a :class:`tripgen.progress.Progress` (default: silent).
    """
    return generate_with_spec(robot, name, endeffectors, real, model, model_reference,
                              model_args, progress)[1]


def generate_with_spec(robot, name, endeffectors=None, real="double", model="",
                       model_reference=None, model_args=(), progress=None):
    """``(spec, files)``: the IR and :func:`generate`'s files."""
    progress = progress or silent()
    progress.add(2)
    spec, functions = build_spec(robot, name, endeffectors, real, model, progress)
    files = dict(spec.files)
    source, header = casadi_text.kernel_sources(functions, spec.prefix, real,
                                                files["kernels"][:-2])
    progress.step("casadi code generation")
    fit.check_kernel_literals(source, real, f"{files['kernels']} (from the model's mappings or "
                                            f"closure equations)")
    # the hash names what is generated (every file but the manifest, which says where the model
    # lies), not how the model was spelled on the command line (the header's first line): so a
    # change of tripgen that writes the same C keeps it, and one that writes other C changes it
    draft_spec = replace(spec, model_hash=ir.HASH_PLACEHOLDER)
    draft = _render(draft_spec, source, header)
    hashed = dict(draft, **{files["header"]: emit.render("c/PREFIX.h.j2",
                                                          replace(draft_spec, model=""))})
    spec = replace(spec, model_hash=ir.output_hash(hashed))
    output = {path: text.replace(ir.HASH_PLACEHOLDER, spec.model_hash)
              for path, text in draft.items()}
    output["tripgen.json"] = _manifest(spec, model, model_reference, model_args)
    fit.check_lines(output)
    progress.step("rendered")
    return spec, output


def _render(spec, source, header):
    """``{relative path: text}`` of a folder's C from its IR and the kernels' casadi text."""
    files, real = dict(spec.files), spec.real
    banner = (f"/* {files['kernels']}: kernels of {spec.prefix}.h, generated by tripgen "
              f"{spec.tripgen_version}. Model hash {spec.model_hash}. Do not edit. */\n"
              # a firmware-wide -Dcasadi_real or CASADI_CODEGEN_PREFIX must not change this file
              f"#undef CASADI_CODEGEN_PREFIX\n#undef casadi_real\n#define casadi_real {real}\n"
              f"#undef casadi_int\n#define casadi_int int\n")
    # the kernels' entry points declared before their definitions (MISRA 8.4)
    source_banner = banner + f'#include "{files["kernels_header"]}"\n'
    if real == "float":   # (the runtime's sine, cosine and atan2: casadi_text.runtime_trig)
        source_banner += f'#include "{files["runtime:tgrt.h"]}"\n'
    runtime_banner = (f"/* Part of the C runtime of tripgen {spec.tripgen_version}, copied for "
                      f"{spec.prefix}.h with its prefix. Do not edit. */\n")
    return {
        **runtime_files(spec.prefix, runtime_banner),
        files["runtime_config"]: emit.render("c/PREFIX_rt_config.h.j2", spec),
        files["header"]: emit.render("c/PREFIX.h.j2", spec),
        files["source"]: emit.render("c/PREFIX.c.j2", spec),
        files["kernels"]: source_banner + source,
        files["kernels_header"]: banner + header,
    }


def _manifest(spec, model, model_reference, model_args):
    """The folder's tripgen.json: how it was generated, its names and its table of entry
    points."""
    return json.dumps({"name": spec.prefix,
                       "model": model if model_reference is None else model_reference,
                       **({"model_args": list(model_args)} if model_args else {}),
                       "real": spec.real, "files": sorted(dict(spec.files).values()),
                       "endeffectors": [e.name for e in spec.endeffectors],
                       # the C identifiers of the names (tripgen.load calls by them)
                       "c_names": {"endeffectors": {e.name: e.ident for e in spec.endeffectors},
                                   "groups": {g.name: g.ident for g in spec.groups}},
                       # the table of entry points: every public function
                       "entry_points": [row.to_json() for row in spec.entry_points],
                       "model_hash": spec.model_hash,
                       "tripgen": spec.tripgen_version,
                       "casadi": spec.casadi_version}, indent=2, sort_keys=True) + "\n"


__all__ = ["generate", "generate_with_spec", "build_spec"]
