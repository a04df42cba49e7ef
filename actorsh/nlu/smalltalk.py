"""Lines that tell the person's own life or reaction rather than ask for a walk (small talk).

A feeling word in such a line is what someone felt, not how the actor should walk:
「昨日さ、宝くじ当たって嬉しかったんだよね」「彼女に振られてさ、悲しいわ」「うちの子が大喜び
してます笑」「怖っ、この子リアルすぎ笑」. None of these asks for a walk or a manner (歩く, 感じ,
みたい, 気分 …) or ends in a request (〜て, 〜に, 〜で); each is answered as small talk, never walked.
"""

from __future__ import annotations

from typing import Sequence

from actorsh.nlu.tokenize import Token

_DAYS = frozenset({"昨日", "今日", "今朝", "昨夜", "昨晩", "一昨日", "先週", "先日", "先月", "今週", "さっき", "この間"})
_MANNER = frozenset({"歩く", "感じ", "様", "みたい", "風", "様子", "雰囲気", "気分", "気持ち", "つもり", "演じる",
                     "歩き方", "ように", "っぽい", "ぽい"})
_STORY_VERBS = frozenset({"有る", "居る", "れる", "られる", "仕舞う", "ちゃう"})
"""What a told 〜てさ follows: something happened (あってさ), was done to the person (振られてさ)."""
_PEOPLE = frozenset({"子", "子供", "息子", "娘", "友達", "友人", "彼", "彼女", "彼氏", "母", "父", "妻", "夫", "旦那",
                     "嫁", "自分", "私", "俺", "僕", "母親", "父親", "家族", "孫"})
"""Someone other than the actor whose feeling a line may tell (うちの子が…, …自分が)."""
_REQUEST_TAIL = frozenset({"て", "で", "に", "ように", "く"})


def _content(tokens: Sequence[Token]) -> list[Token]:
    """The tokens but punctuation and final particles, the copula and の/ん trailing at the end."""
    content = [t for t in tokens if t.pos not in ("補助記号", "空白") and not (t.pos == "助詞" and t.pos2 == "終助詞")]
    while content and (content[-1].surface in ("ん", "の", "だ", "です") or (content[-1].lemma or "") == "だ"):
        content.pop()
    return content


def _dated_past(tokens: Sequence[Token], content: list[Token]) -> bool:
    """A day named and the line ends in the past (…たんだよね) or trails off after 〜があって."""
    if not {t.lemma or t.surface for t in tokens} & _DAYS or not content:
        return False
    last = content[-1]
    if (last.lemma or "") == "た" and last.pos == "助動詞":
        return True
    return last.surface in ("て", "で") and len(content) >= 2 and (content[-2].lemma or "") in ("有る", "居る")


def _story_te_sa(tokens: Sequence[Token]) -> bool:
    """「振られてさ」「ことあってさー」: a て-clause told with さ after what happened to the person."""
    for i in range(1, len(tokens) - 1):
        if tokens[i].surface in ("て", "で") and tokens[i].pos == "助詞" and tokens[i + 1].surface in ("さ", "さあ") \
                and (tokens[i - 1].lemma or "") in _STORY_VERBS:
            return True
    return False


def _someone_feels(tokens: Sequence[Token], content: list[Token]) -> bool:
    """A person other than the actor is the subject (うちの子が大喜びしてます, …遊んでる自分が), and
    the line ends in a statement or with that subject itself (said after, as people do)."""
    subject = [i for i in range(len(tokens) - 1) if (tokens[i].lemma or tokens[i].surface) in _PEOPLE
               and tokens[i].pos in ("名詞", "代名詞") and tokens[i + 1].surface in ("が", "は")
               and not (i > 0 and (tokens[i - 1].lemma or "") == "此の")]  # この子 is the actor
    if not subject or not content:
        return False
    last = content[-1]
    return last.surface in ("が", "は") or (last.pos in ("助動詞", "動詞", "形容詞") and last.surface not in _REQUEST_TAIL)


def _laughed_reaction(content: list[Token], laughed: bool) -> bool:
    """A line ending in a laugh mark (笑, ｗ) that asks nothing (怖っ、この子リアルすぎ笑): a reaction."""
    return laughed and bool(content) and content[-1].surface not in _REQUEST_TAIL \
        and not (content[-1].c_form or "").startswith(("連用", "命令"))


def told_by_person(tokens: Sequence[Token], laughed: bool = False) -> bool:
    """The line tells the person's own life or reaction (module docstring): small talk.

    Parameters
    ----------
    tokens
        The line's tokens (the laugh mark 笑 already dropped by normalising).
    laughed
        The line as typed ended in a laugh mark.
    """
    if {t.lemma or t.surface for t in tokens} & _MANNER:
        return False
    content = _content(tokens)
    return _dated_past(tokens, content) or _story_te_sa(tokens) or _someone_feels(tokens, content) \
        or _laughed_reaction(content, laughed)


def about_the_actor(tokens: Sequence[Token]) -> bool:
    """「この子かわいいね」「この子おもしろいな」: a remark about the character (この子, この人) — an
    adjective or a noun said as the predicate, with a final particle — not a direction."""
    if not any((t.lemma or "") == "此の" and i + 1 < len(tokens) and (tokens[i + 1].lemma or "") in ("子", "人", "キャラ")
               for i, t in enumerate(tokens)) or {t.lemma or t.surface for t in tokens} & _MANNER:
        return False
    words = [t for t in tokens if t.pos not in ("補助記号", "空白")]
    if len(words) < 2 or not (words[-1].pos == "助詞" and words[-1].pos2 == "終助詞"):
        return False
    last = words[-2]
    return (last.pos == "形容詞" and (last.c_form or "").startswith("終止")) or last.pos in ("名詞", "形状詞")


__all__ = ["told_by_person", "about_the_actor"]
