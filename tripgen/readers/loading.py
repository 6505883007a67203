"""Resolve a MODEL argument to a Robot: a ``.urdf`` file, ``path/to/file.py:attribute`` or
``package.module:attribute`` naming a Robot or a function returning one.

Loading a model runs the user's code: whatever it raises (``SystemExit`` and ``GeneratorExit``
included) becomes a ModelError naming the model, and it must finish within
``TRIPGEN_MODEL_TIMEOUT`` seconds (default 600; 0 for no limit), so a model that loops does not
hang a build.  Ctrl-C (KeyboardInterrupt) passes through.
"""
import contextlib
import importlib
import importlib.util
import inspect
import os
import signal
import sys
import threading

from ..constants import MODEL_FILE_FORMATS, MODEL_FILE_SUFFIXES
from ..errors import ModelError, UsageError
from ..model import Robot
from ..settings import seconds_from_environment
from . import from_dh, from_mjcf, from_urdf

# each reader of MODEL_FILE_FORMATS: what a missing file is called, and how it is read
READERS = {"urdf": ("URDF file", from_urdf), "mjcf": ("MuJoCo (MJCF) file", from_mjcf),
           "dh": ("DH table file", from_dh)}


def reference_from(spec, out_dir):
    """How ``tripgen.json`` in ``out_dir`` refers to the model: file models relative to that
    directory (so the record does not depend on where the checkout lives), others as given."""
    target, sep, attribute = spec.rpartition(":")
    if spec.lower().endswith(MODEL_FILE_SUFFIXES):
        return _relative(spec, out_dir)
    if sep and target.endswith(".py"):
        return f"{_relative(target, out_dir)}:{attribute}"
    return spec


PROJECT_MARKERS = ("pyproject.toml", "setup.py", "CMakeLists.txt", "Makefile")


def project_of(directory):
    """The project a generated folder belongs to: the nearest folder above it (itself included)
    that is a git work tree (holds ``.git``), else the nearest that holds one of
    ``PROJECT_MARKERS``; None if there is neither."""
    folder = os.path.realpath(directory)
    candidates = []
    while True:
        candidates.append(folder)
        parent = os.path.dirname(folder)
        if parent == folder:
            break
        folder = parent
    for test in (lambda f: os.path.exists(os.path.join(f, ".git")),
                 lambda f: any(os.path.isfile(os.path.join(f, m)) for m in PROJECT_MARKERS)):
        found = next((f for f in candidates if test(f)), None)
        if found:
            return found
    return None


# the examples tripgen ships: recorded references to them are tripgen's own code
TRUSTED_MODULES = ("tripgen.robots", "tripgen.trip.robots")
# the entry-point group in which a distribution declares the modules that hold its tripgen
# models (``[project.entry-points."tripgen.models"] arms = "mypackage.robots"``)
MODELS_ENTRY_POINTS = "tripgen.models"


def resolve_reference(reference, directory):
    """The MODEL argument that ``reference`` (from ``directory``'s tripgen.json) stands for.

    A recorded model must not make tripgen run code from elsewhere. A file model is used only
    if it resolves inside the folder's project (:func:`project_of`). A module reference
    ``package.module:attribute`` is used only where the module is one of tripgen's examples
    (``TRUSTED_MODULES``), lies in a module an installed distribution declares in the entry
    points ``tripgen.models``, or has its source inside the folder's project -- found without
    importing anything; its attribute must then be a Robot or a function the module defines
    (:func:`load_recorded`). Otherwise ModelError, asking for ``--model``.
    """
    target, sep, attribute = reference.rpartition(":")
    if reference.lower().endswith(MODEL_FILE_SUFFIXES):
        path = os.path.normpath(os.path.join(directory, reference))
    elif sep and target.endswith(".py"):
        path = os.path.normpath(os.path.join(directory, target))
    else:
        _require_trusted_module(reference, target if sep else reference, directory)
        return reference
    root = _project_around(directory)
    real = os.path.realpath(path)
    if _inside(directory, real):
        raise ModelError(f"{directory}/tripgen.json names the model {reference!r}, which lies "
                         f"inside the generated folder itself: a folder does not bring its own "
                         f"model; give the model with --model")
    if root is None or not _inside(root, real):
        where = f"outside the project {root}" if root else \
            "and the folder belongs to no project (no .git, pyproject.toml, setup.py, " \
            "CMakeLists.txt or Makefile above it)"
        raise ModelError(f"{directory}/tripgen.json names the model {reference!r} ({real}), "
                         f"{where}; give the model with --model")
    return path if reference.lower().endswith(MODEL_FILE_SUFFIXES) else f"{path}:{attribute}"


