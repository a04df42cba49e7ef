"""The walking generator: determinism, planted feet, looping, natural features, emotion cues."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.bvh import format_bvh, forward_kinematics_doc, parse_bvh
from actorsh.errors import UsageError
from actorsh.motion import gait, params, quality, skeleton
from actorsh.motion.export import motion_to_document
from actorsh.motion.fourier import KNEE_FLEXION

J = skeleton.JOINT_INDEX
DOF = {name: index for index, name in enumerate(skeleton.DOF_NAMES)}


def positions(motion: gait.Motion) -> np.ndarray:
    return quality.world_positions(motion.euler, motion.root_positions)[0]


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


def test_unknown_parameter_is_a_usage_error() -> None:
    with pytest.raises(UsageError, match="unknown parameter"):
        params.make_params({"sped": 1.0})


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


def test_stance_ball_does_not_move_while_the_foot_is_flat_or_rolling_over_it() -> None:
    motion = gait.generate(cycles=2, fps=120)
    ball = positions(motion)[:, J["LeftToeBase"]]
    low = ball[:, 1] < 2.55  # the ToeBase joint sits 2.5 cm up when it carries weight
    runs = np.split(np.flatnonzero(low), np.flatnonzero(np.diff(np.flatnonzero(low)) > 1) + 1)
    assert len(runs) >= 2
    for run in runs:
        if run.size > 5:
            drift = np.ptp(ball[run][:, [0, 2]], axis=0).max()
            assert drift < 0.05  # cm


def test_bvh_round_trip_keeps_the_physics() -> None:
    rng = np.random.default_rng(11)
    for index in range(10):
        motion = gait.generate(params.random_params(rng), cycles=2, fps=30, seed=index)
        document = parse_bvh(format_bvh(motion_to_document(motion)))
        world, _ = forward_kinematics_doc(document)
        ours = positions(motion)
        assert np.abs(world - ours).max() < 1e-4
        feet = world[:, [J["LeftFoot"], J["LeftToeBase"], J["RightFoot"], J["RightToeBase"]]]
        assert quality.skating_ratio(feet, document.fps) <= 0.02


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


def _one_cycle(motion: gait.Motion) -> slice:
    starts = motion.cycle_starts
    return slice(int(starts[0]), int(starts[1]) if len(starts) > 1 else motion.n_frames)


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


def test_thorax_counter_rotates_and_arms_swing_against_legs() -> None:
    motion = gait.generate(cycles=2, fps=60)
    angles = motion.dof_angles()
    pelvis, spine = angles[:, DOF["Hips.Y"]], angles[:, DOF["Spine.Y"]] + angles[:, DOF["Chest.Y"]]
    assert np.corrcoef(pelvis, spine)[0, 1] < -0.8
    left_hip, left_shoulder = angles[:, DOF["LeftUpLeg.X"]], angles[:, DOF["LeftArm.Y"]]
    assert np.corrcoef(left_hip, left_shoulder)[0, 1] < -0.7
    right_shoulder = angles[:, DOF["RightArm.Y"]]
    assert np.corrcoef(left_hip, right_shoulder)[0, 1] > 0.7


def test_knee_never_locks_and_follows_the_normative_shape() -> None:
    motion = gait.generate(cycles=1, fps=100)
    knee = motion.dof_angles()[:, DOF["LeftLeg.X"]]
    assert knee.min() >= 0.9
    assert 50.0 < knee.max() < 80.0  # swing peak ≈60–65°
    normative = KNEE_FLEXION(motion.phase % 1.0)
    assert np.corrcoef(knee, normative)[0, 1] > 0.85
    assert np.sqrt(np.mean((knee - normative) ** 2)) < 12.0


# ------------------------------------------------------------------ emotion cues (gait-facts §3)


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


def test_heavy_footfalls_jolt_the_body_at_heel_strike() -> None:
    def jolt(heaviness: float) -> float:
        motion = gait.generate({"heaviness": heaviness}, cycles=2, fps=120)
        pitch = motion.dof_angles()[:, DOF["Chest.X"]]
        return float(np.abs(np.diff(pitch, n=2)).max())

    assert jolt(1.0) > 1.5 * jolt(0.0)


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
