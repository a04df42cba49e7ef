"""The strict validator: every way a BVH text departs from what actorsh writes.

:func:`validate_bvh_text` reads a text line by line and lists
:class:`~actorsh.bvh.issues.Issue` objects with line numbers instead of stopping at the first
problem. The checks of the text as a whole (BOM, line endings, final newline, trailing
whitespace, separators, blank lines) are made here, those of each section in
:mod:`actorsh.bvh.validate_hierarchy` and :mod:`actorsh.bvh.validate_motion`. The writer
checklist and the importer pitfall table of ``bvh-interop.md`` are errors, the softer checks
are warnings.
"""

from __future__ import annotations

import os
import re

from actorsh.bvh.document import DEFAULT_ROTATION_ORDER
from actorsh.bvh.issues import Issue, IssueLog, collapse_issues
from actorsh.bvh.read import read_file_bytes
from actorsh.bvh.syntax import LINE_BREAK
from actorsh.bvh.validate_hierarchy import HierarchyCheck
from actorsh.bvh.validate_motion import MotionCheck


class _Validator:
    """Line-by-line strict checker; collects issues instead of stopping at the first."""

    def __init__(self, rotation_order: str) -> None:
        self.log = IssueLog()
        self.hierarchy = HierarchyCheck(self.log, rotation_order)
        self.motion: MotionCheck | None = None  # from the MOTION line on

    def run(self, text: str) -> list[Issue]:
        """All issues of ``text``, sorted by line once the text reached its MOTION section."""
        if text.startswith("\ufeff"):
            self.log.error(1, "bom", "先頭に BOM があります（Blender は BVH と認識しません）", "file starts with a UTF-8 BOM (Blender rejects it)")
            text = text[1:]
        parts = re.split(f"({LINE_BREAK.pattern})", text)
        lines, endings = parts[0::2], parts[1::2]
        self.check_endings(endings)
        if text and not text.endswith(("\n", "\r")):
            self.log.warn(len(lines), "no-final-newline", "最後の行が改行で終わっていません", "the last line does not end with a newline")
        elif lines and lines[-1] == "":
            lines.pop()
        if not lines:
            self.log.error(1, "empty", "ファイルが空です", "the file is empty")
            return self.log.issues
        for number, line in enumerate(lines, start=1):
            self.check_line(number, line)
        self.finish(len(lines))
        return self.log.issues

    def check_endings(self, endings: list[str]) -> None:
        """CRLF and CR-only line endings, once each, at their first line."""
        for ending, code, ja, en in (("\r\n", "crlf", "CRLF", "CRLF"), ("\r", "cr", "CR のみ", "CR-only")):
            found = [n for n, e in enumerate(endings, start=1) if e == ending]
            if found:
                self.log.error(found[0], code, f"改行が {ja} です（{len(found)} 行）。LF にしてください", f"{en} line endings ({len(found)} lines); use LF")

    def check_line(self, number: int, line: str) -> None:
        """Whitespace checks of any line, then the line handed to the section it belongs to."""
        if line != line.rstrip():
            self.log.error(number, "trailing-whitespace", "行末に空白があります（bvhacker が名前を読み違えます）", "trailing whitespace (bvhacker misreads names)")
        body = line.strip()
        if not body:
            if self.motion is not None and self.motion.state == "frames":
                self.log.error(number, "blank-line", "フレームの間に空行があります", "blank line among the frame lines")
            else:
                self.log.warn(number, "blank-line", "空行があります", "blank line")
            return
        tokens = body.split()
        if " ".join(tokens) != body:
            self.log.error(number, "separator", "区切りは半角空白 1 つにしてください（タブや連続した空白があります）", "separate items with exactly one space (found tabs or several spaces)")
        if self.motion is None:
            self.hierarchy.line(number, line, tokens)
            if self.hierarchy.done:
                self.motion = MotionCheck(self.log, self.hierarchy.rotation_columns)
        elif self.motion.state == "frames":
            if line != line.lstrip():
                self.log.warn(number, "indent", "フレームの行は字下げしないでください", "frame lines should not be indented")
            self.motion.frame_line(number, tokens)
        else:
            self.motion.motion_header(number, body, tokens)

    def finish(self, last_line: int) -> None:
        """After the last line: what each section still misses, then the issues collapsed."""
        if self.motion is None:
            self.hierarchy.finish(last_line)
            return
        self.motion.finish(last_line)
        self.hierarchy.check_orders()
        self.motion.check_angles()
        self.log.issues = collapse_issues(self.log.issues)


def validate_bvh_text(text: str, *, rotation_order: str = DEFAULT_ROTATION_ORDER) -> list[Issue]:
    """Check a BVH text against everything actorsh's writer guarantees.

    Errors: each item of the writer checklist and each row of the importer pitfall table
    in ``bvh-interop.md`` (BOM, CRLF/CR, ``{`` on a header line, keyword/channel case,
    ``Frames:`` ≠ frame lines, ``Frames: 0``, NaN/inf, comma decimals, bad names, non-zero
    ROOT OFFSET, position channels below the root, root layout, rotation order, leaf without
    End Site, trailing whitespace, separators, duplicate names, several ROOTs, Frame Time).
    Warnings: indentation, number formatting, |angle| > 360°, jumps > 180°, zero-length
    bones, mixed rotation orders, blank lines in the hierarchy, missing final newline.

    Parameters
    ----------
    text
        The file's content decoded as UTF-8 (a leading BOM is reported, not stripped).
    rotation_order
        Required Euler order (``"ZXY"``; ``"ZYX"`` for the CMU option).

    Returns
    -------
    list[Issue]
        Sorted by line; empty when the text is exactly what actorsh would write.
    """
    return _Validator(rotation_order).run(text)


def validate_bvh_file(path: str | os.PathLike[str], *, rotation_order: str = DEFAULT_ROTATION_ORDER) -> list[Issue]:
    """:func:`validate_bvh_text` on a file; bytes that are not UTF-8 are an ``encoding`` error.

    Raises
    ------
    DataError
        The file is missing or cannot be read.
    """
    data = read_file_bytes(path)
    nul = data.find(b"\x00")
    if nul >= 0:  # text never holds NUL: a binary file (or UTF-16); line-by-line errors would be noise
        line = data[:nul].count(b"\n") + 1
        return [Issue(line, "error", "binary", "NUL バイトがあります。BVH（テキスト）ではなく、バイナリか UTF-16 のファイルです",
                      "NUL bytes: this is a binary or UTF-16 file, not BVH text")]
    try:
        return validate_bvh_text(data.decode("utf-8"), rotation_order=rotation_order)
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        issue = Issue(line, "error", "encoding", "UTF-8 ではないバイトがあります", "bytes that are not UTF-8")
        issues = validate_bvh_text(data.decode("utf-8", errors="replace"), rotation_order=rotation_order)
        return sorted([issue, *issues], key=lambda item: item.line)
