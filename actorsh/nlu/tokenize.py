"""Morphological analysis with fugashi + unidic-lite: the only module that imports fugashi.

One :class:`fugashi.Tagger` is built lazily per process (:func:`tagger`). Tokens come back
as plain :class:`Token` records whose fields are ``None`` — never ``"*"`` or missing — when
UniDic has no value (unknown words, emoji, digits), so callers never touch raw features.

Known behaviour this module relies on (measured in ``reference/japanese-nlp.md``):
lemmas merge kana/kanji spellings (うれしい → 嬉しい, トボトボ → とぼとぼ); a katakana
spelling of an adjective (ウレシイ) is unknown, so unknown all-katakana tokens are re-read
in hiragana.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from typing import TYPE_CHECKING, Any

import jaconv

if TYPE_CHECKING:  # pragma: no cover
    import fugashi

_KATAKANA_RE = re.compile(r"^[ァ-ヺー]+$")
_GRAMMAR = frozenset({"助詞", "助動詞"})
_tagger: "fugashi.Tagger | None" = None


@dataclass(frozen=True)
class Token:
    """One morpheme.

    Attributes
    ----------
    surface
        The text as it appears in the (normalised) input.
    pos, pos2
        UniDic part of speech, levels 1 and 2 (e.g. ``形容詞``, ``非自立可能``).
    lemma
        UniDic lemma without its gloss suffix (``ヘルプ-help`` → ``ヘルプ``), or ``None``.
    orth_base
        Dictionary form in the spelling typed (``orthBase``), or ``None``.
    reading
        Hiragana reading of the lemma (from ``lForm``), or ``None``.
    c_form
        Conjugation form (``cForm``), or ``None``.
    unknown
        Whether MeCab did not find the token in the dictionary.
    """

    surface: str
    pos: str
    pos2: str | None
    lemma: str | None
    orth_base: str | None
    reading: str | None
    c_form: str | None
    unknown: bool

    def to_json(self) -> dict[str, Any]:
        """A JSON-ready dict (for ``actorsh lookup --json``)."""
        return {
            "surface": self.surface,
            "pos": self.pos if self.pos2 is None else f"{self.pos},{self.pos2}",
            "lemma": self.lemma,
            "reading": self.reading,
            "unknown": self.unknown,
        }


def tagger() -> "fugashi.Tagger":
    """The process-wide tagger (built on first use; about 2 ms)."""
    global _tagger
    if _tagger is None:
        import fugashi  # the one fugashi import in actorsh

        _tagger = fugashi.Tagger()
    return _tagger


def _field(feature: Any, name: str) -> str | None:
    """A feature field, ``None`` when absent, empty or ``*`` (unknown tokens lack most)."""
    value = getattr(feature, name, None)
    if value is None or value == "" or value == "*":
        return None
    return str(value)


def _clean_lemma(lemma: str | None) -> str | None:
    if lemma is None:
        return None
    head = lemma.split("-", 1)[0]
    return head or lemma


def _to_token(word: Any) -> Token:
    feature = word.feature
    reading = _field(feature, "lForm")
    return Token(
        surface=str(word.surface),
        pos=_field(feature, "pos1") or "未知",
        pos2=_field(feature, "pos2"),
        lemma=_clean_lemma(_field(feature, "lemma")),
        orth_base=_field(feature, "orthBase"),
        reading=jaconv.kata2hira(reading) if reading else None,
        c_form=_field(feature, "cForm"),
        unknown=bool(getattr(word, "is_unk", False)),
    )


def _raw_tokens(text: str) -> list[Token]:
    return [_to_token(word) for word in tagger()(text)]


def _rejoin_katakana(tokens: list[Token]) -> list[Token]:
    """Re-read a katakana run in hiragana when that reads better.

    A run split around a prefix or symbol (オシイ → オ|シイ) is replaced when the hiragana
    reading is fully known and shorter (おしい → 惜しい); a whole sentence typed in katakana
    (ｺﾚﾃﾞｲｲ → コレ|デ|イイ, ﾓﾄﾞｼﾃ → モド|シテ) when the hiragana reading is fully known and
    has the particles and auxiliaries the katakana one lacks (これ|で|いい, もどし|て).
    """
    result: list[Token] = []
    i = 0
    while i < len(tokens):
        j = i
        while j < len(tokens) and _KATAKANA_RE.match(tokens[j].surface):
            j += 1
        run = tokens[i:j]
        if len(run) >= 2:
            retry = _raw_tokens(jaconv.kata2hira("".join(t.surface for t in run)))
            odd = any(t.pos in ("接頭辞", "記号", "補助記号") or t.unknown for t in run)
            grammar = any(t.pos in _GRAMMAR for t in retry) and not any(t.pos in _GRAMMAR for t in run)
            single = len(retry) == 1 and retry[0].pos in ("形容詞", "動詞", "形状詞", "副詞")  # カナ|シイ → 悲しい
            if retry and not any(t.unknown for t in retry) and not any(t.pos == "感動詞" for t in retry) \
                    and ((odd and len(retry) < len(run)) or grammar or single):
                result.extend(retry)
                i = j
                continue
        if run:
            result.extend(run)
            i = j
        else:
            result.append(tokens[i])
            i += 1
    return result


def _shredded(retry: list[Token]) -> bool:
    """A hiragana re-reading that cut a loanword into fillers and pieces (ニアピン → に|あ|ぴん,
    マシマシ → ま|し|まし): the katakana word is kept whole, unknown."""
    return any(t.pos == "感動詞" for t in retry)


def tokenize_uncached(text: str) -> tuple[Token, ...]:
    """Tokenize ``text`` (already normalised); never raises, empty text gives ``()``.

    Unknown all-katakana tokens, and katakana read as symbols (ノシ is ASCII-art in
    UniDic), are re-analysed in hiragana (ウレシイ → うれしい → lemma 嬉しい; ノシノシ →
    のしのし) and replaced when that reading is fully known.
    """
    if not text:
        return ()
    tokens: list[Token] = []
    raw: list[Token] = []
    for chunk in text.split(" "):  # a space separates words: a katakana run never crosses it
        raw.extend(_rejoin_katakana(_raw_tokens(chunk)) if chunk else ())
    for token in raw:
        if (token.unknown or token.pos in ("補助記号", "記号")) and _KATAKANA_RE.match(token.surface):
            retry = _raw_tokens(jaconv.kata2hira(token.surface))
            if retry and not any(t.unknown for t in retry) and not _shredded(retry):
                tokens.extend(retry)
                continue
        tokens.append(token)
    return tuple(_join_adverb_rashii(tokens))


def _join_adverb_rashii(tokens: list[Token]) -> list[Token]:
    """An adverb + the auxiliary らしい is one adjective (わざとらしい: UniDic reads 態と|らしい, but
    dictionaries list わざとらしい as a 形容詞 — a note on style, not "it seems")."""
    joined: list[Token] = []
    for token in tokens:
        last = joined[-1] if joined else None
        if last is not None and last.pos == "副詞" and token.pos == "助動詞" and token.lemma == "らしい":
            word = last.surface + "らしい"
            joined[-1] = Token(surface=last.surface + token.surface, pos="形容詞", pos2="一般", lemma=word,
                               orth_base=word, reading=(last.reading or last.surface) + "らしい",
                               c_form=token.c_form, unknown=False)
            continue
        joined.append(token)
    return joined


tokenize = lru_cache(maxsize=4096)(tokenize_uncached)
""":func:`tokenize_uncached` with a cache of recent inputs (what the parser calls)."""
