"""The shipped emotion lexicon (lexicon/) and its loader (actorsh.corpus.lexicon)."""

from __future__ import annotations

import shutil
import statistics
import unicodedata
from pathlib import Path

import pytest

from actorsh.errors import DataError, UsageError
from actorsh.motion.params import DEFAULTS, PARAM_NAMES, SPEC_BY_NAME
from actorsh.paths import LEXICON_DIR
from actorsh.corpus.lexicon import (
    BASIC_EMOTIONS,
    BASIC_JA,
    KINDS,
    Lexicon,
    Word,
    load_lexicon,
)


@pytest.fixture(scope="module")
def lexicon() -> Lexicon:
    return load_lexicon()


def to_hiragana(text: str) -> str:
    return "".join(chr(ord(ch) - 0x60) if "\u30a1" <= ch <= "\u30f6" else ch for ch in text)


def mean_offset(lexicon: Lexicon, basic: str, name: str) -> float:
    """Mean prototype value of one parameter over one emotion's words, minus the default."""
    return statistics.fmean(w.params()[name] for w in lexicon.words_of(basic)) - DEFAULTS[name]


# --- counts and balance ------------------------------------------------------------------


def test_constants() -> None:
    assert BASIC_EMOTIONS == ("joy", "sad", "angry", "fear")
    assert BASIC_JA == {"joy": "喜び", "sad": "悲しみ", "angry": "怒り", "fear": "恐怖"}


def test_220_distinct_words(lexicon: Lexicon) -> None:
    headwords = [w.headword for w in lexicon.words]
    assert len(headwords) == 220
    assert len(set(headwords)) == 220
    assert len({to_hiragana(h) for h in headwords}) == 220, "two headwords differ only in kana script"


def test_balance(lexicon: Lexicon) -> None:
    for basic in BASIC_EMOTIONS:
        assert abs(len(lexicon.words_of(basic)) - 55) <= 15, basic
    assert sum(len(lexicon.words_of(b)) for b in BASIC_EMOTIONS) == 220


def test_every_kind_is_used(lexicon: Lexicon) -> None:
    assert {w.kind for w in lexicon.words} == set(KINDS)
    assert sum(w.kind == "mimetic" for w in lexicon.words) >= 40


def test_situations(lexicon: Lexicon) -> None:
    assert len(lexicon.situations) == 60
    assert [s.id for s in lexicon.situations] == [f"s{i:02d}" for i in range(1, 61)]
    for basic in BASIC_EMOTIONS:
        mine = [s for s in lexicon.situations if s.basic == basic]
        assert len(mine) == 15, basic
        assert len({s.intensity for s in mine}) >= 4, f"{basic} situations should vary in intensity"
    assert all(0.3 <= s.intensity <= 1.0 for s in lexicon.situations)
    assert len({s.text for s in lexicon.situations}) == 60


def test_aliases(lexicon: Lexicon) -> None:
    headwords = {w.headword for w in lexicon.words}
    by_kana = {to_hiragana(h): h for h in headwords}
    assert len(lexicon.aliases) >= 250
    for variant, headword in lexicon.aliases.items():
        assert headword in headwords
        assert variant not in headwords
        # a variant may not be another headword written in the other kana script
        assert by_kana.get(to_hiragana(variant), headword) == headword, variant
    # variants that differ only in kana script mean the same headword
    folded: dict[str, str] = {}
    for variant, headword in lexicon.aliases.items():
        assert folded.setdefault(to_hiragana(variant), headword) == headword, variant


def test_alias_examples(lexicon: Lexicon) -> None:
    expected = {"トボトボ": "とぼとぼ", "うれしい": "嬉しい", "こわい": "怖い", "恐い": "怖い",
                "哀しい": "悲しい", "怒った": "怒って", "怒りながら": "怒って", "嬉しそう": "嬉しい",
                "嬉しげ": "嬉しい", "ウキウキ": "うきうき", "ムッと": "むっと"}
    for variant, headword in expected.items():
        assert lexicon.aliases[variant] == headword


def test_example_words(lexicon: Lexicon) -> None:
    for headword, basic in [("とぼとぼ", "sad"), ("うきうき", "joy"), ("のしのし", "angry"), ("おどおど", "fear"),
                            ("しょんぼり", "sad"), ("るんるん", "joy"), ("ずかずか", "angry"), ("びくびく", "fear"),
                            ("肩を落として", "sad"), ("胸を張って", "joy"), ("意気消沈", "sad"), ("不安げ", "fear")]:
        assert lexicon.word(headword).basic == basic
    with pytest.raises(KeyError):
        lexicon.word("存在しない語")
    with pytest.raises(KeyError):
        lexicon.words_of("happy")


