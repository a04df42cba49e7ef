"""Terminal width of text, and aligned tables and wrapped lines that use it.

A terminal draws East-Asian wide and full-width characters (漢字, かな, 全角記号) in two
columns and combining marks in none, so ``len`` misaligns any table with Japanese in it.
Every table printer goes through :func:`table_lines`; ``--help`` wraps through :func:`wrap`.
"""

from __future__ import annotations

import re
import unicodedata
from typing import Sequence

_NO_LINE_START = set("、。，．・：；？！）」』】〕〉》ー…,.:;?!)]}%")
"""Characters a wrapped line must not start with (kinsoku): they stay with the text before."""


def char_width(char: str) -> int:
    """Columns one character takes: 2 wide/full-width, 0 combining or zero-width, else 1."""
    if unicodedata.combining(char) or unicodedata.category(char) in ("Mn", "Me", "Cf"):
        return 0
    return 2 if unicodedata.east_asian_width(char) in ("W", "F") else 1


def display_width(text: str) -> int:
    """Columns ``text`` takes in a terminal (ambiguous-width characters count as one)."""
    return sum(char_width(char) for char in text)


def pad(text: str, width: int, align: str = "<") -> str:
    """``text`` padded with spaces to ``width`` columns: ``<`` left, ``>`` right, ``^`` centre."""
    room = max(0, width - display_width(text))
    if align == ">":
        return " " * room + text
    if align == "^":
        return " " * (room // 2) + text + " " * (room - room // 2)
    return text + " " * room


def table_lines(rows: Sequence[Sequence[object]], align: str = "", gap: str = "  ") -> list[str]:
    """Rows of cells as aligned lines (the last column is not padded, lines are right-stripped).

    Parameters
    ----------
    rows
        The header (if any) and the body, one sequence of cells per row; cells are ``str()``-ed.
    align
        One of ``<`` ``>`` ``^`` per column (missing columns align left).
    gap
        Text between columns.
    """
    texts = [[str(cell) for cell in row] for row in rows]
    n_columns = max((len(row) for row in texts), default=0)
    widths = [max((display_width(row[i]) for row in texts if i < len(row)), default=0) for i in range(n_columns)]
    lines = []
    for row in texts:
        cells = [pad(cell, widths[i], align[i] if i < len(align) else "<") for i, cell in enumerate(row)]
        lines.append(gap.join(cells).rstrip())
    return lines


_UNITS = re.compile(r"\[[^\[\]\n]{1,16}\]|\s+|\S")
"""Pieces of text: a short ``[...]`` tag (``[18 分類]``, never split), a blank run, one character."""


def wrap(text: str, width: int) -> list[str]:
    """``text`` broken into lines of at most ``width`` columns.

    Lines break at spaces, and between two characters when one is wide (Japanese has no
    spaces); a Latin word or a short ``[...]`` tag is never split (a piece wider than
    ``width`` stands on its own line), and no line starts with closing punctuation (、。）…).
    """
    words: list[str] = []  # unbreakable pieces; a space piece marks a break that is dropped
    for piece in _UNITS.findall(text):
        if piece.isspace():
            words.append(" ")
        elif words and words[-1] != " " and (piece in _NO_LINE_START or (
                len(piece) == 1 and char_width(piece) < 2 and char_width(words[-1][-1]) < 2)):
            words[-1] += piece  # same Latin word, or punctuation that must not start a line
        else:
            words.append(piece)
    lines: list[str] = []
    line = ""
    for word in words:
        if word == " ":
            if line:
                line += " "
            continue
        if line and display_width(line + word) > width:
            lines.append(line.rstrip())
            line = ""
        line += word
    if line.strip():
        lines.append(line.rstrip())
    return lines or [""]
