"""A progress bar for long runs: rich, on stderr, only when stderr is a terminal.

Never on stdout (which may carry ``--json``) and never into a file or pipe, so scripts and
tests see exactly what they saw before.
"""

from __future__ import annotations

import sys
from contextlib import contextmanager
from typing import Callable, Iterator, TextIO


def wanted(stream: TextIO | None = None) -> bool:
    """Whether a bar should be drawn on ``stream`` (default stderr): it is a terminal."""
    target = stream or sys.stderr
    try:
        return bool(target.isatty())
    except (AttributeError, ValueError):
        return False


@contextmanager
def progress_bar(total: int, description: str, enabled: bool) -> Iterator[Callable[[int], None]]:
    """``advance(n)`` for a bar of ``total`` steps (a no-op when not ``enabled``)."""
    if not enabled or total <= 0:
        yield lambda n: None
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    console = Console(file=sys.stderr)
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
               TimeRemainingColumn())
    with Progress(*columns, console=console, transient=True) as bar:
        task = bar.add_task(description, total=total)
        yield lambda n: bar.advance(task, n)
