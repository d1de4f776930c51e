"""What a co-design optimum tells: the sensitivity of the optimal cost to every active bound
and requirement (from the NLP multipliers), and the builder's data of the tuned mechanism.

Sensitivities are d f*/d b = -lambda (IPOPT's sign convention), in the units of
the bound (design bounds: the catalog's units of the variable). The mechanism
data are the stiffness laws of docs/model.md §2 (flap spring τ_e = K_f1 d + K_f2 d³,
rotation spring K_r1 θ_r + K_r2 θ_r³ and the lock K_r3), their deflection ranges,
peak torques and energies over the optimum's cycles, and the effective
inertias after the design scalings (§7).
"""
from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from thorax_ocp.model.metrics import GRAM_FORCE
from thorax_ocp.model.thorax import PARAM_LAYOUT, ThoraxModel
from thorax_ocp.orbit.ipopt import SolveStats
from thorax_ocp.orbit.results import Orbit
from thorax_ocp.parts.limits import MARGIN as FATIGUE_MARGIN
from thorax_ocp.problem.catalog import unit_of

if TYPE_CHECKING:
    from thorax_ocp.design.full_space import CodesignNLP

DEG = np.pi / 180
#: remainder rows' physical units: name -> (SI per unit, unit)
ROW_UNITS = {"min_lift": (GRAM_FORCE, "gf"), "max_aero_power": (1.0, "W"), "max_stroke_amplitude": (DEG, "deg"),
             "max_crank_torque": (1.0, "N m"), "max_drive_power": (1.0, "W"), "max_motor_current": (1.0, "A"),
             "static_stress": (1.0, "share of the allowable"), "envelope": (1.0, "share of the envelope's limit")}
#: path constraints bounding |x| <= b as -b <= x <= b at every collocation point: reported as one, |x| <= b
SYMMETRIC_ROWS = ("max_crank_torque", "max_motor_current")
ACTIVE_TOLERANCE = 1e-4     # relative distance to a bound counted as active (the reduced space ends at
                            # an interior point: K_r2 of case A stops at 1.7e-5 of its scale)


def sensitivities(nlp: "CodesignNLP", stats: SolveStats, orbits: list[Orbit],
                  floquet=(np.zeros(0), np.zeros(0))) -> list[dict]:
    """d(optimal cost)/d(bound) of every active design bound and requirement, physical units.

    From the multipliers: d f*/d b = -lambda (IPOPT's sign convention), times the scaling;
    `floquet` = (max |mu|, multiplier) of each point's stability margin (reduced space).
    """
    out = []
    V = nlp.layout.unpack(stats.x)
    lam_s = np.atleast_1d(nlp.layout.unpack(stats.lam_x)["s"])
    s = np.atleast_1d(V["s"])
    for i, v in enumerate(nlp.variables):
        lam = float(lam_s[i])
        x = float(s[i] * nlp.scale[i])
        for side, bound in (("lower", v.lower), ("upper", v.upper)):
            if not np.isfinite(bound):
                continue
            active = abs(x - bound) <= ACTIVE_TOLERANCE * max(abs(bound), nlp.scale[i])
            if active and (lam < 0) == (side == "lower"):
                out.append({"constraint": f"{v.name} {side} bound", "point": None, "bound": bound,
                            "value": x, "d_cost_d_bound": -lam / nlp.scale[i],
                            "unit": f"cost per {unit_of(v.name)}"})
    lam_rem = stats.lam_g[nlp.interval_constraints.size:]
    g = np.asarray(nlp._g(stats.x, nlp._parameters(orbits))).ravel()[nlp.interval_constraints.size:]
    lbg, ubg = nlp.lbg[nlp.interval_constraints.size:], nlp.ubg[nlp.interval_constraints.size:]
    active: dict = {}          # (name, point, side) -> [bound, values, multipliers]: a path constraint's rows as one
    for r, (name, j) in enumerate(nlp.remainder_rows):
        if name.startswith(("definition", "theta_f range", "worst")) or name.endswith("deflection range"):
            continue
        if lbg[r] == ubg[r]:
            continue
        lam = float(lam_rem[r])
        side, bound = ("lower", lbg[r]) if lam < 0 else ("upper", ubg[r])
        if not np.isfinite(bound) or abs(lam) < 1e-10 or abs(g[r] - bound) > 1e-6 * max(1, abs(bound)):
            continue
        if name in SYMMETRIC_ROWS:       # -b <= x <= b: both sides' rows bound |x| by b
            side, bound, lam = "upper", abs(bound), lam if side == "upper" else -lam
        entry = active.setdefault((name, j, side), [bound, [], []])
        entry[1].append(abs(g[r]) if name in SYMMETRIC_ROWS else g[r])
        entry[2].append(lam)
    for (name, j, side), (bound, values, lams) in active.items():
        scale, unit = ROW_UNITS.get(name.split()[-1], (1.0, "unit of the constraint"))
        value = max(values) if side == "upper" else min(values)
        if name.endswith("fatigue_safety_factor"):      # load <= 1/n, reported as the factor n
            out.append({"constraint": f"{name} (lower)", "point": j, "bound": 1 / bound,
                        "value": (1 + FATIGUE_MARGIN) / value, "d_cost_d_bound": float(np.sum(lams)) * bound ** 2,
                        "unit": "cost per unit of the fatigue factor", **({"rows": len(values)} if len(values) > 1 else {})})
            continue
        out.append({"constraint": f"{name} ({side})", "point": j, "bound": bound / scale, "value": value / scale,
                    "d_cost_d_bound": -float(np.sum(lams)) * scale, "unit": f"cost per {unit}",
                    **({"rows": len(values)} if len(values) > 1 else {})})
    bound = nlp.requirements.max_floquet_modulus
    for j, (rho, lam) in enumerate(zip(*floquet)):
        if abs(lam) >= 1e-10 and abs(rho - bound) <= ACTIVE_TOLERANCE * bound:
            out.append({"constraint": "max_floquet_modulus (upper)", "point": j, "bound": bound,
                        "value": float(rho), "d_cost_d_bound": -float(lam), "unit": "cost per unit of |mu|"})
    return out


