"""Several shells sharing one learned-words file: no lost word, the latest answer wins."""

from __future__ import annotations

import pytest

import fcntl
import json
import os
import subprocess
import sys
import time
from pathlib import Path

from actorsh.nlu.user_lexicon import LOCK_SUFFIX, UserLexicon, default_path
from tests.support import REPO, make_shell

_CHILD = """
import sys, time
from pathlib import Path
from actorsh.nlu.user_lexicon import UserLexicon
path, index, count, go = Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), Path(sys.argv[4])
lexicon = UserLexicon.load(path)
print("ready", flush=True)
while not go.exists():
    time.sleep(0.001)
for k in range(count):
    lexicon = lexicon.learn(f"ことば{index}の{k}", ("joy", "sad", "angry", "fear")[k % 4])
"""


def _child(path: Path, index: int, count: int, go: Path) -> subprocess.Popen[str]:
    env = {**os.environ, "PYTHONPATH": str(REPO)}
    return subprocess.Popen([sys.executable, "-c", _CHILD, str(path), str(index), str(count), str(go)],
                            stdout=subprocess.PIPE, text=True, env=env)


def _wait_ready(children: list[subprocess.Popen[str]]) -> None:
    for child in children:
        assert child.stdout is not None and child.stdout.readline().strip() == "ready"


@pytest.mark.slow
def test_parallel_processes_lose_no_word(tmp_path: Path) -> None:
    """Six processes teach 40 words each at once (without the lock about 1 in 7 was lost)."""
    path, go = tmp_path / "learned_words.json", tmp_path / "go"
    children = [_child(path, index, 40, go) for index in range(6)]
    _wait_ready(children)
    go.touch()
    assert [child.wait(timeout=60) for child in children] == [0] * 6
    words = json.loads(path.read_text(encoding="utf-8"))["words"]
    expected = {f"ことば{i}の{k}": ("joy", "sad", "angry", "fear")[k % 4] for i in range(6) for k in range(40)}
    assert {word: entry["basic"] for word, entry in words.items()} == expected


def test_a_writer_waits_for_the_lock(tmp_path: Path) -> None:
    """While another process holds the lock, a learn does not write; it does once released."""
    path, go = tmp_path / "learned_words.json", tmp_path / "go"
    go.touch()
    fd = os.open(tmp_path / ("learned_words.json" + LOCK_SUFFIX), os.O_RDWR | os.O_CREAT)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        child = _child(path, 0, 1, go)
        _wait_ready([child])
        time.sleep(0.5)
        assert child.poll() is None and not path.exists()
    finally:
        os.close(fd)
    assert child.wait(timeout=60) == 0
    assert UserLexicon.load(path).basic_of("ことば0の0") == "joy"


def test_an_older_answer_in_memory_never_overwrites_a_newer_one() -> None:
    a, b = UserLexicon.load(), UserLexicon.load()
    a = a.learn("てくてく", "joy")
    b.learn("てくてく", "sad")  # later answer, another shell
    a = a.learn("すたすた", "fear")  # A still remembers joy
    assert dict(UserLexicon.load().words) == {"てくてく": "sad", "すたすた": "fear"}
    assert a.basic_of("てくてく") == "sad"  # A now sees what the file holds


def test_two_shells_asked_about_one_word_keep_the_later_answer(tmp_path: Path) -> None:
    """The A/B case through the shell itself; each session log records what its line taught."""
    a, b = make_shell("--json --seed 1 --learn", tmp_path / "a"), make_shell("--json --seed 2 --learn", tmp_path / "b")
    try:
        for shell, line in ((a, "ぬくぬく"), (b, "ぬくぬく"), (a, "1"), (b, "2"), (a, "ぽかぽか"), (a, "3")):
            record = shell.run_line(line)
        assert record["learned"] == "ぽかぽか"
    finally:
        a.close()
        b.close()
    assert UserLexicon.load(default_path()).basic_of("ぬくぬく") == "sad"
    taught = [json.loads(line).get("learned") for line in (tmp_path / "a" / "session.jsonl").read_text("utf-8").splitlines()]
    assert [t for t in taught if t] == [{"word": "ぬくぬく", "basic": "joy"}, {"word": "ぽかぽか", "basic": "angry"}]
