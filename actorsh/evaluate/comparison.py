"""The paper's comparison test (§4.1, Table 2): the found walk against 44 others.

The comparison walks are drawn from the system's own tree: **2 from each of the 18
clusters** plus **8 more from the found walk's own 18-cluster** (36 + 8 = 44), without
replacement and never the found walk itself. A cluster with fewer members gives what it has.
For a synthesised found walk the "own cluster" is that of the corpus walk it was made from
(its anchor), and the anchor may be drawn as a comparison walk.

For each comparison walk the user looks at both and says which is closer to the walk they
have in mind: two fresh noisy perceptions (:func:`~actorsh.evaluate.users.perceived_distance`);
the found walk wins when its perceived distance is smaller (a tie counts half).
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from actorsh.evaluate.users import SimulatedUser, perceived_distance

PER_CLUSTER = 2
OWN_EXTRA = 8


def comparison_walks(clusters18: Sequence[int], own: int, exclude: int | None, rng: np.random.Generator
                     ) -> list[int]:
    """The comparison walks (corpus indices): 2 per 18-cluster and 8 more from ``own``.

    Parameters
    ----------
    clusters18
        18-cluster id of every corpus walk.
    own
        The found walk's 18-cluster.
    exclude
        The found walk (never drawn), or ``None``.
    """
    ids = np.asarray(clusters18)
    chosen: list[int] = []
    for cluster in sorted(set(ids.tolist())):
        members = [int(i) for i in np.flatnonzero(ids == cluster) if i != exclude]
        take = min(PER_CLUSTER + (OWN_EXTRA if cluster == own else 0), len(members))
        chosen.extend(int(i) for i in rng.choice(members, size=take, replace=False))
    return chosen


def comparison_score(user: SimulatedUser, target: np.ndarray, found: np.ndarray, others: np.ndarray,
                     scale: np.ndarray, rng: np.random.Generator) -> tuple[float, int]:
    """Comparisons the found walk wins, and how many there were.

    Parameters
    ----------
    target, found
        ``(P,)`` properties of the imagined and the found walk.
    others
        ``(M, P)`` properties of the comparison walks.
    """
    m = int(others.shape[0])
    if m == 0:
        return 0.0, 0
    d_found = perceived_distance(user, target, np.repeat(found[None, :], m, axis=0), scale, rng)
    d_other = perceived_distance(user, target, others, scale, rng)
    wins = float(np.sum(d_found < d_other) + 0.5 * np.sum(d_found == d_other))
    return wins, m
