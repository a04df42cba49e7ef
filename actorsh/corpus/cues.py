"""Emotion cues measured on corpus walks: speed, stride, head pitch, trunk, arms, bounce.

:func:`kinematic_cues` measures one regenerated walk (never its parameters);
:func:`cue_table` compares each basic emotion's mean cues with the corpus mean and with
the directions of ``reference/gait-facts.md`` §3 (``docs/corpus.md`` §4, where
``actorsh corpus info --cues`` prints the table).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from actorsh.corpus.lexicon import BASIC_EMOTIONS
from actorsh.corpus.subjects import habitual_neutral
from actorsh.corpus.walks import Corpus, walk_motion
from actorsh.motion import gait, skeleton

CUES: tuple[str, ...] = ("speed", "stride", "head_pitch", "trunk_flexion", "arm_swing", "elbow_flexion", "bounce")
"""Kinematic cues measured on a walk (see :func:`kinematic_cues`)."""
CUE_UNITS: dict[str, str] = {
    "speed": "m/s", "stride": "m", "head_pitch": "deg", "trunk_flexion": "deg",
    "arm_swing": "deg", "elbow_flexion": "deg", "bounce": "cm",
}

_DOF = {name: index for index, name in enumerate(skeleton.DOF_NAMES)}


def kinematic_cues(motion: gait.Motion, rotations: np.ndarray | None = None,
                   angles: np.ndarray | None = None) -> dict[str, float]:
    """Emotion cues of a walk, measured on its motion (not read from its parameters).

    * ``speed`` (m/s): slope of a line fitted to the root's forward (Z) position over time;
    * ``stride`` (m): forward root travel per gait cycle (speed × cycle duration);
    * ``head_pitch`` (deg, down +): mean world pitch of the head's forward axis (FK);
    * ``trunk_flexion`` (deg, forward +): mean world pitch of the chest's up axis (FK);
    * ``arm_swing`` (deg): peak-to-peak shoulder flexion, mean of both arms;
    * ``elbow_flexion`` (deg): mean elbow flexion of both arms;
    * ``bounce`` (cm): peak-to-peak root height.

    Parameters
    ----------
    motion
        A walk of whole cycles; ``euler`` shape ``(F, J, 3)``, ``root_positions`` ``(F, 3)``.
    rotations, angles
        The walk's world joint rotations ``(F, J, 3, 3)`` and DOF angles ``(F, 40)``, when the
        caller has them already (they are computed from ``motion`` otherwise).
    """
    from actorsh.motion.quality import world_positions

    frames = motion.n_frames
    time = np.arange(frames) / motion.fps
    root = motion.root_positions
    speed = float(np.polyfit(time, root[:, 2], 1)[0]) / 100.0
    cycles = max(1, len(motion.cycle_starts))
    cycle_seconds = frames / motion.fps / cycles
    if rotations is None:
        _, rotations = world_positions(motion.euler, root)
    head_forward = rotations[:, skeleton.JOINT_INDEX["Head"], :, 2]  # local +Z in world, (F, 3)
    head_pitch = float(np.degrees(np.arcsin(np.clip(-head_forward[:, 1], -1.0, 1.0))).mean())
    chest_up = rotations[:, skeleton.JOINT_INDEX["Chest"], :, 1]  # local +Y in world, (F, 3)
    trunk = float(np.degrees(np.arctan2(chest_up[:, 2], chest_up[:, 1])).mean())
    if angles is None:
        angles = motion.dof_angles()
    flexion = angles[:, [_DOF["LeftArm.Y"], _DOF["RightArm.Y"]]]
    elbows = angles[:, [_DOF["LeftForeArm.Y"], _DOF["RightForeArm.Y"]]]
    return {
        "speed": speed,
        "stride": speed * cycle_seconds,
        "head_pitch": head_pitch,
        "trunk_flexion": trunk,
        "arm_swing": float(np.ptp(flexion, axis=0).mean()),
        "elbow_flexion": float(elbows.mean()),
        "bounce": float(np.ptp(root[:, 1])),
    }


EXPECTED_DIRECTIONS: dict[str, dict[str, int]] = {
    # gait-facts.md §3 working table, relative to neutral; 0 = mixed or not stated.
    "joy": {"speed": 1, "stride": 1, "head_pitch": -1, "trunk_flexion": -1, "arm_swing": 1, "elbow_flexion": 0, "bounce": 1},
    "sad": {"speed": -1, "stride": -1, "head_pitch": 1, "trunk_flexion": 1, "arm_swing": -1, "elbow_flexion": -1, "bounce": -1},
    "angry": {"speed": 1, "stride": 1, "head_pitch": 0, "trunk_flexion": 0, "arm_swing": 1, "elbow_flexion": 1, "bounce": 1},
    "fear": {"speed": 0, "stride": -1, "head_pitch": 1, "trunk_flexion": 1, "arm_swing": -1, "elbow_flexion": 1, "bounce": -1},
}
"""Direction (+1 up, −1 down, 0 not asserted) of each cue per basic emotion, gait-facts.md §3."""


@dataclass(frozen=True)
class CueTable:
    """Mean cues per basic emotion, the corpus mean and the average subject's neutral walk's cues
    (:func:`~actorsh.corpus.subjects.habitual_neutral`)."""

    means: dict[str, dict[str, float]]
    """basic → cue → mean over that emotion's walks."""
    corpus_mean: dict[str, float]
    neutral: dict[str, float]
    counts: dict[str, int]

    def delta(self, basic: str, cue: str) -> float:
        """Emotion mean minus corpus mean."""
        return self.means[basic][cue] - self.corpus_mean[cue]

    def agrees(self, basic: str, cue: str) -> bool | None:
        """Whether the delta has the expected sign (None where §3 gives no direction)."""
        expected = EXPECTED_DIRECTIONS[basic][cue]
        if expected == 0:
            return None
        return bool(np.sign(self.delta(basic, cue)) == expected)


