"""Renderers (text tree, SVG, JSON, weight bars) and the ``actorsh model`` command."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

import actorsh.model
from actorsh import cli
from actorsh.i18n import set_language
from actorsh.model import EmotionModel, build_model
from actorsh.model.render import (
    FONT_FAMILY, legend, model_json, render_svg, render_tree_text, render_weights, text_layout, weights_json)
from actorsh.textwidth import display_width, wrap
from actorsh.motion.skeleton import DOF_NAMES
from tests.model.test_model import synthetic


@pytest.fixture(scope="module")
def model() -> EmotionModel:
    return build_model(*synthetic(450, seed=21), weighted=True)


@pytest.fixture(autouse=True)
def english():  # type: ignore[no-untyped-def]
    set_language("en")
    yield
    set_language("ja")


@pytest.mark.parametrize("level", [18, 72])
def test_json_is_exactly_the_contract(model: EmotionModel, level: int) -> None:
    data = model_json(model, level)
    assert set(data) == {"weighted", "level", "motions", "clusters"}
    assert data["weighted"] is True and data["level"] == level and data["motions"] == 450
    assert [c["id"] for c in data["clusters"]] == list(range(1, level + 1))
    for cluster in data["clusters"]:
        assert set(cluster) == {"id", "size", "label", "counts"}
        assert list(cluster["counts"]) == ["joy", "sad", "angry", "fear"]
        assert sum(cluster["counts"].values()) == cluster["size"]
        assert cluster["label"] in {"", "J", "S", "A", "F", "(J)", "(S)", "(A)", "(F)"}
    assert sum(c["size"] for c in data["clusters"]) == 450
    json.dumps(data)  # serialisable as is


@pytest.mark.parametrize("level", [18, 72])
def test_text_tree_fits_80_columns(model: EmotionModel, level: int) -> None:
    text = render_tree_text(model, level)
    lines = text.splitlines()
    assert max(display_width(line) for line in lines) <= 80  # terminal columns (Japanese is 2 a character)
    rows = lines[2:2 + level]
    assert lines[2 + level].split() == ["0", lines[2 + level].split()[-1]]  # the height axis
    assert text.endswith("\n".join(wrap(legend(model), 80)) + "\n")  # then what J, (J), S … mean
    assert legend(model).count("2/3") == 2 and all(f"{l} " in legend(model) for l in "JSAF")
    for cid, row in zip(range(1, level + 1), rows):
        fields = row.split()
        assert int(fields[0]) == cid
        size = len(model.cluster_members(level, cid))
        label = model.label_of_cluster(level, cid)
        assert (fields[1:3] == [label, str(size)]) if label else (fields[1] == str(size))
    body = "".join(rows)
    assert body.count("┐") + body.count("┬") >= level - 1  # one top corner per merge


@pytest.mark.parametrize("level", [18, 72])
def test_text_tree_columns_follow_heights(model: EmotionModel, level: int) -> None:
    tree = model.cut_tree(level)
    rows, cols = text_layout(tree, 60)
    c = tree.n_clusters
    assert np.all(cols[:c] == 0) and cols[-1] == 59  # the root at the right edge
    wanted = np.round(tree.heights / tree.heights.max() * 59)
    assert np.all(cols[c:] >= wanted)
    assert np.mean(cols[c:] == wanted) > 0.5  # pushes are the exception
    for r, (a, b) in enumerate(tree.children):
        assert cols[c + r] > max(cols[a], cols[b])
        assert rows[a] < rows[b] and rows[a] <= rows[c + r] < rows[b]


def test_tiny_models_render(model: EmotionModel) -> None:
    for n in (1, 2, 5):
        feats, labels, ids = synthetic(8, seed=n)
        small = build_model(feats[:n], labels[:n], ids[:n], weighted=False)
        assert len(render_tree_text(small, 18).splitlines()) == n + 3 + len(wrap(legend(small), 80))
        ET.fromstring(render_svg(small, 72).split("\n", 1)[1])
        assert len(model_json(small, 72)["clusters"]) == n


@pytest.mark.parametrize("level", [18, 72])
def test_svg_is_a_dendrogram(model: EmotionModel, level: int) -> None:
    svg = render_svg(model, level)
    root = ET.fromstring(svg.split("\n", 1)[1])
    ns = "{http://www.w3.org/2000/svg}"
    assert root.tag == f"{ns}svg"
    path = root.find(f"{ns}path")
    assert path is not None and path.get("d", "").count("M") == level - 1
    texts = [t.text for t in root.iter(f"{ns}text")]
    for cid in range(1, level + 1):
        assert str(len(model.cluster_members(level, cid))) in texts
    assert len(root.findall(f"{ns}circle")) == level
    # Japanese text renders where any common Japanese font exists; a key names every class
    assert root.get("font-family") == FONT_FAMILY and "Noto Sans CJK JP" in FONT_FAMILY and "Meiryo" in FONT_FAMILY
    assert {f"{model.letters[c]} " for c in model.classes} <= {t[:2] for t in texts if t}
    assert root.find(f"{ns}desc") is not None and root.find(f"{ns}desc").text == legend(model)


def test_weights_chart(model: EmotionModel) -> None:
    text = render_weights(model, DOF_NAMES)
    lines = text.splitlines()
    lines = lines[[line.startswith(DOF_NAMES[0]) for line in lines].index(True) - 1:]  # after the explanation
    assert len(lines) == 41 and max(display_width(line) for line in text.splitlines()) <= 80
    for name, line in zip(DOF_NAMES, lines[1:]):
        assert line.startswith(name)
    strongest = DOF_NAMES[int(model.f_ratio.argmax())]
    bar_of = {line.split()[0]: line.count("█") for line in lines[1:]}
    assert bar_of[strongest] == max(bar_of.values())
    data = weights_json(model)
    assert [d["name"] for d in data["dofs"]] == list(DOF_NAMES)
    assert data["dofs"][0]["F"] == pytest.approx(float(model.f_ratio[0]))


def test_bad_level(model: EmotionModel) -> None:
    with pytest.raises(ValueError):
        model_json(model, 20)


# ----------------------------------------------------------------------------- command
def test_command_on_the_shipped_corpus(capsys) -> None:  # type: ignore[no-untyped-def]
    assert cli.main(["model", "show", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["weighted"] is True and data["motions"] == 450 and len(data["clusters"]) == 18
    assert sum(cluster["size"] for cluster in data["clusters"]) == 450


def test_command_show_and_weights(model: EmotionModel, monkeypatch, capsys, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    asked = []

    def fake(weighted: bool) -> EmotionModel:
        asked.append(weighted)
        return model

    monkeypatch.setattr(actorsh.model, "default_model", fake)
    assert cli.main(["model", "show", "--level", "72", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["level"] == 72 and len(data["clusters"]) == 72
    svg = tmp_path / "tree.svg"
    assert cli.main(["model", "show", "--unweighted", "--svg", str(svg)]) == 0
    out = capsys.readouterr().out
    assert out.count("\n") == 18 + 3 + len(wrap(legend(model), 80)) and svg.read_text().startswith("<?xml")
    assert cli.main(["model", "weights", "--json"]) == 0
    assert len(json.loads(capsys.readouterr().out)["dofs"]) == 40
    assert cli.main(["model", "weights"]) == 0
    assert "LeftLeg.X" in capsys.readouterr().out
    assert asked == [True, False, True, True]
    assert cli.main(["model"]) == 2
