"""The symbolic thorax model (model.py) against independent references.

Every numerical check compares `thorax_ocp.model` with a reference built here
from docs/model.md alone: a kinetic energy and Lagrange's equations for M and C, a
NumPy blade-element model with rigid-body point velocities and virtual power
for the aerodynamic forces, the energy balance for the whole right-hand side,
and NumPy re-implementations of the derived quantities. Nothing is compared
with earlier output of the code itself.

Conventions (docs/model.md §1): wing frame F_w = (x_w normal, y_w span, z_w toward
the leading edge); a wing point at span r, distance zeta behind the leading
edge sits at s = (0, r, -zeta); omega = (dth_f sin th_r, dth_r, dth_f cos th_r).
"""
from __future__ import annotations

import functools

import casadi as ca
import numpy as np
import pytest

from thorax_ocp.model.thorax import (
    OUTPUT_NAMES,
    PARAM_LAYOUT,
    ModelStructure,
    ThoraxModel,
    abs_eps,
    blade_elements,
    blade_forces,
    coriolis,
    derived_quantities,
    inertias,
    lock_arguments,
    lock_switches,
    lock_torque,
    mass_matrix,
    normal_coefficient,
    plus_eps,
    sign_eps,
    step_eps,
)

DEG = np.pi / 180

#: Reference parameters, docs/model.md §8 case A (angles in rad).
CASE_A = dict(
    rho=1.2, span=0.13, chord=0.02,
    Jx=1.516e-6, Jy=1.6e-8, Jz=1.5e-6, Jyz=7.2e-8,
    m_pt=0.0, r_pt=0.0, zeta_pt=0.0, delta_Jy=1.0, delta_Jyz=1.0,
    K_f1=0.008, K_f2=0.001, K_r1=1e-4, K_r2=5e-5, K_r3=0.2, mu_r=2e-7,
    alpha_star=25 * DEG, v_point=0.75, p_cp=0.5, kappa=1.0,
    Theta_e=30 * DEG, omega_e=2 * np.pi * 10, eps_theta=1e-3, eps_V=1e-3,
    L_ground=1.0, L_crank=1.0, L_coupler=1.0, L_rocker=1.0,     # the four-bar's links: unused by the cosine
)
#: Case B: the pterostigma of §8 (0.05 g at r = R, zeta = 0); a variant with zeta > 0
#: exercises the product-of-inertia increment.
CASE_B = {**CASE_A, "m_pt": 5e-5, "r_pt": 0.13, "zeta_pt": 0.0}
CASE_B_OFFSET = {**CASE_A, "m_pt": 5e-5, "r_pt": 0.11, "zeta_pt": 0.006}


def params(base=CASE_A, **overrides) -> np.ndarray:
    return PARAM_LAYOUT.pack({**base, **overrides})


@functools.lru_cache(maxsize=None)
def model(**structure) -> ThoraxModel:
    return ThoraxModel(ModelStructure(**structure))


def out(m: ThoraxModel, z, tau, p) -> dict[str, float]:
    y = np.asarray(m.outputs(z, tau, p)).ravel()
    return dict(zip(OUTPUT_NAMES, y))


def rhs(m: ThoraxModel, z, tau, p) -> np.ndarray:
    return np.asarray(m.rhs(z, tau, p)).ravel()


def scaled_state(theta_f, theta_r, dtheta_f, dtheta_r, omega_e):
    return np.array([theta_f, theta_r, dtheta_f / omega_e, dtheta_r / omega_e])


def random_states(seed, n, rate=120.0):
    """Random (theta_f, theta_r, dtheta_f, dtheta_r, tau) in the flapping range."""
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield (rng.uniform(-1.5, 1.5), rng.uniform(-1.4, 1.4), rng.uniform(-rate, rate),
               rng.uniform(-rate, rate), rng.uniform(0, 2 * np.pi))


# ==========================================================================
# Independent references
# ==========================================================================
def c1_reference(law: str, alpha):
    """C_1(alpha) of docs/model.md §3, in NumPy."""
    alpha = np.asarray(alpha, dtype=float)
    if law == "dickinson1999":
        c_l = 0.225 + 1.58 * np.sin(2.13 * alpha - np.radians(7.2))
        c_d = 1.92 - 1.55 * np.cos(2.04 * alpha - np.radians(9.82))
        return c_l * np.cos(alpha) + c_d * np.sin(alpha)
    if law == "whitney2010":
        return 1.8 * np.sin(2 * alpha) * np.cos(alpha) + (1.9 - 1.5 * np.cos(2 * alpha)) * np.sin(alpha)
    if law == "khan2005":
        c_t = 7 * alpha / np.pi
        c_l = c_t * np.sin(2 * alpha)
        c_d = c_l * np.tan(alpha)
        return c_l * np.cos(alpha) + c_d * np.sin(alpha)
    if law == "sine":
        return 3.4 * np.sin(alpha)
    raise ValueError(law)


def point_mass_tensor(m, s):
    """Inertia tensor m (|s|^2 1 - s s^T) of a point mass at s about the origin."""
    s = np.asarray(s, dtype=float)
    return m * (s @ s * np.eye(3) - np.outer(s, s))


def wing_tensor(Jx, Jy, Jz, Jyz):
    """Inertia tensor of a planar wing in the x_w = 0 plane, about the base B.

    x = 0 on the wing, so the xy and xz products vanish. The yz entry is
    -sum m s_y s_z = +sum m r zeta = +J_yz for points at (0, r, -zeta)
    (checked against a point mass in `test_point_mass_tensor_sign`).
    """
    return ca.blockcat([[Jx, 0, 0], [0, Jy, Jyz], [0, Jyz, Jz]])


