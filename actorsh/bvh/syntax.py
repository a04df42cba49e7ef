"""The lexical rules of BVH text that the writer, the reader and the validator share.

What a token, a plain number, a joint name, a channel name and a line break are, and where the
values of the ``Frames:`` and ``Frame Time:`` lines stand. Patterns only: no I/O, no arrays.
"""

from __future__ import annotations

import re

from actorsh.bvh.document import CHANNEL_NAMES

NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_]*")
"""Joint names actorsh writes and the validator accepts."""
CANONICAL_CHANNEL: dict[str, str] = {name.lower(): name for name in CHANNEL_NAMES}
"""Channel name by its lower-case spelling (the reader accepts any case, the validator reports it)."""

NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
"""A plain decimal number, optionally with exponent: no nan/inf, no commas, no underscores."""
SIX_DECIMALS = re.compile(r"-?\d+\.\d{6}")
"""A number as actorsh writes OFFSETs and frame values (``%.6f``)."""
SEVEN_DECIMALS = re.compile(r"\d+\.\d{7}")
"""A ``Frame Time`` as actorsh writes it (``%.7f``)."""

TOKEN = re.compile(r"[{}]|[^\s{}]+")
"""One hierarchy token. Braces are tokens of their own, so "JOINT Spine{" and "{ OFFSET …" still parse."""
LINE_BREAK = re.compile(r"\r\n|\r|\n")
"""Any line ending: LF, CRLF or CR alone."""


def header_value(line: str, keyword: str) -> str | None:
    """The value after ``Frames:`` / ``Frame Time:`` (any case and spacing), or None."""
    pattern = r"\s*" + r"\s*".join(keyword.split()) + r"\s*:?\s*(\S+)\s*"
    match = re.fullmatch(pattern, line, flags=re.IGNORECASE)
    return match.group(1) if match else None