# --- field contents ------------------------------------------------------------------------


def test_readings_are_hiragana(lexicon: Lexicon) -> None:
    for w in lexicon.words:
        assert all("\u3041" <= ch <= "\u3096" or ch == "ー" for ch in w.reading), w.headword


def test_text_fields_are_nfkc(lexicon: Lexicon) -> None:
    for w in lexicon.words:
        assert unicodedata.normalize("NFKC", w.headword) == w.headword
        assert w.gloss.isascii() and w.gloss.strip(), w.headword
        assert w.source.strip()


def test_prototypes_in_range_and_not_defaults(lexicon: Lexicon) -> None:
    for w in lexicon.words:
        assert w.prototype, w.headword
        for name, value in w.prototype.items():
            spec = SPEC_BY_NAME[name]
            assert spec.low <= value <= spec.high, (w.headword, name, value)
            assert value != spec.default, f"{w.headword}: {name} repeats the default"


def test_sources_cite_gait_facts(lexicon: Lexicon) -> None:
    for w in lexicon.words:
        assert "§3" in w.source, w.headword
    mimetics_in_section4 = ["とぼとぼ", "のしのし", "ずかずか", "せかせか", "おどおど", "うきうき", "るんるん",
                            "どすどす", "よろよろ", "そろりそろり", "いそいそ", "ぴょんぴょん"]
    for headword in mimetics_in_section4:
        assert f"§4 {headword}" in lexicon.word(headword).source


def test_prototypes_differ_within_an_emotion(lexicon: Lexicon) -> None:
    for basic in BASIC_EMOTIONS:
        protos = {tuple(sorted(w.prototype.items())) for w in lexicon.words_of(basic)}
        assert len(protos) == len(lexicon.words_of(basic)), f"{basic} has duplicate prototypes"
        # manner varies: speed and head posture are not the same for every word
        for name in ("speed", "head_pitch", "walk_ratio", "vertical_bounce"):
            values = [w.params()[name] for w in lexicon.words_of(basic)]
            assert statistics.pstdev(values) > 0, (basic, name)


# --- the data follows gait-facts.md §3 ------------------------------------------------------

SECTION3_DIRECTIONS = [
    # (emotion, parameter, sign of mean offset from the default)
    ("joy", "speed", +1), ("joy", "walk_ratio", +1), ("joy", "arm_swing", +1), ("joy", "vertical_bounce", +1),
    ("joy", "trunk_lean", -1), ("joy", "head_pitch", -1), ("joy", "heaviness", -1),
    ("sad", "speed", -1), ("sad", "head_pitch", +1), ("sad", "trunk_lean", +1), ("sad", "arm_swing", -1),
    ("sad", "vertical_bounce", -1), ("sad", "lateral_sway", +1), ("sad", "energy", -1), ("sad", "elbow_flexion", -1),
    ("sad", "foot_lift", -1),
    ("angry", "speed", +1), ("angry", "heaviness", +1), ("angry", "walk_ratio", +1), ("angry", "arm_swing", +1),
    ("angry", "elbow_flexion", +1), ("angry", "energy", +1), ("angry", "vertical_bounce", +1),
    ("fear", "walk_ratio", -1), ("fear", "arm_swing", -1), ("fear", "elbow_flexion", +1), ("fear", "knee_crouch", +1),
    ("fear", "head_pitch", +1), ("fear", "shoulder_raise", +1), ("fear", "glance", +1), ("fear", "regularity", -1),
    ("fear", "vertical_bounce", -1),
]


@pytest.mark.parametrize(("basic", "name", "sign"), SECTION3_DIRECTIONS)
def test_mean_prototype_follows_section3(lexicon: Lexicon, basic: str, name: str, sign: int) -> None:
    offset = mean_offset(lexicon, basic, name)
    spec = SPEC_BY_NAME[name]
    # a clear move: at least 2 % of the parameter's range in the §3 direction
    assert sign * offset > 0.02 * (spec.high - spec.low), (basic, name, offset)


