"""Damaged data: every file actorsh reads, missing, truncated, garbled or unreadable.

Each case ends in a clear message naming the file (and, for the installed data, what to
do), the documented exit code and no traceback; caches rebuild themselves; a damaged
file of the person's (learned words) is never written over.

Paths are redirected to copies in ``tmp_path``: the installed lexicon and corpus through
``actorsh.corpus.lexicon.LEXICON_DIR`` / ``actorsh.corpus.walks.CORPUS_PATH`` / ``actorsh.model.source.DATA_DIR``
(in-process, memoised loaders cleared), the person's files through ``ACTORSH_HOME`` and
``XDG_CACHE_HOME``, logs and BVH files by their command-line paths. A few cases run the
real program on a copy of the package. Permission cases (chmod 000) cannot be tested as
root (root reads anything): a directory standing where the file should be plays
"unreadable" instead, and the chmod case is skipped when running as root.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import random
import shutil
from pathlib import Path
from typing import Callable, Iterator

import pytest

from actorsh import cli
from actorsh.errors import EXIT_CHECK_FAILED, EXIT_DATA, EXIT_OK, EXIT_USAGE
from actorsh.paths import DATA_DIR, LEXICON_DIR
from tests.hardening.conftest import REPO, child_env, run_actorsh

IS_ROOT = hasattr(os, "geteuid") and os.geteuid() == 0


# ---------------------------------------------------------------------------------------
# Ways to damage a file


def _noise(seed: int, size: int) -> bytes:
    """``size`` random bytes (seeded)."""
    rng = random.Random(seed)
    return bytes(rng.randrange(256) for _ in range(size))


def _truncate(path: Path) -> None:
    data = path.read_bytes()
    cut = len(data) // 2
    while cut < len(data) and data[cut:cut + 1] in (b"\n", b"\t"):
        cut += 1
    line_start = data.rfind(b"\n", 0, cut) + 1
    first_tab = data.find(b"\t", line_start)
    if 0 <= first_tab < cut:  # cut inside the row's first cells: too few columns
        cut = first_tab + 1
    path.write_bytes(data[:cut])


def _garble(path: Path) -> None:
    path.write_bytes(_noise(len(path.name), max(64, path.stat().st_size // 4)))


def _utf16(path: Path) -> None:
    path.write_bytes(path.read_text(encoding="utf-8").encode("utf-16"))


def _shift_jis(path: Path) -> None:
    path.write_bytes(path.read_text(encoding="utf-8").encode("shift_jis", errors="replace"))


def _empty(path: Path) -> None:
    path.write_bytes(b"")


def _missing(path: Path) -> None:
    path.unlink()


def _directory(path: Path) -> None:
    """Unreadable: a directory where the file should be (EISDIR works as root too)."""
    path.unlink()
    path.mkdir()
    (path / "x").write_text("x")


DAMAGE: dict[str, Callable[[Path], None]] = {
    "missing": _missing, "truncated": _truncate, "garbled": _garble, "utf16": _utf16, "shift_jis": _shift_jis,
    "empty": _empty, "directory": _directory,
}


def _fingerprint(path: Path) -> str:
    """Bytes of a file (or a marker for a directory / nothing) as a hash."""
    if path.is_dir():
        return "dir:" + ",".join(sorted(p.name for p in path.iterdir()))
    if not path.exists():
        return "absent"
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _main(argv: list[str], capsys: pytest.CaptureFixture[str], stdin: str = "") -> tuple[int, str, str]:
    """``actorsh ARGV`` in-process (any exception but the documented ones fails the test)."""
    import sys

    old = sys.stdin
    sys.stdin = io.TextIOWrapper(io.BytesIO(stdin.encode("utf-8")), encoding="utf-8")
    try:
        code = cli.main(argv)
    finally:
        sys.stdin = old
    out, err = capsys.readouterr()
    assert "Traceback" not in err and "Traceback" not in out
    assert "内部エラー" not in err and "internal error" not in err  # the last-resort handler: a bug
    return code, out, err


# ---------------------------------------------------------------------------------------
# The installed lexicon, corpus and model caches


@pytest.fixture
def installed(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """A copy of the shipped ``lexicon/`` and ``data/`` used as the installed data."""
    from actorsh.corpus import walks as corpus
    from actorsh.model import source as model_source
    from actorsh.corpus import lexicon as vocab
    root = tmp_path / "pkg"
    shutil.copytree(LEXICON_DIR, root / "lexicon")
    shutil.copytree(DATA_DIR, root / "data")
    monkeypatch.setattr(vocab, "LEXICON_DIR", root / "lexicon")
    monkeypatch.setattr(corpus, "CORPUS_PATH", root / "data" / corpus.CORPUS_FILE)
    monkeypatch.setattr(model_source, "DATA_DIR", root / "data")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.setenv("ACTORSH_HOME", str(tmp_path / "home"))
    clear = [model_source.shipped_lexicon, model_source.shipped_corpus, model_source.shipped_source,
             model_source.shipped_model]
    for function in clear:
        function.cache_clear()
    yield root
    for function in clear:
        function.cache_clear()


LEXICON_FILES = ("words.tsv", "aliases.tsv", "situations.tsv")


@pytest.mark.parametrize("name", LEXICON_FILES)
@pytest.mark.parametrize("damage", sorted(DAMAGE))
def test_damaged_lexicon_file_exits_3_naming_it(installed: Path, tmp_path: Path, name: str, damage: str,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    """The shell on a damaged lexicon file: exit 3, the file named, what to do, nothing written."""
    target = installed / "lexicon" / name
    DAMAGE[damage](target)
    code, out, err = _main(["--script", "-", "--json", "--out", str(tmp_path / "o")], capsys, "うきうき\n")
    assert code == EXIT_DATA, err
    assert out == ""
    assert name in err and "入れ直して" in err, err
    assert not (tmp_path / "o").exists()  # nothing started, nothing written


@pytest.mark.parametrize("damage", sorted(DAMAGE))
def test_damaged_corpus_exits_3_naming_it(installed: Path, tmp_path: Path, damage: str,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    """The shell, ``walk`` and ``model show`` on a damaged corpus file: exit 3, the file named."""
    target = installed / "data" / "corpus.tsv"
    DAMAGE[damage](target)
    code, out, err = _main(["--script", "-", "--json", "--out", str(tmp_path / "o")], capsys, "うきうき\n")
    assert code == EXIT_DATA and out == "", err
    assert "corpus.tsv" in err and "actorsh corpus build" in err, err
    code, out, err = _main(["--lang", "en", "model", "show"], capsys)
    assert code == EXIT_DATA and "corpus.tsv" in err and "reinstall" in err, err


@pytest.mark.parametrize("keep", [0, 3], ids=["header-only", "two-walks"])
def test_a_corpus_too_small_for_a_tree_names_the_file(installed: Path, tmp_path: Path, keep: int,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    """A corpus that parses but cannot make a model (no walks / one emotion): exit 3, the file named."""
    target = installed / "data" / "corpus.tsv"
    lines = target.read_text(encoding="utf-8").splitlines(keepends=True)
    header = next(i for i, line in enumerate(lines) if line.startswith("id\t"))
    target.write_text("".join(lines[:header + 1 + keep]), encoding="utf-8")
    for name in ("model-weighted.npz", "model-unweighted.npz"):
        (installed / "data" / name).unlink()
    code, _, err = _main(["--script", "-", "--json", "--out", str(tmp_path / "o")], capsys, "うきうき\n")
    assert code == EXIT_DATA and "corpus.tsv" in err, err


@pytest.mark.slow
@pytest.mark.parametrize("damage", ["truncated", "directory", pytest.param("garbled", marks=pytest.mark.slow),
                                    pytest.param("empty", marks=pytest.mark.slow)])
def test_damaged_model_caches_are_rebuilt(installed: Path, tmp_path: Path, damage: str,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    """Shipped and user caches damaged: the shell rebuilds into the user cache and answers; exit 0."""
    from actorsh.model.store import load_model
    from actorsh.model.source import FEATURES_FILE, shipped_source

    cache = tmp_path / "cache" / "actorsh"
    cache.mkdir(parents=True)
    for name in ("model-weighted.npz", "model-unweighted.npz"):
        shutil.copy(installed / "data" / name, cache / name)
        DAMAGE[damage](installed / "data" / name)
        DAMAGE["garbled"](cache / name)
    (cache / FEATURES_FILE).write_bytes(b"PK\x03\x04 not really a zip")
    shipped_before = _fingerprint(installed / "data" / "model-weighted.npz")
    code, out, err = _main(["--script", "-", "--json", "--seed", "1", "--out", str(tmp_path / "o")], capsys,
                           "うきうき\n全然違う\n")
    assert code == EXIT_OK, err
    assert [json.loads(line)["intent"] for line in out.splitlines()] == ["emotion", "feedback"]
    key = shipped_source().key
    load_model(cache / "model-weighted.npz", key, weighted=True)  # rebuilt, valid
    assert _fingerprint(installed / "data" / "model-weighted.npz") == shipped_before  # package left alone


@pytest.mark.slow
def test_a_cache_folder_that_cannot_be_written_is_not_an_error(installed: Path, tmp_path: Path,
                                                               monkeypatch: pytest.MonkeyPatch,
                                                               capsys: pytest.CaptureFixture[str]) -> None:
    """``XDG_CACHE_HOME`` is a file: caches cannot be stored, the model is built in memory; exit 0."""
    blocker = tmp_path / "cache-file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("XDG_CACHE_HOME", str(blocker))
    (installed / "data" / "model-weighted.npz").write_bytes(b"garbage")
    code, out, err = _main(["--script", "-", "--json", "--out", str(tmp_path / "o")], capsys, "とぼとぼ\n")
    assert code == EXIT_OK and json.loads(out)["basic"] == "sad", err
    assert blocker.read_text() == "not a folder"


@pytest.mark.slow
def test_the_real_program_on_a_damaged_package(tmp_path: Path) -> None:
    """End to end, on a copy laid out as installed (lexicon and data inside the package):
    damaged lexicon → exit 3; damaged cache → rebuilt."""
    package = tmp_path / "site" / "actorsh"
    shutil.copytree(REPO / "actorsh", package, ignore=shutil.ignore_patterns("__pycache__"))
    for shipped in ("lexicon", "data"):
        shutil.copytree(REPO / shipped, package / shipped)
    env = child_env(tmp_path / "home", PYTHONPATH=str(tmp_path / "site"), XDG_CACHE_HOME=str(tmp_path / "cache"))
    _garble(package / "lexicon" / "aliases.tsv")
    done = run_actorsh(["--script", "-", "--json", "--out", "o"], tmp_path, env=env, stdin="うきうき\n")
    assert done.returncode == EXIT_DATA and done.stdout == b""
    err = done.stderr.decode("utf-8")
    assert "aliases.tsv" in err and "Traceback" not in err and err.count("\n") == 1, err
    shutil.copy(REPO / "lexicon" / "aliases.tsv", package / "lexicon" / "aliases.tsv")
    _truncate(package / "data" / "model-weighted.npz")
    done = run_actorsh(["--script", "-", "--json", "--out", "o"], tmp_path, env=env, stdin="うきうき\n")
    assert done.returncode == EXIT_OK and done.stderr == b"", done.stderr.decode()
    assert (tmp_path / "cache" / "actorsh" / "model-weighted.npz").is_file()


# ---------------------------------------------------------------------------------------
# The person's learned words


LEXICON_DAMAGE = {
    "truncated-json": b'{"version": 1, "words": {"\xe3\x81\xa6\xe3\x81\x8f": {"basic": "jo',
    "garbled": _noise(3, 300),
    "utf16": json.dumps({"version": 1, "words": {}}).encode("utf-16"),
    "latin1": '{"version": 1, "words": {"caf\u00e9": {"basic": "joy"}}}'.encode("latin-1"),
    "wrong-version": b'{"version": 99, "words": {}}',
    "not-an-object": b"[1, 2, 3]",
    "bad-entry": b'{"version": 1, "words": {"x": "joy"}}',
    "bad-basic": b'{"version": 1, "words": {"x": {"basic": ["joy"]}}}',
    "nul": b"\x00" * 50,
}


@pytest.mark.parametrize("damage", sorted(LEXICON_DAMAGE) + ["directory"])
def test_a_damaged_learned_words_file_is_never_written_over(tmp_path: Path, damage: str,
                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    """Load warns; answering a question does not learn; the file stays byte-identical."""
    from actorsh.cli import build_parser
    from actorsh.shell.main import build_shell

    home = tmp_path / "home"
    home.mkdir()
    monkeypatch.setenv("ACTORSH_HOME", str(home))
    target = home / "learned_words.json"
    if damage == "directory":
        target.mkdir()
    else:
        target.write_bytes(LEXICON_DAMAGE[damage])
    before = _fingerprint(target)
    warnings = io.StringIO()
    args = build_parser().parse_args(["--script", "-", "--json", "--seed", "2", "--out", str(tmp_path / "o")])
    shell = build_shell(args, warn=warnings)
    try:
        warned = warnings.getvalue()
        assert "learned_words.json" in warned and ("上書きしません" in warned or "読めません" in warned), warned
        records = [shell.run_line(text) for text in ("てくてく", "1", "てくてく", "ぽわぽわ", "2")]
    finally:
        shell.close()
    assert records[1]["intent"] == "emotion" and records[1]["motion"] is not None  # the walk is still shown
    assert "learned" not in records[1] and "learned_words.json" in records[1]["message"]
    assert records[2]["intent"] == "unknown"  # not learned
    assert _fingerprint(target) == before
    assert not list(home.glob(".learned_words.json.*"))  # no temporary file left behind


def test_a_valid_learned_words_file_with_extra_fields_is_kept(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Learning keeps entries written by others (fields actorsh does not know are not an error)."""
    from actorsh.nlu.user_lexicon import UserLexicon

    path = tmp_path / "learned_words.json"
    path.write_text('{"version": 1, "words": {"ぽわぽわ": {"basic": "joy", "note": 1}}, "extra": true}',
                    encoding="utf-8")
    learned = UserLexicon.load(path).learn("てくてく", "sad")
    assert learned.basic_of("ぽわぽわ") == "joy" and learned.basic_of("てくてく") == "sad"
    assert json.loads(path.read_text(encoding="utf-8"))["words"]["てくてく"]["basic"] == "sad"


