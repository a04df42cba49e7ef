"""What the shell tells people: answers to their questions (intent ``explain``) and the help text.

A word is answered from the lexicon: its basic emotion, its gloss and what its walk looks like
(the largest differences of its prototype from the default walk, in words); a word only ML-Ask
or the idioms table knows gets its basic emotion. The walk shown and the shell's abilities
(undo, adjust, quit …) have their own answers; :func:`help_text` is the full summary. No walk
is shown.
"""

from __future__ import annotations

from typing import Any, Callable

from actorsh.i18n import tr
from actorsh.nlu.basics import label
from actorsh.nlu.phrases import BASIC_NAMES

_LOOKS: dict[str, tuple[tuple[str, str], tuple[str, str]]] = {
    # parameter: ((more ja, more en), (less ja, less en))
    "speed": (("速く", "fast"), ("ゆっくり", "slowly")),
    "walk_ratio": (("大股で", "with long strides"), ("小股で", "with short steps")),
    "step_width": (("足を開いて", "feet apart"), ("足を寄せて", "feet close together")),
    "arm_swing": (("腕を大きく振って", "swinging the arms wide"), ("腕をあまり振らずに", "barely swinging the arms")),
    "forearm_swing": (("肘から先をよく振って", "swinging the forearms"), ("肘から先を振らずに", "stiff forearms")),
    "elbow_flexion": (("肘を曲げて", "elbows bent"), ("肘を伸ばして", "elbows straight")),
    "arm_out": (("腕を開いて", "arms held out"), ("脇を締めて", "arms close to the body")),
    "trunk_lean": (("前かがみで", "leaning forward"), ("胸を張って", "chest out")),
    "head_pitch": (("うつむいて", "head down"), ("顔を上げて", "head up")),
    "shoulder_raise": (("肩をすくめて", "shoulders hunched"), ("肩を落として", "shoulders dropped")),
    "knee_crouch": (("膝を曲げて低く", "knees bent, low"), ("膝を伸ばして", "knees straight")),
    "foot_lift": (("足を高く上げて", "lifting the feet high"), ("すり足で", "shuffling")),
    "vertical_bounce": (("弾むように", "bouncing"), ("上下に揺れずに", "without bounce")),
    "lateral_sway": (("左右に揺れて", "swaying"), ("揺れずに", "steady")),
    "pelvis_rotation": (("腰をよく回して", "hips rolling"), ("腰を回さずに", "stiff hips")),
    "energy": (("きびきびと", "briskly"), ("ゆったりと", "smoothly")),
    "heaviness": (("足取り重く", "with heavy steps"), ("足取り軽く", "with light steps")),
    "regularity": (("規則正しく", "evenly"), ("ためらいがちに", "hesitantly")),
    "glance": (("きょろきょろしながら", "looking around"), ("前だけを見て", "looking ahead")),
}

_SHELL: dict[str, tuple[str, str]] = {
    "undo": ("はい、戻せます。『戻して』で一つ前、『二つ前に戻して』『最初のに戻して』でもっと前の歩行へ戻ります。",
             "Yes: 『戻して』 goes back one walk, 『二つ前に戻して』 / 『最初のに戻して』 further."),
    "quit": ("『終わり』と入力するか Ctrl-D で終わります。",
             "Type 『終わり』 or press Ctrl-D to quit."),
    "adjust": ("はい、今の歩き方を変えられます。例：『もっとゆっくり』『大股で』『背筋を伸ばして』『腕をもっと振って』"
               "『肘を曲げて』『キョロキョロしながら』。",
               "Yes, the walk shown can be changed: 『もっとゆっくり』『大股で』『背筋を伸ばして』『腕をもっと振って』…"),
    "replay": ("『もう一回』で今の歩行をもう一度見せます。", "『もう一回』 shows the walk again."),
    "save": ("見せた歩行はすべて BVH ファイルとして自動で書き出しています（最新は latest.bvh）。",
             "Every walk shown is written as a BVH file automatically (the newest is latest.bvh)."),
    "scope": ("できるのは気持ちを込めた歩き方と、その調整（速さ・歩幅・姿勢・腕の振り…）だけです。踊る・座る・話すなどはできません。",
              "I only walk: with a feeling, and with adjustments (speed, stride, posture, arm swing …). "
              "No dancing, sitting or talking."),
    "help": ("気持ちを伝えると歩きます（『うきうき』『とぼとぼ』）。違えば『全然違う』『ちょっと違う』『惜しい』、"
             "良ければ『決定』。詳しくは『ヘルプ』。",
             "Tell a feeling and I walk (『うきうき』『とぼとぼ』); not it: 『全然違う』『ちょっと違う』『惜しい』; "
             "right: 『決定』. More: 『help』."),
}


def looks(prototype: dict[str, float], specs: dict[str, Any], count: int = 3) -> list[str]:
    """The ``count`` largest visible differences of a prototype from the default walk, in words."""
    ranked = sorted(((abs(value - specs[name].default) / (specs[name].high - specs[name].low), name, value)
                     for name, value in prototype.items() if name in _LOOKS and name in specs), reverse=True)
    words = []
    for share, name, value in ranked[:count]:
        if share < 0.05:
            break
        more, less = _LOOKS[name]
        words.append(tr(*(more if value > specs[name].default else less)))
    return words


