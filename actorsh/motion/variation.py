"""Seeded, smooth, loop-periodic fluctuations with a 1/f-like spectrum.

Real strides vary by ≈1–3 % from one to the next, and the fluctuations are long-range
correlated rather than white (Hausdorff 1995, gait-facts.md §5.11). A sum of sinusoids whose
periods divide the loop length, with power ∝ 1/f, gives exactly that while keeping the whole
motion periodic, so a walk of N cycles still loops seamlessly.
"""

from __future__ import annotations

import numpy as np


def periodic_pink_noise(
    rng: np.random.Generator, cycles: int, channels: int, std: float, max_per_cycle: float = 1.0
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
    """
    n_freq = max(0, int(np.floor(cycles * max_per_cycle)))
    if n_freq == 0 or std <= 0.0:
        return PeriodicNoise(cycles, np.zeros((channels, 0)), np.zeros((channels, 0)))
    frequencies = np.arange(1, n_freq + 1)
    amplitude = 1.0 / np.sqrt(frequencies)  # power ∝ 1/f
    phases = rng.uniform(0.0, 2.0 * np.pi, size=(channels, n_freq))
    weights = rng.normal(1.0, 0.25, size=(channels, n_freq)).clip(0.3, None) * amplitude
    # Sum of sinusoids with amplitudes w has variance Σ w²/2: rescale to the requested std.
    weights *= std / np.sqrt(0.5 * np.sum(weights**2, axis=1, keepdims=True))
    return PeriodicNoise(cycles, weights, phases)


class PeriodicNoise:
    """Evaluable fluctuation channels, periodic in gait phase with period ``cycles``."""

    def __init__(self, cycles: int, weights: np.ndarray, phases: np.ndarray) -> None:
        self.cycles = cycles
        self.weights = weights  # (channels, n_freq)
        self.phases = phases

    def __call__(self, phase: np.ndarray, channel: int) -> np.ndarray:
        """Value of ``channel`` at gait ``phase`` (any shape)."""
        phase = np.asarray(phase, dtype=float)
        if self.weights.shape[1] == 0:
            return np.zeros_like(phase)
        frequencies = np.arange(1, self.weights.shape[1] + 1)
        angle = 2.0 * np.pi * phase[..., None] * frequencies / self.cycles + self.phases[channel]
        return np.sum(self.weights[channel] * np.cos(angle), axis=-1)

    def integral(self, phase: np.ndarray, channel: int) -> np.ndarray:
        """∫₀^phase of ``channel`` (zero at 0, periodic because every term has zero mean)."""
        phase = np.asarray(phase, dtype=float)
        if self.weights.shape[1] == 0:
            return np.zeros_like(phase)
        frequencies = np.arange(1, self.weights.shape[1] + 1)
        omega = 2.0 * np.pi * frequencies / self.cycles
        start = self.phases[channel]
        angle = phase[..., None] * omega + start
        return np.sum(self.weights[channel] / omega * (np.sin(angle) - np.sin(start)), axis=-1)
