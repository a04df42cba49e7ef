"""Open an actorsh walk in Blender and play it (a script for Blender's ``--python``).

Runs *inside* Blender's own Python, so it imports nothing from actorsh. Usage::

    blender --python /path/to/blender_open.py -- walk.bvh
    blender -b --factory-startup --python blender_open.py -- walk.bvh --report out.json

(``python -m actorsh.sinks.viewer`` prints the preset's command line with the real path;
``actorsh --viewer blender`` runs it once, with ``--follow``, on the file it keeps the newest
walk in.)

What it does:

1. Works around Debian's Blender 3.4, whose BVH importer calls ``open(path, 'rU')`` and
   fails on Python 3.11 (``ValueError: invalid mode: 'rU'``). The importer's ``open`` is
   replaced by one that drops the ``U``; on fixed Blender versions this changes nothing.
2. Imports the file at 1/100 scale (our BVH is in centimetres, Blender in metres), sets the
   scene's frame rate from the file and its frame range to exactly the walk's frames.
3. With a window: removes the start-up cube, frames the character and starts playback
   (looping). In background mode (``-b``) with ``--report FILE`` it writes a JSON summary
   (bone names, frame range, fps, world positions of the joints at two frames) and quits;
   the test suite compares that with actorsh's own forward kinematics.
4. With ``--follow`` it keeps watching the file (twice a second) and, whenever it is
   replaced, swaps the character for the new walk and plays on — so ``actorsh --viewer
   blender`` keeps one Blender window for the whole session. ``--then NEW.bvh`` (for tests,
   in background mode) replaces the file by ``NEW.bvh`` once and reloads as the watcher
   would, before ``--report``.
"""

from __future__ import annotations

import json
import os
import sys

import bpy  # type: ignore[import-not-found]


def fix_rU_open() -> None:
    """Make Blender 3.4's BVH importer work on Python 3.11 (drop ``'U'`` from open modes)."""
    import builtins

    try:
        import io_anim_bvh.import_bvh as import_bvh  # type: ignore[import-not-found]
    except ImportError:
        import addon_utils  # type: ignore[import-not-found]

        addon_utils.enable("io_anim_bvh", default_set=True)
        import io_anim_bvh.import_bvh as import_bvh  # type: ignore[import-not-found]

    def _open(file, mode="r", *args, **kwargs):  # noqa: ANN001, ANN002, ANN003, ANN202
        return builtins.open(file, mode.replace("U", ""), *args, **kwargs)

    import_bvh.open = _open


def import_walk(path: str):  # noqa: ANN201 — a bpy object
    """Import ``path`` and return the new armature object."""
    fix_rU_open()
    before = set(bpy.data.objects)
    result = bpy.ops.import_anim.bvh(
        filepath=path, global_scale=0.01, update_scene_fps=True, update_scene_duration=True,
    )
    if "FINISHED" not in result:
        raise RuntimeError(f"BVH import failed: {result}")
    new = [obj for obj in bpy.data.objects if obj not in before and obj.type == "ARMATURE"]
    if not new:
        raise RuntimeError("BVH import made no armature")
    armature = new[0]
    start, end = (int(round(v)) for v in armature.animation_data.action.frame_range)
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = start, end  # loop exactly this walk
    return armature


