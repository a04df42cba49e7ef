"""Where the shipped emotion model comes from: corpus → features → model, each cached.

The chain (``docs/shell.md`` §5):

1. the corpus (:func:`actorsh.corpus.walks.load_corpus`, the shipped ``data/corpus.tsv``);
2. its features: every walk regenerated with :func:`actorsh.corpus.walks.walk_motion`
   (:data:`FEATURE_CYCLES` cycles at :data:`FEATURE_FPS` fps) and reduced by
   :func:`actorsh.model.features.gait_features` — ≈ 1.3 s for 450 walks, so cached as
   ``features.npz``;
3. one :class:`~actorsh.model.EmotionModel` per variant (weighted = System II, unweighted =
   System I), cached as ``model-weighted.npz`` / ``model-unweighted.npz``.

Every cache carries a **key**: SHA-256 over the corpus content hash, the lexicon content
hash, the generator version (a hash of the source files that shape a walk and its
features) and the feature settings. Caches are looked up first in the package folder
(``data/``, written by ``actorsh model build``) and then in the person's cache
folder (``$XDG_CACHE_HOME/actorsh`` or ``~/.cache/actorsh``). A missing, damaged or stale
cache is rebuilt into the person's cache folder (the package folder may be read-only); a
cache that cannot be written is not an error.
"""

from __future__ import annotations

import functools
import hashlib
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from actorsh.atomic import write_npz_atomic
from actorsh.errors import DataError, OutputError
from actorsh.paths import DATA_DIR, PACKAGE_DIR

FEATURE_CYCLES = 2
"""Gait cycles regenerated per walk for its features."""
FEATURE_FPS = 30.0
"""Frame rate of the regenerated walks (≥ 55 frames per cycle keeps DFT errors < 1 %)."""
FEATURES_FILE = "features.npz"
FEATURES_FORMAT = 1

def _generator_sources() -> tuple[str, ...]:
    """Source files whose change can change a regenerated walk or its features.

    Every module of :mod:`actorsh.motion` (the generator, one module per sub-motion, and
    what it stands on) and :mod:`actorsh.model.features`, as paths relative to the package.
    """
    motion = sorted(f"motion/{path.name}" for path in (PACKAGE_DIR / "motion").glob("*.py"))
    return (*motion, "model/features.py")


def model_file(weighted: bool) -> str:
    """File name of a model cache: ``model-weighted.npz`` or ``model-unweighted.npz``."""
    return "model-weighted.npz" if weighted else "model-unweighted.npz"


def user_cache_dir() -> Path:
    """The person's cache folder: ``$XDG_CACHE_HOME/actorsh`` or ``~/.cache/actorsh``."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base).expanduser() / "actorsh"


@functools.lru_cache(maxsize=1)
def generator_version() -> str:
    """SHA-256 (hex, 16 digits) of the sources that shape a walk and its features."""
    digest = hashlib.sha256()
    for name in _generator_sources():
        path = PACKAGE_DIR / name
        digest.update(name.encode())
        try:
            digest.update(path.read_bytes())
        except OSError:
            digest.update(b"<missing>")
    return digest.hexdigest()[:16]


def cache_key(corpus_hash: str, lexicon_hash: str, generator: str | None = None) -> str:
    """The tag every cache of one corpus carries (see the module docstring)."""
    settings = f"cycles={FEATURE_CYCLES};fps={FEATURE_FPS:g};features={FEATURES_FORMAT}"
    text = "\x1f".join((corpus_hash, lexicon_hash, generator or generator_version(), settings))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


# ---------------------------------------------------------------------------------------
# Features


def compute_features(walks, progress: Callable[[int, int], None] | None = None) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Features of corpus walks, complex shape ``(N, 40, 4)``.

    Parameters
    ----------
    walks
        :class:`~actorsh.corpus.walks.CorpusWalk` objects.
    progress
        Called as ``progress(done, total)`` every 50 walks.
    """
    from actorsh.corpus.walks import walk_motion
    from actorsh.model.features import cycle_starts_from_phase, gait_features

    rows = []
    total = len(walks)
    for index, walk in enumerate(walks):
        motion = walk_motion(walk, cycles=FEATURE_CYCLES, fps=FEATURE_FPS)
        rows.append(gait_features(motion.dof_angles(), cycle_starts_from_phase(motion.phase), periodic=True))
        if progress is not None and (index + 1) % 50 == 0:
            progress(index + 1, total)
    return np.stack(rows) if rows else np.zeros((0, 40, 4), dtype=complex)


