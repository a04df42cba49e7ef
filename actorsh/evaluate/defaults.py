"""The study's default design, importable without NumPy (``actorsh --help`` stays fast)."""

N_PEOPLE = 5
"""People per replication; each is run as every kind of person."""
N_TARGETS = 2
"""Targets per person and kind of target."""
N_SEEDS = 1
BASE_SEED = 2006
"""Default study seed (replication ``s`` uses ``SeedSequence([BASE_SEED, s, …])``)."""
DEFAULT_MAX_TURNS = 15
"""Walks a person looks at before settling for the best one seen."""
DEFAULT_TARGET_KINDS: tuple[str, ...] = ("fresh", "changed")
PEOPLE_KINDS: tuple[str, ...] = ("first-sight", "strict", "refining", "drifting")
TARGET_KINDS: tuple[str, ...] = ("fresh", "changed", "mocap")
"""``fresh`` protocol trials, a ``changed`` protocol, real motion capture (``mocap``)."""
