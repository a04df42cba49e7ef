"""The simulated-user study of the paper's §4: Tables 1 and 2. The policies it compares live
with the shell (:mod:`actorsh.shell.policies`) and never import this package.

Modules, one job each (method and findings in ``docs/evaluation.md``):

* :mod:`~actorsh.evaluate.percept` — visible properties of a walk, measured on the motion
* :mod:`~actorsh.evaluate.users` — simulated users: perceptual distance, phrases, satisfaction
* :mod:`~actorsh.evaluate.targets` — target walks: fresh protocol trials; how the word is typed
* :mod:`~actorsh.evaluate.bank` — properties of corpus walks (cached) and synthesised walks
* :mod:`~actorsh.evaluate.timing` — the seconds-per-turn model
* :mod:`~actorsh.evaluate.study` — one search through :class:`actorsh.shell.session.Session`
* :mod:`~actorsh.evaluate.comparison` — the 44-walk comparison test
* :mod:`~actorsh.evaluate.tables` — per-seed summaries, t intervals, Markdown tables
* :mod:`~actorsh.evaluate.run` — the whole study over systems and seeds
"""
