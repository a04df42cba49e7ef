"""Fuzzing the shell core: no line of any kind raises, and every answer keeps the ``--json`` contract.

Every example is a short script (1–8 lines) run through the same core as
``actorsh --script - --json`` — :meth:`actorsh.shell.stage.Shell.run_line`, which writes walks,
the session log and learned words for real — in a fresh :class:`~actorsh.shell.session.Session`.
The default run tries ≈300 scripts; ``pytest -m slow`` tries 10,000. A subprocess test
feeds a few hundred random lines (invalid UTF-8 included) to the real ``actorsh`` and
checks stdout carries exactly one JSON object per line and nothing else.
"""

from __future__ import annotations

import json
import random
from pathlib import Path
from typing import Any, Iterator

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.hardening.conftest import child_env, make_shell, run_actorsh
from tests.hardening.contract import check_record, check_stream

FAST_EXAMPLES = 300
SLOW_EXAMPLES = 10_000

_SPECIAL = [
    "\u200f", "\u200e", "\u202e", "\u202d", "\u2066", "\u2067", "\u2069", "\u061c",  # bidi marks and overrides
    "\u200d", "\u200c", "\u200b", "\u2060", "\ufeff", "\u00ad",  # zero-width joiners, BOM, soft hyphen
    "\u0301", "\u0308", "\u3099", "\u309a", "\u20dd", "\ufe0f", "\ufe0e",  # combining marks, selectors
    "\x00", "\x01", "\x07", "\x08", "\x0b", "\x0c", "\x1b", "\x1c", "\x1f", "\x7f", "\x85", "\u2028", "\u2029",
    "\t", " ", "\u3000", "\u00a0",
]
_EMOJI = [
    "😊", "😢", "😡", "😱", "👨\u200d👩\u200d👧\u200d👦", "🏳\ufe0f\u200d🌈", "🇯🇵", "👍🏽", "❤\ufe0f", "🧑\u200d🦯",
    "🙂\u200d↕\ufe0f", "#\ufe0f\u20e3",
]
_ANSWERS = [
    "1", "2", "3", "4", "5", "0", "6", "１", "４", "５", "一", "喜び", "悲しみ", "怒り", "恐怖", "joy", "sad",
    "angry", "fear", "happy", "1 喜び", "喜び 2", "12", "-1", "1.5", "1e9", "満足", "5点", "4。", "決定 4", "決定、5",
    "いいね 5", "OK", "決定", "戻して", "もう一回", "help", "?", "ヘルプ", "終わり", "quit",
]
_FEEDBACK = ["全然違う", "ちょっと違う", "惜しい", "違う", "全然違う、もっと怒って", "惜しい、てくてく", "もっと", "少し",
             "すごく", "ちょっと違う！", "惜しい惜しい惜しい", "全然全然違う", "いい感じ、もう少し", "もっとゆっくり",
             "大股で", "腕はあまり振らずに", "二つ前に戻して", "最初のに戻して", "控えめに", "しょんぼりってどんな感じ？",
             "今のって何の感情？", "歌って", "こんにちは", "楽しそうなのは違う", "怒りより悲しみ寄りで", "嬉しいけど怖い"]
_WORDS = ["うきうき", "とぼとぼ", "嬉しそうに歩いて", "もっと怒って", "てくてく", "ずかずか", "びくびく", "嬉しくない",
          "楽しいけど悲しい", "不安", "ウキウキ", "ｳｷｳｷ", "ふあん", "怒", "嬉", "のしのし", "ぷんぷん", "ルンルン"]
_SCRIPTS = ["Hello world", "Привет", "مرحبا", "שלום", "안녕하세요", "你好", "สวัสดี", "नमस्ते", "Ελληνικά", "𠮷野家",
            "ｶﾀｶﾅ", "ﾞﾟ", "㌀㍿", "Ⅻ", "ﬁ", "Å", "ǅ"]


