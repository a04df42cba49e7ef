"""Outputs of presented walks: viewer command, stdout pipe, web view, VMC stream.

The shell builds them once with :func:`build_sinks` and hands every presented walk to the
returned :class:`~actorsh.sinks.base.SinkSet`. Every sink returns from ``present`` at once
and does its work in a background thread, so a slow, absent or dead consumer costs the
shell nothing but one warning line. See ``docs/viewers.md``.

Examples
--------
>>> sinks = build_sinks()                      # no outputs: presenting is a no-op
>>> sinks.present(PresentedWalk("HIERARCHY\\n..."))
>>> sinks.close()
"""

from __future__ import annotations

from typing import Callable

from actorsh.errors import UsageError, os_reason
from actorsh.i18n import tr
from actorsh.sinks.base import PresentedWalk, Sink, SinkSet

__all__ = ["PresentedWalk", "Sink", "SinkSet", "build_sinks", "parse_address"]


def parse_address(spec: str, default_host: str, default_port: int, option: str,
                  lowest_port: int = 0) -> tuple[str, int]:
    """``"PORT"``, ``"HOST:PORT"``, ``"HOST"``, ``"[v6]:PORT"`` or ``""`` as ``(host, port)``.

    ``lowest_port``: 0 where 0 means any free port (a server), 1 where a real port is needed
    (a receiver to send to).

    Raises
    ------
    UsageError
        For a port that is not an integer in ``lowest_port``–65535 (the message says that range).
    """
    spec = spec.strip()
    host, port_text = default_host, ""
    if not spec:
        return default_host, default_port
    if spec.startswith("["):
        inner, _, rest = spec[1:].partition("]")
        host, port_text = inner, rest.lstrip(":")
    elif spec.isdigit():
        port_text = spec
    elif spec.count(":") == 1:
        host, port_text = spec.split(":")
        host = host or default_host
    else:
        host = spec
    if not port_text:
        return host, default_port
    if not port_text.isdigit() or not lowest_port <= int(port_text) <= 65535:
        raise UsageError(f"{option} のポート番号が正しくありません: {spec!r}（{lowest_port}〜65535）",
                         f"bad port in {option}: {spec!r} ({lowest_port}..65535)")
    return host, int(port_text)


def build_sinks(
    viewer: str | None = None,
    pipe: bool = False,
    web: str | None = None,
    vmc: str | None = None,
    allow_remote: bool = False,
    *,
    warn: Callable[[str], None] | None = None,
    notice: Callable[[str], None] | None = None,
) -> SinkSet:
    """The outputs a person asked for on the command line.

    Parameters
    ----------
    viewer
        ``--viewer CMD``: a command template, ``{}`` = the BVH path (see
        :mod:`actorsh.sinks.viewer`), or ``None``.
    pipe
        ``--pipe``: every walk as one BVH document on stdout.
    web
        ``--web [PORT]``: ``"PORT"``, ``"HOST:PORT"`` or ``""`` (127.0.0.1:8765), or ``None``.
    vmc
        ``--vmc [HOST:PORT]``: ``"HOST:PORT"``, ``"HOST"``, ``"PORT"`` or ``""``
        (127.0.0.1:39539), or ``None``.
    allow_remote
        Allow the web view to listen on a non-loopback address (prints a warning).
    warn
        Where warning lines go (default: stderr).
    notice
        Where informational lines (the web view's URL) go (default: ``warn``).

    Returns
    -------
    SinkSet
        With the sinks in the order viewer, pipe, web, vmc. A web view that cannot listen
        (port in use) or a VMC host that cannot be resolved is reported with one warning
        and left out; the shell goes on.

    Raises
    ------
    UsageError
        For a malformed option value, or a non-loopback web address without ``allow_remote``.
    """
    sinks = SinkSet(warn=warn)
    say = notice or (lambda line: sinks.warn_once(f"notice:{line}", line))
    if viewer is not None:
        from actorsh.sinks.viewer import ViewerSink

        sinks.add(ViewerSink(viewer, sinks.warn_once))
    if pipe:
        from actorsh.sinks.pipe import PipeSink

        sinks.add(PipeSink(sinks.warn_once))
    if web is not None:
        from actorsh.sinks.web import DEFAULT_HOST, DEFAULT_PORT, WebSink

        host, port = parse_address(web, DEFAULT_HOST, DEFAULT_PORT, "--web")
        try:
            sinks.add(WebSink(host, port, sinks.warn_once, say, allow_remote=allow_remote))
        except PermissionError:
            raise UsageError(
                f"--web {web}: 127.0.0.1 以外で待ち受けるには許可（allow_remote）が必要です",
                f"--web {web}: listening on a non-loopback address needs allow_remote",
            ) from None
        except OSError as exc:
            sinks.warn_once("web:bind", tr(
                f"警告: ウェブ表示を {host}:{port} で開けません（{os_reason(exc)}）。ウェブ表示なしで続けます。",
                f"warning: cannot open the web view on {host}:{port} ({os_reason(exc)}); continuing without it."))
    if vmc is not None:
        from actorsh.sinks.vmc import DEFAULT_HOST as VMC_HOST, DEFAULT_PORT as VMC_PORT, VmcSink

        host, port = parse_address(vmc, VMC_HOST, VMC_PORT, "--vmc", lowest_port=1)  # UDP sends need a real port
        try:
            sinks.add(VmcSink(host, port, sinks.warn_once))
        except OSError as exc:
            sinks.warn_once("vmc:host", tr(
                f"警告: VMC の送信先 {host}:{port} を使えません（{exc}）。VMC なしで続けます。",
                f"warning: cannot send VMC to {host}:{port} ({exc}); continuing without it."))
    return sinks
