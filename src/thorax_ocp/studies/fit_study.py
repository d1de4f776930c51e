"""Study `fit`: the calibration of `calibration.fit` as a result document (estimates, standard
errors, intervals, correlations, residuals, profiles), the fitted model as a problem file, and the
frequency responses at the initial and the fitted parameters for its figure.
"""
from __future__ import annotations

import numpy as np

from thorax_ocp.calibration import inputs as calibration_inputs
from thorax_ocp.calibration.fit import FitResult
from thorax_ocp.continuation.branch import ContinuationSettings
from thorax_ocp.continuation.sweep import SweepSolver
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.problem import model_values
from thorax_ocp.problem.measurements import COLUMNS, Measurements, read_measurements
from thorax_ocp.problem.schema import ProblemSpec
from thorax_ocp.studies.outcome import RESULT_FORMAT, Clock, StudyOutcome, orbit_block, orbit_problem, versions

# ---------------------------------------------------------------------------
# Study fit
# ---------------------------------------------------------------------------
FIT_METHOD = ("Levenberg-Marquardt on Gauss-Newton steps; orbits by Newton on the collocation equations, "
              "their parameter sensitivities by the implicit-function theorem")
#: the method where the orbits are shot (the paper's lock form)
FIT_METHOD_SHOT = ("Levenberg-Marquardt on Gauss-Newton steps; orbits by Newton on the CVODES cycle map (shooting), "
                   "their parameter sensitivities by the implicit-function theorem on its fixed point")


def run_fit(spec: ProblemSpec, progress=None, data: Measurements | None = None) -> StudyOutcome:
    """Study `fit` (`calibration.fit`): the estimates, their uncertainty, the residuals, the verified orbits
    at the estimate, and the fitted model as an orbit problem."""
    clock = Clock()
    st = spec.study
    data = read_measurements(st.data) if data is None else data
    solver = calibration_inputs.fit_solver(spec, data)
    result = solver.solve(calibration_inputs.fit_start(spec), st.max_iterations, st.tolerance,
                          st.profile_points if st.profiles else 0, progress)
    document = {
        "format": RESULT_FORMAT,
        "name": spec.name,
        "status": {"success": result.success, "message": result.message, "code": result.status,
                   "identifiable": result.identifiable},
        "problem": spec.to_dict(),
        "provenance": {**versions(),
                       "mesh": {"intervals": solver.solver.mesh.intervals, "degree": solver.solver.mesh.degree,
                                "scheme": solver.solver.mesh.scheme},
                       "data": {"file": st.data, "sha256": data.sha256, "rows": int(data.frequency_hz.size),
                                "values": data.count},
                       "solver": {"method": FIT_METHOD_SHOT if any(o.solver.get("method") == "shooting"
                                                                   for o in result.orbits) else FIT_METHOD,
                                  "iterations": result.iterations, **result.stats},
                       "integrator": {"name": "cvodes",
                                      "tolerance": solver.solver.verification.integrator_tolerance},
                       **clock.times(solver.solver.build_time)},
        "fit": fit_block(result, st.profiles),
        "fitted_problem": f"{spec.name}.fitted.yaml",
        "orbits": [{"direction": direction, **orbit_block(o, None)}
                   for (_, direction), o in zip(result.points, result.orbits)],
    }
    fitted = fitted_problem(spec, result) if result.orbits else None
    if fitted is None:
        document["fitted_problem"] = None
    return StudyOutcome(result.success, document, result.orbits[0] if result.orbits else None, fit=result,
                        fitted_document=fitted)


