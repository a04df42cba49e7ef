"""What the shell asks and answers when a line is unclear — in words a person can answer.

Rules (issue 15): a question quotes the dictionary form of a word or the whole phrase typed,
never a stem, a particle or a symbol; two choices are offered with どちら, more with どれ; the
choices are always numbered 1 喜び · 2 悲しみ · 3 怒り · 4 恐怖 and listed in that order.
"""

from __future__ import annotations

from actorsh.i18n import tr
from actorsh.nlu.basics import BASICS, label

_NOUNS: dict[str, tuple[str, str]] = {
    "joy": ("嬉しさ", "joy"), "sad": ("悲しさ", "sadness"), "angry": ("怒り", "anger"), "fear": ("怖さ", "fear"),
}


def ordered(basics: tuple[str, ...] | list[str] | set[str] | frozenset[str]) -> tuple[str, ...]:
    """``basics`` in answer-number order (1 joy … 4 fear), without repeats."""
    return tuple(b for b in BASICS if b in basics)


def _names(basics: tuple[str, ...]) -> str:
    names = [label(b) for b in basics]
    if len(names) == 2:
        return tr(f"{names[0]}と{names[1]}", f"{names[0]} or {names[1]}")
    return tr("・".join(names), ", ".join(names))


def numbered(basics: tuple[str, ...]) -> str:
    """``1 喜び / 4 恐怖`` — the answer numbers of ``basics``, in order."""
    return " / ".join(f"{BASICS.index(b) + 1} {label(b)}" for b in ordered(basics))


def _which(basics: tuple[str, ...]) -> str:
    return tr("どちら", "which") if len(basics) == 2 else tr("どれ", "which")


def unknown_word(word: str) -> str:
    """『てくてく』という言葉はまだ知りません。… のどれに近いですか？ (all four offered)."""
    return tr(
        f"『{word}』という言葉はまだ知りません。{_names(BASICS)}のどれに近いですか？（{numbered(BASICS)}）",
        f"I don't know “{word}” yet. Which is it closest to: {_names(BASICS)}? ({numbered(BASICS)})",
    )


def closer_to(word: str, choices: tuple[str, ...]) -> str:
    """『ソワソワ』は喜びと恐怖のどちらに近いですか？（1 喜び / 4 恐怖）."""
    choices = ordered(choices)
    return tr(
        f"『{word}』は{_names(choices)}の{_which(choices)}に近いですか？（{numbered(choices)}）",
        f"Is “{word}” closer to {_names(choices)}? ({numbered(choices)})",
    )


def mixed(basics: tuple[str, ...]) -> str:
    """嬉しさと怖さが混ざっていますね。どちらにしますか？（1 喜び / 4 恐怖）."""
    basics = ordered(basics)
    ja = "と".join(_NOUNS[b][0] for b in basics)
    en = " and ".join(_NOUNS[b][1] for b in basics)
    return tr(f"{ja}が混ざっていますね。{_which(basics)}にしますか？（{numbered(basics)}）",
              f"That mixes {en}. Which one shall it be? ({numbered(basics)})")


def negated(phrase: str, basic: str | tuple[str, ...], choices: tuple[str, ...]) -> str:
    """『嬉しくない』は喜びの打ち消しですね。… に近いですか？ (before any walk is shown); a word of
    two feelings negated names both (『ドキドキは要らない』は喜びと恐怖の打ち消し)."""
    choices = ordered(choices)
    basics = ordered((basic,) if isinstance(basic, str) else basic)
    ja, en = "と".join(label(b) for b in basics), " and ".join(label(b) for b in basics)
    return tr(
        f"『{phrase}』は{ja}の打ち消しですね。{_names(choices)}の{_which(choices)}に近いですか？"
        f"（{numbered(choices)}）",
        f"“{phrase}” negates {en}. Which is it closest to: {_names(choices)}? ({numbered(choices)})",
    )


def general_prompt() -> str:
    """The prompt for input that says nothing the shell can read (nonsense, a lone symbol)."""
    return tr(
        "どんな気持ちで歩きましょうか？例：『うきうき』『とぼとぼ』『もっと怒って』『全然違う』（ヘルプは『?』）",
        "How should the character feel? e.g. 『うきうき』『とぼとぼ』『もっと怒って』『全然違う』 ('?' for help)",
    )


def scope_line(nearest: str | None = None) -> str:
    """One polite line for a request outside the shell's scope (踊って, 服の色を赤に)."""
    hint = ""
    if nearest == "speed":
        hint = tr("速く歩くなら『もっと速く』と言ってください。", " To walk faster, say 『もっと速く』.")
    elif nearest == "vertical_bounce":
        hint = tr("弾むように歩くなら『弾むように』『うきうき』と言ってください。",
                  " For a bouncy walk, say 『弾むように』 or 『うきうき』.")
    return tr(
        "ごめんなさい、それはできません。できるのは気持ちを込めた歩き方と、その調整（速さ・歩幅・姿勢・腕の振り…）です。" + hint,
        "Sorry, I can't do that. I can walk with a feeling and adjust the walk (speed, stride, posture, arm "
        "swing …)." + hint,
    )


def chitchat_line() -> str:
    """One polite line for small talk (こんにちは, 元気？, 今日暑いね)."""
    return tr(
        "こんにちは。わたしは歩き方で気持ちを演じるアクターです。どんな気持ちで歩きましょうか？（例：『うきうき』『とぼとぼ』）",
        "Hello. I'm an actor who shows feelings by the way I walk. How should I feel? (e.g. 『うきうき』『とぼとぼ』)",
    )


def thanks_line() -> str:
    """The answer to praise of the shell itself (「すごいね、これ」): thanks, and how to go on."""
    return tr("ありがとうございます。気に入った歩き方なら『決定』、まだなら気持ちや『ちょっと違う』で続けてください。",
              "Thank you. Say 『決定』 if this is the walk, or go on with a feeling or 『ちょっと違う』.")


_TOLD_EXAMPLES = {"joy": "嬉しそうに", "sad": "悲しそうに", "angry": "怒って", "fear": "怖がって"}


def told_line(basic: str) -> str:
    """The answer when a person tells their own feeling rather than asking for a walk
    (「昨日彼女に振られてさ、悲しいわ」): heard, and how to ask for that walk — no walk, no greeting."""
    example = _TOLD_EXAMPLES.get(basic, "")
    return tr(f"そうなんですね。{label(basic)}の歩き方を見るなら『{example}歩いて』と言ってください。",
              f"I see. To see a {label(basic)} walk, say 『{example}歩いて』.")


def degree_without_feeling() -> str:
    """When a degree word comes before any walk (もっと, 控えめに)."""
    return tr("どんな気持ちを強めたり弱めたりしますか？例：『もっと嬉しそうに』『少し悲しく』",
              "Which feeling should be stronger or weaker? e.g. 『もっと嬉しそうに』『少し悲しく』")


def too_long(length: int, limit: int) -> str:
    """A line longer than the limit."""
    return tr(f"入力が長すぎます（{length}文字）。{limit}文字以内で言い直してください。",
              f"That is too long ({length} characters); please say it in at most {limit}.")


def nothing_typed() -> str:
    """An empty line."""
    return tr("何も入力されていません。例：『嬉しそうに歩いて』", "Nothing was typed. e.g. 『嬉しそうに歩いて』")