def mechanism_data(model: ThoraxModel, p: np.ndarray, dense: list[dict]) -> dict:
    """The builder's data of the mechanism of parameters p (SI): drive, flap spring, inertia and (full
    model) rotation spring, over the cycles of every operating point (`dense`: their samples)."""
    q = PARAM_LAYOUT.unpack(p)
    derived = model.derived_values(p)
    deflection = np.concatenate([s["theta_e"] - s["theta_f"] for s in dense])
    flap_torque = q["K_f1"] * deflection + q["K_f2"] * deflection ** 3
    flap_energy = 0.5 * q["K_f1"] * deflection ** 2 + 0.25 * q["K_f2"] * deflection ** 4
    out = {
        "drive": {"frequency_hz": tidy(q["omega_e"] / (2 * np.pi)), "amplitude_deg": tidy(np.degrees(q["Theta_e"]))},
        "flap_spring": {"law": "tau = K1 d + K2 d^3, d = theta_e - theta_f (N m, rad)",
                        "K1_N_m_per_rad": float(q["K_f1"]), "K2_N_m_per_rad3": float(q["K_f2"]),
                        "deflection_range_deg": [float(np.degrees(deflection.min())), float(np.degrees(deflection.max()))],
                        "peak_torque_N_m": float(np.max(np.abs(flap_torque))),
                        "peak_energy_J": float(np.max(flap_energy)),
                        "drive_frequency_hz": tidy(q["omega_e"] / (2 * np.pi))},
        "inertia": {"Jy_kg_m2": float(derived["Jy"]), "Jyz_kg_m2": float(derived["Jyz"]),
                    "delta_Jy": float(q["delta_Jy"]), "delta_Jyz": float(q["delta_Jyz"]),
                    "note": "J_y, J_yz of wing plus pterostigma after scaling (docs/model.md §7)"},
    }
    if model.nx == 4:
        theta_r = np.concatenate([s["theta_r"] for s in dense])
        theta_star = derived["theta_r_star"]
        lock = np.maximum(np.abs(theta_r) - theta_star, 0)
        spring_torque = q["K_r1"] * theta_r + q["K_r2"] * theta_r ** 3
        energy = 0.5 * q["K_r1"] * theta_r ** 2 + 0.25 * q["K_r2"] * theta_r ** 4 + 0.5 * q["K_r3"] * lock ** 2
        out["rotation_spring"] = {
            "law": "tau = K1 theta_r + K2 theta_r^3, plus the lock K3 (|theta_r| - theta_r*) beyond theta_r*",
            "K1_N_m_per_rad": float(q["K_r1"]), "K2_N_m_per_rad3": float(q["K_r2"]),
            "K3_N_m_per_rad": float(q["K_r3"]), "lock_angle_deg": float(np.degrees(theta_star)),
            "damping_N_m_s_per_rad": float(q["mu_r"]),
            "deflection_range_deg": [float(np.degrees(theta_r.min())), float(np.degrees(theta_r.max()))],
            "peak_spring_torque_N_m": float(np.max(np.abs(spring_torque))),
            "peak_lock_torque_N_m": float(q["K_r3"] * lock.max()),
            "peak_energy_J": float(np.max(energy)),
            "drive_frequency_hz": tidy(q["omega_e"] / (2 * np.pi))}
    return out


def significant(data, digits: int = 4):
    """`data` (nested mappings and lists) with every float rounded to `digits` significant digits:
    a spec states what a builder can order, not the optimizer's round-off."""
    if isinstance(data, dict):
        return {k: significant(v, digits) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [significant(v, digits) for v in data]
    if isinstance(data, float) and math.isfinite(data) and data != 0:
        return float(f"{data:.{digits - 1}e}")
    return data


def tidy(x: float) -> float:
    """A float free of unit-conversion round-off (12 significant digits)."""
    return float(f"{float(x):.12g}")
