"""How well the shell understands realistic directions: accuracy per kind, questions, wrong answers.

Run::

    .venv/bin/python benchmarks/nlu_directions.py [FILE.tsv ...] [--first うきうき] [--seed 1] [--json]
    .venv/bin/python benchmarks/nlu_directions.py --all [/work/blind2/directions_dev2_levels.tsv]

``FILE.tsv`` defaults to ``tests/nlu/directions_dev.tsv``; ``--all`` scores every table
``tests/nlu/directions_dev*.tsv`` (dev, dev3) and any FILE.tsv given, each on its own, and ends
with one summary line per table (columns
``id kind text intent basic feedback degree adjust note``, tab-separated; its README is the
one beside the blind set). Each line is run through a fresh shell assembled exactly as
``actorsh --script - --json --seed 1`` assembles it (:func:`actorsh.shell.main.build_shell`,
:meth:`actorsh.shell.stage.Shell.run_line`, in-process) **after one walk is shown**: the
script is ``--first`` (default 「うきうき」, a joy walk) and then the line; the second JSON
object is scored. A temporary ``ACTORSH_HOME`` keeps the person's lexicon empty.

Scoring (one outcome per line)
------------------------------
*understood*
    The intent is right and, where the table gives them:

    * ``basic`` — the JSON ``basic``; ``-`` means "keep the current emotion" (the first
      walk's, or none); ``not:X`` means X is in the JSON ``negated`` list and the line shows
      no walk of X (``basic`` is another emotion or the current one is kept);
      ``mixed:X+Y`` means the line asks which emotion, offering exactly {X, Y} (``choices``);
    * ``feedback`` — the JSON ``feedback`` level;
    * ``degree`` — ``more``: JSON ``intensity`` > 1, ``less``: < 1;
    * ``adjust`` — every ``param±`` is in the JSON ``adjust`` object with that sign
      (``stride`` is the generator's ``walk_ratio``: longer steps at the same speed; the plain
      names of :data:`PARAM_ALIASES` — ``posture`` ``head`` ``bounce`` ``sway`` ``knee_bend`` —
      are read as the generator parameters that carry them; items comma- or space-separated);
    * ``note`` ``count=N`` (undo) — the JSON ``steps`` is N (``first``: ``"first"``);
      ``score=N`` (accept) — the JSON ``satisfaction`` is N.

    Intents: ``emotion`` lines whose table basic is an emotion also accept ``feedback`` with
    that basic (「全然違う、もっと怒って」 is both), and ``emotion`` lines of the current feeling
    (basic ``-``) whose ``feedback`` column is filled — the multi-part convention: "the feedback
    part goes in its columns" — accept ``feedback`` at that level with the degree asked
    (「方向性はいい、もう少し控えめに」 is both); ``unknown`` lines (out of scope, chit-chat,
    nonsense) need ``intent: unknown``, no walk and no question about a word (``choices``
    empty).
*question*
    Not understood, not wrong: the line asked a clarifying question (``choices``) or
    answered with a prompt and did nothing (intent ``unknown``, ``explain``, help, no walk).
    On a line whose note starts with ``ambiguous:`` a question counts as understood.
*partial*
    Not understood, not wrong: the right intent and emotion, but a detail missing (no degree,
    a parameter missing, an undo count or a score not taken).
*wrong*
    Anything else: a walk of the wrong emotion, a wrong intent that acts (feedback taken as
    accept, an undo taken as a walk …), a degree or parameter in the wrong direction, a walk
    or an action on a line that asked for none.

Ambiguous lines (note ``ambiguous: …``) also accept every alternative their note names:
basic emotions (``joy`` ``sad`` ``angry`` ``fear``), intents (``accept`` ``undo`` ``explain``
``feedback`` ``adjust`` ``emotion``, ``help``/``quit`` as commands, ``chitchat``/``unknown``),
feedback levels, ``degree more|less`` (also as an ``emotion`` line keeping the current feeling with
that degree), ``param±``, ``count=N``. The note is read from the word ``ambiguous`` on, so it may
follow another item (``count=1; ambiguous: feedback medium``). Every ``must not X`` item (several
allowed) forbids a reading and makes the line wrong when shown: a walk of that basic, that intent,
that feedback level or that ``param±`` change.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import re
import sys
import tempfile
from collections import Counter, defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

REPO = Path(__file__).resolve().parents[1]
DEFAULT_FILE = REPO / "tests" / "nlu" / "directions_dev.tsv"
BASICS = ("joy", "sad", "angry", "fear")
ACTING = frozenset({"emotion", "feedback", "accept", "undo", "replay", "adjust"})
PARAM_ALIASES: dict[str, tuple[tuple[str, int], ...]] = {
    # a table's plain name → the generator parameters that carry it, with the sign that means "+"
    "stride": (("walk_ratio", 1),),
    "posture": (("trunk_lean", -1), ("shoulder_forward", -1)),  # + = upright
    "head": (("head_pitch", -1),),  # + = up (head_pitch + is looking down)
    "bounce": (("vertical_bounce", 1),),
    "sway": (("lateral_sway", 1),),
    "knee_bend": (("knee_crouch", 1),),
}
"""Plain parameter names a table may use (a blind writer's ``posture+``), as generator parameters."""


def _generator_terms(name: str, sign: str) -> tuple[tuple[str, str], ...]:
    """``(parameter, sign)`` readings of a table's ``name±`` (any one of them satisfies it)."""
    flip = {"+": "-", "-": "+"}
    return tuple((param, sign if direction > 0 else flip[sign])
                 for param, direction in PARAM_ALIASES.get(name, ((name, 1),)))
_INTENT_WORDS = {
    "accept": ("accept", None), "undo": ("undo", None), "explain": ("explain", None),
    "feedback": ("feedback", None), "adjust": ("adjust", None), "emotion": ("emotion", None),
    "replay": ("replay", None), "help": ("command", "help"), "quit": ("command", "quit"),
    "chitchat": ("unknown", None), "unknown": ("unknown", None),
}


@dataclass(frozen=True)
class Row:
    """One direction of the table."""

    id: str
    kind: str
    text: str
    intent: str
    basic: str
    feedback: str
    degree: str
    adjust: str
    note: str

    @property
    def ambiguous(self) -> bool:
        # also after another note item: 「count=1; ambiguous: feedback medium」
        return re.search(r"(^|[;,]\s*)ambiguous", self.note.strip().lower()) is not None


@dataclass
class Outcome:
    row: Row
    verdict: str  # understood | question | partial | wrong
    record: dict[str, Any]
    why: str = ""


@dataclass
class Alternatives:
    """What an ambiguous line's note also accepts."""

    basics: set[str] = field(default_factory=set)
    intents: set[tuple[str, str | None]] = field(default_factory=set)
    feedback: set[str] = field(default_factory=set)
    degrees: set[str] = field(default_factory=set)
    params: set[tuple[str, str]] = field(default_factory=set)
    counts: set[str] = field(default_factory=set)


def read_rows(path: Path) -> list[Row]:
    """The table's rows (the header names the columns)."""
    with path.open(encoding="utf-8", newline="") as handle:
        reader = csv.DictReader(handle, delimiter="\t", quoting=csv.QUOTE_NONE)
        return [Row(**{k: (v or "").strip() for k, v in raw.items() if k in Row.__dataclass_fields__})
                for raw in reader if raw.get("id") and not raw["id"].startswith("#")]


def alternatives(note: str) -> Alternatives:
    """Alternatives named in an ``ambiguous:`` note (see the module docstring)."""
    alt = Alternatives()
    # only what follows "ambiguous" (a count=/score= item before it is the reading wanted)
    note = note[note.lower().find("ambiguous"):] if "ambiguous" in note.lower() else note
    alt.counts.update(re.findall(r"\bcount=(\w+)", note))
    text = re.sub(r"must\s+not\s+[^;,]*", " ", note, flags=re.IGNORECASE).lower()
    words = re.findall(r"[a-z_]+[+-]?", text)
    for i, word in enumerate(words):
        bare = word.rstrip("+-")
        if bare in BASICS:
            alt.basics.add(bare)
        if bare in _INTENT_WORDS:
            alt.intents.add(_INTENT_WORDS[bare])
        if bare in ("coarse", "medium", "fine", "refine"):
            alt.feedback.add(bare)
            alt.intents.add(("feedback", None))
        if bare in ("more", "less") and i > 0 and words[i - 1] == "degree":
            alt.degrees.add(bare)
        if word.endswith(("+", "-")) and "_" in bare or bare in ("speed", "regularity", "glance", *PARAM_ALIASES):
            if word.endswith(("+", "-")):
                alt.params.update(_generator_terms(bare, word[-1]))
                alt.intents.add(("adjust", None))
    return alt


def forbidden(note: str) -> list[str]:
    """The readings a note forbids (``must not X``; several items allowed), lower-cased."""
    return [item.strip().lower() for item in
            re.findall(r"must\s+not\s+([^;,]+)", note, flags=re.IGNORECASE)]


def _breaks(item: str, record: dict[str, Any], presented: bool) -> bool:
    """Whether the record shows the reading ``item`` (one ``must not`` item) forbids."""
    words = re.findall(r"[a-z_:]+[+-]?", item)
    basics = [w for w in words if w in BASICS]
    if basics:  # 「must not sad」「must not emotion joy」: no walk of that feeling
        return presented and record.get("basic") in basics
    for word in words:
        bare = word.rstrip("+-")
        if word.endswith(("+", "-")) and bare not in ("not",):
            changes = record.get("adjust") or {}
            return any(name in changes and (changes[name] > 0) == (sign == "+")
                       for name, sign in _generator_terms(bare, word[-1]))
        if bare in ("coarse", "medium", "fine", "refine"):
            return record.get("feedback") == bare
        if bare in _INTENT_WORDS:
            intent, command = _INTENT_WORDS[bare]
            return record.get("intent") == intent and (command is None or record.get("command") == command)
    return False  # a form this reader does not know (not:joy) forbids nothing it can check


def note_value(note: str, key: str) -> str | None:
    found = re.search(rf"\b{key}=(\w+)", note)
    return found.group(1) if found else None


def _asked(record: dict[str, Any]) -> bool:
    return bool(record.get("choices"))


def _presented(record: dict[str, Any], before: dict[str, Any]) -> bool:
    motion, old = record.get("motion"), before.get("motion")
    return bool(motion) and (not old or motion.get("bvh") != old.get("bvh"))


def _degree_ok(record: dict[str, Any], want: str) -> bool | None:
    """True / False (wrong direction) / None (no degree)."""
    value = float(record.get("intensity") or 1.0)
    if value == 1.0:
        return None
    return (value > 1.0) == (want == "more")


def _params(spec: str) -> list[tuple[str, tuple[tuple[str, str], ...]]]:
    """The ``adjust`` cell (``name±`` items, comma- or space-separated) as (item, its readings)."""
    return [(item, _generator_terms(item[:-1], item[-1]))
            for item in re.split(r"[,\s]+", spec.strip()) if item and item != "-"]


def score(row: Row, record: dict[str, Any], before: dict[str, Any]) -> tuple[str, str]:
    """(verdict, why) for one line (module docstring)."""
    alt = alternatives(row.note) if row.ambiguous else Alternatives()
    intent, command = record.get("intent"), record.get("command")
    presented = _presented(record, before)
    asked = _asked(record)
    current = before.get("basic")
    expected_intent = row.intent
    got = (intent, command if intent == "command" else None)

    def intent_ok() -> bool:
        if expected_intent == "command":
            want = (row.note.split(";")[0].replace("ambiguous:", "").strip().split() or [""])[0]
            if want in ("help", "quit") and command != want:
                return (got in alt.intents)
            return intent == "command" or got in alt.intents
        if intent == expected_intent or got in alt.intents or (intent, None) in alt.intents:
            return True
        if intent == "emotion" and alt.basics and record.get("basic") in alt.basics:
            return True  # the note names this feeling as the other reading (胸を張って: pride/joy)
        if intent == "emotion" and record.get("basic") in (current, None) and \
                any(_degree_ok(record, d) for d in alt.degrees):
            return True  # 「ambiguous: degree more」: the current feeling, more, is the other reading
        if expected_intent == "emotion" and intent == "feedback" and row.basic == "-" \
                and row.feedback not in ("", "-"):
            return True  # a multi-part line (「方向性はいい、もう少し控えめに」): the verdict it names, with the degree
        return expected_intent == "emotion" and intent == "feedback" and row.basic in BASICS and \
            record.get("basic") == row.basic

    def nothing_done() -> bool:
        return not presented and (intent in ("unknown", "explain", "empty") or
                                  (intent == "command" and command == "help"))

    # mixed feelings: the question offering both
    if row.basic.startswith("mixed:"):
        wanted = set(row.basic[6:].split("+"))
        if asked and set(record["choices"]) == wanted:
            return "understood", ""
        if presented and record.get("basic") not in wanted:
            return "wrong", f"walk of {record.get('basic')}"
        if presented:
            return "partial", "one of the mixed feelings, without asking"
        return "question", "asked" if asked else "no action"

    broken = [item for item in forbidden(row.note) if _breaks(item, record, presented)]
    if broken:
        return "wrong", "must not " + ", ".join(broken)

    if not intent_ok():
        if asked or nothing_done():
            if row.ambiguous and asked:
                return "understood", "question on an ambiguous line"
            if expected_intent == "unknown" and asked:
                return "question", "asked about a fragment"
            return "question", f"{intent}{'/' + command if command else ''}"
        return "wrong", f"intent {intent}{'/' + command if command else ''}"

    if expected_intent == "unknown" and intent == "unknown":
        if presented:
            return "wrong", "a walk"
        if asked:
            return "question", "asked about a fragment"
        return "understood", ""

    problems: list[str] = []
    partial: list[str] = []
    basic = record.get("basic")
    if row.basic in BASICS:
        if basic != row.basic and basic not in alt.basics:
            if basic is None and not presented:
                partial.append("no emotion")
            else:
                problems.append(f"basic {basic}")
    elif row.basic.startswith("not:"):
        negated = row.basic[4:]
        shown = record.get("motion") or {}
        if presented and (basic == negated or shown.get("basic") == negated):
            problems.append(f"walk of {negated}")
        elif negated not in (record.get("negated") or []):
            partial.append(f"{negated} not seen as negated")
    elif row.basic == "-" and (intent == "emotion" or (expected_intent == "emotion" and intent == "feedback")):
        if basic not in (current, None) and basic not in alt.basics:
            problems.append(f"basic {basic} (keep {current})")
    if row.feedback not in ("", "-"):
        got_fb = record.get("feedback")
        if got_fb != row.feedback and got_fb not in alt.feedback:
            if intent == "feedback" or got_fb:
                problems.append(f"feedback {got_fb}")
    if row.degree in ("more", "less"):
        ok = _degree_ok(record, row.degree)
        if ok is False and not any(_degree_ok(record, d) for d in alt.degrees):
            problems.append(f"degree {record.get('intensity')}")
        elif ok is None:
            partial.append("no degree")
    want_params = _params(row.adjust)
    if want_params and intent == "adjust":
        changes = record.get("adjust") or {}
        for item, readings in want_params:
            seen = [(name, sign, changes[name]) for name, sign in readings if name in changes]
            if not seen:
                partial.append(f"{item} unchanged")
            elif not any((value > 0) == (sign == "+") for _, sign, value in seen):
                problems.append(", ".join(f"{name} {value:+g}" for name, _, value in seen))
    count = note_value(row.note, "count") if expected_intent == "undo" else None
    if count is not None and intent == "undo" and str(record.get("steps")) != count \
            and str(record.get("steps")) not in alt.counts:
        partial.append(f"steps {record.get('steps')} (want {count})")
    wanted_score = note_value(row.note, "score") if expected_intent == "accept" else None
    if wanted_score is not None and intent == "accept" and str(record.get("satisfaction")) != wanted_score:
        if not row.ambiguous:
            partial.append(f"satisfaction {record.get('satisfaction')} (want {wanted_score})")
    if problems:
        return "wrong", "; ".join(problems)
    if partial:
        return "partial", "; ".join(partial)
    return "understood", ""


def run_rows(rows: list[Row], first: str, seed: int) -> list[Outcome]:
    """Each row through a fresh shell, after ``first``."""
    home = tempfile.mkdtemp(prefix="actorsh-nlu-bench-")
    os.environ["ACTORSH_HOME"] = home
    from actorsh.cli import build_parser
    from actorsh.i18n import set_language
    from actorsh.shell.main import build_shell

    set_language("ja")
    parser = build_parser()
    outcomes = []
    for number, row in enumerate(rows):
        out = Path(home) / "out" / f"{number:04d}"
        args = parser.parse_args(["--script", "-", "--json", "--seed", str(seed), "--out", str(out)])
        shell = build_shell(args)
        try:
            before = json.loads(json.dumps(shell.run_line(first), ensure_ascii=False))
            record = json.loads(json.dumps(shell.run_line(row.text), ensure_ascii=False))
        finally:
            shell.close()
        verdict, why = score(row, record, before)
        outcomes.append(Outcome(row, verdict, record, why))
    return outcomes


def _answer(record: dict[str, Any]) -> str:
    bits = [str(record.get("intent"))]
    for key in ("command", "feedback", "basic"):
        if record.get(key):
            bits.append(f"{key}={record[key]}")
    if record.get("intensity", 1.0) != 1.0:
        bits.append(f"intensity={record['intensity']}")
    for key in ("negated", "choices", "adjust", "steps", "satisfaction"):
        if record.get(key) not in (None, [], {}):
            bits.append(f"{key}={json.dumps(record[key], ensure_ascii=False)}")
    return " ".join(bits)


def report(outcomes: list[Outcome], out: Any = sys.stdout) -> dict[str, Any]:
    """Print the per-kind table, the questions and the wrong answers; return the numbers."""
    by_kind: dict[str, Counter[str]] = defaultdict(Counter)
    for o in outcomes:
        by_kind[o.row.kind][o.verdict] += 1
    total: Counter[str] = Counter(o.verdict for o in outcomes)
    n = len(outcomes)
    width = max(len(k) for k in [*by_kind, "kind"]) + 2
    print(f"{'kind':<{width}}{'n':>4} {'understood':>11} {'question':>9} {'partial':>8} {'wrong':>6}", file=out)
    for kind in sorted(by_kind):
        c = by_kind[kind]
        m = sum(c.values())
        print(f"{kind:<{width}}{m:>4} {c['understood']:>4} {100 * c['understood'] / m:5.1f}% {c['question']:>9} "
              f"{c['partial']:>8} {c['wrong']:>6}", file=out)
    print(f"{'all':<{width}}{n:>4} {total['understood']:>4} {100 * total['understood'] / n:5.1f}% "
          f"{total['question']:>9} {total['partial']:>8} {total['wrong']:>6}   wrong {100 * total['wrong'] / n:.1f}%",
          file=out)
    for verdict in ("question", "partial", "wrong"):
        items = [o for o in outcomes if o.verdict == verdict]
        if items:
            print(f"\n{verdict} ({len(items)}):", file=out)
            for o in items:
                message = (o.record.get("message") or "").replace("\n", " ")[:70]
                print(f"  {o.row.id} [{o.row.kind}] {o.row.text}  → {_answer(o.record)}  ({o.why}) «{message}»",
                      file=out)
    return {"n": n, **{k: total[k] for k in ("understood", "question", "partial", "wrong")},
            "by_kind": {k: dict(v) for k, v in by_kind.items()}}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("files", nargs="*", type=Path, default=[])
    parser.add_argument("--all", action="store_true",
                        help="every development table tests/nlu/directions_dev*.tsv (and FILE.tsv given), "
                             "each scored on its own, then a summary line per table")
    parser.add_argument("--first", default="うきうき", help="the line that shows the first walk")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--json", action="store_true", help="print the numbers as JSON at the end")
    args = parser.parse_args(argv)
    if not args.all:
        rows = [row for path in (args.files or [DEFAULT_FILE]) for row in read_rows(path)]
        numbers = report(run_rows(rows, args.first, args.seed))
        if args.json:
            print(json.dumps(numbers, ensure_ascii=False))
        return 0
    tables = sorted(DEFAULT_FILE.parent.glob("directions_dev*.tsv")) + list(args.files)
    summary: dict[str, dict[str, Any]] = {}
    for path in tables:
        print(f"\n=== {path.name} ===")
        summary[path.name] = report(run_rows(read_rows(path), args.first, args.seed))
    print("\nsummary")
    for name, numbers in summary.items():
        n = numbers["n"]
        print(f"  {name:<34} n={n:>4}  understood {100 * numbers['understood'] / n:5.1f}%  "
              f"questions {numbers['question']:>3}  partial {numbers['partial']:>3}  "
              f"wrong {numbers['wrong']:>3} ({100 * numbers['wrong'] / n:.1f}%)")
    if args.json:
        print(json.dumps(summary, ensure_ascii=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
