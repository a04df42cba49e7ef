"""The shell's core: one input line in, one :class:`~actorsh.shell.turns.Turn` out. No terminal, no files.

:class:`Session` reads a line with the NLU (:func:`actorsh.nlu.instruction.parse_instruction`),
asks the search policy (:mod:`actorsh.shell.search`) for a walk and says what happened. It keeps
the little conversation state a person expects: a question waiting for its answer
(「『てくてく』は … のどれ？」 → 「1」; a new instruction instead is taken as that instruction;
an empty line cancels it), the satisfaction asked after 「決定」, the walks shown so far (for
「戻して」, 「二つ前に戻して」) and the gait changes of the search (:mod:`actorsh.shell.adjust`).
The REPL, the script runner and the tests all drive this same object; writing walks and logs is
the job of :class:`actorsh.shell.stage.Shell`.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, replace
from typing import Any, Callable

from actorsh.errors import ActorshError
from actorsh.i18n import tr
from actorsh.nlu.basics import BASICS, label, parse_basic_answer
from actorsh.nlu.instruction import Instruction, parse_instruction
from actorsh.nlu.questions import numbered
from actorsh.shell import explain
from actorsh.shell.explain import help_text
from actorsh.shell.adjust import Adjuster, at_bound_message
from actorsh.shell.history import History, Moment, Target
from actorsh.shell.search import Policy, SearchSpace, Step
from actorsh.shell.turns import Turn, motion_info, turn_json

SATISFACTION_RANGE = (1, 5)
"""満足度: 5 大変満足, 4 満足, 3 どちらとも言えない, 2 不満, 1 大変不満 (the paper's scale)."""

_TRAILING_DIGIT = re.compile(r"^(?P<head>.*?)[\s、,:：]*(?P<digit>[1-5])\s*[点。.!！]?$")
_SATISFACTION_ONLY = re.compile(r"^\s*(?P<digit>[1-5])\s*[点。.!！]?\s*$")


@dataclass
class _Pending:
    """A question waiting for the next line: which basic emotion, or how satisfied."""

    kind: str  # "basic" | "satisfaction"
    word: str | None = None
    choices: tuple[str, ...] = ()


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
        The person's learned words (:class:`~actorsh.nlu.user_lexicon.UserLexicon`); a learned
        answer is saved through it (an in-memory lexicon keeps it for the session only).
        ``None``: nothing is learned.
    parse
        The NLU (default :func:`~actorsh.nlu.instruction.parse_instruction`).
    gaits
        ``walk index → (generator parameters, seed)`` of the walks the policy presents, for
        ``adjust``; ``None``: the walks are clips that cannot be regenerated.
    """

    def __init__(self, space: SearchSpace, policy: Policy, lexicon: Any, user_lexicon: Any = None,
                 parse: Callable[..., Instruction] | None = None,
                 gaits: Callable[[int], Any] | None = None) -> None:
        self.space = space
        self.policy = policy
        self.lexicon = lexicon
        self.user_lexicon = user_lexicon
        self._parse = parse or parse_instruction
        self.adjuster = Adjuster(gaits, synthesising=callable(getattr(policy, "synthesised_walk", None)))
        self.line = 0
        self.turns = 0
        self.search = 0
        self.target: Target | None = None
        self.pending: _Pending | None = None
        self.history = History()
        self.shown: int | None = None
        self.offsets: dict[str, float] = {}
        self.settled = False  # the walk shown was accepted: a posture feeling now starts the next walk
        self.quit = False

    # ------------------------------------------------------------------ state for views
    @property
    def current(self) -> int | None:
        """The walk shown now (corpus index, or a synthesised index ≥ N)."""
        return self.shown

    @property
    def prompt_kind(self) -> str:
        """What the next line is expected to be: ``instruction`` ``basic`` ``satisfaction``."""
        return "instruction" if self.pending is None else self.pending.kind

    def describe(self, walk: int) -> dict[str, Any]:
        """``motion_info`` of a synthesised walk (adjusted here, or made by the policy)."""
        if self.adjuster.owns(walk):
            return self.adjuster.describe(walk, motion_info(self.space, self.adjuster.base(walk), self.policy))
        return motion_info(self.space, walk, self.policy)

    # ------------------------------------------------------------------ one line
    def handle(self, text: str) -> Turn:
        """Understand one line and act on it. Never raises for any input text."""
        self.line += 1
        text = text.rstrip("\r\n")
        pending, self.pending = self.pending, None
        if not text.strip():
            message = tr("質問を取り消しました。", "The question was cancelled.") if pending else ""
            return self._turn(text, "empty", message=message, counted=False, **self._target_fields())
        self.turns += 1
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
        if basic is None:  # not an answer: a new instruction (the question is dropped)
            return None
        if pending.choices and basic not in pending.choices:  # e.g. 喜び for 嬉しくない: ask again
            self.pending = pending
            return self._turn(text, "unknown", question=True, choices=pending.choices, message=tr(
                f"『{label(basic)}』は選べません。{numbered(pending.choices)} から選んでください。",
                f"{label(basic)} is not one of the choices; choose from {numbered(pending.choices)}."))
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
        if intent == "emotion" and (ins.basic is not None or ins.word in self.space.by_word):  # or a library label
            notes = [tr(f"『{ins.typo}』は『{ins.word}』と読みました。", f"Read “{ins.typo}” as “{ins.word}”.")] \
                if ins.typo else None
            if ins.match == "fallback" and ins.basic is not None:  # a guess says it is one
                notes = [tr(f"{label(ins.basic)}と推測しました。違ったら『違う』と言ってください。",
                            f"Guessed {label(ins.basic)}; say 『違う』 if it is not.")]
            return self._start(text, ins.word, ins.basic, ins.match, ins.intensity, adjust=dict(ins.adjust),
                               notes=notes)
        if intent == "emotion" and ins.negated:
            return self._negation(text, ins)
        if intent == "emotion":
            return self._degree(text, ins)
        if intent == "feedback":
            return self._feedback(text, ins)
        if intent == "accept":
            return self._accept(text, ins.score)
        if intent == "undo":
            return self._undo(text, ins.undo_steps or 1, feeling=None if ins.undo_steps else ins)
        if intent == "replay":
            return self._replay(text)
        if intent == "adjust" and (self.current is None or self.settled) and ins.basic is not None:
            # 「胸を張って」 before any walk, or after 決定: the posture's own feeling, with the posture
            return self._start(text, ins.word, ins.basic, ins.match, ins.intensity, adjust=dict(ins.adjust))
        if intent == "adjust":
            return self._adjust(text, dict(ins.adjust), intent="adjust", feedback=ins.feedback)
        if intent == "explain":
            return self._explain(text, ins)
        if intent == "command":
            if ins.command == "quit":
                self.quit = True
                return self._turn(text, "command", command="quit", message=tr("終わります。", "Bye."))
            return self._turn(text, "command", command=ins.command or "help", message=help_text())
        if intent == "empty":  # only control or format characters
            self.turns -= 1
            return self._turn(text, "empty", counted=False)
        return self._unknown(text, ins)

    # ------------------------------------------------------------------ intents
    def _start(self, text: str, word: str | None, basic: str | None, match: str | None, intensity: float, *,
               notes: list[str] | None = None, learned: str | None = None, reject_current: bool = False,
               intent: str = "emotion", feedback: str | None = None, adjust: dict[str, float] | None = None,
               negated: tuple[str, ...] = ()) -> Turn:
        if basic is None and word not in self.space.by_word:  # a library label needs no basic emotion
            return self._turn(text, "unknown", message=tr("どの気持ちか分かりませんでした。", "Which feeling is it?"))
        self._remember()
        step = self.policy.start(word, basic, intensity, reject_current=reject_current)
        if step.walk is None:
            self.history.forget_last()
            return self._turn(text, intent, feedback=feedback, word=word, basic=basic, match=match,
                              message=" ".join([*(notes or []), *step.messages]))
        self.search += 1
        self.target = Target(word, basic, match)
        self.offsets = {}
        messages = [*(notes or []), *step.messages]
        changes: dict[str, float] = {}
        if adjust and self.adjuster.can_adjust:
            self.offsets = self.adjuster.add_steps({}, adjust, step.walk)
            changes = dict(self.offsets)
        self.shown = self.adjuster.dress(step.walk, self.offsets)
        return self._turn(text, intent, feedback=feedback, word=word, basic=basic, match=match, walk=self.shown,
                          presented=True, level=step.level, exhausted=step.exhausted, learned=learned,
                          message=" ".join(messages), intensity=intensity, adjust=changes, negated=negated)

    def _feedback(self, text: str, ins: Instruction) -> Turn:
        kind = ins.feedback or "fine"
        if self.current is None:
            return self._turn(text, "feedback", feedback=kind, message=tr(
                "まだ歩行を見せていません。まず気持ちを教えてください（例：うきうき、とぼとぼ）。",
                "No walk has been shown yet. Tell a feeling first (e.g. うきうき, とぼとぼ)."))
        target = self.target
        if ins.negated and target is not None and target.basic in ins.excluded:  # 「楽しそうなのは違う」
            return replace(self._negation(text, ins), intent="feedback", feedback=kind)
        named = ins.basic is not None and (
            target is None or ins.basic != target.basic or (ins.word is not None and ins.word != target.word))
        if named:  # 「全然違う、もっと怒って」: the shown walk is wrong and the feeling is another
            return self._start(text, ins.word, ins.basic, ins.match, ins.intensity, reject_current=True,
                               intent="feedback", feedback=kind)
        self._remember()
        kinds = getattr(self.policy, "feedback_kinds", ("coarse", "medium", "fine"))
        move = kind if kind in kinds else "fine"  # refine: a policy without it takes its finest step
        step = self.policy.feedback(move, ins.intensity if ins.intensity != 1.0 else None)
        turn = self._moved(text, "feedback", step, feedback=kind, intensity=ins.intensity)
        return replace(turn, negated=tuple(ins.excluded)) if ins.negated else turn

    def _moved(self, text: str, intent: str, step: Step, *, feedback: str | None = None, extra: str = "",
               intensity: float = 1.0) -> Turn:
        messages = [*step.messages, *([extra] if extra else [])]
        if step.walk is None:
            self.history.forget_last()
            return self._turn(text, intent, feedback=feedback, **self._target_fields(), message=" ".join(messages))
        self.shown = self.adjuster.dress(step.walk, self.offsets)
        return self._turn(text, intent, feedback=feedback, **self._target_fields(), walk=self.shown, presented=True,
                          level=step.level, exhausted=step.exhausted, message=" ".join(messages),
                          intensity=intensity)

    def _degree(self, text: str, ins: Instruction) -> Turn:
        """「もっと」「控えめに」 alone: more or less of the current feeling."""
        if self.current is None or self.target is None:
            return self._turn(text, "unknown", message=tr(
                "どんな気持ちを強めたり弱めたりしますか？例：『もっと嬉しそうに』『少し悲しく』",
                "Which feeling should be stronger or weaker? e.g. 『もっと嬉しそうに』『少し悲しく』"))
        self._remember()
        step = self.policy.adjust(ins.intensity)
        more = ins.intensity > 1.0
        note = tr("もっと強めにします。" if more else "控えめにします。", "Stronger." if more else "Milder.")
        turn = self._moved(text, "emotion", step, intensity=ins.intensity)
        if ins.adjust and turn.presented:  # 「もっと大げさに、大股で」
            turn = self._adjust(text, dict(ins.adjust), intent="emotion", remember=False)
        return replace(turn, message=" ".join(m for m in (note, turn.message) if m))

    def _negation(self, text: str, ins: Instruction) -> Turn:
        """「悲しそうなのはやめて」: steer away from the feelings ruled out (DESIGN §3 negation)."""
        excluded = tuple(ins.excluded)
        names = "・".join(label(b) for b in excluded)
        if self.current is None or self.target is None:
            if ins.question:
                self.pending = _Pending("basic", ins.unknown_word, tuple(ins.choices) or BASICS)
            return self._turn(text, "unknown", message=ins.question or "", question=self.pending is not None,
                              negated=excluded, choices=tuple(ins.choices))
        if self.target.basic not in excluded:
            return self._turn(text, "emotion", **self._target_fields(), negated=excluded, message=tr(
                f"はい、{names}は入れません。今の{label(str(self.target.basic))}の歩き方のままにします。",
                f"Right, no {names}: the {label(str(self.target.basic))} walk stays."))
        basic = self._nearest_other(excluded)
        others = "『" + "』『".join(label(b) for b in BASICS if b not in excluded and b != basic) + "』"
        note = tr(f"{names}ではない歩き方にします（近いのは{label(basic)}）。違えば{others}などと言ってください。",
                  f"Not {names}: the nearest other feeling is {label(basic)}. Say {others} otherwise.")
        return self._start(text, None, basic, "answer", ins.intensity, notes=[note], reject_current=True,
                           negated=excluded)

    def _nearest_other(self, excluded: tuple[str, ...]) -> str:
        """The basic emotion of the walk nearest the shown one in the tree's leaf order, not ``excluded``."""
        space = self.space
        here = self.adjuster.base(self.current) if self.current is not None else 0
        rank = space.rank[here] if here < space.n_walks else 0
        order = space.leaf_order
        for distance in range(1, len(order)):
            for position in (rank - distance, rank + distance):
                if 0 <= position < len(order) and space.basics[order[position]] not in excluded:
                    return space.basics[order[position]]
        return next(b for b in BASICS if b not in excluded)

    def _adjust(self, text: str, steps: dict[str, float], *, intent: str, remember: bool = True,
                feedback: str | None = None) -> Turn:
        if self.current is None:
            return self._turn(text, intent, message=tr(
                "まだ歩行を見せていません。まず気持ちを教えてください。歩き方の調整はその歩行に加えます。",
                "No walk has been shown yet. Tell a feeling first; adjustments change the walk shown."))
        if not self.adjuster.can_adjust:
            return self._turn(text, intent, **self._target_fields(), message=tr(
                "ごめんなさい、取り込んだライブラリのクリップは作り直せないので、歩き方の細かい調整はできません。"
                "『全然違う』『ちょっと違う』や気持ちの言葉で近い歩行を探してください。",
                "Sorry: an imported library's clips cannot be regenerated, so the walk cannot be adjusted. "
                "Use 『全然違う』『ちょっと違う』 or a feeling word to find a nearer clip."))
        before = self.current
        offsets = self.adjuster.add_steps(self.offsets, steps, before)
        walk = self.adjuster.dress(before, offsets)
        applied = self.adjuster.applied(before, walk)
        if not applied:
            return self._turn(text, intent, **self._target_fields(), message=at_bound_message(steps))
        if remember:
            self._remember()
        self.offsets, self.shown = offsets, walk
        from actorsh.motion.params import SPEC_BY_NAME

        said = "、".join(f"{SPEC_BY_NAME[name].ja}を{'上げ' if delta > 0 else '下げ'}" for name, delta in applied.items())
        return self._turn(text, intent, **self._target_fields(), walk=walk, presented=True, adjust=applied,
                          feedback=feedback, message=tr(f"今の歩き方の{said}ました。", "Adjusted: " + ", ".join(
                              f"{name} {delta:+g}" for name, delta in applied.items()) + "."))

    def _accept(self, text: str, score: int | None) -> Turn:
        if self.current is None:
            return self._turn(text, "accept", message=tr(
                "まだ歩行を見せていません。まず気持ちを教えてください。", "No walk has been shown yet. Tell a feeling first."))
        accepted = getattr(self.policy, "accepted", None)  # optional hook: a policy may learn from it
        if callable(accepted):
            accepted()
        self.settled = True
        if score is None:
            self.pending = _Pending("satisfaction")
            message = tr("決定しました。満足度を 1〜5 で教えてください（5 大変満足 … 1 大変不満、省略可）。",
                         "Accepted. How satisfied are you, 1-5 (5 very … 1 not at all; optional)?")
        else:
            message = tr(f"決定しました（満足度 {score}）。", f"Accepted (satisfaction {score}).")
        return self._turn(text, "accept", satisfaction=score, **self._target_fields(), message=message,
                          question=score is None)

    def _undo(self, text: str, steps: int | str, feeling: Instruction | None = None) -> Turn:
        """Back ``steps`` walks (or to the first); with ``feeling`` (「さっきの悲しいやつに戻して」),
        back to the latest earlier walk searched with that feeling, or a polite line when none was."""
        earlier = self.history.walks()
        if feeling is not None and feeling.basic is not None:
            back = self.history.steps_to(feeling.basic, self.current)
            if back is None:  # the instruction was understood; there is no such walk to go back to
                name = label(feeling.basic)
                return self._turn(text, "undo", word=feeling.word, basic=feeling.basic, match=feeling.match,
                                  steps=None, message=tr(
                                      f"これまでに見せた歩行に{name}の歩き方はありません。今の歩行のままです。"
                                      f"{name}の歩き方を見るには『{feeling.word or name}』と言ってください。",
                                      f"No {name} walk has been shown so far; the walk stays. "
                                      f"Say 『{feeling.word or name}』 to see one."))
            steps = back
        if not earlier:  # never back to an empty stage: the only walk stays
            message = tr("これより前の歩行はありません。", "There is no earlier walk.") if self.current is not None \
                else tr("戻れる歩行がありません。", "There is nothing to go back to.")
            return self._turn(text, "undo", **self._target_fields(), message=message, steps=steps)
        wanted = earlier if steps == "first" else int(steps)
        moment = self.history.back(min(wanted, earlier))
        self.policy.restore(moment.state)
        self.shown, self.target, self.search, self.offsets = moment.shown, moment.target, moment.search, dict(moment.offsets)
        if feeling is not None and self.target is not None and self.target.basic == feeling.basic:
            name = label(str(feeling.basic))
            message = tr(f"{steps}つ前の{name}の歩行に戻りました。", f"Back to the {name} walk, {steps} back.")
        elif steps == "first":
            message = tr("最初の歩行に戻りました。", "Back to the first walk.")
        elif wanted > earlier:
            message = tr(f"{earlier}つ前までしか戻れないので、いちばん前の歩行に戻りました。",
                         f"Only {earlier} walk(s) back are possible; back to the earliest.")
        else:
            message = tr("一つ前の歩行に戻りました。" if wanted == 1 else f"{wanted}つ前の歩行に戻りました。",
                         "Back to the previous walk." if wanted == 1 else f"Back {wanted} walks.")
        return self._turn(text, "undo", **self._target_fields(), walk=self.shown, presented=True, message=message,
                          steps=steps)

    def _replay(self, text: str) -> Turn:
        if self.current is None:
            return self._turn(text, "replay", message=tr("まだ歩行を見せていません。", "No walk has been shown yet."))
        return self._turn(text, "replay", **self._target_fields(), walk=self.current, presented=True,
                          message=tr("もう一度見せます。", "Showing it again."))

    def _explain(self, text: str, ins: Instruction) -> Turn:
        def parse(word: str) -> Instruction:
            return self._parse(word, self.lexicon, self.user_lexicon, trace=False)

        info = None if self.current is None else motion_info(self.space, self.current, self)
        message, word, basic = explain.answer(ins.query, text, parse, self.lexicon, info)
        return self._turn(text, "explain", word=word, basic=basic, match=None, message=message)

    def _unknown(self, text: str, ins: Instruction) -> Turn:
        if ins.choices and ins.reply == "word":
            self.pending = _Pending("basic", ins.unknown_word, tuple(ins.choices))
        message = ins.question or tr("よく分かりませんでした。『ヘルプ』で使い方を表示します。",
                                     "I did not understand that; type 『help』 for how to use the shell.")
        return self._turn(text, "unknown", message=message, question=self.pending is not None,
                          choices=tuple(ins.choices) if self.pending is not None else ())

    # ------------------------------------------------------------------ helpers
    def _accept_with_score(self, text: str) -> int | None:
        """``決定 4`` / ``いいね、5`` → 4 / 5 when the part before the digit is an acceptance."""
        found = _TRAILING_DIGIT.match(unicodedata.normalize("NFKC", text).strip())
        if found is None or not found["head"].strip():
            return None
        head = self._parse(found["head"], self.lexicon, self.user_lexicon, trace=False)
        return int(found["digit"]) if head.intent == "accept" else None

    def _remember(self) -> None:
        self.history.remember(Moment(self.policy.snapshot(), self.shown, self.target, self.search, dict(self.offsets)))

    def _target_fields(self) -> dict[str, Any]:
        if self.target is None:
            return {}
        return {"word": self.target.word, "basic": self.target.basic, "match": self.target.match}

    def _turn(self, text: str, intent: str, **fields: Any) -> Turn:
        fields.setdefault("walk", self.current)
        if fields.get("presented"):
            self.settled = False
        return Turn(line=self.line, text=text, intent=intent, search=self.search, **fields)


__all__ = ["Session", "Turn", "help_text", "motion_info", "turn_json", "SATISFACTION_RANGE"]

