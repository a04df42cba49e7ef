"""``actorsh corpus info [--cues [--markdown]]`` in the current language, columns aligned."""

from __future__ import annotations

import pytest

from actorsh.cli import main
from actorsh.textwidth import display_width


def test_counts_name_the_emotions_in_words(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["corpus", "info"]) == 0
    out = capsys.readouterr().out
    assert "基本感情: 喜び 108（24.0 %）、悲しみ 107" in out and "joy" not in out
    assert main(["--lang", "en", "corpus", "info"]) == 0
    assert "basic emotions: joy 108 (24.0 %), sadness 107" in capsys.readouterr().out


def _table():  # type: ignore[no-untyped-def]
    """A cue table with made-up numbers (measuring 450 walks takes seconds)."""
    from actorsh.corpus.cues import CUES, CueTable

    basics = ("joy", "sad", "angry", "fear")
    means = {b: {c: float(k + 10 * j) for k, c in enumerate(CUES)} for j, b in enumerate(basics)}
    return CueTable(means, {c: 1.5 for c in CUES}, {c: 0.25 for c in CUES}, {b: 100 for b in basics})


def test_cue_table_for_people_and_for_the_docs(capsys: pytest.CaptureFixture[str],
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    import actorsh.corpus.cues as cues

    monkeypatch.setattr(cues, "cue_table", lambda corpus, values=None: _table())
    assert main(["corpus", "info", "--cues"]) == 0
    lines = capsys.readouterr().out.splitlines()
    head = next(i for i, line in enumerate(lines) if line.startswith("手がかり"))
    table = lines[head:head + 8]
    assert table[0].split()[:4] == ["手がかり", "単位", "中立の歩行", "コーパス平均"] and "喜び Δ" in table[0]
    assert [row.split()[0] for row in table[1:]] == ["速さ", "歩幅", "うつむき", "上体の前傾", "腕の振り", "肘の曲がり",
                                                    "上下の弾み"]
    assert len({display_width(row) for row in table[1:]}) == 1  # right-aligned numbers end in one column
    assert lines[head + 8].startswith("Δ = その感情の平均 − コーパス平均")
    assert main(["corpus", "info", "--cues", "--markdown"]) == 0
    assert capsys.readouterr().out.splitlines()[4] == cues.format_cue_table(_table()).splitlines()[0]
