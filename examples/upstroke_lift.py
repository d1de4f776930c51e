"""Custom constraint from Python: a minimum lift during the upstroke.

The flap spring of problems/codesign_flap_multipoint.yaml at 10 Hz only,
tuned for the least aero power (objective min_power) that still gives a mean
lift over the upstroke (the half cycle in which theta_f decreases,
dtheta_f < 0) of at least MIN_UPSTROKE_GF. The requirement binds. The result
also says whether the optimum is stable and the attracting steady state: a
power-optimal hardening spring may sit on a branch that a start from rest
does not reach (status `unstable`). The upstroke mean is written with the orbit's symbols: the
quadrature weights of the collocation points and a smooth indicator of
dtheta_f < 0.

    python examples/upstroke_lift.py
"""
from pathlib import Path

import casadi as ca

from thorax_ocp import Problem

ROOT = Path(__file__).resolve().parents[1]
GF = 9.80665e-3
MIN_UPSTROKE_GF = 5.0


def upstroke_lift(orbit):
    """Mean lift over the upstroke (N): weights of the points where dtheta_f < 0."""
    dtheta_f = orbit.states[2, :]
    upstroke = 0.5 * (1 - dtheta_f / ca.sqrt(dtheta_f ** 2 + 1e-2))     # ~1 where dtheta_f < 0
    w = orbit.weights * upstroke
    return ca.sum2(w * orbit.outputs["lift"]) / ca.sum2(w)


def main() -> None:
    problem = (Problem.from_yaml(ROOT / "problems" / "codesign_flap_multipoint.yaml")
               .with_updates("study.operating_points", [])
               .with_updates("study.tolerances", None)
               .with_updates("study.constraints.min_lift_gf", 1.0)
               .with_updates("study.objective", {"kind": "min_power"}))
    problem.add_constraint(upstroke_lift, lower=MIN_UPSTROKE_GF * GF, name="upstroke lift")
    outcome = problem.solve()
    q = outcome.codesign.design
    m = outcome.orbit.metrics
    print(f"min power, upstroke lift: K_f1 {q['K_f1']:.5f}, K_f2 {q['K_f2']:.2e}, mean lift "
          f"{m['mean_lift'] / GF:.3f} gf, aero power {m['aero_power']:.4f} W, stroke "
          f"{m['stroke_amplitude'] * 57.29578:.1f} deg ({outcome.status})")
    point = outcome.codesign.points[0]
    march = (f"march from rest ends {point.startup.distance:.2e} from the orbit" if point.startup is not None
             else "not marched")
    print(f"  stable {point.orbit.stable}, attracting from rest {point.attracting} ({march})")
    for sens in outcome.document["codesign"]["sensitivities"]:
        print(f"  active: {sens['constraint']}, d cost / d bound = {sens['d_cost_d_bound']:.4g} {sens['unit']}")


if __name__ == "__main__":      # the guard every script of thorax_ocp carries (docs: Getting started)
    main()
