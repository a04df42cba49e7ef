"""The head: stabilised against the trunk, pitched by head_pitch, glancing around."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.motion import head, pelvis, skeleton, trunk
from tests.motion.helpers import Inputs, inputs


def _head(setup: Inputs, rng: np.random.Generator) -> tuple[dict[str, np.ndarray], trunk.TrunkMotion]:
    pose = pelvis.pelvis_angles(setup.values, setup.timing, setup.phase, np.ones_like(setup.phase))
    motion = trunk.trunk_motion(setup.values, setup.timing, setup.phase, pose)
    return head.head_channels(setup.values, setup.phase, motion, setup.drifts, rng), motion


def test_neck_cancels_the_trunk_pitch_and_head_pitch_tilts_the_gaze() -> None:
    x, y = skeleton.CHANNEL_AXES.index("X"), skeleton.CHANNEL_AXES.index("Y")
    channels, motion = _head(inputs({"head_pitch": 20.0, "trunk_lean": 10.0}), np.random.default_rng(0))
    neck_and_head = channels["Neck"][:, x] + channels["Head"][:, x]
    assert np.allclose(neck_and_head + 10.0 + motion.bob, 20.0 + 10.0 * (1.0 - 0.5 - 0.2))
    assert np.allclose(channels["Head"][:, y], -0.8 * motion.thorax_yaw)


def test_glance_draws_from_the_generator_only_when_asked() -> None:
    rng = np.random.default_rng(1)
    state = rng.bit_generator.state
    quiet, _ = _head(inputs({"glance": 0.0}), rng)
    assert rng.bit_generator.state == state
    looking, _ = _head(inputs({"glance": 30.0}), rng)
    assert rng.bit_generator.state != state
    y = skeleton.CHANNEL_AXES.index("Y")
    assert np.ptp(looking["Head"][:, y]) > np.ptp(quiet["Head"][:, y]) + 10.0


@pytest.mark.parametrize("cycles", [1, 2, 4, 6])
def test_glance_curve_loops_and_stays_within_one(cycles: int) -> None:
    phase = np.linspace(0.0, cycles, 200 * cycles + 1)
    curve = head.glance_curve(phase, np.random.default_rng(cycles))
    assert np.abs(curve).max() <= 1.0
    assert np.isclose(curve[0], curve[-1])
    assert np.ptp(curve) > 0.5


@pytest.mark.parametrize("cycles", [3, 5])
def test_glance_curve_loops_for_odd_cycle_counts(cycles: int) -> None:
    phase = np.linspace(0.0, cycles, 200 * cycles + 1)
    curve = head.glance_curve(phase, np.random.default_rng(cycles))
    assert np.isclose(curve[0], curve[-1], atol=1e-6)


def test_glances_are_not_tied_to_the_gait_cycle() -> None:
    """Over 8 cycles no cycle's glance pattern repeats another's (the old curve repeated every 2)."""
    cycles = 8
    phase = np.linspace(0.0, cycles, 120 * cycles, endpoint=False)
    curve = head.glance_curve(phase, np.random.default_rng(3)).reshape(cycles, 120)
    looking = [i for i in range(cycles) if np.abs(curve[i]).max() > 0.1]
    assert len(looking) >= 2
    differences = [np.abs(curve[i] - curve[j]).max() for i in looking for j in looking if i < j]
    assert min(differences) > 0.1


def test_the_head_rolls_a_little_with_each_step() -> None:
    z = skeleton.CHANNEL_AXES.index("Z")
    channels, _ = _head(inputs(), np.random.default_rng(0))
    roll = channels["Neck"][:, z]
    assert 2.0 < np.ptp(roll) < 8.0
