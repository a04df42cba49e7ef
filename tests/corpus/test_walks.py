"""The shipped 450-walk corpus (data/corpus.tsv) and its file format (actorsh.corpus.walks)."""

from __future__ import annotations

import hashlib
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from actorsh.cli import main
from actorsh.corpus.protocol import Collection, run_protocol
from actorsh.corpus.walks import (
    COLUMNS,
    CORPUS_PATH,
    Corpus,
    CorpusWalk,
    format_corpus,
    load_corpus,
    save_corpus,
    walk_motion,
)
from actorsh.errors import DataError
from actorsh.motion import gait
from actorsh.motion.params import PARAM_NAMES, SPEC_BY_NAME
from actorsh.corpus.lexicon import BASIC_EMOTIONS, load_lexicon


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


# --- reproducibility ---------------------------------------------------------------------


@pytest.mark.slow
def test_build_reproduces_the_shipped_file_bit_for_bit(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["corpus", "build", "--out", str(tmp_path)]) == 0
    assert sha256(tmp_path / "corpus.tsv") == sha256(CORPUS_PATH), (
        "data/corpus.tsv is stale: run `actorsh corpus build` (lexicon or protocol changed)")
    assert "450" in capsys.readouterr().err


@pytest.mark.slow
def test_protocol_gives_the_shipped_corpus(collection: Collection, shipped: Corpus) -> None:
    assert collection.corpus.walks == shipped.walks
    assert collection.corpus.content_hash() == shipped.content_hash()
    assert format_corpus(collection.corpus) == CORPUS_PATH.read_text(encoding="utf-8")


@pytest.mark.slow
def test_other_seed_differs_but_keeps_the_counts() -> None:
    other = run_protocol(1).corpus
    assert other.content_hash() != load_corpus().content_hash()
    assert len(other) == 450
    assert len({walk.word for walk in other.walks}) == 220


# --- counts ------------------------------------------------------------------------------


def test_exact_counts(shipped: Corpus) -> None:
    walks = shipped.walks
    assert len(walks) == 450
    assert {walk.subject for walk in walks} == {f"s{i}" for i in range(1, 9)}
    assert len({walk.situation for walk in walks}) == 60
    assert len({walk.word for walk in walks}) == 220
    assert [walk.id for walk in walks] == [f"m{i:04d}" for i in range(1, 451)]
    pairs = Counter((walk.subject, walk.situation) for walk in walks)
    assert max(pairs.values()) == 1


def test_basic_emotion_shares(shipped: Corpus) -> None:
    counts = Counter(walk.basic for walk in shipped.walks)
    assert dict(counts) == {"joy": 108, "sad": 107, "angry": 106, "fear": 129}
    for basic in BASIC_EMOTIONS:
        assert 0.2 <= counts[basic] / 450 <= 0.3


def test_words_match_their_basic_emotion_and_situation_intensity(shipped: Corpus) -> None:
    lexicon = load_lexicon()
    situations = {s.id: s for s in lexicon.situations}
    for walk in shipped.walks:
        assert lexicon.word(walk.word).basic == walk.basic
        assert walk.intensity == situations[walk.situation].intensity


def test_the_file_holds_labels_and_parameters_only() -> None:
    header = next(line for line in _rows() if not line.startswith("#"))
    assert tuple(header.split("\t")) == COLUMNS
    assert COLUMNS[7:] == PARAM_NAMES


# --- file format -------------------------------------------------------------------------


def test_round_trip(tmp_path: Path, shipped: Corpus) -> None:
    path = save_corpus(shipped, tmp_path / "c.tsv")
    again = load_corpus(path)
    assert again.walks == shipped.walks
    assert again.content_hash() == shipped.content_hash()
    assert [p.name for p in tmp_path.iterdir()] == ["c.tsv"], "temporary file left behind"


def test_by_id_and_param_matrix(shipped: Corpus) -> None:
    assert shipped.by_id["m0001"] is shipped.walks[0]
    matrix = shipped.param_matrix()
    assert matrix.shape == (450, len(PARAM_NAMES))
    for j, name in enumerate(PARAM_NAMES):
        spec = SPEC_BY_NAME[name]
        assert spec.low <= matrix[:, j].min() and matrix[:, j].max() <= spec.high


def test_content_hash_ignores_comments_but_not_values(shipped: Corpus) -> None:
    recommented = Corpus(shipped.walks, ("other comment",))
    assert recommented.content_hash() == shipped.content_hash()
    first = shipped.walks[0]
    changed = CorpusWalk(first.id, first.subject, first.situation, first.basic, first.word, first.intensity,
                         first.seed, {**first.params, "speed": first.params["speed"] + 0.0001})
    assert Corpus((changed,) + shipped.walks[1:]).content_hash() != shipped.content_hash()


def test_walk_motion_regenerates_the_row(shipped: Corpus) -> None:
    walk = shipped.walks[5]
    motion = walk_motion(walk)
    expected = gait.generate(walk.params, cycles=2, fps=30, seed=walk.seed)
    np.testing.assert_array_equal(motion.euler, expected.euler)
    assert motion.fps == 30


def _rows() -> list[str]:
    return CORPUS_PATH.read_text(encoding="utf-8").splitlines()


