"""The BVH data model: channel names, joints and whole documents, as they stand in a file.

A :class:`BvhDocument` mirrors a file exactly: joints in depth-first file order with their
names, OFFSETs ``(3,)``, channels in file order and End Sites, and the motion ``(F, C)`` with
one column per channel. :func:`document_from_arrays` builds one in actorsh's own layout from
per-joint arrays (rotations ``(F, J, 3)``, root positions ``(F, 3)``).

Position channels on joints other than the root (e.g. the Bandai Namco dataset) are read the
way Blender reads them: the channel values *replace* the joint's OFFSET as its translation from
the parent (:meth:`BvhDocument.local_translations`). three.js instead adds them to the OFFSET,
which is why the validator rejects such files for output.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

POSITION_CHANNELS: tuple[str, ...] = ("Xposition", "Yposition", "Zposition")
ROTATION_CHANNELS: tuple[str, ...] = ("Xrotation", "Yrotation", "Zrotation")
CHANNEL_NAMES: tuple[str, ...] = POSITION_CHANNELS + ROTATION_CHANNELS
DEFAULT_ROTATION_ORDER: str = "ZXY"
ROTATION_ORDERS: tuple[str, ...] = ("ZXY", "ZYX")
"""Rotation orders the writer and validator accept for actorsh output (ZYX for CMU tools)."""


def rotation_channels(order: str) -> tuple[str, ...]:
    """BVH channel names of an Euler order, e.g. ``"ZXY"`` → Zrotation Xrotation Yrotation."""
    return tuple(f"{axis}rotation" for axis in order)


def root_channels(order: str = DEFAULT_ROTATION_ORDER) -> tuple[str, ...]:
    """The six root channels actorsh writes: positions X Y Z, then rotations in ``order``."""
    return POSITION_CHANNELS + rotation_channels(order)


@dataclass(eq=False)
class BvhJoint:
    """One ROOT or JOINT of a BVH hierarchy.

    Attributes
    ----------
    name
        Joint name as in the file.
    parent
        Index of the parent joint in :attr:`BvhDocument.joints`, ``-1`` for a root.
    offset
        Rest offset from the parent, shape ``(3,)``.
    channels
        Channel names in file order, e.g. ``("Zrotation", "Xrotation", "Yrotation")``.
    end_site
        Offset of the joint's End Site, shape ``(3,)``, or ``None``.
    """

    name: str
    parent: int
    offset: np.ndarray
    channels: tuple[str, ...]
    end_site: np.ndarray | None = None

    def __post_init__(self) -> None:
        self.offset = np.asarray(self.offset, dtype=float).reshape(3)
        self.channels = tuple(self.channels)
        if self.end_site is not None:
            self.end_site = np.asarray(self.end_site, dtype=float).reshape(3)

    @property
    def rotation_order(self) -> str:
        """Euler order of the rotation channels, completed to three axes.

        Axes without a channel are appended in X, Y, Z order; their angle is always zero,
        so where they go does not change the rotation.
        """
        axes = [name[0] for name in self.channels if name in ROTATION_CHANNELS]
        return "".join(axes + [axis for axis in "XYZ" if axis not in axes])

    @property
    def has_positions(self) -> bool:
        """Whether the joint has any position channel."""
        return any(name in POSITION_CHANNELS for name in self.channels)


@dataclass(eq=False)
class BvhDocument:
    """A whole BVH file: hierarchy plus motion.

    Attributes
    ----------
    joints
        ROOT and JOINT entries in depth-first file order (End Sites live on their joint).
    frame_time
        Seconds per frame, > 0.
    motion
        Channel values, shape ``(F, C)`` with ``C`` the total channel count, columns in
        file order.
    """

    joints: list[BvhJoint]
    frame_time: float
    motion: np.ndarray = field(repr=False)

    def __post_init__(self) -> None:
        self.motion = np.asarray(self.motion, dtype=float)
        if self.motion.ndim == 1 and self.motion.size == self.n_channels:
            self.motion = self.motion.reshape(1, -1)
        if self.motion.ndim != 2 or self.motion.shape[1] != self.n_channels:
            raise ValueError(
                f"motion must have shape (frames, {self.n_channels}), not {self.motion.shape}"
            )

    @property
    def n_frames(self) -> int:
        """Number of frames ``F``."""
        return int(self.motion.shape[0])

    @property
    def n_channels(self) -> int:
        """Total number of channels ``C``."""
        return sum(len(joint.channels) for joint in self.joints)

    @property
    def fps(self) -> float:
        """Frames per second (``1 / frame_time``)."""
        return 1.0 / self.frame_time

    @property
    def names(self) -> list[str]:
        """Joint names in file order."""
        return [joint.name for joint in self.joints]

    @property
    def parents(self) -> list[int]:
        """Parent index per joint (``-1`` for roots)."""
        return [joint.parent for joint in self.joints]

    @property
    def offsets(self) -> np.ndarray:
        """Rest offsets, shape ``(J, 3)``."""
        return np.array([joint.offset for joint in self.joints]).reshape(-1, 3)

    def joint_index(self, name: str) -> int:
        """Index of the joint called ``name`` (``KeyError`` when absent)."""
        for index, joint in enumerate(self.joints):
            if joint.name == name:
                return index
        raise KeyError(name)

    def channel_slices(self) -> list[slice]:
        """Columns of :attr:`motion` that belong to each joint, in joint order."""
        slices, start = [], 0
        for joint in self.joints:
            slices.append(slice(start, start + len(joint.channels)))
            start += len(joint.channels)
        return slices

    def rotation_orders(self) -> list[str]:
        """Each joint's Euler order (see :attr:`BvhJoint.rotation_order`)."""
        return [joint.rotation_order for joint in self.joints]

    def rotations_deg(self) -> np.ndarray:
        """Euler angles per joint in the joint's own order.

        Returns
        -------
        np.ndarray
            Shape ``(F, J, 3)``; ``[:, j, i]`` is the angle about axis
            ``rotation_orders()[j][i]`` in degrees (0 for an axis without a channel).
        """
        result = np.zeros((self.n_frames, len(self.joints), 3))
        for j, (joint, cols) in enumerate(zip(self.joints, self.channel_slices())):
            order = joint.rotation_order
            for k, name in enumerate(joint.channels):
                if name in ROTATION_CHANNELS:
                    result[:, j, order.index(name[0])] = self.motion[:, cols.start + k]
        return result

    def local_translations(self) -> np.ndarray:
        """Each joint's translation from its parent, per frame.

        The OFFSET, with every axis that has a position channel replaced by that
        channel's value (Blender's reading of position channels).

        Returns
        -------
        np.ndarray
            Shape ``(F, J, 3)``.
        """
        result = np.broadcast_to(self.offsets, (self.n_frames, len(self.joints), 3)).copy()
        for j, (joint, cols) in enumerate(zip(self.joints, self.channel_slices())):
            for k, name in enumerate(joint.channels):
                if name in POSITION_CHANNELS:
                    result[:, j, "XYZ".index(name[0])] = self.motion[:, cols.start + k]
        return result

    def root_positions(self) -> np.ndarray:
        """Translation of the first root per frame, shape ``(F, 3)``.

        The position channels where present, else the OFFSET (see
        :meth:`local_translations`). For actorsh files (root OFFSET 0) this is simply the
        ``Xposition Yposition Zposition`` columns.
        """
        return self.local_translations()[:, 0]

    def end_site_joints(self) -> list[int]:
        """Indices of the joints that have an End Site, in file order."""
        return [j for j, joint in enumerate(self.joints) if joint.end_site is not None]


