"""The emotion expression model: motions, their Ward tree, its 18- and 72-cluster cuts."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from actorsh.errors import DataError
from actorsh.model.features import N_HARMONICS, as_real
from actorsh.model import labels as lab
from actorsh.model import rnn, scale, tree, weights

LEVELS: tuple[int, int] = (18, 72)
"""The paper's two cuts: 「全然違う」 searches among 18 clusters, 「ちょっと違う」 among 72."""


@dataclass(frozen=True, eq=False)
class EmotionModel:
    """A built model (see ``docs/model.md``).

    Attributes
    ----------
    ids, labels
        ``N`` motion ids and their class labels (basic emotions), corpus order.
    classes
        Class names in display order (:func:`actorsh.model.labels.class_order`).
    weighted
        Whether the distance was weighted by ``f_ratio``.
    f_ratio
        Shape ``(K,)``: variance ratio ``F_k`` of every DOF (computed in both variants).
    mean, std, scale
        Shape ``(K*8,)``: column mean and std of the real features, and the multiplier
        giving the scaled vectors ``(x − mean) · scale`` whose Euclidean distance is the
        model's distance.
    linkage
        Shape ``(U − 1, 4)``: Ward linkage over ``U`` units.
    unit_of_motion
        Shape ``(N,)``: the linkage leaf of each motion; the identity for the exact tree,
        the micro-cluster for the scalable tree (``method == "micro"``).
    leaf_order
        Shape ``(N,)``: motion indices left to right.
    cluster18, cluster72
        Shape ``(N,)``: cluster id ``1 … c`` of every motion, numbered in leaf order.
    method
        ``"exact"`` (SciPy), ``"rnn"`` (the same tree without a distance matrix) or ``"micro"``.
    content_hash
        Tag of the inputs the model was built from (``""`` if not given).
    """

    ids: tuple[str, ...]
    labels: tuple[str, ...]
    classes: tuple[str, ...]
    weighted: bool
    f_ratio: np.ndarray
    mean: np.ndarray
    std: np.ndarray
    scale: np.ndarray
    linkage: np.ndarray
    unit_of_motion: np.ndarray
    leaf_order: np.ndarray
    cluster18: np.ndarray
    cluster72: np.ndarray
    method: str = "exact"
    content_hash: str = ""
    _rank: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        rank = np.empty(self.leaf_order.size, dtype=int)
        rank[self.leaf_order] = np.arange(self.leaf_order.size)
        object.__setattr__(self, "_rank", rank)

    # ----------------------------------------------------------------- basic facts
    @property
    def n_motions(self) -> int:
        """``N``."""
        return len(self.ids)

    @property
    def n_dofs(self) -> int:
        """``K``."""
        return int(self.f_ratio.size)

    @property
    def n_units(self) -> int:
        """Leaves of the linkage (``N`` for the exact tree)."""
        return int(self.linkage.shape[0] + 1) if self.n_motions else 0

    @property
    def effective_weights(self) -> np.ndarray:
        """Per-DOF multiplier of the squared distance: ``F_k`` if weighted, else ones."""
        return self.f_ratio if self.weighted else np.ones_like(self.f_ratio)

    @property
    def letters(self) -> dict[str, str]:
        """Tag of each class (J/S/A/F for the basic emotions)."""
        return lab.class_letters(self.classes)

    def clusters(self, level: int) -> np.ndarray:
        """Cluster id of every motion at ``level`` (18 or 72), shape ``(N,)``."""
        if level == 18:
            return self.cluster18
        if level == 72:
            return self.cluster72
        raise ValueError(f"level must be one of {LEVELS}, not {level!r}")

    def n_clusters(self, level: int) -> int:
        """Clusters actually at ``level``: ``min(level, U)`` (fewer when the corpus is small)."""
        ids = self.clusters(level)
        return int(ids.max()) if ids.size else 0

    # ----------------------------------------------------------------- navigation
    def clusters_in_leaf_order(self, level: int) -> list[int]:
        """Cluster ids left to right: ``[1, 2, …, c]`` by construction."""
        return list(range(1, self.n_clusters(level) + 1))

    def cluster_members(self, level: int, cid: int) -> np.ndarray:
        """Motion indices of cluster ``cid`` in leaf order, shape ``(n_c,)``."""
        ids = self.clusters(level)
        ordered = self.leaf_order
        return ordered[ids[ordered] == cid]

    def cluster_of(self, level: int, motion_index: int) -> int:
        """Cluster id of one motion."""
        return int(self.clusters(level)[motion_index])

    def position(self, motion_index: int) -> int:
        """Rank of a motion in leaf order (0 = leftmost)."""
        return int(self._rank[motion_index])

    def neighbours(self, motion_index: int) -> list[int]:
        """Motions adjacent in leaf order: ``[left, right]`` (one of them at either end)."""
        rank = self.position(motion_index)
        out = []
        if rank > 0:
            out.append(int(self.leaf_order[rank - 1]))
        if rank + 1 < self.n_motions:
            out.append(int(self.leaf_order[rank + 1]))
        return out

    def adjacent_clusters(self, level: int, cid: int) -> list[int]:
        """Clusters next to ``cid`` in leaf order (``cid − 1`` and/or ``cid + 1``)."""
        return [c for c in (cid - 1, cid + 1) if 1 <= c <= self.n_clusters(level)]

    def parent_cluster(self, cid72: int) -> int:
        """The 18-cluster holding 72-cluster ``cid72``."""
        members = self.cluster_members(72, cid72)
        return int(self.cluster18[members[0]])

    def cluster_counts(self, level: int, cid: int) -> dict[str, int]:
        """Members per class, in ``classes`` order."""
        members = self.cluster_members(level, cid)
        return lab.label_counts((self.labels[i] for i in members), self.classes)

    def label_of_cluster(self, level: int, cid: int) -> str:
        """``"J"`` (≥ 2/3 joy), ``"(J)"`` (≥ 1/3), or ``""`` — the paper's figure labels."""
        return lab.cluster_label(self.cluster_counts(level, cid), self.letters)

    def cut_tree(self, level: int) -> tree.CutTree:
        """The tree above the cut at ``level``, its clusters as leaves."""
        unit_clusters = np.zeros(self.n_units, dtype=int)
        unit_clusters[self.unit_of_motion] = self.clusters(level)
        return tree.cut_tree(self.linkage, unit_clusters, self.n_clusters(level))

    def scaled(self, features: np.ndarray) -> np.ndarray:
        """Scaled vectors of complex features ``(N', K, 4)`` → ``(N', K*8)`` (model distance)."""
        return (as_real(features) - self.mean) * self.scale


