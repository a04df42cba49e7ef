"""What the strict validator reports: issues, the log that collects them, and their summary.

An :class:`Issue` is one problem at one 1-based line: an ``error`` (breaks an importer or the
writer contract) or a ``warning``, with a stable code and the explanation in Japanese and
English. An :class:`IssueLog` collects them while the checks of
:mod:`actorsh.bvh.validate_hierarchy` and :mod:`actorsh.bvh.validate_motion` run, and checks
the number tokens that both sections hold. :func:`collapse_issues` sorts them by line and cuts
repeats to :data:`MAX_ISSUES_PER_CODE`; :func:`has_errors` tells errors from warnings.
"""

from __future__ import annotations

import math
import re
import unicodedata
from dataclasses import dataclass
from typing import Literal, Sequence

from actorsh.bvh.syntax import NUMBER, SEVEN_DECIMALS, SIX_DECIMALS
from actorsh.i18n import tr

Severity = Literal["error", "warning"]


@dataclass(frozen=True)
class Issue:
    """One problem found by :func:`~actorsh.bvh.validate.validate_bvh_text`.

    Attributes
    ----------
    line
        1-based line number.
    severity
        ``"error"`` (breaks an importer or the writer contract) or ``"warning"``.
    code
        Stable short identifier, e.g. ``"brace-same-line"``.
    message_ja, message_en
        The explanation in both languages.
    """

    line: int
    severity: Severity
    code: str
    message_ja: str
    message_en: str

    @property
    def message(self) -> str:
        """The message in the current language."""
        return tr(self.message_ja, self.message_en)

    def format(self, source: str) -> str:
        """``source:line: severity: message`` (compiler style, one line)."""
        return f"{source}:{self.line}: {self.severity}: {self.message} [{self.code}]"


MAX_QUOTED_CHARS: int = 60
"""Text quoted from the file (a line, a name, a token) is cut to this many characters."""


def shown(text: str, limit: int = MAX_QUOTED_CHARS) -> str:
    """``text`` from the file as it may appear in a message: control characters escaped
    (NUL → ``\\x00``, tab → ``\\t``), cut after ``limit`` shown characters with ``…(+N)``
    for the ``N`` characters left out."""
    out, used = [], 0
    for count, char in enumerate(text):
        piece = _escape(char)
        if used + len(piece) > limit:
            return "".join(out) + f"…(+{len(text) - count})"
        out.append(piece)
        used += len(piece)
    return "".join(out)


_NAMED = {"\t": "\\t", "\r": "\\r", "\n": "\\n"}


def _escape(char: str) -> str:
    if char in _NAMED:
        return _NAMED[char]
    if unicodedata.category(char) in ("Cc", "Cf", "Zl", "Zp"):
        return f"\\x{ord(char):02x}" if ord(char) < 0x100 else f"\\u{ord(char):04x}"
    return char


MAX_ISSUES_PER_CODE: int = 20
"""Repeated issues of one code (e.g. on every frame line) are cut to this many plus a summary."""


class IssueLog:
    """Issues in the order they are found, at most one number-format warning per line."""

    def __init__(self) -> None:
        self.issues: list[Issue] = []
        self.format_warned: set[tuple[int, str]] = set()

    def error(self, line: int, code: str, ja: str, en: str) -> None:
        """Report an error at 1-based ``line``."""
        self.issues.append(Issue(line, "error", code, _printable(ja), _printable(en)))

    def warn(self, line: int, code: str, ja: str, en: str) -> None:
        """Report a warning at 1-based ``line``."""
        self.issues.append(Issue(line, "warning", code, _printable(ja), _printable(en)))

    def number(self, line: int, token: str, decimals: re.Pattern[str] = SIX_DECIMALS) -> float | None:
        """Check one number token; report and return None when it is not usable."""
        if "," in token:
            self.error(line, "comma-decimal", f"「{shown(token)}」: 小数点にコンマが使われています（ロケールの問題）。three.js は 0 と読み、Blender は読めません", f"'{shown(token)}': comma used as decimal separator (locale bug); three.js reads garbage, Blender fails")
            return None
        if token.lower().lstrip("+-") in ("nan", "inf", "infinity"):
            self.error(line, "non-finite", f"「{shown(token)}」: NaN や無限大は使えません", f"'{shown(token)}': NaN/inf is not allowed (importers accept it silently and break)")
            return None
        if not NUMBER.fullmatch(token) or not math.isfinite(float(token)):
            self.error(line, "bad-number", f"「{shown(token)}」は数値ではありません", f"'{shown(token)}' is not a finite number")
            return None
        if (line, "format") in self.format_warned:
            pass  # one formatting warning per line is enough
        elif token == "-0.000000":
            self.format_warned.add((line, "format"))
            self.warn(line, "negative-zero", "-0.000000 は 0.000000 と書いてください", "write -0.000000 as 0.000000")
        elif not decimals.fullmatch(token):
            self.format_warned.add((line, "format"))
            digits = "7" if decimals is SEVEN_DECIMALS else "6"
            self.warn(line, "number-format", f"「{shown(token)}」: 小数点以下 {digits} 桁の固定小数点で書いてください", f"'{shown(token)}': write fixed-point with {digits} decimals")
        return float(token)


def _printable(message: str) -> str:
    """A message with any control character escaped (a terminal never gets raw bytes)."""
    return "".join(_escape(char) for char in message)


def collapse_issues(issues: list[Issue]) -> list[Issue]:
    """Sort by line; keep at most :data:`MAX_ISSUES_PER_CODE` issues per code plus a summary."""
    kept: list[Issue] = []
    extra: dict[str, list[Issue]] = {}
    counts: dict[str, int] = {}
    for issue in sorted(issues, key=lambda item: item.line):
        counts[issue.code] = counts.get(issue.code, 0) + 1
        if counts[issue.code] <= MAX_ISSUES_PER_CODE:
            kept.append(issue)
        else:
            extra.setdefault(issue.code, []).append(issue)
    for code, rest in extra.items():
        first = rest[0]
        kept.append(Issue(
            first.line, first.severity, code,
            f"{first.message_ja}（この行から同じ問題がさらに {len(rest)} 件）",
            f"{first.message_en} (this and {len(rest) - 1} more like it)",
        ))
    return sorted(kept, key=lambda item: item.line)


def has_errors(issues: Sequence[Issue]) -> bool:
    """Whether any issue is an error (warnings do not count)."""
    return any(issue.severity == "error" for issue in issues)
