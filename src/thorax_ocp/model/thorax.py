"""Symbolic thorax model: equations of motion, aerodynamics and outputs.

Implements docs/model.md §1-5 (the paper's eqs. 1, 2 and 4) as CasADi SX
expressions, shared by the collocation NLP and the CVODES integrator:

* the full 2-DOF model `M(q) q̈ + C(q, q̇) + G(q, t) = Q(q, q̇)` (§2), with both
  lock forms (`stop`, `paper`) and the smoothing of §4;
* quasi-steady blade-element aerodynamics with the four C_1 laws and the
  empirical force factor kappa (`aero.force_scale`, §3);
* the decoupled flapping model, eq. (4) (§5);
* the outputs lift, drag and the powers of §6;
* the excitation theta_e: the cosine, a sum of harmonics, or the crank-rocker of §11 (`four_bar`).

The state is written in phase time `tau = omega_e t` and scaled,
`z = (theta_f, theta_r, dtheta_f/omega_e, dtheta_r/omega_e)` (decoupled:
`z = (theta_f, dtheta_f/omega_e)`), so that one cycle is `tau in [0, 2 pi]`
and every state is O(1). `dz/dtau = rhs(z, tau, p)`.

All physical parameters are entries of one parameter vector `p`, described by
`PARAMETERS`; they can therefore be NLP parameters (build once, solve many) or
NLP unknowns (continuation, co-design). This module never builds an NLP.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import casadi as ca
import numpy as np

from thorax_ocp.kernels.machine_code import Batched
from thorax_ocp.model import four_bar
from thorax_ocp.model.layout import Layout

#: Scalar physical parameters, SI units, angles in rad (docs/model.md §2-8).
PARAMETERS: tuple[tuple[str, str], ...] = (
    ("rho", "air density, kg/m^3"),
    ("span", "wing span R, m"),
    ("chord", "rectangular chord or elliptic root chord, m (unused for a tabulated chord)"),
    ("Jx", "wing inertia about x_w through B, kg m^2 (without pterostigma)"),
    ("Jy", "wing inertia about the leading edge y_w, kg m^2"),
    ("Jz", "wing inertia about z_w, kg m^2"),
    ("Jyz", "product of inertia int r zeta dm, kg m^2"),
    ("m_pt", "pterostigma mass, kg"),
    ("r_pt", "pterostigma span position, m"),
    ("zeta_pt", "pterostigma distance behind the leading edge, m"),
    ("delta_Jy", "scaling of the nominal J_y (eq. 5-7)"),
    ("delta_Jyz", "scaling of the nominal J_yz (eq. 5-7)"),
    ("K_f1", "linear flap stiffness, N m/rad"),
    ("K_f2", "cubic flap stiffness, N m/rad^3"),
    ("K_r1", "linear rotational stiffness, N m/rad"),
    ("K_r2", "cubic rotational stiffness, N m/rad^3"),
    ("K_r3", "lock stiffness, N m/rad"),
    ("mu_r", "rotational damping, N m s/rad"),
    ("alpha_star", "lock angle of attack alpha*, rad"),
    ("v_point", "chord fraction of the velocity point v"),
    ("p_cp", "chord fraction of the centre of pressure p"),
    ("kappa", "empirical factor on the quasi-steady blade-element force (aero.force_scale)"),
    ("Theta_e", "excitation amplitude, rad"),
    ("omega_e", "excitation frequency, rad/s"),
    ("eps_theta", "smoothing width for angles, rad"),
    ("eps_V", "smoothing width for velocities, m/s"),
    ("L_ground", "four-bar drive: ground link d, m (excitation four_bar)"),
    ("L_crank", "four-bar drive: crank a, m"),
    ("L_coupler", "four-bar drive: coupler b, m"),
    ("L_rocker", "four-bar drive: rocker c, m"),
)
PARAMETER_NAMES = tuple(name for name, _ in PARAMETERS)
PARAM_LAYOUT = Layout.of(**{name: 1 for name in PARAMETER_NAMES})

NormalCoefficient = Literal["dickinson1999", "whitney2010", "khan2005", "sine"]


# --------------------------------------------------------------------------
# Smoothing (docs/model.md §4)
# --------------------------------------------------------------------------
def abs_eps(x, eps):
    return ca.sqrt(x * x + eps * eps)


def sign_eps(x, eps):
    return x / ca.sqrt(x * x + eps * eps)


def plus_eps(x, eps):
    return 0.5 * (x + ca.sqrt(x * x + eps * eps))


def step_eps(x, eps):
    return 0.5 * (1 + ca.tanh(x / eps))


# --------------------------------------------------------------------------
# Normal-force coefficient C_1(alpha) (docs/model.md §3)
# --------------------------------------------------------------------------
def normal_coefficient(name: NormalCoefficient, alpha):
    """C_1(alpha), alpha in rad; works on floats and CasADi expressions."""
    deg = np.pi / 180
    if name == "dickinson1999":
        c_l = 0.225 + 1.58 * ca.sin(2.13 * alpha - 7.2 * deg)
        c_d = 1.92 - 1.55 * ca.cos(2.04 * alpha - 9.82 * deg)
        return c_l * ca.cos(alpha) + c_d * ca.sin(alpha)
    if name == "whitney2010":
        c_l = 1.8 * ca.sin(2 * alpha)
        c_d = 1.9 - 1.5 * ca.cos(2 * alpha)
        return c_l * ca.cos(alpha) + c_d * ca.sin(alpha)
    if name == "khan2005":
        return (14 / np.pi) * alpha * ca.sin(alpha)
    if name == "sine":
        return 3.4 * ca.sin(alpha)
    raise ValueError(f"unknown normal coefficient {name!r}")


# --------------------------------------------------------------------------
# Structure: what fixes the shape of the equations (not NLP parameters)
# --------------------------------------------------------------------------
@dataclass(frozen=True)
class ModelStructure:
    """Choices that change the equations themselves, fixed when a solver is built."""

    kind: Literal["full", "decoupled"] = "full"
    elements: int = 10
    chord_shape: Literal["rectangular", "elliptic", "table"] = "rectangular"
    #: for `table`: breakpoints (r, c) in m, interpolated at element midpoints
    chord_table: tuple[tuple[float, ...], tuple[float, ...]] | None = None
    #: span at which a tabulated chord is interpolated (a table is not scaled)
    table_span: float | None = None
    normal_coefficient: NormalCoefficient = "dickinson1999"
    lock_form: Literal["stop", "paper"] = "stop"
    #: theta_e(tau) (docs/model.md §2, §11): Theta_e cos tau; a sum of harmonics (order, amplitude rad,
    #: phase rad); or the crank-rocker of links L_ground, L_crank, L_coupler, L_rocker at constant crank speed
    excitation: Literal["cosine", "harmonics", "four_bar"] = "cosine"
    harmonics: tuple[tuple[int, float, float], ...] = ()

    @property
    def state_names(self) -> tuple[str, ...]:
        if self.kind == "full":
            return ("theta_f", "theta_r", "dtheta_f", "dtheta_r")
        return ("theta_f", "dtheta_f")

    @property
    def nx(self) -> int:
        return len(self.state_names)


#: Outputs evaluated along an orbit, in this order (docs/model.md §3, §6).
OUTPUT_NAMES = ("lift", "drag", "aero_power", "damping_power", "input_power",
                "theta_e", "flap_torque", "theta_r", "dtheta_r")


class ThoraxModel:
    """The thorax model of one `ModelStructure`, as CasADi SX functions.

    `rhs(z, tau, p)` and `outputs(z, tau, p)` are CasADi Functions; the same
    expressions are available through `expressions(z, tau, p)` for building
    NLPs without function-call overhead.
    """

    def __init__(self, structure: ModelStructure):
        self.structure = structure
        self.nx = structure.nx
        z = ca.SX.sym("z", self.nx)
        tau = ca.SX.sym("tau")
        p = ca.SX.sym("p", PARAM_LAYOUT.size)
        ex = self.expressions(z, tau, p)
        self.rhs = ca.Function("rhs", [z, tau, p], [ex["dz"]], ["z", "tau", "p"], ["dz"])
        self.outputs = ca.Function("outputs", [z, tau, p], [ca.vertcat(*[ex[k] for k in OUTPUT_NAMES])],
                                   ["z", "tau", "p"], ["y"])
        self.derived = ca.Function("derived", [p], [ca.vertcat(*[derived_quantities(structure, p)[k]
                                                                 for k in DERIVED_NAMES])])
        self._batched: dict[str, Batched] = {}

    def along(self, name: str, z: np.ndarray, phases: np.ndarray, p: np.ndarray) -> np.ndarray:
        """`rhs` or `outputs` evaluated numerically at n samples (z: nx x n), as one SIMD loop over
        the samples (`machine_code.Batched`, compiled on first use)."""
        if name not in self._batched:
            zs, tau, ps = ca.SX.sym("z", self.nx), ca.SX.sym("tau"), ca.SX.sym("p", PARAM_LAYOUT.size)
            self._batched[name] = Batched(f"model_{name}", [zs, tau, ps], [getattr(self, name)(zs, tau, ps)],
                                          shared=(2,))
        (out,) = self._batched[name](np.asarray(z, dtype=float), np.reshape(phases, (1, -1)),
                                     np.asarray(p, dtype=float).ravel())
        return out

    # ------------------------------------------------------------------
    def expressions(self, z, tau, p) -> dict[str, object]:
        """dz/dtau and all outputs (unscaled SI) as expressions of z, tau, p."""
        if self.structure.kind == "full":
            return _full_model(self.structure, z, tau, p)
        return _decoupled_model(self.structure, z, tau, p)

    def full_state(self, z: np.ndarray, y: np.ndarray, omega_e: float) -> np.ndarray:
        """Unscaled (theta_f, theta_r, dtheta_f, dtheta_r) from z (nx x n) and outputs y."""
        z = np.atleast_2d(z)
        if self.structure.kind == "full":
            return np.vstack([z[0], z[1], omega_e * z[2], omega_e * z[3]])
        return np.vstack([z[0], y[OUTPUT_NAMES.index("theta_r")], omega_e * z[1],
                          y[OUTPUT_NAMES.index("dtheta_r")]])

    def derived_values(self, p: np.ndarray) -> dict[str, float]:
        values = np.asarray(self.derived(p)).ravel()
        return dict(zip(DERIVED_NAMES, values))


# --------------------------------------------------------------------------
# Geometry and inertia
# --------------------------------------------------------------------------
def blade_elements(structure: ModelStructure, span, chord):
    """Midpoints r_i, widths dr_i and chords c_i of N equal-width elements."""
    n = structure.elements
    frac = (np.arange(n) + 0.5) / n
    r = span * ca.DM(frac)
    dr = span / n * ca.DM.ones(n)
    if structure.chord_shape == "rectangular":
        c = chord * ca.DM.ones(n)
    elif structure.chord_shape == "elliptic":
        c = chord * ca.DM(np.sqrt(1 - frac ** 2))
    else:
        r_tab, c_tab = (np.asarray(a, dtype=float) for a in structure.chord_table)
        c = ca.DM(np.interp(frac * structure.table_span, r_tab, c_tab))
    return r, dr, c


def inertias(p_named: dict) -> dict[str, object]:
    """Inertias with the pterostigma point mass and the design scalings (docs/model.md §7, docs/problem-files.md).

    The pterostigma at (0, r, -zeta) in F_w adds m(r^2+zeta^2) to J_x, m r^2 to
    J_z, m zeta^2 to J_y and m r zeta to J_yz. J_y and J_yz are then scaled by
    delta_Jy, delta_Jyz (nominal = wing plus pterostigma).
    """
    m, r, zeta = p_named["m_pt"], p_named["r_pt"], p_named["zeta_pt"]
    return {
        "Jx": p_named["Jx"] + m * (r ** 2 + zeta ** 2),
        "Jz": p_named["Jz"] + m * r ** 2,
        "Jy": p_named["delta_Jy"] * (p_named["Jy"] + m * zeta ** 2),
        "Jyz": p_named["delta_Jyz"] * (p_named["Jyz"] + m * r * zeta),
    }


DERIVED_NAMES = ("Jx", "Jy", "Jz", "Jyz", "J_flap", "C_a", "S_2", "theta_r_star")


def derived_quantities(structure: ModelStructure, p) -> dict[str, object]:
    """Effective inertias, decoupled J and C_a = kappa C_1(alpha*) (rho/2) sin alpha* sum r_i^3 c_i dr_i
    (eq. 4 with sin alpha*, docs/model.md §5), S_2 (§6)."""
    q = PARAM_LAYOUT.unpack(p)
    J = inertias(q)
    r, dr, c = blade_elements(structure, q["span"], q["chord"])
    alpha_star = q["alpha_star"]
    theta_r_star = np.pi / 2 - alpha_star
    c1_star = normal_coefficient(structure.normal_coefficient, alpha_star)
    return {
        **J,
        "J_flap": ca.sin(theta_r_star) ** 2 * J["Jx"] + ca.cos(theta_r_star) ** 2 * J["Jz"],
        "C_a": q["kappa"] * c1_star * q["rho"] / 2 * ca.sin(alpha_star) * ca.sum1(r ** 3 * c * dr),
        "S_2": 2 * ca.sum1(c * r ** 2 * dr),
        "theta_r_star": theta_r_star,
    }


# --------------------------------------------------------------------------
# Equations (docs/model.md §2-3, §5)
# --------------------------------------------------------------------------
def mass_matrix(theta_r, J):
    """M(q) of eq. (1)."""
    s, c = ca.sin(theta_r), ca.cos(theta_r)
    m11 = s ** 2 * J["Jx"] + c ** 2 * J["Jz"]
    m12 = c * J["Jyz"]
    return m11, m12, J["Jy"]


def coriolis(theta_r, dtheta_f, dtheta_r, J):
    """C(q, q̇) of eq. (1)."""
    d = J["Jx"] - J["Jz"]
    s2 = ca.sin(2 * theta_r)
    c1 = d * s2 * dtheta_f * dtheta_r - J["Jyz"] * ca.sin(theta_r) * dtheta_r ** 2
    c2 = -0.5 * d * s2 * dtheta_f ** 2
    return c1, c2


def lock_arguments(theta_r, alpha_star):
    """Arguments of the lock's two switches: theta_r - theta_r*, -theta_r - theta_r*."""
    theta_r_star = np.pi / 2 - alpha_star
    return ca.vertcat(theta_r - theta_r_star, -theta_r - theta_r_star)


