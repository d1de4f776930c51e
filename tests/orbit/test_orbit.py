"""Periodic orbits by collocation against independent references.

References: the exact steady state of a linear oscillator, harmonic balance
of the decoupled (Duffing-type) model, CVODES time-marching to the steady
state, the energy balance over a cycle, the observed order of accuracy
under mesh refinement; the compiled kernels against CasADi's virtual machine.
"""
import casadi as ca
import numpy as np
import pytest
from cases import params

from thorax_ocp.kernels import machine_code
from thorax_ocp.model.thorax import PARAM_LAYOUT, ModelStructure, ThoraxModel
from thorax_ocp.orbit.collocation import Mesh
from thorax_ocp.orbit.cvodes import CycleIntegrator, reference_steady_state
from thorax_ocp.orbit.solver import OrbitSolver
from thorax_ocp.orbit.starting_guesses import harmonic_balance

DECOUPLED = ModelStructure(kind="decoupled")


def linear_case(omega_hz=8.0):
    """Decoupled model without air (rho = 0) and with a linear spring: J th'' = K1 (th_e - th)."""
    return params(rho=0.0, K_f2=0.0, omega_e=2 * np.pi * omega_hz)


def linear_exact_x0(solver, p):
    q = PARAM_LAYOUT.unpack(p)
    J = solver.model.derived_values(p)["J_flap"]
    amplitude = q["K_f1"] * q["Theta_e"] / (q["K_f1"] - J * q["omega_e"] ** 2)
    return np.array([amplitude, 0.0])          # scaled state at tau = 0: theta = A, dtheta/omega = 0


@pytest.mark.parametrize("scheme", ["radau", "legendre"])
def test_collocation_point_quadrature_integrates_exactly(scheme):
    """The cycle-mean weights of the collocation points, on uneven widths: exact for polynomials of
    degree 2d - 1 (Gauss) / 2d - 2 (Radau) on each interval, so they sum to 1 and give the mean of a
    piecewise cubic to round-off; the phases lie inside their intervals."""
    mesh = Mesh(7, 3, scheme)
    h = np.random.default_rng(3).uniform(0.5, 1.5, 7)
    h *= 2 * np.pi / h.sum()
    q, tau = mesh.quadrature(h), mesh.collocation_phases(h)
    starts = np.concatenate([[0.0], np.cumsum(h)[:-1]])
    assert q.sum() == pytest.approx(1.0, abs=1e-14)
    k = np.repeat(np.arange(7), 3)
    s = (tau - starts[k]) / h[k]
    assert np.all((s > 0) & (s <= 1 + 1e-12))
    # mean of ((tau - t_k)/h_k)^3 over the cycle: sum_k h_k / 4 / (2 pi) = 1/4
    assert q @ s ** 3 == pytest.approx(0.25, abs=1e-14)


@pytest.mark.parametrize("scheme", ["radau", "legendre"])
def test_linear_oscillator_exact_steady_state(scheme):
    solver = OrbitSolver(DECOUPLED, Mesh(40, 3, scheme))
    p = linear_case()
    result = solver.solve(p)
    assert result.success, result.message
    np.testing.assert_allclose(result.orbit.Z[:, 0], linear_exact_x0(solver, p), atol=1e-6)
    exact_amplitude = abs(linear_exact_x0(solver, p)[0])
    assert result.metrics["stroke_amplitude"] == pytest.approx(exact_amplitude, rel=1e-6)


@pytest.mark.parametrize("scheme, order", [("radau", 3), ("legendre", 4)])
def test_convergence_order_under_mesh_refinement(scheme, order):
    """Degree 2: Radau IIA is of order 2d-1 = 3 at the mesh points, Gauss-Legendre of order 2d = 4."""
    p = linear_case()
    errors = []
    for n in (6, 12, 24):
        solver = OrbitSolver(DECOUPLED, Mesh(n, 2, scheme))
        result = solver.solve_on_mesh(p, widths=solver.mesh.uniform())     # this mesh, not a finer one
        assert result.orbit.Z.shape[1] == n * 3
        errors.append(abs(result.orbit.Z[0, 0] - linear_exact_x0(solver, p)[0]))
    observed = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert np.all(observed > order - 0.3), (errors, observed)


