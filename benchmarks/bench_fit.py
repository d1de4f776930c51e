"""Benchmark of study `fit` (issue 21) against the nested fit a user would otherwise write.

The problem: problems/fit_synthetic_b.yaml (case B, full model, 600x3): K_f1, kappa and alpha* fitted
to 36 values (stroke amplitude, mean lift, aero power) at 12 frequencies, 7-12.5 Hz, from the
reference values.

* fit: the study's solver built (`calibration_inputs.fit_solver`) and solved (`FitSolver.solve`: the start-up
  orbits, Levenberg-Marquardt on the exact orbit sensitivities, the CVODES verification of every orbit
  at the estimate), without the profiles and the figure. `fit_s` is its wall time.
* nested: scipy's `least_squares` with its default tolerances (method trf), `'2-point'` differences,
  the same start and bounds, on the same weighted residuals. Every residual evaluation marches CVODES
  (tolerance 1e-10) at each frequency to the steady state (a cycle moves the scaled state by less than
  1e-8, at most 3000 cycles), each march from the steady state of the same frequency at the previous
  evaluation (the first evaluation: a bench sweep up, each frequency from the last, the first from
  rest). The metrics are those of the marched cycle (docs/model.md §6, as examples/make_fit_data.py).
* Both chi2 are then evaluated at their estimates by the same CVODES bench sweep from rest.

With `--lock paper`, the same problem with the paper's lock form (`lock_form: paper`: the orbits are shot,
docs/methods.md), the fit alone (each nested march there integrates the lock's ringing at 1e-10: hours; with
`--nested` it runs as well).

Run: python benchmarks/bench_fit.py [--lock paper [--nested]]
Last line: bench_fit: [lock=paper ]points=<n> parameters=<k> fit_s=<x> [nested_s=<y> nested_over_fit=<r>]
fit_chi2=<a> [nested_chi2=<b>]
"""
from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

os.environ.setdefault("THORAX_OCP_BUILD", "wait")

import numpy as np  # noqa: E402
from scipy.optimize import least_squares  # noqa: E402

from thorax_ocp.api import load_data  # noqa: E402
from thorax_ocp.calibration import inputs as calibration_inputs
from thorax_ocp.model.metrics import orbit_metrics  # noqa: E402
from thorax_ocp.model.thorax import PARAM_LAYOUT, ThoraxModel  # noqa: E402
from thorax_ocp.orbit.cvodes import CycleIntegrator, march_to_steady_state  # noqa: E402
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file  # noqa: E402
from thorax_ocp.problem.measurements import COLUMNS  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
PROBLEM = ROOT / "problems" / "fit_synthetic_b.yaml"
MARCH_CHANGE, MARCH_CYCLES = 1e-8, 3000


