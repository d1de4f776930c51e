"""Benchmark of the co-design study (study `codesign`) against the paper's nested approach.

Case: problems/delaware_case_a.yaml with all seven design variables of the
paper (K_r1, K_r2, delta_Jy, delta_Jyz, mu_r, K_f1, K_f2; default bounds:
stiffnesses and damping >= 0, 0.5 <= delta_Jy, delta_Jyz <= 2) and the
objective of eq. (5) with w1 = w2 = 1, L_ref = 1 gf:
f = (L_ref / Lbar)^2 + (Dbar / Lbar)^2, Lbar = mean lift, Dbar = mean |drag|.

Measures, in one run on this machine:

* ocp: the co-design NLP (design and collocated periodic orbit together),
  build + solve wall time, with the problem's own settings (max_passes, IPOPT
  iterations) and the solver's verification of the optimum (CVODES residual,
  Floquet multipliers, time-marching from rest: stable and attracting);
* nested: the baseline, the paper's approach: scipy SLSQP on the design
  (scaled by the initial values, so SLSQP sees O(1) numbers, same bounds),
  finite-difference gradients (jac=None, eps on the scaled variables), where
  every objective evaluation is a CVODES time-marched steady state (cycle map
  change < 1e-8 unless --march-tol, at most 3000 cycles), warm-started from the previous
  evaluation's steady state (a failed march costs 1e3 and the next march
  starts from rest). Wall time of the whole SLSQP run.

For a fair cost comparison both optima are then evaluated by the same
evaluator: a CVODES march from rest at the OCP's design and at the SLSQP
design gives ocp_cost and nested_cost (the OCP's own collocation cost, with
its smoothed |D|, is printed beside it).

Targets (printed, not asserted): ocp_s <= 10, nested_over_ocp >= 30,
ocp_cost <= nested_cost (1 + 1e-3), the OCP optimum verified stable and attracting.

The same on the paper's lock form (`lock_form: paper`, problems/codesign_case_a_paper.yaml without its
patterns), whose orbits the co-design shoots on the CVODES cycle map: ocp_s <= 30,
nested_over_ocp >= 20, the same cost and verification targets.

Run: python benchmarks/bench_codesign.py [--lock stop|paper|both] [--maxiter N] [--max-passes N]
[--march-tol TOL] [--reuse-nested] [--quick]
(--quick: a smoke run, SLSQP maxiter 2 and one OCP pass; not the benchmark's figures;
--reuse-nested: the nested run's design, cost and time from its last measured run, saved in
benchmarks/.last_nested_codesign_<lock>.json, to compare the OCP's timings before and after a change)
Lines: bench_codesign: ocp_s=<x> nested_s=<y> nested_over_ocp=<r> ocp_cost=<a> nested_cost=<b>
       bench_codesign_paper: the same keys, on the paper's lock form
"""
from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np
from scipy.optimize import minimize

from thorax_ocp.design.inputs import codesign_solver
from thorax_ocp.design.solver import CodesignSolver
from thorax_ocp.kernels.build_cache import CACHE
from thorax_ocp.model.metrics import GRAM_FORCE
from thorax_ocp.orbit.cvodes import reference_steady_state
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file
from thorax_ocp.problem.schema import parse_problem

PROBLEM = Path(__file__).resolve().parents[1] / "problems" / "delaware_case_a.yaml"
VARIABLES = ("K_r1", "K_r2", "delta_Jy", "delta_Jyz", "mu_r", "K_f1", "K_f2")
W1, W2, L_REF = 1.0, 1.0, GRAM_FORCE          # eq. (5), L_ref = 1 gf
MARCH_TOL, MARCH_MAX_CYCLES = 1e-8, 3000
FAILED_COST = 1e3                             # cost of a design whose march fails
SLSQP_MAXITER, SLSQP_FTOL, SLSQP_EPS = 50, 1e-8, 1e-4
QUICK_MAXITER, QUICK_PASSES = 2, 1
TARGET_COST_TOL = 1e-3
#: lock form -> (line label, target ocp_s, target nested_over_ocp)
LOCKS = {"stop": ("bench_codesign", 10.0, 30.0), "paper": ("bench_codesign_paper", 30.0, 20.0)}
LAST_NESTED = Path(__file__).resolve().parent / ".last_nested_codesign_{}.json"


