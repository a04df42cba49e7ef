"""Weights F_k, standardised distance, Ward tree, cuts, leaf order and labels."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.cluster.hierarchy import linkage

from actorsh.errors import DataError
from actorsh.model.features import as_real
from actorsh.model import EmotionModel, build_model
from actorsh.model import labels as lab
from actorsh.model import weights
from actorsh.model.agreement import adjusted_rand_index
from actorsh.model.tree import cut, top_merge_cut

CLASSES = ("joy", "sad", "angry", "fear")


def synthetic(n: int, seed: int = 0, n_dofs: int = 40, nuisance: float = 3.0,
              styles: int = 3) -> tuple[np.ndarray, list[str], list[str]]:
    """Gaussian-mixture features ``(n, K, 4)``: 8 DOFs carry the class, the last 8 are loud noise."""
    rng = np.random.default_rng(seed)
    shape = (n_dofs, 4)
    informative = np.zeros(n_dofs)
    informative[:8] = 1.0
    spread = np.full(n_dofs, 0.4)
    spread[-8:] = nuisance
    means = 2.0 * informative[:, None] * (rng.normal(size=(4, *shape)) + 1j * rng.normal(size=(4, *shape)))
    style = 0.6 * (rng.normal(size=(4, styles, *shape)) + 1j * rng.normal(size=(4, styles, *shape)))
    cls = rng.integers(0, 4, size=n)
    sty = rng.integers(0, styles, size=n)
    noise = spread[:, None] * (rng.normal(size=(n, *shape)) + 1j * rng.normal(size=(n, *shape)))
    feats = means[cls] + style[cls, sty] + noise
    feats[:, :, 0] = feats[:, :, 0].real
    return feats, [CLASSES[c] for c in cls], [f"m{i:04d}" for i in range(n)]


@pytest.fixture(scope="module")
def corpus() -> tuple[np.ndarray, list[str], list[str]]:
    return synthetic(450)


@pytest.fixture(scope="module")
def model(corpus) -> EmotionModel:  # type: ignore[no-untyped-def]
    return build_model(*corpus, weighted=True)


# ----------------------------------------------------------------------------- weights
def test_variance_ratio_matches_its_definition() -> None:
    rng = np.random.default_rng(1)
    z = rng.normal(size=(60, 16))
    labels = list(rng.choice(["a", "b", "c"], size=60))
    z[np.array(labels) == "a", :8] += 2.0  # DOF 0 separates class a
    got = weights.variance_ratio(z, labels, 2)
    arr = np.array(labels)
    for k in range(2):
        cols = z[:, 8 * k: 8 * k + 8]
        between = within = 0.0
        for g in set(labels):
            part = cols[arr == g]
            between += len(part) / 60 * ((part.mean(axis=0) - cols.mean(axis=0)) ** 2).sum()
            within += len(part) / 60 * part.var(axis=0).sum()
        assert got[k] == pytest.approx(between / within)
    assert got[0] > 5 * got[1]


def test_constant_and_perfectly_separated_dofs() -> None:
    labels = ["a", "b"] * 5
    z = np.zeros((10, 16))
    z[:, 8] = [1.0, -1.0] * 5  # DOF 1: only between-class spread
    got = weights.variance_ratio(z, labels, 2)
    assert got[0] == 0.0
    assert got[1] == weights.F_MAX


def test_weights_need_two_classes() -> None:
    with pytest.raises(DataError):
        weights.variance_ratio(np.ones((5, 8)), ["joy"] * 5, 1)


def test_standardisation_drops_constant_columns(corpus) -> None:  # type: ignore[no-untyped-def]
    feats = corpus[0]
    mean, std = weights.column_stats(as_real(feats))
    # the imaginary part of every DC term is constant 0
    assert np.all(std[1::8] == 0)
    assert np.all(std[0::8] > 0)


def test_weighted_distance_is_the_documented_one(corpus, model) -> None:  # type: ignore[no-untyped-def]
    feats = corpus[0]
    x, y = as_real(feats[3])[0], as_real(feats[7])[0]
    diff = np.divide(x - y, model.std, out=np.zeros_like(x), where=model.std > 0)
    expected = (model.f_ratio * (diff.reshape(40, 8) ** 2).sum(axis=1)).sum()
    vectors = model.scaled(feats[[3, 7]])
    assert ((vectors[0] - vectors[1]) ** 2).sum() == pytest.approx(expected)


def test_linkage_is_scipy_ward_on_the_scaled_vectors(corpus, model) -> None:  # type: ignore[no-untyped-def]
    expected = linkage(model.scaled(corpus[0]), method="ward")
    np.testing.assert_allclose(model.linkage, expected, rtol=1e-9, atol=1e-9)


def test_unweighted_is_plain_standardised(corpus) -> None:  # type: ignore[no-untyped-def]
    plain = build_model(*corpus, weighted=False)
    assert not plain.weighted
    np.testing.assert_array_equal(plain.effective_weights, np.ones(40))
    z = weights.standardise(as_real(corpus[0]), plain.mean, plain.std)
    np.testing.assert_allclose(plain.scaled(corpus[0]), z)
    assert np.all(plain.f_ratio > 0)  # still computed, just not applied


def test_weights_favour_the_informative_dofs(model) -> None:  # type: ignore[no-untyped-def]
    assert model.f_ratio[:8].min() > 10 * model.f_ratio[-8:].max()


def test_weighting_makes_clusters_purer(corpus, model) -> None:  # type: ignore[no-untyped-def]
    """The paper's observation: with weights fewer clusters mix basic emotions."""
    plain = build_model(*corpus, weighted=False)
    truth = np.array(corpus[1])

    def mixed(m: EmotionModel) -> int:
        return sum(1 for c in m.clusters_in_leaf_order(18) if m.label_of_cluster(18, c) in ("", "(J)", "(S)", "(A)", "(F)"))

    assert mixed(model) <= mixed(plain)
    assert adjusted_rand_index(model.cluster18, truth) >= adjusted_rand_index(plain.cluster18, truth)


