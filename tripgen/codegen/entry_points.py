"""The table of entry points: every public C function of a generated folder, one row each.

The header declares the table's rows, the source defines them, and everything that calls the
generated C -- the cffi batch loops, ``CompiledRobot``, validation, the fuzzing harness, the
budget, the firmware tests -- looks functions up here by ``(kind, owner)`` instead of spelling
their names.  A row states its signature (each argument with its role and whether the call
writes it), the statuses it may return, and which checks cover it.

Kinds, by scope:

* robot: ``ik_options_default``, ``check_limits``, ``actuated_to_virtual``,
  ``virtual_to_actuated``, ``track_reset``, ``track_init`` (the last two with closure groups);
* group (closure-equation and mapped groups): ``group_actuated_to_virtual``,
  ``group_virtual_to_actuated``;
* end effector: ``fk``, ``jacobian``, ``jacobian_compact`` (moved by some coordinate), ``ik``,
  ``ik_step``, ``ik_all_given`` (7R arms with a given joint), ``ik_all``, ``ik_nearest`` (closed
  forms), ``track_fk``, ``track_jacobian``, ``track_ik`` (with closure groups).
"""
import re
from dataclasses import dataclass
from typing import Tuple

from .naming import function_name

# the statuses each kind may return besides OK (NULL: a required pointer; see constants.Status)
_IK_INPUT = ("ERR_NULL", "ERR_NONFINITE", "ERR_OPTIONS", "ERR_NOT_RIGID")
STATUSES = {
    "ik_options_default": (),
    "check_limits": ("ERR_NULL", "ERR_NONFINITE", "ERR_LIMITS"),
    "actuated_to_virtual": ("ERR_NULL", "ERR_NONFINITE", "ERR_NO_CLOSURE"),
    "virtual_to_actuated": ("ERR_NULL", "ERR_NONFINITE", "ERR_NO_CLOSURE"),
    "track_reset": (),
    "track_init": ("ERR_NULL", "ERR_NONFINITE", "ERR_NO_CLOSURE"),
    "group_actuated_to_virtual": ("ERR_NULL", "ERR_NONFINITE", "ERR_NO_CLOSURE"),
    "group_virtual_to_actuated": ("ERR_NULL", "ERR_NONFINITE", "ERR_NO_CLOSURE"),
    "fk": ("ERR_NULL", "ERR_NONFINITE", "ERR_NO_CLOSURE"),
    "jacobian": ("ERR_NULL", "ERR_NONFINITE", "ERR_NO_CLOSURE"),
    "jacobian_compact": ("ERR_NULL", "ERR_NONFINITE", "ERR_NO_CLOSURE"),
    "ik": _IK_INPUT + ("ERR_NOT_CONVERGED", "ERR_NO_CLOSURE"),
    "ik_step": _IK_INPUT + ("ERR_NO_CLOSURE",),
    "ik_all_given": ("ERR_NULL", "ERR_NONFINITE", "ERR_OPTIONS", "ERR_NOT_RIGID", "ERR_LIMITS",
                     "ERR_UNREACHABLE"),
    "ik_all": ("ERR_NULL", "ERR_NONFINITE", "ERR_OPTIONS", "ERR_NOT_RIGID", "ERR_UNREACHABLE"),
    "ik_nearest": ("ERR_NULL", "ERR_NONFINITE", "ERR_NOT_RIGID", "ERR_LIMITS",
                   "ERR_UNREACHABLE"),
    "track_fk": ("ERR_NULL", "ERR_NONFINITE", "ERR_NO_CLOSURE"),
    "track_jacobian": ("ERR_NULL", "ERR_NONFINITE", "ERR_NO_CLOSURE"),
    "track_ik": _IK_INPUT + ("ERR_NOT_CONVERGED", "ERR_NO_CLOSURE"),
}
KINDS = tuple(STATUSES)
# what a function of each kind does, in one sentence (docs/c-api.md; the header says more)
SUMMARIES = {
    "ik_options_default": "Writes the default IK options (the `<P>_IK_DEFAULT_*` macros).",
    "check_limits": "Whether q lies within the actuated limits (OK) or not (ERR_LIMITS).",
    "actuated_to_virtual": "The whole virtual state v of the actuated state q (every group's "
                           "mapping or closure solve; v_warm NULL: from the generation state).",
    "virtual_to_actuated": "The actuated state q of a virtual state v (q_warm NULL: from the "
                           "generation state).",
    "track_reset": "Forgets a track's closure state: its next call solves from the generation "
                   "state.",
    "track_init": "Solves every closure group at q into a track, for the track_* calls.",
    "group_actuated_to_virtual": "One group's virtual coordinates of its actuated ones.",
    "group_virtual_to_actuated": "One group's actuated coordinates of its virtual ones.",
    "fk": "The end effector's pose at q: 4x4, column-major.",
    "jacobian": "The geometric Jacobian at q: 6 x NQ, column-major, rows (vx, vy, vz, wx, wy, "
                "wz) in the base frame.",
    "jacobian_compact": "The Jacobian's columns of the coordinates that move the end effector "
                        "only (`<p>_coordinates_<ee>` lists them).",
    "ik": "Damped Newton IK from q_seed, with limits, stall test and restarts; ERR_NOT_CONVERGED "
          "leaves the best state found in q_out.",
    "ik_step": "One step of that IK from q, with the residuals at q (position, orientation, "
               "weighted norm).",
    "ik_all_given": "Every closed-form solution of a 7R arm with its given joint at the angle "
                    "given, within the limits, in the header's fixed branch order.",
    "ik_all": "Every closed-form solution within the limits, in the header's fixed branch order "
              "(a 7R arm: its given joint at the generation state's value).",
    "ik_nearest": "The solution of ik_all nearest q_near, each angle at its turn nearest "
                  "q_near's.",
    "track_fk": "The pose at q, its closure solves started from the track's prediction; the "
                "plain FK's answer or an error, never another branch.",
    "track_jacobian": "The Jacobian at q, tracked as track_fk is.",
    "track_ik": "The IK, its first attempt's closure solves started from the track.",
}
SCOPES = {**{k: "robot" for k in ("ik_options_default", "check_limits", "actuated_to_virtual",
                                  "virtual_to_actuated", "track_reset", "track_init")},
          "group_actuated_to_virtual": "group", "group_virtual_to_actuated": "group",
          **{k: "endeffector" for k in ("fk", "jacobian", "jacobian_compact", "ik", "ik_step",
                                        "ik_all_given", "ik_all", "ik_nearest", "track_fk",
                                        "track_jacobian", "track_ik")}}
