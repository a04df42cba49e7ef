"""The one small interface every output of presented walks implements.

The shell hands each presented walk to a :class:`SinkSet`; each sink (viewer command, stdout
pipe, web view, VMC stream, …) receives it through :meth:`Sink.present`, which must return
quickly and never raise: a slow, absent or dead consumer is the sink's problem, reported
once as a warning line, never the shell's.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Protocol

from actorsh.i18n import tr


@dataclass(frozen=True)
class PresentedWalk:
    """A walk the shell has just presented.

    Attributes
    ----------
    bvh_text
        The complete BVH document, exactly as written to ``path``.
    path
        Where the shell wrote it (``None`` when nothing was written).
    info
        Labels for people and viewers: ``id``, ``word``, ``basic``, ``cluster18``,
        ``cluster72``, ``turn`` and anything else JSON-serialisable.
    """

    bvh_text: str
    path: Path | None = None
    info: dict[str, Any] = field(default_factory=dict)


class Sink(Protocol):
    """An output of presented walks."""

    name: str

    def present(self, walk: PresentedWalk) -> None:
        """Take a new walk; return quickly (hand work to a thread or queue if needed)."""

    def close(self) -> None:
        """Stop and release resources; called once at the end of a session."""


class SinkSet:
    """Fan a presented walk out to several sinks; one failing sink never affects the others.

    Parameters
    ----------
    sinks
        The outputs, in order.
    warn
        Where warning lines go (default: stderr). Each sink's failure is reported once.
    """

    def __init__(self, sinks: list[Sink] | None = None, warn: Callable[[str], None] | None = None) -> None:
        self.sinks: list[Sink] = list(sinks or [])
        self._warn = warn or (lambda line: print(line, file=sys.stderr, flush=True))
        self._warned: set[str] = set()

    def add(self, sink: Sink) -> None:
        """Add one more output."""
        self.sinks.append(sink)

    def warn_once(self, key: str, line: str) -> None:
        """Print ``line`` the first time ``key`` is seen."""
        if key not in self._warned:
            self._warned.add(key)
            self._warn(line)

    def present(self, walk: PresentedWalk) -> None:
        """Hand ``walk`` to every sink."""
        for sink in self.sinks:
            try:
                sink.present(walk)
            except Exception as exc:  # noqa: BLE001 — a viewer must never crash the shell
                self.warn_once(
                    f"present:{sink.name}",
                    tr(f"警告: 出力 {sink.name} に送れません（{exc}）。続行します。",
                       f"warning: output {sink.name} failed ({exc}); continuing."),
                )

    def close(self) -> None:
        """Close every sink, ignoring their errors."""
        for sink in self.sinks:
            try:
                sink.close()
            except Exception:  # noqa: BLE001
                pass