# ----------------------------------------------------------------------------- cuts
def test_cuts_are_exact_nested_and_in_leaf_order(model) -> None:  # type: ignore[no-untyped-def]
    assert model.n_clusters(18) == 18 and model.n_clusters(72) == 72
    assert set(model.cluster18) == set(range(1, 19))
    assert set(model.cluster72) == set(range(1, 73))
    for cid in range(1, 73):
        assert len(set(model.cluster18[model.cluster_members(72, cid)])) == 1
    along = model.cluster72[model.leaf_order]
    assert along[0] == 1 and np.all(np.diff(along) >= 0)
    assert np.all(np.diff(model.cluster18[model.leaf_order]) >= 0)
    assert sorted(model.leaf_order.tolist()) == list(range(450))


def test_cut_matches_top_merge_cut(model) -> None:  # type: ignore[no-untyped-def]
    for c in (2, 18, 72, 200):
        a = cut(model.linkage, 450, c)
        b = top_merge_cut(model.linkage, 450, c)
        assert adjusted_rand_index(a, b) == 1.0
        assert len(set(a)) == c


def test_ties_still_give_exact_cuts() -> None:
    """Many identical motions: fcluster cannot cut inside zero-height merges; the fallback can."""
    feats, labels, ids = synthetic(10, seed=3)
    feats = np.repeat(feats, 8, axis=0)
    labels = [x for x in labels for _ in range(8)]
    ids = [f"d{i}" for i in range(80)]
    m = build_model(feats, labels, ids)
    assert m.n_clusters(18) == 18 and m.n_clusters(72) == 72
    assert len(set(zip(m.cluster72, m.cluster18))) == 72


@pytest.mark.parametrize("n", [1, 2, 10, 30])
def test_small_corpora_cap_the_cluster_counts(n: int) -> None:
    feats, labels, ids = synthetic(max(n, 4), seed=n)
    feats, labels, ids = feats[:n], labels[:n], ids[:n]
    weighted = len(set(labels)) >= 2
    m = build_model(feats, labels, ids, weighted=weighted)
    assert m.n_clusters(18) == min(18, n)
    assert m.n_clusters(72) == min(72, n)
    assert m.cut_tree(18).n_clusters == min(18, n)


def test_cut_tree_leaves_are_the_clusters(model) -> None:  # type: ignore[no-untyped-def]
    tree = model.cut_tree(18)
    assert tree.children.shape == (17, 2)
    assert np.all(np.diff(tree.heights) >= 0)
    seen = sorted(int(v) for v in tree.children.ravel() if v < 18)
    assert seen == list(range(18))
    # left subtrees hold smaller cluster ids (leaf order)
    def leaves(node: int) -> list[int]:
        if node < 18:
            return [node]
        a, b = tree.children[node - 18]
        return leaves(int(a)) + leaves(int(b))
    assert leaves(2 * 18 - 2) == list(range(18))


