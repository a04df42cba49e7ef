"""Offline stage: the emotion lexicon, walk corpora and the collection protocol.

``lexicon`` reads the shipped 220 words, 60 situations and aliases (``lexicon/`` at the top
of the repository); ``walks`` is the corpus file format (one walk per row, regenerable from
its parameters) and ``cues`` measures emotion cues on it; ``subjects`` and ``protocol`` run
the paper's collection protocol with virtual subjects; ``collect`` and ``collect_tui`` are
the same protocol for a real person at the terminal (``actorsh collect``).
"""
