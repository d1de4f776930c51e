"""Event meshes (`events`) against independent references.

* Contact detection from node states against the analytic crossings of a sine.
* The event mesh's widths and their derivatives (`coupling`) against finite differences.
* The condensed Newton step and tangent with the events' phases unknown against a dense solve
  of the CasADi Jacobian of the collocation equations, the widths a function of the phases.
"""
import casadi as ca
import numpy as np
import pytest

from thorax_ocp.collocation import TWO_PI, Mesh, Transcription
from thorax_ocp.newton import PeriodicNewton
from thorax_ocp.events import Alignment, EventMesh, contacts, stop_angle

from test_sweep import random_orbit_point


def test_contacts_of_a_sine_are_its_crossings_of_the_stops():
    """theta_r = A sin(tau) crosses +-theta_r* at arcsin(theta_r*/A) (and its mirror images); the
    node-based detection (linear between nodes) finds them to the mesh's interpolation error."""
    mesh = Mesh(400, 3, "radau")
    h = mesh.uniform()
    tau = mesh.node_phases(h)
    _, _, p, _, _, _ = random_orbit_point("delaware_case_a", mesh, seed=0)
    limit, A = stop_angle(p), 1.3
    Z = np.vstack([np.zeros_like(tau), A * np.sin(tau), np.zeros_like(tau), A * np.cos(tau)])
    found = contacts(mesh, Z, h, p)
    a = np.arcsin(limit / A)
    expected = [(a, np.pi - a, 1.0), (np.pi + a, TWO_PI - a, -1.0)]
    assert len(found) == 2
    for (t_in, t_out, sign, r_in, r_out), (e_in, e_out, e_sign) in zip(found, expected):
        assert sign == e_sign
        assert t_in == pytest.approx(e_in, abs=1e-4) and t_out == pytest.approx(e_out, abs=1e-4)
        assert r_in == pytest.approx(A * np.cos(e_in), abs=1e-3) and r_out == pytest.approx(A * np.cos(e_out), abs=1e-3)


def test_event_mesh_widths_and_their_derivatives():
    """The pinned edges sit at the events, the widths sum to 2 pi, and the coupling's dh_k/de and
    dt_k/de (t_k the interval's start) match central differences of the widths."""
    rng = np.random.default_rng(3)
    base = np.full(20, TWO_PI / 20) * (1 + 0.3 * rng.uniform(-1, 1, 20))
    base *= TWO_PI / base.sum()
    edges, phases = np.array([4, 9, 15]), np.array([1.3, 2.9, 4.8])
    mesh, h = EventMesh.pinned(base, edges, phases, [1, -1, 1])
    at = np.concatenate([[0.0], np.cumsum(h)])
    assert np.allclose(at[edges], phases) and at[-1] == pytest.approx(TWO_PI)
    lo, hi, coef = mesh.coupling
    step = 1e-6
    for i in range(phases.size):
        dp = np.zeros_like(phases)
        dp[i] = step
        dh = (mesh.widths(phases + dp) - mesh.widths(phases - dp)) / (2 * step)
        dt = np.concatenate([[0.0], np.cumsum(dh)[:-1]])
        model_dh = np.where(lo == i, coef[:, 0], 0.0) + np.where(hi == i, coef[:, 1], 0.0)
        model_dt = np.where(lo == i, coef[:, 2], 0.0) + np.where(hi == i, coef[:, 3], 0.0)
        assert np.allclose(model_dh, dh, atol=1e-8) and np.allclose(model_dt, dt, atol=1e-8)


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