@pytest.mark.skipif(IS_ROOT, reason="root reads files whatever their mode; the directory case covers EACCES-like errors")
def test_an_unreadable_learned_words_file_is_reported(tmp_path: Path) -> None:
    """chmod 000 (non-root only): a clear DataError naming the file, the file untouched."""
    from actorsh.errors import DataError
    from actorsh.nlu.user_lexicon import UserLexicon

    path = tmp_path / "learned_words.json"
    path.write_text('{"version": 1, "words": {}}', encoding="utf-8")
    path.chmod(0)
    try:
        with pytest.raises(DataError, match="learned_words.json"):
            UserLexicon.load(path)
        assert UserLexicon.load(path, strict=False).problem
    finally:
        path.chmod(0o644)


# ---------------------------------------------------------------------------------------
# Session logs (actorsh report)


def _log(tmp_path: Path) -> Path:
    from actorsh.shell.log import SessionLog

    clock = iter([0.0, 1.0, 5.0])
    log = SessionLog(tmp_path / "session.jsonl", {"weighted": True}, clock=lambda: next(clock))
    log.turn({"line": 1, "intent": "emotion", "search": 1, "presented": True, "motion": "m0001"})
    log.turn({"line": 2, "intent": "accept", "search": 1, "presented": False, "motion": "m0001", "satisfaction": 4})
    log.close()
    return tmp_path / "session.jsonl"