def _word_answer(word: str, parse: Callable[[str], Any], lexicon: Any, asked: str | None) -> tuple[str, str | None, str | None]:
    from actorsh.motion.params import SPEC_BY_NAME

    ins = parse(word)
    if ins.basic is None:
        return tr(f"『{word}』はまだ知らない言葉です。使うと、どの気持ちに近いか尋ねて覚えます。",
                  f"I don't know “{word}” yet; use it and I'll ask which feeling it is."), None, None
    text = tr(f"『{word}』は{label(ins.basic)}の言葉です。", f"“{word}” is a word of {label(ins.basic)}.")
    if asked is not None:
        yes = asked == ins.basic
        text = tr(("はい、" if yes else "いいえ、") + text, ("Yes: " if yes else "No: ") + text)
    entry = None
    if ins.word is not None:
        try:
            entry = lexicon.word(ins.word)
        except (AttributeError, KeyError):
            entry = None
    if entry is not None:
        shown = looks(dict(entry.prototype), SPEC_BY_NAME)
        text += tr(f"（{entry.headword}: {entry.gloss}）", f" ({entry.headword}: {entry.gloss})")
        if shown:
            text += tr(f"歩き方は{'、'.join(shown)}歩きます。", f" The walk: {', '.join(shown)}.")
    return text, ins.word, ins.basic


def answer(query: Any, text: str, parse: Callable[[str], Any], lexicon: Any,
           walk_info: dict[str, Any] | None) -> tuple[str, str | None, str | None]:
    """(message, word, basic) answering ``query`` (:class:`actorsh.nlu.query.Query`) asked as ``text``.

    ``parse`` reads one word (the session's NLU with its lexicons); ``walk_info`` is the
    ``motion_info`` of the walk shown (``None`` before the first).
    """
    if query.topic == "walk":
        if walk_info is None:
            return tr("まだ歩行を見せていません。", "No walk has been shown yet."), None, None
        return tr(f"今の歩行は『{walk_info['word']}』（{label(walk_info['basic'])}）の歩き方です"
                  f"（{walk_info['id']}、18:{walk_info['cluster18']} / 72:{walk_info['cluster72']}）。",
                  f"The walk shown is “{walk_info['word']}” ({label(walk_info['basic'])}; {walk_info['id']}, "
                  f"18:{walk_info['cluster18']} / 72:{walk_info['cluster72']})."), walk_info["word"], walk_info["basic"]
    if query.topic == "shell":
        return tr(*_SHELL.get(query.about or "help", _SHELL["help"])), None, None
    asked = next((basic for name, basic in BASIC_NAMES.items() if name in text and name not in query.words), None)
    answers = [_word_answer(word, parse, lexicon, asked if len(query.words) == 1 else None) for word in query.words]
    message = " ".join(a[0] for a in answers)
    first = next((a for a in answers if a[2] is not None), (None, None, None))
    return message, first[1], first[2]


def help_text() -> str:
    """What the shell understands, for ``help`` / ``ヘルプ`` / ``?`` (with how to read a walk line)."""
    from actorsh.shell.render import walk_legend  # render imports rich; only help needs it

    return "\n".join((tr(
        "気持ちを日本語で伝えると、その気持ちで歩きます。\n"
        "  気持ち   うきうき / とぼとぼ / 嬉しそうに歩いて / もっと怒って\n"
        "           怒りより悲しみ寄りで / 控えめに / 大げさに\n"
        "  違うとき 全然違う（別の大きなグループ）/ ちょっと違う（近いグループ）\n"
        "           惜しい（隣の歩き方）/ いい感じ、もう少し（その方向で細かく）\n"
        "  歩き方   もっとゆっくり / 大股で / 背筋を伸ばして / 腕をもっと振って\n"
        "  決める   決定 / いいね / OK（続けて満足度 1〜5、例『決定 4』）\n"
        "  その他   戻して / 二つ前に戻して / もう一回 / ○○ってどんな感じ？\n"
        "           終わり（Ctrl-D）\n"
        "知らない言葉は 1 喜び / 2 悲しみ / 3 怒り / 4 恐怖 のどれか尋ねて覚えます。",
        "Tell a feeling in Japanese and the character walks with it.\n"
        "  feelings  うきうき / とぼとぼ / 嬉しそうに歩いて / もっと怒って\n"
        "            怒りより悲しみ寄りで / 控えめに / 大げさに\n"
        "  not it    全然違う (another big group) / ちょっと違う (a nearby group)\n"
        "            惜しい (the next walk) / いい感じ、もう少し (that way, finer)\n"
        "  the walk  もっとゆっくり / 大股で / 背筋を伸ばして / 腕をもっと振って\n"
        "  done      決定 / いいね / OK (then satisfaction 1-5, e.g. 『決定 4』)\n"
        "  other     戻して / 二つ前に戻して / もう一回 / ○○ってどんな感じ？\n"
        "            終わり (Ctrl-D)\n"
        "Unknown words: you are asked which of 1 joy / 2 sadness / 3 anger / 4 fear\n"
        "is closest, and the answer is learned.",
    ), walk_legend()))
