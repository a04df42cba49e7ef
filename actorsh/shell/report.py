"""The paper's Table 1 from real session logs: time to the target walk, satisfaction, turns.

A *search* runs from an emotion word to the next one (:mod:`actorsh.shell.session`); it *found its
target* when it ended in 「決定」. For each such search: the time from its first line to
its last acceptance (``elapsed`` in the log, seconds), the satisfaction given then (1–5,
optional), the input lines it took and the walks it showed. Sessions are grouped by system:
System I = unweighted tree, System II = weighted (the paper's names).
"""

from __future__ import annotations

import math
import statistics
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

from actorsh.i18n import tr
from actorsh.shell.log import read_log

PAPER_TABLE1 = {"I": {"time": 39.61, "satisfaction": 3.85}, "II": {"time": 25.23, "satisfaction": 4.03}}
"""Table 1 of the paper (7 subjects × 8 walks per system)."""


@dataclass(frozen=True)
class SearchResult:
    """One search that ended in an acceptance."""

    system: str
    seconds: float
    satisfaction: int | None
    turns: int
    walks: int


@dataclass
class Summary:
    """Everything found in the logs."""

    sessions: dict[str, int] = field(default_factory=lambda: {"I": 0, "II": 0})
    found: list[SearchResult] = field(default_factory=list)
    abandoned: dict[str, int] = field(default_factory=lambda: {"I": 0, "II": 0})

    def rows(self, system: str) -> list[SearchResult]:
        """Found searches of one system."""
        return [r for r in self.found if r.system == system]


def _sessions(records: Iterable[dict[str, Any]]) -> list[tuple[dict[str, Any], list[dict[str, Any]]]]:
    sessions: list[tuple[dict[str, Any], list[dict[str, Any]]]] = []
    for record in records:
        if record.get("event") == "start":
            sessions.append((record, []))
        elif record.get("event") == "turn" and sessions:
            sessions[-1][1].append(record)
    return sessions


def summarise_session(header: dict[str, Any], turns: Sequence[dict[str, Any]]) -> tuple[list[SearchResult], int]:
    """Found searches of one session and the number of searches without an acceptance."""
    system = "II" if header.get("weighted", True) else "I"
    by_search: dict[int, list[dict[str, Any]]] = {}
    for turn in turns:
        search = turn.get("search")
        if turn.get("counted") is False:  # an empty line (a cancelled question) is no turn
            continue
        if isinstance(search, int) and search > 0:
            by_search.setdefault(search, []).append(turn)
    found, abandoned = [], 0
    for records in by_search.values():
        accepts = [i for i, r in enumerate(records) if r.get("intent") == "accept" and r.get("motion")]
        if not accepts:
            abandoned += 1
            continue
        first_accept = accepts[0]
        # the acceptance and the satisfaction answers after it belong to one decision
        last = first_accept
        while last + 1 < len(records) and records[last + 1].get("intent") == "accept":
            last += 1
        scores = [r["satisfaction"] for r in records[first_accept:last + 1] if _score(r.get("satisfaction"))]
        start = _seconds(records[0].get("elapsed"), 0.0)
        end = _seconds(records[first_accept].get("elapsed"), start)
        found.append(SearchResult(
            system=system, seconds=max(0.0, end - start), satisfaction=scores[-1] if scores else None,
            turns=first_accept + 1, walks=sum(1 for r in records[:first_accept + 1] if r.get("presented")),
        ))
    return found, abandoned


def _seconds(value: Any, default: float) -> float:
    """A finite number of seconds from a log field, else ``default`` (hand-edited or damaged logs)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value):
        return float(value)
    return default


def _score(value: Any) -> bool:
    """Whether a log field is a satisfaction answer 1–5."""
    return type(value) is int and 1 <= value <= 5


def summarise(paths: Iterable[Path], warn: Callable[[str], None] | None = None) -> Summary:
    """Read every log and collect the found searches (``warn``: lines skipped in a log).

    Raises
    ------
    DataError
        A log cannot be read.
    """
    summary = Summary()
    for path in paths:
        for header, turns in _sessions(read_log(Path(path), warn)):
            system = "II" if header.get("weighted", True) else "I"
            summary.sessions[system] += 1
            found, abandoned = summarise_session(header, turns)
            summary.found.extend(found)
            summary.abandoned[system] += abandoned
    return summary


def _mean(values: list[float]) -> float | None:
    return statistics.fmean(values) if values else None


def table1(summary: Summary) -> dict[str, Any]:
    """Table 1 as a JSON-ready dict: per system the means and counts, and the paper's values."""
    body: dict[str, Any] = {}
    for system in ("I", "II"):
        rows = summary.rows(system)
        scores = [r.satisfaction for r in rows if r.satisfaction is not None]
        body[system] = {
            "sessions": summary.sessions[system], "found": len(rows), "abandoned": summary.abandoned[system],
            "time": _mean([r.seconds for r in rows]), "satisfaction": _mean([float(s) for s in scores]),
            "satisfaction_answers": len(scores), "turns": _mean([float(r.turns) for r in rows]),
            "walks": _mean([float(r.walks) for r in rows]), "paper": PAPER_TABLE1[system],
        }
    return body


def _width(text: str) -> int:
    return sum(2 if unicodedata.east_asian_width(c) in "WF" else 1 for c in text)


def _pad(text: str, width: int, right: bool = False) -> str:
    space = " " * max(0, width - _width(text))
    return space + text if right else text + space


def format_table1(table: dict[str, Any]) -> str:
    """The table for people (fits 80 columns)."""
    def cell(value: Any, digits: int = 2) -> str:
        if value is None:
            return "-"
        return f"{value:.{digits}f}" if isinstance(value, float) else str(value)

    rows = [
        (tr("セッション数", "sessions"), "sessions", 0, False),
        (tr("決定した探索", "searches accepted"), "found", 0, False),
        (tr("決定しなかった探索", "searches not accepted"), "abandoned", 0, False),
        (tr("時間(秒)", "time (s)"), "time", 2, True),
        (tr("満足度(5段階)", "satisfaction (1-5)"), "satisfaction", 2, True),
        (tr("満足度の回答数", "satisfaction answers"), "satisfaction_answers", 0, False),
        (tr("入力数", "turns (input lines)"), "turns", 1, False),
        (tr("提示した歩行数", "walks shown"), "walks", 1, False),
    ]
    head = tr("表 1: 目的動作生成までの時間と満足度", "Table 1: time to the target walk and satisfaction")
    def line(title: str, a: str, b: str) -> str:
        return _pad(title, 24) + _pad(a, 14, right=True) + _pad(b, 14, right=True)

    lines = [head, line("", tr("システム I", "System I"), tr("システム II", "System II"))]
    for title, key, digits, paper in rows:
        lines.append(line(title, *(cell(table[s][key], digits) for s in ("I", "II"))))
        if paper:
            lines.append(line("  " + tr("(論文)", "(paper)"), *(cell(table[s]["paper"][key]) for s in ("I", "II"))))
    lines.append(tr("システム I = 重みなし、システム II = 重みあり。時間は探索の最初の入力から決定まで。",
                    "System I = unweighted, System II = weighted. Time: first input of a search to 決定."))
    return "\n".join(lines) + "\n"
