"""Decide what one line asks for, from its control phrases (:class:`~actorsh.nlu.acts.Acts`) and its
feelings, gait and degree (:class:`~actorsh.nlu.reading.Reading`) — step 6 of
:mod:`actorsh.nlu.instruction` (``docs/nlu.md`` has the order and the tables).

Every function here builds its answer through ``done(intent, **fields)``, the parser's
constructor of :class:`~actorsh.nlu.instruction.Instruction` (it also records the trace).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from actorsh.nlu import questions
from actorsh.nlu.acts import Acts, undo_steps
from actorsh.nlu.mentions import Feeling
from actorsh.nlu.phrase_match import is_boundary
from actorsh.nlu.reading import Reading


def act_instruction(done: Any, acts: Acts) -> Any:
    if acts.intent == "feedback":
        return done("feedback", feedback=acts.feedback)
    if acts.intent == "command":
        return done("command", command=acts.command)
    if acts.intent == "undo":
        return done("undo", command="undo", undo_steps=acts.steps or 1)
    if acts.intent == "replay":
        return done("replay", command="replay")
    if acts.intent == "chitchat":
        return done("unknown", reply="chitchat", question=questions.chitchat_line())
    return done("accept", score=acts.score)


def _feeling_fields(feeling: Feeling, reading: Reading) -> dict[str, Any]:
    intensity = reading.degree.factor
    if feeling.factor > 1.0 and intensity < 1.0:
        pass  # 「はしゃぎすぎかも、ちょっと抑えて」: the excess is the complaint the direction answers
    elif feeling.factor != 1.0:
        intensity = round(min(1.5, max(0.5, intensity * feeling.factor)), 3)
    fields: dict[str, Any] = {"intensity": intensity, "excluded": feeling.excluded,
                              "adjust": tuple(reading.gait.changes.items())}
    if feeling.kind == "one":
        fields.update(word=feeling.word, basic=feeling.basic, match=feeling.match)
    elif feeling.kind in ("mixed", "ask"):
        text = questions.mixed(feeling.choices) if feeling.kind == "mixed" else \
            questions.closer_to(feeling.phrase, feeling.choices)
        fields.update(question=text, choices=feeling.choices, reply="word",
                      unknown_word=feeling.phrase if feeling.kind == "ask" else None)
    return fields


def decide(done: Any, acts: Acts, reading: Reading, tokens: Any, typo: Any) -> Any:
    if acts.intent is not None and set(reading.gait.action_positions) & acts.positions:
        acts = Acts()  # 「カメラをもっと寄せて」: the verb of another object's request, not a verdict
    feeling = reading.feeling
    fields = _feeling_fields(feeling, reading)
    named = feeling.kind == "one"
    if acts.intent in ("accept", "undo") and feeling.kind in ("one", "mixed", "ask") and _conceded_first(tokens, acts):
        return act_instruction(done, acts)  # 「迷うけど…うん、これにする」: the feeling is conceded, the act is the request
    describes = named and _describes_target(tokens, acts, feeling)
    if acts.intent == "undo" and describes and feeling.match != "situation":  # a situation's cue (ボツ) names no walk
        # 「さっきの悲しいやつに戻して」: the feeling names the walk to go back to — by its count when
        # one is given (一番最初のうきうきしたやつ), else the latest walk of that feeling
        return done("undo", command="undo", undo_steps=undo_steps(tokens), word=feeling.word,
                    basic=feeling.basic, match=feeling.match)
    if acts.intent in ("undo", "replay", "command") and (not named or describes) \
            or (acts.intent == "undo" and feeling.match == "situation"):
        return act_instruction(done, acts)  # 「うきうきしたやつをもう一回」: the feeling names the walk;
        # 「これはボツ、前のに戻して」: a situation's cue beside an undo is the verdict on the walk shown
    if acts.intent == "feedback" and not acts.weak and named and _topic_rejected(tokens, acts) \
            and _opposite(tokens, acts):  # 「嬉しいのとは逆の感じで」: a direction away from joy, not a verdict
        if feeling.basic in _OPPOSITE_BASIC:  # joy and sadness are each other's opposite
            return done("emotion", basic=_OPPOSITE_BASIC[feeling.basic], match="lemma",
                        excluded=(str(feeling.basic),), intensity=reading.degree.factor)
        others = tuple(b for b in ("joy", "sad", "angry", "fear") if b != feeling.basic)
        return done("emotion", negated=True, excluded=(str(feeling.basic),), intensity=reading.degree.factor,
                    choices=others, unknown_word=None,
                    question=questions.negated("".join(t.surface for t in tokens[: max(acts.positions) + 1]),
                                               str(feeling.basic), others))
    if acts.intent == "feedback" and named and feeling.kind == "one" and _lacking(tokens, acts):
        # 「寂しさが足りない」「違う、怒りが足りない」: the feeling named is what there is too little of —
        # more of it; a verdict beside it (違う, 合ってる) keeps its level
        fields["intensity"] = reading.degree.factor if reading.degree.factor > 1.0 else STILL_MORE
        if acts.short:
            return done("emotion", **fields)
        return done("feedback", feedback=acts.feedback, **fields)
    if acts.intent == "feedback" and not acts.weak and named and not feeling.excluded \
            and _topic_rejected(tokens, acts):
        # 「楽しそうなのは違う」: the feeling named is what is wrong, not the one wanted
        return done("feedback", feedback=acts.feedback, negated=True, excluded=(str(feeling.basic),),
                    intensity=reading.degree.factor)
    if acts.feedback == "refine" and acts.weak and named and feeling.kind == "one" and not reading.gait.changes \
            and _judged_feeling(tokens, acts, feeling):
        # 「嬉しい方向は合ってる、もっと弾ける感じに」: the feeling named is the walk judged right — go on from it
        return done("feedback", feedback="refine", **fields)
    if _right_and_directed(acts, reading, named, feeling, tokens) and not _degree_is_enough(tokens, reading, acts):
        # 「いい感じ、もう少し強く」「いいね！倍にして」: the direction is right — go on from this walk, by this much
        return done("feedback", feedback="refine", intensity=reading.degree.factor)
    if acts.intent == "feedback" and (not acts.weak or acts.conceded) and (not named or acts.conceded) \
            and reading.gait.changes and feeling.kind != "negation":
        # 「近い！あとは背筋伸ばして」: the verdict and the change asked — the change is the request
        # (「…でいいんだけど、もうちょっと歩幅を」: the concession's level, fine)
        return done("adjust", feedback="fine" if acts.weak else acts.feedback,
                    adjust=tuple(reading.gait.changes.items()),
                    intensity=reading.degree.factor)
    if acts.short and not named and not reading.gait.changes and feeling.kind == "none" \
            and (reading.degree.factor > 1.0 or _still_short(tokens, acts)):
        # 「まだ全然足りない、もっと」「まだ足りない」: not enough of what is shown — more of it
        return done("emotion", intensity=reading.degree.factor if reading.degree.factor > 1.0 else STILL_MORE)
    if acts.intent == "feedback" and not acts.weak:
        acts = _intensified(acts, reading, named)
        if feeling.kind in ("mixed", "ask", "negation") or not named:
            fields = {k: v for k, v in fields.items() if k in ("intensity", "excluded")}
            fields["negated"] = feeling.kind == "negation"
        return done("feedback", feedback=acts.feedback, **fields)
    if named and _object_feeling(tokens, reading):
        return _unknown(done, reading, tokens)  # 「怖い話して」「悲しい歌を歌って」: the feeling is the object's
    if named:
        return done("emotion", **fields)
    if feeling.kind in ("mixed", "ask"):
        return done("unknown", **fields)
    if feeling.kind == "negation" and len(feeling.excluded) == 1 and _toned_down(tokens):
        # 「そんなにはしゃがなくていい」: not "anything but joy" — the same feeling, less of it
        return done("emotion", basic=feeling.excluded[0], match="lemma",
                    intensity=round(max(0.5, TONE_DOWN * reading.degree.factor), 3))
    if feeling.kind == "negation":
        return done("emotion", negated=True, excluded=feeling.excluded, intensity=reading.degree.factor,
                    choices=feeling.choices, unknown_word=feeling.phrase,
                    question=questions.negated(feeling.phrase, feeling.excluded, feeling.choices)
                    if feeling.excluded else None)
    if reading.gait.actions and (not reading.gait.changes or _gesture_last(reading)):
        return _unknown(done, reading, tokens)  # 「ちょっと踊ってみてよ」: another action, whatever its degree
    if reading.gait.changes:
        posture = reading.postures[0] if reading.postures else None  # the feeling to show when no walk is
        return done("adjust", adjust=tuple(reading.gait.changes.items()), intensity=reading.degree.factor,
                    word=None if posture is None else posture.word,
                    basic=None if posture is None else posture.basics[0],
                    match=None if posture is None else posture.match)
    if _near(tokens, reading) and acts.intent in (None, "accept"):  # 「もうちょっとなんだけど」「もうちょいで完璧」
        return done("feedback", feedback="fine")
    if reading.degree.directed and not reading.unknown:  # 「もうちょい大げさに」: a degree, not 「もう少し」
        return done("emotion", intensity=reading.degree.factor)
    if (acts.intent == "accept" or (acts.feedback == "refine" and acts.weak)) and reading.degree.factor != 1.0 \
            and not reading.unknown \
            and _degree_is_enough(tokens, reading, acts):  # 「ほんのりでいいよ」: that much is the request
        return done("emotion", intensity=reading.degree.factor)
    if acts.intent == "accept" and acts.praised and _exclaimed(tokens, reading) \
            and min(acts.positions, default=0) > max(reading.degree.positions):
        return done("unknown", reply="chitchat", question=questions.thanks_line())  # 「すごいねこれ」: praise of the shell
    if acts.intent in ("accept", "chitchat") or (acts.intent == "feedback" and acts.weak):
        return act_instruction(done, acts)
    if acts.weak:
        return done("feedback", feedback="fine")
    if reading.degree.factor != 1.0 and not reading.unknown:
        if _exclaimed(tokens, reading):  # 「へー、すごいね」: praise, not 「もっと」
            return done("unknown", reply="chitchat", question=questions.chitchat_line())
        return done("emotion", intensity=reading.degree.factor)
    if feeling.kind == "none" and acts.intent is None and not reading.gait.actions:
        found = typo()  # たのいそうに: one kana off 楽しい
        if found is not None:
            return done("emotion", word=found[1], basic=found[2], match="typo", typo=found[0])
    return _unknown(done, reading, tokens)


STILL_MORE = 1.3
"""「まだ足りない」 with no degree word: more, like もっと."""


_LACKING = frozenset({"足りる", "物足りる"})
_LACKING_GAP = frozenset({"が", "は", "も", "まだ", "未だ", "全然", "ちょっと", "一寸", "少し", "全く", "ぜんぜん"})


def _lacking(tokens: Any, acts: Acts) -> bool:
    """A "not enough" verdict (足りない) has a content word as its subject: 「寂しさが足りない」 —
    only が/は/も and small degree words between (a bare 「足りない」 judges the walk, no feeling named)."""
    for p in acts.positions:
        if (tokens[p].lemma or "") not in _LACKING or p - 1 in acts.positions:
            continue
        k = p - 1
        while k >= 0 and ((tokens[k].lemma or tokens[k].surface) in _LACKING_GAP or tokens[k].surface in _LACKING_GAP):
            k -= 1
        if 0 <= k < p - 1 and tokens[k].pos not in ("助詞", "補助記号", "助動詞", "空白"):
            return True  # the subject (寂しさ, 怒り) stands right before its particle
    return False


_JUDGED_NOUNS = frozenset({"感じ", "方向", "方向性", "雰囲気", "路線", "線", "方", "ところ", "所", "辺", "の", "は", "が",
                           "って", "も", "な", "ん", "だ"})
"""What may stand between a feeling and the right-direction judgement on it (嬉しい|方向|は|合ってる)."""


def _judged_feeling(tokens: Any, acts: Acts, feeling: Feeling) -> bool:
    """The feeling named is the topic of the right-direction judgement: said right before it, with
    only 方向/感じ/路線 and a topic particle between (「悲しい感じはいい」「嬉しい方向は合ってる」), in
    the same clause — not a feeling asked for after it (「いいね、もっと悲しく」)."""
    if not acts.judged or not feeling.phrase:
        return False
    k = min(acts.judged) - 1
    while k >= 0 and ((tokens[k].lemma or "") in _JUDGED_NOUNS or tokens[k].surface in _JUDGED_NOUNS):
        k -= 1
    if k < 0 or is_boundary(tokens[k]):
        return False
    clause = k
    while clause > 0 and not is_boundary(tokens[clause - 1]):
        clause -= 1
    said = "".join(t.surface for t in tokens[clause : k + 1])
    return feeling.phrase in said or feeling.phrase[:1] in said  # 怒ってる for the lemma 怒る


def _still_short(tokens: Any, acts: Acts) -> bool:
    """まだ (未だ) stands before the "not enough" verdict: still too little, so more."""
    first, last = min(acts.positions), max(acts.positions)
    return any((t.lemma or t.surface) in ("未だ", "まだ") for t in tokens[max(0, first - 3) : last])


_HEDGES = frozenset({"まあ", "先ず", "まず", "じゃあ", "では", "やっぱり", "矢っ張り", "矢張り", "やっぱ", "取り敢えず", "とりあえず",
                     "もう", "一応", "結局", "仕方", "しょうがない"})


def _conceded_first(tokens: Any, acts: Acts) -> bool:
    """The line's act (accept, undo) opens the clause after a concessive (けど, が, のに) and only
    fillers, hedges, punctuation and the undo's own walk (前の, さっきのやつ) stand between: what
    comes before is conceded, not asked for (「寂しいけど、やっぱり前のに戻して」)."""
    first = min(acts.positions, default=-1)
    for k in range(first - 1, -1, -1):
        token = tokens[k]
        if token.pos == "助詞" and token.pos2 == "接続助詞" and token.surface in _CONCESSIVE:
            return k > 0
        lemma = token.lemma or token.surface
        if token.pos in ("補助記号", "感動詞", "空白") or lemma in _HEDGES \
                or (token.pos == "助詞" and token.pos2 != "接続助詞") \
                or (acts.intent == "undo" and (lemma in _TARGETS or lemma in _EARLIER or lemma in _POINTERS)):
            continue
        return False
    return False


_CONCESSIVE = frozenset({"けど", "けれど", "けれども", "だけど", "が", "のに", "ものの"})
_EARLIER = frozenset({"前", "さっき", "先程", "最初", "元", "初め", "始め", "一番"})
"""Words that name the earlier walk an undo goes back to (前のに戻して)."""


def _right_and_directed(acts: Acts, reading: Reading, named: bool, feeling: Feeling, tokens: Any) -> bool:
    """A right-direction verdict (a go-on phrase, いい感じ + もう少し, a judgement alone) beside a
    direction of degree (強く, 倍, 控えめに), no feeling named and no gait change: ``refine`` with
    that intensity — the walk judged right is where the search goes on from (DESIGN §3)."""
    right = acts.feedback == "refine" or (acts.intent == "accept" and acts.praised)
    if any(p + 1 < len(tokens) and tokens[p + 1].surface == "を" for p in acts.positions):
        return False  # 「その感じをもっと強く」: the walk's feel is what the degree acts on — a degree
    return right and not named and reading.degree.directed and not reading.gait.changes \
        and feeling.kind == "none"


TONE_DOWN = 0.7
"""「そこまで落ち込まなくていい」: the feeling at 0.7 (like 少し)."""
_EXTENT = frozenset({"そんな", "そんなに", "そこ", "あんな", "あんなに", "こんな", "こんなに", "其れ程", "それほど",
                     "そう", "然う", "余り", "あまり", "あんまり", "其処"})


def _toned_down(tokens: Any) -> bool:
    """An extent word (そんなに, そこまで, あまり) and 〜なくていい / 〜なくてもいい: less, not not."""
    surfaces = [t.surface for t in tokens]
    extent = any(((t.lemma or "") in _EXTENT or t.surface in _EXTENT) and not _looks_suffix(tokens, i)
                 for i, t in enumerate(tokens))
    if not extent:
        return False
    for i, surface in enumerate(surfaces[:-1]):
        if surface == "ない" and surfaces[i + 1] == "で" and tokens[i].pos == "助動詞":
            return True  # 「そんなに浮かれないで」: don't be so … = less
        western = surface == "ん" and (tokens[i].lemma or "") in ("ず", "ぬ") and surfaces[i + 1] == "で"
        if western and all(t.pos == "補助記号" or t.pos2 == "終助詞" for t in tokens[i + 2 :]):
            return True  # 「そんなに怖がらんで」: western 〜ないで, don't be so … = less
        if (surface == "なく" and surfaces[i + 1] == "て" or western) and i + 2 < len(tokens):
            # 「そこまで落ち込まなくていい」; western 「そんなに怒らんでええ」 (ん = ない, ええ = いい)
            rest = [t for t in tokens[i + 2 : i + 4] if t.surface != "も"]
            if rest and ((rest[0].lemma or "") in ("良い", "言う") or rest[0].surface in _GOOD_WESTERN):
                return True
    return False


_GOOD_WESTERN = frozenset({"ええ", "えぇ", "ええよ"})
"""ええ (= いい) in Kansai/western speech; UniDic reads it as the interjection ええ."""


def _looks_suffix(tokens: Any, i: int) -> bool:
    """The そう of 嬉しそう (after a stem), not the extent word of 「そう怒らないで」."""
    return tokens[i].surface == "そう" and i > 0 and tokens[i - 1].pos in ("形容詞", "動詞", "形状詞")


def _intensified(acts: Acts, reading: Reading, named: bool) -> Acts:
    """The degree of the verdict (:attr:`Reading.verdict`) moves a medium verdict: a strong word
    (「かなり違う」「だいぶ異なります」) makes it coarse; a small one beside a near verdict
    (「惜しい、ちょいズレ」) leaves the near one standing — alone, ちょいズレ is ちょっと違う (medium)."""
    if acts.feedback != "medium" or not reading.verdict.positions:
        return acts
    if reading.verdict.factor >= 1.3 and not acts.hopeful:  # 「方向は合ってなくもないけど、けっこうズレてる」: medium
        return replace(acts, feedback="coarse")
    if reading.verdict.factor < 1.0 and acts.near:
        return replace(acts, feedback="fine")
    return acts


_ENOUGH_GAP = frozenset({"で", "程度", "くらい", "ぐらい", "位", "の", "も", "が", "だけ", "、", ","})


def _degree_is_enough(tokens: Any, reading: Reading, acts: Acts) -> bool:
    """「ほんのりでいい」「ちょっぴり程度でいいよ」: the degree, then only で (程度, くらい) before the
    accepting いい — how much is wanted, not an accept of the walk shown."""
    judgement = acts.judged if acts.weak else acts.positions
    if not reading.degree.positions or not judgement:
        return False
    last, first = max(reading.degree.positions), min(judgement)
    between = tokens[last + 1 : first]
    return last < first and bool(between) and all(t.surface in _ENOUGH_GAP or (t.lemma or "") in _ENOUGH_GAP
                                                  for t in between)


_TARGETS = frozenset({"奴", "やつ", "バージョン", "歩き方", "パターン", "時", "版", "方"})


def _describes_target(tokens: Any, acts: Acts, feeling: Feeling) -> bool:
    """The feeling named describes the earlier walk an undo goes back to: it stands before the
    noun of that walk (やつ, バージョン, の) which comes right before the undo phrase."""
    if acts.intent != "undo" or not acts.positions or not feeling.phrase:
        return False
    start = min(acts.positions)
    inside = "".join(t.surface for t in tokens[start : max(acts.positions) + 1])
    if len(acts.positions) > 1 and feeling.phrase in inside:
        return True  # 「前の怒ってるやつがよかった」: inside the phrase that names the earlier walk
    for k in range(start - 1, 0, -1):
        token = tokens[k]
        pronoun = token.surface == "の" and (token.pos2 == "準体助詞" or tokens[k + 1].surface == "に")
        if (token.lemma or token.surface) in _TARGETS or pronoun \
                or (token.surface == "のに" and k == start - 1):  # 怒ってたのに戻して: の + に (UniDic: 格助詞 の)
            clause = k  # the feeling must be said in the walk's own clause: 「寂しいけど、前のに戻して」 is conceded
            while clause > 0 and not is_boundary(tokens[clause - 1]):
                clause -= 1
            before = "".join(t.surface for t in tokens[clause:k])
            return feeling.phrase in before or feeling.phrase[:1] in before  # 怒って for 怒る
        if token.pos == "代名詞" and (token.lemma or token.surface) in _POINTERS:
            # 「さっきの怒ってたほうがマシだった、あれに戻して」: あれ points back to the walk the line
            # described before it (unless that was conceded: 「寂しいけど、あれに戻して」)
            before = tokens[:k]
            if any(t.pos == "助詞" and t.pos2 == "接続助詞" and t.surface in _CONCESSIVE for t in before):
                return False
            said = "".join(t.surface for t in before)
            return feeling.phrase in said or feeling.phrase[:1] in said
        if token.pos not in ("助詞", "補助記号", "助動詞") and k not in acts.positions:
            return False
    return False


_POINTERS = frozenset({"彼れ", "あれ", "其れ", "それ", "あっち", "彼方", "そっち", "其方"})
"""Pronouns an undo may go back to (あれに戻して): the walk the line described before them."""
_NEAR_AFTER = frozenset({"だ", "です", "な", "なん", "で"})


def _near(tokens: Any, reading: Reading) -> bool:
    """The only degree words are もう少し/もうちょっと said as the predicate (「もうちょっとなんだけど」)
    or before what is nearly reached (「もうちょいで完璧」): a judgement that the walk is near, not
    "a little more" (which もう少し alone asks)."""
    positions = sorted(reading.degree.positions)
    if not positions or tokens[positions[0]].surface != "もう" or reading.degree.directed:
        return False
    after = tokens[positions[-1] + 1] if positions[-1] + 1 < len(tokens) else None
    return after is not None and (after.surface in _NEAR_AFTER or (after.lemma or "") in ("だ", "です"))


def _gesture_last(reading: Reading) -> bool:
    """The line's last request is an action the walk has no parameter for (手を振ってバイバイして):
    the gait phrases before it say how that gesture is done — out of scope, not an arm swing."""
    ends = [(end, rule) for end, rule in zip(reading.gait.action_positions, reading.gait.actions)]
    if not ends or not reading.gait.positions:
        return False
    end, rule = max(ends, key=lambda pair: pair[0])
    return rule.param is None and end > max(reading.gait.positions)


def _exclaimed(tokens: Any, reading: Reading) -> bool:
    """The only degree word is an adjective said as the line's predicate (すごいね, すごーい！):
    an exclamation about the walk, not a request for more."""
    positions = sorted(reading.degree.positions)
    if not positions or any(tokens[i].pos != "形容詞" or not (tokens[i].c_form or "").startswith("終止")
                            for i in positions):
        return False  # すごく alone (連用形) still asks for more
    return all(t.pos in ("補助記号", "感動詞", "代名詞") or (t.pos == "助詞" and t.pos2 == "終助詞")
               for t in tokens[positions[-1] + 1:])  # 「すごいねこれ」: the thing praised said after


_OPPOSITE_BASIC = {"joy": "sad", "sad": "joy"}
"""The opposite of a feeling, where there is one (anger and fear have none: 「怒ってるのと逆」 only rules anger out)."""
_OPPOSITES = frozenset({"逆", "真逆", "正反対", "正", "反対", "裏腹"})


def _object_feeling(tokens: Any, reading: Reading) -> bool:
    """Another action is the request and the feeling word describes what is acted on: an adjective
    before the action (怖い|話して) or before its object (悲しい|歌|を|歌って), not a manner (楽しく踊って)."""
    for end in reading.gait.action_positions:
        heads = [end]
        if end >= 2 and tokens[end - 1].surface == "を" and tokens[end - 2].pos == "名詞":
            heads.append(end - 2)
        for head in heads:
            before = tokens[head - 1] if head >= 1 else None
            if before is not None and before.pos == "形容詞" and (before.c_form or "").startswith(("連体形", "終止形")):
                return True
    return False


def _opposite(tokens: Any, acts: Acts) -> bool:
    """The feedback phrase is "the opposite" (逆, 正反対): said of a feeling named, it is a direction."""
    return all((tokens[i].lemma or tokens[i].surface) in _OPPOSITES for i in acts.positions)


def _topic_rejected(tokens: Any, acts: Acts) -> bool:
    """「Xのは違う」「Xって違う」: the feedback phrase follows a topic marker after the feeling."""
    for start in sorted(acts.positions):
        if start - 1 in acts.positions or start < 1 or tokens[start - 1].surface not in ("は", "って"):
            continue
        end = start
        while end + 1 in acts.positions:
            end += 1
        k = end + 1
        while k < len(tokens) and tokens[k].surface in ("ん", "の", "だ", "です", "んだ"):
            k += 1
        after = tokens[k].surface if k < len(tokens) else ""
        if after not in ("けど", "けれど", "けども", "が"):  # 「楽しそうなのはいいけど、…」 concedes, rejects nothing
            return True
    return False


def _unknown(done: Any, reading: Reading, tokens: Any) -> Any:
    actions = [a for a in reading.gait.actions]
    if actions:
        return done("unknown", reply="scope", question=questions.scope_line(actions[0].param))
    if reading.askable is not None:
        word = reading.askable
        return done("unknown", reply="word", question=questions.unknown_word(word), unknown_word=word,
                    choices=("joy", "sad", "angry", "fear"))
    if reading.request:
        return done("unknown", reply="scope", question=questions.scope_line())
    if reading.degree.factor != 1.0:
        return done("unknown", reply="degree", intensity=reading.degree.factor,
                    question=questions.degree_without_feeling())
    if reading.statement:
        return done("unknown", reply="chitchat", question=questions.chitchat_line())
    return done("unknown", reply="prompt", question=questions.general_prompt())


__all__ = ["act_instruction", "decide", "TONE_DOWN"]
