"""Every C identifier, macro and file name, derived once from the robot name and model names.

Rules (documented for users in the README):

* ``--name`` (the prefix ``<p>``) must already be a lower-case C identifier that starts with a
  letter, has no ``__`` and does not end in ``_`` (``[a-z][a-z0-9_]*``), at most 32 characters, not
  a C keyword or reserved name; anything else is a usage error.
* An end-effector (or group) name becomes ``<ee>`` by lower-casing it, turning every run of
  characters other than ``[a-z0-9]`` into one ``_`` and stripping leading/trailing ``_``; ``ee_``
  (groups: ``g_``) is prefixed if it would be empty, start with a digit, be a C keyword, or make an
  API name ambiguous: for end effectors a first word that some function kind puts between the
  prefix's kind and the end effector (``step``, ``compact``, ``all``, ``given``, ``nearest``,
  ``kernels``: ``all_tool0`` would make ``<p>_ik_all_tool0`` the IK of one frame and the
  closed-form IK of ``tool0``) and ``options_default``; for groups names starting with ``fk``,
  ``jacobian``, ``ik``, ``check``, ``actuated``/``virtual`` or ``coordinates``.  Names that
  collide after this get ``_2``, ``_3``, … in model order.
* Every external C name of a folder (the functions of the table of entry points, the macros and
  constants of the header, the source's file-scope objects) is checked once over the whole set:
  two owners that would still share a name are a model error naming both.
* Model names that reach C text as strings are escaped as C string literals; in comments, ``*/``
  and non-printable characters are neutralised, so no model name can end a comment or a string.
"""
import re

from ..errors import ModelError, UsageError

C_KEYWORDS = frozenset("""
auto break case char const continue default do double else enum extern float for goto if inline int
long register restrict return short signed sizeof static struct switch typedef union unsigned void
volatile while _Bool _Complex _Imaginary _Alignas _Alignof _Atomic _Generic _Noreturn
_Static_assert _Thread_local bool true false asm fortran main errno assert
""".split())
# <p>.h must not shadow a header of the C standard library on an include path
STANDARD_HEADERS = frozenset("""
assert complex ctype errno fenv float inttypes iso646 limits locale math setjmp signal stdalign
stdarg stdatomic stdbool stddef stdint stdio stdlib stdnoreturn string tgmath threads time uchar
wchar wctype
""".split())
PREFIX_PATTERN = re.compile(r"[a-z][a-z0-9_]*\Z")
RESERVED_EE = re.compile(r"((step|compact|all|given|nearest|kernels)(_.*)?|options_default)\Z")
RESERVED_GROUP = re.compile(r"(fk|jacobian|ik|check|actuated|virtual|coordinates)(_.*)?\Z")

# the C name of each kind of function (see tripgen.codegen.entry_points): {p} the prefix, {i}
# the owner's identifier
FUNCTION_NAMES = {
    "ik_options_default": "{p}_ik_options_default", "check_limits": "{p}_check_limits",
    "actuated_to_virtual": "{p}_actuated_to_virtual",
    "virtual_to_actuated": "{p}_virtual_to_actuated",
    "track_reset": "{p}_track_reset", "track_init": "{p}_track_init",
    "group_actuated_to_virtual": "{p}_{i}_actuated_to_virtual",
    "group_virtual_to_actuated": "{p}_{i}_virtual_to_actuated",
    "fk": "{p}_fk_{i}", "jacobian": "{p}_jacobian_{i}",
    "jacobian_compact": "{p}_jacobian_compact_{i}", "ik": "{p}_ik_{i}",
    "ik_step": "{p}_ik_step_{i}", "ik_all_given": "{p}_ik_all_given_{i}",
    "ik_all": "{p}_ik_all_{i}", "ik_nearest": "{p}_ik_nearest_{i}",
    "track_fk": "{p}_track_fk_{i}", "track_jacobian": "{p}_track_jacobian_{i}",
    "track_ik": "{p}_track_ik_{i}",
}
# the other names the folder defines per end effector and per group (header macros and
# constants; the source's file-scope objects; the test harnesses' vectors), for the check that
# no two owners share one
OWNED_NAMES = {
    "endeffector": ("{P}_NQ_{I}", "{P}_IK_ALL_GIVEN_{I}", "{p}_coordinates_{i}", "{p}_chain_{i}",
                    "{p}_ik_kernels_{i}", "{p}_closed_form_{i}", "{p}_index_{i}",
                    "{p}_initial_vc_{i}", "{p}_initial_q_{i}", "{p}_closures_{i}",
                    "{p}_tool_{i}", "{p}_vec_target_{i}", "{p}_vec_pose_{i}",
                    "{p}_vec_jacobian_{i}", "{p}_vec_ik_all_{i}", "{p}_vec_ik_all_count_{i}",
                    "{p}_budget_target_{i}", "{p}_batch_fk_{i}", "{p}_batch_jacobian_{i}",
                    "{p}_batch_ik_{i}"),
    "group": ("{P}_{I}_NA", "{P}_{I}_NV", "{p}_q_index_{i}", "{p}_v_index_{i}",
              "{p}_initial_a_{i}", "{p}_initial_v_{i}", "{p}_closure_a_{i}", "{p}_closure_v_{i}",
              "{p}_lower_a_{i}", "{p}_upper_a_{i}", "{p}_lower_v_{i}", "{p}_upper_v_{i}",
              "{p}_fallback_a_{i}", "{p}_fallback_v_{i}"),
}


