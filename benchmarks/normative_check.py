"""How close the default walk is to the normative curves (prints the docs/generator.md table).

Run: ``.venv/bin/python benchmarks/normative_check.py``.

Everything is read in the generator's own gait phase (0 = its initial contact), as the
normative curves are normalised (by force plates, not by kinematic events): the first table
against the Fourier means of :mod:`actorsh.motion.fourier`, the second against the CGM2.3
"Spont" mean ± 1 SD (``../shared/reference/gait_mean_curves_CGM23_spont.csv``; skipped when
that folder is absent). ``benchmarks/gait_realism.py`` measures the same walk from its BVH
file with Zeni's events instead.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from actorsh.motion import fourier, gait, gait_measures, skeleton
from actorsh.motion.gait_report import read_band

CGM_CSV = Path(__file__).resolve().parents[2] / "shared" / "reference" / "gait_mean_curves_CGM23_spont.csv"
PELVIS_TILT_DEG = 11.4  # normative hip angles are against a pelvis tilted this much (gait-facts §1.2)


def main() -> None:
    motion = gait.generate(cycles=1, fps=100)
    angles = motion.dof_angles()
    index = {name: i for i, name in enumerate(skeleton.DOF_NAMES)}
    phase = motion.phase % 1.0
    rows = [
        ("knee flexion", "LeftLeg.X", fourier.KNEE_FLEXION, 0.0),
        ("hip flexion (thigh to level pelvis = normative − 11.4°)", "LeftUpLeg.X", fourier.HIP_FLEXION, -PELVIS_TILT_DEG),
        ("ankle dorsiflexion", "LeftFoot.X", fourier.ANKLE_DORSIFLEXION, 0.0),
        ("shoulder flexion", "LeftArm.Y", fourier.SHOULDER_FLEXION, 0.0),
        ("elbow flexion", "LeftForeArm.Y", fourier.ELBOW_FLEXION, 0.0),
    ]
    print("| curve | correlation | RMS difference (°) | ours min … max | normative min … max |")
    print("|---|---|---|---|---|")
    for name, dof, curve, offset in rows:
        ours, reference = angles[:, index[dof]], curve(phase) + offset
        rms = float(np.sqrt(np.mean((ours - reference) ** 2)))
        print(
            f"| {name} | {np.corrcoef(ours, reference)[0, 1]:.3f} | {rms:.1f} | "
            f"{ours.min():.1f} … {ours.max():.1f} | {reference.min():.1f} … {reference.max():.1f} |"
        )
    if CGM_CSV.exists():
        print_cgm_band(gait.generate(cycles=8, fps=60))
    speed = np.gradient(motion.root_positions[:, 2]) * motion.fps
    print(f"vertical bob {np.ptp(motion.root_positions[:, 1]):.1f} cm peak to peak; "
          f"forward speed ±{50 * np.ptp(speed) / speed.mean():.0f} % within the stride")


def print_cgm_band(motion: gait.Motion) -> None:
    """Per cent of the cycle (every 2 %, both legs' mean cycles) within CGM2.3's mean ± 1 SD."""
    band = read_band(CGM_CSV)
    print()
    print("| curve (own phase, both legs) | in CGM2.3 mean ± 1 SD | RMS difference (°) | outside the band at (% of cycle) |")
    print("|---|---|---|---|")
    for name, dof, panel in (("knee flexion", "Leg.X", "knee"), ("ankle dorsiflexion", "Foot.X", "ankle")):
        ours, mean, sd = gait_measures.own_phase_cycle(motion, dof), band.mean[panel], band.sd[panel]
        outside = np.flatnonzero(np.abs(ours - mean) > sd)
        print(f"| {name} | {100 * (1 - outside.size / ours.size):.0f} % | {np.sqrt(np.mean((ours - mean) ** 2)):.1f} | "
              f"{', '.join(str(2 * k) for k in outside) or '—'} |")


if __name__ == "__main__":
    main()