def lock_switches(structure: ModelStructure, x, eps):
    """Smoothed switch values (docs/model.md §4): plus_eps(x) for `stop`, step_eps(x) for `paper`."""
    return plus_eps(x, eps) if structure.lock_form == "stop" else step_eps(x, eps)


def lock_torque(structure: ModelStructure, theta_r, switches, K_r3):
    """tau_lock of docs/model.md §2 from the two switch values."""
    if structure.lock_form == "stop":
        return K_r3 * (switches[0] - switches[1])
    return K_r3 * theta_r * (switches[0] + switches[1])


def blade_forces(structure: ModelStructure, q: dict, theta_r, dtheta_f, dtheta_r):
    """Element normal forces dF_i = -sign(V_x) kappa C_1(alpha) (rho/2)(V_x^2 + V_z^2) c_i dr_i
    (docs/model.md §3, smoothed as in §4) and element geometry."""
    r, dr, c = blade_elements(structure, q["span"], q["chord"])
    eps_v = q["eps_V"]
    v_x = -(q["v_point"] * c * dtheta_r + r * dtheta_f * ca.cos(theta_r))
    v_z = r * dtheta_f * ca.sin(theta_r)
    alpha = ca.atan2(abs_eps(v_x, eps_v), abs_eps(v_z, eps_v))
    c1 = normal_coefficient(structure.normal_coefficient, alpha)
    dF = -sign_eps(v_x, eps_v) * q["kappa"] * c1 * (q["rho"] / 2) * (v_x ** 2 + v_z ** 2) * c * dr
    return dF, r, c


