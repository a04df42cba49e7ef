"""Leave-one-table-out measure of the NLU's statistical fallback (docs/nlu.md, round 8).

Run::

    .venv/bin/python benchmarks/nlu_fallback_loto.py cache  [--cache FILE]   # ~6 min: every verdict the fallback could cause
    .venv/bin/python benchmarks/nlu_fallback_loto.py study  [--cache FILE]   # seconds: nested LOTO, thresholds, tables
    .venv/bin/python benchmarks/nlu_fallback_loto.py confirm [--cache FILE]  # ~2 min: each held-out table end to end

``cache`` runs every row of ``tests/nlu/directions_dev*.tsv`` through a fresh shell exactly as
``benchmarks/nlu_directions.py`` does (same :func:`run_rows`, same :func:`score`), with the
fallback off (the grammar alone), and records which rows the fallback would be consulted on
(:func:`actorsh.nlu.fallback.would_ask`, seen inside the shell). For each such row it runs the
shell again once per possible answer (:data:`~actorsh.nlu.fallback.ACTIONS`), forced, and stores
the verdict: so a classifier's effect on any table is a look-up. For the *reverse* gate (the
grammar walks feeling X, the classifier is sure of feeling Y: ask "X or Y?" instead) it stores the
verdict of that question, scored by the same :func:`score` on the record the question gives.

``study`` trains the fallback (logistic regression) on six tables and applies it to the seventh, for each
of the seven. The threshold and the weight decay (``--l2``, a comma-separated list) for the
held-out table are chosen **inside the six training tables only** (nested: train on five, look at
the sixth, for each of the six), maximising ``Δunderstood − W·Δwrong`` (``--wrong-weight``,
default 5). It prints grammar alone and grammar +
fallback per table (understood / question / partial / wrong) and the totals.

Trained models are kept in ``FILE.models/`` beside the cache (``cache`` empties it; delete it by
hand after changing the features or the trainer).

``confirm`` checks the look-up against the real thing: for each held-out table it writes the
six-table model with its nested threshold and weight decay to a temporary file and runs the table through
``nlu_directions.run_rows`` with ``ACTORSH_NLU_FALLBACK`` pointing at it.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
from collections import Counter
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))
import nlu_directions as nd  # noqa: E402

from actorsh.nlu import fallback  # noqa: E402
from actorsh.nlu.fallback_train import label_of, read_table  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
DEFAULT_CACHE = Path(tempfile.gettempdir()) / "actorsh-nlu-fallback-cache.json"
VERDICTS = ("understood", "question", "partial", "wrong")
GRID = (0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99, 1.01)
"""Candidate thresholds (1.01: never act)."""


class _Forced:
    """A stand-in classifier: always ``label`` at posterior 1; remembers the lines it was asked about."""

    threshold = 0.0

    def __init__(self, label: str) -> None:
        self.label = label
        self.asked: list[str] = []

    def classify(self, normalized: str) -> tuple[str, float]:
        self.asked.append(normalized)
        return self.label, 1.0


def _run(row: nd.Row, stub: _Forced) -> tuple[str, dict[str, Any], dict[str, Any]]:
    """(verdict, record, record before) of one row with ``stub`` as the fallback."""
    saved = fallback.default_model
    fallback.default_model = lambda: stub  # type: ignore[assignment]
    try:
        home = tempfile.mkdtemp(prefix="actorsh-fb-")
        os.environ["ACTORSH_HOME"] = home
        from actorsh.cli import build_parser
        from actorsh.shell.main import build_shell

        args = build_parser().parse_args(["--script", "-", "--json", "--seed", "1", "--out", str(Path(home) / "o")])
        shell = build_shell(args)
        try:
            before = json.loads(json.dumps(shell.run_line("うきうき"), ensure_ascii=False))
            stub.asked.clear()
            record = json.loads(json.dumps(shell.run_line(row.text), ensure_ascii=False))
        finally:
            shell.close()
    finally:
        fallback.default_model = saved  # type: ignore[assignment]
    return nd.score(row, record, before)[0], record, before


def _ask_record(before: dict[str, Any], choices: tuple[str, ...]) -> dict[str, Any]:
    """The record of the reverse gate's question (no walk, the two feelings offered)."""
    return {"intent": "unknown", "choices": list(choices), "motion": before.get("motion"), "basic": before.get("basic"),
            "feedback": None, "intensity": 1.0}


