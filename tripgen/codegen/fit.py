"""What the generated C can hold: model numbers in the real type's range, names and lines within
C99's translation limits.  Checked at generation time, so a generation that succeeds compiles."""
import math
import re

from ..constants import REAL_MAX, REAL_MIN_NORMAL
from ..errors import ModelError
from ..symbolic.group_kinds import kind_of
from .naming import c_string

# C99 5.2.4.1: 4095 characters in a string literal and in a logical source line; 63 significant
# initial characters in an identifier
MAX_LINE = 4095
SIGNIFICANT = 63
# a model name that reaches C (as a string, a comment or an identifier) is at most this long
MAX_NAME = 255

_LITERAL = re.compile(r"(?<![\w.])(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?f?(?![\w.])")


def fits(value, real):
    """True if the finite ``value`` is a normal number (or 0) of the C type ``real``."""
    magnitude = abs(value)
    return magnitude == 0.0 or REAL_MIN_NORMAL[real] <= magnitude <= REAL_MAX[real]


def _check(value, real, what):
    if math.isfinite(value) and not fits(value, real):
        raise ModelError(f"{what} = {value!r} does not fit the C type {real} (normal numbers "
                         f"from {REAL_MIN_NORMAL[real]:.3g} to {REAL_MAX[real]:.3g}); use "
                         f"--real double or change the value")


def check_model_values(robot, real):
    """Every number of the model that reaches the C: constants, states and limits."""
    for group in robot.groups:
        gname = group.source or f"group {group.get_name()!r}"
        for t in group.get_virtual_chain():
            tname = t.describe()
            for key, value in t.constants.items():
                _check(value, real, f"{tname}: value {key}")
            for key, value in t.get_state().items():
                _check(value, real, f"{tname}: state {key}")
            for key, bounds in t.limits.items():
                for side, value in zip(("lower", "upper"), bounds):
                    _check(value, real, f"{tname}: {side} limit of {key}")
        for name, bounds in group.actuated_limits.items():
            for side, value in zip(("lower", "upper"), bounds):
                _check(value, real, f"{gname}: {side} limit of {name!r}")
        kind = kind_of(group)
        for what, value in kind.constants(group).items():
            _check(value, real, f"{kind.label} {gname}: {what}")


def check_kernel_literals(text, real, where):
    """Constants casadi wrote into the kernels (closure equations, mappings) must fit too."""
    for match in _LITERAL.finditer(text):
        value = float(match.group(1) + (match.group(2) or ""))
        if math.isinf(value) or not fits(value, real):
            raise ModelError(f"{where}: the model's constant {match.group(0)} does not fit the C "
                             f"type {real}; use --real double or change the model")


def check_names(names, what):
    """Model names that reach C text: at most MAX_NAME characters as escaped C strings."""
    for name in names:
        if len(c_string(name)) - 2 > MAX_NAME:
            raise ModelError(f"{what} {name[:40]!r}... is {len(name)} characters long; names that "
                             f"reach the generated C may be at most {MAX_NAME} (C99 limits string "
                             f"literals and source lines)")


def check_identifiers(identifiers):
    """Generated identifiers must differ within their first SIGNIFICANT characters."""
    seen = {}
    for ident in identifiers:
        head = ident[:SIGNIFICANT]
        if head in seen and seen[head] != ident:
            raise ModelError(f"the C names {seen[head]!r} and {ident!r} agree in their first "
                             f"{SIGNIFICANT} characters, which C99 compilers may not tell apart; "
                             f"shorten the end-effector or group names")
        seen[head] = ident


def check_lines(files):
    """No emitted line is longer than C99's logical source line limit."""
    for path, text in sorted(files.items()):
        for number, line in enumerate(text.split("\n"), 1):
            if len(line) > MAX_LINE:
                raise ModelError(f"{path}:{number}: a generated line of {len(line)} characters "
                                 f"exceeds C99's {MAX_LINE}; shorten the model's names")
