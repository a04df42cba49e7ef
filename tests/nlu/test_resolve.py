"""Resolver layers against an injected lexicon, the ML-Ask mapping, lexicon self-consistency."""

from __future__ import annotations

import pytest

from actorsh.nlu.instruction import parse_instruction
from actorsh.nlu.mlask_index import CLASSES, CLASS_TO_BASIC, basic_of_classes, build_index, default_index
from actorsh.nlu.phrase_match import find_phrases
from actorsh.nlu.tokenize import tokenize

INJECTED = [
    ("うきうき", "うきうき", "joy", "exact"),
    ("ウキウキ", "うきうき", "joy", "variant"),
    ("うれしそうに", "嬉しい", "joy", "lemma"),
    ("トボトボ", "とぼとぼ", "sad", "variant"),
    ("うなだれて", "肩を落として", "sad", "variant"),
    ("肩を落とした", "肩を落として", "sad", "lemma"),
    ("おこってる", "怒って", "angry", "reading"),
    ("ノシノシ", "のしのし", "angry", "exact"),
    ("こわごわ", None, "fear", "idiom"),  # idioms.tsv (before ML-Ask, which also has it)
    ("喜び", None, "joy", "exact"),
]


@pytest.mark.parametrize(("text", "word", "basic", "match"), INJECTED)
def test_injected_lexicon(text: str, word: str | None, basic: str, match: str, mini_lexicon) -> None:  # type: ignore[no-untyped-def]
    instruction = parse_instruction(text, mini_lexicon)
    assert (instruction.intent, instruction.word, instruction.basic, instruction.match) == ("emotion", word, basic, match)


def test_ambiguous_key_asks(mini_lexicon) -> None:  # type: ignore[no-untyped-def]
    from tests.nlu.conftest import MiniLexicon, MiniWord

    clash = MiniLexicon(words=(*mini_lexicon.words, MiniWord("ウキウキ", "うきうき", "fear")))
    instruction = parse_instruction("浮き浮きと", clash)
    assert instruction.intent == "unknown" and instruction.basic is None
    assert set(instruction.choices) == {"joy", "fear"}


def test_mlask_class_mapping_is_total() -> None:
    assert set(CLASS_TO_BASIC) == set(CLASSES)
    assert {CLASS_TO_BASIC[c] for c in ("yorokobi", "aware", "ikari", "kowa")} == {"joy", "sad", "angry", "fear"}


@pytest.mark.parametrize(
    ("classes", "basic", "choices"),
    [
        ({"yorokobi"}, "joy", ()),
        ({"aware", "iya"}, "sad", ()),
        ({"ikari", "iya"}, "angry", ()),
        ({"kowa", "odoroki"}, "fear", ()),
        ({"suki"}, None, ("joy", "sad")),  # fond or longing: 恋しい is not joy
        ({"suki", "iya"}, None, ("joy", "sad", "angry")),
        ({"iya"}, None, ("sad", "angry")),
        ({"takaburi"}, None, ("joy", "angry", "fear")),
        ({"yasu"}, "joy", ()),  # relief: the pleasant side
        ({"yasu", "odoroki"}, None, ("joy", "fear")),
        ({"odoroki"}, None, ("joy", "fear")),
        ({"haji"}, None, ("sad", "fear")),
        ({"yorokobi", "aware"}, None, ("joy", "sad")),
    ],
)
def test_basic_of_classes(classes: set[str], basic: str | None, choices: tuple[str, ...]) -> None:
    assert basic_of_classes(frozenset(classes)) == (basic, choices)


def test_mlask_index_reads_installed_data() -> None:
    index = default_index()
    assert index.entries > 4000
    assert index.by_key["しょんぼり"] >= {"aware"}
    assert "為る" not in index.by_key, "light verbs must not become keys (ML-Ask's する bug)"


def test_mlask_entries_are_reindexed_with_our_lemmas() -> None:
    index = build_index({"うきうきする": {"yorokobi"}, "憤然とする": {"ikari"}, "する": {"iya"}})
    assert index.by_key == {"浮き浮き": frozenset({"yorokobi"}), "憤然": frozenset({"ikari"})}


def test_sentences_with_suru_get_no_false_emotion(lexicon) -> None:  # type: ignore[no-untyped-def]
    instruction = parse_instruction("びくびくしながら", lexicon)
    assert instruction.basic == "fear"


def test_every_headword_and_alias_resolves_to_itself(lexicon) -> None:  # type: ignore[no-untyped-def]
    wrong = []
    for word in lexicon.words:
        got = parse_instruction(word.headword, lexicon, trace=False)
        if got.word != word.headword:
            wrong.append((word.headword, got.intent, got.word))
    for variant, headword in lexicon.aliases.items():
        got = parse_instruction(variant, lexicon, trace=False)
        if got.word != headword:
            wrong.append((variant, got.intent, got.word))
    assert wrong == []


def test_no_headword_reads_as_a_feedback_phrase(lexicon) -> None:  # type: ignore[no-untyped-def]
    from actorsh.nlu.tables import load_tables

    feedback = [w.headword for w in lexicon.words if any(
        m.rule.act == "feedback" and not m.rule.weak for m in find_phrases(tokenize(w.headword), load_tables()))]
    assert feedback == []
