"""Study `codesign`: design variables and periodic orbits solved together in one NLP.

The paper (eqs. 5-7, docs/model.md §7) wraps time-marched simulations in an
optimiser. Here the design vector and the collocated periodic orbit of every
operating point are the unknowns of one NLP:

    min  aggregate_j f_j(M_j)        f_j: eq. (5) w1 (L_ref/L̄)² + w2 (D̄/L̄)², or max L̄,
                                          max L̄/D̄, min P̄_a (see OBJECTIVES)
    s.t. collocation and periodicity of orbit j (module `collocation`), j = 1..n_points
         M_j = cycle means of orbit j (lifted: L̄, D̄ = mean |D|, P̄_a, P̄_in, P̄_damp)
         L̄_j >= weight, P̄_a,j <= actuator power, Θ_f,j <= limit, max|θ_r| <= limit,
         max |Floquet multiplier|_j <= margin (reduced space), user constraints g(orbit)
         (`add_constraint`),
         bounds of the design variables (defaults: eqs. 6-7 and positivity).

Design variables are scaled internally, x_i = scale_i s_i (scale = initial value,
or a typical value when that is zero), so IPOPT sees O(1) unknowns where the
raw values span 1e-7 (mu_r) to 1e-2 (K_f1). Two methods solve it in passes
(`CodesignSolver.solve`), each pass on meshes re-adapted to the last orbits:
`reduced` (IPOPT on the design, the orbits eliminated by Newton at every
iterate, `_ReducedSpace`; default for the full model, whose stiff lock makes
the collocation equations' Newton basin small) and `full` (design and orbits
together, trust-region passes).

Structure matters for speed. The node outputs (lift, drag, powers, ...) and the
cycle means are lifted into unknowns, so the objective and user constraints
act on few variables and the Lagrangian Hessian stays sparse. The Hessian is
assembled from one SX Hessian per collocation interval (mapped over the mesh)
plus the SX Hessian of the cheap remainder (objective, means, user terms),
handed to IPOPT as `hess_lag`; CasADi's own MX Hessian of the mapped graph is
orders of magnitude slower. Interval widths and the fixed model parameters are
NLP parameters: one build serves every start, mesh pass and pattern.

The optimum is verified per operating point like every orbit (CVODES residual,
Floquet multipliers, energy balance), CVODES time-marching from rest checks
that it is the attracting steady state, and the multipliers give the
sensitivity of the optimal cost to every active bound and constraint.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Callable, Literal

import casadi as ca
import numpy as np

from .collocation import TWO_PI, Mesh, interval_symbols, scatter
from .layout import Layout
from .metrics import GRAM_FORCE
from .model import OUTPUT_NAMES, PARAM_LAYOUT, ModelStructure, ThoraxModel
from .native import Batched, InPlace
from .simulate import march_to_steady_state
from .orbit import (NEWTON_MAX_ITER, NEWTON_MAX_STEP, NEWTON_TOLERANCE, Orbit, OrbitResult, OrbitSolver,
                    VerificationOptions)
from .solver import EvaluationError, NLPSolver, SolveStats, callback_nlp

DEG = np.pi / 180
#: design variables: name -> (model parameter, factor file units -> SI/rad, typical scale used when the
#: initial value is zero); their default bounds are the catalog's (`catalog.DESIGN`)
DESIGN_VARIABLES: dict[str, tuple[str, float, float]] = {
    "K_r1": ("K_r1", 1.0, 1e-4),
    "K_r2": ("K_r2", 1.0, 5e-5),
    "delta_Jy": ("delta_Jy", 1.0, 1.0),
    "delta_Jyz": ("delta_Jyz", 1.0, 1.0),
    "mu_r": ("mu_r", 1.0, 2e-7),
    "K_f1": ("K_f1", 1.0, 8e-3),
    "K_f2": ("K_f2", 1.0, 1e-3),
    "frequency_hz": ("omega_e", TWO_PI, 10.0),
    "pterostigma_mass": ("m_pt", 1.0, 5e-5),
    "alpha_star_deg": ("alpha_star", DEG, 25.0),
    "amplitude_deg": ("Theta_e", DEG, 30.0),
}
OBJECTIVES = ("eq5", "max_lift", "max_lift_to_drag", "min_power")
#: lifted cycle means of every operating point
MEANS = ("mean_lift", "mean_drag", "aero_power", "input_power", "damping_power")
DRAG_SMOOTHING = 1e-7       # N: |D| ~ sqrt(D² + eps²) in the mean drag (eq. 3)
ACTIVE_TOLERANCE = 1e-4     # relative distance to a bound counted as active (the reduced space ends at
                            # an interior point: K_r2 of case A stops at 1.7e-5 of its scale)
TRUST_RADIUS = 1.0          # first trust region: each scaled design variable within s ± radius max(|s|, 1)
MIN_TRUST_RADIUS = 1e-3
MAX_TRUST_RADIUS = 8.0
MAX_PASSES = 20             # NLP solves (trust-region passes, each on a mesh re-adapted to the last orbit)
DESIGN_CHANGE = 1e-3        # a pass inside its trust region that moves the design less than this ends it,
COST_CHANGE = 1e-4          # and so does one that changes the optimal cost by less than this (relative; case A
                            # stopped at 0.303736 with 1e-3, 9e-4 above where the next passes go, 0.303080)
MARCH_TOLERANCE = 1e-6      # cycle-map change ending the march from rest (ATTRACTION x this at least)
MARCH_INTEGRATOR_TOLERANCE = 1e-9   # its CVODES tolerance (100x below: at 1e-8 a march to 1e-7 met the noise)
MARCH_CYCLES = 1000
FIRST_STEP = 0.1               # reduced space: size of IPOPT's first step in the scaled design
MIN_HOMOTOPY_STEP = 1.0 / 64   # reduced space: smallest step of the parameters towards a design
EPS_THETA = PARAM_LAYOUT.index("eps_theta")
#: eps_theta (rad) the design passes through before the model's own: the stiff lock's smoothing at
#: 1e-3 leaves the cost of a 300-interval orbit rough at the 1e-3 scale of the scaled design
SMOOTHING_SCHEDULE = (1e-2,)
# reduced space: IPOPT also stops when the scaled cost has changed by less than 1e-5 (relative) for 5
# iterations with a scaled optimality error below 1e-1. On case A the cost is rough (ripples of 1e-4 to
# 1e-3 relative over steps of 1e-3 in the scaled design, as the lock's contacts shift), so the gradient
# IPOPT sees is noisy at 5e-2: with 1e-2 it crept along the ripples (281 iterations, 101 now, the
# same cost within 1e-4); a change tolerance of 1e-4 stopped 0.9 % above the optimum in one run
REDUCED_IPOPT = {"acceptable_tol": 1e-1, "acceptable_obj_change_tol": 1e-5, "acceptable_iter": 5}
FLOQUET_STEP = 1e-6            # reduced space: forward-difference step of the monodromy (scaled design)
WARM_START = {"warm_start_init_point": "yes", "mu_init": 1e-4, "warm_start_bound_push": 1e-6,
              "warm_start_mult_bound_push": 1e-6, "warm_start_slack_bound_push": 1e-6}   # IPOPT, later passes
REFINEMENT = 2              # an optimum whose orbit misses the periodicity tolerance is verified on a finer mesh
ATTRACTION = 10.0           # the march ends within this many periodicity residuals of x(0)


@dataclass(frozen=True)
class DesignVariable:
    name: str                   # a key of DESIGN_VARIABLES
    lower: float
    upper: float
    initial: float              # file units


@dataclass(frozen=True)
class OperatingPoint:
    """One drive condition of a multi-point design: model-parameter overrides (SI) and a weight."""

    overrides: dict
    weight: float = 1.0
    label: str = ""


@dataclass(frozen=True)
class Requirements:
    min_lift_N: float | None = None
    max_aero_power_W: float | None = None
    max_stroke_amplitude: float | None = None     # rad
    max_rotation_amplitude: float | None = None   # rad (full model)
    max_floquet_modulus: float | None = None      # max |mu| of the collocation monodromy (reduced space)
    require_stable: bool = True


@dataclass(frozen=True)
class Objective:
    kind: Literal["eq5", "max_lift", "max_lift_to_drag", "min_power"] = "eq5"
    w1: float = 1.0
    w2: float = 1.0
    L_ref: float = GRAM_FORCE                     # N
    aggregate: Literal["weighted", "worst"] = "weighted"

    def value(self, m: dict):
        """The per-point objective from the cycle means (SX or float)."""
        L, D, P = m["mean_lift"], m["mean_drag"], m["aero_power"]
        if self.kind == "eq5":
            return self.w1 * (self.L_ref / L) ** 2 + self.w2 * (D / L) ** 2
        if self.kind == "max_lift":
            return -L / self.L_ref
        if self.kind == "max_lift_to_drag":
            return -L / D
        return P                                  # min_power (W), with a lift requirement


@dataclass(frozen=True)
class OrbitSymbols:
    """The symbolic orbit of one operating point, for custom constraints and objective terms.

    All entries are CasADi SX expressions of the NLP unknowns:
    `Z` node states (scaled, nx x nodes: interval start then its collocation points);
    `states` unscaled (theta_f, theta_r, dtheta_f, dtheta_r) at the collocation points;
    `outputs` name -> 1 x (intervals*degree) at the collocation points (model.OUTPUT_NAMES:
    lift, drag, powers, theta_e, flap_torque, ...); `metrics` the cycle means (MEANS) and
    `stroke_amplitude` if a stroke limit is set; `design` physical design values (file units);
    `phase` the phase omega_e t of every collocation point; `weights` its quadrature weight (sum 1).
    """

    point: int
    Z: object
    states: object
    outputs: dict
    metrics: dict
    design: dict
    phase: object
    weights: object


@dataclass(frozen=True)
class CustomTerm:
    function: Callable[[OrbitSymbols], object]
    lower: float = -np.inf
    upper: float = np.inf
    weight: float = 1.0
    name: str = "custom"
    points: tuple[int, ...] | None = None          # None: every operating point


@dataclass(frozen=True)
class PointResult:
    """The verified optimum orbit at one operating point."""

    orbit: OrbitResult
    cost: float
    attracting: bool              # CVODES from rest reaches this orbit
    march_distance: float         # scaled-state distance of the marched steady state from x(0)
    march_cycles: int


@dataclass(frozen=True)
class CodesignResult:
    success: bool
    status: str                   # optimal | not_converged | not_verified | unstable
    message: str
    design: dict                  # name -> value (file units)
    initial_design: dict
    cost: float
    initial_cost: float
    points: tuple[PointResult, ...]
    sensitivities: tuple[dict, ...]
    kkt: dict
    starts: tuple[dict, ...] = ()
    parameters: tuple[np.ndarray, ...] = field(default=(), repr=False)   # model parameters per point


class CodesignSolver:
    """The co-design NLP of one model structure, mesh and design space (build once, solve many)."""

    def __init__(self, structure: ModelStructure, mesh: Mesh, variables: list[DesignVariable],
                 points: list[OperatingPoint], objective: Objective = Objective(),
                 requirements: Requirements = Requirements(), custom: list[CustomTerm] = (),
                 verification: VerificationOptions = VerificationOptions(), ipopt: dict | None = None,
                 method: Literal["auto", "reduced", "full"] = "auto", smoothing_schedule=SMOOTHING_SCHEDULE):
        build_start = time.perf_counter()
        self.structure, self.mesh = structure, mesh
        self.variables, self.points = list(variables), list(points)
        self.objective, self.requirements, self.custom = objective, requirements, list(custom)
        self.model = ThoraxModel(structure)
        self.trust_radius = TRUST_RADIUS
        self.orbit_solver = OrbitSolver(structure, mesh, verification)
        self._fine_solver = None                # the verification's finer mesh (`_refined`), built on first use
        self._march_integrator = None           # the march from rest of the verification (`_verify`)
        self.scale = np.array([v.initial if v.initial != 0 else DESIGN_VARIABLES[v.name][2]
                               for v in self.variables], dtype=float)
        stability = requirements.max_floquet_modulus is not None
        if stability and method == "full":
            raise ValueError("max_floquet_modulus needs method 'reduced' (or 'auto'): the full space has no "
                             "monodromy at its iterates")
        self.method = method if method != "auto" else ("reduced" if self.model.nx == 4 or stability else "full")
        self.smoothing_schedule = tuple(smoothing_schedule)
        self._build(ipopt or {})
        self.reduced = _ReducedSpace(self, ipopt or {}) if self.method == "reduced" else None
        self.build_time = time.perf_counter() - build_start

    # ------------------------------------------------------------------
    def design_parameters(self, base: np.ndarray, values) -> np.ndarray:
        """The model parameter vector of a design (file units) at one operating point's base."""
        p = np.array(base, dtype=float)
        for v, x in zip(self.variables, values):
            name, factor = DESIGN_VARIABLES[v.name][:2]
            p[PARAM_LAYOUT.index(name)] = factor * x
        return p

    def _p_expression(self, base, s):
        """Model parameters as an expression of the scaled design s and the base vector."""
        p = [base[i] for i in range(PARAM_LAYOUT.size)]
        for i, v in enumerate(self.variables):
            name, factor = DESIGN_VARIABLES[v.name][:2]
            p[PARAM_LAYOUT.index(name)] = factor * self.scale[i] * s[i]
        return ca.vertcat(*p)

    def _build(self, ipopt: dict) -> None:
        model, mesh, req = self.model, self.mesh, self.requirements
        nx, ny, N, d, nd = model.nx, len(OUTPUT_NAMES), mesh.intervals, mesh.degree, len(self.variables)
        n_pts = len(self.points)
        stroke = req.max_stroke_amplitude is not None
        blocks = {}
        for j in range(n_pts):
            blocks[f"Z{j}"] = (nx, mesh.nodes)
            blocks[f"Y{j}"] = (ny, N * d)
            blocks[f"M{j}"] = len(MEANS)
            if stroke:
                blocks[f"theta_f_range{j}"] = 2          # (max, min) of theta_f over the nodes
        blocks["s"] = nd
        if self.objective.aggregate == "worst":
            blocks["t"] = 1
        self.layout = Layout.of(**blocks)
        self.parameter_layout = Layout.of(**{f"P{j}": PARAM_LAYOUT.size for j in range(n_pts)},
                                          **{f"h{j}": N for j in range(n_pts)})
        self.interval_constraints = Layout.of(**{f"{kind}{j}": shape for j in range(n_pts) for kind, shape in
                                                 (("collocation", (nx, N * d)), ("continuity", (nx, N)),
                                                  ("outputs", (ny, N * d)))})

        # -- one interval in SX: residuals and the Hessian of its Lagrangian terms ---------------
        Zk, hk, tk, pk, tau_k, coll = interval_symbols(model, mesh)
        _, D, _ = mesh.coefficients
        z_next = ca.SX.sym("z_next", nx)
        Yk = ca.SX.sym("Yk", ny, d)
        sk, Pk = ca.SX.sym("s", nd), ca.SX.sym("P", PARAM_LAYOUT.size)
        p_of_s = self._p_expression(Pk, sk)
        y_model = model.outputs.map(d)(Zk[:, 1:], tau_k, ca.repmat(pk, 1, d))
        residuals = [ca.substitute(e, pk, p_of_s) for e in (coll, Yk - y_model)]
        cont = z_next - ca.mtimes(Zk, ca.DM(D))
        interval = ca.Function("codesign_interval", [Zk, z_next, Yk, hk, tk, sk, Pk],
                               [residuals[0], cont, residuals[1]], {"cse": True})
        # the full space's derivatives (the reduced space has its own, `_ReducedSpace`; building these
        # took 1.1 s of case A's 2.1 s build)
        full = self.method == "full"
        if full:
            lam_coll, lam_y = ca.SX.sym("lam_coll", nx, d), ca.SX.sym("lam_y", ny, d)
            # Jacobian of the interval residuals in its local unknowns (Zk, z_next, Yk, s)
            local = ca.vertcat(ca.vec(Zk), z_next, ca.vec(Yk), sk)
            J = ca.jacobian(ca.vertcat(ca.vec(residuals[0]), cont, ca.vec(residuals[1])), local)
            jac_rows, jac_cols = (np.array(a, dtype=int) for a in J.sparsity().get_triplet())
            interval_jacobian = ca.Function("codesign_interval_jacobian", [Zk, z_next, Yk, hk, tk, sk, Pk],
                                            [ca.vertcat(*J.nonzeros())], {"cse": True})
            jacobian_map = interval_jacobian.map(N)
            # Hessian of its Lagrangian terms: nonlinear only in the collocation states and s
            nonlinear = ca.vertcat(ca.vec(Zk[:, 1:]), sk)
            lagrangian = ca.dot(lam_coll, residuals[0]) + ca.dot(lam_y, residuals[1])
            H = ca.triu(ca.hessian(lagrangian, nonlinear)[0])
            hess_rows, hess_cols = (np.array(a, dtype=int) for a in H.sparsity().get_triplet())
            interval_hessian = ca.Function("codesign_interval_hessian", [Zk, hk, tk, sk, Pk, lam_coll, lam_y],
                                           [ca.vertcat(*H.nonzeros())], {"cse": True})

        # -- the NLP in MX ---------------------------------------------------------------------
        w = ca.MX.sym("w", self.layout.size)
        P = ca.MX.sym("P", self.parameter_layout.size)
        V, Q = self.layout.unpack(w), self.parameter_layout.unpack(P)
        next_cols = [((k + 1) % N) * (d + 1) for k in range(N)]
        interval_map = interval.map(N)
        g_interval, jac_nz, jac_index = {}, [], []
        for j in range(n_pts):
            Z, Y, h = V[f"Z{j}"], V[f"Y{j}"], Q[f"h{j}"]
            args = (Z, Z[:, next_cols], Y, h.T, _starts(h).T, ca.repmat(V["s"], 1, N), ca.repmat(Q[f"P{j}"], 1, N))
            g_interval[f"collocation{j}"], g_interval[f"continuity{j}"], g_interval[f"outputs{j}"] = \
                interval_map(*args)
            if full:
                jac_nz.append(ca.vec(jacobian_map(*args)))
                jac_index += [(self._interval_rows(j, k), self._interval_unknowns(j, k)) for k in range(N)]
        g1 = self.interval_constraints.concat(g_interval)
        n_interval = self.interval_constraints.size

        # -- remainder (cheap, SX): means, requirements, custom terms, objective ----------------
        ws, Ps = ca.SX.sym("w", self.layout.size), ca.SX.sym("P", self.parameter_layout.size)
        Vs, Qs = self.layout.unpack(ws), self.parameter_layout.unpack(Ps)
        design = {v.name: self.scale[i] * Vs["s"][i] for i, v in enumerate(self.variables)}
        rem = []                                 # (expression, lower, upper, name, point)
        costs = []
        self.symbols = []                        # OrbitSymbols of every point (for inspection)
        for j in range(n_pts):
            h = Qs[f"h{j}"]
            quad = _quadrature(mesh, h)
            Y = Vs[f"Y{j}"]
            out = {name: Y[i, :] for i, name in enumerate(OUTPUT_NAMES)}
            means_def = _cycle_means(Y, quad)
            M = {name: Vs[f"M{j}"][i] for i, name in enumerate(MEANS)}
            for name in MEANS:
                rem.append((M[name] - means_def[name], 0.0, 0.0, f"definition of {name}", j))
            if req.min_lift_N is not None:
                rem.append((M["mean_lift"], req.min_lift_N, np.inf, "min_lift", j))
            if req.max_aero_power_W is not None:
                rem.append((M["aero_power"], -np.inf, req.max_aero_power_W, "max_aero_power", j))
            Z = Vs[f"Z{j}"]
            metrics = dict(M)
            if stroke:
                hi, lo = Vs[f"theta_f_range{j}"][0], Vs[f"theta_f_range{j}"][1]
                rem.append((Z[0, :].T - hi, -np.inf, 0.0, "theta_f range (upper)", j))
                rem.append((Z[0, :].T - lo, 0.0, np.inf, "theta_f range (lower)", j))
                metrics["stroke_amplitude"] = (hi - lo) / 2
                rem.append(((hi - lo) / 2, -np.inf, req.max_stroke_amplitude, "max_stroke_amplitude", j))
            p_j = self._p_expression(Qs[f"P{j}"], Vs["s"])
            omega = p_j[PARAM_LAYOUT.index("omega_e")]
            coll_cols = [k * (d + 1) + c for k in range(N) for c in range(1, d + 1)]
            Zc = Z[:, coll_cols]
            states = (ca.vertcat(Zc[0, :], Zc[1, :], omega * Zc[2, :], omega * Zc[3, :])
                      if nx == 4 else ca.vertcat(Zc[0, :], out["theta_r"], omega * Zc[1, :], out["dtheta_r"]))
            phase = _collocation_phases(mesh, h)
            sym = OrbitSymbols(j, Z, states, out, metrics, design, phase, quad.T)
            self.symbols.append(sym)
            cost_j = self.objective.value(M)
            for term in self.custom:
                if term.points is not None and j not in term.points:
                    continue
                value = ca.vec(ca.SX(term.function(sym)))
                if np.isfinite(term.lower) or np.isfinite(term.upper):
                    rem.append((value, term.lower, term.upper, term.name, j))
                else:
                    cost_j = cost_j + term.weight * ca.sum1(value)
            costs.append(cost_j)
        weights = np.array([pt.weight for pt in self.points], dtype=float)
        if self.objective.aggregate == "worst":
            f = Vs["t"]
            for j, c in enumerate(costs):
                rem.append((Vs["t"] - c, 0.0, np.inf, "worst-case epigraph", j))
        else:
            f = sum(float(wt) * c for wt, c in zip(weights / weights.sum(), costs))
        g_rem = ca.vertcat(*[e for e, *_ in rem])
        self.remainder_rows = []
        for e, lo, hi, name, j in rem:
            self.remainder_rows += [(name, j)] * int(e.numel())
        self.lbg = np.concatenate([np.zeros(self.interval_constraints.size)] +
                                  [np.full(int(e.numel()), lo) for e, lo, _, _, _ in rem])
        self.ubg = np.concatenate([np.zeros(self.interval_constraints.size)] +
                                  [np.full(int(e.numel()), hi) for e, _, hi, _, _ in rem])
        remainder = ca.Function("codesign_remainder", [ws, Ps], [f, g_rem])
        self._remainder = remainder
        self._costs = ca.Function("codesign_costs", [ws, Ps], [ca.vertcat(*costs)])

        f_mx, g2 = remainder(w, P)
        g = ca.vertcat(g1, g2)
        self._f_g = ca.Function("codesign_fg", [w, P], [f_mx, g])
        self.ng = g.numel()
        self.nlp = None
        if not full:
            return
        lam_rem = ca.SX.sym("lam_rem", g_rem.numel())
        sigma = ca.SX.sym("sigma")
        rem_hessian = ca.triu(ca.hessian(sigma * f + ca.dot(lam_rem, g_rem), ws)[0])
        remainder_hessian = ca.Function("codesign_remainder_hessian", [ws, Ps, sigma, lam_rem], [rem_hessian])
        lam_f = ca.MX.sym("lam_f")
        lam_g = ca.MX.sym("lam_g", g.numel())
        lam_interval = self.interval_constraints.unpack(lam_g[:n_interval])
        hess_nz, hess_index = [], []
        s_index = np.arange(nd) + self.layout.slice("s").start
        hessian_map = interval_hessian.map(N)
        for j in range(n_pts):
            h = Q[f"h{j}"]
            hess_nz.append(ca.vec(hessian_map(
                V[f"Z{j}"], h.T, _starts(h).T, ca.repmat(V["s"], 1, N), ca.repmat(Q[f"P{j}"], 1, N),
                lam_interval[f"collocation{j}"], lam_interval[f"outputs{j}"])))
            for k in range(N):
                unknowns = self._interval_unknowns(j, k)[:nx * (d + 1)].reshape((nx, d + 1), order="F")
                nonlinear_index = np.concatenate([unknowns[:, 1:].ravel(order="F"), s_index])
                hess_index.append((nonlinear_index, nonlinear_index))
        size = self.layout.size
        J_interval = scatter((n_interval, size), jac_rows, jac_cols, jac_index, ca.vertcat(*jac_nz))
        rem_jacobian = ca.Function("codesign_remainder_jacobian", [ws, Ps], [ca.jacobian(g_rem, ws)])
        jac_g = ca.Function("nlp_jac_g", [w, P], [g, ca.vertcat(J_interval, rem_jacobian(w, P))],
                            ["x", "p"], ["g", "jac_g_x"])
        H_interval = scatter((size, size), hess_rows, hess_cols, hess_index, ca.vertcat(*hess_nz), upper=True)
        H_total = H_interval + remainder_hessian(w, P, lam_f, lam_g[n_interval:])
        hess_lag = ca.Function("nlp_hess_l", [w, P, lam_f, lam_g], [ca.triu(H_total)],
                               ["x", "p", "lam_f", "lam_g"], ["triu_hess_gamma_x_x"])
        # bound_relax_factor 0: the design bounds hold exactly, not to IPOPT's 1e-8 relaxation
        opts = {"tol": 1e-8, "acceptable_tol": 1e-6, "max_iter": 500, "mu_strategy": "adaptive",
                "bound_relax_factor": 0.0, **ipopt}
        self.nlp = NLPSolver(w, P, g, f_mx, ipopt=opts, expand=False, name="codesign",
                             nlpsol_options={"hess_lag": hess_lag, "jac_g": jac_g})

    def _interval_rows(self, j: int, k: int) -> np.ndarray:
        """Constraint rows of interval k of point j, in the order of the interval's residuals."""
        nx, ny, d = self.model.nx, len(OUTPUT_NAMES), self.mesh.degree
        lay = self.interval_constraints
        return np.concatenate([lay.slice(f"collocation{j}").start + k * nx * d + np.arange(nx * d),
                               lay.slice(f"continuity{j}").start + k * nx + np.arange(nx),
                               lay.slice(f"outputs{j}").start + k * ny * d + np.arange(ny * d)])

    def _interval_unknowns(self, j: int, k: int) -> np.ndarray:
        """Unknowns of interval k of point j: vec(Zk), z_next, vec(Yk), s."""
        nx, ny, d, N = self.model.nx, len(OUTPUT_NAMES), self.mesh.degree, self.mesh.intervals
        lay = self.layout
        z0 = lay.slice(f"Z{j}").start
        return np.concatenate([z0 + k * (d + 1) * nx + np.arange(nx * (d + 1)),
                               z0 + ((k + 1) % N) * (d + 1) * nx + np.arange(nx),
                               lay.slice(f"Y{j}").start + k * ny * d + np.arange(ny * d),
                               lay.slice("s").start + np.arange(len(self.variables))])

    # ------------------------------------------------------------------
    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        lo = {name: -np.inf for name in self.layout.names}
        hi = {name: np.inf for name in self.layout.names}
        lo["s"] = np.array([v.lower for v in self.variables]) / self.scale
        hi["s"] = np.array([v.upper for v in self.variables]) / self.scale
        lbx, ubx = self.layout.pack(lo), self.layout.pack(hi)
        theta_max = self.requirements.max_rotation_amplitude
        if theta_max is not None and self.model.nx == 4:
            for j in range(len(self.points)):
                sl = self.layout.slice(f"Z{j}")
                idx = np.arange(sl.start, sl.stop)[1::self.model.nx]   # row theta_r of Z (column-major)
                lbx[idx], ubx[idx] = -theta_max, theta_max
        return lbx, ubx

    def base_parameters(self, p: np.ndarray) -> list[np.ndarray]:
        """Base parameter vector of every operating point (the problem's, with its overrides)."""
        out = []
        for pt in self.points:
            q = PARAM_LAYOUT.unpack(p)
            q.update(pt.overrides)
            out.append(PARAM_LAYOUT.pack(q))
        return out

    def _guess(self, orbits: list[Orbit], values, metrics_list) -> np.ndarray:
        x = {"s": np.asarray(values, dtype=float) / self.scale}
        for j, orb in enumerate(orbits):
            x[f"Z{j}"] = orb.Z
            x[f"Y{j}"] = self.model.along("outputs", orb.Z[:, self.mesh.collocation_columns],
                                          self.mesh.collocation_phases(orb.widths), orb.p)
            x[f"M{j}"] = [metrics_list[j][name] for name in MEANS]
            if f"theta_f_range{j}" in self.layout.names:
                x[f"theta_f_range{j}"] = [orb.Z[0].max(), orb.Z[0].min()]
        if "t" in self.layout.names:
            x["t"] = 0.0
        w = self.layout.pack(x)
        if "t" in self.layout.names:
            w[self.layout.slice("t")] = float(np.max(np.asarray(self._costs(w, self._parameters(orbits)))))
        return w

    def _parameters(self, orbits: list[Orbit]) -> np.ndarray:
        return self.parameter_layout.pack({**{f"P{j}": o.p for j, o in enumerate(orbits)},
                                           **{f"h{j}": o.widths for j, o in enumerate(orbits)}})

    # ------------------------------------------------------------------
    def solve(self, p: np.ndarray, starts: list[dict] | None = None, max_passes: int = MAX_PASSES,
              verify: bool = True, progress=None) -> CodesignResult:
        """Optimise the design from the problem's parameters p (and further starting designs).

        Each start solves the orbits at its design (robust start of `OrbitSolver`), then the
        NLP in trust-region passes: each pass bounds the move of the scaled design, and the
        next pass starts from its orbits on a mesh re-adapted to them (at most `max_passes`).
        The best converged start is verified and reported; every start is listed.
        """
        t0 = time.perf_counter()
        initial = [v.initial for v in self.variables]
        designs = [initial] + [[start.get(v.name, v.initial) for v in self.variables] for start in (starts or [])]
        bases = self.base_parameters(p)
        runs = []
        for i, values in enumerate(designs):
            tick = None if progress is None else (
                lambda n, i=i: progress("codesign", i * max_passes + n, len(designs) * max_passes))
            runs.append(self._solve_from(bases, values, max_passes, tick))
            if tick:
                tick(max_passes)            # this start is done, whether or not it used every pass
        converged = [r for r in runs if r["stats"] is not None and r["stats"].success]
        best = min(converged, key=lambda r: r["stats"].f) if converged else runs[0]
        start_report = tuple({"initial": dict(zip([v.name for v in self.variables], r["initial"])),
                              "design": r["design"], "cost": r["stats"].f if r["stats"] else float("nan"),
                              "status": r["stats"].status if r["stats"] else r["message"],
                              "iterations": r["iterations"]} for r in runs)
        initial_cost = runs[0]["initial_cost"]
        if best["stats"] is None:
            return CodesignResult(False, "not_converged", best["message"], dict(zip(
                [v.name for v in self.variables], initial)), dict(zip([v.name for v in self.variables], initial)),
                float("nan"), initial_cost, (), (), {}, start_report)
        stats, orbits = best["stats"], best["orbits"]
        design = best["design"]
        kkt = {"ipopt_status": stats.status, "iterations": best["iterations"], "solve_time_s": best["time_s"],
               "constraint_violation": best["violation"], "passes": best["passes"],
               "wall_time_s": time.perf_counter() - t0, "method": self.method}
        if self.reduced is not None:
            kkt.update(orbit_solves=self.reduced.orbit_solves, newton_iterations=self.reduced.newton_iterations)
        params = [o.p for o in orbits]
        costs = np.asarray(self._costs(stats.x, self._parameters(orbits))).ravel()
        points = tuple(self._verify(o, float(c), verify) for o, c in zip(orbits, costs))
        sens = tuple(self.sensitivities(stats, orbits, best["floquet"]))
        if not stats.success:
            status, ok = "not_converged", False
            message = f"{stats.message} after {best['iterations']} iterations; the last iterate is reported"
        elif best.get("trust_region_limited", False):
            status, ok = "not_converged", False
            message = (f"no optimum within {best['passes']} trust-region passes ({best['iterations']} IPOPT "
                       "iterations): the last design is still moving; raise study.max_passes, or start from it")
        elif not all(pt.orbit.success for pt in points):
            status, ok = "not_verified", False
            message = "; ".join(f"point {j}: {pt.orbit.message}" for j, pt in enumerate(points) if not pt.orbit.success)
        elif self.requirements.require_stable and not all(pt.orbit.stable and pt.attracting for pt in points):
            status, ok = "unstable", False
            message = ("the optimum orbit is not the attracting steady state at every operating point; "
                       "add a stroke or rotation limit, or start from another design")
        else:
            status, ok = "optimal", True
            message = (f"optimum found ({stats.status}, {best['iterations']} iterations) and verified at "
                       f"{len(points)} operating point(s): stable, attracting, residual "
                       f"{max(pt.orbit.periodicity_residual for pt in points):.1e}")
        return CodesignResult(ok, status, message, design, dict(zip([v.name for v in self.variables], initial)),
                              float(stats.f), initial_cost, points, sens, kkt, start_report, tuple(params))

    def _start_orbits(self, bases, values, run: dict, where: str, warm: list[Orbit] | None = None):
        """Orbits of a design at every operating point (robust start of `OrbitSolver`, each on a mesh
        adapted to it; warm-started from `warm`, one orbit per point, where given) and the NLP guess
        from them; None (and run["message"]) if one has none."""
        orbits, metrics = [], []
        for j, base in enumerate(bases):
            p = self.design_parameters(base, values)
            res = None if warm is None else self.orbit_solver.solve(p, warm=warm[j])
            if res is None or res.status not in ("verified", "not_periodic"):
                res = self.orbit_solver.solve(p)
            if res.status not in ("verified", "not_periodic"):
                run["message"] = f"no periodic orbit at the {where}: {res.message}"
                return None
            orbits.append(res.orbit)
            metrics.append({name: res.metrics[name] for name in MEANS})
        return orbits, self._guess(orbits, values, metrics)

    def _solve_from(self, bases, values, max_passes: int, tick=None) -> dict:
        names = [v.name for v in self.variables]
        run = {"initial": list(values), "stats": None, "iterations": 0, "time_s": 0.0, "initial_cost": float("nan"),
               "design": dict(zip(names, values)), "message": "", "passes": 0}
        started = self._start_orbits(bases, values, run, "starting design")
        if started is None:
            return run
        orbits, w = started
        run["initial_cost"] = float(self._f_g(w, self._parameters([replace(o, p=b) for o, b in zip(orbits, bases)]))[0])
        lbx0, ubx0 = self.bounds()
        sl = self.layout.slice("s")
        schedule = [e for e in self.smoothing_schedule if e > max(b[EPS_THETA] for b in bases)
                    and self.model.nx == 4]                 # eps_theta smooths the lock of the full model
        stats = accepted = None
        for stage, eps in enumerate(schedule + [None]):
            # smoothing continuation: one pass at each wider eps_theta, then passes at the model's own
            final = eps is None
            stage_bases = [b if final else _with(b, EPS_THETA, eps) for b in bases]
            if stage:       # orbits at this stage's smoothing (from the last stage's), on meshes adapted to them
                warm = None
                if accepted is not None:
                    V, widths = self.layout.unpack(accepted[0].x), self.parameter_layout.unpack(accepted[1])
                    warm = [Orbit(V[f"Z{j}"], widths[f"h{j}"], b) for j, b in enumerate(stage_bases)]
                started = self._start_orbits(stage_bases, values, run, f"design of smoothing stage {stage}", warm)
                if started is None:
                    return run
                orbits, w = started
            P = self._parameters([replace(o, p=b) for o, b in zip(orbits, stage_bases)])
            radius = self.trust_radius if self.reduced is None else np.inf     # the reduced space needs none
            center, accepted, last_cost = w[sl].copy(), None, np.inf
            for _ in range(max_passes if final else 1):
                # trust region (full space): the scaled design may move by radius * max(|s|, 1) per pass
                lbx, ubx = lbx0.copy(), ubx0.copy()
                width = radius * np.maximum(np.abs(center), 1.0)
                lbx[sl] = np.maximum(lbx0[sl], center - width)
                ubx[sl] = np.minimum(ubx0[sl], center + width)
                stats = (self.reduced.solve(w, P, lbx, ubx, [o.p for o in orbits], accepted and accepted[0])
                         if self.reduced is not None else self.nlp.solve(w, P, self.lbg, self.ubg, lbx, ubx))
                run["iterations"] += stats.iterations
                run["time_s"] += stats.time_s
                run["passes"] += 1
                if tick:
                    tick(run["passes"])
                if not stats.success:
                    radius /= 4
                    if radius < MIN_TRUST_RADIUS or not np.isfinite(radius):
                        break
                    continue
                s_new = stats.x[sl]
                values = np.atleast_1d(s_new) * self.scale
                tol = 1e-6 * np.maximum(np.abs(s_new), 1.0)
                limited = bool(np.any((s_new - lbx[sl] < tol) & (lbx[sl] > lbx0[sl]))
                               or np.any((ubx[sl] - s_new < tol) & (ubx[sl] < ubx0[sl])))
                moved = float(np.max(np.abs(s_new - center) / np.maximum(np.abs(center), 1.0)))
                settled = abs(stats.f - last_cost) <= COST_CHANGE * abs(stats.f)
                floquet = self.reduced.floquet if self.reduced is not None else (np.zeros(0), np.zeros(0))
                accepted, center, last_cost = (stats, P, floquet), s_new.copy(), stats.f
                run["trust_region_limited"] = limited or (moved >= DESIGN_CHANGE and not settled)
                if not final or not run["trust_region_limited"]:
                    break
                if limited:
                    radius = min(2 * radius, MAX_TRUST_RADIUS)
                # re-adapt the mesh to the new orbits and continue from them
                V = self.layout.unpack(stats.x)
                new = []
                for j, base in enumerate(stage_bases):
                    orb = Orbit(V[f"Z{j}"], orbits[j].widths, self.design_parameters(base, values))
                    h = self.orbit_solver.widths_for(orb)
                    new.append(Orbit(self.orbit_solver.interpolate(orb, h), h, orb.p))
                ms = [{name: float(V[f"M{j}"][i]) for i, name in enumerate(MEANS)} for j in range(len(new))]
                w = self._guess(new, values, ms)
                P = self._parameters([replace(o, p=b) for o, b in zip(new, stage_bases)])
                orbits = new
        if accepted is None:
            run["message"] = f"IPOPT did not converge from this start ({stats.status})"
            return run
        stats, P, run["floquet"] = accepted
        V = self.layout.unpack(stats.x)
        s = np.atleast_1d(V["s"])
        values = s * self.scale
        run["design"] = dict(zip(names, (float(x) for x in values)))
        run["orbits"] = [Orbit(V[f"Z{j}"], P_h, self.design_parameters(b, values)) for j, (b, P_h) in
                         enumerate(zip(bases, [self.parameter_layout.unpack(P)[f"h{j}"] for j in range(len(bases))]))]
        g = np.asarray(self._g(stats.x, P)).ravel()
        run["violation"] = float(np.max(np.maximum(self.lbg - g, 0) + np.maximum(g - self.ubg, 0)))
        run["stats"] = stats
        return run

    def _g(self, w, P):
        return self._f_g(w, P)[1]

    # ------------------------------------------------------------------
    def _verify(self, orb: Orbit, cost: float, verify: bool) -> PointResult:
        """Verification of the orbit (module `orbit`) and CVODES time-marching from rest: the orbit is
        the attracting steady state if the march ends on it (within ATTRACTION x its residual)."""
        result = self.orbit_solver.result_of(orb, {"start": "codesign optimum"})
        if result.status == "not_periodic":
            result = self._refined(orb, result)
        if not verify:
            return PointResult(result, cost, True, float("nan"), 0)
        if self._march_integrator is None:
            self._march_integrator = self.orbit_solver.integrator.with_tolerance(MARCH_INTEGRATOR_TOLERANCE)
        march = march_to_steady_state(self._march_integrator, orb.p, np.zeros(self.model.nx), tol=MARCH_TOLERANCE,
                                      max_cycles=MARCH_CYCLES)
        distance = float(np.linalg.norm(march.initial_state - result.orbit.Z[:, 0])) if march.success else float("inf")
        threshold = ATTRACTION * max(result.periodicity_residual, MARCH_TOLERANCE)
        return PointResult(result, cost, bool(march.success and distance < threshold), distance, march.cycles)

    def _refined(self, orb: Orbit, coarse: OrbitResult) -> OrbitResult:
        """The optimum's orbit re-solved on a mesh REFINEMENT times finer (adapted to it, warm-started
        from it), where the optimisation mesh's CVODES residual misses the tolerance (the lock's ringing:
        see the README's *Accuracy*); `coarse` if that orbit does not verify either."""
        if self._fine_solver is None:
            mesh = replace(self.mesh, intervals=REFINEMENT * self.mesh.intervals)
            self._fine_solver = OrbitSolver(self.orbit_solver.structure, mesh, self.orbit_solver.verification)
        result = self._fine_solver.solve(orb.p, warm=orb)
        if not result.success:
            return coarse
        return replace(result, solver={**result.solver, "start": (
            f"codesign optimum, re-solved on {self._fine_solver.mesh.intervals} intervals: on "
            f"{self.mesh.intervals} its residual {coarse.periodicity_residual:.1e} missed the tolerance")})

    def sensitivities(self, stats: SolveStats, orbits: list[Orbit], floquet=(np.zeros(0), np.zeros(0))) -> list[dict]:
        """d(optimal cost)/d(bound) of every active design bound and requirement, physical units.

        From the multipliers: d f*/d b = -lambda (IPOPT's sign convention), times the scaling;
        `floquet` = (max |mu|, multiplier) of each point's stability margin (reduced space).
        """
        out = []
        V = self.layout.unpack(stats.x)
        lam_s = np.atleast_1d(self.layout.unpack(stats.lam_x)["s"])
        s = np.atleast_1d(V["s"])
        for i, v in enumerate(self.variables):
            lam = float(lam_s[i])
            x = float(s[i] * self.scale[i])
            for side, bound in (("lower", v.lower), ("upper", v.upper)):
                if not np.isfinite(bound):
                    continue
                active = abs(x - bound) <= ACTIVE_TOLERANCE * max(abs(bound), self.scale[i])
                if active and (lam < 0) == (side == "lower"):
                    out.append({"constraint": f"{v.name} {side} bound", "point": None, "bound": bound,
                                "value": x, "d_cost_d_bound": -lam / self.scale[i],
                                "unit": f"cost per {unit_of(v.name)}"})
        lam_rem = stats.lam_g[self.interval_constraints.size:]
        g = np.asarray(self._g(stats.x, self._parameters(orbits))).ravel()[self.interval_constraints.size:]
        lbg, ubg = self.lbg[self.interval_constraints.size:], self.ubg[self.interval_constraints.size:]
        for r, (name, j) in enumerate(self.remainder_rows):
            if name.startswith("definition") or name.startswith("theta_f range") or name.startswith("worst"):
                continue
            if lbg[r] == ubg[r]:
                continue
            lam = float(lam_rem[r])
            side, bound = ("lower", lbg[r]) if lam < 0 else ("upper", ubg[r])
            if not np.isfinite(bound) or abs(lam) < 1e-10 or abs(g[r] - bound) > 1e-6 * max(1, abs(bound)):
                continue
            scale, unit = {"min_lift": (GRAM_FORCE, "gf"), "max_aero_power": (1.0, "W"),
                           "max_stroke_amplitude": (DEG, "deg")}.get(name, (1.0, "unit of the constraint"))
            out.append({"constraint": f"{name} ({side})", "point": j, "bound": bound / scale, "value": g[r] / scale,
                        "d_cost_d_bound": -lam * scale, "unit": f"cost per {unit}"})
        bound = self.requirements.max_floquet_modulus
        for j, (rho, lam) in enumerate(zip(*floquet)):
            if abs(lam) >= 1e-10 and abs(rho - bound) <= ACTIVE_TOLERANCE * bound:
                out.append({"constraint": "max_floquet_modulus (upper)", "point": j, "bound": bound,
                            "value": float(rho), "d_cost_d_bound": -float(lam), "unit": "cost per unit of |mu|"})
        return out


class _ReducedSpace:
    """The co-design NLP in the reduced space of the outer unknowns u = (s, auxiliaries).

    The orbit blocks (Z, Y, M) of every operating point are eliminated: at each u,
    Newton's method solves the collocation equations (`PeriodicNewton`, from the
    orbit the last gradient predicts; before the first gradient, from the last orbit
    solved, stepping from its design towards u) and Y, M follow
    from Z. The implicit-function theorem gives dZ/ds (one condensed linear solve
    per design variable), so IPOPT sees the same NLP with exact first derivatives
    and the orbit equations satisfied at every iterate. Bounds on orbit unknowns
    (the rotation limit) and the stability margin (max |mu| of the monodromy)
    become constraints.
    """

    def __init__(self, solver: "CodesignSolver", ipopt: dict):
        self.solver = solver
        model, L = solver.model, solver.layout
        n_pts, nd = len(solver.points), len(solver.variables)
        self.orbit_blocks = [f"{b}{j}" for j in range(n_pts) for b in ("Z", "Y", "M")]
        self.outer = Layout.of(**{n: L.shape(n) for n in L.names if n not in self.orbit_blocks})
        self.cols = solver.mesh.collocation_columns
        # one collocation point: the outputs, the integrands of the cycle means, and their
        # derivatives along nd directions (dz, dp) of the state and the model parameters
        z, tau, p = ca.SX.sym("z", model.nx), ca.SX.sym("tau"), ca.SX.sym("p", PARAM_LAYOUT.size)
        dz, dp = ca.SX.sym("dz", model.nx, nd), ca.SX.sym("dp", PARAM_LAYOUT.size, nd)
        y = model.outputs(z, tau, p)
        integrands = _integrands(y)
        m = ca.vertcat(*[integrands[name] for name in MEANS])
        seeds = ca.vertcat(dz, dp)
        # SIMD loops over the collocation points (p and dp shared)
        self._node_values = Batched("reduced_node_values", [z, tau, p], [y, m], shared=(2,))
        self._nodes = Batched("reduced_node", [z, tau, p, dz, dp],
                              [y, m, ca.jtimes(y, ca.vertcat(z, p), seeds), ca.jtimes(m, ca.vertcat(z, p), seeds)],
                              shared=(2, 4))
        # the remainder rows the reduced NLP keeps (the mean definitions are eliminated) and their
        # Jacobian in the full-space unknowns
        ws, Ps = ca.SX.sym("w", L.size), ca.SX.sym("P", solver.parameter_layout.size)
        f, g = solver._remainder(ws, Ps)
        self.rows = np.array([r for r, (name, _) in enumerate(solver.remainder_rows)
                              if not name.startswith("definition")], dtype=int)
        e = ca.vertcat(f, g[self.rows.tolist()])
        self._remainder = InPlace(ca.Function("reduced_remainder", [ws, Ps], [e]))
        self._remainder_jacobian = InPlace(ca.Function("reduced_remainder_jacobian", [ws, Ps],
                                                       [ca.jacobian(e, ws)]))
        # bounds on orbit unknowns (the rotation limit) become constraints
        lbx, ubx = solver.bounds()
        orbit_index = np.concatenate([np.arange(L.slice(n).start, L.slice(n).stop) for n in self.orbit_blocks])
        self.bounded = orbit_index[np.isfinite(lbx[orbit_index]) | np.isfinite(ubx[orbit_index])]
        n_interval = solver.interval_constraints.size
        # the stability margin: max |Floquet multiplier| of every point (eigenvalues of the monodromy)
        self.rho_max = solver.requirements.max_floquet_modulus
        n_rho = 0 if self.rho_max is None else n_pts
        self.lbg = np.concatenate([solver.lbg[n_interval + self.rows], lbx[self.bounded], np.full(n_rho, -np.inf)])
        self.ubg = np.concatenate([solver.ubg[n_interval + self.rows], ubx[self.bounded],
                                   np.full(n_rho, self.rho_max or np.inf)])
        # parameter directions of the scaled design variables (columns)
        self._directions = np.zeros((PARAM_LAYOUT.size, nd))
        for i, v in enumerate(solver.variables):
            name, factor = DESIGN_VARIABLES[v.name][:2]
            self._directions[PARAM_LAYOUT.index(name), i] = factor * solver.scale[i]
        # d(full-space unknowns)/du: the identity on the outer blocks; orbit blocks filled per evaluation
        self._dw_du = np.zeros((L.size, self.outer.size))
        for name in self.outer.names:
            self._dw_du[L.slice(name), self.outer.slice(name)] = np.eye(self.outer.slice(name).stop
                                                                        - self.outer.slice(name).start)
        ipopt = {**REDUCED_IPOPT, **ipopt}
        self.nlp = callback_nlp(self.outer.size, self.lbg.size, self._evaluate, ipopt, name="codesign_reduced")
        self.nlp_warm = callback_nlp(self.outer.size, self.lbg.size, self._evaluate, {**WARM_START, **ipopt},
                                     name="codesign_reduced_warm")
        self._cache: dict = {}
        self.objective_scale = 1.0
        self.orbit_solves = self.newton_iterations = 0
        self.floquet = (np.zeros(0), np.zeros(0))        # (max |mu|, multiplier) per point of the last solve

    # ------------------------------------------------------------------
    def solve(self, w: np.ndarray, P: np.ndarray, lbx: np.ndarray, ubx: np.ndarray, solved_at,
              warm: SolveStats | None = None) -> SolveStats:
        """IPOPT in the reduced space from the full-space guess w, whose orbits solve the collocation
        equations at the model parameters `solved_at` (one vector per point); the result in full-space
        form. With `warm` (an earlier result near w), IPOPT starts from its multipliers, close to its
        barrier's end, instead of pushing the design off its active bounds."""
        solver, L = self.solver, self.solver.layout
        V = L.unpack(w)
        self.start(P, [V[f"Z{j}"] for j in range(len(solver.points))], solved_at)
        outer = lambda x: self.outer.pack({n: L.unpack(x)[n] for n in self.outer.names})   # noqa: E731
        u0 = outer(w)
        # objective scale: IPOPT's first limited-memory step (identity Hessian) moves the scaled
        # design by about FIRST_STEP, and the scaled objective is at most 1 in size
        self.objective_scale = 1.0
        try:
            f0, _, gradient, _ = self._evaluate(u0, True)
        except EvaluationError as err:
            return SolveStats(False, "Error", str(err), 0, 0.0, w, np.zeros(solver.ng), np.zeros(L.size))
        self.objective_scale = min(FIRST_STEP / max(float(np.max(np.abs(gradient))), 1e-300),
                                   1.0 / max(abs(f0), 1e-300))
        lbu, ubu = outer(lbx), outer(ubx)
        c = self.objective_scale
        if warm is None:
            stats = self.nlp.solve(u0, [], self.lbg, self.ubg, lbu, ubu)
        else:
            lam_g0 = np.concatenate([warm.lam_g[solver.interval_constraints.size + self.rows], warm.lam_x[self.bounded],
                                     self.floquet[1]])
            stats = self.nlp_warm.solve(u0, [], self.lbg, self.ubg, lbu, ubu, lam_g0=c * lam_g0,
                                        lam_x0=c * warm.lam_x[self._outer_index()])
        # IPOPT relaxes bounds by 1e-8 (relative); without that relaxation this NLP's line search
        # stalls near zero bounds (measured), so the design is clipped to its bounds
        stats = replace(stats, x=np.clip(stats.x, lbu, ubu), f=stats.f / c, lam_x=stats.lam_x / c,
                        lam_g=stats.lam_g / c)
        try:
            Zs = self._orbits(stats.x)
        except EvaluationError as err:
            return replace(stats, success=False, status="Error", message=str(err))
        full, _, rho, _ = self._point(stats.x, Zs, False)
        lam_x = np.zeros(L.size)
        lam_x[self._outer_index()] = stats.lam_x
        lam_g = np.zeros(solver.ng)
        n_b = self.rows.size + self.bounded.size
        lam_x[self.bounded] = stats.lam_g[self.rows.size:n_b]
        lam_g[solver.interval_constraints.size + self.rows] = stats.lam_g[:self.rows.size]
        # the stability margin's rows have no full-space counterpart: their values and multipliers
        self.floquet = (rho, stats.lam_g[n_b:])
        return replace(stats, x=full, lam_x=lam_x, lam_g=lam_g)

    def start(self, P: np.ndarray, Zs, solved_at) -> None:
        """Fix the NLP parameters P (bases and meshes of the points); orbits Zs solve the collocation
        equations at the model parameters `solved_at`, and the Newton solves start from them."""
        Q = self.solver.parameter_layout.unpack(P)
        self.P, self._cache = P, {}
        self.widths = [Q[f"h{j}"] for j in range(len(self.solver.points))]
        self.bases = [Q[f"P{j}"] for j in range(len(self.solver.points))]
        self.phases = [self.solver.mesh.collocation_phases(h) for h in self.widths]
        self.quadratures = [self.solver.mesh.quadrature(h) for h in self.widths]
        self.last = [(np.asarray(Z, dtype=float), np.asarray(q, dtype=float)) for Z, q in zip(Zs, solved_at)]
        self.tangents = [None] * len(self.last)       # (s, Z, dZ/ds) of each point's last gradient

    def _outer_index(self) -> np.ndarray:
        L = self.solver.layout
        return np.concatenate([np.arange(L.slice(n).start, L.slice(n).stop) for n in self.outer.names])

    # ------------------------------------------------------------------
    def _orbits(self, u: np.ndarray) -> list[np.ndarray]:
        """The orbits at u (cached for the last u, as is a failure: IPOPT asks for f and g apart)."""
        key = u.tobytes()
        if key not in self._cache:
            s = np.atleast_1d(self.outer.unpack(u)["s"])
            try:
                orbits = [self._orbit(j, s, self.solver.design_parameters(b, s * self.solver.scale))
                          for j, b in enumerate(self.bases)]
            except EvaluationError as err:
                orbits = err
            self._cache = {key: orbits}
        if isinstance(self._cache[key], EvaluationError):
            raise self._cache[key]
        return self._cache[key]

    def _orbit(self, j: int, s: np.ndarray, p: np.ndarray) -> np.ndarray:
        """Newton on the collocation equations of point j at the scaled design s (parameters p): from the
        orbit predicted by the last gradient's sensitivities; before the first gradient of a solve, from
        the last orbit solved, the parameters stepping towards p (halving the step) while a full step
        does not converge."""
        newton = self.solver.orbit_solver.newton
        h = self.widths[j]
        if self.tangents[j] is not None:
            s0, Z0, dZ = self.tangents[j]
            guess = Z0 + np.tensordot(s - s0, dZ, axes=1)
            status, Z, _, _, _, iterations = newton.correct(
                guess, newton.value(p), p, h, (np.zeros_like(guess), 1.0), newton.value(p), NEWTON_MAX_ITER,
                NEWTON_TOLERANCE, NEWTON_MAX_STEP)
            self.newton_iterations += iterations
            if status == "converged":
                self.last[j] = (Z, p)
                self.orbit_solves += 1
                return Z
            # a trial step too long for the prediction: IPOPT shortens it (measured on the benchmark: a
            # homotopy from the last orbit here cost 53 Newton iterations on average, 79 % of them all)
            raise EvaluationError(f"no orbit at point {j} near the predicted one (Newton: {status})")
        Z, q = self.last[j]
        t, step = 0.0, 1.0
        while t < 1.0:
            trial = min(1.0, t + step)
            target = q + trial * (p - q)
            lam = newton.value(target)
            status, Z_new, _, _, _, iterations = newton.correct(
                Z, lam, target, h, (np.zeros_like(Z), 1.0), lam, NEWTON_MAX_ITER, NEWTON_TOLERANCE, NEWTON_MAX_STEP)
            self.newton_iterations += iterations
            if status == "converged":
                Z, t, step = Z_new, trial, min(2 * step, 1.0)
                self.last[j] = (Z, target)
            else:
                step /= 2
                if step < MIN_HOMOTOPY_STEP:
                    raise EvaluationError(f"no orbit at point {j} near this design (Newton: {status})")
        self.orbit_solves += 1
        return Z

    def _evaluate(self, u: np.ndarray, jacobian: bool):
        """(f, g[, df/du, dg/du]) at u; where no orbit is found, values NaN (IPOPT shortens its step).
        The values at the last u are cached (IPOPT asks for f and g apart)."""
        try:
            Zs = self._orbits(u)
        except EvaluationError:
            if jacobian:
                raise
            return np.nan, np.full(self.lbg.size, np.nan)
        c = self.objective_scale
        key = ("values", u.tobytes(), c)
        if not jacobian and key in self._cache:
            return self._cache[key]
        w, dw_du, rho, drho = self._point(u, Zs, jacobian)
        (remainder,) = self._remainder(w, self.P)
        e = np.concatenate([remainder.ravel(), w[self.bounded], rho])
        self._cache[key] = (c * e[0], e[1:])
        if not jacobian:
            return self._cache[key]
        J_rho = np.zeros((rho.size, self.outer.size))
        J_rho[:, self.outer.slice("s")] = drho
        J = np.vstack([self._remainder_jacobian(w, self.P)[0] @ dw_du, dw_du[self.bounded], J_rho])
        return c * e[0], e[1:], c * J[0], J[1:]

    def _point(self, u: np.ndarray, Zs, jacobian: bool):
        """The full-space unknowns w at u with the orbits Zs (outputs and means from Z) and the stability
        margins; with `jacobian` also dw/du and d(margin)/ds, and each point's tangent for the next
        Newton start."""
        solver, L = self.solver, self.solver.layout
        nx, nd = solver.model.nx, len(solver.variables)
        blocks = self.outer.unpack(u)
        values = np.atleast_1d(blocks["s"]) * solver.scale
        dw_du = self._dw_du if jacobian else None
        n_rho = 0 if self.rho_max is None else len(Zs)
        rho, drho = np.zeros(n_rho), np.zeros((n_rho, nd))
        newton = solver.orbit_solver.newton
        for j, (Z, h, b) in enumerate(zip(Zs, self.widths, self.bases)):
            p = solver.design_parameters(b, values)
            n = len(self.cols)
            args = (Z[:, self.cols], np.reshape(self.phases[j], (1, n)), p)
            monodromy = None
            if not jacobian:
                Y, m = self._node_values(*args)
            else:
                dZ, monodromy = newton.sensitivities(Z, p, h, list(self._directions.T))
                dZ = np.stack(dZ)                                                  # (direction, state, node)
                self.tangents[j] = (np.atleast_1d(blocks["s"]).copy(), Z, dZ)
                Y, m, dY, dm = self._nodes(*args, dZ[:, :, self.cols].reshape(nd * nx, n),
                                           self._directions.ravel(order="F"))
                dY, dm = (a.reshape(nd, -1, n).transpose(1, 2, 0) for a in (dY, dm))     # (output, node, direction)
            blocks.update({f"Z{j}": Z, f"Y{j}": Y, f"M{j}": m @ self.quadratures[j]})
            if self.rho_max is not None:
                rho[j], drho[j] = self._floquet_modulus(Z, p, h, monodromy, dZ if jacobian else None)
            if jacobian:
                sl = self.outer.slice("s")
                dM = np.einsum("mkd,k->md", dm, self.quadratures[j])
                for name, block in ((f"Z{j}", dZ.transpose(1, 2, 0)), (f"Y{j}", dY), (f"M{j}", dM)):
                    dw_du[L.slice(name), sl] = block.reshape(-1, nd, order="F")
        return L.pack(blocks), dw_du, rho, drho

    def _floquet_modulus(self, Z, p, h, M=None, dZ=None):
        """max |mu| of the collocation monodromy M at the orbit Z and, with dZ (the sensitivities), its
        derivative in the scaled design: dM by forward differences of the monodromy along each
        direction (Z + t dZ_i, p + t dp_i), d|mu| = Re(conj(mu) w^T dM v / w^T v) / |mu|."""
        newton = self.solver.orbit_solver.newton
        M = newton.linearize(Z, p, h).monodromy if M is None else M
        mu, V = np.linalg.eig(M)
        k = int(np.argmax(np.abs(mu)))
        if dZ is None:
            return float(np.abs(mu[k])), None
        nu, W = np.linalg.eig(M.T)
        w, v = W[:, int(np.argmin(np.abs(nu - mu[k])))], V[:, k]
        grad = np.empty(len(dZ))
        for i, dz in enumerate(dZ):
            dM = (newton.linearize(Z + FLOQUET_STEP * dz, p + FLOQUET_STEP * self._directions[:, i], h).monodromy
                  - M) / FLOQUET_STEP
            dmu = (w @ dM @ v) / (w @ v)
            grad[i] = float(np.real(np.conj(mu[k]) * dmu)) / float(np.abs(mu[k]))
        return float(np.abs(mu[k])), grad


