"""The only code that writes generated files: atomic, and only what changed.

Every file is rendered before the first byte is written.  All changed files are first written to
temporary files in the output directory; only then are they renamed over the old ones, one atomic
rename each, and if a rename fails the files already replaced are restored from backups, so an
error leaves the old generation.  (A process killed between two renames can still leave a mix:
``tripgen check`` then reports it.)  A new output directory is staged complete in a sibling
temporary directory and renamed into place.  Files an earlier generation wrote that this one does
not (listed in its ``tripgen.json``) are removed.

Generation and checking hold an exclusive lock on the output directory's parent (``flock``; the
kernel releases it when a process dies, so a killed run never leaves a stale lock): two runs into
one folder take turns, the second waiting up to ``TRIPGEN_LOCK_TIMEOUT`` seconds (default 300)
before it fails.  Under the lock, what a killed run left behind (``.tripgen-*`` temporaries and
backups in the folder, its staging folder beside it) is removed by the next ``generate`` and
reported as stale by ``check``.
"""
import contextlib
import json
import os
import shutil
import tempfile
import time

try:
    import fcntl
except ImportError:     # not POSIX: no lock (concurrent runs are then the caller's business)
    fcntl = None

from ..errors import UsageError
from ..settings import seconds_from_environment


class OutputError(UsageError):
    """The output directory cannot be written."""


def obsolete_files(files, out_dir):
    """Files an earlier generation into ``out_dir`` wrote (its tripgen.json lists them) that this
    one does not: a firmware build compiles every .c in the folder, so they must go."""
    try:
        with open(os.path.join(out_dir, "tripgen.json"), encoding="utf-8") as handle:
            previous = json.load(handle).get("files", [])
    except (OSError, ValueError, AttributeError):
        return []
    return sorted(f for f in previous if isinstance(f, str) and f not in files and
                  os.path.basename(f) == f and os.path.isfile(os.path.join(out_dir, f)))


TEMPORARY = ".tripgen-"


@contextlib.contextmanager
def output_lock(out_dir):
    """Hold the exclusive lock of ``out_dir`` (on its parent directory) for the block."""
    parent = os.path.dirname(os.path.abspath(out_dir))
    if fcntl is None or not os.path.isdir(parent):
        yield
        return
    timeout = seconds_from_environment("TRIPGEN_LOCK_TIMEOUT", 300)
    handle = os.open(parent, os.O_RDONLY)
    try:
        deadline = time.monotonic() + timeout
        while True:
            try:
                fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() >= deadline:
                    raise OutputError(f"{out_dir}: another tripgen run has been writing beside "
                                      f"it for {timeout:g} s (lock on {parent}); try again "
                                      f"later") from None
                time.sleep(0.05)
        yield
    finally:
        os.close(handle)     # closing releases the lock


def leftovers(out_dir):
    """What an interrupted run left: temporaries in ``out_dir``, its staging folders beside it."""
    found = []
    if os.path.isdir(out_dir):
        found += [os.path.join(out_dir, n) for n in sorted(os.listdir(out_dir))
                  if n.startswith(TEMPORARY)]
    parent = os.path.dirname(os.path.abspath(out_dir))
    if os.path.isdir(parent):
        stem = f"{TEMPORARY}{os.path.basename(os.path.abspath(out_dir))}-"
        found += [os.path.join(parent, n) for n in sorted(os.listdir(parent))
                  if n.startswith(stem)]
    return found


def _remove(path):
    if os.path.isdir(path) and not os.path.islink(path):
        shutil.rmtree(path, ignore_errors=True)
    elif os.path.lexists(path):
        os.unlink(path)


def stale_files(files, out_dir):
    """Relative paths of ``files`` whose content on disk differs (or that are missing), of
    files of an earlier generation that would be removed, and of what an interrupted run left
    behind."""
    with output_lock(out_dir):
        stale = _stale_files(files, out_dir)
        base = os.path.abspath(out_dir)
        for path in leftovers(out_dir):
            relative = os.path.relpath(path, base).replace(os.sep, "/")
            stale.append(f"{relative} (left by an interrupted run)")
        return stale