def _long_line(unit: str, chars: int) -> str:
    return (unit * (chars // max(1, len(unit)) + 1))[:chars]


LONG_LINES = [
    _long_line("あ", 100_000), _long_line("うきうき", 100_000), _long_line("全然違う", 100_000),
    _long_line("\x00", 100_000), _long_line("😊", 50_000), _long_line("\u200d\u0301", 100_000),
    _long_line("1", 100_000), _long_line("a ", 100_000), _long_line("\u202e嬉しい", 100_000),
]

atoms = st.one_of(
    st.sampled_from(_SPECIAL), st.sampled_from(_EMOJI), st.sampled_from(_ANSWERS), st.sampled_from(_FEEDBACK),
    st.sampled_from(_WORDS), st.sampled_from(_SCRIPTS),
)
"""Pieces a line is glued from."""

lines = st.one_of(
    st.text(max_size=60),  # any Unicode without surrogates (Hypothesis never draws category Cs)
    st.text(alphabet=st.characters(codec="utf-8", categories=("Cc", "Cf", "Mn", "Me", "Zs", "Zl", "Zp")),
            max_size=30),
    st.lists(atoms, max_size=8).map("".join),
    st.builds(lambda a, n: a * n, st.sampled_from(_FEEDBACK + _ANSWERS), st.integers(1, 60)),
    st.sampled_from(_ANSWERS + _FEEDBACK + _WORDS),
    st.text(alphabet=st.sampled_from(list("うきとぼ違う全然ちょっと惜しいもっと決定喜び悲しみ怒り恐怖12345、。 !?")), max_size=20),
)
"""One input line (inner line breaks allowed in-process: the core must cope)."""

scripts = st.one_of(
    st.lists(lines, min_size=1, max_size=8),
    st.lists(st.sampled_from(_FEEDBACK), min_size=4, max_size=30).map(lambda fb: ["うきうき", *fb]),  # feedback spam
    st.tuples(lines, st.sampled_from(LONG_LINES), lines).map(list),  # 100 KB lines, rarely
)


class _Runner:
    """One shell (stage, log, learned words) reused across examples; a fresh session per example."""

    def __init__(self, out: Path, policy: str = "paper") -> None:
        self.policy = policy
        self.shell = make_shell(f"--json --seed 11 --policy {policy}", out)
        self.lines = 0
        self.examples = 0

    def run(self, script: list[str], seed: int) -> list[dict[str, Any]]:
        from actorsh.nlu.user_lexicon import UserLexicon
        from actorsh.shell.search import make_policy
        from actorsh.shell.session import Session

        old = self.shell.session
        # A synthesising policy owns the walks it numbered (the shell renders them through it),
        # so it is kept across examples; the paper's policy is made afresh with the example's seed.
        policy = old.policy if self.policy != "paper" else make_policy("paper", old.space, seed)
        self.shell.session = Session(old.space, policy, old.lexicon, UserLexicon.load(strict=False))
        self.examples += 1
        records = []
        previous: dict[str, Any] | None = None
        for text in script:
            record = self.shell.run_line(text)
            self.lines += 1
            records.append(record)
            if record["intent"] in ("unknown", "empty", "command") and previous is not None:
                # input that is not understood leaves the presented walk as it was
                assert (record["motion"] or {}).get("id") == (previous["motion"] or {}).get("id"), (text, record)
            if record["motion"] is not None and record["motion"]["bvh"] is not None:
                assert Path(record["motion"]["bvh"]).is_file()
            previous = record
            if self.shell.quit:
                break
        check_stream(records, script[:len(records)])
        assert not self.shell.output_failed
        return records

    def close(self) -> None:
        self.shell.close()


@pytest.fixture(scope="module")
def runner(tmp_path_factory: pytest.TempPathFactory) -> Iterator[_Runner]:
    """The shared shell, writing into a temporary folder."""
    shared = _Runner(tmp_path_factory.mktemp("fuzz-out"))
    yield shared
    shared.close()
    print(f"\nfuzz: {shared.examples} scripts, {shared.lines} lines")


@pytest.fixture(scope="module")
def proto_runner(tmp_path_factory: pytest.TempPathFactory) -> Iterator[_Runner]:
    """The same, searching with the synthesising ``steer`` policy."""
    shared = _Runner(tmp_path_factory.mktemp("fuzz-steer"), policy="steer")
    yield shared
    shared.close()


_SETTINGS = dict(deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                                       HealthCheck.data_too_large])


@pytest.mark.slow
@settings(max_examples=FAST_EXAMPLES, **_SETTINGS)  # type: ignore[arg-type]
@given(script=scripts, seed=st.integers(0, 2**31 - 1))
def test_any_script_keeps_the_json_contract(runner: _Runner, script: list[str], seed: int) -> None:
    """≈300 scripts of random and adversarial lines: no exception, every answer well-formed."""
    runner.run(script, seed)


@pytest.mark.slow
@settings(max_examples=FAST_EXAMPLES // 3, **_SETTINGS)  # type: ignore[arg-type]
@given(script=scripts, seed=st.integers(0, 2**31 - 1))
def test_any_script_keeps_the_json_contract_with_synthesised_walks(proto_runner: _Runner, script: list[str],
                                                                    seed: int) -> None:
    """≈100 scripts through ``--policy steer``: synthesised walks keep the contract too."""
    proto_runner.run(script, seed)


@pytest.mark.slow
@settings(max_examples=SLOW_EXAMPLES, **_SETTINGS)  # type: ignore[arg-type]
@given(script=scripts, seed=st.integers(0, 2**31 - 1))
def test_any_script_keeps_the_json_contract_10000(runner: _Runner, script: list[str], seed: int) -> None:
    """The same with 10,000 scripts."""
    runner.run(script, seed)


def test_every_long_line_is_answered(runner: _Runner) -> None:
    """Each 100 KB line, alone and after a walk, gets one well-formed answer."""
    for text in LONG_LINES:
        runner.run([text], 1)
        runner.run(["とぼとぼ", text, "惜しい"], 2)


# ---------------------------------------------------------------------------------------
# The real program


def _random_line(rng: random.Random) -> bytes:
    """One random line as bytes: text from every pool above, odd bytes, invalid UTF-8; no CR/LF."""
    kind = rng.randrange(6)
    if kind == 0:
        return bytes(rng.choice([b for b in range(256) if b not in (10, 13)]) for _ in range(rng.randrange(40)))
    if kind == 1:
        text = "".join(chr(rng.choice([rng.randrange(0x20, 0xD800), rng.randrange(0xE000, 0x110000)]))
                       for _ in range(rng.randrange(30)))
    elif kind == 2:
        text = "".join(rng.choice(_SPECIAL + _EMOJI + _SCRIPTS) for _ in range(rng.randrange(10)))
    elif kind == 3:
        text = rng.choice(_ANSWERS + _FEEDBACK + _WORDS)
    elif kind == 4:
        text = rng.choice(_WORDS) + rng.choice(_SPECIAL) + rng.choice(_FEEDBACK)
    else:
        return rng.choice([b"\xff\xfe", b"\xed\xa0\x80", b"\xc3", b"\xe3\x81", b"\xf4\x90\x80\x80", b"\xc0\xaf",
                           "うきうき".encode() + b"\xff", b"\x00\x00", "惜しい".encode("shift_jis")])
    return text.replace("\n", " ").replace("\r", " ").encode("utf-8")


@pytest.mark.slow
def test_real_actorsh_prints_exactly_one_json_object_per_line(tmp_path: Path) -> None:
    """A few hundred random lines through ``actorsh --script - --json``: stdout is JSON lines only."""
    rng = random.Random(20261213)
    raw = [_random_line(rng) for _ in range(300)]
    raw.insert(0, "うきうき".encode())
    raw = [line for line in raw if line.decode("utf-8", "replace").strip() not in ("終わり", "quit", "exit", "終了")]
    stdin = b"\n".join(raw) + b"\n"
    done = run_actorsh(["--script", "-", "--json", "--seed", "5", "--out", "out"], tmp_path,
                       env=child_env(tmp_path / "home"), stdin=stdin)
    assert done.returncode == 0, done.stderr.decode(errors="replace")[-2000:]
    assert done.stderr == b""
    assert done.stdout.endswith(b"\n")
    expected = stdin.decode("utf-8", "replace").split("\n")[:-1]
    chunks = done.stdout.decode("utf-8").split("\n")[:-1]
    records = [json.loads(chunk) for chunk in chunks]
    assert all(isinstance(r, dict) for r in records)
    if len(records) < len(expected):  # a line the NLU read as "quit" ends the run: allowed, but say which
        assert records[-1].get("command") == "quit", records[-1]
        expected = expected[:len(records)]
    check_stream(records, expected)
    # a consumer that splits on every Unicode line break (str.splitlines) sees the same lines
    assert len(done.stdout.decode("utf-8").splitlines()) == len(records)
    for record in records:
        check_record(record)
