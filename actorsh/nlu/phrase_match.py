"""Match lemma patterns (:mod:`actorsh.nlu.tables`) against the significant tokens of an input.

*Significant* tokens are the content words: particles, auxiliaries, symbols and suffixes are
skipped, and so is an auxiliary verb after て (怒ってみて, 伝わってこない). A dialect form that
UniDic tags as an auxiliary (ちゃう) stands for its standard word (``dialect.tsv``) and counts;
so does the suffix 過ぎ (やりすぎ, 違いすぎ). Each significant token knows whether a negation
follows it before the next one (悪く|ない, 伝わっ|て|こ|ない).

The light verb する after a word is skipped too (its negation belongs to the word: よそ見しない),
and an adjective stem with the noun suffix さ is the noun (速さ, 強さ).

A pattern element matches a token by lemma, surface, hiragana surface or dialect standard; an
element marked ``¬`` must be negated, and a match whose last element is not so marked does not
count when that token is negated (違わない is not 違う).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable, Sequence

from actorsh.nlu.normalize import plain_digits, to_hiragana
from actorsh.nlu.phrases import FILLER_LEMMAS, NEGATION_LEMMAS
from actorsh.nlu.tables import Pattern, PhraseRule, Tables
from actorsh.nlu.tokenize import Token

FUNCTION_POS = frozenset({"助詞", "助動詞", "補助記号", "記号", "空白", "接尾辞"})
"""Parts of speech skipped when phrases are matched (they carry no intent)."""
_KEPT_SUFFIXES = frozenset({"過ぎ", "過ぎる"})
_TE = frozenset({"て", "で"})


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


def token_keys(token: Token, dialect: dict[str, str] | None = None) -> frozenset[str]:
    """The strings a pattern element may match: lemma, surface, hiragana surface, dialect standard."""
    keys = {token.surface.lower(), to_hiragana(token.surface)}
    if token.lemma:
        keys.add(token.lemma.lower())
    if dialect:
        for key in tuple(keys):
            standard = dialect.get(key)
            if standard is not None:
                keys.add(standard.lower())
    return frozenset(keys)


@dataclass(frozen=True)
class Sig:
    """A significant token: its position, match keys and whether a negation follows it."""

    index: int
    keys: frozenset[str]
    negated: bool
    token: Token


@dataclass(frozen=True)
class PhraseMatch:
    """A rule found in the input: the rule and the token positions it covers."""

    rule: PhraseRule
    indices: tuple[int, ...]


def _is_significant(tokens: Sequence[Token], i: int, dialect: dict[str, str]) -> bool:
    token = tokens[i]
    if token.surface.lower() in dialect or (token.lemma or "").lower() in dialect:
        if token.pos == "助動詞" and i > 0 and tokens[i - 1].pos == "動詞":
            return False  # なっちゃった: the auxiliary ちゃう (〜てしまう), not Kansai ちゃう (違う)
        return token.pos != "補助記号"
    if token.pos == "接尾辞" and token.lemma in _KEPT_SUFFIXES:
        return True
    if is_function(token):
        return False
    if token.pos == "動詞" and token.pos2 == "非自立可能" and i > 0 and tokens[i - 1].surface in _TE \
            and tokens[i - 1].pos2 == "接続助詞":
        return False  # 〜てみる, 〜てくる, 〜ている: an auxiliary verb
    if token.lemma == "為る" and i > 0 and not is_function(tokens[i - 1]):
        return False  # the light verb of よそ見する, ぶらす: its negation belongs to the word before
    return True


def _stop_verb(tokens: Sequence[Token], i: int) -> bool:
    """やめる right after an adverb (もうやめる, そろそろやめよう) is the verb itself."""
    return (tokens[i].lemma or "") in ("止める", "やめる") and i > 0 and tokens[i - 1].pos == "副詞"


def _nominal_keys(tokens: Sequence[Token], i: int) -> frozenset[str] | None:
    """速さ, 強さ: an adjective stem with the noun suffix さ/み is the noun, not the adjective."""
    if i + 1 < len(tokens) and tokens[i + 1].pos == "接尾辞" and tokens[i + 1].surface in ("さ", "み"):
        surface = tokens[i].surface + tokens[i + 1].surface
        return frozenset({surface, to_hiragana(surface)})
    return None


def significant(tokens: Sequence[Token], dialect: dict[str, str] | None = None) -> list[Sig]:
    """The significant tokens of ``tokens`` (module docstring), in order."""
    dialect = dialect or {}
    flags = [_is_significant(tokens, i, dialect) for i in range(len(tokens))]
    sigs = []
    for i, token in enumerate(tokens):
        if not flags[i] or (is_negation(token) and any(flags[:i]) and not _stop_verb(tokens, i)):
            continue  # やめる alone is a word, and so is もうやめる (stop: not a negation of もう)
        negated = False
        for j in range(i + 1, len(tokens)):
            if flags[j] and not is_negation(tokens[j]):
                break
            if is_negation(tokens[j]):
                negated = not negated
        keys = _nominal_keys(tokens, i) if token.pos == "形容詞" else None
        sigs.append(Sig(i, keys or token_keys(token, dialect), negated, token))
    return sigs


def match_at(pattern: Pattern, sigs: Sequence[Sig], start: int,
             transparent: Callable[[Sig], bool] | None = None, negatable: bool = False) -> list[int] | None:
    """Positions in ``sigs`` a ``pattern`` covers when it starts at ``start``, or ``None``.

    ``transparent`` sigs (e.g. degree words inside a gait phrase) may sit between elements;
    ``negatable``: a negated last token still matches (the caller flips the meaning).
    """

    def walk(e: int, s: int, taken: list[int]) -> list[int] | None:
        if e == len(pattern):
            return taken
        element = pattern[e]
        position = s
        while position < len(sigs):
            sig = sigs[position]
            if sig.keys & element.keys and (not element.negated or sig.negated):
                if e + 1 < len(pattern) or element.negated or negatable or not sig.negated:
                    found = walk(e + 1, position + 1, [*taken, position])
                    if found is not None:
                        return found
            if taken and transparent is not None and transparent(sig):
                position += 1
                continue
            break
        if element.optional:
            return walk(e + 1, s, taken)
        return None

    found = walk(0, start, [])
    return found if found else None


class RuleSet:
    """Patterns with an index by the keys their match can start with (a line is checked only
    against the rules one of its words can begin)."""

    def __init__(self, patterns: Sequence[Pattern]) -> None:
        self.patterns = tuple(patterns)
        index: dict[str, list[int]] = {}
        for number, pattern in enumerate(self.patterns):
            for element in pattern:
                for key in element.keys:
                    index.setdefault(key, []).append(number)
                if not element.optional:
                    break
        self.index = {key: sorted(set(numbers)) for key, numbers in index.items()}

    def starting(self, keys: frozenset[str]) -> list[int]:
        """Numbers of the rules that may start at a token with ``keys``, in table order."""
        found: set[int] = set()
        for key in keys:
            found.update(self.index.get(key, ()))
        return sorted(found)


_RULESETS: dict[tuple[int, str], tuple[object, RuleSet]] = {}


def ruleset(tables: Tables, name: str) -> RuleSet:
    """The indexed rules of ``tables``: ``phrases`` (all but whole-line ones), ``degrees``, ``gait:KIND``."""
    cached = _RULESETS.get((id(tables), name))
    if cached is not None and cached[0] is tables:
        return cached[1]
    if name == "phrases":
        patterns = [r.pattern for r in tables.phrases if not r.whole]
    elif name == "degrees":
        patterns = [r.pattern for r in tables.degrees]
    else:
        kind = name.split(":", 1)[1]
        patterns = [r.pattern for r in tables.gait if r.kind == kind]
    rules = RuleSet(patterns)
    _RULESETS[(id(tables), name)] = (tables, rules)
    return rules


def find_rules(sigs: Sequence[Sig], rules: RuleSet | Iterable[Pattern], used: set[int] | None = None,
               transparent: Callable[[Sig], bool] | None = None, negatable: bool = False
               ) -> list[tuple[int, list[int]]]:
    """Non-overlapping matches ``(rule number, sig positions)``, left to right, first rule first.

    ``rules`` should be ordered longest first; ``used`` positions (into ``sigs``) are never
    matched.
    """
    indexed = rules if isinstance(rules, RuleSet) else RuleSet(list(rules))
    taken: set[int] = set(used or ())
    found: list[tuple[int, list[int]]] = []
    position = 0
    while position < len(sigs):
        if position in taken:
            position += 1
            continue
        for number in indexed.starting(sigs[position].keys):
            span = match_at(indexed.patterns[number], sigs, position, transparent, negatable)
            if span is not None and not taken.intersection(span):
                found.append((number, span))
                taken.update(span)
                break
        position += 1
    return found


def is_derived(tokens: Sequence[Token], i: int, *, seems: bool = True) -> bool:
    """Whether a suffix turns the token into another word (満足 + げ, 最高 + そう).

    ``seems=False``: そう/よう/みたい ("it seems") do not count (違うようです is still 違う).
    """
    following = tokens[i + 1] if i + 1 < len(tokens) else None
    kinds = ("形状詞的", "動詞的", "助動詞語幹") if seems else ("形状詞的", "動詞的")
    return following is not None and following.pos2 in kinds


def _covers_whole(rule: PhraseRule, sigs: Sequence[Sig], fillers: frozenset[str],
                  scored: frozenset[int] = frozenset()) -> list[int] | None:
    """Sig positions of a whole-line match: the rule covers every sig that is not a filler
    (fillers may stand anywhere around it: 「うん、これ」 is 此れ though 此れ is a filler too);
    the rule's own filler elements may be missing from the line (一度 for もう 一度). For an
    accepting rule a score given beside it (``scored`` token positions: 3点, 2点くらい) is a filler too."""
    scored = scored if rule.act in ("accept", "positive") else frozenset()
    filler = lambda sig: bool(sig.keys & fillers) or sig.index in scored  # noqa: E731
    bare = tuple(e for e in rule.pattern if not (e.keys & fillers))
    for pattern in (rule.pattern, bare):
        if not pattern:
            continue
        for start in range(len(sigs)):
            span = match_at(pattern, sigs, start, transparent=filler)
            if span is not None and all(filler(sigs[i]) for i in range(len(sigs)) if i not in span):
                return span
            if not filler(sigs[start]):
                break
    return None


_WHOLE: dict[int, tuple[Tables, dict[str, list[int]], list[int]]] = {}


def _whole_rules(tables: Tables, present: frozenset[str], fillers: frozenset[str]) -> list[PhraseRule]:
    """The whole-line rules whose every required word is in the line (``present``), in table order.

    Indexed once per tables by one required, non-filler key of each rule (rules made of fillers
    only are always tried).
    """
    cached = _WHOLE.get(id(tables))
    if cached is None or cached[0] is not tables:
        index: dict[str, list[int]] = {}
        always: list[int] = []
        for number, rule in enumerate(tables.phrases):
            if not rule.whole:
                continue
            anchor = next((e for e in rule.pattern if not e.optional and not e.keys & fillers), None)
            if anchor is None:
                always.append(number)
            for key in (anchor.keys if anchor is not None else ()):
                index.setdefault(key, []).append(number)
        cached = _WHOLE[id(tables)] = (tables, index, always)
    _, index, always = cached
    numbers = set(always)
    for key in present:
        numbers.update(index.get(key, ()))
    rules = [tables.phrases[n] for n in sorted(numbers)]
    return [r for r in rules if all(e.optional or e.keys & present or e.keys & fillers for e in r.pattern)]


def find_phrases(tokens: Sequence[Token], tables: Tables, sigs: Sequence[Sig] | None = None) -> list[PhraseMatch]:
    """The phrases of ``phrases.tsv`` in ``tokens``, in input order.

    A ``whole`` rule must cover every significant token but fillers (はい, もう, ください …,
    the keigo formulas of ``dialect.tsv``) and its words must not take a suffix (満足げ is an
    emotion, 満足 an acceptance); the first whole rule that fits is the only match. Otherwise
    the other rules are matched left to right, longest first.
    """
    sigs = list(sigs if sigs is not None else significant(tokens, tables.dialect))
    if not sigs:
        return []
    fillers = FILLER_LEMMAS | tables.fillers
    present = frozenset().union(*(s.keys for s in sigs))
    scored = _score_positions(sigs)
    for rule in _whole_rules(tables, present, fillers):
        span = _covers_whole(rule, sigs, fillers, scored)
        if span is not None and not any(is_derived(tokens, sigs[i].index) for i in span):
            return [PhraseMatch(rule, tuple(sigs[i].index for i in span))]
    partial = [rule for rule in tables.phrases if not rule.whole]
    filler = lambda sig: bool(sig.keys & fillers)  # noqa: E731 — 全然イメージと違う is 全然違う
    return [PhraseMatch(partial[number], tuple(sigs[i].index for i in span))
            for number, span in find_rules(sigs, ruleset(tables, "phrases"), transparent=filler)]


def _score_positions(sigs: Sequence[Sig]) -> frozenset[int]:
    """Token positions of a score (3点, ２点くらい, 評価は4): a number with 点 or after a score word."""
    found: set[int] = set()
    for k, sig in enumerate(sigs):
        after = sigs[k + 1] if k + 1 < len(sigs) else None
        numeral = plain_digits(sig.token.surface) or sig.token.pos2 == "数詞"
        if numeral and after is not None and after.token.surface in ("点", "満点", "段階"):
            found.update((sig.index, after.index))  # 3点, 十点, 5段階
        if sig.token.surface == "満点" and k > 0 and sigs[k - 1].token.surface == "点":
            found.add(sig.index)  # 十点満点
        if (sig.token.lemma or sig.token.surface) in SCORE_WORDS and after is not None \
                and plain_digits(after.token.surface):
            found.update((sig.index, after.index))  # 評価は4, 星4 (★★★★☆)
    return frozenset(found)


SCORE_WORDS = frozenset({"評価", "満足度", "満足", "星", "スコア", "点数", "採点"})
"""Words that announce a score (評価は4で)."""


_BOUNDARY_SURFACES = frozenset("、。,.!?！？;；:：…・")


def is_boundary(token: Token) -> bool:
    """Whether ``token`` ends a clause: punctuation, a space, a conjunction other than て/で."""
    if token.pos == "空白" or token.surface in _BOUNDARY_SURFACES:
        return True
    return token.pos == "助詞" and token.pos2 == "接続助詞" and token.surface not in _TE


def clause_ids(tokens: Sequence[Token]) -> list[int]:
    """Clause number of every token (:func:`is_boundary` tokens start the next clause)."""
    ids, clause = [], 0
    for token in tokens:
        if is_boundary(token):
            clause += 1
        ids.append(clause)
    return ids
