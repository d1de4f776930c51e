"""Run the study of a problem and assemble its result document (FORMATS.md).

`run_problem(spec)` builds the solver of the problem, runs its study and
returns a `StudyOutcome`: the result document (plain data, ready for YAML)
and the objects behind it (for plots). No YAML or CLI here.
"""
from __future__ import annotations

import platform
import time
from dataclasses import dataclass, field
from importlib import metadata

import casadi as ca
import numpy as np

from . import configure
from .metrics import result_metrics
from .orbit import OrbitResult, OrbitSolver, VerificationOptions
from .problem import ProblemSpec

RESULT_FORMAT = "thorax-ocp-result/1"
PLOT_SAMPLES = 2001      # figures resolve the lock's pitch ringing


@dataclass(frozen=True)
class StudyOutcome:
    success: bool
    document: dict
    orbit: OrbitResult | None = None
    plot_samples: dict = field(default_factory=dict, repr=False)   # dense samples for figures


def verification_options(spec: ProblemSpec) -> VerificationOptions:
    v = spec.verification
    return VerificationOptions(v.periodicity_tolerance, v.energy_tolerance, v.integrator_tolerance)


def build_solver(spec: ProblemSpec) -> OrbitSolver:
    return OrbitSolver(configure.model_structure(spec), configure.mesh(spec), verification_options(spec))


def orbit_block(result: OrbitResult, samples: dict) -> dict:
    """The `orbit` mapping of a result file."""
    metrics = result_metrics(result.metrics)
    metrics["floquet_multipliers"] = [[float(m.real), float(m.imag)] for m in result.floquet_multipliers]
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
        "samples": {k: np.asarray(v, dtype=float).tolist() for k, v in samples.items() if k != "theta_e"},
    }


def provenance(solver: OrbitSolver, result: OrbitResult, wall_time: float) -> dict:
    return {
        "thorax_ocp": metadata.version("thorax-ocp"),
        "casadi": ca.__version__,
        "numpy": np.__version__,
        "python": platform.python_version(),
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


def run_problem(spec: ProblemSpec) -> StudyOutcome:
    """Run the problem's study (kind `orbit`) and return its result document."""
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