def omega_wing(theta_r, dtheta_f, dtheta_r, lib=ca):
    """Angular velocity of the wing in F_w (docs/model.md §1)."""
    if lib is ca:
        return ca.vertcat(dtheta_f * ca.sin(theta_r), dtheta_r, dtheta_f * ca.cos(theta_r))
    return np.array([dtheta_f * np.sin(theta_r), dtheta_r, dtheta_f * np.cos(theta_r)])


class Lagrangian:
    """M(q) and C(q, q̇) from T = ½ ωᵀ I ω (+ ½ m |ω × s|² of a point mass), by Lagrange.

    M = ∂²T/∂q̇², and with d/dt(∂T/∂q̇) = (∂²T/∂q̇∂q) q̇ + M q̈:
    C = jtimes(∂T/∂q̇, q, q̇) − ∂T/∂q.
    """

    def __init__(self):
        q, dq = ca.SX.sym("q", 2), ca.SX.sym("dq", 2)
        J = ca.SX.sym("J", 4)                 # wing Jx, Jy, Jz, Jyz
        pt = ca.SX.sym("pt", 3)               # point mass m, r, zeta
        w = omega_wing(q[1], dq[0], dq[1])
        s = ca.vertcat(0, pt[1], -pt[2])
        v = ca.cross(w, s)
        T = 0.5 * ca.dot(w, ca.mtimes(wing_tensor(J[0], J[1], J[2], J[3]), w)) + 0.5 * pt[0] * ca.dot(v, v)
        dT_ddq = ca.gradient(T, dq)
        M = ca.hessian(T, dq)[0]
        C = ca.jtimes(dT_ddq, q, dq) - ca.gradient(T, q)
        self.T = ca.Function("T", [q, dq, J, pt], [T])
        self.MC = ca.Function("MC", [q, dq, J, pt], [M, C])

    def __call__(self, theta_r, dtheta_f, dtheta_r, pd: dict):
        """M (2x2) and C (2,) for the wing of `pd` plus its pterostigma, delta scalings = 1."""
        assert pd["delta_Jy"] == 1 and pd["delta_Jyz"] == 1
        M, C = self.MC([0.0, theta_r], [dtheta_f, dtheta_r], [pd["Jx"], pd["Jy"], pd["Jz"], pd["Jyz"]],
                       [pd["m_pt"], pd["r_pt"], pd["zeta_pt"]])
        return np.asarray(M), np.asarray(C).ravel()


@functools.lru_cache(maxsize=None)
def lagrangian() -> Lagrangian:
    return Lagrangian()


def elements_reference(pd, n=10, shape="rectangular"):
    """Midpoints, widths and chords of n equal-width elements (docs/model.md §3, §8)."""
    R = pd["span"]
    dr = np.full(n, R / n)
    r = (np.arange(n) + 0.5) * R / n
    if shape == "rectangular":
        c = np.full(n, pd["chord"])
    elif shape == "elliptic":
        c = pd["chord"] * np.sqrt(1 - (r / R) ** 2)
    else:
        raise ValueError(shape)
    return r, dr, c


def aero_reference(pd, theta_r, dtheta_f, dtheta_r, law="dickinson1999", n=10):
    """Unsmoothed blade-element forces, generalized forces by virtual power, lift, drag.

    The velocity of the chord point (0, r_i, -v c_i) is ω × s in F_w; only its
    in-section components (x_w, z_w) enter, as in §3. Each force dF_i x̂_w acts
    at (0, r_i, -p c_i); Q_j = Σ dF_i x̂_w · ∂(ω × s_p,i)/∂q̇_j.
    """
    r, dr, c = elements_reference(pd, n)
    w = omega_wing(theta_r, dtheta_f, dtheta_r, np)
    w_f = omega_wing(theta_r, 1.0, 0.0, np)        # ∂ω/∂θ̇_f
    w_r = omega_wing(theta_r, 0.0, 1.0, np)        # ∂ω/∂θ̇_r
    dF = np.empty(n)
    Q = np.zeros(2)
    power = 0.0
    for i in range(n):
        s_v = np.array([0.0, r[i], -pd["v_point"] * c[i]])
        s_p = np.array([0.0, r[i], -pd["p_cp"] * c[i]])
        u = np.cross(w, s_v)
        v_x, v_z = u[0], u[2]
        alpha = np.arctan2(abs(v_x), abs(v_z))
        dF[i] = (-np.sign(v_x) * pd["kappa"] * c1_reference(law, alpha) * pd["rho"] / 2 * (v_x ** 2 + v_z ** 2)
                 * c[i] * dr[i])
        F = np.array([dF[i], 0.0, 0.0])
        Q += [F @ np.cross(w_f, s_p), F @ np.cross(w_r, s_p)]
        power += F @ np.cross(w, s_p)
    # lift = minus the component along the flap axis k (the "up" of §3);
    # drag = the component along y_w x k (horizontal, in the stroke direction).
    k = np.array([np.sin(theta_r), 0.0, np.cos(theta_r)])
    F_total = np.array([dF.sum(), 0.0, 0.0])
    return {"dF": dF, "Q_f": Q[0], "Q_r": Q[1], "power": -power,
            "lift": -F_total @ k, "drag": F_total @ np.cross([0.0, 1.0, 0.0], k),
            "min_speed": min(np.min(np.abs(-(pd["v_point"] * c * dtheta_r + r * dtheta_f * np.cos(theta_r)))),
                             np.min(np.abs(r * dtheta_f * np.sin(theta_r))))}


def lock_reference_smoothed(form, theta_r, pd):
    """τ_lock of docs/model.md §4 (smoothed) in NumPy."""
    ts, e, K = np.pi / 2 - pd["alpha_star"], pd["eps_theta"], pd["K_r3"]
    if form == "stop":
        plus = lambda x: 0.5 * (x + np.sqrt(x * x + e * e))
        return K * (plus(theta_r - ts) - plus(-theta_r - ts))
    step = lambda x: 0.5 * (1 + np.tanh(x / e))
    return K * theta_r * (step(theta_r - ts) + step(-theta_r - ts))


