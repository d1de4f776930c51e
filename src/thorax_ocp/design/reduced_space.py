"""The co-design NLP in the reduced space: IPOPT on the design, the orbits eliminated.

At every design iterate, Newton's method solves the collocation equations of
each operating point's periodic orbit (docs/model.md §6; `newton.PeriodicNewton`)
and the outputs and cycle means follow from it; the implicit-function theorem
gives the exact gradient of the objective (eq. 5 and the others of §7) and of
the requirements. The stability margin (max |Floquet multiplier| of §6, of the
collocation monodromy) is a constraint differentiated through the monodromy's
eigenvalue. This is the default method for the full model, whose stiff lock
makes the collocation equations' Newton basin small.
"""
from __future__ import annotations

from dataclasses import replace

import casadi as ca
import numpy as np

from thorax_ocp.design.full_space import mean_integrands
from thorax_ocp.design.types import MEANS
from thorax_ocp.kernels.machine_code import Batched, InPlace
from thorax_ocp.model.layout import Layout
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit.ipopt import EvaluationError, SolveStats, callback_nlp
from thorax_ocp.orbit.solver import NEWTON_MAX_ITER, NEWTON_MAX_STEP, NEWTON_TOLERANCE

FIRST_STEP = 0.1               # reduced space: size of IPOPT's first step in the scaled design
MIN_HOMOTOPY_STEP = 1.0 / 64   # reduced space: smallest step of the parameters towards a design
# reduced space: IPOPT also stops when the scaled cost has changed by less than 1e-5 (relative) for 5
# iterations with a scaled optimality error below 1e-1. On case A the cost is rough (ripples of 1e-4 to
# 1e-3 relative over steps of 1e-3 in the scaled design, as the lock's contacts shift), so the gradient
# IPOPT sees is noisy at 5e-2: with an error bound of 1e-2 it creeps along the ripples (about 3x the
# iterations, the same cost within 1e-4); a change tolerance of 1e-4 can stop 1 % above the optimum
REDUCED_IPOPT = {"acceptable_tol": 1e-1, "acceptable_obj_change_tol": 1e-5, "acceptable_iter": 5}
FLOQUET_STEP = 1e-6            # reduced space: forward-difference step of the monodromy (scaled design)
WARM_START = {"warm_start_init_point": "yes", "mu_init": 1e-4, "warm_start_bound_push": 1e-6,
              "warm_start_mult_bound_push": 1e-6, "warm_start_slack_bound_push": 1e-6}   # IPOPT, later passes


