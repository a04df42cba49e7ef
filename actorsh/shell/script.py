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
from typing import Any, Callable, Iterable, Iterator, TextIO

from actorsh.errors import EXIT_OK, EXIT_OUTPUT, not_utf8_text, read_input_text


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
        Missing or unreadable file; bytes that are not UTF-8; NUL characters (a binary file
        or UTF-16, which decode as UTF-8 only by accident).
    """
    text = read_input_text(path, "スクリプト", "the script")
    nul = text.find("\x00")
    if nul >= 0:
        raise not_utf8_text(path, text.count("\n", 0, nul) + 1, len(text[:nul].encode("utf-8")) + 1,
                            "スクリプト", "the script")
    return text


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
