"""Network surfaces: loopback by default, remote only when asked, the web view serves only its own.

Extends ``tests/sinks/test_web.py`` (assets, 10 traversal forms, 414/431/405/413/421, SSE)
with raw-socket requests it does not cover: absolute URIs, double encoding, odd request
lines, 1 MB of headers, a slowloris client (with a short server timeout), and many
concurrent connections (bounded: beyond ``MAX_CONNECTIONS`` a 503, and the page still
loads once they go). Loopback only; every loop and socket is bounded by a timeout.
"""

from __future__ import annotations

import http.client
import os
import socket
import time
from pathlib import Path
from typing import Iterator

import pytest

from actorsh import cli
from actorsh.errors import EXIT_OK, EXIT_USAGE
from actorsh.sinks import build_sinks
from actorsh.sinks import web as web_module
from actorsh.sinks.base import PresentedWalk
from actorsh.sinks.web import WebSink

WALK = "HIERARCHY\nROOT Hips\n{\n}\nMOTION\nFrames: 1\nFrame Time: 0.033333\n0 0 0 0 0 0\n"


@pytest.fixture(scope="module")
def web() -> Iterator[WebSink]:
    """A web view on a free loopback port, showing one walk (shared by the request tests)."""
    sink = WebSink(port=0, notice=lambda line: None)
    sink.present(PresentedWalk(WALK, None, {"word": "うきうき"}))
    yield sink
    sink.close()


def _raw(port: int, request: bytes, timeout: float = 5.0) -> bytes:
    """Send bytes exactly as given; the whole answer (until close or timeout)."""
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as conn:
        try:
            conn.sendall(request)
        except (BrokenPipeError, ConnectionResetError):
            pass
        chunks = []
        while True:
            try:
                chunk = conn.recv(65536)
            except (ConnectionResetError, TimeoutError, socket.timeout):
                break
            if not chunk:
                break
            chunks.append(chunk)
    return b"".join(chunks)


def _status(answer: bytes) -> int:
    parts = answer.split(b" ", 2)
    return int(parts[1]) if len(parts) > 1 and parts[1].isdigit() else 0


def _own_content(sink: WebSink) -> list[bytes]:
    """Everything the server may ever send as a body: its assets and the current walk."""
    return [*sink.server.assets.values(), WALK.encode()]


def _body(answer: bytes) -> bytes:
    return answer.split(b"\r\n\r\n", 1)[1] if b"\r\n\r\n" in answer else b""


@pytest.mark.parametrize("target", [
    "http://127.0.0.1/../../../etc/passwd", "http://127.0.0.1/%2e%2e/%2e%2e/etc/passwd", "http://evil.example/",
    "//127.0.0.1/../etc/passwd", "/%252e%252e/%252e%252e/etc/passwd", "/..;/..;/etc/passwd", "/.%2e/.%2e/etc/passwd",
    "/%c0%ae%c0%ae/%c0%ae%c0%ae/etc/passwd", "/viewer.js%2f..%2f..%2f..%2fpyproject.toml", "/./viewer.js/./../../x",
    "/web/index.html", "/actorsh/web/viewer.js", "/__init__.py", "/index.html/", "/%7e/.ssh/id_rsa", "*",
    "/walk.bvh/../../../../etc/shadow", "/\u00e9".encode("utf-8").decode("latin-1"),
])
def test_only_own_assets_and_the_walk_are_ever_served(web: WebSink, target: str) -> None:
    """Any request target: a refusal (400/404) or one of the server's own bodies, nothing else."""
    answer = _raw(web.port, f"GET {target} HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n".encode("latin-1"))
    status = _status(answer)
    assert status in (200, 400, 404), answer[:200]
    if status == 200:
        assert _body(answer) in _own_content(web)
    assert b"root:" not in answer and b"[project]" not in answer and b"BEGIN" not in answer


