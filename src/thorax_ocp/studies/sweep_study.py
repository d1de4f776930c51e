"""Study `sweep`: the frequency response of `continuation.sweep` as a result document: the branch's
orbits, special points, peaks, jumps, hysteresis bands, micro-folds, gaps, pieces and the bench
sweeps.
"""
from __future__ import annotations

import numpy as np

from thorax_ocp.continuation.inputs import continuation_settings
from thorax_ocp.continuation.sweep import SweepSolver
from thorax_ocp.model.metrics import GRAM_FORCE
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.orbit.startup import startup_of
from thorax_ocp.problem import catalog, model_values
from thorax_ocp.problem.schema import ProblemSpec
from thorax_ocp.studies.outcome import (
    RESULT_FORMAT,
    Clock,
    StudyOutcome,
    complex_pairs,
    drive_of,
    orbit_block,
    versions,
)

#: peaks of a sweep in the result file: metric -> (key, factor from SI/rad)
PEAK_UNITS = {"stroke_amplitude": ("value_deg", 180 / np.pi), "mean_lift": ("value_gf", 1 / GRAM_FORCE)}


def run_sweep(spec: ProblemSpec, progress=None) -> StudyOutcome:
    """Study `sweep`: the branch, its special points, peaks and jumps (`continuation.sweep`)."""
    clock = Clock()
    st = spec.study
    key = catalog.canonical_key_path(st.parameter)
    name, factor = model_values.key_path_parameter(key)
    solver = SweepSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec), name, factor,
                         orbit_inputs.verification_options(spec), max_intervals=spec.discretization.max_intervals)
    result = solver.solve(model_values.parameter_vector(spec), continuation_settings(spec), st.verify, progress,
                          np.radians(st.min_jump_deg))
    orbit_solver = solver.orbit_solver

    def orbit_entry(pt) -> dict:
        samples = orbit_solver.samples(pt.result, st.samples) if st.samples else None
        verified = st.startup and pt.result.status == "verified"
        block = orbit_block(pt.result, samples, startup_of(orbit_solver, pt.result) if verified else None,
                            drive_of(spec, orbit_solver, pt.result))
        return {"parameter": pt.parameter, "piece": pt.piece, **block, "stable": pt.stable,
                "collocation_multipliers": complex_pairs(pt.collocation_multipliers),
                "arclength": pt.arclength, "newton_iterations": pt.newton_iterations}

    def special_entry(sp) -> dict:
        m = sp.point.result.metrics
        entry = {"kind": sp.kind, "parameter": sp.point.parameter, "frequency_hz": sp.point.result.frequency_hz,
                 "between_points": [sp.index - 1, sp.index], "located": sp.located,
                 "confirmed_by_cvodes": sp.confirmed, "stepped_over": sp.stepped_over,
                 "stroke_amplitude_deg": float(np.degrees(m["stroke_amplitude"])),
                 "mean_lift_gf": m["mean_lift"] / GRAM_FORCE, "aero_power_W": m["aero_power"],
                 "collocation_multipliers": complex_pairs(sp.point.collocation_multipliers)}
        if sp.point.result.status != "unverified":
            entry["floquet_multipliers"] = complex_pairs(sp.point.result.floquet_multipliers)
            entry["periodicity_residual"] = sp.point.result.periodicity_residual
        return entry

    peaks = {name: {PEAK_UNITS[name][0]: v["value"] * PEAK_UNITS[name][1], "parameter": v["parameter"],
                    "frequency_hz": v["frequency_hz"], "stable": v["stable"]}
             for name, v in result.peaks.items()}
    jumps = [{"direction": j.direction, "parameter": j.parameter, "sweep": j.sweep, "at": j.at,
              "from_stroke_amplitude_deg": float(np.degrees(j.from_amplitude)),
              "to_stroke_amplitude_deg": float(np.degrees(j.to_amplitude)),
              "landing_parameter": j.landing, "landing_cycles": j.cycles} for j in result.jumps]

    def spans(items, amplitude=False) -> list[dict]:
        return [{"from": s.lower, "to": s.upper, "reason": s.reason, "sweep": s.sweep,
                 **({"span_deg": float(np.degrees(s.amplitude_span))} if amplitude else {})} for s in items]

    offsets = np.cumsum([0] + [len(pc.points) for pc in result.pieces])
    pieces = [{"method": pc.method, "status": pc.status, "message": pc.message,
               "points": [int(offsets[k]), int(offsets[k + 1]) - 1],
               "from": min(pt.parameter for pt in pc.points), "to": max(pt.parameter for pt in pc.points)}
              for k, pc in enumerate(result.pieces)]
    walks = {w.sweep: [{"from": st.lower, "to": st.upper, "piece": st.piece, "method": st.method,
                        "points": [int(offsets[st.piece]) + min(st.first, st.last),
                                   int(offsets[st.piece]) + max(st.first, st.last)]} for st in w.stretches]
             for w in result.walks}
    document = {
        "format": RESULT_FORMAT,
        "name": spec.name,
        "status": {"success": result.success, "message": result.message, "code": result.status},
        "problem": spec.to_dict(),
        "provenance": {**versions(),
                       "mesh": {"intervals": orbit_solver.mesh.intervals, "degree": orbit_solver.mesh.degree,
                                "scheme": orbit_solver.mesh.scheme},
                       "start_orbit": result.start.solver if result.start else {},
                       "continuation": {"corrector": "Newton (condensed collocation)", **result.stats},
                       "integrator": {"name": "cvodes", "tolerance": orbit_solver.verification.integrator_tolerance},
                       **clock.times(solver.build_time)},
        "sweep": {"parameter": st.parameter, "key_path": key, "points": len(result.points),
                  "special_points": [special_entry(sp) for sp in result.special_points],
                  "peaks": peaks, "jumps": jumps,
                  "hysteresis_band": [list(b) for b in result.hysteresis_bands],
                  "micro_folds": spans(result.micro_folds, amplitude=True),
                  "unstable_stretches": spans(result.unstable_stretches), "gaps": spans(result.gaps),
                  "pieces": pieces, "walks": walks},
        "orbits": [orbit_entry(pt) for pt in result.points],
    }
    return StudyOutcome(result.success, document, result.start, sweep=result)