def _stale_files(files, out_dir):
    if os.path.exists(out_dir) and not os.path.isdir(out_dir):
        raise OutputError(f"output directory {out_dir} is a file")
    stale = obsolete_files(files, out_dir)
    for relative, text in sorted(files.items()):
        path = os.path.join(out_dir, relative)
        try:
            with open(path, "rb") as handle:
                if handle.read() == text.encode("utf-8"):
                    continue
        except (FileNotFoundError, IsADirectoryError, NotADirectoryError):
            pass
        except OSError as exc:
            raise OutputError(f"{path}: cannot be read: {exc.strerror}") from None
        stale.append(relative)
    return stale


def write_files(files, out_dir):
    """Write ``{relative path: text}`` into ``out_dir``; returns the paths that changed."""
    out_dir = os.path.abspath(out_dir)
    if os.path.exists(out_dir) and not os.path.isdir(out_dir):
        raise OutputError(f"output directory {out_dir} is a file")
    try:
        os.makedirs(os.path.dirname(out_dir), exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot create the parent of {out_dir}: {exc.strerror}") from None
    with output_lock(out_dir):
        for path in leftovers(out_dir):
            _remove(path)
        return _write_files(files, out_dir)


def _write_files(files, out_dir):
    obsolete = obsolete_files(files, out_dir) if os.path.isdir(out_dir) else []
    changed = [f for f in _stale_files(files, out_dir) if f in files] \
        if os.path.isdir(out_dir) else sorted(files)
    if not changed and not obsolete:
        return []
    try:
        if not os.path.isdir(out_dir):
            _write_new_directory(files, out_dir)
        else:
            _replace_files(out_dir, {relative: files[relative] for relative in changed})
            for relative in obsolete:
                os.unlink(os.path.join(out_dir, relative))
    except PermissionError as exc:
        raise OutputError(f"output directory {out_dir} is not writable "
                          f"({exc.filename}: {exc.strerror})") from None
    except OSError as exc:
        raise OutputError(f"cannot write into {out_dir}: {exc.strerror} "
                          f"({exc.filename})") from None
    return changed + obsolete


def _write_new_directory(files, out_dir):
    parent = os.path.dirname(out_dir)
    os.makedirs(parent, exist_ok=True)
    staging = tempfile.mkdtemp(prefix=f"{TEMPORARY}{os.path.basename(out_dir)}-", dir=parent)
    try:
        for relative, text in files.items():
            path = os.path.join(staging, relative)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8", newline="\n") as handle:
                handle.write(text)
        os.chmod(staging, 0o777 & ~_umask())
        os.rename(staging, out_dir)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise


def _replace_files(out_dir, files):
    temporaries, backups, replaced = {}, {}, []
    try:
        for relative, text in files.items():
            path = os.path.join(out_dir, relative)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            handle, temporary = tempfile.mkstemp(prefix=TEMPORARY, dir=os.path.dirname(path))
            temporaries[relative] = temporary
            with os.fdopen(handle, "w", encoding="utf-8", newline="\n") as stream:
                stream.write(text)
            os.chmod(temporary, 0o666 & ~_umask())
            if os.path.isfile(path):
                backup = temporary + ".old"
                shutil.copy2(path, backup)
                backups[relative] = backup
        for relative, temporary in temporaries.items():
            os.replace(temporary, os.path.join(out_dir, relative))
            replaced.append(relative)
    except BaseException:
        for relative in replaced:   # put the previous generation back
            path = os.path.join(out_dir, relative)
            if relative in backups:
                os.replace(backups.pop(relative), path)
            else:
                os.unlink(path)
        raise
    finally:
        for path in list(temporaries.values()) + list(backups.values()):
            if os.path.exists(path):
                os.unlink(path)


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask
