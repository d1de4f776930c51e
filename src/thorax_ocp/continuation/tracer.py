"""Pseudo-arclength continuation of collocated periodic orbits in one scalar parameter.

The unknowns are the node states Z of the collocation equations g(Z, lambda) = 0
of `collocation` (docs/model.md §6: x(T) = x(0)) and the continuation parameter
lambda, a scalar model parameter in file units (p[i] = factor * lambda). One
equation closes the system, the pseudo-arclength condition

    <t, u - (u_prev + ds t)>_W = 0,    u = (Z, lambda),

with `t` the unit tangent of the branch at the previous point and W the
weights of `BranchMetric`. Turning points (folds) are passed in either
direction: lambda is an unknown like the states. The corrector is the condensed
Newton method of `newton` (`PeriodicNewton`), which gives every point's Floquet
multipliers and tangent with its last step. It starts from the tangent
predictor, bent by the curvature through the point before (where it lies on the
same mesh): u_prev + ds t + c ds^2, an O(ds^3) error.

For the full model the branch is traced on event meshes (`event_meshes`): the
lock's contact entries and exits are pinned to interval edges whose phases are
unknowns of the corrector too. A point's event mesh is renewed (the orbit moved
onto a new one and corrected there) when a contact appears or fades, or a
segment has shrunk or grown by half.

Special points (folds, period doubling, Neimark-Sacker, branch points) are
found and located by `special_points`; a fold that an independent check rejects
is stepped over (the branch jumps past it, as a slow sweep would).
"""
from __future__ import annotations

import time
from typing import Callable, Iterable

import numpy as np

from thorax_ocp.continuation.branch import Branch, BranchMetric, BranchPoint, ContinuationSettings
from thorax_ocp.continuation.special_points import SpecialPoint, locate, sorted_multipliers, special_points
from thorax_ocp.orbit.event_meshes import Alignment, align, consistent
from thorax_ocp.orbit.newton import Linearization, NewtonResult, PeriodicNewton


