"""The frozen, JSON-serialisable description of what is generated.  Templates see only this."""
import hashlib
import json
import math
from dataclasses import asdict, dataclass, field
from typing import Optional, Tuple

from .entry_points import EntryPoint

# generation-time bounds: the worst-case work of one IK call is fixed when the code is generated
MAX_ITERATIONS = 1000
MAX_RESTARTS = 32


@dataclass(frozen=True)
class KernelSpec:
    kind: str
    symbol: str
    sz_arg: int
    sz_res: int
    sz_iw: int
    sz_w: int


@dataclass(frozen=True)
class ClosureUse:
    """A closure group on an end effector's chain, in that end effector's local vectors."""
    group: str                     # the group's C identifier
    vc_start: int                  # its first virtual coordinate in the end effector's vc
    a_index: Tuple[int, ...]       # its actuated coordinates in the end effector's q
    robot_vc_start: int = 0        # its first virtual coordinate in the robot's vc
    mode_start: int = 0            # its assembly-mode signs in the chain's closure state (after vc)
    robot_mode_start: int = 0      # ... and in the tracking state's signs
    slope_start: int = 0           # its d vc / d a in the chain's closure state (after the signs)
    robot_slope_start: int = 0     # ... and in the tracking state's


@dataclass(frozen=True)
class ClosureSpec:
    """A closure group's solve (tgrt_closure_t) and its place in the robot's closure state."""
    tolerance: float               # |g| at a solution
    max_iterations: int            # Gauss-Newton bound per solve
    mode_v: int                    # size of the assembly-mode signature (0: none)
    mode_a: int
    equations: int                 # residuals of the closure equation
    fallback_a: Tuple[float, ...]  # the state the group was built in
    fallback_v: Tuple[float, ...]
    slopes: int                    # entries of its d v / d a (tracking predictions)
    number: int                    # position among the robot's closure groups
    vc_start: int                  # first coordinate in the robot's vc
    mode_start: int                # first of its signs in the tracking state
    slope_start: int               # first of its d v / d a in the tracking state


@dataclass(frozen=True)
class GroupSpec:
    """A group with C mappings of its own (a mapped or a closure group)."""
    name: str
    ident: str
    label: str                     # its kind's name, for comments ("mapped", "closure")
    q_index: Tuple[int, ...]       # its actuated coordinates in q
    v_index: Tuple[int, ...]       # its virtual coordinates in v
    actuated_names: Tuple[str, ...]
    virtual_names: Tuple[str, ...]
    initial_a: Tuple[float, ...]
    initial_v: Tuple[float, ...]
    kernels: Tuple[KernelSpec, ...]
    a_lower: Tuple[Optional[float], ...] = ()   # limits of each side (None: unbounded)
    a_upper: Tuple[Optional[float], ...] = ()
    v_lower: Tuple[Optional[float], ...] = ()
    v_upper: Tuple[Optional[float], ...] = ()
    closure: Optional[ClosureSpec] = None   # a closure group's solve (None: traced mappings)

    def kernel(self, kind):
        return next(k for k in self.kernels if k.kind == kind)


@dataclass(frozen=True)
class ClosedFormSpec:
    """An arm's geometry for the closed-form IK (tgrt_closed_form_t), at the zero state; 6R
    arms' rows padded with zeros to the 7 of a 7R arm."""
    method: str                    # "three_parallel", "spherical_wrist", "spherical_wrist_meet",
    #                                "planar"
    family: str                    # tripgen.closed_form.families' name, for the header's comment
    reversed: bool                 # the arm seen from its tool (joints tip to base)
    given: int                     # 7R: the given joint's position in joint; else -1
    joint: Tuple[int, ...]         # 7: the joints' positions in q, in the descriptor's order
    h: Tuple[Tuple[float, ...], ...]      # 7 unit axes
    axis: Tuple[int, ...]          # 7: +-(i + 1) where h is exactly +-e_i, else 0
    p01: Tuple[float, ...]
    p: Tuple[Tuple[float, ...], ...]      # 6 offsets between the joints' points
    p6t: Tuple[float, ...]
    tool_rotation: Tuple[float, ...]      # 9, row-major
    centre: Tuple[float, ...]
    meet: Tuple[float, ...]
    centre_moves: bool
    meet_moves: bool
    sign3: float
    sign4: float
    order: Tuple[str, ...]         # the joints whose branches order the solutions, outer first
    given_name: str = ""           # 7R: the given joint's name
    given_index: int = -1          # 7R: its position in q
    given_default: float = 0.0     # 7R: its value in the 4-argument ik_all (generation state's)
    n: int = 6                     # the joints it solves (7: one given; planar 2-4)
    prismatic: int = -1            # planar: a prismatic joint's position in joint, or -1
    position_only: bool = False    # planar 2R: the position is all it reaches


