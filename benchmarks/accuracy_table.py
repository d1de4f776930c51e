"""Accuracy of every shipped problem's orbit against the CVODES steady state.

For each file in problems/: solve with its own discretization, march CVODES
from rest until the cycle map changes the state by < 1e-8, and print the
relative errors of mean lift, aero power and mean |drag|, the stroke-amplitude
error, the largest error of x(0) (scaled state) and the energy balance.

Run: python benchmarks/accuracy_table.py
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from thorax_ocp.model.metrics import shape_metrics
from thorax_ocp.orbit.cvodes import reference_steady_state
from thorax_ocp.orbit.inputs import build_solver
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    print("| problem | mesh | L error | P_a error | D error | Theta_f error (deg) | max dx(0) | residual | energy |")
    print("|---|---|---|---|---|---|---|---|---|")
    for path in sorted((ROOT / "problems").glob("*.yaml")):
        spec = load_problem_file(path)
        solver = build_solver(spec)
        p = model_values.parameter_vector(spec)
        result = solver.solve(p)
        ref = reference_steady_state(solver, p, tol=1e-8, max_cycles=2000)
        phases, zs, ys = solver.integrator.dense(ref.initial_state, p, 8000)
        x_ref = solver.model.full_state(zs, ys, 2 * np.pi * spec.model.excitation.frequency_hz)
        amplitude = shape_metrics(phases, x_ref)["stroke_amplitude"]
        m = result.metrics
        d = spec.discretization
        print(f"| {spec.name} | {d.intervals}x{d.degree} {d.scheme} "
              f"| {m['mean_lift'] / ref.means['lift'] - 1:+.1e} "
              f"| {m['aero_power'] / ref.means['aero_power'] - 1:+.1e} "
              f"| {m['mean_drag'] / ref.means['abs_drag'] - 1:+.1e} "
              f"| {np.degrees(m['stroke_amplitude'] - amplitude):+.4f} "
              f"| {np.max(np.abs(result.orbit.Z[:, 0] - ref.initial_state)):.1e} "
              f"| {result.periodicity_residual:.1e} | {result.energy_balance_error:+.1e} |")


if __name__ == "__main__":
    main()
