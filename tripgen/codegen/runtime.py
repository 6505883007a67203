"""The hand-written C runtime, copied into a generated folder under the robot's prefix.

The files in ``templates/runtime/`` are plain C with the prefix ``tgrt`` (compiled and tested as
they are by ``tests/test_runtime.py``); a folder gets them with ``tgrt`` renamed ``<p>_rt`` and
``TGRT_`` renamed ``<P>_RT_``, so two robots link into one image without clashing symbols.
"""
import re
from importlib import resources

from .naming import RUNTIME_FILES, runtime_file_name

_LOWER = re.compile(r"\btgrt(?=[_.])")
_UPPER = re.compile(r"\bTGRT_")


def runtime_source(name):
    return resources.files("tripgen.templates").joinpath("runtime", name).read_text("utf-8")


def renamed(text, prefix):
    return _UPPER.sub(prefix.upper() + "_RT_", _LOWER.sub(prefix + "_rt", text))


def runtime_files(prefix, banner):
    """``{file name: text}`` of the runtime for ``prefix``, each file opened by ``banner``."""
    return {runtime_file_name(name, prefix): banner + renamed(runtime_source(name), prefix)
            for name in RUNTIME_FILES}
