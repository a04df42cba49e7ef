"""Ceilings of the comparison test for a policy that synthesises walks from the word's prototype.

For the default study's users and targets (seeds 0–4, system II's tree), an *oracle* first
walk is synthesised from what made the target — information no policy has — and scored with
the comparison test as if the user had accepted it at once:

* ``prototype@k̄``: the word's prototype at the median recovered intensity (what ``proto``
  shows first, without any answer);
* ``prototype@k̄+style``: at the median intensity plus the true subject style (what a
  policy that knew the person's habits, but not this walk's intensity, could show first);
* ``prototype@k``: at the target's true acted intensity;
* ``prototype@k+style``: at the true intensity plus the true subject style (bias);
* ``exact``: the target's own parameters (another generator seed).

Only the dialing noise separates ``prototype@k+style`` from the target; no answer-driven
search of a user who stops at the first acceptable walk can be expected to beat it.

    .venv/bin/python benchmarks/eval_prior_ceiling.py
"""

from __future__ import annotations

import numpy as np

from actorsh.corpus.subjects import from_unit, to_unit
from actorsh.evaluate.bank import MEASURE_CYCLES, MEASURE_FPS
from actorsh.evaluate.comparison import comparison_score, comparison_walks
from actorsh.evaluate.percept import visible_properties
from actorsh.shell.policies.prior import build_prior
from actorsh.evaluate.run import BASE_SEED, shipped_inputs
from actorsh.evaluate.targets import protocol_trials
from actorsh.evaluate.users import make_users, true_distance
from actorsh.motion import gait

N_USERS, N_TARGETS, N_SEEDS = 7, 8, 5
"""The paper's design (7 subjects × 8 walks), 5 replications."""


def main() -> None:
    """Print the comparison percentage and the median user distance of each oracle walk."""
    inputs = shipped_inputs()
    bank, lexicon, space = inputs.bank, inputs.lexicon, inputs.spaces[True]
    prior = build_prior(inputs.corpus, lexicon)
    names = ("prototype@k̄", "prototype@k̄+style", "prototype@k", "prototype@k+style", "exact")
    wins = dict.fromkeys(names, 0.0)
    total = dict.fromkeys(names, 0)
    dist: dict[str, list[float]] = {n: [] for n in names}
    for s in range(N_SEEDS):
        users = make_users(N_USERS, np.random.SeedSequence([BASE_SEED, s, 1]))
        # the draws of actorsh.evaluate.targets.make_targets, keeping what made each target
        for trial in protocol_trials(lexicon, N_USERS, N_TARGETS, np.random.SeedSequence([BASE_SEED, s, 2])):
            u, t, user, subject = trial.user, trial.index, users[trial.user], trial.subject
            basic, word, acted, params, seed = trial.basic, trial.word, trial.acted, trial.params, trial.seed
            target = visible_properties(gait.generate(params, cycles=MEASURE_CYCLES, fps=MEASURE_FPS, seed=seed))
            typical = float(np.median(prior.intensities[basic]))
            units = {
                names[0]: to_unit(lexicon.word(word).params(typical)),
                names[1]: to_unit(lexicon.word(word).params(typical)) + subject.bias + trial.style,
                names[2]: to_unit(lexicon.word(word).params(acted)),
                names[3]: to_unit(lexicon.word(word).params(acted)) + subject.bias + trial.style,
                names[4]: to_unit(params),
            }
            d_corpus = true_distance(user.weights, target, bank.properties, bank.scale)
            home = space.cluster18[int(np.argmin(d_corpus))]
            for name, unit in units.items():
                shown = visible_properties(gait.generate(from_unit(unit), cycles=MEASURE_CYCLES, fps=MEASURE_FPS, seed=seed + 1))
                dist[name].append(float(true_distance(user.weights, target, shown, bank.scale)))
                pick = np.random.default_rng(np.random.SeedSequence([BASE_SEED, s, 4, u, t]))
                others = comparison_walks(space.cluster18, home, None, pick)
                w, m = comparison_score(user, target, shown, bank.properties[others], bank.scale, pick)
                wins[name] += w
                total[name] += m
    for name in names:
        print(f"{name:20s} comparison {100 * wins[name] / total[name]:6.2f} %   "
              f"user distance median {np.median(dist[name]):.3f}")


if __name__ == "__main__":
    main()