def function_name(prefix, kind, ident=""):
    """The C name of a function of ``kind`` (a key of FUNCTION_NAMES) owned by ``ident``."""
    return FUNCTION_NAMES[kind].format(p=prefix, i=ident)


def check_unique(prefix, entries, endeffectors, groups):
    """No C name of the folder is two things: ``entries`` is the table of entry points,
    ``endeffectors`` and ``groups`` map model names to identifiers.  Raises NamingClash naming
    both owners."""
    owners = {}

    def claim(name, what):
        if name in owners and owners[name] != what:
            raise NamingClash(f"the C name {name} would be both {owners[name]} and {what}; "
                              f"rename one of them in the model (or choose --endeffector)")
        owners[name] = what

    for entry in entries:
        claim(entry.name, f"{entry.kind} of {entry.scope} {entry.owner!r}" if entry.owner
              else f"the robot's {entry.kind}")
    for scope, idents in (("endeffector", endeffectors), ("group", groups)):
        for model_name, ident in idents.items():
            for pattern in OWNED_NAMES[scope]:
                claim(pattern.format(p=prefix, P=prefix.upper(), i=ident, I=ident.upper()),
                      f"a constant of {scope} {model_name!r}")
MAX_PREFIX = 32


class NamingError(UsageError):
    """A name given on the command line cannot be used as a C prefix."""


class NamingClash(ModelError):
    """Two names of the model would give one C name."""


def check_prefix(name, what="--name"):
    """Validate ``--name`` (``what``: how the message names where it came from); returns it
    unchanged."""
    if not isinstance(name, str) or not PREFIX_PATTERN.match(name) or "__" in name:
        raise NamingError(f"{what} {name!r} is not a lower-case C identifier that starts with a "
                          f"letter and has no '__' ([a-z][a-z0-9_]*), e.g. 'my_arm'")
    if len(name) > MAX_PREFIX:
        raise NamingError(f"{what} {name!r} is longer than {MAX_PREFIX} characters")
    if name in C_KEYWORDS or name.startswith("__") or name.startswith("casadi"):
        raise NamingError(f"{what} {name!r} is a C keyword or a reserved name")
    if name in STANDARD_HEADERS:
        raise NamingError(f"{what} {name!r} would write {name}.h, which shadows the C standard "
                          f"header <{name}.h>; choose another name")
    if name.endswith("_"):
        raise NamingError(f"{what} {name!r} must not end with '_' (symbols are <name>_...)")
    return name


def c_identifier(name, marker="ee", reserved=RESERVED_EE):
    """The lower-case C identifier of a model name (before de-duplication)."""
    ident = re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")
    if not ident:
        return marker
    if ident[0].isdigit() or ident in C_KEYWORDS or reserved.match(ident):
        ident = f"{marker}_{ident}"
    return ident


