"""Benchmark of frequency-response continuation (study `sweep`, issue 3).

Measures, in one run on this machine, for two cases:

* hardening_fold: problems/hardening_fold.yaml (decoupled model, 12 -> 24 Hz,
  through the two folds of its hysteresis band), with the problem's own
  continuation settings except max_step = 0.1 so that the branch has at least
  100 points;
* case_b: problems/delaware_case_b.yaml (full model with the stiff lock) on
  600 intervals (the mesh of the shipped sweeps, on which every point of the
  branch verifies), 5 -> 15 Hz (step 0.05, max_step 0.5, at most 1500 points,
  6 target / 10 max Newton iterations). This branch is rough (contacts appear
  and vanish, micro-folds): whatever the tracer reports is printed as is.

For each case:

* continuation (on both cores: the interval kernel on OpenMP threads, see native.THREADS):
  pseudo-arclength path following of the first piece after the start orbit
  (stats["continuation_time_s"]; the start orbit's solve, the solver build, the
  CVODES verification and the bench sweeps up and down the branch (walk_time_s:
  landing marches, further pieces) are reported separately, verify="none");
* march: the naive baseline (one integration after another, on one core), CVODES
  time-marching (tol 1e-8) to the steady
  state (cycle-map change < 1e-6, at most 400 cycles) at 50 equally spaced
  frequencies over the same range, an up-sweep where each frequency starts
  from the previous frequency's steady state (the first from rest). Only the
  marching is timed; the stroke amplitudes of the marched cycles (dense
  cycle, 2000 samples) then give the largest amplitude change between
  consecutive frequencies: the jump of the up-sweep.

For both, also: no branch point reported stable may be one from which
time-marching drifts away. From 10 evenly chosen stable points, cycles are
marched from the point's scaled start state Z[:, 0] (hardening_fold 200,
case_b 50); a point is a violation if the marched state ends 1e-3 or more
(hardening_fold; case_b: 5e-2, the shipped sweep files' periodicity tolerance,
as the full model's collocated x(0) carries its discretization error) away
(2-norm, scaled state).

Run: python benchmarks/bench_sweep.py
Last line: bench_sweep: points=<n> continuation_s=<x> march_s=<y> march_over_continuation=<r> folds=<k>
"""
from __future__ import annotations

import dataclasses
import time
from pathlib import Path

import numpy as np

from thorax_ocp.continuation.branch import ContinuationSettings
from thorax_ocp.continuation.inputs import continuation_settings
from thorax_ocp.continuation.sweep import SweepSolver
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.orbit.cvodes import CycleIntegrator, march_to_steady_state
from thorax_ocp.orbit.inputs import verification_options
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file

PROBLEMS = Path(__file__).resolve().parents[1] / "problems"
FREQUENCY = "model.excitation.frequency_hz"
MARCH_FREQUENCIES = 50
MARCH_TOL, MARCH_MAX_CYCLES = 1e-6, 400
DENSE_SAMPLES = 2000
STABILITY_CHECKS = 10
# (cycles marched, distance): the decoupled model's collocated x(0) is exact to 1e-7; the full model's
# is off by its discretization error (up to the shipped sweep files' periodicity tolerance, 5e-2)
STABILITY = {"hardening_fold": (200, 1e-3), "case_b": (50, 5e-2)}
MIN_POINTS = 100
MAX_JUMPS_SHOWN = 4