def test_decoupled_resonance_amplitude_against_harmonic_balance():
    """At linear resonance, Theta ~ sqrt(3 pi K_f1 Theta_e / (8 C_a omega^2)) (c_eq = 8/(3 pi) C_a omega Theta)."""
    solver = OrbitSolver(DECOUPLED, Mesh(60, 3, "radau"))
    p0 = params(K_f2=0.0)
    J = solver.model.derived_values(p0)["J_flap"]
    omega = np.sqrt(0.008 / J)
    p = params(K_f2=0.0, omega_e=omega)
    C_a = solver.model.derived_values(p)["C_a"]
    estimate = np.sqrt(3 * np.pi * 0.008 * (30 * np.pi / 180) / (8 * C_a * omega ** 2))
    result = solver.solve(p)
    assert result.success, result.message
    assert result.metrics["stroke_amplitude"] == pytest.approx(estimate, rel=0.03)
    theta, _ = harmonic_balance(solver.model, p)          # the iterated one-harmonic balance
    assert abs(theta) == pytest.approx(estimate, rel=1e-3)


def test_decoupled_hardening_against_harmonic_balance():
    """With the cubic spring, the one-harmonic balance (equivalent stiffness K1 + 3/4 K2 U^2) predicts the amplitude."""
    solver = OrbitSolver(DECOUPLED, Mesh(60, 3, "radau"))
    for hz in (8.0, 10.0, 12.0):
        p = params(K_f2=0.004, omega_e=2 * np.pi * hz)
        result = solver.solve(p)
        assert result.success, result.message
        theta, _ = harmonic_balance(solver.model, p)
        assert result.metrics["stroke_amplitude"] == pytest.approx(abs(theta), rel=0.05), hz


def test_decoupled_fine_mesh_matches_cvodes_steady_state():
    """x(0) within 1e-4 of the CVODES steady state (scaled state) at a fine mesh; metrics to 1e-4."""
    solver = OrbitSolver(DECOUPLED, Mesh(200, 4, "radau"))
    p = params()
    result = solver.solve(p)
    reference = reference_steady_state(solver, p, tol=1e-9)
    assert reference.success, reference.message
    assert np.max(np.abs(result.orbit.Z[:, 0] - reference.initial_state)) < 1e-4
    assert result.metrics["mean_lift"] == pytest.approx(reference.means["lift"], rel=1e-4)
    assert result.metrics["aero_power"] == pytest.approx(reference.means["aero_power"], rel=1e-4)
    assert result.periodicity_residual < 1e-6
    assert result.stable and np.all(np.abs(result.floquet_multipliers) < 1)


def test_energy_balance_decoupled():
    solver = OrbitSolver(DECOUPLED, Mesh(60, 3, "radau"))
    result = solver.solve(params())
    m = result.metrics
    assert abs(m["input_power"] - m["aero_power"] - m["damping_power"]) < 1e-3 * m["input_power"]
    assert abs(result.energy_balance_error) < 1e-3


def test_warm_start_reuses_the_built_solver():
    solver = OrbitSolver(DECOUPLED, Mesh(60, 3, "radau"))
    first = solver.solve(params())
    second = solver.solve(params(omega_e=2 * np.pi * 10.2), warm=first.orbit)
    assert second.success and second.solver["start"] == "warm start (Newton)"
    assert second.solver["method"] == "newton" and second.solver["iterations"] <= 6
    cold = solver.solve(params(omega_e=2 * np.pi * 10.2))
    np.testing.assert_allclose(second.orbit.Z, cold.orbit.Z, atol=1e-7)


