"""How close the default walk is to the normative curves (prints the docs/generator.md table).

Run: ``.venv/bin/python benchmarks/normative_check.py``.
"""

from __future__ import annotations

import numpy as np

from actorsh.motion import fourier, gait, skeleton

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
    speed = np.gradient(motion.root_positions[:, 2]) * motion.fps
    print(f"vertical bob {np.ptp(motion.root_positions[:, 1]):.1f} cm peak to peak; "
          f"forward speed ±{50 * np.ptp(speed) / speed.mean():.0f} % within the stride")


if __name__ == "__main__":
    main()
