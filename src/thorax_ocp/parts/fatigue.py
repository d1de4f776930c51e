"""Fatigue of a spring part over its stress history (docs/model.md §13): rainflow counting, the
Goodman line and Miner's sum.

Cycles are counted by rainflow (ASTM E1049, the three-point rule) on one period of the history,
started at its largest absolute extreme, so every cycle closes. A cycle of alternating stress S_a
about a mean S_m has the Goodman factor n = 1 / (S_a/S_e + S_m/S_u) (in bending a compressive mean
counts as none; in torsion the mean shear counts by its magnitude), with S_e the fully reversed
strength at 10^7 cycles and S_u the ultimate, both in the stress of the part (normal stress in
bending, shear in torsion). For spring wire both come from Zimmerli's data: S_e = S_sa /
(1 - S_sm/S_su) in shear, S_su = 0.67 S_ut, and in bending the shear values over 0.577 (Shigley 10th
ed., §10-9 and §10-12). Miner's sum over N_cycles periods uses the S-N line through (10^3, 0.9 S_u)
and (10^7, S_e) with the Goodman-equivalent amplitude S_a / (1 - S_m/S_u); below S_e a cycle does no
damage (Shigley §6-7, §6-12).
"""
from __future__ import annotations

import math

import numpy as np

from thorax_ocp.parts.materials import ZIMMERLI_UNPEENED, Material

SHEAR_ULTIMATE = 0.67            # S_su / S_ut of spring wire (Shigley eq. 10-30)
DISTORTION_ENERGY = 0.577        # shear strength / normal strength


def strengths(mat: Material, d: float, loading: str) -> tuple[float, float] | None:
    """(S_e, S_u) of `mat` at diameter d (m) under `loading` bending | shear, in that stress (Pa);
    None for a composite (it has an allowable, not a Goodman line)."""
    S_ut = mat.ultimate_strength(d)
    if mat.fatigue == "zimmerli":
        S_sa, S_sm = ZIMMERLI_UNPEENED
        if loading == "shear":
            S_su = SHEAR_ULTIMATE * S_ut
            return S_sa / (1 - S_sm / S_su), S_su
        S_a, S_m = S_sa / DISTORTION_ENERGY, S_sm / DISTORTION_ENERGY
        return S_a / (1 - S_m / S_ut), S_ut
    if mat.fatigue == "endurance":
        if loading == "shear":
            return DISTORTION_ENERGY * mat.endurance, DISTORTION_ENERGY * S_ut
        return mat.endurance, S_ut
    return None


def effective_mean(mean: float, two_sided: bool) -> float:
    """The mean stress the Goodman line sees: a compressive mean as zero in bending; in torsion
    (`two_sided`) the mean shear's magnitude, its sign being only a direction of twist."""
    return abs(mean) if two_sided else max(mean, 0.0)


def goodman_factor(amplitude: float, mean: float, S_e: float, S_u: float, two_sided: bool = False) -> float:
    """n = 1 / (S_a/S_e + S_m/S_u), S_m the `effective_mean`."""
    load = amplitude / S_e + effective_mean(mean, two_sided) / S_u
    return math.inf if load <= 0 else 1.0 / load


def reversals(history: np.ndarray) -> np.ndarray:
    """The turning points of one period of a periodic history, starting (and ending) at its largest
    absolute value."""
    y = np.asarray(history, dtype=float)
    y = np.roll(y, -int(np.argmax(np.abs(y))))
    y = np.append(y, y[0])
    dy = np.diff(y)
    keep = [0] + [i for i in range(1, y.size - 1) if dy[i - 1] * dy[i] < 0 or (dy[i - 1] != 0 and dy[i] == 0)]
    points = y[keep + [y.size - 1]]
    # merge runs of equal slope left by flat stretches
    out = [points[0]]
    for v in points[1:]:
        if len(out) >= 2 and (out[-1] - out[-2]) * (v - out[-1]) >= 0:
            out[-1] = v
        elif v != out[-1]:
            out.append(v)
    return np.array(out)


def rainflow(history: np.ndarray) -> list[tuple[float, float, float]]:
    """Rainflow cycles of one period of a periodic history: (range, mean, count), count 1 for a full
    cycle and 0.5 for a half (ASTM E1049 §5.4.4, three-point rule)."""
    stack: list[float] = []
    cycles = []
    for point in reversals(history):
        stack.append(float(point))
        while len(stack) >= 3:
            X, Y = abs(stack[-1] - stack[-2]), abs(stack[-2] - stack[-3])
            if X < Y:
                break
            if len(stack) == 3:             # Y holds the start: a half cycle, the start dropped
                cycles.append((Y, 0.5 * (stack[0] + stack[1]), 0.5))
                stack.pop(0)
            else:
                cycles.append((Y, 0.5 * (stack[-2] + stack[-3]), 1.0))
                del stack[-3:-1]
    for a, b in zip(stack[:-1], stack[1:]):
        cycles.append((abs(b - a), 0.5 * (a + b), 0.5))
    return cycles


def miner_damage(cycles, S_e: float, S_u: float, periods: float, two_sided: bool = False) -> float:
    """Miner's sum over `periods` periods of the rainflow `cycles` (range, mean, count) of one period,
    the means as `effective_mean`."""
    b = math.log10(S_e / (0.9 * S_u)) / 4.0          # S-N slope through (1e3, 0.9 S_u) and (1e7, S_e)
    damage = 0.0
    for rng, mean, count in cycles:
        amplitude = 0.5 * rng
        mean = effective_mean(mean, two_sided)
        if mean >= S_u:
            return math.inf
        equivalent = amplitude / (1 - mean / S_u)
        if equivalent < S_e:
            continue
        life = 1e3 * (equivalent / (0.9 * S_u)) ** (1 / b)
        damage += count / life
    return damage * periods


__all__ = ["effective_mean", "goodman_factor", "miner_damage", "rainflow", "reversals", "strengths"]
