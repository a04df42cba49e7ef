"""Gait analysis from joint positions alone, as a motion-analysis tool would do it.

Nothing here reads the generator's parameters, phases or angles: a walk is its joint
positions over time (forward kinematics of a BVH file or of a generated
:class:`~actorsh.motion.gait.Motion`), with our joint names (``Hips`` … ``RightToeBase``, and
the head's End Site). Any skeleton whose joints carry those names works — ours, or an imported
library clip on its own skeleton — so generated and captured walks are measured the same way.

* **Events** (Zeni et al. 2008, *Gait Posture* 27:710): heel strike where the ankle is furthest
  ahead of the pelvis, toe-off where the ball is furthest behind it.
* **Angles** from segment directions: knee flexion = 3-D angle between thigh and shank; thigh
  inclination = sagittal angle of hip→knee from vertical (forward +), which the normative
  hip flexion minus pelvic tilt approximates; ankle dorsiflexion = the shank's forward tilt
  plus the foot's pitch away from its flat-on-the-floor pitch; elbow flexion = 3-D angle.
* **Cycles** are heel strike to heel strike of one foot, resampled to 0…100 % in 2 % steps
  (the normative curves' sampling, gait-facts.md §1.6).

``benchmarks/gait_realism.py`` and the gait report (:mod:`actorsh.motion.report`) use it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.signal import find_peaks

from actorsh.motion import skeleton

SIDES = ("Left", "Right")
CYCLE_SAMPLES = 51
"""Samples of a resampled cycle: 0, 2, …, 100 % (as the normative curves)."""


@dataclass(frozen=True)
class WalkPositions:
    """Joint positions of one walk.

    Attributes
    ----------
    joints : dict[str, np.ndarray]
        World position per joint name, shape ``(F, 3)`` each, cm, Y up; ``HeadTop`` is the
        head's End Site.
    fps : float
        Frames per second.
    """

    joints: dict[str, np.ndarray]
    fps: float

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        return int(self.joints["Hips"].shape[0])

    def heading(self) -> np.ndarray:
        """Unit walking direction on the floor (mean root travel), shape ``(3,)``."""
        travel = self.joints["Hips"][-1] - self.joints["Hips"][0]
        travel[1] = 0.0
        norm = np.linalg.norm(travel)
        return travel / norm if norm > 1e-6 else np.array([0.0, 0.0, 1.0])

    def lateral(self) -> np.ndarray:
        """Unit direction to the walker's left on the floor, shape ``(3,)``."""
        forward = self.heading()
        return np.array([forward[2], 0.0, -forward[0]])


def from_positions(positions: np.ndarray, names: list[str], head_top: np.ndarray, fps: float,
                   ) -> WalkPositions:
    """A :class:`WalkPositions` from FK output.

    Parameters
    ----------
    positions : np.ndarray
        ``(F, J, 3)`` world joint positions.
    names : list[str]
        Joint names of the J columns; our 21 names must be among them.
    head_top : np.ndarray
        ``(F, 3)`` the head's End Site.
    fps : float
        Frame rate.
    """
    index = {name: i for i, name in enumerate(names)}
    missing = [name for name in skeleton.JOINT_NAMES if name not in index]
    if missing:
        raise ValueError(f"walk lacks joints {missing}")
    joints = {name: positions[:, index[name]] for name in skeleton.JOINT_NAMES}
    joints["HeadTop"] = head_top
    return WalkPositions(joints, float(fps))


def from_document(doc: "object") -> WalkPositions:
    """Positions of a BVH document (:class:`actorsh.bvh.BvhDocument`) with our joint names."""
    from actorsh.bvh import forward_kinematics_doc
    from actorsh.bvh.kinematics import end_site_positions

    positions, _ = forward_kinematics_doc(doc)  # type: ignore[arg-type]
    sites = end_site_positions(doc)  # type: ignore[arg-type]
    site_joints = [doc.names[j] for j in doc.end_site_joints()]  # type: ignore[attr-defined]
    head_top = sites[:, site_joints.index("Head")]
    return from_positions(positions, doc.names, head_top, doc.fps)  # type: ignore[attr-defined]


