"""Study `drive`: the crank-rocker's link lengths for a rocker amplitude (`design.drive.synthesize`,
docs/model.md §11), with its kinematics, the distortion of theta_e at constant crank speed, a check of
the optimum against a scan of the free ratios, and the excitation block that drives a problem with it.
"""
from __future__ import annotations

import time

import numpy as np

from thorax_ocp.design.drive import synthesize
from thorax_ocp.model import four_bar
from thorax_ocp.problem.schema import ProblemSpec
from thorax_ocp.studies.outcome import RESULT_FORMAT, StudyOutcome, versions

SCAN = 15           # points of each free ratio in the check scan (crank at its shortest)


def scan_best(amplitude_deg: float, min_link_m: float, max_link_m: float, transmission_deg) -> float:
    """The least distortion over a grid of coupler and ground lengths within the envelope, the crank at
    its shortest and the rocker set by bisection for the amplitude (NaN where no grid point is feasible)."""
    best, a, target = np.inf, min_link_m, np.radians(amplitude_deg)
    lo_mu, hi_mu = np.radians(transmission_deg)
    for b in np.linspace(2 * a, max_link_m, SCAN):
        for d in np.linspace(2 * a, max_link_m, SCAN):
            lo, hi = a * (1 + 1e-6), max_link_m
            for _ in range(60):                 # the swing falls as the rocker grows
                c = 0.5 * (lo + hi)
                x = (d, a, b, c)
                swing = float(four_bar.amplitude(x)) if four_bar.grashof_crank_rocker(x) else np.nan
                if np.isnan(swing) or swing < target:
                    hi = c
                else:
                    lo = c
            x = (d, a, b, lo)
            if not four_bar.grashof_crank_rocker(x) or abs(float(four_bar.amplitude(x)) - target) > 1e-8:
                continue
            mu = [float(m) for m in four_bar.transmission_range(x)]
            if mu[0] >= lo_mu and mu[1] <= hi_mu:
                best = min(best, float(four_bar.distortion(x)))
    return best if np.isfinite(best) else float("nan")


def drive_block(analysis: four_bar.DriveAnalysis, distortion: float, frequency_hz: float) -> dict:
    """The `drive` block of a result: the linkage's kinematics (docs/model.md §11)."""
    return {
        "links": analysis.links,
        "amplitude_deg": analysis.amplitude_deg,
        "mean_deg": analysis.mean_deg,
        "time_ratio": analysis.time_ratio,
        "transmission_angle_deg": list(analysis.transmission_angle_deg),
        "harmonics": analysis.harmonics,
        "second_harmonic_pct": 100 * analysis.second_harmonic_ratio(),
        "distortion_pct": 100 * distortion,
        "left_right_mismatch_deg": analysis.left_right_mismatch_deg,
        "grashof": analysis.grashof,
        "amplitude_per_percent_deg": analysis.amplitude_per_percent_deg,
        "excitation": {"kind": "four_bar", "frequency_hz": frequency_hz, "links": analysis.links},
    }


def run_drive(spec: ProblemSpec, progress=None) -> StudyOutcome:
    """Study `drive`: synthesize the linkage and check its optimum against the scan."""
    start = time.perf_counter()
    st = spec.study
    amplitude = st.amplitude_deg if st.amplitude_deg is not None else spec.model.excitation.amplitude_deg
    out = synthesize(amplitude, st.max_link_m, st.min_link_m, tuple(st.transmission_angle_deg))
    document = {"format": RESULT_FORMAT, "name": spec.name,
                "status": {"success": out.success, "message": out.message, "code": out.status},
                "problem": spec.to_dict()}
    if out.success:
        best = scan_best(amplitude, st.min_link_m, st.max_link_m, st.transmission_angle_deg)
        block = drive_block(out.analysis, out.distortion, spec.model.excitation.frequency_hz)
        block["scan"] = {"points": SCAN * SCAN, "best_distortion_pct": 100 * best,
                         "optimum_at_or_below": bool(out.distortion <= best * (1 + 1e-6))}
        document["drive"] = block
    document["provenance"] = {**versions(), "wall_time_s": time.perf_counter() - start,
                              "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}
    return StudyOutcome(out.success, document, drive=out.analysis)
