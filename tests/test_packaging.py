"""The wheel carries the top-level ``lexicon/`` and ``data/`` (as ``actorsh/lexicon``,
``actorsh/data``), every module and every data file; installed copies — from the wheel and
editable — find them when run from another folder."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow  # the fast suite: README; CI runs these too (.ci/run)

REPO = Path(__file__).resolve().parents[1]
SHIPPED_FOLDERS = {"lexicon": "actorsh/lexicon", "data": "actorsh/data"}


def _tracked_files() -> list[str]:
    """The files of the checkout git knows (what a clean clone has); ``[]`` outside git."""
    try:
        listing = subprocess.run(["git", "ls-files", "-z"], cwd=REPO, capture_output=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        return []
    return [name for name in listing.stdout.decode().split("\0") if name and (REPO / name).is_file()]


@pytest.fixture(scope="module")
def clean_copy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The tracked files copied elsewhere, so no stale ``build/`` of the checkout leaks in."""
    files = _tracked_files()
    if not files:
        pytest.skip("not a git checkout")
    target = tmp_path_factory.mktemp("src") / "actorsh-src"
    for name in files:
        (target / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(REPO / name, target / name)
    return target


@pytest.fixture(scope="module")
def wheel(clean_copy: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("wheel")
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(out), str(clean_copy)],
                   check=True, capture_output=True)
    (built,) = out.glob("actorsh-*.whl")
    return built


def _expected_members() -> set[str]:
    """Every tracked package module and data file, named as the wheel must hold it."""
    expected = set()
    for name in _tracked_files():
        top, _, rest = name.partition("/")
        if top == "actorsh" and "__pycache__" not in name:
            expected.add(name)
        elif top in SHIPPED_FOLDERS and rest:
            expected.add(f"{SHIPPED_FOLDERS[top]}/{rest}")
    return expected


def test_the_wheel_holds_every_module_and_the_shipped_lexicon_and_data(wheel: Path) -> None:
    members = set(zipfile.ZipFile(wheel).namelist())
    missing = sorted(_expected_members() - members)
    assert not missing, f"missing from the wheel: {missing}"
    for needed in ("actorsh/lexicon/words.tsv", "actorsh/lexicon/situations.tsv", "actorsh/lexicon/aliases.tsv",
                   "actorsh/data/corpus.tsv", "actorsh/data/model-weighted.npz", "actorsh/data/model-unweighted.npz",
                   "actorsh/library/rigs/bandai.tsv", "actorsh/web/viewer.js"):
        assert needed in members
    assert not [m for m in members if m.startswith(("lexicon/", "data/", "tests/"))], "nothing outside the package"


def _site_packages_pth(venv: Path) -> None:
    """Let a new venv see this test environment's dependencies (numpy, fugashi …) offline.

    Only the dependencies: the test environment's own actorsh (a regular install in CI, an
    editable one in a developer's venv) is left out, or it would shadow the copy under test and
    make pip think actorsh is already installed.
    """
    (site,) = venv.glob("lib/python*/site-packages")
    deps = venv / "deps"
    deps.mkdir()
    own = ("actorsh", "__editable__", "_actorsh", "__pycache__")
    folders = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    for folder in sorted(folders):
        for entry in Path(folder).iterdir():
            if not entry.name.startswith(own) and not (deps / entry.name).exists():
                (deps / entry.name).symlink_to(entry)
    (site / "_deps.pth").write_text(f"{deps}\n", encoding="utf-8")


def _run_installed(python: Path, elsewhere: Path) -> dict[str, object]:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["XDG_CACHE_HOME"] = str(elsewhere / "cache")  # only the installed copy's shipped caches count
    code = ("import json, actorsh, actorsh.paths as p\n"
            "from actorsh.model.source import shipped_source\n"
            "print(json.dumps({'package': actorsh.__file__, 'lexicon': str(p.LEXICON_DIR), 'data': str(p.DATA_DIR),"
            " 'cached': shipped_source().is_cached(True)}))")
    found = subprocess.run([str(python), "-c", code], cwd=elsewhere, env=env, capture_output=True, text=True)
    assert found.returncode == 0, found.stderr
    info = json.loads(found.stdout)
    looked_up = subprocess.run([str(python), "-m", "actorsh", "lookup", "うきうき", "--json"], cwd=elsewhere, env=env,
                               capture_output=True, text=True)
    assert looked_up.returncode == 0, looked_up.stderr
    info["lookup"] = json.loads(looked_up.stdout)
    return info


@pytest.mark.parametrize("editable", [False, True], ids=["wheel", "editable"])
def test_an_installed_copy_run_from_another_folder_finds_its_lexicon_and_data(
        editable: bool, wheel: Path, clean_copy: Path, tmp_path: Path) -> None:
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    _site_packages_pth(venv)
    python = venv / "bin" / "python"
    source = ["-e", str(clean_copy)] if editable else [str(wheel)]
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "-q", *source],
                   check=True, capture_output=True)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    info = _run_installed(python, elsewhere)
    if editable:
        assert Path(str(info["package"])).is_relative_to(clean_copy)
        assert info["lexicon"] == str(clean_copy / "lexicon") and info["data"] == str(clean_copy / "data")
    else:
        assert Path(str(info["package"])).is_relative_to(venv)
        assert info["lexicon"].endswith("site-packages/actorsh/lexicon")  # type: ignore[union-attr]
        assert info["data"].endswith("site-packages/actorsh/data")  # type: ignore[union-attr]
    assert info["cached"] is True, "the shipped model caches are found and valid in the installed copy"
    assert info["lookup"]["word"] == "うきうき" and info["lookup"]["basic"] == "joy"  # type: ignore[index]
