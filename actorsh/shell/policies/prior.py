"""The protocol's prior: where the walk a person imagines for a word lies in parameter space.

The collection protocol (:mod:`actorsh.corpus.protocol`) dials a word's walk as *the word's gait
prototype at some intensity* + *a personal style bias* + *dialing noise*. A person at the
shell who types the word imagines a walk made the same way, so the best prior for it is the
same recipe — with the unknowns (intensity, bias, noise) **estimated from the corpus walks**,
never read from the protocol's constants or from any simulated user:

* **Intensity.** Each corpus walk's acted intensity is recovered by projecting its parameter
  units onto its word's prototype line (:func:`acted_intensity`:
  ``k = ⟨u − u₀, p − u₀⟩ / ‖p − u₀‖²``, ``u₀`` the neutral walk, ``p`` the prototype at 1).
  The prior of ``k`` for a word of basic emotion ``b`` is the empirical distribution of the
  recovered ``k`` of the corpus walks of ``b``.
* **Style and noise.** The residuals ``u − u_word(k)`` of the corpus walks are split into
  the *style* of the subject who dialed them (the mean residual of that subject's walks)
  and *dialing noise* (the rest). A new person's style is unknown: Gaussian with the
  spread of the corpus subjects' styles (:attr:`ProtocolPrior.style_spread`) — or, once
  the person has accepted walks, the estimate :func:`update_style` makes of theirs. The
  noise is resampled from the corpus's noise residuals (keeping their correlations) plus a
  little Gaussian smoothing (:data:`SMOOTHING` × their per-parameter spread).
* **Word.** A known word uses its own prototype. A search by basic emotion alone (「喜び」)
  draws the word from that emotion's words in proportion to how often the protocol's
  subjects chose it (corpus counts + 1); the mean of that cloud is the mean prototype of
  the emotion's words.

Everything here is a pure function of the corpus and the lexicon (units: fractions of each
parameter's range, :func:`actorsh.corpus.subjects.to_unit`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from actorsh.corpus.subjects import to_unit
from actorsh.corpus.lexicon import BASIC_EMOTIONS, MAX_INTENSITY

SMOOTHING = 0.5
"""Gaussian jitter added to a resampled residual, as a fraction of the residuals' spread."""
INTENSITY_JITTER = 0.05
"""Gaussian jitter added to a resampled intensity."""


def word_line(word: Any) -> tuple[np.ndarray, np.ndarray]:
    """Neutral walk ``u₀`` and prototype ``p`` (intensity 1) of a word, in parameter units ``(P,)``."""
    return to_unit(word.params(0.0)), to_unit(word.params(1.0))


def word_units(word: Any, intensity: np.ndarray) -> np.ndarray:
    """Parameter units of a word at each intensity, shape ``(M, P)`` (clipped as the generator is)."""
    k = np.clip(np.asarray(intensity, dtype=float), 0.0, MAX_INTENSITY)
    u0, p = word_line(word)
    return np.clip(u0 + k[:, None] * (p - u0), 0.0, 1.0)


def acted_intensity(word: Any, units: np.ndarray) -> float:
    """Intensity at which ``units`` lies nearest the word's prototype line (clipped to [0, 1.5])."""
    u0, p = word_line(word)
    v = p - u0
    norm = float(v @ v)
    if norm <= 1e-12:
        return 1.0
    return float(np.clip((np.asarray(units) - u0) @ v / norm, 0.0, MAX_INTENSITY))


