"""Normalised clips: a captured walk trimmed to whole cycles in actorsh's BVH layout.

The source skeleton is kept (its offsets, its rest pose, every joint below the pelvis), but:

* the pelvis becomes the ROOT ``Hips`` with OFFSET 0 and 6 channels: any static parent above
  it (``joint_Root``) is folded into its world transform; joints outside the pelvis's
  subtree are dropped;
* mapped joints get our names (``UpperArm_L`` → ``LeftArm``), others keep theirs with
  characters outside ``[A-Za-z0-9_]`` replaced by ``_`` (``mixamorig:LeftHandThumb1`` →
  ``mixamorig_LeftHandThumb1``);
* non-root joints get exactly 3 rotation channels in ZXY order; constant position channels
  become the OFFSET (Blender's reading), animated ones are replaced by their mean;
* heading is removed (walk toward +Z) and the root starts above the origin;
* every leaf has an End Site (a zero-length one is extended along its bone by half the
  bone's length, so viewers draw it and the validator has nothing to warn about);
* frames are ``[first, end)`` — whole cycles, so playing the clip in a loop continues at
  ``first`` again. The small pose mismatch between frame ``end`` and ``first`` (reported
  as :attr:`Clip.seam_deg`) is removed by :func:`close_loop`: a linear drift of every
  channel over the clip, so the loop has no jump.

:func:`loop_document` repeats a clip seamlessly; :func:`seam_error` measures how well the last
cycle's end matches the first frame.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from actorsh.bvh import BvhDocument, BvhJoint, forward_kinematics_doc, root_channels, rotation_channels
from actorsh.library.retarget import continuous_degrees
from actorsh.library.rigs import Resolution
from actorsh.motion.kinematics import matrix_to_euler_zxy

_BAD_CHARS = re.compile(r"[^A-Za-z0-9_]")


def safe_name(name: str, taken: set[str]) -> str:
    """A BVH-safe, unused joint name derived from ``name``."""
    base = _BAD_CHARS.sub("_", name) or "joint"
    if not base[0].isalpha():
        base = "J" + base
    candidate, n = base, 2
    while candidate in taken:
        candidate, n = f"{base}_{n}", n + 1
    taken.add(candidate)
    return candidate


@dataclass(frozen=True)
class Clip:
    """A normalised clip and what the manifest says about it.

    Attributes
    ----------
    document
        The clip in actorsh's layout, frames ``[first, end)`` of the source.
    displacement
        Shape ``(3,)``: root travel over the clip's cycles (``y`` set to 0), added per loop.
    seam_deg
        RMS over joints of the rotation between the pose at ``end`` and at ``first`` (°).
    seam_max_deg
        The largest of those angles (°).
    notes
        Things changed beyond the layout (animated offsets averaged, dropped joints).
    """

    document: BvhDocument
    displacement: np.ndarray
    seam_deg: float
    seam_max_deg: float
    notes: tuple[str, ...] = ()


def _subtree(parents: list[int], root: int) -> list[int]:
    """``root`` and its descendants, in file (depth-first) order."""
    keep = {root}
    out = [root]
    for j in range(root + 1, len(parents)):
        if parents[j] in keep:
            keep.add(j)
            out.append(j)
    return out


def angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Geodesic angle between rotation stacks ``(..., 3, 3)`` in degrees."""
    trace = np.einsum("...ji,...ji->...", a, b)
    return np.rad2deg(np.arccos(np.clip((trace - 1.0) / 2.0, -1.0, 1.0)))


def seam_error(local: np.ndarray, first: int, end: int) -> tuple[float, float]:
    """Pose discontinuity when a clip ``[first, end)`` loops.

    Parameters
    ----------
    local
        Shape ``(F, J, 3, 3)``: local joint rotations (root: heading-free world rotation).
    first, end
        The loop plays frame ``first`` again where the source had frame ``end``.

    Returns
    -------
    rms, max : float
        Over joints, of the angle between the rotations at ``end`` and ``first`` (degrees).
    """
    angles = angle_deg(local[end], local[first])
    return float(np.sqrt(np.mean(angles ** 2))), float(angles.max())


def close_loop(values: np.ndarray) -> np.ndarray:
    """Remove the linear drift that makes a loop jump.

    Parameters
    ----------
    values
        Shape ``(M + 1, C)``: channel values at frames ``first … end`` (continuous).

    Returns
    -------
    np.ndarray
        Shape ``(M, C)``: ``values[t] − (values[M] − values[0]) · t / M`` for ``t < M``, so
        the frame after the last equals the first.
    """
    m = values.shape[0] - 1
    ramp = (np.arange(m) / m)[:, None]
    return values[:m] - ramp * (values[m] - values[0])[None, :]


