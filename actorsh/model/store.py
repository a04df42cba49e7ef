"""Model cache: one ``.npz`` per model, tagged with a hash of the inputs it was built from.

The file holds plain arrays only (no pickles). It is written atomically (``numpy.savez`` into
a temporary file in the same folder, fsync, ``os.replace``), so a reader sees the old cache
or the new one, never half of one. :func:`load_or_build` treats a missing, damaged, stale
(other hash, other format, other variant) cache alike: it builds the model again and tries
to store it; a cache it cannot write is no error either.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Sequence

import numpy as np

from actorsh.atomic import write_npz_atomic
from actorsh.errors import DataError, OutputError
from actorsh.model.emotion import EmotionModel, build_model

FORMAT_VERSION = 1
"""Bump whenever the file layout or the way a model is built changes."""

_ARRAYS = ("f_ratio", "mean", "std", "scale", "linkage", "unit_of_motion", "leaf_order", "cluster18", "cluster72")


class StaleCacheError(DataError):
    """The cache is intact but was built from other inputs (or by another version)."""


def content_hash(features: np.ndarray, labels: Sequence[str], ids: Sequence[str], extra: str = "") -> str:
    """SHA-256 of a corpus's features, labels and ids (and any ``extra`` text), hex."""
    digest = hashlib.sha256()
    feats = np.ascontiguousarray(np.asarray(features, dtype=np.complex128))
    digest.update(repr(feats.shape).encode())
    digest.update(feats.tobytes())
    for seq in (labels, ids):
        digest.update("\x1f".join(map(str, seq)).encode("utf-8"))
        digest.update(b"\x1e")
    digest.update(extra.encode("utf-8"))
    return digest.hexdigest()


def save_model(model: EmotionModel, path: str | os.PathLike[str]) -> Path:
    """Write ``model`` to ``path`` (``.npz``) atomically.

    Raises
    ------
    OutputError
        The folder cannot be created or written.
    """
    target = Path(path)
    arrays = {name: np.asarray(getattr(model, name)) for name in _ARRAYS}
    arrays.update(
        format=np.array(FORMAT_VERSION),
        ids=np.array(model.ids, dtype=str),
        labels=np.array(model.labels, dtype=str),
        classes=np.array(model.classes, dtype=str),
        weighted=np.array(model.weighted),
        method=np.array(model.method),
        content_hash=np.array(model.content_hash),
    )
    write_npz_atomic(target, "モデル", "the model", **arrays)
    return target


def _damaged(target: Path, why: str) -> DataError:
    return DataError(f"モデルのキャッシュ {target} が壊れています: {why}", f"model cache {target} is damaged: {why}")


def _check_consistent(target: Path, data: dict[str, np.ndarray]) -> None:
    n = data["ids"].shape[0]
    link = data["linkage"]
    n_units = link.shape[0] + 1 if n else 0
    d = data["mean"].shape[0]
    checks = [
        (data["labels"].shape == (n,), "labels"),
        (link.ndim == 2 and link.shape[1] == 4, "linkage"),
        (data["std"].shape == (d,) and data["scale"].shape == (d,), "scale"),
        (data["f_ratio"].ndim == 1 and d == 8 * data["f_ratio"].shape[0], "weights"),
        (all(data[k].shape == (n,) for k in ("unit_of_motion", "leaf_order", "cluster18", "cluster72")), "cuts"),
    ]
    for ok, what in checks:
        if not ok:
            raise _damaged(target, what)
    if n and not np.array_equal(np.sort(data["leaf_order"]), np.arange(n)):
        raise _damaged(target, "leaf order")
    unit = data["unit_of_motion"]
    if n and (unit.min() < 0 or unit.max() >= n_units):
        raise _damaged(target, "units")
    for level in (18, 72):
        cl = data[f"cluster{level}"]
        if n and (cl.min() != 1 or cl.max() > min(level, n_units)):
            raise _damaged(target, f"cut {level}")


def load_model(path: str | os.PathLike[str], expected_hash: str, weighted: bool | None = None) -> EmotionModel:
    """Read a model written by :func:`save_model`.

    Parameters
    ----------
    path
        The ``.npz`` file.
    expected_hash
        The inputs' hash the caller expects (compared with the stored tag).
    weighted
        When given, the stored variant must match too.

    Raises
    ------
    StaleCacheError
        Other hash, format version or variant.
    DataError
        Missing, unreadable or damaged file.
    """
    target = Path(path)
    try:
        with np.load(target, allow_pickle=False) as npz:
            data = {name: npz[name] for name in npz.files}
    except FileNotFoundError as exc:
        raise DataError(f"モデルのキャッシュ {target} がありません", f"model cache {target} does not exist") from exc
    except Exception as exc:  # any parse failure of a damaged file (zip, npy header, …)
        raise _damaged(target, str(exc) or type(exc).__name__) from exc
    try:
        return _model_from_arrays(target, data, expected_hash, weighted)
    except DataError:
        raise
    except Exception as exc:  # odd dtypes or shapes in a damaged file
        raise _damaged(target, str(exc) or type(exc).__name__) from exc


def _model_from_arrays(target: Path, data: dict[str, np.ndarray], expected_hash: str,
                       weighted: bool | None) -> EmotionModel:
    required = set(_ARRAYS) | {"format", "ids", "labels", "classes", "weighted", "method", "content_hash"}
    missing = required - data.keys()
    if missing:
        raise _damaged(target, "missing " + ", ".join(sorted(missing)))
    if int(data["format"]) != FORMAT_VERSION:
        raise StaleCacheError(f"モデルのキャッシュ {target} は古い形式です", f"model cache {target} has an old format")
    if str(data["content_hash"]) != expected_hash:
        raise StaleCacheError(f"モデルのキャッシュ {target} は別のデータのものです",
                              f"model cache {target} was built from other data")
    if weighted is not None and bool(data["weighted"]) != weighted:
        raise StaleCacheError(f"モデルのキャッシュ {target} は別の種類(重み)です",
                              f"model cache {target} is the other (weighted/unweighted) variant")
    _check_consistent(target, data)
    return EmotionModel(
        ids=tuple(data["ids"].tolist()), labels=tuple(data["labels"].tolist()),
        classes=tuple(data["classes"].tolist()), weighted=bool(data["weighted"]),
        f_ratio=data["f_ratio"], mean=data["mean"], std=data["std"], scale=data["scale"],
        linkage=data["linkage"], unit_of_motion=data["unit_of_motion"].astype(int),
        leaf_order=data["leaf_order"].astype(int), cluster18=data["cluster18"].astype(int),
        cluster72=data["cluster72"].astype(int), method=str(data["method"]),
        content_hash=str(data["content_hash"]),
    )


def load_or_build(features: np.ndarray, labels: Sequence[str], ids: Sequence[str], weighted: bool,
                  cache_path: str | os.PathLike[str], content_hash: str) -> EmotionModel:
    """The cached model if it matches ``content_hash`` and ``weighted``, else a fresh build.

    A fresh build is saved to ``cache_path``; when that fails (read-only install, full disk)
    the model is still returned.
    """
    try:
        return load_model(cache_path, content_hash, weighted=weighted)
    except DataError:
        pass
    model = build_model(features, labels, ids, weighted=weighted, content_hash=content_hash)
    try:
        save_model(model, cache_path)
    except OutputError:
        pass
    return model
