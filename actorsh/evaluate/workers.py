"""Running a study's units in several processes, with the same numbers as in one.

Every :class:`~actorsh.evaluate.run.Unit` is independent (its own policy, session and random
streams), so units can run anywhere; results come back in unit order. Workers are *spawned*
(not forked: no shared tagger or thread state) with one BLAS thread each — the searches are
many small matrix products, for which a second BLAS thread per process only costs time on a
shared machine — and each builds the shipped inputs once (from the disk caches).

Policies registered only in a process (:data:`~actorsh.evaluate.run.EXTRA_POLICIES`) are not
known to a spawned worker, so a study using one runs in one process.
"""

from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor
from typing import Any, Callable, Iterator, Sequence

THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
_INPUTS: Any = None


def default_workers() -> int:
    """Processes for a study: the machine's cores, at most 2."""
    return max(1, min(2, os.cpu_count() or 1))


def _init_worker(language: str) -> None:
    global _INPUTS
    from actorsh.evaluate.run import shipped_inputs
    from actorsh.i18n import set_language

    set_language(language)
    _INPUTS = shipped_inputs()


def _run(unit: Any, design: Any) -> Any:
    from actorsh.evaluate.run import run_unit

    return run_unit(_INPUTS, unit, design)


def execute(inputs: Any, units: Sequence[Any], design: Any, workers: int, progress: Callable[[int], None]
            ) -> Iterator[list[Any]]:
    """Each unit's results, in order; ``progress(n)`` as units finish."""
    from actorsh.evaluate.run import EXTRA_POLICIES, run_unit

    in_process = workers <= 1 or len(units) < 2 or any(u.system.policy in EXTRA_POLICIES for u in units)
    if in_process:
        for unit in units:
            pairs = run_unit(inputs, unit, design)
            progress(len(pairs))
            yield pairs
        return
    import multiprocessing

    from actorsh.i18n import language

    saved = {name: os.environ.get(name) for name in THREAD_VARIABLES}
    os.environ.update({name: "1" for name in THREAD_VARIABLES})
    try:
        with ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                                 initializer=_init_worker, initargs=(language(),)) as pool:
            futures = [pool.submit(_run, unit, design) for unit in units]
            for future in futures:
                pairs = future.result()
                progress(len(pairs))
                yield pairs
    finally:
        for name, value in saved.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value
