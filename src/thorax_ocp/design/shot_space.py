"""The co-design NLP on shot orbits: IPOPT on the design, every orbit a fixed point of the CVODES
cycle map (docs/model.md §6, §7).

On the paper's lock form (§4) collocation does not converge on most orbits, and the reduced space
(`reduced_space.ReducedSpace`) holds them by shooting instead. At each design iterate, Newton's
method on the cycle map (`orbit.shooting.shoot`: the chord method on the monodromy of the last
gradient's orbit, from the fixed point its sensitivities predict) finds the orbit of every
operating point. CVODES samples it at the nodes of the NLP's mesh (the states of the requirements
and of custom terms) and integrates its cycle means as quadratures (eq. 5 and the other objectives
of §7 take them exactly, |D| unsmoothed). The gradient is the implicit-function theorem on the
fixed point z* = Phi(z*, p(s)): one CVODES integration of the cycle with its sensitivities to z(0)
and along the design's parameter directions (`CycleIntegrator.parametric`) gives
dz*/ds = (I - M)^-1 dPhi/ds, and every node state and cycle mean moves by d/dz0 dz*/ds + d/ds. The
operating points are shared out over THREADS lanes, each with its own CVODES integrators. There is
no stability margin here (`design.solver.SHOT_MARGIN`).
"""
from __future__ import annotations

import numpy as np

from thorax_ocp.design.reduced_space import MIN_HOMOTOPY_STEP, ReducedSpace
from thorax_ocp.design.types import MEANS
from thorax_ocp.kernels.machine_code import THREADS, shared_out
from thorax_ocp.orbit.cvodes import TWO_PI
from thorax_ocp.orbit.ipopt import EvaluationError
from thorax_ocp.orbit.shooting import Shot, shoot, shooting_lanes

#: the CVODES quadrature of each cycle mean of the NLP
QUADRATURE_OF = {"mean_lift": "lift", "mean_drag": "abs_drag", "aero_power": "aero_power",
                 "input_power": "input_power", "damping_power": "damping_power"}
END_PHASE = 1e-9        # a node within this of 2 pi is the state at 0 (the orbit is periodic)
#: IPOPT on shot orbits: a limited-memory Hessian of 20 pairs (a design has a few variables), the LOQO
#: barrier update, and a trial point accepted after 3 cuts of its step. CVODES's own noise in a shot cost is
#: about 2e-8 (relative, paper lock at 1e-10): near the optimum the line search cut its steps down to
#: nothing, 4 shoots an iteration, on K_f1 alone (63 shoots in 9 iterations, 13 with the cap). Case A's
#: co-design (7 variables, 3 bounds active at the optimum, a flat valley in K_r2): 20 iterations to a cost of
#: 0.317797, against 47 with 6 pairs and the default update, 24 with the probing update
SHOT_IPOPT = {"limited_memory_max_history": 20, "mu_strategy": "adaptive", "mu_oracle": "loqo",
              "accept_after_max_steps": 3}


