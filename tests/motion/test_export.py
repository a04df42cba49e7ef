"""Generated walks as BVH documents."""

from __future__ import annotations

import numpy as np

from actorsh.bvh import format_bvh, forward_kinematics_doc, parse_bvh
from actorsh.motion import gait, params, quality, skeleton
from actorsh.motion.export import motion_to_document
from tests.motion.helpers import positions

J = skeleton.JOINT_INDEX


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
