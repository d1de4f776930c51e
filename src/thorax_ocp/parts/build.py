"""The parts of a tuned mechanism (docs/model.md §13, `mechanism.parts` of a spec): the rotation and
flap springs sized in the catalog's materials over the orbit's deflection history, the lock's contacts,
the pterostigma as a brass tube, each spring's dimensional tolerances and acceptance table.

Fatigue counts the first operating point's cycle `cycles` times (10^7 by default). Tolerances: a
spring's stiffness goes as d^4 (every form), 1/L^3 (a cantilever rod), 1/L (a torsion bar), 1/N_a
(a coil) and e^2 (the rod's offset), so a band of b % in K allows b/4 % in d, b/3 % in L ...: each
dimension's share if it alone took the band.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from thorax_ocp.parts.limits import SpringLimit
from thorax_ocp.parts.materials import SPRING_MATERIALS, material
from thorax_ocp.parts.springs import Envelope, Part, size

ACCEPTANCE_ROWS = 7
#: the exponent of each dimension in a form's stiffness
STIFFNESS_EXPONENTS = {"cantilever_rod": {"diameter_m": 4, "length_m": -3, "offset_m": 2},
                       "torsion_bar": {"diameter_m": 4, "length_m": -1},
                       "helical_torsion_pair": {"diameter_m": 4, "mean_diameter_m": -1, "active_turns": -1}}


@dataclass(frozen=True)
class SpringOptions:
    form: str
    envelope: Envelope


@dataclass(frozen=True)
class PartsOptions:
    """What the builder asks for: the spring forms and envelopes, the materials, the fatigue factor and
    cycles, the stiffness band of the acceptance tables, the pterostigma tube's diameters."""

    rotation_spring: SpringOptions
    flap_spring: SpringOptions
    materials: tuple[str, ...] = SPRING_MATERIALS
    fatigue_safety_factor: float = 1.0
    cycles: float = 1e7
    stiffness_tolerance_pct: float = 5.0
    tube_material: str = "brass"
    tube_diameters: tuple[float, float] | None = None      # (outside, inside), m


def held_springs(options: PartsOptions, rotation: bool) -> tuple[SpringLimit, ...]:
    """The springs a co-design holds to the fatigue factor (`parts.limits`): those of a form that is
    sized (not an elastic band); the rotation spring with `rotation` (the full model)."""
    chosen = [("flap_spring", options.flap_spring)] + ([("rotation_spring", options.rotation_spring)] if rotation else [])
    return tuple(SpringLimit(name, spring.form, spring.envelope, options.fatigue_safety_factor, options.materials,
                             options.cycles) for name, spring in chosen if spring.form != "elastic_band")


def _deflection_range(histories) -> tuple[float, float]:
    values = np.concatenate(histories)
    return float(values.min()), float(values.max())


def acceptance(part: Part, theta_range: tuple[float, float], K1: float, K2: float, band_pct: float) -> list[dict]:
    """The torque at ACCEPTANCE_ROWS deflections across the range, from the part's own law (the tuned
    law where the part is not sized), with the band the stiffness tolerance allows."""
    theta = np.linspace(theta_range[0], theta_range[1], ACCEPTANCE_ROWS)
    torque = part.torque(theta) if part.sized else K1 * theta + K2 * theta ** 3
    band = band_pct / 100 * np.abs(torque)
    return [{"deflection_deg": float(np.degrees(t)), "torque_N_m": float(T), "low_N_m": float(T - b),
             "high_N_m": float(T + b)} for t, T, b in zip(theta, torque, band)]


def part_block(part: Part, theta_range, K1: float, K2: float, options: PartsOptions) -> dict:
    """A part's `mechanism.parts` entry (docs/problem-files.md)."""
    law = part.law
    block = {"form": part.form, "material": part.material, "sized": part.sized, "passes": part.passes,
             "message": part.message,
             "dimensions": {k: float(v) for k, v in part.dimensions.items()},
             "law": {"K1_N_m_per_rad": float(law.get("K1_N_m_per_rad", math.nan)),
                     "K2_N_m_per_rad3": float(law.get("K2_N_m_per_rad3", math.nan)),
                     "tuned_K1_N_m_per_rad": K1, "tuned_K2_N_m_per_rad3": K2,
                     "max_departure_pct": 100 * float(law.get("max_departure", math.nan))},
             "deflection_range_deg": [float(np.degrees(theta_range[0])), float(np.degrees(theta_range[1]))]}
    if part.sized:
        exponents = STIFFNESS_EXPONENTS[part.form]
        block.update({
            "peak_stress_MPa": part.peak_stress / 1e6, "allowable_MPa": part.allowable / 1e6,
            "fatigue_safety_factor": part.fatigue_safety_factor, "required_fatigue_safety_factor":
                options.fatigue_safety_factor, "cycles": options.cycles,
            "miner_damage": part.miner_damage, "mass_g": 1e3 * part.mass,
            "tolerances_pct": {k: options.stiffness_tolerance_pct / abs(exponents[k]) for k in part.dimensions
                               if k in exponents}})
    block["acceptance"] = acceptance(part, theta_range, K1, K2, options.stiffness_tolerance_pct)
    return block


