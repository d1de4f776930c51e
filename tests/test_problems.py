"""Every shipped orbit problem file is validated, solved, and checked against CVODES
(the sweep problems: tests/continuation/test_sweep.py).

The reference is CVODES time-marching from rest to the periodic steady state
(cycle-map change < 1e-8), with cycle means integrated as CVODES quadratures:
independent of the collocation. Targets (issue 2): mean lift and aero power
within 0.5 %, stroke amplitude within 0.2 deg, energy balance within 0.1 %.
"""
import numpy as np
import pytest
from cases import ORBIT_PROBLEMS, PROBLEMS

from thorax_ocp.model.metrics import shape_metrics
from thorax_ocp.orbit.cvodes import reference_steady_state
from thorax_ocp.orbit.inputs import build_solver
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file
from thorax_ocp.studies.run import run_problem

DEG = np.pi / 180


@pytest.fixture(scope="module", params=ORBIT_PROBLEMS, ids=lambda p: p.stem)
def solved(request):
    spec = load_problem_file(request.param)
    outcome = run_problem(spec)
    return spec, outcome


def test_shipped_problem_names_match_files():
    names = {p.stem for p in PROBLEMS}
    assert {"delaware_case_a", "delaware_case_b", "delaware_case_c", "decoupled_flap"} <= names
    for path in PROBLEMS:
        assert load_problem_file(path).name == path.stem


def test_shipped_problem_solves_and_matches_cvodes(solved):
    spec, outcome = solved
    result = outcome.orbit
    assert outcome.success, result.message
    assert result.stable

    p = model_values.parameter_vector(spec)
    reference_solver = build_solver(spec)
    reference = reference_steady_state(reference_solver, p, tol=1e-8, max_cycles=400)
    assert reference.success, reference.message
    phases, zs, ys = reference_solver.integrator.dense(reference.initial_state, p, 8000)
    omega = 2 * np.pi * spec.model.excitation.frequency_hz
    x_ref = reference_solver.model.full_state(zs, ys, omega)
    shape = shape_metrics(phases, x_ref)

    m = result.metrics
    assert m["mean_lift"] == pytest.approx(reference.means["lift"], rel=5e-3)
    assert m["aero_power"] == pytest.approx(reference.means["aero_power"], rel=5e-3)
    assert m["mean_drag"] == pytest.approx(reference.means["abs_drag"], rel=5e-3)
    assert abs(m["stroke_amplitude"] - shape["stroke_amplitude"]) < 0.2 * DEG
    assert abs(result.energy_balance_error) < 1e-3
    # x(0): the lock's lightly damped pitch ringing limits the default mesh (README, "Accuracy")
    assert np.max(np.abs(result.orbit.Z[:, 0] - reference.initial_state)) < 1e-2


def test_result_document_has_every_metric(solved):
    spec, outcome = solved
    doc = outcome.document
    assert doc["format"] == "thorax-ocp-result/1" and doc["name"] == spec.name
    assert doc["status"]["success"] is True
    metrics = doc["orbit"]["metrics"]
    for key in ("stroke_amplitude_deg", "mean_lift_N", "mean_lift_gf", "mean_drag_N", "lift_to_drag",
                "lift_coefficient", "aero_power_W", "damping_power_W", "input_power_W",
                "rotation_amplitude_deg", "alpha_midstroke_deg", "flip_phase_deg", "flip_duration",
                "floquet_multipliers", "stable", "periodicity_residual"):
        assert key in metrics
    assert len(doc["orbit"]["initial_state"]) == 4
    samples = doc["orbit"]["samples"]
    assert set(samples) == {"t", "theta_f", "theta_r", "dtheta_f", "dtheta_r", "lift_N", "drag_N"}
    assert len(samples["t"]) == spec.study.samples
    assert doc["problem"]["model"]["excitation"]["frequency_hz"] == spec.model.excitation.frequency_hz
    assert doc["provenance"]["mesh"]["intervals"] == spec.discretization.intervals


@pytest.mark.parametrize("name", ["delaware_case_a", pytest.param("delaware_case_b", marks=pytest.mark.slow),
                                  pytest.param("delaware_case_c", marks=pytest.mark.slow)])
def test_fine_mesh_initial_state_matches_cvodes_within_1e4(name):
    """On a fine adapted mesh (2400 x 3) x(0) agrees with the CVODES steady state within 1e-4 (scaled)."""
    spec = load_problem_file(next(p for p in PROBLEMS if p.stem == name))
    spec = spec.with_updates("discretization.intervals", 2400)
    solver = build_solver(spec)
    p = model_values.parameter_vector(spec)
    result = solver.solve(p)
    assert result.success, result.message
    reference = reference_steady_state(solver, p, tol=1e-8, max_cycles=400)
    assert reference.success, reference.message
    assert np.max(np.abs(result.orbit.Z[:, 0] - reference.initial_state)) < 1e-4
    assert result.periodicity_residual < 1e-4
