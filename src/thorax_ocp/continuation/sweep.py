"""The sweep solver: the branch of periodic orbits over a parameter range (frequency response).

The orbit at the start of the range is computed and verified by `orbit.solver`; the
branch is then traced by pseudo-arclength continuation (`continuation.tracer`) from
its mesh (for the full model on event meshes made from it), through folds in
either direction. Every branch point gets
the metrics of docs/model.md §6 and, by default, the CVODES verification of
`orbit.solver` (periodicity residual, Floquet multipliers, `stable`). On top of the
special points located by the continuation (folds, period doubling,
Neimark-Sacker, branch points) the study reports the peaks of the stroke
amplitude and of the mean lift (Θ_f*, ω_e* of the paper's Fig. 12) and the
jumps that bound hysteresis bands: where a stable part of the branch ends
at a fold, a sweep in that direction jumps to the other stable part.
"""
from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field
from typing import Callable, Iterator

import numpy as np

from thorax_ocp.continuation.bench_sweeps import (
    MATCH_AMPLITUDE,
    MATCH_STATE,
    MIN_JUMP,
    PROBE,
    Jump,
    Piece,
    Walk,
    Walker,
    amplitude,
    distance_between,
    hysteresis_bands,
    state,
)
from thorax_ocp.continuation.branch import Branch, BranchPoint, ContinuationSettings, SweepResult
from thorax_ocp.continuation.tracer import ContinuationTracer
from thorax_ocp.model.thorax import ModelStructure
from thorax_ocp.orbit.collocation import Mesh
from thorax_ocp.orbit.newton import PeriodicNewton
from thorax_ocp.orbit.results import Orbit, OrbitResult, VerificationOptions
from thorax_ocp.orbit.solver import OrbitSolver
from thorax_ocp.orbit.startup import march_from_rest, reached_orbit

#: metrics whose branch maximum is reported (name in OrbitResult.metrics)
PEAK_METRICS = ("stroke_amplitude", "mean_lift")
FOLD_CONFIRMATION = 0.5     # a special point is confirmed if a CVODES multiplier is this close to its value
                            # (measured, case A on 1200 intervals: genuine folds 0.003-0.23, artifacts >= 0.8)

FOLD_CHECK_TOLERANCE = 1e-7   # CVODES tolerance of that check (case A, 8-12 Hz: multipliers within 2e-3 of
                              # those at 1e-10, in a quarter of the time)
STEP_OVER_CYCLES = (5, 25)  # CVODES cycles at most of the seeds beyond a fold that is stepped over: Newton
STEP_OVER_TOLERANCE = 1e-5   # tries the first, then the march goes on (it only has to reach Newton's basin;
                             # near a fold a multiplier close to +1 makes it slow), at this tolerance (cases A
                             # and B: 5 cycles land where 10 did, the same branches; 0.16 -> 0.10 s a step-over)
RETRACE_TOLERANCE = 1e-5     # relative: two folds this close in the parameter (and within 0.01 deg of stroke
                             # amplitude, turned the same way) are one fold met twice
RETRACE_STOP = (1e-4, np.radians(0.5))   # a piece stops at a fold this close (relative parameter, stroke
                             # amplitude) to one it met, turned the same way: it jumped strands and retraces
LANDING_CYCLES = 200         # CVODES cycles at most of a landing march (bench_sweeps.Walker): near a fold the
                             # bottleneck of the vanished orbit slows it (case B, K_f2 = 0.01: 50 cycles);
LANDING_TOLERANCE = 1e-7     # its CVODES tolerance; it has settled once a cycle moves the state by less than
LANDING_CHANGE = 1e-5        # this (Newton on the collocation equations or shooting then finds the orbit)
DENSE_POINTS = 30            # a piece stops (`dense`) where this many points span less than
DENSE_FRACTION = 0.005       # this fraction of the range: contacts change faster than continuation follows;
DENSE_FOLDS = 4              # ... or where this many folds lie within ORBIT_MAX_SPACING of the range (the
                             # lock's micro-folds: a bench sweep's steps go over them)
UNSTABLE_POINTS = 20         # a piece stops where this many points in a row are unstable: the walks go
                             # on only along stable orbits, and march from where these end
