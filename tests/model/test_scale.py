"""Weighted Ward over micro-clusters: exactness on weighted points, and the micro model."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.cluster.hierarchy import fcluster, leaves_list, linkage

from actorsh.model import build_model
from actorsh.model.agreement import adjusted_rand_index
from actorsh.model.scale import kmeans, micro_count, micro_ward, weighted_ward
from tests.model.test_model import synthetic


def _naive_ward(points: np.ndarray, sizes: np.ndarray) -> list[float]:
    """Merge heights of the textbook O(m³) Ward on weighted points, sorted."""
    clusters = [(points[i].astype(float), float(sizes[i])) for i in range(len(points))]
    heights = []
    while len(clusters) > 1:
        best = None
        for i in range(len(clusters)):
            for j in range(i + 1, len(clusters)):
                (ci, ni), (cj, nj) = clusters[i], clusters[j]
                cost = ni * nj / (ni + nj) * ((ci - cj) ** 2).sum()
                if best is None or cost < best[0]:
                    best = (cost, i, j)
        cost, i, j = best
        (ci, ni), (cj, nj) = clusters[i], clusters[j]
        merged = ((ni * ci + nj * cj) / (ni + nj), ni + nj)
        clusters = [c for k, c in enumerate(clusters) if k not in (i, j)] + [merged]
        heights.append(float(np.sqrt(2 * cost)))
    return sorted(heights)


def test_unit_sizes_equal_scipy_ward() -> None:
    points = np.random.default_rng(0).normal(size=(200, 6))
    np.testing.assert_allclose(weighted_ward(points, np.ones(200)), linkage(points, method="ward"), atol=1e-10)


def test_weighted_points_equal_ward_on_duplicates() -> None:
    rng = np.random.default_rng(1)
    points = rng.normal(size=(50, 4))
    sizes = rng.integers(1, 6, size=50)
    expanded = np.repeat(points, sizes, axis=0)
    full = linkage(expanded, method="ward")
    ours = weighted_ward(points, sizes)
    # duplicates merge first at height 0; the rest of the tree is ours
    np.testing.assert_allclose(full[-49:, 2], ours[:, 2], atol=1e-10)
    owner = np.repeat(np.arange(50), sizes)
    for c in (3, 18, 40):
        assert adjusted_rand_index(fcluster(full, c, "maxclust"), fcluster(ours, c, "maxclust")[owner]) == 1.0


def test_weighted_ward_matches_the_textbook_algorithm() -> None:
    rng = np.random.default_rng(2)
    points = rng.normal(size=(25, 3))
    sizes = rng.integers(1, 20, size=25)
    np.testing.assert_allclose(weighted_ward(points, sizes)[:, 2], _naive_ward(points, sizes), rtol=1e-9)


def test_linkage_is_valid_for_scipy() -> None:
    rng = np.random.default_rng(3)
    z = weighted_ward(rng.normal(size=(30, 2)), rng.integers(1, 9, size=30))
    assert sorted(leaves_list(z).tolist()) == list(range(30))
    assert np.all(np.diff(z[:, 2]) >= 0)
    assert z[-1, 3] == 30


def test_kmeans_micro_clusters_never_straddle_separated_blobs() -> None:
    rng = np.random.default_rng(4)
    centres = rng.normal(scale=20, size=(5, 3))
    truth = rng.integers(0, 5, size=500)
    points = centres[truth] + rng.normal(size=(500, 3))
    cents, assign = kmeans(points, 40, np.random.default_rng(0))
    assert cents.shape[0] <= 40 and assign.max() == cents.shape[0] - 1
    assert len(set(zip(assign.tolist(), truth.tolist()))) == cents.shape[0]  # every cell is pure
    np.testing.assert_allclose(cents[assign[0]], points[assign == assign[0]].mean(axis=0))


def test_micro_count() -> None:
    assert micro_count(500) == 100
    assert micro_count(100) == 72
    assert micro_count(50) == 50
    assert micro_count(10**6) == 4000


def test_micro_tree_order_covers_every_motion() -> None:
    points = np.random.default_rng(5).normal(size=(400, 5))
    tree = micro_ward(points, 60)
    assert sorted(tree.motion_order.tolist()) == list(range(400))
    units_along = tree.unit_of_motion[tree.motion_order]
    # each micro-cluster is one contiguous run in the order
    assert len(np.flatnonzero(np.diff(units_along))) + 1 == len(set(units_along.tolist()))


@pytest.mark.parametrize("weighted", [True, False])
def test_micro_model_agrees_with_exact_model(weighted: bool) -> None:
    feats, labels, ids = synthetic(1500, seed=6, styles=30)
    exact = build_model(feats, labels, ids, weighted=weighted, method="exact")
    micro = build_model(feats, labels, ids, weighted=weighted, method="micro")
    assert micro.method == "micro" and micro.n_units == 300
    assert micro.n_clusters(18) == 18 and micro.n_clusters(72) == 72
    assert len(set(zip(micro.cluster72, micro.cluster18))) == 72  # nested
    assert np.all(np.diff(micro.cluster72[micro.leaf_order]) >= 0)
    assert adjusted_rand_index(exact.cluster18, micro.cluster18) > 0.8
    assert micro.cut_tree(72).children.shape == (71, 2)
