"""Study `orbit`: the periodic steady state of the problem (`orbit.solver`), its start-up from rest
and the coexisting orbits at the same drive, as a result document.
"""
from __future__ import annotations

from dataclasses import replace

from thorax_ocp.orbit.inputs import build_solver
from thorax_ocp.orbit.startup import reached_orbit
from thorax_ocp.problem import model_values
from thorax_ocp.problem.schema import ProblemSpec
from thorax_ocp.studies.outcome import (
    PLOT_SAMPLES,
    RESULT_FORMAT,
    Clock,
    StudyOutcome,
    drive_of,
    drive_samples,
    orbit_block,
    provenance,
)


def run_orbit(spec: ProblemSpec) -> StudyOutcome:
    """Study `orbit`: the periodic orbit of the problem, verified."""
    clock = Clock()
    solver = build_solver(spec)
    p = model_values.parameter_vector(spec)
    result = solver.solve(p)
    startup, coexisting = None, []
    if spec.study.startup:
        result, startup, coexisting = reached_orbit(solver, p, result)
    samples = solver.samples(result, spec.study.samples)
    document = {
        "format": RESULT_FORMAT,
        "name": spec.name,
        "status": {"success": result.success, "message": result.message, "code": result.status,
                   "stable": result.stable},
        "problem": spec.to_dict(),
        "provenance": provenance(solver, result, clock),
        "orbit": orbit_block(result, samples, startup, drive_of(spec, solver, result)),
        "coexisting_orbits": [orbit_block(other, solver.samples(other, spec.study.samples),
                                          replace(startup, attracting=False)) for other in coexisting],
    }
    plot = {**solver.samples(result, PLOT_SAMPLES), **drive_samples(spec, solver, result, PLOT_SAMPLES)}
    return StudyOutcome(result.success, document, result, plot)
