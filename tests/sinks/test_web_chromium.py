"""The web view in headless Chromium: loads, draws, switches live over SSE, orbits and zooms.

Driven over the DevTools pipe (``tests/sinks/cdp.py``, stdlib only). Skips when Chromium
is not installed, unless ``ACTORSH_REQUIRE_ORACLES=1`` (CI), which fails. Set
``ACTORSH_SCREENSHOT_DIR`` to keep the screenshots.
"""

from __future__ import annotations

import os
import shutil
import struct
import zlib
from pathlib import Path

import numpy as np
import pytest

from actorsh.bvh import forward_kinematics_doc, parse_bvh
from actorsh.sinks.web import WebSink
from tests.sinks.cdp import CdpError, Chromium, find_chromium
from tests.sinks.helpers import presented, unavailable, walk_text

pytestmark = pytest.mark.slow  # the fast suite: README; CI runs these too (.ci/run)

STATUS = "JSON.parse(document.getElementById('status').textContent)"


def status_when(condition: str) -> str:
    return f"(() => {{ const s = {STATUS}; return ({condition}) ? s : null; }})()"


@pytest.fixture(scope="module")
def chromium_binary() -> str:
    binary = find_chromium()
    if binary is None:
        unavailable("Chromium", "no chromium on PATH (apt-get install -y chromium)")
    return binary


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def png_non_background(path: Path, background: tuple[int, int, int] = (0xF4, 0xF1, 0xEA)) -> int:
    """Pixels of an 8-bit RGB(A) PNG that differ from the page background (stdlib decoder)."""
    data = path.read_bytes()
    pos, chunks, header = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            chunks.append(body)
        pos += 12 + length
    assert header is not None
    width, height, depth, color = header[:4]
    assert depth == 8 and color in (2, 6)
    channels = 3 if color == 2 else 4
    raw = zlib.decompress(b"".join(chunks))
    stride = width * channels
    rows = np.zeros((height, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        out = np.empty(stride, dtype=np.int32)
        if kind == 0:
            out = line
        elif kind == 2:
            out = (line + prev) & 255
        else:  # filters 1, 3, 4 need the left neighbour: do them pixel by pixel
            for x in range(stride):
                left = out[x - channels] if x >= channels else 0
                up, upleft = prev[x], (prev[x - channels] if x >= channels else 0)
                if kind == 1:
                    pred = left
                elif kind == 3:
                    pred = (left + up) // 2
                else:
                    p = left + up - upleft
                    pa, pb, pc = abs(p - left), abs(p - up), abs(p - upleft)
                    pred = left if pa <= pb and pa <= pc else (up if pb <= pc else upleft)
                out[x] = (line[x] + pred) & 255
        rows[y], prev = out, out
    pixels = rows.reshape(height, width, channels)[..., :3]
    return int((np.abs(pixels - np.array(background)).sum(axis=-1) > 30).sum())


def test_page_draws_and_switches_live(chromium_binary: str, tmp_path: Path) -> None:
    sink = WebSink(port=0, notice=lambda line: None)
    first, second = walk_text(cycles=2, fps=30, seed=1), walk_text(cycles=2, fps=60, seed=2, speed=0.8, head_pitch=25)
    try:
        sink.present(presented(first, id="m0001", word="うきうき", basic="joy", cluster18=5, cluster72=21))
        with Chromium(chromium_binary, width=800, height=600) as browser:
            try:
                browser.open(sink.url, 800, 600)
                s1 = browser.wait_for(status_when("s.seq === 1 && s.drawn > 3 && s.figurePixels > 0"), timeout=20)
            except CdpError as exc:
                pytest.fail(f"page did not draw the first walk: {exc}\n{browser.log_path.read_text()[-3000:]}")
            assert s1["frames"] == parse_bvh(first).n_frames and s1["joints"] == 21
            assert s1["fps"] == pytest.approx(30, rel=1e-4) and s1["connected"] is True
            assert s1["figurePixels"] > 3000 and s1["pixels"] > s1["figurePixels"]
            assert browser.evaluate("document.getElementById('word').textContent") == "うきうき"
            assert "18: 5" in browser.evaluate("document.getElementById('cluster').textContent")
            assert "joy" in browser.evaluate("document.getElementById('basic').textContent")

            # The page's own BVH parser and FK agree with ours (cm), at a few frames.
            doc = parse_bvh(first)
            ours, _ = forward_kinematics_doc(doc)
            for frame in (0, 17, doc.n_frames - 1):
                theirs = browser.evaluate(
                    f"window.actorshViewer.pose(window.actorshViewer.state.bvh, {frame}).joints")
                assert np.allclose(np.array(theirs), ours[frame], atol=1e-6)

            shot1 = browser.screenshot(tmp_path / "walk1.png")

            # A new walk arrives over SSE and replaces the first.
            sink.present(presented(second, id="m0002", word="とぼとぼ", basic="sad", cluster18=2, cluster72=9))
            s2 = browser.wait_for(status_when("s.seq === 2 && s.drawn > 3"), timeout=20)
            assert s2["frames"] == parse_bvh(second).n_frames and s2["fps"] == pytest.approx(60, rel=1e-4)
            assert s2["word"] == "とぼとぼ"
            assert browser.evaluate("document.getElementById('word').textContent") == "とぼとぼ"
            browser.wait_for(status_when("s.drawn > 40 && s.figurePixels > 3000"), timeout=20)

            # Orbit (drag) and zoom (wheel).
            before = browser.evaluate(STATUS)
            browser.mouse("mousePressed", 400, 300, button="left", buttons=1, clickCount=1)
            browser.mouse("mouseMoved", 300, 340, button="left", buttons=1)
            browser.mouse("mouseReleased", 300, 340, button="left", buttons=0, clickCount=1)
            browser.mouse("mouseWheel", 400, 300, deltaX=0, deltaY=400)
            after = browser.wait_for(status_when(f"s.distance > {before['distance']} + 1"), timeout=10)
            assert after["yaw"] == pytest.approx(before["yaw"] + 40) and after["pitch"] > before["pitch"]
            shot2 = browser.screenshot(tmp_path / "walk2-orbit.png")

            errors = browser.console_errors()
            log = browser.log_path.read_text(errors="replace")
        assert errors == []
        assert "Uncaught" not in log
        assert s2["errors"] == 0 and after["errors"] == 0
    finally:
        sink.close()
    for shot in (shot1, shot2):
        assert png_size(shot) == (800, 600)
        assert png_non_background(shot) > 5000
    keep = os.environ.get("ACTORSH_SCREENSHOT_DIR")
    if keep:
        Path(keep).mkdir(parents=True, exist_ok=True)
        for shot in (shot1, shot2):
            shutil.copy(shot, Path(keep) / shot.name)
