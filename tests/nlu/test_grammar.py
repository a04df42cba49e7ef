"""The grammar's parts one by one: degree, gait requests, acts, questions, scope (pinned to unidic-lite)."""

from __future__ import annotations

import pytest

from actorsh.nlu.acts import satisfaction_score, undo_steps
from actorsh.nlu.degree import combine, find_degree
from actorsh.nlu.gait import find_gait
from actorsh.nlu.mentions import CUE, STRONG, WEAK, Mention, decide
from actorsh.nlu.normalize import clean_ime
from actorsh.nlu.phrase_match import clause_ids, significant
from actorsh.nlu.query import find_query
from actorsh.nlu.questions import closer_to, mixed, numbered
from actorsh.nlu.tables import load_tables
from actorsh.nlu.tokenize import tokenize


def _sigs(text: str):  # type: ignore[no-untyped-def]
    tokens = tokenize(text)
    return tokens, significant(tokens, load_tables().dialect)


@pytest.mark.parametrize(("text", "factor"), [
    ("もっと", 1.3), ("少し", 0.7), ("もっともっと", 1.5), ("控えめに", 0.7), ("もう少し抑えて", 0.79),
    ("もっと控えめに", 0.61), ("もうちょい大げさに", 1.245), ("MAXで", 1.5), ("やりすぎ", 0.75), ("半分くらい", 0.6),
])
def test_degree(text: str, factor: float) -> None:
    _, sigs = _sigs(text)
    assert find_degree(sigs, load_tables()).factor == factor


def test_a_modifier_scales_a_direction_instead_of_multiplying() -> None:
    tables = load_tables()
    more = next(r for r in tables.degrees if r.role == "mod" and "もっと" in r.pattern[0].keys)
    milder = next(r for r in tables.degrees if r.role == "dir" and "控えめ" in r.pattern[0].keys)
    factor, directed = combine([more, milder])
    assert directed and factor < milder.factor < 1.0  # 「もっと控えめに」 is milder than 「控えめに」


@pytest.mark.parametrize(("text", "changes"), [
    ("もっとゆっくり", {"speed": -1.3}),
    ("歩幅を小さくして", {"walk_ratio": -1.0}),
    ("速さはそのままで歩幅だけ広く", {"walk_ratio": 1.0}),
    ("重心低めで", {"knee_crouch": 1.0}),
    ("腕はあんまり振らないで", {"arm_swing": -0.6}),
    ("腕を小さく振って", {"arm_swing": -1.0}),
    ("よそ見しないで", {"glance": -1.0}),
    ("もうちょい速く、腕も大きめに", {"speed": 0.7, "arm_swing": 1.0}),
    ("体を横にぶらさないで", {"lateral_sway": -1.0}),
])
def test_gait_requests(text: str, changes: dict[str, float]) -> None:
    tokens, sigs = _sigs(text)
    assert find_gait(tokens, sigs, clause_ids(tokens), load_tables()).changes == changes


@pytest.mark.parametrize(("text", "steps"), [
    ("二つ前に戻して", 2), ("3個前のやつ", 3), ("５回分戻して", 5), ("ふたつ戻して", 2), ("最初のに", "first"), ("戻して", None),
])
def test_undo_steps(text: str, steps: int | str | None) -> None:
    assert undo_steps(tokenize(clean_ime(text))) == steps


@pytest.mark.parametrize(("text", "score"), [
    ("4点かな", 4), ("評価は2で", 2), ("100点", 5), ("80点", 4), ("満足度5", 5), ("これでOK", None), ("7点", 4), ("60点", 3), ("120点", None),
])
def test_satisfaction_score(text: str, score: int | None) -> None:
    assert satisfaction_score(tokenize(text)) == score


@pytest.mark.parametrize(("text", "topic", "words", "about"), [
    ("ルンルンってどういう意味？", "word", ("ルンルン",), None),
    ("ビクビクとおどおどって何が違う？", "word", ("ビクビク", "おどおど"), None),
    ("『憤慨』って怒りに入る？", "word", ("憤慨",), None),
    ("今のって何の感情？", "walk", (), None),
    ("腕の振りとかも変えられる？", "shell", (), "adjust"),
    ("どうやって終わるの？", "shell", (), "quit"),
])
def test_questions_the_person_asks(text: str, topic: str, words: tuple[str, ...], about: str | None) -> None:
    query = find_query(text.replace("？", "?"), tokenize(text.replace("？", "?")))
    assert query is not None and (query.topic, query.words, query.about) == (topic, words, about)


@pytest.mark.parametrize("text", ["何かに怯えているような歩き方をお願いできますか", "一つ前に戻していただけますか", "うきうき"])
def test_a_request_is_not_a_question(text: str) -> None:
    assert find_query(text, tokenize(text)) is None


def test_question_texts_use_dochira_and_number_order() -> None:
    assert "どちら" in closer_to("ソワソワ", ("fear", "joy")) and "（1 喜び / 4 恐怖）" in closer_to("x", ("fear", "joy"))
    assert mixed(("fear", "joy")).startswith("嬉しさと怖さが混ざっていますね。どちらにしますか？")
    assert "どれ" in mixed(("joy", "sad", "fear"))
    assert numbered(("fear", "sad", "joy")) == "1 喜び / 2 悲しみ / 4 恐怖"


def _m(basic: str, strength: int = STRONG, **flags: bool) -> Mention:
    return Mention((basic,), None, "exact", basic, strength, **flags)


def test_decide_by_scope() -> None:
    assert decide([_m("joy", negated=True), _m("sad")]).basic == "sad"  # AじゃなくてB
    assert decide([_m("angry", compared=True), _m("sad", preferred=True)]).basic == "sad"  # AよりB寄り
    negation = decide([_m("joy", negated=True)])
    assert (negation.kind, negation.excluded, negation.choices) == ("negation", ("joy",), ("sad", "angry", "fear"))
    assert decide([_m("joy"), _m("fear")]).choices == ("joy", "fear")  # mixed: asked
    assert decide([_m("joy", double=True)]).factor < 1.0  # 嬉しくなくもない: weakly
    assert decide([_m("angry", double=True)], emphatic=True).factor > 1.0  # 腹が立たないわけがない


def test_a_situation_outvotes_an_incidental_word() -> None:
    found = decide([_m("joy", WEAK), Mention(("angry",), None, "situation", "壊される", CUE, weight=2.0)])
    assert found.basic == "angry"


@pytest.mark.parametrize(("typed", "clean"), [
    ("もどしてt", "もどして"), ("びくびくいsながら", "びくびくいながら"), ("こわがっってる", "こわがってる"),
    ("かなしっそうに", "かなしそうに"), ("ビビってる感じでw", "ビビってる感じで"), ("OK", "OK"), ("ukiuki", "ukiuki"),
])
def test_clean_ime(typed: str, clean: str) -> None:
    assert clean_ime(typed) == clean
