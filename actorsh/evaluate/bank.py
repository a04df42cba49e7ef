"""Visible properties of the walks a study shows: corpus walks (cached) and synthesised ones.

Every walk a study measures — corpus walks, targets, walks a policy synthesised — is
generated the same way: :data:`MEASURE_CYCLES` gait cycles at :data:`MEASURE_FPS` frames
per second (20 fps: the properties differ from 30 fps by about 1 % of a value, far below
their spread, and a walk is made and measured in ≈ 14 ms instead of ≈ 23 ms; a study
measures thousands). The 450 corpus walks are measured once and cached on disk in the
person's cache folder (``eval-properties.npz``, keyed like the model caches: corpus, lexicon
and generator version, and the measuring settings), so a study starts in milliseconds. A
walk synthesised by a policy (an index ≥ N) is generated and measured on demand.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np

from actorsh.corpus.walks import walk_motion
from actorsh.evaluate.percept import WINDOW_CYCLES, PROPERTIES, property_scale, visible_properties, walk_seconds
from actorsh.motion import gait

CACHE_FILE = "eval-properties.npz"
CACHE_FORMAT = 2
MEASURE_CYCLES = WINDOW_CYCLES
MEASURE_FPS = 20.0


def measure_walks(walks: Any) -> tuple[np.ndarray, np.ndarray]:
    """Properties ``(N, P)`` and cycle seconds ``(N,)`` of corpus walks."""
    props, seconds = [], []
    for walk in walks:
        motion = walk_motion(walk, MEASURE_CYCLES, MEASURE_FPS)
        props.append(visible_properties(motion))
        seconds.append(walk_seconds(motion))
    return np.array(props).reshape(-1, len(PROPERTIES)), np.array(seconds)


def _load(path: Path, key: str, n: int) -> tuple[np.ndarray, np.ndarray] | None:
    try:
        with np.load(path, allow_pickle=False) as npz:
            if str(npz["key"]) != key or int(npz["format"]) != CACHE_FORMAT:
                return None
            props, seconds = npz["properties"], npz["seconds"]
    except Exception:  # noqa: BLE001 — missing or damaged: measure again
        return None
    if props.shape != (n, len(PROPERTIES)) or seconds.shape != (n,) or not np.all(np.isfinite(props)):
        return None
    return props, seconds


def _save(path: Path, key: str, props: np.ndarray, seconds: np.ndarray) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        with os.fdopen(fd, "wb") as handle:
            np.savez(handle, properties=props, seconds=seconds, key=np.array(key), format=np.array(CACHE_FORMAT))
        os.replace(tmp, path)
    except OSError:
        pass  # a cache that cannot be written is not an error


def corpus_properties(corpus: Any, key: str | None = None, cache_dir: Path | None = None
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Properties and cycle seconds of every corpus walk, from the cache when valid.

    Parameters
    ----------
    corpus
        The :class:`~actorsh.corpus.walks.Corpus`.
    key
        Cache key (``None``: no disk cache).
    cache_dir
        Folder of the cache (default: the person's cache folder).
    """
    if key is not None:
        from actorsh.model.source import user_cache_dir

        path = (cache_dir or user_cache_dir()) / CACHE_FILE
        cached = _load(path, key + ":" + ",".join(PROPERTIES), len(corpus.walks))
        if cached is not None:
            return cached
    props, seconds = measure_walks(corpus.walks)
    if key is not None:
        _save(path, key + ":" + ",".join(PROPERTIES), props, seconds)
    return props, seconds


class WalkBank:
    """Properties of any walk a policy presents.

    Parameters
    ----------
    properties, seconds
        Of the corpus walks (index ``0 … N−1``).
    synthesised
        ``index → (params, seed)`` for indices ≥ N (the policy's synthesised walks), or ``None``.
    """

    def __init__(self, properties: np.ndarray, seconds: np.ndarray) -> None:
        self.properties = properties
        self.seconds = seconds
        self.scale = property_scale(properties)
        self._extra: dict[tuple[Any, ...], tuple[np.ndarray, float]] = {}

    @property
    def n_corpus(self) -> int:
        """``N``."""
        return int(self.properties.shape[0])

    def of(self, index: int, synthesised: Callable[[int], tuple[Mapping[str, float], int]] | None = None
           ) -> tuple[np.ndarray, float]:
        """Properties ``(P,)`` and cycle seconds of walk ``index``."""
        if index < self.n_corpus:
            return self.properties[index], float(self.seconds[index])
        if synthesised is None:
            raise IndexError(f"walk {index} is not a corpus walk and no policy synthesised it")
        params, seed = synthesised(index)
        key = (tuple(sorted(params.items())), int(seed))
        found = self._extra.get(key)
        if found is None:
            motion = gait.generate(dict(params), cycles=MEASURE_CYCLES, fps=MEASURE_FPS, seed=int(seed))
            found = self._extra[key] = (visible_properties(motion), walk_seconds(motion))
        return found
