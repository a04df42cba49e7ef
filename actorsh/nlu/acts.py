"""What a line says about the walk shown: the phrases of ``phrases.tsv`` combined into one intent.

A line may hold several phrases (「いいね、さらに磨いて」「ほとんどそれ、あとちょっと」); they
combine like this (first rule that applies):

==========================================  ===================================================
phrases found                               intent
==========================================  ===================================================
undo (as the line's own request)            ``undo`` (with a count: 二つ前 → 2, 最初 → first)
replay                                      ``replay``
help / quit                                 ``command``
continue, or positive/fine + a "more"       ``feedback: refine`` (「いい感じ、もう少し」: right
(もっと, もう少し)                           direction, go finer — DESIGN §3)
feedback                                    ``feedback`` at the strongest level found
positive / accept                           ``accept`` (with a 1–5 score when one is given)
chit-chat                                   ``chitchat`` (one polite line)
a weak phrase alone (もう少し)               ``feedback: fine`` — only when no feeling is named
==========================================  ===================================================

An undo verb counts only as the line's own request: 戻して, 戻そう, 戻していただけますか —
not 「ロッカールームに戻るところ」, where a noun follows it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from actorsh.nlu.normalize import plain_digits
from actorsh.nlu.phrase_match import SCORE_WORDS, PhraseMatch, Sig, is_derived, is_function, is_negation
from actorsh.nlu.phrases import FEEDBACK_RANK
from actorsh.nlu.tokenize import Token

_KANJI_NUMBERS = {"一": 1, "二": 2, "三": 3, "四": 4, "五": 5, "六": 6, "七": 7, "八": 8, "九": 9, "十": 10}
_COUNTERS = frozenset({"つ", "個", "回", "手", "歩", "段", "段階", "ステップ", "分", "コ", "度", "番"})
_FIRST = frozenset({"最初", "初め", "一番最初", "始め", "スタート", "振り出し", "出発点", "原点", "初回", "一発目",
                    "一番目", "初期", "元々", "もともと"})
"""Words for the first walk of the session (最初に戻して, スタート地点に戻して, 振り出しに戻す)."""
_REQUEST_TAIL = frozenset({"下さる", "頂く", "くれる", "呉れる", "貰える", "貰う", "欲しい", "見る", "為る", "頼む", "願う", "御", "置く",
                           "良い", "宜しい", "出来る", "頂ける", "思う", "気"})
"""What may follow the line's own request: requests, hedges (いいと思う), endings."""
_MORE = frozenset({"もっと", "更に", "さらに", "少し", "一寸", "ちょい", "一声"})
"""A go-on part (もう少し, もうちょい); もう alone is not one (もういい: enough)."""
_SHORT = frozenset({"足りる", "物足りない", "物足りる", "薄い", "弱い", "浅い", "甘い", "控えめ"})
"""Not enough of it (足りない, 物足りない, まだ薄い): beside a right-direction judgement, a go-on part."""
_PREDICATES = frozenset({"undo", "accept", "positive", "chitchat"})
"""Acts that count only as the line's own predicate (is_final)."""
_CONCESSIVE = frozenset({"けど", "けれど", "けれども", "が", "のに", "ものの", "だけど"})


@dataclass(frozen=True)
class Acts:
    """The control part of an input.

    Attributes
    ----------
    intent
        ``feedback`` ``accept`` ``undo`` ``replay`` ``command`` ``chitchat`` or ``None``.
    feedback
        ``coarse`` ``medium`` ``fine`` ``refine`` (for ``feedback``).
    command
        ``help`` or ``quit`` (for ``command``).
    weak
        Only a weak phrase was found (もう少し alone; いいね + もっと): feedback only when no
        feeling is named, else the words are a degree.
    positions
        Token positions the phrases cover.
    steps
        Undo: how many walks back (``1`` …) or ``"first"``; ``None`` otherwise.
    score
        Accept: the 1–5 satisfaction given on the line (「4点」「評価は2で」), else ``None``.
    """

    intent: str | None = None
    feedback: str | None = None
    command: str | None = None
    weak: bool = False
    positions: frozenset[int] = frozenset()
    steps: int | str | None = None
    score: int | None = None
    conceded: bool = False
    """The verdict is a concession (「このままでいいんだけど」): what follows is the request."""
    short: bool = False
    """Every verdict says "not enough" (足りない, 薄い) and nothing judges the direction right: with
    a more-word or まだ it asks for more of the feeling shown (「まだ全然足りない、もっと」)."""
    near: bool = False
    """A near verdict (惜しい, 近い) is among the verdicts, whatever level won."""
    hopeful: bool = False
    """A right-direction judgement stands beside the verdict (方向は合ってるけど、ずれてる)."""
    judged: frozenset[int] = frozenset()
    """Positions of the judgement (いい, 合ってる, その調子): never a feeling, even when the line
    is weak (「方向は合ってる、もう少し」: 合う is not ML-Ask's joy)."""
    praised: bool = False
    """An ``accept`` from a judgement of the walk only (いいね, 悪くない), no accept phrase (決定, 採用):
    beside a direction (「いいね！倍にして」) it is a right-direction verdict, not a decision."""