ORBIT_SPACING = 0.01         # the walk goes on orbit by orbit, first at this fraction of the range,
ORBIT_MAX_SPACING = 0.03     # doubling up to this one where the stroke amplitude is within
ORBIT_SMOOTH = np.radians(1.0)   # this of the secant's prediction (a linear read between orbits is then
                             # within about a quarter of it),
ORBIT_STEEP = np.radians(3.0)    # nor by more than this from one orbit to the next, above ORBIT_SPACING,
ORBIT_WINDOW = 0.05          # over this fraction of the range, before continuation takes over again
NEAR_BOUNDARY = 0.8          # a walk against the direction an orbit-by-orbit piece was traced in checks a step
MULTIPLIER_CHANGE = 0.2      # where an orbit has a Floquet multiplier of this modulus or more, or the two
                             # orbits' leading ones differ by this (paper 2003: the step from 0.964 to 0.729
                             # crossed from one coexisting orbit to another, 1 deg apart)
Progress = Callable[[str, float, float], None]      # (phase, done, total)


@dataclass(frozen=True)
class SweepPoint:
    parameter: float                 # continuation parameter, file units
    result: OrbitResult              # metrics and verification of the orbit
    collocation_multipliers: np.ndarray = field(repr=False)
    arclength: float = 0.0
    newton_iterations: int = 0
    piece: int = 0                   # the piece of the branch it belongs to (`bench_sweeps.Piece`)

    @property
    def stable(self) -> bool:
        return self.result.stable


@dataclass(frozen=True)
class SpecialSweepPoint:
    kind: str                        # fold | period_doubling | neimark_sacker | branch_point
    point: SweepPoint
    index: int                       # between points index - 1 and index (of all pieces' points in order)
    located: bool
    confirmed: bool | None = None    # by the CVODES multipliers (None: not verified)
    stepped_over: bool = False       # a fold CVODES does not confirm: the branch jumps past it


