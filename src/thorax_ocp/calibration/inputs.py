"""From a fit study of a problem to its solver: the fitted parameters (key paths, bounds, starts), the
measurements' 1-sigma errors and the `FitSolver` of `calibration.fit` (docs/model.md §9).
"""
from __future__ import annotations

import numpy as np

from thorax_ocp.calibration.fit import FitParameter, FitSolver
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.orbit.solver import OrbitSolver
from thorax_ocp.problem import catalog, model_values
from thorax_ocp.problem.fields import MISSING, ProblemError
from thorax_ocp.problem.measurements import COLUMNS, Measurements
from thorax_ocp.problem.model_values import parameter_vector, resolve
from thorax_ocp.problem.schema import ProblemSpec


def fit_solver(spec: ProblemSpec, data: Measurements) -> FitSolver:
    """The fit of a problem's study to its measurements (raises `ProblemError` on data the study cannot use)."""
    sd = fit_sd(spec, data)
    solver = OrbitSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec),
                         orbit_inputs.verification_options(spec), max_intervals=spec.discretization.max_intervals)
    return FitSolver(solver, fit_parameters(spec), data, sd, scaled=spec.study.weights == "equal")


# -- fit ---------------------------------------------------------------------
def fit_parameters(spec: ProblemSpec) -> list[FitParameter]:
    """The fitted parameters of a fit study, with bounds and starting values (file units)."""
    out = []
    for path, v in spec.study.parameters.items():
        s = catalog.key_path(path)
        out.append(FitParameter(path, s.lower if v.lower is None else v.lower, s.upper if v.upper is None else v.upper,
                                resolve(spec, path) if v.initial is None else v.initial))
    return out


def fit_start(spec: ProblemSpec) -> np.ndarray:
    """The model parameter vector with the fitted parameters at their starting values."""
    q = PARAM_LAYOUT.unpack(parameter_vector(spec))
    for par in fit_parameters(spec):
        q[par.scalar.parameter] = par.scalar.to_si(par.initial)
    return PARAM_LAYOUT.pack(q)


def fit_sd(spec: ProblemSpec, data: Measurements) -> np.ndarray:
    """The standard deviation of every data value (rows x `measurements.COLUMNS`, NaN where none is
    measured): weights sd: the row's <name>_sd, else study.sd; equal: 1. Raises `ProblemError` where a
    value has none, or where the data hold fewer values than the fit has parameters (weights equal:
    no more)."""
    st, n = spec.study, data.frequency_hz.size
    sd = np.full((n, len(COLUMNS)), np.nan)
    issues = []
    for i, name in enumerate(COLUMNS):
        if name not in data.values:
            continue
        measured = np.isfinite(data.values[name])
        if st.weights == "equal":
            sd[measured, i] = 1.0
            continue
        column = np.where(np.isfinite(data.sd[name]), data.sd[name], st.sd.get(name, np.nan))
        missing = measured & ~np.isfinite(column)
        if missing.any():
            line = data.lines[int(np.argmax(missing))]
            issues.append((f"study.sd.{name}", MISSING, f"a standard deviation of {name} (file units): {data.source} "
                           f"line {line} has a value and no {name}_sd; or weights: equal"))
        sd[measured, i] = column[measured]
    k = len(st.parameters)
    needed = k + 1 if st.weights == "equal" else k
    if data.count < needed:
        issues.append(("study.data", f"{data.count} values in {data.source}",
                       f"at least {needed} measured values for {k} fitted parameter(s)"
                       + (" (weights equal estimate the scatter too)" if st.weights == "equal" else "")))
    if issues:
        raise ProblemError(issues)
    return sd
