"""The gait composer: determinism, validation, physics over random parameters, looping, length,
emotion cues, per-cycle variation. Tests of one sub-motion live in its own file (test_legs.py, …)."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.errors import UsageError
from actorsh.motion import gait, params, quality, skeleton

J = skeleton.JOINT_INDEX
DOF = {name: index for index, name in enumerate(skeleton.DOF_NAMES)}


def test_same_inputs_give_the_same_walk_and_seeds_vary_it() -> None:
    first = gait.generate({"speed": 1.1}, cycles=4, seed=3)
    again = gait.generate({"speed": 1.1}, cycles=4, seed=3)
    other = gait.generate({"speed": 1.1}, cycles=4, seed=4)
    assert np.array_equal(first.euler, again.euler)
    assert np.array_equal(first.root_positions, again.root_positions)
    difference = np.abs(first.euler - other.euler).mean()
    assert 0.01 < difference < 2.0  # small, correlated variation — not a different walk


@pytest.mark.parametrize("name,value", [("speed", 5.0), ("arm_swing", -1.0), ("energy", float("nan"))])
def test_out_of_range_parameter_names_itself_and_its_range(name: str, value: float) -> None:
    with pytest.raises(UsageError) as error:
        gait.generate({name: value})
    spec = params.SPEC_BY_NAME[name]
    assert name in error.value.en and f"{spec.low:g}" in error.value.en and f"{spec.high:g}" in error.value.en


def _check_physics(motion: gait.Motion) -> quality.Quality:
    measured = quality.measure(motion.euler, motion.root_positions, motion.fps)
    assert measured.skating_ratio <= 0.02, measured
    assert measured.penetration_cm <= 0.5, measured
    assert measured.limit_violation_deg == 0.0, measured
    return measured


@pytest.mark.parametrize("fps", [24.0, 30.0, 60.0, 120.0])
def test_random_parameters_keep_feet_planted_and_joints_in_range(fps: float) -> None:
    rng = np.random.default_rng(int(fps))
    for index in range(40):
        motion = gait.generate(params.random_params(rng), cycles=2, fps=fps, seed=index)
        _check_physics(motion)


@pytest.mark.slow
def test_thousands_of_random_parameter_vectors() -> None:
    rng = np.random.default_rng(2026)
    worst = 0.0
    for index in range(3000):
        motion = gait.generate(params.random_params(rng), cycles=2, fps=60.0, seed=index)
        worst = max(worst, _check_physics(motion).skating_ratio)
    assert worst <= 0.02


def test_loop_is_seamless() -> None:
    for cycles in (1, 3):
        motion = gait.generate({"regularity": 0.2}, cycles=cycles, fps=60, seed=5)
        steps = np.abs(np.diff(motion.euler, axis=0)).max(axis=(1, 2))
        wrap = np.abs(motion.euler[0] - motion.euler[-1]).max()
        assert wrap <= 1.5 * steps.max()
        # The root keeps going: one loop covers exactly `cycles` strides, so the step from the
        # last frame to the next loop's first is an ordinary forward step.
        loop_cm = motion.timing.stride_length * 100.0 * cycles
        wrap_step = loop_cm - (motion.root_positions[-1, 2] - motion.root_positions[0, 2])
        steps = np.diff(motion.root_positions[:, 2])
        assert steps.min() > 0
        assert 0.8 * steps.min() <= wrap_step <= 1.2 * steps.max()


def test_length_options() -> None:
    timing = gait.gait_timing(params.make_params())
    assert gait.generate(cycles=3, fps=50).n_frames == round(3 * timing.stride_time * 50)
    by_seconds = gait.generate(seconds=10.0, fps=50)
    assert abs(by_seconds.n_frames / 50 - 10.0) < timing.stride_time
    with pytest.raises(UsageError):
        gait.generate(cycles=0)
    with pytest.raises(UsageError):
        gait.generate(fps=5)


def test_motion_arrays_have_the_documented_shapes() -> None:
    motion = gait.generate(cycles=3, fps=30)
    frames = motion.n_frames
    assert motion.euler.shape == (frames, len(skeleton.JOINTS), 3)
    assert motion.root_positions.shape == (frames, 3) and motion.phase.shape == (frames,)
    assert motion.stance.shape == (frames, 2) and motion.stance.dtype == bool
    assert list(motion.cycle_starts) == [int(np.argmax(motion.phase >= k)) for k in range(3)]
    assert motion.dof_angles().shape == (frames, skeleton.N_DOFS)
    assert np.all(np.isfinite(motion.euler)) and np.all(np.isfinite(motion.root_positions))


def test_timeline_distance_advances_one_stride_per_cycle() -> None:
    grid = np.linspace(0.0, 2.0, 129)
    timeline = gait.Timeline(np.zeros(4), 2, 150.0, grid, 0.01 * np.sin(np.pi * grid))
    phase = np.linspace(0.0, 2.0, 50)
    assert np.allclose(timeline.distance(phase + 2.0) - timeline.distance(phase), 300.0)
    assert np.all(np.diff(timeline.distance(phase)) > 0.0)


def _one_cycle(motion: gait.Motion) -> slice:
    starts = motion.cycle_starts
    return slice(int(starts[0]), int(starts[1]) if len(starts) > 1 else motion.n_frames)




def _cues(settings: dict[str, float]) -> dict[str, float]:
    motion = gait.generate(settings, cycles=4, fps=60, seed=1)
    world, rotations = quality.world_positions(motion.euler, motion.root_positions)
    angles = motion.dof_angles()
    root = motion.root_positions
    duration = (motion.n_frames - 1) / motion.fps
    head_forward = rotations[:, J["Head"], :, 2]
    chest_up = rotations[:, J["Chest"], :, 1]
    cycle_frames = np.diff(motion.cycle_starts)
    acceleration = np.diff(world[:, J["LeftHand"]], n=2, axis=0) * motion.fps**2
    jerk = np.diff(acceleration, axis=0) * motion.fps
    return {
        "speed": (root[-1, 2] - root[0, 2]) / 100.0 / duration,
        "cadence": 2 * 60.0 / (cycle_frames.mean() / motion.fps),
        "stride": motion.timing.stride_length,
        "head_down": float(np.mean(np.rad2deg(np.arcsin(-head_forward[:, 1])))),
        "trunk_flexion": float(np.mean(np.rad2deg(np.arcsin(chest_up[:, 2])))),
        "arm_swing": float(np.ptp(angles[:, DOF["LeftArm.Y"]])),
        "elbow": float(angles[:, DOF["LeftForeArm.Y"]].mean()),
        "elbow_swing": float(np.ptp(angles[:, DOF["LeftForeArm.Y"]])),
        "knee_mean": float(angles[:, DOF["LeftLeg.X"]].mean()),
        "bob": float(np.ptp(root[:, 1])),
        "sway": float(np.ptp(root[:, 0])),
        "shoulder_up": float(world[:, J["LeftArm"], 1].mean() - world[:, J["Neck"], 1].mean()),
        "jerk": float(np.median(np.linalg.norm(jerk, axis=1))),
        "glance": float(np.ptp(angles[:, DOF["Head.Y"]])),
    }


CUE_SETTINGS = [
    # cue, parameter change, expected direction (+1 more / −1 less)
    ("speed", {"speed": 0.7}, -1),
    ("stride", {"walk_ratio": 0.45}, -1),
    ("cadence", {"walk_ratio": 0.45}, +1),
    ("head_down", {"head_pitch": 25.0}, +1),
    ("head_down", {"head_pitch": -5.0}, -1),
    ("trunk_flexion", {"trunk_lean": 12.0}, +1),
    ("trunk_flexion", {"trunk_lean": -8.0}, -1),
    ("arm_swing", {"arm_swing": 1.6}, +1),
    ("arm_swing", {"arm_swing": 0.4}, -1),
    ("elbow", {"elbow_flexion": 60.0}, +1),
    ("elbow_swing", {"forearm_swing": 1.8}, +1),
    ("knee_mean", {"knee_crouch": 8.0}, +1),
    ("bob", {"vertical_bounce": 1.8}, +1),
    ("bob", {"vertical_bounce": 0.4}, -1),
    ("sway", {"lateral_sway": 2.0}, +1),
    ("shoulder_up", {"shoulder_raise": 15.0}, +1),
    ("jerk", {"energy": 1.0}, +1),
    ("jerk", {"energy": 0.0}, -1),
    ("glance", {"glance": 25.0}, +1),
]


@pytest.fixture(scope="module")
def neutral_cues() -> dict[str, float]:
    return _cues({})


@pytest.mark.parametrize("cue,settings,direction", CUE_SETTINGS, ids=[f"{c}-{list(s)[0]}" for c, s, _ in CUE_SETTINGS])
def test_every_emotion_cue_is_reachable(cue: str, settings: dict, direction: int, neutral_cues: dict) -> None:
    changed = _cues(settings)[cue]
    assert np.sign(changed - neutral_cues[cue]) == direction, (cue, changed, neutral_cues[cue])
    assert abs(changed - neutral_cues[cue]) > 1e-3 * max(1.0, abs(neutral_cues[cue]))


def test_stride_variation_is_small_correlated_and_follows_regularity() -> None:
    def stride_times(regularity: float) -> np.ndarray:
        motion = gait.generate({"regularity": regularity}, cycles=64, fps=120, seed=9)
        return np.diff(motion.cycle_starts) / motion.fps

    steady, irregular = stride_times(0.95), stride_times(0.1)
    cv_steady = steady.std() / steady.mean()
    cv_irregular = irregular.std() / irregular.mean()
    assert 0.002 < cv_steady < 0.03
    assert cv_irregular > 1.5 * cv_steady
    centred = irregular - irregular.mean()
    lag1 = np.sum(centred[1:] * centred[:-1]) / np.sum(centred**2)
    assert lag1 > 0.2  # persistent (1/f-like), not white


def test_the_leg_joints_lie_in_one_block_in_the_order_the_legs_write_them() -> None:
    """``gait.generate`` writes the eight leg joints' channels as one block from ``_FIRST_LEG``."""
    from actorsh.motion import legs

    first = gait._FIRST_LEG
    names = [joint.name for joint in skeleton.JOINTS[first : first + 8]]
    assert names == [f"{side}{joint}" for side in ("Left", "Right") for joint in legs.LEG_JOINTS]
    motion = gait.generate(cycles=1, fps=30.0, seed=0)
    assert np.abs(motion.euler[:, first : first + 8]).max(axis=(0, 2)).min() > 0.0  # every leg joint moves
