"""The person's own lexicon: learning, round trip, crash safety, damaged files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from actorsh.errors import DataError, UsageError
from actorsh.nlu.instruction import parse_instruction
from actorsh.nlu.user_lexicon import UserLexicon, default_path


def test_default_path_is_in_user_data_dir(isolated_home: Path) -> None:
    assert default_path() == isolated_home / "learned_words.json"


def test_missing_file_is_empty() -> None:
    user = UserLexicon.load()
    assert dict(user.words) == {} and user.problem is None


def test_round_trip(isolated_home: Path) -> None:
    user = UserLexicon.load().learn("てくてく", "joy").learn("ﾖﾁﾖﾁ", "fear")
    again = UserLexicon.load()
    assert dict(again.words) == {"てくてく": "joy", "ヨチヨチ": "fear"}
    assert again.basic_of("てくてく") == "joy" and again.basic_of("ヨチヨチ") == "fear"
    data = json.loads(default_path().read_text("utf-8"))
    assert data["version"] == 1 and data["words"]["てくてく"]["basic"] == "joy"
    assert sorted(p.name for p in isolated_home.iterdir()) == ["learned_words.json", "learned_words.json.lock"], (
        "no temporary files left")
    assert user.words == again.words


def test_learned_word_resolves_next_time(lexicon) -> None:  # type: ignore[no-untyped-def]
    first = parse_instruction("てくてく歩いて", lexicon, UserLexicon.load())
    assert first.intent == "unknown" and first.unknown_word == "てくてく"
    user = UserLexicon.load().learn(first.unknown_word, "joy")
    second = parse_instruction("もっとてくてく歩いて", lexicon, UserLexicon.load())
    assert (second.intent, second.basic, second.match, second.intensity) == ("emotion", "joy", "learned", 1.3)
    assert parse_instruction("テクテク", lexicon, user).match == "learned"


def test_learned_negated_phrase(lexicon) -> None:  # type: ignore[no-untyped-def]
    first = parse_instruction("嬉しくない", lexicon)
    assert first.negated and first.unknown_word == "嬉しくない"
    user = UserLexicon.load().learn(first.unknown_word, "sad")
    second = parse_instruction("嬉しくなさそうに", lexicon, user)
    assert (second.intent, second.basic, second.match, second.negated) == ("emotion", "sad", "learned", False)
    assert parse_instruction("嬉しそうに", lexicon, user).basic == "joy"


def test_learned_ambiguous_mlask_word(lexicon) -> None:  # type: ignore[no-untyped-def]
    assert parse_instruction("へとへと", lexicon).intent == "unknown"
    user = UserLexicon.load().learn("へとへと", "sad")
    assert parse_instruction("へとへとで", lexicon, user).to_json()["match"] == "learned"


@pytest.mark.parametrize(
    "content",
    [b"{not json", b"\xff\xfe\x00", b"[]", b'{"version": 2, "words": {}}', b'{"version": 1, "words": {"a": {"basic": "x"}}}',
     b'{"version": 1, "words": {"a": "joy"}}', b""],
)
def test_damaged_file_is_reported_and_kept(content: bytes) -> None:
    path = default_path()
    path.parent.mkdir(parents=True)
    path.write_bytes(content)
    with pytest.raises(DataError) as caught:
        UserLexicon.load()
    assert str(path) in caught.value.message
    tolerant = UserLexicon.load(strict=False)
    assert tolerant.problem and dict(tolerant.words) == {}
    with pytest.raises(DataError):
        tolerant.learn("てくてく", "joy")
    with pytest.raises(DataError):
        tolerant.forget("てくてく")
    assert path.read_bytes() == content, "a damaged file is never overwritten"


def test_file_damaged_after_loading_is_not_overwritten() -> None:
    user = UserLexicon.load().learn("てくてく", "joy")
    default_path().write_text("garbage", "utf-8")
    with pytest.raises(DataError):
        user.learn("すたすた", "sad")
    assert default_path().read_text("utf-8") == "garbage"


def test_learning_merges_with_other_writers() -> None:
    mine = UserLexicon.load()
    UserLexicon.load().learn("すたすた", "sad")  # another process
    mine.learn("てくてく", "joy")
    assert dict(UserLexicon.load().words) == {"すたすた": "sad", "てくてく": "joy"}


def test_forget() -> None:
    UserLexicon.load().learn("てくてく", "joy").learn("すたすた", "sad")
    assert dict(UserLexicon.load().forget("てくてく").words) == {"すたすた": "sad"}
    assert dict(UserLexicon.load().words) == {"すたすた": "sad"}


@pytest.mark.parametrize(("word", "basic"), [("", "joy"), ("   ", "joy"), ("あい" * 21, "joy"), ("てくてく", "happy")])
def test_bad_learn_arguments(word: str, basic: str) -> None:
    with pytest.raises(UsageError):
        UserLexicon.load().learn(word, basic)
    assert not default_path().exists()


def test_crash_during_write_keeps_old_file(monkeypatch: pytest.MonkeyPatch) -> None:
    UserLexicon.load().learn("てくてく", "joy")
    before = default_path().read_bytes()

    def crash(*_args: object, **_kwargs: object) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("os.replace", crash)
    from actorsh.errors import OutputError

    with pytest.raises(OutputError):
        UserLexicon.load().learn("すたすた", "sad")
    assert default_path().read_bytes() == before
    assert sorted(p.name for p in default_path().parent.iterdir()) == ["learned_words.json", "learned_words.json.lock"]
