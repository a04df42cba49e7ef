"""The ``steer`` policies: a belief over parameter space; synthesised and corpus walks; refine."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from actorsh.motion.params import make_params
from actorsh.shell.search import make_policy


@pytest.fixture(scope="module")
def spaces() -> dict[bool, Any]:
    from actorsh.model import default_model
    from actorsh.model.source import shipped_corpus
    from actorsh.shell.search import SearchSpace

    corpus = shipped_corpus()
    return {w: SearchSpace.from_corpus(default_model(w), corpus) for w in (False, True)}


@pytest.mark.parametrize("name", ["steer", "steer-corpus"])
def test_answers_move_the_walk_and_every_walk_is_valid(spaces: dict[bool, Any], name: str) -> None:
    space = spaces[True]
    policy = make_policy(name, space, 1)
    seen = [policy.start("とぼとぼ", "sad").walk]
    for kind in ("coarse", "medium", "fine", "refine", "fine"):
        step = policy.feedback(kind)
        assert step.walk is not None and step.level in ("18", "72", "leaf")
        seen.append(step.walk)
    assert len(set(seen)) == len(seen)  # never the same walk twice in a search
    for walk in seen:
        if walk >= space.n_walks:
            params, seed = policy.synthesised_walk(walk)
            make_params(params)
            assert isinstance(seed, int) and 0 <= policy.anchor(walk) < space.n_walks
            info = policy.describe(walk)
            assert info["synthesised"] and info["basic"] == "sad" and info["id"].startswith("s")
        else:
            assert policy.anchor(walk) == walk
    assert policy.adjust(1.5).walk is not None


def test_undo_restores_the_belief(spaces: dict[bool, Any]) -> None:
    policy = make_policy("steer", spaces[False], 2)
    policy.start("うきうき", "joy")
    policy.feedback("medium")
    state, before = policy.snapshot(), policy.current
    after = [policy.feedback("coarse").walk, policy.feedback("fine").walk]
    policy.restore(state)
    assert policy.current == before
    again = [policy.feedback("coarse").walk, policy.feedback("fine").walk]
    # the same answers from the same belief choose walks alike (synthesised ones get new indices)
    assert (after[0] < spaces[False].n_walks) == (again[0] < spaces[False].n_walks)


def test_refine_is_a_close_answer(spaces: dict[bool, Any]) -> None:
    from actorsh.shell.policies.geometry import answer_loglik

    edges = (0.4, 0.7, 1.1)
    d = np.array([0.2, 0.5, 0.9, 1.5])
    refine = answer_loglik("refine", d, edges)
    assert np.all(np.diff(refine) < 0)  # the closer, the likelier
    assert refine[0] > answer_loglik("medium", d, edges)[0] and refine[-1] < answer_loglik("coarse", d, edges)[-1]


def test_accepting_teaches_the_style(spaces: dict[bool, Any]) -> None:
    policy = make_policy("steer", spaces[True], 2)
    policy.start("うきうき", "joy")
    policy.feedback("fine")
    before = policy.style
    policy.accepted()
    policy.accepted()  # once per search
    assert policy.style.searches == before.searches + 1 and np.all(policy.style.var < before.var)


def test_the_corpus_prior_reads_no_prototype(spaces: dict[bool, Any], monkeypatch: pytest.MonkeyPatch) -> None:
    from actorsh.corpus import lexicon as lexicon_module
    from actorsh.shell.policies import steer

    steer._KNOWLEDGE.clear()

    def refuse(self: Any, intensity: float = 1.0) -> dict[str, float]:
        raise AssertionError("a lexicon prototype was read")

    monkeypatch.setattr(lexicon_module.Word, "params", refuse)
    policy = make_policy("steer-corpus", spaces[True], 3)
    policy.start("とぼとぼ", "sad")
    policy.feedback("coarse")
    policy.start(None, "fear")
    with pytest.raises(AssertionError):
        make_policy("steer", spaces[False], 3)
    steer._KNOWLEDGE.clear()


def test_an_imported_library_is_refused(spaces: dict[bool, Any]) -> None:
    from tests.model.test_model import synthetic

    from actorsh.model import build_model
    from actorsh.shell.search import SearchSpace

    feats, labels, ids = synthetic(40, seed=5)
    model = build_model(feats, labels, ids)
    space = SearchSpace(model, tuple(labels), tuple(labels), (1.0,) * len(ids))
    with pytest.raises(ValueError):
        make_policy("steer", space, 0)
