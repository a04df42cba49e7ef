"""The collection protocol with virtual subjects (actorsh.corpus.subjects, actorsh.corpus.protocol)."""

from __future__ import annotations

from collections import Counter
from dataclasses import replace

import numpy as np
import pytest

from actorsh.corpus import subjects
from actorsh.corpus.protocol import (
    DROPPED,
    Collection,
    PhysicalCheck,
    Trial,
    choose_drops,
    physical_check,
    run_protocol,
)
from actorsh.corpus.habits import HABIT_AXES, HABIT_RESIDUAL
from actorsh.corpus.subjects import BIAS_STD, CONFUSION, HABIT_CENTRE, HABITS, choose_basic, choose_word, dial
from actorsh.motion import gait
from actorsh.motion.params import DEFAULTS, PARAM_NAMES, SPEC_BY_NAME
from actorsh.motion.quality import Quality
from actorsh.corpus.lexicon import BASIC_EMOTIONS

pytestmark = pytest.mark.slow  # the fast suite: README; CI runs these too (.ci/run)




# --- the virtual subjects ----------------------------------------------------------------


def test_subjects(collection: Collection, lexicon) -> None:  # type: ignore[no-untyped-def]
    subjects = collection.subjects
    assert [s.name for s in subjects] == [f"s{i}" for i in range(1, 9)]
    owners = Counter(w for s in subjects for words in s.vocabulary.values() for w in words)
    assert set(owners) == {w.headword for w in lexicon.words}
    assert min(owners.values()) >= 2, "every word belongs to at least two vocabularies"
    for subject in subjects:
        size = sum(len(words) for words in subject.vocabulary.values())
        assert 40 <= size < 200, "a subset, not everything"
        for basic, words in subject.vocabulary.items():
            assert words and all(lexicon.word(w).basic == basic for w in words)
        others = [i for i, name in enumerate(PARAM_NAMES) if name not in HABITS]
        assert np.abs(subject.bias[others]).max() < 5 * BIAS_STD
        assert sorted(subject.order) == sorted(s.id for s in lexicon.situations)
        weights = np.array(sorted(subject.weights.values(), reverse=True))
        assert weights[:5].sum() > 5 * np.median(weights), "a few favourites"


def test_habitual_styles_follow_the_fitted_population(lexicon) -> None:  # type: ignore[no-untyped-def]
    draws = np.random.SeedSequence(5).spawn(60)
    bias = np.array([s.bias for seq in draws for s in subjects.make_subjects(lexicon, seq)])  # 480 people
    # one trial of each: the habit plus the manner imagined in it is a draw of the whole population
    bias = bias + subjects.imagined_styles(np.random.default_rng(6), len(bias))
    columns = [PARAM_NAMES.index(name) for name in HABITS]
    spans = np.array([SPEC_BY_NAME[name].high - SPEC_BY_NAME[name].low for name in HABITS])
    values = bias[:, columns] * spans
    axes = np.array([[sd * direction.get(name, 0.0) for name in HABITS] for sd, direction in HABIT_AXES]) * spans
    expected_cov = axes.T @ axes + np.diag([HABIT_RESIDUAL[name] ** 2 for name in HABITS])
    expected_sd = np.sqrt(np.diag(expected_cov))
    for k, name in enumerate(HABITS):
        centre = HABIT_CENTRE.get(name, 0.0)
        assert abs(values[:, k].mean() - centre) < 4 * expected_sd[k] / np.sqrt(len(values)), name
        assert 0.85 * expected_sd[k] < values[:, k].std() < 1.15 * expected_sd[k], name
    # Styles, not independent knobs: the strongest correlation of the population is reproduced.
    expected_corr = expected_cov / np.outer(expected_sd, expected_sd)
    np.fill_diagonal(expected_corr, 0.0)
    i, j = np.unravel_index(np.argmax(np.abs(expected_corr)), expected_corr.shape)
    assert abs(expected_corr[i, j]) > 0.3
    measured = np.corrcoef(values[:, i], values[:, j])[0, 1]
    assert abs(measured - expected_corr[i, j]) < 0.15, (HABITS[i], HABITS[j])


