"""From one line of free Japanese to an :class:`Instruction` — the NLU's single entry point.

Order of reading (intent before emotion; ``docs/nlu.md`` has the tables):

1. the raw line over :data:`MAX_INPUT_CHARS` → ``unknown`` (asked to shorten it); normalise
   (:mod:`~actorsh.nlu.normalize`, then the spellings of ``dialect.tsv``); nothing left → ``empty``;
2. fixed inputs (OK, help, ?, quit …) and a whole line that is one lexicon word (満足げ);
3. a question the person asks (:mod:`~actorsh.nlu.query`) → ``explain``;
4. control phrases (:mod:`~actorsh.nlu.acts`): undo, replay, commands, feedback (incl. ``refine``),
   accept;
5. feelings (:mod:`~actorsh.nlu.mentions`): the lexicon, learned words and idioms first, then
   gait requests (:mod:`~actorsh.nlu.gait`) and degree words (:mod:`~actorsh.nlu.degree`) claim
   their words, then ML-Ask, situations (``events.tsv``) and kaomoji read what is left;
6. decide: undo/replay/command; feedback (+ the feeling named); a feeling (``emotion``, with
   its degree and any gait change); a mixed or unclear feeling → ``unknown`` with a question;
   a pure negation → ``emotion`` without ``basic`` (the shell steers away from it); a gait
   change → ``adjust``; accept; a weak phrase alone → fine feedback; a degree alone →
   ``emotion`` without ``basic`` (the current feeling); small talk, another action, a word in a
   feeling's place that nobody knows (asked about), or the general prompt → ``unknown``.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field, replace
from typing import Any

from actorsh.nlu import questions
from actorsh.nlu.acts import Acts, is_final, read_acts
from actorsh.nlu.decide import act_instruction, decide
from actorsh.nlu.fallback import consult as consult_fallback
from actorsh.nlu.gait import find_gait
from actorsh.nlu.mlask_index import MlaskIndex, default_index
from actorsh.nlu.normalize import clean_ime, is_laugh, normalize, unswap_letters
from actorsh.nlu.phrase_match import clause_ids, find_phrases, significant
from actorsh.nlu.query import Query, find_query, is_marked_question, is_question, is_request
from actorsh.nlu.reading import read_feelings
from actorsh.nlu.resolve import LexiconLike, learned_index, lookup_whole_text, word_index
from actorsh.nlu.smalltalk import about_the_actor, told_by_person
from actorsh.nlu.tables import Tables, load_tables
from actorsh.nlu.tokenize import tokenize
from actorsh.nlu.typo import read_typo
from actorsh.nlu.user_lexicon import UserLexicon

MAX_INPUT_CHARS = 1000
"""Longer lines (as typed, before any folding) are not instructions; they get a request to shorten them."""

INTENTS = ("emotion", "feedback", "accept", "undo", "replay", "adjust", "explain", "command", "unknown", "empty")
FEEDBACK_LEVELS = ("coarse", "medium", "fine", "refine")
_TRAILING = " 。、.,!！~ー"
_AFTER_WORD = "でにをもはがねよ、。 !?"


@dataclass(frozen=True)
class Instruction:
    """What one input line asks for.

    Attributes
    ----------
    text, normalized
        The input as typed; the normalised text that was analysed.
    intent
        One of :data:`INTENTS` (DESIGN §3).
    feedback
        ``coarse`` ``medium`` ``fine`` ``refine`` or ``None``.
    word, basic, match
        The lexicon headword (or ``None``), the basic emotion (or ``None``) and how they were
        found (``exact`` ``lemma`` ``reading`` ``variant`` ``lexicon`` ``learned`` ``idiom``
        ``situation`` ``kaomoji`` ``typo``). An ``emotion`` without ``basic`` keeps the current feeling
        (a degree alone) or steers away from :attr:`excluded` (a pure negation).
    intensity
        Degree factor, 1.0 neutral, clamped to 0.5–1.5.
    negated
        The line only rules feelings out (嬉しくない, イライラはなしで).
    excluded
        Basic emotions the line rules out (negated or compared), in number order.
    adjust
        Gait changes ``(parameter, steps)``: for ``adjust``, or beside a feeling.
    command
        ``help`` ``quit`` ``replay`` ``undo`` or ``None``.
    undo_steps
        Undo: how many walks back (1 …) or ``"first"``.
    score
        Accept: a 1–5 satisfaction given on the line.
    query
        Explain: what was asked (:class:`~actorsh.nlu.query.Query`).
    reply
        For ``unknown``: ``chitchat`` ``scope`` ``prompt`` ``long`` ``degree`` ``word`` (a question
        about a word or the choices) — which kind of answer the shell gives.
    typo
        The mistyped run read as ``word`` (``match: typo``; :mod:`~actorsh.nlu.typo`), else ``None``.
    question
        The sentence to show (current language) when the input is unclear, else ``None``.
    unknown_word
        The dictionary form to learn from the answer (``UserLexicon.learn(unknown_word, basic)``).
    choices
        Basic emotions the question offers, in number order.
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
    excluded: tuple[str, ...] = ()
    adjust: tuple[tuple[str, float], ...] = ()
    command: str | None = None
    undo_steps: int | str | None = None
    score: int | None = None
    query: Query | None = None
    reply: str | None = None
    typo: str | None = None
    question: str | None = None
    unknown_word: str | None = None
    choices: tuple[str, ...] = ()
    steps: tuple[dict[str, Any], ...] = field(default=(), compare=False, repr=False)

    def to_json(self, *, steps: bool = False) -> dict[str, Any]:
        """The fields of DESIGN §3 (plus the NLU's own), ready for ``json.dumps``."""
        body: dict[str, Any] = {
            "input": self.text, "normalized": self.normalized, "intent": self.intent, "feedback": self.feedback,
            "word": self.word, "basic": self.basic, "match": self.match, "intensity": self.intensity,
            "negated": self.negated, "excluded": list(self.excluded), "adjust": dict(self.adjust),
            "command": self.command, "undo_steps": self.undo_steps, "score": self.score,
            "query": None if self.query is None else {"topic": self.query.topic, "words": list(self.query.words),
                                                      "about": self.query.about},
            "reply": self.reply, "typo": self.typo, "question": self.question, "unknown_word": self.unknown_word,
            "choices": list(self.choices),
        }
        if steps:
            body["steps"] = list(self.steps)
        return body


_SPACE_BREAK_RE = re.compile(r"(?<=[ぁ-ゖァ-ヺー一-鿿々]) (?=[ぁ-ゖァ-ヺ一-鿿々])")
"""A space typed between Japanese words parts them like a comma (ｲｲｶﾝｼﾞ ﾓｳﾁｮｲ); the tagger drops it."""

_RESPLITS: tuple[tuple[re.Pattern[str], str], ...] = (
    (re.compile(r"(?<=[ぁ-ゖァ-ヺー一-鿿々])(?<![にへ])はいら(?=な|ん|ね)"), "は要ら"),
    (re.compile(r"(?<=[一二三1-9])段落と(?=[しすさせそ])"), "段階落と"),
    (re.compile(r"([ぁ-ゖ]{2,}[ういよ])\1"), r"\1、\1"),
    (re.compile(r"(?<=[ぁ-ゖァ-ヺ])とこな(?=[いくかけ])"), "と来な"),
)
"""Words UniDic joins wrongly, parted by rewriting: 「ウキウキはいらない」 is read as one verb 入る
(enter) — outside 「…にはいらない」 it is は＋要らない, a negation of what precedes it; 「トーンを
一段落として」 is read as 一段落 (a pause) — before と＋し/す it is 一段＋落とす; a word said twice
(ちがうちがう, いいよいいよ) is parted like 「ちがう、ちがう」 (not ち|が|うち|が|う); 「ピンとこない」 is
read as ピン|とこ(所)|ない — it is と＋来ない."""

_LAUGH_END_RE = re.compile(r"(?:笑|[wWｗＷ]+|草)[!！。…]*$")
"""A line typed ending in a laugh mark (…リアルすぎ笑): a reaction (:func:`~actorsh.nlu.smalltalk.told_by_person`)."""

_RHETORICAL_RE = re.compile(r"(?<=[ぁ-ゖァ-ヺー一-鿿々])(?:ん|の)?(?:じゃない|じゃん|ではない)(?:かな|か)?[?？]$")
"""〜んじゃない？ at the end of a line: an assertion put as a question (いいんじゃない？ = it is good)."""

_REWRITE_RE: dict[int, tuple[Tables, re.Pattern[str] | None, dict[str, str]]] = {}


