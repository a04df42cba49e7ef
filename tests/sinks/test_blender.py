"""Debian's Blender 3.4 imports our walks through the shipped ``blender_open.py``.

Checks bone count (joints; End Sites are not bones), frame range, scene fps and joint
positions against our FK. Skips when Blender is not installed, unless
``ACTORSH_REQUIRE_ORACLES=1`` (CI), which fails.
"""

from __future__ import annotations

import json
import shlex
import shutil
import subprocess
import time
from pathlib import Path

import pytest

from actorsh.bvh import forward_kinematics_doc, read_bvh, write_bvh
from actorsh.motion import gait, skeleton
from actorsh.motion.export import motion_to_document
from actorsh.sinks import build_sinks
from actorsh.sinks.base import PresentedWalk
from actorsh.sinks.viewer import blender_script
from tests.sinks.helpers import unavailable

pytestmark = pytest.mark.slow  # the fast suite: README; CI runs these too (.ci/run)

BACKGROUND = ["-b", "--factory-startup", "--python-exit-code", "1"]


@pytest.fixture(scope="module")
def blender() -> str:
    path = shutil.which("blender")
    if path is None:
        unavailable("Blender", "no 'blender' on PATH (apt-get install --no-install-recommends blender)")
    try:
        done = subprocess.run([path, "-b", "--factory-startup", "--version"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as exc:
        unavailable("Blender", f"'blender --version' failed: {exc}")
    if done.returncode != 0 or "Blender" not in done.stdout:
        unavailable("Blender", f"'blender --version' failed: {done.stderr[-500:]}")
    return path


def _walk(tmp_path: Path, name: str, **kwargs: object) -> Path:
    motion = gait.generate(**kwargs)  # type: ignore[arg-type]
    return write_bvh(motion_to_document(motion), tmp_path / name)


def _check(report: dict, path: Path) -> None:
    doc = read_bvh(path)
    assert report["blender"][:2] >= [3, 4]
    assert report["bones"] == list(skeleton.JOINT_NAMES)  # 21 joints; the 5 End Sites are no bones
    assert len(report["bones"]) == len(doc.joints) != len(doc.joints) + len(doc.end_site_joints())
    assert report["frame_range"] == [1, doc.n_frames]
    assert report["scene_frames"] == [1, doc.n_frames]
    assert report["fps"] == pytest.approx(doc.fps, rel=1e-4)
    ours, _ = forward_kinematics_doc(doc)
    for frame, joints in report["positions"].items():
        for j, name in enumerate(doc.names):
            x, y, z = ours[int(frame) - 1, j] / 100.0  # cm → m, BVH Y-up → Blender Z-up
            assert joints[name] == pytest.approx([x, -z, y], abs=1e-3), (frame, name)


def test_blender_imports_our_walk(blender: str, tmp_path: Path) -> None:
    path = _walk(tmp_path, "walk.bvh", cycles=2, fps=30.0, seed=1)
    out = tmp_path / "report.json"
    started = time.monotonic()
    done = subprocess.run([blender, *BACKGROUND, "--python", str(blender_script()), "--", str(path), "--report", str(out)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    assert "invalid mode" not in done.stdout + done.stderr
    _check(json.loads(out.read_text()), path)
    assert time.monotonic() - started < 60


def test_viewer_sink_runs_blender_on_each_walk(blender: str, tmp_path: Path) -> None:
    """The --viewer path end to end: the sink substitutes the file into a Blender command."""
    path = _walk(tmp_path, "sad walk.bvh", params={"speed": 0.8, "head_pitch": 25}, cycles=1, fps=60.0)
    out = tmp_path / "report.json"
    template = shlex.join([blender, *BACKGROUND, "--python", str(blender_script()), "--", "{}", "--report", str(out)])
    warnings: list[str] = []
    sinks = build_sinks(viewer=template, warn=warnings.append)
    sinks.present(PresentedWalk(path.read_text(), path, {}))
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline and not (out.exists() and out.stat().st_size):
        time.sleep(0.1)
    sinks.close()
    assert out.exists(), warnings
    time.sleep(0.2)
    _check(json.loads(out.read_text()), path)
    assert warnings == []


PROBE = """
import bpy, json, sys
def probe():
    screen = bpy.context.window_manager.windows[0].screen
    json.dump({"playing": screen.is_animation_playing, "objects": [o.type for o in bpy.data.objects],
               "range": [bpy.context.scene.frame_start, bpy.context.scene.frame_end]}, open(sys.argv[-1], "w"))
    bpy.ops.wm.quit_blender()
bpy.app.timers.register(probe, first_interval=4.0)
"""


def test_blender_window_opens_and_plays(blender: str, tmp_path: Path) -> None:
    """The GUI path of ``--viewer blender`` under a virtual X server (skipped without xvfb-run)."""
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        pytest.skip("xvfb-run not installed (apt-get install xvfb); only the background import is checked")
    path = _walk(tmp_path, "walk.bvh", cycles=1, fps=30.0)
    probe, out = tmp_path / "probe.py", tmp_path / "probe.json"
    probe.write_text(PROBE)
    done = subprocess.run([xvfb, "-a", "-s", "-screen 0 1280x800x24", blender, "--factory-startup",
                           "--python", str(blender_script()), "--python", str(probe), "--", str(path), str(out)],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert out.exists(), done.stdout[-2000:] + done.stderr[-2000:]
    report = json.loads(out.read_text())
    assert report["playing"] is True
    assert "MESH" not in report["objects"] and "ARMATURE" in report["objects"]  # start-up cube removed
    assert report["range"] == [1, read_bvh(path).n_frames]


def test_blender_follow_reloads_a_replaced_file(blender: str, tmp_path: Path) -> None:
    """``--follow``'s reload (run once by ``--then``): one armature, the new walk's frames and bones."""
    followed = _walk(tmp_path, "current.bvh", cycles=1, fps=30.0, seed=1)
    newer = _walk(tmp_path, "newer.bvh", params={"speed": 0.8, "head_pitch": 25}, cycles=2, fps=60.0, seed=2)
    expected = newer.read_text()
    out = tmp_path / "report.json"
    done = subprocess.run([blender, *BACKGROUND, "--python", str(blender_script()), "--", str(followed),
                           "--then", str(newer), "--report", str(out)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    assert followed.read_text() == expected
    _check(json.loads(out.read_text()), newer)


FOLLOW_PROBE = """
import bpy, json, os, sys
out, newer, followed = sys.argv[-1], sys.argv[-2], sys.argv[-4]
def replace():
    with open(newer) as src, open(followed + ".part", "w") as dst:
        dst.write(src.read())
    os.replace(followed + ".part", followed)
import time
first_end, started = None, time.monotonic()
def probe():
    # Poll (a loaded machine is slow to notice the swap) until the range changes, for 60 s at most.
    global first_end
    end = bpy.context.scene.frame_end
    first_end = end if first_end is None else first_end
    if end == first_end and time.monotonic() - started < 60.0:
        return 0.5
    screen = bpy.context.window_manager.windows[0].screen
    json.dump({"playing": screen.is_animation_playing,
               "armatures": [o.name for o in bpy.data.objects if o.type == "ARMATURE"],
               "actions": len(bpy.data.actions),
               "range": [bpy.context.scene.frame_start, bpy.context.scene.frame_end]}, open(out, "w"))
    bpy.ops.wm.quit_blender()
    return None
bpy.app.timers.register(replace, first_interval=3.0)
bpy.app.timers.register(probe, first_interval=2.0)
"""


def test_blender_window_follows_the_newest_walk(blender: str, tmp_path: Path) -> None:
    """The GUI path of ``--follow``: a replaced file is swapped in by the window's own timer."""
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        pytest.skip("xvfb-run not installed (apt-get install xvfb); only the background reload is checked")
    followed = _walk(tmp_path, "current.bvh", cycles=1, fps=30.0, seed=1)
    newer = _walk(tmp_path, "newer.bvh", cycles=2, fps=30.0, seed=3)
    first_frames = read_bvh(followed).n_frames
    probe, out = tmp_path / "probe.py", tmp_path / "probe.json"
    probe.write_text(FOLLOW_PROBE)
    done = subprocess.run([xvfb, "-a", "-s", "-screen 0 1280x800x24", blender, "--factory-startup",
                           "--python", str(blender_script()), "--python", str(probe), "--",
                           str(followed), "--follow", str(newer), str(out)],
                          capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert out.exists(), done.stdout[-2000:] + done.stderr[-2000:]
    report = json.loads(out.read_text())
    assert report["playing"] is True
    assert len(report["armatures"]) == 1 and report["actions"] == 1  # the old walk is gone
    assert report["range"] == [1, read_bvh(newer).n_frames] != [1, first_frames]


def _docs_one_liner() -> str:
    """The ``--python-expr`` of docs/viewers.md's Blender one-liner."""
    import re

    text = (Path(__file__).resolve().parents[2] / "docs" / "viewers.md").read_text(encoding="utf-8")
    found = re.search(r'^blender --python-expr "(?P<expr>[^"]+)" -- walk\.bvh$', text, re.M)
    assert found, "docs/viewers.md lost its --python-expr one-liner"
    return found["expr"]


def test_docs_one_liner_sets_the_frame_range() -> None:
    """Statically: valid Python that sets both ends of the range (the importer only lengthens it)."""
    expr = _docs_one_liner()
    compile(expr, "<python-expr>", "exec")
    assert "s.frame_start, s.frame_end = " in expr and "update_scene_duration" not in expr


def test_docs_one_liner_in_blender(blender: str, tmp_path: Path) -> None:
    """The one-liner in real Blender: a 2-cycle walk (fewer than 250 frames) gets exactly its range."""
    path = _walk(tmp_path, "walk.bvh", params={}, cycles=2, fps=60.0)
    frames = read_bvh(path).n_frames
    assert frames < 250
    out = tmp_path / "range.json"
    probe = (f"import json, bpy; s = bpy.context.scene; "
             f"json.dump([s.frame_start, s.frame_end, s.render.fps], open({str(out)!r}, 'w'))")
    done = subprocess.run([blender, *BACKGROUND, "--python-expr", _docs_one_liner(), "--python-expr", probe,
                           "--", str(path)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert json.loads(out.read_text()) == [1, frames, 60]