def test_half_of_a_style_is_the_person_and_half_the_trial(lexicon) -> None:  # type: ignore[no-untyped-def]
    people = np.array([s.bias for seq in np.random.SeedSequence(7).spawn(40) for s in subjects.make_subjects(lexicon, seq)])
    trials = np.concatenate([subjects.imagined_styles(np.random.default_rng(seed), 60) for seed in range(8)])
    columns = [PARAM_NAMES.index(name) for name in HABITS]
    residual = np.array([HABIT_RESIDUAL[name] for name in HABITS]) / np.array(
        [SPEC_BY_NAME[name].high - SPEC_BY_NAME[name].low for name in HABITS])
    between = people[:, columns].var(axis=0).sum() - (residual ** 2).sum()
    within = trials[:, columns].var(axis=0).sum()
    share = within / (within + between)
    assert abs(share - subjects.TRIAL_STYLE_SHARE) < 0.08, share
    assert np.all(trials[:, [i for i in range(len(PARAM_NAMES)) if i not in columns]] == 0.0)


def test_imagined_styles_spread_over_a_subjects_trials() -> None:
    styles = subjects.imagined_styles(np.random.default_rng(3), 60)
    assert styles.shape == (60, len(PARAM_NAMES))
    # a Latin hypercube: each subject's trials fill every slice of every axis once, so the
    # mean style of their 60 walks is near none (independent draws wander ~1/sqrt(60))
    axes = np.array([[sd * direction.get(name, 0.0) for name in HABITS] for sd, direction in HABIT_AXES])
    columns = [PARAM_NAMES.index(name) for name in HABITS]
    scores = np.linalg.lstsq(axes.T, styles[:, columns].T, rcond=None)[0].T / np.sqrt(subjects.TRIAL_STYLE_SHARE)
    assert np.abs(scores.mean(axis=0)).max() < 0.05
    assert np.allclose(scores.std(axis=0), 1.0, atol=0.15)


def test_dial_adds_the_imagined_style(collection: Collection, lexicon) -> None:  # type: ignore[no-untyped-def]
    subject = replace(collection.subjects[0], misdial_rate=0.0, noise=0.0)
    target = lexicon.word("うきうき").params(0.6)
    style = subjects.imagined_styles(np.random.default_rng(2), 1)[0]
    params, _ = dial(subject, target, np.random.default_rng(1), style)
    assert params == subjects.from_unit(subjects.to_unit(target) + subject.bias + style)
    assert params != dial(subject, target, np.random.default_rng(1))[0]


def test_habit_axes_are_unit_directions_over_habit_parameters() -> None:
    assert HABIT_AXES, "the population has axes"
    for sd, direction in HABIT_AXES:
        assert sd > 0
        assert set(direction) <= set(HABITS)
        assert np.linalg.norm(list(direction.values())) == pytest.approx(1.0, abs=1e-3)


def test_confusion_rows_are_distributions_mostly_on_the_diagonal() -> None:
    for intended, row in CONFUSION.items():
        assert set(row) == set(BASIC_EMOTIONS)
        assert sum(row.values()) == pytest.approx(1.0)
        assert row[intended] >= 0.8
    rng = np.random.default_rng(5)
    picks = Counter(choose_basic("sad", rng) for _ in range(4000))
    for basic in BASIC_EMOTIONS:
        assert picks[basic] / 4000 == pytest.approx(CONFUSION["sad"][basic], abs=0.02)


def test_trials(collection: Collection) -> None:
    trials = collection.trials
    assert len(trials) == 480
    assert Counter(t.subject for t in trials) == {f"s{i}": 60 for i in range(1, 9)}
    agreement = np.mean([t.basic == t.intended for t in trials])
    assert 0.8 < agreement < 0.95
    for trial in trials:
        for name in PARAM_NAMES:
            spec = SPEC_BY_NAME[name]
            assert spec.low <= trial.params[name] <= spec.high
            assert trial.params[name] == round(trial.params[name], 4)
    misdials = Counter(t.misdial for t in trials if t.misdial)
    assert set(misdials) == {"reversed", "slip"} and 15 <= sum(misdials.values()) <= 45


def test_exactly_30_dropped_with_reasons(collection: Collection) -> None:
    assert len(collection.dropped) == DROPPED
    assert set(collection.dropped.values()) <= {"physical", "inconsistent"}
    for index, reason in collection.dropped.items():
        if reason == "physical":
            assert not collection.trials[index].check.ok
    assert all(t.index in collection.dropped for t in collection.trials if not t.check.ok)
    # the inconsistent drops are the highest scores among the non-protected walks
    dropped_scores = [collection.scores[i] for i, r in collection.dropped.items() if r == "inconsistent"]
    kept_scores = [collection.scores[t.index] for t in collection.trials if t.index not in collection.dropped]
    assert np.median(dropped_scores) > np.percentile(kept_scores, 95)