def generalized_spring_forces(pd, theta_f, theta_r, tau, form="stop"):
    """G = (G_f, G_r) of docs/model.md §2 with the smoothed lock of §4."""
    u = pd["Theta_e"] * np.cos(tau) - theta_f
    G_f = -pd["K_f1"] * u - pd["K_f2"] * u ** 3
    G_r = pd["K_r1"] * theta_r + pd["K_r2"] * theta_r ** 3 + lock_reference_smoothed(form, theta_r, pd)
    return np.array([G_f, G_r])


# ==========================================================================
# 1. Normal-force coefficient (§3 check values)
# ==========================================================================
@pytest.mark.parametrize("law, values", [
    ("dickinson1999", (1.274, 2.481, 3.461)),
    ("whitney2010", (1.344, 2.616, 3.400)),
    ("khan2005", (0.532, 2.475, 7.000)),
    ("sine", (1.163, 2.404, 3.400)),
])
def test_normal_coefficient_check_values(law, values):
    """C_1 at 20°, 45°, 90° equals the printed check values of docs/model.md §3 (±0.002)."""
    for angle, expected in zip((20, 45, 90), values):
        assert float(normal_coefficient(law, angle * DEG)) == pytest.approx(expected, abs=2e-3)


@pytest.mark.parametrize("law", ["dickinson1999", "whitney2010", "khan2005", "sine"])
def test_normal_coefficient_formula_and_symbolic(law):
    """C_1 equals the §3 formulas (khan2005 through C_T, C_L, C_D) on floats and on SX."""
    alpha = np.linspace(0.01, np.pi / 2 - 0.01, 23)
    a = ca.SX.sym("a")
    f = ca.Function("c1", [a], [normal_coefficient(law, a)])
    np.testing.assert_allclose([float(normal_coefficient(law, x)) for x in alpha], c1_reference(law, alpha),
                               rtol=1e-12)
    np.testing.assert_allclose(np.asarray(f(alpha.reshape(1, -1))).ravel(), c1_reference(law, alpha),
                               rtol=1e-12)
    with pytest.raises(ValueError):
        normal_coefficient("nope", 0.3)


# ==========================================================================
# 2. Mechanics: M and C from the kinetic energy; rhs = M⁻¹(Q − C − G)
# ==========================================================================
def test_point_mass_tensor_sign():
    """The yz entry of m(|s|²1 − ssᵀ) at s = (0, r, −ζ) is +m r ζ: the J_yz of §2 (∫ r ζ dm > 0)."""
    m, r, zeta = 2e-5, 0.1, 0.01
    I = point_mass_tensor(m, [0, r, -zeta])
    assert I[1, 2] == pytest.approx(m * r * zeta) and I[1, 2] > 0
    assert I[0, 1] == I[0, 2] == 0


def test_mass_and_coriolis_from_kinetic_energy():
    """mass_matrix and coriolis equal the Hessian of T and Lagrange's C at random states."""
    lag = lagrangian()
    rng = np.random.default_rng(1)
    for _ in range(20):
        pd = {**CASE_A, "Jx": rng.uniform(1e-6, 3e-6), "Jy": rng.uniform(1e-8, 5e-8),
              "Jz": rng.uniform(1e-6, 3e-6), "Jyz": rng.uniform(-1e-7, 1e-7)}
        theta_r, dtf, dtr = rng.uniform(-np.pi, np.pi), rng.uniform(-150, 150), rng.uniform(-150, 150)
        M_ref, C_ref = lag(theta_r, dtf, dtr, pd)
        J = {k: pd[k] for k in ("Jx", "Jy", "Jz", "Jyz")}
        m11, m12, m22 = (float(x) for x in mass_matrix(theta_r, J))
        c1, c2 = (float(x) for x in coriolis(theta_r, dtf, dtr, J))
        scale_m = np.abs(M_ref).max()
        np.testing.assert_allclose([[m11, m12], [m12, m22]], M_ref, rtol=1e-12, atol=1e-14 * scale_m)
        scale_c = np.abs(C_ref).max() + 1e-30
        np.testing.assert_allclose([c1, c2], C_ref, rtol=1e-10, atol=1e-12 * scale_c)


@pytest.mark.parametrize("case", ["mechanics", "springs", "everything"])
def test_rhs_equals_lagrange_equations(case):
    """Full rhs = (θ̇, M⁻¹(Q − C − G)/ω_e²) with M, C from T and G, Q from §2-3 in NumPy.

    mechanics: rho = 0 and K_r3 = 0 (only the smooth springs, damping, inertia);
    springs: plus the smoothed lock (§4); everything: plus aerodynamics (eps_V tiny
    so the unsmoothed NumPy aerodynamics is exact) and a pterostigma.
    """
    base = {"mechanics": {**CASE_A, "rho": 0.0, "K_r3": 0.0},
            "springs": {**CASE_A, "rho": 0.0},
            "everything": {**CASE_B_OFFSET, "eps_V": 1e-12}}[case]
    m = model()
    lag = lagrangian()
    w = base["omega_e"]
    for theta_f, theta_r, dtf, dtr, tau in random_states(2, 25):
        p = params(base)
        M, C = lag(theta_r, dtf, dtr, base)
        Q = np.array([0.0, -base["mu_r"] * dtr])
        if base["rho"] > 0:
            a = aero_reference(base, theta_r, dtf, dtr)
            Q += [a["Q_f"], a["Q_r"]]
        G = generalized_spring_forces(base, theta_f, theta_r, tau)
        ddq = np.linalg.solve(M, Q - C - G)
        dz = rhs(m, scaled_state(theta_f, theta_r, dtf, dtr, w), tau, p)
        np.testing.assert_allclose(dz[:2], [dtf / w, dtr / w], rtol=1e-14)
        np.testing.assert_allclose(dz[2:] * w ** 2, ddq, rtol=1e-8, atol=1e-10 * np.abs(ddq).max())


