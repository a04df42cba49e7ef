"""How much of the feeling: the degree words of ``lexicon/degrees.tsv`` → one intensity factor.

Three roles (the table's ``role`` column):

* a **modifier** (もっと, 少し, かなり) alone is its factor (もっと = 1.3, 少し = 0.7; several
  multiply: もっともっと = 1.69 → 1.5);
* a **direction** (控えめ, 大げさ, 抑える, MAX, やりすぎ) is a change of its own; the modifiers
  beside it scale that change: factor = 1 + (Σ direction changes) × Π modifier scales, so
  「もう少し抑えて」 is 1 − 0.3 × 0.7 = 0.79 and 「もっと控えめに」 1 − 0.3 × 1.3 = 0.61 — never
  the 1.3 × 0.7 of multiplying the two words as if both were modifiers;
* a **fault** (過剰, くどい, わざとらしい) is a direction that only ever complains of the walk
  shown: its factor is the correction, whether it is said as a judgement (「わざとらしいな」),
  asked away (「わざとらしくしないで」) or in excess — never turned the other way.

The result is clamped to :data:`~actorsh.nlu.phrases.INTENSITY_RANGE`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Sequence

from actorsh.nlu.normalize import plain_digits
from actorsh.nlu.phrase_match import Sig, find_rules, ruleset
from actorsh.nlu.phrases import INTENSITY_RANGE
from actorsh.nlu.tables import DegreeRule, Tables
from actorsh.nlu.tokenize import Token


@dataclass(frozen=True)
class Degree:
    """The degree of one input.

    Attributes
    ----------
    factor
        Intensity factor, 1.0 neutral, clamped.
    words
        The degree words found (typed text), in order.
    positions
        Token positions they cover.
    directed
        A direction word was found (控えめ, 大げさ …), not only modifiers.
    """

    factor: float = 1.0
    words: tuple[str, ...] = ()
    positions: frozenset[int] = frozenset()
    directed: bool = False


def clamp(factor: float) -> float:
    """``factor`` inside the intensity range, rounded to 3 decimals."""
    low, high = INTENSITY_RANGE
    return round(float(min(high, max(low, factor))), 3)


def degree_matches(sigs: Sequence[Sig], tables: Tables, used: set[int] | None = None,
                   tokens: Sequence[Token] = ()) -> list[tuple[DegreeRule, list[int]]]:
    """Degree rules found in ``sigs`` (positions into ``sigs``), skipping ``used`` positions.

    A negated direction is the opposite change (「大げさにしなくていい」 less, 「控えめにしないで」
    more; the light verb する after the word carries its negation): its rule comes back with
    the factor mirrored around 1 and the する in its span. A complaint of excess (やりすぎ) stays
    what it is when negated (やりすぎないで: still less). With ``tokens``, a direction said as the
    predicate of its clause (「弱いな」「オーバーかな」) judges the walk shown: the opposite too."""
    rules = tables.degrees
    found: list[tuple[DegreeRule, list[int]]] = []
    for number, span in find_rules(sigs, ruleset(tables, "degrees"), used, negatable=True):
        rule = rules[number]
        last = span[-1]
        light = last + 1 < len(sigs) and (sigs[last + 1].token.lemma or "") == "為る" \
            and sigs[last + 1].index - sigs[last].index <= 2 and (used is None or last + 1 not in used)
        excess = last + 1 < len(sigs) and bool(sigs[last + 1].keys & _EXCESS) \
            and sigs[last + 1].index == sigs[last].index + 1  # 強すぎ, 派手すぎ: too much of it — less
        negated = sigs[last].negated or (light and sigs[last + 1].negated) or _still(sigs, span) \
            or (bool(tokens) and rule.role != "mod" and judged(tokens, sigs[last].index)) or excess
        # a modifier said as the predicate (すごいね、これ) is an exclamation, never a negated one
        if negated and rule.role == "dir" and not rule.pattern[-1].keys & _EXCESS:
            rule = replace(rule, factor=2.0 - rule.factor)
            span = [*span, last + 1] if (light and not sigs[last].negated) or excess else span
        elif negated and rule.role == "mod" and not rule.pattern[-1].negated and not rule.pattern[-1].keys & _EXCESS:
            continue  # a negated modifier (多くない) is no degree
        found.append((rule, span))
    return found


_EXCESS = frozenset({"過ぎ", "過ぎる"})
_SHARE_UNITS = {"割": 10.0, "%": 100.0, "％": 100.0, "パーセント": 100.0}


def _shares(sigs: Sequence[Sig], tokens: Sequence[Token], taken: set[int]) -> list[tuple[DegreeRule, list[int]]]:
    """「7割くらいで」「感情120%で」: a number with 割 or % not claimed by a rule (三割増し) is the
    share of the feeling wanted — a direction to that factor."""
    found: list[tuple[DegreeRule, list[int]]] = []
    for k, sig in enumerate(sigs):
        if k in taken or not plain_digits(sig.token.surface) or sig.index + 1 >= len(tokens):
            continue
        unit = tokens[sig.index + 1]
        size = _SHARE_UNITS.get(unit.surface)
        if size is None:
            continue
        span = [k] + ([k + 1] if k + 1 < len(sigs) and sigs[k + 1].index == sig.index + 1 else [])
        if any(i in taken for i in span):
            continue
        found.append((DegreeRule("dir", (), int(sig.token.surface) / size, 1.0), span))
    return found
_STILL = frozenset({"まだ", "未だ"})


def _still(sigs: Sequence[Sig], span: list[int]) -> bool:
    """「まだ怖さが弱い」: まだ before a direction said as the predicate judges the walk shown (still
    too weak: more), it asks for the opposite of the word."""
    token = sigs[span[-1]].token
    if token.pos != "形容詞" or not (token.c_form or "").startswith(("終止", "連体")):
        return False
    return any(sigs[k].keys & _STILL for k in range(max(0, span[0] - 3), span[0]))


_JUDGED_TAIL = frozenset({"だ", "です", "かも", "知れる", "気", "為る", "思う"})
"""What may follow a direction said as a judgement: the copula, hedges (かも, 気がする, と思う)."""


def judged(tokens: Sequence[Token], index: int) -> bool:
    """The direction word at ``index`` is its clause's predicate, a judgement of the walk shown:
    an adjective in its final form (弱いな, 強い), or a noun with a copula or a sentence-final
    particle after it (オーバーかな, 派手だね) — not a request (強めに, 弱く, 控えめで, 強め alone)."""
    token = tokens[index]
    tail = []
    for after in tokens[index + 1:]:
        if after.surface in ("、", ",", "。"):
            break
        tail.append(after)
    if any(not (t.pos == "補助記号" or (t.pos == "助詞" and t.pos2 == "終助詞") or (t.lemma or "") in _JUDGED_TAIL
                or t.surface in ("と", "な", "ね", "よ", "か", "も", "なあ")) or t.surface in ("に", "で") for t in tail):
        return False
    if token.pos == "形容詞":
        return (token.c_form or "").startswith("終止")
    return token.pos in ("名詞", "形状詞") and any(t.pos != "補助記号" for t in tail)


def combine(found: Sequence[DegreeRule]) -> tuple[float, bool]:
    """(factor before clamping, directed) of the rules found (module docstring)."""
    mods = [rule for rule in found if rule.role == "mod"]
    dirs = [rule for rule in found if rule.role in ("dir", "fault")]
    if dirs:
        scale = math.prod(rule.scale for rule in mods)
        return 1.0 + sum(rule.factor - 1.0 for rule in dirs) * scale, True
    return math.prod(rule.factor for rule in mods), False


def find_degree(sigs: Sequence[Sig], tables: Tables, used: set[int] | None = None,
                tokens: Sequence[Token] = ()) -> Degree:
    """The degree of the significant tokens ``sigs`` (those at ``used`` positions excluded);
    with ``tokens``, a share of the feeling (7割, 120%) is a direction too."""
    matches = degree_matches(sigs, tables, used, tokens)
    taken = set(used or ()) | {i for _, span in matches for i in span}
    matches += _shares(sigs, tokens, taken)
    if not matches:
        return Degree()
    factor, directed = combine([rule for rule, _ in matches])
    positions = frozenset(sigs[i].index for _, span in matches for i in span)
    words = tuple(" ".join(sigs[i].token.surface for i in span) for _, span in matches)
    return Degree(clamp(factor), words, positions, directed)
