"""``--pipe``: complete BVH documents on stdout, splittable by consumers; dead readers are quiet."""

from __future__ import annotations

import io
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from actorsh.bvh import parse_bvh, validate_bvh_text
from actorsh.sinks import SinkSet, build_sinks
from actorsh.sinks.pipe import QUEUE_LIMIT, PipeSink, split_bvh_stream
from tests.sinks.helpers import presented, walk_text

ROOT = Path(__file__).resolve().parents[2]


def three_walks() -> list[str]:
    return [walk_text(fps=30, seed=1), walk_text(fps=24, seed=2, speed=0.8), walk_text(cycles=2, fps=60, seed=3)]


def test_stream_is_the_concatenated_files_and_splits_back() -> None:
    texts = three_walks()
    out = io.StringIO()
    warnings: list[str] = []
    sink = PipeSink(lambda key, line: warnings.append(line), stream=out)
    for k, text in enumerate(texts):
        sink.present(presented(text, id=f"m{k}"))
    sink.close()
    stream = out.getvalue()
    assert stream == "".join(texts)  # byte-identical documents, no separator, nothing else
    documents = list(split_bvh_stream(io.StringIO(stream)))
    assert documents == texts
    # The other documented way to split: cut before every line that is exactly HIERARCHY.
    cuts = [i for i, line in enumerate(stream.splitlines()) if line == "HIERARCHY"]
    assert len(cuts) == 3
    for text, doc in zip(texts, documents):
        assert validate_bvh_text(doc) == []
        assert parse_bvh(doc).n_frames == parse_bvh(text).n_frames
    assert warnings == []


def test_splitter_rejects_broken_framing() -> None:
    text = walk_text()
    with pytest.raises(ValueError, match="HIERARCHY"):
        list(split_bvh_stream(io.StringIO("hello\n" + text)))
    with pytest.raises(ValueError, match="ended inside"):
        list(split_bvh_stream(io.StringIO(text[: len(text) // 2])))


class _BlockedStream(io.StringIO):
    """A reader that never reads: every write blocks until released."""

    def __init__(self) -> None:
        super().__init__()
        self.release = threading.Event()

    def write(self, text: str) -> int:
        self.release.wait(10)
        return super().write(text)


def test_slow_reader_never_blocks_and_warns_once() -> None:
    stream = _BlockedStream()
    warnings: list[str] = []
    owner = SinkSet(warn=warnings.append)
    sink = PipeSink(owner.warn_once, stream=stream)
    walk = presented(walk_text())
    started = time.monotonic()
    for _ in range(QUEUE_LIMIT + 10):
        sink.present(walk)
    assert time.monotonic() - started < 0.5
    assert len(warnings) == 1 and "--pipe" in warnings[0]
    stream.release.set()
    sink.close()


CHILD = """
import sys
from actorsh.sinks import build_sinks
from tests.sinks.helpers import presented, walk_text
sinks = build_sinks(pipe=True)
for k in range(int(sys.argv[1])):
    sinks.present(presented(walk_text(fps=20, seed=k)))
sinks.close()
print("done", file=sys.stderr)
"""


def _child(count: int, **kwargs: object) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, "-c", CHILD, str(count)], cwd=ROOT, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kwargs)  # type: ignore[call-overload]


def test_process_stdout_carries_only_documents() -> None:
    process = _child(3)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    documents = list(split_bvh_stream(io.StringIO(out)))
    assert documents == [walk_text(fps=20, seed=k) for k in range(3)]
    assert err.strip().splitlines() == ["done"]


def test_broken_pipe_stops_quietly_with_one_warning() -> None:
    process = _child(5, env={"ACTORSH_LANG": "en", "PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})
    assert process.stdout is not None
    process.stdout.close()  # the reader goes away before the first walk
    _, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    lines = err.strip().splitlines()
    assert lines[-1] == "done"
    warnings = [line for line in lines if line.startswith("warning:")]
    assert len(warnings) == 1 and "--pipe" in warnings[0], err
    assert "Traceback" not in err and "Exception ignored" not in err


def test_build_sinks_pipe_uses_stdout(capsys: pytest.CaptureFixture[str]) -> None:
    sinks = build_sinks(pipe=True)
    text = walk_text()
    sinks.present(presented(text))
    sinks.close()
    assert capsys.readouterr().out == text
