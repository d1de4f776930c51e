"""The condensed periodic Newton method (`newton`) against dense solves of the CasADi Jacobian
of the collocation equations: the Newton step and tangent (also with event phases unknown, and
the compiled one-call iteration), the parameter sensitivities, and the corrector's result."""
import dataclasses

import casadi as ca
import numpy as np
import pytest
from cases import ROOT

from thorax_ocp.model.thorax import PARAM_LAYOUT, ThoraxModel
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.orbit.collocation import Mesh, Transcription
from thorax_ocp.orbit.event_meshes import Alignment, EventMesh
from thorax_ocp.orbit.newton import NewtonResult, PeriodicNewton
from thorax_ocp.orbit.solver import OrbitSolver
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file


def random_orbit_point(problem: str, mesh: Mesh, seed: int):
    """(model, mesh, p, Z, h, rng): a shipped problem's model and parameters, random node states and
    perturbed interval widths summing to 2 pi (a point to linearize at, not an orbit)."""
    spec = load_problem_file(ROOT / "problems" / f"{problem}.yaml")
    model = ThoraxModel(model_values.model_structure(spec))
    rng = np.random.default_rng(seed)
    Z = rng.normal(0, 0.3, (model.nx, mesh.nodes))
    h = mesh.uniform() * (1 + 0.2 * rng.uniform(-1, 1, mesh.intervals))
    h *= 2 * np.pi / h.sum()
    return model, mesh, model_values.parameter_vector(spec), Z, h, rng


