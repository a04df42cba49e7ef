"""The simulated-user study: decisions, tables, determinism, targets, the Session path, the CLI."""

from __future__ import annotations

import json

import numpy as np
import pytest

from actorsh.evaluate import comparison, tables, users
from actorsh.evaluate.percept import PROPERTIES
from actorsh.evaluate.run import run_study, shipped_inputs, systems_for
from actorsh.evaluate.study import run_search
from actorsh.evaluate.targets import make_targets


@pytest.fixture(scope="module")
def inputs():  # type: ignore[no-untyped-def]
    return shipped_inputs()


def _user(**kw: float) -> users.SimulatedUser:
    p = len(PROPERTIES)
    base = dict(name="t", weights=np.full(p, 1.0 / p), noise=0.0, accept=0.4, fine=0.8, medium=1.2, patience=0.1)
    base.update(kw)
    return users.SimulatedUser(**base)  # type: ignore[arg-type]


def test_phrase_thresholds() -> None:
    user = _user()
    assert users.phrase_for(user, 0.39, 1) is None
    assert users.phrase_for(user, 0.41, 1) == "fine"
    assert users.phrase_for(user, 0.41, 2) is None  # accept threshold grows: 0.4 × 1.1
    assert users.phrase_for(user, 0.80, 1) == "fine"
    assert users.phrase_for(user, 0.81, 1) == "medium"
    assert users.phrase_for(user, 1.21, 1) == "coarse"


def test_satisfaction_mapping() -> None:
    user = _user()
    assert [users.satisfaction(user, d) for d in (0.1, 0.4, 0.6, 0.9, 1.0)] == [5, 4, 3, 2, 1]
    assert users.satisfaction(user, 0.1, gave_up=True) == users.GIVE_UP_CAP


def test_perceived_distance_uses_weights_and_noise() -> None:
    p = len(PROPERTIES)
    w = np.zeros(p)
    w[0] = 1.0
    target, shown, scale = np.zeros(p), np.zeros(p), np.ones(p)
    shown[0], shown[1] = 2.0, 100.0  # the second property has no weight for this user
    assert users.true_distance(w, target, shown, scale) == pytest.approx(2.0)
    noisy = users.perceived_distance(_user(weights=w, noise=0.2), target, np.repeat(shown[None], 500, 0), scale,
                                     np.random.default_rng(0))
    assert noisy.std() > 0.1 and abs(np.median(noisy) - 2.0) < 0.1


def test_tables_of_a_hand_made_study() -> None:
    o = tables.Outcome
    seed1 = [o(1, 10.0, 5, 44, 44, False), o(3, 20.0, 3, 40, 44, False), o(15, 90.0, 2, 22, 44, True)]
    seed2 = [o(2, 12.0, 4, 43, 44, False)]
    s = tables.seed_summary(seed1)
    assert s["turns_median"] == 3 and s["turns_mean"] == pytest.approx(19 / 3)
    assert s["seconds_mean"] == pytest.approx(40.0) and s["satisfaction_mean"] == pytest.approx(10 / 3)
    assert s["comparison_percent"] == pytest.approx(100 * 106 / 132)
    assert s["gave_up_percent"] == pytest.approx(100 / 3)
    t = tables.system_table([seed1, seed2])
    assert t["turns_median"] == 2.5  # pooled over (1, 3, 15, 2)
    mean, low, high = tables.interval([1.0, 3.0])
    assert mean == 2.0 and high - mean == pytest.approx(12.7062 * 1.0, rel=1e-3)
    assert tables.interval([4.0]) == (4.0, 4.0, 4.0)
    assert "39.61" in tables.format_tables({"I": t})


def test_comparison_sampling(inputs) -> None:  # type: ignore[no-untyped-def]
    space = inputs.spaces[True]
    found = 17
    picks = comparison.comparison_walks(space.cluster18, space.cluster18[found], found, np.random.default_rng(1))
    assert found not in picks and len(set(picks)) == len(picks)
    counts = {c: sum(space.cluster18[i] == c for i in picks) for c in set(space.cluster18)}
    own = space.cluster18[found]
    sizes = {c: sum(1 for i in range(space.n_walks) if space.cluster18[i] == c and i != found) for c in counts}
    assert all(counts[c] == min(2, sizes[c]) for c in counts if c != own)
    assert counts[own] == min(10, sizes[own])
    assert len(picks) == 44 or any(sizes[c] < 2 for c in sizes) or sizes[own] < 10


