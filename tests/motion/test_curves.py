"""Shared curve helpers: eases, the energy phase warp, heel impacts, anatomical → channel."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.motion import curves, skeleton

X = np.linspace(-0.5, 1.5, 401)


@pytest.mark.parametrize("ease", [curves.smoothstep, curves.smootherstep])
def test_eases_go_from_0_to_1_monotonically_and_symmetrically(ease) -> None:  # type: ignore[no-untyped-def]
    y = ease(X)
    assert np.all(y[X <= 0.0] == 0.0) and np.all(y[X >= 1.0] == 1.0)
    assert np.all(np.diff(y) >= 0.0)
    inside = np.linspace(0.0, 1.0, 101)
    assert np.allclose(ease(inside) + ease(1.0 - inside), 1.0)


def test_sharpen_keeps_extremes_and_zero_crossings_and_stays_monotone() -> None:
    assert curves.energy_sharpness(0.0) == 0.0 == curves.energy_sharpness(0.3)
    kappa = curves.energy_sharpness(1.0)
    assert 0.0 < kappa < 1.0
    fixed = np.array([0.0, 0.25, 0.5, 0.75, 1.0, 1.25])
    assert np.allclose(curves.sharpen(fixed, kappa), fixed)
    phase = np.linspace(0.0, 2.0, 801)
    assert np.all(np.diff(curves.sharpen(phase, kappa)) > 0.0)
    assert np.allclose(curves.sharpen(phase, 0.0), phase)


def test_heel_impacts_peak_just_after_each_heel_strike() -> None:
    phase = np.arange(1000) / 1000.0
    impacts = curves.heel_impacts(phase)
    assert curves.heel_impacts(np.array([0.04, 0.54])) == pytest.approx([1.0, 1.0])
    peaks = phase[np.flatnonzero((impacts[1:-1] > impacts[:-2]) & (impacts[1:-1] > impacts[2:])) + 1]
    assert np.allclose(peaks, [0.04, 0.54])
    assert impacts[np.abs(phase % 0.5 - 0.25) < 0.05].max() < 1e-6


def test_soft_clip_is_the_identity_inside_and_saturates_smoothly_outside() -> None:
    inside = np.linspace(-5.0, 25.0, 50)
    assert curves.soft_clip(inside, -10.0, 30.0) is inside
    wide = np.linspace(-100.0, 100.0, 2001)
    clipped = curves.soft_clip(wide, -10.0, 30.0)
    assert clipped.min() >= -10.0 and clipped.max() <= 30.0
    assert np.all(np.diff(clipped) >= 0.0)
    assert np.abs(np.diff(clipped)).max() <= np.abs(np.diff(wide)).max()


@pytest.mark.parametrize("joint", sorted({dof.joint for dof in skeleton.DOFS}))
def test_channels_from_anatomical_puts_each_dof_on_its_channel_with_its_sign(joint: str) -> None:
    dofs = [dof for dof in skeleton.DOFS if dof.joint == joint]
    angles = {dof.axis: np.full(3, 0.5 * (dof.low + dof.high)) for dof in dofs}
    channels = curves.channels_from_anatomical(joint, angles, 3)
    assert channels.shape == (3, 3)
    for dof in dofs:
        index = skeleton.CHANNEL_AXES.index(dof.axis)
        assert np.allclose(dof.sign * channels[:, index], angles[dof.axis])
    others = [axis for axis in skeleton.CHANNEL_AXES if axis not in angles]
    for axis in others:
        assert np.all(channels[:, skeleton.CHANNEL_AXES.index(axis)] == 0.0)
    extreme = curves.channels_from_anatomical(joint, {dof.axis: 1e3 for dof in dofs}, 2)
    for dof in dofs:
        assert dof.sign * extreme[0, skeleton.CHANNEL_AXES.index(dof.axis)] <= dof.high
