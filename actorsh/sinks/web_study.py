"""The study page of the web view (``/study``): two walks side by side, and keys 1 / 2.

During a search of ``actorsh study`` the page shows the target clip beside the walk the
shell presents (``mode: search``); during the comparison test, the found walk and one
comparison walk in a random order (``mode: compare``), and the person presses **1** or
**2** for the walk closer to the target. The page polls ``/study/pair.json`` and fetches
``/study/1.bvh`` and ``/study/2.bvh``; a key press is ``GET /study/choice?seq=S&pick=1&token=T``
(the token is in ``pair.json``, which another site's page cannot read, and the server's
``Host`` check already refuses DNS-rebinding pages). A choice counts only for the pair on
show and only once.

:class:`PairState` is the shared state (thread-safe); :func:`serve` answers the routes for
:mod:`actorsh.sinks.web`'s handler.
"""

from __future__ import annotations

import json
import queue
import secrets
import threading
from http import HTTPStatus
from typing import Any
from urllib.parse import parse_qs

PREFIX = "/study/"
MODES = ("idle", "search", "compare")


class PairState:
    """What the study page shows, and the choices made on it."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self.token = secrets.token_urlsafe(12)
        self.seq = 0
        self.mode = "idle"
        self.meta: dict[str, Any] = {}
        self.walks: dict[int, bytes | None] = {1: None, 2: None}
        self._choices: "queue.Queue[tuple[int, int]]" = queue.Queue()
        self._chosen: set[int] = set()

    def show(self, mode: str, prompt: str, left: tuple[str, str] | None, right: tuple[str, str] | None) -> int:
        """Put two walks (``(label, bvh_text)`` or ``None``) on the page; returns the pair's number."""
        if mode not in MODES:
            raise ValueError(mode)
        with self._lock:
            self.seq += 1
            self.mode = mode
            self.walks = {1: left[1].encode("utf-8") if left else None, 2: right[1].encode("utf-8") if right else None}
            self.meta = {"prompt": prompt, "labels": {"1": left[0] if left else "", "2": right[0] if right else ""}}
            return self.seq

    def replace(self, slot: int, label: str, bvh_text: str) -> int:
        """Change one side (the current walk of a search); the pair's number moves on."""
        with self._lock:
            self.seq += 1
            self.walks[slot] = bvh_text.encode("utf-8")
            self.meta = {**self.meta, "labels": {**self.meta.get("labels", {}), str(slot): label}}
            return self.seq

    def snapshot(self) -> dict[str, Any]:
        """``pair.json``: ``seq``, ``mode``, ``prompt``, ``labels``, ``token``, which sides have a walk."""
        with self._lock:
            return {"seq": self.seq, "mode": self.mode, "token": self.token, **self.meta,
                    "walks": [k for k, v in self.walks.items() if v is not None]}

    def walk(self, slot: int) -> tuple[int, bytes | None]:
        """The pair's number and one side's BVH."""
        with self._lock:
            return self.seq, self.walks.get(slot)

    def choose(self, seq: int, pick: int, token: str) -> bool:
        """A key press on the page: counts when it is for the pair on show, in compare mode, once."""
        with self._lock:
            ok = (secrets.compare_digest(token, self.token) and seq == self.seq and self.mode == "compare"
                  and pick in (1, 2) and seq not in self._chosen)
            if ok:
                self._chosen.add(seq)
                self._choices.put((seq, pick))
            return ok

    def wait_choice(self, seq: int, timeout: float) -> int | None:
        """The pick (1 or 2) made for pair ``seq`` within ``timeout`` seconds, or ``None``."""
        try:
            while True:
                got_seq, pick = self._choices.get(timeout=timeout)
                if got_seq == seq:
                    return pick
        except queue.Empty:
            return None


def serve(handler: Any, path: str, query: str, state: PairState, head: bool) -> None:
    """Answer a ``/study/…`` request on :mod:`actorsh.sinks.web`'s handler."""
    if path == PREFIX + "pair.json":
        handler._send(json.dumps(state.snapshot(), ensure_ascii=False).encode("utf-8"), "application/json", head)
    elif path in (PREFIX + "1.bvh", PREFIX + "2.bvh"):
        seq, data = state.walk(int(path[len(PREFIX)]))
        if data is None:
            handler._plain(HTTPStatus.NOT_FOUND, "no walk\n", head)
        else:
            handler._send(data, "text/plain; charset=utf-8", head, {"X-Pair-Seq": str(seq)})
    elif path == PREFIX + "choice":
        fields = parse_qs(query)
        try:
            seq, pick = int(fields["seq"][0]), int(fields["pick"][0])
            token = fields["token"][0]
        except (KeyError, ValueError, IndexError):
            handler._plain(HTTPStatus.BAD_REQUEST, "seq, pick and token are needed\n", head)
            return
        ok = not head and state.choose(seq, pick, token)
        handler._send(json.dumps({"ok": ok}).encode("utf-8"), "application/json", head)
    else:
        handler._plain(HTTPStatus.NOT_FOUND, head=head)
