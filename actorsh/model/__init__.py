"""The emotion expression model (paper §2.2): weights F_k, Ward tree, 18/72 cuts, labels.

Modules, one job each:

* :mod:`~actorsh.model.weights` — standardisation and the variance ratio ``F_k``
* :mod:`~actorsh.model.tree` — exact Ward, cuts, leaf-order numbering, the tree above a cut
* :mod:`~actorsh.model.rnn` — the exact Ward tree without a distance matrix (large corpora)
* :mod:`~actorsh.model.scale` — Ward over weighted points; the k-means micro-cluster approximation
* :mod:`~actorsh.model.labels` — class letters and the paper's 2/3–1/3 label rule
* :mod:`~actorsh.model.emotion` — :class:`EmotionModel` and :func:`build_model`
* :mod:`~actorsh.model.store` — the ``.npz`` cache
* :mod:`~actorsh.model.render` — text / SVG / JSON views used by ``actorsh model``

Features come from :mod:`actorsh.model.features`.
"""

from __future__ import annotations

from actorsh.model.emotion import LEVELS, EmotionModel, build_model
from actorsh.model.store import StaleCacheError, content_hash, load_model, load_or_build, save_model

__all__ = [
    "LEVELS", "EmotionModel", "build_model", "default_model",
    "StaleCacheError", "content_hash", "load_model", "load_or_build", "save_model",
]


def default_model(weighted: bool) -> EmotionModel:
    """The model of the shipped corpus (weighted = System II, unweighted = System I).

    Every command obtains the shipped model through this one function. It is read from the
    cache shipped in ``data/`` (≈ 1 ms) or the person's cache folder; a missing,
    damaged or stale cache is rebuilt (≈ 1.5 s) into the person's cache folder
    (:mod:`actorsh.model.source`). Memoised per process.

    Raises
    ------
    DataError
        When the shipped corpus or lexicon is missing or damaged.
    """
    from actorsh.model.source import shipped_model

    return shipped_model(bool(weighted))
