"""``--web [PORT]``: a local page that draws the current walk in 3D and switches live.

The server is a :class:`http.server.ThreadingHTTPServer` in a daemon thread, bound to
127.0.0.1 unless the person asks otherwise (a non-loopback address needs
``allow_remote`` and prints a warning). It serves exactly these paths:

=================  ====================================================================
``/``              the page (``actorsh/web/index.html``), plus ``/viewer.js``, ``/style.css``
``/walk.bvh``      the current walk, as written (404 until the first walk)
``/info.json``     ``{"seq", "frames", "fps", "info": {word, basic, cluster18, …}}``
``/events``        server-sent events: one ``walk`` event (same JSON) per presented walk
``/study``         the study page of ``actorsh study`` (two walks side by side, keys 1/2;
                   its routes under ``/study/``: :mod:`actorsh.sinks.web_study`)
=================  ====================================================================

The page's assets are read into memory when the server starts; no request ever reaches
the file system, and request paths with ``..``, backslashes or NUL are refused (400).
Only ``GET``/``HEAD`` are served; request lines over 2 KiB get 414, a request body 413,
and (on loopback) a foreign ``Host`` header 421, which also stops DNS-rebinding pages.
"""

from __future__ import annotations

import ipaddress
import json
import re
import socket
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from typing import Any, Callable
from urllib.parse import unquote, urlsplit

from actorsh.i18n import tr
from actorsh.sinks.base import PresentedWalk
from actorsh.sinks.latest import LatestSlot
from actorsh.sinks.web_study import PREFIX as STUDY_PREFIX
from actorsh.sinks.web_study import PairState
from actorsh.sinks.web_study import serve as serve_study

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8765
MAX_PATH = 2048
MAX_EVENT_CLIENTS = 16
MAX_CONNECTIONS = 64
"""Open connections served at once (each has a thread); more are answered 503 and closed."""
HEARTBEAT_SECONDS = 15.0
SOCKET_TIMEOUT = 20.0

ASSETS: dict[str, tuple[str, str]] = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/index.html": ("index.html", "text/html; charset=utf-8"),
    "/viewer.js": ("viewer.js", "text/javascript; charset=utf-8"),
    "/style.css": ("style.css", "text/css; charset=utf-8"),
    "/study": ("study.html", "text/html; charset=utf-8"),
    "/study.js": ("study.js", "text/javascript; charset=utf-8"),
}
_FRAMES = re.compile(r"^Frames:\s*(\d+)\s*$", re.MULTILINE)
_FRAME_TIME = re.compile(r"^Frame Time:\s*([0-9.eE+-]+)\s*$", re.MULTILINE)
_LOOPBACK_NAMES = {"localhost", "127.0.0.1", "::1"}


def load_assets() -> dict[str, bytes]:
    """The page's files, keyed by file name, read from the installed package."""
    folder = resources.files("actorsh") / "web"
    return {name: (folder / name).read_bytes() for name, _ in set(ASSETS.values())}


def is_loopback(host: str) -> bool:
    """Whether ``host`` (an address or ``localhost``) is a loopback address."""
    if host.lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


class WalkState:
    """The walk the page should show, and a version that SSE handlers wait on."""

    def __init__(self) -> None:
        self.slot: LatestSlot[tuple[bytes, dict[str, Any]]] = LatestSlot()

    def update(self, walk: PresentedWalk) -> int:
        """Make ``walk`` current; returns its sequence number (1, 2, …)."""
        text = walk.bvh_text
        frames = _FRAMES.search(text)
        frame_time = _FRAME_TIME.search(text)
        fps = 0.0
        if frame_time:
            try:
                fps = 1.0 / float(frame_time.group(1))
            except (ValueError, ZeroDivisionError):
                fps = 0.0
        seq = self.slot.version + 1
        meta = {
            "seq": seq,
            "frames": int(frames.group(1)) if frames else 0,
            "fps": round(fps, 4),
            "info": _jsonable(walk.info),
        }
        self.slot.put((text.encode("utf-8"), meta))
        return seq

    def current(self) -> tuple[int, bytes | None, dict[str, Any]]:
        """Sequence number, BVH bytes and metadata of the current walk."""
        version, item = self.slot.peek()
        if item is None:
            return 0, None, {"seq": 0, "frames": 0, "fps": 0.0, "info": {}}
        return version, item[0], item[1]


def _jsonable(info: dict[str, Any]) -> dict[str, Any]:
    """``info`` with values JSON cannot hold turned into strings."""
    out: dict[str, Any] = {}
    for key, value in info.items():
        try:
            json.dumps(value)
            out[str(key)] = value
        except (TypeError, ValueError):
            out[str(key)] = str(value)
    return out


