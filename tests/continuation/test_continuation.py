"""The continuation tracer (`continuation`): the predictor's order, and a traced branch's points
against Newton's own solutions on the arclength hyperplanes."""
import numpy as np
import pytest
from cases import ROOT

from thorax_ocp.continuation.branch import BranchMetric, ContinuationSettings
from thorax_ocp.continuation.sweep import SweepSolver
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file

FOLD_PROBLEM = ROOT / "problems" / "hardening_fold.yaml"


def test_predictor_bent_through_the_previous_point_is_third_order():
    """The corrector's start: along the tangent the predictor misses the branch by O(ds^2); bent
    by the curvature through the point at -ds it misses by O(ds^3) (branch points from Newton to
    1e-12 as the reference)."""
    spec = load_problem_file(FOLD_PROBLEM).with_updates("discretization.intervals", 60)
    solver = SweepSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec), "omega_e", 2 * np.pi, jit=False)
    tracer = solver.tracer
    settings = ContinuationSettings(16.0, 16.2, step=0.05, max_step=0.1, tolerance=1e-12, max_iterations=20)
    p = solver.newton.parameters(model_values.parameter_vector(spec), 16.0)
    start = solver.orbit_solver.solve(p)
    branch = tracer.trace(start.orbit.Z, p, start.orbit.widths, settings)
    point = branch.points[1]                        # near the peak of the resonance: a curved branch
    metric = BranchMetric(solver.newton.mesh.nodes, 0.2 / 10)
    errors = []
    for ds in (0.04, 0.02, 0.01):
        before, after = (tracer.step_from(point, s, metric, settings) for s in (-ds, ds))
        errors.append([max(float(np.abs(Z - after.Z).max()), abs(lam - after.parameter))
                       for Z, lam, _ in (tracer.predict(point, ds), tracer.predict(point, ds, before))])
    errors = np.array(errors)
    tangent_order, bent_order = np.log2(errors[:-1] / errors[1:]).min(axis=0)
    assert 1.7 < tangent_order and 2.6 < bent_order
    assert np.all(errors[:, 1] < 0.5 * errors[:, 0])


def test_traced_points_lie_on_their_arclength_hyperplanes():
    """Each point the tracer steps to lies at its arclength step along the previous point's tangent
    (<t, u - u_prev>_W = ds in the branch's metric), every tangent is a unit vector, and the branch
    ends exactly at `stop`."""
    spec = load_problem_file(FOLD_PROBLEM).with_updates("discretization.intervals", 60)
    solver = SweepSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec), "omega_e", 2 * np.pi, jit=False)
    settings = ContinuationSettings(16.0, 17.0, step=0.05, max_step=0.2)
    p = solver.newton.parameters(model_values.parameter_vector(spec), 16.0)
    start = solver.orbit_solver.solve(p)
    branch = solver.tracer.trace(start.orbit.Z, p, start.orbit.widths, settings)
    assert branch.success, branch.message
    assert len(branch.points) >= 6 and branch.points[-1].parameter == pytest.approx(17.0, abs=1e-12)
    metric = BranchMetric(solver.newton.mesh.nodes, (17.0 - 16.0) / 10)       # the default scale
    for a, b in zip(branch.points[:-2], branch.points[1:-1]):     # the last one: at stop, not by arclength
        tZ, tl, _ = a.tangent
        step = metric.inner(b.Z - a.Z, b.parameter - a.parameter, tZ, tl)
        assert step == pytest.approx(b.arclength - a.arclength, rel=1e-8)
    for pt in branch.points:
        tZ, tl, _ = pt.tangent
        assert metric.inner(tZ, tl, tZ, tl) == pytest.approx(1.0, rel=1e-12)
