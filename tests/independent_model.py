"""An independent reference of the full thorax model: right-hand side and march to the steady state.

Written from docs/model.md alone (§1-§4 for the equations, §6 for the metrics), without
`thorax_ocp`'s equations, so that it can judge them:

* the state is physical, ``x = (theta_f, theta_r, dtheta_f, dtheta_r)`` in rad and rad/s, in
  time ``t`` (the package integrates a scaled state in the phase ``omega_e t``);
* ``M`` and ``C`` come from the kinetic energy ``T = 1/2 omega^T I omega`` of the wing tensor
  plus the pterostigma's point-mass tensor (then the δJ_y, δJ_yz scalings of §2), by Lagrange's
  equations: ``M = d²T/dq̇²``, ``C = d/dq (dT/dq̇) q̇ - dT/dq``;
* each blade element's velocity is the rigid-body velocity ``omega x s`` of its chord point
  ``s = (0, r_i, -v c_i)``; its force ``dF_i x_w`` acts at ``(0, r_i, -p c_i)`` and enters the
  generalized forces by virtual power, ``Q_j = sum_i dF_i x_w . d(omega x s_p,i)/dq̇_j``; lift and
  drag are the force's components along minus the flap axis and along the stroke;
* smoothing exactly as §4: ``alpha_i = atan2(abs_eps(V_x), abs_eps(V_z))``, ``sign_eps(V_x)``
  with ``eps_V``; the lock of either form with ``eps_theta``.

`march_from_rest` integrates these equations with IDAS (CasADi's DAE solver, not the CVODES
that the package uses) cycle by cycle from rest and evaluates the §6 metrics of the steady cycle.
"""
from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field, replace
from typing import Mapping

import casadi as ca
import numpy as np

DEG = math.pi / 180
GF = 9.80665e-3                     # N per gram-force
LAWS = ("dickinson1999", "whitney2010", "khan2005", "sine")
LOCK_FORMS = ("stop", "paper")
#: uniform samples of the steady cycle for the shape metrics (docs/model.md §6)
SAMPLES = 4000


