"""The paper's Tables 1 and 2 from real logs: shell sessions (Table 1) and ``actorsh study`` (both).

**Session logs** (``session.jsonl``, Table 1 only):

A *search* runs from an emotion word to the next one (:mod:`actorsh.shell.session`); it *found its
target* when it ended in 「決定」. For each such search: the time from its first line to
its last acceptance (``elapsed`` in the log, seconds), the satisfaction given then (1–5,
optional), the input lines it took and the walks it showed. Sessions are grouped by system:
System I = unweighted tree, System II = weighted (the paper's names).

**Study logs** (``study.jsonl`` of ``actorsh study``): per system the time from the target
being shown to 「決定」, the satisfaction, and the share of comparisons in which the found walk
was judged closer (Table 2), with 95 % intervals over people and targets
(:func:`study_tables`).
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Sequence

from actorsh.i18n import tr
from actorsh.shell.log import read_log
from actorsh.textwidth import pad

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


def _pad(text: str, width: int, right: bool = False) -> str:
    return pad(text, width, ">" if right else "<")  # terminal columns: 漢字 take two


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


# ---------------------------------------------------------------------------------------
# Tables 1 and 2 from the logs of ``actorsh study`` (real people)

PAPER_TABLE2 = {"I": 95.99, "II": 97.57}
"""Table 2 of the paper: comparisons in which the found walk was judged closer (%)."""
STUDY_KIND = "actorsh-study"


@dataclass(frozen=True)
class StudySearch:
    """One search of a study session, with its comparisons."""

    participant: str
    system: str
    seconds: float
    satisfaction: float
    wins: int
    comparisons: int


def is_study_log(path: Path) -> bool:
    """Whether a log file was written by ``actorsh study`` (its first record says so)."""
    for record in read_log(Path(path)):
        return record.get("event") == "start" and record.get("kind") == STUDY_KIND
    return False


def study_searches(paths: Iterable[Path], warn: Callable[[str], None] | None = None) -> tuple[list[StudySearch], dict[str, Any]]:
    """Every search of the study logs, and counts (participants, complete sessions, orders).

    A participant number seen in several logs is one person (their searches pooled).
    """
    searches: list[StudySearch] = []
    people: set[str] = set()
    complete, orders = 0, {"I,II": 0, "II,I": 0}
    for path in paths:
        header: dict[str, Any] = {}
        found: dict[tuple[str, int], dict[str, Any]] = {}
        wins: dict[tuple[str, int], list[int]] = {}
        for record in read_log(Path(path), warn):
            event = record.get("event")
            if event == "start" and record.get("kind") == STUDY_KIND:
                header = record
                people.add(str(record.get("participant")))
                key = ",".join(str(s) for s in record.get("order", []))
                orders[key] = orders.get(key, 0) + 1
            elif event == "search" and _score(record.get("satisfaction")):
                found[(str(record.get("system")), int(record.get("target", 0)))] = record
            elif event == "comparison":
                row = wins.setdefault((str(record.get("system")), int(record.get("target", 0))), [0, 0])
                row[0] += int(record.get("closer") == "found")
                row[1] += 1
            elif event == "end" and record.get("complete") is True:
                complete += 1
        for key, record in found.items():
            won, total = wins.get(key, [0, 0])
            searches.append(StudySearch(str(header.get("participant")), key[0], _seconds(record.get("seconds"), 0.0),
                                        float(record["satisfaction"]), won, total))
    return searches, {"participants": len(people), "complete_sessions": complete, "orders": orders}


def study_tables(searches: Sequence[StudySearch], counts: dict[str, Any], replicates: int = 1000) -> dict[str, Any]:
    """Tables 1 and 2 per system with 95 % intervals over people and targets, and II − I."""
    import numpy as np

    from actorsh.evaluate import bootstrap

    body: dict[str, Any] = {"counts": counts}
    for system in ("I", "II"):
        rows = [s for s in searches if s.system == system]
        if not rows:
            body[system] = {"searches": 0}
            continue
        w = bootstrap.nested_weights([r.participant for r in rows], replicates)
        seconds = np.array([r.seconds for r in rows])
        score = np.array([r.satisfaction for r in rows])
        won, total = np.array([r.wins for r in rows], float), np.array([r.comparisons for r in rows], float)

        def stat(values: Any, point: float) -> dict[str, Any]:
            low, high = bootstrap.percentile_interval(values)
            return {"value": round(point, 4), "ci": [round(low, 4), round(high, 4)]}

        with np.errstate(divide="ignore", invalid="ignore"):
            percent = 100.0 * (w @ won) / (w @ total)
        body[system] = {
            "searches": len(rows), "comparisons": int(total.sum()),
            "time": stat((w @ seconds) / w.sum(axis=1), float(seconds.mean())),
            "satisfaction": stat((w @ score) / w.sum(axis=1), float(score.mean())),
            "comparison_percent": stat(percent, 100.0 * float(won.sum() / total.sum()) if total.sum() else float("nan")),
            "paper": {"time": PAPER_TABLE1[system]["time"], "satisfaction": PAPER_TABLE1[system]["satisfaction"],
                      "comparison_percent": PAPER_TABLE2[system]},
        }
    return body


def format_study_tables(table: dict[str, Any]) -> str:
    """Tables 1 and 2 of the study for people."""
    def cell(system: str, key: str) -> str:
        stats = table.get(system, {}).get(key)
        if not stats or stats["value"] is None:
            return "-"
        low, high = stats["ci"]
        return f"{stats['value']:.2f} [{low:.2f}, {high:.2f}]"

    def line(title: str, a: str, b: str) -> str:
        return _pad(title, 22) + _pad(a, 26, right=True) + _pad(b, 26, right=True)

    counts = table["counts"]
    out = [tr("表 1: 目的動作生成までの時間と満足度（実験参加者。95 % 区間は人と目的動作のブートストラップ）",
              "Table 1: time to the target walk and satisfaction (participants; 95 % intervals over people and targets)"),
           line("", tr("システム I", "System I"), tr("システム II", "System II"))]
    for title, key in ((tr("時間(秒)", "time (s)"), "time"), (tr("満足度(5段階)", "satisfaction (1-5)"), "satisfaction")):
        out.append(line(title, cell("I", key), cell("II", key)))
        out.append(line("  " + tr("(論文)", "(paper)"), *(f"{table[s]['paper'][key]:.2f}" if "paper" in table[s] else "-"
                                                         for s in ("I", "II"))))
    out.append(line(tr("探索数", "searches"), *(str(table[s].get("searches", 0)) for s in ("I", "II"))))
    out += ["", tr("表 2: 比較結果（生成動作が目的動作に近いと判断された割合 %）",
                   "Table 2: comparisons in which the found walk was judged closer (%)"),
            line("", tr("システム I", "System I"), tr("システム II", "System II")),
            line(tr("生成動作 [%]", "found walk [%]"), cell("I", "comparison_percent"), cell("II", "comparison_percent")),
            line("  " + tr("(論文)", "(paper)"), f"{PAPER_TABLE2['I']:.2f}", f"{PAPER_TABLE2['II']:.2f}"),
            line(tr("比較数", "comparisons"), *(str(table[s].get("comparisons", 0)) for s in ("I", "II"))), "",
            tr(f"参加者 {counts['participants']} 人、完了したセッション {counts['complete_sessions']}、"
               f"順序 I→II {counts['orders'].get('I,II', 0)} / II→I {counts['orders'].get('II,I', 0)}。",
               f"{counts['participants']} participants, {counts['complete_sessions']} complete sessions, "
               f"order I→II {counts['orders'].get('I,II', 0)} / II→I {counts['orders'].get('II,I', 0)}.")]
    return "\n".join(out) + "\n"