# ==========================================================================
# 3. Pterostigma
# ==========================================================================
@pytest.mark.parametrize("pd", [CASE_B, CASE_B_OFFSET], ids=["case_b", "offset"])
def test_pterostigma_inertia_increments(pd):
    """inertias() adds the point-mass tensor of s = (0, r, −ζ): ΔJ_x, ΔJ_y, ΔJ_z diagonal, ΔJ_yz = yz entry."""
    I = point_mass_tensor(pd["m_pt"], [0, pd["r_pt"], -pd["zeta_pt"]])
    J = inertias(pd)
    assert J["Jx"] - pd["Jx"] == pytest.approx(I[0, 0], rel=1e-12)
    assert J["Jy"] - pd["Jy"] == pytest.approx(I[1, 1], rel=1e-12, abs=1e-30)
    assert J["Jz"] - pd["Jz"] == pytest.approx(I[2, 2], rel=1e-12)
    assert J["Jyz"] - pd["Jyz"] == pytest.approx(I[1, 2], rel=1e-12, abs=1e-30)


def test_pterostigma_design_scalings():
    """J_y = δJ_y (J_y + m ζ²), J_yz = δJ_yz (J_yz + m r ζ) (§7, nominal = wing + pterostigma); J_x, J_z unscaled."""
    pd = {**CASE_B_OFFSET, "delta_Jy": 1.7, "delta_Jyz": 0.6}
    I = point_mass_tensor(pd["m_pt"], [0, pd["r_pt"], -pd["zeta_pt"]])
    J = inertias(pd)
    assert J["Jy"] == pytest.approx(1.7 * (pd["Jy"] + I[1, 1]), rel=1e-12)
    assert J["Jyz"] == pytest.approx(0.6 * (pd["Jyz"] + I[1, 2]), rel=1e-12)
    assert J["Jx"] == pytest.approx(pd["Jx"] + I[0, 0], rel=1e-12)
    assert J["Jz"] == pytest.approx(pd["Jz"] + I[2, 2], rel=1e-12)


@pytest.mark.parametrize("pd", [CASE_B, CASE_B_OFFSET], ids=["case_b", "offset"])
def test_pterostigma_mass_matrix_from_kinetic_energy(pd):
    """The model's M and C with a pterostigma equal those of T_wing + ½ m |ω × s|²."""
    lag = lagrangian()
    J = inertias(pd)
    for _, theta_r, dtf, dtr, _ in random_states(3, 10):
        M_ref, C_ref = lag(theta_r, dtf, dtr, pd)
        m11, m12, m22 = (float(x) for x in mass_matrix(theta_r, J))
        c1, c2 = (float(x) for x in coriolis(theta_r, dtf, dtr, J))
        np.testing.assert_allclose([[m11, m12], [m12, m22]], M_ref, rtol=1e-12, atol=1e-20)
        np.testing.assert_allclose([c1, c2], C_ref, rtol=1e-9, atol=1e-12 * np.abs(C_ref).max())


# ==========================================================================
# 4. Aerodynamics by virtual power
# ==========================================================================
def _aero_comparison(pd, law, rtol, min_speed, seed, n_states=25):
    """Compare dF_i, Q_f, Q_r, aero power, lift and drag with `aero_reference`.

    Springs and damping are off, so the model's rhs gives q̈ = M⁻¹(Q − C) and
    Q_model = M q̈ + C with M, C from the kinetic energy (Lagrangian).
    """
    st = ModelStructure(normal_coefficient=law)
    m = model(normal_coefficient=law)
    quiet = {**pd, "K_f1": 0.0, "K_f2": 0.0, "K_r1": 0.0, "K_r2": 0.0, "K_r3": 0.0, "mu_r": 0.0}
    p = params(quiet)
    w = quiet["omega_e"]
    lag = lagrangian()
    checked = 0
    for theta_f, theta_r, dtf, dtr, tau in random_states(seed, 200, rate=150.0):
        ref = aero_reference(quiet, theta_r, dtf, dtr, law)
        if ref["min_speed"] < min_speed:
            continue                     # the smoothing matters there; see the eps test
        checked += 1
        dF, _, _ = blade_forces(st, quiet, theta_r, dtf, dtr)
        np.testing.assert_allclose(np.asarray(dF).ravel(), ref["dF"], rtol=rtol)
        dz = rhs(m, scaled_state(theta_f, theta_r, dtf, dtr, w), tau, p)
        M, C = lag(theta_r, dtf, dtr, quiet)
        Q_model = M @ (dz[2:] * w ** 2) + C
        scale = abs(ref["Q_f"]) + abs(ref["Q_r"])
        assert Q_model[0] == pytest.approx(ref["Q_f"], rel=rtol, abs=1e-6 * scale)
        assert Q_model[1] == pytest.approx(ref["Q_r"], rel=rtol, abs=1e-6 * scale)
        y = out(m, scaled_state(theta_f, theta_r, dtf, dtr, w), tau, p)
        pscale = abs(ref["Q_f"] * dtf) + abs(ref["Q_r"] * dtr)
        assert y["aero_power"] == pytest.approx(ref["power"], rel=rtol, abs=rtol * pscale)
        assert y["aero_power"] == pytest.approx(-(ref["Q_f"] * dtf + ref["Q_r"] * dtr), rel=rtol,
                                                abs=rtol * pscale)
        fscale = np.abs(ref["dF"]).sum()
        assert y["lift"] == pytest.approx(ref["lift"], rel=rtol, abs=rtol * fscale)
        assert y["drag"] == pytest.approx(ref["drag"], rel=rtol, abs=rtol * fscale)
        if checked == n_states:
            break
    assert checked == n_states


