"""The command line's work in a forked child (POSIX): a model's code that kills its process by a
signal (os.abort, a segfault in a C extension it loads) ends in the contract's one line and exit
3, not a dead tripgen; signals sent to tripgen reach the work, and Ctrl-C stays exit 130."""
import os
import signal
import sys

from .errors import EXIT_INTERRUPTED, EXIT_MODEL

# signals by which the work's own code dies (a model, a C extension it loads): an exit-3 line
CRASHES = ("SIGSEGV", "SIGABRT", "SIGBUS", "SIGFPE", "SIGILL", "SIGSYS", "SIGTRAP")


def supervised(work, fail):
    """``work()``'s exit code, run in a forked child: ``fail(message, code)`` reports the child's
    death by a signal of CRASHES (exit 3); a signal sent from outside ends tripgen the same way
    (forwarded to the child, then re-raised)."""
    sys.stdout.flush()
    sys.stderr.flush()
    forwarded = [getattr(signal, n) for n in ("SIGINT", "SIGQUIT", "SIGTERM", "SIGHUP")
                 if hasattr(signal, n)]
    # (blocked across the fork: a signal before the parent's handlers are set is held, not lost)
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, forwarded)
    child = os.fork()
    if child == 0:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)
        code = EXIT_MODEL
        try:
            code = work()
        except SystemExit as exc:     # argparse: --help, --version, a usage error
            if isinstance(exc.code, str):
                print(exc.code, file=sys.stderr)
            code = exc.code if isinstance(exc.code, int) else 0 if exc.code is None else 1
        except KeyboardInterrupt:     # a second Ctrl-C during the first one's cleanup
            code = EXIT_INTERRUPTED
        finally:
            try:
                sys.stdout.flush()
                sys.stderr.flush()
            except (BrokenPipeError, OSError):
                pass
            os._exit(code if isinstance(code, int) else EXIT_MODEL)

    def forward(signum, frame):   # a signal sent to tripgen alone (a CI timeout) is the work's
        try:
            os.kill(child, signum)
        except ProcessLookupError:
            pass
    # (a terminal's Ctrl-C reaches the child too; the one forwarded then finds it ending, and a
    # second KeyboardInterrupt there is still exit 130)
    for number in forwarded:
        signal.signal(number, forward)
    signal.pthread_sigmask(signal.SIG_SETMASK, previous)
    while True:
        try:
            _, status = os.waitpid(child, 0)
            break
        except InterruptedError:
            continue
    if os.WIFEXITED(status):
        return os.WEXITSTATUS(status)
    number = os.WTERMSIG(status)
    try:
        name = signal.Signals(number).name
    except ValueError:            # a real-time signal
        name = f"signal {number}"
    if name in CRASHES:
        return fail(f"error: the work died by {name} (a model's code or a library it loads "
                     f"crashed); nothing was written after it", EXIT_MODEL)
    signal.signal(number, signal.SIG_DFL)   # killed from outside: end the same way
    os.kill(os.getpid(), number)
    return 128 + number
