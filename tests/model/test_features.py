"""Gait features: exact Fourier recovery, non-integer cycles, real layout, cycle detection."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.errors import DataError
from actorsh.model.features import (as_real, cycle_starts_from_phase, find_cycle_starts, from_real, gait_features,
                              resample_cycles)


def _coefficients(rng: np.random.Generator, k: int) -> np.ndarray:
    coef = rng.normal(size=(k, 4)) * 10 + 1j * rng.normal(size=(k, 4)) * 10
    coef[:, 0] = coef[:, 0].real
    return coef


def _curve(coef: np.ndarray, phase: np.ndarray, extra_harmonic: float = 0.0) -> np.ndarray:
    """Angles ``(F, K)`` at gait phases ``phase`` (cycles, any real) from coefficients ``(K, 4)``."""
    h = np.arange(4)
    waves = np.exp(2j * np.pi * phase[:, None] * h[None, :])  # (F, 4)
    out = coef[:, 0].real[None, :] + (waves[:, None, 1:] * coef[None, :, 1:]).real.sum(axis=2)
    return out + extra_harmonic * np.cos(2 * np.pi * 5 * phase)[:, None]


def test_exact_recovery_when_a_cycle_is_64_frames() -> None:
    rng = np.random.default_rng(1)
    coef = _coefficients(rng, 40)
    start, period, frames = 5, 64, 5 + 3 * 64 + 7
    phase = (np.arange(frames) - start) / period
    curves = _curve(coef, phase, extra_harmonic=3.0)  # harmonic 5 must not leak into 0–3
    starts = [start, start + period, start + 2 * period, start + 3 * period]
    got = gait_features(curves, starts)
    assert got.shape == (40, 4)
    np.testing.assert_allclose(got, coef, atol=1e-9)
    assert np.all(got[:, 0].imag == 0)


def test_exact_recovery_when_cycles_are_multiples_of_the_sample_count() -> None:
    rng = np.random.default_rng(2)
    coef = _coefficients(rng, 7)
    phase = np.arange(2 * 128 + 1) / 128
    got = gait_features(_curve(coef, phase), [0, 128, 256])
    np.testing.assert_allclose(got, coef, atol=1e-9)


@pytest.mark.parametrize("period, tolerance", [(37.3, 0.02), (121.7, 0.002)])
def test_non_integer_cycle_length_with_fractional_starts(period: float, tolerance: float) -> None:
    """Linear interpolation between frames attenuates harmonic h by ≈ (πh/P)²/6."""
    rng = np.random.default_rng(3)
    coef = _coefficients(rng, 40)
    start = 3.4
    frames = int(start + 4 * period) + 2
    phase = (np.arange(frames) - start) / period
    starts = start + period * np.arange(5)
    got = gait_features(_curve(coef, phase), starts)
    scale = np.abs(coef).max()
    assert np.abs(got - coef).max() < tolerance * scale


def test_cycles_of_different_lengths_are_phase_aligned() -> None:
    rng = np.random.default_rng(4)
    coef = _coefficients(rng, 5)
    lengths = np.array([96.0, 104.5, 99.25, 110.0])
    starts = np.concatenate([[2.0], 2.0 + np.cumsum(lengths)])
    frames = int(starts[-1]) + 2
    t = np.arange(frames, dtype=float)
    # gait phase runs 0→1 across every cycle, whatever its length
    phase = np.interp(t, starts, np.arange(starts.size), left=np.nan, right=np.nan)
    phase = np.where(np.isnan(phase), (t - starts[0]) / lengths[0], phase)
    got = gait_features(_curve(coef, phase), starts)
    assert np.abs(got - coef).max() < 0.01 * np.abs(coef).max()


def test_rounded_integer_starts_of_a_non_integer_cycle() -> None:
    rng = np.random.default_rng(5)
    coef = _coefficients(rng, 10)
    period = 59.6
    frames = int(6 * period) + 3
    phase = np.arange(frames) / period
    starts = np.round(period * np.arange(7)).astype(int)
    got = gait_features(_curve(coef, phase), starts)
    assert np.abs(got - coef).max() < 0.03 * np.abs(coef).max()


def test_only_whole_cycles_are_used() -> None:
    rng = np.random.default_rng(6)
    coef = _coefficients(rng, 3)
    phase = (np.arange(300) - 20) / 64
    curves = _curve(coef, phase)
    curves[:20] = 1e6  # before the first start: never read
    curves[20 + 3 * 64 + 1:] = -1e6  # after the last start: never read
    got = gait_features(curves, [20, 84, 148, 212, 400])  # 400 lies beyond the clip
    np.testing.assert_allclose(got, coef, atol=1e-9)


def test_resampling_shape() -> None:
    cycles = resample_cycles(np.zeros((100, 4)), [0, 30, 60.5, 99], n_samples=16)
    assert cycles.shape == (3, 16, 4)


@pytest.mark.parametrize("starts", [[], [10], [10, 10], [500, 600]])
def test_no_whole_cycle_is_a_data_error(starts: list[float]) -> None:
    with pytest.raises(DataError):
        gait_features(np.zeros((100, 40)), starts)


def test_real_layout_round_trip() -> None:
    rng = np.random.default_rng(7)
    feats = rng.normal(size=(3, 5, 4)) + 1j * rng.normal(size=(3, 5, 4))
    real = as_real(feats)
    assert real.shape == (3, 40)
    np.testing.assert_array_equal(real[1, 8 * 2: 8 * 2 + 8:2], feats[1, 2].real)
    np.testing.assert_array_equal(real[1, 8 * 2 + 1: 8 * 2 + 8:2], feats[1, 2].imag)
    np.testing.assert_array_equal(from_real(real, 5), feats)
    assert as_real(feats[0]).shape == (1, 40)


def _foot_height(frames: int, period: float, fps: float, rng: np.random.Generator,
                 noise: float) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(frames)
    wave = np.sin(2 * np.pi * t / period)
    height = 2.0 + 15.0 * np.clip(wave, 0.0, None) + rng.normal(scale=noise, size=frames)
    # landing: the sine goes from positive (swing) to negative (stance) at t = P/2 + kP
    truth = period / 2 + period * np.arange(int(frames / period) + 1)
    return height, truth[truth < frames - 1]


def test_cycle_starts_from_noisy_heights() -> None:
    rng = np.random.default_rng(8)
    fps, period = 60.0, 66.3
    height, truth = _foot_height(600, period, fps, rng, noise=0.6)
    height[200] += 12.0  # a single-frame spike while standing
    got = find_cycle_starts(height, fps)
    assert got.dtype.kind == "i"
    assert len(got) == len(truth)
    assert np.all(np.abs(got - truth) <= 2)


def test_contact_at_the_first_frame_is_not_an_onset() -> None:
    contact = np.zeros(200, dtype=bool)
    contact[:30] = True
    contact[80:130] = True
    contact[170:] = True
    np.testing.assert_array_equal(find_cycle_starts(contact, 60.0), [80, 170])


def test_boolean_flicker_is_ignored() -> None:
    contact = np.zeros(300, dtype=bool)
    for start in (40, 110, 180, 250):
        contact[start:start + 40] = True
    contact[60] = False  # one-frame dropout during stance
    contact[95] = True  # one-frame false contact during swing
    np.testing.assert_array_equal(find_cycle_starts(contact, 60.0), [40, 110, 180, 250])


def test_flat_heights_have_no_onsets() -> None:
    assert find_cycle_starts(np.full(100, 3.0), 30.0).size == 0


def test_detected_starts_feed_gait_features() -> None:
    rng = np.random.default_rng(9)
    fps, period = 120.0, 130.0
    height, _ = _foot_height(800, period, fps, rng, noise=0.2)
    starts = find_cycle_starts(height, fps)
    coef = _coefficients(rng, 4)
    phase = (np.arange(800) - period / 2) / period
    got = gait_features(_curve(coef, phase), starts)
    assert np.all(np.abs(starts - (period / 2 + period * np.arange(starts.size))) <= 2)
    # a start off by a frame or two turns phases, not amplitudes or means
    scale = np.abs(coef).max()
    assert np.abs(got[:, 0] - coef[:, 0]).max() < 0.01 * scale
    assert np.abs(np.abs(got[:, 1:]) - np.abs(coef[:, 1:])).max() < 0.02 * scale


def test_periodic_clip_uses_its_last_cycle_and_phase_gives_exact_starts() -> None:
    rng = np.random.default_rng(10)
    coef = _coefficients(rng, 6)
    period, cycles = 61.4, 3
    frames = int(round(period * cycles))  # 184 frames: the loop closes at frame 184 ≡ 0
    stride = frames / cycles
    phase = np.arange(frames) / stride
    curves = _curve(coef, phase)
    starts = cycle_starts_from_phase(phase)
    np.testing.assert_allclose(starts, stride * np.arange(cycles + 1), atol=1e-9)
    assert resample_cycles(curves, starts).shape[0] == cycles - 1
    assert resample_cycles(curves, starts, periodic=True).shape[0] == cycles
    got = gait_features(curves, starts, periodic=True)
    assert np.abs(got - coef).max() < 0.01 * np.abs(coef).max()


def test_phase_must_increase() -> None:
    with pytest.raises(DataError):
        cycle_starts_from_phase([0.0, 0.5, 0.4])
