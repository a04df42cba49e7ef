"""Forward kinematics of a BVH document.

World positions ``(F, J, 3)`` and rotation matrices ``(F, J, 3, 3)`` of every joint of a
:class:`~actorsh.bvh.document.BvhDocument`, each joint rotated in its own Euler order, and the
End Sites' world positions ``(F, E, 3)``. Position channels replace the OFFSET on their axes,
as Blender reads them.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from actorsh.bvh.document import BvhDocument
from actorsh.motion.kinematics import euler_to_matrix, forward_kinematics


def _local_rotation_matrices(doc: BvhDocument) -> np.ndarray:
    """Local rotation matrices per frame and joint, shape ``(F, J, 3, 3)``."""
    angles = doc.rotations_deg()
    matrices = np.empty(angles.shape[:2] + (3, 3))
    for j, order in enumerate(doc.rotation_orders()):
        matrices[:, j] = euler_to_matrix(angles[:, j], order)
    return matrices


def forward_kinematics_doc(doc: BvhDocument) -> tuple[np.ndarray, np.ndarray]:
    """World positions and orientations of every joint of a document.

    Position channels replace the OFFSET on their axes (see :meth:`BvhDocument.local_translations`).

    Returns
    -------
    positions : np.ndarray
        Shape ``(F, J, 3)``, in the file's units.
    rotations : np.ndarray
        World rotation matrices, shape ``(F, J, 3, 3)``.
    """
    local_rotations = _local_rotation_matrices(doc)
    translations = doc.local_translations()
    parents = doc.parents
    roots = [j for j, parent in enumerate(parents) if parent < 0]
    if len(roots) == 1 and not any(joint.has_positions for joint in doc.joints[1:]):
        # The common case: static bones, one moving root.
        offsets = doc.offsets
        offsets[0] = 0.0
        return forward_kinematics(parents, offsets, local_rotations, translations[:, 0])
    return _forward_kinematics_animated(parents, translations, local_rotations)


def _forward_kinematics_animated(
    parents: Sequence[int], translations: np.ndarray, local_rotations: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """FK where every joint's translation may change per frame.

    Parameters
    ----------
    parents
        Parent index per joint; parents come first.
    translations
        Shape ``(F, J, 3)``.
    local_rotations
        Shape ``(F, J, 3, 3)``.

    Returns
    -------
    positions, rotations
        Shapes ``(F, J, 3)`` and ``(F, J, 3, 3)``.
    """
    positions = np.empty(translations.shape)
    rotations = np.empty(local_rotations.shape)
    for joint, parent in enumerate(parents):
        if parent < 0:
            rotations[:, joint] = local_rotations[:, joint]
            positions[:, joint] = translations[:, joint]
        else:
            rotations[:, joint] = rotations[:, parent] @ local_rotations[:, joint]
            moved = np.einsum("fij,fj->fi", rotations[:, parent], translations[:, joint])
            positions[:, joint] = positions[:, parent] + moved
    return positions, rotations


def end_site_positions(doc: BvhDocument) -> np.ndarray:
    """World positions of the End Sites.

    Returns
    -------
    np.ndarray
        Shape ``(F, E, 3)``, End Sites in the order of :meth:`BvhDocument.end_site_joints`.
    """
    positions, rotations = forward_kinematics_doc(doc)
    joints = doc.end_site_joints()
    result = np.empty((doc.n_frames, len(joints), 3))
    for e, j in enumerate(joints):
        site = doc.joints[j].end_site
        result[:, e] = positions[:, j] + rotations[:, j] @ site
    return result
