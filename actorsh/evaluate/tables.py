"""The study's tables as Markdown: the paper's Tables 1 and 2, every cell, the criteria.

Input is :func:`actorsh.evaluate.summary.summarise`'s dict; every cell shows ``value [low,
high]`` (95 % bootstrap interval over people and targets). The paper's Tables 1 and 2 are
the ``first-sight/fresh`` cell (the paper's subjects imagined walks of its own protocol and
accepted the first one they liked), with the paper's numbers beside systems I and II.
"""

from __future__ import annotations

from typing import Any, Mapping

PAPER: dict[str, dict[str, float]] = {
    "I": {"seconds_mean": 39.61, "satisfaction_mean": 3.85, "comparison_percent": 95.99},
    "II": {"seconds_mean": 25.23, "satisfaction_mean": 4.03, "comparison_percent": 97.57},
}
"""The paper's Tables 1 and 2."""
PAPER_CELL = "first-sight/fresh"


def cell(stat: Mapping[str, Any] | None, digits: int = 2) -> str:
    """``value [low, high]`` (``–`` for a missing value)."""
    if stat is None or stat.get("value") is None:
        return "–"
    low, high = stat["ci"]
    fmt = lambda v: "–" if v is None else f"{v:.{digits}f}"  # noqa: E731
    return f"{fmt(stat['value'])} [{fmt(low)}, {fmt(high)}]"


def _table(head: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def paper_tables(summary: Mapping[str, Any], english: bool = False) -> str:
    """Tables 1 and 2 of the paper's cell, every system side by side."""
    body = summary["cells"].get(PAPER_CELL)
    if body is None:
        return ""
    names = list(body)
    paper_label = "  paper" if english else "  論文"

    def row(label: str, metric: str, digits: int, paper: bool = False) -> list[list[str]]:
        out = [[label, *(cell(body[n][metric], digits) for n in names)]]
        if paper:
            out.append([paper_label, *(f"{PAPER[n][metric]:.2f}" if n in PAPER else "" for n in names)])
        return out

    t1 = [*row("time (s)" if english else "時間(秒)", "seconds_mean", 2, True),
          *row("satisfaction (1-5)" if english else "満足度(5段階)", "satisfaction_mean", 2, True),
          *row("turns, median" if english else "手数(中央値)", "turns_median", 1),
          *row("turns, mean" if english else "手数(平均)", "turns_mean", 2),
          *row("gave up (%)" if english else "打ち切り(%)", "gave_up_percent", 1)]
    t2 = row("found walk closer (%)" if english else "生成動作 [%]", "comparison_percent", 2, True)
    title1 = ("Table 1: time to the target and satisfaction (first-sight people, fresh protocol targets; "
              "95 % intervals over people and targets)" if english else
              "表 1: 目的動作までの時間と満足度（一目で決める人・新しいプロトコル試行。95 % 区間は人と目的動作のブートストラップ）")
    title2 = ("Table 2: comparisons in which the found walk was judged closer to the target" if english else
              "表 2: 比較結果（生成動作が目的動作に近いと判断された割合）")
    return (f"{title1}\n\n{_table(['', *names], t1)}\n\n{title2}\n\n{_table(['', *names], t2)}\n")


def cell_tables(summary: Mapping[str, Any], english: bool = False) -> str:
    """One row per cell and system: Table 1 and 2 values and the threshold-free measures."""
    head = (["cell", "system", "time (s)", "satisfaction", "gave up %", "Table 2 %", "anytime A", "oracle d*",
             "turns to criterion (RMST)", "reached %"] if english else
            ["条件", "システム", "時間(秒)", "満足度", "打ち切り%", "表2 %", "累積最良 A", "最良コーパス d*",
             "基準までの手数(RMST)", "到達%"])
    rows = []
    for key, body in summary["cells"].items():
        for name, stats in body.items():
            rows.append([key, name, cell(stats["seconds_mean"], 1), cell(stats["satisfaction_mean"]),
                         cell(stats["gave_up_percent"], 1), cell(stats["comparison_percent"], 1), cell(stats["area"]),
                         f"{stats['oracle']:.2f}", cell(stats["criterion_rmst"], 1),
                         cell(stats["criterion_reached_percent"], 0)])
    title = ("Every cell (kind of person / kind of target); A = mean best-so-far distance over the turns, "
             "RMST = restricted mean turns until a walk within 1.1 × d*" if english else
             "全条件（人の種類 / 目的動作の種類）。A = 各手数までの最良距離の平均、RMST = d* の 1.1 倍以内の歩行までの手数（制限付き平均）")
    return f"{title}\n\n{_table(head, rows)}\n"


def criteria_table(summary: Mapping[str, Any], english: bool = False) -> str:
    """Issue 17's criteria for every policy other than the paper's ("" when there is none)."""
    crit = summary["criteria"]
    if not crit:
        return ""
    head = (["system", "cell", "gap share (≥ 0.5)", "turns ratio (≤ 0.7)", "Table 2 difference (> 0)", "holds"]
            if english else ["システム", "条件", "差の解消率 (≥ 0.5)", "手数の比 (≤ 0.7)", "表2 の差 (> 0)", "判定"])
    rows = []
    for name, body in crit.items():
        for key, r in body["cells"].items():
            verdict = ("yes, sure" if english else "○（区間でも）") if r["sure"] else (
                ("yes" if english else "○") if r["pass"] else ("no" if english else "×"))
            rows.append([name, key, cell(r["gap_share"]), cell(r["turns_ratio"]), cell(r["comparison_points"]), verdict])
    title = ("Criteria: against the paper's policy on the same tree, on targets the corpus was not made from"
             if english else "基準: 同じ木の論文の方針に対して、コーパスの元でない目的動作で")
    return f"{title}\n\n{_table(head, rows)}\n"


def understood_table(summary: Mapping[str, Any], english: bool = False) -> str:
    """How many of the people's own lines the shell understood, by what they meant."""
    rows = [[meant, str(v["lines"]), f"{v['understood_percent']:.1f}"] for meant, v in summary["understood"].items()]
    head = ["meant", "lines", "understood %"] if english else ["意図", "行数", "理解された%"]
    title = ("Lines people typed in their own words (habits and the phrasing table), understood as meant"
             if english else "人が自分の言葉で打った行（癖・言い回し表）のうち、意図どおり理解された割合")
    return f"{title}\n\n{_table(head, rows)}\n"


def coverage_table(summary: Mapping[str, Any], english: bool = False) -> str:
    """The nearest corpus walk's distance per kind of target."""
    rows = [[kind, str(v["searches"]), f"{v['median']:.2f}", f"{v['p10']:.2f}–{v['p90']:.2f}"]
            for kind, v in summary["coverage"].items()]
    head = ["target kind", "targets", "d* median", "10–90 %"] if english else ["目的動作", "数", "d* 中央値", "10–90 %"]
    title = ("Coverage: distance d* from each target to its nearest corpus walk (each person's own eyes)" if english
             else "被覆: 目的動作から最も近いコーパス歩行までの距離 d*（各人の目で）")
    return f"{title}\n\n{_table(head, rows)}\n"


def format_tables(summary: Mapping[str, Any], english: bool = False) -> str:
    """Everything, for people."""
    parts = [paper_tables(summary, english), cell_tables(summary, english), criteria_table(summary, english),
             coverage_table(summary, english), understood_table(summary, english)]
    return "\n".join(p for p in parts if p)