@dataclass(frozen=True)
class ProtocolPrior:
    """The protocol's recipe with its unknowns estimated from the corpus (module docstring).

    Attributes
    ----------
    intensities
        Basic emotion → recovered acted intensities of its corpus walks.
    residuals
        ``(N, P)``: dialing noise — corpus walks' parameter units minus their word at the
        recovered intensity, minus their subject's style.
    spread
        ``(P,)``: standard deviation of the noise residuals.
    style_spread
        ``(P,)``: standard deviation of the corpus subjects' styles (mean residuals).
    word_counts
        Basic emotion → (headwords, corpus count + 1 of each) over the lexicon's words of it.
    """

    lexicon: Any = field(repr=False)
    intensities: dict[str, np.ndarray] = field(repr=False)
    residuals: np.ndarray = field(repr=False)
    spread: np.ndarray = field(repr=False)
    word_counts: dict[str, tuple[tuple[str, ...], np.ndarray]] = field(repr=False)
    style_spread: np.ndarray = field(repr=False, default_factory=lambda: np.zeros(0))

    def sample(self, word: str | None, basic: str | None, m: int, rng: np.random.Generator,
               style: "Style | None" = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``m`` walks a person typing ``word`` (or only ``basic``) may imagine.

        Parameters
        ----------
        style
            What is known of the person's style (default: nothing — the corpus subjects' spread).

        Returns
        -------
        units, intensity, word_index, base
            ``(m, P)`` parameter units in [0, 1], ``(m,)`` intensities, ``(m,)`` index of each
            particle's word in ``word_counts[basic][0]`` (all 0 for a known word), ``(m, P)``
            each particle's word at its intensity (``units − base`` is its style + noise).
        """
        if word is not None:
            headword = self.lexicon.word(word)
            basic = basic or headword.basic
            names: tuple[str, ...] = (word,)
            chosen = np.zeros(m, dtype=int)
        else:
            if basic is None:
                raise ValueError("a word or a basic emotion is needed")
            names, counts = self.word_counts[basic]
            chosen = rng.choice(len(names), size=m, p=counts / counts.sum())
        pool = self.intensities.get(basic or "", np.concatenate(list(self.intensities.values())))
        k = rng.choice(pool, size=m) + rng.normal(0.0, INTENSITY_JITTER, m)
        k = np.clip(k, 0.0, MAX_INTENSITY)
        units = np.empty((m, self.residuals.shape[1]))
        for index, name in enumerate(names):
            rows = np.flatnonzero(chosen == index)
            if rows.size:
                units[rows] = word_units(self.lexicon.word(name), k[rows])
        known = style if style is not None else Style.unknown(self)
        residual = self.residuals[rng.integers(0, self.residuals.shape[0], m)]
        residual = residual + rng.normal(0.0, 1.0, units.shape) * (SMOOTHING * self.spread)
        residual = residual + known.mean + rng.normal(0.0, 1.0, units.shape) * np.sqrt(known.var)
        return np.clip(units + residual, 0.0, 1.0), k, chosen, units


@dataclass(frozen=True)
class Style:
    """Belief about one person's style: per-parameter mean and variance (units of range)."""

    mean: np.ndarray
    var: np.ndarray
    searches: int = 0

    @staticmethod
    def unknown(prior: ProtocolPrior) -> "Style":
        """Nothing known yet: the corpus subjects' spread around no style at all."""
        return Style(np.zeros_like(prior.style_spread), prior.style_spread ** 2)


def update_style(style: Style, residual: np.ndarray, residual_var: np.ndarray,
                 prior: "ProtocolPrior | CorpusPrior") -> Style:
    """The style after one accepted walk (a Gaussian update per parameter).

    Parameters
    ----------
    residual, residual_var
        Posterior mean and variance of ``units − base`` (style + this trial's noise) of the
        walk the person accepted, ``(P,)`` each.
    """
    noise_var = prior.spread ** 2 + residual_var
    precision = 1.0 / style.var + 1.0 / noise_var
    mean = (style.mean / style.var + residual / noise_var) / precision
    return Style(mean, 1.0 / precision, style.searches + 1)


