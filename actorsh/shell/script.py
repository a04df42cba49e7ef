"""The non-interactive shell: ``actorsh --script FILE|-`` runs one instruction per line.

Each line goes through the same :class:`~actorsh.shell.stage.Shell` the REPL uses; with
``--json`` stdout carries exactly one DESIGN §3 JSON object per input line, else the lines a
person would read (:func:`actorsh.shell.render.turn_lines`).
"""

from __future__ import annotations

import json
import sys
from typing import Any, Iterable, Iterator, TextIO

from actorsh.errors import EXIT_OK, EXIT_OUTPUT, UsageError


def script_lines(path: str) -> Iterator[str]:
    """Lines of the script (``-`` = stdin, read lazily so each line is answered at once)."""
    if path == "-":
        stream = sys.stdin
        if stream is None:  # started without any standard input
            return
        try:
            stream.reconfigure(errors="replace")  # type: ignore[union-attr]
        except (AttributeError, ValueError):
            pass
        for line in stream:
            yield line
        return
    try:
        handle = open(path, encoding="utf-8", errors="replace")
    except OSError as exc:
        raise UsageError(f"スクリプト {path} を開けません: {exc.strerror or exc}",
                         f"cannot open the script {path}: {exc.strerror or exc}") from exc
    with handle:
        yield from handle


_UNICODE_BREAKS = {0x85: "\\u0085", 0x2028: "\\u2028", 0x2029: "\\u2029"}


def json_line(record: dict[str, Any]) -> str:
    """``record`` as one JSON line ending in ``\\n``.

    U+0085, U+2028 and U+2029 (line breaks to ``str.splitlines`` and to JavaScript, left
    raw by ``ensure_ascii=False``) are escaped, so every reader sees one line per object.
    """
    return json.dumps(record, ensure_ascii=False).translate(_UNICODE_BREAKS) + "\n"


def run_script(shell: Any, lines: Iterable[str], *, as_json: bool, out: TextIO, human: TextIO) -> int:
    """Run every line; JSON objects (``as_json``) or plain lines for people. Returns the exit code."""
    from actorsh.shell.render import turn_lines

    for text in lines:
        record = shell.run_line(text)
        if as_json:
            out.write(json_line(record))
            out.flush()
        else:
            for line in turn_lines(record, presented=bool(shell.last and shell.last.presented)):
                human.write(line + "\n")
            human.flush()
        if shell.quit:
            break
    return EXIT_OUTPUT if shell.output_failed else EXIT_OK
