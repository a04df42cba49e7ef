"""Read a mistyped feeling word (たのいそうに → 楽しい) when nothing else in the line was understood.

Only kana runs that UniDic broke into one-kana pieces or could not read are tried (a word it
knows is no typo) — except near a reduplicated word (いらいいら, どきどいき): two equal halves
are distinct enough to guess even where UniDic read the run as words. The run, without the manner ending typed after it (そうに, な感じで, して
歩いて …), is compared with the kana spelling of every lexicon headword and alias, and with an
adjective's stem (たのしい → たのし): one edit (a kana left out, added, swapped or changed) on a
word of four or more kana. It is read as that word only when every nearest word has the same
basic emotion; the shell says what it read (「『たのいそう』は『楽しい』と読みました」).
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Any, Sequence

from actorsh.nlu.normalize import normalize, to_hiragana
from actorsh.nlu.tokenize import Token

MIN_KANA = 4
"""Shorter words are too close to each other for a one-edit guess."""
_ENDINGS = ("そうにあるいて", "そうに", "そうな", "そう", "なかんじで", "なかんじ", "かんじで", "かんじ", "しながら",
            "ながら", "してあるいて", "して", "にあるいて", "あるいて", "げに", "に", "で")
_KANA_RUN_RE = re.compile(r"[ぁ-ゖー]{3,}")


def _distance_one(a: str, b: str) -> bool:
    """Whether ``a`` and ``b`` are one insertion, deletion, substitution or swap apart."""
    if a == b or abs(len(a) - len(b)) > 1:
        return False
    if len(a) == len(b):
        diff = [i for i in range(len(a)) if a[i] != b[i]]
        return len(diff) == 1 or (len(diff) == 2 and diff[1] == diff[0] + 1
                                  and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]])
    short, long_ = (a, b) if len(a) < len(b) else (b, a)
    return any(long_[:i] + long_[i + 1:] == short for i in range(len(long_)))


@lru_cache(maxsize=8)
def _spellings(words: tuple[tuple[str, str, str], ...]) -> dict[str, tuple[tuple[str, str], ...]]:
    """Kana spelling (and adjective stem) → ((headword, basic), …)."""
    found: dict[str, list[tuple[str, str]]] = {}
    for text, headword, basic in words:
        kana = to_hiragana(normalize(text).kana_text)
        if not re.fullmatch(r"[ぁ-ゖー]+", kana):
            continue
        forms = {kana}
        if kana.endswith("しい") or kana.endswith("い"):
            forms.add(kana[:-1])
        for form in forms:
            if len(form) >= MIN_KANA - 1:
                found.setdefault(form, []).append((headword, basic))
    return {k: tuple(dict.fromkeys(v)) for k, v in found.items()}


def _lexicon_words(lexicon: Any) -> tuple[tuple[str, str, str], ...]:
    by_head = {w.headword: w for w in lexicon.words}
    rows = [(w.reading or w.headword, w.headword, w.basic) for w in lexicon.words]
    rows += [(w.headword, w.headword, w.basic) for w in lexicon.words]
    rows += [(variant, head, by_head[head].basic) for variant, head in dict(lexicon.aliases).items() if head in by_head]
    return tuple(rows)


def _reduplicated(kana: str) -> bool:
    """A mimetic reduplication (いらいら, どきどき): two equal halves of two kana or more."""
    half = len(kana) // 2
    return len(kana) % 2 == 0 and half >= 2 and kana[:half] == kana[half:]


def _is_broken(token: Token) -> bool:
    """UniDic could not read the token, or it is a one-kana piece (not a particle, an ending or
    the light verb し of 〜として)."""
    return token.unknown or (len(token.surface) == 1 and token.pos not in ("助詞", "助動詞", "補助記号")
                             and token.lemma != "為る")


def _broken_spans(kana_text: str, tokens: Sequence[Token]) -> list[tuple[int, int]]:
    """Character spans of ``kana_text`` (hiragana) held by tokens UniDic broke or could not read."""
    text = to_hiragana(kana_text)
    spans: list[tuple[int, int]] = []
    at = 0
    for token in tokens:
        start = text.find(to_hiragana(token.surface), at)
        if start < 0:
            continue
        at = start + len(token.surface)
        if _is_broken(token):
            spans.append((start, at))
    return spans


def read_typo(kana_text: str, tokens: Sequence[Token], lexicon: Any) -> tuple[str, str, str] | None:
    """``(typed run, headword, basic)`` for a mistyped feeling word, or ``None`` (module docstring)."""
    every = _spellings(_lexicon_words(lexicon))
    doubled = {k: v for k, v in every.items() if _reduplicated(k)}
    broken = _broken_spans(kana_text, tokens)
    for found in _KANA_RUN_RE.finditer(to_hiragana(kana_text)):
        run = found.group(0)
        # a run UniDic read as words (ちょっと, いらいいら → 以来 + 等) is no typo — except a
        # reduplication, distinct enough to guess
        pieces = any(found.start() < end and start < found.end() for start, end in broken)
        spellings = every if pieces else doubled
        cores = {run} | {run[: -len(e)] for e in _ENDINGS if run.endswith(e) and len(run) - len(e) >= MIN_KANA - 1}
        near = {hit for core in cores for form, hits in spellings.items()
                if len(form) >= MIN_KANA - 1 and len(core) >= MIN_KANA - 1 and max(len(form), len(core)) >= MIN_KANA
                and _distance_one(core, form) for hit in hits}
        basics = {basic for _, basic in near}
        if len(basics) == 1:
            headword = sorted(near)[0][0]
            return run, headword, basics.pop()
    return None
