"""An imported library on disk, and :class:`Library`, the view the shell uses.

Folder layout (every file written atomically; the manifest last, so a reader that finds a
manifest finds the files it names)::

    CORPUS/
      manifest.json          clips: id, source, label, basic, frames, fps, cycles, seam, rig …
      features.npz           ids, labels, basics, features (N, 40, 4) complex, alignment
      model-weighted.npz     EmotionModel caches (actorsh.model.store format)
      model-unweighted.npz
      clips/ID.bvh           normalised clip, source skeleton, actorsh layout
      clips/ID.actorsh.bvh   the same walk retargeted onto actorsh's own skeleton
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from actorsh.atomic import write_npz_atomic, write_text_atomic
from actorsh.bvh import BvhDocument, format_bvh, read_bvh
from actorsh.errors import DataError, UsageError, os_reason
from actorsh.library.clips import loop_document
from actorsh.model import EmotionModel, content_hash, load_or_build

FORMAT = 1
MANIFEST = "manifest.json"
FEATURES = "features.npz"
CLIP_DIR = "clips"
MODEL_FILES = {True: "model-weighted.npz", False: "model-unweighted.npz"}
HASH_TAG = "actorsh-library/1"
"""Extra text of the models' content hash (changes when features are computed differently)."""
SKELETONS = ("source", "actorsh")


def library_hash(features: np.ndarray, labels: Sequence[str], ids: Sequence[str]) -> str:
    """The content hash the library's models are tagged with."""
    return content_hash(features, labels, ids, extra=HASH_TAG)


def save_npz_atomic(path: Path, **arrays: np.ndarray) -> Path:
    """``numpy.savez`` to ``path`` atomically (temporary file, fsync, rename)."""
    return write_npz_atomic(path, **arrays)


def clip_paths(clip_id: str) -> dict[str, str]:
    """Relative paths of a clip's two BVH files, by skeleton."""
    return {"source": f"{CLIP_DIR}/{clip_id}.bvh", "actorsh": f"{CLIP_DIR}/{clip_id}.actorsh.bvh"}


def write_library(out: Path, manifest: dict[str, Any], features: np.ndarray, alignment: np.ndarray,
                  documents: dict[str, dict[str, BvhDocument]], curves: Sequence[np.ndarray]) -> None:
    """Write a whole library folder (clips, features, models, then the manifest).

    Parameters
    ----------
    out
        The folder (created if needed).
    manifest
        JSON-ready dict with a ``clips`` list (each with ``id``, ``label``, ``basic``).
    features
        Complex, shape ``(N, 40, 4)`` in manifest order.
    alignment
        Shape ``(21, 3, 3)``: the rig's per-joint alignment (kept for reproducibility).
    documents
        Clip id → skeleton (``"source"``/``"actorsh"``) → document.
    curves
        Per clip, its retargeted DOF curves over the whole cycles ``(M_i, 40)`` as measured
        (before the loop closing of the clip files).
    """
    clips = manifest["clips"]
    ids = [clip["id"] for clip in clips]
    labels = [clip["label"] for clip in clips]
    for clip_id in ids:
        for skeleton, rel in clip_paths(clip_id).items():
            write_text_atomic(out / rel, format_bvh(documents[clip_id][skeleton]))
    tag = library_hash(features, labels, ids)
    save_npz_atomic(
        out / FEATURES, format=np.array(FORMAT), ids=np.array(ids, dtype=str), labels=np.array(labels, dtype=str),
        basics=np.array([clip["basic"] or "" for clip in clips], dtype=str),
        features=np.asarray(features, dtype=np.complex128), alignment=alignment, content_hash=np.array(tag),
        curves=np.concatenate(curves), curve_offsets=np.cumsum([0] + [len(c) for c in curves]),
    )
    for weighted, name in MODEL_FILES.items():
        load_or_build(features, labels, ids, weighted, out / name, tag)
    manifest = dict(manifest, format=FORMAT, content_hash=tag)
    write_text_atomic(out / MANIFEST, json.dumps(manifest, ensure_ascii=False, indent=1) + "\n")
    keep = {Path(rel).name for clip_id in ids for rel in clip_paths(clip_id).values()}
    for stale in (out / CLIP_DIR).glob("*.bvh"):
        if stale.name not in keep:
            try:
                stale.unlink()
            except OSError:
                pass