class ShotSpace(ReducedSpace):
    """The co-design NLP in the reduced space of the outer unknowns, its orbits shot (module docstring).

    `ReducedSpace` with its orbit blocks (Z, Y, M) from shot orbits: an orbit is the cycle map's
    fixed point z (scaled state at tau = 0), and Z its states at the mesh nodes."""

    def __init__(self, solver, ipopt: dict):
        super().__init__(solver, {**SHOT_IPOPT, **ipopt})
        integrator = solver.orbit_solver.shooting_integrator
        self.lanes, self.coarse = shooting_lanes(integrator, min(THREADS, len(solver.points)))
        self._integrated: dict[int, tuple] = {}    # per point: ((z, p) as bytes, its `parametric` integration)

    def start(self, P: np.ndarray, Zs, solved_at) -> None:
        """As `ReducedSpace.start`; the orbits Zs are sampled shot orbits, whose first node is the fixed point."""
        super().start(P, Zs, solved_at)
        self.last = [(np.asarray(Z, dtype=float)[:, 0].copy(), np.asarray(q, dtype=float)) for Z, q in zip(Zs, solved_at)]
        self.grids = []         # per point: the distinct node phases in [0, 2 pi) and every node's index in them
        for h in self.widths:
            phases = self.solver.mesh.node_phases(h)
            phases = np.where(phases > TWO_PI - END_PHASE, 0.0, phases)
            self.grids.append(np.unique(phases, return_inverse=True))

    # ------------------------------------------------------------------
    def _solve_orbits(self, s: np.ndarray, ps: list[np.ndarray]) -> list[Shot]:
        """The shot orbit of every point at the scaled design s (parameters ps), the points over the lanes."""
        return shared_out(lambda lane, j, p: self._orbit(j, s, p, lane), list(enumerate(ps)), len(self.lanes))

    def _orbit(self, j: int, s: np.ndarray, p: np.ndarray, lane: int = 0) -> Shot:
        """The orbit of point j at the scaled design s (parameters p): from the fixed point the last
        gradient predicts (chord method, then Newton's method, then a march from the last orbit's
        state); before the first gradient of a solve, from the last orbit, the parameters stepping
        towards p (halving the step) while a full step does not converge."""
        z_last, q = self.last[j]
        if self.tangents[j] is not None:
            s0, z0, dz, monodromy = self.tangents[j]
            guess = z0 + dz @ (s - s0)
            shot = self._shoot(j, p, lane, [{"z0": guess, "settle": False, "jacobian": monodromy},
                                            {"z0": guess, "settle": False}, {"z0": z_last}])
            if shot is None:
                raise EvaluationError(f"no orbit at point {j} near the predicted one (shooting)")
            return shot
        t, step, shot = 0.0, 1.0, None
        while t < 1.0:
            trial = min(1.0, t + step)
            target = q + trial * (p - q)
            found = self._shoot(j, target, lane, [{"z0": z_last, "settle": False}, {"z0": z_last}])
            if found is not None:
                shot, z_last, t, step = found, found.state, trial, min(2 * step, 1.0)
                self.last[j] = (z_last, target)
            else:
                step /= 2
                if step < MIN_HOMOTOPY_STEP:
                    raise EvaluationError(f"no orbit at point {j} near this design (shooting)")
        return shot

    def _shoot(self, j: int, p: np.ndarray, lane: int, tries: list[dict]) -> Shot | None:
        for kwargs in tries:
            shot = shoot(self.lanes[lane], p, coarse=self.coarse[lane], floquet=False, **kwargs)
            self.newton_iterations += shot.iterations
            if shot.success:
                self.orbit_solves += 1
                return shot
        return None

    # ------------------------------------------------------------------
    def _point(self, u: np.ndarray, shots, jacobian: bool):
        """The full-space unknowns w at u with the shot orbits (node states, outputs and cycle means), and
        no stability margins (`design.solver.SHOT_MARGIN`); with `jacobian` also dw/du, and each point's
        tangent for the next orbit's start."""
        solver, L = self.solver, self.solver.layout
        blocks = self.outer.unpack(u)
        s = np.atleast_1d(blocks["s"])
        values = s * solver.scale
        ps = [solver.design_parameters(b, values) for b in self.bases]
        done = shared_out(lambda lane, j, shot, p: self._one(j, shot, p, s, jacobian, lane),
                          list(zip(range(len(shots)), shots, ps)), len(self.lanes))
        dw_du = self._dw_du if jacobian else None
        sl = self.outer.slice("s")
        for orbit_blocks, derivatives in done:
            blocks.update(orbit_blocks)
            if jacobian:
                for name, block in derivatives.items():
                    dw_du[L.slice(name), sl] = block
        return L.pack(blocks), dw_du, np.zeros(0), np.zeros((0, len(solver.variables)))

    def _one(self, j: int, shot: Shot, p: np.ndarray, s: np.ndarray, jacobian: bool, lane: int):
        """Point j's orbit blocks {Z, Y, M} and, with `jacobian`, their derivatives in s (flattened rows x
        directions). Values and derivatives come from one integration with its sensitivities, kept for the
        orbit's last (z, p): IPOPT asks for the values first and for the gradient at the same point next."""
        integrator, z = self.lanes[lane], shot.state
        grid, index = self.grids[j]
        nx, nd = z.size, len(self.solver.variables)
        key = (z.tobytes(), p.tobytes())
        if self._integrated.get(j, (None,))[0] != key:
            self._integrated[j] = (key, integrator.parametric(z, p, self._directions, grid[1:]))
        out = self._integrated[j][1]
        monodromy = out["dz0"][-1]
        dz = np.linalg.solve(np.eye(nx) - monodromy, out["ds"][-1])
        states = np.hstack([z[:, None], out["z"][:, :-1]])
        means = {name: (value, d_z0 @ dz + d_s) for name, (value, d_z0, d_s) in out["means"].items()}
        Z = states[:, index]
        n = len(self.cols)
        args = (Z[:, self.cols], np.reshape(self.phases[j], (1, n)), p)
        M = np.array([means[QUADRATURE_OF[name]][0] for name in MEANS])
        blocks, derivatives = {f"Z{j}": Z, f"M{j}": M}, {}
        if not jacobian:
            blocks[f"Y{j}"] = self._node_values(*args)[0]
            return blocks, derivatives
        self.tangents[j] = (s.copy(), z, dz, monodromy)
        self.last[j] = (z, p)
        dstates = np.concatenate([dz[None], np.einsum("nij,jk->nik", out["dz0"][:-1], dz) + out["ds"][:-1]])
        dZ = dstates[index].transpose(2, 1, 0)                              # (direction, state, node)
        Y, _, dY, _ = self._nodes(*args, dZ[:, :, self.cols].reshape(nd * nx, n), self._directions.ravel(order="F"))
        blocks[f"Y{j}"] = Y
        derivatives = {f"Z{j}": dZ.transpose(1, 2, 0).reshape(-1, nd, order="F"),
                       f"Y{j}": dY.reshape(nd, -1, n).transpose(1, 2, 0).reshape(-1, nd, order="F"),
                       f"M{j}": np.array([means[QUADRATURE_OF[name]][1] for name in MEANS])}
        return blocks, derivatives
