"""The non-interactive shell: ``actorsh --script FILE|-`` runs one instruction per line.

Each line goes through the same :class:`~actorsh.shell.stage.Shell` the REPL uses; with
``--json`` stdout carries exactly one DESIGN §3 JSON object per input line, else the lines a
person would read (:func:`actorsh.shell.render.turn_lines`).
"""

from __future__ import annotations

import io
import json
import sys
import time
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator, TextIO

from actorsh.errors import EXIT_OK, EXIT_OUTPUT, DataError, os_reason


def script_lines(path: str) -> Iterator[str]:
    """Lines of the script (``-`` = stdin, read lazily so each line is answered at once).

    A script file must be UTF-8 text: it is read and checked whole here, before any line
    runs. Standard input is streamed, so a stray undecodable byte there becomes U+FFFD.

    Raises
    ------
    DataError
        When the file is missing or unreadable, or is not UTF-8 text (a binary file, UTF-16 …).
    """
    if path == "-":
        return _stdin_lines()
    return iter(io.StringIO(read_script(path), newline=None))


def _stdin_lines() -> Iterator[str]:
    stream = sys.stdin
    if stream is None:  # started without any standard input
        return
    try:
        stream.reconfigure(errors="replace")  # type: ignore[union-attr]
    except (AttributeError, ValueError):
        pass
    yield from stream


def read_script(path: str) -> str:
    """The text of a script file, refused unless it is UTF-8 text.

    Raises
    ------
    DataError
        Missing or unreadable file; bytes that are not UTF-8; NUL bytes (binary or UTF-16).
    """
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise DataError(f"スクリプト {path} を開けません: {os_reason(exc)}",
                        f"cannot open the script {path}: {os_reason(exc)}") from exc
    where = data.find(b"\x00")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        where = exc.start if where < 0 else min(where, exc.start)
    else:
        if where < 0:
            return text.removeprefix("\ufeff")
    line = data[:where].count(b"\n") + 1
    raise DataError(
        f"スクリプト {path} は UTF-8 のテキストではありません（{line} 行目、{where + 1} バイト目）。"
        "1 行に 1 つの指示を書いた UTF-8 のテキストファイルを渡してください。",
        f"the script {path} is not UTF-8 text (line {line}, byte {where + 1}); "
        "give a UTF-8 text file with one instruction per line.",
    )


_UNICODE_BREAKS = {0x85: "\\u0085", 0x2028: "\\u2028", 0x2029: "\\u2029"}


def json_line(record: dict[str, Any]) -> str:
    """``record`` as one JSON line ending in ``\\n``.

    U+0085, U+2028 and U+2029 (line breaks to ``str.splitlines`` and to JavaScript, left
    raw by ``ensure_ascii=False``) are escaped, so every reader sees one line per object.
    """
    return json.dumps(record, ensure_ascii=False).translate(_UNICODE_BREAKS) + "\n"


def run_script(shell: Any, lines: Iterable[str], *, as_json: bool, out: TextIO, human: TextIO,
               realtime: bool = False, sleep: Callable[[float], None] = time.sleep) -> int:
    """Run every line; JSON objects (``as_json``) or plain lines for people. Returns the exit code.

    Plain output explains the first walk line (folder and legend, :func:`~actorsh.shell.render.turn_lines`).
    ``realtime``: after each presented walk, wait for as long as the walk lasts, so that a
    streaming output (``--vmc``, ``--web``) plays every walk once instead of only the last.
    """
    from actorsh.shell.render import turn_lines

    first = True
    for text in lines:
        record = shell.run_line(text)
        presented = bool(shell.last and shell.last.presented)
        if as_json:
            out.write(json_line(record))
            out.flush()
        else:
            shown = turn_lines(record, presented=presented, first=first)
            first = first and not (presented and record.get("motion"))
            for line in shown:
                human.write(line + "\n")
            human.flush()
        if realtime and presented and shell.last_text:
            sleep(bvh_seconds(shell.last_text))
        if shell.quit:
            break
    return EXIT_OUTPUT if shell.output_failed else EXIT_OK


def bvh_seconds(text: str) -> float:
    """How long a BVH document plays: ``Frames`` × ``Frame Time`` (0 when the header is unreadable)."""
    frames = frame_time = None
    for line in text[text.find("MOTION"):].splitlines()[:3]:
        name, _, value = line.partition(":")
        try:
            if name.strip() == "Frames":
                frames = int(value)
            elif name.strip() == "Frame Time":
                frame_time = float(value)
        except ValueError:
            return 0.0
    return frames * frame_time if frames is not None and frame_time is not None else 0.0