def save_features(path: Path, features: np.ndarray, ids: tuple[str, ...], key: str) -> Path:
    """Write a features cache atomically (``.npz``, no pickles)."""
    write_npz_atomic(path, "特徴量", "features", features=features, ids=np.array(ids, dtype=str), key=np.array(key),
                     format=np.array(FEATURES_FORMAT))
    return path


def load_features(path: Path, key: str, ids: tuple[str, ...]) -> np.ndarray:
    """Read a features cache; ``DataError`` when missing, damaged or for other inputs."""
    try:
        with np.load(path, allow_pickle=False) as npz:
            feats, stored_ids, stored_key = npz["features"], tuple(npz["ids"].tolist()), str(npz["key"])
            fmt = int(npz["format"])
    except FileNotFoundError as exc:
        raise DataError(f"{path} がありません", f"{path} does not exist") from exc
    except Exception as exc:  # noqa: BLE001 — any parse failure of a damaged file
        raise DataError(f"特徴量のキャッシュ {path} が壊れています", f"features cache {path} is damaged") from exc
    if fmt != FEATURES_FORMAT or stored_key != key or stored_ids != ids:
        raise DataError(f"特徴量のキャッシュ {path} は別のデータのものです", f"features cache {path} is stale")
    if feats.shape != (len(ids), feats.shape[1], 4) or not np.iscomplexobj(feats) or not np.all(np.isfinite(feats)):
        raise DataError(f"特徴量のキャッシュ {path} が壊れています", f"features cache {path} is damaged")
    return feats


# ---------------------------------------------------------------------------------------
# The source of one corpus's models


@dataclass
class ModelSource:
    """Models of one corpus, from caches or built.

    Parameters
    ----------
    corpus
        The :class:`~actorsh.corpus.walks.Corpus`.
    key
        :func:`cache_key` of the corpus (and lexicon and generator).
    search_dirs
        Folders searched for caches, in order.
    write_dir
        Folder a rebuilt cache is written to (``None``: never written).
    """

    corpus: object
    key: str
    search_dirs: tuple[Path, ...]
    write_dir: Path | None

    @property
    def ids(self) -> tuple[str, ...]:
        """Walk ids in corpus order."""
        return tuple(walk.id for walk in self.corpus.walks)  # type: ignore[attr-defined]

    @property
    def labels(self) -> tuple[str, ...]:
        """Basic emotion of every walk."""
        return tuple(walk.basic for walk in self.corpus.walks)  # type: ignore[attr-defined]

    def features(self) -> np.ndarray:
        """Complex ``(N, 40, 4)`` features: a cache if valid, else regenerated (and cached)."""
        cached = self._first_valid(lambda folder: load_features(folder / FEATURES_FILE, self.key, self.ids))
        if cached is not None:
            return cached
        feats = compute_features(self.corpus.walks)  # type: ignore[attr-defined]
        self._keep(lambda folder: save_features(folder / FEATURES_FILE, feats, self.ids, self.key))
        return feats

    def is_cached(self, weighted: bool) -> bool:
        """Whether a valid cache of this variant exists (so :meth:`model` takes milliseconds)."""
        return self._cached_model(weighted) is not None

    def model(self, weighted: bool):  # type: ignore[no-untyped-def]
        """The model of one variant: a valid cache, else built (and cached)."""
        from actorsh.model.emotion import build_model
        from actorsh.model.store import save_model

        cached = self._cached_model(weighted)
        if cached is not None:
            return cached
        model = build_model(self.features(), self.labels, self.ids, weighted=weighted, content_hash=self.key)
        self._keep(lambda folder: save_model(model, folder / model_file(weighted)))
        return model

    def build_all(self, folder: Path, progress: Callable[[int, int], None] | None = None) -> list[Path]:
        """Regenerate the features and build both models into ``folder`` (no cache is read).

        The models (≈ 60 kB each) are what is shipped; the features (≈ 1 MB) go to the
        person's cache folder only, when it can be written. ``progress(done, total)`` counts
        the walks whose features are done, then the two models (``total`` = walks + 2).

        Raises
        ------
        OutputError
            When ``folder`` cannot be written.
        """
        from actorsh.model.emotion import build_model
        from actorsh.model.store import save_model

        total = len(self.ids) + 2
        feats = compute_features(self.corpus.walks, None if progress is None else  # type: ignore[attr-defined]
                                 (lambda done, _walks: progress(done, total)))
        self._keep(lambda cache: save_features(cache / FEATURES_FILE, feats, self.ids, self.key))
        written = []
        for weighted in (True, False):
            model = build_model(feats, self.labels, self.ids, weighted=weighted, content_hash=self.key)
            written.append(save_model(model, folder / model_file(weighted)))
            if progress is not None:
                progress(len(self.ids) + len(written), total)
        return written

    # ------------------------------------------------------------------ cache plumbing
    def _cached_model(self, weighted: bool):  # type: ignore[no-untyped-def]
        from actorsh.model.store import load_model

        return self._first_valid(lambda folder: load_model(folder / model_file(weighted), self.key, weighted=weighted))

    def _first_valid(self, load: Callable[[Path], object]):  # type: ignore[no-untyped-def]
        """What ``load`` reads from the first search folder holding a valid cache, else ``None``."""
        for folder in self.search_dirs:
            try:
                return load(folder)
            except DataError:  # missing, damaged or stale: try the next folder, or rebuild
                continue
        return None

    def _keep(self, save: Callable[[Path], object]) -> None:
        """Cache a result in the writable folder; a cache that cannot be written is no error."""
        if self.write_dir is not None:
            try:
                save(self.write_dir)
            except OutputError:
                pass


