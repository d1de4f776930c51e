"""Study `fit`: model parameters calibrated against measured frequency responses.

Weighted least squares over the periodic orbits at every measured frequency
(docs/model.md §6, §9): chi2(theta) = sum over the data values of
r^2, r = (y_c(x_j(theta)) - m) / sd, where x_j is the collocated orbit of the
row's frequency and y_c one of the metrics of §6 (`measurements.COLUMNS`).

Levenberg-Marquardt on Gauss-Newton steps, the orbits eliminated through the
collocation equations (§6): at every trial theta, Newton's method
(`newton.PeriodicNewton`) solves each orbit from the one its sensitivities
predict, on the event mesh of its contacts (`event_meshes`); the implicit-function
theorem gives dZ/dtheta (one condensed linear solve per parameter), and the
metrics' derivatives follow from it exactly (the cycle means by their
quadrature, the stroke amplitude at its extremes). No time-marched inner loop.

The orbits are those of a bench sweep at the initial parameters: up the
frequencies (rows marked `down`: down them), each from the last, marching
across a fold where the last orbit ends; the fit then follows each of them.
The covariance is (J^T J)^-1 of that Jacobian (scaled by the reduced chi2 for
equal weights), its intervals Wald's (Student's t where scaled); the profile
likelihood traces chi2 along each parameter, the others refitted, by
continuation of the fit warm-started from the last profile point.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from thorax_ocp.calibration.shot_points import ShotPoint, ShotPoints
from thorax_ocp.calibration.statistics import (
    DCHI2_95,
    gauss_newton_covariance,
    profile_crossing,
    student_t_quantile,
)
from thorax_ocp.kernels.machine_code import THREADS, Batched, concurrently
from thorax_ocp.model.thorax import OUTPUT_NAMES, PARAM_LAYOUT
from thorax_ocp.orbit.collocation import TWO_PI
from thorax_ocp.orbit.cvodes import march_to_steady_state
from thorax_ocp.orbit.event_meshes import Alignment, align
from thorax_ocp.orbit.results import Orbit, OrbitResult
from thorax_ocp.orbit.solver import SHAPE_SAMPLES, WARM_RESEED_CYCLES, OrbitSolver
from thorax_ocp.orbit.starting_guesses import adapted_widths
from thorax_ocp.problem import catalog
from thorax_ocp.problem.fields import NORMAL_975
from thorax_ocp.problem.measurements import COLUMNS, Measurements

PROFILE_STOP = 2.5            # a profile side ends beyond this many times DCHI2_95
INITIAL_DAMPING = 1e-3        # Levenberg-Marquardt: mu = this x max diag(J^T J) at the start
MAX_DAMPING = 1e12            # ... and the fit stops when mu exceeds this x max diag(J^T J)
WIDTH_STEP = 1e-6             # central difference of theta_f at fixed phases in the nodes' motion (rad per unit)
MARCH_CYCLES = 600            # a bench-sweep jump: cycles of the march to the new steady state
MARCH_TOLERANCE = 1e-8
_DRAG, _LIFT, _POWER = (OUTPUT_NAMES.index(n) for n in ("drag", "lift", "aero_power"))


@dataclass(frozen=True)
class FitParameter:
    """A fitted parameter: its key path and model parameter, bounds and start (file units)."""

    key_path: str
    lower: float
    upper: float
    initial: float

    @property
    def scalar(self) -> catalog.Scalar:
        return catalog.key_path(self.key_path)

    @property
    def scale(self) -> float:
        """The unit of the scaled unknown: the start's size, else the catalog's typical value."""
        return abs(self.initial) if self.initial != 0 else self.scalar.scale


@dataclass(frozen=True)
class Profile:
    """chi2 along one parameter, the others refitted; its 95 % interval (None: not reached)."""

    key_path: str
    values: np.ndarray
    chi2: np.ndarray
    ci95: tuple[float | None, float | None]


@dataclass(frozen=True)
class FitResult:
    """Outcome of `FitSolver.solve` (file units; per data row and column of `measurements.COLUMNS`,
    NaN where a value was not measured)."""

    success: bool
    """The fit converged, the parameters are identifiable and every orbit is verified."""
    status: str
    """converged | max_iterations | stalled | not_identifiable | orbit_failed | not_verified."""
    message: str
    """What happened, and what to do where it failed."""
    parameters: tuple[FitParameter, ...]
    """The fitted parameters: key paths, bounds and starts."""
    estimate: np.ndarray
    """The estimates, one per parameter."""
    standard_error: np.ndarray
    """Standard errors of the estimates (NaN where not identifiable)."""
    ci95: np.ndarray
    """Wald 95 % intervals, k x 2."""
    at_bound: tuple[str | None, ...]
    """`lower` or `upper` where an estimate is at its bound, else None."""
    covariance: np.ndarray
    """Covariance of the estimates, k x k."""
    correlation: np.ndarray
    """Correlation of the estimates, k x k."""
    condition_number: float
    """Condition number of J^T J, the weighted Gauss-Newton matrix."""
    scaled: bool
    """Covariance scaled by the reduced chi2 (equal weights)."""
    chi2: float
    """Weighted sum of squared residuals at the estimate."""
    dof: int
    """Degrees of freedom: measured values minus parameters."""
    identifiable: bool
    """Whether the data determine every parameter."""
    identifiability: str
    """The undetermined combination of parameters, where there is one."""
    measured: np.ndarray
    """Measured values, rows x columns."""
    sd: np.ndarray
    """1-sigma errors of the measured values, rows x columns."""
    fitted: np.ndarray
    """Model values at the estimate, rows x columns."""
    initial_fitted: np.ndarray
    """Model values at the start, rows x columns."""
    initial_chi2: float
    """chi2 at the start."""
    orbits: tuple[OrbitResult, ...]
    """The verified orbit of every operating point at the estimate."""
    points: tuple[tuple[float, str], ...]
    """(frequency, direction) of every operating point."""
    row_point: np.ndarray
    """The operating point of every data row."""
    iterations: int
    """Gauss-Newton iterations."""
    profiles: tuple[Profile, ...] = ()
    """chi2 profiles, on request."""
    stats: dict = field(default_factory=dict)
    """Orbit solves, Newton iterations and times."""

    @property
    def reduced_chi2(self) -> float:
        return self.chi2 / self.dof if self.dof > 0 else math.nan

    @property
    def residuals(self) -> np.ndarray:
        return (self.fitted - self.measured) / self.sd


@dataclass
class _Point:
    """The orbit an operating point follows: node states on widths h (on the event mesh `alignment`, where
    its contacts are pinned) at parameters p, the base mesh of its event meshes, and at scaled parameters
    s its sensitivities dZ/ds and dh/ds (None: not yet)."""

    Z: np.ndarray
    h: np.ndarray
    p: np.ndarray
    base: np.ndarray
    alignment: Alignment | None = None
    s: np.ndarray | None = None
    dZ: np.ndarray | None = None
    dh: np.ndarray | None = None


class FitSolver:
    """The fit of `parameters` to `data` on one orbit solver (build once, fit and profile many).

    `sd`: the standard deviation of every data value (rows x columns, NaN where not measured);
    `scaled`: the covariance is scaled by the reduced chi2 (weights equal)."""

    def __init__(self, solver: OrbitSolver, parameters: list[FitParameter], data: Measurements, sd: np.ndarray,
                 scaled: bool = False):
        self.solver, self.parameters, self.data, self.scaled = solver, tuple(parameters), data, scaled
        self.measured = np.column_stack([data.values.get(c, np.full(data.frequency_hz.size, np.nan)) for c in COLUMNS])
        self.sd = np.where(np.isfinite(self.measured), sd, np.nan)
        self.entries = np.isfinite(self.measured)
        keys = sorted(set(zip(data.frequency_hz.tolist(), data.direction)), key=lambda k: (k[1] != "up", k[0]))
        self.points = tuple(keys)
        self.row_point = np.array([keys.index(k) for k in zip(data.frequency_hz.tolist(), data.direction)])
        k = len(parameters)
        self.theta0 = np.array([par.initial for par in parameters], dtype=float)
        self.scale = np.array([par.scale for par in parameters])
        self.lower = (np.array([par.lower for par in parameters]) - self.theta0) / self.scale
        self.upper = (np.array([par.upper for par in parameters]) - self.theta0) / self.scale
        # d p / d s of each scaled parameter (columns)
        self.directions = np.zeros((PARAM_LAYOUT.size, k))
        for i, par in enumerate(parameters):
            self.directions[PARAM_LAYOUT.index(par.scalar.parameter), i] = par.scalar.factor * par.scale
        self.shots = ShotPoints(solver, self.directions)        # the orbits collocation does not solve
        model = solver.model
        z, tau, p = ca.SX.sym("z", model.nx), ca.SX.sym("tau"), ca.SX.sym("p", PARAM_LAYOUT.size)
        dz, dtau, dp = ca.SX.sym("dz", model.nx, k), ca.SX.sym("dtau", 1, k), ca.SX.sym("dp", PARAM_LAYOUT.size, k)
        y = model.outputs(z, tau, p)
        self._node = Batched("fit_node", [z, tau, p, dz, dtau, dp],
                             [y, ca.jtimes(y, ca.vertcat(z, tau, p), ca.vertcat(dz, dtau, dp))], shared=(2, 5))
        self.orbit_solves = self.newton_iterations = self.marches = 0
        self._integrators = [solver.reseed_integrator] + [solver.reseed_integrator.with_tolerance(
            solver.reseed_integrator.tol) for _ in range(THREADS - 1)]
        self.progress = None            # progress(phase, done, total), while solving

    # ------------------------------------------------------------------
    def parameters_at(self, base: np.ndarray, s: np.ndarray, point: int) -> np.ndarray:
        """The model parameters at scaled s for an operating point (its drive frequency)."""
        q = np.asarray(base, dtype=float) + self.directions @ s
        q[PARAM_LAYOUT.index("omega_e")] = TWO_PI * self.points[point][0]
        return q

    def start(self, base: np.ndarray, s: np.ndarray) -> tuple[list[_Point] | None, str]:
        """The orbits of a bench sweep at s: up the frequencies from the lowest (the `down` rows: down from
        the highest), each followed by Newton from the last; where that fails or gives an unstable orbit
        (past a fold), marched from the last one to the new steady state and solved from there. The first
        of each sweep is solved from the problem alone, and sets the mesh (the finest an orbit needed to
        verify, `OrbitSolver.refined`). None and a message if an orbit is not found."""
        points: list[_Point | None] = [None] * len(self.points)
        for direction in ("up", "down"):
            chain = [j for j, (_, d) in enumerate(self.points) if d == direction]
            chain.sort(key=lambda j: self.points[j][0], reverse=direction == "down")
            last = None
            for j in chain:
                p = self.parameters_at(base, s, j)
                point = None if last is None else (self._follow([last], [p], s) or [None])[0]
                if point is None or not self._stable(point):
                    if last is None:
                        result = self.solver.solve(p)
                    else:
                        self.marches += 1
                        march = march_to_steady_state(self.solver.integrator, p, _state(last), MARCH_TOLERANCE,
                                                      MARCH_CYCLES)
                        result = self.solver.solve(p, state=march.initial_state)
                    if not result.success:
                        return None, (f"no orbit at {self.points[j][0]:g} Hz ({direction}) at the initial "
                                      f"parameters: {result.message}")
                    if result.solver.get("method") == "shooting":      # followed on the cycle map
                        point = self.shots.point(result.orbit.Z[:, 0], p)
                    else:
                        while self.solver.mesh.intervals < result.orbit.widths.size:
                            self.solver = self.solver.finer
                        point = self._collocated(result.orbit)
                    if point is None:
                        return None, (f"the orbit at {self.points[j][0]:g} Hz ({direction}) solves no collocation "
                                      f"equations on {self.solver.mesh.intervals} intervals: raise "
                                      "discretization.intervals")
                points[j] = last = point
        for j, pt in enumerate(points):                 # a later orbit refined the mesh: all onto it
            if isinstance(pt, _Point) and pt.h.size != self.solver.mesh.intervals:
                points[j] = self._collocated(Orbit(pt.Z, pt.h, pt.p))
                if points[j] is None:
                    return None, (f"no collocated orbit at {self.points[j][0]:g} Hz on "
                                  f"{self.solver.mesh.intervals} intervals")
        return points, ""

    def _collocated(self, orbit: Orbit) -> _Point | None:
        """An orbit as a point of the fit: on this solver's mesh (re-solved there if it is on another),
        on the event mesh of its contacts; None where it solves no collocation equations (shooting)."""
        if orbit.widths.size != self.solver.mesh.intervals:
            result = self.solver.solve_on_mesh(orbit.p, orbit, fallbacks=False, ipopt=False)
            if result.status == "not_converged":
                return None
            orbit = result.orbit
        return self._newton(orbit.widths, orbit.widths, orbit.Z, orbit.p, plain=True)

    def _stable(self, point: _Point) -> bool:
        """Whether an orbit is stable by the multipliers of its collocation monodromy."""
        if isinstance(point, ShotPoint):
            return self.shots.stable(point)
        monodromy = self.solver.newton.linearize(point.Z, point.p, point.h).monodromy
        return bool(np.all(np.abs(np.linalg.eigvals(monodromy)) < 1))

    def metrics(self, point: _Point, jacobian: bool) -> tuple[np.ndarray, np.ndarray | None]:
        """The metrics of COLUMNS at an orbit (file units) and, with `jacobian`, their derivatives in the
        scaled parameters (columns x k): the orbit's sensitivities (stored in `point`) move its node states
        and, on an event mesh, its events' phases and so its nodes' phases and quadrature weights."""
        if isinstance(point, ShotPoint):
            return self.shots.metrics(point, jacobian)
        mesh, Z, h, p = self.solver.mesh, point.Z, point.h, point.p
        k, nx = len(self.parameters), self.solver.model.nx
        cols = mesh.collocation_columns
        n = cols.size
        if jacobian:
            a = point.alignment
            tangents, _ = self.solver.newton.sensitivities(Z, p, h if a is None else a, list(self.directions.T), True)
            point.dZ = np.stack([dZ for dZ, _ in tangents])                  # (direction, state, node)
            point.dh = np.stack([np.zeros_like(h) if a is None else a.mesh.widths(a.phases + de) - h
                                 for _, de in tangents])                     # (direction, interval)
            dz = point.dZ[:, :, cols].reshape(k * nx, n)
            dtau = np.stack([mesh.collocation_phases(dh) for dh in point.dh])
        else:
            dz, dtau = np.zeros((k * nx, n)), np.zeros((k, n))
        y, dy = self._node(Z[:, cols], np.reshape(mesh.collocation_phases(h), (1, n)), p, dz, dtau,
                           self.directions.ravel(order="F"))
        dy = dy.reshape(k, -1, n)                                           # (direction, output, node)
        w = mesh.quadrature(h)
        lift, drag, power = y[_LIFT] @ w, np.abs(y[_DRAG]) @ w, y[_POWER] @ w
        dense = np.linspace(0, TWO_PI, SHAPE_SAMPLES, endpoint=False)
        theta_f = mesh.interpolate(Z[:1], h, dense)[0]
        extremes = dense[[int(np.argmax(theta_f)), int(np.argmin(theta_f))]]
        stroke = 0.5 * (theta_f.max() - theta_f.min())
        values = {"stroke_amplitude": stroke, "mean_lift": lift, "aero_power": power,
                  "lift_to_drag": lift / drag if drag > 0 else math.nan}
        out = np.array([values[c.metric] * c.factor for c in COLUMNS.values()])
        if not jacobian:
            return out, None
        dw = np.stack([mesh.quadrature(dh) for dh in point.dh])            # (direction, collocation point)
        d_lift = dy[:, _LIFT] @ w + dw @ y[_LIFT]
        d_drag = (np.sign(y[_DRAG]) * dy[:, _DRAG]) @ w + dw @ np.abs(y[_DRAG])
        d_power = dy[:, _POWER] @ w + dw @ y[_POWER]
        # theta_f at the extremes' phases: its node values move, and so do the nodes (a central difference)
        at = np.stack([mesh.interpolate(point.dZ[i, :1], h, extremes)[0]
                       + (mesh.interpolate(Z[:1], h + WIDTH_STEP * dh, extremes)[0]
                          - mesh.interpolate(Z[:1], h - WIDTH_STEP * dh, extremes)[0]) / (2 * WIDTH_STEP)
                       for i, dh in enumerate(point.dh)])
        ratio = (d_lift * drag - lift * d_drag) / drag ** 2 if drag > 0 else np.full(k, math.nan)
        derivatives = {"stroke_amplitude": 0.5 * (at[:, 0] - at[:, 1]), "mean_lift": d_lift, "aero_power": d_power,
                       "lift_to_drag": ratio}
        return out, np.array([derivatives[c.metric] * c.factor for c in COLUMNS.values()])

    def _measured(self, points: list[_Point], jacobian: bool) -> list[tuple]:
        """`metrics` of every point (the shot ones shared out over the lanes of `shots`)."""
        return _by_kind(points, lambda j: self.metrics(points[j], jacobian),
                        lambda shot: self.shots.metrics_all([points[j] for j in shot], jacobian))

    def _follow(self, points: list[_Point], ps: list[np.ndarray], s: np.ndarray) -> list[_Point] | None:
        """The orbits of `points` at new parameters ps (scaled s): `_predicted`, and where that fails
        `_reseeded` from seeds simulated in parallel; None where one is not found."""
        new = _by_kind(points, lambda j: self._predicted(points[j], ps[j], s),
                       lambda shot: self.shots.follow_all([points[j] for j in shot], [ps[j] for j in shot], s))
        missing = [j for j, pt in enumerate(new) if pt is None and isinstance(points[j], _Point)]
        if missing and self.solver.structure.kind == "full":
            for j, seed in zip(missing, self._seeds([(ps[j], points[j].Z[:, 0]) for j in missing])):
                new[j] = None if seed is None else self._reseeded(points[j], ps[j], seed)
                if new[j] is None:
                    break
        return None if any(pt is None for pt in new) else new

    def _predicted(self, point: _Point, p: np.ndarray, s: np.ndarray) -> _Point | None:
        """Newton from the orbit the point's sensitivities predict at p (scaled s); None if it fails."""
        if point.dZ is None:
            return self._newton(point.h, point.base, point.Z, p)
        h = point.h + np.tensordot(s - point.s, point.dh, axes=1)
        if np.any(h <= 0):
            h = point.h
        return self._newton(h, point.base, point.Z + np.tensordot(s - point.s, point.dZ, axes=1), p)

    def _seeds(self, jobs: list[tuple[np.ndarray, np.ndarray]]) -> list:
        """For each (p, scaled x(0)), a seed re-simulated by WARM_RESEED_CYCLES CVODES cycles (the orbit
        solver's warm re-seed: it places the lock's contacts where they now are; None if CVODES fails), the
        jobs shared out over THREADS threads, each with its own integrator."""
        chunks = [(jobs[i::len(self._integrators)], integrator) for i, integrator in enumerate(self._integrators)]
        done = concurrently(*(lambda c=c, ig=ig: [self.solver.simulated_seed(p, z, WARM_RESEED_CYCLES, ig)
                                                  for p, z in c] for c, ig in chunks if c))
        out = [None] * len(jobs)
        for i, seeds in enumerate(done):
            out[i::len(self._integrators)] = seeds
        return out

    def _reseeded(self, point: _Point, p: np.ndarray, seed) -> _Point | None:
        """Newton from a re-simulated seed: on the point's base mesh, then on a mesh adapted to the seed,
        which becomes the point's base (the lock's contacts moved too far for the old one)."""
        reached = self._newton(point.base, point.base, self.solver.on_mesh(seed, point.base), p)
        if reached is None:
            h = adapted_widths(self.solver.model, seed, p, self.solver.mesh.intervals)
            reached = self._newton(h, h, self.solver.on_mesh(seed, h), p, plain=True)
        return reached

    def _newton(self, h: np.ndarray, base: np.ndarray, guess: np.ndarray, p: np.ndarray,
                plain: bool = False) -> _Point | None:
        """Newton on the collocation equations at p from `guess` (node states on the mesh h): on the event
        mesh of its contacts on the base mesh (full model; kept if its events stay consistent), on h itself
        where it has none (or, with `plain`, where that fails). On one base, chi2 is a smooth function of
        the parameters between the lock's grazings."""
        aligned = align(self.solver.mesh, guess, h, p, base) if self.solver.structure.kind == "full" else None
        for mesh_h, Z0 in ([aligned] if aligned else []) + ([(h, guess)] if plain or not aligned else []):
            result, ok = self.solver.correct_at(Z0, p, mesh_h)
            self.newton_iterations += result.iterations
            if not ok:
                continue
            self.orbit_solves += 1
            if mesh_h is h:
                return _Point(result.Z, h, p, base)
            return _Point(result.Z, result.h.widths, p, base, result.h)
        return None

    def evaluate(self, points: list[_Point], base, s, jacobian: bool, follow: bool = True):
        """(points, residuals, J) at scaled s: the orbits followed from `points` (unless `follow`: they
        are at s already), the weighted residuals of every data value and, with `jacobian`, their
        derivatives in s. (None, None, None) where an orbit is lost."""
        if follow:
            points = self._follow(points, [self.parameters_at(base, s, j) for j in range(len(points))], s)
            if points is None:
                return None, None, None
        values, derivatives = zip(*self._measured(points, jacobian))
        for pt in points:
            pt.s = np.array(s, dtype=float)
        model = np.stack(values)[self.row_point]                           # rows x columns
        r = ((model - self.measured) / self.sd)[self.entries]
        if not jacobian:
            return points, r, None
        J = (np.stack(derivatives)[self.row_point] / self.sd[:, :, None])[self.entries]
        return points, r, J

    # ------------------------------------------------------------------
    def minimize(self, points, base, s, free: np.ndarray, max_iterations: int, tolerance: float):
        """Levenberg-Marquardt from s (the orbits `points` at s) over the free scaled parameters, within
        the bounds; returns (points, s, r, J, status, iterations). Converged: the Gauss-Newton step
        would lower chi2 by at most `tolerance` x chi2, or the last step changed chi2 and s by less.
        Stalled: no step, however short, finds the orbits."""
        points, r, J = self.evaluate(points, base, s, True, follow=False)
        mu = None
        for iteration in range(1, max_iterations + 1):
            g, A = J.T @ r, J.T @ J
            step_free = free & ~(((s <= self.lower) & (g > 0)) | ((s >= self.upper) & (g < 0)))
            chi2 = float(r @ r)
            if not step_free.any():
                return points, s, r, J, "converged", iteration - 1
            Af, gf = A[np.ix_(step_free, step_free)], g[step_free]
            top = max(float(np.max(np.diag(Af))), 1e-300)
            floor = np.maximum(np.diag(Af), 1e-12 * top)
            gauss_newton = -np.linalg.lstsq(Af, gf, rcond=None)[0]
            if -(gf @ gauss_newton) <= tolerance * chi2 or chi2 < 1e-24:     # its predicted decrease
                return points, s, r, J, "converged", iteration - 1
            mu = INITIAL_DAMPING * top if mu is None else mu
            while True:
                delta = np.zeros_like(s)
                delta[step_free] = np.linalg.solve(Af + mu * np.diag(floor), -gf)
                trial = np.clip(s + delta, self.lower, self.upper)
                step = trial - s
                predicted = -(2 * g @ step + step @ A @ step)
                new, r_new, _ = self.evaluate(points, base, trial, False)
                if new is not None and float(r_new @ r_new) < chi2:
                    break
                mu *= 4
                tiny = np.max(np.abs(step)) <= math.sqrt(tolerance) * (1 + np.max(np.abs(s)))
                if mu > MAX_DAMPING * top or predicted <= tolerance * chi2 or tiny:
                    # steps too short to change the orbits' discretization (their meshes follow the lock's
                    # contacts) lower chi2 no further: a minimum; steps that lose an orbit: stalled
                    return points, s, r, J, "stalled" if new is None else "converged", iteration
            chi2_new = float(r_new @ r_new)
            rho = (chi2 - chi2_new) / max(predicted, 1e-300)
            mu *= max(1 / 3, 1 - (2 * rho - 1) ** 3)
            points, r, J = self.evaluate(new, base, trial, True, follow=False)
            s = trial
            if self.progress is not None and free.all():
                self.progress("fit", iteration, max_iterations)
            small_step = np.max(np.abs(step)) <= math.sqrt(tolerance) * (1 + np.max(np.abs(s)))
            if (chi2 - chi2_new) <= tolerance * chi2 and small_step:
                return points, s, r, J, "converged", iteration
        return points, s, r, J, "max_iterations", max_iterations

    def solve(self, base: np.ndarray, max_iterations: int = 50, tolerance: float = 1e-6,
              profiles: int = 0, progress=None) -> FitResult:
        """The fit from the parameters' initial values (`base`: the model parameter vector at them);
        with `profiles` > 0, a profile of that many points each side of every estimate."""
        t0 = time.perf_counter()
        self.progress = progress
        k = len(self.parameters)
        s0 = np.zeros(k)
        points, message = self.start(base, s0)
        nan = np.full_like(self.measured, np.nan)
        if points is None:
            return self._failed("orbit_failed", message, nan, math.nan, t0)
        points, r0, _ = self.evaluate(points, base, s0, False, follow=False)
        initial_fitted = self._fitted(points)
        points, s, r, J, status, iterations = self.minimize(points, base, s0, np.ones(k, dtype=bool),
                                                            max_iterations, tolerance)
        chi2, dof = float(r @ r), int(self.entries.sum()) - k
        estimate = self.theta0 + self.scale * s
        covariance, condition, identifiable, combination = self._covariance(J, chi2, dof)
        se = np.sqrt(np.diag(covariance))
        q = student_t_quantile(0.975, dof) if self.scaled else NORMAL_975
        ci = np.column_stack([estimate - q * se, estimate + q * se])
        at_bound = tuple("lower" if s[i] <= self.lower[i] + 1e-9 else "upper" if s[i] >= self.upper[i] - 1e-9 else None
                         for i in range(k))
        orbits = tuple(self._verified(pt) for pt in points)
        fitted = self._fitted(points)
        prof = []
        for i in range(k if profiles else 0):
            if progress is not None:
                progress("profiles", i, k)
            prof.append(self._profile(points, base, s, i, se[i] / self.scale[i], chi2, profiles, max_iterations,
                                      tolerance))
        with np.errstate(invalid="ignore", divide="ignore"):
            correlation = covariance / np.outer(se, se)
        unverified = [f"{self.points[j][0]:g} Hz" for j, o in enumerate(orbits) if not o.success]
        if status == "stalled":
            message = ("the fit stalled: no step lowered chi2 without losing an orbit it follows (near a fold of "
                       "its branch); start nearer the data (the parameters' initial values) or narrow their bounds")
        elif not identifiable:
            status, message = "not_identifiable", combination
        elif unverified:
            status, message = "not_verified", ("orbits at the estimate failed their CVODES verification at "
                                               + ", ".join(unverified) + ": refine the mesh (discretization.intervals)")
        elif status == "max_iterations":
            message = f"no convergence within {max_iterations} iterations: raise study.max_iterations"
        else:
            message = (f"fit converged in {iterations} iterations: chi2 {chi2:.4g} on {dof} degrees of freedom"
                       + (f"; {sum(b is not None for b in at_bound)} parameter(s) at a bound"
                          if any(at_bound) else ""))
        success = status == "converged"
        return FitResult(success, status, message, self.parameters, estimate, se, ci, at_bound, covariance, correlation,
                         condition, self.scaled, chi2, dof, identifiable, combination if not identifiable else "",
                         self.measured, self.sd, fitted, initial_fitted, float(r0 @ r0), orbits, self.points,
                         self.row_point, iterations, tuple(prof), self._stats(t0))

    def _failed(self, status, message, nan, chi2, t0) -> FitResult:
        k = len(self.parameters)
        return FitResult(False, status, message, self.parameters, self.theta0.copy(), np.full(k, np.nan),
                         np.full((k, 2), np.nan), (None,) * k, np.full((k, k), np.nan), np.full((k, k), np.nan),
                         math.nan, self.scaled, chi2, int(self.entries.sum()) - k, False, "", self.measured, self.sd,
                         nan, nan, chi2, (), self.points, self.row_point, 0, (), self._stats(t0))

    def _stats(self, t0: float) -> dict:
        return {"orbit_solves": self.orbit_solves + self.shots.solves, "newton_iterations": self.newton_iterations,
                "marches": self.marches, "solve_time_s": time.perf_counter() - t0}

    def _fitted(self, points: list[_Point]) -> np.ndarray:
        values = np.stack([m for m, _ in self._measured(points, False)])[self.row_point]
        return np.where(self.entries, values, np.nan)

    def _verified(self, point: _Point) -> OrbitResult:
        """The orbit of a point verified like any orbit (CVODES; a finer mesh where it misses)."""
        if isinstance(point, ShotPoint):
            return self.shots.verified(point)
        result = self.solver.result_of(Orbit(point.Z, point.h, point.p), {"method": "newton", "start": "fit"})
        return self.solver.refined(result)[0] if self.solver.needs_finer_mesh(result) else result

    def _covariance(self, J: np.ndarray, chi2: float, dof: int):
        """(covariance in file units, condition number of J^T J, identifiable, the undetermined combination)."""
        covariance, condition, null = gauss_newton_covariance(J, chi2, dof, self.scaled)
        if null is None:
            return covariance * np.outer(self.scale, self.scale), condition, True, ""
        names = [par.key_path for par in self.parameters]
        if np.count_nonzero(null) == 1:
            return covariance, condition, False, (f"{names[int(np.argmax(np.abs(null)))]} changes no fitted value: "
                                                  "the data cannot determine it; fix it or measure more")
        change = null * self.scale                                         # file units
        relative = change / np.where(self.theta0 != 0, np.abs(self.theta0), self.scale)
        change = change * 0.01 / np.max(np.abs(relative))                  # the largest: 1 %
        units = [("" if par.scalar.unit == "1" else " " + par.scalar.unit) for par in self.parameters]
        parts = [f"{names[i]} by {change[i]:+.4g}{units[i]}"
                 for i in range(len(names)) if abs(relative[i]) > 0.05 * np.max(np.abs(relative))]
        return covariance, condition, False, (
            "the data determine only a combination of the parameters: changing " + " and ".join(parts)
            + " together leaves every fitted value unchanged (to first order); fix one of them or add data that "
            "separate them")

    def _profile(self, points, base, s_hat, i, se, chi2_hat, count, max_iterations, tolerance) -> Profile:
        """chi2 along parameter i, the others refitted, each point warm from the last (both sides of s_hat)."""
        step = 3 * se / count if np.isfinite(se) and se > 0 else 0.1
        free = np.ones(len(s_hat), dtype=bool)
        free[i] = False
        sides = []
        for sign in (-1, 1):
            pts, s, side = points, s_hat.copy(), []
            for n in range(1, count + 1):
                target = float(np.clip(s_hat[i] + sign * n * step, self.lower[i], self.upper[i]))
                if target == s[i]:
                    break
                trial = s.copy()
                trial[i] = target
                moved, _, _ = self.evaluate(pts, base, trial, False)
                if moved is None:
                    break
                moved, trial, r, _, status, _ = self.minimize(moved, base, trial, free, max_iterations, tolerance)
                pts, s = moved, trial
                side.append((self.theta0[i] + self.scale[i] * s[i], float(r @ r)))
                if side[-1][1] - chi2_hat > PROFILE_STOP * DCHI2_95:
                    break
            sides.append(side)
        estimate = self.theta0[i] + self.scale[i] * s_hat[i]
        profile = sides[0][::-1] + [(estimate, chi2_hat)] + sides[1]
        values, chi2 = (np.array(v) for v in zip(*profile))
        return Profile(self.parameters[i].key_path, values, chi2,
                       (profile_crossing(sides[0], estimate, chi2_hat), profile_crossing(sides[1], estimate, chi2_hat)))


def _by_kind(points: list, collocated, shot) -> list:
    """One value a point: collocated(j) for a collocated point j, shot(indices) for all the shot ones."""
    indices = [j for j, pt in enumerate(points) if isinstance(pt, ShotPoint)]
    out = [None if j in indices else collocated(j) for j in range(len(points))]
    for j, value in zip(indices, shot(indices) if indices else []):
        out[j] = value
    return out


def _state(point) -> np.ndarray:
    """The scaled state at tau = 0 of a fit's orbit, collocated or shot."""
    return point.z if isinstance(point, ShotPoint) else point.Z[:, 0]


__all__ = ["FitSolver", "FitParameter", "FitResult", "Profile"]