def build_cache(path: Path) -> None:
    from actorsh.i18n import set_language

    set_language("ja")
    tables = sorted((REPO / "tests" / "nlu").glob("directions_dev*.tsv"))
    cache: dict[str, Any] = {"tables": {}}
    for table in tables:
        raw = {r["id"]: r for r in read_table(table)}
        rows = []
        for row in nd.read_rows(table):
            probe = _Forced("other")  # never acts: the grammar alone, and whether it was consulted
            verdict, record, before = _run(row, probe)
            entry: dict[str, Any] = {"id": row.id, "text": row.text, "label": label_of(raw[row.id]),
                                     "grammar": verdict, "asks": bool(probe.asked),
                                     "normalized": probe.asked[-1] if probe.asked else None,
                                     "intent": record.get("intent"), "basic": record.get("basic")}
            if probe.asked:
                entry["forced"] = {label: _run(row, _Forced(label))[0] for label in fallback.ACTIONS}
            elif record.get("intent") == "emotion" and record.get("basic") in fallback.BASICS and \
                    nd._presented(record, before):
                from actorsh.nlu.questions import ordered

                entry["reverse"] = {other: nd.score(row, _ask_record(before, ordered((record["basic"], other))),
                                                    before)[0]
                                    for other in fallback.BASICS if other != record["basic"]}
            rows.append(entry)
        cache["tables"][table.name] = rows
        print(f"{table.name}: {len(rows)} rows, {sum(r['asks'] for r in rows)} consulted", flush=True)
    path.write_text(json.dumps(cache, ensure_ascii=False), encoding="utf-8")


def _prepare(cache: dict[str, Any]) -> None:
    """Every row's training features (the parser's normalised text, grammar alone) and, for a
    row the fallback is consulted on, the grammar's own instruction (what the gate sees)."""
    from actorsh.corpus.lexicon import load_lexicon
    from actorsh.nlu.instruction import parse_instruction

    lexicon = load_lexicon()
    for rows in cache["tables"].values():
        for r in rows:
            alone = parse_instruction(r["text"], lexicon, trace=False, fallback=False)
            r["features"] = fallback.line_features(alone.normalized)
            if r["asks"]:
                r["instruction"] = alone


def _predict(model: fallback.FallbackModel, rows: Sequence[dict[str, Any]]) -> list[tuple[str, float]]:
    """The gate's view of each row: ``(label, posterior)`` where the fallback is consulted, for the
    reverse gate the best feeling elsewhere, ``("", 0)`` when it is not consulted at all."""
    out: list[tuple[str, float]] = []
    for r in rows:
        if r["asks"]:
            ins = r["instruction"]
            out.append(("", 0.0) if fallback.mixed_question(ins) else fallback.best_action(model, ins))
        elif "reverse" in r:
            prob = model.posterior(r["features"])
            best = int(prob.argmax())
            out.append((model.labels[best], float(prob[best])))
        else:
            out.append(("", 0.0))
    return out


def _outcome(r: dict[str, Any], pred: tuple[str, float], tau: float, tau_rev: float) -> str:
    label, p = pred
    if r["asks"]:
        return r["forced"][label] if label in fallback.ACTIONS and p >= tau else r["grammar"]
    if "reverse" in r and label.startswith("emotion:") and p >= tau_rev and label[8:] in r["reverse"]:
        return r["reverse"][label[8:]]
    return r["grammar"]


def _counts(rows: Sequence[dict[str, Any]], preds: Sequence[tuple[str, float]], tau: float,
            tau_rev: float) -> Counter[str]:
    return Counter(_outcome(r, p, tau, tau_rev) for r, p in zip(rows, preds))


_MODELS: dict[tuple[frozenset[str], tuple[tuple[str, Any], ...]], fallback.FallbackModel] = {}
MODEL_DIR: Path | None = None
"""Where the trained models are kept between runs (beside the cache; ``cache`` empties it)."""