def test_drop_rule_catches_most_misdials(collection: Collection) -> None:
    misdials = {t.index for t in collection.trials if t.misdial}
    caught = len(misdials & set(collection.dropped))
    assert caught >= 0.5 * len(misdials)
    assert caught >= 0.5 * DROPPED, "most drops are real failures"


def test_drop_rule_keeps_every_word(collection: Collection) -> None:
    kept = {t.word for t in collection.trials if t.index not in collection.dropped}
    assert len(kept) == 220


def _fake_trial(index: int, word: str, ok: bool = True) -> Trial:
    quality = Quality(0.0 if ok else 0.5, 0.0, 0.0, "Hips.X")
    return Trial(index, "s1", "s01", "joy", "joy", word, 0.5, 0, dict(DEFAULTS), None, PhysicalCheck(quality, 5.0))


def test_choose_drops_physical_first_then_scores_protecting_words() -> None:
    trials = [_fake_trial(0, "a", ok=False), _fake_trial(1, "a"), _fake_trial(2, "b"),
              _fake_trial(3, "b"), _fake_trial(4, "c"), _fake_trial(5, "c")]
    scores = np.array([np.nan, 9.0, 8.0, 1.0, 7.0, 2.0])
    dropped = choose_drops(trials, scores, n_drop=3)
    # trial 1 has the top score but is word a's last walk after the physical drop
    assert dropped == {0: "physical", 2: "inconsistent", 4: "inconsistent"}
    many_failures = [_fake_trial(i, "w", ok=False) for i in range(4)] + [_fake_trial(4, "w")]
    assert set(choose_drops(many_failures, np.zeros(5), n_drop=2)) == {0, 1, 2, 3}


def test_choose_word_covers_new_words_first(collection: Collection) -> None:
    subject = collection.subjects[0]
    words = subject.vocabulary["joy"]
    rng = np.random.default_rng(0)
    covered = {w: 1 for w in words[1:]}
    assert {choose_word(subject, "joy", covered, rng) for _ in range(20)} == {words[0]}
    everything = {w: 1 for w in words}
    picks = Counter(choose_word(subject, "joy", everything, rng) for _ in range(2000))
    favourite = max(words, key=lambda w: subject.weights[w])
    assert picks.most_common(1)[0][0] == favourite


def test_dial_adds_bias_and_noise_and_misdials(collection: Collection, lexicon) -> None:  # type: ignore[no-untyped-def]
    subject = replace(collection.subjects[0], misdial_rate=0.0, noise=0.0)
    target = lexicon.word("とぼとぼ").params(0.8)
    params, misdial = dial(subject, target, np.random.default_rng(1))
    assert misdial is None
    expected = subjects.from_unit(subjects.to_unit(target) + subject.bias)
    assert params == expected
    always = replace(subject, misdial_rate=1.0)
    kinds = {dial(always, target, np.random.default_rng(seed))[1] for seed in range(20)}
    assert kinds == {"reversed", "slip"}
    reversed_params = next(p for p, k in (dial(always, target, np.random.default_rng(s)) for s in range(20))
                           if k == "reversed")
    assert reversed_params["speed"] > DEFAULTS["speed"] > target["speed"], "speed turned the wrong way"


def test_physical_check() -> None:
    neutral = physical_check(gait.generate({}, cycles=2, fps=30))
    assert neutral.ok and neutral.hand_clearance_cm > 5
    clipping = physical_check(gait.generate(
        {"arm_out": 2, "shoulder_raise": -10, "step_width": 25, "arm_swing": 1.0, "elbow_flexion": 10},
        cycles=2, fps=30))
    assert clipping.reasons == ("self_intersection",)
    skating = PhysicalCheck(Quality(0.05, 1.0, 2.0, "LeftLeg.X"), 1.0)
    assert skating.reasons == ("skating", "penetration", "joint_limit")


def test_other_seeds_also_give_450_walks_and_220_words() -> None:
    corpus = run_protocol(7).corpus
    assert len(corpus) == 450 and len({w.word for w in corpus.walks}) == 220