@pytest.mark.parametrize("law", ["dickinson1999", "whitney2010", "khan2005", "sine"])
def test_aero_virtual_power_sharp(law):
    """With eps_V = 1e-12 the model's aerodynamics equals the unsmoothed reference to 1e-9."""
    _aero_comparison({**CASE_B_OFFSET, "eps_V": 1e-12}, law, rtol=1e-9, min_speed=1e-6, seed=4)


def test_aero_virtual_power_default_smoothing():
    """With eps_V = 1e-3, states whose section speeds are all ≥ 0.05 m/s ≫ eps_V agree to 1e-3."""
    _aero_comparison(CASE_A, "dickinson1999", rtol=1e-3, min_speed=0.05, seed=5)


def test_aero_force_scale_against_reference():
    """kappa = 2.5 (aero.force_scale): dF_i, Q_f, Q_r, aero power, lift and drag against the
    unsmoothed reference with kappa on every element force (docs/model.md §3)."""
    _aero_comparison({**CASE_B_OFFSET, "eps_V": 1e-12, "kappa": 2.5}, "dickinson1999", rtol=1e-9,
                     min_speed=1e-6, seed=7)


def test_force_scale_doubles_aerodynamic_forces():
    """At fixed states, kappa = 2 doubles the aerodynamic generalized forces Q = M q̈ + C (springs
    and damping off), the aero power, lift and drag, in the full and in the decoupled model."""
    quiet = {**CASE_A, "K_f1": 0.0, "K_f2": 0.0, "K_r1": 0.0, "K_r2": 0.0, "K_r3": 0.0, "mu_r": 0.0}
    full, dec = model(), model(kind="decoupled")
    lag = lagrangian()
    w = quiet["omega_e"]
    p1, p2 = params(quiet), params(quiet, kappa=2.0)
    for theta_f, theta_r, dtf, dtr, tau in random_states(8, 10, rate=150.0):
        z = scaled_state(theta_f, theta_r, dtf, dtr, w)
        M, C = lag(theta_r, dtf, dtr, quiet)
        Q1, Q2 = (M @ (rhs(full, z, tau, p)[2:] * w ** 2) + C for p in (p1, p2))
        scale = np.abs(Q1).sum()
        np.testing.assert_allclose(Q2, 2 * Q1, rtol=1e-9, atol=1e-12 * scale)
        y1, y2 = out(full, z, tau, p1), out(full, z, tau, p2)
        for key in ("lift", "drag", "aero_power"):
            assert y2[key] == pytest.approx(2 * y1[key], rel=1e-12, abs=1e-18), key
        zd = np.array([theta_f, dtf / w])
        d1, d2 = out(dec, zd, tau, p1), out(dec, zd, tau, p2)
        for key in ("lift", "drag", "aero_power"):
            assert d2[key] == pytest.approx(2 * d1[key], rel=1e-12, abs=1e-18), key
        # eq. (4) without springs: J dθ̈_f = -C_a θ̇_f |θ̇_f|, so the acceleration doubles too
        assert rhs(dec, zd, tau, p2)[1] == pytest.approx(2 * rhs(dec, zd, tau, p1)[1], rel=1e-12)


def test_aero_power_absorbed_by_air():
    """Aero power ≥ 0 (quasi-steady forces oppose the section velocity) at random states."""
    m = model()
    p = params(CASE_A)
    for theta_f, theta_r, dtf, dtr, tau in random_states(6, 30):
        y = out(m, scaled_state(theta_f, theta_r, dtf, dtr, CASE_A["omega_e"]), tau, p)
        assert y["aero_power"] >= -1e-12


# ==========================================================================
# 5. Decoupled model = full model with the wing held at ±θ_r*
# ==========================================================================
LOCKED_RATES = (-140.0, -60.0, -7.0, 9.0, 55.0, 130.0)


def _locked_state(pd, theta_f, dtf):
    ts = np.pi / 2 - pd["alpha_star"]
    return scaled_state(theta_f, -ts * np.sign(dtf), dtf, 0.0, pd["omega_e"])


@pytest.mark.parametrize("pd, rtol", [
    ({**CASE_A, "eps_V": 1e-12}, 1e-10),
    (CASE_A, 1e-4),                      # default eps_V: slow inner sections are smoothed
    (CASE_B_OFFSET, 1e-4),
    ({**CASE_A, "eps_V": 1e-12, "kappa": 1.7}, 1e-10),
], ids=["case_a_sharp", "case_a", "case_b_offset", "case_a_kappa"])
def test_locked_full_flap_torque_is_quadratic_damping(pd, rtol):
    """At θ_r = −θ_r* sign θ̇_f, θ̇_r = 0: Q_f = −aero_power/θ̇_f = −C_a θ̇_f|θ̇_f|.

    C_a is recomputed here as κ C_1(α*) (ρ/2) sin α* Σ r_i³ c_i dr_i and also read from
    derived_quantities.
    """
    m = model()
    p = params(pd)
    r, dr, c = elements_reference(pd)
    C_a = pd["kappa"] * c1_reference("dickinson1999", pd["alpha_star"]) * pd["rho"] / 2 * np.sin(pd["alpha_star"]) \
        * np.sum(r ** 3 * c * dr)
    assert m.derived_values(p)["C_a"] == pytest.approx(C_a, rel=1e-12)
    for dtf in LOCKED_RATES:
        y = out(m, _locked_state(pd, 0.3, dtf), 1.0, p)
        Q_f = -y["aero_power"] / dtf
        assert Q_f == pytest.approx(-C_a * dtf * abs(dtf), rel=rtol)