class SweepSolver:
    """Orbit solver plus continuation for one model structure, mesh and parameter."""

    def __init__(self, structure: ModelStructure, mesh: Mesh, parameter: str, factor: float,
                 verification: VerificationOptions = VerificationOptions(), jit: bool | None = None,
                 max_intervals: int | None = None):
        start = time.perf_counter()
        self.orbit_solver = OrbitSolver(structure, mesh, verification, max_intervals=max_intervals)
        self.newton = PeriodicNewton(self.orbit_solver.model, mesh, parameter, factor, jit=jit)
        self.tracer = ContinuationTracer(self.newton)
        self._fold_integrator = self.orbit_solver.integrator.with_tolerance(FOLD_CHECK_TOLERANCE)
        self._seed_integrator = self.orbit_solver.integrator.with_tolerance(STEP_OVER_TOLERANCE)
        self._landing_integrator = self.orbit_solver.integrator.with_tolerance(LANDING_TOLERANCE)
        self.build_time = time.perf_counter() - start

    def solve(self, p: np.ndarray, settings: ContinuationSettings, verify: str = "all",
              progress: Progress | None = None, min_jump: float = MIN_JUMP) -> SweepResult:
        """The frequency response from settings.start to settings.stop; p gives all other parameters.

        The branch is traced from the start (the first piece), then walked as bench sweeps
        in both directions (`bench_sweeps`), which trace further pieces where they need them; a change
        of stroke amplitude of min_jump (rad) or more at the end of a stable stretch is a jump."""
        t0 = time.perf_counter()
        p0 = self.newton.parameters(p, settings.start)
        start = self._start(p, p0, settings)
        if start.success:           # the bench sweep starts where start-up from rest goes
            reached, _, _ = reached_orbit(self.orbit_solver, p0, start)
            start = reached if reached.orbit.Z.shape == start.orbit.Z.shape else start
        t_start = time.perf_counter()
        if not start.success:
            return SweepResult(False, "start_failed", f"no verified orbit at the start of the range "
                               f"({settings.start:g}): {start.message}", start=start,
                               stats={"total_time_s": t_start - t0})
        self._settings, self._verify, self._traced, self._min_jump = settings, verify, 0, min_jump
        span = abs(settings.stop - settings.start)

        def advanced(point: BranchPoint) -> None:
            if progress:
                progress("continuation", min(abs(point.parameter - settings.start), span), span)

        self._advanced = advanced
        branch = self.tracer.trace(start.orbit.Z, p0, start.orbit.widths, settings, advanced,
                                   self._genuine_fold, self._marched_seeds, self._until(settings, []))
        t_branch = time.perf_counter()
        pieces = [self._piece(branch, 0, progress) if branch.points else Piece(
            (SweepPoint(settings.start, start, np.asarray(start.floquet_multipliers)),), status=branch.status,
            message=branch.message)]
        t_verify = time.perf_counter()
        lo, hi = sorted((settings.start, settings.stop))
        walker = Walker(pieces, lo, hi, lambda pt, sign: self._extend(pt, sign, pieces), self._land, min_jump,
                        self._checked, self._reverses, lambda pt, target: self._leads_to([pt], target))
        sign = 1 if settings.stop >= settings.start else -1
        first = pieces[0].points[0]
        walks = [walker.walk(sign, 0, 0) if first.stable and first.result.success else walker.begin(sign, first)]
        origin = self._origin(walks[0], pieces)
        walks.append(walker.walk(-sign, *origin) if origin else walker.begin(-sign, self._at_rest(p, settings.stop)))
        t_walk = time.perf_counter()
        stats = {**branch.stats, "points": sum(len(pc.points) for pc in pieces), "pieces": len(pieces),
                 "continuation_time_s": t_branch - t_start, "start_time_s": t_start - t0,
                 "start": start.solver.get("start"), "verification_time_s": t_verify - t_branch,
                 "walk_time_s": t_walk - t_verify, "total_time_s": t_walk - t0}
        return self._summary(branch, pieces, walks, start, stats)

    def _piece(self, branch: Branch, k: int, progress: Progress | None = None) -> Piece:
        """A traced branch as piece k: its points verified as `verify` asks (the ends and either
        side of each special point for `special`), its special points verified."""
        special_index = {i for sp in branch.special_points for i in (sp.index - 1, sp.index)}
        n = len(branch.points)
        total = n + len(branch.special_points)
        points = []
        for i, bp in enumerate(branch.points):
            check = self._verify == "all" or (self._verify == "special" and (i in (0, n - 1) or i in special_index))
            points.append(self._point(bp, check, k))
            if progress:
                progress("verification", i + 1, total)
        special = []
        for i, sp in enumerate(branch.special_points):
            pt = self._point(sp.point, self._verify != "none", k)
            special.append(SpecialSweepPoint(sp.kind, pt, sp.index, sp.located, confirmed(sp.kind, pt.result),
                                             sp.stepped_over))
            if progress:
                progress("verification", n + i + 1, total)
        breaks = frozenset(sp.index for sp in special if sp.stepped_over)
        folds = {sp.index: sp.point.parameter for sp in special if sp.kind == "fold" and not sp.stepped_over
                 and sp.confirmed is not False}
        changes = {sp.index: sp.point.parameter for sp in special if sp.kind != "fold" and sp.confirmed is not False}
        return Piece(tuple(points), breaks, "continuation", branch.status, branch.message, folds, tuple(special),
                     changes)

    def _until(self, settings: ContinuationSettings, pieces: list):
        """When a piece stops (`ContinuationTracer.trace`'s `until`): where it meets one of `pieces`
        (after its first points), where it retraces a fold it met, where DENSE_POINTS points span
        less than DENSE_FRACTION of the range or DENSE_FOLDS folds less than ORBIT_MAX_SPACING of it
        (the walk goes on orbit by orbit), where UNSTABLE_POINTS points in a row are unstable
        (by their collocation multipliers), or at the sweep's budget of points."""
        span = abs(settings.stop - settings.start)
        folds: list[tuple[float, float, float]] = []

        def until(points) -> str | None:
            new, n = points[-1], len(points)
            if self._traced + n >= settings.max_points:
                return f"the sweep's budget of max_points = {settings.max_points} points is spent"
            if n >= 2 and new.tangent[1] * points[-2].tangent[1] < 0:
                turn = float(np.sign(points[-2].tangent[1]))      # the turning point: the pair's extreme
                tip = max(points[-2:], key=lambda pt: turn * pt.parameter)
                fold = (tip.parameter, _amplitude(tip.Z), turn)
                tol = RETRACE_STOP[0] * max(abs(fold[0]), 1.0)
                if any(abs(fold[0] - f[0]) <= tol and abs(fold[1] - f[1]) <= RETRACE_STOP[1] and fold[2] == f[2]
                       for f in folds):
                    return f"the branch retraced the fold at {fold[0]:.6g}"
                folds.append(fold)
                near = [f[0] for f in folds[-DENSE_FOLDS:]]
                if len(near) == DENSE_FOLDS and max(near) - min(near) < ORBIT_MAX_SPACING * span:
                    return (f"dense: {DENSE_FOLDS} folds within {max(near) - min(near):.3g} at {fold[0]:.6g} "
                            "(contacts change faster than continuation follows)")
            if n > DENSE_POINTS:
                window = [pt.parameter for pt in points[-DENSE_POINTS:]]
                if max(window) - min(window) < DENSE_FRACTION * span:
                    return (f"dense: {DENSE_POINTS} points within {max(window) - min(window):.3g} at "
                            f"{new.parameter:.6g} (contacts change faster than continuation follows)")
            if n >= 4 and pieces and _meets(new, pieces):
                return f"met a traced piece at {new.parameter:.6g}"
            if n > UNSTABLE_POINTS and all(np.max(np.abs(pt.multipliers)) >= 1 for pt in points[-UNSTABLE_POINTS:]):
                return f"unstable for {UNSTABLE_POINTS} points at {new.parameter:.6g}"
            return None
        return until

    def _extend(self, point: SweepPoint, sign: int, pieces: list) -> Piece | None:
        """A new piece from `point` toward the end of the range in direction `sign`: traced by
        continuation, or orbit by orbit where continuation cannot follow (the piece it came from
        stopped `dense`, or the corrector failed on it, or it fails from this point, or the pieces
        traced so far hold DENSE_FOLDS folds, stepped over or not, within ORBIT_MAX_SPACING of the range
        around it)."""
        settings = self._settings
        end = max(settings.start, settings.stop) if sign > 0 else min(settings.start, settings.stop)
        k = len(pieces)
        self._traced += sum(len(pc.points) for pc in pieces[-1:])
        source = pieces[point.piece] if 0 <= point.piece < k else None
        window = ORBIT_MAX_SPACING * abs(settings.stop - settings.start) / 2
        folds = sum(sp.kind == "fold" and abs(sp.point.parameter - point.parameter) < window
                    for pc in pieces for sp in pc.special)      # stepped over or not
        if folds >= DENSE_FOLDS or source is not None and source.method == "continuation" and (
                source.status in ("start_failed", "step_too_small") or source.message.startswith("dense")):
            return self._orbit_by_orbit(point, sign, end, k)
        leg = dataclasses.replace(settings, start=point.parameter, stop=end)
        orbit = point.result.orbit
        branch = self.tracer.trace(orbit.Z, orbit.p, orbit.widths, leg, self._advanced, self._genuine_fold,
                                   self._marched_seeds, self._until(leg, pieces))
        if len(branch.points) < 2:
            return self._orbit_by_orbit(point, sign, end, k)
        return self._piece(branch, k)

    def _orbit_by_orbit(self, point: SweepPoint, sign: int, end: float, k: int) -> Piece:
        """Orbits solved one by one, each from the last (Newton on the collocation equations, else
        shooting from x(0) extrapolated along the piece), where the lock's contacts change faster
        than continuation can follow. The spacing starts at ORBIT_SPACING of the range; it doubles
        after each orbit whose stroke amplitude is within ORBIT_SMOOTH of the secant through the
        two before, up to ORBIT_MAX_SPACING of the range (and max_step), stays where it is within
        twice that, and goes back to ORBIT_SPACING beyond; a step above ORBIT_SPACING over which the
        stroke amplitude changes by ORBIT_STEEP or more is halved. Continuation takes over again after
        ORBIT_WINDOW of the range, at an orbit Newton found (it cannot start from one only shooting finds). The piece
        ends at the first orbit that is not found or not stable, and breaks (the walk marches across)
        where the stroke amplitude changes by min_jump or more from one orbit to the next; the step
        is halved down to PROBE of the range first, to place that end closer."""
        settings = self._settings
        span = abs(settings.stop - settings.start)
        spacing, widest = ORBIT_SPACING * span, min(ORBIT_MAX_SPACING * span, settings.max_step)
        step = spacing
        stop_at = point.parameter + sign * ORBIT_WINDOW * span
        points, last, breaks = [dataclasses.replace(point, piece=k)], point, set()
        while sign * (end - last.parameter) > 1e-12 * max(1.0, abs(end)):
            lam = min(last.parameter + step, end) if sign > 0 else max(last.parameter - step, end)
            result = self._next_orbit(points, lam)
            new = SweepPoint(lam, result, np.asarray(result.floquet_multipliers),
                             point.arclength + abs(lam - point.parameter), piece=k)
            change = abs(amplitude(new) - amplitude(last)) if result.success else np.inf
            jumped = result.success and change >= self._min_jump
            ended = jumped or not (result.success and result.stable)
            if ended and step > PROBE * span:       # closer to where the orbit ends: halve the step
                step /= 2
                continue
            if change >= ORBIT_STEEP and step > spacing:     # a steep response: no wide step
                step = max(step / 2, spacing)
                continue
            points.append(new)
            if jumped:
                breaks.add(len(points) - 1)         # another orbit: the walk marches across
            newton = result.solver.get("method") != "shooting"
            if ended or (newton and sign * (lam - stop_at) >= 0):
                break
            bend = change if len(points) < 3 else abs(
                amplitude(new) - _extrapolated_amplitude(points[:-1], lam))
            step = min(2 * step, widest) if bend < ORBIT_SMOOTH else step if bend < 2 * ORBIT_SMOOTH else spacing
            last = new
        return Piece(tuple(points), frozenset(breaks), "orbit_by_orbit", "complete",
                     f"{len(points) - 1} orbits solved one by one, {spacing:.3g}-{widest:.3g} apart")

    def _next_orbit(self, points: list, lam: float) -> OrbitResult:
        """The orbit at lam continued from the last of `points`: Newton on the collocation equations
        from it, else (not found, or not stable) shooting from x(0) extrapolated along `points`, else
        from where a march from the last orbit settles (as a bench sweep's next step)."""
        last = points[-1]
        p = self.newton.parameters(last.result.orbit.p, lam)
        result = self.orbit_solver.solve_on_mesh(p, warm=last.result.orbit, fallbacks=False, ipopt=False,
                                                 reseed=last.result.solver.get("method") != "shooting")
        if not (result.success and result.stable):
            shot = self.orbit_solver.shooting(p, _extrapolated(points, lam), settle=False)
            shot = shot if shot.success else self.orbit_solver.shooting(p, last.result.orbit.Z[:, 0])
            result = shot if shot.success or not result.success else result
        return result

    def _reverses(self, points: tuple, a: int, b: int) -> bool:
        """Whether orbit a of an orbit-by-orbit piece, continued back to the parameter of orbit
        b = a - 1 (against the direction it was traced in), is orbit b (`_leads_to`).
        Where the orbit the tracer came from ends at a fold or loses stability between the two,
        its Newton's method lands on another orbit, which need not lead back. Checked only where
        either orbit is near a stability boundary (a Floquet multiplier of modulus NEAR_BOUNDARY or
        more) or their leading multipliers differ by MULTIPLIER_CHANGE or more."""
        lead = [float(np.max(np.abs(pt.result.floquet_multipliers), initial=0.0)) for pt in points[b:a + 1]]
        if max(lead) < NEAR_BOUNDARY and abs(lead[1] - lead[0]) < MULTIPLIER_CHANGE:
            return True
        return self._leads_to(list(points[a:a + 2][::-1]), points[b])

    def _leads_to(self, points: list, target: SweepPoint) -> bool:
        """Whether the orbit continued from the last of `points` to target's parameter (`_next_orbit`)
        is target's orbit: x(0) within MATCH_STATE, stroke amplitude within MATCH_AMPLITUDE / 4."""
        at = self._next_orbit(points, target.parameter)
        return at.success and float(np.linalg.norm(at.orbit.Z[:, 0] - state(target))) < MATCH_STATE \
            and abs(at.metrics["stroke_amplitude"] - amplitude(target)) < MATCH_AMPLITUDE / 4

    def _land(self, point: SweepPoint, lam: float):
        """Where CVODES marched from `point`'s orbit at parameter lam settles: (the verified orbit
        there as a SweepPoint, or None; the cycles marched; whether it settled on a period-1 state)."""
        p = self.newton.parameters(point.result.orbit.p, lam)
        march = march_from_rest(self._landing_integrator, p, z0=point.result.orbit.Z[:, 0],
                                max_cycles=LANDING_CYCLES, settle=LANDING_CHANGE)
        if not march.periodic:
            return None, march.cycles, False
        result = self.orbit_solver.solve_on_mesh(p, state=march.state, fallbacks=False, ipopt=False)
        if not result.success:
            result = self.orbit_solver.shooting(p, march.state)
        if not result.success:
            return None, march.cycles, True
        info = {**result.solver, "start": f"landing: {march.cycles} CVODES cycles from the orbit at "
                                          f"{point.parameter:.6g}, then {result.solver.get('start')}"}
        result = dataclasses.replace(result, solver=info)
        return SweepPoint(lam, result, np.asarray(result.floquet_multipliers), piece=-1), march.cycles, True

    def _checked(self, point: SweepPoint) -> SweepPoint:
        """A branch point verified by CVODES (its stability from the Floquet multipliers)."""
        result = self.orbit_solver.result_of(point.result.orbit, {**point.result.solver, "start": "continuation"})
        return dataclasses.replace(point, result=result)

    def _origin(self, walk: Walk, pieces: list) -> tuple[int, int] | None:
        """Where the walk back starts: the first walk's last orbit, if it reached the end of the range
        on a stable one (a bench sweep up, then down)."""
        stop = self._settings.stop
        if walk.stretches and not walk.gaps:
            last = walk.stretches[-1]
            pt = pieces[last.piece].points[last.last]
            if abs(pt.parameter - stop) <= 1e-9 * max(1.0, abs(stop)) and pt.stable:
                return last.piece, last.last
        return None

    def _at_rest(self, p, lam: float) -> SweepPoint:
        """A stand-in orbit at rest at parameter lam: where a walk marches from to begin."""
        q = self.newton.parameters(p, lam)
        Z = np.zeros((self.orbit_solver.model.nx, self.orbit_solver.mesh.nodes))
        orbit = Orbit(Z, self.orbit_solver.mesh.uniform(), q)
        rest = OrbitResult(False, "not_converged", "at rest", lam, np.zeros(4), {"stroke_amplitude": 0.0},
                           np.zeros(0), False, np.nan, np.nan, orbit)
        return SweepPoint(lam, rest, np.zeros(0), piece=-1)

    def _start(self, p, p0, settings: ContinuationSettings) -> OrbitResult:
        """The verified orbit at the start of the range: solved there from the problem alone,
        or else solved at p's own parameter value (if inside the range) and continued to the start
        (stepping over folds)."""
        start = self.orbit_solver.solve(p0)
        own = self.newton.value(p)
        if start.success or not min(settings.start, settings.stop) < own < max(settings.start, settings.stop):
            return start
        at_own = self.orbit_solver.solve(p)
        if not at_own.success:
            return start
        # the leg only has to reach the start: it jumps past every fold, as a slow sweep would
        leg = self.tracer.trace(at_own.orbit.Z, p, at_own.orbit.widths,
                                dataclasses.replace(settings, start=own, stop=settings.start),
                                fold_check=lambda fold: False, jump_seed=self._marched_seeds)
        if not leg.success:
            return start
        last = leg.points[-1]
        return self.orbit_solver.result_of(Orbit(last.Z, last.widths, last.p), {
            "start": f"continued from the orbit at {own:g} ({at_own.solver['start']})"})

    def _genuine_fold(self, fold: BranchPoint) -> bool:
        """A located fold of the collocated branch is genuine if CVODES confirms it (a Floquet
        multiplier within FOLD_CONFIRMATION of +1); otherwise the continuation steps over it."""
        try:
            mu = np.linalg.eigvals(self._fold_integrator.monodromy(fold.Z[:, 0], fold.p))
        except RuntimeError:
            return True
        return bool(np.min(np.abs(mu - 1)) < FOLD_CONFIRMATION)

    def _marched_seeds(self, bp: BranchPoint, lam: float) -> Iterator[np.ndarray]:
        """Node states, on bp's mesh, of CVODES cycles marched from bp's x(0) at parameter lam: after
        STEP_OVER_CYCLES[0] cycles, then after the next STEP_OVER_CYCLES[1], ..."""
        p, z = self.newton.parameters(bp.p, lam), bp.Z[:, 0]
        for cycles in STEP_OVER_CYCLES:
            seed = self.orbit_solver.simulated_seed(p, z, cycles, self._seed_integrator)
            if seed is None:
                return
            yield self.orbit_solver.on_mesh(seed, bp.widths)
            z = seed[1][:, 0]

    def _point(self, bp: BranchPoint, verify: bool, piece: int = 0) -> SweepPoint:
        """A branch point with its metrics; verified by CVODES if `verify`. A collocated orbit that
        misses x(0) is re-solved on a mesh adapted to it (unpinned contacts, e.g. short ones, still
        move across the branch's nodes): by the condensed Newton, on finer meshes up to the cap, then
        by shooting from its x(0) (the paper's lock form); the re-solved orbit is kept if it verifies."""
        orbit = Orbit(bp.Z, bp.widths, bp.p)
        result = self.orbit_solver.result_of(orbit, {"start": "continuation"},
                                             multipliers=None if verify else bp.multipliers)
        if result.status == "not_periodic":
            adapted = self.orbit_solver.solve(bp.p, warm=orbit, widths=self.orbit_solver.widths_for(orbit),
                                              ipopt=False)
            if adapted.success:
                result = dataclasses.replace(adapted, solver={**adapted.solver, "start": (
                    f"continuation, re-solved on a mesh adapted to the point ({adapted.solver['start']}; on "
                    f"the branch's mesh the cycle missed x(0) by {result.periodicity_residual:.2e})")})
        return SweepPoint(bp.parameter, result, bp.multipliers, bp.arclength, bp.iterations, piece)

    def _summary(self, branch: Branch, pieces: list, walks: list, start, stats) -> SweepResult:
        points, special, offset = [], [], 0
        for piece in pieces:
            points += piece.points
            special += [dataclasses.replace(sp, index=sp.index + offset) for sp in piece.special]
            offset += len(piece.points)
        counts: dict[str, int] = {}
        for pt in points:
            counts[pt.result.status] = counts.get(pt.result.status, 0) + 1
        jumps = [j for w in walks for j in w.jumps]
        gaps = [g for w in walks for g in w.gaps]
        micro = [m for w in walks for m in w.micro_folds]
        unstable = [u for w in walks for u in w.unstable]
        bands = hysteresis_bands(walks, pieces, self._min_jump)
        folds = sum(sp.kind == "fold" for sp in special)
        message = (f"{len(points)} points on {len(pieces)} pieces ("
                   + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())) + f"), {folds} folds, "
                   f"{len(jumps)} jumps, {len(bands)} hysteresis bands, {len(micro)} micro-folds")
        if unstable:
            message += f", {len(unstable)} stretches without a stable period-1 orbit"
        if gaps:
            message += "; not covered: " + "; ".join(f"{g.lower:.6g}-{g.upper:.6g} sweeping {g.sweep} ({g.reason})"
                                                     for g in gaps)
        failed = sum(v for k, v in counts.items() if k not in ("verified", "unverified"))
        if failed:
            message += "; some orbits failed verification (see each point's status)"
        success = not gaps
        stats = {**stats, "retraced_folds": retraced_folds(points, special), "first_piece": branch.message}
        return SweepResult(success, "complete" if success else "gaps", message, tuple(points), tuple(special),
                           peaks(points), tuple(jumps), start, stats, tuple(pieces), tuple(walks), tuple(micro),
                           tuple(gaps), tuple(unstable), tuple(tuple(b) for b in bands))