def _excitation(structure: ModelStructure, q, tau):
    """theta_e and its time derivative at phase tau = omega_e t."""
    if structure.excitation == "cosine":
        return q["Theta_e"] * ca.cos(tau), -q["Theta_e"] * q["omega_e"] * ca.sin(tau)
    if structure.excitation == "harmonics":
        theta_e = sum(a * ca.cos(k * tau + phi) for k, a, phi in structure.harmonics)
        rate = sum(-k * a * ca.sin(k * tau + phi) for k, a, phi in structure.harmonics)
        return theta_e, q["omega_e"] * rate
    theta_e, rate, _ = four_bar.excitation_function()(tau, ca.vertcat(*(q[k] for k in four_bar.LINK_PARAMETERS)))
    return theta_e, q["omega_e"] * rate


def _full_model(structure: ModelStructure, z, tau, p) -> dict:
    q = PARAM_LAYOUT.unpack(p)
    w = q["omega_e"]
    theta_f, theta_r = z[0], z[1]
    dtheta_f, dtheta_r = w * z[2], w * z[3]
    J = inertias(q)
    theta_e, dtheta_e = _excitation(structure, q, tau)
    deflection = theta_e - theta_f
    tau_e = q["K_f1"] * deflection + q["K_f2"] * deflection ** 3
    G_f = -tau_e
    switches = lock_switches(structure, lock_arguments(theta_r, q["alpha_star"]), q["eps_theta"])
    G_r = q["K_r1"] * theta_r + q["K_r2"] * theta_r ** 3 + lock_torque(structure, theta_r, switches, q["K_r3"])

    dF, r, c = blade_forces(structure, q, theta_r, dtheta_f, dtheta_r)
    Q_f = -ca.cos(theta_r) * ca.sum1(r * dF)
    Q_r_aero = -ca.sum1(q["p_cp"] * c * dF)
    Q_r = Q_r_aero - q["mu_r"] * dtheta_r

    m11, m12, m22 = mass_matrix(theta_r, J)
    c1, c2 = coriolis(theta_r, dtheta_f, dtheta_r, J)
    b1, b2 = Q_f - c1 - G_f, Q_r - c2 - G_r
    det = m11 * m22 - m12 ** 2
    ddtheta_f = (m22 * b1 - m12 * b2) / det
    ddtheta_r = (m11 * b2 - m12 * b1) / det

    dz = ca.vertcat(z[2], z[3], ddtheta_f / w ** 2, ddtheta_r / w ** 2)
    s_r = ca.sin(theta_r)
    return {
        "dz": dz,
        "lift": -ca.sum1(dF) * s_r,
        "drag": ca.sum1(dF) * ca.cos(theta_r),
        "aero_power": -(Q_f * dtheta_f + Q_r_aero * dtheta_r),
        "damping_power": q["mu_r"] * dtheta_r ** 2,
        "input_power": tau_e * dtheta_e,
        "theta_e": theta_e,
        "flap_torque": tau_e,
        "theta_r": theta_r,
        "dtheta_r": dtheta_r,
    }