def continuation(name: str, spec, settings: ContinuationSettings) -> tuple[SweepSolver, object]:
    parameter, factor = model_values.key_path_parameter("frequency_hz")
    start = time.perf_counter()
    solver = SweepSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec), parameter, factor,
                         verification_options(spec))
    built = time.perf_counter() - start
    result = solver.solve(model_values.parameter_vector(spec), settings, verify="none")
    st = result.stats
    print(f"{name}: solver built in {built:.2f} s; {settings.start:g} -> {settings.stop:g} Hz on "
          f"{spec.discretization.intervals} intervals (max_step {settings.max_step:g}, "
          f"max_points {settings.max_points})")
    if result.start is None or not result.points:
        print(f"{name}: {result.status}: {result.message}")
        return solver, result
    folds = [sp.point.parameter for sp in result.special_points if sp.kind == "fold"]
    kinds = {}
    for sp in result.special_points:
        kinds[sp.kind] = kinds.get(sp.kind, 0) + 1
    lam = np.array([pt.parameter for pt in result.points])
    stable = sum(pt.stable for pt in result.points)
    print(f"{name}: status {result.status} (success {result.success}): {result.message}")
    print(f"{name}: continuation {st['continuation_time_s']:.2f} s for {st['points']} points "
          f"({1e3 * st['continuation_time_s'] / max(st['points'], 1):.1f} ms/point, "
          f"{st['jacobian_evaluations']} Jacobian evaluations, {st['rejected_steps']} rejected steps"
          + f", {st.get('event_mesh_renewals', 0)} event meshes renewed); "
          f"start orbit {st['start_time_s']:.2f} s; bench sweeps up and down {st.get('walk_time_s', 0.0):.2f} s "
          f"({len(result.pieces)} pieces); reached {lam.min():.4g}..{lam.max():.4g} Hz "
          f"(last {lam[-1]:.4g}); {stable} stable")
    print(f"{name}: special points {kinds or 'none'}; folds at "
          + (", ".join(f"{f:.4g}" for f in folds[:12]) + (" ..." if len(folds) > 12 else "") if folds else "-")
          + " Hz")
    shown = sorted(result.jumps, key=lambda j: -abs(j.to_amplitude - j.from_amplitude))[:MAX_JUMPS_SHOWN]
    if len(result.jumps) > len(shown):
        print(f"{name}: {len(result.jumps)} jumps, the {len(shown)} largest:")
    for j in shown:
        print(f"{name}: jump {j.direction} at {j.parameter:.4g} Hz ({j.sweep} sweep) "
              f"({np.degrees(j.from_amplitude):.1f} -> {np.degrees(j.to_amplitude):.1f} deg)")
    return solver, result


def march(name: str, spec, solver: SweepSolver, start: float, stop: float) -> tuple[float, CycleIntegrator]:
    integ = CycleIntegrator(solver.orbit_solver.model, tol=1e-8)
    frequencies = np.linspace(start, stop, MARCH_FREQUENCIES)
    z = np.zeros(solver.orbit_solver.model.nx)
    reached, cycles, finals, elapsed = 0, 0, [], 0.0
    for f in frequencies:
        p = model_values.parameter_vector(spec.with_updates(FREQUENCY, float(f)))
        t0 = time.perf_counter()
        m = march_to_steady_state(integ, p, z, tol=MARCH_TOL, max_cycles=MARCH_MAX_CYCLES)
        elapsed += time.perf_counter() - t0
        reached += m.success
        cycles += m.cycles
        if not np.all(np.isfinite(m.initial_state)):
            print(f"{name}: march at {f:.4g} Hz: {m.message}; restarting the next frequency from rest")
            z = np.zeros_like(z)
            finals.append((f, None, None))
            continue
        z = m.initial_state
        finals.append((f, z, p))
    amps = []
    for f, zf, p in finals:
        if zf is None:
            amps.append(np.nan)
            continue
        try:
            _, zs, _ = integ.dense(zf, p, DENSE_SAMPLES)
            amps.append(0.5 * (zs[0].max() - zs[0].min()))
        except RuntimeError:
            amps.append(np.nan)
    amps = np.array(amps)
    d = np.abs(np.diff(amps))
    print(f"{name}: march {elapsed:.2f} s, {MARCH_FREQUENCIES} frequencies {start:g}..{stop:g} Hz, "
          f"{reached}/{MARCH_FREQUENCIES} reached the steady state (change < {MARCH_TOL:g} within "
          f"{MARCH_MAX_CYCLES} cycles), {cycles} cycles in all")
    if np.any(np.isfinite(d)):
        k = int(np.nanargmax(d))
        print(f"{name}: march: largest stroke amplitude change {np.degrees(d[k]):.2f} deg between "
              f"{frequencies[k]:.4g} and {frequencies[k + 1]:.4g} Hz "
              f"({np.degrees(amps[k]):.1f} -> {np.degrees(amps[k + 1]):.1f} deg); median change "
              f"{np.degrees(np.nanmedian(d)):.2f} deg")
    return elapsed, integ


