"""Lost updates in ``learned_words.json``: real shells teaching words at the same time.

Two experiments, each with real ``actorsh --script - --json`` processes sharing one
``ACTORSH_HOME``:

* **parallel**: ``--shells`` shells teach ``--words`` distinct new words each (word, then
  the answer ``1``-``4``), all at once; afterwards every word a shell's ``--json`` reported
  as ``learned`` must be in the file with the answer given. Repeated ``--trials`` times.
* **direct** (``--direct``): the same count of processes call ``UserLexicon.learn`` in a
  tight loop, released together — the narrowest window between read and write, so lost
  updates show even on a machine where the shells rarely overlap.
* **stale memory** (A/B): shells A and B are both asked about one new word; A answers 1
  (joy), then B answers 2 (sad); then A learns another word. The first word must stay sad
  (B's answer is the latest); an older in-memory copy must not win over the disk.

Usage::

    python benchmarks/learned_words_race.py                      # 8 shells × 80 words, 4 trials
    python benchmarks/learned_words_race.py --shells 2 --trials 12
    python benchmarks/learned_words_race.py --direct --trials 4   # learn() itself, no shell
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

KANA = "かきくけこさしすせそたちつてとなにぬねのはひふへほまみむめもらりるれろぱぴぷぺぽ"


def new_words(count: int) -> list[str]:
    """``count`` made-up reduplicated words (XYXY) the shell does not know and asks about."""
    from actorsh.corpus.lexicon import load_lexicon
    from actorsh.nlu.instruction import parse_instruction
    from actorsh.nlu.user_lexicon import UserLexicon, word_key

    lexicon, empty, found = load_lexicon(), UserLexicon(), []
    for a, b in itertools.product(KANA, repeat=2):
        word = a + b + a + b
        parsed = parse_instruction(word, lexicon, empty)
        if parsed.intent == "unknown" and parsed.unknown_word == word_key(word):
            found.append(word)
            if len(found) == count:
                return found
    raise SystemExit(f"only {len(found)} usable words")


def _env(home: Path) -> dict[str, str]:
    return {**os.environ, "ACTORSH_HOME": str(home), "ACTORSH_LANG": "en"}


def _learned_file(home: Path) -> dict[str, str]:
    path = home / "learned_words.json"
    if not path.exists():
        return {}
    return {word: entry["basic"] for word, entry in json.loads(path.read_text(encoding="utf-8"))["words"].items()}


def parallel_trial(shells: int, words: list[list[str]], home: Path) -> tuple[int, int]:
    """(words reported learned, of those missing or wrong in the file)."""
    children = []
    for index, mine in enumerate(words):
        script = "".join(f"{word}\n{(index + k) % 4 + 1}\n" for k, word in enumerate(mine))
        child = subprocess.Popen([sys.executable, "-m", "actorsh", "--script", "-", "--json", "--learn", "--seed", str(index),
                                  "--out", str(home / f"out{index}")], stdin=subprocess.PIPE,
                                 stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=_env(home))
        children.append((child, script, index))
    claimed: dict[str, str] = {}
    for child, script, index in children:
        out, _ = child.communicate(script.encode("utf-8"))
        for line in out.decode("utf-8").splitlines():
            record = json.loads(line)
            if record.get("learned"):
                claimed[record["learned"]] = record["basic"]
    on_disk = _learned_file(home)
    lost = sum(on_disk.get(word) != basic for word, basic in claimed.items())
    return len(claimed), lost


_DIRECT_CHILD = """
import sys, time
from pathlib import Path
from actorsh.nlu.user_lexicon import UserLexicon
path, go, words = Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3:]
lexicon = UserLexicon.load(path)
while not go.exists():
    time.sleep(0.001)
for word in words:
    lexicon = lexicon.learn(word, "joy")
"""


def direct_trial(words: list[list[str]], home: Path) -> tuple[int, int]:
    """(words learned by the processes, of those missing from the file)."""
    path, go = home / "learned_words.json", home / "go"
    children = [subprocess.Popen([sys.executable, "-c", _DIRECT_CHILD, str(path), str(go), *mine], env=_env(home))
                for mine in words]
    time.sleep(2.0)  # every process loaded, waiting
    go.touch()
    for child in children:
        child.wait(timeout=600)
    on_disk = _learned_file(home)
    taught = [word for mine in words for word in mine]
    return len(taught), sum(word not in on_disk for word in taught)


class Shell:
    """One ``actorsh --script - --json`` process driven line by line."""

    def __init__(self, home: Path, name: str) -> None:
        self.child = subprocess.Popen([sys.executable, "-m", "actorsh", "--script", "-", "--json", "--learn", "--seed", "1",
                                       "--out", str(home / f"out-{name}")], stdin=subprocess.PIPE,
                                      stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=_env(home))

    def say(self, line: str) -> dict[str, object]:
        assert self.child.stdin is not None and self.child.stdout is not None
        self.child.stdin.write((line + "\n").encode("utf-8"))
        self.child.stdin.flush()
        return json.loads(self.child.stdout.readline())

    def close(self) -> None:
        assert self.child.stdin is not None
        self.child.stdin.close()
        self.child.wait(timeout=60)


def stale_memory_trial(home: Path, first: str, second: str) -> str | None:
    """The basic emotion of ``first`` in the file at the end (``sad`` is right)."""
    a, b = Shell(home, "a"), Shell(home, "b")
    try:
        a.say(first)
        b.say(first)
        a.say("1")  # A: joy
        b.say("2")  # B, later: sad
        a.say(second)
        a.say("3")  # A learns another word
    finally:
        a.close()
        b.close()
    return _learned_file(home).get(first)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shells", type=int, default=8)
    parser.add_argument("--words", type=int, default=80)
    parser.add_argument("--trials", type=int, default=4)
    parser.add_argument("--direct", action="store_true", help="processes calling learn() instead of shells")
    args = parser.parse_args()
    pool = new_words(args.shells * args.words + 2)
    if args.direct:
        print(f"direct: {args.shells} processes × {args.words} learn() calls, {args.trials} trials")
        for trial in range(args.trials):
            with tempfile.TemporaryDirectory() as tmp:
                words = [pool[i * args.words:(i + 1) * args.words] for i in range(args.shells)]
                taught, lost = direct_trial(words, Path(tmp))
                print(f"  trial {trial + 1}: {taught} learned, {lost} missing from the file")
        return
    print(f"parallel: {args.shells} shells × {args.words} new words, {args.trials} trials")
    for trial in range(args.trials):
        with tempfile.TemporaryDirectory() as tmp:
            started = time.perf_counter()
            words = [pool[i * args.words:(i + 1) * args.words] for i in range(args.shells)]
            claimed, lost = parallel_trial(args.shells, words, Path(tmp))
            print(f"  trial {trial + 1}: {claimed} reported learned, {lost} missing or wrong in the file "
                  f"({time.perf_counter() - started:.1f} s)")
    with tempfile.TemporaryDirectory() as tmp:
        result = stale_memory_trial(Path(tmp), pool[-2], pool[-1])
    print(f"stale memory: A answers joy, then B answers sad; after A learns another word the file says "
          f"{result!r} ({'right' if result == 'sad' else 'WRONG: the older answer won'})")


if __name__ == "__main__":
    main()
