"""Progress bars for long runs (generation, validation): tqdm on stderr, shown only where
stderr is a terminal, so that logs, pipes and CI stay as they were.

TRIPGEN_PROGRESS=1 shows them anyway, TRIPGEN_PROGRESS=0 never. Library calls are silent unless
given a bar (``progress=Progress(...)``); the command line passes one that decides by the above.
"""
import os
import sys

ON = ("1", "yes", "true", "on")
OFF = ("0", "no", "false", "off")


def wanted(stream=None):
    """Whether progress bars show: TRIPGEN_PROGRESS, else whether ``stream`` (stderr) is a
    terminal."""
    setting = os.environ.get("TRIPGEN_PROGRESS", "").strip().lower()
    if setting in ON:
        return True
    if setting in OFF:
        return False
    stream = stream or sys.stderr
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False


class Progress:
    """One bar of ``total`` steps (``description``: what runs). ``show``: None decides by
    :func:`wanted`; a hidden bar costs a method call per step."""

    def __init__(self, description, total=None, show=None, unit="step"):
        self.show = wanted() if show is None else show
        self._bar = None
        if self.show:
            from tqdm import tqdm
            self._bar = tqdm(total=total, desc=description, unit=unit, file=sys.stderr,
                             leave=False, dynamic_ncols=True, mininterval=0.2)

    def add(self, steps):
        """More steps than the bar was made with (a total known only as work starts)."""
        if self._bar is not None:
            self._bar.total = (self._bar.total or 0) + steps
            self._bar.refresh()

    def step(self, label=None, steps=1):
        if self._bar is not None:
            if label:
                self._bar.set_postfix_str(label, refresh=False)
            self._bar.update(steps)

    def close(self):
        if self._bar is not None:
            self._bar.close()
            self._bar = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def silent():
    """A bar that never shows (the default of library calls)."""
    return Progress("", show=False)