def build_prior(corpus: Any, lexicon: Any) -> ProtocolPrior:
    """Estimate the prior from the corpus walks and the lexicon's prototypes."""
    walks = corpus.walks
    units = np.array([to_unit(w.params) for w in walks])
    k = np.array([acted_intensity(lexicon.word(w.word), u) for w, u in zip(walks, units)])
    residuals = np.array([u - word_units(lexicon.word(w.word), np.array([kk]))[0]
                          for w, u, kk in zip(walks, units, k)])
    subjects = np.array([w.subject for w in walks])
    styles = {name: residuals[subjects == name].mean(axis=0) for name in sorted(set(subjects.tolist()))}
    noise = residuals - np.array([styles[name] for name in subjects])
    style_spread = np.std(np.array(list(styles.values())), axis=0)
    basics = np.array([w.basic for w in walks])
    intensities = {b: k[basics == b] for b in BASIC_EMOTIONS if np.any(basics == b)}
    counted: dict[str, int] = {}
    for w in walks:
        counted[w.word] = counted.get(w.word, 0) + 1
    word_counts = {}
    for b in BASIC_EMOTIONS:
        names = tuple(word.headword for word in lexicon.words_of(b))
        word_counts[b] = (names, np.array([counted.get(n, 0) + 1.0 for n in names]))
    return ProtocolPrior(lexicon, intensities, noise, noise.std(axis=0), word_counts, style_spread)


@dataclass(frozen=True)
class CorpusPrior:
    """A prior from the corpus walks alone — no lexicon prototype (for ``steer-corpus``).

    A person typing a word imagines a walk like one of the corpus's walks of that word (of
    the basic emotion, for a basic emotion alone, or when the corpus has no walk of the
    word), moved by their style and by the dialing noise the corpus shows
    shows (:data:`SMOOTHING` × the spread of the walks of one word around their mean, once
    each subject's style is taken out) — estimated by :func:`build_corpus_prior` without any
    lexicon prototype.

    Attributes
    ----------
    units
        ``(N, P)`` the corpus walks' parameter units.
    words, basics, intensities
        ``(N,)`` their labels.
    spread, style_spread
        ``(P,)``: the dialing noise and the spread of the subjects' styles.
    """

    units: np.ndarray = field(repr=False)
    words: np.ndarray = field(repr=False)
    basics: np.ndarray = field(repr=False)
    intensities: np.ndarray = field(repr=False)
    spread: np.ndarray = field(repr=False)
    style_spread: np.ndarray = field(repr=False)

    def sample(self, word: str | None, basic: str | None, m: int, rng: np.random.Generator,
               style: "Style | None" = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``m`` imagined walks: ``units, intensity, word_index (0s), base`` as :meth:`ProtocolPrior.sample`."""
        rows = np.flatnonzero(self.words == word) if word is not None else np.zeros(0, dtype=int)
        if rows.size == 0 and basic is not None:
            rows = np.flatnonzero(self.basics == basic)
        if rows.size == 0:
            rows = np.arange(len(self.words))
        picks = rows[rng.integers(0, rows.size, m)]
        base = self.units[picks]
        known = style if style is not None else Style(np.zeros_like(self.style_spread), self.style_spread ** 2)
        noise = rng.normal(0.0, 1.0, base.shape) * (SMOOTHING * self.spread)
        noise = noise + known.mean + rng.normal(0.0, 1.0, base.shape) * np.sqrt(known.var)
        return np.clip(base + noise, 0.0, 1.0), self.intensities[picks].copy(), np.zeros(m, dtype=int), base


def build_corpus_prior(corpus: Any) -> CorpusPrior:
    """The :class:`CorpusPrior` of a corpus, every spread from its walks alone (no prototype).

    A walk's residual is its offset from the mean of the corpus walks of its word; a
    subject's style is the mean residual of their walks; the noise is the rest.
    """
    walks = corpus.walks
    units = np.array([to_unit(w.params) for w in walks])
    words = np.array([w.word for w in walks])
    residuals = units.copy()
    for word in set(words.tolist()):
        rows = words == word
        residuals[rows] -= units[rows].mean(axis=0)
    subjects = np.array([w.subject for w in walks])
    styles = {name: residuals[subjects == name].mean(axis=0) for name in sorted(set(subjects.tolist()))}
    noise = residuals - np.array([styles[name] for name in subjects])
    return CorpusPrior(units, words, np.array([w.basic for w in walks]), np.array([float(w.intensity) for w in walks]),
                       noise.std(axis=0), np.std(np.array(list(styles.values())), axis=0))