def _number(token: Token) -> int | None:
    text = token.surface
    if plain_digits(text):
        return int(text)
    return _KANJI_NUMBERS.get(token.lemma or "") or _KANJI_NUMBERS.get(text)


def undo_steps(tokens: Sequence[Token]) -> int | str | None:
    """二つ前 / 3個前 / ５回分 → the count; 最初 → ``"first"``; ``None`` when none is given."""
    befores = [i for i, t in enumerate(tokens) if (t.lemma or t.surface) == "前"]
    if len(befores) >= 2 and all(tokens[a + 1].surface == "の" and b == a + 2 for a, b in zip(befores, befores[1:])):
        return len(befores)  # 前の前 = two back
    for i, token in enumerate(tokens):
        if (token.lemma or token.surface) in _FIRST:
            return "first"
        if token.pos2 == "数詞" or plain_digits(token.surface):
            value = _number(token)
            following = tokens[i + 1] if i + 1 < len(tokens) else None
            if value is not None and following is not None and (following.surface in _COUNTERS
                                                                 or following.lemma in _COUNTERS
                                                                 or (following.lemma or "") == "前"):
                return value
    return None


def satisfaction_score(tokens: Sequence[Token]) -> int | None:
    """A 1–5 score on an accepting line: 「4点」, 「評価は2で」, 「満足度5」, 「星4」 (★★★★☆),
    「五点満点で四点」, 「5段階で3」, 「10段階中7」.

    Points above 5 are read on a ten-point scale up to 10 (8点 → 4) and a hundred-point
    scale above (100点 → 5, 60点 → 3), unless the line names its scale (N点満点, N段階).
    """
    return score_span(tokens)[0]


def score_span(tokens: Sequence[Token]) -> tuple[int | None, frozenset[int]]:
    """:func:`satisfaction_score` and the token positions that give it (never a feeling: 満点)."""
    scale = _named_scale(tokens)
    if scale is not None:
        size, used = scale
        for i in range(max(used) + 1, len(tokens)):
            value = _number(tokens[i])
            if value is not None and (tokens[i].pos2 == "数詞" or plain_digits(tokens[i].surface)):
                if 0 < value <= size:
                    after = {i + 1} if i + 1 < len(tokens) and tokens[i + 1].surface == "点" else set()
                    return max(1, min(5, round(value * 5 / size + 1e-9))), frozenset(used | {i} | after)
                break
    words_seen = False
    for i, token in enumerate(tokens):
        if (token.lemma or token.surface) in SCORE_WORDS:
            words_seen = True
        if (token.lemma or token.surface) in _FULL_MARKS:
            return 5, frozenset({i})
        if not plain_digits(token.surface):
            continue
        value = int(token.surface)
        following = tokens[i + 1] if i + 1 < len(tokens) else None
        if 1 <= value <= 5 and _alone(tokens, i):
            return value, frozenset({i})  # 「まあこれでいいや、3で」: a bare number closing its clause
        if following is not None and following.surface == "点":
            if 1 <= value <= 5:
                return value, frozenset({i, i + 1})
            if 5 < value <= 10:
                return max(1, min(5, round(value / 2 + 1e-9))), frozenset({i, i + 1})
            if 10 < value <= 100:
                return max(1, min(5, round(value / 20 + 1e-9))), frozenset({i, i + 1})
        elif words_seen and 1 <= value <= 5:
            return value, frozenset({i})
    return None, frozenset()


