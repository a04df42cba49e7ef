"""``--pipe``: every presented walk as one complete BVH document on stdout.

Framing (the contract for consumers, also in ``docs/viewers.md``):

- The stream is the plain concatenation of complete BVH files, each byte-identical to the
  file the shell wrote (UTF-8, LF line endings, no BOM). Nothing else is written to stdout.
- A document starts with a line that is exactly ``HIERARCHY`` and contains exactly one line
  ``MOTION``, then ``Frames: N``, then ``Frame Time: T``, then exactly ``N`` frame lines,
  each ending with ``\\n``. The next document (if any) starts on the very next line; there is
  no separator line.
- Each document is flushed as a whole, so a reader that blocks on a line never waits on a
  half-written walk.

A consumer can therefore split the stream either by counting (read to ``Frames: N``, skip
the ``Frame Time`` line, read ``N`` lines) or by cutting before each line equal to
``HIERARCHY``; :func:`split_bvh_stream` does the former and checks the latter.
"""

from __future__ import annotations

import os
import queue
import sys
import threading
from typing import Callable, Iterable, Iterator, TextIO

from actorsh.i18n import tr
from actorsh.sinks.base import PresentedWalk

QUEUE_LIMIT = 16
"""Walks waiting for a slow reader; beyond this, new walks are dropped (with one warning)."""


class PipeSink:
    """Write each walk to a text stream (stdout) from a background thread.

    Parameters
    ----------
    warn_once
        ``warn_once(key, line)`` of the owning :class:`~actorsh.sinks.base.SinkSet`.
    stream
        Where documents go (default: ``sys.stdout`` at the time of writing).
    """

    name = "pipe"

    def __init__(self, warn_once: Callable[[str, str], None], stream: TextIO | None = None) -> None:
        self._warn_once = warn_once
        self._stream = stream
        self._queue: queue.Queue[str | None] = queue.Queue(maxsize=QUEUE_LIMIT)
        self._dead = threading.Event()
        self._thread = threading.Thread(target=self._run, name="actorsh-pipe", daemon=True)
        self._thread.start()

    def present(self, walk: PresentedWalk) -> None:
        """Queue the walk's BVH text; never blocks."""
        if self._dead.is_set():
            return
        text = walk.bvh_text if walk.bvh_text.endswith("\n") else walk.bvh_text + "\n"
        try:
            self._queue.put_nowait(text)
        except queue.Full:
            self._warn_once(
                "pipe:full",
                tr("警告: --pipe の読み手が遅いため、歩行を捨てました（以後も同様）。",
                   "warning: the --pipe reader is too slow; walks are being dropped."),
            )

    def close(self, timeout: float = 2.0) -> None:
        """Write what is queued (waiting at most ``timeout`` s), then stop."""
        try:
            self._queue.put(None, timeout=timeout)
        except queue.Full:
            self._dead.set()
        self._thread.join(timeout)

    def _run(self) -> None:
        while True:
            text = self._queue.get()
            if text is None or self._dead.is_set():
                return
            stream = self._stream or sys.stdout
            try:
                stream.write(text)
                stream.flush()
            except (BrokenPipeError, ValueError, OSError):
                self._dead.set()
                self._silence(stream)
                self._warn_once(
                    "pipe:broken",
                    tr("警告: --pipe の出力先が閉じました。以後は書きません。",
                       "warning: the --pipe reader went away; no more walks are written."),
                )
                return

    @staticmethod
    def _silence(stream: TextIO) -> None:
        """Point a dead stdout at /dev/null so Python's exit-time flush stays quiet."""
        if stream is not sys.stdout:
            return
        try:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, stream.fileno())
            os.close(devnull)
        except (OSError, ValueError):
            pass


def split_bvh_stream(lines: Iterable[str]) -> Iterator[str]:
    """Cut a ``--pipe`` stream into its BVH documents, by the ``Frames:`` count.

    Parameters
    ----------
    lines
        The stream's lines, with or without their ``\\n`` (e.g. a text file object).

    Yields
    ------
    str
        Each complete document, every line ending with ``\\n``.

    Raises
    ------
    ValueError
        When the stream breaks the framing (text before ``HIERARCHY``, a missing count, or
        fewer frame lines than ``Frames:`` announced).
    """
    current: list[str] = []
    remaining = -1  # frame lines still expected; -1 = still in the header
    expect_frame_time = False
    frames = 0
    for raw in lines:
        line = raw.rstrip("\n")
        if not current:
            if line != "HIERARCHY":
                raise ValueError(f"document must start with HIERARCHY, not {line[:40]!r}")
        current.append(line + "\n")
        if remaining < 0:
            if expect_frame_time:
                if not line.startswith("Frame Time:"):
                    raise ValueError("'Frame Time:' must follow 'Frames:'")
                expect_frame_time = False
                remaining = frames
            elif line.startswith("Frames:"):
                frames = int(line.split(":", 1)[1])
                expect_frame_time = True
            if remaining != 0:
                continue
        else:
            remaining -= 1
        if remaining == 0:
            yield "".join(current)
            current, remaining = [], -1
    if current:
        raise ValueError("stream ended inside a document")
