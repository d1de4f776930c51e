"""The co-design NLP in the full space: every operating point's collocated periodic orbit
and the design, one transcription (docs/model.md §6-7, eqs. 5-7).

    min  aggregate_j f_j(M_j)        f_j: eq. (5) w1 (L_ref/L̄)² + w2 (D̄/L̄)², or max L̄,
                                          max L̄/D̄, min P̄_a (`types.Objective`)
    s.t. collocation and periodicity of orbit j (`orbit.collocation`), j = 1..n_points
         M_j = cycle means of orbit j (lifted: L̄, D̄ = mean |D| (eq. 3), P̄_a, P̄_in, P̄_damp; §6)
         L̄_j >= weight, P̄_a,j <= actuator power, Θ_f,j <= limit, max|θ_r| <= limit,
         under a four-bar drive |T_s| <= limit and |I| <= limit at every collocation point and
         mean V I <= limit (§12, `_drive_rows`),
         user constraints g(orbit) (`types.CustomTerm`),
         bounds of the design variables (defaults: the catalog's, eqs. 6-7 and positivity).

Design variables are scaled, x_i = scale_i s_i (scale = initial value, or the
catalog's typical value when that is zero), so IPOPT sees O(1) unknowns where
the raw values span 1e-7 (mu_r) to 1e-2 (K_f1); the model parameters of a
design follow from the catalog's parameter names and unit factors.

Structure matters for speed. The node outputs (lift, drag, powers, ...) and the
cycle means are lifted into unknowns, so the objective and user constraints
act on few variables and the Lagrangian Hessian stays sparse. The Hessian is
assembled from one SX Hessian per collocation interval (mapped over the mesh)
plus the SX Hessian of the cheap remainder (objective, means, user terms),
handed to IPOPT as `hess_lag`; CasADi's own MX Hessian of the mapped graph is
orders of magnitude slower. Interval widths and the fixed model parameters are
NLP parameters: one build serves every start, mesh pass and pattern.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from thorax_ocp.design.types import (
    MEANS,
    CustomTerm,
    DesignVariable,
    Objective,
    OperatingPoint,
    OrbitSymbols,
    Requirements,
)
from thorax_ocp.model import four_bar
from thorax_ocp.model.drive_train import crank_torque, current_branches, electrical_power
from thorax_ocp.model.layout import Layout
from thorax_ocp.model.thorax import OUTPUT_NAMES, PARAM_LAYOUT, ModelStructure, ThoraxModel
from thorax_ocp.orbit.collocation import TWO_PI, Mesh, interval_symbols, scatter
from thorax_ocp.orbit.ipopt import NLPSolver
from thorax_ocp.orbit.results import Orbit
from thorax_ocp.parts import limits
from thorax_ocp.problem import catalog

DRAG_SMOOTHING = 1e-7       # N: |D| ~ sqrt(D² + eps²) in the mean drag (eq. 3)
#: the parameters of each spring's law K1 d + K2 d³ (docs/model.md §2)
SPRING_LAWS = {"flap_spring": ("K_f1", "K_f2"), "rotation_spring": ("K_r1", "K_r2")}


class CodesignNLP:
    """The full-space co-design NLP of one model structure, mesh, design space and set of operating
    points: its layouts (unknowns, NLP parameters, interval constraints), the CasADi functions of its
    objective and constraints, bounds and guesses; with `full`, also IPOPT on it (`self.nlp`) with
    the structured exact derivatives."""

    def __init__(self, structure: ModelStructure, mesh: Mesh, variables: list[DesignVariable],
                 points: list[OperatingPoint], objective: Objective, requirements: Requirements,
                 custom: list[CustomTerm], ipopt: dict, full: bool):
        self.structure, self.mesh = structure, mesh
        self.variables, self.points = list(variables), list(points)
        self.objective, self.requirements, self.custom = objective, requirements, list(custom)
        self.model = ThoraxModel(structure)
        self.scale = np.array([v.initial if v.initial != 0 else catalog.design(v.name).scale
                               for v in self.variables], dtype=float)
        self._build(ipopt, full)

    # ------------------------------------------------------------------
    def design_parameters(self, base: np.ndarray, values) -> np.ndarray:
        """The model parameter vector of a design (file units) at one operating point's base."""
        p = np.array(base, dtype=float)
        for v, x in zip(self.variables, values):
            s = catalog.design(v.name)
            p[PARAM_LAYOUT.index(s.parameter)] = s.factor * x
        return p

    def _p_expression(self, base, s):
        """Model parameters as an expression of the scaled design s and the base vector."""
        p = [base[i] for i in range(PARAM_LAYOUT.size)]
        for i, v in enumerate(self.variables):
            d = catalog.design(v.name)
            p[PARAM_LAYOUT.index(d.parameter)] = d.factor * self.scale[i] * s[i]
        return ca.vertcat(*p)

    def directions(self) -> np.ndarray:
        """d(model parameters)/d(scaled design): one column per design variable."""
        out = np.zeros((PARAM_LAYOUT.size, len(self.variables)))
        for i, v in enumerate(self.variables):
            d = catalog.design(v.name)
            out[PARAM_LAYOUT.index(d.parameter), i] = d.factor * self.scale[i]
        return out

    def _build(self, ipopt: dict, full: bool) -> None:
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
        for limit in req.springs if full else ():
            blocks[f"{limit.name}_range"] = 2        # (max, min) of its deflection over every point's samples
        blocks["s"] = nd
        if self.objective.aggregate == "worst":
            blocks["t"] = 1
        self.layout = Layout.of(**blocks)
        self.parameter_layout = Layout.of(**{f"P{j}": PARAM_LAYOUT.size for j in range(n_pts)},
                                          **{f"h{j}": N for j in range(n_pts)},
                                          **({"parts": (limits.CONSTANTS.size, len(req.springs))} if req.springs else {}))
        # the held spring parts' constants (`parts.limits.CONSTANTS`), one column each (`solver._hold_parts`)
        self._parts_off = np.tile(limits.OFF[:, None], (1, len(req.springs)))
        self.part_constants = self._parts_off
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
        # the full space's derivatives (the reduced space has its own, `reduced_space.ReducedSpace`; building
        # these took 1.1 s of case A's 2.1 s build)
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
        deflections: dict = {}                   # spring -> its deflection at every point's collocation points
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
            if req.on_drive:
                rem += [(*row, j) for row in _drive_rows(req, out["flap_torque"], p_j, phase, quad)]
            for limit in req.springs:
                deflections.setdefault(limit.name, []).append(_deflection(limit.name, states, out))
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
        if req.springs:
            p_0 = self._p_expression(Qs["P0"], Vs["s"])
            for i, limit in enumerate(req.springs):
                K1, K2 = (p_0[PARAM_LAYOUT.index(k)] for k in SPRING_LAWS[limit.name])
                theta = ca.horzcat(*deflections[limit.name]).T
                if full:    # an epigraph: the exact Hessian takes its many near-active rows
                    hi, lo = Vs[f"{limit.name}_range"][0], Vs[f"{limit.name}_range"][1]
                    rem += [(theta - hi, -np.inf, 0.0, f"{limit.name} deflection range", None),
                            (theta - lo, 0.0, np.inf, f"{limit.name} deflection range", None)]
                else:       # the reduced spaces: one smooth row each (their limited-memory Hessian does not)
                    hi, lo = limits.smooth_max(theta), -limits.smooth_max(-theta)
                rem += [(*row, None) for row in limits.rows(limit, K1, K2, lo, hi, Qs["parts"][:, i])]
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
        self._lbg = np.concatenate([np.zeros(self.interval_constraints.size)] +
                                   [np.full(int(e.numel()), lo) for e, lo, _, _, _ in rem])
        self._ubg = np.concatenate([np.zeros(self.interval_constraints.size)] +
                                   [np.full(int(e.numel()), hi) for e, _, hi, _, _ in rem])
        # each spring's rows (its deflection range and limits), open where it is not held
        self._spring_rows = [self.interval_constraints.size + np.array(
            [r for r, (name, _) in enumerate(self.remainder_rows) if name.startswith(f"{limit.name} ")], dtype=int)
            for limit in req.springs]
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
        # the Jacobian of the gradient: CasADi's `hessian` colours the matrix symmetrically, which takes 10x
        # longer to build where a custom term over the cycle makes a dense block (24 s for a 600 x 600 one)
        rem_hessian = ca.triu(ca.jacobian(ca.gradient(sigma * f + ca.dot(lam_rem, g_rem), ws), ws))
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

    @property
    def lbg(self) -> np.ndarray:
        """Lower bounds of the constraints (a spring's rows open where it is not held)."""
        return self._row_bounds(self._lbg, -np.inf)

    @property
    def ubg(self) -> np.ndarray:
        """Upper bounds of the constraints (a spring's rows open where it is not held)."""
        return self._row_bounds(self._ubg, np.inf)

    def pin_unheld(self, lbx: np.ndarray, ubx: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Copies of the bounds with the deflection range of each spring not held fixed at its value in w:
        the NLP is then the one without it (IPOPT takes fixed variables out)."""
        lbx, ubx = lbx.copy(), ubx.copy()
        for limit, on in zip(self.requirements.springs, self._held()):
            if not on and f"{limit.name}_range" in self.layout.names:
                sl = self.layout.slice(f"{limit.name}_range")
                lbx[sl] = ubx[sl] = w[sl]
        return lbx, ubx

    def _held(self) -> np.ndarray:
        """Whether each spring of `requirements.springs` is held (its `part_constants` column's flag)."""
        return self.part_constants[limits.CONSTANTS.slice("held")].ravel()

    def _row_bounds(self, bounds: np.ndarray, open_value: float) -> np.ndarray:
        held = self._held()
        if all(held):
            return bounds
        out = bounds.copy()
        for rows, on in zip(self._spring_rows, held):
            if not on:
                out[rows] = open_value
        return out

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
        for name in self.layout.names:     # a spring's deflection range within a turn
            if name.endswith("spring_range"):
                lo[name], hi[name] = -np.pi, np.pi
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
        ranges = [limit.name for limit in self.requirements.springs if f"{limit.name}_range" in self.layout.names]
        x.update({f"{name}_range": 0.0 for name in ranges})   # set from w below
        w = self.layout.pack(x)
        for name in ranges:
            samples = np.concatenate([self.deflection_samples(name, w, j) for j in range(len(orbits))])
            w[self.layout.slice(f"{name}_range")] = [samples.max(), samples.min()]
        if "t" in self.layout.names:
            w[self.layout.slice("t")] = float(np.max(np.asarray(self._costs(w, self._parameters(orbits)))))
        return w

    def _parameters(self, orbits: list[Orbit]) -> np.ndarray:
        return self.parameter_layout.pack({**{f"P{j}": o.p for j, o in enumerate(orbits)},
                                           **{f"h{j}": o.widths for j, o in enumerate(orbits)},
                                           **({"parts": self.part_constants} if self.requirements.springs else {})})

    def deflection_samples(self, name: str, w: np.ndarray, j: int) -> np.ndarray:
        """A spring's deflection at the collocation points of point j's orbit in the unknowns w."""
        V = self.layout.unpack(w)
        Y = np.asarray(V[f"Y{j}"])
        return np.ravel(_deflection(name, np.asarray(V[f"Z{j}"])[:, self.mesh.collocation_columns],
                                    {n: Y[i] for i, n in enumerate(OUTPUT_NAMES)}))

    def _g(self, w, P):
        return self._f_g(w, P)[1]


def _deflection(name: str, states, out: dict):
    """A spring's deflection at the collocation points: theta_e - theta_f (the flap spring), theta_r
    (the rotation spring), from the states (theta_f first) and the outputs."""
    return out["theta_e"] - states[0, :] if name == "flap_spring" else out["theta_r"]


def _starts(h):
    """Start phase of every interval of widths h."""
    return ca.vertcat(0, ca.cumsum(h)[:-1])


def _drive_rows(req: Requirements, tau_e, p, phase, quad) -> list[tuple]:
    """The drive requirements' rows (expression, lower, upper, name) of one orbit: the crank torque
    T_s and the motor current's branches at every collocation point, the mean electrical input
    (docs/model.md §12), from the flap torques tau_e at the collocation phases."""
    n = int(phase.numel())
    links = ca.vertcat(*[p[PARAM_LAYOUT.index(k)] for k in four_bar.LINK_PARAMETERS])
    _, ratio, curvature = four_bar.excitation_function().map(n)(phase, ca.repmat(links, 1, n))
    omega, train = p[PARAM_LAYOUT.index("omega_e")], req.drive_train
    T = crank_torque(tau_e, ratio, curvature, omega, train.rocker_inertia if train else 0.0).T
    rows = []
    if req.max_crank_torque is not None:
        rows.append((T, -req.max_crank_torque, req.max_crank_torque, "max_crank_torque"))
    if req.max_motor_current_A is not None:
        driving, driven = current_branches(T, omega, train)
        rows += [(driving, -np.inf, req.max_motor_current_A, "max_motor_current"),
                 (driven, -req.max_motor_current_A, np.inf, "max_motor_current")]
    if req.max_drive_power_W is not None:
        rows.append((electrical_power(T, omega, train, quad), -np.inf, req.max_drive_power_W, "max_drive_power"))
    return rows


def _collocation_phases(mesh: Mesh, h):
    """Phase omega_e t of every collocation point (1 x intervals*degree, interval by interval)."""
    return ca.vec(ca.repmat(_starts(h).T, mesh.degree, 1) + ca.mtimes(ca.DM(mesh.roots[1:]), h.T)).T


def _quadrature(mesh: Mesh, h):
    """Quadrature weights of the collocation points for the cycle mean (they sum to 1)."""
    return ca.vec(ca.mtimes(ca.DM(mesh.weights), h.T)) / TWO_PI


def mean_integrands(Y) -> dict:
    """The integrands of the cycle means (MEANS) from outputs Y (one column per point); mean |D|
    is smoothed by DRAG_SMOOTHING."""
    out = {name: Y[i, :] for i, name in enumerate(OUTPUT_NAMES)}
    return {"mean_lift": out["lift"], "mean_drag": ca.sqrt(out["drag"] ** 2 + DRAG_SMOOTHING ** 2),
            "aero_power": out["aero_power"], "input_power": out["input_power"],
            "damping_power": out["damping_power"]}


def _cycle_means(Y, quad) -> dict:
    """The lifted cycle means (MEANS) from the outputs Y at the collocation points."""
    return {name: ca.mtimes(integrand, quad) for name, integrand in mean_integrands(Y).items()}