def test_failure_is_a_result_not_an_exception():
    """Without fallbacks, IPOPT's failure is the result; with them, shooting on the cycle map finds the
    orbit (the one IPOPT finds with its full budget, to the collocation's accuracy)."""
    solver = OrbitSolver(DECOUPLED, Mesh(60, 3, "radau"), ipopt={"max_iter": 1})
    result = solver.solve(params(), fallbacks=False)
    assert not result.success
    assert result.status == "not_converged"
    assert result.solver["method"] == "ipopt" and result.solver["status"] == "Maximum_Iterations_Exceeded"
    shot = solver.solve(params())
    assert shot.success and shot.solver["method"] == "shooting" and shot.periodicity_residual < 1e-6
    assert shot.solver["meshes"] == ["60 intervals: not_converged", "shooting: verified"]
    full = OrbitSolver(DECOUPLED, Mesh(60, 3, "radau")).solve(params())
    assert full.solver["method"] == "ipopt"
    for key in ("stroke_amplitude", "mean_lift", "aero_power"):
        assert shot.metrics[key] == pytest.approx(full.metrics[key], rel=1e-6)


def test_full_model_warm_re_solve_matches_its_own_cold_solve_and_cvodes():
    """Case A at 10.05 Hz, warm from the 10 Hz orbit, against CVODES time-marching. On the previous
    orbit's mesh the condensed Newton's basin is about +-0.02 Hz (the lock's contacts move across
    nodes); on its event mesh (the contacts' phases unknowns) Newton converges at 9.9-10.2 Hz
    (measured), and 10.05 Hz is Newton's there."""
    solver = OrbitSolver(ModelStructure(), Mesh(300, 3, "radau"))
    first = solver.solve(params())
    assert first.success, first.message
    for f in (10.005, 10.05):
        p = params(omega_e=2 * np.pi * f)
        warm = solver.solve(p, warm=first.orbit)
        assert warm.success and warm.solver["start"] == "warm start (Newton)", warm.solver["attempts"]
        assert warm.solver["mesh"] == "event mesh"
        assert warm.solver["attempts"][0].startswith("event mesh (Newton): Newton_Converged")
    reference = reference_steady_state(solver, p, tol=1e-8, max_cycles=400)
    assert warm.metrics["mean_lift"] == pytest.approx(reference.means["lift"], rel=5e-3)
    assert warm.metrics["aero_power"] == pytest.approx(reference.means["aero_power"], rel=5e-3)
    # 10 -> 11 Hz adds contacts: Newton from the old orbit diverges on either mesh; from a seed
    # re-simulated from its x(0), on a mesh adapted to the seed, Newton converges (IPOPT would too)
    far_p = params(omega_e=2 * np.pi * 11.0)
    far = solver.solve(far_p, warm=first.orbit)
    assert far.success, far.message
    assert far.solver["attempts"][0].startswith("event mesh (Newton): Newton_Diverged")
    assert far.solver["attempts"][1].startswith("Newton: Newton_Diverged")
    assert far.solver["attempts"][2].startswith("adapted (Newton): Newton_Converged")
    assert far.solver["start"].startswith("warm start re-seeded")
    reference = reference_steady_state(solver, far_p, tol=1e-8, max_cycles=400)
    assert far.metrics["mean_lift"] == pytest.approx(reference.means["lift"], rel=5e-3)
    # without the last fallbacks (a sweep's repair of one point): at 10.5 Hz neither Newton nor IPOPT
    # converges from either seed (CVODES at 1e-5, then 1e-7) on the given mesh, and no perturbed mesh
    # is tried
    short = solver.solve(params(omega_e=2 * np.pi * 10.5), warm=first.orbit, widths=first.orbit.widths,
                         fallbacks=False)
    assert not short.success and short.status == "not_converged"
    assert [a.split(":")[0] for a in short.solver["attempts"]] == (
        ["event mesh (Newton)", "Newton"] + ["warm mesh (Newton)", "warm mesh"] * 2)


