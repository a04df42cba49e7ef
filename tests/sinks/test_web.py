"""The web view's server: only its own assets and walk, live events, refusals, clean shutdown."""

from __future__ import annotations

import http.client
import json
import socket
import time

import pytest

from actorsh.errors import UsageError
from actorsh.sinks import build_sinks
from actorsh.sinks.web import WebSink
from tests.sinks.helpers import presented, walk_text


@pytest.fixture
def web():  # noqa: ANN201
    sink = WebSink(port=0, notice=lambda line: None)
    yield sink
    sink.close()


def get(sink: WebSink, path: str, method: str = "GET", headers: dict[str, str] | None = None,
        body: bytes | None = None) -> tuple[int, dict[str, str], bytes]:
    conn = http.client.HTTPConnection("127.0.0.1", sink.port, timeout=5)
    conn.request(method, path, body=body, headers=headers or {})
    response = conn.getresponse()
    data = response.read()
    conn.close()
    return response.status, dict(response.getheaders()), data


def raw(sink: WebSink, request: bytes) -> bytes:
    """Send raw bytes (no client-side normalisation) and return the whole answer."""
    with socket.create_connection(("127.0.0.1", sink.port), timeout=5) as conn:
        conn.sendall(request)
        chunks = []
        while True:
            try:
                chunk = conn.recv(65536)
            except (ConnectionResetError, TimeoutError):
                break
            if not chunk:
                break
            chunks.append(chunk)
    return b"".join(chunks)


def test_assets_walk_and_info(web: WebSink) -> None:
    status, headers, page = get(web, "/")
    assert status == 200 and headers["Content-Type"].startswith("text/html") and b"viewer.js" in page
    for path, kind in (("/viewer.js", "text/javascript"), ("/style.css", "text/css"), ("/index.html", "text/html")):
        status, headers, _ = get(web, path)
        assert status == 200 and headers["Content-Type"].startswith(kind)
    assert get(web, "/walk.bvh")[0] == 404  # nothing presented yet
    assert json.loads(get(web, "/info.json")[2])["seq"] == 0
    text = walk_text(fps=24)
    web.present(presented(text, id="m0007", word="うきうき", basic="joy", cluster18=5, cluster72=21, odd=object()))
    status, headers, body = get(web, "/walk.bvh?seq=1")
    assert status == 200 and body.decode() == text and headers["X-Walk-Seq"] == "1"
    info = json.loads(get(web, "/info.json")[2])
    assert info["seq"] == 1
    assert info["frames"] == int(text.split("Frames:")[1].split()[0])
    assert info["fps"] == pytest.approx(24, rel=1e-4)
    assert info["info"]["word"] == "うきうき" and info["info"]["cluster72"] == 21
    assert isinstance(info["info"]["odd"], str)  # non-JSON values are stringified, not fatal
    assert get(web, "/walk.bvh", method="HEAD")[2] == b""


@pytest.mark.parametrize("target", [
    "/../../../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/viewer.js/../../pyproject.toml",
    "/..%2f..%2fetc%2fpasswd", "/%5c..%5cetc%5cpasswd", "/web/viewer.js", "/actorsh/sinks/web.py",
    "/%00", "//etc/passwd", "/style.css%00.bvh",
])
def test_path_traversal_is_refused(web: WebSink, target: str) -> None:
    answer = raw(web, f"GET {target} HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n".encode())
    status = int(answer.split(b" ", 2)[1])
    assert status in (400, 404), answer[:200]
    assert b"root:" not in answer and b"[project]" not in answer and b"import" not in answer


def test_oversize_and_odd_requests_are_refused(web: WebSink) -> None:
    assert int(raw(web, b"GET /" + b"a" * 5000 + b" HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n").split(b" ", 2)[1]) == 414
    assert int(raw(web, b"GET /" + b"a" * 70000 + b" HTTP/1.1\r\n\r\n").split(b" ", 2)[1]) == 414
    huge_header = b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + b"b" * 70000 + b"\r\n\r\n"
    assert int(raw(web, huge_header).split(b" ", 2)[1]) == 431
    assert get(web, "/", method="POST", body=b"x" * 10)[0] == 405
    assert get(web, "/", headers={"Content-Length": "100000000"})[0] == 413
    assert get(web, "/", headers={"Host": "evil.example:80"})[0] == 421  # DNS rebinding
    assert get(web, "/", headers={"Host": "localhost:1"})[0] == 200


def test_events_stream_every_new_walk_then_end_on_close() -> None:
    sink = WebSink(port=0, notice=lambda line: None)
    try:
        conn = http.client.HTTPConnection("127.0.0.1", sink.port, timeout=5)
        conn.request("GET", "/events")
        response = conn.getresponse()
        assert response.status == 200 and response.getheader("Content-Type").startswith("text/event-stream")
        sink.present(presented(walk_text(seed=1), word="うきうき"))
        sink.present(presented(walk_text(seed=2), word="とぼとぼ"))

        def next_event() -> dict:
            fields: dict[str, str] = {}
            while True:
                line = response.fp.readline().decode().rstrip("\n")
                if not line:
                    if "data" in fields:
                        return fields
                    continue
                key, _, value = line.partition(": ")
                fields[key] = value

        seen = []
        while not seen or json.loads(seen[-1]["data"])["seq"] < 2:
            event = next_event()
            assert event["event"] == "walk"
            seen.append(event)
        assert json.loads(seen[-1]["data"])["info"]["word"] == "とぼとぼ"
    finally:
        started = time.monotonic()
        sink.close()
    assert time.monotonic() - started < 3
    assert response.fp.read() is not None  # the stream ends (EOF) instead of timing out
    assert not sink._thread.is_alive()  # noqa: SLF001


def test_remote_bind_needs_permission_and_warns() -> None:
    with pytest.raises(UsageError):
        build_sinks(web="0.0.0.0:0")
    warnings: list[str] = []
    sinks = build_sinks(web="0.0.0.0:0", allow_remote=True, warn=warnings.append)
    sinks.close()
    assert any("0.0.0.0" in line for line in warnings)


def test_port_in_use_is_one_warning_not_a_crash() -> None:
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        warnings: list[str] = []
        sinks = build_sinks(web=str(port), warn=warnings.append)
        sinks.present(presented(walk_text()))
        sinks.close()
    assert len(warnings) == 1 and str(port) in warnings[0]
    assert sinks.sinks == []