def source_for(corpus, lexicon) -> ModelSource:  # type: ignore[no-untyped-def]
    """The :class:`ModelSource` of ``corpus`` with the shipped and the user cache folders."""
    key = cache_key(corpus.content_hash(), lexicon.content_hash())
    cache = user_cache_dir()
    return ModelSource(corpus=corpus, key=key, search_dirs=(DATA_DIR, cache), write_dir=cache)


class ShippedDataError(DataError):
    """A :class:`DataError` about the data installed with actorsh, with what to do about it."""


def _shipped_hint(exc: DataError) -> DataError:
    """``exc`` plus what a person can do when the *installed* lexicon or corpus is damaged."""
    if isinstance(exc, ShippedDataError):
        return exc
    return ShippedDataError(
        f"{exc.ja}（actorsh に同梱のデータです。actorsh を入れ直してください。コーパスは actorsh corpus build でも作り直せます）",
        f"{exc.en} (this is data installed with actorsh: reinstall actorsh; the corpus can also be rebuilt "
        f"with `actorsh corpus build`)",
        exc.exit_code,
    )


@functools.lru_cache(maxsize=1)
def shipped_lexicon():  # type: ignore[no-untyped-def]
    """The shipped lexicon (loaded once per process)."""
    from actorsh.corpus.lexicon import load_lexicon

    try:
        return load_lexicon()
    except DataError as exc:
        raise _shipped_hint(exc) from exc


@functools.lru_cache(maxsize=1)
def shipped_corpus():  # type: ignore[no-untyped-def]
    """The shipped corpus (loaded once per process)."""
    from actorsh.corpus.walks import load_corpus

    try:
        return load_corpus(lexicon=shipped_lexicon())
    except DataError as exc:
        raise _shipped_hint(exc) from exc


@functools.lru_cache(maxsize=1)
def shipped_source() -> ModelSource:
    """The :class:`ModelSource` of the shipped corpus."""
    return source_for(shipped_corpus(), shipped_lexicon())


@functools.lru_cache(maxsize=2)
def shipped_model(weighted: bool):  # type: ignore[no-untyped-def]
    """The shipped corpus's model of one variant (once per process)."""
    source = shipped_source()
    try:
        return source.model(weighted)
    except ShippedDataError:
        raise
    except DataError as exc:  # e.g. a corpus with too few walks or emotions to build a tree from
        from actorsh.corpus.walks import CORPUS_PATH

        raise _shipped_hint(DataError(f"{CORPUS_PATH} からモデルを作れません: {exc.ja}",
                                      f"cannot build the model from {CORPUS_PATH}: {exc.en}")) from exc
