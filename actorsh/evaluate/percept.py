"""What a person sees in a walk: visible properties measured on the motion itself.

A simulated user (:mod:`actorsh.evaluate.users`) judges walks by these properties — never by
the model's DFT features or its F-weighted distance. Every property is measured on the
generated motion (forward kinematics, root trajectory, anatomical DOF angles), none is read
from the generator parameters:

=================  ======  ===================================================================
property           unit    measured as
=================  ======  ===================================================================
``speed``          m/s     :func:`actorsh.corpus.cues.kinematic_cues` (root's forward slope)
``stride``         m       forward travel per gait cycle
``cadence``        1/min   steps per minute (2 per gait cycle)
``head_pitch``     deg     mean world pitch of the head (down +)
``trunk_flexion``  deg     mean world forward lean of the chest
``arm_swing``      deg     peak-to-peak shoulder flexion, both arms
``elbow_flexion``  deg     mean elbow flexion
``bounce``         cm      peak-to-peak root height
``sway``           cm      peak-to-peak lateral root position
``crouch``         deg     mean knee flexion, both legs
``foot_lift``      cm      peak toe height above its lowest point, both feet
``look_around``    deg     peak-to-peak head yaw (glancing around)
``hunch``          deg     mean shoulder elevation (shrug +)
``arm_width``      cm      mean lateral wrist distance from the body's midline
=================  ======  ===================================================================
"""

from __future__ import annotations

import numpy as np

from actorsh.corpus.cues import kinematic_cues
from actorsh.motion import gait, skeleton
from actorsh.motion.quality import world_positions

PROPERTIES: tuple[str, ...] = (
    "speed", "stride", "cadence", "head_pitch", "trunk_flexion", "arm_swing", "elbow_flexion",
    "bounce", "sway", "crouch", "foot_lift", "look_around", "hunch", "arm_width",
)
"""Visible properties, in the order of every property vector."""

_DOF = {name: index for index, name in enumerate(skeleton.DOF_NAMES)}
_J = skeleton.JOINT_INDEX


def visible_properties(motion: gait.Motion) -> np.ndarray:
    """The visible properties of one walk, shape ``(len(PROPERTIES),)`` in :data:`PROPERTIES` order.

    Parameters
    ----------
    motion
        A generated walk of whole cycles.
    """
    root = motion.root_positions
    positions, rotations = world_positions(motion.euler, root)
    angles = motion.dof_angles()
    cues = kinematic_cues(motion, rotations, angles)  # one forward kinematics for both
    frames = motion.n_frames
    cycles = max(1, len(motion.cycle_starts))
    cycle_seconds = frames / motion.fps / cycles
    knees = angles[:, [_DOF["LeftLeg.X"], _DOF["RightLeg.X"]]]
    toes = positions[:, [_J["LeftToeBase"], _J["RightToeBase"]], 1]
    head_yaw = angles[:, _DOF["Head.Y"]]
    shrug = angles[:, [_DOF["LeftShoulder.Z"], _DOF["RightShoulder.Z"]]]
    wrists = positions[:, [_J["LeftHand"], _J["RightHand"]], 0] - root[:, None, 0]
    values = {
        **cues,
        "cadence": 120.0 / cycle_seconds,
        "sway": float(np.ptp(root[:, 0])),
        "crouch": float(np.abs(knees).mean()),
        "foot_lift": float((toes.max(axis=0) - toes.min(axis=0)).mean()),
        "look_around": float(np.ptp(head_yaw)),
        "hunch": float(shrug.mean()),
        "arm_width": float(np.abs(wrists).mean()),
    }
    return np.array([values[name] for name in PROPERTIES], dtype=float)


WINDOW_CYCLES = 2
"""Whole cycles a walk is seen over: every shown walk is measured on this many
(:data:`actorsh.evaluate.bank.MEASURE_CYCLES`), a recording on windows as long."""


def clip_properties(motion: gait.Motion, window_cycles: int = WINDOW_CYCLES) -> np.ndarray:
    """The visible properties of a recorded walk, measured as a shown walk's are, shape ``(P,)``.

    A generated walk is seen over :data:`WINDOW_CYCLES` cycles; a recording has 4–12. Its
    peak-to-peak properties grow with its length (the walk wanders), so measuring the whole
    clip would set its bounce, sway and head yaw apart from any shown walk's. Each window of
    ``window_cycles`` consecutive whole cycles is measured instead, and each property is the
    median over the windows (a clip of fewer cycles is measured whole).

    Parameters
    ----------
    motion
        A recorded walk of whole cycles (``cycle_starts`` the first frame of each).
    window_cycles
        Cycles per window.
    """
    bounds = [int(start) for start in motion.cycle_starts] + [motion.n_frames]
    if len(bounds) - 1 <= window_cycles:
        return visible_properties(motion)
    windows = []
    for first in range(len(bounds) - 1 - window_cycles + 1):
        start, stop = bounds[first], bounds[first + window_cycles]
        window = gait.Motion(euler=motion.euler[start:stop], root_positions=motion.root_positions[start:stop],
                             fps=motion.fps, phase=motion.phase[start:stop] - motion.phase[start],
                             stance=motion.stance[start:stop],
                             cycle_starts=np.array(bounds[first:first + window_cycles]) - start)
        windows.append(visible_properties(window))
    return np.median(np.array(windows), axis=0)


def walk_seconds(motion: gait.Motion) -> float:
    """Duration of one gait cycle of a walk, in seconds."""
    return motion.n_frames / motion.fps / max(1, len(motion.cycle_starts))


def property_scale(values: np.ndarray) -> np.ndarray:
    """Spread of each property over a set of walks (population std, floored), shape ``(P,)``.

    Parameters
    ----------
    values
        Shape ``(N, P)``: properties of ``N`` walks (the corpus).
    """
    std = values.std(axis=0)
    return np.maximum(std, 1e-6 * (1.0 + np.abs(values.mean(axis=0))))
