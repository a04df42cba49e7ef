"""The whole study: people × kinds × targets × systems, each search through a real Session.

A *system* is a tree (I = unweighted, II = F-weighted) and a search policy (``paper`` by
default; ``I+NAME`` / ``II+NAME`` for another of the shell's policies). A *cell* is one kind
of person (:data:`~actorsh.evaluate.people.PEOPLE_KINDS`) searching for one kind of target
(:data:`~actorsh.evaluate.targets.TARGET_KINDS`).

Every seed draws new people (:func:`~actorsh.evaluate.users.make_users`) and new targets,
each generated once and shared by every system and every kind of person; every person is
run as every kind. Within a seed every system meets the same people, the same targets and
the same random streams (common random numbers), so differences between systems are
differences of the systems, and they are paired (:mod:`actorsh.evaluate.bootstrap`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Callable, Sequence

import numpy as np

from actorsh.evaluate.bank import WalkBank, corpus_properties
from actorsh.evaluate.changed import make_changed_targets
from actorsh.evaluate.comparison import comparison_score, comparison_walks
from actorsh.evaluate.mocap import assign_clips
from actorsh.evaluate.people import KINDS, PEOPLE_KINDS, word_for_clip
from actorsh.evaluate.phrasings import Phrasings, load_phrasings
from actorsh.evaluate.study import DEFAULT_MAX_TURNS, SearchRecord, run_search
from actorsh.evaluate.targets import Target, make_targets
from actorsh.evaluate.users import SimulatedUser, make_users, true_distance

N_PEOPLE = 6
N_TARGETS = 3
N_SEEDS = 1
BASE_SEED = 2006
"""Default study seed (replication ``s`` uses ``SeedSequence([BASE_SEED, s, …])``)."""
DEFAULT_TARGET_KINDS: tuple[str, ...] = ("fresh", "changed")


@dataclass(frozen=True)
class System:
    """A tree and a policy: ``I`` / ``II`` (paper policy) or ``I+NAME`` / ``II+NAME``."""

    name: str
    weighted: bool
    policy: str


def systems_for(policies: Sequence[str]) -> list[System]:
    """Systems I and II with the paper's policy, then both trees with every other policy."""
    out = [System("I", False, "paper"), System("II", True, "paper")]
    for policy in policies:
        if policy != "paper":
            out += [System(f"I+{policy}", False, policy), System(f"II+{policy}", True, policy)]
    return out


def baseline(system: System) -> str:
    """The paper's system on the same tree (``I`` or ``II``)."""
    return "II" if system.weighted else "I"


def policy_names() -> list[str]:
    """Policies a study can run: the shell's (:data:`actorsh.shell.search.POLICIES`) and :data:`EXTRA_POLICIES`."""
    from actorsh.shell.search import POLICIES

    return sorted({*POLICIES, *EXTRA_POLICIES})


EXTRA_POLICIES: dict[str, Any] = {}
"""Study-only policies (``name → factory(space, seed)``), e.g. the labelled oracles of
``benchmarks/``; never registered with the shell."""


def make_policy(name: str, space: Any, seed: int | None) -> Any:
    """A policy by name, from :data:`EXTRA_POLICIES` or the shell's registry (``KeyError`` if unknown)."""
    from actorsh.shell.search import POLICIES

    factory = EXTRA_POLICIES.get(name) or POLICIES[name]
    return factory(space, seed)


@dataclass
class Inputs:
    """Everything a study reads: lexicon, corpus, search spaces, walk properties, phrasings."""

    lexicon: Any
    corpus: Any
    spaces: dict[bool, Any]
    bank: WalkBank
    phrasings: Phrasings
    parse: Callable[..., Any]
    word_looks: dict[str, np.ndarray] = field(default_factory=dict)
    word_basics: dict[str, str] = field(default_factory=dict)


