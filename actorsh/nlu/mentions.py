"""The feelings a line names, with their scope, and the one it means.

A :class:`Mention` is one feeling found in the line — a lexicon word, an idiom, an ML-Ask entry,
a situation, a kaomoji — with what the grammar says about it:

* **negated** (嬉しくない, イライラはなしで, 悲しそうなのはやめて) or **double-negated**
  (嬉しくなくもない, 怖くないわけじゃない: weakly asserted);
* **compared** (「怒り**より**悲しみ」「怖い**っていうか**…」: the one the walk should be less like);
* **preferred** (悲しみ**寄り**, **むしろ**腹立ってる).

:func:`decide` picks the meant feeling: the asserted mentions of the strongest kind found
(lexicon and idioms > ML-Ask > situations and kaomoji), the preferred ones among them when
marked. One basic emotion → that; several → *mixed*, asked about (「AけどB」「AしBし」); only
negated/compared ones → *negation* (the feelings ruled out are :attr:`Feeling.excluded`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from actorsh.nlu.questions import ordered

STRONG, WEAK, CUE = 3, 2, 1
"""Mention strengths: lexicon/learned/idioms, ML-Ask, situation cues and kaomoji."""
DOUBLE_NEGATION_FACTOR = 0.85
"""嬉しくなくもない: the feeling, weakly."""
EMPHATIC_FACTOR = 1.2
"""腹が立たないわけがない: the feeling, strongly (a rhetorical double negation)."""


@dataclass(frozen=True)
class Mention:
    """One feeling found in the line (module docstring)."""

    basics: tuple[str, ...]
    word: str | None
    match: str
    surface: str
    strength: int
    negated: bool = False
    double: bool = False
    compared: bool = False
    preferred: bool = False
    weight: float = 1.0
    factor: float = 1.0

    @property
    def asserted(self) -> bool:
        """Neither negated nor compared."""
        return not self.negated and not self.compared


@dataclass(frozen=True)
class Feeling:
    """What the line means as a feeling.

    Attributes
    ----------
    kind
        ``one`` (a single basic emotion), ``ask`` (one mention of several possible emotions),
        ``mixed`` (several emotions named), ``negation`` (only ruled-out feelings), ``none``.
    basic, word, match
        For ``one``: the basic emotion, the lexicon headword (or ``None``), how it was found.
    choices
        For ``ask`` / ``mixed`` / ``negation``: the emotions to offer, in number order.
    excluded
        Emotions the line rules out (negated or compared), in number order.
    phrase
        What to quote when asking (the whole phrase typed).
    factor
        A degree the grammar itself implies (double negation 0.85, rhetorical 1.2), else 1.0.
    """

    kind: str = "none"
    basic: str | None = None
    word: str | None = None
    match: str | None = None
    choices: tuple[str, ...] = ()
    excluded: tuple[str, ...] = ()
    phrase: str = ""
    factor: float = 1.0


def _votes(mentions: Sequence[Mention]) -> dict[str, float]:
    votes: dict[str, float] = {}
    for mention in mentions:
        for basic in mention.basics:
            votes[basic] = votes.get(basic, 0.0) + mention.weight / len(mention.basics)
    return votes


def _one_or_mixed(chosen: Sequence[Mention], ruled_out: set[str], factor: float) -> Feeling:
    single = [m for m in chosen if len(m.basics) == 1]
    basics = ordered({m.basics[0] for m in single})
    if len(basics) == 1:
        best = next((m for m in single if m.word), single[0])
        return Feeling("one", basic=basics[0], word=best.word, match=best.match,
                       excluded=ordered(ruled_out - set(basics)), phrase=best.surface, factor=factor)
    if len(basics) > 1:
        return Feeling("mixed", choices=basics, excluded=ordered(ruled_out - set(basics)),
                       phrase="・".join(m.surface for m in single))
    ask = chosen[0]
    choices = ordered(set(ask.basics) - ruled_out) or ordered(ask.basics)
    if len(choices) == 1:
        return Feeling("one", basic=choices[0], match=ask.match, excluded=ordered(ruled_out), phrase=ask.surface)
    return Feeling("ask", choices=choices, excluded=ordered(ruled_out), phrase=ask.surface)


def _vote(chosen: Sequence[Mention], ruled_out: set[str], factor: float) -> Feeling:
    votes = _votes(chosen)
    best = max(votes.values())
    winners = ordered([b for b, v in votes.items() if v == best])
    if len(winners) == 1:
        lead = max((m for m in chosen if winners[0] in m.basics), key=lambda m: m.weight)
        return Feeling("one", basic=winners[0], match=lead.match, excluded=ordered(ruled_out - set(winners)),
                       phrase=lead.surface, factor=factor)
    return Feeling("mixed", choices=winners, phrase="・".join(m.surface for m in chosen))


def _narrowed(strong: Sequence[Mention], others: Sequence[Mention], ruled_out: set[str]) -> Feeling:
    """Words of two feelings (ドキドキ, 心臓がバクバク: joy or fear): the line's other words and
    situation cues choose between those two only (…プレゼンの前で → fear; 地下室 is no sadness
    that outvotes them); none, or a tie, asks."""
    allowed = set.intersection(*(set(m.basics) for m in strong)) - ruled_out
    votes = {b: v for b, v in _votes([m for m in others if set(m.basics) & allowed]).items() if b in allowed}
    best = max(votes.values(), default=0.0)
    winners = [b for b, v in votes.items() if v == best and v > 0]
    if len(winners) == 1:
        lead = strong[0]
        return Feeling("one", basic=winners[0], match=lead.match, excluded=ordered(ruled_out), phrase=lead.surface)
    return _one_or_mixed(list(strong), ruled_out, 1.0)


def decide(mentions: Sequence[Mention], emphatic: bool = False) -> Feeling:
    """The feeling ``mentions`` mean; ``emphatic``: 〜ないわけがない was said.

    Strong mentions (lexicon, learned, idioms) decide, joined by ML-Ask words of one clear
    emotion (腹立つし怖いし is mixed). Without a strong one, a line that describes a situation
    (any cue or kaomoji) is a vote of cues and ML-Ask words by weight — one incidental word
    (大事に作った…) does not outvote what happened (…を壊された); otherwise the ML-Ask words
    decide as strong ones would. Preferred mentions (寄り, むしろ) win over the others.
    """
    if not mentions:
        return Feeling()
    ruled_out = {b for m in mentions if not m.asserted for b in m.basics
                 if len(m.basics) == 1 or m.strength == STRONG}  # ドキドキはいらない: joy and fear both out
    asserted = [m for m in mentions if m.asserted]
    if not asserted:
        if not ruled_out:  # 嫌いじゃない: nothing clear is ruled out
            return Feeling()
        first = next(m for m in mentions if not m.asserted)
        excluded = ordered(ruled_out)
        others = tuple(b for b in ordered(("joy", "sad", "angry", "fear")) if b not in excluded)
        return Feeling("negation", choices=others, excluded=excluded, phrase=first.surface)
    strong = [m for m in asserted if m.strength == STRONG]
    weak = [m for m in asserted if m.strength == WEAK]
    cues = [m for m in asserted if m.strength == CUE]
    if strong and all(len(m.basics) > 1 for m in strong) and not any(m.preferred for m in asserted):
        return _narrowed(strong, weak + cues, ruled_out)
    if strong:
        chosen = strong + ([m for m in weak if len(m.basics) == 1] if not cues else [])
    elif cues:
        chosen = cues + weak
    else:
        chosen = weak
    preferred = [m for m in chosen if m.preferred]
    chosen = preferred or chosen
    factor = 1.0
    if all(m.double for m in chosen):
        factor = EMPHATIC_FACTOR if emphatic else DOUBLE_NEGATION_FACTOR
    factor *= min(m.factor for m in chosen) if all(m.factor < 1 for m in chosen) else max(m.factor for m in chosen)
    if not strong and cues:
        return _vote(chosen, ruled_out, factor)
    return _one_or_mixed(chosen, ruled_out, factor)
