"""Every number of a study, with 95 % intervals over people and targets.

Per cell (kind of person × kind of target) and system: Table 1 (time, satisfaction, turns,
give-ups), Table 2 (comparisons won), the threshold-free measures of
:mod:`actorsh.evaluate.measures` and how many lines were understood. Per policy other than
the paper's: paired differences from the paper's policy on the same tree, the gap share and
the ratio of restricted mean turns to criterion, and whether issue 17's criteria hold
(:func:`criteria`). Intervals: :mod:`actorsh.evaluate.bootstrap` (one set of weights per
cell, shared by its systems, so differences are paired).
"""

from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from actorsh.evaluate import bootstrap, measures
from actorsh.evaluate.run import Outcome, StudyResult, System, baseline

GAP_GOAL = 0.5
"""A policy should close at least half of the paper-to-oracle gap …"""
TURNS_GOAL = 0.7
"""… need at most 70 % of the paper's restricted mean turns to criterion …"""
CRITERIA_TARGETS: tuple[str, ...] = ("changed", "mocap")
"""… on the targets the corpus was not made from, for every kind of person."""


def _stat(replicates: np.ndarray, point: float) -> dict[str, Any]:
    low, high = bootstrap.percentile_interval(replicates)
    return {"value": _clean(point), "ci": [_clean(low), _clean(high)]}


def _clean(value: float) -> float | None:
    return None if value is None or not np.isfinite(value) else round(float(value), 6)


class CellData:
    """Arrays of one cell's searches for one system, in the cell's search order."""

    def __init__(self, outcomes: Sequence[Outcome], horizon: int) -> None:
        self.n = len(outcomes)
        self.seconds = np.array([o.seconds for o in outcomes])
        self.satisfaction = np.array([o.satisfaction for o in outcomes], dtype=float)
        self.turns = np.array([o.turns for o in outcomes], dtype=float)
        self.gave_up = np.array([o.gave_up for o in outcomes], dtype=float)
        self.recognised = np.array([o.recognised for o in outcomes], dtype=float)
        self.wins = np.array([o.wins for o in outcomes])
        self.comparisons = np.array([o.comparisons for o in outcomes], dtype=float)
        self.d_star = np.array([o.d_star for o in outcomes])
        self.curves = np.array([measures.best_so_far(o.true, horizon, o.fallback) for o in outcomes]).reshape(self.n, horizon)
        self.area = measures.anytime_area(self.curves)
        reach = [measures.turns_to_criterion(o.true, o.d_star) for o in outcomes]
        self.reach_turn = np.array([r[0] for r in reach], dtype=int)
        self.reached = np.array([r[1] for r in reach], dtype=bool)
        self.lines = np.array([len(o.lines) for o in outcomes], dtype=float)
        self.understood = np.array([sum(ok for _, ok, _ in o.lines) for o in outcomes], dtype=float)
        self.horizon = horizon


def system_stats(data: CellData, weights: np.ndarray) -> dict[str, Any]:
    """Table 1, Table 2 and the measures of one system in one cell."""
    ones = np.ones((1, data.n))
    wm = measures.weighted_mean

    def both(values: np.ndarray) -> dict[str, Any]:
        return _stat(wm(values, weights), float(wm(values, ones)[0]))

    def pct(values: np.ndarray) -> dict[str, Any]:
        return _stat(100.0 * wm(values, weights), 100.0 * float(wm(values, ones)[0]))

    def ratio(num: np.ndarray, den: np.ndarray, scale: float = 100.0) -> dict[str, Any]:
        with np.errstate(divide="ignore", invalid="ignore"):
            reps = scale * (weights @ num) / (weights @ den)
            point = scale * float(num.sum() / den.sum()) if den.sum() else float("nan")
        return _stat(reps, point)

    survival = measures.kaplan_meier(data.reach_turn, data.reached, data.horizon, weights)
    survival_point = measures.kaplan_meier(data.reach_turn, data.reached, data.horizon)
    return {
        "searches": data.n,
        "seconds_mean": both(data.seconds),
        "satisfaction_mean": both(data.satisfaction),
        "turns_mean": both(data.turns),
        "turns_median": _stat(bootstrap.weighted_median(data.turns, weights),
                              float(bootstrap.weighted_median(data.turns, ones)[0])),
        "gave_up_percent": pct(data.gave_up),
        "recognised_percent": pct(data.recognised),
        "understood_percent": ratio(data.understood, data.lines),
        "comparison_percent": ratio(data.wins, data.comparisons),
        "area": both(data.area),
        "d_star": both(data.d_star),
        "criterion_rmst": _stat(measures.restricted_mean(survival), float(measures.restricted_mean(survival_point)[0])),
        "criterion_median": _stat(measures.km_median(survival), float(measures.km_median(survival_point)[0])),
        "criterion_reached_percent": _stat(100.0 * (1.0 - survival[:, -1]), 100.0 * (1.0 - survival_point[0, -1])),
        "curve": [_clean(v) for v in data.curves.mean(axis=0)],
        "curve_ci": [[_clean(a), _clean(b)] for a, b in
                     (bootstrap.percentile_interval(col) for col in (weights @ data.curves / weights.sum(axis=1)[:, None]).T)],
        "oracle": _clean(float(data.d_star.mean())),
        "survival": [_clean(v) for v in survival_point[0]],
    }