def load_recorded(reference, directory, args=None):
    """The Robot of a model reference recorded in ``directory``'s tripgen.json, by the rule of
    :func:`resolve_reference`."""
    spec = resolve_reference(reference, directory)
    return load_robot(spec, args, defined_there=":" in spec and not spec.lower().endswith(
        MODEL_FILE_SUFFIXES))


def declared_model_modules():
    """The modules installed distributions declare in the entry points ``tripgen.models``."""
    from importlib import metadata
    try:
        points = metadata.entry_points(group=MODELS_ENTRY_POINTS)
    except Exception:    # a broken distribution's metadata: none declared
        return ()
    return tuple(point.value.split(":")[0].strip() for point in points)


def module_origin(name):
    """The source file of module ``name`` (``a.b.c``) found on sys.path without importing it or
    its packages; None where it is not found (or has no file: built in, frozen)."""
    from importlib.machinery import PathFinder
    path, origin = None, None
    for part in name.split("."):
        if not part.isidentifier():
            return None
        try:
            found = PathFinder.find_spec(part, path)
        except (ImportError, ValueError):
            return None
        if found is None:
            return None
        origin = found.origin if found.has_location else None
        path = found.submodule_search_locations
        if path is None and part != name.split(".")[-1]:
            return None     # a module, not a package, with submodules asked for
    return origin


def _under(module, packages):
    return any(module == p or module.startswith(p + ".") for p in packages)


def _project_around(directory):
    """The project a generated folder lies in, looked for from its parent up (a folder's own
    .git or Makefile does not make it a project whose code tripgen runs)."""
    return project_of(os.path.dirname(os.path.realpath(directory)))


def _inside(root, path):
    root, path = os.path.realpath(root), os.path.realpath(path)
    return os.path.commonpath([root, path]) == root


def _installed_code():
    """Where Python's own and installed modules live (a project's virtual environment is not
    the project's code)."""
    import sysconfig
    paths = sysconfig.get_paths()
    return {paths[k] for k in ("stdlib", "platstdlib", "purelib", "platlib") if k in paths} | \
        {sys.prefix, sys.base_prefix, sys.exec_prefix}


def _require_trusted_module(reference, module, directory):
    if _under(module, TRUSTED_MODULES) or _under(module, declared_model_modules()):
        return
    origin = module_origin(module)
    root = _project_around(directory)
    if origin and root and _inside(root, origin) and not _inside(directory, origin) and not any(
            _inside(installed, origin) for installed in _installed_code()):
        return
    raise ModelError(f"{directory}/tripgen.json names the model {reference!r}: a module that is "
                     f"neither tripgen's examples, declared by an installed distribution (entry "
                     f"points {MODELS_ENTRY_POINTS!r}) nor inside the folder's project "
                     f"({root or 'none'}); a recorded model does not run other code: give the "
                     f"model with --model")


def _relative(path, out_dir):
    return os.path.relpath(os.path.abspath(path), os.path.abspath(out_dir)).replace(os.sep, "/")


class _ModelTimeout(BaseException):
    """Raised into a model's code when it runs longer than TRIPGEN_MODEL_TIMEOUT."""


@contextlib.contextmanager
def _time_limit(spec):
    seconds = seconds_from_environment("TRIPGEN_MODEL_TIMEOUT", 600)
    if seconds <= 0 or not hasattr(signal, "setitimer") or \
            threading.current_thread() is not threading.main_thread():
        yield
        return

    def expire(signum, frame):
        raise _ModelTimeout()

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    except _ModelTimeout:
        raise ModelError(f"model {spec!r}: loading it did not finish within {seconds:g} s "
                         f"(TRIPGEN_MODEL_TIMEOUT)") from None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


