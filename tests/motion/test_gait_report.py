"""The gait picture (actorsh.motion.gait_report, actorsh walk --report)."""
from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from actorsh.cli import main
from actorsh.motion import gait, gait_analysis
from actorsh.motion.gait_report import PANELS, gait_curves

SVG = "{http://www.w3.org/2000/svg}"
NORMS = Path(__file__).resolve().parents[3] / "shared" / "reference" / "gait_mean_curves_CGM23_spont.csv"


def _values(panel: ET.Element, element: ET.Element) -> tuple[np.ndarray, np.ndarray]:
    """Cycle % and values of a polyline/polygon, read back through the panel's box and range."""
    points = np.array([[float(v) for v in p.split(",")] for p in element.get("points", "").split()])
    x0, y0 = float(panel.get("data-x", 0)), float(panel.get("data-y", 0))
    width, height = float(panel.get("data-width", 1)), float(panel.get("data-height", 1))
    low, high = float(panel.get("data-low", 0)), float(panel.get("data-high", 1))
    return 100 * (points[:, 0] - x0) / width, high - (points[:, 1] - y0) / height * (high - low)


@pytest.mark.skipif(not NORMS.is_file(), reason="needs the shared CGM2.3 table")
def test_walk_report_draws_every_curve_where_it_belongs(tmp_path: Path) -> None:
    out = tmp_path / "walk.svg"
    assert main(["--lang", "en", "walk", "--cycles", "4", "--report", str(out)]) == 0
    root = ET.parse(out).getroot()
    panels = {g.get("id"): g for g in root.iter(f"{SVG}g")}
    shapes = {e.get("id"): (e, g) for g in panels.values() for e in g if e.get("id")}
    expected = gait_curves(gait_analysis.from_motion(gait.generate({}, cycles=4, fps=60.0, seed=0)))
    for panel in PANELS:
        assert f"panel-{panel}" in panels
        for side in ("Left", "Right"):
            pct, values = _values(panels[f"panel-{panel}"], shapes[f"{panel}-{side}"][0])
            assert pct[0] == pytest.approx(0, abs=0.01) and pct[-1] == pytest.approx(100, abs=0.01)
            assert np.allclose(values, expected[panel][side], atol=0.05)  # drawn where measured
    knee_pct, knee = _values(panels["panel-knee"], shapes["knee-Left"][0])
    assert 55 < knee.max() < 80 and 60 <= knee_pct[np.argmax(knee)] <= 85  # swing peak
    band_pct, band = _values(panels["panel-knee"], shapes["knee-band"][0])
    from actorsh.motion.gait_report import read_band

    norms = read_band(NORMS)
    half = band.size // 2
    assert np.allclose(band_pct[:half], norms.pct, atol=0.01)
    assert np.allclose(band[:half], norms.mean["knee"] + norms.sd["knee"], atol=0.05)  # the band is the table's
    assert np.allclose(band[half:][::-1], norms.mean["knee"] - norms.sd["knee"], atol=0.05)
    mean_at = np.interp(knee_pct, norms.pct, norms.mean["knee"])
    assert np.abs(knee - mean_at).max() < 25  # our walk's knee is drawn over the band, not off-panel
    _, foot = _values(panels["panel-foot"], shapes["foot-Left"][0])
    assert foot.min() < 12 < foot.max() < 40  # ankle near the floor in stance, lifted in swing
    assert "knee flexion" in ET.tostring(root, encoding="unicode")


def test_report_labels_are_japanese_by_default_and_a_bad_band_is_a_data_error(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "walk.svg"
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,2\n", encoding="utf-8")
    assert main(["walk", "--report", str(out), "--norms", str(bad)]) == 3
    assert not out.exists()
    assert "列や数値が正しくありません" in capsys.readouterr().err
    assert main(["walk", "--report", str(out), "--norms", str(tmp_path / "none.csv")]) == 3
    err = capsys.readouterr().err
    assert "ファイルやフォルダがありません" in err and "Error" not in err  # our words, not an exception name
    root = ET.fromstring(_report(tmp_path, []))
    text = ET.tostring(root, encoding="unicode")
    assert "膝の屈曲" in text and "knee flexion" not in text


def _report(tmp_path: Path, extra: list[str]) -> str:
    out = tmp_path / "ja.svg"
    assert main(["walk", "--report", str(out), *extra]) == 0
    return out.read_text(encoding="utf-8")