def unique_identifiers(names, marker="ee", reserved=RESERVED_EE):
    """``{model name: C identifier}``, de-duplicated with ``_2``, ``_3`` … in the given order."""
    result, used = {}, set()
    for name in names:
        base = c_identifier(name, marker, reserved)
        ident, n = base, 1
        while ident in used:
            n += 1
            ident = f"{base}_{n}"
        used.add(ident)
        result[name] = ident
    return result


def c_string(text):
    """A C string literal (with quotes) whose value is ``text`` encoded as UTF-8."""
    out = []
    for byte in text.encode("utf-8"):
        ch = chr(byte)
        if ch in "\\\"":
            out.append("\\" + ch)
        elif ch == "?":
            out.append("\\?")          # no trigraphs
        elif 32 <= byte < 127:
            out.append(ch)
        else:
            out.append(f"\\{byte:03o}")
    return '"' + "".join(out) + '"'


def c_comment(text):
    """Text safe inside a ``/* */`` comment: printable ASCII, no ``*/`` and no ``/*``."""
    safe = "".join(ch if 32 <= ord(ch) < 127 else "?" for ch in text)
    while "*/" in safe or "/*" in safe:
        safe = safe.replace("*/", "* /").replace("/*", "/ *")
    return safe


class Names:
    """All C names of one generated robot."""

    def __init__(self, prefix, endeffectors, groups=()):
        self.prefix = check_prefix(prefix)
        self.macro = prefix.upper()
        self.endeffectors = unique_identifiers(endeffectors)
        self.groups = unique_identifiers(groups, "g", RESERVED_GROUP)

    def kernel(self, kind, ee):
        """Name of a casadi-generated kernel, e.g. ``p_k_fk_tool0``."""
        return f"{self.prefix}_k_{kind}_{self.endeffectors[ee]}"

    def group_kernel(self, kind, group):
        """Name of a group's kernel, e.g. ``p_kg_clsystem_v_closed_chain``."""
        return f"{self.prefix}_kg_{kind}_{self.groups[group]}"

    def robot_kernel(self, kind):
        return f"{self.prefix}_kr_{kind}"

    @property
    def files(self):
        p = self.prefix
        files = {"header": f"{p}.h", "source": f"{p}.c",
                 "kernels": kernel_source(p), "kernels_header": f"{p}_kernels.h",
                 "runtime_config": f"{p}_rt_config.h"}
        for name in RUNTIME_FILES:
            files[f"runtime:{name}"] = runtime_file_name(name, p)
        return files


# the hand-written C runtime (templates/runtime/), copied into every folder under the robot's
# prefix: "tgrt" becomes "<p>_rt" in its file names and identifiers, "TGRT_" becomes "<P>_RT_"
# (the API source includes tgrt.h; a *_internal.h header only the runtime files of its algorithm)
RUNTIME_FILES = ("tgrt.h", "tgrt_ik_internal.h", "tgrt_closure_internal.h",
                 "tgrt_closed_internal.h", "tgrt_util.c", "tgrt_closure.c", "tgrt_closure_chain.c",
                 "tgrt_fk.c", "tgrt_dls.c", "tgrt_ik.c", "tgrt_math.c", "tgrt_closed.c",
                 "tgrt_subproblems.c", "tgrt_closed_branches.c", "tgrt_closed_parallel.c",
                 "tgrt_closed_wrist.c")


def runtime_file_name(name, prefix):
    return f"{prefix}_rt{name[len('tgrt'):]}"


def kernel_source(prefix):
    """The .c file of casadi's kernels (whose helpers take parameters they do not use)."""
    return f"{prefix}_kernels.c"


def c_sources(prefix):
    """The .c files of a generated folder: every one is its own compilation unit."""
    return [f"{prefix}.c", kernel_source(prefix)] + [
        runtime_file_name(n, prefix) for n in RUNTIME_FILES if n.endswith(".c")]


def c_headers(prefix):
    """The .h files of a generated folder (the build glue's byproducts besides c_sources)."""
    return [f"{prefix}.h", f"{prefix}_kernels.h", f"{prefix}_rt_config.h"] + [
        runtime_file_name(n, prefix) for n in RUNTIME_FILES if n.endswith(".h")]
