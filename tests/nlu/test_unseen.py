"""The mechanisms on phrasings in no direction set: tests/nlu/cases_unseen.py (rounds 1–4), the
round-5 tables (cases_round5_directors.py, cases_round5_users.py) and rounds 6a, 6b, 7 and 9
(cases_round6a.py, cases_round6b.py, cases_round7.py, cases_round9.py)."""

from __future__ import annotations

import pytest

from actorsh.nlu.instruction import parse_instruction
from tests.nlu.cases_round5_directors import ROUND5
from tests.nlu.cases_round5_users import ROUND5_USERS
from tests.nlu.cases_round6a import ROUND6A
from tests.nlu.cases_round6b import ROUND6B
from tests.nlu.cases_round7 import ROUND7
from tests.nlu.cases_round9 import ROUND9
from tests.nlu.cases_unseen import UNSEEN

CASES = [(f"unseen-{i:03d}", text, expected) for i, (text, expected) in enumerate(UNSEEN)] + \
    [(f"directors-{i:03d}", text, expected) for i, (text, expected) in enumerate(ROUND5)] + \
    [(f"users-{i:03d}", text, expected) for i, (text, expected) in enumerate(ROUND5_USERS)] + \
    [(f"round6a-{i:03d}", text, expected) for i, (text, expected) in enumerate(ROUND6A)] + \
    [(f"round6b-{i:03d}", text, expected) for i, (text, expected) in enumerate(ROUND6B)] + \
    [(f"round7-{i:03d}", text, expected) for i, (text, expected) in enumerate(ROUND7)] + \
    [(f"round9-{i:03d}", text, expected) for i, (text, expected) in enumerate(ROUND9)]


@pytest.mark.parametrize(("text", "expected"), [(t, e) for _, t, e in CASES],
                         ids=[f"{tag}-{t[:12]!r}" for tag, t, _ in CASES])
def test_unseen(text: str, expected: dict[str, object], lexicon) -> None:  # type: ignore[no-untyped-def]
    body = parse_instruction(text, lexicon).to_json()
    assert {k: body[k] for k in expected} == expected
    if body["intent"] == "unknown":
        assert body["question"]


def test_round6a_lines_are_our_own() -> None:
    """No line of cases_round6a.py is a line of a direction table (the tables are scored, not taught)."""
    import csv
    from pathlib import Path

    tables = {row[2] for path in Path(__file__).parent.glob("directions_dev*.tsv")
              for row in csv.reader(path.open(encoding="utf-8"), delimiter="\t") if len(row) > 2}
    assert [text for text, _ in ROUND6A + ROUND7 + ROUND9 if text in tables] == []
