"""A one-slot mailbox between the shell thread and a sink's background thread.

The shell only ever needs the *latest* walk to be shown, so the queue between ``present``
and a sink's worker holds at most one item: a newer walk replaces one the worker has not
picked up yet. ``put`` therefore never blocks, whatever the consumer does.
"""

from __future__ import annotations

import threading
from typing import Generic, TypeVar

T = TypeVar("T")


class LatestSlot(Generic[T]):
    """Holds the newest value and a version number that grows with every :meth:`put`.

    Examples
    --------
    >>> slot: LatestSlot[str] = LatestSlot()
    >>> slot.put("a"); slot.put("b")
    >>> slot.take(timeout=0)
    (2, 'b')
    """

    def __init__(self) -> None:
        self._cond = threading.Condition()
        self._value: T | None = None
        self._version = 0
        self._taken = 0
        self._closed = False

    @property
    def version(self) -> int:
        """How many values were put so far."""
        with self._cond:
            return self._version

    def put(self, value: T) -> None:
        """Replace the held value (never blocks)."""
        with self._cond:
            self._value = value
            self._version += 1
            self._cond.notify_all()

    def peek(self) -> tuple[int, T | None]:
        """The current version and value, without marking it taken."""
        with self._cond:
            return self._version, self._value

    def take(self, timeout: float | None = None) -> tuple[int, T] | None:
        """Wait up to ``timeout`` s for a value not yet taken; ``None`` on timeout or close."""
        with self._cond:
            self._cond.wait_for(lambda: self._closed or self._version > self._taken, timeout)
            if self._closed or self._version == self._taken or self._value is None:
                return None
            self._taken = self._version
            return self._version, self._value

    def wait_newer(self, version: int, timeout: float | None) -> bool:
        """Wait until the version exceeds ``version`` (or close); whether it did."""
        with self._cond:
            self._cond.wait_for(lambda: self._closed or self._version > version, timeout)
            return self._version > version and not self._closed

    def close(self) -> None:
        """Wake every waiter for good."""
        with self._cond:
            self._closed = True
            self._cond.notify_all()

    @property
    def closed(self) -> bool:
        """Whether :meth:`close` was called."""
        with self._cond:
            return self._closed


class LatestWorker:
    """Base of sinks whose work happens on one background thread fed by a :class:`LatestSlot`.

    ``present`` drops the walk into the slot (never blocks); ``close`` closes the slot, waits
    up to 2 s for the thread and then calls :meth:`_stopped`. Subclasses implement
    :meth:`_run` (reading ``self._slot``) and call :meth:`_start_worker` at the end of ``__init__``.
    """

    name = "worker"

    def _start_worker(self) -> None:
        self._slot: LatestSlot = LatestSlot()
        self._thread = threading.Thread(target=self._run, name=f"actorsh-{self.name}", daemon=True)
        self._thread.start()

    def present(self, walk: object) -> None:
        """Hand the walk to the worker thread; never blocks."""
        self._slot.put(walk)

    def close(self) -> None:
        """Stop the worker thread, then release what the sink holds."""
        self._slot.close()
        self._thread.join(2.0)
        self._stopped()

    def _run(self) -> None:  # pragma: no cover - always overridden
        raise NotImplementedError

    def _stopped(self) -> None:
        """Called once after the thread stopped (or timed out)."""
