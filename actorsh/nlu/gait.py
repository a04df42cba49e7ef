"""Requests to change the walk itself (intent ``adjust``): ``lexicon/gait.tsv`` over the input.

Per clause (:func:`~actorsh.nlu.phrase_match.clause_ids`):

1. **phrases** name a parameter and a direction (ゆっくり = speed −, 胸を張る = trunk_lean −);
   degree words may sit inside (足をもっと高く上げて);
   a size word inside a phrase sets its direction (腕を小さく振る = arm_swing −);
2. a **part** (歩幅, 腕, 重心) takes the nearest **size** word after it (大きく, 低め): the
   direction is the product of their signs (重心を低く: − × − = knee_crouch +); a **keep**
   word (そのまま) after a part leaves it alone (速さはそのままで);
   a verb of change right after a phrase scales it by its sign (跳ねるの抑えて = vertical_bounce −,
   キョロキョロするのを減らして = glance −);
3. a negation flips the direction (腕を振らないで = arm_swing −, よそ見しない = glance −);
4. the clause's degree modifiers scale the step (もうちょい 0.7, かなり 1.3; default 1).

**Actions** other than walking (踊る, 座る, 服の色) are reported separately: the shell answers
them with one polite line. The result is in *steps*; the shell turns a step into a share of
the parameter's range (:mod:`actorsh.shell.adjust`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Iterable, Sequence

from actorsh.nlu.degree import degree_matches, judged
from actorsh.nlu.normalize import plain_digits
from actorsh.nlu.phrase_match import Sig, find_rules, ruleset
from actorsh.nlu.tables import GaitRule, Tables
from actorsh.nlu.tokenize import Token

MAX_STEPS = 2.5
"""Largest change one line may ask of one parameter (in steps)."""


@dataclass(frozen=True)
class GaitRequest:
    """What an input asks of the walk.

    Attributes
    ----------
    changes
        Parameter name → signed steps (``{"speed": -1.0}``), in the order asked.
    actions
        Other actions than walking found (踊る → the rule), for the polite line.
    kept
        Parameters the input says to leave alone (速さはそのまま).
    positions
        Token positions the request covers (degree words of its clauses included).
    words
        The typed phrases, for messages.
    action_positions
        Token position of the last word of each action (is it the line's request?).
    """

    changes: dict[str, float] = field(default_factory=dict)
    actions: tuple[GaitRule, ...] = ()
    kept: tuple[str, ...] = ()
    positions: frozenset[int] = frozenset()
    words: tuple[str, ...] = ()
    action_positions: tuple[int, ...] = ()


_MANNER_NOUNS = frozenset({"感じ", "感", "動き", "様子", "所", "部分"})
"""Light nouns that name the phrase before them for a verb of change (跳ねる感じを抑えて)."""


def _passive(tokens: Sequence[Token], index: int) -> bool:
    following = tokens[index + 1] if index + 1 < len(tokens) else None
    return following is not None and following.pos == "助動詞" and following.lemma in ("れる", "られる")


def _flip(sig: Sig) -> int:
    return -1 if sig.negated else 1


def _text(sigs: Sequence[Sig], span: Iterable[int]) -> str:
    return "".join(sigs[i].token.surface for i in span)


_KINDS: dict[int, tuple[Tables, dict[str, list[GaitRule]]]] = {}


def _by_kind(tables: Tables) -> dict[str, list[GaitRule]]:
    """The gait rules of ``tables`` by kind, in table order (built once per tables)."""
    cached = _KINDS.get(id(tables))
    if cached is None or cached[0] is not tables:
        kinds: dict[str, list[GaitRule]] = {}
        for rule in tables.gait:
            kinds.setdefault(rule.kind, []).append(rule)
        cached = _KINDS[id(tables)] = (tables, kinds)
    return cached[1]


_EXCESS = frozenset({"過ぎ", "過ぎる"})


def _excess(view: Sequence[Sig], k: int) -> int:
    """Position in ``view`` of a すぎ right after the word at ``k`` (する between allowed), else 0."""
    for j in (k + 1, k + 2):
        if j >= len(view):
            return 0
        if view[j].keys & _EXCESS:
            return j
        if (view[j].token.lemma or "") != "為る":
            return 0
    return 0


def find_actions(tokens: Sequence[Token], sigs: Sequence[Sig], tables: Tables) -> list[tuple[GaitRule, list[int]]]:
    """Other actions than walking that are the line's request (踊って, 後ろ向きに歩いて), with sig spans."""
    from actorsh.nlu.acts import is_final

    rules = _by_kind(tables).get("action", [])
    found = []
    for n, span in find_rules(sigs, ruleset(tables, "gait:action")):
        end = sigs[span[-1]].index
        if _passive(tokens, end):
            continue  # 姉に食べられた: something done to someone, not a request to do it
        if is_final(tokens, end, walking=True):
            found.append((rules[n], span))
            continue
        verb = _object_of_request(tokens, end)
        if verb is not None:  # the words of how belong to the object (照明を暗くして: not a sad walk)
            found.append((rules[n], span + [k for k, sig in enumerate(sigs) if end < sig.index <= verb]))
    return found


def _object_of_request(tokens: Sequence[Token], index: int) -> int | None:
    """Position of the line's final request verb when the word at ``index`` is its object
    (服を赤くして, 照明を暗くして: を, at most a few words of how, the verb), else ``None``."""
    from actorsh.nlu.acts import is_final

    if index + 1 >= len(tokens) or tokens[index + 1].surface != "を":
        return None
    for j in range(index + 2, min(len(tokens), index + 8)):
        token = tokens[j]
        if token.pos == "動詞":
            return j if is_final(tokens, j) else None
        if token.pos == "名詞" and not _made_into(tokens, j):
            return None  # 背景を夜の街にして: nouns only as what the object is made into (…に + the verb)
        if token.pos not in ("形容詞", "副詞", "形状詞", "助動詞", "助詞", "名詞"):
            return None
    return None


def _made_into(tokens: Sequence[Token], j: int) -> bool:
    """The noun at ``j`` is in a 〜(の〜)に before the verb (夜の街に, 赤色に): what the object becomes."""
    for k in range(j + 1, min(len(tokens), j + 4)):
        if tokens[k].surface == "に":
            return k + 1 < len(tokens) and tokens[k + 1].pos == "動詞"
        if not (tokens[k].pos == "名詞" or tokens[k].surface == "の"):
            return False
    return False


_NUMBER_UP = frozenset({"増し", "増", "アップ", "増える", "増やす", "上げる", "up"})
_NUMBER_DOWN = frozenset({"減", "減らす", "減る", "ダウン", "下げる", "カット", "引き", "down"})
_PLUS = frozenset({"+", "＋", "プラス"})
_MINUS = frozenset({"-", "−", "－", "マイナス", "ー"})


def _numeric_sizes(tokens: Sequence[Token], view: Sequence[Sig]) -> list[tuple[int, str, int, list[int], tuple[int, ...]]]:
    """Numbers that say which way a part goes (a designer's 歩幅+20%, 速度0.8倍, 歩幅を2割増しで): size
    markers ``(view position, "number", sign, view positions, token positions)`` for the part before
    them (the token positions reach past a decimal point, which may end the clause: 0.8倍).

    A sign before N% or a word of increase/decrease after it (増し, アップ, 減) decides; N% alone is
    more above 100 and less from 50 to 100 (歩幅80%で); N倍 is more above 1 and less below; N割 needs
    its word (2割増し). Anything else (20%, 3割 alone: "of" or "more"?) is no marker."""
    at = {sig.index: k for k, sig in enumerate(view)}
    found: list[tuple[int, str, int, list[int], tuple[int, ...]]] = []
    for k, sig in enumerate(view):
        first = sig.index
        if not plain_digits(tokens[first].surface) or (first >= 2 and tokens[first - 1].surface in (".", "．")
                                                        and plain_digits(tokens[first - 2].surface)):
            continue
        last, text = first, tokens[first].surface
        if last + 2 < len(tokens) and tokens[last + 1].surface in (".", "．") and plain_digits(tokens[last + 2].surface):
            text, last = text + "." + tokens[last + 2].surface, last + 2
        if last + 1 >= len(tokens):
            continue
        value, unit = float(text), tokens[last + 1].surface
        before = tokens[first - 1].surface if first >= 1 else ""
        prefix = 1 if before in _PLUS else -1 if before in _MINUS else 0
        end = last + 1
        word = tokens[end + 1] if end + 1 < len(tokens) else None
        lemma = (word.lemma or word.surface) if word is not None else ""
        worded = 1 if lemma in _NUMBER_UP else -1 if lemma in _NUMBER_DOWN else 0
        if worded:
            end += 1
        if unit in ("%", "％", "パーセント"):
            sign = prefix or worded or (1 if value > 100 else -1 if 50 <= value < 100 else 0)
        elif unit == "倍":
            sign = 1 if value > 1 else -1 if value < 1 else 0
        elif unit == "割":
            sign = prefix or worded
        else:
            continue
        span = [at[i] for i in range(first, end + 1) if i in at]
        if sign:
            found.append((k, "number", sign, span, tuple(range(first, end + 1))))
    return found


def find_gait(tokens: Sequence[Token], sigs: Sequence[Sig], clauses: Sequence[int], tables: Tables,
              used: set[int] | None = None, *, actions: bool = True) -> GaitRequest:
    """The gait request of an input (module docstring); ``used`` sig positions are skipped.

    ``actions=False``: the caller found the actions already (:func:`find_actions`).
    """
    blocked = set(used or ())
    degree_sigs = {i for rule, span in degree_matches(sigs, tables, blocked) if rule.role == "mod" for i in span}
    by_kind = _by_kind(tables)
    changes: dict[str, float] = {}
    kept: list[str] = []
    found_actions: list[GaitRule] = []
    action_at: list[int] = []
    covered: set[int] = set()
    number_tokens: set[int] = set()
    words: list[str] = []
    clause_of = [clauses[s.index] for s in sigs]
    for clause in dict.fromkeys(clause_of):
        members = [i for i, c in enumerate(clause_of) if c == clause and i not in blocked]
        if not members:
            continue
        view = [sigs[i] for i in members]
        local_degree = {k for k, i in enumerate(members) if i in degree_sigs}
        size_at = {span[0]: by_kind["size"][n].sign * _flip(view[span[-1]])
                   for n, span in find_rules(view, ruleset(tables, "gait:size"), local_degree)
                   if len(span) == 1}
        inside = lambda sig: sigs.index(sig) in degree_sigs or view.index(sig) in size_at  # noqa: E731
        taken: set[int] = set()
        found: list[tuple[str, int]] = []
        for number, span in find_rules(view, ruleset(tables, "gait:phrase"), taken,
                                       inside, negatable=True):  # しっかりした足取り: a degree word may start one
            rule = by_kind["phrase"][number]
            if _passive(tokens, view[span[-1]].index):
                continue  # 財布をすられた: something done to someone, not a way to walk
            between = [size_at[k] for k in range(span[0] + 1, span[-1]) if k in size_at and k not in span]
            sign = rule.sign * _flip(view[span[-1]]) * (between[0] if between else 1)  # 腕を小さく振る: less
            after = span[-1] + 1
            end = view[span[-1]].index
            named = end + 1 < len(tokens) and tokens[end + 1].surface == "の"  # 弾むのを控えめに
            if after < len(view) and after not in size_at and (view[after].token.lemma or "") in _MANNER_NOUNS:
                after, named = after + 1, True  # 跳ねる感じを抑えて: the phrase named by a light noun
            if after in size_at and (view[after].token.pos == "動詞" or named) and after not in taken:
                sign *= size_at[after]  # 跳ねるのを抑えて, 腕を振るのを減らして: a verb of change on the phrase
                taken.add(after)
            if _excess(view, span[-1]):  # 膝曲げすぎ, 跳ねすぎ: too much of it — the other way
                sign, excess_at = -sign, _excess(view, span[-1])
                taken.add(excess_at)
            found.append((str(rule.param), sign))
            taken.update(range(span[0], span[-1] + 1))
            words.append(_text(view, range(span[0], span[-1] + 1)))
        for number, span in find_rules(view, ruleset(tables, "gait:action") if actions else (), taken | local_degree):
            found_actions.append(by_kind["action"][number])
            action_at.append(view[span[-1]].index)
            taken.update(span)
        parts = find_rules(view, ruleset(tables, "gait:part"), taken | local_degree)
        for number, span in parts:
            taken.update(span)
        sizes = find_rules(view, ruleset(tables, "gait:size"), taken | local_degree, negatable=True)
        keeps = find_rules(view, ruleset(tables, "gait:keep"), taken | local_degree, negatable=True)
        numbers = {m[0]: m for m in _numeric_sizes(tokens, view) if not set(m[3]) & taken}
        markers = sorted([(span[0], "size", by_kind["size"][n].sign * _flip(view[span[-1]]), span) for n, span in sizes]
                         + [(span[0], "keep", 0, span) for _, span in keeps]
                         + [(k, kind, sign, span) for k, kind, sign, span, _ in numbers.values()])
        for p, (number, span) in enumerate(parts):
            rule = by_kind["part"][number]
            limit = parts[p + 1][1][0] if p + 1 < len(parts) else len(view)
            after = [m for m in markers if span[-1] < m[0] < limit]
            excess_at = _excess(view, after[0][3][-1] if after else span[-1])
            if not after and excess_at:  # 腕振りすぎ: the part itself is too much — less
                after = [(excess_at, "size", 1, [])]
            if not after:
                continue
            position, kind, sign, marker_span = after[0]
            if excess_at:  # 上下動が大きすぎ: less
                sign, marker_span = -sign, [*marker_span, excess_at]
            elif marker_span and kind == "size" and judged(tokens, view[marker_span[-1]].index):
                sign = -sign  # 「上下動が大きい。」「歩幅が小さいな」: the walk shown judged — the other way
            taken.update(marker_span)
            if kind == "number":
                number_tokens.update(numbers[position][4])  # 0.8倍: the whole number, never a degree
            if kind == "keep":
                kept.append(str(rule.param))
            else:
                found.append((str(rule.param), rule.sign * sign))
            words.append(_text(view, span) + _text(view, marker_span))
        if not found and not found_actions:
            continue
        scale = math.prod(rule.scale for rule, span in degree_matches(view, tables)
                          if rule.role == "mod" and any(k in local_degree for k in span)) or 1.0
        for param, sign in found:
            if param in kept:
                continue
            total = changes.get(param, 0.0) + sign * scale
            changes[param] = max(-MAX_STEPS, min(MAX_STEPS, round(total, 3)))
        covered.update(members[k] for k in taken | local_degree)
    changes = {k: v for k, v in changes.items() if v != 0.0}
    return GaitRequest(changes, tuple(found_actions), tuple(dict.fromkeys(kept)),
                       frozenset(sigs[i].index for i in covered) | number_tokens, tuple(words), tuple(action_at))
