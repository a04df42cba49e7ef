"""``--vmc [HOST:PORT]``: stream the current walk in real time over the VMC protocol.

VMC is OSC over UDP (``reference/bvh-interop.md`` §4). A sender thread loops the current
walk at its own frame rate and switches as soon as a new walk is presented. Each frame is

- ``/VMC/Ext/OK (int)1 (int)3 (int)0`` — loaded, calibrated, normal mode (V2.5 form),
- ``/VMC/Ext/T (float)seconds`` since the stream started,
- ``/VMC/Ext/Root/Pos "root" px py pz qx qy qz qw`` — the walker's travel over the
  floor (hips x and z, identity rotation),
- ``/VMC/Ext/Bone/Pos <HumanBodyBones name> px py pz qx qy qz qw`` for every mapped joint,

packed greedily into OSC bundles of at most :data:`MAX_BUNDLE` bytes. All arguments after
the names are OSC floats (receivers such as EVMC4U silently drop ints).

Values are the bone's Unity *local* transform: metres, left-handed, Y up. Our BVH is in
centimetres, right-handed, facing +Z with the character's left at +X, so each position is
mirrored as ``p = (-x, y, z) / 100`` and each rotation as ``q = (qx, -qy, -qz, qw)``.
Bone positions are the rest offsets (receivers that synchronise bone positions would
otherwise collapse the avatar); the Hips carry their height (``0, y, 0``), the root the
travel. Our rest pose is a T-pose facing +Z, like a normalised VRM avatar's.
"""

from __future__ import annotations

import ipaddress
import socket
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from actorsh.bvh import BvhDocument, parse_bvh
from actorsh.errors import DataError
from actorsh.i18n import tr
from actorsh.motion.kinematics import euler_to_matrix
from actorsh.sinks.base import PresentedWalk
from actorsh.sinks.latest import LatestWorker

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 39539
MAX_BUNDLE = 1500
"""Largest OSC bundle sent, in bytes (the VMC rule)."""

HUMAN_BODY_BONES: tuple[str, ...] = (
    "Hips", "LeftUpperLeg", "RightUpperLeg", "LeftLowerLeg", "RightLowerLeg", "LeftFoot", "RightFoot",
    "Spine", "Chest", "Neck", "Head", "LeftShoulder", "RightShoulder", "LeftUpperArm", "RightUpperArm",
    "LeftLowerArm", "RightLowerArm", "LeftHand", "RightHand", "LeftToes", "RightToes", "LeftEye", "RightEye",
    "Jaw",
    *(f"{side}{finger}{part}" for side in ("Left", "Right")
      for finger in ("Thumb", "Index", "Middle", "Ring", "Little")
      for part in ("Proximal", "Intermediate", "Distal")),
    "UpperChest",
)
"""Unity's ``HumanBodyBones`` names (without ``LastBone``)."""

BONE_MAP: dict[str, str] = {
    "Hips": "Hips", "Spine": "Spine", "Chest": "Chest", "Neck": "Neck", "Head": "Head",
    # Common names in other BVH libraries.
    "Spine1": "Chest", "Spine2": "UpperChest", "UpperChest": "UpperChest",
}
for _side in ("Left", "Right"):
    BONE_MAP.update({
        f"{_side}Shoulder": f"{_side}Shoulder", f"{_side}Arm": f"{_side}UpperArm",
        f"{_side}ForeArm": f"{_side}LowerArm", f"{_side}Hand": f"{_side}Hand",
        f"{_side}UpLeg": f"{_side}UpperLeg", f"{_side}Leg": f"{_side}LowerLeg",
        f"{_side}Foot": f"{_side}Foot", f"{_side}ToeBase": f"{_side}Toes", f"{_side}Toe": f"{_side}Toes",
    })
del _side