def test_targets_are_fresh_protocol_walks(inputs) -> None:  # type: ignore[no-untyped-def]
    rows = make_targets(inputs.lexicon, 3, 4, np.random.SeedSequence([5]))
    corpus = {(tuple(sorted(w.params.items())), w.seed) for w in inputs.corpus.walks}
    corpus_params = inputs.corpus.param_matrix()
    for row in rows:
        for target in row:
            assert (tuple(sorted(target.params.items())), target.seed) not in corpus
            from actorsh.motion.params import PARAM_NAMES

            vector = np.array([target.params[n] for n in PARAM_NAMES])
            assert np.abs(corpus_params - vector).sum(axis=1).min() > 1e-6
            assert np.abs(inputs.bank.properties - target.properties).max(axis=1).min() > 1e-9


class _CountingSession:
    """A real Session whose every handled line is recorded."""

    def __init__(self, session):  # type: ignore[no-untyped-def]
        self.inner, self.lines = session, []

    def handle(self, text: str):  # type: ignore[no-untyped-def]
        self.lines.append(text)
        return self.inner.handle(text)

    def __getattr__(self, name: str):  # type: ignore[no-untyped-def]
        return getattr(self.inner, name)


def test_every_input_goes_through_session_handle(inputs) -> None:  # type: ignore[no-untyped-def]
    from actorsh.shell.search import make_policy
    from actorsh.shell.session import Session

    space = inputs.spaces[True]
    session = _CountingSession(Session(space, make_policy("paper", space, 3), inputs.lexicon, None))
    user = users.make_user("u", np.random.default_rng(2))
    target = make_targets(inputs.lexicon, 1, 1, np.random.SeedSequence([9]))[0][0]
    record = run_search(session, user, target, inputs.bank, inputs.lexicon, np.random.default_rng(4), max_turns=6)
    assert list(record.lines) == session.lines
    assert record.lines[-1].startswith("決定 ")
    assert session.inner.line == len(record.lines)
    assert 1 <= record.turns <= 6 and record.found is not None
    assert set(record.lines[1:-1]) <= {"全然違う", "ちょっと違う", "惜しい", "戻して", "1", "2", "3", "4"}


def test_same_seed_same_numbers(inputs) -> None:  # type: ignore[no-untyped-def]
    kw = dict(n_users=2, n_targets=2, n_seeds=2, base_seed=11, max_turns=8)
    a = run_study(inputs, systems_for(["belief"]), **kw).tables()
    b = run_study(inputs, systems_for(["belief"]), **kw).tables()
    assert json.dumps(a, sort_keys=True) == json.dumps(b, sort_keys=True)
    c = run_study(inputs, systems_for([]), **{**kw, "base_seed": 12}).tables()
    assert c["I"] != a["I"]


def test_synthesised_walks_are_valid(inputs) -> None:  # type: ignore[no-untyped-def]
    from actorsh.evaluate.run import make_policy
    from actorsh.motion.params import make_params

    space = inputs.spaces[True]
    policy = make_policy("synth", space, 0)
    step = policy.start("うきうき", "joy")
    for kind in ("fine", "medium", "coarse", "fine"):
        step = policy.feedback(kind)
        assert step.walk is not None
        if step.walk >= space.n_walks:
            params, seed = policy.synthesised_walk(step.walk)
            make_params(params)  # in range
            assert 0 <= policy.anchor(step.walk) < space.n_walks


def test_cli_json(capsys) -> None:  # type: ignore[no-untyped-def]
    from actorsh.cli import main

    assert main(["eval", "--json", "--users", "2", "--targets", "2", "--policy", "belief"]) == 0
    body = json.loads(capsys.readouterr().out)
    assert set(body["systems"]) == {"I", "II", "I+belief", "II+belief"}
    for system in body["systems"].values():
        for key in ("turns_median", "satisfaction_mean", "comparison_percent", "seconds_mean",
                    "turns_median_ci", "satisfaction_mean_ci", "comparison_percent_ci"):
            assert key in system
        assert 1 <= system["satisfaction_mean"] <= 5 and 0 <= system["comparison_percent"] <= 100


def test_cli_rejects_unknown_policy(capsys) -> None:  # type: ignore[no-untyped-def]
    from actorsh.cli import main

    assert main(["eval", "--policy", "nope", "--users", "1", "--targets", "1", "--seeds", "1"]) == 2


def test_belief_policy_in_the_shell(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    import io
    import sys

    from actorsh.cli import main

    old = sys.stdin
    sys.stdin = io.StringIO("うきうき\n全然違う\n惜しい\n決定 4\n")
    try:
        code = main(["--script", "-", "--json", "--policy", "belief", "--out", str(tmp_path), "--seed", "1"])
    finally:
        sys.stdin = old
    lines = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert code == 0 and len(lines) == 4
    assert lines[1]["motion"]["id"] != lines[0]["motion"]["id"] and lines[3]["satisfaction"] == 4
