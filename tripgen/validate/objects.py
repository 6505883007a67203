"""The object files of a generated folder's C, compiled once and kept in the build cache.

An object is keyed by what the compiler makes it from: the file as preprocessed (its headers'
text, without comments or line markers), the flags and the compiler's version and target. The
runtime files of two robots with the same prefix, sizes and precision preprocess to the same text
(a robot's header differs in comments and hash lines from build to build, a runtime file not at
all), so most builds of a robot already built compile only its own two files. An entry is used
only where it is the user's alone, like the extensions (tripgen.validate.build): an object
planted there would be linked into a library that is loaded.
"""
import concurrent.futures
import functools
import hashlib
import os
import subprocess
import tempfile

# the cache's folder of objects, beside the extensions' folders
FOLDER = "objects"
KEY_VERSION = b"tripgen-object-1"
# flags that write the source's path into the object (debug information, coverage notes): with
# them the path is part of the key, so a debugger finds the folder's own file
PATH_FLAGS = ("-g", "--coverage", "-fprofile-arcs", "-ftest-coverage")


@functools.lru_cache(maxsize=None)
def _identity(compiler):
    """What names the compiler's output: its version line and its target."""
    parts = []
    for flag in ("--version", "-dumpmachine"):
        try:
            result = subprocess.run(list(compiler) + [flag], capture_output=True, text=True)
        except OSError:
            return None
        if result.returncode != 0:
            return None
        parts.append((result.stdout.strip().splitlines() or [""])[0])
    return "\0".join(parts)


def _path_dependent(flags):
    return any(f.startswith(PATH_FLAGS) and f != "-g0" for f in flags)


def _key(compiler, flags, include, path, anywhere=False):
    """The key of ``path`` compiled by ``compiler`` with ``flags`` and the headers of the folder
    ``include`` (whose path is not part of it: the text its headers give is); None where it
    cannot be preprocessed or the compiler not named (then it is compiled as it is, and the
    compiler says what is wrong)."""
    identity = _identity(tuple(compiler))
    if identity is None:
        return None
    # with debug information the object holds its lines and its folder: keyed by the path, or
    # (anywhere) by the text with its line markers, the folder's path taken out
    debug = _path_dependent(flags)
    try:
        result = subprocess.run(compiler + flags + ["-I", include, "-E"] +
                                ([] if debug and anywhere else ["-P"]) + [path],
                                capture_output=True)
    except OSError:
        return None
    if result.returncode != 0:
        return None
    text = result.stdout.replace(include.encode(), b"<folder>") if debug and anywhere else \
        result.stdout
    digest = hashlib.sha256(KEY_VERSION)
    for part in (identity, "\0".join(compiler + flags),
                 os.path.abspath(path) if debug and not anywhere else ""):
        digest.update(part.encode() + b"\0")
    digest.update(text)
    return digest.hexdigest()


def owned_privately(path):
    """Whether ``path`` (not followed if a link) is the user's and no one else may write it."""
    try:
        info = os.lstat(path)
    except OSError:
        return False
    return info.st_uid == os.getuid() and not info.st_mode & 0o022 and \
        not os.path.islink(path)


def _store(obj, store, key):
    """Put a freshly compiled object into the store, atomically (a reader sees all of it or
    none); a store that cannot be written only costs the next build its compile."""
    try:
        os.makedirs(store, mode=0o700, exist_ok=True)
        handle, staged = tempfile.mkstemp(prefix=".stage-", suffix=".o", dir=store)
        with os.fdopen(handle, "wb") as out, open(obj, "rb") as src:
            out.write(src.read())
        os.chmod(staged, 0o600)
        os.replace(staged, os.path.join(store, key + ".o"))
    except OSError:
        pass


def compile_all(compiler, flags, sources, root, out, warn, anywhere=False):
    """Each of ``sources`` compiled with ``compiler``, ``flags`` and the headers of its own
    folder, taken from the store in ``root`` where it holds it: ``[(object, key or None,
    result or None)]``, one per source in order, ``key`` where the object came from the store,
    ``result`` the compiler's run where it was compiled now (check its return code). ``out``:
    where the objects compiled now go. ``warn``: how an entry not the user's alone is
    reported. ``anywhere``: with debug flags, one object serves the same file in any folder
    (its debug information then names the first; the firmware tests' edited copies)."""
    store = os.path.join(root, FOLDER)

    def one(path):
        include = os.path.dirname(os.path.abspath(path))
        key = _key(compiler, flags, include, path, anywhere)
        cached = os.path.join(store, key + ".o") if key else None
        if cached and os.path.lexists(cached):
            if owned_privately(cached) and os.path.isfile(cached) and os.path.getsize(cached):
                return cached, key, None
            warn(f"{cached}: a cached object not yours alone (owner or mode) or empty; "
                 f"compiling it again")
            try:
                os.remove(cached)
            except OSError:
                pass
        obj = os.path.join(out, os.path.basename(path)[:-2] + ".o")
        result = subprocess.run(compiler + flags + ["-I", include, "-c", path, "-o", obj],
                                capture_output=True, text=True)
        if result.returncode == 0 and key:
            _store(obj, store, key)
        return obj, None, result

    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        return list(pool.map(one, sources))


def forget(root, keys):
    """Remove these objects from the store (they did not link: a truncated or foreign file)."""
    for key in keys:
        try:
            os.remove(os.path.join(root, FOLDER, key + ".o"))
        except OSError:
            pass
