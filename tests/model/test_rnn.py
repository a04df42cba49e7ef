"""The matrix-free exact Ward tree (actorsh.model.rnn) against SciPy's Ward."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.cluster.hierarchy import fcluster, is_valid_linkage, linkage

from actorsh.model import rnn, rnn_search, scale
from actorsh.model.emotion import build_model


@pytest.fixture
def small_blocks(monkeypatch: pytest.MonkeyPatch) -> None:
    """Tiny blocks and chunks, so small inputs go through every code path of the search."""
    monkeypatch.setattr(rnn_search, "BLOCK", 16)
    monkeypatch.setattr(rnn_search, "CHUNK", 4)


def _points(n: int, dims: int, seed: int) -> np.ndarray:
    """Anisotropic Gaussian blobs plus a continuum: distinct distances, some structure."""
    rng = np.random.default_rng(seed)
    centres = rng.normal(0.0, 4.0, (max(1, n // 25), dims))
    points = centres[rng.integers(0, centres.shape[0], n)] + rng.normal(0.0, 1.0, (n, dims))
    return points * np.linspace(2.0, 0.3, dims)


def _same_tree(points: np.ndarray, z: np.ndarray) -> None:
    reference = linkage(points, method="ward")
    assert is_valid_linkage(z)
    assert z.shape == reference.shape
    np.testing.assert_allclose(z[:, 2], np.sort(reference[:, 2]), rtol=1e-9, atol=1e-9)
    for clusters in (2, 3, 7, 18):
        if clusters < points.shape[0]:
            ours, theirs = fcluster(z, clusters, "maxclust"), fcluster(reference, clusters, "maxclust")
            # the same partition: each of our clusters is exactly one of theirs
            pairs = set(zip(ours.tolist(), theirs.tolist()))
            assert len(pairs) == len(set(ours.tolist())) == len(set(theirs.tolist()))


@pytest.mark.parametrize(("n", "dims", "seed", "handover", "keep"), [
    (2, 1, 0, 2, 4), (3, 2, 1, 2, 1), (40, 3, 2, 2, 4), (300, 6, 3, 2, 4), (300, 6, 4, 50, 1),
    (600, 12, 5, 2, 2), (600, 40, 6, 100, 8),
])
def test_equals_scipy_ward(small_blocks: None, n: int, dims: int, seed: int, handover: int, keep: int) -> None:
    points = _points(n, dims, seed)
    z, stats = rnn.rnn_ward_linkage(points, handover=handover, keep=keep)
    _same_tree(points, z)
    assert stats.handed_over <= max(handover, 2)


def test_default_blocks_equal_scipy_ward() -> None:
    points = _points(2500, 30, 7)
    z, stats = rnn.rnn_ward_linkage(points, handover=100)
    _same_tree(points, z)
    assert stats.rounds > 3


@settings(max_examples=60, deadline=None)
@given(n=st.integers(2, 90), dims=st.integers(1, 8), seed=st.integers(0, 2**31 - 1),
       keep=st.integers(1, 5), handover=st.integers(2, 30))
def test_property_equals_scipy_ward(n: int, dims: int, seed: int, keep: int, handover: int) -> None:
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(rnn_search, "BLOCK", 8)
        patch.setattr(rnn_search, "CHUNK", 2)
        points = _points(n, dims, seed)
        z, _ = rnn.rnn_ward_linkage(points, handover=handover, keep=keep)
    _same_tree(points, z)


def test_near_ties_are_redone_exactly(small_blocks: None) -> None:
    """Pairs closer than float32 can tell apart go through the float64 fallback."""
    rng = np.random.default_rng(8)
    base = rng.normal(0.0, 1.0, (60, 5)) * 1000.0
    # every base point has two satellites at distances 1 and 1 + 1e-7: float32 cannot rank them
    near = base + np.array([1.0, 0, 0, 0, 0])
    far = base + np.array([0, 1.0 + 1e-7, 0, 0, 0])
    points = np.concatenate([base, near, far])
    z, stats = rnn.rnn_ward_linkage(points, handover=2)
    assert stats.redone > 0
    _same_tree(points, z)


def test_many_near_ties_fall_back_to_a_float64_search(small_blocks: None, monkeypatch: pytest.MonkeyPatch) -> None:
    """More near-equal neighbours than the list holds: the whole row is searched in float64."""
    calls = []
    real = rnn_search.exact_nearest
    monkeypatch.setattr(rnn_search, "exact_nearest", lambda *args: calls.append(1) or real(*args))
    rng = np.random.default_rng(12)
    base = rng.normal(0.0, 1.0, (40, 6)) * 1000.0
    satellites = [base + np.eye(6)[axis] * (1.0 + axis * 1e-8) for axis in range(6)]
    points = np.concatenate([base, *satellites])
    z, _ = rnn.rnn_ward_linkage(points, handover=2, keep=1)
    assert calls
    _same_tree(points, z)


@pytest.mark.parametrize("kind", ["duplicates", "grid"])
def test_exact_ties_still_give_a_ward_tree(small_blocks: None, kind: str) -> None:
    """With tied costs any greedy order is Ward; the merge costs always sum to the total SS."""
    rng = np.random.default_rng(9)
    if kind == "duplicates":
        points = np.repeat(rng.normal(0.0, 1.0, (40, 3)), 5, axis=0)
    else:
        points = np.array([(x, y) for x in range(12) for y in range(12)], dtype=float)
    z, _ = rnn.rnn_ward_linkage(points, handover=2)
    assert is_valid_linkage(z)
    total_ss = float(((points - points.mean(axis=0)) ** 2).sum())
    assert float((z[:, 2] ** 2 / 2.0).sum()) == pytest.approx(total_ss, rel=1e-9)
    _assert_greedy_ward(points, z)


def _assert_greedy_ward(points: np.ndarray, z: np.ndarray) -> None:
    """Replay the merges in height order: each must be a cheapest pair at its time."""
    centroids = {i: points[i].astype(float) for i in range(points.shape[0])}
    sizes = {i: 1.0 for i in centroids}
    for row, (a, b, height, _) in enumerate(z):
        keys = list(centroids)
        c = np.array([centroids[k] for k in keys])
        s = np.array([sizes[k] for k in keys])
        cost = ((c[:, None, :] - c[None, :, :]) ** 2).sum(-1) * (s[:, None] * s[None, :] / (s[:, None] + s[None, :]))
        np.fill_diagonal(cost, np.inf)
        assert height ** 2 / 2.0 == pytest.approx(float(cost.min()), rel=1e-9, abs=1e-12)
        a, b = int(a), int(b)
        merged = (sizes[a] * centroids[a] + sizes[b] * centroids[b]) / (sizes[a] + sizes[b])
        new = points.shape[0] + row
        centroids[new], sizes[new] = merged, sizes[a] + sizes[b]
        for old in (a, b):
            del centroids[old], sizes[old]


def test_cheapest_pair_is_the_global_minimum() -> None:
    points = np.array([[0.0], [10.0], [10.5], [30.0]])
    clusters = rnn_search.Clusters(points.copy(), np.ones(4), np.arange(4), np.zeros(4))
    first, second = rnn._cheapest_pair(clusters, np.array([1, 2, 1, 2]))
    assert {int(first[0]), int(second[0])} == {1, 2}


def _features(n: int, seed: int) -> tuple[np.ndarray, list[str], list[str]]:
    rng = np.random.default_rng(seed)
    labels = [("joy", "sad", "angry", "fear")[i % 4] for i in range(n)]
    offsets = {name: rng.normal(0.0, 1.0, (3, 4)) for name in ("joy", "sad", "angry", "fear")}
    feats = rng.normal(0.0, 0.6, (n, 3, 4)) + 1j * rng.normal(0.0, 0.6, (n, 3, 4))
    feats += np.array([offsets[label] for label in labels])
    return feats, labels, [f"w{i}" for i in range(n)]


@pytest.mark.parametrize("weighted", [True, False])
def test_rnn_model_equals_exact_model(weighted: bool) -> None:
    feats, labels, ids = _features(400, 10)
    exact = build_model(feats, labels, ids, weighted=weighted, method="exact")
    matrix_free = build_model(feats, labels, ids, weighted=weighted, method="rnn")
    assert matrix_free.method == "rnn"
    np.testing.assert_array_equal(matrix_free.cluster18, exact.cluster18)
    np.testing.assert_array_equal(matrix_free.cluster72, exact.cluster72)
    np.testing.assert_array_equal(matrix_free.leaf_order, exact.leaf_order)


def test_auto_builds_the_matrix_free_tree_above_the_threshold(monkeypatch: pytest.MonkeyPatch) -> None:
    feats, labels, ids = _features(300, 11)
    monkeypatch.setattr(scale, "EXACT_MAX_MOTIONS", 299)
    assert build_model(feats, labels, ids, method="auto").method == "rnn"
    monkeypatch.setattr(scale, "EXACT_MAX_MOTIONS", 300)
    assert build_model(feats, labels, ids, method="auto").method == "exact"


def test_rnn_model_survives_the_cache(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from actorsh.model.store import load_model, save_model

    feats, labels, ids = _features(200, 13)
    model = build_model(feats, labels, ids, method="rnn", content_hash="h")
    loaded = load_model(save_model(model, tmp_path / "m.npz"), "h")
    assert loaded.method == "rnn"
    np.testing.assert_array_equal(loaded.cluster18, model.cluster18)
    np.testing.assert_array_equal(loaded.leaf_order, model.leaf_order)


@pytest.mark.parametrize("distinct", [1, 3, 700])
def test_many_identical_points_merge_first_at_height_zero(distinct: int) -> None:
    """Thousands of copies: duplicates collapse up front instead of tying every round."""
    rng = np.random.default_rng(14)
    points = np.repeat(rng.normal(0.0, 1.0, (distinct, 4)), -(-3000 // distinct), axis=0)[:3000]
    distinct = np.unique(points, axis=0).shape[0]
    z, stats = rnn.rnn_ward_linkage(points, handover=50)
    assert is_valid_linkage(z)
    assert int(np.count_nonzero(z[:, 2] == 0.0)) == 3000 - distinct
    for clusters in range(1, min(distinct, 5) + 1):
        flat = fcluster(z, clusters, "maxclust")
        assert len(set(flat.tolist())) == clusters
    np.testing.assert_allclose(z[:, 2], np.sort(linkage(points, method="ward")[:, 2]), atol=1e-9)
    assert stats.rows_searched <= 10 * distinct