def _named_scale(tokens: Sequence[Token]) -> tuple[int, set[int]] | None:
    """「五点満点で」「5段階で」「10段階中」: the size of the scale the score is given on, and its positions."""
    for i, token in enumerate(tokens[:-1]):
        value = _number(token)
        if value is None or value < 2 or not (token.pos2 == "数詞" or plain_digits(token.surface)):
            continue
        rest = tokens[i + 1 : i + 3]
        if rest and rest[0].surface == "段階":
            return value, {i, i + 1}
        if rest and rest[0].surface == "満点":
            return value, {i, i + 1}
        if len(rest) == 2 and rest[0].surface == "点" and rest[1].surface == "満点":
            return value, {i, i + 1, i + 2}
    return None


_FULL_MARKS = frozenset({"満点", "百点", "パーフェクト"})
_SCORE_TAIL = frozenset({"で", "かな", "か", "な", "ね", "よ", "!", "！", "。", "点", "くらい", "ぐらい", "位"})


def _alone(tokens: Sequence[Token], index: int) -> bool:
    """The number at ``index`` stands alone in its clause: 「、3で」「3かな」 (not 3個前, 3回)."""
    if index == 0:
        return False  # 「3」 alone answers a question (the shell's), it is not a score
    before = tokens[index - 1].surface
    rest = [t for t in tokens[index + 1:]]
    end = next((k for k, t in enumerate(rest) if t.surface in "、,"), len(rest))
    return before in "、, " and all(t.surface in _SCORE_TAIL or (t.lemma or "") == "だ" for t in rest[:end])


def is_final(tokens: Sequence[Token], index: int, *, walking: bool = False) -> bool:
    """Whether the word at ``index`` is its clause's request: only function words, request
    verbs (下さる, 頂く …) and sentence endings follow it before the clause ends.

    ``walking``: 歩く may follow too (後ろ向きに歩いて), but not after a simile
    (踊るように歩いて is a manner of walking, not a request to dance).
    """
    for position, token in enumerate(tokens[index + 1:], start=index + 1):
        if walking and token.lemma == "歩く" and not any(
                (t.lemma or "") in ("様", "みたい", "ながら") for t in tokens[index + 1 : position]):
            continue
        if token.surface in "、。,.!?！？…" or (token.pos == "助詞" and token.pos2 == "接続助詞"
                                               and token.surface not in ("て", "で")):
            return True
        if (token.lemma or "") in ("様", "みたい") and token.pos2 == "助動詞語幹" or token.surface == "みたい":
            return False  # 踊るように, 胸が躍るみたいに: a manner, not a request
        if is_function(token) or token.pos in ("感動詞",) or is_negation(token):
            continue  # 悪くないね: the negation is part of the word
        if (token.lemma or token.surface) in _REQUEST_TAIL or token.lemma == tokens[index].lemma:
            continue  # a request verb, or the word said twice (合ってる合ってる)
        return False
    return True