def codesign_spec(lock: str = "stop"):
    """delaware_case_a as a codesign study: the seven variables (default bounds) and eq. (5), on a
    lock form."""
    data = load_problem_file(PROBLEM).to_dict()
    data["model"]["rotation_spring"]["lock_form"] = lock
    data["study"] = {"kind": "codesign", "variables": {name: {} for name in VARIABLES},
                     "objective": {"kind": "eq5"}}
    return parse_problem(data)


def eq5(means: dict) -> float:
    """Eq. (5) from CVODES cycle means (SI): w1 (L_ref/Lbar)^2 + w2 (Dbar/Lbar)^2."""
    lift, drag = float(means["lift"]), float(means["abs_drag"])
    if not (np.isfinite(lift) and np.isfinite(drag)) or lift <= 0:
        return FAILED_COST
    return W1 * (L_REF / lift) ** 2 + W2 * (drag / lift) ** 2


class MarchObjective:
    """The nested baseline's objective: eq. (5) of the CVODES time-marched steady state.

    Each evaluation marches from the previous evaluation's steady state (warm start, as a
    paper-like nested optimiser would); counts evaluations, cycles and failed marches.
    """

    def __init__(self, solver: CodesignSolver, p: np.ndarray, tol: float = MARCH_TOL):
        self.solver, self.tol = solver, tol
        self.base = solver.base_parameters(p)[0]
        self.names = [v.name for v in solver.variables]
        self.scale = np.array([v.initial for v in solver.variables], dtype=float)
        if np.any(self.scale == 0):
            raise ValueError("a design variable starts at 0: no scale from its initial value")
        self.state = None                      # warm start (None: from rest)
        self.evaluations = self.cycles = self.failures = 0

    def march(self, values, z0=None):
        """(cost, MarchResult) of a design (file units, variable order of solver.variables)."""
        p = self.solver.design_parameters(self.base, values)
        m = reference_steady_state(self.solver.orbit_solver, p, z0=z0, tol=self.tol, max_cycles=MARCH_MAX_CYCLES)
        return (eq5(m.means) if m.success else FAILED_COST), m

    def __call__(self, x) -> float:
        """Cost of the scaled design x (what SLSQP sees); warm-started from the last steady state."""
        cost, m = self.march(np.asarray(x, dtype=float) * self.scale, z0=self.state)
        self.evaluations += 1
        self.cycles += m.cycles
        if m.success and np.all(np.isfinite(m.initial_state)):
            self.state = m.initial_state
        else:
            self.failures += 1
            self.state = None
        return cost

    def bounds(self) -> list[tuple]:
        out = []
        for v, s in zip(self.solver.variables, self.scale):
            out.append((v.lower / s if np.isfinite(v.lower) else None,
                        v.upper / s if np.isfinite(v.upper) else None))
        return out


def run_ocp(spec, max_passes: int):
    p = model_values.parameter_vector(spec)
    cached = len(list(CACHE.glob("*.so"))) if CACHE.is_dir() else 0
    print(f"ocp: {cached} compiled binaries in {CACHE} before the build (an empty cache adds about a "
          "minute of compilation, mostly the SIMD loops)")
    start = time.perf_counter()
    solver = codesign_solver(spec)
    result = solver.solve(p, max_passes=max_passes)
    ocp_s = time.perf_counter() - start
    kkt = result.kkt
    print(f"ocp: {ocp_s:.2f} s (build {solver.build_time:.2f} s, IPOPT {kkt.get('solve_time_s', float('nan')):.2f} s, "
          f"{kkt.get('iterations', '-')} iterations in {kkt.get('passes', '-')} passes, mesh "
          f"{solver.mesh.intervals}x{solver.mesh.degree}); status {result.status}: {result.message}")
    return solver, p, result, ocp_s