def test_speed_order_of_section3(lexicon: Lexicon) -> None:
    """Gross 2012 / Halovic 2018: joy and anger fastest, sadness slowest; anger's cadence highest."""
    speed = {b: mean_offset(lexicon, b, "speed") for b in BASIC_EMOTIONS}
    assert speed["sad"] == min(speed.values())
    assert min(speed["joy"], speed["angry"]) > max(speed["sad"], speed["fear"])
    heavy = {b: mean_offset(lexicon, b, "heaviness") for b in BASIC_EMOTIONS}
    assert heavy["angry"] == max(heavy.values())
    head = {b: mean_offset(lexicon, b, "head_pitch") for b in BASIC_EMOTIONS}
    assert head["sad"] == max(head.values())


@pytest.mark.parametrize(("headword", "checks"), [
    ("とぼとぼ", {"speed": -1, "walk_ratio": -1, "head_pitch": +1, "arm_swing": -1}),
    ("ずかずか", {"speed": +1, "walk_ratio": +1, "heaviness": +1}),
    ("せかせか", {"walk_ratio": -1}),
    ("おどおど", {"speed": -1, "walk_ratio": -1, "shoulder_raise": +1, "glance": +1}),
    ("うきうき", {"vertical_bounce": +1, "arm_swing": +1, "head_pitch": -1}),
    ("のしのし", {"heaviness": +1, "walk_ratio": +1, "trunk_lean": -1}),
    ("ずるずる", {"foot_lift": -1}),
    ("そろりそろり", {"speed": -1, "walk_ratio": -1, "heaviness": -1}),
])
def test_section4_mimetics(lexicon: Lexicon, headword: str, checks: dict[str, int]) -> None:
    params = lexicon.word(headword).params()
    for name, sign in checks.items():
        assert sign * (params[name] - DEFAULTS[name]) > 0, (headword, name, params[name])


# --- Word.params -------------------------------------------------------------------------------


def make_word(**prototype: float) -> Word:
    return Word("テスト", "てすと", "joy", "noun", "test", prototype, "test")


def test_params_scales_linearly() -> None:
    word = make_word(speed=1.85, head_pitch=-10.0)
    assert word.params(0.0) == DEFAULTS
    assert word.params(1.0)["speed"] == pytest.approx(1.85)
    assert word.params(0.5)["speed"] == pytest.approx(1.35 + 0.5 * 0.5)
    assert word.params(0.5)["head_pitch"] == pytest.approx(-5.0)
    assert word.params()["walk_ratio"] == DEFAULTS["walk_ratio"]
    assert list(word.params()) == list(PARAM_NAMES)


def test_params_clips_to_range() -> None:
    word = make_word(speed=2.0, vertical_bounce=2.5, knee_crouch=30.0)
    params = word.params(1.5)
    assert params["speed"] == SPEC_BY_NAME["speed"].high
    assert params["vertical_bounce"] == SPEC_BY_NAME["vertical_bounce"].high
    assert params["knee_crouch"] == SPEC_BY_NAME["knee_crouch"].high


@pytest.mark.parametrize("intensity", [-0.1, 1.6, float("nan"), float("inf")])
def test_params_rejects_bad_intensity(intensity: float) -> None:
    with pytest.raises(UsageError):
        make_word(speed=1.0).params(intensity)


def test_shipped_params_stay_in_range(lexicon: Lexicon) -> None:
    for w in lexicon.words:
        for intensity in (0.0, 0.33, 1.0, 1.5):
            for name, value in w.params(intensity).items():
                spec = SPEC_BY_NAME[name]
                assert spec.low <= value <= spec.high


def test_words_are_hashable(lexicon: Lexicon) -> None:
    assert len(set(lexicon.words)) == 220


# --- loading, caching, hashing ------------------------------------------------------------------


def copy_lexicon(tmp_path: Path) -> Path:
    target = tmp_path / "lexicon"
    target.mkdir()
    for name in ("words.tsv", "situations.tsv", "aliases.tsv"):
        shutil.copyfile(LEXICON_DIR / name, target / name)
    return target


def test_load_is_cached() -> None:
    from actorsh.corpus import lexicon as vocab
    vocab._load_cached.cache_clear()
    first = load_lexicon()
    assert load_lexicon() is first
    assert load_lexicon(LEXICON_DIR) is first


