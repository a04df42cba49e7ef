"""Leftover temporaries of killed writers are cleaned; fresh ones and other files are not."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

from actorsh.atomic import remove_stale_temporaries, write_text_atomic


def _make(path: Path, age_s: float) -> Path:
    path.write_text("partial")
    stamp = time.time() - age_s
    os.utime(path, (stamp, stamp))
    return path


def test_only_old_write_temporaries_go(tmp_path: Path) -> None:
    stale = _make(tmp_path / ".0001.bvh.k3j2h1g0.tmp", 2 * 3600)
    fresh = _make(tmp_path / ".latest.bvh.a1b2c3d4.tmp", 5)
    visible = _make(tmp_path / "notes.tmp", 2 * 3600)
    other = _make(tmp_path / ".0001.bvh", 2 * 3600)
    assert remove_stale_temporaries(tmp_path) == 1
    assert not stale.exists()
    assert fresh.exists() and visible.exists() and other.exists()


def test_missing_folder_is_nothing_to_clean(tmp_path: Path) -> None:
    assert remove_stale_temporaries(tmp_path / "absent") == 0


def test_a_write_after_a_kill_leaves_one_clean_folder(tmp_path: Path) -> None:
    _make(tmp_path / ".walk.bvh.zzzzzzzz.tmp", 2 * 3600)
    write_text_atomic(tmp_path / "walk.bvh", "HIERARCHY\n")
    remove_stale_temporaries(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["walk.bvh"]


def test_the_shell_cleans_its_folders_on_start(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from tests.support import make_shell

    home = tmp_path / "home"
    monkeypatch.setenv("ACTORSH_HOME", str(home))
    out = tmp_path / "out"
    out.mkdir()
    stale = _make(out / ".0003.bvh.q9w8e7r6.tmp", 2 * 3600)
    home.mkdir()
    stale_home = _make(home / ".learned_words.json.p0o9i8u7.tmp", 2 * 3600)
    shell = make_shell("", out)
    try:
        assert not stale.exists() and not stale_home.exists()
    finally:
        shell.close()


def test_recent_session_folders_are_cleaned_too(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from actorsh.shell.stage import recent_session_folders
    from tests.support import make_shell

    home = tmp_path / "home"
    monkeypatch.setenv("ACTORSH_HOME", str(home))
    killed = home / "sessions" / "2026-12-13T07-10-00"
    killed.mkdir(parents=True)
    stale = _make(killed / ".0002.bvh.m1n2b3v4.tmp", 2 * 3600)
    assert recent_session_folders(home / "sessions") == [killed]
    assert recent_session_folders(tmp_path / "none") == []
    shell = make_shell("", tmp_path / "out")
    try:
        assert not stale.exists()
    finally:
        shell.close()
