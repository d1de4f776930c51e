"""Co-design (study codesign, the driver `codesign.driver`) against independent references.

- a known optimum (decoupled linear flap spring, max lift over K_f1) against a brute-force scan of orbits;
- several starts reach the same optimum;
- an active bound: the multiplier sensitivity against a finite difference of the optimal cost;
- a custom constraint (Python API) binds when tight;
- the exported mechanism spec solves back to the same metrics;
- a multi-point (worst-case) design;
- an optimum whose orbit misses the periodicity tolerance is verified by CVODES on a finer mesh.
"""
from __future__ import annotations

import numpy as np
import pytest
import yaml
from cases import CODESIGN_PROBLEMS, ROOT, flap_problem

from thorax_ocp.api import Problem
from thorax_ocp.design.inputs import codesign_solver
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.orbit.cvodes import reference_steady_state
from thorax_ocp.orbit.solver import OrbitSolver
from thorax_ocp.orbit.starting_guesses import adapted_widths
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file
from thorax_ocp.problem.schema import parse_problem


@pytest.fixture(scope="module")
def flap_optimum(tmp_path_factory):
    problem = flap_problem(tmp_path_factory.mktemp("flap"), {
        "variables": {"K_f1": {}}, "objective": {"kind": "max_lift"},
        "starts": [{"K_f1": 0.004}, {"K_f1": 0.02}]})
    return problem, problem.solve()


def test_known_optimum_against_brute_force_scan(flap_optimum):
    problem, outcome = flap_optimum
    assert outcome.success, outcome.document["status"]["message"]
    K_opt = outcome.codesign.design["K_f1"]
    # brute force: verified orbits on a grid of K_f1, the lift maximum by a parabola through the best three
    spec = problem.spec
    solver = OrbitSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec))
    p = model_values.parameter_vector(spec)
    grid = np.linspace(0.006, 0.016, 21)
    lifts, warm = [], None
    for K in grid:
        res = solver.solve(PARAM_LAYOUT.pack({**PARAM_LAYOUT.unpack(p), "K_f1": K}), warm=warm)
        assert res.success
        lifts.append(res.metrics["mean_lift"])
        warm = res.orbit
    i = int(np.argmax(lifts))
    a, b, _ = np.polyfit(grid[i - 1:i + 2], lifts[i - 1:i + 2], 2)
    K_scan = -b / (2 * a)
    assert abs(K_opt - K_scan) < 0.01 * K_scan
    assert outcome.codesign.points[0].orbit.metrics["mean_lift"] >= max(lifts) * (1 - 1e-9)
    # the optimum is verified: periodic, stable and the attracting steady state
    pt = outcome.codesign.points[0]
    assert pt.orbit.status == "verified" and pt.orbit.stable and pt.attracting


def test_reduced_and_full_space_reach_the_same_optimum(flap_optimum, tmp_path):
    """The same NLP by its two methods (the decoupled model's default is the full space)."""
    _, full = flap_optimum
    reduced = flap_problem(tmp_path, {"variables": {"K_f1": {}}, "objective": {"kind": "max_lift"},
                                      "method": "reduced"}).solve()
    assert reduced.success, reduced.document["status"]["message"]
    assert reduced.codesign.design["K_f1"] == pytest.approx(full.codesign.design["K_f1"], rel=1e-5)
    assert reduced.codesign.cost == pytest.approx(full.codesign.cost, rel=1e-8)


def test_several_starts_reach_the_same_optimum(flap_optimum):
    _, outcome = flap_optimum
    starts = outcome.document["codesign"]["starts"]
    assert len(starts) == 3
    values = [s["design"]["K_f1"] for s in starts]
    assert max(values) - min(values) < 1e-6 * values[0]
    assert max(s["cost"] for s in starts) - min(s["cost"] for s in starts) < 1e-9


def test_a_start_orbit_on_a_finer_mesh_is_moved_onto_the_nlps(flap_optimum, tmp_path):
    """An orbit solve that refines its mesh (or shoots and samples on the cap's mesh) hands the co-design
    an orbit on more intervals than its NLP has; the start maps it onto the NLP's mesh and the co-design
    reaches the same optimum (it used to stop with a numpy broadcast error)."""
    problem, reference = flap_optimum
    spec = problem.spec.with_updates("study.starts", [])
    solver = codesign_solver(spec)
    fine = OrbitSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec.with_updates(
        "discretization.intervals", 2 * spec.discretization.intervals)), orbit_inputs.verification_options(spec))
    coarse_solve = solver.orbit_solver.solve
    calls = []

    def finer(p, warm=None, **kwargs):
        calls.append(warm is None)
        return fine.solve(p) if warm is None else coarse_solve(p, warm=warm, **kwargs)

    solver.orbit_solver.solve = finer
    result = solver.solve(model_values.parameter_vector(spec), max_passes=spec.study.max_passes)
    assert calls and calls[0]
    assert result.success, result.message
    assert result.design["K_f1"] == pytest.approx(reference.codesign.design["K_f1"], rel=1e-4)


