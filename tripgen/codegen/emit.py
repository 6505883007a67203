"""Render C text from the IR with jinja2 (casadi's kernels: :mod:`tripgen.codegen.casadi_text`)."""
import functools
from importlib import resources

import jinja2

from .naming import c_comment, c_string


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


@jinja2.pass_context
def _c_real_filter(context, value):
    """``value | c_real``: a literal in the precision of the ``spec`` rendered."""
    return c_real(value, context["spec"].real)


@jinja2.pass_context
def _c_neg_real_filter(context, value):
    """``value | c_neg_real``: the same, None meaning -infinity."""
    real = context["spec"].real
    return "-" + c_real(None, real) if value is None else c_real(value, real)


@functools.lru_cache(maxsize=None)
def environment():
    """The one environment of the package's templates: each is compiled once per process (its
    filters read the precision from the context, so it serves every robot)."""
    loader = jinja2.FileSystemLoader(str(resources.files("tripgen.templates")))
    env = jinja2.Environment(loader=loader, undefined=jinja2.StrictUndefined,
                             keep_trailing_newline=True, trim_blocks=True, lstrip_blocks=True,
                             autoescape=False)
    env.filters["c_string"] = c_string
    env.filters["c_comment"] = c_comment
    env.filters["c_plus"] = c_plus
    env.filters["c_real"] = _c_real_filter
    env.filters["c_neg_real"] = _c_neg_real_filter
    return env


def render(template, spec, **extra):
    return environment().get_template(template).render(spec=spec, **extra)