def test_report_skips_a_torn_last_line_with_a_warning(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A log killed mid-record: the complete turns count, the torn line is named on stderr, exit 0."""
    path = _log(tmp_path)
    with open(path, "ab") as handle:
        handle.write('{"event":"turn","time":"2026-'.encode())
    code, out, err = _main(["report", str(path), "--json"], capsys)
    assert code == EXIT_OK
    assert json.loads(out)["II"]["found"] == 1
    assert "session.jsonl" in err and "4" in err


def test_a_session_appended_after_a_torn_line_is_not_lost(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A crash leaves a torn line; the next run in the same folder starts its log on a new line."""
    from actorsh.shell.log import SessionLog, read_log

    path = _log(tmp_path)
    with open(path, "ab") as handle:
        handle.write(b'{"event":"turn","li')
    log = SessionLog(path, {"weighted": False})
    log.turn({"line": 1, "intent": "emotion", "search": 1, "presented": True, "motion": "m0002"})
    log.close()
    events = [record["event"] for record in read_log(path)]
    assert events == ["start", "turn", "turn", "start", "turn"]


@pytest.mark.parametrize("content", [
    _noise(5, 4000),
    b"\x00" * 100,
    '{"event":"start"}\n{"event":"turn","search":1,"intent":"accept","motion":"m","elapsed":"abc",'
    '"satisfaction":true}\n[1]\n"x"\n{"event":"turn","search":1e400}\n'.encode(),
    '{"event":"start","weighted":false}\n{"event":"turn","search":1,"intent":"emotion","elapsed":NaN}\n'
    '{"event":"turn","search":1,"intent":"accept","motion":"m","elapsed":Infinity,"satisfaction":9}\n'.encode(),
    "\ufeff".encode() + json.dumps({"event": "start"}).encode("utf-16"),
], ids=["garbled", "nul", "odd-types", "non-finite", "utf16"])
def test_report_on_a_damaged_log_warns_and_exits_0(tmp_path: Path, content: bytes,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    """Garbage or odd values in a log: no traceback, a warning naming the file, a table — or,
    when not one session record survives, exit 3 saying so (an empty table would mislead)."""
    path = tmp_path / "session.jsonl"
    path.write_bytes(content)
    code, out, err = _main(["report", str(path), "--json"], capsys)
    assert "Traceback" not in err
    if b'"event":"start"' not in content:
        assert code == EXIT_DATA and out == "" and "session.jsonl" in err
        return
    assert code == EXIT_OK
    table = json.loads(out)
    for system in ("I", "II"):
        assert table[system]["satisfaction"] is None or 1 <= table[system]["satisfaction"] <= 5
        assert table[system]["time"] is None or table[system]["time"] >= 0
    if b"[1]" in content or b"\x00" in content or content[:1] not in (b"{",):
        assert "session.jsonl" in err


@pytest.mark.parametrize("damage", ["missing", "directory-of-nothing"])
def test_report_on_a_missing_log(tmp_path: Path, damage: str, capsys: pytest.CaptureFixture[str]) -> None:
    """A missing log, or a folder without logs, is exit 3 naming it."""
    if damage == "missing":
        code, _, err = _main(["report", str(tmp_path / "nothing.jsonl")], capsys)
        assert code == EXIT_DATA and "nothing.jsonl" in err
    else:
        (tmp_path / "empty").mkdir()
        code, out, err = _main(["report", str(tmp_path / "empty"), "--json"], capsys)
        assert code == EXIT_DATA and out == "" and "empty" in err


# ---------------------------------------------------------------------------------------
# BVH inputs: validate, corpus import


def _good_bvh() -> str:
    from actorsh.bvh import format_bvh
    from actorsh.motion import gait
    from actorsh.motion.export import motion_to_document

    return format_bvh(motion_to_document(gait.generate(None, cycles=1, fps=30.0, seed=0)))


def _deep_bvh(depth: int) -> str:
    joint = "JOINT a\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
    values = " ".join(["0"] * (6 + 3 * depth))
    return ("HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation "
            "Yrotation\n" + joint * depth + "End Site\n{\nOFFSET 0 1 0\n}\n" + "}\n" * (depth + 1)
            + f"MOTION\nFrames: 1\nFrame Time: 0.033333\n{values}\n")


def _bvh_cases() -> dict[str, bytes]:
    good = _good_bvh().encode()
    return {
        "truncated": good[: len(good) * 2 // 3],
        "garbled": _noise(9, 3000),
        "utf16": good.decode().encode("utf-16"),
        "empty": b"",
        "nul": b"\x00" * 64,
        "open-brace": b"HIERARCHY\nROOT Hips\n{\n",
        "nan": good.replace(b"MOTION\n", b"MOTION\n").rsplit(b"\n", 2)[0] + b"\n" + b" ".join([b"nan"] * 3) + b"\n",
        "huge-frames": good.replace(b"Frames: ", b"Frames: 99999999999999999999"),
        "deep-5000": _deep_bvh(5000).encode(),
    }


@pytest.mark.parametrize("case", sorted(_bvh_cases()))
def test_validate_on_damaged_bvh_exits_1_with_line_messages(tmp_path: Path, case: str,
                                                            capsys: pytest.CaptureFixture[str]) -> None:
    """Damaged BVH: ``validate`` reports errors with file:line and exits 1 (never a traceback)."""
    path = tmp_path / f"{case}.bvh"
    path.write_bytes(_bvh_cases()[case])
    code, out, _ = _main(["validate", str(path)], capsys)
    assert code == EXIT_CHECK_FAILED
    assert f"{case}.bvh:" in out and "error" in out


@pytest.mark.parametrize("damage", ["missing", "directory"])
def test_validate_on_an_unreadable_file_exits_3(tmp_path: Path, damage: str,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    """A missing file or a directory: exit 3 naming it; the other files are still checked."""
    good = tmp_path / "good.bvh"
    good.write_text(_good_bvh(), encoding="utf-8")
    bad = tmp_path / "bad.bvh"
    if damage == "directory":
        bad.mkdir()
    code, out, err = _main(["validate", str(bad), str(good)], capsys)
    assert code == EXIT_DATA and "bad.bvh" in err and "2" in out


def test_corpus_import_skips_damaged_files_naming_each(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A library of damaged BVH files: each one named with its problem, exit 3, nothing written."""
    library = tmp_path / "lib"
    library.mkdir()
    for index, (case, data) in enumerate(sorted(_bvh_cases().items())):
        (library / f"walk_{'happy' if index % 2 else 'sad'}_{case}.bvh").write_bytes(data)
    (library / "walk_sad_dir.bvh").mkdir()
    code, _, err = _main(["corpus", "import", str(library), "--label-pattern", "walk_([a-z]+)_",
                          "--basic-map", "happy=joy,sad=sad", "--out", str(tmp_path / "out")], capsys)
    assert code == EXIT_DATA
    for case in _bvh_cases():
        assert f"_{case}.bvh" in err, case
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


@pytest.mark.parametrize("labels", [b"", _noise(1, 200),
                                    "file,label\n".encode("utf-16"), None], ids=["empty", "garbled", "utf16", "missing"])
def test_corpus_import_with_a_damaged_label_file(tmp_path: Path, labels: bytes | None,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    """A damaged or missing ``--labels`` CSV: exit 3 naming it (an empty one is bad usage by design: 2)."""
    library = tmp_path / "lib"
    library.mkdir()
    (library / "a.bvh").write_text(_good_bvh(), encoding="utf-8")
    csv = tmp_path / "labels.csv"
    if labels is not None:
        csv.write_bytes(labels)
    code, _, err = _main(["corpus", "import", str(library), "--labels", str(csv), "--out", str(tmp_path / "out")],
                         capsys)
    assert code == (EXIT_USAGE if labels == b"" else EXIT_DATA) and "labels.csv" in err, err


# ---------------------------------------------------------------------------------------
# The REPL's history file


@pytest.mark.parametrize("damage", ["garbled", "directory", "nul"])
def test_the_repl_survives_a_damaged_history_file(tmp_path: Path, damage: str) -> None:
    """``<data dir>/history`` garbled or a folder: the REPL runs (in-memory history if need be)."""
    from prompt_toolkit.application import create_app_session
    from prompt_toolkit.input import create_pipe_input
    from prompt_toolkit.output import DummyOutput
    from rich.console import Console

    from actorsh.model.source import shipped_lexicon
    from actorsh.shell.repl import WordIndex, make_prompt_session, run_repl
    from tests.hardening.conftest import make_shell

    history = tmp_path / "history"
    if damage == "directory":
        history.mkdir()
    else:
        history.write_bytes(_noise(4, 3000) if damage == "garbled" else b"\x00" * 200)
    before = _fingerprint(history)
    shell = make_shell("--seed 1", tmp_path / "out")
    console = Console(file=io.StringIO(), width=80, color_system=None)
    try:
        with create_pipe_input() as pipe:
            pipe.send_text("うきうき\r惜しい\r\x04")
            with create_app_session(input=pipe, output=DummyOutput()):
                session = make_prompt_session(shell, WordIndex.from_lexicon(shipped_lexicon()), history, input=pipe,
                                              output=DummyOutput())
                assert run_repl(shell, console, session, weighted=True, policy="paper") == 0
    finally:
        shell.close()
    assert sum(line.startswith("▶") for line in console.file.getvalue().splitlines()) == 2  # type: ignore[attr-defined]
    if damage == "directory":
        assert _fingerprint(history) == before