def normalise_clip(doc: BvhDocument, resolution: Resolution, heading: np.ndarray,
                   first: int, end: int, close: bool = True) -> Clip:
    """The normalised clip of ``doc`` (see the module docstring).

    Parameters
    ----------
    doc
        The source file.
    resolution
        Its rig mapping (complete).
    heading
        Shape ``(3, 3)``: rotation about Y removing the heading (:func:`~actorsh.library.retarget.heading_rotation`).
    first, end
        Whole cycles ``[first, end)``; ``end < doc.n_frames`` (frame ``end`` is the next cycle's start).
    close
        Remove the seam with :func:`close_loop` (``False``: frames exactly as captured).
    """
    positions, rotations = forward_kinematics_doc(doc)
    parents = doc.parents
    pelvis = doc.joint_index(resolution.joints["Hips"])
    kept = _subtree(parents, pelvis)
    new_index = {old: new for new, old in enumerate(kept)}
    ours = {theirs: our for our, theirs in resolution.joints.items()}
    taken = set(ours.values())
    notes: list[str] = []
    dropped = len(doc.joints) - len(kept) - len(_ancestors(parents, pelvis))
    if dropped > 0:
        notes.append(f"dropped {dropped} joint(s) outside the {doc.joints[pelvis].name} subtree")
    translations = doc.local_translations()
    world = heading @ rotations[:, pelvis]  # (F, 3, 3)
    origin = positions[first, pelvis] * np.array([1.0, 0.0, 1.0])
    root_path = (positions[:, pelvis] - origin) @ heading.T
    local = np.empty((doc.n_frames, len(kept), 3, 3))
    local[:, 0] = world
    joints: list[BvhJoint] = []
    for new, old in enumerate(kept):
        source = doc.joints[old]
        name = "Hips" if old == pelvis else ours.get(source.name) or safe_name(source.name, taken)
        if old == pelvis:
            joints.append(BvhJoint(name, -1, np.zeros(3), root_channels("ZXY"), None))
            continue
        parent = parents[old]
        local[:, new] = np.swapaxes(rotations[:, parent], -1, -2) @ rotations[:, old]
        offset = translations[:, old].mean(axis=0)
        if np.ptp(translations[:, old], axis=0).max() > 1e-4 * (1.0 + np.abs(offset).max()):
            notes.append(f"animated translation of {source.name} replaced by its mean")
        site = source.end_site
        if site is None and not any(parents[k] == old for k in kept):
            site = np.zeros(3)
        if site is not None and np.linalg.norm(site) < 1e-6:
            site = 0.5 * offset
        joints.append(BvhJoint(name, new_index[parent], offset, rotation_channels("ZXY"), site))
    euler = continuous_degrees(matrix_to_euler_zxy(local[first:end + 1]))  # (M + 1, J', 3)
    columns = [root_path[first:end + 1], euler[:, 0]] + [euler[:, k] for k in range(1, len(kept))]
    channels = np.concatenate(columns, axis=1)
    if close:
        closed = close_loop(channels)
        closed[:, [0, 2]] = channels[:-1, [0, 2]]  # travel continues by the displacement
        channels = closed
    else:
        channels = channels[:-1]
    document = BvhDocument(joints, doc.frame_time, channels)
    displacement = root_path[end] - root_path[first]
    displacement[1] = 0.0
    rms, peak = seam_error(local, first, end)
    return Clip(document, displacement, rms, peak, tuple(notes))


def _ancestors(parents: list[int], joint: int) -> set[int]:
    out = set()
    while parents[joint] >= 0:
        joint = parents[joint]
        out.add(joint)
    return out


def loop_document(doc: BvhDocument, displacement: np.ndarray, loops: int = 1) -> BvhDocument:
    """A clip repeated ``loops`` times, the root path continued by ``displacement`` per loop.

    Parameters
    ----------
    doc
        A normalised clip (root with channels ``X/Y/Zposition`` first).
    displacement
        Shape ``(3,)``: root travel of one pass.
    loops
        Number of passes, ≥ 1.

    Returns
    -------
    BvhDocument
        ``loops × F`` frames; rotations repeat, root positions of pass ``k`` are shifted by
        ``k · displacement``.
    """
    if loops < 1:
        raise ValueError(f"loops must be ≥ 1, not {loops}")
    motion = np.tile(doc.motion, (loops, 1))
    shift = np.repeat(np.arange(loops), doc.n_frames)[:, None] * np.asarray(displacement, dtype=float)[None, :]
    motion[:, 0:3] += shift
    return BvhDocument(doc.joints, doc.frame_time, motion)
