"""Render C text from the IR: casadi's CodeGenerator for the kernels, jinja2 for everything else.

In float mode casadi still writes double literals and double libm calls; ``floatify`` rewrites
them (``sin`` → ``sinf``, ``0.5`` → ``0.5f``) outside comments and strings, so no double arithmetic
remains.
"""
import os
import re
import tempfile
from importlib import resources

import casadi
import jinja2

from .naming import c_comment, c_string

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


def floatify(code):
    """Turn double literals and double libm calls of C code into their float forms."""
    def replace(match):
        if match.group("call"):
            return match.group("call") + "f"
        if match.group("number"):
            return match.group("number") + "f"
        return match.group(0)
    return _TOKENS.sub(replace, code)


_TRIG_CALL = re.compile(r"^(\s*)(a\d+)=(\w+)_rt_(sin|cos)\((a\d+)\);$")
_ASSIGNMENT = re.compile(r"^\s*(a\d+)=")


def share_sincos(source, prefix):
    """Float kernels: where casadi computes both sin(x) and cos(x) of one variable (every
    revolute joint), one ``<p>_rt_sincos`` call gives both (one argument reduction).  The first
    of the two calls becomes the sincos call, which parks the other value in a temporary that
    the second call's line reads; an assignment to the argument in between ends the pairing."""
    lines = source.split("\n")
    pairs, starts, open_calls = [], [], {}   # open_calls: argument -> (line, kind)
    for index, line in enumerate(lines):
        if line.startswith("static int casadi_f"):
            starts.append(index)
            open_calls = {}
        match = _TRIG_CALL.match(line)
        if match and match.group(3) == prefix:
            kind, argument = match.group(4), match.group(5)
            first = open_calls.pop(argument, None)
            if first is not None and first[1] != kind:
                pairs.append((first[0], index))
            else:
                open_calls[argument] = (index, kind)
        assigned = _ASSIGNMENT.match(line)
        if assigned:
            open_calls.pop(assigned.group(1), None)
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


def casadi_sources(functions, prefix, real, stem):
    """``(source, header)`` text of casadi's code for ``functions`` (deterministic)."""
    options = {"with_header": True, "casadi_real": real, "casadi_int": "int",
               "prefix": f"{prefix}_cg_"}
    with tempfile.TemporaryDirectory() as tmp:
        generator = casadi.CodeGenerator(f"{stem}.c", options)
        for function in functions:
            generator.add(function)
        cwd = os.getcwd()
        try:
            os.chdir(tmp)   # casadi writes into the working directory
            generator.generate()
        finally:
            os.chdir(cwd)
        with open(os.path.join(tmp, f"{stem}.c"), encoding="utf-8") as handle:
            source = handle.read()
        with open(os.path.join(tmp, f"{stem}.h"), encoding="utf-8") as handle:
            header = handle.read()
    if real == "float":
        source, header = floatify(source), floatify(header)
    return source, header


def c_real(value, real):
    """A C literal of ``value`` in the generated precision; None means +infinity."""
    if value is None:
        return "INFINITY" if real == "float" else "HUGE_VAL"
    text = repr(float(value))
    if text in ("inf", "-inf"):
        return ("" if text == "inf" else "-") + c_real(None, real)
    if "." not in text and "e" not in text:
        text += ".0"
    return text + ("f" if real == "float" else "")


def c_plus(pointer, offset):
    """``pointer + offset`` in C, or the pointer alone at offset 0 (MISRA 2.2: no `+ 0`)."""
    return f"{pointer} + {offset}" if offset else pointer


def environment():
    loader = jinja2.FileSystemLoader(str(resources.files("tripgen.templates")))
    env = jinja2.Environment(loader=loader, undefined=jinja2.StrictUndefined,
                             keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                             autoescape=False)
    env.filters["c_string"] = c_string
    env.filters["c_comment"] = c_comment
    env.filters["c_plus"] = c_plus
    return env


def render(template, spec, **extra):
    env = environment()
    real = spec.real
    env.filters["c_real"] = lambda value: c_real(value, real)
    env.filters["c_neg_real"] = lambda value: "-" + c_real(None, real) if value is None \
        else c_real(value, real)
    return env.get_template(template).render(spec=spec, **extra)