class ReducedSpace:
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

    def __init__(self, solver, ipopt: dict):
        """`solver`: the co-design solver (`design.solver.CodesignSolver`) whose NLP this reduces."""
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
        integrands = mean_integrands(y)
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
        self._n_interval, self._n_rho = n_interval, n_rho
        self._bounded_lbx, self._bounded_ubx = lbx[self.bounded], ubx[self.bounded]
        # parameter directions of the scaled design variables (columns)
        self._directions = solver.directions()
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

    @property
    def lbg(self) -> np.ndarray:
        """Lower bounds of the reduced NLP's constraints (the full space's kept rows, the orbit bounds, the margin)."""
        return np.concatenate([self.solver.lbg[self._n_interval + self.rows], self._bounded_lbx,
                               np.full(self._n_rho, -np.inf)])

    @property
    def ubg(self) -> np.ndarray:
        """Upper bounds of the reduced NLP's constraints."""
        return np.concatenate([self.solver.ubg[self._n_interval + self.rows], self._bounded_ubx,
                               np.full(self._n_rho, self.rho_max or np.inf)])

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
    def _key(self, u: np.ndarray) -> bytes:
        """The cache key of u: that of the last u cached where u is within round-off of it (IPOPT asks
        again for a rejected trial point, rounded)."""
        last = self._cache.get("u")
        if last is not None and np.allclose(u, last, rtol=1e-12, atol=1e-14):
            return last.tobytes()
        return u.tobytes()

    def _orbits(self, u: np.ndarray) -> list:
        """The orbits at u (cached for the last u, as is a failure: IPOPT asks for f and g apart)."""
        key = self._key(u)
        if self._cache.get("orbits at") != key:
            s = np.atleast_1d(self.outer.unpack(u)["s"])
            try:
                orbits = self._solve_orbits(s, [self.solver.design_parameters(b, s * self.solver.scale)
                                                for b in self.bases])
            except EvaluationError as err:
                orbits = err
            self._cache = {"u": np.array(u, dtype=float), "orbits at": key, "orbits": orbits}
        if isinstance(self._cache["orbits"], EvaluationError):
            raise self._cache["orbits"]
        return self._cache["orbits"]

    def _solve_orbits(self, s: np.ndarray, ps: list[np.ndarray]) -> list:
        """The orbit of every point at the scaled design s (parameters ps)."""
        return [self._orbit(j, s, p) for j, p in enumerate(ps)]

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
            result = newton.correct(
                guess, newton.value(p), p, h, (np.zeros_like(guess), 1.0), newton.value(p), NEWTON_MAX_ITER,
                NEWTON_TOLERANCE, NEWTON_MAX_STEP)
            self.newton_iterations += result.iterations
            if result.status == "converged":
                self.last[j] = (result.Z, p)
                self.orbit_solves += 1
                return result.Z
            # a trial step too long for the prediction: IPOPT shortens it (measured on the benchmark: a
            # homotopy from the last orbit here cost 53 Newton iterations on average, 79 % of them all)
            raise EvaluationError(f"no orbit at point {j} near the predicted one (Newton: {result.status})")
        Z, q = self.last[j]
        t, step = 0.0, 1.0
        while t < 1.0:
            trial = min(1.0, t + step)
            target = q + trial * (p - q)
            lam = newton.value(target)
            result = newton.correct(
                Z, lam, target, h, (np.zeros_like(Z), 1.0), lam, NEWTON_MAX_ITER, NEWTON_TOLERANCE, NEWTON_MAX_STEP)
            self.newton_iterations += result.iterations
            if result.status == "converged":
                Z, t, step = result.Z, trial, min(2 * step, 1.0)
                self.last[j] = (Z, target)
            else:
                step /= 2
                if step < MIN_HOMOTOPY_STEP:
                    raise EvaluationError(f"no orbit at point {j} near this design (Newton: {result.status})")
        self.orbit_solves += 1
        return Z

    def _evaluate(self, u: np.ndarray, jacobian: bool):
        """(f, g[, df/du, dg/du]) at u; where no orbit is found, values NaN (IPOPT shortens its step).
        The values and the derivatives at the last u are cached (IPOPT asks for f and g apart)."""
        try:
            Zs = self._orbits(u)
        except EvaluationError:
            if jacobian:
                raise
            return np.nan, np.full(self.lbg.size, np.nan)
        c = self.objective_scale
        values, key = ("values", self._key(u), c), ("jacobian", self._key(u), c)
        if (key if jacobian else values) in self._cache:
            return self._cache[key if jacobian else values]
        w, dw_du, rho, drho = self._point(u, Zs, jacobian)
        (remainder,) = self._remainder(w, self.P)
        e = np.concatenate([remainder.ravel(), w[self.bounded], rho])
        self._cache[values] = (c * e[0], e[1:])
        if not jacobian:
            return self._cache[values]
        J_rho = np.zeros((rho.size, self.outer.size))
        J_rho[:, self.outer.slice("s")] = drho
        J = np.vstack([self._remainder_jacobian(w, self.P)[0] @ dw_du, dw_du[self.bounded], J_rho])
        self._cache[key] = (c * e[0], e[1:], c * J[0], J[1:])
        return self._cache[key]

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
        direction (Z + t dZ_i, p + t dp_i)."""
        newton = self.solver.orbit_solver.newton
        M = newton.linearize(Z, p, h).monodromy if M is None else M
        if dZ is None:
            return largest_modulus(M)
        return largest_modulus(M, [lambda i=i: (newton.linearize(
            Z + FLOQUET_STEP * dZ[i], p + FLOQUET_STEP * self._directions[:, i], h).monodromy - M) / FLOQUET_STEP
            for i in range(len(dZ))])


def largest_modulus(M: np.ndarray, derivatives=None) -> tuple[float, np.ndarray | None]:
    """max |mu| over the eigenvalues of M and, with `derivatives` (one callable per direction, each
    returning dM along it), its gradient d|mu| = Re(conj(mu) w^T dM v / w^T v) / |mu| (v, w the right
    and left eigenvectors)."""
    mu, V = np.linalg.eig(M)
    k = int(np.argmax(np.abs(mu)))
    if derivatives is None:
        return float(np.abs(mu[k])), None
    nu, W = np.linalg.eig(M.T)
    w, v = W[:, int(np.argmin(np.abs(nu - mu[k])))], V[:, k]
    grad = np.array([float(np.real(np.conj(mu[k]) * (w @ dM() @ v) / (w @ v))) for dM in derivatives])
    return float(np.abs(mu[k])), grad / float(np.abs(mu[k]))
