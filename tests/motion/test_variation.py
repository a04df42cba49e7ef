"""The walk's variation: stride-to-stride fluctuation, drifts, asymmetry, pauses — seeded and seamless."""

from __future__ import annotations

import numpy as np
import pytest

from actorsh.motion import gait, gait_measures
from actorsh.motion import gait_analysis as ga
from actorsh.motion.variation import ARM_ASYMMETRY, STEP_ASYMMETRY, draw_variation, periodic_pink_noise


def test_drift_channels_evaluated_together_equal_one_by_one() -> None:
    noise = periodic_pink_noise(np.random.default_rng(1), 4, channels=3, std=1.0, max_per_cycle=2.0)
    phase = np.linspace(0.0, 4.0, 97)
    assert np.allclose(noise.all(phase), np.stack([noise(phase, c) for c in range(3)]))
    assert periodic_pink_noise(np.random.default_rng(1), 1, 1, 1.0, max_per_cycle=0.5, min_frequencies=1).weights.shape[1] == 1


def test_a_walker_s_asymmetries_are_drawn_within_their_bounds() -> None:
    draws = [draw_variation(np.random.default_rng(seed), 4, 0.8) for seed in range(50)]
    arms = np.array([d.arm_ratio for d in draws])
    steps = np.array([d.step_shift for d in draws])
    assert np.all(np.abs(arms - 1.0) <= ARM_ASYMMETRY) and np.ptp(arms) > ARM_ASYMMETRY
    assert np.all(np.abs(steps) <= STEP_ASYMMETRY) and np.ptp(steps) > STEP_ASYMMETRY


@pytest.mark.parametrize("seed", [0, 7])
def test_default_walk_varies_like_a_person_over_eight_cycles(seed: int) -> None:
    """Measured on positions: stride-length CV 1.5–3 % (people ≈1–3 %, the issue's goal),
    head and trunk roll within the 28 real walks' range (2.1–18.5°, 2.0–4.9°), no two
    cycles alike, some left/right asymmetry."""
    walk = ga.from_motion(gait.generate(cycles=8, fps=60, seed=seed))
    measures = gait_measures.variation_measures(walk)
    assert 1.5 <= measures["stride_length_cv"] <= 3.0
    assert 3.0 < measures["head_roll"] < 12.0 and 2.0 < measures["trunk_roll"] < 5.0
    assert measures["closest_cycles_cm"] > 0.3
    assert 0.8 < measures["arm_leg_r"] < 0.97
    assert measures["step_asymmetry_pct"] > 0.5 or measures["arm_asymmetry_pct"] > 2.0


def test_regularity_scales_the_stride_to_stride_variation() -> None:
    def cv(regularity: float) -> float:
        return gait_measures.variation_measures(ga.from_motion(gait.generate({"regularity": regularity}, cycles=12, fps=60, seed=2)))["stride_time_cv"]

    assert cv(0.1) > 2.0 * cv(0.95)


def test_hesitation_pauses_in_double_support_and_the_loop_still_closes() -> None:
    calm = gait.generate({"hesitation": 0.0}, cycles=6, fps=60, seed=4)
    hesitant = gait.generate({"hesitation": 1.0}, cycles=6, fps=60, seed=4)
    assert hesitant.n_frames > calm.n_frames + 0.3 * 60  # the pauses take time
    step = np.diff(hesitant.phase)
    slow = step < 0.25 * np.median(step)
    assert slow.any()
    both_down = hesitant.stance[1:][slow]
    assert np.all(both_down[:, 0] & both_down[:, 1])  # a pause finds both feet planted
    wrap = np.abs(hesitant.euler[0] - hesitant.euler[-1]).max()
    assert wrap <= 1.5 * np.abs(np.diff(hesitant.euler, axis=0)).max(axis=(1, 2)).max()


def test_the_path_wanders_sideways_as_asked() -> None:
    straight = gait.generate({"path_wander": 0.0}, cycles=4, fps=60, seed=1)
    wandering = gait.generate({"path_wander": 10.0}, cycles=4, fps=60, seed=1)
    assert np.ptp(wandering.root_positions[:, 0]) > np.ptp(straight.root_positions[:, 0]) + 5.0