def rewrite(text: str, tables: Tables) -> str:
    """``text`` with the spellings of ``dialect.tsv`` (kind ``text``) replaced (あかん → だめ)."""
    cached = _REWRITE_RE.get(id(tables))
    if cached is None or cached[0] is not tables:
        anywhere = {variant: standard for variant, standard, at_end in tables.rewrites if not at_end}
        pattern = re.compile("|".join(map(re.escape, sorted(anywhere, key=len, reverse=True)))) if anywhere else None
        cached = _REWRITE_RE[id(tables)] = (tables, pattern, anywhere)
    _, pattern, anywhere = cached
    for variant, standard, at_end in tables.rewrites:
        if at_end:  # a word at the end, after a particle or a break (でよろ, not よろよろ)
            stripped = text.rstrip(_TRAILING)
            before = stripped[-len(variant) - 1 : -len(variant)] if len(stripped) > len(variant) else ""
            if stripped.endswith(variant) and (not before or before in _AFTER_WORD):
                text = stripped[: len(stripped) - len(variant)] + standard + text[len(stripped):]
    if pattern is not None:
        text = pattern.sub(lambda found: anywhere[found.group(0)], text)
    text = clean_ime(text)
    for joined, parted in _RESPLITS:
        text = joined.sub(parted, text)
    return _SPACE_BREAK_RE.sub("、", text)


def parse_instruction(
    text: str,
    lexicon: LexiconLike,
    user_lexicon: UserLexicon | None = None,
    *,
    mlask: MlaskIndex | None = None,
    trace: bool = True,
    fallback: bool = True,
) -> Instruction:
    """Understand one line of input; a line understood as nothing is read again with a stray
    letter taken as two swapped keys (ゆっくいr → ゆっくり), kept when that reading understands it;
    a line the grammar would only ask about goes to the statistical fallback
    (:func:`actorsh.nlu.fallback.consult`: its answer only when it is confident).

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
        Record the trace (for ``actorsh lookup``); off saves a few microseconds.
    fallback
        Consult the statistical fallback where the grammar would ask (off: the grammar alone,
        as when the fallback's own training data are read).
    """
    result = _parse(text, lexicon, user_lexicon, mlask, trace)
    if result.intent == "unknown" and isinstance(text, str) and len(text) <= MAX_INPUT_CHARS:
        swapped = unswap_letters(unicodedata.normalize("NFKC", text))
        if swapped != unicodedata.normalize("NFKC", text):
            again = _parse(swapped, lexicon, user_lexicon, mlask, trace)
            if again.intent != "unknown":
                return replace(again, text=text)
    return consult_fallback(result) if fallback else result


