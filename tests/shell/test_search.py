"""The paper's search policy on a synthetic tree: each move, exhaustion, degree, determinism."""

from __future__ import annotations

import random
from collections import Counter

import numpy as np
import pytest

from actorsh.model import build_model
from actorsh.shell.search import POLICIES, SearchSpace, make_policy, register_policy
from actorsh.shell.paper import PaperPolicy
from tests.model.test_model import synthetic


@pytest.fixture(scope="module")
def space() -> SearchSpace:
    feats, labels, ids = synthetic(240, seed=5)
    model = build_model(feats, labels, ids, weighted=True)
    rng = np.random.default_rng(1)
    words = tuple(f"{basic}-{int(rng.integers(0, 12))}" for basic in labels)
    intensities = tuple(float(round(rng.uniform(0.3, 1.5), 2)) for _ in labels)
    return SearchSpace(model, words, tuple(labels), intensities)


def a_word(space: SearchSpace, at_least: int = 3) -> str:
    return next(w for w, walks in sorted(space.by_word.items()) if len(walks) >= at_least)


def test_start_presents_a_walk_of_the_word_from_the_cluster_holding_most(space: SearchSpace) -> None:
    word = a_word(space)
    counts = Counter(space.cluster18[i] for i in space.by_word[word])
    most = max(counts.values())
    for seed in range(10):
        step = PaperPolicy(space, seed).start(word, space.basics[space.by_word[word][0]])
        assert step.level == "start" and space.words[step.walk] == word
        assert counts[space.cluster18[step.walk]] == most


def test_start_is_random_within_the_cluster_but_seeded(space: SearchSpace) -> None:
    word = max(space.by_word, key=lambda w: len(space.by_word[w]))
    basic = space.basics[space.by_word[word][0]]
    walks = [PaperPolicy(space, seed).start(word, basic).walk for seed in range(30)]
    assert walks == [PaperPolicy(space, seed).start(word, basic).walk for seed in range(30)]
    assert len(set(walks)) > 1


def test_a_word_known_only_as_a_basic_emotion(space: SearchSpace) -> None:
    step = PaperPolicy(space, 0).start("not-in-corpus", "fear")
    assert space.basics[step.walk] == "fear"
    assert step.messages  # says it falls back to the basic emotion
    step = PaperPolicy(space, 0).start(None, "sad")
    assert space.basics[step.walk] == "sad" and not step.messages
    counts = Counter(space.cluster18[i] for i in space.by_basic["sad"])
    assert counts[space.cluster18[step.walk]] == max(counts.values())


def test_nothing_to_present(space: SearchSpace) -> None:
    policy = PaperPolicy(space, 0)
    assert policy.start(None, "surprise").walk is None
    assert policy.current is None
    assert policy.feedback("coarse").walk is None


def test_coarse_moves_to_another_18_cluster_and_never_back(space: SearchSpace) -> None:
    policy = PaperPolicy(space, 3)
    step = policy.start(None, "joy")
    seen = [space.cluster18[step.walk]]
    for _ in range(space.model.n_clusters(18) - 1):
        step = policy.feedback("coarse")
        assert step.level == "18"
        if "clusters" in step.exhausted:
            break
        assert space.cluster18[step.walk] not in seen
        seen.append(space.cluster18[step.walk])
    assert len(seen) > 3


def test_coarse_prefers_the_word_then_the_basic(space: SearchSpace) -> None:
    word = next(w for w, walks in space.by_word.items() if len({space.cluster18[i] for i in walks}) >= 2)
    basic = space.basics[space.by_word[word][0]]
    policy = PaperPolicy(space, 0)
    first = policy.start(word, basic).walk
    step = policy.feedback("coarse")
    assert space.words[step.walk] == word and space.cluster18[step.walk] != space.cluster18[first]


def test_medium_prefers_a_sibling_72_cluster_inside_the_18_cluster(space: SearchSpace) -> None:
    for seed in range(20):
        policy = PaperPolicy(space, seed)
        first = policy.start(None, ("joy", "sad", "angry", "fear")[seed % 4]).walk
        home18, home72 = space.cluster18[first], space.cluster72[first]
        siblings = {space.cluster72[i] for i in range(space.n_walks) if space.cluster18[i] == home18} - {home72}
        step = policy.feedback("medium")
        assert step.level == "72" and space.cluster72[step.walk] != home72
        if siblings:
            assert space.cluster72[step.walk] in siblings and not step.exhausted
        else:
            assert "72" in step.exhausted and step.messages