def _amplitude(Z: np.ndarray) -> float:
    """The stroke amplitude of node states (theta_f's half range)."""
    return float(np.ptp(Z[0]) / 2)


def _extrapolated_amplitude(points: list, lam: float) -> float:
    """The stroke amplitude at lam by the secant through the last two orbits."""
    a, b = points[-2], points[-1]
    return amplitude(b) + (amplitude(b) - amplitude(a)) * (lam - b.parameter) / (
        b.parameter - a.parameter)


def _extrapolated(points: list, lam: float) -> np.ndarray:
    """x(0) at lam by the secant through the last two orbits (the last one's where there is one)."""
    z = points[-1].result.orbit.Z[:, 0]
    if len(points) < 2 or not points[-2].result.success or points[-2].parameter == points[-1].parameter:
        return z
    a, b = points[-2], points[-1]
    return z + (z - a.result.orbit.Z[:, 0]) * (lam - b.parameter) / (b.parameter - a.parameter)


def _meets(new: BranchPoint, pieces: list) -> bool:
    """Whether a new branch point lies on one of the traced pieces (between two connected points
    of one, within walks.MATCH_STATE in x(0) and MATCH_AMPLITUDE / 4 in stroke amplitude)."""
    z, amp = new.Z[:, 0], _amplitude(new.Z)
    for piece in pieces:
        pts = piece.points
        for a in range(len(pts) - 1):
            la, lb = pts[a].parameter, pts[a + 1].parameter
            if (a + 1) in piece.breaks or la == lb or not min(la, lb) <= new.parameter <= max(la, lb):
                continue
            if distance_between(z, amp, pts[a], pts[a + 1], new.parameter, MATCH_AMPLITUDE / 4, bow=0.0) is not None:
                return True
    return False


