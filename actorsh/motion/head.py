"""The head sub-motion: ``Neck`` and ``Head``, stabilised in the world, with a glance.

The neck cancels the trunk's pitch and the head its rotation, so the gaze stays steady while
the body moves (gait-facts.md §5.6–5.8); ``head_pitch`` looks down (+) or up (−), split 40/60
between neck and head, and ``trunk_lean`` is partly compensated. ``glance`` adds a slow,
loop-periodic looking around (きょろきょろ) of that amplitude in degrees.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Mapping

import numpy as np

from actorsh.motion.curves import channels_from_anatomical

if TYPE_CHECKING:
    from actorsh.motion.trunk import TrunkMotion


def head_channels(
    values: Mapping[str, float], phase: np.ndarray, trunk: TrunkMotion, rng: np.random.Generator
) -> dict[str, np.ndarray]:
    """Neck and head rotations over the frames.

    Parameters
    ----------
    values : Mapping[str, float]
        Checked control parameters (``head_pitch``, ``trunk_lean``, ``glance``).
    phase : np.ndarray
        Gait phase in cycles, shape ``(F,)``.
    trunk : TrunkMotion
        The trunk motion the head compensates.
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
    neck: dict[str, np.ndarray | float] = {"X": 0.4 * head_pitch - 0.5 * lean - trunk.bob}
    # Drawn only when needed: at glance 0 the walk's other random draws are unchanged.
    glance = values["glance"] * glance_curve(phase, rng) if values["glance"] > 0 else 0.0
    head: dict[str, np.ndarray | float] = {"X": 0.6 * head_pitch - 0.2 * lean, "Y": -0.8 * trunk.thorax_yaw + glance}
    return {
        "Neck": channels_from_anatomical("Neck", neck, frames),
        "Head": channels_from_anatomical("Head", head, frames),
    }


def glance_curve(phase: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Slow looking-around yaw.

    Three harmonics with random weights and phases; at least one glance per cycle for a
    one-cycle loop, otherwise about one per two cycles. The curve is periodic over the loop
    when the loop has 1 or an even number of cycles; with an odd number ≥ 3 it runs a
    non-whole number of glances and does not meet its start.

    Parameters
    ----------
    phase : np.ndarray
        Gait phase in cycles, shape ``(F,)``, spanning the whole loop.
    rng : np.random.Generator
        Draws 6 numbers.

    Returns
    -------
    np.ndarray
        Shape ``(F,)``, values in about [-1, 1].
    """
    cycles = max(1, int(np.ceil(phase[-1] if phase.size else 1)))
    harmonics = np.arange(1, 4)
    weights = rng.uniform(0.3, 1.0, size=3) / harmonics
    offsets = rng.uniform(0.0, 2.0 * np.pi, size=3)
    base = max(1.0, cycles / 2.0)
    curve = np.sum(weights * np.sin(2.0 * np.pi * phase[:, None] * harmonics * base / cycles + offsets), axis=1)
    return curve / max(1e-9, np.sum(weights))
