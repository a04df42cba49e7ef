"""The simulated-user study of the paper's §4 — and an honest one (issue 17; ``docs/evaluation.md``).

The policies it compares live with the shell (:mod:`actorsh.shell.policies`) and never
import this package (checked on the import graph). Modules, one job each:

* :mod:`~actorsh.evaluate.percept` — visible properties of a walk, measured on the motion
* :mod:`~actorsh.evaluate.users` — simulated people: perceptual distance, thresholds, satisfaction
* :mod:`~actorsh.evaluate.people` — kinds of people: first-sight, strict, refining, drifting
* :mod:`~actorsh.evaluate.phrasings` — what people type: the phrasing table, habits, attributive forms
* :mod:`~actorsh.evaluate.targets` — the target record; fresh protocol targets
* :mod:`~actorsh.evaluate.changed` — targets of a changed protocol
* :mod:`~actorsh.evaluate.mocap` — targets from real motion capture (a BVH library)
* :mod:`~actorsh.evaluate.bank` — properties of corpus walks (cached) and synthesised walks
* :mod:`~actorsh.evaluate.timing` — the seconds-per-turn model
* :mod:`~actorsh.evaluate.study` — one search through :class:`actorsh.shell.session.Session`
* :mod:`~actorsh.evaluate.comparison` — the 44-walk comparison test
* :mod:`~actorsh.evaluate.run` — the whole study over systems, kinds of people and targets
* :mod:`~actorsh.evaluate.measures` — anytime curves, turns to criterion (Kaplan–Meier), gap share
* :mod:`~actorsh.evaluate.bootstrap` — intervals over people and targets, paired
* :mod:`~actorsh.evaluate.summary` — every number of a study, and the criteria
* :mod:`~actorsh.evaluate.tables` — the tables as Markdown
* :mod:`~actorsh.evaluate.svg` — the curves as SVG
* :mod:`~actorsh.evaluate.progress` — the progress bar (stderr, terminals only)
"""