def _validate(features: np.ndarray, labels: Sequence[str], ids: Sequence[str]) -> np.ndarray:
    feats = np.asarray(features)
    if feats.ndim != 3 or feats.shape[2] != N_HARMONICS or feats.shape[0] == 0:
        raise DataError(
            f"特徴量の形が正しくありません: {feats.shape}(動作数 × DOF 数 × 4 が必要)",
            f"features have shape {feats.shape}; expected (motions, DOFs, 4)",
        )
    if len(labels) != feats.shape[0] or len(ids) != feats.shape[0]:
        raise DataError(
            "動作数・ラベル数・ID 数が一致しません",
            f"{feats.shape[0]} motions but {len(labels)} labels and {len(ids)} ids",
        )
    if len(set(ids)) != len(ids):
        raise DataError("動作 ID が重複しています", "motion ids are not unique")
    if not np.all(np.isfinite(feats)):
        raise DataError("特徴量に非有限値があります", "features contain non-finite values")
    return feats


def build_model(features: np.ndarray, labels: Sequence[str], ids: Sequence[str], weighted: bool = True,
                method: str = "auto", content_hash: str = "", seed: int = 0) -> EmotionModel:
    """Build the emotion expression model.

    Parameters
    ----------
    features
        Complex, shape ``(N, K, 4)``: :func:`actorsh.model.features.gait_features` per motion.
    labels
        ``N`` class labels (``joy``/``sad``/``angry``/``fear`` or any other strings).
    ids
        ``N`` unique motion ids.
    weighted
        Weight each DOF's squared distance by ``F_k`` (the paper's System II).
    method
        ``"exact"`` (SciPy Ward), ``"rnn"`` (exact Ward without the distance matrix, see
        :mod:`actorsh.model.rnn`), ``"micro"`` (Ward over k-means micro-clusters, an
        approximation, see :mod:`actorsh.model.scale`) or ``"auto"``: SciPy up to
        :data:`~actorsh.model.scale.EXACT_MAX_MOTIONS` motions, ``"rnn"`` above.
    content_hash
        Stored with the model (see :mod:`actorsh.model.store`).
    seed
        Seeds the micro-clustering (the exact tree is deterministic).

    Returns
    -------
    EmotionModel
        Cuts into ``min(18, U)`` and ``min(72, U)`` clusters, ``U`` the number of linkage
        leaves (``N`` for the exact tree).
    """
    feats = _validate(features, labels, ids)
    labels_t = tuple(str(v) for v in labels)
    n, k = feats.shape[0], feats.shape[1]
    real = as_real(feats)
    mean, std = weights.column_stats(real)
    z = weights.standardise(real, mean, std)
    if weighted or len(set(labels_t)) >= 2:
        f_ratio = weights.variance_ratio(z, labels_t, k)  # raises with < 2 classes
    else:
        f_ratio = np.zeros(k)
    col_scale = weights.feature_scale(std, f_ratio if weighted else np.ones(k))
    used = col_scale > 0  # constant or zero-weight columns add nothing to any distance
    points = ((real - mean) * col_scale)[:, used]
    if points.shape[1] == 0:  # every motion identical (or every weight 0): all distances 0
        points = np.zeros((n, 1))
    if method == "auto":
        method = "rnn" if n > scale.EXACT_MAX_MOTIONS else "exact"
    if method in ("exact", "rnn"):
        link = tree.ward_linkage(points) if method == "exact" else rnn.rnn_ward_linkage(points)[0]
        unit = np.arange(n)
        unit_order = tree.leaf_order(link, n)
        motion_order = unit_order
    elif method == "micro":
        micro = scale.micro_ward(points, scale.micro_count(n, max(LEVELS)), seed=seed)
        link, unit, motion_order = micro.linkage, micro.unit_of_motion, micro.motion_order
        unit_order = tree.leaf_order(link, link.shape[0] + 1)
    else:
        raise ValueError(f"unknown method {method!r}")
    n_units = link.shape[0] + 1
    cuts = {}
    for level in LEVELS:
        flat = tree.cut(link, n_units, level)
        cuts[level] = tree.renumber_in_leaf_order(flat, unit_order)[unit]
    tree.check_nesting(cuts[72], cuts[18])
    for level in LEVELS:
        tree.check_contiguous(cuts[level][motion_order])
    return EmotionModel(
        ids=tuple(str(v) for v in ids), labels=labels_t, classes=lab.class_order(labels_t),
        weighted=bool(weighted), f_ratio=f_ratio, mean=mean, std=std, scale=col_scale,
        linkage=link, unit_of_motion=unit.astype(int), leaf_order=np.asarray(motion_order, dtype=int),
        cluster18=cuts[18], cluster72=cuts[72], method=method, content_hash=content_hash,
    )