def corpus_cues(corpus: Corpus, cycles: int = 2, fps: float = 30.0) -> np.ndarray:
    """Cues of every walk, shape ``(N, len(CUES))`` in :data:`CUES` order."""
    rows = [kinematic_cues(walk_motion(walk, cycles, fps)) for walk in corpus.walks]
    return np.array([[row[name] for name in CUES] for row in rows]).reshape(-1, len(CUES))


def cue_table(corpus: Corpus, cues: np.ndarray | None = None) -> CueTable:
    """Per-emotion mean cues relative to the corpus mean (``cues`` from :func:`corpus_cues`)."""
    values = corpus_cues(corpus) if cues is None else cues
    labels = np.array([walk.basic for walk in corpus.walks])
    means = {
        basic: {name: float(values[labels == basic, i].mean()) for i, name in enumerate(CUES)}
        for basic in BASIC_EMOTIONS if np.any(labels == basic)
    }
    corpus_mean = {name: float(values[:, i].mean()) for i, name in enumerate(CUES)}
    # The subjects' habits are centred away from the generator's default, so an emotion's
    # direction is judged against the neutral walk of the average subject.
    neutral = kinematic_cues(gait.generate(habitual_neutral(), cycles=2, fps=30.0, seed=0))
    counts = {basic: int(np.count_nonzero(labels == basic)) for basic in BASIC_EMOTIONS}
    return CueTable(means, corpus_mean, neutral, counts)


def format_cue_table(table: CueTable) -> str:
    """The cue table as Markdown: per emotion, mean, delta vs corpus mean and agreement."""
    arrows = {1: "↑", -1: "↓", 0: "–"}
    head = "| cue | unit | neutral walk | corpus mean | " + " | ".join(
        f"{basic} Δ (expected)" for basic in table.means) + " |"
    lines = [head, "|" + "---|" * (4 + len(table.means))]
    for cue in CUES:
        cells = [cue, CUE_UNITS[cue], f"{table.neutral[cue]:.3g}", f"{table.corpus_mean[cue]:.3g}"]
        for basic in table.means:
            agree = table.agrees(basic, cue)
            mark = "" if agree is None else (" ✓" if agree else " ✗")
            cells.append(f"{table.delta(basic, cue):+.3g} ({arrows[EXPECTED_DIRECTIONS[basic][cue]]}){mark}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
