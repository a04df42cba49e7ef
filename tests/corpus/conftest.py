"""Fixtures shared by the corpus-stage tests."""

from __future__ import annotations

import pytest

from actorsh.corpus.lexicon import load_lexicon
from actorsh.corpus.protocol import Collection, run_protocol
from actorsh.corpus.walks import Corpus, load_corpus


@pytest.fixture(scope="module")
def lexicon():  # type: ignore[no-untyped-def]
    """The shipped lexicon."""
    return load_lexicon()


@pytest.fixture(scope="session")
def collection() -> Collection:
    """The protocol run of seed 0 (≈ 15 s: built once for every corpus test)."""
    return run_protocol(0)


@pytest.fixture(scope="session")
def shipped() -> Corpus:
    """The shipped corpus file."""
    return load_corpus()