def from_motion(motion: "object") -> WalkPositions:
    """Positions of a generated :class:`~actorsh.motion.gait.Motion` (FK of our skeleton)."""
    from actorsh.motion.quality import world_positions

    positions, rotations = world_positions(motion.euler, motion.root_positions)  # type: ignore[attr-defined]
    head = skeleton.JOINT_INDEX["Head"]
    head_top = positions[:, head] + rotations[:, head] @ np.array(skeleton.JOINTS[head].end_site)
    return from_positions(positions, list(skeleton.JOINT_NAMES), head_top, motion.fps)  # type: ignore[attr-defined]


# ---------------------------------------------------------------------------------------
# Geometry


def _angle_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angle (°) between row vectors, shape ``(F,)``."""
    cos = np.sum(a * b, axis=-1) / (np.linalg.norm(a, axis=-1) * np.linalg.norm(b, axis=-1))
    return np.rad2deg(np.arccos(np.clip(cos, -1.0, 1.0)))


def sagittal_tilt(walk: WalkPositions, top: str, bottom: str) -> np.ndarray:
    """Forward tilt (°) from vertical of the segment bottom→top, shape ``(F,)``."""
    vector = walk.joints[top] - walk.joints[bottom]
    return np.rad2deg(np.arctan2(vector @ walk.heading(), vector[:, 1]))


def lateral_tilt(walk: WalkPositions, top: str, bottom: str) -> np.ndarray:
    """Tilt (°) toward the walker's left from vertical of bottom→top, shape ``(F,)``."""
    vector = walk.joints[top] - walk.joints[bottom]
    return np.rad2deg(np.arctan2(vector @ walk.lateral(), vector[:, 1]))


def knee_flexion(walk: WalkPositions, side: str) -> np.ndarray:
    """Knee flexion (°): angle between the thigh and the shank, shape ``(F,)``."""
    hip, knee, ankle = (walk.joints[f"{side}{j}"] for j in ("UpLeg", "Leg", "Foot"))
    return _angle_between(knee - hip, ankle - knee)


def thigh_inclination(walk: WalkPositions, side: str) -> np.ndarray:
    """Sagittal angle (°, forward +) of hip→knee from the downward vertical, shape ``(F,)``."""
    vector = walk.joints[f"{side}Leg"] - walk.joints[f"{side}UpLeg"]
    return np.rad2deg(np.arctan2(vector @ walk.heading(), -vector[:, 1]))


def upper_arm_swing(walk: WalkPositions, side: str) -> np.ndarray:
    """Sagittal angle (°, forward +) of shoulder→elbow from the downward vertical, shape ``(F,)``."""
    vector = walk.joints[f"{side}ForeArm"] - walk.joints[f"{side}Arm"]
    return np.rad2deg(np.arctan2(vector @ walk.heading(), -vector[:, 1]))


def _foot_pitch(walk: WalkPositions, side: str) -> np.ndarray:
    """Sagittal pitch (°, toe up +) of the ankle→ball segment, shape ``(F,)``."""
    vector = walk.joints[f"{side}ToeBase"] - walk.joints[f"{side}Foot"]
    return np.rad2deg(np.arctan2(vector[:, 1], vector @ walk.heading()))


def flat_foot_pitch(walk: WalkPositions, side: str) -> float:
    """Pitch (°) of the ankle→ball segment when the foot lies flat on the floor.

    Measured on the walk itself — the median over frames in which both the ankle and the
    ball are within 1.5 cm of their lowest heights — so no rest pose is needed (captured
    skeletons' rest poses are rarely a standing pose).
    """
    ankle = walk.joints[f"{side}Foot"][:, 1]
    ball = walk.joints[f"{side}ToeBase"][:, 1]
    flat = (ankle < np.percentile(ankle, 2) + 1.5) & (ball < np.percentile(ball, 2) + 1.5)
    pitch = _foot_pitch(walk, side)
    return float(np.median(pitch[flat])) if np.any(flat) else float(np.median(pitch))


