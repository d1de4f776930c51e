"""The reduced-space co-design (`codesign.reduced`): its gradient (implicit-function theorem on the
collocation equations) against finite differences of Newton-solved orbits, and the stability margin
(max |Floquet multiplier|) binding with the sensitivity finite differences of the optimal cost give."""
from __future__ import annotations

import numpy as np
import pytest
from cases import ROOT, flap_problem

from thorax_ocp.design.solver import CodesignSolver
from thorax_ocp.design.types import DesignVariable, Objective, OperatingPoint, Requirements
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.problem import model_values
from thorax_ocp.problem.catalog import design
from thorax_ocp.problem.files import load_problem_file


def test_reduced_space_gradient_matches_finite_differences():
    """The reduced-space gradient (implicit-function theorem on the collocation equations) against
    central differences of the reduced objective, each evaluation its own Newton-solved orbit.
    The step is small (1e-5 of the scaled design): at 1e-3 the differences still see the
    cost's ripples (README, smoothing continuation)."""
    spec = load_problem_file(ROOT / "problems" / "delaware_case_a.yaml")
    p0 = model_values.parameter_vector(spec)
    q0 = PARAM_LAYOUT.unpack(p0)
    names = ("K_r1", "delta_Jy", "mu_r", "K_f1")
    variables = [DesignVariable(n, design(n).lower, design(n).upper, q0[design(n).parameter] / design(n).factor)
                 for n in names]
    solver = CodesignSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec), variables, [OperatingPoint({})],
                            Objective("eq5"), Requirements(min_lift_N=0.01))
    start = solver.orbit_solver.solve(p0)
    assert start.success
    orbit = start.orbit
    w = solver._guess([orbit], [v.initial for v in variables], [{k: start.metrics[k] for k in
                                                                  ("mean_lift", "mean_drag", "aero_power",
                                                                   "input_power", "damping_power")}])
    reduced = solver.reduced
    reduced.start(solver._parameters([orbit]), [orbit.Z], [p0])
    u0 = w[solver.layout.slice("s")]
    f0, g0, df, dg = reduced._evaluate(u0, True)
    assert g0[0] == pytest.approx(start.metrics["mean_lift"], rel=2e-3)      # the lift requirement row
    step = 1e-5
    for i in range(len(names)):
        e = np.zeros(len(names))
        e[i] = step
        fp, gp = reduced._evaluate(u0 + e, False)
        fm, gm = reduced._evaluate(u0 - e, False)
        assert df[i] == pytest.approx((fp - fm) / (2 * step), rel=5e-3, abs=1e-5), names[i]
        assert dg[0, i] == pytest.approx((gp[0] - gm[0]) / (2 * step), rel=5e-3, abs=1e-7), names[i]


def test_stability_margin_binds_when_tight(tmp_path):
    """constraints.max_floquet_modulus below the free optimum's max |mu| binds (the reduced space
    differentiates the monodromy's eigenvalue); its sensitivity against finite differences of the
    optimal cost; a loose margin leaves the optimum alone."""
    def optimum(rho_max=None):
        study = {"variables": {"K_f1": {}}, "objective": {"kind": "max_lift"}}
        if rho_max is not None:
            study["constraints"] = {"max_floquet_modulus": rho_max}
        return flap_problem(tmp_path, study).solve()

    free = optimum()
    rho = float(np.max(np.abs(free.codesign.points[0].orbit.floquet_multipliers)))    # CVODES monodromy
    bound = 0.97 * rho
    tight = optimum(bound)
    assert tight.success, tight.document["status"]["message"]
    assert tight.document["codesign"]["kkt"]["method"] == "reduced"             # auto, with the margin
    assert float(np.max(np.abs(tight.codesign.points[0].orbit.floquet_multipliers))) == pytest.approx(bound, rel=1e-3)
    assert tight.codesign.cost > free.codesign.cost                             # the margin costs lift
    (sens,) = [s for s in tight.document["codesign"]["sensitivities"] if s["constraint"].startswith("max_floquet")]
    step = 1e-3
    fd = (optimum(bound + step).codesign.cost - optimum(bound - step).codesign.cost) / (2 * step)
    assert sens["d_cost_d_bound"] == pytest.approx(fd, rel=1e-2)
    loose = optimum(rho / 0.97)
    assert loose.codesign.design["K_f1"] == pytest.approx(free.codesign.design["K_f1"], rel=1e-6)
