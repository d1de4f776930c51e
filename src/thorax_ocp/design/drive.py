"""Synthesis of the crank-rocker drive (docs/model.md §11): the link lengths that give a rocker
amplitude Theta_e with the least distortion of theta_e at constant crank speed, under Grashof's
condition (the crank the shortest link), the transmission-angle limits and a link-size envelope.

Distortion falls as the coupler and the ground grow against the crank, so the envelope
([min_link_m, max_link_m] for every link) is what bounds the answer: at the optimum the crank is at
its shortest and the longer links at the largest size. The kinematics are `model.four_bar`'s.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from thorax_ocp.model.four_bar import (
    LINKS,
    TRANSMISSION_LIMITS_DEG,
    DriveAnalysis,
    amplitude,
    analyse,
    distortion,
    transmission_range,
)
from thorax_ocp.orbit.ipopt import NLPSolver


@dataclass(frozen=True)
class DriveSynthesis:
    success: bool
    status: str
    message: str
    analysis: DriveAnalysis | None
    distortion: float                       # sqrt(sum_{k=2..DISTORTION_ORDERS} A_k^2) / A_1


def synthesize(amplitude_deg: float, max_link_m: float, min_link_m: float,
               transmission_deg: tuple = TRANSMISSION_LIMITS_DEG, start: dict | None = None) -> DriveSynthesis:
    """Link lengths of the crank-rocker with rocker amplitude `amplitude_deg` and the least distortion
    (`distortion`), every link in [min_link_m, max_link_m], the crank the shortest link (Grashof's
    inequalities) and the transmission angle within `transmission_deg` over the turn (IPOPT)."""
    L = ca.SX.sym("L", 4)
    d, a, b, c = (L[i] for i in range(4))
    lo, hi = (np.radians(v) for v in transmission_deg)
    mu_min, mu_max = transmission_range((d, a, b, c))
    g = ca.vertcat(amplitude((d, a, b, c)) - np.radians(amplitude_deg),
                   a + b - c - d, a + c - b - d, a + d - b - c, a - b, a - c, a - d,
                   lo - mu_min, mu_max - hi)
    if start is None:       # a symmetric-ish start: rocker swinging about the perpendicular to the ground
        c0 = min_link_m / np.sin(np.radians(amplitude_deg)) * 1.05
        start = {"ground_m": np.hypot(0.8 * max_link_m, c0), "crank_m": min_link_m, "coupler_m": 0.8 * max_link_m,
                 "rocker_m": c0}
    x0 = np.clip([float(start[name]) for name in LINKS], min_link_m, max_link_m)
    solver = NLPSolver(L, ca.SX(0, 1), g, distortion((d, a, b, c)), name="drive_synthesis",
                       ipopt={"bound_relax_factor": 0.0})
    result = solver.solve(x0, [], lbg=np.r_[0.0, np.full(8, -np.inf)], ubg=np.zeros(9),
                          lbx=np.full(4, min_link_m), ubx=np.full(4, max_link_m))
    links = dict(zip(LINKS, result.x))
    if not result.success:
        return DriveSynthesis(False, "not_converged", f"{result.message}: no crank-rocker found for "
                              f"Theta_e = {amplitude_deg:g} deg; widen the link envelope (max_link_m), lower the "
                              "amplitude or widen transmission_angle_deg", None, np.nan)
    analysis = analyse(links)
    return DriveSynthesis(True, "optimal", "IPOPT converged", analysis, float(result.f))



__all__ = ["DriveSynthesis", "synthesize"]
