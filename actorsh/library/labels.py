"""Labels of imported clips: a CSV file or a regular expression over file names, and the
optional mapping of labels onto the four basic emotions."""

from __future__ import annotations

import csv
import io
import re
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Mapping, Sequence

from actorsh.errors import UsageError, read_input_text

BASIC_EMOTIONS: tuple[str, ...] = ("joy", "sad", "angry", "fear")


@dataclass(frozen=True)
class Label:
    """A clip's label and, when known, its basic emotion."""

    label: str
    basic: str | None = None


def _check_basic(value: str, where_ja: str, where_en: str) -> str:
    if value not in BASIC_EMOTIONS:
        raise UsageError(
            f"{where_ja}: 基本感情 {value!r} は joy, sad, angry, fear のいずれかです",
            f"{where_en}: basic emotion {value!r} must be one of joy, sad, angry, fear",
        )
    return value


def read_label_csv(path: str | Path) -> dict[str, Label]:
    """Labels from a CSV file with a ``file,label`` header (optional ``basic`` column).

    Returns
    -------
    dict
        Key: the ``file`` column as written (POSIX separators); see :func:`label_for`.

    Raises
    ------
    UsageError
        Missing columns, an unknown basic emotion, an empty label.
    DataError
        The file cannot be read.
    """
    target = Path(path)
    text = read_input_text(target, "ラベルファイル", "the label file")
    reader = csv.DictReader(io.StringIO(text))
    fields = [name.strip().lower() for name in (reader.fieldnames or [])]
    if "file" not in fields or "label" not in fields:
        raise UsageError(
            f"{target}: 見出し行に file と label の列が必要です（{','.join(fields) or '空'}）",
            f"{target}: the header needs 'file' and 'label' columns (found {','.join(fields) or 'none'})",
        )
    reader.fieldnames = fields
    labels: dict[str, Label] = {}
    for number, row in enumerate(reader, start=2):
        name = (row.get("file") or "").strip().replace("\\", "/")
        label = (row.get("label") or "").strip()
        basic = (row.get("basic") or "").strip() or None
        if not name and not label:
            continue
        if not name or not label:
            raise UsageError(f"{target}:{number}: file と label は空にできません",
                             f"{target}:{number}: 'file' and 'label' must not be empty")
        if basic is not None:
            _check_basic(basic, f"{target}:{number}", f"{target}:{number}")
        labels[name] = Label(label, basic)
    if not labels:
        raise UsageError(f"{target}: ラベルが 1 行もありません", f"{target}: no label rows")
    return labels


def label_for(relative: PurePosixPath, table: Mapping[str, Label]) -> Label | None:
    """The CSV label of a file: by relative path, then file name, then stem."""
    for key in (str(relative), relative.name, relative.stem):
        if key in table:
            return table[key]
    return None


def compile_pattern(pattern: str) -> re.Pattern[str]:
    """The ``--label-pattern`` regular expression.

    Raises
    ------
    UsageError
        Not a valid regular expression.
    """
    try:
        return re.compile(pattern)
    except re.error as exc:
        raise UsageError(f"--label-pattern {pattern!r} は正規表現として不正です: {exc}",
                         f"--label-pattern {pattern!r} is not a valid regular expression: {exc}") from exc


def label_from_name(pattern: re.Pattern[str], name: str) -> str | None:
    """First group (or the whole match) of ``pattern`` searched in a file name, or None."""
    match = pattern.search(name)
    if match is None:
        return None
    value = match.group(1) if pattern.groups else match.group(0)
    return value or None


def parse_basic_map(specs: Sequence[str] | None) -> dict[str, str]:
    """``["active=joy,exhausted=sad", "angry=angry"]`` → ``{label: basic}``.

    Raises
    ------
    UsageError
        An item without ``=`` or with an unknown basic emotion.
    """
    mapping: dict[str, str] = {}
    for spec in specs or ():
        for item in spec.split(","):
            item = item.strip()
            if not item:
                continue
            label, sep, basic = item.partition("=")
            if not sep or not label.strip():
                raise UsageError(f"--basic-map の {item!r} は LABEL=基本感情 の形にしてください",
                                 f"--basic-map item {item!r} must look like LABEL=basic")
            mapping[label.strip()] = _check_basic(basic.strip(), "--basic-map", "--basic-map")
    return mapping
