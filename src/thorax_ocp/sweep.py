"""Study `sweep`: the branch of periodic orbits over a parameter range (frequency response).

The orbit at the start of the range is computed and verified by `orbit`; the
branch is then traced by pseudo-arclength continuation (`continuation`) from
its mesh (for the full model on event meshes made from it), through folds in
either direction. Every branch point gets
the metrics of docs/model.md §6 and, by default, the CVODES verification of
`orbit` (periodicity residual, Floquet multipliers, `stable`). On top of the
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

from .collocation import Mesh
from .continuation import Branch, BranchPoint, ContinuationSettings, ContinuationTracer
from .model import ModelStructure
from .newton import PeriodicNewton
from .orbit import Orbit, OrbitResult, OrbitSolver, VerificationOptions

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
MIN_JUMP = np.radians(1.0)  # smaller changes of stroke amplitude at a fold (micro-folds) are not jumps
Progress = Callable[[str, float, float], None]      # (phase, done, total)


@dataclass(frozen=True)
class SweepPoint:
    parameter: float                 # continuation parameter, file units
    result: OrbitResult              # metrics and verification of the orbit
    collocation_multipliers: np.ndarray = field(repr=False)
    arclength: float = 0.0
    newton_iterations: int = 0

    @property
    def stable(self) -> bool:
        return self.result.stable


@dataclass(frozen=True)
class SpecialSweepPoint:
    kind: str                        # fold | period_doubling | neimark_sacker | branch_point
    point: SweepPoint
    index: int                       # between branch points index - 1 and index
    located: bool
    confirmed: bool | None = None    # by the CVODES multipliers (None: not verified)
    stepped_over: bool = False       # a fold CVODES does not confirm: the branch jumps past it


@dataclass(frozen=True)
class Jump:
    direction: str                   # "up" or "down": to a larger or smaller stroke amplitude
    parameter: float                 # the fold where the stable part of the branch ends
    sweep: str                       # "increasing" or "decreasing": the sweep direction that jumps
    from_amplitude: float            # rad
    to_amplitude: float              # rad


@dataclass(frozen=True)
class SweepResult:
    """Outcome of a sweep; a failure is a result with `success=False`."""

    success: bool
    status: str
    message: str
    points: tuple = ()
    special_points: tuple = ()
    peaks: dict = field(default_factory=dict)
    jumps: tuple = ()
    start: OrbitResult | None = None
    stats: dict = field(default_factory=dict)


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
        self.build_time = time.perf_counter() - start

    def solve(self, p: np.ndarray, settings: ContinuationSettings, verify: str = "all",
              progress: Progress | None = None) -> SweepResult:
        """The branch from settings.start to settings.stop; p gives all other parameters."""
        t0 = time.perf_counter()
        p0 = self.newton.parameters(p, settings.start)
        start = self._start(p, p0, settings)
        t_start = time.perf_counter()
        if not start.success:
            return SweepResult(False, "start_failed", f"no verified orbit at the start of the range "
                               f"({settings.start:g}): {start.message}", start=start,
                               stats={"total_time_s": t_start - t0})
        span = abs(settings.stop - settings.start)

        def advanced(point: BranchPoint) -> None:
            if progress:
                progress("continuation", min(abs(point.parameter - settings.start), span), span)

        branch = self.tracer.trace(start.orbit.Z, p0, start.orbit.widths, settings, advanced,
                                   self._genuine_fold, self._marched_seeds)
        t_branch = time.perf_counter()
        # verify="special": the ends, and the branch points either side of each special point (where the
        # collocation's multipliers pass through the unit circle, they are least reliable)
        special_index = {i for sp in branch.special_points for i in (sp.index - 1, sp.index)}
        n = len(branch.points)
        total = n + len(branch.special_points)      # the special points are verified last
        points = []
        for i, bp in enumerate(branch.points):
            check = verify == "all" or (verify == "special" and (i in (0, n - 1) or i in special_index))
            points.append(self._point(bp, check))
            if progress:
                progress("verification", i + 1, total)
        special = []
        for i, sp in enumerate(branch.special_points):
            pt = self._point(sp.point, verify != "none")
            special.append(SpecialSweepPoint(sp.kind, pt, sp.index, sp.located, confirmed(sp.kind, pt.result),
                                             sp.stepped_over))
            if progress:
                progress("verification", n + i + 1, total)
        special = tuple(special)
        t_verify = time.perf_counter()
        stats = {**branch.stats, "points": n, "continuation_time_s": t_branch - t_start,
                 "start_time_s": t_start - t0, "start": start.solver.get("start"),
                 "verification_time_s": t_verify - t_branch, "total_time_s": t_verify - t0}
        return self._summary(branch, points, special, start, stats)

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

    def _point(self, bp: BranchPoint, verify: bool) -> SweepPoint:
        """A branch point with its metrics; verified by CVODES if `verify`. A collocated orbit that
        misses x(0) is re-solved once on a mesh adapted to it (a warm solve without its last
        fallbacks: unpinned contacts, e.g. short ones, still move across the branch's nodes) and
        kept if that one verifies."""
        orbit = Orbit(bp.Z, bp.widths, bp.p)
        result = self.orbit_solver.result_of(orbit, {"start": "continuation"},
                                             multipliers=None if verify else bp.multipliers)
        if result.status == "not_periodic":
            adapted = self.orbit_solver.solve(bp.p, warm=orbit, widths=self.orbit_solver.widths_for(orbit),
                                              fallbacks=False)
            if adapted.success:
                result = dataclasses.replace(adapted, solver={**adapted.solver, "start": (
                    f"continuation, re-solved on a mesh adapted to the point ({adapted.solver['start']}; on "
                    f"the branch's mesh the cycle missed x(0) by {result.periodicity_residual:.2e})")})
        return SweepPoint(bp.parameter, result, bp.multipliers, bp.arclength, bp.iterations)

    def _summary(self, branch: Branch, points, special, start, stats) -> SweepResult:
        counts: dict[str, int] = {}
        for pt in points:
            counts[pt.result.status] = counts.get(pt.result.status, 0) + 1
        failed = sum(v for k, v in counts.items() if k not in ("verified", "unverified"))
        folds = sum(sp.kind == "fold" for sp in special)
        message = (f"{branch.message}: {len(points)} points ("
                   + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())) + f"), {folds} folds")
        success = branch.success and failed == 0
        status = branch.status if not branch.success else ("complete" if success else "not_verified")
        if branch.success and failed:
            message += ("; some orbits failed verification (see each point's status): refine the mesh "
                        "(discretization.intervals)")
        again = retraced_folds(points, special)
        if again:
            message += ("; the branch retraced itself (the fold at " + ", ".join(f"{f:.6g}" for f in again)
                        + " met more than once: nearly coincident strands); lower study.max_step or refine "
                        "the mesh (discretization.intervals)")
        stats = {**stats, "retraced_folds": again}
        return SweepResult(success, status, message, tuple(points), special, peaks(points),
                           tuple(jumps(points, special)), start, stats)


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
        values = np.array([pt.result.metrics[name] for pt in points])
        i = int(np.argmax(values))
        s = np.array([pt.arclength for pt in points])
        lam = np.array([pt.parameter for pt in points])
        freq = np.array([pt.result.frequency_hz for pt in points])
        value, at_lam, at_f = values[i], lam[i], freq[i]
        if 0 < i < len(points) - 1:
            window = slice(i - 1, i + 2)
            a = np.polyfit(s[window], values[window], 2)
            if a[0] < 0:
                s_star = -a[1] / (2 * a[0])
                value = float(np.polyval(a, s_star))
                at_lam = float(np.polyval(np.polyfit(s[window], lam[window], 2), s_star))
                at_f = float(np.polyval(np.polyfit(s[window], freq[window], 2), s_star))
        out[name] = {"value": float(value), "parameter": float(at_lam), "frequency_hz": float(at_f),
                     "index": i, "stable": points[i].stable}
    return out


def jumps(points: list[SweepPoint], special: tuple) -> list[Jump]:
    """Jumps off the branch at folds where a stable part ends (hysteresis band edges), if the
    stroke amplitude changes by at least MIN_JUMP."""
    lam = np.array([pt.parameter for pt in points])
    amp = np.array([pt.result.metrics["stroke_amplitude"] for pt in points])
    stable = np.array([pt.stable for pt in points])
    out = []
    for sp in special:
        if sp.kind != "fold" or sp.confirmed is False or sp.stepped_over:     # only at genuine folds
            continue
        i = sp.index
        # the stable side of the fold: the neighbour before (i - 1) or after (i)
        side = i - 1 if stable[i - 1] and not stable[i] else (i if stable[i] and not stable[i - 1] else None)
        if side is None:
            continue
        fold_lam = sp.point.parameter
        sweep = 1.0 if fold_lam > lam[side] else -1.0
        from_amp = sp.point.result.metrics["stroke_amplitude"]
        target = _stable_amplitude_at(lam, amp, stable, fold_lam + sweep * 1e-9, from_amp, exclude=(i - 1, i))
        if target is None or abs(target - from_amp) < MIN_JUMP:
            continue
        out.append(Jump("up" if target > from_amp else "down", float(fold_lam),
                        "increasing" if sweep > 0 else "decreasing", float(from_amp), float(target)))
    return out


def _stable_amplitude_at(lam, amp, stable, at, near, exclude) -> float | None:
    """Stroke amplitude, at parameter `at`, of the stable branch segment closest in
    amplitude to `near`; None if no stable segment crosses `at`."""
    candidates = []
    for k in range(1, lam.size):
        lo, hi = sorted((lam[k - 1], lam[k]))
        if k in exclude or not (stable[k - 1] and stable[k]) or not lo <= at <= hi or hi == lo:
            continue
        w = (at - lam[k - 1]) / (lam[k] - lam[k - 1])
        candidates.append(amp[k - 1] + w * (amp[k] - amp[k - 1]))
    return min(candidates, key=lambda a: abs(a - near)) if candidates else None


__all__ = ["SweepSolver", "SweepResult", "SweepPoint", "SpecialSweepPoint", "Jump", "peaks", "jumps",
           "PEAK_METRICS"]
