"""A spring's fatigue factor, static allowable and envelope as constraints of the co-design NLP
(docs/model.md §13, "In the co-design").

The part held is one candidate of `springs.candidates` (its material and preferred diameter d fixed);
its free dimension follows the tuned law: a bar's or rod's length L, a coil's active turns N_a. Its
stresses then depend on the orbit only through the spring's deflection range [lo, hi] over the
collocation points of every operating point: in the full space an epigraph (lo and hi unknowns
bounding every sample; at the optimum they are the extremes), in the reduced spaces `smooth_max` of
the samples (a row per sample near the extreme would be active at once, which their limited-memory
Hessian does not take).

- The law's amplitude A (k e^2 of the rod, the stiffness of a linear form) is `springs.fitted_law`'s
  least-squares fit over RANGE_POINTS deflections of [lo, hi].
- torsion_bar: L = G pi d^4 / (32 A) and tau = 16 A theta / (pi d^3); the worst rainflow cycle of
  a history that sweeps [lo, hi] runs between its extremes (c lo, c hi).
- helical_torsion_pair: N_a = d^4 E / (67.86 D A), each spring sigma = K_i 32 A max(+-theta, 0) /
  (pi d^3), from 0 to c hi (one spring) and c (-lo) (the other); lo < 0 < hi (else conservative).
- cantilever_rod: L = (3 E pi d^4 e^2 / (64 A))^(1/3); fibre phi of the clamp carries
  sigma = 1.5 E d e / L^2 (cos(theta - phi) - cos phi), whose largest value over [lo, hi] is at
  clip(phi, lo, hi), and whose smallest is at the end of the range farther from phi (at most pi
  away: cos(min(|theta - phi|, pi))). Both are C^1 in (lo, hi): cos is flat where they switch.
A cycle (max, min) has S_a = (max - min)/2, S_m = (max + min)/2; its Goodman load S_a/S_e + S_m/S_u
(`fatigue.effective_mean`: max(S_m, 0) in bending, |S_m| in torsion) is the larger of
S_a/S_e + S_m/S_u and S_a/S_e - w S_m/S_u (w = 0 in bending, 1 in torsion), and it grows with max and
falls with min, so the extremes give the part's factor 1/load, and every cycle of the history meets
it. With a factor of 1 or more every cycle's Goodman-equivalent amplitude is below S_e: Miner's sum
is 0. A composite has an allowable, not a Goodman line: S_e = S_u = its fatigue allowable and w = 1
make 1/load its allowable over its peak stress.

The fatigue rows hold the Goodman load at or below 1/n (n the fatigue factor), the static rows the
peak stress over the allowable at or below 1, the envelope rows each dimension over its limit at or
below 1, and the law rows the form's law within LAW_TOLERANCE of the tuned one at every deflection
of the fit (of the smaller tuned torque at the ends of the range). They carry MARGIN: each holds its
bound with 0.1 % to spare, for the check of the optimum (`springs.size`), which samples the verified
orbit on another grid than the NLP's nodes.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from thorax_ocp.model.layout import Layout
from thorax_ocp.parts.fatigue import strengths
from thorax_ocp.parts.springs import (
    FIBRES,
    LAW_TOLERANCE,
    RANGE_POINTS,
    SMALL_DEFLECTION,
    Candidate,
    Envelope,
    curvature_factor,
    loading,
)

MARGIN = 1e-3
MIN_AMPLITUDE = 1e-12       # N m/rad: the law's amplitude is kept above this (a spring cut to nothing)
SHARPNESS = 1e4             # 1/rad: `smooth_max` exceeds the largest sample by at most ln(samples)/SHARPNESS
#: the candidate's numbers the rows take as NLP parameters (SI)
CONSTANTS = Layout.of(held=1, diameter=1, E=1, G=1, endurance=1, ultimate=1, allowable=1, two_sided=1,
                      mean_diameter=1)
#: the constants of a spring not held: its rows are off
OFF = CONSTANTS.pack({"held": 0.0, "mean_diameter": 10.0}, fill=1.0)


@dataclass(frozen=True)
class SpringLimit:
    """A spring a co-design holds to its fatigue factor: the part `name` (flap_spring | rotation_spring),
    its form and envelope, the factor, and the materials and cycles its candidate is chosen with."""

    name: str
    form: str
    envelope: Envelope
    safety_factor: float
    materials: tuple[str, ...]
    cycles: float = 1e7


def constants(form: str, candidate: Candidate) -> np.ndarray:
    """The CONSTANTS of a candidate part of `form`."""
    mat, d = candidate.material, candidate.diameter
    shear = loading(form) == "shear"
    S_ut = mat.ultimate_strength(d)
    limits = strengths(mat, d, loading(form))
    if limits is None:          # a composite: its allowable over the peak stress
        endurance = ultimate = mat.fatigue_allowable * S_ut
        two_sided = 1.0
    else:
        (endurance, ultimate), two_sided = limits, float(shear)
    return CONSTANTS.pack({"held": 1.0, "diameter": d, "E": mat.E, "G": mat.G, "endurance": endurance,
                           "ultimate": ultimate,
                           "allowable": (mat.shear_static if shear else mat.bending_static) * S_ut,
                           "two_sided": two_sided,
                           "mean_diameter": candidate.dimensions.get("mean_diameter_m", 0.0)})


def smooth_max(x):
    """The log-sum-exp of the samples x (CasADi): smooth, at least their largest, and above it by at most
    ln(x.numel()) / SHARPNESS (1e-3 rad for 20000 samples)."""
    top = ca.mmax(x)
    return top + ca.log(ca.sum1(ca.exp(SHARPNESS * (x - top)))) / SHARPNESS


def _fit_grid(form: str, lo, hi):
    """`springs.fitted_law`'s deflections over [lo, hi] and the form's law shape at each (CasADi)."""
    for i in range(RANGE_POINTS):
        theta = lo + (hi - lo) * (i / (RANGE_POINTS - 1))
        yield theta, ca.sin(theta) if form == "cantilever_rod" else theta


def law_amplitude(form: str, K1, K2, lo, hi):
    """`springs.fitted_law`'s amplitude over [lo, hi] (CasADi)."""
    num = den = 0
    for theta, shape in _fit_grid(form, lo, hi):
        num += shape * (K1 * theta + K2 * theta ** 3)
        den += shape * shape
    return num / den