# ----------------------------------------------------------------------------- navigation
def test_neighbours_and_membership(model) -> None:  # type: ignore[no-untyped-def]
    first, second, last = model.leaf_order[0], model.leaf_order[1], model.leaf_order[-1]
    assert model.neighbours(int(first)) == [int(second)]
    assert model.neighbours(int(second)) == [int(first), int(model.leaf_order[2])]
    assert model.neighbours(int(last)) == [int(model.leaf_order[-2])]
    assert model.position(int(last)) == 449
    members = model.cluster_members(18, 5)
    assert np.all(model.cluster18[members] == 5)
    ranks = [model.position(int(i)) for i in members]
    assert ranks == list(range(ranks[0], ranks[0] + len(ranks)))  # contiguous in leaf order
    assert model.adjacent_clusters(18, 1) == [2]
    assert model.adjacent_clusters(18, 5) == [4, 6]
    assert model.adjacent_clusters(72, 72) == [71]
    cid = model.cluster_of(72, int(members[0]))
    assert model.parent_cluster(cid) == 5
    assert sum(len(model.cluster_members(72, c)) for c in model.clusters_in_leaf_order(72)) == 450


# ----------------------------------------------------------------------------- labels
@pytest.mark.parametrize("counts, expected", [
    ({"joy": 2, "sad": 1, "angry": 0, "fear": 0}, "J"),  # exactly 2/3
    ({"joy": 1, "sad": 2, "angry": 0, "fear": 0}, "S"),
    ({"joy": 5, "sad": 3, "angry": 1, "fear": 0}, "(J)"),  # 5/9 < 2/3
    ({"joy": 1, "sad": 1, "angry": 1, "fear": 0}, "(J)"),  # exactly 1/3; tie → first class
    ({"joy": 3, "sad": 3, "angry": 3, "fear": 2}, ""),  # 3/11 < 1/3
    ({"joy": 0, "sad": 0, "angry": 0, "fear": 0}, ""),
    ({"joy": 0, "sad": 0, "angry": 0, "fear": 7}, "F"),
])
def test_label_rule(counts: dict[str, int], expected: str) -> None:
    assert lab.cluster_label(counts, lab.BASIC_LETTERS) == expected


def test_letters_for_other_label_sets() -> None:
    assert lab.class_letters(("calm", "happy")) == {"calm": "C", "happy": "H"}
    assert lab.class_letters(("sad", "surprise", "joy")) == {"sad": "S", "joy": "J", "surprise": "SU"}
    assert lab.class_letters(("stroll", "strut")) == {"stroll": "STRO", "strut": "STRU"}
    assert lab.class_order(["fear", "joy"]) == CLASSES
    assert lab.class_order(["zeta", "alpha", "joy"]) == ("joy", "alpha", "zeta")


def test_model_labels_use_the_rule(model) -> None:  # type: ignore[no-untyped-def]
    for cid in model.clusters_in_leaf_order(18):
        counts = model.cluster_counts(18, cid)
        assert list(counts) == list(CLASSES)
        assert model.label_of_cluster(18, cid) == lab.cluster_label(counts, lab.BASIC_LETTERS)


def test_any_label_set(corpus) -> None:  # type: ignore[no-untyped-def]
    names = {"joy": "calm", "sad": "happy", "angry": "tense", "fear": "weary"}
    m = build_model(corpus[0], [names[x] for x in corpus[1]], corpus[2])
    assert m.classes == ("calm", "happy", "tense", "weary")
    assert all(m.label_of_cluster(18, c).strip("()") in ("C", "H", "T", "W", "") for c in range(1, 19))


# ----------------------------------------------------------------------------- bad input
def test_bad_inputs_are_data_errors(corpus) -> None:  # type: ignore[no-untyped-def]
    feats, labels, ids = corpus
    with pytest.raises(DataError):
        build_model(feats[:, :, :3], labels, ids)
    with pytest.raises(DataError):
        build_model(feats, labels[:-1], ids)
    with pytest.raises(DataError):
        build_model(feats, labels, ["same"] * len(ids))
    bad = feats.copy()
    bad[0, 0, 0] = np.nan
    with pytest.raises(DataError):
        build_model(bad, labels, ids)
    with pytest.raises(DataError):
        build_model(feats, ["joy"] * len(ids), ids, weighted=True)
    assert build_model(feats, ["joy"] * len(ids), ids, weighted=False).n_clusters(18) == 18


def test_ari() -> None:
    a = np.array([0, 0, 1, 1, 2, 2])
    assert adjusted_rand_index(a, a) == 1.0
    assert adjusted_rand_index(a, np.array([5, 5, 3, 3, 9, 9])) == 1.0
    # classic example: ARI of these two partitions is 0.2424…
    x = np.array([0, 0, 0, 1, 1, 1])
    y = np.array([0, 0, 1, 1, 2, 2])
    assert adjusted_rand_index(x, y) == pytest.approx(0.24242424, abs=1e-6)