# a declaration is wrapped after a comma before it grows longer than this
WIDTH = 100


@dataclass(frozen=True)
class Argument:
    name: str          # the C parameter's name
    role: str          # what it carries: q, target, seed, options, pose, jacobian, ...
    output: bool       # the call writes it
    c: str             # its C declaration, e.g. "const ur5_real_t q[UR5_NQ]"


@dataclass(frozen=True)
class EntryPoint:
    kind: str          # one of KINDS
    owner: str         # the end effector's or group's model name; "" for the robot
    ident: str         # the owner's C identifier; "" for the robot
    name: str          # the C function's name
    returns: str       # "int" (a status) or "void"
    arguments: Tuple[Argument, ...]
    statuses: Tuple[str, ...]   # the ERR_* names it may return besides OK

    @property
    def scope(self):
        return SCOPES[self.kind]

    @property
    def signature(self):
        """``int name(args)``, wrapped after a comma where it would grow past WIDTH."""
        lines, line = [], f"{self.returns} {self.name}("
        for i, argument in enumerate(self.arguments or (Argument("", "", False, "void"),)):
            piece = argument.c + (", " if i + 1 < max(len(self.arguments), 1) else ")")
            if len(line) + len(piece.rstrip()) > WIDTH and not line.endswith("("):
                lines.append(line.rstrip())
                line = "    "
            line += piece
        lines.append(line)
        return "\n".join(lines)

    @property
    def declaration(self):
        return self.signature + ";"

    def to_json(self):
        return {"kind": self.kind, "owner": self.owner, "name": self.name}


def _argument(spec, text, role, output=False):
    """An argument from its C text with ``{R}`` for the real type, ``{P}`` for the macro prefix
    and ``{p}`` for the prefix, e.g. ``"const {R} q[{P}_NQ]"``."""
    c = text.format(R=f"{spec.prefix}_real_t", P=spec.macro, p=spec.prefix)
    name = re.search(r"(\w+)\s*(\[[^\]]*\])*$", c).group(1)
    return Argument(name, role, output, c)


def _row(spec, kind, owner, ident, arguments, returns="int"):
    return EntryPoint(kind, owner, ident, function_name(spec.prefix, kind, ident), returns,
                      tuple(_argument(spec, *a) for a in arguments),
                      _statuses(spec, kind, owner))


def _statuses(spec, kind, owner):
    """The kind's statuses, without those the owner cannot give: ERR_NO_CLOSURE only where a
    mapping or closure is on its chain (the robot's and groups' mappings: where it has groups),
    ERR_LIMITS of a closed form only where a joint is given."""
    statuses = STATUSES[kind]
    ee = next((e for e in spec.endeffectors if e.name == owner), None)
    mapped = ee.mapped if ee is not None and SCOPES[kind] == "endeffector" else bool(spec.groups)
    given = ee is not None and ee.closed_form is not None and ee.closed_form.given >= 0
    return tuple(s for s in statuses
                 if (s != "ERR_NO_CLOSURE" or mapped or kind.startswith("track"))
                 and (s != "ERR_LIMITS" or kind == "check_limits" or given))


