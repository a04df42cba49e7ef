"""A progress bar for long commands (``corpus build``, ``corpus import``, ``model build``).

:class:`Progress` draws a rich bar on stderr while a job runs — only when stderr is a
terminal, so pipes, logs and ``--json`` output never see it. Work reports through
:meth:`Progress.update` (``done, total``), which is the ``progress(done, total)`` callback
the long functions take; :meth:`Progress.note` prints a line above the bar (plainly to
stderr when there is no bar).
"""

from __future__ import annotations

import sys
from types import TracebackType
from typing import Any, TextIO


class Progress:
    """A bar with a description, a count and the time left; a no-op off a terminal.

    Parameters
    ----------
    description
        What is being done (current language).
    total
        Steps expected (``None``: unknown until the first :meth:`update`).
    stream
        Where the bar goes (default stderr).
    enabled
        Force the bar on or off (default: whether ``stream`` is a terminal).
    """

    def __init__(self, description: str, total: int | None = None, *, stream: TextIO | None = None,
                 enabled: bool | None = None) -> None:
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = _is_terminal(self.stream) if enabled is None else enabled
        self.description = description
        self.total = total
        self._bar: Any = None
        self._task: Any = None

    def __enter__(self) -> "Progress":
        if self.enabled:
            from rich.console import Console
            from rich.progress import BarColumn, MofNCompleteColumn, Progress as RichProgress, TextColumn, \
                TimeRemainingColumn

            console = Console(file=self.stream, highlight=False)
            self._bar = RichProgress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                                     TimeRemainingColumn(), console=console, transient=True)
            self._bar.start()
            self._task = self._bar.add_task(self.description, total=self.total)
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        if self._bar is not None:
            self._bar.stop()
            self._bar = None

    def update(self, done: int, total: int | None = None, description: str | None = None) -> None:
        """``done`` of ``total`` steps are finished (``description``: a new phase)."""
        if self._bar is not None:
            fields: dict[str, Any] = {"completed": done}
            if total is not None:
                fields["total"] = total
            if description is not None:
                fields["description"] = description
            self._bar.update(self._task, **fields)

    def note(self, line: str) -> None:
        """Print ``line`` (above the bar when there is one)."""
        if self._bar is not None:
            self._bar.console.print(line, markup=False, highlight=False)
        else:
            print(line, file=self.stream, flush=True)


def _is_terminal(stream: TextIO) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False