def _with_row(tmp_path: Path, index: int, edit) -> Path:  # type: ignore[no-untyped-def]
    """The shipped file with data row ``index`` (0 = first data row) edited cell-wise."""
    lines = _rows()
    header = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    cells = lines[header + 1 + index].split("\t")
    lines[header + 1 + index] = "\t".join(edit(cells))
    path = tmp_path / "bad.tsv"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _set(column: str, value: str):  # type: ignore[no-untyped-def]
    def edit(cells: list[str]) -> list[str]:
        cells[COLUMNS.index(column)] = value
        return cells
    return edit


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (_set("id", "x1"), "id 'x1'"),
        (_set("id", "m0001"), "duplicate id m0001"),
        (_set("situation", "s99"), "situation 's99'"),
        (_set("basic", "happy"), "unknown basic emotion 'happy'"),
        (_set("word", "ほげほげ"), "word 'ほげほげ'"),
        (_set("intensity", "2.5"), "intensity 2.5"),
        (_set("seed", "-4"), "seed '-4'"),
        (_set("speed", "9.0"), "speed=9.0 is out of range"),
        (_set("speed", "fast"), "speed value 'fast' is not a number"),
        (_set("speed", "nan"), "not a number"),
        (_set("subject", ""), "subject is empty"),
        (lambda cells: cells[:-1], "has 28 columns, expected 29"),
        (_set("word", "ｳｷｳｷ"), "NFKC"),
    ],
)
def test_bad_rows_are_data_errors_naming_file_and_line(tmp_path: Path, edit, message: str) -> None:  # type: ignore[no-untyped-def]
    path = _with_row(tmp_path, 1, edit)
    with pytest.raises(DataError) as info:
        load_corpus(path)
    text = info.value.en
    assert str(path) in text and "line 5" in text and message in text, text
    assert str(path) in info.value.ja and "5 行目" in info.value.ja


def test_duplicate_subject_situation_is_an_error(tmp_path: Path) -> None:
    first = _rows()[3].split("\t")
    path = _with_row(tmp_path, 1, lambda cells: [cells[0], *first[1:3], *cells[3:]])
    with pytest.raises(DataError, match="twice"):
        load_corpus(path)


def test_free_words_accepts_words_outside_the_lexicon(tmp_path: Path) -> None:
    path = _with_row(tmp_path, 0, _set("word", "なんとなく"))
    assert load_corpus(path, free_words=True).walks[0].word == "なんとなく"


def test_file_level_errors(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="missing"):
        load_corpus(tmp_path / "none.tsv")
    bad = tmp_path / "latin1.tsv"
    bad.write_bytes("\t".join(COLUMNS).encode() + b"\n\xff\n")
    with pytest.raises(DataError, match="line 2: is not valid UTF-8"):
        load_corpus(bad)
    header = tmp_path / "header.tsv"
    header.write_text("id\tsubject\n", encoding="utf-8")
    with pytest.raises(DataError, match="line 1: header must be"):
        load_corpus(header)
    empty = tmp_path / "empty.tsv"
    empty.write_text("# only a comment\n", encoding="utf-8")
    with pytest.raises(DataError, match="no header"):
        load_corpus(empty)
    only_header = tmp_path / "new.tsv"
    only_header.write_text("\t".join(COLUMNS) + "\n", encoding="utf-8")
    assert len(load_corpus(only_header)) == 0


def test_a_file_from_before_a_parameter_existed_still_loads(tmp_path: Path) -> None:
    """A person's collected file keeps working after the generator gains parameters: the
    missing columns take their defaults. Unknown or reordered columns are still errors."""
    from actorsh.corpus.walks import LABEL_COLUMNS
    from actorsh.motion.params import DEFAULTS

    older = [name for name in PARAM_NAMES if name not in ("hesitation", "path_wander", "shoulder_forward")]
    row = ["m0001", "s1", "s01", "joy", "うきうき", "0.80", "7"] + [f"{DEFAULTS[name] + 0.0:.4f}" for name in older]
    row[LABEL_COLUMNS.index("seed") + 1 + older.index("speed")] = "1.5000"
    path = tmp_path / "old.tsv"
    path.write_text("\t".join(LABEL_COLUMNS + tuple(older)) + "\n" + "\t".join(row) + "\n", encoding="utf-8")
    walk = load_corpus(path).walks[0]
    assert walk.params["speed"] == 1.5 and walk.params["path_wander"] == DEFAULTS["path_wander"]
    assert set(walk.params) == set(PARAM_NAMES)
    swapped = list(LABEL_COLUMNS) + older[::-1]
    path.write_text("\t".join(swapped) + "\n", encoding="utf-8")
    with pytest.raises(DataError, match="header must be"):
        load_corpus(path)
    path.write_text("\t".join(list(LABEL_COLUMNS) + older + ["wobble"]) + "\n", encoding="utf-8")
    with pytest.raises(DataError, match="header must be"):
        load_corpus(path)


def test_info_command(capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["--lang", "en", "corpus", "info"]) == 0
    out = capsys.readouterr().out
    assert "450 walks, 8 subjects, 60 situations, 220 words" in out


def test_import_of_a_missing_folder_is_a_clear_error(capsys) -> None:  # type: ignore[no-untyped-def]
    code = main(["--lang", "en", "corpus", "import", "/nonexistent/folder", "--label-pattern", "(x)", "--out", "/tmp/x"])
    assert code in (2, 3)
    err = capsys.readouterr().err
    assert "/nonexistent/folder" in err and "Traceback" not in err