class ModelArgumentError(UsageError):
    """A model argument (``name:=value``) is malformed or given to a model that takes none: a
    usage error."""


def parse_model_args(words):
    """``{name: value}`` of xacro arguments written ``name:=value``."""
    args = {}
    for word in words or ():
        name, sep, value = str(word).partition(":=")
        if not sep or not name or ":=" in value:
            raise ModelArgumentError(f"model argument {word!r} is not name:=value (several end "
                                     f"effectors: --endeffector a,b or --endeffector a "
                                     f"--endeffector b)")
        args[name] = value
    return args


def load_robot(spec, args=None, defined_there=False):
    """The Robot that ``spec`` names (``args``: ``name:=value`` words or ``{name: value}`` for a
    .xacro model); ModelError (naming the spec) if it names none. ``defined_there``: a
    ``module:attribute``'s function must be one the module defines (a recorded model)."""
    args = args if isinstance(args, dict) else parse_model_args(args)
    if args and not str(spec).lower().endswith(".xacro"):
        raise ModelArgumentError(f"model {spec!r}: arguments {sorted(args)} are for .xacro "
                                 f"models")
    with _time_limit(spec):
        return _load_robot(spec, args, defined_there)


def _load_robot(spec, args, defined_there=False):
    if not isinstance(spec, str) or not spec:
        raise ModelError(f"model {spec!r}: expected a .urdf or .dh.json file or module:attribute")
    for suffix, reader in MODEL_FILE_FORMATS:
        if spec.lower().endswith(suffix):
            what, read = READERS[reader]
            if not os.path.isfile(spec):
                raise ModelError(f"model {spec!r}: no such {what}")
            # (only a xacro file takes arguments: the check above refused them elsewhere)
            return Robot(read(spec, args) if reader == "urdf" else read(spec))
    target, sep, attribute = spec.rpartition(":")
    if not sep or not target or not attribute:
        raise ModelError(f"model {spec!r}: expected a .urdf or .dh.json file, "
                         f"path/to/file.py:attribute or "
                         f"package.module:attribute")
    module = _load_module(target, spec)
    if not hasattr(module, attribute):
        raise ModelError(f"model {spec!r}: {target!r} has no attribute {attribute!r}")
    value = getattr(module, attribute)
    if defined_there and callable(value) and not isinstance(value, Robot) and (
            not inspect.isfunction(value) or not _under(value.__module__, (module.__name__,))):
        raise ModelError(f"model {spec!r}: {attribute!r} is not a function {target!r} defines "
                         f"(a recorded model is a Robot or a function of its module)")
    if callable(value) and not isinstance(value, Robot):
        value = _run(value, spec)
    if not isinstance(value, Robot):
        raise ModelError(f"model {spec!r}: {attribute!r} is a {type(value).__name__}, not a Robot "
                         f"or a function returning one")
    return value


def _load_module(target, spec):
    if target.endswith(".py"):
        if not os.path.isfile(target):
            raise ModelError(f"model {spec!r}: no such file {target!r}")
        name = "tripgen_model_" + os.path.splitext(os.path.basename(target))[0]
        module_spec = importlib.util.spec_from_file_location(name, target)
        module = importlib.util.module_from_spec(module_spec)
        _run(lambda: module_spec.loader.exec_module(module), spec)
        return module
    return _run(lambda: importlib.import_module(target), spec)


def _run(action, spec):
    try:
        return action()
    except ModelError:
        raise
    except ModuleNotFoundError as exc:
        raise ModelError(f"model {spec!r}: cannot import {exc.name!r}") from exc
    except SystemExit as exc:   # sys.exit(0) in a model must never pass for a successful run
        raise ModelError(f"model {spec!r}: loading it called sys.exit({exc.code!r})") from None
    except (KeyboardInterrupt, _ModelTimeout):
        raise
    except BaseException as exc:  # the user's model file failed: report it as the model's error
        raise ModelError(f"model {spec!r}: loading it raised {type(exc).__name__}: {exc}") from exc
