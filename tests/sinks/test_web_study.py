"""The study page's routes: the pair, its walks, and choices that count only when they should."""

from __future__ import annotations

import json
import urllib.error
import urllib.request

import pytest

from actorsh.sinks.web import WebSink
from actorsh.sinks.web_study import PairState
from tests.sinks.helpers import walk_text


def _get(url: str) -> tuple[int, bytes]:
    try:
        with urllib.request.urlopen(url, timeout=5) as response:
            return response.status, response.read()
    except urllib.error.HTTPError as exc:
        return exc.code, exc.read()


def test_pair_state_counts_one_choice_for_the_pair_on_show() -> None:
    pair = PairState()
    seq = pair.show("compare", "which?", ("", "A"), ("", "B"))
    assert not pair.choose(seq, 1, "wrong-token")
    assert not pair.choose(seq + 1, 1, pair.token)
    assert not pair.choose(seq, 3, pair.token)
    assert pair.choose(seq, 2, pair.token) and not pair.choose(seq, 1, pair.token)  # once
    assert pair.wait_choice(seq, 0.1) == 2 and pair.wait_choice(seq, 0.05) is None
    search = pair.show("search", "go", ("target", "T"), None)
    assert not pair.choose(search, 1, pair.token)  # not a comparison
    later = pair.replace(2, "m0001", "W")
    assert later == search + 1 and pair.snapshot()["walks"] == [1, 2] and pair.snapshot()["labels"]["2"] == "m0001"
    with pytest.raises(ValueError):
        pair.show("dance", "", None, None)


def test_routes() -> None:
    sink = WebSink(port=0, notice=lambda line: None)
    try:
        status, page = _get(sink.url + "study")
        assert status == 200 and b"study.js" in page and b"side1" in page
        assert _get(sink.url + "study.js")[0] == 200
        assert _get(sink.url + "study/1.bvh")[0] == 404
        text = walk_text(cycles=1, seed=3)
        seq = sink.study.show("compare", "比較 1/2", ("", text), ("", text))
        meta = json.loads(_get(sink.url + "study/pair.json")[1])
        assert meta["seq"] == seq and meta["mode"] == "compare" and meta["prompt"] == "比較 1/2" and meta["walks"] == [1, 2]
        status, body = _get(sink.url + "study/2.bvh")
        assert status == 200 and body.decode() == text
        assert _get(sink.url + "study/choice?seq=1")[0] == 400
        assert json.loads(_get(f"{sink.url}study/choice?seq={seq}&pick=1&token=nope")[1]) == {"ok": False}
        ok = json.loads(_get(f"{sink.url}study/choice?seq={seq}&pick=1&token={meta['token']}")[1])
        assert ok == {"ok": True} and sink.study.wait_choice(seq, 1.0) == 1
        assert _get(sink.url + "study/other")[0] == 404
    finally:
        sink.close()
