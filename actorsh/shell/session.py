"""The shell's core: one input line in, one :class:`Turn` out. No terminal, no files.

:class:`Session` reads a line with the NLU (:func:`actorsh.nlu.instruction.parse_instruction`),
asks the search policy (:mod:`actorsh.shell.search`) for a walk and says what happened. It keeps
the little conversation state a person expects: a question waiting for its answer
(「『てくてく』は 1 喜び / 2 悲しみ … のどれ？」 → 「1」), the satisfaction asked after
「決定」, and the walks shown so far (for 「戻して」). The REPL (:mod:`actorsh.shell.repl`), the
script runner and the tests all drive this same object; writing walks and logs is the job
of :class:`actorsh.shell.stage.Stage` and :class:`actorsh.shell.log.SessionLog`, glued together
by :class:`actorsh.shell.stage.Shell`.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, replace
from typing import Any, Callable

from actorsh.errors import ActorshError
from actorsh.i18n import tr
from actorsh.nlu.basics import BASICS, label, labels, parse_basic_answer
from actorsh.nlu.instruction import Instruction, parse_instruction
from actorsh.shell.search import Policy, SearchSpace, Step

SATISFACTION_RANGE = (1, 5)
"""満足度: 5 大変満足, 4 満足, 3 どちらとも言えない, 2 不満, 1 大変不満 (the paper's scale)."""

UNDO_LIMIT = 1000
"""How many steps 「戻して」 can go back (each holds a policy snapshot, ≈ 1–2 kB)."""

_TRAILING_DIGIT = re.compile(r"^(?P<head>.*?)[\s、,:：]*(?P<digit>[1-5])\s*[点。.!！]?$")
_SATISFACTION_ONLY = re.compile(r"^\s*(?P<digit>[1-5])\s*[点。.!！]?\s*$")


@dataclass(frozen=True)
class Turn:
    """What one input line did.

    Attributes
    ----------
    line
        1-based input line number.
    text
        The input as typed.
    intent, feedback, word, basic, match
        DESIGN §3 fields (``word``/``basic``/``match`` of a feedback, accept, undo or
        replay line are those of the running search).
    walk
        The walk presented after this line (corpus index), ``None`` if none yet.
    presented
        A walk was (re)presented by this line: it must be written and sent to the sinks.
    message
        For people, in the current language ("" when there is nothing to say).
    level, exhausted
        From the policy's :class:`~actorsh.shell.search.Step` (``None`` / ``()`` otherwise).
    satisfaction
        1–5 when this line gave one.
    learned
        The word learned from this line's answer (saved in the person's lexicon).
    command
        ``help`` or ``quit`` for those commands.
    search
        Number of the search this line belongs to (1 for the first word, 0 before it).
    """

    line: int
    text: str
    intent: str
    feedback: str | None = None
    word: str | None = None
    basic: str | None = None
    match: str | None = None
    walk: int | None = None
    presented: bool = False
    message: str = ""
    level: str | None = None
    exhausted: tuple[str, ...] = ()
    satisfaction: int | None = None
    learned: str | None = None
    command: str | None = None
    search: int = 0
    question: bool = False


@dataclass(frozen=True)
class _Target:
    word: str | None
    basic: str | None
    match: str | None


@dataclass
class _Pending:
    """A question waiting for the next line: which basic emotion, or how satisfied."""

    kind: str  # "basic" | "satisfaction"
    word: str | None = None
    choices: tuple[str, ...] = ()


def help_text() -> str:
    """What the shell understands, for ``help`` / ``ヘルプ`` / ``?`` (with how to read a walk line)."""
    from actorsh.shell.render import walk_legend

    return "\n".join((tr(
        "気持ちを日本語で伝えると、その気持ちで歩きます。\n"
        "  気持ち     うきうき / とぼとぼ / 嬉しそうに歩いて / もっと怒って\n"
        "  違うとき   全然違う（別の大きなグループへ）\n"
        "             ちょっと違う（近いグループへ）/ 惜しい（すぐ隣の歩き方へ）\n"
        "  決める     決定 / いいね / OK（続けて満足度 1〜5、例『決定 4』）\n"
        "  その他     戻して（一つ前へ）/ もう一回（再生）/ ヘルプ / 終わり（Ctrl-D）\n"
        "知らない言葉は 1 喜び / 2 悲しみ / 3 怒り / 4 恐怖 のどれか尋ねて覚えます。",
        "Tell a feeling in Japanese and the character walks with it.\n"
        "  feelings   うきうき / とぼとぼ / 嬉しそうに歩いて / もっと怒って\n"
        "  not it     全然違う (another big group) / ちょっと違う (a nearby group)\n"
        "             惜しい (the walk right next to it)\n"
        "  done       決定 / いいね / OK (then satisfaction 1-5, e.g. 『決定 4』)\n"
        "  other      戻して (back one) / もう一回 (replay) / help / 終わり (Ctrl-D)\n"
        "Unknown words: you are asked which of 1 joy / 2 sadness / 3 anger / 4 fear\n"
        "is closest, and the answer is learned.",
    ), walk_legend()))


class Session:
    """The conversation with one person over one search space.

    Parameters
    ----------
    space
        Walks, labels and tree (:class:`~actorsh.shell.search.SearchSpace`).
    policy
        The search policy (:func:`actorsh.shell.search.make_policy`).
    lexicon
        The shipped lexicon (:func:`actorsh.corpus.lexicon.load_lexicon`).
    user_lexicon
        The person's learned words (:class:`~actorsh.nlu.user_lexicon.UserLexicon`); a
        learned answer is saved through it. ``None``: nothing is learned.
    parse
        The NLU (default :func:`~actorsh.nlu.instruction.parse_instruction`).
    """

    def __init__(self, space: SearchSpace, policy: Policy, lexicon: Any, user_lexicon: Any = None,
                 parse: Callable[..., Instruction] | None = None) -> None:
        self.space = space
        self.policy = policy
        self.lexicon = lexicon
        self.user_lexicon = user_lexicon
        self._parse = parse or parse_instruction
        self.line = 0
        self.search = 0
        self.target: _Target | None = None
        self.pending: _Pending | None = None
        self.history: list[tuple[object, int | None, _Target | None, int]] = []
        self.quit = False

    # ------------------------------------------------------------------ state for views
    @property
    def current(self) -> int | None:
        """The walk shown now (corpus index)."""
        return self.policy.current

    @property
    def prompt_kind(self) -> str:
        """What the next line is expected to be: ``instruction`` ``basic`` ``satisfaction``."""
        return "instruction" if self.pending is None else self.pending.kind

    # ------------------------------------------------------------------ one line
    def handle(self, text: str) -> Turn:
        """Understand one line and act on it. Never raises for any input text."""
        self.line += 1
        text = text.rstrip("\r\n")
        pending, self.pending = self.pending, None
        try:
            if pending is not None:
                answered = self._answer(pending, text)
                if answered is not None:
                    return answered
            return self._instruction(text)
        except ActorshError as exc:  # e.g. a damaged learned-words file while learning
            return self._turn(text, "unknown", message=exc.message)

    def _answer(self, pending: _Pending, text: str) -> Turn | None:
        if pending.kind == "satisfaction":
            found = _SATISFACTION_ONLY.match(unicodedata.normalize("NFKC", text))
            if found is None:
                return None
            score = int(found["digit"])
            return self._turn(text, "accept", satisfaction=score, **self._target_fields(),
                              message=tr(f"満足度 {score} を記録しました。", f"Satisfaction {score} recorded."))
        basic = parse_basic_answer(text)
        if basic is None:
            return None
        if pending.choices and basic not in pending.choices:  # e.g. 喜び for 嬉しくない: ask again
            self.pending = pending
            offered = labels(pending.choices, numbered=True)
            return self._turn(text, "unknown", question=True, message=tr(
                f"『{label(basic)}』は選べません。{offered} から選んでください。",
                f"{label(basic)} is not one of the choices; choose from {offered}."))
        learned, notes = None, []
        if pending.word and self.user_lexicon is not None:
            try:
                self.user_lexicon = self.user_lexicon.learn(pending.word, basic)
                learned = pending.word
                notes.append(tr(f"『{pending.word}』を{label(basic)}として覚えました。",
                                f"Learned “{pending.word}” as {label(basic)}."))
            except ActorshError as exc:
                notes.append(exc.message)
        match = "learned" if learned else "answer"
        return self._start(text, None, basic, match, 1.0, notes=notes, learned=learned)

    def _instruction(self, text: str) -> Turn:
        accept_score = self._accept_with_score(text)
        if accept_score is not None:
            return self._accept(text, accept_score)
        ins = self._parse(text, self.lexicon, self.user_lexicon, trace=False)
        intent = ins.intent
        if intent == "empty":
            return self._turn(text, "empty")
        if intent == "emotion":
            return self._start(text, ins.word, ins.basic, ins.match, ins.intensity)
        if intent == "feedback":
            return self._feedback(text, ins)
        if intent == "accept":
            return self._accept(text, None)
        if intent == "undo":
            return self._undo(text)
        if intent == "replay":
            return self._replay(text)
        if intent == "command":
            if ins.command == "quit":
                self.quit = True
                return self._turn(text, "command", command="quit", message=tr("終わります。", "Bye."))
            return self._turn(text, "command", command=ins.command or "help", message=help_text())
        return self._unknown(text, ins)

    # ------------------------------------------------------------------ intents
    def _start(self, text: str, word: str | None, basic: str | None, match: str | None, intensity: float, *,
               notes: list[str] | None = None, learned: str | None = None, reject_current: bool = False,
               intent: str = "emotion", feedback: str | None = None, extra: str = "") -> Turn:
        if basic is None and word not in self.space.by_word:  # a library label needs no basic emotion
            return self._turn(text, "unknown", message=tr("どの気持ちか分かりませんでした。", "Which feeling is it?"))
        self._remember()
        step = self.policy.start(word, basic, intensity, reject_current=reject_current)
        if step.walk is None:
            self.history.pop()
            return self._turn(text, intent, feedback=feedback, word=word, basic=basic, match=match,
                              message=" ".join([*(notes or []), *step.messages]))
        self.search += 1
        self.target = _Target(word, basic, match)
        messages = [*(notes or []), *step.messages]
        if extra:
            messages.append(extra)
        return self._turn(text, intent, feedback=feedback, word=word, basic=basic, match=match, walk=step.walk,
                          presented=True, level=step.level, exhausted=step.exhausted, learned=learned,
                          message=" ".join(messages))

    def _feedback(self, text: str, ins: Instruction) -> Turn:
        kind = ins.feedback or "fine"
        if self.current is None:
            return self._turn(text, "feedback", feedback=kind, message=tr(
                "まだ歩行を見せていません。まず気持ちを教えてください（例：うきうき、とぼとぼ）。",
                "No walk has been shown yet. Tell a feeling first (e.g. うきうき, とぼとぼ)."))
        target = self.target
        named = ins.basic is not None and (
            target is None or ins.basic != target.basic or (ins.word is not None and ins.word != target.word))
        if named:  # 「全然違う、もっと怒って」: the shown walk is wrong and the feeling is another
            return self._start(text, ins.word, ins.basic, ins.match, ins.intensity, reject_current=True,
                               intent="feedback", feedback=kind)
        self._remember()
        step = self.policy.feedback(kind, ins.intensity if ins.intensity != 1.0 else None)
        question = ""
        if ins.question:
            question = ins.question
            if ins.unknown_word or ins.choices:
                self.pending = _Pending("basic", ins.unknown_word, tuple(ins.choices) or BASICS)
        return self._moved(text, "feedback", step, feedback=kind, extra=question)

    def _moved(self, text: str, intent: str, step: Step, *, feedback: str | None = None, extra: str = "") -> Turn:
        messages = [*step.messages, *([extra] if extra else [])]
        if step.walk is None:
            self.history.pop()
            return self._turn(text, intent, feedback=feedback, **self._target_fields(), message=" ".join(messages))
        return self._turn(text, intent, feedback=feedback, **self._target_fields(), walk=step.walk, presented=True,
                          level=step.level, exhausted=step.exhausted, message=" ".join(messages),
                          question=bool(extra))

    def _accept(self, text: str, score: int | None) -> Turn:
        if self.current is None:
            return self._turn(text, "accept", message=tr(
                "まだ歩行を見せていません。まず気持ちを教えてください。", "No walk has been shown yet. Tell a feeling first."))
        accepted = getattr(self.policy, "accepted", None)  # optional hook: a policy may learn from it
        if callable(accepted):
            accepted()
        if score is None:
            self.pending = _Pending("satisfaction")
            message = tr("決定しました。満足度を 1〜5 で教えてください（5 大変満足 … 1 大変不満、省略可）。",
                         "Accepted. How satisfied are you, 1-5 (5 very … 1 not at all; optional)?")
        else:
            message = tr(f"決定しました（満足度 {score}）。", f"Accepted (satisfaction {score}).")
        return self._turn(text, "accept", satisfaction=score, **self._target_fields(), message=message,
                          question=score is None)

    def _undo(self, text: str) -> Turn:
        if not self.history:
            return self._turn(text, "undo", **self._target_fields(),
                              message=tr("戻れる歩行がありません。", "There is nothing to go back to."))
        state, _walk, target, search = self.history.pop()
        self.policy.restore(state)
        self.target, self.search = target, search
        if self.current is None:
            return self._turn(text, "undo", message=tr("最初に戻りました。", "Back to the start."))
        return self._turn(text, "undo", **self._target_fields(), walk=self.current, presented=True,
                          message=tr("一つ前の歩行に戻りました。", "Back to the previous walk."))

    def _replay(self, text: str) -> Turn:
        if self.current is None:
            return self._turn(text, "replay", message=tr("まだ歩行を見せていません。", "No walk has been shown yet."))
        return self._turn(text, "replay", **self._target_fields(), walk=self.current, presented=True,
                          message=tr("もう一度見せます。", "Showing it again."))

    def _unknown(self, text: str, ins: Instruction) -> Turn:
        degree_only = ins.intensity != 1.0 and not ins.unknown_word and not ins.choices and not ins.negated
        if degree_only and self.current is not None and self.target is not None:  # 「もっと」「少し」 alone
            self._remember()
            step = self.policy.adjust(ins.intensity)
            more = ins.intensity > 1.0
            note = tr("もっと強めにします。" if more else "控えめにします。", "Stronger." if more else "Milder.")
            turn = self._moved(text, "emotion", step)
            return replace(turn, message=" ".join(m for m in (note, turn.message) if m))
        if ins.unknown_word or ins.choices:
            self.pending = _Pending("basic", ins.unknown_word, tuple(ins.choices) or BASICS)
        message = ins.question or tr("よく分かりませんでした。『ヘルプ』で使い方を表示します。",
                                     "I did not understand that; type 『help』 for how to use the shell.")
        return self._turn(text, "unknown", message=message, question=self.pending is not None)

    # ------------------------------------------------------------------ helpers
    def _accept_with_score(self, text: str) -> int | None:
        """``決定 4`` / ``いいね、5`` → 4 / 5 when the part before the digit is an acceptance."""
        found = _TRAILING_DIGIT.match(unicodedata.normalize("NFKC", text).strip())
        if found is None or not found["head"].strip():
            return None
        head = self._parse(found["head"], self.lexicon, self.user_lexicon, trace=False)
        return int(found["digit"]) if head.intent == "accept" else None

    def _remember(self) -> None:
        self.history.append((self.policy.snapshot(), self.current, self.target, self.search))
        if len(self.history) > UNDO_LIMIT:  # a long session must not keep every snapshot
            del self.history[0]

    def _target_fields(self) -> dict[str, Any]:
        if self.target is None:
            return {}
        return {"word": self.target.word, "basic": self.target.basic, "match": self.target.match}

    def _turn(self, text: str, intent: str, **fields: Any) -> Turn:
        fields.setdefault("walk", self.current)
        return Turn(line=self.line, text=text, intent=intent, search=self.search, **fields)


def motion_info(space: SearchSpace, walk: int, policy: Any = None) -> dict[str, Any]:
    """Labels of a walk: ``id word basic cluster18 cluster72 leaf`` (leaf = rank in leaf order).

    A walk index ≥ ``space.n_walks`` was synthesised by ``policy``: its labels come from the
    policy's ``describe(walk)`` (id ``sNNNN``, the search's word and basic emotion, the
    clusters and leaf of the nearest corpus walk, ``synthesised: True``).
    """
    if walk >= space.n_walks:
        describe = getattr(policy, "describe", None)
        if callable(describe):
            return dict(describe(walk))
        return {"id": f"s{walk - space.n_walks + 1:04d}", "word": None, "basic": None, "cluster18": None,
                "cluster72": None, "leaf": None, "synthesised": True}
    return {
        "id": str(space.model.ids[walk]),  # type: ignore[attr-defined]
        "word": space.words[walk],
        "basic": space.basics[walk],
        "cluster18": space.cluster18[walk],
        "cluster72": space.cluster72[walk],
        "leaf": space.rank[walk] + 1,
    }


def turn_json(turn: Turn, space: SearchSpace, bvh_path: str | None, policy: Any = None) -> dict[str, Any]:
    """The DESIGN §3 ``--json`` object of a turn (``bvh_path``: where its walk was written).

    ``policy`` describes synthesised walks (:func:`motion_info`); their ``motion`` also
    carries ``"synthesised": true``.
    """
    motion = None
    if turn.walk is not None:
        info = motion_info(space, turn.walk, policy)
        motion = {"id": info["id"], "word": info["word"], "basic": info["basic"],
                  "cluster18": info["cluster18"], "cluster72": info["cluster72"], "bvh": bvh_path}
        if info.get("synthesised"):
            motion["synthesised"] = True
    body: dict[str, Any] = {
        "line": turn.line, "input": turn.text, "intent": turn.intent, "feedback": turn.feedback,
        "word": turn.word, "basic": turn.basic, "match": turn.match, "motion": motion, "message": turn.message,
    }
    if turn.level is not None:
        body["level"] = turn.level
    if turn.exhausted:
        body["exhausted"] = list(turn.exhausted)
    if turn.satisfaction is not None:
        body["satisfaction"] = turn.satisfaction
    if turn.learned is not None:
        body["learned"] = turn.learned
    if turn.command is not None:
        body["command"] = turn.command
    return body


__all__ = ["Session", "Turn", "help_text", "motion_info", "turn_json", "SATISFACTION_RANGE"]
