"""Transcript files (``tests/transcripts/*.txt``): input lines and the JSON fields they must give.

Format, line by line::

    # a comment (the first one is the story's title)
    options: --seed 3 --unweighted        shell options (as on the command line)
    > うきうき                            one input line (">" alone: an empty line)
    >*4 ちょっと違う                       the same input 4 times; checks apply to the last
      intent = emotion                    a field equals a JSON literal or a bare string
      motion.basic = joy                  dotted paths go into objects
      motion.id != prev                   differs from the previous line's value
      motion.id = line 2                  equals line 2's value
      message ~ 覚えました                  contains the text
      exhausted has 72                    a list holds the value
      word != null
    * exhausted has 72                    holds for at least one line so far

Only stable fields are pinned (intent, feedback, labels, relations); never walk ids that
depend on the corpus, nor paths or times.
"""

from __future__ import annotations

import json
import re
import shlex
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

_CHECK = re.compile(r"^(?P<path>[\w.]+)\s+(?P<op>=|!=|~|has)\s*(?P<value>.*)$")
_MISSING = object()


@dataclass
class Check:
    path: str
    op: str
    value: str
    source: int

    def describe(self) -> str:
        return f"{self.path} {self.op} {self.value}"


@dataclass
class Step:
    text: str
    repeat: int
    source: int
    checks: list[Check] = field(default_factory=list)
    any_checks: list[Check] = field(default_factory=list)


@dataclass
class Transcript:
    path: Path
    title: str
    options: list[str]
    steps: list[Step]


def parse_transcript(path: Path) -> Transcript:
    title, options, steps = "", [], []
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("#"):
            title = title or line.lstrip("# ")
        elif line.startswith("options:"):
            options = shlex.split(line.split(":", 1)[1])
        elif line.startswith(">"):
            head, _, text = raw.lstrip().partition(" ")
            repeat = int(head[2:]) if head.startswith(">*") else 1
            steps.append(Step(text if head.startswith(">") else "", repeat, number))
        elif line.startswith("* "):
            steps[-1].any_checks.append(_check(line[2:], number, path))
        else:
            if not steps:
                raise ValueError(f"{path}:{number}: a check before any input line")
            steps[-1].checks.append(_check(line, number, path))
    return Transcript(path, title, options, steps)


def _check(text: str, number: int, path: Path) -> Check:
    found = _CHECK.match(text)
    if found is None:
        raise ValueError(f"{path}:{number}: cannot read the check {text!r}")
    return Check(found["path"], found["op"], found["value"].strip(), number)


def lookup(record: dict[str, Any], path: str) -> Any:
    """The value at a dotted path, ``None`` where any part is missing (or null)."""
    value: Any = record
    for part in path.split("."):
        if not isinstance(value, dict):
            return None
        value = value.get(part)
    return value


def _literal(text: str) -> Any:
    try:
        return json.loads(text)
    except ValueError:
        return text


def check_holds(check: Check, record: dict[str, Any], records: list[dict[str, Any]]) -> bool:
    actual = lookup(record, check.path)
    value = check.value
    if check.op in ("=", "!=") and (value == "prev" or value.startswith("line ")):
        index = len(records) - 2 if value == "prev" else int(value.split()[1]) - 1
        expected = lookup(records[index], check.path) if 0 <= index < len(records) else _MISSING
    else:
        expected = _literal(value)
    if check.op == "=":
        return actual == expected
    if check.op == "!=":
        return actual != expected
    if check.op == "~":
        return isinstance(actual, str) and value in actual
    return isinstance(actual, list) and _literal(value) in actual or (isinstance(actual, list) and value in actual)
