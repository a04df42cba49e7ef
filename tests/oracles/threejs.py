"""three.js BVHLoader as a test oracle, run in Node through ``js/check_bvh.mjs``.

``three`` is pinned in ``js/package.json`` / ``package-lock.json``; ``node_modules`` is
installed on demand with ``npm ci`` (gitignored, never committed).
"""

from __future__ import annotations

import fcntl
import json
import os
import shutil
import subprocess
from pathlib import Path
from typing import Sequence

JS_DIR = Path(__file__).resolve().parent / "js"
SCRIPT = JS_DIR / "check_bvh.mjs"
THREE_PACKAGE = JS_DIR / "node_modules" / "three" / "package.json"
THREE_MODULE = JS_DIR / "node_modules" / "three" / "build" / "three.module.js"
INSTALL_LOCK = JS_DIR / ".npm-install.lock"
REQUIRE_ENV = "ACTORSH_REQUIRE_ORACLES"


class OracleUnavailable(RuntimeError):
    """Node, npm or the three package cannot be used here."""


def oracles_required() -> bool:
    """Whether a missing oracle must fail the tests (CI sets ``ACTORSH_REQUIRE_ORACLES=1``)."""
    return os.environ.get(REQUIRE_ENV) == "1"


def threejs_available() -> bool:
    """Whether Node is installed and three.js is installed or installable (npm present)."""
    if shutil.which("node") is None:
        return False
    return THREE_PACKAGE.exists() or shutil.which("npm") is not None


def ensure_node_modules(timeout: float = 300.0) -> None:
    """Install the pinned ``three`` with ``npm ci`` unless it is already there.

    Raises
    ------
    OracleUnavailable
        npm is missing or ``npm ci`` failed (e.g. no network).
    """
    # Parallel test workers: one installs while the others wait (npm ci first deletes
    # node_modules, so a second install, or a read during the first, would break).
    with open(INSTALL_LOCK, "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            if THREE_MODULE.exists():
                return
            npm = shutil.which("npm")
            if npm is None:
                raise OracleUnavailable("npm is not installed, so three.js cannot be installed")
            try:
                done = subprocess.run(
                    [npm, "ci", "--no-audit", "--no-fund"],
                    cwd=JS_DIR, capture_output=True, text=True, timeout=timeout, check=False,
                )
            except subprocess.TimeoutExpired as exc:
                raise OracleUnavailable(f"npm ci timed out after {timeout:.0f} s") from exc
            if done.returncode != 0 or not THREE_MODULE.exists():
                raise OracleUnavailable(f"npm ci failed ({done.returncode}): {done.stderr.strip()[-2000:]}")
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def parse_with_threejs(
    paths: Sequence[str | os.PathLike[str]],
    joint: str | Sequence[str] | None = None,
    times: Sequence[float] = (),
    timeout: float = 60.0,
) -> list[dict]:
    """Parse BVH files with three.js; one result dict per path, in order.

    Parameters
    ----------
    paths
        BVH files.
    joint
        A bone name, several names, ``"*"`` for every non-End-Site bone, or ``None``.
    times
        Seconds at which to sample the world positions of ``joint``.

    Returns
    -------
    list[dict]
        Keys ``path, ok, bones, bone_names, duration, tracks, track_names, warnings,
        positions`` (``positions[name]`` is a list of ``[x, y, z]``, one per time), or
        ``path, ok=False, error, warnings`` when the loader threw.
    """
    ensure_node_modules()
    node = shutil.which("node")
    if node is None:
        raise OracleUnavailable("node is not installed")
    joints: str | list[str] = [] if joint is None else joint if isinstance(joint, str) and joint == "*" else (
        [joint] if isinstance(joint, str) else list(joint)
    )
    spec = json.dumps({"joints": joints, "times": [float(t) for t in times]})
    done = subprocess.run(
        [node, str(SCRIPT), "--spec", spec, *map(str, paths)],
        cwd=JS_DIR, capture_output=True, text=True, timeout=timeout, check=False,
    )
    if done.returncode != 0:
        raise RuntimeError(f"check_bvh.mjs failed ({done.returncode}): {done.stderr.strip()}")
    return [json.loads(line) for line in done.stdout.splitlines() if line.strip()]