def fit_block(result: FitResult, profiles: bool) -> dict:
    """The `fit` mapping of a result file (docs/problem-files.md)."""
    def number(x) -> float | None:
        return float(x) if np.isfinite(x) else None

    parameters = {}
    for i, par in enumerate(result.parameters):
        entry = {"estimate": float(result.estimate[i]), "initial": par.initial,
                 "standard_error": number(result.standard_error[i]),
                 "ci95": [number(v) for v in result.ci95[i]] if np.isfinite(result.standard_error[i]) else None,
                 "at_bound": result.at_bound[i] or False,
                 "lower": number(par.lower), "upper": number(par.upper), "unit": par.scalar.unit}
        if result.profiles:
            entry["profile_ci95"] = list(result.profiles[i].ci95)
        parameters[par.key_path] = entry
    points = []
    for r, frequency in enumerate(result.row_point):
        orbit = result.orbits[frequency] if result.orbits else None
        row = {"frequency_hz": float(result.points[frequency][0]), "direction": result.points[frequency][1]}
        for c, name in enumerate(COLUMNS):
            if np.isfinite(result.measured[r, c]):
                row[name] = {"measured": float(result.measured[r, c]), "sd": float(result.sd[r, c]),
                             "fitted": number(result.fitted[r, c]), "initial": number(result.initial_fitted[r, c]),
                             "residual": number(result.residuals[r, c])}
        if orbit is not None:
            row.update(stable=orbit.stable, verification=orbit.status)
        points.append(row)
    block = {
        "parameters": parameters,
        "correlation": [[number(v) for v in row] for row in result.correlation],
        "chi2": number(result.chi2), "dof": result.dof, "reduced_chi2": number(result.reduced_chi2),
        "initial_chi2": number(result.initial_chi2),
        "points": points,
        "identifiable": result.identifiable,
        "covariance": {"method": "gauss_newton", "condition_number": number(result.condition_number),
                       "scaled_by_reduced_chi2": result.scaled,
                       "matrix": [[number(v) for v in row] for row in result.covariance],
                       "intervals": "student_t" if result.scaled else "normal"},
    }
    if not result.identifiable:
        block["message"] = result.message
    if profiles:
        block["profiles"] = {pr.key_path: [[float(v), float(c)] for v, c in zip(pr.values, pr.chi2)]
                             for pr in result.profiles}
    return block


def fitted_problem(spec: ProblemSpec, result: FitResult) -> dict:
    """The model with the estimates, as an orbit problem at the problem file's own drive frequency."""
    data = spec.to_dict()
    for par, value in zip(result.parameters, result.estimate):
        *sections, key = par.key_path.split(".")
        node = data
        for section in sections:
            node = node[section]
        node[key] = float(value)
    return orbit_problem(data, f"{spec.name}_fitted",
                         f"The model of {spec.name} with the parameters fitted to {spec.study.data} "
                         f"(chi2 {result.chi2:.4g} on {result.dof} degrees of freedom), as an orbit problem.",
                         {"kind": "orbit"})


def fit_responses(spec: ProblemSpec, outcome: StudyOutcome, margin: float = 0.1) -> dict:
    """The frequency responses of a fit at its initial and fitted parameters over the measured range,
    widened by `margin` of it each side (sweeps, continued through folds): label -> {"frequency_hz",
    "stable", "piece", and every column of `measurements.COLUMNS`: arrays}; a sweep that finds no
    orbit is left out."""
    result = outcome.fit
    frequencies = [f for f, _ in result.points]
    low, high = min(frequencies), max(frequencies)
    width = max(high - low, 0.1 * high)
    settings = ContinuationSettings(start=max(low - margin * width, 0.5 * low), stop=high + margin * width,
                                    step=0.05, min_step=1e-5, max_step=min(0.5, width / 20), max_points=1500,
                                    tolerance=1e-9, max_iterations=10, target_iterations=6, scale=None)
    solver = SweepSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec), "omega_e", 2 * np.pi,
                         orbit_inputs.verification_options(spec), max_intervals=spec.discretization.max_intervals)
    p = calibration_inputs.fit_start(spec)
    q = PARAM_LAYOUT.unpack(p)
    for par, value in zip(result.parameters, result.estimate):
        q[par.scalar.parameter] = par.scalar.to_si(value)
    out = {}
    for label, params in (("initial", p), ("fitted", PARAM_LAYOUT.pack(q))):
        sweep = solver.solve(params, settings, "none")
        if sweep.points:
            out[label] = {"frequency_hz": np.array([pt.parameter for pt in sweep.points]),
                          "stable": np.array([pt.stable for pt in sweep.points]),
                          "piece": np.array([pt.piece for pt in sweep.points]),
                          **{name: np.array([pt.result.metrics[c.metric] * c.factor for pt in sweep.points])
                             for name, c in COLUMNS.items()}}
    return out
