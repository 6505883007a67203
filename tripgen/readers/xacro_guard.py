"""Expressions of a ``.xacro`` file kept away from Python's internals while it is expanded.

xacro evaluates ``${...}`` and ``$(eval ...)`` with Python's ``eval``: its own guard refuses names
that start with ``__`` only, so an expression such as ``python.vars(python.type)['__sub' ...]``
reaches ``object.__subclasses__()`` and from there any class (``subprocess.Popen``), and
``$(eval ...)`` even sees Python's builtins (``open``, ``exec``). While tripgen expands a file,
both go through :func:`check`, which refuses -- naming the expression -- any name or attribute
that starts with ``_``, any string holding ``__``, and the few callables that open the way to an
object's type, its attributes or new code; those callables also leave xacro's namespaces for
the expansion (``python['vars']``, a key built at run time), and ``$(eval ...)`` runs without
builtins. A URDF's
arithmetic, properties, math functions and conditionals pass. Expanding xacro still runs the
file's expressions: it is a program of the file's author (the README says so).
"""
import ast
import contextlib

# callables that reach an object's type, attributes or namespace, or run new code
FORBIDDEN = frozenset({"vars", "type", "getattr", "setattr", "delattr", "globals", "locals",
                       "eval", "exec", "compile", "open", "breakpoint", "input", "help",
                       "memoryview", "object", "super", "classmethod", "staticmethod",
                       "property", "dir", "id", "mro", "format", "format_map"})


class UnsafeExpression(Exception):
    """A xacro expression tripgen does not evaluate."""


def check(expression):
    """Raise UnsafeExpression where ``expression`` could reach Python's internals."""
    try:
        tree = ast.parse(expression.strip(), mode="eval")
    except SyntaxError:
        return      # xacro reports it
    for node in ast.walk(tree):
        name = node.id if isinstance(node, ast.Name) else \
            node.attr if isinstance(node, ast.Attribute) else None
        if name is not None and (name.startswith("_") or name in FORBIDDEN):
            raise UnsafeExpression(f"expression {expression.strip()!r} uses {name!r}, which "
                                   f"tripgen does not evaluate in a xacro file (it reaches "
                                   f"Python's internals)")
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and \
                "__" in node.value:
            raise UnsafeExpression(f"expression {expression.strip()!r} holds the string "
                                   f"{node.value!r}; tripgen does not evaluate '__' names in a "
                                   f"xacro file")


@contextlib.contextmanager
def guarded(xacro_module):
    """xacro's evaluation of ``${...}`` and ``$(eval ...)`` checked for the block."""
    from xacro import substitution_args
    safe_eval, eval_extension = xacro_module.safe_eval, substitution_args._eval

    def checked_eval(expr, globals, locals=None):
        check(expr)
        return safe_eval(expr, globals, locals)

    def checked_extension(text, context):
        check(text)
        context.setdefault("arg", {})
        symbols = {"arg": lambda name: substitution_args.convert_value(
            substitution_args._eval_arg(name, args=context["arg"]), "auto"),
            "dirname": lambda: substitution_args._eval_dirname(context["filename"])}
        symbols.update(substitution_args._eval_dict)
        return str(eval(compile(text.strip(), "<$(eval)>", "eval"), {"__builtins__": {}},
                        substitution_args._DictWrapper(context["arg"], symbols)))

    # (the check sees names, not values: python['vars'] or a string built at run time would pass
    # it, so the callables that reach a type's internals also leave xacro's namespaces)
    removed = []
    for namespace in _namespaces(xacro_module):
        for name in REMOVED:
            if name in namespace:
                removed.append((namespace, name, namespace.pop(name)))
    xacro_module.safe_eval, substitution_args._eval = checked_eval, checked_extension
    try:
        yield
    finally:
        xacro_module.safe_eval, substitution_args._eval = safe_eval, eval_extension
        for namespace, name, value in removed:
            namespace[name] = value


# taken out of xacro's symbols while tripgen expands a file
REMOVED = ("type", "vars", "getattr", "setattr", "delattr", "globals", "locals", "eval", "exec",
           "compile", "open", "__import__", "object", "super", "dir")


def _namespaces(xacro_module):
    symbols = getattr(xacro_module, "_global_symbols", None)
    if not isinstance(symbols, dict):
        return []
    return [symbols] + [value for value in symbols.values() if isinstance(value, dict)]
