"""Threshold-free measures and the bootstrap, on hand-made numbers."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from actorsh.evaluate import bootstrap, measures


def test_best_so_far_carries_the_last_value_and_falls_back() -> None:
    assert measures.best_so_far([0.9, 0.5, 0.7], 5, 1.0).tolist() == [0.9, 0.5, 0.5, 0.5, 0.5]
    assert measures.best_so_far([], 3, 1.2).tolist() == [1.2, 1.2, 1.2]
    assert measures.anytime_area(np.array([[1.0, 0.5], [0.4, 0.4]])).tolist() == [0.75, 0.4]


def test_turns_to_criterion() -> None:
    assert measures.turns_to_criterion([0.9, 0.54, 0.3], 0.5) == (2, True)  # 0.54 ≤ 1.1 × 0.5
    assert measures.turns_to_criterion([0.9, 0.8], 0.5) == (2, False)
    assert measures.turns_to_criterion([], 0.5) == (0, False)


def test_kaplan_meier_by_hand() -> None:
    # reached at 1; censored at 2; reached at 2; reached at 3
    times, events = np.array([1, 2, 2, 3]), np.array([True, False, True, True])
    s = measures.kaplan_meier(times, events, 4)[0]
    # k=1: 4 at risk, 1 event → 3/4; k=2: 3 at risk, 1 event → 3/4·2/3 = 1/2; k=3: 1 at risk, 1 event → 0
    assert s.tolist() == pytest.approx([1.0, 0.75, 0.5, 0.0, 0.0])
    assert measures.restricted_mean(s[None])[0] == pytest.approx(1 + 0.75 + 0.5 + 0.0)
    assert measures.km_median(s[None])[0] == 2
    never = measures.kaplan_meier(np.array([3, 3]), np.array([False, False]), 3)
    assert np.isnan(measures.km_median(never)[0]) and measures.restricted_mean(never)[0] == 3.0


def test_weighted_kaplan_meier_equals_repeating_searches() -> None:
    times, events = np.array([1, 2, 3]), np.array([True, False, True])
    weighted = measures.kaplan_meier(times, events, 3, np.array([[2.0, 1.0, 3.0]]))
    repeated = measures.kaplan_meier(np.repeat(times, [2, 1, 3]), np.repeat(events, [2, 1, 3]), 3)
    assert np.allclose(weighted, repeated)


def test_gap_share() -> None:
    paper, oracle = np.array([1.0, 0.8]), np.array([0.4, 0.4])
    assert measures.gap_share(paper, paper, oracle)[0] == 0.0
    assert measures.gap_share(paper, oracle, oracle)[0] == 1.0
    assert measures.gap_share(paper, np.array([0.7, 0.6]), oracle)[0] == pytest.approx(0.5)
    assert np.isnan(measures.gap_share(oracle, oracle, oracle)[0])


def test_nested_weights_resample_people_then_their_searches() -> None:
    people = [0, 0, 0, 1, 1, 1, 2, 2, 2]
    w = bootstrap.nested_weights(people, replicates=400, seed=1)
    assert w.shape == (400, 9) and np.all(w.sum(axis=1) == 9)  # equal groups: always 9 picks
    per_person = np.stack([w[:, i * 3:(i + 1) * 3].sum(axis=1) for i in range(3)], axis=1)
    assert set(np.unique(per_person)) <= {0.0, 3.0, 6.0, 9.0}  # a person is drawn whole (0–3 times)
    assert np.allclose(w.mean(axis=0), 1.0, atol=0.15)
    assert np.array_equal(w, bootstrap.nested_weights(people, replicates=400, seed=1))


@settings(max_examples=40, deadline=None)
@given(st.lists(st.booleans(), min_size=1, max_size=30))
def test_a_percentage_interval_stays_in_0_100(flags: list[bool]) -> None:
    """Issue 18: 打ち切り(%) 0.4 [-0.6, 1.3] — bootstrap percentages never leave [0, 100]."""
    values = 100.0 * np.array(flags, dtype=float)
    w = bootstrap.nested_weights(list(range(len(flags))), replicates=200, seed=3)
    low, high = bootstrap.percentile_interval(measures.weighted_mean(values, w))
    assert 0.0 <= low <= high <= 100.0


def test_the_rare_give_up_of_issue_18_has_a_sane_interval() -> None:
    values = np.zeros(280)
    values[7] = 100.0  # one give-up in 280 searches
    people = [i // 8 for i in range(280)]
    low, high = bootstrap.percentile_interval(measures.weighted_mean(values, bootstrap.nested_weights(people)))
    assert low == 0.0 and 0.0 < high < 2.0


def test_weighted_median() -> None:
    values = np.array([1.0, 2.0, 3.0, 10.0])
    assert bootstrap.weighted_median(values, np.ones((1, 4)))[0] == 2.5
    assert bootstrap.weighted_median(values, np.array([[0.0, 0.0, 1.0, 2.0]]))[0] == 10.0
