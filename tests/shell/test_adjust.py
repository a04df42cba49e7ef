"""``adjust``: the walk shown with changed generator parameters (actorsh.shell.adjust)."""

from __future__ import annotations

from pathlib import Path

import pytest

from actorsh.motion.params import DEFAULTS, SPEC_BY_NAME
from actorsh.shell.adjust import BASE_INDEX, STEP_SHARE, Adjuster
from tests.shell.conftest import make_shell


def _adjuster(synthesising: bool = False) -> Adjuster:
    return Adjuster(lambda walk: (dict(DEFAULTS), 100 + walk), synthesising=synthesising)


def test_a_step_is_a_share_of_the_range_and_stays_inside_it() -> None:
    adjuster = _adjuster()
    spec = SPEC_BY_NAME["speed"]
    offsets = adjuster.add_steps({}, {"speed": -1.0}, 3)
    assert offsets == {"speed": pytest.approx(-STEP_SHARE * (spec.high - spec.low), abs=1e-4)}
    far = adjuster.add_steps({}, {"speed": -50.0}, 3)
    assert DEFAULTS["speed"] + far["speed"] == pytest.approx(spec.low)  # never beyond the range


def test_dress_gives_one_index_per_base_and_offsets() -> None:
    adjuster = _adjuster()
    walk = adjuster.dress(3, {"speed": -0.2})
    assert walk >= BASE_INDEX and adjuster.owns(walk) and adjuster.base(walk) == 3
    assert adjuster.dress(3, {"speed": -0.2}) == walk and adjuster.dress(walk, {"speed": -0.2}) == walk
    assert adjuster.dress(3, {}) == 3
    params, seed = adjuster.synthesised_walk(walk)
    assert params["speed"] == pytest.approx(DEFAULTS["speed"] - 0.2) and seed == 103
    assert adjuster.applied(3, walk) == {"speed": pytest.approx(-0.2)}
    assert adjuster.describe(walk, {"id": "m0004", "word": "うきうき"})["id"] == "s0001"


def test_ids_beside_a_synthesising_policy_start_at_5001() -> None:
    adjuster = _adjuster(synthesising=True)
    assert adjuster.describe(adjuster.dress(0, {"glance": 4.0}), {"id": "s0001"})["id"] == "s5001"


def test_clips_cannot_be_adjusted() -> None:
    adjuster = Adjuster(None)
    assert not adjuster.can_adjust and adjuster.params(0) is None and adjuster.dress(0, {"speed": 0.1}) == 0


def test_adjust_in_the_shell_keeps_labels_and_writes_valid_bvh(tmp_path: Path) -> None:
    from actorsh.bvh import validate_bvh_text

    shell = make_shell("--seed 4", tmp_path / "out")
    try:
        first = shell.run_line("とぼとぼ")
        slower = shell.run_line("もうちょっとゆっくり")
        faster = shell.run_line("かなり速く")
    finally:
        shell.close()
    assert slower["intent"] == "adjust" and slower["adjust"]["speed"] < 0 < faster["adjust"]["speed"]
    assert abs(slower["adjust"]["speed"]) < abs(faster["adjust"]["speed"])  # もうちょっと 0.7 step, かなり 1.3
    for record in (slower, faster):
        motion = record["motion"]
        assert motion["synthesised"] is True and motion["basic"] == "sad" and motion["word"] == first["motion"]["word"]
        assert (motion["cluster18"], motion["cluster72"]) == (first["motion"]["cluster18"], first["motion"]["cluster72"])
        text = Path(motion["bvh"]).read_text(encoding="utf-8")
        assert not [i for i in validate_bvh_text(text) if i.severity == "error"]