class Marches:
    """Weighted residuals of the data by CVODES marches (the nested fit's inner loop)."""

    def __init__(self, spec, data, sd: np.ndarray):
        self.model = ThoraxModel(model_values.model_structure(spec))
        self.integrator = CycleIntegrator(self.model, tol=1e-10)
        self.base = PARAM_LAYOUT.unpack(calibration_inputs.fit_start(spec))
        self.parameters = calibration_inputs.fit_parameters(spec)
        self.frequencies = data.frequency_hz
        self.measured = np.column_stack([data.values.get(c, np.full(self.frequencies.size, np.nan)) for c in COLUMNS])
        self.sd = sd
        self.entries = np.isfinite(self.measured)
        self.states: list | None = None         # the last evaluation's steady state at each frequency
        self.evaluations = self.cycles = 0

    def metrics(self, theta: np.ndarray, states: list | None) -> tuple[np.ndarray, list]:
        q = dict(self.base)
        for par, value in zip(self.parameters, theta):
            q[par.scalar.parameter] = par.scalar.to_si(value)
        out, reached = [], []
        z = np.zeros(self.model.nx)
        for i, f in enumerate(self.frequencies):
            q["omega_e"] = 2 * np.pi * f
            p = PARAM_LAYOUT.pack(q)
            march = march_to_steady_state(self.integrator, p, z if states is None else states[i], MARCH_CHANGE,
                                          MARCH_CYCLES)
            self.cycles += march.cycles
            z = march.initial_state
            reached.append(z)
            phases, zs, means, _ = self.integrator.dense_means(z, p, 4000)
            x = self.model.full_state(zs, self.model.along("outputs", zs, phases, p), 2 * np.pi * f)
            m = orbit_metrics(phases, x, means, rho=float(q["rho"]), S_2=self.model.derived_values(p)["S_2"],
                              frequency_hz=float(f))
            out.append([m[c.metric] * c.factor for c in COLUMNS.values()])
        return np.array(out), reached

    def residuals(self, theta: np.ndarray) -> np.ndarray:
        self.evaluations += 1
        values, self.states = self.metrics(theta, self.states)
        return ((values - self.measured) / self.sd)[self.entries]

    def chi2_from_rest(self, theta: np.ndarray) -> float:
        values, _ = self.metrics(theta, None)
        r = ((values - self.measured) / self.sd)[self.entries]
        return float(r @ r)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lock", choices=("stop", "paper"), default="stop")
    parser.add_argument("--nested", action="store_true", help="with --lock paper: the nested fit as well")
    args = parser.parse_args()
    spec = load_problem_file(PROBLEM)
    if args.lock == "paper":
        spec = spec.with_updates("model.rotation_spring.lock_form", "paper")
    data = load_data(spec, PROBLEM.parent)
    k = len(spec.study.parameters)

    t0 = time.perf_counter()
    solver = calibration_inputs.fit_solver(spec, data)
    result = solver.solve(calibration_inputs.fit_start(spec), spec.study.max_iterations, spec.study.tolerance, 0)
    fit_s = time.perf_counter() - t0
    print(f"fit: {result.status} in {result.iterations} iterations, {fit_s:.2f} s ({solver.orbit_solves + solver.shots.solves} orbit "
          f"solves, {solver.newton_iterations} Newton iterations); chi2 {result.chi2:.4f}")
    for par, value, se in zip(result.parameters, result.estimate, result.standard_error):
        print(f"fit: {par.key_path} = {value:.6g} +- {se:.3g}")

    if args.lock == "paper" and not args.nested:
        print(f"bench_fit: lock=paper points={data.frequency_hz.size} parameters={k} fit_s={fit_s:.3f} "
              f"fit_chi2={result.chi2:.4f}")
        return
    marches = Marches(spec, data, calibration_inputs.fit_sd(spec, data))
    parameters = calibration_inputs.fit_parameters(spec)
    x0 = np.array([par.initial for par in parameters])
    bounds = (np.array([par.lower for par in parameters]), np.array([par.upper for par in parameters]))
    t0 = time.perf_counter()
    nested = least_squares(marches.residuals, x0, jac="2-point", bounds=bounds)
    nested_s = time.perf_counter() - t0
    print(f"nested: {nested.message} ({nested.nfev} evaluations, {marches.evaluations} with the differences, "
          f"{marches.cycles} CVODES cycles), {nested_s:.1f} s")
    for par, value in zip(parameters, nested.x):
        print(f"nested: {par.key_path} = {value:.6g}")

    fit_chi2 = marches.chi2_from_rest(result.estimate)
    nested_chi2 = marches.chi2_from_rest(nested.x)
    print(f"chi2 by the same CVODES bench sweep: fit {fit_chi2:.4f}, nested {nested_chi2:.4f}")
    lock = "lock=paper " if args.lock == "paper" else ""
    print(f"bench_fit: {lock}points={data.frequency_hz.size} parameters={k} fit_s={fit_s:.3f} nested_s={nested_s:.3f} "
          f"nested_over_fit={nested_s / fit_s:.2f} fit_chi2={fit_chi2:.4f} nested_chi2={nested_chi2:.4f}")


if __name__ == "__main__":
    main()