def test_active_bound_and_its_sensitivity(tmp_path):
    upper = 0.009                       # below the unconstrained optimum (about 0.0104)

    def optimum(ub):
        problem = flap_problem(tmp_path, {"variables": {"K_f1": {"upper": ub}}, "objective": {"kind": "max_lift"}})
        return problem.solve()

    outcome = optimum(upper)
    assert outcome.success
    variables = outcome.document["codesign"]["variables"]
    assert variables["K_f1"]["value"] <= upper * (1 + 1e-9)
    assert variables["K_f1"]["at_bound"] == "upper"
    sens = [s for s in outcome.document["codesign"]["sensitivities"] if s["constraint"] == "K_f1 upper bound"]
    assert len(sens) == 1
    # finite difference of the optimal cost in the bound
    step = 1e-5
    fd = (optimum(upper + step).codesign.cost - optimum(upper - step).codesign.cost) / (2 * step)
    assert sens[0]["d_cost_d_bound"] == pytest.approx(fd, rel=1e-3)
    assert fd < 0                       # raising the bound lowers the cost (more lift)


def test_custom_constraint_binds_when_tight(tmp_path):
    free = flap_problem(tmp_path, {"variables": {"K_f1": {}}, "objective": {"kind": "max_lift"}}).solve()
    peak = float(np.max(np.abs(free.plot_samples["theta_e"] - free.plot_samples["theta_f"])))
    K = free.codesign.design["K_f1"]
    free_torque = K * peak
    limit = 0.8 * free_torque
    problem = flap_problem(tmp_path, {"variables": {"K_f1": {}}, "objective": {"kind": "max_lift"}})
    problem.add_constraint(lambda orbit: orbit.outputs["flap_torque"], lower=-limit, upper=limit,
                           name="peak flap torque")
    tight = problem.solve()
    assert tight.success
    s = tight.plot_samples
    torque = tight.codesign.design["K_f1"] * (s["theta_e"] - s["theta_f"])
    assert np.max(np.abs(torque)) == pytest.approx(limit, rel=2e-3)      # binds (at the nodes)
    assert tight.codesign.cost > free.codesign.cost                      # and costs lift
    active = [x for x in tight.document["codesign"]["sensitivities"] if x["constraint"].startswith("peak flap")]
    assert active and all(x["d_cost_d_bound"] != 0 for x in active)


def test_objective_term_changes_the_optimum(tmp_path):
    base = flap_problem(tmp_path, {"variables": {"K_f1": {}}, "objective": {"kind": "max_lift"}}).solve()
    problem = flap_problem(tmp_path, {"variables": {"K_f1": {}}, "objective": {"kind": "max_lift"}})
    # penalise spring stiffness: the optimum moves to a softer spring
    problem.add_objective_term(lambda orbit: orbit.design["K_f1"] / 0.008, weight=1.0)
    soft = problem.solve()
    assert soft.success
    assert soft.codesign.design["K_f1"] < base.codesign.design["K_f1"]


def test_spec_round_trip(flap_optimum, tmp_path):
    problem, outcome = flap_optimum
    paths = problem.write(outcome, tmp_path, plot=False)
    spec_path = tmp_path / "flap_codesign.spec.yaml"
    assert spec_path in paths
    tuned = Problem.from_yaml(spec_path)
    assert tuned.spec.study.kind == "orbit"
    mech = tuned.spec.mechanism
    # every number of the spec to 4 significant digits
    assert mech["flap_spring"]["K1_N_m_per_rad"] == pytest.approx(outcome.codesign.design["K_f1"], rel=5e-4)
    assert mech["flap_spring"]["peak_torque_N_m"] > 0 and mech["flap_spring"]["peak_energy_J"] > 0
    again = tuned.solve()
    assert again.success
    for key in ("mean_lift", "mean_drag", "aero_power", "stroke_amplitude", "lift_to_drag"):
        assert again.orbit.metrics[key] == pytest.approx(outcome.orbit.metrics[key], rel=1e-3), key


