"""A statistical fallback for the lines the grammar would only ask about (issue 15, round 8).

The grammar (:mod:`~actorsh.nlu.instruction`) never guesses: a line it cannot read gets a question
(「『ぴえん』という言葉はまだ知りません…」) or the general prompt. This module holds a small
multinomial logistic-regression classifier over the line — character 1–3-grams of the normalised text and
the UniDic lemmas — trained on the development tables (:mod:`~actorsh.nlu.fallback_train`). It is
consulted **only** where the grammar would ask (:func:`would_ask`), and its answer replaces the
question **only** when its posterior reaches the model's threshold; otherwise the question stands.

The model is a data file (``data/nlu_fallback.npz``), loaded at the first consultation.
``ACTORSH_NLU_FALLBACK=off`` turns the fallback off; ``ACTORSH_NLU_FALLBACK=PATH`` uses another
model file (leave-one-table-out runs, ``benchmarks/nlu_fallback_loto.py``).
"""

from __future__ import annotations

import os
import tempfile
import unicodedata
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from actorsh.paths import DATA_DIR

if TYPE_CHECKING:
    from actorsh.nlu.instruction import Instruction

MODEL_FILE = "nlu_fallback.npz"
MODEL_PATH = DATA_DIR / MODEL_FILE
ENV = "ACTORSH_NLU_FALLBACK"

BASICS = ("joy", "sad", "angry", "fear")
ACTIONS = (
    *(f"emotion:{b}" for b in BASICS), "degree:more", "degree:less",
    *(f"feedback:{level}" for level in ("coarse", "medium", "fine", "refine")),
    "accept", "undo", "replay",
)
"""The answers the fallback can give in place of a question. ``unknown`` (not a direction: small
talk, nonsense) and ``other`` (a gait change, a question, a command, a mixed or negated feeling)
are classes it learns but never acts on: they only veto — the grammar's question stands (a
question about a word the person answers teaches that word; "I don't understand" teaches nothing)."""
LABELS = (*ACTIONS, "unknown", "other")

ASKING_REPLIES = frozenset({"word", "prompt", "degree"})
"""Replies of an ``unknown`` line that are a question or "I don't understand": a word nobody
knows (or which feeling), nothing readable, a degree without a feeling. Small talk (``chitchat``),
another action (``scope``) and a line too long are the grammar's own decision and stay."""

_DEGREE = {"degree:more": 1.3, "degree:less": 0.7}
"""The factors of もっと and 控えめ (``lexicon/degrees.tsv``)."""
_PUNCT = frozenset("、。，．,.!！?？…・「」『』()（）〜~ 　")


# ------------------------------------------------------------------ features
def features(normalized: str, lemmas: Iterable[str]) -> list[str]:
    """The line's features: character 1–3-grams of the normalised text (punctuation as a
    boundary ``|``), and its lemmas.

    Parameters
    ----------
    normalized
        The parser's normalised kana text (:attr:`Instruction.normalized`).
    lemmas
        The UniDic lemmas (or surfaces) of its tokens, in order.

    Returns
    -------
    list of str
        Distinct features, in first-seen order (a line counts each once).
    """
    text = unicodedata.normalize("NFKC", normalized).lower()
    chars = "".join("|" if c in _PUNCT else c for c in text).strip("|")
    padded = f"^{chars}$"
    found: dict[str, None] = {}
    for n in (1, 2, 3):
        for i in range(len(padded) - n + 1):
            gram = padded[i:i + n]
            if gram not in ("^", "$", "|"):
                found[f"c:{gram}"] = None
    for lemma in lemmas:
        if lemma and lemma not in _PUNCT:
            found[f"l:{lemma}"] = None
    return list(found)


def line_features(normalized: str) -> list[str]:
    """:func:`features` of a normalised line, tokenised here (the one place that tokenises for it)."""
    from actorsh.nlu.tokenize import tokenize

    return features(normalized, ((t.lemma or t.surface) for t in tokenize(normalized)))