def _train(tables: dict[str, list[dict[str, Any]]], names: Sequence[str], **kw: Any) -> fallback.FallbackModel:
    """The model trained on ``names``, as written to disk (float16 weights, like the shipped file);
    remembered, so the nested runs share their five-table models."""
    key = (frozenset(names), tuple(sorted(kw.items())))
    if key not in _MODELS:
        stem = "+".join(sorted(n.removeprefix("directions_").removesuffix(".tsv") for n in names))
        path = (MODEL_DIR or Path(tempfile.mkdtemp())) / f"{stem}-{'-'.join(f'{k}{v}' for k, v in sorted(kw.items()))}.npz"
        if not path.is_file():
            fallback.save(fallback.train([(r["features"], r["label"]) for n in sorted(names) for r in tables[n]],
                                         **kw), path)
        _MODELS[key] = fallback.load(path)
    return _MODELS[key]


def _choose(tables: dict[str, list[dict[str, Any]]], names: Sequence[str], weight: float, rev: bool,
            l2s: Sequence[float], **kw: Any) -> tuple[float, float, float]:
    """The thresholds and weight decay that maximise Δunderstood − weight·Δwrong over a LOTO
    inside ``names`` (ties keep the more cautious threshold, then the first ``l2``)."""
    best = (float("-inf"), 1.01, 1.01, l2s[0])
    for l2 in l2s:
        inner = []
        for held in names:
            model = _train(tables, [n for n in names if n != held], l2=l2, **kw)
            inner.append((tables[held], _predict(model, tables[held])))
        base = Counter(r["grammar"] for rows, _ in inner for r in rows)
        for tau in reversed(GRID):
            for tau_rev in (tuple(reversed(GRID)) if rev else (1.01,)):
                got = sum((_counts(rows, preds, tau, tau_rev) for rows, preds in inner), Counter())
                gain = (got["understood"] - base["understood"]) - weight * (got["wrong"] - base["wrong"])
                if gain > best[0] + 1e-9:
                    best = (gain, tau, tau_rev, l2)
    return best[1], best[2], best[3]


def _line(c: Counter[str], n: int) -> str:
    return f"{100 * c['understood'] / n:5.1f}% {c['question']:>3} {c['partial']:>3} {c['wrong']:>3}"


def study(cache: dict[str, Any], weight: float, rev: bool, l2s: Sequence[float], **kw: Any) -> dict[str, Any]:
    tables = cache["tables"]
    names = sorted(tables)
    totals: dict[str, Counter[str]] = {"grammar": Counter(), "fallback": Counter()}
    result: dict[str, Any] = {}
    curve: dict[float, Counter[str]] = {tau: Counter() for tau in GRID}
    print(f"{'table':<22}{'n':>5} {'asks':>5}  {'grammar u% q p w':>18}  {'+fallback u% q p w':>18}  tau  tau_rev l2")
    for held in names:
        others = [n for n in names if n != held]
        tau, tau_rev, l2 = _choose(tables, others, weight, rev, l2s, **kw)
        model = _train(tables, others, l2=l2, **kw)
        rows = tables[held]
        preds = _predict(model, rows)
        g = Counter(r["grammar"] for r in rows)
        f = _counts(rows, preds, tau, tau_rev)
        curve_preds = _predict(_train(tables, others, l2=l2s[-1], **kw), rows)
        for t in GRID:
            curve[t] += _counts(rows, curve_preds, t, 1.01)
        totals["grammar"] += g
        totals["fallback"] += f
        n = len(rows)
        print(f"{held:<22}{n:>5} {sum(r['asks'] for r in rows):>5}  {_line(g, n):>18}  {_line(f, n):>18}  "
              f"{tau:<5} {tau_rev if rev else '-':<5} {l2:g}")
        changed = [(r["id"], r["text"], r["grammar"], _outcome(r, p, tau, tau_rev), p[0], round(p[1], 3))
                   for r, p in zip(rows, preds) if _outcome(r, p, tau, tau_rev) != r["grammar"]]
        result[held] = {"n": n, "tau": tau, "tau_rev": tau_rev, "l2": l2, "grammar": dict(g), "fallback": dict(f),
                        "changed": changed}
    n = sum(len(v) for v in tables.values())
    for key in ("grammar", "fallback"):
        c = totals[key]
        print(f"{'all ' + key:<22}{n:>5}        {100 * c['understood'] / n:5.1f}% understood, {c['question']} questions, "
              f"{c['partial']} partial, {c['wrong']} wrong ({100 * c['wrong'] / n:.2f}%)")
    base = totals["grammar"]
    print(f"\none threshold for every held-out table (outer LOTO, l2 {l2s[-1]:g}; for reading the curve, not for choosing):")
    for t in GRID:
        c = curve[t]
        print(f"  tau {t:<7} understood {c['understood'] - base['understood']:+4d}  questions "
              f"{c['question'] - base['question']:+4d}  partial {c['partial'] - base['partial']:+4d}  "
              f"wrong {c['wrong'] - base['wrong']:+4d}")
    result["totals"] = {k: dict(v) for k, v in totals.items()}
    return result


