"""The one exception hierarchy of tripgen.

Every error a user can cause is a :class:`TripgenError`, a ``ValueError`` subclass, whose message
names the file, element, group, transformation or joint at fault.  Where TriP's manual documents a
``KeyError`` or ``RuntimeError`` the matching subclass also derives from that built-in type, so code
written against TriP keeps catching what it caught before (files that are not well-formed XML
also raise ElementTree's ``ParseError``).
"""
from xml.etree.ElementTree import ParseError

# the command line's exit codes (the contract of spec/tripgen.md); each error class carries its own
EXIT_OK, EXIT_STALE, EXIT_USAGE, EXIT_MODEL = 0, 1, 2, 3
EXIT_INTERRUPTED, EXIT_BROKEN_PIPE = 130, 141   # 128 + SIGINT / SIGPIPE, as a shell reports them


class TripgenError(ValueError):
    """Base class of every error tripgen raises for bad input; ``exit_code`` is the command
    line's exit code for it (a model's fault unless a subclass says otherwise)."""

    exit_code = EXIT_MODEL

    def __str__(self):  # KeyError would otherwise quote the message
        return str(self.args[0]) if self.args else ""


class ModelError(TripgenError):
    """A Transformation, KinematicGroup or Robot is built or used wrongly."""


class ModelKeyError(ModelError, KeyError):
    """A name (end effector, actuator, transformation) is unknown or duplicated."""


class ModelRuntimeError(ModelError, RuntimeError):
    """A mapping or state update cannot be carried out (TriP documents RuntimeError here)."""


class ClosureError(ModelRuntimeError):
    """A closure equation could not be solved: the state is outside what the mechanism can reach."""


class NotTraceableError(ModelError):
    """A group's mappings cannot be evaluated on casadi symbols, so no symbolic form exists."""


class FileModelError(ModelError):
    """A model file is malformed: the message names ``path:line: element``."""

    def __init__(self, path, line, element, message):
        where = f"{path}:{line}" if line else f"{path}"
        super().__init__(f"{where}: {element}: {message}")
        self.path, self.line, self.element = path, line, element


class URDFError(FileModelError):
    """A URDF file is malformed or uses something tripgen cannot model."""


class URDFSyntaxError(URDFError, ParseError):
    """A URDF file is not well-formed XML; also ElementTree's ParseError, as TriP raises."""


class DHError(ModelError):
    """A Denavit–Hartenberg table is malformed."""

    def __init__(self, where, row, message):
        at = f"{where}: joints[{row}]" if row is not None else f"{where}"
        super().__init__(f"{at}: {message}")
        self.where, self.row = where, row


class MJCFError(FileModelError):
    """A MuJoCo (MJCF) file is malformed or uses something tripgen cannot model."""


class MJCFSyntaxError(MJCFError, ParseError):
    """An MJCF file is not well-formed XML; also ElementTree's ParseError."""


class UsageError(TripgenError):
    """The command line, the environment or the output folder is wrong, not the model (exit 2)."""

    exit_code = EXIT_USAGE


class GeneratedCError(TripgenError):
    """A call into generated C (``tripgen.load``) returned an error status; ``status`` is its
    :class:`tripgen.constants.Status`."""

    def __init__(self, message, status):
        super().__init__(message)
        self.status = status
