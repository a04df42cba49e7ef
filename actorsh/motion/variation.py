"""Seeded, smooth, loop-periodic fluctuations with a 1/f-like spectrum, and a walk's variation.

Real strides vary by ≈1–3 % from one to the next, and the fluctuations are long-range
correlated rather than white (Hausdorff 1995, gait-facts.md §5.11). A sum of sinusoids whose
periods divide the loop length, with power ∝ 1/f, gives exactly that while keeping the whole
motion periodic, so a walk of N cycles still loops seamlessly. :func:`draw_variation` draws
everything random about one walk at once (:class:`WalkVariation`): those fluctuations, slow
drifts of posture, head, arms and path, and the walker's left/right asymmetries (§5.11).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def periodic_pink_noise(
    rng: np.random.Generator, cycles: int, channels: int, std: float, max_per_cycle: float = 1.0,
    min_frequencies: int = 0,
) -> "PeriodicNoise":
    """Draw ``channels`` independent periodic 1/f fluctuations over a loop of ``cycles``.

    Parameters
    ----------
    rng
        Source of randomness (the walk's seed).
    cycles
        Loop length in gait cycles; the noise has period ``cycles`` in gait phase.
    channels
        Number of independent fluctuation channels.
    std
        Target standard deviation of each channel.
    max_per_cycle
        Highest frequency in fluctuations per gait cycle.
    min_frequencies
        At least this many frequencies (1/loop, 2/loop, …) even when the loop is short.
    """
    n_freq = max(0, int(np.floor(cycles * max_per_cycle)), int(min_frequencies))
    if n_freq == 0 or std <= 0.0:
        return PeriodicNoise(cycles, np.zeros((channels, 0)), np.zeros((channels, 0)))
    frequencies = np.arange(1, n_freq + 1)
    amplitude = 1.0 / np.sqrt(frequencies)  # power ∝ 1/f
    phases = rng.uniform(0.0, 2.0 * np.pi, size=(channels, n_freq))
    weights = np.maximum(rng.normal(1.0, 0.25, size=(channels, n_freq)), 0.3) * amplitude
    # Sum of sinusoids with amplitudes w has variance Σ w²/2: rescale to the requested std.
    weights *= std / np.sqrt(0.5 * np.add.reduce(weights**2, axis=1, keepdims=True))
    return PeriodicNoise(cycles, weights, phases)


class PeriodicNoise:
    """Evaluable fluctuation channels, periodic in gait phase with period ``cycles``."""

    def __init__(self, cycles: int, weights: np.ndarray, phases: np.ndarray) -> None:
        self.cycles = cycles
        self.weights = weights  # (channels, n_freq)
        self.phases = phases
        self.frequencies = np.arange(1, weights.shape[1] + 1)  # 1/loop, 2/loop, …

    def __call__(self, phase: np.ndarray, channel: int) -> np.ndarray:
        """Value of ``channel`` at gait ``phase`` (any shape)."""
        phase = np.asarray(phase, dtype=float)
        if self.weights.shape[1] == 0:
            return np.zeros_like(phase)
        angle = 2.0 * np.pi * phase[..., None] * self.frequencies / self.cycles + self.phases[channel]
        return np.add.reduce(self.weights[channel] * np.cos(angle), axis=-1)

    def all(self, phase: np.ndarray) -> np.ndarray:
        """Every channel at ``phase`` (shape ``(F,)``), shape ``(channels, F)``: one basis, two products."""
        phase = np.asarray(phase, dtype=float)
        channels = self.weights.shape[0]
        if self.weights.shape[1] == 0:
            return np.zeros((channels, phase.shape[0]))
        angle = 2.0 * np.pi * phase[:, None] * self.frequencies / self.cycles  # (F, K)
        # cos(a + p) = cos a cos p − sin a sin p
        return (self.weights * np.cos(self.phases)) @ np.cos(angle).T - (self.weights * np.sin(self.phases)) @ np.sin(angle).T

    def integral(self, phase: np.ndarray, channel: int) -> np.ndarray:
        """∫₀^phase of ``channel`` (zero at 0, periodic because every term has zero mean)."""
        phase = np.asarray(phase, dtype=float)
        if self.weights.shape[1] == 0:
            return np.zeros_like(phase)
        omega = 2.0 * np.pi * self.frequencies / self.cycles
        start = self.phases[channel]
        angle = phase[..., None] * omega + start
        return np.add.reduce(self.weights[channel] / omega * (np.sin(angle) - np.sin(start)), axis=-1)


# ---------------------------------------------------------------------------------------
# The walk's own variation: per-cycle fluctuations, slow drifts, a person's asymmetries

TIME, LENGTH, AMPLITUDE, WIDTH = 0, 1, 2, 3
"""Channels of :attr:`WalkVariation.cycle`: stride time, stride length, swing amplitudes, step width."""
TRUNK_PITCH, TRUNK_ROLL, HEAD_PITCH, HEAD_YAW, HEAD_ROLL, ARM_SIDE, ARM_PHASE = range(7)
"""Channels of :attr:`WalkVariation.drift` (unit standard deviation): trunk pitch and sideways
lean, head pitch, yaw and roll, left/right arm-swing balance, arm timing."""
DRIFT_CHANNELS = 7
ARM_ASYMMETRY = 0.08
"""Largest left/right ratio of arm swing a walker has (±8 %; people: a few % to 25 %)."""
STEP_ASYMMETRY = 0.025
"""Largest shift of the left footprints, as a fraction of a step (step asymmetry up to 5 %)."""


@dataclass(frozen=True)
class WalkVariation:
    """Everything random about one walk, drawn once from its seed.

    Attributes
    ----------
    cycle : PeriodicNoise
        Per-cycle fluctuations of relative size ``cv`` (channels :data:`TIME` …
        :data:`WIDTH`); stride time and length are 1/f-correlated (Hausdorff 1995).
    drift : PeriodicNoise
        Slow unit-variance drifts (channels :data:`TRUNK_PITCH` … :data:`ARM_PHASE`), scaled by
        each sub-motion: a posture that never quite repeats, a head that wobbles, arms whose
        balance and timing wander.
    path : PeriodicNoise
        One unit-variance channel, at most one fluctuation per two cycles: the path's sideways
        wander (scaled by ``path_wander``), so the walk is not along a ruled line.
    arm_ratio : float
        This walker's left/right arm-swing ratio (1 ± :data:`ARM_ASYMMETRY`).
    step_shift : float
        Fraction of a step by which the left footprints lie ahead (± :data:`STEP_ASYMMETRY`).
    """

    cycle: PeriodicNoise
    drift: PeriodicNoise
    path: PeriodicNoise
    arm_ratio: float
    step_shift: float


def draw_variation(rng: np.random.Generator, cycles: int, regularity: float) -> WalkVariation:
    """The walk's :class:`WalkVariation`; draws, in order: cycle noise, drifts, path, the asymmetries.

    The cycle-to-cycle size is ``cv = 0.8 % + 5 % · (1 − regularity)`` (1.8 % at the default;
    people 1–3 %, gait-facts.md §5.11); drifts reach up to two fluctuations per cycle.
    """
    cv = 0.008 + 0.05 * (1.0 - regularity)
    cycle = periodic_pink_noise(rng, cycles, channels=4, std=cv)
    drift = periodic_pink_noise(rng, cycles, channels=DRIFT_CHANNELS, std=1.0, max_per_cycle=2.0)
    path = periodic_pink_noise(rng, cycles, channels=1, std=1.0, max_per_cycle=0.5, min_frequencies=1)
    arm_ratio = 1.0 + float(rng.uniform(-ARM_ASYMMETRY, ARM_ASYMMETRY))
    step_shift = float(rng.uniform(-STEP_ASYMMETRY, STEP_ASYMMETRY))
    return WalkVariation(cycle, drift, path, arm_ratio, step_shift)