def ankle_dorsiflexion(walk: WalkPositions, side: str) -> np.ndarray:
    """Ankle dorsiflexion (°), shape ``(F,)``: shank's forward tilt + the foot's pitch from flat.

    0 when standing (shank vertical, foot flat); the shank leaning forward over a flat foot
    is dorsiflexion, a heel raised more than the shank leans is plantar flexion.
    """
    shank = sagittal_tilt(walk, f"{side}Leg", f"{side}Foot")
    return shank + _foot_pitch(walk, side) - flat_foot_pitch(walk, side)


def elbow_flexion(walk: WalkPositions, side: str) -> np.ndarray:
    """Elbow flexion (°): angle between upper arm and forearm, shape ``(F,)``."""
    shoulder, elbow, wrist = (walk.joints[f"{side}{j}"] for j in ("Arm", "ForeArm", "Hand"))
    return _angle_between(elbow - shoulder, wrist - elbow)


def floor_height(walk: WalkPositions) -> float:
    """The floor: 1st percentile of the lowest of both feet's ankle and ball joints (cm)."""
    feet = np.stack([walk.joints[f"{s}{j}"][:, 1] for s in SIDES for j in ("Foot", "ToeBase")], axis=1)
    return float(np.percentile(feet.min(axis=1), 1.0))


# ---------------------------------------------------------------------------------------
# Events and cycles


@dataclass(frozen=True)
class Events:
    """Gait events of one side: frames of heel strikes and toe-offs (ascending)."""

    strikes: np.ndarray
    toe_offs: np.ndarray


def _extrema(signal: np.ndarray, fps: float) -> np.ndarray:
    """Frames of the clear maxima of a periodic-looking signal (one per stride)."""
    span = float(np.ptp(signal))
    peaks, _ = find_peaks(signal, prominence=0.3 * span, distance=max(1, int(0.45 * fps)))
    return peaks


def gait_events(walk: WalkPositions, side: str) -> Events:
    """Heel strikes and toe-offs of one foot (Zeni 2008): extremes of foot − pelvis, forward."""
    forward = walk.heading()
    pelvis = walk.joints["Hips"] @ forward
    ankle_ahead = walk.joints[f"{side}Foot"] @ forward - pelvis
    ball_behind = pelvis - walk.joints[f"{side}ToeBase"] @ forward
    return Events(_extrema(ankle_ahead, walk.fps), _extrema(ball_behind, walk.fps))


def cycles(events: Events) -> list[tuple[int, int]]:
    """Whole cycles (strike, next strike) of one side."""
    return [(int(a), int(b)) for a, b in zip(events.strikes[:-1], events.strikes[1:])]


def resample_cycle(signal: np.ndarray, start: int, end: int, samples: int = CYCLE_SAMPLES) -> np.ndarray:
    """``signal[start:end+1]`` resampled to ``samples`` points over 0…100 % of the cycle."""
    frames = np.arange(start, end + 1)
    return np.interp(np.linspace(start, end, samples), frames, signal[start : end + 1])


def mean_cycle(signal: np.ndarray, events: Events) -> np.ndarray:
    """The mean over whole cycles of ``signal`` resampled per cycle, shape ``(CYCLE_SAMPLES,)``."""
    rows = [resample_cycle(signal, a, b) for a, b in cycles(events)]
    return np.mean(rows, axis=0) if rows else np.full(CYCLE_SAMPLES, np.nan)


def toe_off_fraction(events: Events) -> float:
    """Mean stance fraction: the first toe-off after each strike, as a fraction of the cycle."""
    fractions = []
    for a, b in cycles(events):
        after = events.toe_offs[(events.toe_offs > a) & (events.toe_offs < b)]
        if after.size:
            fractions.append((after[0] - a) / (b - a))
    return float(np.mean(fractions)) if fractions else float("nan")
