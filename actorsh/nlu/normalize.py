"""Normalise raw user text before tokenizing: width, control characters, elongation, romaji.

Every function here is pure (text in, text out) and never raises on any ``str``.

The steps, in order (:func:`normalize`):

1. NFKC (half-width ｳｷｳｷ → ウキウキ, full-width ＯＫ → OK, ！ → !).
2. Control, format, surrogate and private-use characters are removed; every run of
   white space becomes one ASCII space; the ends are stripped.
3. Runs of three or more identical kana/punctuation collapse to one (怖いいいい → 怖い,
   ！！！ → !), repeated emoji to one (😀😀😀 → 😀), ``〜``/``~`` after kana become ``ー``, and runs of ``ー`` become one.
4. ``ー`` after hiragana is dropped (うれしーい → うれしい, うきうきー → うきうき):
   hiragana words do not use the long-vowel mark, katakana words (ハッピー) keep it.
5. A ``っ``/``ッ``/``ー`` inserted into a reduplication is removed (うっきうき → うきうき,
   びっくびく → びくびく, ウッキウキ → ウキウキ).
6. Romaji: when the text has no kana or kanji, ASCII words are converted with
   ``jaconv.alphabet2kana`` (ukiuki → うきうき) unless the result is not plausible kana
   (English words such as "happy" are left as they are).
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

import jaconv

_REMOVED_CATEGORIES = frozenset({"Cc", "Cf", "Cs", "Co", "Cn"})
_SPACE_RE = re.compile(r"\s+")
_RUN_RE = re.compile(r"([ぁ-ゖァ-ヺー!?.,。、・…wW])\1{2,}")
_SYMBOL_RUN_RE = re.compile(r"([^\w\s])\1+")
_WAVE_RE = re.compile(r"(?<=[ぁ-んァ-ヶ])[〜~～]+")
_LONG_RUN_RE = re.compile(r"ー{2,}")
_HIRAGANA_LONG_RE = re.compile(r"(?<=[ぁ-ゖ])ー")
_REDUP_RE = re.compile(r"([ぁ-んァ-ヶ])[っッー]([ぁ-んァ-ヶ])\1\2")
_JAPANESE_RE = re.compile(r"[ぁ-ゖァ-ヺ一-鿿㐀-䶿々〆]")
_ASCII_WORD_RE = re.compile(r"[A-Za-z]+")
_KANA_ONLY_RE = re.compile(r"^[ぁ-ゖー ]+$")
_CHOO_RE = re.compile(r"(?:ちょ|チョ)[ー〜~]+(?=[ぁ-ゖァ-ヺ一-鿿])")
"""「ちょー嬉しい」: casual 超 (very), before the long-vowel fold makes it ちょ (a little)."""
_LAUGH_RE = re.compile(r"(?<=[ぁ-ゖァ-ヺ一-鿿ー])\s*(?:[wｗ]+|\(笑\)|（笑）|笑)$")
_LAUGH_ONLY_RE = re.compile(r"^(?:[wWｗ]+|[笑草]+|\(笑\)|（笑）|わら|(?:[あわ]?[はハ]+[!！]?)|(?:ふふ)+|(?:へへ)+|lol)+$")
"""A line that is only a laugh (ｗｗｗ, 笑, 草, あはは): small talk, not a joy walk."""
_SWAPPED_RE = re.compile(r"(?<=[ぁ-ゖ])([あいうえお])([bdfghjkmnprstwyz])(?=[ぁ-ゖァ-ヺ一-鿿、。!?！？]|$)")
"""A vowel typed before its consonant (ゆっくいr = ゆっく + i r for ri): the IME left the vowel as kana."""
_VOWEL_ROMAJI = {"あ": "a", "い": "i", "う": "u", "え": "e", "お": "o"}
_GOOD_RUN_RE = re.compile(r"(?:(?<=[でがもはのて、。 ])|^)い{3,}")
"""いいい after a particle is いい (good) typed long: これでいいいよ is これでいいよ, not これでいよ."""
_STRAY_LETTER_RE = re.compile(r"(?<=[ぁ-ゖァ-ヺ一-鿿])[A-Za-z](?=[ぁ-ゖァ-ヺ一-鿿]|$)")
_SOKUON_RUN_RE = re.compile(r"[っッ]{2,}")
_STRAY_SOKUON_RE = re.compile(r"(?<=し)っ(?=そう)")
_SOO_RE = re.compile(r"(?<=[ぁ-ゖ])そお(?=[になでだ]|$)")
"""かなしそおに: そう typed as it sounds (そお), before に/な/で/だ or at the end."""


@dataclass(frozen=True)
class Normalized:
    """The result of :func:`normalize`.

    Attributes
    ----------
    original
        The text as typed.
    text
        NFKC, cleaned and elongation-folded text (still with any ASCII words); used for
        the English command table.
    kana_text
        ``text`` with romaji converted to hiragana when the input was romaji; what the
        tokenizer sees.
    romaji
        Whether the romaji conversion was applied.
    """

    original: str
    text: str
    kana_text: str
    romaji: bool


def strip_controls(text: str) -> str:
    """Remove control/format/unassigned characters and fold white space to single spaces."""
    kept = "".join(
        " " if ch.isspace() else ch
        for ch in text
        if ch.isspace() or unicodedata.category(ch) not in _REMOVED_CATEGORIES
    )
    return _SPACE_RE.sub(" ", kept).strip()


def _fold_symbol_run(match: re.Match[str]) -> str:
    char = match.group(1)
    return char if unicodedata.category(char) == "So" else match.group(0)


_STARS_RE = re.compile(r"[★☆]{2,5}")
_FINAL_SMALL_RE = re.compile(r"(?<=[なかよわ])[ぁぉ]+(?=[、。,.!?！？…~〜]*$)|(?<=[なよわ])[ぁぉ]+(?=[、。,.!?！？…])")
"""A sentence-final particle drawn out (なぁ, よぉ, かぁ, わぁ): the particle; ねぇ is kept (おっかねぇ = ない)."""


def _star_score(match: re.Match[str]) -> str:
    """★★★★☆ → 星4: a star rating is a score, read before the run of symbols is folded."""
    return f"星{match.group(0).count('★')}"


def fold_elongation(text: str) -> str:
    """Collapse repeated characters, long-vowel marks and っ/ー inside reduplications
    (a star rating ★★★★☆ is first written as its score, 星4)."""
    text = _STARS_RE.sub(_star_score, text)
    text = _FINAL_SMALL_RE.sub("", text)
    text = _RUN_RE.sub(r"\1", _GOOD_RUN_RE.sub("いい", text))
    text = _SYMBOL_RUN_RE.sub(_fold_symbol_run, text)
    text = _WAVE_RE.sub("ー", text)
    text = _LONG_RUN_RE.sub("ー", text)
    text = _HIRAGANA_LONG_RE.sub("", text)
    text = _REDUP_RE.sub(r"\1\2\1\2", text)
    return text


def has_japanese(text: str) -> bool:
    """Whether ``text`` holds at least one kana or kanji character."""
    return _JAPANESE_RE.search(text) is not None


def romaji_to_kana(text: str) -> str | None:
    """Hiragana for an all-romaji ``text``, or ``None`` when it does not read as romaji.

    >>> romaji_to_kana("ukiuki")
    'うきうき'
    >>> romaji_to_kana("happy") is None
    True
    """
    if has_japanese(text) or not _ASCII_WORD_RE.search(text):
        return None
    converted = jaconv.alphabet2kana(text.lower())
    if not _KANA_ONLY_RE.match(converted) or "っっ" in converted:
        return None
    if any(word.endswith("っ") or word.startswith(("ん", "っ")) for word in converted.split()):
        return None
    return converted


def normalize(text: str) -> Normalized:
    """Normalise ``text`` for matching (see the module docstring for the steps).

    Parameters
    ----------
    text
        Raw user input, any Unicode.

    Returns
    -------
    Normalized
        ``text`` and ``kana_text`` are empty strings when nothing meaningful is left.
    """
    if not isinstance(text, str):
        text = str(text)
    cleaned = strip_controls(unicodedata.normalize("NFKC", text))
    folded = fold_elongation(_CHOO_RE.sub("超", cleaned))
    kana = romaji_to_kana(folded)
    if kana is not None:
        return Normalized(original=text, text=folded, kana_text=fold_elongation(kana), romaji=True)
    negated = english_negation(folded)
    clauses = romaji_clauses(negated)
    if clauses is not None:
        return Normalized(original=text, text=folded, kana_text=fold_elongation(clauses), romaji=True)
    return Normalized(original=text, text=folded, kana_text=negated, romaji=False)


_EN_NEGATION_RE = re.compile(r"\b(?:not|no|never|don'?t(?:\s+be|\s+look)?)\s+([A-Za-z]{3,})\b", re.IGNORECASE)
"""An English negator before a word (not happy, no angry, don't be sad): its Japanese form
(happyじゃない), so the grammar's scope rules negate the word as they negate 嬉しくない.
Degree words after the negator (not too happy, not so sad) are left alone: less, not not."""
_EN_NOT_NEGATED = frozenset({"too", "so", "very", "that", "really", "much", "more", "less", "quite", "the", "this", "bad"})
_CLAUSE_SPLIT_RE = re.compile(r"([,、，。.!?！？]\s*)")


def english_negation(text: str) -> str:
    """``text`` with each English "not X" / "no X" / "don't be X" written "Xじゃない".

    Only applied to a line that did not read as romaji as a whole (in romaji, の is "no").

    >>> english_negation("not happy, sad please")
    'happyじゃない, sad please'
    >>> english_negation("not too happy")
    'not too happy'
    """
    def rewrite(match: re.Match[str]) -> str:
        word = match.group(1)
        return match.group(0) if word.lower() in _EN_NOT_NEGATED else word + "じゃない"
    return _EN_NEGATION_RE.sub(rewrite, text)


def romaji_clauses(text: str) -> str | None:
    """``text`` with every clause (parted by commas, full stops, !?) that reads as romaji in
    hiragana — a line that mixes English and romaji clauses (「not happy, kanashii de」) — or
    ``None`` when no clause converts. A clause with any kana, kanji or English word is kept."""
    parts = _CLAUSE_SPLIT_RE.split(text)
    if len(parts) < 3:
        return None
    converted, changed = [], False
    for part in parts:
        kana = romaji_to_kana(part.strip()) if part.strip() else None
        if kana is not None and len(kana.replace(" ", "")) >= 3:
            converted.append(kana)
            changed = True
        else:
            converted.append(part)
    return "".join(converted) if changed else None


def clean_ime(text: str) -> str:
    """Undo common typing slips: a laugh mark at the end (ｗｗ, (笑)), one stray ASCII letter
    between or after kana (もどしてt, びくびくいsながら), a doubled or stray っ (こわがっってる,
    かなしっそう). Text without kana or kanji is left alone (ASCII commands, romaji).

    >>> clean_ime("もどしてt"), clean_ime("ビビってる感じでw"), clean_ime("OK")
    ('もどして', 'ビビってる感じで', 'OK')
    """
    if not has_japanese(text):
        return text
    text = _LAUGH_RE.sub("", text)
    text = _STRAY_LETTER_RE.sub("", text)
    text = _SOKUON_RUN_RE.sub("っ", text)
    text = _SOO_RE.sub("そう", text)
    return _STRAY_SOKUON_RE.sub("", text)


def unswap_letters(text: str) -> str:
    """The other reading of a stray ASCII letter after a vowel kana: the two keys swapped
    (ゆっくいr → ゆっくり, r + i). :func:`clean_ime` drops the letter (かなしいs → かなしい);
    the parser tries this reading only when that one understood nothing."""
    return _SWAPPED_RE.sub(_unswap, text)


def _unswap(match: re.Match[str]) -> str:
    kana = jaconv.alphabet2kana(match.group(2) + _VOWEL_ROMAJI[match.group(1)])
    return kana if re.fullmatch(r"[ぁ-ゖ]+", kana) else match.group(1)


def is_laugh(text: str) -> bool:
    """Whether the normalised ``text`` is a laugh and nothing else (ｗｗｗ, 笑笑, 草, あははは)."""
    return bool(_LAUGH_ONLY_RE.match(text.replace(" ", "").rstrip("!！。.")))


_KATA_TO_HIRA = {code: code - 0x60 for code in range(0x30A1, 0x30F7)}


def to_hiragana(text: str) -> str:
    """Katakana → hiragana (other characters unchanged; ヷ-ヺ and ー stay)."""
    return text.translate(_KATA_TO_HIRA)


def plain_digits(text: str) -> bool:
    """Decimal digits that ``int`` reads (ASCII, full-width, other scripts' decimals):
    ``str.isdigit`` is also true of ² or 𐩀, which ``int`` refuses."""
    return text.isdecimal()
