"""Spring forms a builder can make, each with its own torque-angle law and stresses (docs/model.md
§13), and the sizing rule: the lightest part of preferred wire or rod diameter, within the envelope,
that meets the static allowable and the fatigue safety factor over the orbit's deflection history.

Forms (theta the spring's deflection; d the wire or rod diameter):
- cantilever_rod, the paper's rotation spring: a rod of free length L clamped in the wing base,
  parallel to the leading edge at offset e, its tip sliding in a hole of the wing root. The tip moves
  by delta = e (cos theta - 1, sin theta), so with k = 3 E I / L^3 (I = pi d^4 / 64) its energy is
  k e^2 (1 - cos theta) and its torque T = k e^2 sin theta: it softens (K1 = k e^2, K2 = -k e^2/6).
  A fibre at angle phi of the clamp has sigma = 3 E d (delta . n_phi) / (2 L^2).
- torsion_bar: T = G J theta / L (J = pi d^4 / 32), shear tau = 16 T / (pi d^3); linear.
- helical_torsion_pair: two helical torsion springs, each wound up by one sign of theta (a torsion
  spring is loaded to close its coils), so T = k theta with k = d^4 E / (67.86 D N_a) per spring
  (Shigley eq. 10-51, friction included) and each spring's bending stress
  sigma = K_i 32 T / (pi d^3), K_i = (4 C^2 - C - 1) / (4 C (C - 1)), C = D/d (eq. 10-43),
  from zero to its peak every cycle.
- elastic_band: the paper's flap spring; rubber's law, creep and fatigue are not in the catalog, so
  it is not sized (the acceptance table is the target to measure against).
A form's law is fitted to the tuned law K1 theta + K2 theta^3 over the orbit's deflection range (least
squares); its largest departure there is reported, and above LAW_TOLERANCE the form cannot give the
stiffness.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from thorax_ocp.parts.fatigue import goodman_factor, miner_damage, rainflow, strengths
from thorax_ocp.parts.materials import PREFERRED_DIAMETERS, Material, material

LAW_TOLERANCE = 0.15            # largest departure of a form's law from the tuned one, of the peak torque
SMALL_DEFLECTION = 0.2          # a cantilever rod's tip deflection over its length (linear beam theory)
HELICAL_INDEX = (4.0, 12.0)     # spring index C = D/d a coiler can wind
FIBRES = 24                     # fibre directions of a rod's clamp checked
RANGE_POINTS = 201
FORMS = {"rotation_spring": ("cantilever_rod", "torsion_bar"),
         "flap_spring": ("helical_torsion_pair", "torsion_bar", "elastic_band")}


@dataclass(frozen=True)
class Envelope:
    """Where a part must fit (m): its largest length (a rod's or bar's free length, a coil body's),
    its smallest length, a coil's largest outside diameter, and a rod's offset e from the pitch axis."""

    max_length: float
    min_length: float = 0.0
    max_outside_diameter: float = math.inf
    offset: float = 0.0


@dataclass(frozen=True)
class Part:
    """A sized part, or why it is not one (`sized` False); stresses in Pa."""

    name: str
    form: str
    material: str | None
    sized: bool
    passes: bool
    message: str
    dimensions: dict = field(default_factory=dict)
    peak_stress: float = math.nan
    allowable: float = math.nan
    fatigue_safety_factor: float = math.nan
    miner_damage: float | None = None
    mass: float = math.nan
    law: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)

    def torque(self, theta):
        """The part's own torque at deflections theta (N m)."""
        return self.law["amplitude"] * (np.sin(theta) if self.form == "cantilever_rod" else np.asarray(theta))


def fitted_law(form: str, K1: float, K2: float, theta_range: tuple[float, float]) -> dict:
    """The form's law fitted to K1 theta + K2 theta^3 over the range: its amplitude (k e^2 of the rod,
    the stiffness of a linear form), its equivalent K1, K2 (least squares) and its largest departure."""
    theta = np.linspace(theta_range[0], theta_range[1], RANGE_POINTS)
    target = K1 * theta + K2 * theta ** 3
    shape = np.sin(theta) if form == "cantilever_rod" else theta
    amplitude = float(np.dot(shape, target) / np.dot(shape, shape))
    equivalent = np.linalg.lstsq(np.column_stack([theta, theta ** 3]), amplitude * shape, rcond=None)[0]
    peak = float(np.max(np.abs(target)))
    departure = float(np.max(np.abs(amplitude * shape - target)) / peak) if peak > 0 else math.inf
    return {"amplitude": amplitude, "K1_N_m_per_rad": float(equivalent[0]), "K2_N_m_per_rad3": float(equivalent[1]),
            "max_departure": departure}


def curvature_factor(C):
    """K_i of a helical torsion spring of index C = D/d (Shigley eq. 10-43)."""
    return (4 * C * C - C - 1) / (4 * C * (C - 1))


def _stress_histories(form: str, mat: Material, d: float, dims: dict, theta: np.ndarray) -> list[np.ndarray]:
    """The stress histories (Pa) of the part's critical fibres over the deflection history theta."""
    if form == "cantilever_rod":
        e, L = dims["offset_m"], dims["length_m"]
        delta = e * np.vstack([np.cos(theta) - 1, np.sin(theta)])
        phi = np.linspace(0, np.pi, FIBRES, endpoint=False)
        return list(1.5 * mat.E * d / L ** 2 * (np.cos(phi)[:, None] * delta[0] + np.sin(phi)[:, None] * delta[1]))
    if form == "torsion_bar":
        return [mat.G * d * theta / (2 * dims["length_m"])]
    k, K_i = dims["stiffness"], curvature_factor(dims["mean_diameter_m"] / d)
    return [K_i * 32 * k * np.maximum(s * theta, 0) / (math.pi * d ** 3) for s in (1, -1)]


def _geometry(form: str, mat: Material, d: float, stiffness: float, envelope: Envelope,
              theta_max: float) -> dict | None:
    """The part's dimensions at diameter d for the law's amplitude `stiffness`; None outside the envelope."""
    if form == "cantilever_rod":
        e = envelope.offset
        L = (3 * mat.E * math.pi * d ** 4 / 64 * e * e / stiffness) ** (1 / 3)
        tip = 2 * e * math.sin(min(theta_max, math.pi) / 2)
        if not (max(envelope.min_length, tip / SMALL_DEFLECTION) <= L <= envelope.max_length):
            return None
        return {"diameter_m": d, "length_m": L, "offset_m": e, "mass": mat.density * math.pi * d * d / 4 * L}
    if form == "torsion_bar":
        L = mat.G * math.pi * d ** 4 / 32 / stiffness
        if not envelope.min_length <= L <= envelope.max_length:
            return None
        return {"diameter_m": d, "length_m": L, "mass": mat.density * math.pi * d * d / 4 * L}
    D = min(envelope.max_outside_diameter - d, HELICAL_INDEX[1] * d)
    if D < HELICAL_INDEX[0] * d:
        return None
    turns = d ** 4 * mat.E / (67.86 * D * stiffness)
    body = (turns + 1) * d
    if turns < 2 or body > envelope.max_length:
        return None
    mass = 2 * mat.density * math.pi * d * d / 4 * math.pi * D * turns
    return {"diameter_m": d, "mean_diameter_m": D, "active_turns": turns, "body_length_m": body,
            "stiffness": stiffness, "mass": mass}


def loading(form: str) -> str:
    """The stress a form carries: shear (a torsion bar) or bending (a rod, a coil's wire)."""
    return "shear" if form == "torsion_bar" else "bending"


def _check(form: str, mat: Material, d: float, dims: dict, theta: np.ndarray, periods: float):
    """(peak stress, static allowable, fatigue safety factor, Miner's damage) over the history."""
    shear = loading(form) == "shear"
    S_ut = mat.ultimate_strength(d)
    allowable = (mat.shear_static if shear else mat.bending_static) * S_ut
    histories = _stress_histories(form, mat, d, dims, theta)
    peak = max(float(np.max(np.abs(h))) for h in histories)
    limits = strengths(mat, d, loading(form))
    if limits is None:                  # a composite: peak stress against its reversed 1e7 allowable
        return peak, allowable, mat.fatigue_allowable * S_ut / peak if peak > 0 else math.inf, None
    factor, damage = math.inf, 0.0
    for h in histories:
        cycles = rainflow(h)
        factor = min([factor] + [goodman_factor(0.5 * r, m, *limits, shear) for r, m, _ in cycles])
        damage = max(damage, miner_damage(cycles, *limits, periods, shear))
    return peak, allowable, factor, damage


@dataclass(frozen=True)
class Candidate:
    """A part of one material and preferred diameter that fits the envelope, with its checks (Pa)."""

    material: Material
    diameter: float
    dimensions: dict
    peak_stress: float
    allowable: float
    fatigue_safety_factor: float
    miner_damage: float | None

    def passes(self, safety_factor: float) -> bool:
        return (self.peak_stress <= self.allowable and self.fatigue_safety_factor >= safety_factor
                and (self.miner_damage is None or self.miner_damage <= 1))


def _unsized(name: str, form: str, K1: float, K2: float, law: dict) -> Part | None:
    """Why the form gives no part for the tuned law (a Part not sized), or None if it can."""
    if form == "elastic_band":
        return Part(name, form, None, False, False, "an elastic band is not sized: rubber's law, creep and fatigue "
                    "are not in the catalog; measure the band against the acceptance table", law=law)
    if law["amplitude"] <= 0:
        return Part(name, form, None, False, False, f"the tuned law ({K1:.3g} theta + {K2:.3g} theta^3) has no "
                    "stiffness to give: no spring is needed", law=law)
    if law["max_departure"] > LAW_TOLERANCE:
        return Part(name, form, None, False, False, f"a {form} cannot give the tuned law: its law departs by "
                    f"{100 * law['max_departure']:.0f} % of the peak torque over the orbit's deflections (more than "
                    f"{100 * LAW_TOLERANCE:.0f} %); choose another form or bound K2 in the co-design", law=law)
    return None


def candidates(form: str, law: dict, theta: np.ndarray, theta_range: tuple[float, float], envelope: Envelope,
               materials, periods: float) -> list[Candidate]:
    """Every part of `form` over the catalog's `materials` and preferred diameters that fits the envelope
    for the fitted `law`, checked over the deflection history theta (one period) repeated `periods` times."""
    theta_max = max(abs(theta_range[0]), abs(theta_range[1]))
    out = []
    for mat in (material(m) for m in materials):
        if form not in mat.forms:
            continue
        for d in PREFERRED_DIAMETERS:
            if not mat.diameter_range[0] <= d <= mat.diameter_range[1]:
                continue
            dims = _geometry(form, mat, d, law["amplitude"], envelope, theta_max)
            if dims is not None:
                out.append(Candidate(mat, d, dims, *_check(form, mat, d, dims, theta, periods)))
    return out


def ranked_parts(form: str, K1: float, K2: float, theta: np.ndarray, theta_range: tuple[float, float],
                 envelope: Envelope, materials, periods: float) -> list[Candidate]:
    """The parts that fit, the largest fatigue factor first (none where the form gives no part): those a
    co-design holds to its fatigue factor (`parts.limits`)."""
    law = fitted_law(form, K1, K2, theta_range)
    if _unsized("", form, K1, K2, law) is not None:
        return []
    found = candidates(form, law, theta, theta_range, envelope, materials, periods)
    return sorted(found, key=lambda c: -c.fatigue_safety_factor)


def size(name: str, form: str, K1: float, K2: float, theta: np.ndarray, theta_range: tuple[float, float],
         envelope: Envelope, materials, safety_factor: float, periods: float) -> Part:
    """The lightest part of `form` over the catalog's `materials` and preferred diameters that fits the
    envelope, stays within its static allowable and has a fatigue factor >= `safety_factor` over the
    deflection history theta (one period) repeated `periods` times, with Miner's damage <= 1. Without
    one: the part with the largest fatigue factor that fits (passes False), or why none fits."""
    law = fitted_law(form, K1, K2, theta_range)
    unsized = _unsized(name, form, K1, K2, law)
    if unsized is not None:
        return unsized
    found = candidates(form, law, theta, theta_range, envelope, materials, periods)
    if not found:
        return Part(name, form, None, False, False, f"no {form} of the catalog's materials and preferred diameters "
                    "fits the envelope: enlarge it (parts.<part>.max_length_m or max_outside_diameter_m)", law=law)
    passing = [c for c in found if c.passes(safety_factor)]
    passes = bool(passing)
    best = (min(passing, key=lambda c: c.dimensions["mass"]) if passes
            else max(found, key=lambda c: c.fatigue_safety_factor))
    mat, d, dims = best.material, best.diameter, best.dimensions
    factor = best.fatigue_safety_factor
    message = (f"{mat.label}, d = {1e3 * d:.3g} mm: fatigue factor {factor:.2f} (required {safety_factor:g})"
               if passes else f"no {form} fits the envelope with a fatigue factor of {safety_factor:g}: the best, "
               f"{mat.label} d = {1e3 * d:.3g} mm, has {factor:.2f}"
               f"{'' if best.peak_stress <= best.allowable else ' and exceeds its static allowable'}"
               "; enlarge the envelope or lower the orbit's deflection")
    dimensions = {k: v for k, v in dims.items() if k not in ("mass", "stiffness")}
    return Part(name, form, mat.name, True, passes, message, dimensions, best.peak_stress, best.allowable, factor,
                best.miner_damage, dims["mass"], law)


__all__ = ["Candidate", "Envelope", "FORMS", "LAW_TOLERANCE", "Part", "candidates", "curvature_factor", "fitted_law",
           "loading", "ranked_parts", "size"]