def lock_block(theta_r: np.ndarray, theta_star: float, K_r3: float, lock_form: str, cycles: float) -> dict:
    """The lock's peak contact torque (N m) and its contacts (entries into |theta_r| >= theta_r*) over a
    cycle and over `cycles` cycles, from samples uniform over one period."""
    inside = np.abs(theta_r) >= theta_star
    torque = (K_r3 * np.maximum(np.abs(theta_r) - theta_star, 0) if lock_form == "stop"
              else np.where(inside, K_r3 * np.abs(theta_r), 0.0))
    contacts = int(np.count_nonzero(inside & ~np.roll(inside, 1)))
    return {"form": f"{lock_form} lock", "material": None, "sized": True, "passes": True,
            "message": f"{contacts} contacts a cycle, the peak contact torque to carry",
            "lock_angle_deg": float(np.degrees(theta_star)),
            "peak_contact_torque_N_m": float(torque.max()), "contacts_per_cycle": contacts,
            "contacts": contacts * cycles, "cycles": cycles}


def tube_block(mass: float, outside: float, inside: float, name: str) -> tuple[dict, dict]:
    """The pterostigma as a tube of the given mass and diameters: its length and its own inertia (the
    point mass has none), and the inertias it adds to the wing's (kg m^2: about the leading edge, Jy;
    about the axes across it, Jx and Jz)."""
    mat = material(name)
    area = math.pi / 4 * (outside ** 2 - inside ** 2)
    length = mass / (mat.density * area)
    own_axis = mass * (outside ** 2 + inside ** 2) / 8
    across = mass * ((outside ** 2 + inside ** 2) / 16 + length ** 2 / 12)
    added = {"Jx": across, "Jy": own_axis, "Jz": across}
    return {"form": "tube", "material": mat.name, "sized": True, "passes": True,
            "message": f"{mat.label} tube, {1e3 * length:.3g} mm long", "mass_g": 1e3 * mass,
            "dimensions": {"outside_diameter_m": outside, "inside_diameter_m": inside, "length_m": length},
            "inertia_added_kg_m2": added}, added


def parts(q: dict, dense: list[dict], theta_star: float | None, lock_form: str, options: PartsOptions) -> dict:
    """Every part of the mechanism of parameters q (SI, `model.thorax.PARAMETERS`) over the orbits
    sampled in `dense` (the first operating point's cycle for fatigue); theta_star None: the decoupled
    model, which has no rotation spring or lock."""
    n = options.fatigue_safety_factor
    flap = [s["theta_e"] - s["theta_f"] for s in dense]
    flap_range = _deflection_range(flap)
    out = {}
    spring = options.flap_spring
    part = size("flap_spring", spring.form, q["K_f1"], q["K_f2"], flap[0], flap_range, spring.envelope,
                options.materials, n, options.cycles)
    out["flap_spring"] = part_block(part, flap_range, q["K_f1"], q["K_f2"], options)
    if theta_star is not None:
        rotation = [s["theta_r"] for s in dense]
        rotation_range = _deflection_range(rotation)
        spring = options.rotation_spring
        part = size("rotation_spring", spring.form, q["K_r1"], q["K_r2"], rotation[0], rotation_range,
                    spring.envelope, options.materials, n, options.cycles)
        out["rotation_spring"] = part_block(part, rotation_range, q["K_r1"], q["K_r2"], options)
        out["lock"] = lock_block(rotation[0], theta_star, q["K_r3"], lock_form, options.cycles)
    if options.tube_diameters is not None and q["m_pt"] > 0:
        out["pterostigma"] = tube_block(q["m_pt"], *options.tube_diameters, options.tube_material)[0]
    return out


__all__ = ["PartsOptions", "SpringOptions", "acceptance", "held_springs", "lock_block", "parts", "tube_block"]
