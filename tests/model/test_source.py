"""The shipped model: cache keys, fallback to the person's cache, rebuild, load time."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from actorsh.corpus.walks import Corpus
from actorsh.model import default_model, emotion
from actorsh.model.source import FEATURES_FILE, ModelSource, cache_key, model_file, shipped_corpus, shipped_lexicon


@pytest.fixture(scope="module")
def small() -> Corpus:
    corpus = shipped_corpus()
    walks = tuple(w for basic in ("joy", "sad", "angry", "fear") for w in corpus.walks if w.basic == basic)
    picked = tuple(w for i, w in enumerate(walks) if i % 15 == 0)
    return Corpus(picked)


def test_key_changes_with_every_input() -> None:
    base = cache_key("c", "l", "g")
    assert len({base, cache_key("c2", "l", "g"), cache_key("c", "l2", "g"), cache_key("c", "l", "g2")}) == 4


def test_build_then_load_from_cache(tmp_path: Path, small: Corpus, monkeypatch: pytest.MonkeyPatch) -> None:
    key = cache_key(small.content_hash(), shipped_lexicon().content_hash())
    source = ModelSource(small, key, search_dirs=(tmp_path / "shipped", tmp_path / "user"), write_dir=tmp_path / "user")
    built = source.model(True)
    assert (tmp_path / "user" / model_file(True)).exists() and (tmp_path / "user" / FEATURES_FILE).exists()

    def no_rebuild(*args: object, **kwargs: object) -> None:
        raise AssertionError("a cached model was rebuilt")

    monkeypatch.setattr(emotion, "build_model", no_rebuild)
    loaded = source.model(True)
    monkeypatch.undo()
    np.testing.assert_array_equal(built.cluster18, loaded.cluster18)
    assert loaded.ids == tuple(w.id for w in small.walks)
    unweighted = source.model(False)  # features come from the cache now
    assert unweighted.weighted is False


def test_stale_or_damaged_caches_are_rebuilt(tmp_path: Path, small: Corpus) -> None:
    key = cache_key(small.content_hash(), shipped_lexicon().content_hash())
    user = tmp_path / "user"
    ModelSource(small, "old-key", search_dirs=(user,), write_dir=user).model(True)
    (user / FEATURES_FILE).write_bytes(b"garbage")
    model = ModelSource(small, key, search_dirs=(user,), write_dir=user).model(True)
    assert model.content_hash == key


def test_a_read_only_package_folder_is_not_written(tmp_path: Path, small: Corpus) -> None:
    key = cache_key(small.content_hash(), shipped_lexicon().content_hash())
    model = ModelSource(small, key, search_dirs=(tmp_path / "nothing",), write_dir=None).model(False)
    assert model.n_motions == len(small.walks) and not (tmp_path / "nothing").exists()


def test_default_model_is_the_shipped_corpus_and_memoised() -> None:
    model = default_model(True)
    assert model.n_motions == len(shipped_corpus().walks) and model.weighted
    assert default_model(True) is model
    assert default_model(False).weighted is False


def test_model_show_works_on_the_shipped_corpus(capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh import cli
    assert cli.main(["model", "show"]) == 0
    assert "18" in capsys.readouterr().out


def test_the_shipped_model_caches_are_current() -> None:
    # A change to any generator source changes the cache key: the caches in data/ must then be
    # rebuilt (`actorsh model build`) or every fresh install rebuilds them at its first start.
    from actorsh.model.source import shipped_source
    from actorsh.model.store import load_model
    from actorsh.paths import DATA_DIR

    source = shipped_source()
    for weighted in (False, True):
        load_model(DATA_DIR / model_file(weighted), source.key, weighted=weighted)  # raises if stale