class _Server(ThreadingHTTPServer):
    daemon_threads = True
    block_on_close = False
    allow_reuse_address = True

    def __init__(self, address: tuple[str, int], state: WalkState, check_host: bool) -> None:
        self.address_family = socket.AF_INET6 if ":" in address[0] else socket.AF_INET
        self.state = state
        self.study = PairState()
        self.check_host = check_host
        self.assets = load_assets()
        self.event_slots = threading.BoundedSemaphore(MAX_EVENT_CLIENTS)
        self.connection_slots = threading.BoundedSemaphore(MAX_CONNECTIONS)
        super().__init__(address, _Handler)

    def process_request(self, request: Any, client_address: Any) -> None:
        """Serve in a thread while a connection slot is free; otherwise 503 and close at once."""
        if not self.connection_slots.acquire(blocking=False):
            try:
                request.sendall(b"HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n")
            except OSError:
                pass
            self.shutdown_request(request)
            return
        try:
            super().process_request(request, client_address)
        except Exception:
            self.connection_slots.release()
            raise

    def process_request_thread(self, request: Any, client_address: Any) -> None:
        """The stdlib's per-connection thread, giving the slot back at the end."""
        try:
            super().process_request_thread(request, client_address)
        finally:
            self.connection_slots.release()


class _Handler(BaseHTTPRequestHandler):
    server: _Server
    server_version = "actorsh"
    sys_version = ""
    timeout = SOCKET_TIMEOUT

    def log_message(self, format: str, *args: Any) -> None:  # noqa: A002 — stdlib signature
        """Stay quiet: the shell's terminal is not a server log."""

    # --- refusals -------------------------------------------------------------------------

    def _plain(self, status: HTTPStatus, body: str = "", head: bool = False) -> None:
        data = (body or f"{status.value} {status.phrase}\n").encode("utf-8")
        self.send_response(status)
        self.send_header("Content-Type", "text/plain; charset=utf-8")
        self.send_header("Content-Length", str(len(data)))
        self._common_headers()
        self.send_header("Connection", "close")
        self.end_headers()
        if not head:
            self.wfile.write(data)
        self.close_connection = True

    def _common_headers(self) -> None:
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Content-Security-Policy", "default-src 'self'; img-src 'self' data:")
        self.send_header("Referrer-Policy", "no-referrer")

    def _refuse_method(self) -> None:
        self._plain(HTTPStatus.METHOD_NOT_ALLOWED)

    do_POST = do_PUT = do_DELETE = do_PATCH = do_OPTIONS = _refuse_method  # noqa: N815

    def _route(self) -> str | None:
        """The clean request path, or ``None`` after sending a refusal."""
        if len(self.path) > MAX_PATH:
            self._plain(HTTPStatus.REQUEST_URI_TOO_LONG)
            return None
        length = self.headers.get("Content-Length", "0").strip() or "0"
        if not length.isdigit() or int(length) > 0 or self.headers.get("Transfer-Encoding"):
            self._plain(HTTPStatus.REQUEST_ENTITY_TOO_LARGE)
            return None
        if self.server.check_host and not self._host_ok():
            self._plain(HTTPStatus.MISDIRECTED_REQUEST)
            return None
        path = unquote(urlsplit(self.path).path)
        if not path.startswith("/") or "\\" in path or "\x00" in path or ".." in path.split("/"):
            self._plain(HTTPStatus.BAD_REQUEST)
            return None
        return path

    def _host_ok(self) -> bool:
        host = (self.headers.get("Host") or "").strip().lower()
        if host.startswith("["):
            name = host[1:].split("]", 1)[0]
        else:
            name = host.rsplit(":", 1)[0] if host.count(":") == 1 else host
        return name in _LOOPBACK_NAMES

    # --- GET / HEAD -----------------------------------------------------------------------

    def do_HEAD(self) -> None:  # noqa: N802 — stdlib naming
        """Like GET without the body."""
        self._get(head=True)

    def do_GET(self) -> None:  # noqa: N802 — stdlib naming
        """Serve an asset, the walk, its info or the event stream."""
        self._get(head=False)

    def _get(self, head: bool) -> None:
        path = self._route()
        if path is None:
            return
        try:
            if path in ASSETS:
                name, kind = ASSETS[path]
                self._send(self.server.assets[name], kind, head)
            elif path == "/walk.bvh":
                seq, data, _ = self.server.state.current()
                if data is None:
                    self._plain(HTTPStatus.NOT_FOUND, "no walk yet\n", head)
                else:
                    self._send(data, "text/plain; charset=utf-8", head, {"X-Walk-Seq": str(seq)})
            elif path == "/info.json":
                _, _, meta = self.server.state.current()
                self._send(json.dumps(meta, ensure_ascii=False).encode("utf-8"), "application/json", head)
            elif path == "/events" and not head:
                self._events()
            elif path.startswith(STUDY_PREFIX):
                serve_study(self, path, urlsplit(self.path).query, self.server.study, head)
            elif path == "/favicon.ico":
                self._plain(HTTPStatus.NO_CONTENT, " ", head)
            else:
                self._plain(HTTPStatus.NOT_FOUND, head=head)
        except (BrokenPipeError, ConnectionResetError, TimeoutError):
            self.close_connection = True

    def _send(self, data: bytes, kind: str, head: bool, extra: dict[str, str] | None = None) -> None:
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(data)))
        self._common_headers()
        for key, value in (extra or {}).items():
            self.send_header(key, value)
        self.end_headers()
        if not head:
            self.wfile.write(data)

    def _events(self) -> None:
        if not self.server.event_slots.acquire(blocking=False):
            self._plain(HTTPStatus.SERVICE_UNAVAILABLE, "too many viewers\n")
            return
        try:
            self.send_response(HTTPStatus.OK)
            self.send_header("Content-Type", "text/event-stream; charset=utf-8")
            self._common_headers()
            self.end_headers()
            self.wfile.write(b"retry: 1000\n\n")
            self.wfile.flush()
            slot = self.server.state.slot
            sent = 0
            while not slot.closed:
                seq, _, meta = self.server.state.current()
                if seq > sent:
                    payload = json.dumps(meta, ensure_ascii=False)
                    self.wfile.write(f"event: walk\nid: {seq}\ndata: {payload}\n\n".encode("utf-8"))
                    sent = seq
                else:
                    self.wfile.write(b": ping\n\n")
                self.wfile.flush()
                slot.wait_newer(sent, HEARTBEAT_SECONDS)
        finally:
            self.server.event_slots.release()
            self.close_connection = True