def memo_parse(lexicon: Any) -> Callable[..., Any]:
    """The real parser (:func:`~actorsh.nlu.instruction.parse_instruction`), remembered per text.

    Simulated people learn nothing into a lexicon (``user_lexicon`` is ``None``), so the parse
    of a text never changes within a study; the same text is parsed once.
    """
    from actorsh.nlu.instruction import parse_instruction

    @lru_cache(maxsize=None)
    def cached(text: str) -> Any:
        return parse_instruction(text, lexicon, None, trace=False)

    def parse(text: str, lex: Any, user_lexicon: Any = None, trace: bool = False) -> Any:
        if lex is lexicon and user_lexicon is None and not trace:
            return cached(text)
        return parse_instruction(text, lex, user_lexicon, trace=trace)

    return parse


def shipped_inputs() -> Inputs:
    """The shipped lexicon, corpus and both models (properties cached on disk)."""
    from actorsh.model import default_model
    from actorsh.model.source import shipped_corpus, shipped_lexicon, shipped_source
    from actorsh.shell.search import SearchSpace

    corpus, lexicon = shipped_corpus(), shipped_lexicon()
    spaces = {w: SearchSpace.from_corpus(default_model(w), corpus) for w in (False, True)}
    props, seconds = corpus_properties(corpus, shipped_source().key)
    words = np.array([w.word for w in corpus.walks])
    looks = {str(word): props[words == word].mean(axis=0) for word in sorted(set(words.tolist()))}
    basics = {w.word: w.basic for w in corpus.walks}
    return Inputs(lexicon, corpus, spaces, WalkBank(props, seconds), load_phrasings(), memo_parse(lexicon),
                  looks, basics)


@dataclass(frozen=True)
class Design:
    """Who searches for what: kinds of people and targets, how many, seeds, turn limit.

    ``clips`` are the motion-capture targets (:func:`~actorsh.evaluate.mocap.mocap_targets`),
    needed when ``target_kinds`` holds ``mocap``.
    """

    people_kinds: tuple[str, ...] = PEOPLE_KINDS
    target_kinds: tuple[str, ...] = DEFAULT_TARGET_KINDS
    n_people: int = N_PEOPLE
    n_targets: int = N_TARGETS
    n_seeds: int = N_SEEDS
    base_seed: int = BASE_SEED
    max_turns: int = DEFAULT_MAX_TURNS
    clips: tuple[Target, ...] = ()

    @property
    def cells(self) -> list[tuple[str, str]]:
        """``(people kind, target kind)`` of every cell."""
        return [(p, t) for p in self.people_kinds for t in self.target_kinds]

    @property
    def searches(self) -> int:
        """Searches per system."""
        return len(self.cells) * self.n_people * self.n_targets * self.n_seeds


@dataclass(frozen=True)
class Outcome:
    """One search, reduced to what the tables and measures need.

    ``person`` is ``(seed, index)``; ``true`` the noise-free distances of the walks shown,
    ``d_star`` that of the nearest corpus walk, ``fallback`` the mean distance to the corpus
    walks (for a search that showed nothing); ``lines`` ``(meant, understood, own)`` per line
    (:class:`~actorsh.evaluate.study.Line`).
    """

    person: tuple[int, int]
    target: str
    turns: int
    seconds: float
    satisfaction: int
    wins: float
    comparisons: int
    gave_up: bool
    recognised: bool
    true: tuple[float, ...]
    d_star: float
    fallback: float
    lines: tuple[tuple[str, bool, bool], ...] = ()
    found: int | None = None


@dataclass
class StudyResult:
    """Outcomes per ``(system, people kind, target kind)``, all in the same search order."""

    design: Design
    systems: list[System]
    outcomes: dict[tuple[str, str, str], list[Outcome]] = field(default_factory=dict)
    records: dict[tuple[str, str, str], list[SearchRecord]] = field(default_factory=dict)


def make_all_targets(inputs: Inputs, design: Design, s: int) -> dict[str, list[list[Target]]]:
    """Every target kind's targets of replication ``s``: ``kind → [person][target]``."""
    seq = lambda *k: np.random.SeedSequence([design.base_seed, s, *k])  # noqa: E731
    out: dict[str, list[list[Target]]] = {}
    if "fresh" in design.target_kinds:
        out["fresh"] = make_targets(inputs.lexicon, design.n_people, design.n_targets, seq(2), tag=f"{s}:")
    if "changed" in design.target_kinds:
        out["changed"] = make_changed_targets(inputs.lexicon, design.n_people, design.n_targets, seq(5), tag=f"{s}:")
    if "mocap" in design.target_kinds:
        if not design.clips:
            raise ValueError("mocap targets need clips")
        out["mocap"] = assign_clips(list(design.clips), design.n_people, design.n_targets, seq(6))
    return out


