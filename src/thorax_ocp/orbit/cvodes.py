"""CVODES time integration of the thorax model (independent of the NLP).

Used to verify every collocated orbit (docs/model.md §6): the cycle map
`z(2 pi) = Phi(z(0))` re-integrated at tight tolerance gives the
`periodicity_residual`, and its Jacobian (the variational equations,
integrated with the state) the monodromy matrix and the Floquet multipliers.
The same integrator time-marches to the steady state, the reference that the
tests and benchmarks compare against.
Cycle integrals of the outputs (lift, |drag|, powers) are CVODES quadratures,
integrated only where the means are asked for. CVODES calls the right-hand sides
and their Jacobians as compiled code (`machine_code.compiled`).
"""
from __future__ import annotations

import copy
from dataclasses import dataclass

import casadi as ca
import numpy as np

from thorax_ocp.kernels.machine_code import compiled, compiled_soon
from thorax_ocp.model.thorax import PARAM_LAYOUT, ThoraxModel

TWO_PI = 2 * np.pi
#: outputs integrated over a cycle (cycle means); drag enters as |D| (eq. 3)
QUADRATURES = ("lift", "abs_drag", "aero_power", "damping_power", "input_power")
#: absolute tolerance of the sensitivity states of `CycleIntegrator.parametric` at the loosest
SENSITIVITY_ATOL = 1e-8


class CycleIntegrator:
    """Cycle map, monodromy and dense cycle output of one model (CVODES, BDF).

    The right-hand sides are machine code (`machine_code.compiled`, once per machine and model
    structure) unless `jit` is False: CVODES calls them thousands of times a cycle, where
    CasADi's virtual machine takes 18 us a call (measured, case A).
    """

    def __init__(self, model: ThoraxModel, tol: float = 1e-10, max_steps: int = 200000,
                 variational_tol: float | None = None, jit: bool | None = None):
        """`tol`: CVODES rel/abs tolerance of the cycle map; `variational_tol`: of the
        monodromy matrix (default max(100 tol, 1e-8): Floquet multipliers need less)."""
        self.model, self._jit = model, jit
        z = ca.SX.sym("z", model.nx)
        tau = ca.SX.sym("tau")
        p = ca.SX.sym("p", PARAM_LAYOUT.size)
        ex = model.expressions(z, tau, p)
        quad = ca.vertcat(ex["lift"], ca.fabs(ex["drag"]), ex["aero_power"],
                          ex["damping_power"], ex["input_power"]) / TWO_PI
        # shared by the copies of `with_tolerance`; the quadratures and the variational equations
        # compiled on first use. The right-hand side is compiled whatever the build policy (the seeds
        # of orbits are integrated with it, and their round-off decides the adapted meshes), its
        # compiler running while the rest is built
        self._functions = {"ode": compiled_soon(_dae("cycle_ode", tau, z, p, ex["dz"]), jit, jacobian=True),
                           "symbols": (tau, z, p, ex["dz"], quad)}
        self._configure(tol, max_steps, variational_tol)

    def _configure(self, tol: float, max_steps: int, variational_tol: float | None) -> None:
        self.tol, self._max_steps, self._variational_tol = tol, max_steps, variational_tol
        self._opts = {"abstol": tol, "reltol": tol, "max_num_steps": max_steps}
        self._cycle = self._cycle_means = self._variational = self._precise = None
        self._dense: dict[int, ca.Function] = {}
        self._dense_means: dict = {}

    def _ode(self) -> ca.Function:
        """The right-hand side (waiting for its compiler the first time)."""
        if not isinstance(self._functions["ode"], ca.Function):
            self._functions["ode"] = self._functions["ode"]()
        return self._functions["ode"]

    def with_tolerance(self, tol: float, variational_tol: float | None = None) -> CycleIntegrator:
        """This integrator at another tolerance (the compiled model shared, nothing rebuilt)."""
        other = copy.copy(self)
        other._configure(tol, self._max_steps, variational_tol)
        return other

    def copy(self) -> CycleIntegrator:
        """This integrator with CVODES memories of its own (for another thread)."""
        return self.with_tolerance(self.tol, self._variational_tol)

    def precise(self) -> CycleIntegrator:
        """This integrator with its variational equations at its own tolerance, not the default 100 times
        looser: the paper lock's Floquet multipliers within 0.1 % of finite differences of the cycle map,
        not 1-2 % (docs/accuracy.md); at two to three times the monodromy's cost."""
        if self._precise is None:
            self._precise = self.with_tolerance(self.tol, self.tol)
        return self._precise

    @property
    def variational(self) -> ca.Function:
        """The variational equations dPhi/dtau = (df/dz) Phi integrated with the state over a cycle."""
        if self._variational is None:
            if "variational" not in self._functions:
                tau, z, p, dz, _ = self._functions["symbols"]
                Phi = ca.SX.sym("Phi", z.numel(), z.numel())
                A = ca.jacobian(dz, z)
                ode = _dae("variational_ode", tau, ca.vertcat(z, ca.vec(Phi)), p, ca.vertcat(dz, ca.vec(A @ Phi)))
                self._functions["variational"] = compiled(ode, self._jit,
                                                          jacobian=_newton_matrix(ode, A, tau, z, p))
            tol = self._variational_tol or max(100 * self.tol, 1e-8)
            self._variational = ca.integrator("variational", "cvodes", self._functions["variational"], 0.0, TWO_PI,
                                              {"abstol": tol, "reltol": tol, "max_num_steps": self._max_steps})
        return self._variational

    def cycle(self, z0, p, means: bool = False) -> tuple[np.ndarray, dict[str, float]]:
        """z(2 pi) from z(0), and with `means` the cycle means of QUADRATURES (else {})."""
        if not means:
            if self._cycle is None:
                self._cycle = ca.integrator("cycle", "cvodes", self._ode(), 0.0, TWO_PI, self._opts)
            return np.asarray(self._cycle(x0=z0, p=p)["xf"]).ravel(), {}
        if self._cycle_means is None:
            self._cycle_means = self._with_quadratures("cycle_means", TWO_PI)
        out = self._cycle_means(x0=z0, p=p)
        return np.asarray(out["xf"]).ravel(), dict(zip(QUADRATURES, np.asarray(out["qf"]).ravel()))

    def _with_quadratures(self, name: str, grid) -> ca.Function:
        """An integrator of the state and QUADRATURES from 0 to each phase of the grid."""
        if "quadratures" not in self._functions:
            tau, z, p_sym, dz, quad = self._functions["symbols"]
            self._functions["quadratures"] = compiled(_dae("cycle_ode_quadratures", tau, z, p_sym, dz, quad),
                                                      self._jit, jacobian=True)
        return ca.integrator(name, "cvodes", self._functions["quadratures"], 0.0, grid,
                             {**self._opts, "quad_err_con": True})

    def monodromy(self, z0, p) -> np.ndarray:
        """dz(2 pi)/dz(0), from the variational equations."""
        nx = self.model.nx
        x0 = np.concatenate([np.asarray(z0, dtype=float).ravel(), np.eye(nx).ravel(order="F")])
        xf = np.asarray(self.variational(x0=x0, p=p)["xf"]).ravel()
        return xf[nx:].reshape(nx, nx, order="F")

    def parametric(self, z0, p, directions, phases=()) -> dict:
        """One cycle from z0 with its first-order sensitivities: to z0 (the variational equations) and
        along the parameter directions (the k columns of dp/ds, forward sensitivities), at the given
        phases in (0, 2 pi) and at 2 pi (the last column). Returns `z` (nx x n), `dz0` (n x nx x nx),
        `ds` (n x nx x k), and `means`: {name of QUADRATURES: (cycle mean, d/dz0 (nx), d/ds (k))}. At
        the tolerance of the cycle map, the sensitivities with an absolute tolerance of SENSITIVITY_ATOL
        at the loosest (`_sensitivity_scale`)."""
        directions = np.asarray(directions, dtype=float).reshape(PARAM_LAYOUT.size, -1)
        nx, k = self.model.nx, directions.shape[1]
        grid = sorted({float(t) for t in phases if 0 < t < TWO_PI} | {TWO_PI})
        integrator = ca.integrator("parametric", "cvodes", self._parametric_ode(k), 0.0, grid,
                                   {**self._opts, "quad_err_con": True})
        c = self._sensitivity_scale()
        x0 = np.concatenate([np.asarray(z0, dtype=float).ravel(), np.eye(nx).ravel(order="F") / c, np.zeros(nx * k)])
        out = integrator(x0=x0, p=np.concatenate([np.asarray(p, dtype=float), directions.ravel(order="F") / c]))
        xs, q = np.asarray(out["xf"]), np.asarray(out["qf"])[:, -1]
        n = len(QUADRATURES)
        xs[nx:], q[n:] = c * xs[nx:], c * q[n:]
        dz0 = np.stack([xs[nx:nx + nx * nx, i].reshape(nx, nx, order="F") for i in range(len(grid))])
        ds = np.stack([xs[nx + nx * nx:, i].reshape(nx, k, order="F") for i in range(len(grid))])
        q_z0, q_s = q[n:n + n * nx].reshape(n, nx, order="F"), q[n + n * nx:].reshape(n, k, order="F")
        return {"phases": np.array(grid), "z": xs[:nx], "dz0": dz0, "ds": ds,
                "means": {name: (q[i], q_z0[i], q_s[i]) for i, name in enumerate(QUADRATURES)}}

    def _sensitivity_scale(self) -> float:
        """The factor c by which `parametric` divides its sensitivity states (they are linear in their
        initial values and forcing): CVODES's error test then holds them to reltol |S| + c abstol, an
        absolute tolerance of SENSITIVITY_ATOL where the state's is tighter. Paper lock, case A at 1e-10,
        7 design directions: 23000 steps a cycle at c = 1, 16500 at c = 100 (10000 for the state alone);
        at c = 100 the monodromy moves by 4e-5 and the parameter sensitivities by 2e-5 (relative), within
        their own error against central differences of the cycle map (7e-5). At c = 1000 (12900 steps)
        they move by 4e-4 and 5e-5, and the paper-lock co-design of case A took 23 IPOPT iterations, not 20."""
        return max(1.0, SENSITIVITY_ATOL / self.tol)

    def _parametric_ode(self, k: int) -> ca.Function:
        """The state, its sensitivities to z(0) (Phi) and along k parameter directions (S, with
        dS/dtau = A S + (df/dp) D), and the quadratures with theirs; p carries (p, vec(D))."""
        name = f"parametric_ode_{k}"
        if name not in self._functions:
            tau, z, p, dz, quad = self._functions["symbols"]
            nx = z.numel()
            Phi, S = ca.SX.sym("Phi", nx, nx), ca.SX.sym("S", nx, k)
            D = ca.SX.sym("D", p.numel(), k)
            A, qz = ca.jacobian(dz, z), ca.jacobian(quad, z)
            ode = ca.vertcat(dz, ca.vec(A @ Phi), ca.vec(A @ S + ca.jacobian(dz, p) @ D))
            quadratures = ca.vertcat(quad, ca.vec(qz @ Phi), ca.vec(qz @ S + ca.jacobian(quad, p) @ D))
            pd = ca.vertcat(p, ca.vec(D))
            dae = _dae(name, tau, ca.vertcat(z, ca.vec(Phi), ca.vec(S)), pd, ode, quadratures)
            self._functions[name] = compiled(dae, self._jit, jacobian=_newton_matrix(dae, A, tau, z, pd))
        return self._functions[name]

    def states_at(self, z0, p, phases) -> np.ndarray:
        """States (nx x n) at the given phases in [0, 2 pi] of the cycle from z0 (CVODES output at each)."""
        grid, inverse = np.unique(np.asarray(phases, dtype=float), return_inverse=True)
        later = grid[grid > 0]
        function = ca.integrator("states_at", "cvodes", self._ode(), 0.0, later.tolist(), self._opts)
        xs = np.asarray(function(x0=z0, p=p)["xf"]).reshape(self.model.nx, -1)
        if later.size < grid.size:
            xs = np.hstack([np.asarray(z0, dtype=float).reshape(-1, 1), xs])
        return xs[:, inverse]

    def dense(self, z0, p, samples: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Phases, states (nx x n) and outputs (ny x n) on a uniform grid over [0, 2 pi)."""
        if samples not in self._dense:
            grid = np.linspace(0.0, TWO_PI, samples + 1)[1:]
            self._dense[samples] = ca.integrator("dense", "cvodes", self._ode(), 0.0, grid, self._opts)
        phases = np.linspace(0.0, TWO_PI, samples + 1)[:-1]
        zs = np.asarray(self._dense[samples](x0=z0, p=p)["xf"])
        zs = np.hstack([np.asarray(z0, dtype=float).reshape(-1, 1), zs[:, :-1]])
        ys = self.model.along("outputs", zs, phases, p)
        return phases, zs, ys

    def dense_means(self, z0, p, samples) -> tuple[np.ndarray, np.ndarray, dict[str, float], np.ndarray]:
        """Phases and states (nx x n) of the cycle from z0, the cycle means of QUADRATURES, and z(2 pi),
        from one integration. `samples`: the number of phases of a uniform grid over [0, 2 pi), or
        the phases themselves (increasing, in [0, 2 pi), the first 0)."""
        phases = (np.linspace(0.0, TWO_PI, samples + 1)[:-1] if np.isscalar(samples)
                  else np.asarray(samples, dtype=float))
        key = samples if np.isscalar(samples) else phases.tobytes()
        if key not in self._dense_means:
            self._dense_means[key] = self._with_quadratures("dense_means", np.append(phases[1:], TWO_PI))
        out = self._dense_means[key](x0=z0, p=p)
        xs = np.asarray(out["xf"])
        zs = np.hstack([np.asarray(z0, dtype=float).reshape(-1, 1), xs[:, :-1]])
        means = dict(zip(QUADRATURES, np.asarray(out["qf"])[:, -1]))
        return phases, zs, means, xs[:, -1]

def _dae(name: str, tau, x, p, ode, quad=None) -> ca.Function:
    """An ODE in CasADi's integrator signature (t, x, z, p, u) -> (ode, alg, quad, zero),
    differentiable in x only (all CVODES needs)."""
    none = ca.SX(0, 1)
    return ca.Function(name, [tau, x, none, p, none], [ode, none, none if quad is None else quad, none],
                       ca.dyn_in(), ca.dyn_out(),
                       {"is_diff_in": [False, True, False, False, False],
                        "is_diff_out": [True, False, False, False]})


def _newton_matrix(dae: ca.Function, A, tau, z, p) -> ca.Function:
    """The Jacobian CVODES's Newton iterations use for the variational equations: blockdiag(A, ..., A).

    The exact Jacobian also holds d(A Phi)/dz (second derivatives of the model: a 5x larger
    function, 7 s of compilation against 1.4 s); an approximate Newton matrix changes only
    how fast CVODES's corrector converges, not the solution its error control accepts.
    """
    exact = dae.jacobian()
    inputs = [exact.sx_in(i) for i in range(exact.n_in())]
    A = ca.substitute(A, ca.vertcat(tau, z, p), ca.vertcat(inputs[0], inputs[1][:z.numel()], inputs[3]))
    blocks = dae.nnz_in(1) // z.numel()
    outputs = [ca.kron(ca.SX.eye(blocks), A) if exact.name_out(i) == "jac_ode_x"
               else ca.SX(*exact.size_out(i)) for i in range(exact.n_out())]
    return ca.Function(exact.name(), inputs, outputs, exact.name_in(), exact.name_out())


@dataclass(frozen=True)
class MarchResult:
    """Time-marching to a periodic steady state by repeated cycle maps."""

    success: bool
    message: str
    cycles: int
    initial_state: np.ndarray     # scaled z at the start of the last cycle
    change: float                 # ||Phi(z) - z|| over the last cycle (scaled state)
    means: dict


def march_to_steady_state(integrator: CycleIntegrator, p, z0, tol: float = 1e-8,
                          max_cycles: int = 2000) -> MarchResult:
    """Integrate cycle after cycle from z0 until the cycle map changes z by < tol; the
    means are those of the last cycle (integrated once more, with the quadratures)."""
    z = np.asarray(z0, dtype=float)
    change, means = np.inf, {}
    for n in range(1, max_cycles + 1):
        try:
            z_next, _ = integrator.cycle(z, p)
            if (change := float(np.linalg.norm(z_next - z))) < tol or n == max_cycles:
                means = integrator.cycle(z, p, means=True)[1]
        except RuntimeError as err:
            return MarchResult(False, f"integrator failed: {err}", n, z, np.inf, {})
        if change < tol:
            return MarchResult(True, "steady state", n, z, change, means)
        if not np.all(np.isfinite(z_next)):
            return MarchResult(False, "state diverged", n, z, np.inf, {})
        if n < max_cycles:
            z = z_next
    return MarchResult(False, f"no steady state within {max_cycles} cycles (last change {change:.2e})",
                       max_cycles, z, change, means)


def reference_steady_state(solver, p, z0=None, tol: float = 1e-8, max_cycles: int = 3000) -> MarchResult:
    """CVODES time-marching from rest (or z0) to the steady state with an orbit solver's integrator:
    the independent reference of tests and benchmarks."""
    z0 = np.zeros(solver.model.nx) if z0 is None else z0
    return march_to_steady_state(solver.integrator, p, z0, tol=tol, max_cycles=max_cycles)
