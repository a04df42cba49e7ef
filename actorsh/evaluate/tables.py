"""Tables 1 and 2 from search outcomes: per-seed summaries and 95 % intervals over seeds.

Each seed is one replication of the whole study (new users, new targets, new noise). Per
seed and system: median and mean turns, mean time, mean satisfaction, the percentage of
comparisons the found walk won (all comparisons of all searches pooled), the give-up rate.
Across seeds: the mean of the per-seed values and a Student-t 95 % interval
(``mean ± t₀.₉₇₅,ₙ₋₁ · s/√n``; a single seed gives a zero-width interval). ``turns_median``
is the median over every search of every seed, its interval that of the per-seed medians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from statistics import median
from typing import Iterable, Mapping, Sequence

PAPER: dict[str, dict[str, float]] = {
    "I": {"seconds_mean": 39.61, "satisfaction_mean": 3.85, "comparison_percent": 95.99},
    "II": {"seconds_mean": 25.23, "satisfaction_mean": 4.03, "comparison_percent": 97.57},
}
"""The paper's Tables 1 and 2."""

METRICS: tuple[str, ...] = ("turns_median", "turns_mean", "seconds_mean", "satisfaction_mean",
                            "comparison_percent", "gave_up_percent", "recognised_percent")


@dataclass(frozen=True)
class Outcome:
    """One search, reduced to what the tables need."""

    turns: int
    seconds: float
    satisfaction: int
    wins: float
    comparisons: int
    gave_up: bool
    recognised: bool = True


def seed_summary(outcomes: Sequence[Outcome]) -> dict[str, float]:
    """The metrics of one seed's searches of one system."""
    if not outcomes:
        raise ValueError("no searches to summarise")
    n = len(outcomes)
    total = sum(o.comparisons for o in outcomes)
    return {
        "turns_median": float(median(o.turns for o in outcomes)),
        "turns_mean": sum(o.turns for o in outcomes) / n,
        "seconds_mean": sum(o.seconds for o in outcomes) / n,
        "satisfaction_mean": sum(o.satisfaction for o in outcomes) / n,
        "comparison_percent": 100.0 * sum(o.wins for o in outcomes) / total if total else float("nan"),
        "gave_up_percent": 100.0 * sum(o.gave_up for o in outcomes) / n,
        "recognised_percent": 100.0 * sum(o.recognised for o in outcomes) / n,
    }


def t_quantile(df: int, level: float = 0.95) -> float:
    """Two-sided Student-t quantile ``t_{(1+level)/2, df}``."""
    from scipy.stats import t

    return float(t.ppf(0.5 + level / 2.0, df))


def interval(values: Sequence[float], level: float = 0.95) -> tuple[float, float, float]:
    """Mean and Student-t interval of per-seed values: ``(mean, low, high)``."""
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, mean, mean
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    half = t_quantile(n - 1, level) * sd / math.sqrt(n)
    return mean, mean - half, mean + half


def system_table(per_seed: Sequence[Sequence[Outcome]]) -> dict[str, object]:
    """Metrics of one system over seeds: ``{metric: mean, metric_ci: [low, high], …}``.

    ``turns_median`` is the median over all searches pooled; ``turns_median_ci`` the interval
    of the per-seed medians. Also ``seeds``, ``searches`` and ``per_seed`` (the summaries).
    """
    summaries = [seed_summary(outcomes) for outcomes in per_seed]
    table: dict[str, object] = {}
    for metric in METRICS:
        mean, low, high = interval([s[metric] for s in summaries])
        table[metric] = mean
        table[f"{metric}_ci"] = [low, high]
    table["turns_median"] = float(median(o.turns for outcomes in per_seed for o in outcomes))
    table["seeds"] = len(summaries)
    table["searches"] = sum(len(o) for o in per_seed)
    table["per_seed"] = summaries
    return table


def _cell(table: Mapping[str, object], metric: str, digits: int) -> str:
    value = float(table[metric])  # type: ignore[arg-type]
    low, high = table[f"{metric}_ci"]  # type: ignore[misc]
    return f"{value:.{digits}f} [{low:.{digits}f}, {high:.{digits}f}]"


def format_tables(systems: Mapping[str, Mapping[str, object]], *, english: bool = False) -> str:
    """Tables 1 and 2 as Markdown, with the paper's values beside systems I and II."""
    names = list(systems)
    head = "| | " + " | ".join(names) + " |"
    rule = "|---" * (len(names) + 1) + "|"

    def row(label: str, metric: str, digits: int, paper: bool = False) -> str:
        cells = [_cell(systems[n], metric, digits) for n in names]
        line = f"| {label} | " + " | ".join(cells) + " |"
        if paper:
            ref = [f"{PAPER[n][metric]:.2f}" if n in PAPER else "–" for n in names]
            line += f"\n| {'  paper' if english else '  論文'} | " + " | ".join(ref) + " |"
        return line

    t1 = "\n".join([
        "Table 1" if english else "表 1: 目的動作までの時間と満足度（95 % 信頼区間）",
        "", head, rule,
        row("time (s)" if english else "時間(秒)", "seconds_mean", 2, True),
        row("satisfaction (1-5)" if english else "満足度(5段階)", "satisfaction_mean", 2, True),
        row("turns, median" if english else "手数(中央値)", "turns_median", 1),
        row("turns, mean" if english else "手数(平均)", "turns_mean", 2),
        row("gave up (%)" if english else "打ち切り(%)", "gave_up_percent", 1),
    ])
    t2 = "\n".join([
        "Table 2" if english else "表 2: 比較結果（生成動作が目的動作に近いと判断された割合）",
        "", head, rule,
        row("found walk closer (%)" if english else "生成動作 [%]", "comparison_percent", 2, True),
    ])
    return t1 + "\n\n" + t2 + "\n"


def iter_outcomes(per_seed: Iterable[Sequence[Outcome]]) -> Iterable[Outcome]:
    """All outcomes of all seeds."""
    for outcomes in per_seed:
        yield from outcomes