def test_multipoint_worst_case(tmp_path):
    frequencies = (9.0, 11.0)
    study = {"variables": {"K_f1": {}}, "objective": {"kind": "max_lift"}}
    singles = [flap_problem(tmp_path, {**study, "operating_points": [{"frequency_hz": f}]}).solve()
               for f in frequencies]
    both = flap_problem(tmp_path, {**study, "objective": {"kind": "max_lift", "aggregate": "worst"},
                                   "operating_points": [{"frequency_hz": f} for f in frequencies]}).solve()
    assert both.success
    K = [s.codesign.design["K_f1"] for s in singles]
    assert min(K) < both.codesign.design["K_f1"] < max(K)
    costs = [pt.cost for pt in both.codesign.points]
    # worst case: the optimum balances the two points, and the objective is the worse one
    assert costs[0] == pytest.approx(costs[1], rel=1e-6)
    assert both.codesign.cost == pytest.approx(max(costs), rel=1e-6)
    lifts = [pt["metrics"]["mean_lift_gf"] for pt in both.document["codesign"]["operating_points"]]
    assert min(lifts) == pytest.approx(-both.codesign.cost * 1.0, rel=1e-3)   # L_ref = 1 gf
    assert all(pt.orbit.status == "verified" for pt in both.codesign.points)


# ---------------------------------------------------------------------------
# Shipped co-design problems
# ---------------------------------------------------------------------------
#: full solves in the suite; larger shipped problems get a smoke budget (their committed
#: results are checked through their exported specs below)
FULL_SOLVE = {"codesign_flap_multipoint"}
SMOKE_BUDGET = {"max_passes": 1, "max_iterations": 15, "smoothing_schedule": []}


@pytest.mark.parametrize("path", CODESIGN_PROBLEMS, ids=lambda p: p.stem)
def test_shipped_codesign_problem(path):
    problem = Problem.from_yaml(path)
    full = path.stem in FULL_SOLVE
    if not full:
        for key, value in SMOKE_BUDGET.items():
            problem = problem.with_updates(f"study.{key}", value)
    if problem.spec.study.tolerances is not None:
        # the flap co-design's tolerance study and robust optimum: test_tolerances; the others' with
        # 100-sample confirming ensembles
        problem = (problem.with_updates("study.tolerances", None) if full
                   else problem.with_updates("study.tolerances.samples", 100))
    outcome = problem.solve()
    doc = outcome.document
    assert {"format", "name", "status", "problem", "provenance", "codesign"} <= set(doc)
    for pt, result in zip(doc["codesign"]["operating_points"], outcome.codesign.points):
        assert pt["verified_on"]["intervals"] == result.orbit.orbit.widths.size >= problem.spec.discretization.intervals
    if not full:
        assert doc["status"]["code"] in ("optimal", "not_converged", "unstable", "parts_fail")
        return
    assert outcome.success, doc["status"]["message"]
    # every operating point against CVODES time-marching (independent of the collocation)
    solver = OrbitSolver(model_values.model_structure(problem.spec), orbit_inputs.mesh(problem.spec))
    for pt in outcome.codesign.points:
        march = reference_steady_state(solver, pt.orbit.orbit.p, tol=1e-8, max_cycles=400)
        assert march.success
        assert pt.orbit.metrics["mean_lift"] == pytest.approx(march.means["lift"], rel=5e-3)
        assert pt.orbit.metrics["aero_power"] == pytest.approx(march.means["aero_power"], rel=5e-3)
    req = problem.spec.study.constraints
    for pt in doc["codesign"]["operating_points"]:
        m = pt["metrics"]
        assert m["stroke_amplitude_deg"] <= req.max_stroke_amplitude_deg * (1 + 2e-3)
        assert m["aero_power_W"] <= req.max_aero_power_W


SHIPPED_SPECS = sorted((ROOT / "results").glob("*.spec.yaml"))


@pytest.mark.parametrize("path", SHIPPED_SPECS, ids=lambda p: p.name)
def test_shipped_spec_solves_to_its_codesign_metrics(path):
    """The committed mechanism specs (a robust one too) load as problem files and solve back to the
    committed optimum."""
    tuned = Problem.from_yaml(path)
    outcome = tuned.solve()
    assert outcome.success, outcome.document["status"]["message"]
    origin = tuned.spec.mechanism["source"]
    source = yaml.safe_load((ROOT / "results" / f"{origin['problem']}.yaml").read_text())["codesign"]
    committed = (source["robust"] if origin.get("robust") else source)["operating_points"][0]["metrics"]
    m = outcome.document["orbit"]["metrics"]
    for key in ("mean_lift_gf", "mean_drag_N", "aero_power_W", "stroke_amplitude_deg"):
        assert m[key] == pytest.approx(committed[key], rel=5e-3), key


