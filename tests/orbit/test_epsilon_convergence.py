"""Paper-lock orbits converge as the lock's smoothing width eps_theta -> 0 (docs/accuracy.md): each
orbit against an independent CVODES march from rest at its own eps_theta, and the change of every
metric shrinking from one decade of eps_theta to the next."""
import numpy as np
import pytest

from cases import ROOT
from thorax_ocp.orbit.cvodes import reference_steady_state
from thorax_ocp.orbit.inputs import build_solver
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file

METRICS = ("stroke_amplitude", "mean_lift", "aero_power", "lift_to_drag")


def paper_lock_orbit(eps: float):
    spec = (load_problem_file(ROOT / "problems" / "delaware_case_a.yaml")
            .with_updates("model.rotation_spring.lock_form", "paper")
            .with_updates("model.smoothing.eps_angle", eps))
    solver = build_solver(spec)
    p = model_values.parameter_vector(spec)
    return solver.solve(p), reference_steady_state(solver, p, tol=1e-8, max_cycles=2000)


@pytest.mark.slow
def test_case_a_paper_lock_converges_in_eps():
    orbits = {}
    for eps in (1e-3, 1e-4, 1e-5):
        result, march = paper_lock_orbit(eps)
        assert result.success and result.stable, result.message
        assert np.max(np.abs(result.orbit.Z[:, 0] - march.initial_state)) < 1e-4
        assert abs(result.metrics["mean_lift"] / march.means["lift"] - 1) < 1e-6
        orbits[eps] = result.metrics
    for key in METRICS:
        coarse = abs(orbits[1e-3][key] - orbits[1e-4][key])
        fine = abs(orbits[1e-4][key] - orbits[1e-5][key])
        assert fine < 0.5 * coarse, key                   # at least half an order a decade
    assert np.degrees(abs(orbits[1e-4]["stroke_amplitude"] - orbits[1e-5]["stroke_amplitude"])) < 0.01
