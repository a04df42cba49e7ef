"""The statistical fallback (:mod:`actorsh.nlu.fallback`): loaded, deterministic, consulted only where
the grammar would ask, acting only above its threshold, and shipped as the build script makes it."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from actorsh.cli import main
from actorsh.nlu import fallback
from actorsh.nlu.fallback_train import THRESHOLD, build, default_tables, label_of, tables_digest
from actorsh.nlu.instruction import parse_instruction

ASKED_LINE = "ぽにょぽにょしてる感じ"
"""Our own line: a word nobody knows in a feeling's place (the grammar asks about it)."""
READ_LINE = "うきうき歩いて"
"""Our own line the grammar reads by itself."""


class _Stub:
    """A classifier that always gives ``label`` the posterior ``prob`` (the rest shared) and counts the calls."""

    labels = fallback.LABELS

    def __init__(self, label: str, prob: float, threshold: float) -> None:
        self.label, self.prob, self.threshold = label, prob, threshold
        self.calls: list[str] = []

    def classify(self, normalized: str) -> np.ndarray:
        self.calls.append(normalized)
        prob = np.full(len(self.labels), (1.0 - self.prob) / (len(self.labels) - 1))
        prob[self.labels.index(self.label)] = self.prob
        return prob


@pytest.fixture
def stub(monkeypatch: pytest.MonkeyPatch) -> _Stub:
    model = _Stub("emotion:sad", 0.95, 0.9)
    monkeypatch.setattr(fallback, "default_model", lambda: model)
    return model


def test_the_grammar_alone_asks_about_the_line(lexicon) -> None:
    alone = parse_instruction(ASKED_LINE, lexicon, fallback=False)
    assert fallback.would_ask(alone) and alone.question
    assert not fallback.would_ask(parse_instruction(READ_LINE, lexicon, fallback=False))