class WebSink:
    """Serve the browser view and keep it on the latest walk.

    Parameters
    ----------
    host, port
        Where to listen; port 0 picks a free port (see :attr:`url`).
    warn_once
        ``warn_once(key, line)`` of the owning :class:`~actorsh.sinks.base.SinkSet`.
    notice
        Where the "open this URL" line goes (default: ``warn_once``).
    allow_remote
        Required for a non-loopback ``host``.

    Raises
    ------
    OSError
        When the address cannot be bound (e.g. the port is in use).
    PermissionError
        For a non-loopback host without ``allow_remote``.
    """

    name = "web"

    def __init__(
        self,
        host: str = DEFAULT_HOST,
        port: int = DEFAULT_PORT,
        warn_once: Callable[[str, str], None] | None = None,
        notice: Callable[[str], None] | None = None,
        allow_remote: bool = False,
    ) -> None:
        warn = warn_once or (lambda key, line: None)
        loopback = is_loopback(host)
        if not loopback and not allow_remote:
            raise PermissionError(host)
        self.state = WalkState()
        self.server = _Server((host, port), self.state, check_host=loopback)
        self.host = host
        self.port = int(self.server.server_address[1])
        self._thread = threading.Thread(
            target=self.server.serve_forever, kwargs={"poll_interval": 0.2}, name="actorsh-web", daemon=True,
        )
        self.study = self.server.study
        """The study page's pair (:class:`~actorsh.sinks.web_study.PairState`)."""
        self._thread.start()
        if not loopback:
            warn("web:remote", tr(
                f"警告: ウェブ表示を {host} で公開しています。同じネットワークの誰でも見られます。",
                f"warning: the web view listens on {host}; anyone on that network can see it."))
        line = tr(f"ウェブ表示: {self.url}", f"web view: {self.url}")
        (notice or (lambda text: warn("web:url", text)))(line)

    @property
    def url(self) -> str:
        """The page's address."""
        host = "127.0.0.1" if self.host in ("0.0.0.0", "") else self.host
        if ":" in host:
            host = f"[{host}]"
        return f"http://{host}:{self.port}/"

    def present(self, walk: PresentedWalk) -> None:
        """Make ``walk`` current and wake every open page (never blocks)."""
        self.state.update(walk)

    def close(self) -> None:
        """Stop serving; open event streams end within a moment."""
        self.state.slot.close()
        self.server.shutdown()
        self.server.server_close()
        self._thread.join(2.0)
