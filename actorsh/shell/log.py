"""The session log: one JSON object per line, flushed and fsynced after every turn.

A log file holds one or more sessions, each opened by a ``start`` record::

    {"event": "start", "time": "2026-12-13T07:10:00+00:00", "format": 1, "policy": "paper",
     "weighted": true, "seed": 7, "corpus": "<sha256>", "lang": "ja", "out": "…"}
    {"event": "turn", "time": "…", "elapsed": 3.52, "line": 1, "input": "うきうき",
     "intent": "emotion", "feedback": null, "word": "うきうき", "basic": "joy",
     "motion": "m0217", "bvh": "…/0001.bvh", "search": 1, "satisfaction": null, "learned": null}

``elapsed`` is seconds since the session started (monotonic clock). ``learned`` is
``{"word": "てくてく", "basic": "joy"}`` on the line whose answer taught a word (saved in
``learned_words.json``), so a session can be audited and replayed with what it taught. Because every record
is written whole and fsynced before the next line is read, killing the process loses no
completed turn; a torn last line (power loss mid-write) is skipped by :func:`read_log`.
"""

from __future__ import annotations

import json
import os
import time
from datetime import datetime, timezone
from pathlib import Path
from typing import Any, Callable, Iterator, TextIO

from actorsh.errors import DataError, OutputError, os_reason
from actorsh.i18n import tr

LOG_FORMAT = 1
LOG_FILE = "session.jsonl"
_UNICODE_BREAKS = {0x85: "\\u0085", 0x2028: "\\u2028", 0x2029: "\\u2029"}
"""Line breaks to ``str.splitlines`` that ``ensure_ascii=False`` leaves raw: escaped in the log."""


def _now_iso() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="milliseconds")


def _ends_torn(path: Path) -> bool:
    """Whether ``path`` is non-empty and its last byte is not a line feed."""
    try:
        with open(path, "rb") as handle:
            handle.seek(0, os.SEEK_END)
            if handle.tell() == 0:
                return False
            handle.seek(-1, os.SEEK_END)
            return handle.read(1) != b"\n"
    except OSError:
        return False


class SessionLog:
    """Append-only JSONL writer for one session.

    Parameters
    ----------
    path
        The log file (created with its folder; appended to when it exists).
    header
        Fields of the ``start`` record (policy, weighted, seed, corpus hash …).
    clock
        Monotonic seconds (for tests).

    Raises
    ------
    OutputError
        When the file cannot be opened or written.
    """

    def __init__(self, path: Path, header: dict[str, Any], clock: Callable[[], float] = time.monotonic) -> None:
        self.path = Path(path)
        self._clock = clock
        self._started = clock()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._file: TextIO | None = open(self.path, "a", encoding="utf-8")
            if _ends_torn(self.path):  # a torn last line: start ours on a line of its own
                self._file.write("\n")
        except OSError as exc:
            raise OutputError(f"ログ {self.path} を開けません: {os_reason(exc)}",
                              f"cannot open the log {self.path}: {os_reason(exc)}") from exc
        self.write({"event": "start", "time": _now_iso(), "format": LOG_FORMAT, **header})

    def write(self, record: dict[str, Any]) -> None:
        """Append one record, flush and fsync it."""
        if self._file is None:
            return
        line = json.dumps(record, ensure_ascii=False, separators=(",", ":")).translate(_UNICODE_BREAKS) + "\n"
        try:
            self._file.write(line)
            self._file.flush()
            os.fsync(self._file.fileno())
        except OSError as exc:
            raise OutputError(f"ログ {self.path} に書けません: {os_reason(exc)}",
                              f"cannot write the log {self.path}: {os_reason(exc)}") from exc

    def turn(self, record: dict[str, Any]) -> None:
        """Append a ``turn`` record stamped with the time and the seconds since start."""
        self.write({"event": "turn", "time": _now_iso(), "elapsed": round(self._clock() - self._started, 3),
                    **record})

    def close(self) -> None:
        """Close the file (later writes are ignored)."""
        if self._file is not None:
            try:
                self._file.close()
            except OSError:
                pass
            self._file = None


def read_log(path: Path, warn: Callable[[str], None] | None = None) -> Iterator[dict[str, Any]]:
    """Records of a log file in order; blank and torn (unparsable) lines are skipped.

    ``warn`` (if given) gets one line per file naming the skipped lines.

    Raises
    ------
    DataError
        When the file cannot be read.
    """
    try:
        text = Path(path).read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise DataError(f"ログ {path} を読めません: {os_reason(exc)}",
                        f"cannot read the log {path}: {os_reason(exc)}") from exc
    skipped: list[int] = []
    for number, raw in enumerate(text.split("\n"), start=1):
        raw = raw.strip()
        if not raw:
            continue
        try:
            record = json.loads(raw)
        except ValueError:
            skipped.append(number)
            continue
        if isinstance(record, dict) and "event" in record:
            yield record
        else:
            skipped.append(number)
    if skipped and warn is not None:
        shown = ", ".join(map(str, skipped[:5])) + (" …" if len(skipped) > 5 else "")
        warn(tr(f"警告: {path} の {len(skipped)} 行（{shown} 行目）は記録として読めないので飛ばしました"
                f"（途中で切れた最後の行なら問題ありません）。",
                f"warning: skipped {len(skipped)} line(s) of {path} that are not log records (line {shown}); "
                f"a torn last line after a crash is expected."))