def test_content_hash(tmp_path: Path, lexicon: Lexicon) -> None:
    folder = copy_lexicon(tmp_path)
    copy = load_lexicon(folder)
    assert copy.content_hash() == lexicon.content_hash()
    assert len(copy.content_hash()) == 64
    with (folder / "aliases.tsv").open("a", encoding="utf-8") as fh:
        fh.write("うきうきと歩く\tうきうき\tsynonym\n")
    changed = load_lexicon(folder)
    assert changed is not copy, "the cache must notice an edited file"
    assert changed.content_hash() != lexicon.content_hash()
    assert changed.aliases["うきうきと歩く"] == "うきうき"


def test_content_hash_of_a_lexicon_built_in_code(lexicon: Lexicon) -> None:
    small = Lexicon(lexicon.words[:3], lexicon.situations[:2], {"トボトボ": "とぼとぼ"})
    assert len(small.content_hash()) == 64
    assert small.content_hash() == Lexicon(lexicon.words[:3], lexicon.situations[:2],
                                           {"トボトボ": "とぼとぼ"}).content_hash()
    assert small.content_hash() != Lexicon(lexicon.words[:4], (), {}).content_hash()


def test_comments_and_blank_lines_are_skipped(tmp_path: Path) -> None:
    folder = copy_lexicon(tmp_path)
    text = (folder / "situations.tsv").read_text(encoding="utf-8")
    (folder / "situations.tsv").write_text("\n# a comment\n\n" + text.replace("\n", "\n\n"), encoding="utf-8")
    assert len(load_lexicon(folder).situations) == 60


# --- damaged files ----------------------------------------------------------------------------


def first_data_line(path: Path) -> int:
    """1-based number of the first data row (after comments and the header)."""
    seen_header = False
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if not line.strip() or line.startswith("#"):
            continue
        if seen_header:
            return number
        seen_header = True
    raise AssertionError("no data row")


def damage(path: Path, edit) -> int:
    """Rewrite the first data row of ``path`` with ``edit(cells)``; return its line number."""
    lines = path.read_text(encoding="utf-8").split("\n")
    number = first_data_line(path)
    lines[number - 1] = "\t".join(edit(lines[number - 1].split("\t")))
    path.write_text("\n".join(lines), encoding="utf-8")
    return number


def replace_cell(index: int, value: str):
    def edit(cells: list[str]) -> list[str]:
        cells[index] = value
        return cells
    return edit


DAMAGES = [
    ("words.tsv", lambda c: c[:-1], "column"),
    ("words.tsv", lambda c: c + ["extra"], "column"),
    ("words.tsv", replace_cell(2, "surprise"), "basic emotion"),
    ("words.tsv", replace_cell(3, "adverb"), "kind"),
    ("words.tsv", replace_cell(1, "ウキウキ"), "hiragana"),
    ("words.tsv", replace_cell(1, "ukiuki"), "hiragana"),
    ("words.tsv", replace_cell(5, "speed=1.5;tempo=2"), "unknown parameter"),
    ("words.tsv", replace_cell(5, "speed=9"), "out of range"),
    ("words.tsv", replace_cell(5, "speed=fast"), "not a number"),
    ("words.tsv", replace_cell(5, "speed=1.5;speed=1.6"), "twice"),
    ("words.tsv", replace_cell(5, "speed"), "NAME=VALUE"),
    ("words.tsv", replace_cell(4, ""), "empty"),
    ("words.tsv", replace_cell(0, "ｳｷｳｷ"), "NFKC"),
    ("situations.tsv", replace_cell(1, "happy"), "basic emotion"),
    ("situations.tsv", replace_cell(2, "1.7"), "intensity"),
    ("situations.tsv", replace_cell(2, "strong"), "intensity"),
    ("situations.tsv", replace_cell(0, "x1"), "id"),
    ("situations.tsv", lambda c: c[:3], "column"),
    ("aliases.tsv", replace_cell(1, "存在しない語"), "not in words.tsv"),
    ("aliases.tsv", replace_cell(2, "typo"), "alias type"),
    ("aliases.tsv", replace_cell(0, "とぼとぼ"), "itself a headword"),
    ("aliases.tsv", lambda c: c[:2], "column"),
]


@pytest.mark.parametrize(("filename", "edit", "problem"), DAMAGES)
def test_damaged_row_raises_data_error(tmp_path: Path, filename: str, edit, problem: str) -> None:
    folder = copy_lexicon(tmp_path)
    line = damage(folder / filename, edit)
    with pytest.raises(DataError) as info:
        load_lexicon(folder)
    error = info.value
    assert filename in error.en and f"line {line}" in error.en, error.en
    assert problem.lower() in error.en.lower(), error.en
    assert filename in error.ja and f"{line} 行目" in error.ja, error.ja
    assert error.exit_code == 3


