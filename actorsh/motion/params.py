"""The walking generator's named control parameters: unit, range, default and meaning.

A point of this parameter space is a walk. Every emotion cue of gait-facts.md §3 is reachable
by some setting (the table in ``docs/generator.md`` says which parameter carries which cue).
Parameters are validated here, once, so the generator can trust them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Mapping

import numpy as np

from actorsh.errors import UsageError


@dataclass(frozen=True)
class ParamSpec:
    """One control parameter of the walk generator."""

    name: str
    unit: str
    low: float
    high: float
    default: float
    ja: str
    en: str

    def check(self, value: float) -> float:
        """Return ``value`` as float, or raise :class:`UsageError` naming the range."""
        number = float(value)
        if not math.isfinite(number) or not (self.low <= number <= self.high):
            raise UsageError(
                f"パラメータ {self.name} の値 {value} は範囲外です（{self.low:g}〜{self.high:g} {self.unit}）",
                f"parameter {self.name}={value} is out of range ({self.low:g}..{self.high:g} {self.unit})",
            )
        return number


PARAM_SPECS: tuple[ParamSpec, ...] = (
    ParamSpec("speed", "m/s", 0.3, 2.0, 1.35, "歩く速さ", "walking speed"),
    ParamSpec("walk_ratio", "cm·min/step", 0.40, 0.78, 0.58,
              "歩幅÷歩調（大きいほど大股でゆっくり、小さいほど小股でせかせか）",
              "step length / cadence: high = long slow strides, low = short quick steps"),
    ParamSpec("step_width", "cm", 2.0, 25.0, 10.0, "左右の足の間隔", "lateral distance between the feet"),
    ParamSpec("arm_swing", "×", 0.0, 3.5, 1.0, "腕（肩）の振りの大きさ", "shoulder (upper-arm) swing amplitude"),
    ParamSpec("forearm_swing", "×", 0.0, 2.5, 1.0, "前腕（肘）の振りの大きさ", "forearm (elbow) swing amplitude"),
    ParamSpec("elbow_flexion", "deg", 10.0, 100.0, 36.0, "肘の平均の曲がり", "mean elbow flexion"),
    ParamSpec("arm_out", "deg", 2.0, 35.0, 11.0, "腕の開き（外転）", "mean shoulder abduction"),
    ParamSpec("trunk_lean", "deg", -15.0, 35.0, 0.0,
              "上体の前傾（＋）／反り（−）", "trunk forward flexion (+) or extension (−)"),
    ParamSpec("head_pitch", "deg", -20.0, 40.0, 0.0, "うつむき（＋）／見上げ（−）", "head down (+) or up (−)"),
    ParamSpec("shoulder_raise", "deg", -10.0, 25.0, 0.0,
              "肩をすくめる（＋）／肩を落とす（−）", "shoulder elevation and protraction (hunch +, drop −)"),
    ParamSpec("shoulder_forward", "deg", -10.0, 20.0, 0.0,
              "肩が前に丸まる（＋）／胸を開く（−）", "shoulders rounded forward (+) or drawn back, chest open (−)"),
    ParamSpec("knee_crouch", "deg", 0.0, 30.0, 0.0, "膝を曲げた低い姿勢", "extra knee flexion (crouched gait)"),
    ParamSpec("foot_lift", "×", 0.4, 2.0, 1.0, "足の上げ方（小さいと引きずる）", "swing foot lift (low = shuffling)"),
    ParamSpec("vertical_bounce", "×", 0.0, 2.5, 1.0, "上下の弾み", "vertical bob of the body"),
    ParamSpec("lateral_sway", "×", 0.0, 3.0, 1.0, "左右の揺れ", "side-to-side sway"),
    ParamSpec("pelvis_rotation", "×", 0.0, 2.5, 1.0, "骨盤の回旋", "pelvis rotation amplitude"),
    ParamSpec("energy", "0–1", 0.0, 1.0, 0.5,
              "動きの鋭さ（0=ゆったり、1=きびきび・急激）", "sharpness of motion (0 sustained, 1 sudden/jerky)"),
    ParamSpec("heaviness", "0–1", 0.0, 1.0, 0.3, "足取りの重さ（踏みしめ）", "heavy footfalls (stomping)"),
    ParamSpec("regularity", "0–1", 0.0, 1.0, 0.8,
              "歩みの規則正しさ（低いとばらつき・ためらい）", "regularity (low = variable, hesitant)"),
    ParamSpec("glance", "deg", 0.0, 40.0, 0.0, "きょろきょろ見回す大きさ", "amplitude of looking around"),
    ParamSpec("hesitation", "0–1", 0.0, 1.0, 0.0,
              "ためらって立ち止まる（0=なし、1=たびたび）", "hesitant pauses (0 none, 1 often)"),
    ParamSpec("path_wander", "cm", 0.0, 12.0, 1.5, "歩く道筋の左右のゆらぎ", "sideways wander of the walking path"),
)

PARAM_NAMES: tuple[str, ...] = tuple(spec.name for spec in PARAM_SPECS)
SPEC_BY_NAME: dict[str, ParamSpec] = {spec.name: spec for spec in PARAM_SPECS}
DEFAULTS: dict[str, float] = {spec.name: spec.default for spec in PARAM_SPECS}


def make_params(overrides: Mapping[str, float] | None = None) -> dict[str, float]:
    """The defaults updated with ``overrides``, every value checked against its range.

    Raises
    ------
    UsageError
        For an unknown name or a value outside its range.
    """
    params = dict(DEFAULTS)
    for name, value in (overrides or {}).items():
        spec = SPEC_BY_NAME.get(name)
        if spec is None:
            raise UsageError(
                f"パラメータ {name} はありません。使えるもの: {', '.join(PARAM_NAMES)}",
                f"unknown parameter {name}; known: {', '.join(PARAM_NAMES)}",
            )
        params[name] = spec.check(value)
    return params


def parse_assignments(items: Iterable[str]) -> dict[str, float]:
    """Parse ``NAME=VALUE`` strings (from ``--set``) into checked overrides."""
    overrides: dict[str, float] = {}
    for item in items:
        name, sep, raw = item.partition("=")
        name = name.strip()
        if not sep or not name:
            raise UsageError(f"--set は 名前=値 の形で指定してください: {item!r}",
                             f"--set takes NAME=VALUE: {item!r}")
        try:
            value = float(raw)
        except ValueError:
            raise UsageError(f"{name} の値 {raw!r} は数値ではありません", f"value {raw!r} of {name} is not a number") from None
        overrides[name] = value
    make_params(overrides)
    return overrides


def as_vector(params: Mapping[str, float]) -> np.ndarray:
    """Parameters in :data:`PARAM_NAMES` order, shape ``(len(PARAM_NAMES),)``."""
    return np.array([float(params[name]) for name in PARAM_NAMES])


def random_params(rng: np.random.Generator) -> dict[str, float]:
    """A uniformly random point of the parameter box (for sweeps and property tests)."""
    return {spec.name: float(rng.uniform(spec.low, spec.high)) for spec in PARAM_SPECS}
