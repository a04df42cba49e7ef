"""``build_sinks``: option parsing, fan-out, and a failing sink never reaching the shell."""

from __future__ import annotations

import pytest

from actorsh.errors import UsageError
from actorsh.sinks import SinkSet, build_sinks, parse_address
from actorsh.sinks.base import PresentedWalk
from tests.sinks.helpers import presented, walk_text


@pytest.mark.parametrize("spec, expected", [
    ("", ("127.0.0.1", 8765)), ("9000", ("127.0.0.1", 9000)), ("0", ("127.0.0.1", 0)),
    ("localhost:9001", ("localhost", 9001)), (":9002", ("127.0.0.1", 9002)),
    ("[::1]:9003", ("::1", 9003)), ("[::1]", ("::1", 8765)), ("192.168.0.5", ("192.168.0.5", 8765)),
])
def test_parse_address(spec: str, expected: tuple[str, int]) -> None:
    assert parse_address(spec, "127.0.0.1", 8765, "--web") == expected


@pytest.mark.parametrize("spec", ["70000", "host:port", "1.2.3.4:-1", "[::1]:x"])
def test_parse_address_rejects(spec: str) -> None:
    with pytest.raises(UsageError):
        parse_address(spec, "127.0.0.1", 8765, "--web")


def test_no_options_is_an_empty_set() -> None:
    sinks = build_sinks()
    assert isinstance(sinks, SinkSet) and sinks.sinks == []
    sinks.present(presented(walk_text()))
    sinks.close()


def test_several_sinks_at_once(capsys: pytest.CaptureFixture[str]) -> None:
    notices: list[str] = []
    sinks = build_sinks(viewer="true", pipe=True, web="0", vmc="127.0.0.1:9", notice=notices.append,
                        warn=notices.append)
    assert [s.name for s in sinks.sinks] == ["viewer", "pipe", "web", "vmc"]
    text = walk_text()
    sinks.present(PresentedWalk(text, None, {"word": "うきうき"}))
    sinks.close()
    assert capsys.readouterr().out == text
    assert any(line.startswith(("ウェブ表示: http://127.0.0.1:", "web view: http://127.0.0.1:")) for line in notices)


class _Exploding:
    name = "boom"

    def present(self, walk: PresentedWalk) -> None:
        raise RuntimeError("viewer crashed")

    def close(self) -> None:
        raise RuntimeError("and again")


def test_a_raising_sink_is_one_warning() -> None:
    warnings: list[str] = []
    sinks = SinkSet([_Exploding()], warn=warnings.append)
    for _ in range(3):
        sinks.present(presented("HIERARCHY\n"))
    sinks.close()
    assert len(warnings) == 1 and "boom" in warnings[0]