@dataclass(frozen=True)
class EndEffectorSpec:
    name: str                      # model name
    ident: str                     # C identifier
    frame: str                     # the frame it resolves to
    indices: Tuple[int, ...]       # its coordinates' positions in q
    coordinate_names: Tuple[str, ...]
    position_only_default: bool    # fewer than 6 coordinates: options NULL means position only
    has_project: bool
    kernels: Tuple[KernelSpec, ...]
    nvc: int = 0                   # virtual coordinates of its closure groups
    nmode: int = 0                 # their assembly-mode signs (kept after vc in the closure state)
    nslope: int = 0                # their d vc / d a (kept after the signs)
    closures: Tuple[ClosureUse, ...] = ()
    initial_vc: Tuple[float, ...] = ()
    initial_q: Tuple[float, ...] = ()   # its coordinates' initial values (closure warm start)
    mapped: bool = False           # a mapping or closure on its chain (NaN means: cannot close)
    contiguous: bool = False       # its coordinates are all of q, in order
    check_all: bool = False        # NaN anywhere in a result (explicit mappings, quaternions)
    explicit_mappings: bool = False   # a mapped group on its chain (NaN: outside its domain)
    # the end effector whose kernels it shares (on the same moving frame; "": its own), and its
    # pose in that one's frame (4x4 column-major)
    shares: str = ""
    tool: Tuple[float, ...] = ()
    closed_form: Optional[ClosedFormSpec] = None   # a 6R family with every solution in closed form
    # why it has no closed-form IK (tripgen.closed_form.families' words), for the header
    no_closed_form: str = ""

    def kernel(self, kind):
        return next(k for k in self.kernels if k.kind == kind)


@dataclass(frozen=True)
class GenSpec:
    prefix: str
    macro: str
    real: str                      # "float" or "double"
    model: str                     # how the model was named (for the banner)
    nq: int
    nv: int
    actuated_names: Tuple[str, ...]
    lower: Tuple[Optional[float], ...]   # None: unbounded (-INFINITY)
    upper: Tuple[Optional[float], ...]   # None: unbounded (INFINITY)
    endeffectors: Tuple[EndEffectorSpec, ...]
    defaults: Tuple[Tuple[str, float], ...]
    virtual_names: Tuple[str, ...] = ()
    nvc: int = 0
    nmode: int = 0                 # assembly-mode signs of the closure groups' virtual sides
    nslope: int = 0                # entries of their d v / d a (tracking predictions)
    initial_q: Tuple[float, ...] = ()
    groups: Tuple[GroupSpec, ...] = ()
    robot_kernels: Tuple[KernelSpec, ...] = ()
    max_iterations: int = MAX_ITERATIONS
    max_restarts: int = MAX_RESTARTS
    statuses: Tuple[Tuple[str, int, str], ...] = ()   # (name, code, meaning) of every status
    rigid_tolerance: float = 0.0
    max_weight: float = 0.0
    closed_max: int = 0            # closed-form IK: its most solutions (<P>_IK_ALL_MAX)
    # the runtime's algorithm constants: (name, value, form) of constants.runtime_constants
    runtime_constants: Tuple[Tuple[str, object, str], ...] = ()
    runtime: Tuple[Tuple[str, int], ...] = ()   # the runtime's array bounds (MAX_N, MAX_W, ...)
    runtime_files: Tuple[str, ...] = ()          # the runtime's files in the folder
    tripgen_version: str = ""
    casadi_version: str = ""
    model_hash: str = ""
    files: Tuple[Tuple[str, str], ...] = field(default_factory=tuple)
    # every public C function, one row each (tripgen.codegen.entry_points.table)
    entry_points: Tuple[EntryPoint, ...] = ()

    def constant(self, name):
        """The value of the runtime constant ``name`` (constants.runtime_constants)."""
        return next(value for key, value, _ in self.runtime_constants if key == name)

    @property
    def runtime_defines(self):
        """``(name, C text)`` of each runtime constant, as <p>_rt_config.h defines it."""
        from .emit import c_real
        text = {"real": lambda v: c_real(v, self.real), "count": str,
                "header": lambda v: f"{self.macro}_{v}"}
        return tuple((name, text[form](value)) for name, value, form in self.runtime_constants)

    def entry(self, kind, owner=""):
        """The row of the function of ``kind`` owned by ``owner`` (a model name; "" for the
        robot)."""
        for row in self.entry_points:
            if row.kind == kind and row.owner == owner:
                return row
        raise KeyError(f"{self.prefix}: no {kind} function of {owner!r}")

    @property
    def single(self):
        """True where the robot's reals are single precision (what templates test, never the
        type's name)."""
        return self.real == "float"

    def has(self, kind, owner=""):
        return any(row.kind == kind and row.owner == owner for row in self.entry_points)

    def robot_kernel(self, kind):
        return next(k for k in self.robot_kernels if k.kind == kind)

    @property
    def closure_groups(self):
        return tuple(g for g in self.groups if g.closure)

    def to_json(self):
        return json.dumps(asdict(self), sort_keys=True, separators=(",", ":"))


def bound(value):
    return None if math.isinf(value) else float(value)


# what a folder is rendered with while its hash is computed, then replaced by the hash: as long
# as one (no line wraps otherwise), and of NULs, which no generated text holds (names reach it
# escaped), so that only the placeholder is replaced
HASH_PLACEHOLDER = "\0" * 64


def output_hash(files):
    """SHA-256 over ``{relative path: text}`` (the generated files, rendered with
    HASH_PLACEHOLDER for the hash and no model name), in path order."""
    digest = hashlib.sha256()
    for path in sorted(files):
        digest.update(path.encode() + b"\0" + files[path].encode() + b"\0")
    return digest.hexdigest()
