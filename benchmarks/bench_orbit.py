"""Benchmark of the orbit solver on problems/delaware_case_a.yaml (issue 2).

Measures, in one run on this machine:

* cold: build the solver, start from the problem alone, solve and verify;
* warm: re-solves at a nearby frequency (10.05 Hz) warm-started from the
  10 Hz orbit, median of 20, by the same solver: the whole solve without the
  verification (Newton from the previous orbit on its event mesh and, where it
  fails, the fallbacks of `OrbitSolver.solve`; the verification and the time
  of Newton and IPOPT alone are printed beside; the compiled Newton is loaded
  before timing), and single re-solves at 9.9 and 10.2 Hz for comparison;
* march: the baseline, CVODES time-marching from rest until the cycle map
  changes the state by less than 1e-8.

Run: python benchmarks/bench_orbit.py
Last line: bench_orbit: cold_s=<x> warm_ms=<y> march_s=<z> march_over_warm=<r>
"""
from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit.cvodes import reference_steady_state
from thorax_ocp.orbit.inputs import build_solver
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file

PROBLEM = Path(__file__).resolve().parents[1] / "problems" / "delaware_case_a.yaml"
WARM_REPEATS = 20


def main() -> None:
    spec = load_problem_file(PROBLEM)
    p = model_values.parameter_vector(spec)

    start = time.perf_counter()
    solver = build_solver(spec)
    result = solver.solve(p)
    cold_s = time.perf_counter() - start
    print(f"cold: {cold_s:.2f} s (build {solver.build_time:.2f} s, {result.solver['start']}, "
          f"mesh {result.solver['mesh']}, {result.solver['iterations']} iterations ({result.solver['attempts']}), "
          f"status {result.status}, "
          f"residual {result.periodicity_residual:.1e})")

    start = time.perf_counter()
    solver.newton                                   # loaded once, before the timed re-solves
    print(f"compiled Newton loaded in {time.perf_counter() - start:.2f} s")
    nearby = p.copy()
    nearby[PARAM_LAYOUT.index("omega_e")] *= 10.05 / 10.0
    times, solver_times, totals, verified, iterations = [], [], [], 0, []
    for _ in range(WARM_REPEATS):
        start = time.perf_counter()
        warm = solver.solve(nearby, warm=result.orbit)
        totals.append(time.perf_counter() - start)
        times.append(warm.solver["total_time_s"])           # the whole solve, without the verification
        solver_times.append(warm.solver["solve_time_s"])    # Newton and IPOPT only
        verified += warm.success
        iterations.append(warm.solver["iterations"])
    warm_ms = 1e3 * statistics.median(times)
    print(f"warm: median {warm_ms:.1f} ms without the verification (Newton/IPOPT {1e3 * statistics.median(solver_times):.1f} "
          f"ms, {1e3 * statistics.median(totals):.0f} ms with the verification) "
          f"over {WARM_REPEATS} re-solves at 10.05 Hz, {verified}/{WARM_REPEATS} verified, "
          f"{statistics.median(iterations):.0f} iterations; last: {warm.solver['attempts']}")
    for f in (9.9, 10.2):           # the ends of the event mesh's Newton basin (measured)
        edge = p.copy()
        edge[PARAM_LAYOUT.index("omega_e")] *= f / 10.0
        info = solver.solve(edge, warm=result.orbit).solver
        print(f"warm at {f} Hz, for comparison: {1e3 * info['total_time_s']:.1f} ms without the verification, "
              f"{info['iterations']} iterations; {info['attempts']}")

    start = time.perf_counter()
    march = reference_steady_state(solver, p, tol=1e-8, max_cycles=2000)
    march_s = time.perf_counter() - start
    print(f"march: {march_s:.2f} s, {march.cycles} cycles, {march.message}")
    x0 = np.max(np.abs(result.orbit.Z[:, 0] - march.initial_state))
    print(f"collocation vs march: |dx(0)|_max {x0:.1e}, lift {result.metrics['mean_lift'] / march.means['lift'] - 1:+.2e}, "
          f"aero power {result.metrics['aero_power'] / march.means['aero_power'] - 1:+.2e}")
    print(f"bench_orbit: cold_s={cold_s:.3f} warm_ms={warm_ms:.2f} march_s={march_s:.3f} "
          f"march_over_warm={march_s / (warm_ms / 1e3):.1f}")


if __name__ == "__main__":
    main()
