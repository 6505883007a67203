"""Build a generated directory into a Python extension with cffi (API mode, out of line).

The extension is compiled in a temporary directory (or one the caller names), never in the
generated directory or the source tree, and loaded from there.
"""
import contextlib
import importlib.util
import json
import os
import sys
import tempfile

from ..errors import TripgenError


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


class BuildError(ValidationError):
    """The generated C of a directory does not compile: validation fails (exit 1)."""


MANIFEST_KEYS = {"name": str, "model": str, "real": str, "endeffectors": list, "model_hash": str}


def read_manifest(directory):
    path = os.path.join(directory, "tripgen.json")
    try:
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
    return manifest


def build(directory, cdef, build_dir=None):
    """Compile ``directory``'s C files with cffi; returns the loaded module (``.lib``, ``.ffi``)."""
    import cffi

    from ..codegen.naming import c_sources

    manifest = read_manifest(directory)
    prefix = manifest["name"]
    directory = os.path.abspath(directory)
    sources = [os.path.join(directory, f) for f in c_sources(prefix)]
    for source in sources:
        if not os.path.isfile(source):
            raise ValidationError(f"{directory}: {os.path.basename(source)} is missing")
    build_dir = build_dir or tempfile.mkdtemp(prefix=f"tripgen_{prefix}_")
    module_name = f"_tripgen_validate_{prefix}_{manifest['model_hash'][:12]}_{manifest['real']}"
    with tempfile.TemporaryFile(mode="w+") as compiler_output:
        try:
            ffi = cffi.FFI()
            ffi.cdef(cdef)
            ffi.set_source(module_name, f'#include "{prefix}.h"', sources=sources,
                           include_dirs=[directory], extra_compile_args=["-std=c99", "-O2"])
            with _captured_stderr(compiler_output):
                library = ffi.compile(tmpdir=build_dir, verbose=False)
        except Exception as exc:   # a compiler failure: name the directory and the first error
            compiler_output.seek(0)
            errors = [line.strip() for line in compiler_output if "error" in line]
            detail = errors[0] if errors else (str(exc).splitlines() or [""])[0]
            raise BuildError(f"{directory}: the generated C does not build: {detail}") from None
    spec = importlib.util.spec_from_file_location(module_name, library)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    sys.modules.setdefault(module_name, module)
    return module
