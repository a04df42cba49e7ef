"""From one line of free Japanese to an :class:`Instruction` — the NLU's single entry point.

Order of reading (intent before emotion):

1. normalise (:mod:`~actorsh.nlu.normalize`); nothing left → ``empty``; longer than
   :data:`MAX_INPUT_CHARS` → ``unknown`` with a request to shorten it;
2. fixed inputs (OK, help, ?, quit …, :data:`~actorsh.nlu.phrases.WHOLE_TEXT`);
3. tokenize and find feedback/command phrases (:mod:`~actorsh.nlu.phrase_match`);
4. the rest → content units, degree words, negation (:mod:`~actorsh.nlu.units`);
5. resolve the units (:mod:`~actorsh.nlu.resolve`);
6. decide:

   - a feedback phrase → ``feedback`` (and the emotion too, when one is named:
     「全然違う、もっと怒って」 is coarse feedback + angry ×1.3);
   - else a resolved emotion → ``emotion`` (a command-like phrase beside it is ignored:
     「もう一回嬉しそうに」 is joy);
   - else accept / undo / replay / command (unknown words beside them are ignored:
     「元に戻して」);
   - else an emotion that needs a question (unknown, ambiguous, negated) → ``unknown``
     with ``question``;
   - else a "weak" fine phrase alone (もう少し, あとちょっと) → fine feedback;
   - else ``unknown`` with a helpful question. Never a guess.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from actorsh.i18n import tr
from actorsh.nlu.basics import BASICS, label, labels
from actorsh.nlu.mlask_index import MlaskIndex, default_index
from actorsh.nlu.normalize import normalize
from actorsh.nlu.phrase_match import PhraseMatch, find_phrases
from actorsh.nlu.phrases import FEEDBACK_RANK, INTENSITY_RANGE, WHOLE_TEXT
from actorsh.nlu.resolve import (
    Hit,
    LexiconLike,
    learned_index,
    lookup_symbols,
    lookup_whole_text,
    resolve_units,
    word_index,
)
from actorsh.nlu.tokenize import Token, tokenize
from actorsh.nlu.units import Unit, analyse, candidates
from actorsh.nlu.user_lexicon import UserLexicon

MAX_INPUT_CHARS = 1000
"""Longer inputs are not instructions; they get a request to shorten them."""

INTENTS = ("emotion", "feedback", "accept", "undo", "replay", "command", "unknown", "empty")
FEEDBACK_LEVELS = ("coarse", "medium", "fine")
_POS_PRIORITY = {"副詞": 0, "形状詞": 1, "形容詞": 2, "動詞": 3, "名詞": 4}
_TRAILING = " 。、.,!！~ー"


@dataclass(frozen=True)
class Instruction:
    """What one input line asks for.

    Attributes
    ----------
    text
        The input as typed.
    normalized
        The normalised text that was analysed.
    intent
        ``emotion`` ``feedback`` ``accept`` ``undo`` ``replay`` ``command`` ``unknown``
        ``empty`` (DESIGN §3).
    feedback
        ``coarse`` ``medium`` ``fine`` or ``None``.
    word, basic, match
        The lexicon headword (or ``None``), the basic emotion (or ``None``) and how they
        were found (``exact`` ``lemma`` ``reading`` ``variant`` ``lexicon`` ``learned``).
    intensity
        Degree factor, 1.0 neutral, clamped to 0.5–1.5 (もっと 1.3, 少し 0.7 …).
    negated
        The emotion word was negated (嬉しくない); ``basic`` is then ``None``.
    command
        ``help`` ``quit`` ``replay`` ``undo`` ``accept`` or ``None``.
    question
        What to ask the person (current language) when the input is unclear, else ``None``.
    unknown_word
        The words to learn from the answer (``UserLexicon.learn(unknown_word, basic)``).
    choices
        Basic emotions the question offers (all four when nothing narrows it).
    steps
        Trace records for ``actorsh lookup`` (JSON-ready dicts).
    """

    text: str
    normalized: str
    intent: str
    feedback: str | None = None
    word: str | None = None
    basic: str | None = None
    match: str | None = None
    intensity: float = 1.0
    negated: bool = False
    command: str | None = None
    question: str | None = None
    unknown_word: str | None = None
    choices: tuple[str, ...] = ()
    steps: tuple[dict[str, Any], ...] = field(default=(), compare=False, repr=False)

    def to_json(self, *, steps: bool = False) -> dict[str, Any]:
        """The fields of DESIGN §3 (plus the NLU's own), ready for ``json.dumps``."""
        body: dict[str, Any] = {
            "input": self.text,
            "normalized": self.normalized,
            "intent": self.intent,
            "feedback": self.feedback,
            "word": self.word,
            "basic": self.basic,
            "match": self.match,
            "intensity": self.intensity,
            "negated": self.negated,
            "command": self.command,
            "question": self.question,
            "unknown_word": self.unknown_word,
            "choices": list(self.choices),
        }
        if steps:
            body["steps"] = list(self.steps)
        return body


@dataclass
class _Emotion:
    """The emotion part of an input, before it is combined with phrases."""

    hit: Hit | None = None
    question: str | None = None
    unknown_word: str | None = None
    choices: tuple[str, ...] = ()
    negated: bool = False


def _unknown_question(word: str) -> str:
    return tr(
        f"『{word}』という言葉はまだ知りません。{labels(BASICS)}のどれに近いですか？"
        f"（{labels(BASICS, numbered=True)}）",
        f"I don't know “{word}” yet. Which is it closest to: {labels(BASICS)}? "
        f"({labels(BASICS, numbered=True)})",
    )


def _choice_question(word: str, choices: tuple[str, ...]) -> str:
    return tr(
        f"『{word}』は{labels(choices)}のどれに近いですか？（{labels(choices, numbered=True)}）",
        f"Is “{word}” closer to {labels(choices)}? ({labels(choices, numbered=True)})",
    )


def _negation_question(phrase: str, basic: str | None) -> str:
    if basic is None:
        return _unknown_question(phrase)
    others = tuple(b for b in BASICS if b != basic)
    return tr(
        f"『{phrase}』は『{label(basic)}』の打ち消しですね。{labels(others)}のどれに近いですか？"
        f"（{labels(others, numbered=True)}）",
        f"“{phrase}” negates {label(basic)}. Which is it closest to: {labels(others)}? "
        f"({labels(others, numbered=True)})",
    )


def _generic_question() -> str:
    return tr(
        "どんな気持ちで歩きましょうか？例：『うきうき』『とぼとぼ』『もっと怒って』『全然違う』（ヘルプは『?』）",
        "How should the character feel? e.g. 『うきうき』『とぼとぼ』『もっと怒って』『全然違う』 ('?' for help)",
    )


def _negated_phrase(tokens: tuple[Token, ...], hit: Hit) -> str:
    end = max((u.negation_end for u in hit.units if u.negation_end is not None), default=hit.units[-1].last)
    while end + 1 < len(tokens) and (
        tokens[end + 1].pos in ("助動詞", "接尾辞") or tokens[end + 1].pos2 == "助動詞語幹"
    ):
        end += 1
    return "".join(t.surface for t in tokens[hit.units[0].first : end + 1])


def _decide_emotion(tokens: tuple[Token, ...], hits: list[Hit], unresolved: list[Unit]) -> _Emotion:
    if hits:
        for hit in hits:
            if hit.negated:
                phrase = _negated_phrase(tokens, hit)
                others = tuple(b for b in BASICS if b != hit.resolution.basic)
                return _Emotion(
                    question=_negation_question(phrase, hit.resolution.basic),
                    unknown_word=phrase,
                    choices=others if hit.resolution.basic else BASICS,
                    negated=True,
                )
        for hit in hits:
            if hit.resolution.ambiguous:
                choices = hit.resolution.choices or BASICS
                return _Emotion(
                    question=_choice_question(hit.surface, choices), unknown_word=hit.surface, choices=choices
                )
        basics = tuple(dict.fromkeys(h.resolution.basic for h in hits if h.resolution.basic))
        if len(basics) > 1:
            words = "』『".join(h.surface for h in hits)
            return _Emotion(
                question=tr(
                    f"『{words}』は気持ちが混ざっています。{labels(basics)}のどれにしますか？"
                    f"（{labels(basics, numbered=True)}）",
                    f"『{words}』 mix feelings. Which one: {labels(basics)}? ({labels(basics, numbered=True)})",
                ),
                choices=tuple(b for b in BASICS if b in basics),
            )
        best = next((h for h in hits if h.resolution.word), hits[0])
        return _Emotion(hit=best)
    if unresolved:
        unit = min(unresolved, key=lambda u: (_POS_PRIORITY.get(u.pos, 9), u.first))
        return _Emotion(question=_unknown_question(unit.surface), unknown_word=unit.surface, choices=BASICS)
    return _Emotion()


def _clamp(factor: float) -> float:
    low, high = INTENSITY_RANGE
    return round(float(min(high, max(low, factor))), 3)


def _phrase_json(tokens: tuple[Token, ...], match: PhraseMatch) -> dict[str, Any]:
    return {
        "intent": match.rule.intent,
        "value": match.rule.value,
        "surface": "".join(tokens[i].surface for i in match.indices),
        "whole": match.rule.whole,
        "weak": match.rule.weak,
    }


def parse_instruction(
    text: str,
    lexicon: LexiconLike,
    user_lexicon: UserLexicon | None = None,
    *,
    mlask: MlaskIndex | None = None,
    trace: bool = True,
) -> Instruction:
    """Understand one line of input.

    Parameters
    ----------
    text
        Any Unicode text (never raises on it).
    lexicon
        The shipped lexicon (:func:`actorsh.corpus.lexicon.load_lexicon`), or any object with
        ``words`` (``headword``, ``reading``, ``basic``) and ``aliases``.
    user_lexicon
        The person's learned words, consulted after the lexicon and before ML-Ask.
    mlask
        The ML-Ask index (default: the installed mlask-official data, built once).
    trace
        Record ``steps`` (for ``actorsh lookup``); off saves a few microseconds.
    """
    steps: list[dict[str, Any]] = []
    record = steps.append if trace else (lambda _record: None)
    norm = normalize(text)
    record({"step": "normalize", "text": norm.text, "kana": norm.kana_text, "romaji": norm.romaji})

    def done(intent: str, **fields: Any) -> Instruction:
        record({"step": "result", "intent": intent, **{k: v for k, v in fields.items() if k != "choices"}})
        return Instruction(text=text, normalized=norm.kana_text, intent=intent, steps=tuple(steps), **fields)

    if not norm.text:
        return done(
            "empty",
            question=tr("何も入力されていません。例：『嬉しそうに歩いて』", "Nothing was typed. e.g. 『嬉しそうに歩いて』"),
        )
    if len(norm.text) > MAX_INPUT_CHARS:
        return done(
            "unknown",
            question=tr(
                f"入力が長すぎます（{len(norm.text)}文字）。{MAX_INPUT_CHARS}文字以内で言い直してください。",
                f"That is too long ({len(norm.text)} characters); please say it in at most {MAX_INPUT_CHARS}.",
            ),
        )

    fixed = WHOLE_TEXT.get(norm.text.lower().rstrip(_TRAILING)) or WHOLE_TEXT.get(norm.kana_text.rstrip(_TRAILING))
    if fixed is not None:
        record({"step": "phrases", "matches": [{"intent": fixed[0], "value": fixed[1], "surface": norm.text}]})
        return _phrase_instruction(done, fixed[0], fixed[1])

    tokens = tokenize(norm.kana_text)
    record({"step": "tokens", "tokens": [t.to_json() for t in tokens]})
    index = word_index(lexicon)
    mlask_source = (lambda: mlask) if mlask is not None else default_index
    whole = lookup_whole_text(norm.kana_text.rstrip(_TRAILING), index)
    if whole is not None:
        record({"step": "whole", "match": whole.match, "word": whole.word, "basic": whole.basic})
        if not whole.ambiguous:
            return done("emotion", word=whole.word, basic=whole.basic, match=whole.match)

    phrases = find_phrases(tokens)
    strong = [p for p in phrases if not p.rule.weak]
    weak = [p for p in phrases if p.rule.weak]
    record({"step": "phrases", "matches": [_phrase_json(tokens, p) for p in phrases]})

    skip = frozenset(i for p in strong for i in p.indices)
    analysis = analyse(tokens, skip)
    factor = math.prod(f for _, f in analysis.degrees)
    intensity = _clamp(factor)
    record({"step": "degree", "words": [w for w, _ in analysis.degrees], "factor": round(factor, 3),
            "intensity": intensity})
    units = candidates(analysis)
    record({"step": "candidates", "units": [
        {"surface": u.surface, "key": u.key, "pos": u.pos, "negated": u.negated} for u in units]})

    hits, unresolved = resolve_units(tokens, units, index, learned_index(user_lexicon), mlask_source)
    record({"step": "resolve", "hits": [
        {"surface": h.surface, "match": h.resolution.match, "source": h.resolution.source,
         "word": h.resolution.word, "basic": h.resolution.basic, "choices": list(h.resolution.choices),
         "detail": h.resolution.detail, "negated": h.negated} for h in hits],
        "unresolved": [u.surface for u in unresolved]})

    emotion = _decide_emotion(tokens, hits, unresolved)
    emotion_fields: dict[str, Any] = {}
    if emotion.hit is not None:
        r = emotion.hit.resolution
        emotion_fields = {"word": r.word, "basic": r.basic, "match": r.match, "intensity": intensity}
    elif emotion.question is not None:
        emotion_fields = {"question": emotion.question, "unknown_word": emotion.unknown_word,
                          "choices": emotion.choices, "negated": emotion.negated, "intensity": intensity}

    feedback = [p for p in strong if p.rule.intent == "feedback"]
    if feedback:
        level = max((p.rule.value for p in feedback), key=FEEDBACK_RANK.__getitem__)
        return done("feedback", feedback=level, **emotion_fields)
    if emotion.hit is not None:
        return done("emotion", **emotion_fields)
    if strong and not hits:
        # Words left beside a command are part of it (元に戻して), not emotions to learn.
        return _phrase_instruction(done, strong[0].rule.intent, strong[0].rule.value)
    if emotion.question is not None:
        return done("unknown", **emotion_fields)
    if weak:
        return done("feedback", feedback="fine")
    if analysis.degrees:
        return done("unknown", intensity=intensity, question=tr(
            "どんな気持ちを強めたり弱めたりしますか？例：『もっと嬉しそうに』『少し悲しく』",
            "Which feeling should be stronger or weaker? e.g. 『もっと嬉しそうに』『少し悲しく』"))
    symbols = lookup_symbols(norm.text, mlask_source)
    if symbols is not None and not symbols.ambiguous and not units:
        record({"step": "symbols", "detail": symbols.detail})
        return done("emotion", basic=symbols.basic, match=symbols.match)
    return done("unknown", question=_generic_question())


def _phrase_instruction(done: Any, intent: str, value: str) -> Instruction:
    if intent == "feedback":
        return done("feedback", feedback=value)
    command = None if intent == "accept" else value
    return done(intent, command=command)
