"""Ceilings of the comparison test: what a perfect corpus search would score.

For the default study's users and targets (seeds 0–4), the found walk is replaced by the
corpus walk truly nearest the target for that user (no search at all); the comparison test
is then run as in ``actorsh eval``. Prints the percentage per system (tree) and the median
number of corpus walks each target's user would accept at once.

    .venv/bin/python benchmarks/eval_ceiling.py
"""

from __future__ import annotations

import numpy as np

from actorsh.evaluate.comparison import comparison_score, comparison_walks
from actorsh.evaluate.run import BASE_SEED, shipped_inputs
from actorsh.evaluate.targets import make_targets
from actorsh.evaluate.users import make_users, true_distance

N_USERS, N_TARGETS, N_SEEDS = 7, 8, 5
"""The paper's design (7 subjects × 8 walks), 5 replications."""


def main() -> None:
    """Print the oracle's comparison percentage per tree."""
    inputs = shipped_inputs()
    bank = inputs.bank
    for weighted in (False, True):
        space = inputs.spaces[weighted]
        wins = total = 0.0
        acceptable = []
        for s in range(N_SEEDS):
            users = make_users(N_USERS, np.random.SeedSequence([BASE_SEED, s, 1]))
            targets = make_targets(inputs.lexicon, N_USERS, N_TARGETS, np.random.SeedSequence([BASE_SEED, s, 2]))
            for u, (user, row) in enumerate(zip(users, targets)):
                for t, target in enumerate(row):
                    d = true_distance(user.weights, target.properties, bank.properties, bank.scale)
                    best = int(np.argmin(d))
                    acceptable.append(int(np.sum(d <= user.accept)))
                    pick = np.random.default_rng(np.random.SeedSequence([BASE_SEED, s, 4, u, t]))
                    others = comparison_walks(space.cluster18, space.cluster18[best], best, pick)
                    w, m = comparison_score(user, target.properties, bank.properties[best], bank.properties[others],
                                            bank.scale, pick)
                    wins, total = wins + w, total + m
        name = "II" if weighted else "I"
        print(f"system {name}: nearest corpus walk wins {100 * wins / total:.2f} % of comparisons; "
              f"walks acceptable at first sight per target: median {np.median(acceptable):.0f}, "
              f"none for {100 * np.mean(np.array(acceptable) == 0):.0f} % of targets")


if __name__ == "__main__":
    main()
