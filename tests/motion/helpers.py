"""Inputs for unit tests of single gait sub-motions: parameters, timing, a noise-free timeline
and a walk variation without fluctuations, drifts or asymmetries."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from actorsh.motion import gait, params, quality
from actorsh.motion.variation import DRIFT_CHANNELS, WalkVariation, periodic_pink_noise


@dataclass(frozen=True)
class Inputs:
    """What the composer hands a sub-motion, for a walk without per-cycle fluctuations."""

    values: dict[str, float]
    timing: gait.GaitTiming
    timeline: gait.Timeline
    variation: WalkVariation

    @property
    def phase(self) -> np.ndarray:
        """Gait phase per frame, shape ``(F,)``."""
        return self.timeline.phase

    @property
    def drifts(self) -> np.ndarray:
        """The (zero) drifts at the frames, shape ``(7, F)``."""
        return self.variation.drift.all(self.phase)


def inputs(overrides: Mapping[str, float] | None = None, cycles: int = 2, frames_per_cycle: int = 120) -> Inputs:
    """Checked parameters, their timing, and an evenly sampled timeline with zero noise."""
    values = params.make_params(overrides)
    timing = gait.gait_timing(values)
    frames = cycles * frames_per_cycle
    grid = np.linspace(0.0, cycles, 64 * cycles + 1)
    phase = np.arange(frames) * cycles / frames
    timeline = gait.Timeline(phase, cycles, timing.stride_length * 100.0, grid, np.zeros_like(grid))
    quiet = periodic_pink_noise(np.random.default_rng(0), cycles, channels=DRIFT_CHANNELS, std=0.0)
    variation = WalkVariation(quiet, quiet, quiet, arm_ratio=1.0, step_shift=0.0)
    return Inputs(values, timing, timeline, variation)


def positions(motion: gait.Motion) -> np.ndarray:
    """World joint positions of a generated walk, shape ``(F, J, 3)`` in cm."""
    return quality.world_positions(motion.euler, motion.root_positions)[0]