def _extremes(limit: SpringLimit, A, lo, hi, c: dict) -> tuple[list, list]:
    """The (max, min) stress pairs that bound every fibre's cycles, and the envelope rows
    (expression, upper bound 1): dimension over its limit."""
    form, env, d = limit.form, limit.envelope, c["diameter"]
    if form == "torsion_bar":
        s = 16 * A / (math.pi * d ** 3)
        length = c["G"] * math.pi * d ** 4 / (32 * A)
        return [(s * hi, s * lo)], [length / env.max_length] + ([env.min_length / length] if env.min_length else [])
    if form == "helical_torsion_pair":
        D = c["mean_diameter"]
        s = curvature_factor(D / d) * 32 * A / (math.pi * d ** 3)
        turns = d ** 4 * c["E"] / (67.86 * D * A)
        return [(s * hi, 0), (-s * lo, 0)], [2 / turns, (turns + 1) * d / env.max_length]
    e = env.offset
    length = (3 * c["E"] * math.pi * d ** 4 / 64 * e * e / A) ** (1 / 3)
    s = 1.5 * c["E"] * d * e / length ** 2
    pairs = []
    for phi in np.linspace(0, np.pi, FIBRES, endpoint=False):
        top = s * (ca.cos(ca.fmin(ca.fmax(phi, lo), hi) - phi) - math.cos(phi))
        pairs += [(top, s * (ca.cos(ca.fmin(ca.fabs(end - phi), math.pi)) - math.cos(phi))) for end in (lo, hi)]
    tips = [2 * e * ca.sin(ca.fabs(end) / 2) / (SMALL_DEFLECTION * length) for end in (lo, hi)]
    return pairs, [length / env.max_length, *tips] + ([env.min_length / length] if env.min_length else [])


def rows(limit: SpringLimit, K1, K2, lo, hi, c) -> list[tuple]:
    """The NLP rows (expression, lower, upper, name) holding the candidate of constants c (a CONSTANTS
    vector) to the fatigue factor, its static allowable and the envelope, over the deflection range."""
    c = CONSTANTS.unpack(c)
    A = ca.fmax(law_amplitude(limit.form, K1, K2, lo, hi), MIN_AMPLITUDE)
    pairs, envelope = _extremes(limit, A, lo, hi, c)
    out, on = [], (1 + MARGIN) * c["held"]
    for top, bottom in pairs:
        S_a, S_m = (top - bottom) / 2, (top + bottom) / 2
        out += [(on * load, -np.inf, 1 / limit.safety_factor, f"{limit.name} fatigue_safety_factor")
                for load in (S_a / c["endurance"] + S_m / c["ultimate"],
                             S_a / c["endurance"] - c["two_sided"] * S_m / c["ultimate"])]
        out += [(on * peak / c["allowable"], -np.inf, 1.0, f"{limit.name} static_stress")
                for peak in (top, -bottom) if not (isinstance(peak, (int, float)) and peak == 0)]
    out += [(on * e, -np.inf, 1.0, f"{limit.name} envelope") for e in envelope]
    return out + _law_rows(limit, K1, K2, lo, hi, A, c["held"])


def _law_rows(limit: SpringLimit, K1, K2, lo, hi, A, held) -> list[tuple]:
    """The form's law within LAW_TOLERANCE of the tuned one (`springs.fitted_law`'s departure), against
    the smaller of the tuned torques at the ends of the range (the departure's peak torque is the larger)."""
    ends = [K1 * e + K2 * e ** 3 for e in (lo, hi)]
    out = []
    for theta, shape in _fit_grid(limit.form, lo, hi):
        gap = A * shape - (K1 * theta + K2 * theta ** 3)
        out += [(held * (((1 + MARGIN) * gap) ** 2 / (end ** 2 + MIN_AMPLITUDE ** 2) - LAW_TOLERANCE ** 2), -np.inf,
                 0.0, f"{limit.name} law") for end in ends]
    return out


def factors(limit: SpringLimit, K1: float, K2: float, lo: float, hi: float, c: np.ndarray) -> dict:
    """The rows' values at a point, without MARGIN: the fatigue factor (1 over the largest Goodman
    load), the peak stress over the allowable and the largest dimension over its limit."""
    out: dict = {}
    for expr, _, _, name in rows(limit, K1, K2, lo, hi, c):
        kind = name.split()[-1]
        if kind == "law":
            continue
        out[kind] = max(out.get(kind, 0.0), float(ca.DM(expr)) / (1 + MARGIN))
    out["fatigue_safety_factor"] = 1 / out["fatigue_safety_factor"]
    return out


__all__ = ["CONSTANTS", "MARGIN", "OFF", "SpringLimit", "constants", "factors", "law_amplitude", "rows",
           "smooth_max"]