def test_optimum_missing_the_tolerance_is_verified_on_a_finer_mesh():
    """Case A's 300-interval orbit on the mesh adapted to its seed misses a periodicity tolerance of
    3e-3 (the lock's ringing, about 6e-3 by CVODES; the cold start goes on to other meshes, and finds
    one where it verifies); the optimum's verification re-solves it on 600 intervals, where CVODES
    confirms it, and an orbit solver on the first mesh starts from that orbit again."""
    data = load_problem_file(ROOT / "problems" / "delaware_case_a.yaml").to_dict()
    data["verification"] = {**data.get("verification", {}), "periodicity_tolerance": 3e-3}
    data["study"] = {"kind": "codesign", "variables": {"K_f1": {}}, "objective": {"kind": "max_lift"}}
    spec = parse_problem(data)
    solver = codesign_solver(spec)
    p = model_values.parameter_vector(spec)
    seed, _ = solver.orbit_solver._seed(p)
    adapted = adapted_widths(solver.orbit_solver.model, seed, p, 300)
    coarse = solver.orbit_solver.solve_on_mesh(p, widths=adapted)
    assert coarse.status == "not_periodic" and coarse.periodicity_residual > 3e-3
    assert solver.orbit_solver.solve(p).success          # the solve refines its own mesh
    point = solver._verify(coarse.orbit, 0.0, verify=False)
    assert point.orbit.success and point.orbit.periodicity_residual < 3e-3
    assert point.orbit.orbit.widths.size == 600 and "600 intervals" in point.orbit.solver["start"]
    assert point.orbit.metrics["mean_lift"] == pytest.approx(coarse.metrics["mean_lift"], rel=5e-3)
    samples = solver.orbit_solver.samples(point.orbit, 50)
    assert np.all(np.isfinite(samples["theta_f"]))
    again = solver.orbit_solver.solve_on_mesh(point.orbit.orbit.p, warm=point.orbit.orbit)
    assert again.orbit.widths.size == 300 and again.metrics["mean_lift"] == pytest.approx(
        coarse.metrics["mean_lift"], rel=1e-3)


def _floats(node):
    if isinstance(node, dict):
        for v in node.values():
            yield from _floats(v)
    elif isinstance(node, list):
        for v in node:
            yield from _floats(v)
    elif isinstance(node, float):
        yield node


@pytest.mark.parametrize("path", SHIPPED_SPECS, ids=lambda p: p.name)
def test_shipped_spec_states_every_number_to_four_significant_digits(path):
    floats = list(_floats(yaml.safe_load(path.read_text())))
    assert len(floats) > 20
    assert [x for x in floats if x != 0 and float(f"{x:.3e}") != x] == []


def test_a_fatigue_factor_holds_a_part_and_its_sensitivity_matches_finite_differences(tmp_path):
    """study.parts.fatigue_safety_factor in the NLP (`parts.limits`): the free optimum's flap spring (a
    torsion bar within 0.1 m) cannot be made with a factor of 1.2; the co-design again holds the part of
    the largest factor there, and its optimum's part, checked by rainflow over the verified CVODES orbit,
    has the factor; the multiplier's d cost / d n matches a central difference of the optimal cost; the
    reduced space reaches the same optimum."""
    def optimum(n, constrain=True, method="auto"):
        parts = {"fatigue_safety_factor": n, "constrain": constrain,
                 "flap_spring": {"form": "torsion_bar", "max_length_m": 0.1}}
        return flap_problem(tmp_path, {"variables": {"K_f1": {}}, "objective": {"kind": "max_lift"},
                                       "method": method, "parts": parts}).solve()

    n = 1.2
    free, held = optimum(n, constrain=False), optimum(n)
    assert free.document["status"]["code"] == "parts_fail"
    assert free.document["codesign"]["parts"]["flap_spring"]["fatigue_safety_factor"] < 0.9
    assert held.success, held.document["status"]["message"]
    part = held.document["codesign"]["parts"]["flap_spring"]
    assert part["passes"] and n <= part["fatigue_safety_factor"] <= n * 1.003
    assert held.codesign.cost > free.codesign.cost                          # the factor costs lift
    starts = held.document["codesign"]["starts"]
    assert len(starts) == 2 and starts[1]["initial"] == starts[0]["design"] and "held_parts" in starts[1]
    (sens,) = [s for s in held.document["codesign"]["sensitivities"] if "fatigue_safety_factor" in s["constraint"]]
    assert sens["bound"] == pytest.approx(n) and sens["value"] == pytest.approx(n * (1 + 1e-3), rel=1e-6)
    step = 0.01
    fd = (optimum(n + step).codesign.cost - optimum(n - step).codesign.cost) / (2 * step)
    assert sens["d_cost_d_bound"] == pytest.approx(fd, rel=1e-2)
    assert fd > 0
    # the reduced space (its deflection range a smooth maximum, not an epigraph) reaches the same optimum
    reduced = optimum(n, method="reduced")
    assert reduced.codesign.design["K_f1"] == pytest.approx(held.codesign.design["K_f1"], rel=1e-5)