def run_nested(solver: CodesignSolver, p: np.ndarray, maxiter: int, tol: float = MARCH_TOL):
    objective = MarchObjective(solver, p, tol)
    x0 = np.ones(len(objective.names))
    start = time.perf_counter()
    print(f"nested: SLSQP from the initial design, CVODES march to a cycle-map change < {tol:g} "
          f"(at most {MARCH_MAX_CYCLES} cycles) per evaluation ...", flush=True)
    res = minimize(objective, x0, method="SLSQP", jac=None, bounds=objective.bounds(),
                   options={"maxiter": maxiter, "ftol": SLSQP_FTOL, "eps": SLSQP_EPS})
    nested_s = time.perf_counter() - start
    print(f"nested: {nested_s:.2f} s, SLSQP (maxiter {maxiter}, ftol {SLSQP_FTOL:g}, eps {SLSQP_EPS:g}) "
          f"success {res.success} after {res.nit} iterations: {res.message}; {objective.evaluations} "
          f"objective evaluations ({nested_s / max(objective.evaluations, 1):.2f} s each), "
          f"{objective.cycles} cycles marched, {objective.failures} failed marches; final cost {res.fun:.6g}")
    return objective, res, nested_s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--maxiter", type=int, default=None,
                        help=f"SLSQP iterations of the nested baseline (default {SLSQP_MAXITER})")
    parser.add_argument("--max-passes", type=int, default=None,
                        help="trust-region passes of the OCP (default: the study's max_passes)")
    parser.add_argument("--march-tol", type=float, default=MARCH_TOL,
                        help=f"cycle-map change ending each baseline march (default {MARCH_TOL:g})")
    parser.add_argument("--lock", choices=("stop", "paper", "both"), default="both",
                        help="lock form(s) of case A (default both: the stop lock's line, then the paper's)")
    parser.add_argument("--reuse-nested", action="store_true",
                        help="the nested baseline from its last measured run (no SLSQP run)")
    parser.add_argument("--quick", action="store_true",
                        help=f"smoke run: SLSQP maxiter {QUICK_MAXITER}, OCP max_passes {QUICK_PASSES} "
                             "(unless given); its figures are not the benchmark's")
    args = parser.parse_args()
    maxiter = args.maxiter if args.maxiter is not None else (QUICK_MAXITER if args.quick else SLSQP_MAXITER)

    lines = []
    for lock in (("stop", "paper") if args.lock == "both" else (args.lock,)):
        spec = codesign_spec(lock)
        passes = args.max_passes if args.max_passes is not None else (
            QUICK_PASSES if args.quick else spec.study.max_passes)
        if args.quick:
            print(f"quick smoke run (SLSQP maxiter {maxiter}, OCP max_passes {passes}): not the benchmark's figures")
        print(f"-- lock_form {lock} --\nocp: build and solve (max_passes {passes}) ...", flush=True)
        solver, p, result, ocp_s = run_ocp(spec, passes)
        if args.reuse_nested:
            objective, res, nested_s = reuse_nested(solver, p, lock, args.march_tol)
        else:
            objective, res, nested_s = run_nested(solver, p, maxiter, args.march_tol)
            if not args.quick:
                LAST_NESTED.with_name(LAST_NESTED.name.format(lock)).write_text(json.dumps(
                    {"x": list(map(float, res.x)), "fun": float(res.fun), "nit": int(res.nit), "nested_s": nested_s}))
        lines.append(report(solver, result, ocp_s, objective, res, nested_s, lock))
    print("\n".join(lines))


def reuse_nested(solver: CodesignSolver, p: np.ndarray, lock: str, tol: float):
    """The nested run's result and time from its last measured run (`--reuse-nested`)."""
    path = LAST_NESTED.with_name(LAST_NESTED.name.format(lock))
    if not path.is_file():
        raise SystemExit(f"--reuse-nested: no measured nested run in {path}; run without the flag first")
    last = json.loads(path.read_text())
    print(f"nested: reused from {path.name}: {last['nested_s']:.2f} s, {last['nit']} SLSQP iterations")
    return MarchObjective(solver, p, tol), SimpleNamespace(x=np.array(last["x"]), fun=last["fun"]), last["nested_s"]


