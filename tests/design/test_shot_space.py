"""The co-design on shot orbits (design/shot_space.py): the paper's lock form, whose orbits collocation
does not converge on. References: central finite differences of the shot objective for its
implicit-function gradient, and CVODES time-marching from rest for the optimum."""
import numpy as np
import pytest
from cases import ROOT

from thorax_ocp.design.inputs import codesign_solver
from thorax_ocp.design.solver import _Run
from thorax_ocp.orbit.cvodes import reference_steady_state
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file
from thorax_ocp.problem.schema import parse_problem

GRAM_FORCE = 9.80665e-3


def paper_codesign(variables: dict):
    data = load_problem_file(ROOT / "problems" / "codesign_case_a_paper.yaml").to_dict()
    data["study"].update(variables=variables, patterns=False)
    spec = parse_problem(data)
    return spec, codesign_solver(spec), model_values.parameter_vector(spec)


def test_gradient_matches_central_differences():
    _, solver, p = paper_codesign({"K_r1": {}, "mu_r": {}, "K_f1": {}})
    values = [v.initial for v in solver.variables]
    bases = solver.base_parameters(p)
    run = _Run(initial=values, design={})
    orbits, w = solver._start_orbits(bases, values, run, "start")
    assert run.shot                                     # collocation does not converge on this lock
    space = solver.shot_space()
    space.start(solver._parameters(orbits), [o.Z for o in orbits], [o.p for o in orbits])
    u = space.outer.pack({n: solver.layout.unpack(w)[n] for n in space.outer.names})
    _, _, gradient, _ = space._evaluate(u, True)
    h = 1e-4
    differences = []
    for i in range(u.size):
        step = np.zeros(u.size)
        step[i] = h
        differences.append((space._evaluate(u + step, False)[0] - space._evaluate(u - step, False)[0]) / (2 * h))
    assert np.max(np.abs(gradient - differences)) < 2e-3 * np.max(np.abs(differences))


def eq5(means) -> float:
    return (GRAM_FORCE / means["lift"]) ** 2 + (means["abs_drag"] / means["lift"]) ** 2


def test_optimum_is_verified_and_a_minimum_of_the_marched_cost():
    """K_f1 alone: the optimum's cost is that of a CVODES march from rest at it, and marches at 2 % either
    side cost more."""
    spec, solver, p = paper_codesign({"K_f1": {}})
    result = solver.solve(p, max_passes=spec.study.max_passes)
    assert result.success, result.message
    assert result.kkt["method"] == "shooting" and result.status == "optimal"
    point = result.points[0]
    assert point.orbit.success and point.orbit.stable and point.attracting
    k = result.design["K_f1"]
    assert not np.isclose(k, solver.variables[0].initial, rtol=1e-2)       # it moved
    base = solver.base_parameters(p)[0]
    costs = {}
    for factor in (0.98, 1.0, 1.02):
        march = reference_steady_state(solver.orbit_solver, solver.design_parameters(base, [k * factor]))
        assert march.success
        costs[factor] = eq5(march.means)
    assert result.cost == pytest.approx(costs[1.0], rel=1e-4)
    assert costs[0.98] > costs[1.0] and costs[1.02] > costs[1.0]


def test_a_stability_margin_on_shot_orbits_is_an_honest_failure():
    data = load_problem_file(ROOT / "problems" / "codesign_case_a_paper.yaml").to_dict()
    data["study"].update(variables={"K_f1": {}}, patterns=False, constraints={"max_floquet_modulus": 0.12})
    spec = parse_problem(data)
    solver = codesign_solver(spec)
    result = solver.solve(model_values.parameter_vector(spec))
    assert not result.success and result.status == "not_converged"
    assert result.design == {"K_f1": solver.variables[0].initial} and result.points == ()