def confirm(cache: dict[str, Any], weight: float, rev: bool, l2s: Sequence[float], **kw: Any) -> None:
    """Each held-out table end to end with its six-table model and nested threshold (``ACTORSH_NLU_FALLBACK``)."""
    from actorsh.i18n import set_language

    set_language("ja")
    tables = cache["tables"]
    names = sorted(tables)
    total: Counter[str] = Counter()
    for held in names:
        others = [n for n in names if n != held]
        tau, _, l2 = _choose(tables, others, weight, False, l2s, **kw)
        model = _train(tables, others, l2=l2, **kw)
        path = Path(tempfile.mkdtemp(prefix="actorsh-fb-model-")) / "model.npz"
        fallback.save(replace(model, threshold=min(tau, 1.01)), path)
        os.environ[fallback.ENV] = str(path)
        outcomes = nd.run_rows(nd.read_rows(REPO / "tests" / "nlu" / held), "うきうき", 1)
        c = Counter(o.verdict for o in outcomes)
        total += c
        n = len(outcomes)
        print(f"{held:<22} n={n:>4} tau={tau} l2={l2:g}: understood {100 * c['understood'] / n:5.1f}%  questions {c['question']:>3}"
              f"  partial {c['partial']:>3}  wrong {c['wrong']:>3}", flush=True)
        grammar = {r["id"]: r["grammar"] for r in tables[held]}
        for o in outcomes:
            if o.verdict != grammar[o.row.id]:
                print(f"    {grammar[o.row.id]} → {o.verdict:<10} {o.row.id} {o.row.text[:50]}")
    n = sum(total.values())
    print(f"all: understood {100 * total['understood'] / n:5.1f}%  questions {total['question']}  "
          f"partial {total['partial']}  wrong {total['wrong']} ({100 * total['wrong'] / n:.2f}%)")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("what", choices=("cache", "study", "confirm"))
    parser.add_argument("--cache", type=Path, default=DEFAULT_CACHE)
    parser.add_argument("--wrong-weight", type=float, default=5.0)
    parser.add_argument("--reverse", action="store_true", help="also the reverse gate (ask where the classifier disagrees)")
    parser.add_argument("--l2", default="1e-5,1e-6",
                        help="weight decays to choose from, comma-separated (nested, like the threshold)")
    parser.add_argument("--min-count", type=int, default=2)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    global MODEL_DIR
    MODEL_DIR = args.cache.with_suffix(".models")
    if args.what == "cache":
        shutil.rmtree(MODEL_DIR, ignore_errors=True)
        build_cache(args.cache)
        return 0
    cache = json.loads(args.cache.read_text(encoding="utf-8"))
    _prepare(cache)
    kw = {"min_count": args.min_count}
    l2s = [float(v) for v in args.l2.split(",")]
    if args.what == "study":
        result = study(cache, args.wrong_weight, args.reverse, l2s, **kw)
        if args.json:
            print(json.dumps(result, ensure_ascii=False))
    else:
        confirm(cache, args.wrong_weight, args.reverse, l2s, **kw)
    return 0


if __name__ == "__main__":
    sys.exit(main())
