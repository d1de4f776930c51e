"""Event meshes (`event_meshes`) against independent references.

* Contact detection from node states against the analytic crossings of a sine.
* The event mesh's widths and their derivatives (`coupling`) against finite differences.

(The Newton step with the events' phases unknown: test_newton.py.)
"""
import numpy as np
import pytest
from test_newton import random_orbit_point

from thorax_ocp.orbit.collocation import TWO_PI, Mesh
from thorax_ocp.orbit.event_meshes import EventMesh, contacts, stop_angle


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
