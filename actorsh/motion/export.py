"""Generated motions as BVH documents in actorsh's layout (DESIGN.md §3)."""

from __future__ import annotations

from actorsh.bvh import BvhDocument, document_from_arrays
from actorsh.motion import skeleton
from actorsh.motion.gait import Motion


def motion_to_document(motion: Motion) -> BvhDocument:
    """The BVH document of a generated walk: root ``Hips`` with 6 channels, ZXY everywhere."""
    return document_from_arrays(
        names=skeleton.JOINT_NAMES,
        parents=skeleton.PARENTS,
        offsets=skeleton.OFFSETS,
        rotations_deg=motion.euler,
        root_positions=motion.root_positions,
        frame_time=1.0 / motion.fps,
        end_sites=[joint.end_site for joint in skeleton.JOINTS],
    )