def stability_check(name: str, result, integ: CycleIntegrator) -> int:
    cycles, limit = STABILITY[name]
    stable = [i for i, pt in enumerate(result.points) if pt.stable]
    if not stable:
        print(f"{name}: stability check: no point reported stable")
        return 0
    picks = sorted({stable[int(round(k))] for k in np.linspace(0, len(stable) - 1, STABILITY_CHECKS)})
    violations, worst = 0, 0.0
    for i in picks:
        orbit = result.points[i].result.orbit
        z0 = orbit.Z[:, 0]
        # tol = 0: march all the cycles (a slow drift near a fold is not cut short)
        m = march_to_steady_state(integ, orbit.p, z0, tol=0.0, max_cycles=cycles)
        distance = float(np.linalg.norm(m.initial_state - z0)) if np.all(np.isfinite(m.initial_state)) else np.inf
        worst = max(worst, distance)
        if not distance < limit or "failed" in m.message or "diverged" in m.message:
            violations += 1
            print(f"{name}: stability check: point {i} at {result.points[i].parameter:.4g} Hz drifts "
                  f"{distance:.2e} away ({m.message})")
    print(f"{name}: stability check: {violations} violations in {len(picks)} stable points "
          f"(of {len(stable)}) marched {cycles} cycles; largest distance {worst:.1e} (limit {limit:g})")
    return violations


def main() -> None:
    cases = []

    spec = load_problem_file(PROBLEMS / "hardening_fold.yaml")
    settings = dataclasses.replace(continuation_settings(spec), max_step=0.1)
    solver, result = continuation("hardening_fold", spec, settings)
    if len(result.points) < MIN_POINTS:
        print(f"hardening_fold: WARNING only {len(result.points)} points (< {MIN_POINTS})")
    march_s, integ = march("hardening_fold", spec, solver, settings.start, settings.stop)
    stability_check("hardening_fold", result, integ)
    cases.append((result, march_s))

    spec = load_problem_file(PROBLEMS / "delaware_case_b.yaml").with_updates("discretization.intervals", 600)
    settings = ContinuationSettings(start=5.0, stop=15.0, step=0.05, max_step=0.5, max_points=1500,
                                    target_iterations=6, max_iterations=10)
    solver, result = continuation("case_b", spec, settings)
    march_s, integ = march("case_b", spec, solver, settings.start, settings.stop)
    stability_check("case_b", result, integ)
    cases.append((result, march_s))

    points = sum(len(r.points) for r, _ in cases)
    continuation_s = sum(r.stats.get("continuation_time_s", 0.0) for r, _ in cases)
    march_s = sum(m for _, m in cases)
    folds = sum(sp.kind == "fold" for r, _ in cases for sp in r.special_points)
    walks_s = sum(r.stats.get("walk_time_s", 0.0) for r, _ in cases)
    print(f"totals: the bench sweeps up and down (walks, landing marches, their pieces) {walks_s:.2f} s more; "
          f"continuation and walks {continuation_s + walks_s:.2f} s, march/that "
          f"{march_s / max(continuation_s + walks_s, 1e-9):.1f}")
    print(f"totals: {points} points, continuation {continuation_s:.2f} s, march {march_s:.2f} s, "
          f"{folds} folds; statuses " + ", ".join(r.status for r, _ in cases))
    print(f"bench_sweep: points={points} continuation_s={continuation_s:.3f} march_s={march_s:.3f} "
          f"march_over_continuation={march_s / continuation_s:.3f} folds={folds}")


if __name__ == "__main__":
    main()
