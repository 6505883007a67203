"""Build a generated directory into a Python extension with cffi (API mode, out of line).

The extension is compiled into a cache keyed by everything it is built from (the folder's files,
the binding, tripgen's, cffi's and Python's versions): a folder built once loads again at once,
and a changed folder builds anew. Only the extension stays in the cache; the compiler's
intermediate files go with the scratch folder it ran in. Never in the generated directory or the
source tree.

The binding is the folder's own public header (preprocessed by the C compiler: the declarations
with their sizes as numbers, plus its integer macros), and loops over many states
(templates/cffi/PREFIX_batch.c.j2) for tripgen.load's batch calls.
"""
import atexit
import contextlib
import glob
import hashlib
import importlib.util
import json
import os
import re
import shlex
import shutil
import stat
import subprocess
import sys
import sysconfig
import tempfile

from ..errors import EXIT_STALE, EXIT_USAGE, TripgenError
from . import objects as object_store
from .objects import owned_privately


class ValidationError(TripgenError):
    """A generated directory cannot be built or loaded."""


@contextlib.contextmanager
def _captured_stderr(stream):
    """Send what the compiler writes to file descriptor 2 into ``stream`` for the block."""
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        os.dup2(stream.fileno(), 2)
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


class CacheError(ValidationError):
    """The build cache cannot be created or written (exit 2: the environment's, not the
    model's)."""

    exit_code = EXIT_USAGE


class BuildError(ValidationError):
    """The generated C of a directory does not compile: validation fails (exit 1)."""

    exit_code = EXIT_STALE


MANIFEST_BYTES = 1 << 20
MANIFEST_KEYS = {"name": str, "model": str, "real": str, "endeffectors": list, "model_hash": str}


def read_manifest(directory):
    path = os.path.join(directory, "tripgen.json")
    try:
        # (a regular file of a sane size: not a FIFO that hangs, not /dev/zero)
        info = os.lstat(path)
        if not stat.S_ISREG(info.st_mode) or info.st_size > MANIFEST_BYTES:
            raise ValidationError(f"{path}: not a tripgen manifest (a regular file of at most "
                                  f"{MANIFEST_BYTES} bytes)")
        with open(path, encoding="utf-8") as handle:
            manifest = json.load(handle)
    except FileNotFoundError:
        raise ValidationError(f"{directory}: no tripgen.json; is this a directory tripgen "
                              f"generated?") from None
    except (OSError, ValueError) as exc:
        raise ValidationError(f"{path}: cannot be read: {exc}") from None
    if not isinstance(manifest, dict) or any(not isinstance(manifest.get(k), t)
                                             for k, t in MANIFEST_KEYS.items()):
        raise ValidationError(f"{path}: not a tripgen manifest (it needs "
                              f"{', '.join(MANIFEST_KEYS)})")
    # (the name makes file names and C symbols: '../x' must not reach outside the folder)
    from ..codegen.naming import NamingError, check_prefix
    try:
        check_prefix(manifest["name"], f"{path}: its name")
    except NamingError as exc:
        raise ValidationError(str(exc)) from None
    return manifest


COMPILE_ARGS = ["-std=c99", "-O2"]
# flags for the extension's C after tripgen's own (e.g. "-O0 -g" to step into the generated C
# from Python, "-march=native"); part of the cache key
EXTRA_FLAGS_VARIABLE = "TRIPGEN_CFLAGS"


def compile_args():
    """The flags the extension's C files are compiled with."""
    from ..settings import flags_from_environment
    return COMPILE_ARGS + flags_from_environment(EXTRA_FLAGS_VARIABLE)
INTEGER_MACRO = re.compile(r"^#define ([A-Z][A-Z0-9_]*) (-?[0-9]+)(?=[ \t]|$)", re.M)