def matrix_to_quaternion(matrix: np.ndarray) -> np.ndarray:
    """Rotation matrices to unit quaternions.

    Parameters
    ----------
    matrix
        Shape ``(..., 3, 3)``, proper rotations.

    Returns
    -------
    np.ndarray
        Shape ``(..., 4)`` as ``(x, y, z, w)`` with ``w >= 0``.
    """
    m = np.asarray(matrix, dtype=float)
    trace = m[..., 0, 0] + m[..., 1, 1] + m[..., 2, 2]
    # Shepperd: the four candidate 4|q_i|^2 values; use the largest for stability.
    cands = np.stack([
        1 + 2 * m[..., 0, 0] - trace, 1 + 2 * m[..., 1, 1] - trace, 1 + 2 * m[..., 2, 2] - trace, 1 + trace,
    ], axis=-1)
    pick = np.argmax(cands, axis=-1)
    s = np.sqrt(np.maximum(np.take_along_axis(cands, pick[..., None], -1)[..., 0], 1e-12))
    d0, d1, d2 = m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]
    p01, p02, p12 = m[..., 0, 1] + m[..., 1, 0], m[..., 0, 2] + m[..., 2, 0], m[..., 1, 2] + m[..., 2, 1]
    rows = (  # 2·(x, y, z, w) when the picked candidate is |4 x²|, |4 y²|, |4 z²| or |4 w²|
        (s, p01 / s, p02 / s, d0 / s),
        (p01 / s, s, p12 / s, d1 / s),
        (p02 / s, p12 / s, s, d2 / s),
        (d0 / s, d1 / s, d2 / s, s),
    )
    q = np.zeros(m.shape[:-2] + (4,))
    for k, row in enumerate(rows):
        q = np.where((pick == k)[..., None], np.stack(row, axis=-1), q)
    q *= 0.5
    q *= np.where(q[..., 3:4] < 0, -1.0, 1.0)
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


@dataclass
class VmcFrames:
    """A walk converted to VMC values, ready to send frame by frame.

    Attributes
    ----------
    bones
        HumanBodyBones name per sent joint.
    positions
        Local positions, shape ``(F, B, 3)``, Unity metres.
    rotations
        Local rotations, shape ``(F, B, 4)``, Unity ``(x, y, z, w)``.
    root
        Root (travel) positions, shape ``(F, 3)``, Unity metres.
    frame_time
        Seconds per frame.
    skipped
        Joint names with no HumanBodyBones counterpart (not sent).
    """

    bones: list[str]
    positions: np.ndarray
    rotations: np.ndarray
    root: np.ndarray
    frame_time: float
    skipped: list[str]

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        return int(self.rotations.shape[0])

    @classmethod
    def from_document(cls, doc: BvhDocument, unit: float = 0.01) -> "VmcFrames":
        """Convert a BVH document (``unit`` metres per file unit; 0.01 for centimetres)."""
        angles = doc.rotations_deg()
        local = np.empty(angles.shape[:2] + (3, 3))
        for j, order in enumerate(doc.rotation_orders()):
            local[:, j] = euler_to_matrix(angles[:, j], order)
        quats = matrix_to_quaternion(local)
        quats[..., 1:3] *= -1.0  # mirror across X: (qx, -qy, -qz, qw)
        translations = doc.local_translations() * unit
        translations[..., 0] *= -1.0  # mirror across X: (-x, y, z)
        chosen, bones, skipped, seen = [], [], [], set()
        for j, name in enumerate(doc.names):
            bone = BONE_MAP.get(name, name if name in HUMAN_BODY_BONES else None)
            if bone is None or bone in seen:
                skipped.append(name)
                continue
            seen.add(bone)
            chosen.append(j)
            bones.append(bone)
        positions = translations[:, chosen].copy()
        root = np.zeros((doc.n_frames, 3))
        roots = [k for k, j in enumerate(chosen) if doc.joints[j].parent < 0]
        for k in roots:
            root[:, 0], root[:, 2] = positions[:, k, 0], positions[:, k, 2]
            positions[:, k, 0] = 0.0
            positions[:, k, 2] = 0.0
        return cls(bones, positions, quats[:, chosen].copy(), root, float(doc.frame_time), skipped)


def frame_bundles(frames: VmcFrames, index: int, seconds: float) -> list[bytes]:
    """The OSC bundles (as datagrams) of one frame, each at most :data:`MAX_BUNDLE` bytes."""
    from pythonosc.osc_bundle_builder import IMMEDIATELY, OscBundleBuilder
    from pythonosc.osc_message_builder import OscMessageBuilder

    def message(address: str, *args: object) -> object:
        builder = OscMessageBuilder(address=address)
        for arg in args:
            builder.add_arg(arg)
        return builder.build()

    messages = [message("/VMC/Ext/OK", 1, 3, 0), message("/VMC/Ext/T", float(seconds))]
    root = frames.root[index]
    messages.append(message("/VMC/Ext/Root/Pos", "root", float(root[0]), float(root[1]), float(root[2]),
                            0.0, 0.0, 0.0, 1.0))
    for b, bone in enumerate(frames.bones):
        p, q = frames.positions[index, b], frames.rotations[index, b]
        messages.append(message("/VMC/Ext/Bone/Pos", bone, *(float(v) for v in p), *(float(v) for v in q)))
    bundles: list[bytes] = []
    group: list[object] = []
    size = 16  # "#bundle\0" + time tag
    for msg in messages:
        need = 4 + msg.size  # type: ignore[attr-defined]
        if group and size + need > MAX_BUNDLE:
            bundles.append(_bundle(group, OscBundleBuilder, IMMEDIATELY))
            group, size = [], 16
        group.append(msg)
        size += need
    if group:
        bundles.append(_bundle(group, OscBundleBuilder, IMMEDIATELY))
    return bundles