def _decoupled_model(structure: ModelStructure, z, tau, p) -> dict:
    """Eq. (4): the wing held at -theta_r* sign(dtheta_f), flipping instantly.

    |dtheta_f| and sign(dtheta_f) are smoothed through the tip speed R dtheta_f
    with eps_V (docs/model.md §4).
    """
    q = PARAM_LAYOUT.unpack(p)
    w = q["omega_e"]
    theta_f, dtheta_f = z[0], w * z[1]
    d = derived_quantities(structure, p)
    theta_e, dtheta_e = _excitation(structure, q, tau)
    deflection = theta_e - theta_f
    tau_e = q["K_f1"] * deflection + q["K_f2"] * deflection ** 3

    tip = q["span"] * dtheta_f
    speed = abs_eps(tip, q["eps_V"]) / q["span"]          # smoothed |dtheta_f|
    sgn = sign_eps(tip, q["eps_V"])
    ddtheta_f = (tau_e - d["C_a"] * dtheta_f * speed) / d["J_flap"]

    r, dr, c = blade_elements(structure, q["span"], q["chord"])
    alpha_star = q["alpha_star"]
    force = (q["kappa"] * normal_coefficient(structure.normal_coefficient, alpha_star) * q["rho"] / 2
             * dtheta_f ** 2 * ca.sum1(r ** 2 * c * dr))          # sum |dF_i|
    return {
        "dz": ca.vertcat(z[1], ddtheta_f / w ** 2),
        "lift": force * ca.cos(alpha_star),
        "drag": sgn * force * ca.sin(alpha_star),
        "aero_power": d["C_a"] * dtheta_f ** 2 * speed,
        "damping_power": 0 * theta_f,
        "input_power": tau_e * dtheta_e,
        "theta_e": theta_e,
        "flap_torque": tau_e,
        "theta_r": -d["theta_r_star"] * sgn,
        "dtheta_r": 0 * theta_f,
    }