def report(armature, out_path: str) -> None:  # noqa: ANN001
    """Write a JSON summary of the imported walk for tests."""
    scene = bpy.context.scene
    action = armature.animation_data.action
    start, end = (int(round(v)) for v in action.frame_range)
    positions = {}
    for frame in sorted({start, (start + end) // 2}):
        scene.frame_set(frame)
        bpy.context.view_layer.update()
        positions[str(frame)] = {
            bone.name: list(armature.matrix_world @ bone.head) for bone in armature.pose.bones
        }
    summary = {
        "blender": list(bpy.app.version),
        "bones": [bone.name for bone in armature.data.bones],
        "frame_range": [start, end],
        "scene_frames": [scene.frame_start, scene.frame_end],
        "fps": scene.render.fps / scene.render.fps_base,
        "positions": positions,
    }
    partial = out_path + ".part"
    with open(partial, "w", encoding="utf-8") as handle:
        json.dump(summary, handle)
    os.replace(partial, out_path)  # readers never see half a report


def play(armature) -> None:  # noqa: ANN001
    """Frame the character and start looping playback in the first 3D view."""
    startup_cube = bpy.data.objects.get("Cube")
    if startup_cube is not None and not bpy.data.filepath:
        bpy.data.objects.remove(startup_cube, do_unlink=True)
    bpy.context.scene.frame_set(bpy.context.scene.frame_start)

    def start() -> None:
        window = bpy.context.window_manager.windows[0]
        areas = [area for area in window.screen.areas if area.type == "VIEW_3D"]
        with bpy.context.temp_override(window=window, area=areas[0] if areas else None):
            if areas:
                for obj in bpy.context.view_layer.objects:
                    obj.select_set(obj == armature)
                bpy.context.view_layer.objects.active = armature
                region = [r for r in areas[0].regions if r.type == "WINDOW"]
                if region:
                    with bpy.context.temp_override(window=window, area=areas[0], region=region[0]):
                        bpy.ops.view3d.view_selected()
            if not bpy.context.screen.is_animation_playing:
                bpy.ops.screen.animation_play()

    bpy.app.timers.register(lambda: start() and None, first_interval=0.5)


def _stamp(path: str) -> tuple[int, int] | None:
    """What identifies one version of the file (it is replaced atomically, never edited)."""
    try:
        info = os.stat(path)
    except OSError:
        return None
    return info.st_mtime_ns, info.st_ino


class Follower:
    """Reload the walk whenever the followed file is replaced."""

    def __init__(self, path: str, armature) -> None:  # noqa: ANN001
        self.path = path
        self.armature = armature
        self.stamp = _stamp(path)

    def poll(self) -> float:
        """Timer callback: reload on a new version; seconds until the next look."""
        stamp = _stamp(self.path)
        if stamp is not None and stamp != self.stamp:
            self.stamp = stamp
            try:
                new = import_walk(self.path)
            except (RuntimeError, OSError) as exc:  # keep the old walk and keep watching
                print(f"actorsh: could not load {self.path}: {exc}", file=sys.stderr)
                return 0.5
            old, self.armature = self.armature, new
            try:
                _remove(old)
            except ReferenceError:  # the person deleted it already
                pass
            if not bpy.app.background:
                play(new)
        return 0.5


def _remove(armature) -> None:  # noqa: ANN001
    """Delete an imported walk: its object, armature data and action."""
    action = armature.animation_data.action if armature.animation_data else None
    data = armature.data
    bpy.data.objects.remove(armature, do_unlink=True)
    if data is not None and data.users == 0:
        bpy.data.armatures.remove(data)
    if action is not None and action.users == 0:
        bpy.data.actions.remove(action)


def main(argv: list[str]) -> None:
    """Entry point: ``argv`` are the arguments after Blender's ``--``."""
    if not argv:
        raise SystemExit("usage: blender --python blender_open.py -- FILE.bvh [--follow] [--report OUT.json]")
    path, rest = argv[0], argv[1:]
    armature = import_walk(path)
    follower = Follower(path, armature)
    if "--then" in rest:  # tests: one replacement, reloaded as the timer would
        replacement = rest[rest.index("--then") + 1]
        partial = path + ".part"
        with open(replacement, "rb") as src, open(partial, "wb") as dst:
            dst.write(src.read())
        os.replace(partial, path)
        follower.poll()
        armature = follower.armature
    if "--report" in rest:
        report(armature, rest[rest.index("--report") + 1])
    if bpy.app.background:
        return
    play(armature)
    if "--follow" in rest:
        bpy.app.timers.register(follower.poll, first_interval=0.5, persistent=True)


if __name__ == "__main__":
    main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else [])
