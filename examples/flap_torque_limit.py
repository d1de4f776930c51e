"""Custom constraint from Python: a peak-torque limit on the flap spring.

Tunes the flap spring (K_f1) of the decoupled model (eq. 4) for maximum mean
lift, first freely, then with the spring torque tau_e = K_f1 d + K_f2 d^3
(d = theta_e - theta_f) held within +-LIMIT at every collocation point of the
cycle, e.g. the rating of a torsion spring. The limit binds: the optimum
moves to a softer spring and less lift.

    python examples/flap_torque_limit.py [--out DIR]
"""
import argparse
from pathlib import Path

import numpy as np

from thorax_ocp import Problem

ROOT = Path(__file__).resolve().parents[1]
LIMIT = 0.012          # N m


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=None, help="write the result files of the constrained design here")
    args = parser.parse_args()

    base = (Problem.from_yaml(ROOT / "problems" / "decoupled_flap.yaml")
            .with_updates("discretization.intervals", 100)
            .with_updates("study", {"kind": "codesign", "variables": {"K_f1": {}}, "objective": {"kind": "max_lift"}}))

    for limited in (False, True):
        problem = Problem(base.spec)
        if limited:
            problem.add_constraint(lambda orbit: orbit.outputs["flap_torque"], lower=-LIMIT, upper=LIMIT,
                                   name="flap spring torque")
        outcome = problem.solve()
        s = outcome.plot_samples
        d = s["theta_e"] - s["theta_f"]
        q = outcome.codesign.design
        torque = q["K_f1"] * d + problem.spec.model.flap_spring.K2 * d ** 3
        m = outcome.orbit.metrics
        print(f"{'limited' if limited else 'free':8s}: K_f1 = {q['K_f1']:.5f} N m/rad, mean lift "
              f"{m['mean_lift'] / 9.80665e-3:.3f} gf, peak spring torque {np.max(np.abs(torque)):.4f} N m "
              f"({outcome.document['status']['code']})")
        for sens in outcome.document["codesign"]["sensitivities"]:
            print(f"          active: {sens['constraint']}, d cost / d bound = {sens['d_cost_d_bound']:.4g}")
        if limited and args.out:
            for path in problem.write(outcome, args.out):
                print("          wrote", path)


if __name__ == "__main__":      # the guard every script of thorax_ocp carries (docs: Getting started)
    main()