def cache_root(cache_dir=None):
    """The folder of built extensions: ``cache_dir``, else $TRIPGEN_CACHE_DIR, else
    $XDG_CACHE_HOME/tripgen, else ~/.cache/tripgen."""
    if cache_dir:
        return os.path.abspath(cache_dir)
    if os.environ.get("TRIPGEN_CACHE_DIR"):
        return os.path.abspath(os.environ["TRIPGEN_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "tripgen")


def _compiler():
    return shlex.split(os.environ.get("CC") or sysconfig.get_config_var("CC") or "cc")


def _header_text(directory, prefix):
    path = os.path.join(directory, f"{prefix}.h")
    try:
        with open(path, encoding="utf-8") as handle:
            return handle.read()
    except OSError:
        raise ValidationError(f"{directory}: {prefix}.h is missing or unreadable") from None


def header_cdef(directory, prefix):
    """cffi declarations of ``<prefix>.h``: the preprocessed header and its integer macros."""
    header = os.path.join(directory, f"{prefix}.h")
    text = _header_text(directory, prefix)
    try:
        result = subprocess.run(_compiler() + ["-E", "-P", "-x", "c", header],
                                capture_output=True, text=True, check=False)
    except FileNotFoundError as exc:
        raise ValidationError(f"{directory}: no C compiler ({exc.filename}) to build its C; "
                              f"install gcc or set CC") from None
    if result.returncode != 0:
        detail = (result.stderr.strip().splitlines() or [""])[0]
        raise BuildError(f"{header}: the C compiler cannot read it: {detail}")
    macros = "".join(f"#define {name} {value}\n" for name, value in INTEGER_MACRO.findall(text))
    return result.stdout + macros


def _folder_digest(directory, binding):
    """What the extension is built from: every C file and header of the folder, its manifest,
    the binding, and tripgen's, cffi's, Python's and the build's settings."""
    digest = hashlib.sha256()
    from .. import __version__
    import cffi
    for part in (__version__, cffi.__version__, sys.version, sysconfig.get_platform(),
                 " ".join(_compiler() + compile_args()), os.environ.get("CFLAGS", ""),
                 os.environ.get("LDFLAGS", ""), binding):
        digest.update(part.encode() + b"\0")
    names = sorted(n for n in os.listdir(directory)
                   if n.endswith((".c", ".h")) or n == "tripgen.json")
    for name in names:
        digest.update(name.encode() + b"\0")
        try:
            with open(os.path.join(directory, name), "rb") as handle:
                digest.update(handle.read())
        except OSError as exc:
            raise ValidationError(f"{directory}: {name} cannot be read ({exc.strerror})") \
                from None
        digest.update(b"\0")
    return digest.hexdigest()


def build(directory, cdef, build_dir=None, source=""):
    """Compile ``directory``'s C files with cffi, or take them from the cache; returns the loaded
    module (``.lib``, ``.ffi``). ``cdef``: the declarations to bind (or a function making them,
    called only where the cache has no build: they follow from the folder's header); ``source``:
    C added to the extension (after ``#include "<prefix>.h"``); ``build_dir``: the cache folder
    (default: :func:`cache_root`)."""
    from ..codegen.naming import c_sources

    manifest = read_manifest(directory)
    prefix = manifest["name"]
    directory = os.path.abspath(directory)
    sources = [os.path.join(directory, f) for f in c_sources(prefix)]
    for path in sources:
        if not os.path.isfile(path):
            raise ValidationError(f"{directory}: {os.path.basename(path)} is missing")
    key = _folder_digest(directory, (cdef if isinstance(cdef, str) else "header") + "\0" + source)
    module_name = f"_tripgen_{prefix}_{manifest['real']}_{key[:16]}"
    root = _private_root(cache_root(build_dir))
    final = os.path.join(root, module_name)

    def compiled():
        return _compile(directory, prefix, cdef if isinstance(cdef, str) else cdef(), source,
                        sources, root, final, module_name)

    library = _cached(final, module_name) or compiled()
    if library is None:
        raise ValidationError(f"{final}: the build just made is not in the cache (another "
                              f"process removed it?); try again")
    if module_name in sys.modules:
        return sys.modules[module_name]
    module = _import(module_name, library)
    if module is None:    # a corrupt entry (truncated, not a library): built anew
        warn(f"{final}: the cached build cannot be loaded; building it again")
        shutil.rmtree(final, ignore_errors=True)
        library = compiled()
        module = _import(module_name, library)
        if module is None:
            raise ValidationError(f"{directory}: its build {library} cannot be loaded")
    sys.modules[module_name] = module
    return module


def warn(message):
    print(f"tripgen: warning: {message}", file=sys.stderr)


def _import(module_name, library):
    spec = importlib.util.spec_from_file_location(module_name, library)
    try:
        module = importlib.util.module_from_spec(spec)   # (dlopen: a corrupt library fails here)
        spec.loader.exec_module(module)
    except (ImportError, OSError):
        return None
    return module


_FALLBACK = {}


def _private_root(root):
    """The cache folder, created private (0700); where it is not the user's or others may write
    it, a private temporary one for this process (with a warning): a build planted there would
    run on load."""
    try:
        os.makedirs(root, mode=0o700, exist_ok=True)
    except OSError as exc:
        raise CacheError(f"{root}: cannot create the build cache there ({exc.strerror}); "
                         f"set TRIPGEN_CACHE_DIR to a writable folder") from None
    if owned_privately(root):
        return root
    try:
        if os.lstat(root).st_uid == os.getuid() and not os.path.islink(root):
            os.chmod(root, 0o700)      # the user's own, made under a loose umask: made private
            return root
    except OSError:
        pass
    if root not in _FALLBACK:
        _FALLBACK[root] = tempfile.mkdtemp(prefix="tripgen-cache-")
        atexit.register(shutil.rmtree, _FALLBACK[root], True)
        warn(f"{root}: the build cache is not yours alone (owner or mode); building in "
             f"{_FALLBACK[root]} instead")
    return _FALLBACK[root]


def _cached(folder, module_name):
    """The cached library in ``folder``; None where there is none, or where the entry or the
    library is not the user's alone (then removed, with a warning, and built anew)."""
    found = glob.glob(os.path.join(folder, module_name + "*" +
                                   (sysconfig.get_config_var("EXT_SUFFIX") or ".so")))
    if not found:
        return None
    if not (owned_privately(folder) and owned_privately(found[0])):
        warn(f"{folder}: a cached build not yours alone (owner or mode); building it again")
        try:
            shutil.rmtree(folder)
        except OSError:
            raise ValidationError(f"{folder}: a cached build that is not yours alone and "
                                  f"cannot be removed; remove it or set TRIPGEN_CACHE_DIR") \
                from None
        return None
    return found[0]


def _compile(directory, prefix, cdef, source, sources, root, final, module_name):
    try:
        scratch = tempfile.mkdtemp(prefix=f".build-{prefix}-", dir=root)
    except OSError as exc:
        raise CacheError(f"{root}: cannot write into the build cache ({exc.strerror}); "
                         f"set TRIPGEN_CACHE_DIR to a writable folder") from None
    try:
        objects, cached = _objects(directory, sources, root, os.path.join(scratch, "objects"))
        try:
            built = _link(directory, prefix, cdef, source, objects, module_name,
                          os.path.join(scratch, "work"))
        except BuildError:
            if not cached:
                raise
            # (a cached object that does not link -- truncated, or not an object -- is
            # compiled again, and the extension with it)
            warn(f"{root}: a cached object of {directory} does not link; compiling it again")
            object_store.forget(root, cached)
            objects, _ = _objects(directory, sources, root, os.path.join(scratch, "again"))
            built = _link(directory, prefix, cdef, source, objects, module_name,
                          os.path.join(scratch, "work-again"))
        staged = os.path.join(scratch, "done")
        os.makedirs(staged, mode=0o700)
        os.chmod(staged, 0o700)
        os.chmod(built, 0o700)      # (whatever the umask: an entry must be the user's alone)
        os.replace(built, os.path.join(staged, os.path.basename(built)))
        try:
            os.rename(staged, final)
        except OSError:   # another process cached it first: use that one
            if _cached(final, module_name) is None:
                raise
        return _cached(final, module_name)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def _link(directory, prefix, cdef, source, objects, module_name, work):
    """The extension of ``objects`` and the binding, built by cffi in ``work``: its path."""
    import cffi

    with tempfile.TemporaryFile(mode="w+") as compiler_output:
        try:
            ffi = cffi.FFI()
            ffi.cdef(cdef)
            ffi.set_source(module_name, f'#include <stddef.h>\n#include "{prefix}.h"\n{source}',
                           extra_objects=objects, include_dirs=[directory],
                           extra_compile_args=compile_args())
            with _captured_stderr(compiler_output):
                return ffi.compile(tmpdir=work, verbose=False)
        except Exception as exc:   # a compiler failure: name the directory, the first error
            compiler_output.seek(0)
            raise _does_not_build(directory, compiler_output.read(), str(exc)) from None


def _objects(directory, sources, root, out):
    """The folder's C files compiled for the extension, all at once (one compiler per core:
    cffi's own build compiles them one after another), each taken from the cache's objects where
    it holds one (tripgen.validate.objects): ``(objects, keys of those taken from the cache)``;
    raises BuildError naming the folder and the first error."""
    os.makedirs(out)
    flags = shlex.split(sysconfig.get_config_var("CCSHARED") or "-fPIC") + \
        shlex.split(os.environ.get("CFLAGS", "")) + compile_args()
    try:
        results = object_store.compile_all(_compiler(), flags, sources, root, out, warn)
    except FileNotFoundError as exc:
        raise ValidationError(f"{directory}: no C compiler ({exc.filename}) to build its "
                              f"C; install gcc or set CC") from None
    for _, _, result in results:
        if result is not None and result.returncode != 0:
            raise _does_not_build(directory, result.stderr, result.stderr)
    return [obj for obj, _, _ in results], [key for _, key, _ in results if key]


def _does_not_build(directory, compiler_output, fallback):
    """The BuildError of a failed compile: the folder and the compiler's first error (else the
    first line of ``fallback``)."""
    errors = [line.strip() for line in compiler_output.splitlines() if "error" in line]
    detail = errors[0] if errors else (fallback.strip().splitlines() or [""])[0]
    return BuildError(f"{directory}: the generated C does not build: {detail}")


def binding_source(directory):
    """``(cdef, source)`` of a generated folder: a function making its header's declarations
    (the batch loops' and single calls' with them), and the batch loops and single calls."""
    from ..codegen import emit

    manifest = read_manifest(directory)
    prefix = manifest["name"]
    macros = dict(INTEGER_MACRO.findall(_header_text(directory, prefix)))
    nq, nv = (_macro(macros, f"{prefix.upper()}_{name}", directory) for name in ("NQ", "NV"))
    # the batch loop of each function that has one, called <p>_batch_<the name after <p>_>
    batches = {kind: [dict(row, batch=batch_name(prefix, row["name"]))
                      for row in entry_table(manifest) if row["kind"] == kind]
               for kind in BATCHED}
    # the single calls in numpy's layout, called <p>_py_<the name after <p>_>
    calls = {kind: [dict(row, call=call_name(prefix, row["name"]))
                    for row in entry_table(manifest) if row["kind"] == kind]
             for kind in CALLED}
    context = {"p": prefix, "P": prefix.upper(), "R": f"{prefix}_real_t", "nq": nq, "nv": nv,
               "batches": batches, "calls": calls}
    env = emit.environment()
    source = "".join(env.get_template(f"cffi/{name}").render(**context)
                     for name in ("PREFIX_batch.c.j2", "PREFIX_calls.c.j2"))
    declarations = "".join(f"int {name}({' '.join(arguments.split())});\n" for name, arguments
                           in re.findall(r"^static int (\w+)\(([^)]*)\)", source, re.M))
    return (lambda: header_cdef(directory, prefix) + declarations), source


def _macro(macros, name, directory):
    if name not in macros:
        raise ValidationError(f"{directory}: its header defines no {name}: not a header "
                              f"tripgen generated")
    return int(macros[name])


BATCHED = ("fk", "jacobian", "ik", "actuated_to_virtual", "virtual_to_actuated")


CALLED = ("fk", "jacobian", "ik", "ik_all", "ik_all_given", "ik_nearest")


def call_name(prefix, function):
    """The cffi single call of a generated function, in numpy's layout: ``<p>_fk_tool0`` ->
    ``<p>_py_fk_tool0``."""
    return f"{prefix}_py_{function[len(prefix) + 1:]}"


def batch_name(prefix, function):
    """The cffi batch loop of a generated function: ``<p>_fk_tool0`` -> ``<p>_batch_fk_tool0``."""
    return f"{prefix}_batch_{function[len(prefix) + 1:]}"


def entry_table(manifest):
    """The table of entry points a manifest records: ``[{"kind", "owner", "name"}]``."""
    rows = manifest.get("entry_points")
    if not isinstance(rows, list) or not all(
            isinstance(r, dict) and {"kind", "owner", "name"} <= set(r) and
            all(isinstance(r[k], str) for k in ("kind", "owner", "name")) for r in rows):
        raise ValidationError(f"{manifest.get('name', '?')}: tripgen.json has no table of entry "
                              f"points: the folder was generated by an older tripgen; "
                              f"regenerate it")
    return rows


def c_names(manifest):
    """``{"endeffectors": {name: ident}, "groups": {name: ident}}`` of a manifest."""
    names = manifest.get("c_names")
    if not isinstance(names, dict) or not isinstance(names.get("endeffectors"), dict):
        raise ValidationError(f"{manifest.get('name', '?')}: tripgen.json has no c_names: the "
                              f"folder was generated by an older tripgen; regenerate it")
    return names


def build_folder(directory, build_dir=None):
    """The cffi module of a generated folder with its batch loops, built or from the cache."""
    cdef, source = binding_source(directory)
    return build(directory, cdef, build_dir, source)
