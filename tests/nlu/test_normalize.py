"""Normalisation and tokenization, piece by piece."""

from __future__ import annotations

import pytest

from actorsh.nlu.normalize import fold_elongation, normalize, romaji_to_kana, strip_controls
from actorsh.nlu.tokenize import tokenize


@pytest.mark.parametrize(
    ("raw", "text"),
    [
        ("ｳｷｳｷ", "ウキウキ"),
        ("ＯＫ", "OK"),
        ("うきうきー", "うきうき"),
        ("うっきうき", "うきうき"),
        ("びっくびく", "びくびく"),
        ("うれしーい", "うれしい"),
        ("怖いいいい！！！", "怖い!"),
        ("ハッピー", "ハッピー"),
        ("うき\x00うき", "うきうき"),
        ("  全然　違う  ", "全然 違う"),
        ("😀😀😀", "😀"),
        ("1000回", "1000回"),
    ],
)
def test_normalize_text(raw: str, text: str) -> None:
    assert normalize(raw).text == text


@pytest.mark.parametrize(("raw", "kana"), [("ukiuki", "うきうき"), ("tobotobo", "とぼとぼ"), ("oshii", "おしい")])
def test_romaji(raw: str, kana: str) -> None:
    result = normalize(raw)
    assert result.romaji and result.kana_text == kana


@pytest.mark.parametrize("raw", ["happy", "OK", "w", "xyz", "うきうき", "ok です"])
def test_not_romaji(raw: str) -> None:
    assert romaji_to_kana(raw) is None


def test_strip_controls_and_fold_are_total() -> None:
    assert strip_controls("\x1b[0m\u200b") == "[0m"
    assert fold_elongation("") == ""


@pytest.mark.parametrize("text", ["", "😊", "ﾄﾎﾞﾄﾎﾞ", "w", "1", "ウレシイ", "\U0010ffff"])
def test_tokens_are_null_safe(text: str) -> None:
    for token in tokenize(normalize(text).kana_text):
        assert token.pos and isinstance(token.surface, str)
        assert token.lemma is None or token.lemma != "*"
        token.to_json()


def test_katakana_unknown_is_reread_in_hiragana() -> None:
    (token,) = tokenize("ウレシイ")
    assert token.lemma == "嬉しい" and not token.unknown


def test_lemma_gloss_is_stripped() -> None:
    (token,) = tokenize("ヘルプ")
    assert token.lemma == "ヘルプ"