def append_row(path: Path, row: str) -> int:
    text = path.read_text(encoding="utf-8")
    if not text.endswith("\n"):
        text += "\n"
    path.write_text(text + row + "\n", encoding="utf-8")
    return len((text + row).split("\n"))


@pytest.mark.parametrize(("filename", "row_of", "problem"), [
    ("words.tsv", lambda first: first, "duplicate headword"),
    ("words.tsv", lambda first: "\t".join(["ウキウキ"] + first.split("\t")[1:]), "kana normalisation"),
    ("situations.tsv", lambda first: first, "duplicate id"),
    ("aliases.tsv", lambda first: first, "duplicate variant"),
    ("aliases.tsv", lambda first: "\t".join([first.split("\t")[0], "のしのし", "synonym"]), "duplicate variant"),
])
def test_duplicates_raise_data_error(tmp_path: Path, filename: str, row_of, problem: str) -> None:
    folder = copy_lexicon(tmp_path)
    path = folder / filename
    first = path.read_text(encoding="utf-8").splitlines()[first_data_line(path) - 1]
    line = append_row(path, row_of(first))
    with pytest.raises(DataError) as info:
        load_lexicon(folder)
    assert filename in info.value.en and f"line {line}" in info.value.en, info.value.en
    assert problem in info.value.en, info.value.en


@pytest.mark.parametrize("filename", ["words.tsv", "situations.tsv", "aliases.tsv"])
def test_missing_file(tmp_path: Path, filename: str) -> None:
    folder = copy_lexicon(tmp_path)
    (folder / filename).unlink()
    with pytest.raises(DataError) as info:
        load_lexicon(folder)
    assert filename in info.value.en and "missing" in info.value.en
    assert filename in info.value.ja


def test_missing_directory(tmp_path: Path) -> None:
    with pytest.raises(DataError):
        load_lexicon(tmp_path / "nowhere")


@pytest.mark.parametrize("filename", ["words.tsv", "situations.tsv", "aliases.tsv"])
def test_bad_header(tmp_path: Path, filename: str) -> None:
    folder = copy_lexicon(tmp_path)
    path = folder / filename
    path.write_text(path.read_text(encoding="utf-8").replace("\tbasic", "\tbasik", 1)
                    .replace("variant\t", "varient\t", 1), encoding="utf-8")
    with pytest.raises(DataError) as info:
        load_lexicon(folder)
    assert filename in info.value.en and "header" in info.value.en


def test_not_utf8(tmp_path: Path) -> None:
    folder = copy_lexicon(tmp_path)
    path = folder / "words.tsv"
    path.write_bytes(path.read_text(encoding="utf-8").encode("shift_jis", errors="replace"))
    with pytest.raises(DataError) as info:
        load_lexicon(folder)
    assert "words.tsv" in info.value.en and "UTF-8" in info.value.en


# --- the tokenizer knows the headwords ----------------------------------------------------------


@pytest.fixture(scope="module")
def tagger():
    fugashi = pytest.importorskip("fugashi")
    unidic_lite = pytest.importorskip("unidic_lite")
    tagger = fugashi.Tagger(f'-d "{unidic_lite.DICDIR}"')
    assert "unidic_lite" in tagger.dictionary_info[0]["filename"]
    return tagger


def test_headwords_are_known_to_unidic_lite(lexicon: Lexicon, tagger) -> None:
    for w in lexicon.words:
        tokens = tagger(w.headword)
        assert tokens, w.headword
        assert not any(t.is_unk for t in tokens), f"{w.headword}: {[t.surface for t in tokens]}"
        assert tokens[0].feature.lemma is not None, w.headword


def test_mimetics_are_one_or_two_tokens(lexicon: Lexicon, tagger) -> None:
    """Mimetics must be findable as a word, not a chain of fragments (e.g. むすっと = むすっ + と)."""
    for w in lexicon.words:
        if w.kind == "mimetic":
            assert len(tagger(w.headword)) <= 2, w.headword


def test_phrases_are_short(lexicon: Lexicon, tagger) -> None:
    for w in lexicon.words:
        assert len(tagger(w.headword)) <= 6, w.headword