@dataclass(frozen=True)
class Design:
    """Every quantity of the full model, SI units, angles in rad (docs/model.md §2-§4 tables)."""

    span: float
    chord: float | None                       # rectangular chord, or the elliptic root chord
    Jx: float
    Jy: float
    Jz: float
    Jyz: float
    K_f1: float
    K_r3: float
    alpha_star: float
    frequency_hz: float
    chord_shape: str = "rectangular"          # rectangular | elliptic | table
    chord_table: tuple[tuple[float, ...], tuple[float, ...]] | None = None   # (r, c) in m
    elements: int = 10
    rho: float = 1.2
    m_pt: float = 0.0
    r_pt: float = 0.0
    zeta_pt: float = 0.0
    delta_Jy: float = 1.0
    delta_Jyz: float = 1.0
    K_f2: float = 0.0
    K_r1: float = 0.0
    K_r2: float = 0.0
    mu_r: float = 0.0
    lock_form: str = "stop"
    law: str = "dickinson1999"
    v_point: float = 0.75
    p_cp: float = 0.5
    kappa: float = 1.0
    Theta_e: float = 30 * DEG
    links: tuple | None = None          # excitation four_bar: (ground, crank, coupler, rocker), m
    harmonics: tuple = ()               # excitation harmonics: (order, amplitude rad, phase rad)
    eps_theta: float = 1e-3
    eps_V: float = 1e-3

    def __post_init__(self):
        if self.lock_form not in LOCK_FORMS:
            raise ValueError(f"lock form {self.lock_form!r}")
        if self.law not in LAWS:
            raise ValueError(f"normal coefficient {self.law!r}")
        if self.chord_shape not in ("rectangular", "elliptic", "table"):
            raise ValueError(f"chord shape {self.chord_shape!r}")
        if (self.chord_shape == "table") != (self.chord_table is not None):
            raise ValueError("a chord table goes with chord_shape 'table' and only with it")

    @property
    def omega_e(self) -> float:
        return 2 * math.pi * self.frequency_hz

    @property
    def period(self) -> float:
        return 1.0 / self.frequency_hz

    @property
    def theta_r_star(self) -> float:
        return math.pi / 2 - self.alpha_star

    @classmethod
    def from_model(cls, model: Mapping) -> "Design":
        """The `model` mapping of a problem file (docs/problem-files.md; full model), with the
        documented defaults for what it leaves out."""
        if model.get("type", "full") != "full":
            raise ValueError("the independent model is the full model")
        wing, flap, rot = model["wing"], model["flap_spring"], model["rotation_spring"]
        aero, drive, smooth = model.get("aero") or {}, model["excitation"], model.get("smoothing") or {}
        chord = wing["chord"]
        if isinstance(chord, Mapping) and "shape" in chord:
            shape, value, table = "elliptic", float(chord["root"]), None
        elif isinstance(chord, Mapping):
            shape, value, table = "table", None, (tuple(map(float, chord["r"])), tuple(map(float, chord["c"])))
        else:
            shape, value, table = "rectangular", float(chord), None
        pt = wing.get("pterostigma") or {}
        inertia = wing["inertia"]
        return cls(
            span=float(wing["span"]), chord=value, chord_shape=shape, chord_table=table,
            elements=int(wing.get("elements", 10)), rho=float(model.get("air_density", 1.2)),
            Jx=float(inertia["Jx"]), Jy=float(inertia["Jy"]), Jz=float(inertia["Jz"]), Jyz=float(inertia["Jyz"]),
            m_pt=float(pt.get("mass", 0.0)), r_pt=float(pt.get("span_position", 0.0)),
            zeta_pt=float(pt.get("chord_position", 0.0)),
            K_f1=float(flap["K1"]), K_f2=float(flap.get("K2", 0.0)),
            K_r1=float(rot.get("K1", 0.0)), K_r2=float(rot.get("K2", 0.0)), K_r3=float(rot["K3"]),
            mu_r=float(rot.get("damping", 0.0)), lock_form=rot.get("lock_form", "stop"),
            alpha_star=float(model["alpha_star_deg"]) * DEG,
            law=aero.get("normal_coefficient", "dickinson1999"), v_point=float(aero.get("velocity_point", 0.75)),
            p_cp=float(aero.get("pressure_center", 0.5)), kappa=float(aero.get("force_scale", 1.0)),
            Theta_e=float(drive.get("amplitude_deg") or 30.0) * DEG, frequency_hz=float(drive["frequency_hz"]),
            links=tuple(float(drive["links"][k]) for k in ("ground_m", "crank_m", "coupler_m", "rocker_m"))
            if drive.get("kind") == "four_bar" else None,
            harmonics=tuple((int(h["order"]), float(h["amplitude_deg"]) * DEG, float(h.get("phase_deg", 0)) * DEG)
                            for h in drive.get("harmonics") or ()) if drive.get("kind") == "harmonics" else (),
            eps_theta=float(smooth.get("eps_angle", 1e-3)), eps_V=float(smooth.get("eps_velocity", 1e-3)),
        )

    # -- geometry and inertia (§1, §2) ---------------------------------------------------
    def elements_geometry(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Midpoints r_i, widths dr_i and chords c_i of the N equal-width elements (§1)."""
        n, R = self.elements, self.span
        r = np.array([(i - 0.5) * R / n for i in range(1, n + 1)])
        dr = np.full(n, R / n)
        if self.chord_shape == "rectangular":
            c = np.full(n, self.chord)
        elif self.chord_shape == "elliptic":
            c = self.chord * np.sqrt(1 - (r / R) ** 2)
        else:
            c = np.array([_table_chord(self.chord_table, x) for x in r])
        return r, dr, c

    def inertia_tensor(self) -> np.ndarray:
        """Wing plus pterostigma inertia tensor about B in F_w, then J_y, J_yz scaled (§2).

        A planar wing in x_w = 0 has no xy, xz products; its yz entry -∫ s_y s_z dm is
        +∫ r zeta dm = J_yz for points s = (0, r, -zeta). The point mass adds
        m (|s|² 1 - s sᵀ) at s = (0, r_p, -zeta_p).
        """
        wing = np.array([[self.Jx, 0.0, 0.0], [0.0, self.Jy, self.Jyz], [0.0, self.Jyz, self.Jz]])
        s = np.array([0.0, self.r_pt, -self.zeta_pt])
        total = wing + self.m_pt * (s @ s * np.eye(3) - np.outer(s, s))
        total[1, 1] *= self.delta_Jy
        total[1, 2] *= self.delta_Jyz
        total[2, 1] *= self.delta_Jyz
        return total

    def flap_inertia(self) -> float:
        """M_11 at the locked pitch |theta_r| = theta_r*: the flap inertia of the locked wing."""
        I = self.inertia_tensor()
        s, c = math.sin(self.theta_r_star), math.cos(self.theta_r_star)
        return s * s * I[0, 0] + c * c * I[2, 2]


def _table_chord(table, x: float) -> float:
    """The chord table interpolated linearly at x, clamped to its end values outside it (§1)."""
    rs, cs = table
    if x <= rs[0]:
        return cs[0]
    if x >= rs[-1]:
        return cs[-1]
    k = max(j for j in range(len(rs) - 1) if rs[j] <= x)
    w = (x - rs[k]) / (rs[k + 1] - rs[k])
    return (1 - w) * cs[k] + w * cs[k + 1]


# -- smooth replacements (§4) -------------------------------------------------------------
def s_abs(x, e):
    return ca.sqrt(x * x + e * e)


def s_sign(x, e):
    return x / ca.sqrt(x * x + e * e)


def s_plus(x, e):
    return 0.5 * (x + ca.sqrt(x * x + e * e))


def s_step(x, e):
    return 0.5 * (1 + ca.tanh(x / e))


def c1(law: str, alpha):
    """C_1(alpha) of §3 (alpha in rad); khan2005 through C_T, C_L and C_D = C_L tan alpha, where
    C_L tan alpha = C_T sin 2alpha tan alpha is written 2 C_T sin² alpha (no 0/0 at 90°)."""
    if law == "dickinson1999":
        c_l = 0.225 + 1.58 * ca.sin(2.13 * alpha - 7.2 * DEG)
        c_d = 1.92 - 1.55 * ca.cos(2.04 * alpha - 9.82 * DEG)
    elif law == "whitney2010":
        c_l = 1.8 * ca.sin(2 * alpha)
        c_d = 1.9 - 1.5 * ca.cos(2 * alpha)
    elif law == "khan2005":
        c_t = 7 * alpha / math.pi
        c_l = c_t * ca.sin(2 * alpha)
        c_d = 2 * c_t * ca.sin(alpha) ** 2
    elif law == "sine":
        return 3.4 * ca.sin(alpha)
    else:
        raise ValueError(law)
    return c_l * ca.cos(alpha) + c_d * ca.sin(alpha)


def lock(d: Design, theta_r):
    """The smoothed lock torque of §4 for the design's form."""
    e, ts = d.eps_theta, d.theta_r_star
    if d.lock_form == "stop":
        return d.K_r3 * (s_plus(theta_r - ts, e) - s_plus(-theta_r - ts, e))
    return d.K_r3 * theta_r * (s_step(theta_r - ts, e) + s_step(-theta_r - ts, e))


#: outputs of `equations`, in this order
OUTPUTS = ("lift", "drag", "aero_power", "damping_power", "input_power")


def _rocker_angle(links, theta_2):
    """The rocker's angle about its pivot (d, 0) with the crank at theta_2: the rocker pin is where the
    coupler's circle about the crank pin meets the rocker's circle, the meeting point above the ground."""
    d, a, b, c = links
    A = ca.vertcat(a * ca.cos(theta_2), a * ca.sin(theta_2))
    O4 = ca.DM([d, 0.0])
    e = O4 - A
    r = ca.norm_2(e)
    along = (b * b - c * c + r * r) / (2 * r)               # from A toward O4, to the chord of the circles
    half = ca.sqrt(b * b - along * along)
    normal = ca.vertcat(-e[1], e[0]) / r
    B = A + along * e / r + half * normal                   # the meeting point left of A -> O4: above
    return ca.atan2(B[1], B[0] - d)


def excitation(d: Design, t):
    """theta_e(t): the cosine, the harmonics, or the crank-rocker's rocker from the middle of its
    swing, t = 0 at the top (its extremes found by sampling the crank's turn, then refined)."""
    if d.links is None and not d.harmonics:
        return d.Theta_e * ca.cos(d.omega_e * t)
    if d.harmonics:
        return sum(A * ca.cos(k * d.omega_e * t + phi) for k, A, phi in d.harmonics)
    s = ca.SX.sym("s")
    rocker = ca.Function("rocker", [s], [_rocker_angle(d.links, s), ca.jacobian(_rocker_angle(d.links, s), s)])
    turn = np.linspace(0, 2 * np.pi, 3601)
    values = np.unwrap(np.array(rocker(turn.reshape(1, -1))[0]).ravel())
    ends = []
    for i in (int(np.argmax(values)), int(np.argmin(values))):
        x = turn[i]
        for _ in range(30):                                  # the stationary point: secant on d theta_4
            g0, g1 = float(rocker(x)[1]), float(rocker(x + 1e-7)[1])
            x -= g0 * 1e-7 / (g1 - g0)
        ends.append((x, float(rocker(x)[0])))
    (top_crank, top), (_, bottom) = ends
    middle = math.atan2(math.sin(top) + math.sin(bottom), math.cos(top) + math.cos(bottom))
    offset = rocker(top_crank + d.omega_e * t)[0] - middle
    return ca.atan2(ca.sin(offset), ca.cos(offset))


def equations(d: Design) -> dict:
    """SX expressions of the full model in (x, t): ``dx`` = dx/dt and the outputs of §3, §6."""
    x, t = ca.SX.sym("x", 4), ca.SX.sym("t")
    q, dq = x[:2], x[2:]
    theta_r = q[1]
    omega = ca.vertcat(dq[0] * ca.sin(theta_r), dq[1], dq[0] * ca.cos(theta_r))
    T = 0.5 * ca.dot(omega, ca.mtimes(ca.DM(d.inertia_tensor()), omega))
    p_dq = ca.gradient(T, dq)
    M = ca.jacobian(p_dq, dq)
    C = ca.jtimes(p_dq, q, dq) - ca.gradient(T, q)

    theta_e = excitation(d, t)
    dtheta_e = ca.jacobian(theta_e, t)
    u = theta_e - q[0]
    tau_e = d.K_f1 * u + d.K_f2 * u ** 3
    G = ca.vertcat(-tau_e, d.K_r1 * theta_r + d.K_r2 * theta_r ** 3 + lock(d, theta_r))

    Q_aero = ca.SX.zeros(2)
    force = ca.SX.zeros(3)                  # total air force in F_w
    power_to_wing = 0
    for r_i, dr_i, c_i in zip(*d.elements_geometry()):
        u_v = ca.cross(omega, ca.vertcat(0, r_i, -d.v_point * c_i))
        v_x, v_z = u_v[0], u_v[2]
        alpha = ca.atan2(s_abs(v_x, d.eps_V), s_abs(v_z, d.eps_V))
        dF = -s_sign(v_x, d.eps_V) * d.kappa * c1(d.law, alpha) * (d.rho / 2) * (v_x ** 2 + v_z ** 2) * c_i * dr_i
        F = ca.vertcat(dF, 0, 0)
        v_p = ca.cross(omega, ca.vertcat(0, r_i, -d.p_cp * c_i))
        Q_aero += ca.mtimes(ca.jacobian(v_p, dq).T, F)     # F . dv_p/dq̇_j, virtual power
        power_to_wing += ca.dot(F, v_p)
        force += F
    Q = Q_aero - ca.vertcat(0, d.mu_r * dq[1])
    ddq = ca.solve(M, Q - C - G)
    flap_axis = ca.vertcat(ca.sin(theta_r), 0, ca.cos(theta_r))      # vertical normal of the stroke plane
    stroke = ca.cross(ca.vertcat(0, 1, 0), flap_axis)                 # horizontal, along the stroke
    return {"x": x, "t": t, "dx": ca.vertcat(dq, ddq),
            "lift": -ca.dot(force, flap_axis), "drag": ca.dot(force, stroke),
            "aero_power": -power_to_wing, "damping_power": d.mu_r * dq[1] ** 2, "input_power": tau_e * dtheta_e}


def functions(d: Design) -> tuple[ca.Function, ca.Function]:
    """``rhs(x, t) -> dx/dt`` and ``outputs(x, t) -> OUTPUTS`` as CasADi Functions."""
    ex = equations(d)
    rhs = ca.Function("independent_rhs", [ex["x"], ex["t"]], [ex["dx"]])
    out = ca.Function("independent_outputs", [ex["x"], ex["t"]], [ca.vertcat(*[ex[k] for k in OUTPUTS])])
    return rhs, out


# -- march to the steady state ----------------------------------------------------------------
@dataclass
class March:
    """The steady state reached from rest, or why none was."""

    converged: bool                  # a period-1 steady state: the cycle map changed z by < tol
    period: int | None               # 1, a period n > 1 the march settled on, or None
    cycles: int
    change: float                    # last ||z(T) - z(0)||_2 (scaled state, see march_from_rest)
    message: str
    stroke_amplitude_deg: float = math.nan
    mean_lift_N: float = math.nan
    mean_lift_gf: float = math.nan
    mean_drag_N: float = math.nan
    aero_power_W: float = math.nan
    damping_power_W: float = math.nan
    input_power_W: float = math.nan
    rotation_amplitude_deg: float = math.nan
    energy_balance_error: float = math.nan     # (P_in - P_a - P_damp)/|P_in|, a check of the integration
    max_multiplier: float = math.nan      # largest |eigenvalue| of the cycle map's Jacobian
    stable: bool | None = None
    initial_state: list = field(default_factory=list)   # x at t = 0 of the last cycle
    wall_s: float = 0.0

    def as_dict(self) -> dict:
        return asdict(self)


def _integrators(d: Design, tol: float, max_steps: int):
    ex = equations(d)
    dae = {"x": ex["x"], "t": ex["t"], "ode": ex["dx"],
           "quad": ca.vertcat(ex["lift"], ca.sqrt(ex["drag"] ** 2), ex["aero_power"], ex["damping_power"],
                              ex["input_power"])}
    opts = {"abstol": tol, "reltol": tol, "max_num_steps": max_steps, "quad_err_con": True}
    T = d.period
    cycle = ca.integrator("idas_cycle", "idas", dae, 0.0, [T], opts)
    grid = np.linspace(0.0, T, SAMPLES + 1)[1:]
    dense = ca.integrator("idas_dense", "idas", dae, 0.0, grid, opts)
    return cycle, dense


def _scaled(x: np.ndarray, omega_e: float) -> np.ndarray:
    return np.array([x[0], x[1], x[2] / omega_e, x[3] / omega_e])


def _extremum(samples: np.ndarray, k: int) -> float:
    """The extreme value near sample k, from the parabola through k-1, k, k+1 (periodic samples)."""
    n = samples.size
    a, b, c = samples[(k - 1) % n], samples[k], samples[(k + 1) % n]
    curvature = a - 2 * b + c
    if curvature == 0:
        return b
    s = 0.5 * (a - c) / curvature
    return b - 0.25 * (a - c) * s


def march_from_rest(design: Design | Mapping, **options) -> March:
    """`march` from x = 0 at t = 0 (theta_e = +Theta_e): the steady state start-up reaches."""
    return march(design, np.zeros(4), **options)


def march(design: Design | Mapping, x0, tol: float = 1e-10, change_tol: float = 1e-8,
          max_cycles: int = 3000, max_period: int = 8, max_steps: int = 10 ** 7,
          multipliers: bool = True, split_factor: float = 100.0) -> March:
    """March from x(0) = x0 (rad, rad/s) at t = 0 with IDAS, one drive cycle at a time.

    `design`: a Design or a problem file's `model` mapping. Each cycle is integrated at IDAS
    rel/abs tolerance `tol`. The march has converged when one cycle changes the scaled state
    ``z = (theta_f, theta_r, dtheta_f/omega_e, dtheta_r/omega_e)`` (docs/model.md §1, the norm of
    the package's periodicity residual) by ``||z_k+1 - z_k||_2 < change_tol``. It stops without
    convergence when ``||z_k - z_k-n||_2 < change_tol`` for some 2 <= n <= max_period while each of
    the last n cycles still changes z by more than ``split_factor * change_tol`` (a period-n orbit;
    the second condition keeps a fixed point approached through a multiplier mu, where the ratio
    ``||z_k - z_k-1|| / ||z_k - z_k-n||`` tends to ``|mu - 1| / |mu^n - 1|``, e.g. 1/|1 + mu| for n = 2,
    from passing for one unless mu^n is within about 1/split_factor of 1), or after `max_cycles`
    (quasi-periodic, chaotic, or too slow). Then one more cycle is
    integrated with SAMPLES uniform outputs and quadratures: the §6 cycle means (the lift, |drag|
    and powers integrated over the cycle, divided by T) and the stroke amplitude
    ``(max theta_f - min theta_f)/2`` of the samples (each extreme refined by a parabola through
    its neighbours). With `multipliers`, the cycle map's Jacobian (central differences, see
    `cycle_map_multipliers`) at a converged state gives the largest Floquet multiplier modulus.
    """
    start = time.perf_counter()
    d = design if isinstance(design, Design) else Design.from_model(design)
    cycle, dense = _integrators(d, tol, max_steps)
    w = d.omega_e
    x = np.array(x0, dtype=float).ravel()
    history = [_scaled(x, w)]
    period, change, message = None, math.inf, ""
    k = 0
    try:
        while k < max_cycles:
            x_next = np.asarray(cycle(x0=x)["xf"]).ravel()
            k += 1
            z = _scaled(x_next, w)
            change = float(np.linalg.norm(z - history[-1]))
            history.append(z)
            x = x_next
            if not np.all(np.isfinite(z)):
                raise RuntimeError("the state is not finite")
            if change < change_tol:
                period = 1
                break
            found = next((n for n in range(2, max_period + 1) if len(history) > n
                          and np.linalg.norm(z - history[-1 - n]) < change_tol
                          and min(np.linalg.norm(history[-1 - j] - history[-2 - j]) for j in range(n))
                          > split_factor * change_tol), None)
            if found:
                period = found
                break
    except RuntimeError as error:
        return March(False, None, k, change, f"IDAS failed after {k} cycles: {str(error).splitlines()[0][:200]}",
                     wall_s=time.perf_counter() - start)
    if period == 1:
        message = f"period-1 steady state after {k} cycles (change {change:.1e})"
    elif period:
        message = f"no period-1 steady state: a period-{period} orbit after {k} cycles (one-cycle change {change:.1e})"
    else:
        trail = [float(np.linalg.norm(history[-1 - j] - history[-2 - j])) for j in range(min(5, k - 1))]
        message = (f"no steady state within {k} cycles: the cycle map still changes z by {change:.1e} "
                   f"(last changes {', '.join(f'{c:.1e}' for c in trail)}; quasi-periodic, chaotic or slow)")
    result = March(period == 1, period, k, change, message, initial_state=[float(v) for v in x])
    try:
        _cycle_metrics(d, dense, x, result)
        if multipliers and period == 1:
            result.max_multiplier = float(np.max(np.abs(cycle_map_multipliers(cycle, x, w))))
            result.stable = bool(result.max_multiplier < 1)
    except RuntimeError as error:
        result.message += f"; metrics failed: {str(error).splitlines()[0][:200]}"
    result.wall_s = time.perf_counter() - start
    return result


def cycle_map_multipliers(cycle: ca.Function, x: np.ndarray, omega_e: float, h: float = 1e-5) -> np.ndarray:
    """Eigenvalues of the cycle map's Jacobian at x, by central differences of step h in the scaled
    state (8 cycles; IDAS's forward sensitivities at the march's tolerance take 3-4 times as long).
    The eigenvalues do not depend on the scaling of the state."""
    scale = np.array([1.0, 1.0, omega_e, omega_e])
    J = np.empty((4, 4))
    for j in range(4):
        step = np.zeros(4)
        step[j] = h * scale[j]
        plus, minus = (np.asarray(cycle(x0=x + s * step)["xf"]).ravel() for s in (1, -1))
        J[:, j] = (plus - minus) / scale / (2 * h)
    return np.linalg.eigvals(J)


def _cycle_metrics(d: Design, dense: ca.Function, x0: np.ndarray, result: March) -> None:
    out = dense(x0=x0)
    xs = np.hstack([x0.reshape(4, 1), np.asarray(out["xf"])])[:, :-1]     # SAMPLES points, t = 0 ... T - h
    means = np.asarray(out["qf"])[:, -1] / d.period
    theta_f = xs[0]
    top = _extremum(theta_f, int(np.argmax(theta_f)))
    bottom = _extremum(theta_f, int(np.argmin(theta_f)))
    result.stroke_amplitude_deg = float((top - bottom) / 2 / DEG)
    result.mean_lift_N, result.mean_drag_N, result.aero_power_W, result.damping_power_W, result.input_power_W = (
        float(v) for v in means)
    result.mean_lift_gf = result.mean_lift_N / GF
    result.energy_balance_error = float((result.input_power_W - result.aero_power_W - result.damping_power_W)
                                        / abs(result.input_power_W))
    result.rotation_amplitude_deg = float(np.max(np.abs(xs[1])) / DEG)



def march_sweep(design: Design | Mapping, frequencies, **options) -> list[March]:
    """A slow bench sweep: at each of `frequencies` in turn (Hz, in the order given), `march` from
    the previous frequency's last state (the first from rest), as a drive whose frequency is
    stepped and held until the stroke settles. Options as `march` (default tol 1e-8, change_tol
    1e-6, 600 cycles, no multipliers)."""
    d = design if isinstance(design, Design) else Design.from_model(design)
    options = {"tol": 1e-8, "change_tol": 1e-6, "max_cycles": 600, "multipliers": False, **options}
    x, out = np.zeros(4), []
    for f in frequencies:
        result = march(replace(d, frequency_hz=float(f)), x, **options)
        out.append(result)
        if result.initial_state:
            x = np.asarray(result.initial_state)
    return out