# ------------------------------------------------------------------ the model
@dataclass(frozen=True)
class FallbackModel:
    """A multinomial logistic-regression classifier over binary line features.

    A line's input is its known features, each ``1/√k`` (``k`` features known), so that long and
    short lines weigh alike.

    Attributes
    ----------
    labels
        Class names (:data:`LABELS`), shape ``(C,)``.
    vocab
        Feature → row of :attr:`weights`.
    weights
        ``(V, C)`` feature weights.
    bias
        ``(C,)`` class biases.
    threshold
        The posterior the best action needs before it replaces a question.
    tables
        SHA-256 of the training tables' bytes (``fallback_train.tables_digest``): shows when the
        shipped file is older than the tables.
    """

    labels: tuple[str, ...]
    vocab: dict[str, int]
    weights: np.ndarray
    bias: np.ndarray
    threshold: float
    tables: str = ""

    def posterior(self, feats: Sequence[str]) -> np.ndarray:
        """``(C,)`` posterior of the classes for one line's features (unknown features ignored)."""
        rows = sorted({self.vocab[f] for f in feats if f in self.vocab})
        scores = self.bias.astype(np.float64).copy()
        if rows:
            scores += self.weights[rows].astype(np.float64).sum(axis=0) / np.sqrt(len(rows))
        scores -= scores.max()
        prob = np.exp(scores)
        return prob / prob.sum()

    def classify(self, normalized: str) -> np.ndarray:
        """:meth:`posterior` of a normalised line."""
        return self.posterior(line_features(normalized))


class Classifier(Protocol):
    labels: tuple[str, ...]
    threshold: float

    def classify(self, normalized: str) -> np.ndarray: ...


def _design(examples: Sequence[tuple[Sequence[str], str]], vocab: dict[str, int]) -> np.ndarray:
    """``(N, V)`` inputs: each line's known features at ``1/√k``."""
    inputs = np.zeros((len(examples), len(vocab)), dtype=np.float64)
    for i, (feats, _) in enumerate(examples):
        rows = sorted({vocab[f] for f in feats if f in vocab})
        if rows:
            inputs[i, rows] = 1.0 / np.sqrt(len(rows))
    return inputs


def train(examples: Sequence[tuple[Sequence[str], str]], *, l2: float = 1e-6, min_count: int = 2,
          iterations: int = 300, step: float = 0.05, threshold: float = 0.95, tables: str = "") -> FallbackModel:
    """Fit the classifier: softmax cross-entropy + ``l2``, full-batch Adam from zero weights
    (deterministic: classes in :data:`LABELS` order, features sorted, no random start).

    Parameters
    ----------
    examples
        ``(features, label)`` per line; labels from :data:`LABELS`.
    l2
        Weight decay (the gradient's ``l2 · W``).
    min_count
        Features seen on fewer lines are dropped (a line's own spelling teaches nothing).
    iterations, step
        Adam's full-batch steps and step size.
    threshold, tables
        Stored with the model (:class:`FallbackModel`).
    """
    labels = LABELS
    counts: dict[str, int] = {}
    for feats, _ in examples:
        for f in set(feats):
            counts[f] = counts.get(f, 0) + 1
    vocab = {f: i for i, f in enumerate(sorted(f for f, n in counts.items() if n >= min_count))}
    inputs = _design(examples, vocab)
    targets = np.eye(len(labels))[[labels.index(label) for _, label in examples]]
    weights = np.zeros((len(vocab), len(labels)))
    bias = np.zeros(len(labels))
    moments = [np.zeros_like(weights), np.zeros_like(weights), np.zeros_like(bias), np.zeros_like(bias)]
    n = len(examples)
    for t in range(1, iterations + 1):
        scores = inputs @ weights + bias
        scores -= scores.max(axis=1, keepdims=True)
        prob = np.exp(scores)
        prob /= prob.sum(axis=1, keepdims=True)
        error = (prob - targets) / n
        for param, grad, first, second in ((weights, inputs.T @ error + l2 * weights, moments[0], moments[1]),
                                           (bias, error.sum(axis=0), moments[2], moments[3])):
            first *= 0.9
            first += 0.1 * grad
            second *= 0.999
            second += 0.001 * grad * grad
            param -= step * (first / (1 - 0.9 ** t)) / (np.sqrt(second / (1 - 0.999 ** t)) + 1e-8)
    return FallbackModel(labels, vocab, weights.astype(np.float32), bias.astype(np.float32), float(threshold),
                         tables)