def table(spec):
    """Every public C function of ``spec`` (an :class:`ir.GenSpec`), in header order."""
    rows = [
        _row(spec, "ik_options_default", "", "",
             [("{p}_ik_options_t *options", "options", True)], returns="void"),
        _row(spec, "check_limits", "", "", [("const {R} q[{P}_NQ]", "q")]),
        _row(spec, "actuated_to_virtual", "", "",
             [("const {R} q[{P}_NQ]", "q"), ("const {R} v_warm[{P}_NV]", "warm"),
              ("{R} v_out[{P}_NV]", "v", True)]),
        _row(spec, "virtual_to_actuated", "", "",
             [("const {R} v[{P}_NV]", "v"), ("const {R} q_warm[{P}_NQ]", "warm"),
              ("{R} q_out[{P}_NQ]", "q", True)]),
    ]
    for g in spec.groups:
        na, nv = len(g.q_index), len(g.v_index)
        rows.append(_row(spec, "group_actuated_to_virtual", g.name, g.ident,
                         [(f"const {{R}} a[{na}]", "a"), (f"const {{R}} v_warm[{nv}]", "warm"),
                          (f"{{R}} v_out[{nv}]", "v", True)]))
        rows.append(_row(spec, "group_virtual_to_actuated", g.name, g.ident,
                         [(f"const {{R}} v[{nv}]", "v"), (f"const {{R}} a_warm[{na}]", "warm"),
                          (f"{{R}} a_out[{na}]", "a", True)]))
    tracked = bool(spec.closure_groups)
    if tracked:
        rows.append(_row(spec, "track_reset", "", "",
                         [("{p}_track_t *track", "track", True)], returns="void"))
        rows.append(_row(spec, "track_init", "", "",
                         [("{p}_track_t *track", "track", True), ("const {R} q[{P}_NQ]", "q")]))
    for ee in spec.endeffectors:
        e, n = ee.ident, ee.name
        rows.append(_row(spec, "fk", n, e,
                         [("const {R} q[{P}_NQ]", "q"), ("{R} pose[16]", "pose", True)]))
        rows.append(_row(spec, "jacobian", n, e,
                         [("const {R} q[{P}_NQ]", "q"), ("{R} jac[6 * {P}_NQ]", "jacobian", True)]))
        if ee.indices:
            rows.append(_row(spec, "jacobian_compact", n, e,
                             [("const {R} q[{P}_NQ]", "q"),
                              (f"{{R}} jac[6 * {{P}}_NQ_{e.upper()}]", "jacobian", True)]))
        # a frame no coordinate moves (fixed to the base) has nothing to solve for: no IK
        if ee.indices:
            rows.append(_row(spec, "ik", n, e,
                             [("const {R} target[16]", "target"),
                              ("const {R} q_seed[{P}_NQ]", "seed"),
                              ("const {p}_ik_options_t *options", "options"),
                              ("{R} q_out[{P}_NQ]", "q", True),
                              ("{p}_ik_result_t *result", "result", True)]))
            rows.append(_row(spec, "ik_step", n, e,
                             [("const {R} q[{P}_NQ]", "q"), ("const {R} target[16]", "target"),
                              ("const {p}_ik_options_t *options", "options"),
                              ("{R} q_next[{P}_NQ]", "q", True),
                              ("{R} residuals[3]", "residuals", True)]))
        if ee.closed_form is not None:
            solutions = ("{R} solutions[][{P}_NQ]", "solutions", True)
            tail = [("int max_solutions", "max"), ("int *count", "count", True)]
            if ee.closed_form.given >= 0:
                rows.append(_row(spec, "ik_all_given", n, e,
                                 [("const {R} target[16]", "target"), ("{R} given", "given"),
                                  solutions] + tail))
            rows.append(_row(spec, "ik_all", n, e,
                             [("const {R} target[16]", "target"), solutions] + tail))
            rows.append(_row(spec, "ik_nearest", n, e,
                             [("const {R} target[16]", "target"), ("const {R} q_near[{P}_NQ]", "near"),
                              ("{R} q_out[{P}_NQ]", "q", True)]))
        if tracked:
            rows.append(_row(spec, "track_fk", n, e,
                             [("{p}_track_t *track", "track", True), ("const {R} q[{P}_NQ]", "q"),
                              ("{R} pose[16]", "pose", True)]))
            rows.append(_row(spec, "track_jacobian", n, e,
                             [("{p}_track_t *track", "track", True), ("const {R} q[{P}_NQ]", "q"),
                              ("{R} jac[6 * {P}_NQ]", "jacobian", True)]))
        if tracked and ee.indices:
            rows.append(_row(spec, "track_ik", n, e,
                             [("{p}_track_t *track", "track", True), ("const {R} target[16]", "target"),
                              ("const {R} q_seed[{P}_NQ]", "seed"),
                              ("const {p}_ik_options_t *options", "options"),
                              ("{R} q_out[{P}_NQ]", "q", True), ("{p}_ik_result_t *result", "result", True)]))
    return tuple(rows)


def lookup(entries):
    """``{(kind, owner): EntryPoint}`` of a table."""
    return {(e.kind, e.owner): e for e in entries}
