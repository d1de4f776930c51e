"""The full-space co-design NLP (`codesign.nlp`): its structured derivatives against CasADi's own
automatic differentiation of the same NLP (objective and constraints built once, differentiated
twice: per interval mapped over the mesh, and whole)."""
from __future__ import annotations

import casadi as ca
import numpy as np
from cases import ROOT

from thorax_ocp.design.solver import CodesignSolver
from thorax_ocp.design.types import CustomTerm, DesignVariable, Objective, OperatingPoint, Requirements
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit.collocation import Mesh
from thorax_ocp.problem import model_values
from thorax_ocp.problem.catalog import design
from thorax_ocp.problem.files import load_problem_file


def test_structured_derivatives_match_casadi_ad():
    spec = load_problem_file(ROOT / "problems" / "delaware_case_a.yaml")
    p0 = model_values.parameter_vector(spec)
    q0 = PARAM_LAYOUT.unpack(p0)
    variables = [DesignVariable(n, design(n).lower, design(n).upper, q0[design(n).parameter] / design(n).factor)
                 for n in ("K_r1", "delta_Jy", "K_f1")]
    custom = [CustomTerm(lambda o: o.outputs["flap_torque"] ** 2, upper=1e-3, name="torque"),
              CustomTerm(lambda o: o.states[1, :] ** 4, weight=0.1),
              # a ratio of cycle sums: a dense block of the Hessian (as examples/upstroke_lift.py)
              CustomTerm(lambda o: ca.sum2(o.weights * o.states[2, :] ** 2 * o.outputs["lift"])
                         / ca.sum2(o.weights * o.states[2, :] ** 2), lower=0.0, name="ratio")]
    solver = CodesignSolver(model_values.model_structure(spec), Mesh(6, 2), variables,
                            [OperatingPoint({}), OperatingPoint({"omega_e": 60.0})],
                            Objective("eq5", aggregate="worst"), Requirements(min_lift_N=0.01, max_stroke_amplitude=1.0),
                            custom, method="full")
    rng = np.random.default_rng(0)
    x = 0.3 * rng.normal(size=solver.layout.size)
    x[solver.layout.slice("s")] = 1 + 0.1 * rng.normal(size=3)
    for j in range(2):
        x[solver.layout.slice(f"M{j}")] = [0.03, 0.02, 0.1, 0.1, 0.01]
    P = rng.uniform(0.5, 1.5, solver.parameter_layout.size)
    for j in range(2):
        P[solver.parameter_layout.slice(f"P{j}")] = p0
    lam = rng.normal(size=solver.ng)
    nlp = solver.nlp._solver
    w, Pm = ca.MX.sym("w", solver.layout.size), ca.MX.sym("P", solver.parameter_layout.size)
    f, g = solver._f_g(w, Pm)
    H_ref = ca.Function("h", [w, Pm], [ca.triu(ca.hessian(0.7 * f + ca.dot(ca.DM(lam), g), w)[0])])(x, P)
    J_ref = ca.Function("j", [w, Pm], [ca.jacobian(g, w)])(x, P)
    H = nlp.get_function("nlp_hess_l")(x, P, 0.7, lam)
    J = nlp.get_function("nlp_jac_g")(x, P)[1]
    assert float(ca.mmax(ca.fabs(H - H_ref))) <= 1e-12 * float(ca.mmax(ca.fabs(H_ref)))
    assert float(ca.mmax(ca.fabs(J - J_ref))) <= 1e-12 * float(ca.mmax(ca.fabs(J_ref)))