def read_acts(tokens: Sequence[Token], sigs: Sequence[Sig], matches: Sequence[PhraseMatch],
              question: bool) -> Acts:
    """Combine the phrase matches of one input (module docstring)."""
    found: dict[str, list[PhraseMatch]] = {}
    praise: list[PhraseMatch] = []  # accept/positive phrases inside the line (文句なしの…): no feeling words
    for match in matches:
        if match.rule.ask and not question:
            continue
        if is_derived(tokens, match.indices[-1], seems=False):
            continue  # 満足げに, 最高そう: another word than the phrase's
        if _in_compound(tokens, match.indices):
            continue  # 逆情 (a slip for 逆上): UniDic split a compound it lacks, 逆 is no verdict
        act = match.rule.act
        if not match.rule.whole and act in _PREDICATES and not is_final(tokens, match.indices[-1]) \
                and (act != "undo" or _verb_undo(tokens, match)):
            if act in ("accept", "positive") and match.indices[-1] + 1 < len(tokens) \
                    and tokens[match.indices[-1] + 1].surface == "の":
                praise.append(match)  # 「文句なしの出来」: praise said of a noun
            continue  # 「OKもらった帰り」「ロッカールームに戻るところ」: part of a scene, not a request
        if act == "undo" and _compared_to(tokens, match.indices[0]):
            continue  # 「前よりいい」「さっきより近い」: this walk judged against the earlier one
        if act in ("positive", "accept") and _enough(tokens, match.indices[0]):
            continue  # 「怖がるのはもういい」: enough of it — a negation (units), not praise
        if act == "positive" and _permitted(tokens, match.indices[0]):
            continue  # 「もっとはしゃいでいいよ」: 〜ていい lets the actor do it — no judgement of the walk
        if act == "positive" and _conceded(tokens, match.indices[-1]):
            act = "concede"  # 「雰囲気は合ってるけど」: right direction, not there yet
        found.setdefault(act, []).append(match)
    strong_feedback = [m for m in found.get("feedback", []) if not m.rule.weak]
    weak = [m for m in found.get("feedback", []) if m.rule.weak]
    positions = frozenset(i for group in found.values() for m in group for i in m.indices if not m.rule.weak)
    if "accept" in found:  # 「文句なしの5つ星、確定」: the praise before the accept is no negated anger
        positions |= frozenset(i for m in praise for i in m.indices)
    if "undo" in found:
        return Acts("undo", positions=positions, steps=undo_steps(tokens) or 1)
    if "replay" in found:
        return Acts("replay", positions=positions)
    for command in ("quit", "help"):
        if command in found:
            return Acts("command", command=command, positions=positions)
    more = weak or any(s.keys & _MORE for s in sigs if s.index not in positions) or any(
        s.keys & _SHORT for m in strong_feedback for s in sigs if s.index in m.indices)
    # 「合ってる、でも足りない」: right, and not enough of it — go on (with a judgement only)
    # ほとんどそれ、あとちょっと is fine; いいね / いい線 / 方向は合ってる + もう少し is refine
    # 「方向は合ってるけど足りない」「ええ感じやけど、もうちょい」: a conceded judgement is still right-direction
    hopeful = "positive" in found or "concede" in found or any(m.rule.hopeful for m in strong_feedback)
    taken = found.get("accept", []) + found.get("positive", [])
    if taken and strong_feedback and not more and "continue" not in found \
            and all(_conceded(tokens, m.indices[-1]) for m in strong_feedback) \
            and max(m.indices[0] for m in taken) > max(m.indices[-1] for m in strong_feedback):
        # 「ちょっと違うけど、もういいや、これで」: the verdict conceded, the walk taken all the same
        score, scored = score_span(tokens)
        return Acts("accept", positions=positions | scored, score=score)
    if "accept" in found and not more and not strong_feedback and all(m.rule.hopeful for m in found.get("continue", [])):
        # 「この感じ好き、採用」: decided — unless a go-on verb follows (方向性OK、あとは詰めたい)
        score, scored = score_span(tokens)
        return Acts("accept", positions=positions | scored, score=score)
    if "continue" in found and more and all(m.rule.hopeful for m in found["continue"]) and not strong_feedback:
        # 「その調子でもっと」 goes on; with a feeling named it is a degree (その方向でもっとはしゃいで)
        return Acts("feedback", "refine", weak=True, positions=positions | _more_positions(sigs),
                    judged=positions - _more_positions(sigs))
    if "continue" in found:
        return Acts("feedback", "refine", positions=positions | _more_positions(sigs))
    verdicts = [m for m in strong_feedback if not m.rule.hopeful and m.rule.value != "fine"
                and not any(s.keys & _SHORT for s in sigs if s.index in m.indices)]  # off, not near
    if hopeful and more and not verdicts:
        # 「いいぞ、もっと」; with a feeling named it is a degree (いいね、もっと悲しく); a conceded
        # judgement followed by a verdict (「…のはいいけど、ちょっと違う。もっと…」) is that verdict
        return Acts("feedback", "refine", weak=True, positions=positions | _more_positions(sigs),
                    judged=positions - _more_positions(sigs),
                    conceded="concede" in found and "positive" not in found)
    if strong_feedback:
        level = max((m.rule.value for m in strong_feedback), key=FEEDBACK_RANK.__getitem__)
        if any(_not_quite(tokens, m.indices[-1]) for m in strong_feedback):
            level = _WEAKER.get(level, level)  # 「全然違うってわけじゃない」: not that far off
        near = any(m.rule.value == "fine" for m in strong_feedback)
        if near and level == "medium" and all(_slightly(sigs, m) for m in strong_feedback if m.rule.value == "medium"):
            level = "fine"  # 「惜しいね、ちょっとずれてる」: a little off says how near, not another level
        return Acts("feedback", level, positions=positions, near=near, hopeful=hopeful,
                    short=not hopeful and all(any(s.keys & _SHORT for s in sigs if s.index in m.indices)
                                              for m in strong_feedback))
    if "concede" in found:
        return Acts("feedback", "fine", positions=positions, conceded=True)
    if "positive" in found or "accept" in found:
        score, scored = score_span(tokens)
        return Acts("accept", positions=positions | scored, score=score, praised="accept" not in found)
    if "chitchat" in found:
        return Acts("chitchat", positions=positions)
    score = satisfaction_score(tokens)
    if score is not None and all(plain_digits(s.token.surface) or s.token.surface in ("点", "満点", "段階", "度")
                                 or (s.token.lemma or "") in SCORE_WORDS for s in sigs):
        return Acts("accept", positions=frozenset(s.index for s in sigs), score=score)  # 「100点！」 alone
    if weak:
        return Acts(None, "fine", weak=True, positions=positions)
    return Acts(positions=positions)