def retraced_folds(points: list[SweepPoint], special: tuple) -> list[float]:
    """Parameters of folds that the branch met more than once: the same turning point (within
    RETRACE_TOLERANCE in the parameter and in the stroke amplitude), turned in the same direction."""
    folds = []
    for sp in special:
        if sp.kind == "fold" and 0 < sp.index:
            turn = np.sign(sp.point.parameter - points[sp.index - 1].parameter)
            folds.append((sp.point.parameter, sp.point.result.metrics["stroke_amplitude"], turn))
    again = []
    for i, (lam, amp, turn) in enumerate(folds):
        tol = RETRACE_TOLERANCE * max(abs(lam), 1.0)
        if any(abs(lam - l2) <= tol and abs(amp - a2) <= np.radians(0.01) and turn == t2
               for l2, a2, t2 in folds[:i]) and not any(abs(lam - f) <= tol for f in again):
            again.append(float(lam))
    return again


def confirmed(kind: str, result: OrbitResult) -> bool | None:
    """Whether the CVODES Floquet multipliers of a special point show it: a multiplier
    within FOLD_CONFIRMATION of +1 (fold, branch point) or -1 (period doubling), or a
    complex pair within it of the unit circle (Neimark-Sacker). None if not verified."""
    if result.status == "unverified":
        return None
    mu = np.asarray(result.floquet_multipliers)
    if kind in ("fold", "branch_point"):
        return bool(np.min(np.abs(mu - 1)) < FOLD_CONFIRMATION)
    if kind == "period_doubling":
        return bool(np.min(np.abs(mu + 1)) < FOLD_CONFIRMATION)
    pair = mu[np.abs(mu.imag) > 1e-8]
    return bool(pair.size and np.min(np.abs(np.abs(pair) - 1)) < FOLD_CONFIRMATION)


