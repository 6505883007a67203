"""The one boundary with casadi's code generator: its C text for the kernels, and every rewrite of
that text, each checked against the shape it expects.

casadi writes double literals and libm calls also for ``casadi_real`` float, and one sin and one
cos per revolute joint.  Three rewrites make float kernels float-only and cheap: ``floatify``
(``sin`` → ``sinf``, ``0.5`` → ``0.5f``), ``runtime_trig`` (``sinf`` → the runtime's
``<p>_rt_sin``) and ``share_sincos`` (one ``<p>_rt_sincos`` for the sin and cos of one
variable).  They match casadi's exact line shape; where a casadi release writes another, the
rewrite's check raises :class:`CasadiTextChanged` naming it -- never silently slower or double
code (tests/test_casadi_text.py holds the text they are written against).
"""
import os
import re
import tempfile

import casadi

from ..errors import TripgenError

_MATH = ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "exp",
         "log", "sqrt", "fabs", "fmin", "fmax", "floor", "ceil", "pow", "fmod", "copysign", "erf",
         "log1p", "expm1", "hypot")
_TOKENS = re.compile(r"""
    (?P<comment>/\*.*?\*/|//[^\n]*)
  | (?P<string>"(?:\\.|[^"\\])*")
  | (?P<call>(?<![\w.])(?:%s)(?=\s*\())
  | (?P<number>(?<![\w.])(?:\d+\.\d*|\.\d+)(?:[eE][+-]?\d+)?(?![\w.])
              |(?<![\w.])\d+[eE][+-]?\d+(?![\w.]))
""" % "|".join(_MATH), re.S | re.X)
_COMMENTS_AND_STRINGS = re.compile(r'/\*.*?\*/|//[^\n]*|"(?:\\.|[^"\\])*"', re.S)
_TRIG_CALL = re.compile(r"^(\s*)(a\d+)=(\w+)_rt_(sin|cos)\((a\d+)\);$")
_ASSIGNMENT = re.compile(r"^\s*(a\d+)=")
_FUNCTION_START = "static int casadi_f"


class CasadiTextChanged(TripgenError):
    """casadi's C text is not the shape a rewrite of it expects (another casadi release): the
    message names the rewrite; tripgen's pin on casadi's version should have kept it out."""


def _changed(rewrite, what):
    raise CasadiTextChanged(f"casadi {casadi.__version__}'s C text is not the shape tripgen's "
                            f"{rewrite} rewrites ({what}); install the casadi version "
                            f"pyproject.toml pins")


def _code(text):
    return _COMMENTS_AND_STRINGS.sub(" ", text)


def floatify(code):
    """Turn double literals and double libm calls of C code into their float forms; checked:
    no ``double`` remains outside comments and strings."""
    def replace(match):
        if match.group("call"):
            return match.group("call") + "f"
        if match.group("number"):
            return match.group("number") + "f"
        return match.group(0)
    result = _TOKENS.sub(replace, code)
    if re.search(r"\bdouble\b", _code(result)):
        _changed("floatify", "a 'double' it does not turn into float")
    return result


def runtime_trig(source, prefix):
    """Float kernels call the runtime's sine, cosine and atan2 (tgrt_math.c) instead of libm's
    (declared in the runtime's header only: MISRA 8.5)."""
    return re.sub(r"\b(sin|cos|atan2)f\(", rf"{prefix}_rt_\1(", source)


def share_sincos(source, prefix):
    """Float kernels: where casadi computes both sin(x) and cos(x) of one variable (every
    revolute joint), one ``<p>_rt_sincos`` call gives both (one argument reduction).  The first
    of the two calls becomes the sincos call, which parks the other value in a temporary that
    the second call's line reads; an assignment to the argument in between ends the pairing.
    Checked: every sine or cosine call is a line of the shape it pairs."""
    lines = source.split("\n")
    pairs, starts, open_calls = [], [], {}   # open_calls: argument -> (line, kind)
    calls = 0
    for index, line in enumerate(lines):
        if line.startswith(_FUNCTION_START):
            starts.append(index)
            open_calls = {}
        calls += len(re.findall(rf"\b{prefix}_rt_(?:sin|cos)\(", line))
        match = _TRIG_CALL.match(line)
        if match and match.group(3) == prefix:
            calls -= 1
            kind, argument = match.group(4), match.group(5)
            first = open_calls.pop(argument, None)
            if first is not None and first[1] != kind:
                pairs.append((first[0], index))
            else:
                open_calls[argument] = (index, kind)
        assigned = _ASSIGNMENT.match(line)
        if assigned:
            open_calls.pop(assigned.group(1), None)
    if calls:
        _changed("share_sincos", f"{calls} sine or cosine calls outside lines 'aN={prefix}_rt_sin"
                                 f"(aM);'")
    if pairs and not starts:
        _changed("share_sincos", f"no function starts with '{_FUNCTION_START}'")
    declarations = {}
    for number, (first, second) in enumerate(pairs):
        indent, target, _, kind, argument = _TRIG_CALL.match(lines[first]).groups()
        temporary = f"tg_{number}"
        sin_out, cos_out = (target, temporary) if kind == "sin" else (temporary, target)
        lines[first] = f"{indent}{prefix}_rt_sincos({argument}, &{sin_out}, &{cos_out});"
        lines[second] = f"{indent}{_TRIG_CALL.match(lines[second]).group(2)}={temporary};"
        declarations.setdefault(max(s for s in starts if s < first), []).append(temporary)
    for start, names in sorted(declarations.items(), reverse=True):
        lines.insert(start + 1, "  casadi_real " + ", ".join(names) + ";")
    return "\n".join(lines)


def generated_text(functions, prefix, real, stem):
    """``(source, header)``: casadi's code for ``functions`` as it writes it (deterministic),
    into a private folder (its prefix argument: no change of the working directory)."""
    options = {"with_header": True, "casadi_real": real, "casadi_int": "int",
               "prefix": f"{prefix}_cg_"}
    with tempfile.TemporaryDirectory() as tmp:
        generator = casadi.CodeGenerator(f"{stem}.c", options)
        for function in functions:
            generator.add(function)
        generator.generate(tmp + os.sep)
        texts = []
        for suffix in (".c", ".h"):
            path = os.path.join(tmp, stem + suffix)
            if not os.path.isfile(path):
                _changed("generated_text", f"no {stem}{suffix} where it was asked to write it")
            with open(path, encoding="utf-8") as handle:
                texts.append(handle.read())
    return texts[0], texts[1]


def kernel_sources(functions, prefix, real, stem):
    """``(source, header)`` of the kernels as tripgen ships them: casadi's text, in float
    floatified, with the runtime's trigonometry and shared sine-cosine calls in the source."""
    source, header = generated_text(functions, prefix, real, stem)
    if real == "float":
        source, header = floatify(source), floatify(header)
        source = share_sincos(runtime_trig(source, prefix), prefix)
    return source, header
