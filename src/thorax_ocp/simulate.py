"""CVODES time integration of the thorax model (independent of the NLP).

Used to verify every collocated orbit (MODEL.md §6): the cycle map
`z(2 pi) = Phi(z(0))` re-integrated at tight tolerance gives the
`periodicity_residual`, and its Jacobian (the variational equations,
integrated with the state) the monodromy matrix and the Floquet multipliers.
The same integrator time-marches to the steady state, the reference that the
tests and benchmarks compare against.
Cycle integrals of the outputs (lift, |drag|, powers) are CVODES quadratures.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from .model import PARAM_LAYOUT, ThoraxModel

TWO_PI = 2 * np.pi
#: outputs integrated over a cycle (cycle means); drag enters as |D| (eq. 3)
QUADRATURES = ("lift", "abs_drag", "aero_power", "damping_power", "input_power")


class CycleIntegrator:
    """Cycle map, monodromy and dense cycle output of one model (CVODES, BDF)."""

    def __init__(self, model: ThoraxModel, tol: float = 1e-10, max_steps: int = 200000,
                 variational_tol: float | None = None):
        """`tol`: CVODES rel/abs tolerance of the cycle map; `variational_tol`: of the
        monodromy matrix (default max(100 tol, 1e-8): Floquet multipliers need less)."""
        self.model = model
        z = ca.SX.sym("z", model.nx)
        tau = ca.SX.sym("tau")
        p = ca.SX.sym("p", PARAM_LAYOUT.size)
        ex = model.expressions(z, tau, p)
        quad = ca.vertcat(ex["lift"], ca.fabs(ex["drag"]), ex["aero_power"],
                          ex["damping_power"], ex["input_power"]) / TWO_PI
        dae = {"x": z, "p": p, "t": tau, "ode": ex["dz"], "quad": quad}
        opts = {"abstol": tol, "reltol": tol, "max_num_steps": max_steps,
                "quad_err_con": True}
        self._cycle = ca.integrator("cycle", "cvodes", dae, 0.0, TWO_PI, opts)
        # variational equations dPhi/dtau = (df/dz) Phi, integrated with the state
        Phi = ca.SX.sym("Phi", model.nx, model.nx)
        variational = {"x": ca.vertcat(z, ca.vec(Phi)), "p": p, "t": tau,
                       "ode": ca.vertcat(ex["dz"], ca.vec(ca.mtimes(ca.jacobian(ex["dz"], z), Phi)))}
        vtol = max(100 * tol, 1e-8) if variational_tol is None else variational_tol
        self._variational = ca.integrator("variational", "cvodes", variational, 0.0, TWO_PI,
                                          {"abstol": vtol, "reltol": vtol, "max_num_steps": max_steps})
        self._dae, self._opts = dae, opts
        self._dense: dict[int, ca.Function] = {}

    def cycle(self, z0, p) -> tuple[np.ndarray, dict[str, float]]:
        """z(2 pi) from z(0), and the cycle means of QUADRATURES."""
        out = self._cycle(x0=z0, p=p)
        means = np.asarray(out["qf"]).ravel()
        return np.asarray(out["xf"]).ravel(), dict(zip(QUADRATURES, means))

    def monodromy(self, z0, p) -> np.ndarray:
        """dz(2 pi)/dz(0), from the variational equations."""
        nx = self.model.nx
        x0 = np.concatenate([np.asarray(z0, dtype=float).ravel(), np.eye(nx).ravel(order="F")])
        xf = np.asarray(self._variational(x0=x0, p=p)["xf"]).ravel()
        return xf[nx:].reshape(nx, nx, order="F")

    def dense(self, z0, p, samples: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Phases, states (nx x n) and outputs (ny x n) on a uniform grid over [0, 2 pi)."""
        if samples not in self._dense:
            grid = np.linspace(0.0, TWO_PI, samples + 1)[1:]
            self._dense[samples] = ca.integrator("dense", "cvodes", self._dae, 0.0, grid, self._opts)
        phases = np.linspace(0.0, TWO_PI, samples + 1)[:-1]
        zs = np.asarray(self._dense[samples](x0=z0, p=p)["xf"])
        zs = np.hstack([np.asarray(z0, dtype=float).reshape(-1, 1), zs[:, :-1]])
        ys = self.model.along("outputs", zs, phases, p)
        return phases, zs, ys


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
    """Integrate cycle after cycle from z0 until the cycle map changes z by < tol."""
    z = np.asarray(z0, dtype=float)
    change, means = np.inf, {}
    for n in range(1, max_cycles + 1):
        try:
            z_next, means = integrator.cycle(z, p)
        except RuntimeError as err:
            return MarchResult(False, f"integrator failed: {err}", n, z, np.inf, {})
        change = float(np.linalg.norm(z_next - z))
        if change < tol:
            return MarchResult(True, "steady state", n, z, change, means)
        if not np.all(np.isfinite(z_next)):
            return MarchResult(False, "state diverged", n, z, np.inf, {})
        z = z_next
    return MarchResult(False, f"no steady state within {max_cycles} cycles (last change {change:.2e})",
                       max_cycles, z, change, means)