def test_medium_exhausts_the_18_cluster_then_moves_outward(space: SearchSpace) -> None:
    policy = PaperPolicy(space, 1)
    first = policy.start(None, "angry").walk
    home18 = space.cluster18[first]
    siblings = {space.cluster72[i] for i in range(space.n_walks) if space.cluster18[i] == home18}
    steps = [policy.feedback("medium") for _ in range(len(siblings) + 1)]
    outward = next(s for s in steps if "72" in s.exhausted)
    assert space.cluster18[outward.walk] != home18


def test_fine_presents_a_leaf_order_neighbour_inside_the_72_cluster(space: SearchSpace) -> None:
    policy = PaperPolicy(space, 2)
    first = policy.start(None, "fear").walk
    members = [i for i in space.leaf_order if space.cluster72[i] == space.cluster72[first]]
    step = policy.feedback("fine")
    assert step.level == "leaf"
    if len(members) > 1:
        assert space.cluster72[step.walk] == space.cluster72[first]
        nearest = min(abs(space.rank[i] - space.rank[first]) for i in members if i != first)
        assert abs(space.rank[step.walk] - space.rank[first]) == nearest


def test_fine_exhausts_the_72_cluster_then_moves_outward(space: SearchSpace) -> None:
    policy = PaperPolicy(space, 2)
    first = policy.start(None, "fear").walk
    size = sum(1 for c in space.cluster72 if c == space.cluster72[first])
    steps = [policy.feedback("fine") for _ in range(size)]
    assert "leaf" in steps[-1].exhausted and steps[-1].messages
    assert space.cluster72[steps[-1].walk] != space.cluster72[first]


def test_no_walk_is_presented_twice_within_a_search(space: SearchSpace) -> None:
    rng = random.Random(0)
    policy = PaperPolicy(space, 9)
    shown = [policy.start(None, "joy").walk]
    while True:
        step = policy.feedback(rng.choice(("coarse", "medium", "fine")))
        if "walks" in step.exhausted:
            break
        assert step.walk not in shown
        shown.append(step.walk)
    assert len(shown) == space.n_walks  # every walk once, then "starting over"


def test_a_new_word_restarts_the_search(space: SearchSpace) -> None:
    policy = PaperPolicy(space, 4)
    first = policy.start(None, "sad").walk
    policy.feedback("coarse")
    assert policy.start(None, "joy").walk is not None
    assert policy.state.rejected == set() and policy.state.rejected18 == set()
    again = PaperPolicy(space, 4)
    again.start(None, "sad")
    assert again.current == first


def test_degree_prefers_more_intense_walks(space: SearchSpace) -> None:
    for seed in range(10):
        policy = PaperPolicy(space, seed)
        shown = policy.start(None, "joy").walk
        step = policy.adjust(1.4)
        assert step.level == "degree" and space.basics[step.walk] == "joy"
        pool = [i for i in space.by_basic["joy"] if i != shown]
        goal = space.intensities[shown] * 1.4
        if any(space.intensities[i] >= goal for i in pool):
            assert space.intensities[step.walk] >= goal
        else:
            assert space.intensities[step.walk] == max(space.intensities[i] for i in pool)
        weaker = policy.adjust(0.6)
        assert space.intensities[weaker.walk] <= max(space.intensities[step.walk] * 0.6,
                                                     min(space.intensities[i] for i in space.by_basic["joy"]))


def test_start_with_degree_prefers_the_upper_walks(space: SearchSpace) -> None:
    pool = space.by_basic["angry"]
    median = sorted(space.intensities[i] for i in pool)[len(pool) // 2]
    for seed in range(10):
        step = PaperPolicy(space, seed).start(None, "angry", intensity=1.3)
        assert space.intensities[step.walk] >= min(median * 1.3, max(space.intensities[i] for i in pool)) - 0.05


def test_snapshot_and_restore(space: SearchSpace) -> None:
    policy = PaperPolicy(space, 6)
    policy.start(None, "fear")
    saved = policy.snapshot()
    before = policy.current
    policy.feedback("coarse")
    policy.restore(saved)
    assert policy.current == before and policy.state.rejected == set()


def test_registry(space: SearchSpace) -> None:
    assert isinstance(make_policy("paper", space, 1), PaperPolicy)
    register_policy("test-only", PaperPolicy)
    try:
        assert make_policy("test-only", space, 1).current is None
    finally:
        POLICIES.pop("test-only")
    with pytest.raises(KeyError):
        make_policy("nope", space)


def test_unknown_feedback_is_a_programming_error(space: SearchSpace) -> None:
    with pytest.raises(ValueError):
        PaperPolicy(space, 0).feedback("sideways")