@pytest.mark.parametrize("pd, rtol", [
    ({**CASE_A, "eps_V": 1e-12}, 1e-10),
    ({**CASE_B_OFFSET, "eps_V": 1e-12}, 1e-10),
    (CASE_B_OFFSET, 1e-4),               # default eps_V smooths the slow inner sections slightly
], ids=["case_a_sharp", "case_b_offset_sharp", "case_b_offset"])
def test_decoupled_equals_held_full_model(pd, rtol):
    """Decoupled θ̈_f (eq. 4) = the full model's flap acceleration with the wing held.

    Holding θ_r at −θ_r* sign θ̇_f (θ̇_r = θ̈_r = 0) leaves M_11 θ̈_f = Q_f + τ_e,
    M_11 = sin²θ_r* J_x + cos²θ_r* J_z from the kinetic energy. Compared:
    (a) J_yz = 0 (M diagonal): the unconstrained full rhs[2] equals the decoupled rhs[1];
    (b) J_yz ≠ 0: the decoupled rhs[1] equals (Q_f + τ_e)/M_11 with Q_f, τ_e
        from the full model's outputs, M_11 from T.
    Lift, drag, aero and input power and θ_r of both models agree at the locked state.
    """
    full, dec = model(), model(kind="decoupled")
    lag = lagrangian()
    w = pd["omega_e"]
    ts = np.pi / 2 - pd["alpha_star"]
    for jyz_zero in (True, False):
        base = {**pd, "Jyz": 0.0} if jyz_zero else pd
        if jyz_zero and base["zeta_pt"] != 0:
            base = {**base, "zeta_pt": 0.0}
        p = params(base)
        for theta_f, tau, dtf in zip(np.linspace(-1, 1, 6), np.linspace(0.1, 6, 6), LOCKED_RATES):
            z_full = _locked_state(base, theta_f, dtf)
            z_dec = np.array([theta_f, dtf / w])
            dz_dec = rhs(dec, z_dec, tau, p)
            y_full, y_dec = out(full, z_full, tau, p), out(dec, z_dec, tau, p)
            assert dz_dec[0] == pytest.approx(dtf / w, rel=1e-14)
            if jyz_zero:
                dz_full = rhs(full, z_full, tau, p)
                assert dz_dec[1] == pytest.approx(dz_full[2], rel=rtol)
            M, _ = lag(-ts * np.sign(dtf), dtf, 0.0, base)
            held = (-y_full["aero_power"] / dtf + y_full["flap_torque"]) / M[0, 0]
            assert dz_dec[1] * w ** 2 == pytest.approx(held, rel=rtol)
            for key in ("lift", "drag", "aero_power", "input_power", "flap_torque", "theta_r", "theta_e"):
                assert y_dec[key] == pytest.approx(y_full[key], rel=rtol, abs=1e-15), key
            assert y_dec["dtheta_r"] == 0 and y_dec["damping_power"] == 0
            assert y_dec["lift"] > 0


def test_decoupled_flap_inertia():
    """derived J_flap = sin²θ_r* J_x + cos²θ_r* J_z = M_11(θ_r*) from T (pterostigma included)."""
    pd = CASE_B_OFFSET
    ts = np.pi / 2 - pd["alpha_star"]
    M, _ = lagrangian()(ts, 1.0, 0.0, pd)
    d = model().derived_values(params(pd))
    assert d["J_flap"] == pytest.approx(M[0, 0], rel=1e-12)
    assert d["theta_r_star"] == pytest.approx(ts, rel=1e-15)


# ==========================================================================
# 6. Smoothing (§4) and the lock torque (§2)
# ==========================================================================
def _grid(f, x, eps):
    return np.array([float(f(xi, eps)) for xi in x])


def test_smoothing_functions_converge():
    """abs_eps, sign_eps, plus_eps, step_eps → |x|, sign, max(x, 0), Heaviside as eps → 0.

    Bounds: 0 ≤ abs_eps − |x| ≤ eps, 0 ≤ plus_eps − x₊ ≤ eps/2 everywhere;
    sign and step converge away from 0 (|x| ≥ 0.01).
    """
    x = np.concatenate([np.linspace(-2, 2, 81), [-1e-2, 1e-2, 0.0]])
    far = np.abs(x) >= 1e-2
    previous = None
    for eps in (1e-1, 1e-2, 1e-3, 1e-5, 1e-8):
        e_abs = _grid(abs_eps, x, eps) - np.abs(x)
        e_plus = _grid(plus_eps, x, eps) - np.maximum(x, 0)
        e_sign = np.abs(_grid(sign_eps, x, eps) - np.sign(x))[far]
        e_step = np.abs(_grid(step_eps, x, eps) - np.heaviside(x, 0.5))[far]
        assert np.all(e_abs >= -1e-15) and np.all(e_abs <= eps * (1 + 1e-12))
        assert np.all(e_plus >= -1e-15) and np.all(e_plus <= eps / 2 * (1 + 1e-12))
        errors = np.array([e_abs.max(), e_plus.max(), e_sign.max(), e_step.max()])
        if previous is not None:
            assert np.all(errors <= previous + 1e-15)
        previous = errors
    assert previous.max() <= 1e-8 * (1 + 1e-9)
    assert float(sign_eps(0.0, 1e-3)) == 0 and float(step_eps(0.0, 1e-3)) == 0.5


def _lock(form, theta_r, pd):
    st = ModelStructure(lock_form=form)
    sw = lock_switches(st, lock_arguments(theta_r, pd["alpha_star"]), pd["eps_theta"])
    return float(lock_torque(st, theta_r, sw, pd["K_r3"]))