def _parse(text: str, lexicon: LexiconLike, user_lexicon: UserLexicon | None, mlask: MlaskIndex | None,
           trace: bool) -> Instruction:
    """Understand one line of input (:func:`parse_instruction`, one reading)."""
    steps: list[dict[str, Any]] = []
    record = steps.append if trace else (lambda _record: None)
    raw = text.rstrip("\r\n") if isinstance(text, str) else str(text)
    if len(raw) > MAX_INPUT_CHARS:  # the raw line: ｢う｣ × 34000 folds to one character
        return Instruction(text=text, normalized="", intent="unknown", reply="long",
                           question=questions.too_long(len(raw), MAX_INPUT_CHARS))
    tables = load_tables()
    norm = normalize(raw)
    rhetorical = _RHETORICAL_RE.search(norm.kana_text) is not None
    # 「いいんじゃない？」: an assertion put as a question, not a negation
    kana = rewrite(_RHETORICAL_RE.sub("", norm.kana_text) if rhetorical else norm.kana_text, tables)
    record({"step": "normalize", "text": norm.text, "kana": kana, "romaji": norm.romaji})

    def done(intent: str, **fields: Any) -> Instruction:
        record({"step": "result", "intent": intent, **{k: v for k, v in fields.items()
                                                         if k not in ("choices", "query", "adjust")}})
        return Instruction(text=text, normalized=kana, intent=intent, steps=tuple(steps), **fields)

    if not norm.text:
        return done("empty", question=questions.nothing_typed())
    if is_laugh(norm.text):  # ｗｗｗ, 草: a laugh, not a joy walk
        return done("unknown", reply="chitchat", question=questions.chitchat_line())
    fixed = tables.fixed.get(norm.text.lower().rstrip(_TRAILING)) or tables.fixed.get(kana.rstrip(_TRAILING))
    if fixed is not None:
        record({"step": "phrases", "matches": [{"act": fixed[0], "value": fixed[1], "surface": norm.text}]})
        return act_instruction(done, Acts(*_fixed_act(fixed)))

    tokens = tokenize(kana)
    record({"step": "tokens", "tokens": [t.to_json() for t in tokens]})
    index = word_index(lexicon)
    whole = lookup_whole_text(kana.rstrip(_TRAILING), index)
    if whole is not None and not whole.ambiguous and not _posture_line(tokens, tables):
        record({"step": "whole", "match": whole.match, "word": whole.word, "basic": whole.basic})
        if rhetorical:
            return done("explain", query=Query("walk"))
        return done("emotion", word=whole.word, basic=whole.basic, match=whole.match)

    query = find_query(norm.text, tokens)
    if query is not None:
        record({"step": "query", "topic": query.topic, "words": list(query.words), "about": query.about})
        return done("explain", query=query)

    sigs = significant(tokens, tables.dialect)
    asking = is_question(norm.text, tokens)
    phrases = find_phrases(tokens, tables, sigs)
    record({"step": "phrases", "matches": [
        {"act": m.rule.act, "value": m.rule.value, "surface": "".join(tokens[i].surface for i in m.indices),
         "whole": m.rule.whole, "weak": m.rule.weak} for m in phrases]})
    acts = read_acts(tokens, sigs, phrases, asking)
    record({"step": "acts", "intent": acts.intent, "feedback": acts.feedback, "command": acts.command,
            "weak": acts.weak, "steps": acts.steps, "score": acts.score})
    mlask_source = (lambda: mlask) if mlask is not None else default_index
    reading = read_feelings(tokens, sigs, clause_ids(tokens), tables, index, learned_index(user_lexicon),
                            mlask_source, norm.text, acts, raw.strip())
    record(reading.trace())
    result = decide(done, acts, reading, tokens, lambda: read_typo(kana, tokens, lexicon))
    if rhetorical and result.intent in ("emotion", "adjust") and not _addressed(tokens):
        return done("explain", query=Query("walk"))  # 「嬉しいんじゃない？」: about the walk shown
    if not rhetorical and is_marked_question(norm.text, tokens) and not is_request(tokens):
        return _asked(done, result, tokens)
    if result.intent == "emotion" and result.basic is not None and (
            told_by_person(tokens, _LAUGH_END_RE.search(norm.text) is not None) or about_the_actor(tokens)):
        return done("unknown", reply="chitchat", question=questions.told_line(str(result.basic)))  # 「昨日…嬉しかったんだよね」
    if result.unknown_word and result.intent == "unknown" and (_addressed(tokens) or about_the_actor(tokens)):
        return done("unknown", reply="chitchat", question=questions.chitchat_line())  # 「君のこと好きだよ」
    return result


def _posture_line(tokens: Any, tables: Tables) -> bool:
    """The whole line is a posture request (胸を張って, 肩をすくめて): a gait change, not the word's
    feeling (a mimetic adverb like のろのろ stays a feeling word)."""
    sigs = significant(tokens, tables.dialect)
    gait = find_gait(tokens, sigs, clause_ids(tokens), tables, set(), actions=False)
    return bool(gait.changes) and gait.positions >= {s.index for s in sigs} and any(t.pos in ("動詞", "名詞") for t in tokens)


_ADDRESSEE = frozenset({"君", "あなた", "貴方", "御前", "お前", "きみ", "アクター"})


def _addressed(tokens: Any) -> bool:
    """The line speaks to the actor (君, あなた): about the actor, not about the walk."""
    return any((t.lemma or t.surface) in _ADDRESSEE for t in tokens)


def _asked(done: Any, result: Instruction, tokens: Any) -> Instruction:
    """A line in question form that requests nothing (「楽しい？」「これでいい？」「君って歩くの
    好き？」) is never a walk, an accept or a question about one of its words: a feeling named
    asks about the walk shown; said to the actor, or accepting, it is small talk."""
    addressed = _addressed(tokens)
    if result.intent in ("emotion", "adjust") and not addressed:
        return done("explain", query=Query("walk"))
    if result.intent in ("emotion", "adjust", "accept") or (result.intent == "unknown" and (
            result.unknown_word or result.reply == "scope")):  # ご飯食べた？ asks, it requests no action
        return done("unknown", reply="chitchat", question=questions.chitchat_line())
    return result


def _fixed_act(fixed: tuple[str, str]) -> tuple[str | None, str | None, str | None]:
    act, value = fixed
    if act == "feedback":
        return "feedback", value, None
    if act in ("help", "quit"):
        return "command", None, act
    if act == "positive":
        return "accept", None, None
    return act, None, None


__all__ = ["Instruction", "parse_instruction", "INTENTS", "FEEDBACK_LEVELS", "MAX_INPUT_CHARS", "is_final"]
