"""A tiny Chrome DevTools Protocol client over ``--remote-debugging-pipe`` (stdlib only).

Chromium reads NUL-terminated JSON commands on file descriptor 3 and writes responses and
events on descriptor 4. This drives headless Chromium for the web-view test: open a page,
evaluate JavaScript, send mouse input, capture console errors and take a screenshot.
"""

from __future__ import annotations

import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome", "chrome")
FLAGS = (
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-extensions", "--disable-default-apps", "--mute-audio", "--hide-scrollbars",
)


def find_chromium() -> str | None:
    """Path of a Chromium-family browser on PATH, or ``None``."""
    for name in CHROMIUM_NAMES:
        path = shutil.which(name)
        if path:
            return path
    return None


class CdpError(RuntimeError):
    """A DevTools command failed or timed out."""


class Chromium:
    """Headless Chromium driven over the DevTools pipe; use as a context manager.

    Parameters
    ----------
    binary
        The browser executable.
    width, height
        Window size in CSS pixels.
    timeout
        Default seconds to wait for any one command.
    """

    def __init__(self, binary: str, width: int = 800, height: int = 600, timeout: float = 20.0) -> None:
        self.timeout = timeout
        self.events: list[dict[str, Any]] = []
        self._responses: dict[int, dict[str, Any]] = {}
        self._cond = threading.Condition()
        self._next_id = 0
        self._profile = tempfile.TemporaryDirectory(prefix="actorsh-chromium-")
        cmd_r, cmd_w = os.pipe()
        res_r, res_w = os.pipe()
        self.log_path = Path(self._profile.name) / "stderr.log"
        self._log = open(self.log_path, "wb")
        args = [binary, *FLAGS, f"--user-data-dir={self._profile.name}", f"--window-size={width},{height}",
                "--remote-debugging-pipe", "--enable-logging=stderr", "--v=0", "about:blank"]
        # The browser expects the pipe on fds 3 (commands) and 4 (answers). A tiny Python
        # trampoline places them there and execs the browser; close_fds keeps every other
        # descriptor of this process (pytest's capture files, sockets) out of the browser,
        # which otherwise renders canvas strokes blank.
        trampoline = (
            "import fcntl, os, sys\n"
            "high = [fcntl.fcntl(int(fd), fcntl.F_DUPFD, 10) for fd in sys.argv[1:3]]\n"
            "for fd in sys.argv[1:3]: os.close(int(fd))\n"
            "os.dup2(high[0], 3); os.dup2(high[1], 4)\n"
            "for fd in high: os.close(fd)\n"
            "os.execv(sys.argv[3], sys.argv[3:])\n"
        )
        self.process = subprocess.Popen(
            [sys.executable, "-c", trampoline, str(cmd_r), str(res_w), *args],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=self._log,
            pass_fds=(cmd_r, res_w), close_fds=True,
        )
        for fd in (cmd_r, res_w):
            os.close(fd)
        self._write = os.fdopen(cmd_w, "wb", buffering=0)
        self._read = os.fdopen(res_r, "rb", buffering=0)
        self._reader = threading.Thread(target=self._pump, daemon=True)
        self._reader.start()
        self.session: str | None = None

    # --- plumbing --------------------------------------------------------------------------

    def _pump(self) -> None:
        buffer = b""
        while True:
            try:
                chunk = self._read.read(65536)
            except OSError:
                chunk = b""
            if not chunk:
                with self._cond:
                    self._cond.notify_all()
                return
            buffer += chunk
            while b"\0" in buffer:
                raw, buffer = buffer.split(b"\0", 1)
                message = json.loads(raw)
                with self._cond:
                    if "id" in message:
                        self._responses[message["id"]] = message
                    else:
                        self.events.append(message)
                    self._cond.notify_all()

    def send(self, method: str, params: dict[str, Any] | None = None, session: bool = True,
             timeout: float | None = None) -> dict[str, Any]:
        """Run one DevTools command and return its ``result``."""
        with self._cond:
            self._next_id += 1
            ident = self._next_id
        message: dict[str, Any] = {"id": ident, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        self._write.write(json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + (timeout or self.timeout)
        with self._cond:
            while ident not in self._responses:
                left = deadline - time.monotonic()
                if left <= 0 or self.process.poll() is not None:
                    raise CdpError(f"{method}: no answer (browser exit code {self.process.poll()})")
                self._cond.wait(min(left, 0.2))
            answer = self._responses.pop(ident)
        if "error" in answer:
            raise CdpError(f"{method}: {answer['error']}")
        return answer.get("result", {})

    # --- conveniences ------------------------------------------------------------------------

    def open(self, url: str, width: int = 800, height: int = 600) -> None:
        """Open ``url`` in a new tab and attach to it (console and log events enabled)."""
        target = self.send("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
        self.session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True}, session=False)["sessionId"]
        for method in ("Runtime.enable", "Log.enable", "Page.enable"):
            self.send(method)
        self.send("Emulation.setDeviceMetricsOverride", {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False})
        self.send("Page.navigate", {"url": url})

    def evaluate(self, expression: str) -> Any:
        """Evaluate JavaScript in the page and return its value (JSON-able)."""
        result = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True})
        if "exceptionDetails" in result:
            raise CdpError(f"evaluate({expression!r}): {result['exceptionDetails']}")
        return result["result"].get("value")

    def wait_for(self, expression: str, timeout: float = 15.0, interval: float = 0.1) -> Any:
        """Poll ``expression`` until it is truthy; its value, or ``CdpError`` on timeout."""
        deadline = time.monotonic() + timeout
        last: Any = None
        while time.monotonic() < deadline:
            try:
                last = self.evaluate(expression)
            except CdpError:
                last = None
            if last:
                return last
            time.sleep(interval)
        raise CdpError(f"timed out waiting for {expression!r} (last value {last!r})")

    def mouse(self, kind: str, x: float, y: float, **extra: Any) -> None:
        """Dispatch one mouse event (``mousePressed``, ``mouseMoved``, ``mouseReleased``, ``mouseWheel``)."""
        self.send("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, **extra})

    def screenshot(self, path: Path) -> Path:
        """Save a PNG of the page."""
        data = self.send("Page.captureScreenshot", {"format": "png"})["data"]
        path.write_bytes(base64.b64decode(data))
        return path

    def console_errors(self) -> list[str]:
        """Console errors, uncaught exceptions and error log entries seen so far."""
        out = []
        with self._cond:
            events = list(self.events)
        for event in events:
            method, params = event.get("method"), event.get("params", {})
            if method == "Runtime.exceptionThrown":
                out.append(json.dumps(params.get("exceptionDetails", {}))[:500])
            elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                out.append(" ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", [])))
            elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
                out.append(params["entry"].get("text", ""))
        return out

    def close(self) -> None:
        """Close the browser (killing it if it lingers) and remove its profile."""
        try:
            self.send("Browser.close", session=False, timeout=5)
        except (CdpError, OSError):
            pass
        try:
            self.process.wait(5)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait(5)
        for handle in (self._write, self._read, self._log):
            try:
                handle.close()
            except OSError:
                pass
        self._profile.cleanup()

    def __enter__(self) -> "Chromium":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
