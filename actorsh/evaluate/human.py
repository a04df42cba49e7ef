"""The paper's §4 with real people: the plan of one person's session and the study log.

One person, two systems — System I (unweighted tree) and System II (weighted), the paper's
names — **counterbalanced**: odd participant numbers meet I first, even ones II first.
With each system the person makes :data:`TARGETS` walks (the paper's 8). Each target is
either

* **imagined** from the paper's prompt (its §2.1): a presented situation from the lexicon
  (「夜道で誰かにつけられている」…); the person imagines the walk, picks a feeling and says
  it — no distance can be measured, only satisfaction and the comparison test; or
* **shown** as a clip of real motion capture (``--target-library``), which stays on the
  screen beside the walks the shell presents, so that what was found can also be measured.

Each search ends in 「決定」 with a satisfaction score (1–5); then the **comparison test**:
the found walk beside each of :data:`COMPARISONS` other walks of the system's tree (2 from
each of the 18 clusters and 8 more from the found walk's own,
:func:`~actorsh.evaluate.comparison.comparison_walks`), in a random order of sides, and the
person presses 1 or 2 for the one closer to the target.

The plan is a pure function of the participant number and seed (:func:`plan`). The log
(:class:`StudyLog`, one JSON object per line, flushed and fsynced like the session log) has
the records that ``actorsh report`` turns into Tables 1 and 2 (``docs/evaluation.md`` §8).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import numpy as np

TARGETS = 8
COMPARISONS = 44
STUDY_LOG = "study.jsonl"
LOG_KIND = "actorsh-study"


@dataclass(frozen=True)
class PlannedTarget:
    """One target of the plan: a situation to imagine, or a clip to show."""

    system: str
    index: int
    kind: str  # imagined | clip
    situation: str | None = None
    text: str | None = None
    basic: str | None = None
    clip: str | None = None
    label: str | None = None


def order(participant: int) -> tuple[str, str]:
    """The systems in the order this participant meets them (counterbalanced)."""
    return ("I", "II") if participant % 2 == 1 else ("II", "I")


def plan(participant: int, seed: int, lexicon: Any, clips: Sequence[dict[str, Any]] = (), targets: int = TARGETS
         ) -> list[PlannedTarget]:
    """Every target of one participant's session, in order (systems counterbalanced).

    Situations (or clips) are drawn without repeats across the two systems while there are
    enough; ``clips`` are library manifest entries (``id``, ``label``).
    """
    rng = np.random.default_rng([seed, participant])
    pool = list(clips) if clips else list(lexicon.situations)
    picks = [pool[i] for i in rng.permutation(len(pool))]
    while len(picks) < 2 * targets:
        picks += [pool[i] for i in rng.permutation(len(pool))]
    out = []
    for s, system in enumerate(order(participant)):
        for i in range(targets):
            item = picks[s * targets + i]
            if clips:
                out.append(PlannedTarget(system, i + 1, "clip", clip=str(item["id"]), label=str(item["label"])))
            else:
                out.append(PlannedTarget(system, i + 1, "imagined", situation=item.id, text=item.text, basic=item.basic))
    return out


class StudyLog:
    """The study's JSONL log (appends; every record flushed and fsynced).

    Records: ``start`` (``kind: actorsh-study``, participant, order, policy, seed, …),
    ``target``, ``turn`` (the shell's log record + system and target), ``search`` (seconds,
    satisfaction, found walk, walks shown, lines), ``comparison`` (one per pair: found and
    other walk, the side the found walk was on, the key pressed, ``closer``: found|other),
    ``end``.
    """

    def __init__(self, path: Path, header: dict[str, Any]) -> None:
        from actorsh.shell.log import SessionLog

        self._log = SessionLog(path, {"kind": LOG_KIND, **header})

    def write(self, event: str, **fields: Any) -> None:
        """Append one record."""
        from actorsh.shell.log import _now_iso

        self._log.write({"event": event, "time": _now_iso(), **fields})

    def close(self) -> None:
        """Close the file."""
        self._log.close()
