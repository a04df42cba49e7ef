"""Targets from real motion capture: the walks of a BVH library, shown to the person as a clip.

``actorsh eval --target-library DIR`` takes the options of ``actorsh corpus import``
(``--label-pattern RE`` | ``--labels CSV``, ``--basic-map L=joy,…``, ``--rig``) and runs the
library code itself (:mod:`actorsh.library`): a folder of BVH files is imported once into the
person's cache folder (keyed on the files' names, sizes and times and on the options) and
reused; a folder that already is an imported library (``manifest.json``) is opened as it is.

Each clip, retargeted onto actorsh's skeleton, becomes one :class:`~actorsh.evaluate.targets.Target`
of kind ``mocap``: its visible properties are measured on the retargeted motion as a shown walk's are:
over two whole cycles (the median over the clip's two-cycle windows,
:func:`~actorsh.evaluate.percept.clip_properties`). Its basic emotion is the library's (or
``--basic-map``'s); its word is ``None`` — the person names what they see
(:func:`actorsh.evaluate.people.word_for_clip`).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np

from actorsh.evaluate.percept import clip_properties, walk_seconds
from actorsh.evaluate.targets import Target
from actorsh.motion import gait

CACHE_FOLDER = "eval-mocap"


@dataclass(frozen=True)
class MocapSource:
    """Where the motion-capture targets come from (the options of ``corpus import``)."""

    directory: Path
    label_pattern: str | None = None
    labels_csv: Path | None = None
    basic_map: Mapping[str, str] = field(default_factory=dict)
    rig: str | None = None

    def key(self) -> str:
        """Hash of the files (relative names, sizes, modification times) and the options."""
        digest = hashlib.sha256()
        for path in sorted(self.directory.rglob("*")):
            if path.is_file() and path.suffix.lower() in (".bvh", ".csv"):
                stat = path.stat()
                digest.update(f"{path.relative_to(self.directory).as_posix()}|{stat.st_size}|{stat.st_mtime_ns}\n".encode())
        labels = self.labels_csv.read_bytes() if self.labels_csv is not None else b""
        digest.update(repr((self.label_pattern, hashlib.sha256(labels).hexdigest(), self.rig)).encode())
        from actorsh.model.source import generator_version

        digest.update(generator_version().encode())
        return digest.hexdigest()[:20]


def open_library(source: MocapSource, progress: Callable[[str], None] | None = None) -> Any:
    """The :class:`~actorsh.library.store.Library` of a source, imported into the cache if needed.

    Raises
    ------
    UsageError, DataError
        As ``actorsh corpus import`` does (no folder, no BVH file, a pattern matching nothing …).
    """
    from actorsh.library import load_library
    from actorsh.library.importer import import_library
    from actorsh.library.store import MANIFEST

    if (source.directory / MANIFEST).is_file():
        return load_library(source.directory)
    from actorsh.model.source import user_cache_dir

    if source.label_pattern is None and source.labels_csv is None:
        from actorsh.errors import UsageError

        raise UsageError("--target-library の BVH フォルダには --label-pattern か --labels が必要です",
                         "a --target-library folder of BVH files needs --label-pattern or --labels")
    folder = user_cache_dir() / CACHE_FOLDER / source.key()
    try:
        return load_library(folder)
    except Exception:  # noqa: BLE001 — not imported yet, or damaged: import again
        pass
    folder.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=".import-", dir=folder.parent))
    try:
        import_library(source.directory, work / "library", labels_csv=source.labels_csv,
                       label_pattern=source.label_pattern, rig=source.rig, basic_map=dict(source.basic_map),
                       progress=progress)
        shutil.rmtree(folder, ignore_errors=True)
        os.replace(work / "library", folder)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return load_library(folder)


def clip_motion(library: Any, clip: Mapping[str, Any]) -> gait.Motion:
    """A library clip on actorsh's skeleton as a :class:`~actorsh.motion.gait.Motion` of whole cycles.

    The phase rises by one per cycle between the clip's cycle starts; stance is not known
    (no visible property uses it).
    """
    doc = library.clip_document(str(clip["id"]), loops=1, skeleton="actorsh")
    euler, root = doc.rotations_deg(), doc.root_positions()
    starts = np.asarray(clip["cycle_starts"], dtype=float)
    frames = euler.shape[0]
    phase = np.interp(np.arange(frames), starts, np.arange(starts.size, dtype=float))
    return gait.Motion(euler=euler, root_positions=root, fps=float(clip["fps"]), phase=phase,
                       stance=np.zeros((frames, 2), dtype=bool), cycle_starts=starts[:-1].astype(int))


def mocap_targets(library: Any, basic_map: Mapping[str, str] | None = None) -> list[Target]:
    """One target per clip: measured on its retargeted motion; basic from the library or ``basic_map``."""
    mapping = dict(basic_map or {})
    out = []
    for clip in library.clips:
        motion = clip_motion(library, clip)
        basic = clip.get("basic") or mapping.get(str(clip["label"])) or None
        out.append(Target("mocap", f"mocap:{clip['id']}", basic, None, clip_properties(motion), walk_seconds(motion),
                          clip=str(clip["id"]), label=str(clip["label"])))
    return out


def assign_clips(clips: list[Target], n_users: int, n_targets: int, seed_sequence: np.random.SeedSequence
                 ) -> list[list[Target]]:
    """``n_targets`` clips for each person: a random order of all clips, without repeats until
    every clip was used (then a new order)."""
    rng = np.random.default_rng(seed_sequence)
    out = []
    for _ in range(n_users):
        picks: list[Target] = []
        while len(picks) < n_targets:
            picks.extend(clips[i] for i in rng.permutation(len(clips)))
        out.append(picks[:n_targets])
    return out
