"""three.js BVHLoader (the real consumer) reads our files exactly as our FK says.

Skips when Node/npm are missing, unless ``ACTORSH_REQUIRE_ORACLES=1`` (CI), which fails.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from actorsh.bvh import BvhDocument, document_from_arrays, forward_kinematics_doc, read_bvh, validate_bvh_text, write_bvh
from actorsh.motion import skeleton
from tests.bvh.helpers import FIXTURES
from tests.oracles.threejs import OracleUnavailable, ensure_node_modules, oracles_required, parse_with_threejs, threejs_available


def _unavailable(reason: str) -> None:
    if oracles_required():
        pytest.fail(f"three.js oracle required (ACTORSH_REQUIRE_ORACLES=1) but unavailable: {reason}")
    pytest.skip(f"three.js oracle unavailable: {reason}")


@pytest.fixture(scope="module")
def threejs() -> None:
    """Make sure Node and the pinned three.js are usable, or skip/fail."""
    if not threejs_available():
        _unavailable("node (and npm, to install three) not found on PATH")
    try:
        ensure_node_modules()
    except OracleUnavailable as exc:
        _unavailable(str(exc))


def walk_like(frames: int = 31, order_seed: int = 1) -> BvhDocument:
    """The actorsh skeleton swinging its limbs with smooth sines while moving along +Z."""
    t = np.arange(frames) / 30.0
    rng = np.random.default_rng(order_seed)
    amplitude = rng.uniform(-35, 35, (len(skeleton.JOINTS), 3))
    phase = rng.uniform(0, 2 * np.pi, (len(skeleton.JOINTS), 3))
    rotations = amplitude * np.sin(2 * np.pi * t[:, None, None] + phase)
    positions = np.column_stack([2 * np.sin(2 * np.pi * t), skeleton.ROOT_HEIGHT + np.cos(4 * np.pi * t), 120 * t])
    return document_from_arrays(skeleton.JOINT_NAMES, skeleton.PARENTS, skeleton.OFFSETS, rotations, positions,
                                1 / 30, end_sites=[j.end_site for j in skeleton.JOINTS])


def hand_made_documents() -> dict[str, BvhDocument]:
    docs = {"chain": read_bvh(FIXTURES / "chain.bvh"), "walk": walk_like(), "walk2": walk_like(frames=7, order_seed=2)}
    single = walk_like(frames=2)
    docs["two-frames"] = single
    return docs


def test_threejs_reads_our_files_like_our_fk(threejs: None, tmp_path: Path) -> None:
    docs = hand_made_documents()
    paths = []
    for name, doc in docs.items():
        paths.append(write_bvh(doc, tmp_path / f"{name}.bvh"))
    # Re-read so that FK uses exactly the numbers in the files (%.6f, 7-decimal frame time).
    written = [read_bvh(path) for path in paths]
    max_frames = max(doc.n_frames for doc in written)
    frame_time = written[0].frame_time
    assert all(doc.frame_time == frame_time for doc in written)
    times = [k * frame_time for k in range(max_frames)]
    results = parse_with_threejs(paths, joint="*", times=times)
    assert [Path(r["path"]) for r in results] == paths
    for doc, result in zip(written, results):
        assert validate_bvh_text(Path(result["path"]).read_text()) == []
        assert result["ok"], result
        assert result["warnings"] == []
        ends = len(doc.end_site_joints())
        assert result["bones"] == len(doc.joints) + ends
        assert result["bone_names"].count("ENDSITE") == ends
        # three.js keeps key times as float32.
        assert result["duration"] == pytest.approx((doc.n_frames - 1) * doc.frame_time, rel=1e-6, abs=1e-9)
        assert result["tracks"] == 2 * len(doc.joints)
        ours, _ = forward_kinematics_doc(doc)
        for j, name in enumerate(doc.names):
            theirs = np.array(result["positions"][name][: doc.n_frames])
            np.testing.assert_allclose(theirs, ours[:, j], atol=1e-3, err_msg=f"{result['path']} {name}")


def test_oracle_sees_the_pitfalls_the_validator_rejects(threejs: None, tmp_path: Path) -> None:
    """The oracle has teeth: the pitfall table's three.js column is reproduced."""
    text = (FIXTURES / "chain.bvh").read_text()
    cases = {
        "lower": text.replace("CHANNELS 3 Zrotation", "CHANNELS 3 zrotation", 1),
        "offset": text.replace("\tOFFSET 0.000000 0.000000 0.000000\n\tCHANNELS 6", "\tOFFSET 0.000000 95.000000 0.000000\n\tCHANNELS 6"),
        "more": text.replace("Frames: 3", "Frames: 5"),
    }
    paths = []
    for name, case in cases.items():
        assert any(issue.severity == "error" for issue in validate_bvh_text(case))
        path = tmp_path / f"{name}.bvh"
        path.write_text(case)
        paths.append(path)
    lower, offset, more = parse_with_threejs(paths, joint="Hips", times=[0.0])
    assert any("Invalid channel type" in warning for warning in lower["warnings"])
    assert offset["ok"] and offset["positions"]["Hips"][0][1] == pytest.approx(185.0)  # 95 + 90: doubled
    assert not more["ok"] and "TypeError" in more["error"]


def test_threejs_reads_generated_walks_like_our_fk(threejs: None, tmp_path: Path) -> None:
    """Walks from the generator itself (random parameters, several lengths and frame rates)."""
    from actorsh.motion import gait, params
    from actorsh.motion.export import motion_to_document

    rng = np.random.default_rng(7)
    paths, docs = [], []
    for index, (cycles, fps) in enumerate([(1, 30.0), (2, 60.0), (3, 24.0)]):
        motion = gait.generate(params.random_params(rng), cycles=cycles, fps=fps, seed=index)
        path = write_bvh(motion_to_document(motion), tmp_path / f"generated{index}.bvh")
        paths.append(path)
        docs.append(read_bvh(path))
    for path, doc in zip(paths, docs):
        times = [k * doc.frame_time for k in range(doc.n_frames)]
        (result,) = parse_with_threejs([path], joint=["LeftFoot", "RightHand", "Head"], times=times)
        assert result["ok"] and result["warnings"] == []
        assert result["bones"] == len(skeleton.JOINTS) + sum(j.end_site is not None for j in skeleton.JOINTS)
        assert result["duration"] == pytest.approx((doc.n_frames - 1) * doc.frame_time, rel=1e-6)
        ours, _ = forward_kinematics_doc(doc)
        for name in ("LeftFoot", "RightHand", "Head"):
            theirs = np.array(result["positions"][name])
            np.testing.assert_allclose(theirs, ours[:, doc.joint_index(name)], atol=1e-3, err_msg=f"{path} {name}")
