"""Targets: fresh protocol trials, a changed protocol, real motion capture."""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from actorsh.corpus.subjects import to_unit
from actorsh.evaluate import changed
from actorsh.evaluate.changed import make_changed_targets
from actorsh.evaluate.mocap import MocapSource, assign_clips, mocap_targets, open_library
from actorsh.evaluate.targets import make_targets
from actorsh.motion.params import PARAM_NAMES
from tests.support import BANDAI_SAMPLES


def _not_corpus(inputs: Any, target: Any) -> None:
    corpus = inputs.corpus.param_matrix()
    vector = np.array([target.params[n] for n in PARAM_NAMES])
    assert np.abs(corpus - vector).sum(axis=1).min() > 1e-6
    assert np.abs(inputs.bank.properties - target.properties).max(axis=1).min() > 1e-9


def test_fresh_targets_are_new_protocol_walks(inputs: Any) -> None:
    rows = make_targets(inputs.lexicon, 3, 4, np.random.SeedSequence([5]))
    assert [len(r) for r in rows] == [4, 4, 4]
    for row in rows:
        for target in row:
            assert target.kind == "fresh" and target.word in inputs.word_looks and target.basic
            _not_corpus(inputs, target)
    again = make_targets(inputs.lexicon, 3, 4, np.random.SeedSequence([5]))
    assert [t.id for r in again for t in r] == [t.id for r in rows for t in r]
    assert np.array_equal(again[2][3].properties, rows[2][3].properties)


def test_changed_protocol_is_not_the_corpus_recipe(inputs: Any) -> None:
    """Same trials (situation, word), other walks: not the word's prototype + small noise."""
    fresh = make_targets(inputs.lexicon, 2, 5, np.random.SeedSequence([8]))
    other = make_changed_targets(inputs.lexicon, 2, 5, np.random.SeedSequence([8]))
    for row in other:
        for target in row:
            assert target.kind == "changed" and target.id.startswith("changed:")
            _not_corpus(inputs, target)
    gaps = []
    for row in other:
        for target in row:
            word = inputs.lexicon.word(target.word)
            line = [to_unit(word.params(k)) for k in np.linspace(0.0, 1.5, 31)]
            gaps.append(min(np.abs(to_unit(target.params) - u).max() for u in line))
    # a protocol walk stays within its dial noise and style of the word's line; these do not
    assert np.median(gaps) > 0.1
    assert {t.word for r in fresh for t in r} != set() and len(other[0]) == 5


def test_changed_units_saturate_and_stay_in_range(inputs: Any) -> None:
    rng = np.random.default_rng(3)
    bias = np.zeros(len(PARAM_NAMES))
    for word in ("うきうき", "とぼとぼ", "激怒", "びくびく"):
        units = changed.changed_units(inputs.lexicon, word, 1.5, bias, 0.0, (0.6, 1.35), rng)
        assert np.all((units >= 0.0) & (units <= 1.0))
        neutral = to_unit(inputs.lexicon.word(word).params(0.0))
        assert np.abs(units - neutral).max() <= changed.SATURATION + 1e-9


def test_assign_clips_uses_every_clip_before_repeating(inputs: Any) -> None:
    clips = make_targets(inputs.lexicon, 1, 5, np.random.SeedSequence([1]))[0]
    rows = assign_clips(clips, 3, 7, np.random.SeedSequence([2]))
    for row in rows:
        assert len(row) == 7 and len({t.id for t in row[:5]}) == 5


@pytest.fixture(scope="module")
def small_library(tmp_path_factory: pytest.TempPathFactory) -> Path:
    if not BANDAI_SAMPLES.is_dir():
        pytest.skip(f"Bandai Namco sample not found at {BANDAI_SAMPLES}")
    folder = tmp_path_factory.mktemp("mocap")
    for name in ("dataset-2_walk_active_001.bvh", "dataset-2_walk_active_002.bvh",
                 "dataset-2_walk_exhausted_001.bvh", "dataset-2_walk_normal_001.bvh"):
        shutil.copy(BANDAI_SAMPLES / name, folder / name)
    return folder


def test_mocap_targets_from_a_bvh_folder(small_library: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    source = MocapSource(small_library, label_pattern=r"walk_([a-z]+)_", basic_map={"active": "joy", "exhausted": "sad"})
    library = open_library(source)
    targets = mocap_targets(library, source.basic_map)
    assert [t.label for t in targets] == ["active", "active", "exhausted", "normal"]
    assert [t.basic for t in targets] == ["joy", "joy", "sad", None]
    assert all(t.kind == "mocap" and t.word is None and t.params is None for t in targets)
    for t in targets:
        assert np.all(np.isfinite(t.properties)) and 0.5 < t.cycle_seconds < 2.0
        assert 0.5 < t.properties[0] < 2.5  # speed, m/s: a real walk
    # the second time the cached import is used (importing again would fail here)
    import actorsh.library.importer as importer

    monkeypatch.setattr(importer, "import_library", lambda *a, **k: (_ for _ in ()).throw(AssertionError("re-import")))
    again = mocap_targets(open_library(source), source.basic_map)
    assert [t.id for t in again] == [t.id for t in targets]
    # an imported library folder is opened as it is
    assert len(mocap_targets(open_library(MocapSource(library.path)))) == 4


def test_mocap_folder_without_labels_is_a_usage_error(small_library: Path) -> None:
    from actorsh.errors import UsageError

    with pytest.raises(UsageError):
        open_library(MocapSource(small_library))
