"""Model cache: round trip, hash tags, damaged files, automatic rebuild, load time."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from actorsh.errors import DataError, OutputError
from actorsh.model import StaleCacheError, build_model, content_hash, load_model, load_or_build, save_model
from actorsh.model import store
from tests.model.test_model import synthetic


@pytest.fixture(scope="module")
def corpus():  # type: ignore[no-untyped-def]
    return synthetic(450, seed=11)


@pytest.fixture(scope="module")
def built(corpus):  # type: ignore[no-untyped-def]
    return build_model(*corpus, weighted=True, content_hash=content_hash(*corpus))


def _same(a, b) -> None:  # type: ignore[no-untyped-def]
    assert a.ids == b.ids and a.labels == b.labels and a.classes == b.classes
    assert a.weighted == b.weighted and a.method == b.method and a.content_hash == b.content_hash
    for name in ("f_ratio", "mean", "std", "scale", "linkage", "unit_of_motion", "leaf_order", "cluster18", "cluster72"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))


def test_round_trip(tmp_path: Path, built) -> None:  # type: ignore[no-untyped-def]
    path = save_model(built, tmp_path / "sub" / "model.npz")
    assert path.exists()
    assert [p.name for p in path.parent.iterdir()] == ["model.npz"]  # no temporary left behind
    loaded = load_model(path, built.content_hash, weighted=True)
    _same(built, loaded)
    assert loaded.neighbours(3) == built.neighbours(3)
    assert loaded.label_of_cluster(18, 2) == built.label_of_cluster(18, 2)


def test_load_reads_the_tree_instead_of_clustering_again(tmp_path: Path, built, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import scipy.cluster.hierarchy as hierarchy

    path = save_model(built, tmp_path / "model.npz")

    def no_clustering(*args: object, **kwargs: object) -> None:
        raise AssertionError("loading a cache clustered again")

    monkeypatch.setattr(hierarchy, "linkage", no_clustering)
    _same(built, load_model(path, built.content_hash))


def test_hash_format_and_variant_mismatch_are_stale(tmp_path: Path, built, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    path = save_model(built, tmp_path / "model.npz")
    with pytest.raises(StaleCacheError):
        load_model(path, "other")
    with pytest.raises(StaleCacheError):
        load_model(path, built.content_hash, weighted=False)
    monkeypatch.setattr(store, "FORMAT_VERSION", store.FORMAT_VERSION + 1)
    with pytest.raises(StaleCacheError):
        load_model(path, built.content_hash)


def test_content_hash_changes_with_any_input(corpus) -> None:  # type: ignore[no-untyped-def]
    feats, labels, ids = corpus
    base = content_hash(feats, labels, ids)
    assert base == content_hash(feats.copy(), list(labels), list(ids))
    changed = feats.copy()
    changed[0, 0, 1] += 1e-9
    assert content_hash(changed, labels, ids) != base
    flipped = ["joy" if labels[0] != "joy" else "sad"] + list(labels[1:])
    assert content_hash(feats, flipped, ids) != base
    assert content_hash(feats, labels, ["x"] + ids[1:]) != base
    assert content_hash(feats, labels, ids, extra="v2") != base


@pytest.mark.parametrize("damage", ["truncate", "garbage", "empty", "missing-array", "bad-shape"])
def test_damaged_cache_is_a_data_error(tmp_path: Path, built, damage: str) -> None:  # type: ignore[no-untyped-def]
    path = save_model(built, tmp_path / "model.npz")
    raw = path.read_bytes()
    if damage == "truncate":
        path.write_bytes(raw[: len(raw) // 2])
    elif damage == "garbage":
        path.write_bytes(b"not a zip at all" * 100)
    elif damage == "empty":
        path.write_bytes(b"")
    else:
        with np.load(path) as npz:
            arrays = {k: npz[k] for k in npz.files}
        if damage == "missing-array":
            del arrays["linkage"]
        else:
            arrays["cluster18"] = arrays["cluster18"][:-3]
        with open(path, "wb") as handle:
            np.savez(handle, **arrays)
    with pytest.raises(DataError) as info:
        load_model(path, built.content_hash)
    assert not isinstance(info.value, StaleCacheError)


def test_missing_cache_is_a_data_error(tmp_path: Path) -> None:
    with pytest.raises(DataError):
        load_model(tmp_path / "none.npz", "x")


def test_load_or_build_uses_rebuilds_and_saves(tmp_path: Path, corpus, built) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "model.npz"
    digest = built.content_hash
    first = load_or_build(*corpus, weighted=True, cache_path=path, content_hash=digest)
    _same(first, built)
    assert path.exists()
    stamp = path.stat().st_mtime_ns
    again = load_or_build(*corpus, weighted=True, cache_path=path, content_hash=digest)
    _same(again, built)
    assert path.stat().st_mtime_ns == stamp  # served from the cache
    other = load_or_build(*corpus, weighted=False, cache_path=path, content_hash=digest)
    assert not other.weighted
    path.write_bytes(b"\x00" * 50)  # damaged: rebuilt, never a crash
    repaired = load_or_build(*corpus, weighted=True, cache_path=path, content_hash=digest)
    _same(repaired, built)
    assert load_model(path, digest).weighted


def test_unwritable_cache_still_returns_a_model(tmp_path: Path, corpus, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    def refuse(*_args, **_kwargs):  # type: ignore[no-untyped-def]
        raise OutputError("書けません", "cannot write")

    monkeypatch.setattr(store, "save_model", refuse)
    model = load_or_build(*corpus, weighted=True, cache_path=tmp_path / "m.npz", content_hash="h")
    assert model.n_clusters(72) == 72


def test_save_to_unwritable_place_is_an_output_error(tmp_path: Path, built) -> None:  # type: ignore[no-untyped-def]
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(OutputError):
        save_model(built, blocker / "model.npz")
    assert os.listdir(tmp_path) == ["file"]
