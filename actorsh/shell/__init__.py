"""Online stage: the actor shell — one line in, one turn out — and what surrounds it.

``session`` is the core (no terminal, no files); ``search`` the policy interface and its
registry, ``paper`` the paper's search policy; ``stage`` writes presented walks and glues
session, sinks and log together; ``repl`` and ``render`` are the interactive shell,
``script`` the non-interactive runner, ``main`` assembles everything for ``actorsh``;
``log`` is the per-session JSONL log and ``report`` the paper's Table 1 from such logs.
"""
