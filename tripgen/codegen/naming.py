"""Every C identifier, macro and file name, derived once from the robot name and model names.

Rules (documented for users in the README):

* ``--name`` (the prefix ``<p>``) must already be a lower-case C identifier that starts with a
  letter, has no ``__`` and does not end in ``_`` (``[a-z][a-z0-9_]*``), at most 32 characters, not
  a C keyword or reserved name; anything else is a usage error.
* An end-effector (or group) name becomes ``<ee>`` by lower-casing it, turning every run of
  characters other than ``[a-z0-9]`` into one ``_`` and stripping leading/trailing ``_``; ``ee_``
  (groups: ``g_``) is prefixed if it would be empty, start with a digit, be a C keyword, or make an
  API name ambiguous (``step_*``, ``compact_*``, ``given_*`` and ``options_default`` for end effectors, names
  starting with ``fk``, ``jacobian``, ``ik``, ``check``, ``actuated``/``virtual`` or
  ``coordinates`` for groups).  Names that
  collide after this get ``_2``, ``_3``, … in model order.
* Model names that reach C text as strings are escaped as C string literals; in comments, ``*/``
  and non-printable characters are neutralised, so no model name can end a comment or a string.
"""
import re

from ..errors import TripgenError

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
RESERVED_EE = re.compile(r"(step(_.*)?|compact(_.*)?|given(_.*)?|options_default)\Z")
RESERVED_GROUP = re.compile(r"(fk|jacobian|ik|check|actuated|virtual|coordinates)(_.*)?\Z")
MAX_PREFIX = 32


class NamingError(TripgenError):
    """A name given on the command line cannot be used as a C prefix."""


def check_prefix(name):
    """Validate ``--name``; returns it unchanged."""
    if not isinstance(name, str) or not PREFIX_PATTERN.match(name) or "__" in name:
        raise NamingError(f"--name {name!r} is not a lower-case C identifier that starts with a "
                          f"letter and has no '__' ([a-z][a-z0-9_]*), e.g. 'my_arm'")
    if len(name) > MAX_PREFIX:
        raise NamingError(f"--name {name!r} is longer than {MAX_PREFIX} characters")
    if name in C_KEYWORDS or name.startswith("__") or name.startswith("casadi"):
        raise NamingError(f"--name {name!r} is a C keyword or a reserved name")
    if name in STANDARD_HEADERS:
        raise NamingError(f"--name {name!r} would write {name}.h, which shadows the C standard "
                          f"header <{name}.h>; choose another name")
    if name.endswith("_"):
        raise NamingError(f"--name {name!r} must not end with '_' (symbols are <name>_...)")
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

    def api_identifiers(self):
        """The external C names of the API, for the check of C99's significant characters."""
        p = self.prefix
        names = [f"{p}_{kind}_{ident}" for ident in self.endeffectors.values()
                 for kind in ("fk", "jacobian", "ik", "ik_step", "track_fk", "track_jacobian",
                              "track_ik")]
        names += [f"{p}_{ident}_{way}" for ident in self.groups.values()
                  for way in ("actuated_to_virtual", "virtual_to_actuated")]
        return names

    @property
    def files(self):
        p = self.prefix
        files = {"header": f"{p}.h", "source": f"{p}.c",
                 "kernels": f"{p}_kernels.c", "kernels_header": f"{p}_kernels.h",
                 "runtime_config": f"{p}_rt_config.h"}
        for name in RUNTIME_FILES:
            files[f"runtime:{name}"] = runtime_file_name(name, p)
        return files


# the hand-written C runtime (templates/runtime/), copied into every folder under the robot's
# prefix: "tgrt" becomes "<p>_rt" in its file names and identifiers, "TGRT_" becomes "<P>_RT_"
RUNTIME_FILES = ("tgrt.h", "tgrt_util.c", "tgrt_closure.c", "tgrt_ik.c", "tgrt_math.c",
                 "tgrt_closed.c")


def runtime_file_name(name, prefix):
    return f"{prefix}_rt{name[len('tgrt'):]}"


def c_sources(prefix):
    """The .c files of a generated folder: every one is its own compilation unit."""
    return [f"{prefix}.c", f"{prefix}_kernels.c"] + [
        runtime_file_name(n, prefix) for n in RUNTIME_FILES if n.endswith(".c")]