@dataclass(frozen=True)
class Library:
    """An imported BVH library: clips, labels, features and the two models.

    Attributes
    ----------
    path
        The library folder.
    manifest
        The parsed ``manifest.json``.
    features
        Complex, shape ``(N, 40, 4)``: DC and harmonics 1–3 of the 40 DOFs per clip.
    """

    path: Path
    manifest: dict[str, Any]
    features: np.ndarray

    @property
    def clips(self) -> list[dict[str, Any]]:
        """Manifest entry per clip, in library order."""
        return list(self.manifest["clips"])

    @property
    def ids(self) -> tuple[str, ...]:
        """Clip ids."""
        return tuple(clip["id"] for clip in self.manifest["clips"])

    @property
    def labels(self) -> tuple[str, ...]:
        """Each clip's label (the model's classes)."""
        return tuple(clip["label"] for clip in self.manifest["clips"])

    @property
    def basics(self) -> tuple[str | None, ...]:
        """Each clip's basic emotion (``joy``/``sad``/``angry``/``fear``) or None."""
        return tuple(clip["basic"] or None for clip in self.manifest["clips"])

    @property
    def rig(self) -> str:
        """Name of the source rig."""
        return str(self.manifest.get("rig", ""))

    @property
    def content_hash(self) -> str:
        """Hash the models are tagged with."""
        return str(self.manifest["content_hash"])

    def clip(self, clip_id: str) -> dict[str, Any]:
        """The manifest entry of one clip.

        Raises
        ------
        UsageError
            Unknown id.
        """
        for clip in self.manifest["clips"]:
            if clip["id"] == clip_id:
                return dict(clip)
        raise UsageError(f"ライブラリに {clip_id!r} はありません", f"no clip {clip_id!r} in the library")

    def with_basic(self, basic: str) -> list[str]:
        """Ids of the clips whose basic emotion is ``basic``."""
        return [clip["id"] for clip in self.manifest["clips"] if clip["basic"] == basic]

    def model(self, weighted: bool = True) -> EmotionModel:
        """The Ward model over the clips (classes = labels); the cache is rebuilt if stale."""
        return load_or_build(self.features, self.labels, self.ids, bool(weighted),
                             self.path / MODEL_FILES[bool(weighted)], self.content_hash)

    def dof_curves(self, clip_id: str) -> np.ndarray:
        """A clip's 40 DOF curves over its whole cycles as retargeted, shape ``(M, 40)`` degrees."""
        index = self.ids.index(self.clip(clip_id)["id"])
        with np.load(self.path / FEATURES, allow_pickle=False) as npz:
            start, stop = npz["curve_offsets"][index:index + 2]
            return npz["curves"][start:stop]

    def clip_document(self, clip_id: str, loops: int = 1, skeleton: str = "source") -> BvhDocument:
        """A clip as a document, looped ``loops`` times (see :func:`loop_document`).

        Parameters
        ----------
        clip_id
            Clip id.
        loops
            Passes through the clip's whole cycles, ≥ 1.
        skeleton
            ``"source"`` (the captured skeleton) or ``"actorsh"`` (retargeted onto ours).
        """
        if skeleton not in SKELETONS:
            raise UsageError(f"skeleton は source か actorsh です（{skeleton!r}）",
                             f"skeleton must be 'source' or 'actorsh', not {skeleton!r}")
        if not isinstance(loops, int) or loops < 1:
            raise UsageError(f"ループ回数は 1 以上の整数です（{loops!r}）", f"loops must be an integer ≥ 1, not {loops!r}")
        entry = self.clip(clip_id)
        doc = read_bvh(self.path / clip_paths(clip_id)[skeleton])
        key = "displacement" if skeleton == "source" else "actorsh_displacement"
        return loop_document(doc, np.asarray(entry[key], dtype=float), loops)

    def clip_bvh(self, clip_id: str, loops: int = 1, skeleton: str = "source") -> str:
        """BVH text of a clip looped ``loops`` times, in actorsh's layout (validator clean)."""
        return format_bvh(self.clip_document(clip_id, loops, skeleton))


def load_library(path: str | os.PathLike[str]) -> Library:
    """Open a library folder written by ``actorsh corpus import``.

    Raises
    ------
    DataError
        Missing or damaged manifest or features, or features that do not match the manifest.
    """
    folder = Path(path)
    manifest_path = folder / MANIFEST
    try:
        manifest = json.loads(manifest_path.read_text(encoding="utf-8"))
    except FileNotFoundError as exc:
        raise DataError(f"{folder} は取り込んだライブラリではありません（{MANIFEST} がありません）",
                        f"{folder} is not an imported library (no {MANIFEST})") from exc
    except OSError as exc:
        raise DataError(f"{manifest_path} を読めません: {os_reason(exc)}", f"cannot read {manifest_path}: {os_reason(exc)}",
                        ) from exc
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise DataError(f"{manifest_path} が壊れています: {exc}", f"{manifest_path} is damaged: {exc}") from exc
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT or not isinstance(manifest.get("clips"), list):
        raise DataError(f"{manifest_path} は対応していない形式です", f"{manifest_path} has an unsupported format")
    try:
        with np.load(folder / FEATURES, allow_pickle=False) as npz:
            features = npz["features"]
            stored_ids = tuple(npz["ids"].tolist())
    except Exception as exc:  # missing file or any damage of the npz
        raise DataError(f"{folder / FEATURES} を読めません: {exc}", f"cannot read {folder / FEATURES}: {exc}") from exc
    library = Library(folder, manifest, features)
    if stored_ids != library.ids or features.shape != (len(library.ids), 40, 4):
        raise DataError(f"{folder} の特徴量と目録が一致しません（取り込み直してください）",
                        f"features and manifest of {folder} do not match (import again)")
    return library