def test_the_shipped_model_loads_lazily(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(fallback.ENV, raising=False)
    fallback._LOADED.clear()
    model = fallback.default_model()
    assert isinstance(model, fallback.FallbackModel)
    assert model.labels == fallback.LABELS and model.threshold == THRESHOLD
    assert model.weights.shape == (len(model.vocab), len(model.labels))
    assert fallback.default_model() is model  # loaded once


def test_off_and_a_missing_file_mean_the_grammar_alone(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv(fallback.ENV, "off")
    assert fallback.default_model() is None
    monkeypatch.setenv(fallback.ENV, str(tmp_path / "none.npz"))
    assert fallback.default_model() is None
    (tmp_path / "bad.npz").write_bytes(b"not a model")
    monkeypatch.setenv(fallback.ENV, str(tmp_path / "bad.npz"))
    assert fallback.default_model() is None


def test_consulted_only_where_the_grammar_would_ask(lexicon, stub: _Stub) -> None:
    read = parse_instruction(READ_LINE, lexicon)
    assert stub.calls == [] and read.match != "fallback"
    asked = parse_instruction(ASKED_LINE, lexicon)
    assert len(stub.calls) == 1
    assert (asked.intent, asked.basic, asked.match, asked.question) == ("emotion", "sad", "fallback", None)
    assert asked.steps[-1]["step"] == "fallback" and asked.steps[-1]["instead_of"]


def test_the_threshold_gate(lexicon, stub: _Stub) -> None:
    stub.prob = 0.85  # below the threshold 0.9: the grammar's question stands
    below = parse_instruction(ASKED_LINE, lexicon)
    assert below == parse_instruction(ASKED_LINE, lexicon, fallback=False) and below.question
    for veto in ("other", "unknown"):  # confident, but not an answer the fallback gives: the question stands
        stub.prob, stub.label = 0.95, veto
        assert parse_instruction(ASKED_LINE, lexicon).question
    stub.label = "feedback:coarse"
    assert (parse_instruction(ASKED_LINE, lexicon).intent, parse_instruction(ASKED_LINE, lexicon).feedback) == \
        ("feedback", "coarse")


def test_each_action_is_an_instruction_the_shell_carries_out(lexicon) -> None:
    alone = parse_instruction(ASKED_LINE, lexicon, fallback=False)
    got = {label: fallback.answer(alone, label, 1.0) for label in fallback.ACTIONS}
    assert (got["degree:more"].intent, got["degree:more"].basic, got["degree:more"].intensity) == ("emotion", None, 1.3)
    assert (got["undo"].intent, got["undo"].undo_steps) == ("undo", 1)
    with pytest.raises(ValueError):
        fallback.answer(alone, "unknown", 1.0)
    assert all(not i.choices and i.unknown_word is None for i in got.values())


def test_a_mixed_question_stands_and_offered_feelings_bound_the_answer(lexicon, stub: _Stub) -> None:
    mixed = parse_instruction("嬉しいけど怖い", lexicon, fallback=False)
    assert fallback.mixed_question(mixed)
    assert parse_instruction("嬉しいけど怖い", lexicon) == mixed and stub.calls == []
    offered = replace(parse_instruction(ASKED_LINE, lexicon, fallback=False), choices=("joy", "fear", "angry"))
    stub.label, stub.prob = "emotion:sad", 0.97  # sad is not offered: the best offered feeling is far below
    assert fallback.consult(offered, stub) is offered
    stub.label = "emotion:fear"
    assert fallback.consult(offered, stub).basic == "fear"


def _small_examples() -> list[tuple[list[str], str]]:
    lines = [("嬉しい", "emotion:joy"), ("嬉しいね", "emotion:joy"), ("悲しい", "emotion:sad"), ("悲しいね", "emotion:sad"),
             ("全然違う", "feedback:coarse"), ("全然だめ", "feedback:coarse"), ("戻して", "undo"), ("戻してね", "undo")]
    return [(fallback.line_features(text), label) for text, label in lines]


def test_the_model_is_deterministic(tmp_path: Path) -> None:
    first, again = fallback.train(_small_examples()), fallback.train(_small_examples())
    assert first.labels == again.labels and first.vocab == again.vocab
    assert np.array_equal(first.weights, again.weights) and np.array_equal(first.bias, again.bias)
    feats = fallback.line_features("嬉しいな")
    assert np.array_equal(first.posterior(feats), again.posterior(feats))
    assert first.labels[int(first.posterior(feats).argmax())] == "emotion:joy"  # it learns
    fallback.save(first, tmp_path / "a.npz")
    fallback.save(again, tmp_path / "b.npz")
    loaded, loaded_again = fallback.load(tmp_path / "a.npz"), fallback.load(tmp_path / "b.npz")
    assert np.array_equal(loaded.weights, loaded_again.weights) and loaded.vocab == loaded_again.vocab
    assert loaded.vocab == first.vocab and np.allclose(loaded.posterior(feats), first.posterior(feats), atol=1e-3)
    assert not list(tmp_path.glob(".nlu_fallback-*"))  # the atomic write leaves no temporary file


def test_the_shipped_file_was_built_from_the_current_tables() -> None:
    """Fails when a table changed and ``python -m actorsh.nlu.fallback_train`` was not run again."""
    assert fallback.load(fallback.MODEL_PATH).tables == tables_digest(default_tables())


@pytest.mark.slow
def test_the_shipped_file_is_what_the_build_makes(lexicon, tmp_path: Path) -> None:
    shipped = fallback.load(fallback.MODEL_PATH)
    fallback.save(build(lexicon=lexicon), tmp_path / "fresh.npz")
    rebuilt = fallback.load(tmp_path / "fresh.npz")
    assert (shipped.labels, shipped.vocab, shipped.threshold, shipped.tables) == \
        (rebuilt.labels, rebuilt.vocab, rebuilt.threshold, rebuilt.tables)
    # float16 on disk: a BLAS summing in another order may move a weight by one float16 step
    assert np.allclose(shipped.weights, rebuilt.weights, atol=2e-3) and np.allclose(shipped.bias, rebuilt.bias, atol=1e-5)


def test_labels_of_table_rows() -> None:
    row = {"intent": "emotion", "basic": "sad", "feedback": "-", "degree": "more", "note": "-"}
    assert label_of(row) == "emotion:sad"
    assert label_of({**row, "basic": "-"}) == "degree:more"
    assert label_of({**row, "basic": "mixed:joy+sad"}) == "other"
    assert label_of({**row, "intent": "feedback", "basic": "-", "feedback": "medium"}) == "feedback:medium"
    assert label_of({**row, "intent": "undo", "note": "count=2"}) == "other"
    assert label_of({**row, "intent": "adjust"}) == "other"


@pytest.mark.parametrize(("lang", "needle"), [("ja", "統計的な推測"), ("en", "statistical fallback")])
def test_lookup_says_the_answer_came_from_the_fallback(stub: _Stub, capsys: pytest.CaptureFixture[str],
                                                       lang: str, needle: str) -> None:
    assert main(["--lang", lang, "lookup", ASKED_LINE]) == 0
    out = capsys.readouterr().out
    assert needle in out, out
    assert main(["lookup", ASKED_LINE, "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["match"] == "fallback"
    stub.prob = 0.5
    assert main(["--lang", lang, "lookup", ASKED_LINE]) == 0
    assert needle not in capsys.readouterr().out


def test_the_shell_walks_the_fallbacks_answer(stub: _Stub, tmp_path: Path) -> None:
    from actorsh.cli import build_parser
    from actorsh.shell.main import build_shell

    args = build_parser().parse_args(["--script", "-", "--json", "--seed", "1", "--out", str(tmp_path / "out")])
    shell = build_shell(args)
    try:
        shell.run_line("うきうき")
        record = shell.run_line(ASKED_LINE)
        stub.prob = 0.5
        asked = shell.run_line(ASKED_LINE)
    finally:
        shell.close()
    assert (record["intent"], record["basic"], record["match"]) == ("emotion", "sad", "fallback")
    assert record["motion"] and not record.get("choices") and "推測" in record["message"]
    assert asked["intent"] == "unknown" and asked["choices"]  # below the threshold: the grammar asks
