"""Settings tripgen reads from the environment (TRIPGEN_MODEL_TIMEOUT, TRIPGEN_LOCK_TIMEOUT,
TRIPGEN_CFLAGS)."""
import os
import shlex

from .errors import UsageError


class SettingError(UsageError):
    """An environment variable tripgen reads has a value it cannot use (a usage error)."""


def seconds_from_environment(name, default):
    """A non-negative number of seconds from the environment variable ``name``."""
    text = os.environ.get(name, "").strip()
    if not text:
        return float(default)
    try:
        value = float(text)
    except ValueError:
        value = -1.0
    if not value >= 0:
        raise SettingError(f"{name}={text!r} must be a number of seconds (0 or more)")
    return value


def flags_from_environment(name):
    """Compiler flags from the environment variable ``name``, split as a shell splits them."""
    text = os.environ.get(name, "")
    try:
        return shlex.split(text)
    except ValueError as exc:
        raise SettingError(f"{name}={text!r} cannot be split into flags ({exc})") from None