def _bundle(group: list[object], builder_type: type, timetag: int) -> bytes:
    builder = builder_type(timetag)
    for msg in group:
        builder.add_content(msg)
    data = builder.build().dgram
    assert len(data) <= MAX_BUNDLE, len(data)
    return data


def _is_loopback(address: str) -> bool:
    """Whether a resolved address is a loopback address."""
    try:
        return ipaddress.ip_address(address.split("%", 1)[0]).is_loopback
    except ValueError:
        return False


class VmcSink(LatestWorker):
    """Loop the current walk to a VMC receiver (a "Marionette") over UDP.

    Parameters
    ----------
    host, port
        The receiver (default 127.0.0.1:39539).
    warn_once
        ``warn_once(key, line)`` of the owning :class:`~actorsh.sinks.base.SinkSet`.

    Raises
    ------
    OSError
        When ``host`` cannot be resolved.
    """

    name = "vmc"

    def __init__(self, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT,
                 warn_once: Callable[[str, str], None] | None = None) -> None:
        self.host, self.port = host, int(port)
        self._warn_once = warn_once or (lambda key, line: None)
        family, _, _, _, self._address = socket.getaddrinfo(host, self.port, type=socket.SOCK_DGRAM)[0]
        self._socket = socket.socket(family, socket.SOCK_DGRAM)
        if _is_loopback(self._address[0]):  # else sendto binds the wildcard: reachable from the network
            self._socket.bind(("::1" if family == socket.AF_INET6 else "127.0.0.1", 0))
        self.frames_sent = 0
        self._start_worker()

    def _stopped(self) -> None:
        """Stop sending: the socket is closed once the sender thread is gone."""
        self._socket.close()

    def _convert(self, walk: PresentedWalk) -> VmcFrames | None:
        try:
            frames = VmcFrames.from_document(parse_bvh(walk.bvh_text, str(walk.path or "<walk>")))
        except (DataError, ValueError) as exc:
            self._warn_once("vmc:parse", tr(f"警告: VMC に送れない BVH です（{exc}）。",
                                            f"warning: this BVH cannot be sent over VMC ({exc})."))
            return None
        if frames.skipped:
            self._warn_once("vmc:skipped", tr(
                f"注意: VMC の標準ボーンにない関節は送りません: {', '.join(frames.skipped)}",
                f"note: joints without a HumanBodyBones counterpart are not sent: {', '.join(frames.skipped)}"))
        return frames

    def _run(self) -> None:
        t0 = time.monotonic()
        frames: VmcFrames | None = None
        version, start, k = 0, t0, 0
        while not self._slot.closed:
            if frames is None or self._slot.version > version:
                item = self._slot.take(timeout=0.5 if frames is None else 0)
                if item is not None:
                    version, walk = item
                    converted = self._convert(walk)
                    if converted is not None:
                        frames, start, k = converted, time.monotonic(), 0
                if frames is None:
                    continue
            now = time.monotonic()
            due = start + k * frames.frame_time
            if now - due > 0.25:  # suspended or overloaded: resynchronise, never burst
                start, k = now - k * frames.frame_time, k
            self._send(frames, k % frames.n_frames, now - t0)
            k += 1
            delay = start + k * frames.frame_time - time.monotonic()
            if delay > 0:
                self._slot.wait_newer(version, delay)

    def _send(self, frames: VmcFrames, index: int, seconds: float) -> None:
        try:
            for data in frame_bundles(frames, index, seconds):
                self._socket.sendto(data, self._address)
            self.frames_sent += 1
        except OSError as exc:
            self._warn_once("vmc:send", tr(
                f"警告: VMC 送信に失敗しました（{exc}）。受信側が戻れば再開します。",
                f"warning: VMC send failed ({exc}); will keep trying."))


__all__ = ["VmcSink", "VmcFrames", "frame_bundles", "matrix_to_quaternion", "BONE_MAP", "HUMAN_BODY_BONES"]