def test_ipopt_alone_solves_the_same_collocation_equations():
    """solver: ipopt (no condensed Newton): case A's cold and warm solves are IPOPT's, and they end
    on the orbits Newton finds (the same equations on the same meshes)."""
    default = OrbitSolver(ModelStructure(), Mesh(300, 3, "radau"))
    alone = OrbitSolver(ModelStructure(), Mesh(300, 3, "radau"), newton=False)
    cold_newton, cold_ipopt = default.solve(params()), alone.solve(params())
    near = params(omega_e=2 * np.pi * 10.05)
    pairs = [(cold_newton, cold_ipopt),
             (default.solve(near, warm=cold_newton.orbit), alone.solve(near, warm=cold_ipopt.orbit))]
    for a, b in pairs:
        assert a.success and b.success, (a.solver["attempts"], b.solver["attempts"])
        assert b.solver["method"] == "ipopt" and not any("Newton" in t for t in b.solver["attempts"])
        assert b.metrics["mean_lift"] == pytest.approx(a.metrics["mean_lift"], rel=2e-3)
        assert b.metrics["aero_power"] == pytest.approx(a.metrics["aero_power"], rel=2e-3)
    assert cold_newton.solver["method"] == "newton"
    np.testing.assert_allclose(cold_ipopt.orbit.Z, cold_newton.orbit.Z, atol=1e-7)      # same seed and mesh


def test_compiled_integrator_matches_the_virtual_machine():
    """The CVODES cycle map, its quadratures and the monodromy with the compiled right-hand sides
    (and the approximate Newton matrix of the variational equations) against CasADi's virtual
    machine with its exact Jacobians, on case A's lock contacts."""
    model = ThoraxModel(ModelStructure())
    compiled_rhs, virtual_machine = CycleIntegrator(model, tol=1e-10), CycleIntegrator(model, tol=1e-10, jit=False)
    z0, p = np.array([0.81, -1.13, 0.83, -0.13]), params()
    (z1, means1), (z2, means2) = (i.cycle(z0, p, means=True) for i in (compiled_rhs, virtual_machine))
    np.testing.assert_allclose(z1, z2, atol=1e-7)
    assert means1 and means1.keys() == means2.keys()
    for name in means1:
        assert means1[name] == pytest.approx(means2[name], rel=1e-6)
    np.testing.assert_allclose(compiled_rhs.cycle(z0, p)[0], z1, atol=1e-6)     # no quadratures: other steps
    mu1, mu2 = (np.sort(np.abs(np.linalg.eigvals(i.monodromy(z0, p)))) for i in (compiled_rhs, virtual_machine))
    np.testing.assert_allclose(mu1, mu2, rtol=1e-3)


def test_orbit_nlp_jacobian_from_compiled_intervals_matches_casadi():
    """The constraint Jacobian handed to IPOPT (compiled interval Jacobians, scattered) against
    CasADi's own Jacobian of the same constraints."""
    solver = OrbitSolver(ModelStructure(), Mesh(40, 3, "radau"))
    tr = solver.transcription
    jac_g = tr.constraint_jacobian()
    rng = np.random.default_rng(3)
    w = rng.normal(size=tr.w.numel())
    P = np.concatenate([params(), 2 * np.pi * rng.uniform(0.5, 1.5, 40) / 40])
    g, J = jac_g(w, P)
    reference = ca.Function("reference", [tr.w, ca.vertcat(tr.p, tr.h)], [tr.g, ca.jacobian(tr.g, tr.w)])
    g_ref, J_ref = reference(w, P)
    assert J.sparsity() == J_ref.sparsity()
    np.testing.assert_allclose(np.asarray(J.nonzeros()), np.asarray(J_ref.nonzeros()), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(np.asarray(g), np.asarray(g_ref), atol=1e-12)


def test_verification_on_two_threads_matches_serial(monkeypatch):
    """The CVODES residual and monodromy computed concurrently (machine_code.concurrently) equal the
    serial ones exactly."""
    solver = OrbitSolver(DECOUPLED, Mesh(60, 3, "radau"))
    result = solver.solve(params())
    monkeypatch.setattr(machine_code, "THREADS", 2)
    threaded = solver.result_of(result.orbit, {})
    assert threaded.periodicity_residual == result.periodicity_residual
    np.testing.assert_array_equal(threaded.floquet_multipliers, result.floquet_multipliers)
