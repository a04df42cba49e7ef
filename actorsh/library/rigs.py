"""Joint-name mappings from other rigs onto actorsh's 21 joints.

A mapping file is UTF-8 TSV, one ``our_joint<TAB>their_joint`` per line; ``#`` starts a
comment, blank lines are ignored. Several lines for the same joint of ours are alternatives
in priority order: the first one present in a file is used (``Chest → Spine2``, else
``Spine1``). Every one of our joints needs a mapping (the retargeting uses all of them).

Names are matched exactly first, then without a namespace prefix (``mixamorig:Hips`` ~
``Hips``), so one file also covers exports that renamed or dropped the namespace.

Shipped rigs live in ``actorsh/library/rigs/*.tsv``; a rig is auto-detected by how many of our joints
it resolves in a file, then by how many of its names match exactly, then by how many of
the file's joints it names at all.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

from actorsh.errors import DataError, UsageError, read_input_text
from actorsh.motion.skeleton import JOINT_NAMES

RIG_DIR = Path(__file__).resolve().parent / "rigs"
"""Folder of the shipped mapping files."""


@dataclass(frozen=True)
class RigMap:
    """A joint-name mapping.

    Attributes
    ----------
    name
        Rig name (file stem for shipped rigs, the path for ``--rig FILE``).
    candidates
        Per joint of ours, their names in priority order.
    """

    name: str
    candidates: dict[str, tuple[str, ...]]

    def names(self) -> set[str]:
        """Every name of theirs the mapping mentions."""
        return {name for options in self.candidates.values() for name in options}


@dataclass(frozen=True)
class Resolution:
    """A rig applied to one file's joint names.

    Attributes
    ----------
    rig
        The mapping.
    joints
        Our joint → the file's joint name (only joints that were found).
    exact
        How many of them matched without stripping a namespace.
    covered
        How many of the file's joints the mapping names (any alternative).
    """

    rig: RigMap
    joints: dict[str, str]
    exact: int
    covered: int

    @property
    def missing(self) -> list[str]:
        """Our joints the file does not provide, in skeleton order."""
        return [name for name in JOINT_NAMES if name not in self.joints]

    @property
    def complete(self) -> bool:
        """Whether all 21 joints are mapped."""
        return not self.missing

    def score(self) -> tuple[int, int, int]:
        """Ordering key of :func:`detect_rig` (higher is better)."""
        return (len(self.joints), self.exact, self.covered)


def strip_namespace(name: str) -> str:
    """``"mixamorig:Hips"`` → ``"Hips"`` (the part after the last ``:``)."""
    return name.rsplit(":", 1)[-1]


def parse_rig(text: str, name: str) -> RigMap:
    """Parse a mapping file's text.

    Raises
    ------
    DataError
        A line without exactly two TAB-separated fields, or a joint that is not ours.
    """
    candidates: dict[str, list[str]] = {}
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        fields = [field.strip() for field in line.split("\t") if field.strip()]
        if len(fields) != 2:
            raise DataError(
                f"{name}:{number}: 「自分の関節<TAB>相手の関節」の 2 列が必要です",
                f"{name}:{number}: expected two TAB-separated columns, our_joint<TAB>their_joint",
            )
        ours, theirs = fields
        if ours not in JOINT_NAMES:
            raise DataError(
                f"{name}:{number}: {ours!r} は actorsh の関節ではありません（{', '.join(JOINT_NAMES)}）",
                f"{name}:{number}: {ours!r} is not an actorsh joint ({', '.join(JOINT_NAMES)})",
            )
        options = candidates.setdefault(ours, [])
        if theirs not in options:
            options.append(theirs)
    if not candidates:
        raise DataError(f"{name}: 対応表が空です", f"{name}: the joint mapping is empty")
    return RigMap(name, {key: tuple(value) for key, value in candidates.items()})


def known_rigs() -> dict[str, RigMap]:
    """The shipped mappings by name, sorted."""
    rigs = {}
    for path in sorted(RIG_DIR.glob("*.tsv")):
        rigs[path.stem] = parse_rig(path.read_text(encoding="utf-8"), path.stem)
    return rigs


def load_rig(spec: str) -> RigMap:
    """A shipped rig by name, or a mapping file by path.

    Raises
    ------
    UsageError
        Neither a known rig name nor an existing file (the message lists the known rigs).
    DataError
        The file cannot be read or parsed.
    """
    rigs = known_rigs()
    if spec in rigs:
        return rigs[spec]
    path = Path(spec)
    if path.is_file() or "/" in spec or os.sep in spec or path.suffix.lower() in (".tsv", ".txt"):
        text = read_input_text(path, "リグの対応表", "the rig mapping")  # a path: missing or unreadable is exit 3
        return parse_rig(text, str(path))
    known = ", ".join(rigs)
    raise UsageError(
        f"リグ {spec!r} を知りません。既知のリグ: {known}（または対応表 TSV のパス）",
        f"unknown rig {spec!r}; known rigs: {known} (or the path of a mapping TSV)",
    )


def resolve(rig: RigMap, names: Sequence[str]) -> Resolution:
    """Apply ``rig`` to a file's joint names (exact match first, then without namespace)."""
    present = list(names)
    exact_set = set(present)
    bare: dict[str, str] = {}
    for name in present:
        bare.setdefault(strip_namespace(name), name)
    joints: dict[str, str] = {}
    exact = 0
    for ours in JOINT_NAMES:
        for theirs in rig.candidates.get(ours, ()):
            if theirs in exact_set:
                joints[ours], exact = theirs, exact + 1
                break
            found = bare.get(strip_namespace(theirs))
            if found is not None:
                joints[ours] = found
                break
    mentioned = {strip_namespace(name) for name in rig.names()}
    covered = sum(1 for name in present if name in rig.names() or strip_namespace(name) in mentioned)
    return Resolution(rig, joints, exact, covered)


def detect_rig(names: Sequence[str], rigs: Iterable[RigMap] | None = None) -> Resolution:
    """The best shipped (or given) rig for a file's joint names.

    Raises
    ------
    DataError
        No rig maps all 21 joints; the message names the best candidate and what it misses.
    """
    candidates = list(known_rigs().values() if rigs is None else rigs)
    results = sorted((resolve(rig, names) for rig in candidates), key=lambda r: r.score(), reverse=True)
    best = results[0] if results else None
    if best is not None and best.complete:
        return best
    known = ", ".join(rig.name for rig in candidates)
    detail = f"{best.rig.name}: {', '.join(best.missing)}" if best else "-"
    raise DataError(
        f"関節名からリグを判定できません（既知のリグ: {known}。最も近い {detail} が足りません）。"
        "--rig で対応表 TSV を指定してください",
        f"cannot tell the rig from the joint names (known rigs: {known}; the closest, {detail} "
        "missing). Give a mapping TSV with --rig FILE",
    )


def require_complete(resolution: Resolution, source: str | os.PathLike[str]) -> None:
    """Raise :class:`DataError` naming ``source`` when some of our joints are unmapped."""
    if not resolution.complete:
        raise DataError(
            f"{source}: リグ {resolution.rig.name} の関節が見つかりません: {', '.join(resolution.missing)}",
            f"{source}: joints of rig {resolution.rig.name} not found: {', '.join(resolution.missing)}",
        )