@pytest.mark.parametrize("request_line", [
    b"GET\r\n\r\n", b"GET /\r\n\r\n", b"\r\n\r\n", b"GARBAGE\x00\xff\xfe / HTTP/1.1\r\n\r\n",
    b"GET / HTTP/9.9\r\n\r\n", b"GET / HTTP/1.1 extra\r\n\r\n", b"CONNECT 127.0.0.1:22 HTTP/1.1\r\n\r\n",
    b"OPTIONS * HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n", b"TRACE / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n",
    b"G" * 70000 + b" / HTTP/1.1\r\n\r\n", b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n\r\n0\r\n\r\n",
    b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: -1\r\n\r\n",
    b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nHost: evil.example\r\n\r\n",
])
def test_odd_request_lines_are_refused_and_the_server_lives_on(web: WebSink, request_line: bytes) -> None:
    """Malformed requests get an error status (or a closed connection); the next request works."""
    answer = _raw(web.port, request_line)
    http09 = (answer in _own_content(web) or b"<title>Error response</title>" in answer  # HTTP/0.9: no status line
              or answer[:1] in (b"4", b"5") and answer[3:4] == b" ")  # our plain refusal body, e.g. "421 Misdirected"
    assert answer == b"" or http09 or _status(answer) >= 400 or _body(answer) in _own_content(web), answer[:200]
    assert _status(_raw(web.port, b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")) == 200


def test_a_megabyte_of_headers_is_refused(web: WebSink) -> None:
    """1 MB of headers, as one line or as many lines: 431 (or a reset), never served."""
    one_line = b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + b"a" * (1 << 20) + b"\r\n\r\n"
    many = b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n" + b"".join(
        b"X-H%d: %s\r\n" % (i, b"b" * 1000) for i in range(1024)) + b"\r\n"
    for request in (one_line, many):
        answer = _raw(web.port, request)
        assert answer == b"" or _status(answer) == 431, answer[:200]
    assert _status(_raw(web.port, b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")) == 200


def test_a_slowloris_client_is_cut_off_and_others_are_served(monkeypatch: pytest.MonkeyPatch) -> None:
    """A client sending one header byte at a time is dropped after the socket timeout (1 s here)."""
    monkeypatch.setattr(web_module._Handler, "timeout", 1.0)  # noqa: SLF001 — the stdlib's per-connection timeout
    sink = WebSink(port=0, notice=lambda line: None)
    try:
        slow = socket.create_connection(("127.0.0.1", sink.port), timeout=5)
        slow.sendall(b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ")
        started = time.monotonic()
        # meanwhile the page is served to others
        conn = http.client.HTTPConnection("127.0.0.1", sink.port, timeout=5)
        conn.request("GET", "/")
        assert conn.getresponse().status == 200
        conn.close()
        closed = False
        while time.monotonic() - started < 6:
            try:
                slow.sendall(b"a")
                data = slow.recv(1, socket.MSG_DONTWAIT)
                if data == b"":
                    closed = True
                    break
            except BlockingIOError:
                pass
            except (BrokenPipeError, ConnectionResetError):
                closed = True
                break
            time.sleep(0.2)
        slow.close()
        assert closed, "the server kept a trickling connection open"
        assert time.monotonic() - started < 4
    finally:
        sink.close()


def test_many_concurrent_connections_are_bounded(monkeypatch: pytest.MonkeyPatch) -> None:
    """More idle connections than ``MAX_CONNECTIONS``: the extra get 503; all freed, the page loads."""
    monkeypatch.setattr(web_module, "MAX_CONNECTIONS", 8)
    monkeypatch.setattr(web_module._Handler, "timeout", 3.0)  # noqa: SLF001
    sink = WebSink(port=0, notice=lambda line: None)
    idle: list[socket.socket] = []
    try:
        for _ in range(8):
            idle.append(socket.create_connection(("127.0.0.1", sink.port), timeout=5))
        time.sleep(0.3)  # let the server accept them all
        extra = _raw(sink.port, b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n", timeout=5)
        assert _status(extra) == 503
    finally:
        for conn in idle:
            conn.close()
    try:
        deadline = time.monotonic() + 5
        while time.monotonic() < deadline:  # slots come back as the idle handlers notice the close
            if _status(_raw(sink.port, b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")) == 200:
                break
            time.sleep(0.1)
        else:
            pytest.fail("the server did not recover after the idle connections closed")
    finally:
        sink.close()


def test_200_short_requests_in_parallel_all_get_an_answer(web: WebSink) -> None:
    """Bursts below the bound are all served (no lost request, no hang)."""
    from concurrent.futures import ThreadPoolExecutor

    def fetch(_: int) -> int:
        return _status(_raw(web.port, b"GET /info.json HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n"))

    with ThreadPoolExecutor(16) as pool:
        statuses = list(pool.map(fetch, range(200)))
    assert statuses.count(200) + statuses.count(503) == 200 and statuses.count(200) >= 150


def test_web_and_vmc_bind_loopback_by_default() -> None:
    """``--web`` listens on 127.0.0.1; the VMC sender's own socket is bound to loopback too."""
    sinks = build_sinks(web="0", vmc="127.0.0.1:9", warn=lambda line: None)
    try:
        web_sink, vmc_sink = sinks.sinks
        assert web_sink.server.server_address[0] == "127.0.0.1"
        assert vmc_sink._socket.getsockname()[0] == "127.0.0.1"  # noqa: SLF001 — not the wildcard address
    finally:
        sinks.close()


def test_a_remote_web_bind_needs_the_flag_and_warns(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """``--web 0.0.0.0:0`` without ``--allow-remote``: exit 2; with it: a warning naming the address."""
    code = cli.main(["--script", os.devnull, "--web", "0.0.0.0:0", "--out", str(tmp_path / "a")])
    err = capsys.readouterr().err
    assert code == EXIT_USAGE and ("allow_remote" in err.replace("-", "_") or "許可" in err), err
    code = cli.main(["--script", os.devnull, "--web", "0.0.0.0:0", "--allow-remote", "--out", str(tmp_path / "b")])
    err = capsys.readouterr().err
    assert code == EXIT_OK and "0.0.0.0" in err and "警告" in err
