"""The pelvis: its rotation, and the root's forward speed change, sway and emergent bob."""

from __future__ import annotations

import numpy as np

from actorsh.motion import gait, pelvis, skeleton
from tests.motion.helpers import inputs

DOF = {name: index for index, name in enumerate(skeleton.DOF_NAMES)}


def test_vertical_bob_twice_per_stride_lowest_after_heel_strike() -> None:
    motion = gait.generate(cycles=1, fps=100)
    height = motion.root_positions[:, 1]
    assert 2.5 < np.ptp(height) < 7.0  # 4–5 cm at free speed (gait-facts §1.4)
    spectrum = np.abs(np.fft.rfft(height - height.mean()))
    assert np.argmax(spectrum[1:6]) + 1 == 2  # the second harmonic dominates
    lowest = motion.phase[np.argmin(height)] % 0.5
    assert lowest < 0.15


def test_root_speed_varies_within_the_stride() -> None:
    motion = gait.generate(cycles=1, fps=100)
    speed = np.gradient(motion.root_positions[:, 2]) * motion.fps
    relative = np.ptp(speed) / speed.mean()
    assert relative > 0.1


def test_vertical_bounce_flattens_or_deepens_the_bob_within_its_limit() -> None:
    flat = gait.generate({"vertical_bounce": 0.0}, cycles=2, fps=60)
    assert np.ptp(flat.root_positions[:, 1]) < 1e-9
    for speed in (0.6, 1.35, 2.0):
        deep = gait.generate({"vertical_bounce": 2.5, "speed": speed, "knee_crouch": 20.0}, cycles=2, fps=60)
        assert np.ptp(deep.root_positions[:, 1]) <= pelvis.MAX_BOB_CM + 1e-9


def test_pelvis_rotation_scales_only_the_rotation() -> None:
    setup = inputs()
    ones = np.ones_like(setup.phase)
    angles = {
        scale: pelvis.pelvis_angles({**setup.values, "pelvis_rotation": scale}, setup.timing, setup.phase, ones)
        for scale in (0.0, 1.0, 2.0)
    }
    assert np.all(angles[0.0].rotation == 0.0)
    assert np.allclose(angles[2.0].rotation, 2.0 * angles[1.0].rotation)
    assert np.array_equal(angles[2.0].tilt, angles[0.0].tilt) and np.array_equal(angles[2.0].obliquity, angles[0.0].obliquity)
    channels = angles[1.0].channels()
    assert channels.shape == (setup.phase.shape[0], 3)
    assert np.allclose(-channels[:, 2], angles[1.0].rotation)  # Hips.Y is written with sign −


def test_root_starts_at_the_origin_and_sways_toward_the_stance_leg() -> None:
    motion = gait.generate({"lateral_sway": 2.0}, cycles=2, fps=100)
    root = motion.root_positions
    assert root[0, 2] == 0.0
    left_stance_only = motion.stance[:, 0] & ~motion.stance[:, 1]
    right_stance_only = motion.stance[:, 1] & ~motion.stance[:, 0]
    assert root[left_stance_only, 0].mean() > 0.5 > -0.5 > root[right_stance_only, 0].mean()  # left is +X
