"""Find feedback and command phrases (:data:`actorsh.nlu.phrases.RULES`) in a token list."""

from __future__ import annotations

from dataclasses import dataclass

from actorsh.nlu.normalize import to_hiragana
from actorsh.nlu.phrases import FILLER_LEMMAS, NEGATION_LEMMAS, RULES, PhraseRule
from actorsh.nlu.tokenize import Token

FUNCTION_POS = frozenset({"助詞", "助動詞", "補助記号", "記号", "空白", "接尾辞"})
"""Parts of speech skipped when phrases are matched (they carry no intent)."""


@dataclass(frozen=True)
class PhraseMatch:
    """A rule found in the input.

    Attributes
    ----------
    rule
        The matching rule.
    indices
        Positions (in the token tuple) of the tokens the rule covers.
    """

    rule: PhraseRule
    indices: tuple[int, ...]


def is_function(token: Token) -> bool:
    """Whether ``token`` is a particle, auxiliary, symbol, suffix or そう-like stem."""
    return token.pos in FUNCTION_POS or token.pos2 == "助動詞語幹"


def is_negation(token: Token) -> bool:
    """Whether ``token`` negates what precedes it (ない, ぬ, ず, やめる …)."""
    lemma = token.lemma or token.surface
    if lemma not in NEGATION_LEMMAS:
        return False
    if lemma == "無い":
        return token.pos2 == "非自立可能"
    if lemma in ("止める", "やめる"):
        return True
    return token.pos == "助動詞"


def token_keys(token: Token) -> frozenset[str]:
    """The strings a pattern element may match: lemma, surface and hiragana surface."""
    keys = {token.surface.lower(), to_hiragana(token.surface)}
    if token.lemma:
        keys.add(token.lemma.lower())
    return frozenset(keys)


def _negated_after(tokens: tuple[Token, ...], last: int) -> bool:
    for token in tokens[last + 1 :]:
        if is_negation(token):
            return True
        if token.pos not in ("助動詞", "接尾辞") and token.pos2 != "助動詞語幹":
            return False
    return False


def _derived(tokens: tuple[Token, ...], i: int) -> bool:
    """Whether a suffix turns the token into another word (満足 + げ, 最高 + そう)."""
    following = tokens[i + 1] if i + 1 < len(tokens) else None
    return following is not None and following.pos2 in ("形状詞的", "動詞的", "助動詞語幹")


def _matches(rule: PhraseRule, keys: list[frozenset[str]]) -> bool:
    return len(keys) == len(rule.pattern) and all(k & e for k, e in zip(keys, rule.pattern))


def find_phrases(tokens: tuple[Token, ...]) -> list[PhraseMatch]:
    """All non-overlapping rule matches in ``tokens``, in input order.

    ``whole`` rules are tried against the significant tokens of the full input (with and
    without fillers); the other rules are matched left to right, longest pattern first.
    A phrase directly followed by a negation (違わない, 戻さないで) does not count, nor a
    ``whole`` phrase whose word takes a suffix (満足げ is an emotion, 満足 an acceptance).
    """
    significant = [i for i, token in enumerate(tokens) if not is_function(token)]
    keys = {i: token_keys(tokens[i]) for i in significant}
    found: list[PhraseMatch] = []

    unfilled = [i for i in significant if not (keys[i] & FILLER_LEMMAS)]
    for rule in RULES:
        if not rule.whole or not significant:
            continue
        core = [e for e in rule.pattern if not (e & FILLER_LEMMAS)]
        for candidate, pattern in ((significant, rule.pattern), (unfilled, tuple(core))):
            if not candidate or len(candidate) != len(pattern):
                continue
            if (
                all(keys[i] & e for i, e in zip(candidate, pattern))
                and not _negated_after(tokens, candidate[-1])
                and not any(_derived(tokens, i) for i in candidate)
            ):
                return [PhraseMatch(rule, tuple(candidate))]

    used: set[int] = set()
    position = 0
    while position < len(significant):
        matched = False
        for rule in RULES:
            if rule.whole:
                continue
            span = significant[position : position + len(rule.pattern)]
            if any(i in used for i in span):
                continue
            if _matches(rule, [keys[i] for i in span]) and not _negated_after(tokens, span[-1]):
                found.append(PhraseMatch(rule, tuple(span)))
                used.update(span)
                position += len(span)
                matched = True
                break
        if not matched:
            position += 1
    return found
