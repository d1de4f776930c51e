"""Convergence of paper-lock orbits as the lock's smoothing width eps_theta goes to 0 (docs/model.md §4).

For case A and case B with `lock_form: paper`: the orbit at 10 Hz for eps_theta = 1e-2, 1e-3 and 1e-4
(the problem's own solve, verified by CVODES), each beside an independent CVODES march from rest at the
same eps_theta (where they reach different coexisting orbits, the one the march reaches, re-solved from its
state, as study `orbit` reports), and at 1e-5 a decade beyond. Prints a markdown table of the metrics and Floquet
multipliers, and the observed rate of convergence of every metric from three values a decade apart,
p = log10(|m(1e-2) - m(1e-3)| / |m(1e-3) - m(1e-4)|) (order in eps), and the same one decade on.

    python benchmarks/epsilon_convergence.py
"""
from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from thorax_ocp.model.metrics import GRAM_FORCE
from thorax_ocp.orbit.cvodes import reference_steady_state
from thorax_ocp.orbit.inputs import build_solver
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file

ROOT = Path(__file__).resolve().parents[1]
EPSILONS = (1e-2, 1e-3, 1e-4, 1e-5)     # the contract's three, and one decade beyond
CASES = {"A": "delaware_case_a", "B": "delaware_case_b"}
COEXISTING = 5e-2           # x(0) further from the march's (scaled state): another orbit, not the mesh's error
#: (label, metric key, factor to the printed unit, decimals)
METRICS = (("Θ_f (deg)", "stroke_amplitude", 180 / math.pi, 3), ("L̄ (gf)", "mean_lift", 1 / GRAM_FORCE, 4),
           ("P̄_a (W)", "aero_power", 1.0, 5), ("L̄/D̄", "lift_to_drag", 1.0, 4), ("φ_r (deg)", "flip_phase", 180 / math.pi, 2))


def orbit(name: str, eps: float) -> dict:
    spec = (load_problem_file(ROOT / "problems" / f"{name}.yaml")
            .with_updates("model.rotation_spring.lock_form", "paper")
            .with_updates("model.smoothing.eps_angle", eps))
    solver = build_solver(spec)
    p = model_values.parameter_vector(spec)
    t0 = time.perf_counter()
    result = solver.solve(p)
    seconds = time.perf_counter() - t0
    march = reference_steady_state(solver, p, tol=1e-8, max_cycles=3000)
    coexisting = float(np.max(np.abs(result.orbit.Z[:, 0] - march.initial_state))) > COEXISTING
    if coexisting:          # another orbit than the one start-up from rest reaches: that one, as the study does
        result = solver.solve(p, state=march.initial_state)
    moduli = np.sort(np.abs(result.floquet_multipliers))[::-1]
    row = {key: result.metrics[key] * factor for _, key, factor, _ in METRICS}
    row.update(success=result.success, method=result.solver.get("method", "") + (" (coexisting)" if coexisting else ""),
               seconds=seconds, moduli=moduli,
               lift_vs_march=result.metrics["mean_lift"] / march.means["lift"] - 1,
               dx0_vs_march=float(np.max(np.abs(result.orbit.Z[:, 0] - march.initial_state))))
    return row


def rate(coarse: float, middle: float, fine: float) -> float:
    """Observed order in eps of three values a decade apart each: log10 of the ratio of their changes."""
    d1, d2 = abs(coarse - middle), abs(middle - fine)
    return math.log10(d1 / d2) if d1 > 0 and d2 > 0 else math.nan


def main() -> None:
    print("| case | ε_θ | " + " | ".join(label for label, *_ in METRICS)
          + " | \\|μ\\| (largest two) | solved by | L̄ vs march | x(0) vs march |")
    print("|---|---|" + "---|" * (len(METRICS) + 4))
    rates = {}
    for case, name in CASES.items():
        rows = [orbit(name, eps) for eps in EPSILONS]
        for eps, r in zip(EPSILONS, rows):
            print(f"| {case} | {eps:.0e} | " + " | ".join(f"{r[key]:.{digits}f}" for _, key, _, digits in METRICS)
                  + f" | {r['moduli'][0]:.3f}, {r['moduli'][1]:.3f} | {r['method']}{'' if r['success'] else ' (failed)'}"
                  f" | {r['lift_vs_march']:+.1e} | {r['dx0_vs_march']:.1e} |")
        values = {label: [r[key] for r in rows] for label, key, *_ in METRICS}
        values["max \\|μ\\|"] = [r["moduli"][0] for r in rows]
        for label, v in values.items():
            rates[(case, label)] = [rate(*v[i:i + 3]) for i in range(len(v) - 2)]
    print()
    labels = [label for label, *_ in METRICS] + ["max \\|μ\\|"]
    print("| case | from ε_θ | " + " | ".join(labels) + " |")
    print("|---|---|" + "---|" * len(labels))
    for case in CASES:
        for i, eps in enumerate(EPSILONS[:-2]):
            print(f"| {case} | {eps:.0e}, {EPSILONS[i + 1]:.0e}, {EPSILONS[i + 2]:.0e} | "
                  + " | ".join(f"{rates[(case, label)][i]:.2f}" for label in labels) + " |")

if __name__ == "__main__":
    main()