@pytest.mark.parametrize("form", ["stop", "paper"])
def test_lock_torque_definition_away_from_threshold(form):
    """τ_lock equals its §2 definition where ||θ_r| − θ_r*| ≥ 0.05 ≫ eps_theta = 1e-3.

    stop: K_r3 (|θ_r| − θ_r*)₊ sign θ_r; paper: K_r3 θ_r for |θ_r| ≥ θ_r*, else 0.
    Error bounds: stop K eps²/(4·0.05); paper saturated tanh.
    """
    pd = CASE_A
    K, ts = pd["K_r3"], np.pi / 2 - pd["alpha_star"]
    theta = np.linspace(-np.pi / 2, np.pi / 2, 301)
    theta = theta[np.abs(np.abs(theta) - ts) >= 0.05]
    for th in theta:
        if form == "stop":
            expected = K * max(abs(th) - ts, 0.0) * np.sign(th)
        else:
            expected = K * th if abs(th) >= ts else 0.0
        assert _lock(form, th, pd) == pytest.approx(expected, abs=K * 1e-5)


def test_lock_torque_smoothed_forms_and_threshold():
    """§4 smoothed formulas everywhere; stop is continuous, paper jumps by K_r3 θ_r* (tiny eps)."""
    pd = CASE_A
    ts = np.pi / 2 - pd["alpha_star"]
    for form in ("stop", "paper"):
        for th in np.linspace(-1.5, 1.5, 61) + 1e-3:
            assert _lock(form, th, pd) == pytest.approx(lock_reference_smoothed(form, th, pd), rel=1e-12,
                                                        abs=1e-18)
    sharp = {**pd, "eps_theta": 1e-9}
    h = 1e-6
    assert abs(_lock("stop", ts + h, sharp) - _lock("stop", ts - h, sharp)) < 1e-5
    jump = _lock("paper", ts + h, sharp) - _lock("paper", ts - h, sharp)
    assert jump == pytest.approx(pd["K_r3"] * ts, rel=1e-4)
    assert _lock("paper", -ts - h, sharp) == pytest.approx(-pd["K_r3"] * ts, rel=1e-4)


# ==========================================================================
# 7. Pointwise energy identity d/dt(T + V_f + V_r) = τ_e θ̇_e − P_aero − P_damp
# ==========================================================================
def _plus_antiderivative(x, eps):
    """P with P' = plus_eps: x²/4 + (x √(x²+ε²) + ε² asinh(x/ε))/4."""
    return x ** 2 / 4 + (x * ca.sqrt(x ** 2 + eps ** 2) + eps ** 2 * ca.asinh(x / eps)) / 4


@functools.lru_cache(maxsize=None)
def _energy_rate(form: str):
    """(dE/dt, τ_e θ̇_e − P_aero − P_damp) as a Function of z, tau and the parameters.

    E = T(q, q̇) + V_f(θ_e(t) − θ_f) + V_r(θ_r), with T from the wing tensor plus the
    point mass, V_f = K1 u²/2 + K2 u⁴/4, V_r = K_r1 θ²/2 + K_r2 θ⁴/4 + V_lock:
    stop: K_r3 (P(θ − θ*) + P(−θ − θ*)), the exact potential of the smoothed stop;
    paper: K_r3 (θ² − θ*²)/2 for |θ| > θ* (exact when eps_theta → 0 and |θ| ≠ θ*).
    dE/dt = ω_e (∂E/∂z · dz/dτ + ∂E/∂τ).
    """
    z, tau = ca.SX.sym("z", 4), ca.SX.sym("tau")
    p = ca.SX.sym("p", PARAM_LAYOUT.size)
    q = PARAM_LAYOUT.unpack(p)
    w = q["omega_e"]
    th_f, th_r, dth_f, dth_r = z[0], z[1], w * z[2], w * z[3]
    om = omega_wing(th_r, dth_f, dth_r)
    s = ca.vertcat(0, q["r_pt"], -q["zeta_pt"])
    v = ca.cross(om, s)
    T = 0.5 * ca.dot(om, ca.mtimes(wing_tensor(q["Jx"], q["Jy"], q["Jz"], q["Jyz"]), om)) \
        + 0.5 * q["m_pt"] * ca.dot(v, v)
    u = q["Theta_e"] * ca.cos(tau) - th_f
    V_f = q["K_f1"] * u ** 2 / 2 + q["K_f2"] * u ** 4 / 4
    ts = np.pi / 2 - q["alpha_star"]
    if form == "stop":
        e = q["eps_theta"]
        V_lock = q["K_r3"] * (_plus_antiderivative(th_r - ts, e) + _plus_antiderivative(-th_r - ts, e))
    else:
        V_lock = ca.if_else(ca.fabs(th_r) > ts, q["K_r3"] * (th_r ** 2 - ts ** 2) / 2, 0)
    V_r = q["K_r1"] * th_r ** 2 / 2 + q["K_r2"] * th_r ** 4 / 4 + V_lock
    E = T + V_f + V_r
    ex = model(lock_form=form).expressions(z, tau, p)
    dE = w * (ca.jtimes(E, z, ex["dz"]) + ca.jacobian(E, tau))
    balance = ex["input_power"] - ex["aero_power"] - ex["damping_power"]
    terms = ca.fabs(ex["input_power"]) + ca.fabs(ex["aero_power"]) + ca.fabs(ex["damping_power"])
    return ca.Function("energy", [z, tau, p], [dE, balance, terms])


@pytest.mark.parametrize("form, pd", [
    ("stop", CASE_A),
    ("stop", {**CASE_B_OFFSET, "eps_theta": 0.05}),     # a wide smoothing: the exact smoothed potential
    ("paper", {**CASE_B_OFFSET, "eps_theta": 1e-12}),
])
def test_energy_identity_pointwise(form, pd):
    """d/dt(T + V_f + V_r) along rhs = τ_e θ̇_e − P_aero − P_damp, from the model's outputs."""
    f = _energy_rate(form)
    p = params(pd)
    ts = np.pi / 2 - pd["alpha_star"]
    checked = 0
    for theta_f, theta_r, dtf, dtr, tau in random_states(7, 60):
        if form == "paper" and abs(abs(theta_r) - ts) < 1e-3:
            continue
        dE, balance, terms = (float(x) for x in f(scaled_state(theta_f, theta_r, dtf, dtr, pd["omega_e"]),
                                                   tau, p))
        assert dE == pytest.approx(balance, rel=1e-8, abs=1e-9 * terms)
        checked += 1
    assert checked > 40