@pytest.mark.parametrize("jit", [False, True], ids=["virtual_machine", "simd"])
def test_condensed_newton_step_matches_dense_jacobian_solve(jit):
    """The condensed Newton step and tangent (stages eliminated per interval, velocities first)
    against a dense solve with the transcription's Jacobian, on CasADi's virtual machine and in
    the SIMD loop."""
    model, mesh, p, Z, h, rng = random_orbit_point("delaware_case_b", Mesh(12, 3), seed=0)
    newton = PeriodicNewton(model, mesh, "omega_e", 2 * np.pi, jit=jit)
    lin = newton.linearize(Z, p, h)
    row_Z, row_lam = rng.normal(size=Z.shape), 0.7
    ((dZ, dlam, _), (tZ, tlam, _)) = newton.solve(lin, row_Z, row_lam, [(True, 0.3), (False, 1.0)])

    # reference: the Jacobian of the transcription's constraints, with lambda an unknown
    lam = ca.MX.sym("lam")
    P = ca.MX.sym("P", PARAM_LAYOUT.size)
    i = PARAM_LAYOUT.index("omega_e")
    tr = Transcription(model, mesh, p=ca.vertcat(P[:i], 2 * np.pi * lam, P[i + 1:]))
    u = ca.vertcat(tr.w, lam)
    f = ca.Function("f", [u, P, tr.h], [tr.g, ca.jacobian(tr.g, u)])
    lam0 = float(p[i]) / (2 * np.pi)
    u0 = np.append(tr.layout.pack({"Z": Z}), lam0)
    g, J = (np.asarray(v) for v in f(u0, p, h))
    row = np.append(row_Z.ravel(order="F"), row_lam)
    A = np.vstack([J, row])
    newton_ref = np.linalg.solve(A, np.append(-g.ravel(), 0.3))
    tangent_ref = np.linalg.solve(A, np.append(np.zeros(g.size), 1.0))
    assert np.allclose(np.append(dZ.ravel(order="F"), dlam), newton_ref, rtol=1e-7, atol=1e-9)
    assert np.allclose(np.append(tZ.ravel(order="F"), tlam), tangent_ref, rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize("jit", [False, True], ids=["virtual_machine", "simd"])
def test_sensitivities_in_several_directions_match_dense_jacobian_solve(jit):
    """dZ/dt along several parameter directions (the co-design's implicit-function sensitivities)
    against -J_Z^-1 J_p dp with the transcription's dense Jacobians."""
    model, mesh, p, Z, h, rng = random_orbit_point("delaware_case_a", Mesh(10, 3), seed=1)
    directions = rng.normal(size=(3, PARAM_LAYOUT.size)) * np.abs(p)
    newton = PeriodicNewton(model, mesh, "omega_e", 2 * np.pi, jit=jit)
    dZ, monodromy = newton.sensitivities(Z, p, h, list(directions))

    P = ca.MX.sym("P", PARAM_LAYOUT.size)
    tr = Transcription(model, mesh, p=P)
    f = ca.Function("f", [tr.w, P, tr.h], [ca.jacobian(tr.g, tr.w), ca.jacobian(tr.g, P)])
    J_Z, J_p = (np.asarray(v) for v in f(tr.layout.pack({"Z": Z}), p, h))
    for dz, dp in zip(dZ, directions):
        reference = -np.linalg.solve(J_Z, J_p @ dp)
        assert np.allclose(dz.ravel(order="F"), reference, rtol=1e-7, atol=1e-9 * np.abs(reference).max())
    assert np.array_equal(monodromy, newton.linearize(Z, p, h).monodromy)


@pytest.mark.parametrize("jit", [False, True], ids=["virtual_machine", "simd"])
def test_event_mesh_newton_step_matches_dense_jacobian_solve(jit):
    """The condensed Newton step and tangent with three events' phases unknown (each held by
    z_theta_r = s theta_r* at its edge), and the compiled one-call iteration, against a dense solve: the transcription's Jacobian in
    (Z, lambda) and, through the widths, in the phases, plus the event rows and one arclength row."""
    model, mesh, p, Z, base, rng = random_orbit_point("delaware_case_b", Mesh(12, 3), seed=2)
    event_mesh, h = EventMesh.pinned(base, [3, 6, 10], [1.4, 3.0, 5.1], [1, -1, 1])
    alignment = Alignment(event_mesh, np.array([1.4, 3.0, 5.1]))
    newton = PeriodicNewton(model, mesh, "omega_e", 2 * np.pi, jit=jit)
    lin = newton.linearize(Z, p, alignment)
    row_Z, row_lam = rng.normal(size=Z.shape), 0.7
    ((dZ, dlam, de), (tZ, tlam, te)) = newton.solve(lin, row_Z, row_lam, [(True, 0.3), (False, 1.0)])

    i = newton.index
    lam = ca.MX.sym("lam")
    P = ca.MX.sym("P", p.size)
    tr = Transcription(model, mesh, p=ca.vertcat(P[:i], 2 * np.pi * lam, P[i + 1:]))
    u = ca.vertcat(tr.w, lam)
    f = ca.Function("f", [u, P, tr.h], [tr.g, ca.jacobian(tr.g, u), ca.jacobian(tr.g, tr.h)])
    lam0 = float(p[i]) / (2 * np.pi)
    g, J_u, J_h = (np.asarray(v) for v in f(np.append(tr.layout.pack({"Z": Z}), lam0), p, h))
    lo, hi, coef = event_mesh.coupling
    H = np.zeros((mesh.intervals, 3))             # dh/de
    for k in range(mesh.intervals):
        if lo[k] >= 0:
            H[k, lo[k]] += coef[k, 0]
        if hi[k] >= 0:
            H[k, hi[k]] += coef[k, 1]
    index = tr.layout.unpack(np.arange(tr.layout.size))["Z"].astype(int)
    events = np.zeros((3, J_u.shape[1] + 3))
    for q, j in enumerate(event_mesh.edges):
        events[q, index[1, j * (mesh.degree + 1)]] = 1.0
    residuals = event_mesh.residuals(Z, p, mesh.degree)
    A = np.vstack([np.hstack([J_u, J_h @ H]), events,
                   np.append(np.append(row_Z.ravel(order="F"), row_lam), np.zeros(3))])
    newton_ref = np.linalg.solve(A, np.concatenate([-g.ravel(), -residuals, [0.3]]))
    tangent_ref = np.linalg.solve(A, np.concatenate([np.zeros(g.size + 3), [1.0]]))
    assert np.allclose(np.concatenate([dZ.ravel(order="F"), [dlam], de]), newton_ref, rtol=1e-7, atol=1e-9)
    assert np.allclose(np.concatenate([tZ.ravel(order="F"), [tlam], te]), tangent_ref, rtol=1e-7, atol=1e-9)
    # the compiled corrector's one-call iteration (kernel, chain, event residuals, step) takes the same step
    iterate = newton._iteration(alignment, row_Z, row_lam)
    assert (iterate is None) == (not jit)
    if iterate is not None:
        _, (dZ, dlam, de) = iterate(Z, p, alignment, 0.3)
        assert np.allclose(np.concatenate([dZ.ravel(order="F"), [dlam], de]), newton_ref, rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize("jit", [False, True], ids=["virtual_machine", "simd"])
def test_correct_returns_a_frozen_result_on_the_orbit(jit):
    """From a collocated orbit Newton converges at once and stays on it; the outcome is a frozen
    NewtonResult whose linearization is on the orbit's mesh; far from it Newton fails as a result."""
    spec = load_problem_file(ROOT / "problems" / "decoupled_flap.yaml").with_updates("discretization.intervals", 30)
    mesh = orbit_inputs.mesh(spec)
    solver = OrbitSolver(model_values.model_structure(spec), mesh)
    orbit = solver.solve(model_values.parameter_vector(spec)).orbit
    newton = PeriodicNewton(solver.model, mesh, "omega_e", 2 * np.pi, jit=jit)
    lam = newton.value(orbit.p)
    hold = (np.zeros_like(orbit.Z), 1.0)
    result = newton.correct(orbit.Z, lam, orbit.p, orbit.widths, hold, lam, 10, 1e-9)
    assert isinstance(result, NewtonResult)
    assert result.status == "converged" and 1 <= result.iterations <= 2
    assert result.lam == lam and result.h is orbit.widths
    assert np.max(np.abs(result.Z - orbit.Z)) < 1e-6
    assert result.linearization.G.shape == (mesh.intervals + 1, solver.model.nx, solver.model.nx + 2)
    with pytest.raises(dataclasses.FrozenInstanceError):
        result.status = "diverged"
    failed = newton.correct(orbit.Z + 10.0, lam, orbit.p, orbit.widths, hold, lam, 3, 1e-9)
    assert failed.status in ("diverged", "max_iterations") and failed.iterations <= 3