_WEAKER = {"coarse": "medium", "medium": "fine"}
_SLIGHTLY = frozenset({"少し", "一寸", "ちょい", "ちょっと", "若干", "やや", "稍", "微妙"})


def _slightly(sigs: Sequence[Sig], match: PhraseMatch) -> bool:
    """The verdict says it is only a little off (ちょっと違う, 少しずれてる): a small degree word is part of it."""
    return any(s.keys & _SLIGHTLY for s in sigs if s.index in match.indices)


def _not_quite(tokens: Sequence[Token], index: int) -> bool:
    """〜ってわけじゃない / 〜というわけではない / 〜とまでは言わない after the word at ``index``:
    the judgement is denied in part (one level weaker), not in full."""
    rest = [t for t in tokens[index + 1 : index + 8] if t.pos not in ("補助記号",)]
    lemmas = [(t.lemma or t.surface) for t in rest]
    if "訳" in lemmas:
        after = lemmas[lemmas.index("訳") + 1:]
        return any(is_negation(t) for t in rest[lemmas.index("訳") + 1:]) and "が" not in after[:1]
    return bool({"迄", "まで"} & set(lemmas[:3])) and "言う" in lemmas and any(is_negation(t) for t in rest)


def _in_compound(tokens: Sequence[Token], indices: Sequence[int]) -> bool:
    """A one-kanji noun phrase glued to a one-kanji noun after it (逆|情): UniDic split a two-kanji
    compound it does not know — not the phrase's own word (違和|感 is a word and its suffix)."""
    if len(indices) != 1 or indices[0] + 1 >= len(tokens):
        return False
    word, after = tokens[indices[0]], tokens[indices[0] + 1]
    return all(t.pos == "名詞" and len(t.surface) == 1 and "一" <= t.surface <= "鿿" for t in (word, after)) \
        and after.surface not in ("感", "気", "風", "系", "的")


def _permitted(tokens: Sequence[Token], index: int) -> bool:
    """The word at ``index`` (いい, ええ) follows a verb's て/で (〜ていい, 〜てもいい): permission."""
    before = [t for t in tokens[max(0, index - 2) : index] if t.surface != "も"]
    return bool(before) and before[-1].surface in ("て", "で") and before[-1].pos2 == "接続助詞" \
        and tokens[index].surface in ("いい", "ええ", "よい", "良い", "ええよ")


def _compared_to(tokens: Sequence[Token], index: int) -> bool:
    """より (or よりは, よりも) follows the word at ``index``."""
    return index + 1 < len(tokens) and tokens[index + 1].surface == "より"


def _enough(tokens: Sequence[Token], index: int) -> bool:
    """〜はもういい / 〜はもう結構: the word at ``index`` follows は + もう."""
    return index >= 2 and tokens[index - 1].surface == "もう" and tokens[index - 2].surface == "は"


def _conceded(tokens: Sequence[Token], index: int) -> bool:
    """A concessive conjunction (けど, けれど, が, のに, ものの) follows the word at ``index``."""
    for token in tokens[index + 1:]:
        if token.pos == "助詞" and token.pos2 == "接続助詞":
            return token.surface in _CONCESSIVE
        if not is_function(token):
            return False
    return False


def _verb_undo(tokens: Sequence[Token], match: PhraseMatch) -> bool:
    return tokens[match.indices[-1]].pos == "動詞"


def _more_positions(sigs: Sequence[Sig]) -> frozenset[int]:
    return frozenset(s.index for s in sigs if s.keys & _MORE)