def report(solver: CodesignSolver, result, ocp_s: float, objective: MarchObjective, res, nested_s: float,
           lock: str = "stop") -> str:
    """Both optima by one evaluator, side by side; target checks; the last line."""
    # one evaluator for both optima: CVODES march from rest
    names = objective.names
    initial = [v.initial for v in solver.variables]
    ocp_values = [result.design[n] for n in names]
    nested_values = list(np.asarray(res.x) * objective.scale)
    evaluated = {}
    for label, values in (("initial", initial), ("ocp", ocp_values), ("nested", nested_values)):
        cost, m = objective.march(values)
        evaluated[label] = (cost, m)
        lift = m.means.get("lift", float("nan")) / GRAM_FORCE if m.means else float("nan")
        drag = m.means.get("abs_drag", float("nan")) / GRAM_FORCE if m.means else float("nan")
        print(f"march from rest at the {label} design: {m.message}, {m.cycles} cycles; cost {cost:.6g}, "
              f"lift {lift:.4g} gf, mean |drag| {drag:.4g} gf")
    ocp_cost, nested_cost = evaluated["ocp"][0], evaluated["nested"][0]

    print(f"{'variable':>10} {'initial':>12} {'ocp':>12} {'nested':>12} {'ocp/nested-1':>13}")
    for n, x0, xo, xn in zip(names, initial, ocp_values, nested_values):
        rel = xo / xn - 1 if xn != 0 else float("nan")
        print(f"{n:>10} {x0:12.5g} {xo:12.5g} {xn:12.5g} {rel:+13.2e}")
    print(f"costs: initial {result.initial_cost:.6g} (OCP collocation) / {evaluated['initial'][0]:.6g} (march); "
          f"ocp {result.cost:.6g} (collocation) / {ocp_cost:.6g} (march, "
          f"{result.cost / ocp_cost - 1:+.2e}); nested {res.fun:.6g} (SLSQP, warm) / {nested_cost:.6g} (march)")
    if result.points:
        pt = result.points[0]
        orbit = pt.orbit
        lift = orbit.metrics.get("mean_lift", float("nan")) / GRAM_FORCE
        stable = bool(orbit.success and orbit.stable and pt.attracting)
        rho = np.max(np.abs(orbit.floquet_multipliers)) if len(orbit.floquet_multipliers) else float("nan")
        print(f"ocp optimum: lift {lift:.4g} gf (collocation), periodicity residual "
              f"{orbit.periodicity_residual:.1e} (verified {orbit.success}), max |Floquet multiplier| {rho:.4g}, stable {orbit.stable}, "
              f"attracting {pt.attracting} (start-up from rest: "
              f"{pt.startup.cycles if pt.startup else 0} cycles, distance "
              f"{pt.startup.distance if pt.startup else float('nan'):.1e})")
    else:
        stable = False
        print("ocp optimum: none (no verified point)")

    label, target_s, target_ratio = LOCKS[lock]
    ratio = nested_s / ocp_s
    checks = [(f"ocp_s <= {target_s:g}", ocp_s <= target_s, f"{ocp_s:.2f} s"),
              (f"nested_over_ocp >= {target_ratio:g}", ratio >= target_ratio, f"{ratio:.2f}"),
              (f"ocp_cost <= nested_cost (1 + {TARGET_COST_TOL:g})",
               ocp_cost <= nested_cost * (1 + TARGET_COST_TOL), f"{ocp_cost / nested_cost - 1:+.2e} relative"),
              ("optimum verified stable and attracting", stable, f"status {result.status}")]
    for name, ok, value in checks:
        print(f"target {name} ({lock} lock): {'met' if ok else 'missed'} ({value})")
    line = (f"{label}: ocp_s={ocp_s:.3f} nested_s={nested_s:.3f} nested_over_ocp={ratio:.3f} "
            f"ocp_cost={ocp_cost:.6g} nested_cost={nested_cost:.6g}")
    print(line)
    return line


if __name__ == "__main__":
    main()