def document_from_arrays(
    names: Sequence[str],
    parents: Sequence[int],
    offsets: np.ndarray,
    rotations_deg: np.ndarray,
    root_positions: np.ndarray,
    frame_time: float,
    end_sites: Sequence[np.ndarray | Sequence[float] | None] | None = None,
    rotation_order: str = DEFAULT_ROTATION_ORDER,
) -> BvhDocument:
    """Build a document in actorsh's layout (root 6 channels, others 3 rotations).

    Parameters
    ----------
    names, parents
        Per joint, depth-first order; ``parents[0] == -1``.
    offsets
        Shape ``(J, 3)``; the root's row is written as given (actorsh uses zeros).
    rotations_deg
        Shape ``(F, J, 3)``, columns in ``rotation_order``.
    root_positions
        Shape ``(F, 3)``.
    frame_time
        Seconds per frame.
    end_sites
        Per joint an End Site offset ``(3,)`` or ``None``; default: none.
    rotation_order
        ``"ZXY"`` (default) or another order string.
    """
    rotations_deg = np.asarray(rotations_deg, dtype=float)
    root_positions = np.asarray(root_positions, dtype=float).reshape(-1, 3)
    offsets = np.asarray(offsets, dtype=float).reshape(-1, 3)
    sites = list(end_sites) if end_sites is not None else [None] * len(names)
    joints = []
    for j, name in enumerate(names):
        channels = root_channels(rotation_order) if parents[j] < 0 else rotation_channels(rotation_order)
        site = None if sites[j] is None else np.asarray(sites[j], dtype=float)
        joints.append(BvhJoint(name, int(parents[j]), offsets[j], channels, site))
    columns = []
    for j, parent in enumerate(parents):
        if parent < 0:
            columns.append(root_positions)
        columns.append(rotations_deg[:, j])
    return BvhDocument(joints, float(frame_time), np.concatenate(columns, axis=1))