def _mind(inputs: Inputs, user: SimulatedUser, target: Target, rng: np.random.Generator) -> tuple[str, str]:
    """The word and basic emotion the person has in mind (a clip's as they name it)."""
    if target.word is not None and target.basic is not None:
        return target.word, target.basic
    word = word_for_clip(user, target.properties, target.basic, inputs.word_looks, inputs.word_basics,
                         inputs.bank.scale, rng)
    return word, target.basic or inputs.word_basics[word]


def run_study(inputs: Inputs, systems: Sequence[System], design: Design,
              progress: Callable[[int], None] | None = None) -> StudyResult:
    """Run every search of the study (module docstring); ``progress(1)`` after each search."""
    from actorsh.shell.session import Session

    result = StudyResult(design, list(systems))
    bank = inputs.bank
    step = progress or (lambda n: None)
    for system in systems:
        for pk, tk in design.cells:
            result.outcomes[(system.name, pk, tk)] = []
            result.records[(system.name, pk, tk)] = []
    for s in range(design.n_seeds):
        people = make_users(design.n_people, np.random.SeedSequence([design.base_seed, s, 1]))
        targets = make_all_targets(inputs, design, s)
        minds = {tk: [[_mind(inputs, user, t, np.random.default_rng([design.base_seed, s, 7, u, i]))
                       for i, t in enumerate(row)] for u, (user, row) in enumerate(zip(people, rows))]
                 for tk, rows in targets.items()}
        for pi, pk in enumerate(design.people_kinds):
            kind = KINDS[pk]
            for ti, tk in enumerate(design.target_kinds):
                for system in systems:
                    space = inputs.spaces[system.weighted]
                    for u, user in enumerate(people):
                        policy = make_policy(system.policy, space, design.base_seed * 7919 + s * 131 + u)
                        session = Session(space, policy, inputs.lexicon, None, parse=inputs.parse)
                        noise = np.random.default_rng(np.random.SeedSequence([design.base_seed, s, 3, u, pi, ti]))
                        synthesised = getattr(policy, "synthesised_walk", None)
                        anchor = getattr(policy, "anchor", None)
                        for t, target in enumerate(targets[tk][u]):
                            word, basic = minds[tk][u][t]
                            record = run_search(session, user, kind, target, word, basic, bank, inputs.lexicon,
                                                inputs.phrasings, noise, design.max_turns, synthesised)
                            pick = np.random.default_rng(np.random.SeedSequence([design.base_seed, s, 4, u, t, pi, ti]))
                            wins, total = _compare(record, user, space, bank, synthesised, anchor, pick)
                            d = true_distance(user.weights, target.properties, bank.properties, bank.scale)
                            result.outcomes[(system.name, pk, tk)].append(Outcome(
                                (s, u), target.id, record.turns, record.seconds, record.satisfaction, wins, total,
                                record.gave_up, record.recognised, record.true, float(d.min()), float(d.mean()),
                                tuple((line.meant, line.understood, line.own) for line in record.lines), record.found))
                            result.records[(system.name, pk, tk)].append(record)
                            step(1)
    return result


def _compare(record: SearchRecord, user: SimulatedUser, space: Any, bank: WalkBank, synthesised: Any, anchor: Any,
             pick: np.random.Generator) -> tuple[float, int]:
    """The 44-walk comparison test of a search's found walk (``(0, 0)`` when nothing was found)."""
    if record.found is None:
        return 0.0, 0
    found = record.found
    home = found if found < bank.n_corpus else int(anchor(found))
    others = comparison_walks(space.cluster18, space.cluster18[home], found if found < bank.n_corpus else None, pick)
    found_props, _ = bank.of(found, synthesised)
    return comparison_score(user, record.imagined, found_props, bank.properties[others], bank.scale, pick)
