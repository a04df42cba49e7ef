"""VMC over OSC/UDP: message formats, HumanBodyBones names, units, mirror, bundle size, rate."""

from __future__ import annotations

import socket
import time

import numpy as np
import pytest
from pythonosc.osc_bundle import OscBundle
from pythonosc.osc_message import OscMessage

from actorsh.motion import skeleton
from actorsh.motion.kinematics import euler_to_matrix
from actorsh.sinks import build_sinks
from actorsh.sinks.vmc import BONE_MAP, HUMAN_BODY_BONES, MAX_BUNDLE, VmcFrames, frame_bundles
from tests.sinks.helpers import presented, walk_doc, walk_text

EXPECTED_BONES = {BONE_MAP[name] for name in skeleton.JOINT_NAMES}


def type_tags(message: OscMessage) -> str:
    """The raw OSC type-tag string of a message (e.g. ``,sfffffff``)."""
    data = message.dgram
    end = data.index(b"\0")
    start = (end // 4 + 1) * 4  # the address is NUL-padded to a multiple of 4
    return data[start:data.index(b"\0", start)].decode()


def messages_of(datagram: bytes) -> list[OscMessage]:
    if OscBundle.dgram_is_bundle(datagram):
        out: list[OscMessage] = []
        for item in OscBundle(datagram):
            out.extend([item] if isinstance(item, OscMessage) else messages_of(item.dgram))
        return out
    return [OscMessage(datagram)]


def receive(sock: socket.socket, seconds: float) -> list[bytes]:
    datagrams, deadline = [], time.monotonic() + seconds
    while (left := deadline - time.monotonic()) > 0:
        sock.settimeout(left)
        try:
            datagrams.append(sock.recv(65536))
        except TimeoutError:
            break
    return datagrams


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def test_conversion_mirrors_into_unity_space() -> None:
    doc = walk_doc(fps=30, seed=5)
    frames = VmcFrames.from_document(doc)
    assert set(frames.bones) == EXPECTED_BONES and frames.skipped == []
    assert set(frames.bones) <= set(HUMAN_BODY_BONES)
    assert np.allclose(np.linalg.norm(frames.rotations, axis=-1), 1.0)
    mirror = np.diag([-1.0, 1.0, 1.0])
    angles = doc.rotations_deg()
    for b, bone in enumerate(frames.bones):
        j = doc.joint_index(next(n for n in doc.names if BONE_MAP[n] == bone))
        for f in (0, doc.n_frames // 2):
            ours = euler_to_matrix(angles[f, j], "ZXY")
            assert np.allclose(mirror @ ours @ mirror, quat_to_matrix(frames.rotations[f, b]), atol=1e-9)
        if bone != "Hips":  # rest offsets, metres, x mirrored
            assert np.allclose(frames.positions[:, b], mirror @ skeleton.OFFSETS[j] / 100.0)
    hips = frames.bones.index("Hips")
    root_cm = doc.root_positions()
    assert np.allclose(frames.positions[:, hips, 1], root_cm[:, 1] / 100.0)
    assert np.allclose(frames.positions[:, hips, [0, 2]], 0.0)
    assert np.allclose(frames.root[:, 0], -root_cm[:, 0] / 100.0)
    assert np.allclose(frames.root[:, 2], root_cm[:, 2] / 100.0)
    assert np.allclose(frames.root[:, 1], 0.0)
    left = frames.bones.index("LeftUpperArm")
    assert frames.positions[0, left, 0] < 0  # the character's left is Unity's -X


def test_bundles_stay_under_the_limit() -> None:
    frames = VmcFrames.from_document(walk_doc())
    bundles = frame_bundles(frames, 0, 1.5)
    assert len(bundles) >= 2 and all(len(b) <= MAX_BUNDLE for b in bundles)
    names = [m.params[0] for b in bundles for m in messages_of(b) if m.address == "/VMC/Ext/Bone/Pos"]
    assert sorted(names) == sorted(EXPECTED_BONES)


def test_stream_over_loopback_udp() -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
        warnings: list[str] = []
        sinks = build_sinks(vmc=f"127.0.0.1:{port}", warn=warnings.append)
        try:
            sinks.present(presented(walk_text(cycles=1, fps=60, seed=1), id="m1"))
            receive(sock, 0.3)  # let the stream settle
            first = receive(sock, 1.0)
            sinks.present(presented(walk_text(cycles=1, fps=30, seed=2), id="m2"))
            receive(sock, 0.3)
            second = receive(sock, 1.0)
        finally:
            sinks.close()
        after = receive(sock, 0.3)
    assert warnings == []
    assert len(after) <= 4  # the sender stopped at close

    for datagrams, fps in ((first, 60), (second, 30)):
        assert datagrams and all(len(d) <= MAX_BUNDLE for d in datagrams)
        messages = [m for d in datagrams for m in messages_of(d)]
        times = [m.params[0] for m in messages if m.address == "/VMC/Ext/T"]
        assert len(times) == pytest.approx(fps, rel=0.2)  # frames per second received in ~1 s
        assert all(b > a for a, b in zip(times, times[1:]))
        bones_per_frame: dict[str, int] = {}
        for m in messages:
            tags = type_tags(m)
            if m.address == "/VMC/Ext/OK":
                assert tags == ",iii" and m.params == [1, 3, 0]
            elif m.address == "/VMC/Ext/T":
                assert tags == ",f"
            elif m.address in ("/VMC/Ext/Root/Pos", "/VMC/Ext/Bone/Pos"):
                assert tags == ",sfffffff"
                name, *values = m.params
                p, q = np.array(values[:3]), np.array(values[3:])
                assert abs(np.linalg.norm(q) - 1.0) < 1e-5
                if m.address == "/VMC/Ext/Root/Pos":
                    assert name == "root" and np.all(np.abs(p) < 5.0) and p[1] == 0.0
                else:
                    assert name in HUMAN_BODY_BONES
                    bones_per_frame[name] = bones_per_frame.get(name, 0) + 1
                    limit = (0.7, 1.1) if name == "Hips" else (0.0, 0.5)
                    height_or_length = p[1] if name == "Hips" else np.linalg.norm(p)
                    assert limit[0] < height_or_length < limit[1], (name, p)
            else:
                pytest.fail(f"unexpected address {m.address}")
        assert set(bones_per_frame) == EXPECTED_BONES
        assert len(set(bones_per_frame.values())) <= 2  # every bone in (almost) every frame


def test_bad_addresses(monkeypatch: pytest.MonkeyPatch) -> None:
    from actorsh.errors import UsageError

    for bad in ("127.0.0.1:notaport", "127.0.0.1:70000", "127.0.0.1:0"):
        with pytest.raises(UsageError) as refused:
            build_sinks(vmc=bad)
        assert "（1〜65535）" in refused.value.message  # the range said is the range accepted: 0 is refused

    def no_resolver(*args: object, **kwargs: object) -> None:
        raise socket.gaierror(-2, "Name or service not known")

    monkeypatch.setattr(socket, "getaddrinfo", no_resolver)  # no real DNS in tests
    warnings: list[str] = []
    sinks = build_sinks(vmc="vtuber-pc.local:39539", warn=warnings.append)
    assert sinks.sinks == [] and len(warnings) == 1 and "vtuber-pc.local" in warnings[0]


def test_default_address() -> None:
    sinks = build_sinks(vmc="")
    try:
        sink = sinks.sinks[0]
        assert (sink.host, sink.port) == ("127.0.0.1", 39539)  # type: ignore[attr-defined]
    finally:
        sinks.close()


def test_type_tag_reader() -> None:
    """The type-tag reader itself, on a hand-made message."""
    from pythonosc.osc_message_builder import OscMessageBuilder

    builder = OscMessageBuilder("/VMC/Ext/Bone/Pos")
    builder.add_arg("Hips")
    for value in (0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0):
        builder.add_arg(value)
    assert type_tags(builder.build()) == ",sfffffff"
