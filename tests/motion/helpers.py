"""Inputs for unit tests of single gait sub-motions: parameters, timing, a noise-free timeline."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from actorsh.motion import gait, params, quality
from actorsh.motion.variation import PeriodicNoise, periodic_pink_noise


@dataclass(frozen=True)
class Inputs:
    """What the composer hands a sub-motion, for a walk without per-cycle fluctuations."""

    values: dict[str, float]
    timing: gait.GaitTiming
    timeline: gait.Timeline
    noise: PeriodicNoise

    @property
    def phase(self) -> np.ndarray:
        """Gait phase per frame, shape ``(F,)``."""
        return self.timeline.phase


def inputs(overrides: Mapping[str, float] | None = None, cycles: int = 2, frames_per_cycle: int = 120) -> Inputs:
    """Checked parameters, their timing, and an evenly sampled timeline with zero noise."""
    values = params.make_params(overrides)
    timing = gait.gait_timing(values)
    frames = cycles * frames_per_cycle
    grid = np.linspace(0.0, cycles, 64 * cycles + 1)
    phase = np.arange(frames) * cycles / frames
    timeline = gait.Timeline(phase, cycles, timing.stride_length * 100.0, grid, np.zeros_like(grid))
    noise = periodic_pink_noise(np.random.default_rng(0), cycles, channels=6, std=0.0)
    return Inputs(values, timing, timeline, noise)


def positions(motion: gait.Motion) -> np.ndarray:
    """World joint positions of a generated walk, shape ``(F, J, 3)`` in cm."""
    return quality.world_positions(motion.euler, motion.root_positions)[0]