class ContinuationTracer:
    """Traces a branch of periodic orbits with `PeriodicNewton` (build once, trace many)."""

    def __init__(self, newton: PeriodicNewton):
        self.newton = newton
        self.evaluations = 0
        self.realignments = 0
        self.events = newton.model.structure.kind == "full"     # the lock's contacts pin the mesh
        self._base = None       # the mesh that event meshes are made from: the starting orbit's

    # ------------------------------------------------------------------
    def correct(self, Z, lam, p, h, row, target, settings: ContinuationSettings) -> NewtonResult | None:
        """Newton on g = 0 and <row, u> = target from (Z, lam): the converged result, or None."""
        result = self.newton.correct(Z, lam, p, h, row, target, settings.max_iterations, settings.tolerance,
                                     stall=True)
        self.evaluations += result.iterations
        return result if result.status == "converged" else None

    def point(self, Z, lam, p, h, lin, previous, metric: BranchMetric, settings: ContinuationSettings, iterations,
              arclength):
        """A branch point with its tangent (oriented along the tangent of the point `previous` on the
        same mesh, or along `previous` = (tZ, tlambda) given on it) and multipliers.

        For the full model the orbit is then moved onto the event mesh of its contacts
        (`event_meshes.align`) and corrected there, if its mesh is not one already or its contacts no
        longer match the pinned events (one appeared or vanished). The new mesh's tangent keeps
        the direction of lambda of the tangent on the old one (node states on two meshes are not
        comparable where contacts move)."""
        q = self.newton.parameters(p, lam)
        tZ, tl = previous.tangent[:2] if isinstance(previous, BranchPoint) else previous
        tangent = self._tangent(lin, tZ, tl, metric)
        if self.events and not (isinstance(h, Alignment) and consistent(h, self.newton.mesh, Z, q)):
            widths = h.widths if isinstance(h, Alignment) else h
            aligned = align(self.newton.mesh, Z, widths, q, self._base)
            if aligned is not None:
                out = self.correct(aligned[1], lam, p, aligned[0], (np.zeros_like(Z), 1.0), lam, settings)
                if out is not None:
                    self.realignments += 1
                    Z, lam, h, lin = out.Z, out.lam, out.h, out.linearization
                    iterations += out.iterations
                    tangent = self._tangent(lin, np.zeros_like(Z), tangent[1], metric)
        widths = h.widths if isinstance(h, Alignment) else h
        return BranchPoint(float(lam), Z, widths, q, tangent, sorted_multipliers(lin.monodromy), iterations,
                           arclength, h if isinstance(h, Alignment) else None)

    def _tangent(self, lin: Linearization, tZ, tl, metric: BranchMetric) -> tuple:
        """The unit tangent (tZ, tlambda, t events) at a linearization, oriented along (tZ, tl)."""
        ((dZ, dl, de),) = self.newton.solve(lin, *metric.row(tZ, tl), [(False, 1.0)])
        norm = np.sqrt(metric.inner(dZ, dl, dZ, dl))
        sign = -1.0 if metric.inner(dZ, dl, tZ, tl) < 0 else 1.0
        return sign * dZ / norm, sign * dl / norm, sign * de / norm

    @staticmethod
    def predict(point: BranchPoint, ds: float, other: BranchPoint | None = None):
        """(Z, lambda, mesh) at arclength ds from `point`: along its tangent, bent by the curvature
        of u(s) = u + s t + c s^2 through `other` (a neighbouring point on the same mesh, if given)."""
        tZ, tl, te = point.tangent
        Zp, lp, mesh = point.Z + ds * tZ, point.parameter + ds * tl, point.predicted_mesh(ds)
        delta = None if other is None else other.arclength - point.arclength
        if delta and _same_mesh(point, other):
            w = (ds / delta) ** 2
            Zp = Zp + w * (other.Z - point.Z - delta * tZ)
            lp = lp + w * (other.parameter - point.parameter - delta * tl)
            if point.alignment is not None:
                mesh = mesh.moved(w * (other.alignment.phases - point.alignment.phases - delta * te))
        return Zp, lp, mesh

    def step_from(self, point: BranchPoint, ds: float, metric: BranchMetric, settings: ContinuationSettings,
                  other: BranchPoint | None = None):
        """The branch point at arclength ds along the tangent from `point` (the hyperplane
        <t, u - u_point> = ds), or None; Newton starts from `predict(point, ds, other)`."""
        tZ, tl, _ = point.tangent
        row = metric.row(tZ, tl)
        target = float(np.sum(row[0] * (point.Z + ds * tZ))) + row[1] * (point.parameter + ds * tl)
        Zp, lp, mesh = self.predict(point, ds, other)
        out = self.correct(Zp, lp, point.p, mesh, row, target, settings)
        if out is None:
            return None
        return self.point(out.Z, out.lam, point.p, out.h, out.linearization, point, metric, settings,
                          out.iterations, point.arclength + ds)

    # ------------------------------------------------------------------
    def trace(self, Z0: np.ndarray, p0: np.ndarray, h: np.ndarray, settings: ContinuationSettings,
              progress: Callable[[BranchPoint], None] | None = None,
              fold_check: Callable[[BranchPoint], bool] | None = None,
              jump_seed: Callable[[BranchPoint, float], Iterable[np.ndarray]] | None = None,
              until: Callable[[list], str | None] | None = None) -> Branch:
        """The branch from the converged orbit Z0 at p0 (lambda = settings.start) to the end of the range,
        or until `until(points)` gives a reason to stop after a new point (status `stopped`).

        `fold_check(fold)` judges each fold as it is met (located first): False
        marks it as not genuine (e.g. a discretization artifact that an
        independent check does not confirm). The tracer then steps over it:
        the orbit is corrected at a parameter value beyond the fold (natural
        parameter, toward `stop`, at growing distances up to max_step), from the
        node states `jump_seed(point, lambda)` yields, in turn (e.g. time-marched there: where a
        slow sweep lands), or else from the last point's, and the branch goes on
        toward `stop`; the fold is reported with `stepped_over`.
        """
        t0 = time.perf_counter()
        self.evaluations = self.realignments = 0
        direction = 1.0 if settings.stop >= settings.start else -1.0
        lo, hi = sorted((settings.start, settings.stop))
        scale = settings.scale or abs(settings.stop - settings.start) / 10 or 1.0
        metric = BranchMetric(self.newton.mesh.nodes, scale)
        self._base = h
        lam0 = settings.start
        fixed = (np.zeros_like(Z0), 1.0)
        out = self.correct(Z0, lam0, p0, h, fixed, lam0, settings)
        if out is None:
            return Branch(False, "start_failed", "Newton did not converge on the starting orbit", (), (),
                          self._stats(t0, 0))
        first = self.point(out.Z, out.lam, p0, out.h, out.linearization, (np.zeros_like(Z0), direction), metric,
                           settings, out.iterations, 0.0)
        points = [first]
        if progress:
            progress(first)
        ds, rejected, stepped, folds = settings.step, 0, [], {}
        before = None           # the point before the last on the same stretch of the branch (not jumped over)
        status, message = "max_points", f"stopped after max_points = {settings.max_points} points"
        while len(points) < settings.max_points:
            current = points[-1]
            new = self.step_from(current, ds, metric, settings, before)
            if new is None or not np.all(np.isfinite(new.Z)):
                rejected += 1
                ds *= 0.5
                if ds < settings.min_step:
                    status = "step_too_small"
                    message = (f"the corrector failed with steps down to min_step = {settings.min_step:g} at "
                               f"{current.parameter:.6g}; refine the mesh or lower min_step")
                    break
                continue
            if not lo <= new.parameter <= hi:
                end = settings.stop if direction * (new.parameter - settings.stop) > 0 else settings.start
                last = self._at(current, end, metric, settings)
                if last is not None:
                    points.append(last)
                    if progress:
                        progress(last)
                if end == settings.stop:
                    status, message = "complete", f"branch traced from {settings.start:g} to {settings.stop:g}"
                else:
                    status = "left_range"
                    message = f"the branch turned back and left the range at {settings.start:g}"
                break
            if fold_check and new.tangent[1] * current.tangent[1] < 0:
                fold = folds[len(points)] = self._locate(current, new, "fold", metric, settings)
                fold = fold or new
                if not fold_check(fold):
                    beyond = self._step_over(current, direction, ds, lo, hi, settings, metric, jump_seed)
                    if beyond is not None:
                        stepped.append(SpecialPoint("fold", len(points), fold, fold is not new, stepped_over=True))
                        new = beyond
            before = None if stepped and stepped[-1].index == len(points) else current
            points.append(new)
            if progress:
                progress(new)
            reason = until(points) if until else None
            if reason:
                status, message = "stopped", reason
                break
            ds = min(ds * _step_factor(new.iterations, settings.target_iterations), settings.max_step)
        special = special_points(points, folds, {sp.index for sp in stepped},
                                 lambda a, b, kind: self._locate(a, b, kind, metric, settings)) + stepped
        special.sort(key=lambda sp: sp.index)
        return Branch(status in ("complete", "stopped"), status, message, tuple(points), tuple(special),
                      {**self._stats(t0, rejected), "folds_stepped_over": len(stepped)})

    def _step_over(self, point: BranchPoint, sign, ds, lo, hi, settings, metric, jump_seed) -> BranchPoint | None:
        """The orbit beyond a fold met after `point`, toward the end of the range (`sign`):
        corrected from each of jump_seed's states in turn (or, if it yields none, from point's)
        at parameter distances ds, 2 ds, ... up to max_step."""
        distance = ds
        fixed = (np.zeros_like(point.Z), 1.0)
        while True:
            lam = min(max(point.parameter + sign * distance, lo), hi)
            out, seeded = None, False
            for Z0 in jump_seed(point, lam) if jump_seed else ():
                seeded = True
                out = self.correct(Z0, lam, point.p, point.widths, fixed, lam, settings)
                if out is not None:
                    break
            if not seeded:
                out = self.correct(point.Z, lam, point.p, point.widths, fixed, lam, settings)
            if out is not None:
                return self.point(out.Z, out.lam, point.p, out.h, out.linearization, (np.zeros_like(out.Z), sign),
                                  metric, settings, out.iterations, point.arclength + distance)
            if distance >= settings.max_step or lam in (lo, hi):
                return None
            distance = min(2 * distance, settings.max_step)

    def _at(self, point: BranchPoint, lam: float, metric, settings) -> BranchPoint | None:
        """The orbit at parameter value lam, corrected from `point` (natural parameter)."""
        tZ, tl, _ = point.tangent
        ds = (lam - point.parameter) / tl if tl else 0.0
        Zp = point.Z + ds * tZ
        out = self.correct(Zp, lam, point.p, point.predicted_mesh(ds), (np.zeros_like(Zp), 1.0), lam, settings)
        if out is None:
            return None
        return self.point(out.Z, out.lam, point.p, out.h, out.linearization, point, metric, settings,
                          out.iterations, point.arclength + ds)

    def _stats(self, t0, rejected) -> dict:
        return {"time_s": time.perf_counter() - t0, "jacobian_evaluations": self.evaluations,
                "rejected_steps": rejected, "event_mesh_renewals": self.realignments}

    def _locate(self, a: BranchPoint, b: BranchPoint, kind, metric, settings) -> BranchPoint | None:
        """The special point `kind` between a and b (`bifurcation.locate`), or the best point found."""
        return locate(a, b, kind, lambda s: self.step_from(a, s, metric, settings, b))


def _same_mesh(a: BranchPoint, b: BranchPoint) -> bool:
    """Whether two branch points' node states lie on one mesh (one event mesh, or equal widths)."""
    if a.alignment is not None or b.alignment is not None:
        return a.alignment is not None and b.alignment is not None and a.alignment.mesh is b.alignment.mesh
    return a.widths is b.widths or np.array_equal(a.widths, b.widths)


def _step_factor(iterations: int, target: int) -> float:
    if iterations <= 2:
        return 1.6
    if iterations < target:
        return 1.3
    return 1.0 if iterations == target else 0.6


__all__ = ["ContinuationTracer"]