def peaks(points: list[SweepPoint]) -> dict[str, dict]:
    """Largest value of each PEAK_METRICS along the branch, refined by a parabola
    through the largest point and its neighbours (in arclength)."""
    out = {}
    for name in PEAK_METRICS:
        values = np.array([pt.result.metrics[name] if pt.result.success or pt.result.status == "unverified"
                           else np.nan for pt in points])
        if not np.any(np.isfinite(values)):
            continue
        i = int(np.nanargmax(values))
        s = np.array([pt.arclength for pt in points])
        lam = np.array([pt.parameter for pt in points])
        freq = np.array([pt.result.frequency_hz for pt in points])
        value, at_lam, at_f = values[i], lam[i], freq[i]
        window = slice(i - 1, i + 2)
        if 0 < i < len(points) - 1 and len({pt.piece for pt in points[window]}) == 1 \
                and np.all(np.isfinite(values[window])) and np.unique(s[window]).size == 3:
            a = np.polyfit(s[window], values[window], 2)
            if a[0] < 0:
                s_star = -a[1] / (2 * a[0])
                value = float(np.polyval(a, s_star))
                at_lam = float(np.polyval(np.polyfit(s[window], lam[window], 2), s_star))
                at_f = float(np.polyval(np.polyfit(s[window], freq[window], 2), s_star))
        out[name] = {"value": float(value), "parameter": float(at_lam), "frequency_hz": float(at_f),
                     "index": i, "stable": points[i].stable}
    return out


__all__ = ["SweepSolver", "SweepPoint", "SpecialSweepPoint", "Jump", "peaks", "PEAK_METRICS"]
