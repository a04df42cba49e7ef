"""``corpus import``: a folder of BVH walks of one skeleton → an actorsh library folder.

Pure steps live in :mod:`~actorsh.library.rigs`, :mod:`~actorsh.library.cycles`,
:mod:`~actorsh.library.retarget` and :mod:`~actorsh.library.clips`; this module reads the
files, runs the steps per clip, keeps going when one file is bad, and hands everything to
:func:`~actorsh.library.store.write_library`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from typing import Callable, Mapping

import numpy as np

from actorsh.bvh import BvhDocument, document_from_arrays, read_bvh
from actorsh.errors import DataError, UsageError
from actorsh.model.features import gait_features
from actorsh.i18n import tr
from actorsh.library import labels as lab
from actorsh.library.clips import Clip, angle_deg, close_loop, normalise_clip, safe_name
from actorsh.library.cycles import CycleRange, contact_heights, find_cycles, trim_for_loop
from actorsh.library.retarget import J, SourcePose, calibrate, retarget, source_pose
from actorsh.library.rigs import RigMap, Resolution, detect_rig, load_rig, resolve
from actorsh.library.store import clip_paths, write_library
from actorsh.motion import skeleton


@dataclass(frozen=True)
class Skipped:
    """A file that was not imported and why (both languages)."""

    source: str
    ja: str
    en: str

    @property
    def message(self) -> str:
        """The reason in the current language."""
        return tr(self.ja, self.en)


@dataclass
class ImportReport:
    """What an import did.

    Attributes
    ----------
    out
        The library folder written.
    rig
        Name of the rig used.
    clips
        Manifest entries of the imported clips.
    skipped
        Files left out, with reasons.
    """

    out: Path
    rig: str
    clips: list[dict] = field(default_factory=list)
    skipped: list[Skipped] = field(default_factory=list)


@dataclass
class _Candidate:
    relative: PurePosixPath
    label: lab.Label
    doc: BvhDocument
    resolution: Resolution
    pose: SourcePose
    cycles: CycleRange


def list_bvh_files(directory: Path) -> list[Path]:
    """BVH files under ``directory`` (recursive, any case of ``.bvh``), sorted.

    Raises
    ------
    DataError
        ``directory`` is missing or not a folder, or it holds no BVH file.
    """
    if not directory.is_dir():  # a missing or unreadable input is a data error (exit 3), as everywhere
        if not directory.exists():
            raise DataError(f"{directory} がありません（BVH ファイルのフォルダを指定してください）",
                            f"{directory} does not exist (give the folder of BVH files)")
        raise DataError(f"{directory} はフォルダではありません", f"{directory} is not a folder")
    files = sorted(path for path in directory.rglob("*") if path.is_file() and path.suffix.lower() == ".bvh")
    if not files:
        raise DataError(f"{directory} に BVH ファイルがありません", f"no BVH files in {directory}")
    return files


def assign_labels(files: list[Path], directory: Path, table: Mapping[str, lab.Label] | None,
                  pattern: re.Pattern[str] | None, basic_map: Mapping[str, str]) -> tuple[dict[Path, lab.Label], list[Skipped]]:
    """Label every file from the CSV table or the file-name pattern.

    Raises
    ------
    UsageError
        The pattern matches no file name, the table names none of the files, or
        ``basic_map`` names a label no file has.
    """
    labelled: dict[Path, lab.Label] = {}
    skipped: list[Skipped] = []
    for path in files:
        relative = PurePosixPath(path.relative_to(directory).as_posix())
        if table is not None:
            label = lab.label_for(relative, table)
        else:
            assert pattern is not None
            text = lab.label_from_name(pattern, path.name)
            label = lab.Label(text) if text else None
        if label is None:
            skipped.append(Skipped(str(relative), "ラベルがありません", "no label"))
            continue
        labelled[path] = lab.Label(label.label, label.basic or basic_map.get(label.label))
    if not labelled:
        if pattern is not None:
            raise UsageError(
                f"--label-pattern {pattern.pattern!r} はどのファイル名にも合いません（例: {files[0].name}）",
                f"--label-pattern {pattern.pattern!r} matches none of the file names (e.g. {files[0].name})",
            )
        raise UsageError("ラベル CSV にこのフォルダのファイルが 1 つもありません",
                         f"the label CSV names none of the files in {directory}")
    unknown = sorted(set(basic_map) - {label.label for label in labelled.values()})
    if unknown:
        known = ", ".join(sorted({label.label for label in labelled.values()}))
        raise UsageError(f"--basic-map のラベル {', '.join(unknown)} はありません（ラベル: {known}）",
                         f"--basic-map names labels no file has: {', '.join(unknown)} (labels: {known})")
    return labelled, skipped


def _cycles_of(pose: SourcePose, fps: float) -> CycleRange:
    p = pose.positions
    left = contact_heights(p, J["LeftFoot"], J["LeftToeBase"])
    right = contact_heights(p, J["RightFoot"], J["RightToeBase"])
    return find_cycles(left, right, p[:, J["Hips"]][:, [0, 2]], fps)


def pose_seam(pose: SourcePose, first: int, end: int) -> float:
    """RMS angle (°) between the mapped joints' poses at frames ``end`` and ``first``.

    Each joint's rotation relative to its mapped parent (the pelvis: its world rotation, so a
    change of heading counts as well).
    """
    relative = pose.rotations[[first, end]].copy()
    for j, parent in enumerate(skeleton.PARENTS):
        if parent >= 0:
            relative[:, j] = np.swapaxes(pose.rotations[[first, end], parent], -1, -2) @ pose.rotations[[first, end], j]
    return float(np.sqrt(np.mean(angle_deg(relative[1], relative[0]) ** 2)))


def _leg_length(pose: SourcePose) -> float:
    """Mean thigh + shank length of the source, in its units."""
    p = pose.positions
    total = 0.0
    for side in ("Left", "Right"):
        thigh = np.linalg.norm(p[:, J[f"{side}Leg"]] - p[:, J[f"{side}UpLeg"]], axis=1)
        shank = np.linalg.norm(p[:, J[f"{side}Foot"]] - p[:, J[f"{side}Leg"]], axis=1)
        total += float(np.mean(thigh + shank))
    return total / 2.0


def _ours_document(euler: np.ndarray, root: np.ndarray, frame_time: float) -> BvhDocument:
    return document_from_arrays(
        names=skeleton.JOINT_NAMES, parents=skeleton.PARENTS, offsets=skeleton.OFFSETS,
        rotations_deg=euler, root_positions=root, frame_time=frame_time,
        end_sites=[joint.end_site for joint in skeleton.JOINTS],
    )


def import_library(directory: str | Path, out: str | Path, *, labels_csv: str | Path | None = None,
                   label_pattern: str | None = None, rig: str | None = None,
                   basic_map: Mapping[str, str] | None = None,
                   progress: Callable[[str], None] | None = None,
                   steps: Callable[[int, int], None] | None = None) -> ImportReport:
    """Import a BVH library (see ``docs/library.md``).

    Parameters
    ----------
    directory
        Folder of BVH walks of one skeleton (searched recursively).
    out
        Library folder to write (created; an earlier import there is replaced).
    labels_csv, label_pattern
        Exactly one: a CSV with ``file,label[,basic]`` or a regular expression whose first
        group (or whole match) in the file name is the label.
    rig
        A shipped rig name or a mapping TSV; default: detected from the joint names.
    basic_map
        Label → basic emotion (``joy``/``sad``/``angry``/``fear``).
    progress
        Called with a line of text per file (e.g. to print it).
    steps
        Called as ``steps(done, total)``: each labelled file is read, then retargeted
        (``total`` = 2 × files), then the models are built (one more step).

    Returns
    -------
    ImportReport

    Raises
    ------
    UsageError
        Bad options, unknown rig, a pattern matching nothing.
    DataError
        No BVH file, no file importable, fewer than two distinct labels.
    """
    if (labels_csv is None) == (label_pattern is None):
        raise UsageError("--labels CSV か --label-pattern REGEX のどちらか一方を指定してください",
                         "give exactly one of --labels CSV and --label-pattern REGEX")
    folder, target = Path(directory), Path(out)
    say = progress or (lambda line: None)
    files = list_bvh_files(folder)
    table = lab.read_label_csv(labels_csv) if labels_csv is not None else None
    pattern = lab.compile_pattern(label_pattern) if label_pattern is not None else None
    rig_map: RigMap | None = load_rig(rig) if rig is not None else None
    labelled, skipped = assign_labels(files, folder, table, pattern, dict(basic_map or {}))

    candidates: list[_Candidate] = []
    total, done = 2 * len(labelled) + 1, 0
    step = steps or (lambda done, total: None)
    for path in files:
        if path not in labelled:
            continue
        done += 1
        step(done, total)
        relative = PurePosixPath(path.relative_to(folder).as_posix())
        try:
            doc = read_bvh(path)
            if rig_map is None:
                resolution = detect_rig(doc.names)
                rig_map = resolution.rig
                say(tr(f"リグ: {rig_map.name}", f"rig: {rig_map.name}"))
            else:
                resolution = resolve(rig_map, doc.names)
            if not resolution.complete:
                raise DataError(
                    f"{relative}: リグ {rig_map.name} の関節がありません: {', '.join(resolution.missing)}",
                    f"{relative}: joints of rig {rig_map.name} missing: {', '.join(resolution.missing)}",
                )
            if doc.n_frames < 3:
                raise DataError(f"{relative}: フレームが {doc.n_frames} しかありません",
                                f"{relative}: only {doc.n_frames} frames")
            pose = source_pose(doc, resolution)
            cycles = _cycles_of(pose, doc.fps)
            cycles = CycleRange(trim_for_loop(cycles.starts, lambda a, b: pose_seam(pose, a, b)),
                                cycles.foot, cycles.onsets)
            if cycles.n_cycles < 1:
                raise DataError(
                    f"{relative}: 完全な歩行周期が 1 つもありません（{cycles.foot}足の接地 {cycles.onsets.size} 回）",
                    f"{relative}: fewer than one whole gait cycle ({cycles.onsets.size} {cycles.foot}-foot landings found)",
                )
        except DataError as exc:
            skipped.append(Skipped(str(relative), exc.ja, exc.en))
            say(tr(f"  × {exc.ja}", f"  x {exc.en}"))
            continue
        candidates.append(_Candidate(relative, labelled[path], doc, resolution, pose, cycles))
    if not candidates:
        raise DataError("取り込めるファイルがありませんでした", "no file could be imported") if not skipped else DataError(
            "取り込めるファイルがありませんでした:\n" + "\n".join(f"  {s.source}: {s.ja}" for s in skipped),
            "no file could be imported:\n" + "\n".join(f"  {s.source}: {s.en}" for s in skipped),
        )
    distinct = {c.label.label for c in candidates}
    if len(distinct) < 2:
        raise DataError(f"ラベルが 1 種類（{', '.join(distinct)}）しかありません。重み F_k には 2 種類以上必要です",
                        f"only one label ({', '.join(distinct)}); the weights F_k need at least two")

    assert rig_map is not None
    alignment = calibrate([c.pose for c in candidates])
    taken: set[str] = set()
    entries, features, documents, all_curves = [], [], {}, []
    done = len(labelled)  # skipped files have no second step
    for c in candidates:
        done += 1
        step(done, total)
        clip_id = safe_name(c.relative.stem, taken)
        first, end = c.cycles.first, c.cycles.end
        moved = retarget(c.pose, alignment, first, end)
        curves = moved.dof_curves()
        features.append(gait_features(curves, c.cycles.starts))
        all_curves.append(curves[first:end])
        clip: Clip = normalise_clip(c.doc, c.resolution, moved.heading, first, end)
        scale = (skeleton.THIGH_LENGTH + skeleton.SHANK_LENGTH) / max(_leg_length(c.pose), 1e-9)
        ours_root = moved.root_positions * scale
        ours_channels = close_loop(np.concatenate([ours_root[first:end + 1], moved.euler[first:end + 1].reshape(end - first + 1, -1)], axis=1))
        ours_channels[:, [0, 2]] = ours_root[first:end, [0, 2]]
        ours = _ours_document(ours_channels[:, 3:].reshape(end - first, -1, 3), ours_channels[:, :3], c.doc.frame_time)
        ours_disp = (ours_root[end] - ours_root[first]) * np.array([1.0, 0.0, 1.0])
        documents[clip_id] = {"source": clip.document, "actorsh": ours}
        entry = {
            "id": clip_id, "source": str(c.relative), "label": c.label.label, "basic": c.label.basic or None,
            "frames": end - first, "source_frames": c.doc.n_frames, "fps": round(c.doc.fps, 6),
            "cycle_first": first, "cycle_end": end, "cycles": c.cycles.n_cycles,
            "cycle_starts": [int(s - first) for s in c.cycles.starts], "foot": c.cycles.foot,
            "rig": rig_map.name, "seam_deg": round(clip.seam_deg, 4), "seam_max_deg": round(clip.seam_max_deg, 4),
            "displacement": [round(float(v), 6) for v in clip.displacement],
            "actorsh_displacement": [round(float(v), 6) for v in ours_disp],
            "files": clip_paths(clip_id), "notes": list(clip.notes),
        }
        entries.append(entry)
        say(f"  {c.relative}: {c.label.label}, {c.cycles.n_cycles} cycles [{first}, {end}), seam {clip.seam_deg:.2f}°")
    manifest = {
        "kind": "actorsh-library", "rig": rig_map.name,
        "rig_map": {ours: theirs for ours, theirs in candidates[0].resolution.joints.items()},
        "source": str(folder.resolve()), "dofs": list(skeleton.DOF_NAMES), "clips": entries,
        "skipped": [{"source": s.source, "reason": s.en} for s in skipped],
    }
    write_library(target, manifest, np.stack(features), alignment, documents, all_curves)
    step(total, total)
    return ImportReport(target, rig_map.name, entries, skipped)
