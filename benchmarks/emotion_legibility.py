"""Does each emotion read as itself? A literature classifier over cues measured on the motion.

Run: ``.venv/bin/python benchmarks/emotion_legibility.py [--library DIR] [--intensity X]``

How a walk is read (nothing here is fitted to our walks):

1. **Cues** of gait-facts.md §3, measured from joint positions only
   (:func:`actorsh.motion.gait_measures.cue_measures`): speed, cadence, stride, head pitch,
   trunk lean, wrist travel (arm swing), elbow flexion, vertical bounce, heel impact.
2. **Change from the walker's own neutral walk**: relative for speed, cadence, stride, arm
   swing, bounce and impact; in degrees for head, trunk and elbow. Our walks are compared with
   our default walk; the real walks with the sample's ``normal`` walks.
3. **In units of real people's spread**: each change is divided by the spread of that cue
   over the 28 real walks of the shared Bandai Namco sample (seven styles, four takes each) —
   data that played no part in designing the prototypes' numbers.
4. **Templates from the literature**: the working table of gait-facts.md §3 (Gross 2012,
   Halovic & Kroos 2018, Michalak 2009, Montepare 1987, Roether 2009), one vector per emotion
   (:data:`TEMPLATES`, midpoints of its ≈ ranges; "↑"/"↓" without a number = ±20 %, unstated
   = 0), plus the neutral walk (all zeros) as a fifth answer.
5. **Reading**: the nearest template in those units (Euclidean); the softmax of −d²/2 is
   reported as how sure the reading is.

The classifier's templates come from the same literature table the lexicon's prototypes were
written from, so a correct reading is not independent evidence that people would read it the
same way; what it does check is that the *motion* carries the literature's cues (a prototype
whose setting leaves no visible trace, or whose cues point to another emotion, is misread).
The real walks (styles, not emotions) are read too, as a sanity check of the classifier.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from actorsh.bvh import read_bvh
from actorsh.corpus.lexicon import BASIC_EMOTIONS, load_lexicon
from actorsh.motion import gait, gait_measures
from actorsh.motion import gait_analysis as ga

REPO = Path(__file__).resolve().parents[1]
REAL_DIR = REPO.parent / "shared" / "samples" / "bandai-namco-walk"
ACTORSH = [sys.executable, "-m", "actorsh"]

CUES = ("speed", "cadence", "stride", "head_pitch", "trunk_lean", "arm_swing_cm", "elbow_flexion", "bounce", "impact")
RELATIVE = {"speed", "cadence", "stride", "arm_swing_cm", "bounce", "impact"}
"""Cues compared as relative change (the others in degrees)."""

TEMPLATES: dict[str, dict[str, float]] = {
    # gait-facts.md §3 working table, relative to neutral (fractions; degrees for head, trunk, elbow)
    "joy": {"speed": 0.15, "cadence": 0.05, "stride": 0.10, "head_pitch": -2.5, "trunk_lean": -3.0,
            "arm_swing_cm": 0.45, "elbow_flexion": 0.0, "bounce": 0.3, "impact": 0.0},
    "sad": {"speed": -0.35, "cadence": -0.15, "stride": -0.20, "head_pitch": 22.0, "trunk_lean": 10.0,
            "arm_swing_cm": -0.55, "elbow_flexion": -5.0, "bounce": -0.3, "impact": -0.3},
    "angry": {"speed": 0.18, "cadence": 0.08, "stride": 0.15, "head_pitch": 2.0, "trunk_lean": 4.0,
              "arm_swing_cm": 0.45, "elbow_flexion": 15.0, "bounce": 0.2, "impact": 0.5},
    "fear": {"speed": 0.0, "cadence": 0.10, "stride": -0.28, "head_pitch": 10.0, "trunk_lean": 6.0,
             "arm_swing_cm": -0.40, "elbow_flexion": 22.0, "bounce": -0.2, "impact": 0.0},
    "neutral": {cue: 0.0 for cue in CUES},
}
"""What each emotion changes, as the literature states it (see the module docstring)."""

SHOWCASE: dict[str, tuple[str, ...]] = {
    "joy": ("うきうき", "るんるん", "嬉しい"),
    "sad": ("とぼとぼ", "しょんぼり", "悲しい"),
    "angry": ("ぷんぷん", "のしのし", "ずかずか"),
    "fear": ("おどおど", "びくびく", "こわごわ"),
}


def change(cues: dict[str, float], neutral: dict[str, float]) -> np.ndarray:
    """Cue changes from a neutral walk, shape ``(len(CUES),)``."""
    return np.array([cues[c] / neutral[c] - 1.0 if c in RELATIVE else cues[c] - neutral[c] for c in CUES])


def read(delta: np.ndarray, spread: np.ndarray) -> tuple[str, dict[str, float]]:
    """The nearest template to a change vector (in real-spread units) and the softmax weights."""
    names = list(TEMPLATES)
    z = delta / spread
    distances = np.array([np.linalg.norm(z - np.array([TEMPLATES[n][c] for c in CUES]) / spread) for n in names])
    weights = np.exp(-0.5 * (distances**2 - distances.min() ** 2))
    weights /= weights.sum()
    return names[int(np.argmin(distances))], dict(zip(names, weights.tolist()))


def walk_cues_of_file(path: Path) -> dict[str, float]:
    """Cues of a BVH file, from positions."""
    return gait_measures.cue_measures(ga.from_document(read_bvh(path)))


def real_cues(library: Path | None, folder: Path) -> list[tuple[str, dict[str, float]]]:
    """(style, cues) of the 28 imported real walks (imports them when no library is given)."""
    if library is None:
        library = folder / "real"
        subprocess.run(ACTORSH + ["corpus", "import", str(REAL_DIR), "--label-pattern", "walk_([a-z]+)_",
                                  "--out", str(library), "--json"], check=True, capture_output=True)
    manifest = json.loads((library / "manifest.json").read_text(encoding="utf-8"))
    return [(clip["label"], walk_cues_of_file(library / clip["files"]["source"])) for clip in manifest["clips"]]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--library", type=Path, help="an imported copy of the real walks (default: import now)")
    parser.add_argument("--intensity", type=float, default=1.0, help="word intensity (default 1, the acted prototype)")
    parser.add_argument("--cycles", type=int, default=4)
    args = parser.parse_args()
    lexicon = load_lexicon()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        real = real_cues(args.library, folder)
        # Our showcase words through the command line and the BVH file, as a user would.
        files = {}
        for name, word in [("neutral", None)] + [(w, w) for words in SHOWCASE.values() for w in words]:
            path = folder / f"{len(files)}.bvh"
            command = ACTORSH + ["walk", "--cycles", str(args.cycles), "--fps", "60", "-o", str(path)]
            if word:
                command += ["--word", word, "--intensity", str(args.intensity)]
            subprocess.run(command, check=True, capture_output=True)
            files[name] = walk_cues_of_file(path)
    real_neutral = {c: float(np.mean([cues[c] for style, cues in real if style == "normal"])) for c in CUES}
    real_delta = np.array([change(cues, real_neutral) for _, cues in real])
    spread = real_delta.std(axis=0)
    print("spread of the 28 real walks (units of the templates): "
          + ", ".join(f"{c} {s:.3g}" for c, s in zip(CUES, spread)))

    neutral = files["neutral"]
    print(f"\n### Showcase words (intensity {args.intensity:g}, {args.cycles} cycles, written by `actorsh walk`)\n")
    print("| emotion | word | read as | sure | " + " | ".join(CUES) + " |")
    print("|---|---|---|---|" + "---|" * len(CUES))
    deltas = {}
    for basic, words in SHOWCASE.items():
        for word in words:
            delta = change(files[word], neutral)
            deltas[word] = delta
            answer, weights = read(delta, spread)
            cells = [f"{d:+.0%}" if c in RELATIVE else f"{d:+.1f}°" for c, d in zip(CUES, delta)]
            mark = "" if answer == basic else " ✗"
            print(f"| {basic} | {word} | {answer}{mark} | {weights[answer]:.2f} | " + " | ".join(cells) + " |")
    print("\nHow far apart the three words of an emotion are (real-spread units, nearest pair):")
    for basic, words in SHOWCASE.items():
        pairs = [float(np.linalg.norm((deltas[a] - deltas[b]) / spread)) for i, a in enumerate(words) for b in words[i + 1:]]
        print(f"  {basic}: {min(pairs):.2f} … {max(pairs):.2f}")

    print(f"\n### Every lexicon word (intensity {args.intensity:g}, generated in-process, measured on positions)\n")
    base = gait_measures.cue_measures(ga.from_motion(gait.generate(cycles=args.cycles, fps=30.0, seed=0)))
    confusion = {basic: {name: 0 for name in TEMPLATES} for basic in BASIC_EMOTIONS}
    misread: dict[str, list[str]] = {basic: [] for basic in BASIC_EMOTIONS}
    for word in lexicon.words:
        motion = gait.generate(word.params(args.intensity), cycles=args.cycles, fps=30.0, seed=0)
        answer, _ = read(change(gait_measures.cue_measures(ga.from_motion(motion)), base), spread)
        confusion[word.basic][answer] += 1
        if answer != word.basic:
            misread[word.basic].append(f"{word.headword}→{answer}")
    print("| words of | " + " | ".join(f"read as {name}" for name in TEMPLATES) + " | correct |")
    print("|---|" + "---|" * (len(TEMPLATES) + 1))
    total = correct = 0
    for basic in BASIC_EMOTIONS:
        row = confusion[basic]
        n = sum(row.values())
        total, correct = total + n, correct + row[basic]
        print(f"| {basic} ({n}) | " + " | ".join(str(row[name]) for name in TEMPLATES) + f" | {row[basic] / n:.1%} |")
    print(f"\nall words: {correct} of {total} read as their own emotion ({correct / total:.1%})")
    for basic in BASIC_EMOTIONS:
        if misread[basic]:
            print(f"  misread {basic}: {', '.join(misread[basic])}")

    print("\n### The real walks read by the same classifier (styles, not emotions: a sanity check)\n")
    styles = sorted({style for style, _ in real})
    print("| style | " + " | ".join(TEMPLATES) + " |")
    print("|---|" + "---|" * len(TEMPLATES))
    for style in styles:
        answers = [read(change(cues, real_neutral), spread)[0] for s, cues in real if s == style]
        print(f"| {style} | " + " | ".join(str(answers.count(name)) for name in TEMPLATES) + " |")


if __name__ == "__main__":
    main()