def test_input_power_definition():
    """input_power = τ_e θ̇_e with τ_e = K1 u + K2 u³, u = θ_e − θ_f, θ_e = Θ_e cos(ω_e t)."""
    m, pd = model(), CASE_A
    p = params(pd)
    for theta_f, theta_r, dtf, dtr, tau in random_states(8, 10):
        y = out(m, scaled_state(theta_f, theta_r, dtf, dtr, pd["omega_e"]), tau, p)
        th_e = pd["Theta_e"] * np.cos(tau)
        dth_e = -pd["Theta_e"] * pd["omega_e"] * np.sin(tau)
        u = th_e - theta_f
        tau_e = pd["K_f1"] * u + pd["K_f2"] * u ** 3
        assert y["theta_e"] == pytest.approx(th_e, rel=1e-14, abs=1e-16)
        assert y["flap_torque"] == pytest.approx(tau_e, rel=1e-12)
        assert y["input_power"] == pytest.approx(tau_e * dth_e, rel=1e-12)
        assert y["damping_power"] == pytest.approx(pd["mu_r"] * dtr ** 2, rel=1e-12)
        assert y["theta_r"] == theta_r and y["dtheta_r"] == pytest.approx(dtr, rel=1e-14)


# ==========================================================================
# 8. Derived quantities and chord shapes
# ==========================================================================
@pytest.mark.parametrize("kappa", [1.0, 0.6])
@pytest.mark.parametrize("shape", ["rectangular", "elliptic"])
@pytest.mark.parametrize("n", [1, 10, 37])
def test_derived_S2_and_Ca(shape, n, kappa):
    """S_2 = 2 Σ c_i r_i² dr_i and C_a = κ C_1(α*) (ρ/2) sin α* Σ r_i³ c_i dr_i (NumPy)."""
    pd = {**CASE_A, "span": 0.11, "chord": 0.025, "alpha_star": 31 * DEG, "kappa": kappa}
    r, dr, c = elements_reference(pd, n, shape)
    d = model(elements=n, chord_shape=shape).derived_values(params(pd))
    assert d["S_2"] == pytest.approx(2 * np.sum(c * r ** 2 * dr), rel=1e-12)
    C_a = kappa * c1_reference("dickinson1999", pd["alpha_star"]) * pd["rho"] / 2 * np.sin(pd["alpha_star"]) \
        * np.sum(r ** 3 * c * dr)
    assert d["C_a"] == pytest.approx(C_a, rel=1e-12)


@pytest.mark.parametrize("shape, S2_exact", [
    ("rectangular", lambda R, c: 2 * c * R ** 3 / 3),
    ("elliptic", lambda R, c: 2 * c * R ** 3 * np.pi / 16),     # 2 c0 R³ ∫₀¹ x² √(1 − x²) dx
])
def test_S2_converges_to_integral(shape, S2_exact):
    """For many elements the midpoint sum S_2 tends to 2 ∫ c(r) r² dr of the chord shape."""
    pd = CASE_A
    d = model(elements=800, chord_shape=shape).derived_values(params(pd))
    assert d["S_2"] == pytest.approx(S2_exact(pd["span"], pd["chord"]), rel=1e-4)


def test_table_chord_interpolates_at_midpoints():
    """A tabulated chord is linearly interpolated at the element midpoints r_i = (i + ½) R/N."""
    r_tab = (0.0, 0.02, 0.07, 0.13)
    c_tab = (0.008, 0.024, 0.030, 0.012)
    n, R = 12, 0.13
    st = ModelStructure(elements=n, chord_shape="table", chord_table=(r_tab, c_tab), table_span=R)
    pd = {**CASE_A, "span": R, "chord": 999.0}          # chord unused for a table
    r_mid = (np.arange(n) + 0.5) * R / n
    expected = []
    for x in r_mid:                                    # hand-written piecewise-linear interpolation
        k = max(j for j in range(len(r_tab) - 1) if r_tab[j] <= x)
        t = (x - r_tab[k]) / (r_tab[k + 1] - r_tab[k])
        expected.append((1 - t) * c_tab[k] + t * c_tab[k + 1])
    expected = np.array(expected)
    r, dr, c = (np.asarray(a).ravel() for a in blade_elements(st, R, pd["chord"]))
    np.testing.assert_allclose(r, r_mid, rtol=1e-14)
    np.testing.assert_allclose(dr, R / n, rtol=1e-14)
    np.testing.assert_allclose(c, expected, rtol=1e-12)
    d = ThoraxModel(st).derived_values(params(pd))
    assert d["S_2"] == pytest.approx(2 * np.sum(expected * r_mid ** 2 * R / n), rel=1e-12)
    # and the aerodynamics uses the same chords: locked-state C_a check
    C_a = c1_reference("dickinson1999", pd["alpha_star"]) * pd["rho"] / 2 * np.sin(pd["alpha_star"]) \
        * np.sum(r_mid ** 3 * expected * R / n)
    assert d["C_a"] == pytest.approx(C_a, rel=1e-12)


def test_derived_quantities_symbolic_matches_numeric():
    """derived_quantities on an SX parameter vector evaluates to the NumPy reference of S_2."""
    p = ca.SX.sym("p", PARAM_LAYOUT.size)
    d = derived_quantities(ModelStructure(chord_shape="elliptic"), p)
    S2 = float(ca.Function("S2", [p], [d["S_2"]])(params(CASE_A)))
    r, dr, c = elements_reference(CASE_A, 10, "elliptic")
    assert S2 == pytest.approx(2 * np.sum(c * r ** 2 * dr), rel=1e-12)