def paired_stats(policy: CellData, paper: CellData, weights: np.ndarray) -> dict[str, Any]:
    """Differences of a policy from the paper's policy on the same searches."""
    ones = np.ones((1, policy.n))
    wm = measures.weighted_mean

    def diff(a: np.ndarray, b: np.ndarray) -> dict[str, Any]:
        return _stat(wm(a - b, weights), float(wm(a - b, ones)[0]))

    def cmp(data: CellData, w: np.ndarray) -> np.ndarray:
        with np.errstate(divide="ignore", invalid="ignore"):
            return 100.0 * (w @ data.wins) / (w @ data.comparisons)

    gap = measures.gap_share(paper.area, policy.area, policy.d_star, weights)
    gap_point = float(measures.gap_share(paper.area, policy.area, policy.d_star)[0])
    rmst = lambda d, w: measures.restricted_mean(measures.kaplan_meier(d.reach_turn, d.reached, d.horizon, w))  # noqa: E731
    return {
        "seconds": diff(policy.seconds, paper.seconds),
        "satisfaction": diff(policy.satisfaction, paper.satisfaction),
        "turns": diff(policy.turns, paper.turns),
        "comparison_points": _stat(cmp(policy, weights) - cmp(paper, weights), float(cmp(policy, ones)[0] - cmp(paper, ones)[0])),
        "area": diff(policy.area, paper.area),
        "gap_share": _stat(gap, gap_point),
        "criterion_rmst_ratio": _stat(rmst(policy, weights) / rmst(paper, weights),
                                      float(rmst(policy, ones)[0] / rmst(paper, ones)[0])),
    }


def summarise(result: StudyResult, replicates: int = bootstrap.REPLICATES) -> dict[str, Any]:
    """Every cell's numbers (module docstring), JSON-ready."""
    design = result.design
    cells: dict[str, Any] = {}
    for pk, tk in design.cells:
        first = result.outcomes[(result.systems[0].name, pk, tk)]
        weights = bootstrap.nested_weights([o.person for o in first], replicates)
        data = {s.name: CellData(result.outcomes[(s.name, pk, tk)], design.max_turns) for s in result.systems}
        body: dict[str, Any] = {s.name: system_stats(data[s.name], weights) for s in result.systems}
        for system in result.systems:
            if system.policy != "paper":
                body[system.name]["vs_paper"] = paired_stats(data[system.name], data[baseline(system)], weights)
        cells[f"{pk}/{tk}"] = body
    return {"cells": cells, "criteria": criteria(cells, result.systems, design.target_kinds),
            "understood": understood_by_kind(result), "coverage": coverage(result)}


def coverage(result: StudyResult) -> dict[str, dict[str, float]]:
    """How well the corpus covers each kind of target: the distance ``d*`` of the nearest corpus
    walk (each person's own weights), median and 10–90 % over people and targets."""
    design, first = result.design, result.systems[0].name
    out = {}
    for tk in design.target_kinds:
        d = np.array([o.d_star for o in result.outcomes[(first, design.people_kinds[0], tk)]])
        low, mid, high = np.percentile(d, [10, 50, 90])
        out[tk] = {"searches": int(d.size), "median": round(float(mid), 4), "p10": round(float(low), 4),
                   "p90": round(float(high), 4)}
    return out


def criteria(cells: dict[str, Any], systems: Sequence[System], target_kinds: Sequence[str]) -> dict[str, Any]:
    """Issue 17's criteria per policy system, target kind (changed, mocap) and kind of person.

    A cell passes when the gap share ≥ :data:`GAP_GOAL`, the turns ratio ≤ :data:`TURNS_GOAL`
    and the Table 2 difference > 0 (each on its point estimate); ``sure`` additionally asks
    the same of the interval's worse end.
    """
    out: dict[str, Any] = {}
    for system in systems:
        if system.policy == "paper":
            continue
        rows = {}
        for key, body in cells.items():
            pk, tk = key.split("/")
            if tk not in CRITERIA_TARGETS or tk not in target_kinds:
                continue
            vs = body[system.name]["vs_paper"]
            gap, turns, points = vs["gap_share"], vs["criterion_rmst_ratio"], vs["comparison_points"]
            point = _ok(gap["value"], GAP_GOAL, ">=") and _ok(turns["value"], TURNS_GOAL, "<=") and _ok(points["value"], 0.0, ">")
            sure = _ok(gap["ci"][0], GAP_GOAL, ">=") and _ok(turns["ci"][1], TURNS_GOAL, "<=") and _ok(points["ci"][0], 0.0, ">")
            rows[key] = {"gap_share": gap, "turns_ratio": turns, "comparison_points": points, "pass": point, "sure": sure}
        out[system.name] = {"cells": rows, "pass": bool(rows) and all(r["pass"] for r in rows.values()),
                            "sure": bool(rows) and all(r["sure"] for r in rows.values())}
    return out


def _ok(value: float | None, goal: float, op: str) -> bool:
    if value is None:
        return False
    return value >= goal if op == ">=" else value <= goal if op == "<=" else value > goal


def understood_by_kind(result: StudyResult) -> dict[str, dict[str, float]]:
    """The people's own lines (habits, table lines; not the fallbacks) by what they meant:
    how many were typed and the share the shell understood so (all systems and cells pooled)."""
    counts: dict[str, list[int]] = {}
    for outcomes in result.outcomes.values():
        for outcome in outcomes:
            for meant, ok, own in outcome.lines:
                if own:
                    row = counts.setdefault(meant, [0, 0])
                    row[0] += 1
                    row[1] += int(ok)
    return {k: {"lines": n, "understood_percent": round(100.0 * ok / n, 2)} for k, (n, ok) in sorted(counts.items())}
