"""Terminal columns of text: one helper for every aligned table and wrapped help line."""

from __future__ import annotations

import re

from hypothesis import given, strategies as st

from actorsh.textwidth import display_width, pad, table_lines, wrap


def test_widths() -> None:
    assert display_width("abc") == 3 and display_width("名前") == 4 and display_width("ｱｲ") == 2  # half-width kana
    assert display_width("が") == 2 and display_width("か\u3099") == 2  # a combining mark takes no column
    assert pad("名前", 6) == "名前  " and pad("名", 4, ">") == "  名" and pad("abc", 2) == "abc"


def test_table_columns_line_up_in_terminal_columns() -> None:
    lines = table_lines([["名前", "単位", "既定"], ["speed", "m/s", "1.35"], ["walk_ratio", "cm·min/step", "0.58"]],
                        align="<<>")
    second = [display_width(line[:line.index(cell)]) for line, cell in zip(lines, ["単位", "m/s", "cm·min/step"])]
    third_end = [display_width(line) for line in lines]
    assert len(set(second)) == 1 and len(set(third_end)) == 1  # same column start; right-aligned last column


def test_wrap_breaks_japanese_and_keeps_words_and_tags() -> None:
    lines = wrap("木を 18 に分けたときの 5 番、[18 分類] 別の大きなグループへ、hello-world です。", 16)
    assert all(display_width(line) <= 16 for line in lines)
    assert any("[18 分類]" in line for line in lines) and any("hello-world" in line for line in lines)
    assert not any(line.startswith(("、", "。")) for line in lines)


@given(st.text(alphabet=st.sampled_from(list("あいう漢字abc 、。[]x1")), max_size=120), st.integers(8, 40))
def test_wrap_loses_nothing_and_respects_the_width(text: str, width: int) -> None:
    lines = wrap(text, width)
    assert "".join("".join(lines).split()) == "".join(text.split())  # only blanks change
    for line in lines:  # a piece wider than the width (a long Latin word, a [tag]) stands alone
        assert display_width(line) <= width or " " not in re.sub(r"\[[^\[\]\n]{1,16}\]", "", line).strip()
