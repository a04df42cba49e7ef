"""The ankle's normative curve at the walk's speed, and how closely the walks follow it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from actorsh.motion import gait, gait_measures, params
from actorsh.motion.gait_report import read_band
from actorsh.motion import gait_analysis as ga
from actorsh.motion.leg_ankle import CGM_ANKLE, CGM_STANCE, ankle_goal

PCT = np.linspace(0.0, 1.0, 51)


def _over_cycle(speed_factor: float, stance: float) -> np.ndarray:
    in_stance = PCT < stance
    return ankle_goal(speed_factor, in_stance, np.where(in_stance, PCT / stance, (PCT - stance) / (1.0 - stance)))


def test_at_free_speed_the_goal_is_the_cgm_mean() -> None:
    assert _over_cycle(1.0, CGM_STANCE) == pytest.approx(np.array(CGM_ANKLE), abs=0.05)


def test_slow_walks_push_off_less_and_fast_ones_more() -> None:
    """Schwartz 2008: push-off −5.7° very slow … −22° fast (gait-facts.md §1.5)."""
    push = {sf: _over_cycle(sf, 0.6)[28:40].min() for sf in (0.45, 0.8, 1.0, 1.4)}
    assert push[0.45] > push[0.8] > push[1.0] > push[1.4]
    assert push[0.45] > -6.0 and push[1.4] < -15.0


def test_the_goal_is_continuous_at_toe_off() -> None:
    for sf in (0.3, 0.7, 1.0, 1.3, 1.6):
        end_of_stance = ankle_goal(sf, np.array([True]), np.array([1.0]))
        start_of_swing = ankle_goal(sf, np.array([False]), np.array([0.0]))
        assert end_of_stance == pytest.approx(start_of_swing, abs=1e-9)


def _ankle_fit(values: dict[str, float], cycles: int = 4, seed: int = 0) -> float:
    walk = ga.from_motion(gait.generate(values, cycles=cycles, fps=60, seed=seed))
    sd = np.ones(51)
    return float(np.mean([gait_measures.normative_fit(walk, side, "ankle", np.array(CGM_ANKLE), sd)["r"] for side in ga.SIDES]))


def test_default_ankle_follows_the_normative_shape() -> None:
    """The default walk's mean ankle cycle correlates with CGM2.3's (the old roll-over, with
    the heel set by the knee alone and no push-off: r = 0.40 over these 4 cycles)."""
    assert _ankle_fit({}) >= 0.7


def test_slow_walk_ankle_keeps_the_normative_shape() -> None:
    """A slow walk's ankle correlates positively with CGM2.3's (the old generator's slow walk
    at 0.7 m/s: r = −0.17, dorsiflexed through pre-swing and swing, no push-off). It cannot
    follow it closely: a slow walk pushes off little (Schwartz 2008)."""
    assert _ankle_fit({"speed": 0.7}) >= 0.15


def _slow_draws(count: int) -> list[dict[str, float]]:
    rng = np.random.default_rng(16)
    draws = []
    for _ in range(count):
        values = params.random_params(rng)
        values["speed"] = float(rng.uniform(0.3, 0.9))
        draws.append(values)
    return draws


def _worst_retraction(draws: list[dict[str, float]]) -> float:
    worst = 0.0
    for seed, values in enumerate(draws):
        walk = ga.from_motion(gait.generate(values, cycles=4, fps=30, seed=seed))
        worst = max(worst, gait_measures.leg_measures(walk)["thigh_retraction"])
    return worst


def test_slow_random_walks_do_not_paw_back_before_contact() -> None:
    """Issue 16: no thigh retraction over 5° (real walks: median 0.6°, max 4.8°); we ask ≤ 4°
    (the old generator: 6.6° in the worst of these 8, 7.9° in the worst of 80)."""
    assert _worst_retraction(_slow_draws(8)) <= 4.0


@pytest.mark.slow
def test_many_slow_random_walks_do_not_paw_back_before_contact() -> None:
    assert _worst_retraction(_slow_draws(80)) <= 4.0


NORMS = Path(__file__).resolve().parents[3] / "shared" / "reference" / "gait_mean_curves_CGM23_spont.csv"


@pytest.mark.skipif(not NORMS.is_file(), reason="needs the shared CGM2.3 table (../shared/reference)")
def test_default_knee_and_ankle_lie_in_the_cgm_band_in_the_walks_own_phase() -> None:
    """The legs round of 12-25: ankle 49–51 → 82–84 %, knee 69 → 76–80 % over seeds 0–4 (the
    ankle's misses are mid-swing, the clearance the skating measure asks for)."""
    band = read_band(NORMS)
    motion = gait.generate(cycles=8, fps=60.0, seed=0)
    for dof, panel, least in (("Foot.X", "ankle", 80.0), ("Leg.X", "knee", 75.0)):
        ours = gait_measures.own_phase_cycle(motion, dof)
        assert 100.0 * np.mean(np.abs(ours - band.mean[panel]) <= band.sd[panel]) >= least, panel
