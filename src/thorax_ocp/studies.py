"""Run the study of a problem and assemble its result document (FORMATS.md).

`run_problem(spec)` builds the solver of the problem, runs its study (`orbit`
or `sweep`) and returns a `StudyOutcome`: the result document (plain data,
ready for YAML) and the objects behind it (for plots). No YAML or CLI here.
"""
from __future__ import annotations

import platform
import time
from dataclasses import dataclass, field
from importlib import metadata

import casadi as ca
import numpy as np

from . import configure
from .continuation import ContinuationSettings
from .metrics import GRAM_FORCE, result_metrics
from .orbit import OrbitResult, OrbitSolver, VerificationOptions
from .problem import ProblemSpec
from .sweep import SweepResult, SweepSolver

RESULT_FORMAT = "thorax-ocp-result/1"
PLOT_SAMPLES = 2001      # figures resolve the lock's pitch ringing
#: peaks of a sweep in the result file: metric -> (key, factor from SI/rad)
PEAK_UNITS = {"stroke_amplitude": ("value_deg", 180 / np.pi), "mean_lift": ("value_gf", 1 / GRAM_FORCE)}


@dataclass(frozen=True)
class StudyOutcome:
    success: bool
    document: dict
    orbit: OrbitResult | None = None
    plot_samples: dict = field(default_factory=dict, repr=False)   # dense samples for figures
    sweep: SweepResult | None = None


def verification_options(spec: ProblemSpec) -> VerificationOptions:
    v = spec.verification
    return VerificationOptions(v.periodicity_tolerance, v.energy_tolerance, v.integrator_tolerance)


def build_solver(spec: ProblemSpec) -> OrbitSolver:
    return OrbitSolver(configure.model_structure(spec), configure.mesh(spec), verification_options(spec))


def orbit_block(result: OrbitResult, samples: dict | None) -> dict:
    """The `orbit` mapping of a result file (without `samples` if None)."""
    metrics = result_metrics(result.metrics)
    metrics["floquet_multipliers"] = complex_pairs(result.floquet_multipliers)
    metrics["stable"] = result.stable
    metrics["periodicity_residual"] = result.periodicity_residual
    return {
        "frequency_hz": result.frequency_hz,
        "initial_state": [float(v) for v in result.initial_state],
        "metrics": metrics,
        "verification": {
            "status": result.status,
            "energy_balance_error": result.energy_balance_error,
        },
        **({} if samples is None else {"samples": {k: np.asarray(v, dtype=float).tolist()
                                                   for k, v in samples.items() if k != "theta_e"}}),
    }


def complex_pairs(values) -> list[list[float]]:
    """Complex numbers as [re, im] pairs (FORMATS.md floquet_multipliers)."""
    return [[float(z.real), float(z.imag)] for z in values]


def provenance(solver: OrbitSolver, result: OrbitResult, wall_time: float) -> dict:
    return {
        **_versions(),
        "mesh": {"intervals": solver.mesh.intervals, "degree": solver.mesh.degree,
                 "scheme": solver.mesh.scheme, "widths": result.solver["mesh"],
                 "smallest_interval": float(result.orbit.widths.min()),
                 "largest_interval": float(result.orbit.widths.max())},
        "solver": {"nlp": "ipopt", **result.solver},
        "integrator": {"name": "cvodes", "tolerance": solver.verification.integrator_tolerance},
        "build_time_s": solver.build_time,
        "wall_time_s": wall_time,
        "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
    }


def _versions() -> dict:
    return {"thorax_ocp": metadata.version("thorax-ocp"), "casadi": ca.__version__,
            "numpy": np.__version__, "python": platform.python_version()}


def run_problem(spec: ProblemSpec, progress=None) -> StudyOutcome:
    """Run the problem's study and return its result document.

    `progress(phase, done, total)` is called as a sweep advances."""
    if spec.study.kind == "sweep":
        return run_sweep(spec, progress)
    start = time.perf_counter()
    solver = build_solver(spec)
    result = solver.solve(configure.parameter_vector(spec))
    samples = solver.samples(result, spec.study.samples)
    document = {
        "format": RESULT_FORMAT,
        "name": spec.name,
        "status": {"success": result.success, "message": result.message, "code": result.status,
                   "stable": result.stable},
        "problem": spec.to_dict(),
        "provenance": provenance(solver, result, time.perf_counter() - start),
        "orbit": orbit_block(result, samples),
    }
    return StudyOutcome(result.success, document, result, solver.samples(result, PLOT_SAMPLES))


def continuation_settings(spec: ProblemSpec) -> ContinuationSettings:
    st = spec.study
    return ContinuationSettings(
        start=st.start, stop=st.stop, step=st.step, min_step=st.min_step, max_step=st.max_step,
        max_points=st.max_points, tolerance=st.newton_tolerance, max_iterations=st.max_newton_iterations,
        target_iterations=st.target_newton_iterations, scale=st.scale)


def run_sweep(spec: ProblemSpec, progress=None) -> StudyOutcome:
    """Study `sweep`: the branch, its special points, peaks and jumps (module `sweep`)."""
    start = time.perf_counter()
    st = spec.study
    key = configure.canonical_key_path(st.parameter)
    name, factor = configure.key_path_parameter(key)
    solver = SweepSolver(configure.model_structure(spec), configure.mesh(spec), name, factor,
                         verification_options(spec))
    result = solver.solve(configure.parameter_vector(spec), continuation_settings(spec), st.verify, progress)
    orbit_solver = solver.orbit_solver

    def orbit_entry(pt) -> dict:
        samples = orbit_solver.samples(pt.result, st.samples) if st.samples else None
        block = orbit_block(pt.result, samples)
        return {"parameter": pt.parameter, **block, "stable": pt.stable,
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
    jumps = [{"direction": j.direction, "parameter": j.parameter, "sweep": j.sweep,
              "from_stroke_amplitude_deg": float(np.degrees(j.from_amplitude)),
              "to_stroke_amplitude_deg": float(np.degrees(j.to_amplitude))} for j in result.jumps]
    # the band between the sweeps' jumps: from the lowest to the highest jump, if it jumps both ways
    both_ways = {j["direction"] for j in jumps} == {"up", "down"}
    band = [min(j["parameter"] for j in jumps), max(j["parameter"] for j in jumps)] if both_ways else None
    document = {
        "format": RESULT_FORMAT,
        "name": spec.name,
        "status": {"success": result.success, "message": result.message, "code": result.status},
        "problem": spec.to_dict(),
        "provenance": {**_versions(),
                       "mesh": {"intervals": orbit_solver.mesh.intervals, "degree": orbit_solver.mesh.degree,
                                "scheme": orbit_solver.mesh.scheme},
                       "start_orbit": result.start.solver if result.start else {},
                       "continuation": {"corrector": "Newton (condensed collocation)", **result.stats},
                       "integrator": {"name": "cvodes", "tolerance": orbit_solver.verification.integrator_tolerance},
                       "build_time_s": solver.build_time, "wall_time_s": time.perf_counter() - start,
                       "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())},
        "sweep": {"parameter": st.parameter, "key_path": key, "points": len(result.points),
                  "special_points": [special_entry(sp) for sp in result.special_points],
                  "peaks": peaks, "jumps": jumps,
                  "hysteresis_band": band},
        "orbits": [orbit_entry(pt) for pt in result.points],
    }
    return StudyOutcome(result.success, document, result.start, sweep=result)
