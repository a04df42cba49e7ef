"""The head sub-motion: ``Neck`` and ``Head``, stabilised in the world, with a wobble and glances.

The neck cancels the trunk's pitch and the head its rotation, so the gaze stays steady while
the body moves (gait-facts.md §5.6–5.8); ``head_pitch`` looks down (+) or up (−), split 40/60
between neck and head, and ``trunk_lean`` is partly compensated. The head is not a gimbal,
though: it rolls a little toward the stance side with each step and drifts in pitch, roll and
yaw by a degree or two (the walk's drifts, larger when ``regularity`` is low), carried by the
neck's roll channel (``Neck.Z``) and the head's pitch and yaw. ``glance`` adds looking around
(きょろきょろ) of that amplitude in degrees: a few glances per loop at random moments,
not tied to the gait cycle (:func:`glance_curve`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping

import numpy as np

from actorsh.motion import skeleton
from actorsh.motion.curves import channels_of_joints, clamp, smoothstep
from actorsh.motion.variation import HEAD_PITCH, HEAD_ROLL, HEAD_YAW

if TYPE_CHECKING:
    from actorsh.motion.trunk import TrunkMotion

STEP_ROLL_DEG = 1.6
"""Roll (°) of the head toward the stance side with each step."""
HEAD_DRIFT_DEG = 1.5
"""Standard deviation (°) of the head's slow drift at regularity 0.5 (×(1.5 − regularity))."""
GLANCES_PER_CYCLE = 0.45
"""About one glance every two cycles (at least one per loop)."""


def head_channels(
    values: Mapping[str, float], phase: np.ndarray, trunk: TrunkMotion, drifts: np.ndarray,
    rng: np.random.Generator,
) -> dict[str, np.ndarray]:
    """Neck and head rotations over the frames.

    Parameters
    ----------
    values : Mapping[str, float]
        Checked control parameters (``head_pitch``, ``trunk_lean``, ``regularity``, ``glance``).
    phase : np.ndarray
        Gait phase in cycles, shape ``(F,)``.
    trunk : TrunkMotion
        The trunk motion the head compensates.
    drifts : np.ndarray
        The walk's drifts at the frames, shape ``(7, F)`` (head pitch, yaw and roll channels).
    rng : np.random.Generator
        The walk's generator; drawn from only when ``glance`` > 0.

    Returns
    -------
    dict[str, np.ndarray]
        ``Neck`` and ``Head`` ZXY channels, shape ``(F, 3)`` each.
    """
    frames = phase.shape[0]
    head_pitch = values["head_pitch"]
    lean = values["trunk_lean"]
    wobble = HEAD_DRIFT_DEG * (1.5 - values["regularity"])
    drift_pitch = wobble * drifts[HEAD_PITCH]
    neck: dict[str, np.ndarray | float] = {"X": 0.4 * head_pitch - 0.5 * lean - trunk.bob + 0.4 * drift_pitch}
    # Drawn only when needed: at glance 0 the walk's other random draws are unchanged.
    glance = values["glance"] * glance_curve(phase, rng) if values["glance"] > 0 else 0.0
    head: dict[str, np.ndarray | float] = {
        "X": 0.6 * head_pitch - 0.2 * lean + 0.6 * drift_pitch,
        "Y": -0.8 * trunk.thorax_yaw + glance + wobble * drifts[HEAD_YAW],
    }
    channels = channels_of_joints({"Neck": neck, "Head": head}, frames)
    # Roll is not a walking-control DOF: written on the neck's Z channel (left up −, as the
    # spine's lateral bend), within ±15°.
    roll = STEP_ROLL_DEG * np.cos(2.0 * np.pi * (phase - 0.3)) + wobble * drifts[HEAD_ROLL]
    channels["Neck"][:, skeleton.CHANNEL_AXES.index("Z")] = -clamp(roll, -15.0, 15.0)
    return channels


def glance_curve(phase: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Looking around: a few glances to either side at random moments of the loop.

    ``round(0.45 × cycles)`` glances (at least one), each to a random side with a random
    strength (0.6–1), turning in, holding and turning back over 50–90 % of a cycle, at random
    times — so the pattern neither repeats with the gait cycle nor every two cycles, and the
    curve meets its start at the end of the loop for any number of cycles (each glance wraps
    around the loop).

    Parameters
    ----------
    phase : np.ndarray
        Gait phase in cycles, shape ``(F,)``, spanning the whole loop.
    rng : np.random.Generator
        Draws 4 numbers per glance, plus one.

    Returns
    -------
    np.ndarray
        Shape ``(F,)``, values in [-1, 1].
    """
    cycles = max(1, int(np.ceil(phase[-1] - 1e-9 if phase.size else 1)))
    count = max(1, int(round(GLANCES_PER_CYCLE * cycles)))
    first = rng.uniform(0.0, 1.0)
    # Spread over the loop with jitter, so glances rarely pile up.
    centres = (first + (np.arange(count) + rng.uniform(-0.3, 0.3, count)) / count) * cycles
    sides = np.where(rng.random(count) < 0.5, -1.0, 1.0) * rng.uniform(0.6, 1.0, count)
    widths = rng.uniform(0.5, 0.9, count)
    curve = np.zeros_like(phase, dtype=float)
    for centre, side, width in zip(centres, sides, widths):
        offset = np.mod(phase - centre + 0.5 * cycles, cycles) - 0.5 * cycles  # wraps around the loop
        half = 0.5 * width
        turn = 0.4 * half  # in over the first 40 %, hold, back over the last 40 %
        shape = smoothstep((offset + half) / turn) * smoothstep((half - offset) / turn)
        curve += side * shape
    return clamp(curve, -1.0, 1.0)
