"""The study page in headless Chromium: target beside the current walk, then keys 1 / 2.

A scripted person searches through the real shell (``actorsh study``'s own functions); the
comparison answers come from key presses in the browser, sent over the DevTools pipe.
Skips when Chromium is not installed (fails with ``ACTORSH_REQUIRE_ORACLES=1``).
"""

from __future__ import annotations

import json
import threading
from pathlib import Path
from typing import Any

import pytest

from actorsh.sinks.base import SinkSet
from actorsh.sinks.web import WebSink
from tests.sinks.cdp import CdpError, Chromium, find_chromium
from tests.sinks.helpers import unavailable, walk_text

pytestmark = pytest.mark.slow  # the fast suite: README; CI runs these too (.ci/run)

STATUS = "JSON.parse(document.getElementById('study-status').textContent)"


def when(condition: str) -> str:
    return f"(() => {{ const s = {STATUS}; return ({condition}) ? s : null; }})()"


def press(browser: Chromium, key: str) -> None:
    for kind in ("keyDown", "keyUp"):
        browser.send("Input.dispatchKeyEvent", {"type": kind, "key": key, "code": f"Digit{key}", "text": key,
                                                "windowsVirtualKeyCode": ord(key)})


def test_study_page_shows_the_pair_and_takes_keys(tmp_path: Path) -> None:
    from actorsh.evaluate.human import PlannedTarget, StudyLog
    from actorsh.evaluate.human_session import (LineSource, SessionConfig, SharedSinks, Views, run_comparisons,
                                                run_search)
    from actorsh.cli import build_parser
    from actorsh.shell.main import build_shell

    binary = find_chromium()
    if binary is None:
        unavailable("Chromium", "no chromium on PATH (apt-get install -y chromium)")
    sink = WebSink(port=0, notice=lambda line: None)
    sinks = SinkSet([sink])
    views = Views(sink.study, sinks, tmp_path)
    shell_args = build_parser().parse_args(["--script", "study", "--seed", "5", "--out", str(tmp_path / "II"),
                                            "--cycles", "2"])
    shell = build_shell(shell_args, sinks=SharedSinks(sinks, views))
    log = StudyLog(tmp_path / "study.jsonl", {"participant": 2})
    target_text = walk_text(cycles=2, seed=9, speed=0.8, head_pitch=20)
    target = PlannedTarget("II", 1, "clip", clip="c1", label="exhausted")
    lines = LineSource(["とぼとぼ", "ちょっと違う", "決定 4"], idle_at_end=True)  # then: answers from the page only
    config = SessionConfig(2, 2, 7, lambda clip: target_text)
    said: list[str] = []
    outcome: dict[str, Any] = {}

    def person() -> None:
        search = run_search(shell, target, lines, views, log, said.append, config.clip_text)
        outcome["search"] = search
        outcome["done"] = search is not None and run_comparisons(shell, search, config, lines, views, log, said.append)

    try:
        with Chromium(binary, width=1000, height=500) as browser:
            browser.open(sink.url + "study", 1000, 500)
            worker = threading.Thread(target=person, daemon=True)
            worker.start()
            try:
                first = browser.wait_for(when("s.mode === 'compare' && s.drawn[0] > 3 && s.drawn[1] > 3"), timeout=30)
            except CdpError as exc:
                pytest.fail(f"the page never showed a pair: {exc}\n{browser.log_path.read_text()[-3000:]}")
            assert first["frames"][0] > 0 and first["frames"][1] > 0
            shot = browser.screenshot(tmp_path / "pair.png")
            press(browser, "2")
            browser.wait_for(when(f"s.seq > {first['seq']} && s.mode === 'compare' && s.drawn[0] > 2"), timeout=20)
            press(browser, "1")
            worker.join(20)
            assert not worker.is_alive() and outcome["done"] is True
            final = browser.evaluate(STATUS)
            errors = browser.console_errors()
        assert errors == [] and final["errors"] == 0
        assert shot.stat().st_size > 1000
    finally:
        shell.close()
        sinks.close()
        log.close()
    records = [json.loads(line) for line in (tmp_path / "study.jsonl").read_text(encoding="utf-8").splitlines()]
    comparisons = [r for r in records if r["event"] == "comparison"]
    assert [c["choice"] for c in comparisons] == [2, 1]
    assert outcome["search"]["satisfaction"] == 4 and outcome["search"]["walks"] == 2
    assert (tmp_path / "target.bvh").read_text() == target_text  # the target went to the other sinks too


def test_search_mode_shows_the_target_beside_the_current_walk(tmp_path: Path) -> None:
    from actorsh.evaluate.human_session import SharedSinks, Views
    from actorsh.sinks.base import PresentedWalk

    binary = find_chromium()
    if binary is None:
        unavailable("Chromium", "no chromium on PATH (apt-get install -y chromium)")
    sink = WebSink(port=0, notice=lambda line: None)
    views = Views(sink.study, None, tmp_path)
    try:
        with Chromium(binary, width=1000, height=500) as browser:
            browser.open(sink.url + "study", 1000, 500)
            views.search("目的動作 1: 左の歩き方を作ってください。", ("目的動作", walk_text(cycles=2, seed=1, speed=0.8)))
            alone = browser.wait_for(when("s.mode === 'search' && s.drawn[0] > 3"), timeout=20)
            assert alone["frames"][1] == 0  # no walk presented yet
            SharedSinks(SinkSet([sink]), views).present(PresentedWalk(walk_text(cycles=2, seed=2), None,
                                                                      {"id": "m0001", "word": "とぼとぼ"}))
            both = browser.wait_for(when(f"s.seq > {alone['seq']} && s.drawn[1] > 3"), timeout=20)
            assert both["mode"] == "search" and both["frames"][0] > 0 and both["frames"][1] > 0
            assert browser.evaluate("document.getElementById('label2').textContent") == "とぼとぼ"
            assert "左の歩き方" in browser.evaluate("document.getElementById('prompt').textContent")
            press(browser, "1")  # keys do nothing outside a comparison
            assert browser.evaluate(STATUS)["chosen"] is None
            browser.screenshot(tmp_path / "search.png")
            assert browser.console_errors() == []
    finally:
        sink.close()
