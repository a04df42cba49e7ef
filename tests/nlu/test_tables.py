"""The NLU tables of ``lexicon/`` (phrases, degrees, dialect, idioms, expressions, events, gait)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from actorsh.errors import DataError
from actorsh.nlu.tables import FILES, load_tables, parse_pattern
from actorsh.paths import LEXICON_DIR


def test_shipped_tables_load() -> None:
    tables = load_tables()
    assert len(tables.phrases) > 50 and len(tables.degrees) > 20 and len(tables.gait) > 50
    assert len(tables.idioms) >= 100 and len(tables.events) >= 100
    assert {rule.act for rule in tables.phrases} >= {"feedback", "accept", "undo", "replay", "help", "quit"}
    assert tables.fixed["ok"] == ("accept", "-")


def test_every_idiom_names_its_source() -> None:
    for entry in load_tables().idioms:
        assert entry.note and entry.basics, entry


def test_kanji_keys_also_match_their_reading() -> None:
    """けってい typed in kana is 決定 (readings come from UniDic when the table is read)."""
    rule = next(r for r in load_tables().phrases if r.act == "accept" and "決定" in r.pattern[0].keys)
    assert "けってい" in rule.pattern[0].keys


def test_pattern_notation() -> None:
    pattern = parse_pattern("全然|全く 伝わる|合う¬ 御?")
    assert [sorted(e.keys) for e in pattern] == [["全く", "全然"], ["伝わる", "合う"], ["御"]]
    assert [(e.negated, e.optional) for e in pattern] == [(False, False), (True, False), (False, True)]


@pytest.fixture
def copied(tmp_path: Path) -> Path:
    folder = tmp_path / "lexicon"
    folder.mkdir()
    for name in FILES:
        shutil.copy(LEXICON_DIR / name, folder / name)
    return folder


@pytest.mark.parametrize(("name", "row", "needle"), [
    ("phrases.tsv", "feedbak\tcoarse\t違う\t-", "act"),
    ("phrases.tsv", "feedback\tcoarse\t違う\twholly", "flags"),
    ("degrees.tsv", "mod\tもっと\tlots\t1", "factor"),
    ("gait.tsv", "phrase\t早足\tsped\t+", "param"),
    ("gait.tsv", "phrase\t早足\tspeed\t*", "sign"),
    ("idioms.tsv", "胸が躍る\thappy\tx\ty", "basic"),
    ("events.tsv", "合格\tjoy\t9\tx", "weight"),
    ("dialect.tsv", "word\tx\ty\tz", "kind"),
])
def test_a_bad_row_names_file_and_line(copied: Path, name: str, row: str, needle: str) -> None:
    path = copied / name
    lines = path.read_text("utf-8").splitlines()
    lines.append(row)
    path.write_text("\n".join(lines) + "\n", "utf-8")
    with pytest.raises(DataError) as caught:
        load_tables(copied)
    assert name in caught.value.message and str(len(lines)) in caught.value.message and needle in caught.value.message


def test_a_missing_table_is_a_data_error(copied: Path) -> None:
    (copied / "gait.tsv").unlink()
    with pytest.raises(DataError) as caught:
        load_tables(copied)
    assert "gait.tsv" in caught.value.message


def test_every_text_entry_gives_a_key() -> None:
    """An idiom, expression or cue that tokenizes to one stop word only could never match: a dead row
    (an idiom of two or more stop words, 気が気でない, is matched whole by its full key)."""
    from actorsh.nlu.resolve import entry_all_units, entry_units

    tables = load_tables()
    dead = [e.text for e in (*tables.idioms, *tables.expressions, *tables.events) if not entry_units(e.text)
            and not (e in tables.idioms and len(entry_all_units(e.text)) >= 2)]
    assert dead == []


def test_no_text_entry_reads_as_a_broken_word() -> None:
    """UniDic pieces (きょ|どる) would make a row match unrelated words (どる → 取る): rewrite those instead."""
    from actorsh.nlu.normalize import normalize
    from actorsh.nlu.tokenize import tokenize

    tables = load_tables()
    broken = [e.text for e in (*tables.idioms, *tables.expressions, *tables.events)
              if any((t.pos == "記号" and t.surface.isalpha()) or t.pos2 == "数詞"
                     for t in tokenize(normalize(e.text).kana_text))]
    assert broken == []  # numbers are never keys either: 百点 would be any 点 (「5点」 is a score)


def test_no_idiom_reduces_to_a_body_part() -> None:
    """Degree words are not keys: 「足取りが軽い」 must not become the key 足 if 軽い were a degree word."""
    from actorsh.nlu.resolve import text_index

    tables = load_tables()
    parts = {key for rule in tables.gait if rule.kind == "part" and len(rule.pattern) == 1 for key in rule.pattern[0].keys}
    index = text_index(tables, "idioms")
    assert sorted(parts & set(index.by_key)) == []  # 頭に来る is indexed with its light verb (by_full), not as 頭
    assert "頭|来る" in index.by_full


GENERIC_VERBS = {"遣る", "取る", "出る", "来る", "行く", "付く", "付ける", "入る", "上げる", "上がる", "有る", "居る", "掛ける"}


def test_no_entry_is_keyed_by_a_generic_verb() -> None:
    """An entry whose key is a common verb alone (やったー → 遣る) would match any やる."""
    from actorsh.nlu.resolve import text_index

    index = text_index(load_tables(), "idioms")
    assert sorted(set(index.by_key) & GENERIC_VERBS) == []
