"""The orbits of a fit that collocation does not solve (the paper's lock form): shot orbits.

A fit follows one orbit per operating point as its parameters move (docs/model.md §9). Where the
orbit solver finds an orbit only by shooting on the CVODES cycle map (docs/model.md §6), the fit
follows it by Newton's method on the cycle map, from the fixed point its sensitivities predict, and
differentiates its metrics by the implicit-function theorem on the fixed point
(`orbit.shooting.shot_sensitivities`: CVODES sensitivities of one cycle to z(0) and to the fitted
parameters). The metrics are those of the collocated orbits: half the range of theta_f over the cycle,
and the cycle means of lift, |drag| and aero power, as CVODES quadratures.

The points are independent: `follow_all` and `metrics_all` share them out over THREADS lanes, each
with its own CVODES integrators (CasADi releases the GIL while CVODES runs).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from thorax_ocp.kernels.machine_code import THREADS, shared_out
from thorax_ocp.orbit.shooting import STROKE_SAMPLES, shoot, shooting_lanes, shot_sensitivities
from thorax_ocp.orbit.solver import OrbitSolver
from thorax_ocp.problem.measurements import COLUMNS


@dataclass
class ShotPoint:
    """The orbit an operating point follows: the cycle map's fixed point z (scaled state at tau = 0) at
    parameters p, and at scaled parameters s its sensitivity dz/ds (None: not yet). `dense`: the
    phases, states and cycle means of the cycle from z, where shooting integrated them."""

    z: np.ndarray
    p: np.ndarray
    s: np.ndarray | None = None
    dz: np.ndarray | None = None
    dense: tuple | None = None
    monodromy: np.ndarray | None = None     # at s, with dz


class ShotPoints:
    """Follow, measure and verify shot orbits of one orbit solver along the fit's parameter directions
    (the columns of dp/ds)."""

    def __init__(self, solver: OrbitSolver, directions: np.ndarray, lanes: int = THREADS):
        self.solver, self.directions = solver, directions
        self.integrator = solver.shooting_integrator
        self.lanes, self.coarse = shooting_lanes(self.integrator, lanes)
        self.solves = 0

    @staticmethod
    def point(orbit_z: np.ndarray, p: np.ndarray) -> ShotPoint:
        return ShotPoint(np.asarray(orbit_z, dtype=float).copy(), np.asarray(p, dtype=float))

    def follow_all(self, points: list[ShotPoint], ps: list[np.ndarray], s: np.ndarray) -> list[ShotPoint | None]:
        """`follow` of every point to its parameters, the points shared out over the lanes."""
        return self._each(lambda lane, point, p: self.follow(point, p, s, lane), points, ps)

    def metrics_all(self, points: list[ShotPoint], jacobian: bool) -> list[tuple]:
        """`metrics` of every point, shared out over the lanes."""
        return self._each(lambda lane, point: self.metrics(point, jacobian, lane), points)

    def _each(self, function: Callable, *columns) -> list:
        return shared_out(function, list(zip(*columns)), len(self.lanes))

    def follow(self, point: ShotPoint, p: np.ndarray, s: np.ndarray, lane: int = 0) -> ShotPoint | None:
        """The orbit of `point` at parameters p (scaled s), from the fixed point its sensitivity predicts:
        the chord method on the point's own monodromy, else Newton's method, else Newton's method from
        its own fixed point after a march; None if none converges."""
        guess = point.z if point.dz is None else point.z + point.dz @ (np.asarray(s) - point.s)
        tries = ([{"z0": guess, "settle": False, "jacobian": point.monodromy}] if point.monodromy is not None
                 else []) + [{"z0": guess, "settle": False}, {"z0": point.z}]
        for kwargs in tries:
            shot = shoot(self.lanes[lane], p, coarse=self.coarse[lane], samples=STROKE_SAMPLES, floquet=False,
                         **kwargs)
            if shot.success:
                self.solves += 1
                return ShotPoint(shot.state, np.asarray(p, dtype=float), dense=shot.dense)
        return None

    def metrics(self, point: ShotPoint, jacobian: bool, lane: int = 0) -> tuple[np.ndarray, np.ndarray | None]:
        """The metrics of COLUMNS at a shot orbit (file units) and, with `jacobian`, their derivatives in
        the scaled parameters (columns x k; the point's dz/ds is stored)."""
        integrator = self.lanes[lane]
        if jacobian:
            sens = shot_sensitivities(integrator, point.z, point.p, self.directions)
            point.dz, point.monodromy = sens.state, sens.monodromy
            means = {name: value for name, (value, _) in sens.means.items()}
            d = {name: derivative for name, (_, derivative) in sens.means.items()}
            stroke, d_stroke = sens.stroke_amplitude
        else:
            _, zs, means = point.dense or integrator.dense_means(point.z, point.p, STROKE_SAMPLES)[:3]
            stroke = 0.5 * (zs[0].max() - zs[0].min())
        lift, drag = means["lift"], means["abs_drag"]
        values = {"stroke_amplitude": stroke, "mean_lift": lift, "aero_power": means["aero_power"],
                  "lift_to_drag": lift / drag if drag > 0 else np.nan}
        out = np.array([values[c.metric] * c.factor for c in COLUMNS.values()])
        if not jacobian:
            return out, None
        ratio = (d["lift"] * drag - lift * d["abs_drag"]) / drag ** 2 if drag > 0 else np.full(len(d["lift"]), np.nan)
        derivatives = {"stroke_amplitude": d_stroke, "mean_lift": d["lift"], "aero_power": d["aero_power"],
                       "lift_to_drag": ratio}
        return out, np.array([derivatives[c.metric] * c.factor for c in COLUMNS.values()])

    def stable(self, point: ShotPoint) -> bool:
        """Whether the shot orbit is stable by the multipliers of its CVODES monodromy (that of its
        verification, `CycleIntegrator.precise`)."""
        monodromy = self.integrator.precise().monodromy(point.z, point.p)
        return bool(np.all(np.abs(np.linalg.eigvals(monodromy)) < 1))

    def verified(self, point: ShotPoint):
        """The shot orbit verified like any orbit (sampled on the solver's mesh, checked by CVODES)."""
        return self.solver.shooting(point.p, point.z, settle=False)