def _with(p: np.ndarray, index: int, value: float) -> np.ndarray:
    q = np.array(p, dtype=float)
    q[index] = value
    return q


def _starts(h):
    """Start phase of every interval of widths h."""
    return ca.vertcat(0, ca.cumsum(h)[:-1])


def _collocation_phases(mesh: Mesh, h):
    """Phase omega_e t of every collocation point (1 x intervals*degree, interval by interval)."""
    return ca.vec(ca.repmat(_starts(h).T, mesh.degree, 1) + ca.mtimes(ca.DM(mesh.roots[1:]), h.T)).T


def _quadrature(mesh: Mesh, h):
    """Quadrature weights of the collocation points for the cycle mean (they sum to 1)."""
    return ca.vec(ca.mtimes(ca.DM(mesh.weights), h.T)) / TWO_PI


def _integrands(Y) -> dict:
    """The integrands of the cycle means (MEANS) from outputs Y (one column per point); mean |D|
    is smoothed by DRAG_SMOOTHING."""
    out = {name: Y[i, :] for i, name in enumerate(OUTPUT_NAMES)}
    return {"mean_lift": out["lift"], "mean_drag": ca.sqrt(out["drag"] ** 2 + DRAG_SMOOTHING ** 2),
            "aero_power": out["aero_power"], "input_power": out["input_power"],
            "damping_power": out["damping_power"]}


def _cycle_means(Y, quad) -> dict:
    """The lifted cycle means (MEANS) from the outputs Y at the collocation points."""
    return {name: ca.mtimes(integrand, quad) for name, integrand in _integrands(Y).items()}


def unit_of(name: str) -> str:
    return {"K_r1": "N m/rad", "K_r2": "N m/rad^3", "K_f1": "N m/rad", "K_f2": "N m/rad^3",
            "mu_r": "N m s/rad", "frequency_hz": "Hz", "pterostigma_mass": "kg", "alpha_star_deg": "deg",
            "amplitude_deg": "deg"}.get(name, "unit (scaling factor)")


__all__ = ["CodesignSolver", "CodesignResult", "DesignVariable", "OperatingPoint", "Requirements",
           "Objective", "OrbitSymbols", "CustomTerm", "DESIGN_VARIABLES", "OBJECTIVES", "MEANS"]