def save(model: FallbackModel, path: Path) -> None:
    """Write ``model`` to ``path`` atomically (a temporary file beside it, then a rename)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    names = sorted(model.vocab, key=model.vocab.__getitem__)
    handle, temporary = tempfile.mkstemp(prefix=".nlu_fallback-", suffix=".npz", dir=path.parent)
    try:
        with os.fdopen(handle, "wb") as out:
            np.savez_compressed(out, labels=np.array(model.labels), vocab=np.array(names),
                                weights=model.weights.astype(np.float16), bias=model.bias.astype(np.float32),
                                threshold=np.array(model.threshold), tables=np.array(model.tables))
        os.chmod(temporary, 0o644)  # mkstemp makes it private; a shipped data file is readable
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def load(path: Path) -> FallbackModel:
    """Read a model written by :func:`save`."""
    with np.load(path, allow_pickle=False) as data:
        names = [str(v) for v in data["vocab"]]
        return FallbackModel(tuple(str(v) for v in data["labels"]), {f: i for i, f in enumerate(names)},
                             data["weights"].astype(np.float32), data["bias"].astype(np.float32),
                             float(data["threshold"]), str(data["tables"]))


_LOADED: dict[str, FallbackModel | None] = {}


def default_model() -> Classifier | None:
    """The shipped model (or ``$ACTORSH_NLU_FALLBACK``'s), loaded once; ``None`` when off or missing."""
    choice = os.environ.get(ENV, "").strip()
    if choice.lower() in ("off", "0", "none"):
        return None
    key = choice or str(MODEL_PATH)
    if key not in _LOADED:
        path = Path(key)
        try:
            _LOADED[key] = load(path) if path.is_file() else None
        except (OSError, ValueError, KeyError):  # a damaged file: the grammar alone, never a traceback
            _LOADED[key] = None
    return _LOADED[key]


# ------------------------------------------------------------------ the gate
def would_ask(result: Instruction) -> bool:
    """Whether the grammar's answer is a question or "I don't understand" (:data:`ASKING_REPLIES`)."""
    return result.intent == "unknown" and result.reply in ASKING_REPLIES


def mixed_question(result: Instruction) -> bool:
    """The grammar found two feelings and asks which (「嬉しいけど怖い」): its question is the answer."""
    return result.reply == "word" and result.unknown_word is None and len(result.choices) == 2


def best_action(model: Classifier, result: Instruction) -> tuple[str, float]:
    """The classifier's best class for the grammar's ``result`` and its posterior; a feeling must
    be one the grammar's question offers when it offers fewer than four (its cues are kept)."""
    prob = model.classify(result.normalized)
    if 0 < len(result.choices) < len(BASICS):
        allowed = np.array([not (label.startswith("emotion:") and label[8:] not in result.choices)
                            for label in model.labels])
        prob = prob * allowed
        prob = prob / prob.sum()
    best = int(np.argmax(prob))  # ties: the first class in label order (deterministic)
    return model.labels[best], float(prob[best])


def consult(result: Instruction, model: Classifier | None = None) -> Instruction:
    """The grammar's ``result``, or the fallback's answer where the grammar would ask
    (:func:`would_ask`, not a :func:`mixed_question`) and the classifier is confident: its best
    class is an action (not ``unknown`` or ``other``) at posterior ≥ ``model.threshold``."""
    if not would_ask(result) or mixed_question(result):
        return result
    model = model if model is not None else default_model()
    if model is None:
        return result
    label, prob = best_action(model, result)
    if label not in ACTIONS or prob < model.threshold:
        return result
    return answer(result, label, prob)


def answer(result: Instruction, label: str, prob: float) -> Instruction:
    """The instruction that carries out ``label`` (one of :data:`ACTIONS`) in place of ``result``'s
    question; its trace gains a ``fallback`` step (shown by ``actorsh lookup``)."""
    step: dict[str, Any] = {"step": "fallback", "label": label, "probability": round(prob, 3),
                            "instead_of": result.question}
    base: dict[str, Any] = {"reply": None, "question": None, "unknown_word": None, "choices": (),
                            "word": None, "basic": None, "match": None, "intensity": 1.0,
                            "steps": (*result.steps, step) if result.steps else ()}
    kind, _, value = label.partition(":")
    if label not in ACTIONS:
        raise ValueError(f"not an answer the fallback gives: {label}")
    if kind == "emotion":
        return replace(result, **{**base, "intent": "emotion", "basic": value, "match": "fallback"})
    if kind == "degree":
        return replace(result, **{**base, "intent": "emotion", "intensity": _DEGREE[label], "match": "fallback"})
    if kind == "feedback":
        return replace(result, **{**base, "intent": "feedback", "feedback": value, "match": "fallback"})
    if kind == "undo":
        return replace(result, **{**base, "intent": "undo", "command": "undo", "undo_steps": 1, "match": "fallback"})
    if kind == "replay":
        return replace(result, **{**base, "intent": "replay", "command": "replay", "match": "fallback"})
    return replace(result, **{**base, "intent": "accept", "match": "fallback"})


__all__ = ["FallbackModel", "Classifier", "ACTIONS", "LABELS", "features", "line_features", "train", "save",
           "load", "default_model", "would_ask", "mixed_question", "best_action", "consult", "answer", "MODEL_PATH"]
