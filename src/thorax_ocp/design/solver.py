"""The co-design driver (study codesign): starts, smoothing stages and passes of the NLP, and
the verification of the optimum.

The paper (eqs. 5-7, docs/model.md §7) wraps time-marched simulations in an
optimiser. Here the design vector and the collocated periodic orbit of every
operating point are the unknowns of one NLP (`full_space.CodesignNLP`), solved in
passes, each on meshes re-adapted to the last orbits, by one of two methods:
`reduced` (IPOPT on the design, the orbits eliminated by Newton at every
iterate, `reduced_space.ReducedSpace`; default for the full model, whose stiff lock
makes the collocation equations' Newton basin small, and with a stability
margin) and `full` (design and orbits together, trust-region passes). The
design first passes through wider lock smoothings (eps_theta of §4,
`SMOOTHING_SCHEDULE`), one solve each.

The optimum is verified per operating point like every orbit (CVODES residual,
Floquet multipliers and energy balance of §6), CVODES time-marching from rest
checks that it is the attracting steady state, and the multipliers give the
sensitivity of the optimal cost to every active bound and constraint
(`sensitivities`).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np

from thorax_ocp.design import sensitivities as _sensitivities
from thorax_ocp.design.full_space import SPRING_LAWS, CodesignNLP
from thorax_ocp.design.reduced_space import ReducedSpace
from thorax_ocp.design.shot_space import ShotSpace
from thorax_ocp.design.types import (
    MEANS,
    CodesignResult,
    CustomTerm,
    DesignVariable,
    Objective,
    OperatingPoint,
    PointResult,
    Requirements,
)
from thorax_ocp.model.thorax import PARAM_LAYOUT, ModelStructure
from thorax_ocp.orbit.collocation import Mesh
from thorax_ocp.orbit.ipopt import SolveStats
from thorax_ocp.orbit.results import Orbit, VerificationOptions
from thorax_ocp.orbit.solver import OrbitSolver
from thorax_ocp.orbit.startup import startup_of
from thorax_ocp.parts import limits
from thorax_ocp.parts.springs import ranked_parts

TRUST_RADIUS = 1.0          # first trust region: each scaled design variable within s ± radius max(|s|, 1)
MIN_TRUST_RADIUS = 1e-3
MAX_TRUST_RADIUS = 8.0
MAX_HOLDS = 3               # co-designs again with the springs held to their fatigue factor (`_hold_parts`)
MAX_PASSES = 20             # NLP solves (trust-region passes, each on a mesh re-adapted to the last orbit)
DESIGN_CHANGE = 1e-3        # a pass inside its trust region that moves the design less than this ends it,
COST_CHANGE = 1e-4          # and so does one that changes the optimal cost by less than this (relative; case A
                            # stopped at 0.303736 with 1e-3, 9e-4 above where the next passes go, 0.303080)
EPS_THETA = PARAM_LAYOUT.index("eps_theta")
#: eps_theta (rad) the design passes through before the model's own: the stiff lock's smoothing at
#: 1e-3 leaves the cost of a 300-interval orbit rough at the 1e-3 scale of the scaled design
SMOOTHING_SCHEDULE = (1e-2,)


#: why a stability margin is refused on shot orbits, and what to do
SHOT_MARGIN = ("constraints.max_floquet_modulus is not available where the orbits are shot on the CVODES cycle "
               "map (the paper's lock form): there the largest Floquet multiplier passes from one eigenvalue to "
               "another as the design moves (case A: d|mu|/dK_f1 of +6.2 beside a slope of +0.42 between "
               "nearby designs), and IPOPT cannot follow it; drop the margin and keep constraints.stable, "
               "which the verification of the optimum checks")
#: what to do where the co-design NLP on shot orbits does not converge
SHOT_HINT = ("; its orbits are shot on the CVODES cycle map (collocation does not converge on them, as on the "
             "paper's lock form): start from another design (study.starts), or narrow the design bounds")


@dataclass
class _Run:
    """The state of one start as its passes go (internal; the result is `CodesignResult`)."""

    initial: list                               # starting design (file units)
    design: dict                                # name -> value (file units), the last accepted
    stats: SolveStats | None = None             # the accepted pass's IPOPT result; None: no pass accepted
    iterations: int = 0
    time_s: float = 0.0
    initial_cost: float = float("nan")
    message: str = ""
    passes: int = 0
    trust_region_limited: bool = False          # the last pass ended on its trust region, still moving
    floquet: tuple = (np.zeros(0), np.zeros(0))  # (max |mu|, multiplier) per point (reduced space)
    orbits: list = field(default_factory=list)   # the optimum's orbit per point
    violation: float = float("nan")             # largest constraint violation at the optimum
    shot: bool = False                          # a start orbit was found by shooting, not by collocation
    held: dict = field(default_factory=dict)    # spring -> the part held to its fatigue factor, or why none
    owner: "CodesignSolver | None" = None        # the NLP of a held run (`CodesignSolver.held_solver`)


class CodesignSolver(CodesignNLP):
    """The co-design NLP of one model structure, mesh and design space (build once, solve many)."""

    def __init__(self, structure: ModelStructure, mesh: Mesh, variables: list[DesignVariable],
                 points: list[OperatingPoint], objective: Objective = Objective(),
                 requirements: Requirements = Requirements(), custom: list[CustomTerm] = (),
                 verification: VerificationOptions = VerificationOptions(), ipopt: dict | None = None,
                 method: Literal["auto", "reduced", "full"] = "auto", smoothing_schedule=SMOOTHING_SCHEDULE,
                 max_intervals: int | None = None, holding: bool = False):
        """`holding`: the twin of `held_solver`, whose NLP has the rows of `requirements.springs`."""
        build_start = time.perf_counter()
        self.trust_radius = TRUST_RADIUS
        self.orbit_solver = OrbitSolver(structure, mesh, verification, max_intervals=max_intervals)
        stability = requirements.max_floquet_modulus is not None
        if stability and method == "full":
            raise ValueError("max_floquet_modulus needs method 'reduced' (or 'auto'): the full space has no "
                             "monodromy at its iterates")
        self.method = method if method != "auto" else ("reduced" if structure.nx == 4 or stability else "full")
        self.smoothing_schedule = tuple(smoothing_schedule)
        # springs held to their fatigue factor: a twin NLP with their rows, built where needed (`_hold_parts`)
        self.held_springs, self._held_solver = () if holding else requirements.springs, None
        self._held_args = dict(structure=structure, mesh=mesh, variables=variables, points=points, objective=objective,
                               requirements=requirements, custom=custom, verification=verification, ipopt=ipopt,
                               method=method, smoothing_schedule=smoothing_schedule, max_intervals=max_intervals,
                               holding=True)
        super().__init__(structure, mesh, variables, points, objective,
                         requirements if holding else replace(requirements, springs=()), custom,
                         ipopt or {}, full=self.method == "full")
        self.reduced = ReducedSpace(self, ipopt or {}) if self.method == "reduced" else None
        self._ipopt, self._shot_space = ipopt or {}, None
        self.build_time = time.perf_counter() - build_start

    def shot_space(self) -> ShotSpace:
        """The NLP on shot orbits (`shot_space.ShotSpace`), for designs whose orbits collocation does not
        converge on (built on first use)."""
        if self._shot_space is None:
            self._shot_space = ShotSpace(self, self._ipopt)
        return self._shot_space

    # ------------------------------------------------------------------
    def solve(self, p: np.ndarray, starts: list[dict] | None = None, max_passes: int = MAX_PASSES,
              verify: bool = True, progress=None) -> CodesignResult:
        """Optimise the design from the problem's parameters p (and further starting designs).

        Each start solves the orbits at its design (robust start of `OrbitSolver`), then the
        NLP in trust-region passes: each pass bounds the move of the scaled design, and the
        next pass starts from its orbits on a mesh re-adapted to them (at most `max_passes`).
        The best converged start is verified and reported; every start is listed.
        """
        t0 = time.perf_counter()
        initial = [v.initial for v in self.variables]
        designs = [initial] + [[start.get(v.name, v.initial) for v in self.variables] for start in (starts or [])]
        bases = self.base_parameters(p)
        runs = []
        for i, values in enumerate(designs):
            tick = None if progress is None else (
                lambda n, i=i: progress("codesign", i * max_passes + n, len(designs) * max_passes))
            runs.append(self._solve_from(bases, values, max_passes, tick))
            if tick:
                tick(max_passes)            # this start is done, whether or not it used every pass
        converged = [r for r in runs if r.stats is not None and r.stats.success]
        best = min(converged, key=lambda r: r.stats.f) if converged else runs[0]
        if self.held_springs and best.stats is not None and best.stats.success:
            best = self._hold_parts(bases, best, runs, max_passes)
        nlp = best.owner or self        # the NLP the reported run solved
        start_report = tuple({"initial": dict(zip([v.name for v in self.variables], r.initial)),
                              "design": r.design, "cost": r.stats.f if r.stats else float("nan"),
                              "status": r.stats.status if r.stats else r.message,
                              "iterations": r.iterations, **({"held_parts": r.held} if r.held else {})}
                             for r in runs)
        initial_cost = runs[0].initial_cost
        if best.stats is None:
            return CodesignResult(False, "not_converged", best.message, dict(zip(
                [v.name for v in self.variables], initial)), dict(zip([v.name for v in self.variables], initial)),
                float("nan"), initial_cost, (), (), {}, start_report)
        stats, orbits = best.stats, best.orbits
        design = best.design
        kkt = {"ipopt_status": stats.status, "iterations": best.iterations, "solve_time_s": best.time_s,
               "constraint_violation": best.violation, "passes": best.passes,
               "wall_time_s": time.perf_counter() - t0, "method": "shooting" if best.shot else self.method,
               **({"held_parts": best.held} if best.held else {})}
        space = nlp.shot_space() if best.shot else nlp.reduced
        if space is not None:
            kkt.update(orbit_solves=space.orbit_solves, newton_iterations=space.newton_iterations)
        params = [o.p for o in orbits]
        costs = np.asarray(nlp._costs(stats.x, nlp._parameters(orbits))).ravel()
        points = tuple(self._verify(o, float(c), verify, best.shot) for o, c in zip(orbits, costs))
        sens = tuple(nlp.sensitivities(stats, orbits, best.floquet))
        if not stats.success:
            status, ok = "not_converged", False
            message = f"{stats.message} after {best.iterations} iterations; the last iterate is reported"
        elif best.trust_region_limited:
            status, ok = "not_converged", False
            message = (f"no optimum within {best.passes} trust-region passes ({best.iterations} IPOPT "
                       "iterations): the last design is still moving; raise study.max_passes, or start from it")
        elif not all(pt.orbit.success for pt in points):
            status, ok = "not_verified", False
            message = "; ".join(f"point {j}: {pt.orbit.message}" for j, pt in enumerate(points) if not pt.orbit.success)
        elif self.requirements.require_stable and not all(pt.orbit.stable and pt.attracting for pt in points):
            status, ok = "unstable", False
            message = ("the optimum orbit is not the attracting steady state at every operating point; "
                       "add a stroke or rotation limit, or start from another design")
        else:
            status, ok = "optimal", True
            message = (f"optimum found ({stats.status}, {best.iterations} iterations) and verified at "
                       f"{len(points)} operating point(s): stable, attracting, residual "
                       f"{max(pt.orbit.periodicity_residual for pt in points):.1e}")
        return CodesignResult(ok, status, message, design, dict(zip([v.name for v in self.variables], initial)),
                              float(stats.f), initial_cost, points, sens, kkt, start_report, tuple(params))

    def _start_orbits(self, bases, values, run: _Run, where: str, warm: list[Orbit] | None = None):
        """Orbits of a design at every operating point (robust start of `OrbitSolver`, each on a mesh
        adapted to it; warm-started from `warm`, one orbit per point, where given) and the NLP guess
        from them; None (and run.message) if one has none."""
        orbits, metrics = [], []
        for j, base in enumerate(bases):
            p = self.design_parameters(base, values)
            res = None if warm is None else self.orbit_solver.solve(p, warm=warm[j])
            if res is None or res.status not in ("verified", "not_periodic"):
                res = self.orbit_solver.solve(p)
            if res.status not in ("verified", "not_periodic"):
                run.message = f"no periodic orbit at the {where}: {res.message}"
                return None
            orbit = res.orbit
            if orbit.widths.size != self.mesh.intervals:      # refined or shot on a finer mesh: onto the NLP's
                h = self.orbit_solver.widths_for(orbit)
                orbit = Orbit(self.orbit_solver.interpolate(orbit, h), h, orbit.p)
            run.shot |= res.solver.get("method") == "shooting"
            orbits.append(orbit)
            metrics.append({name: res.metrics[name] for name in MEANS})
        return orbits, self._guess(orbits, values, metrics)

    def _solve_from(self, bases, values, max_passes: int, tick=None) -> _Run:
        names = [v.name for v in self.variables]
        run = _Run(initial=list(values), design=dict(zip(names, values)))
        started = self._start_orbits(bases, values, run, "starting design")
        if started is None:
            return run
        orbits, w = started
        if run.shot and self.requirements.max_floquet_modulus is not None:
            run.message = SHOT_MARGIN
            return run
        run.initial_cost = float(self._f_g(w, self._parameters([replace(o, p=b) for o, b in zip(orbits, bases)]))[0])
        lbx0, ubx0 = self.bounds()
        sl = self.layout.slice("s")
        # eps_theta smooths the lock of the full model; shot orbits are followed at the model's own
        space = self.shot_space() if run.shot else self.reduced
        schedule = [e for e in self.smoothing_schedule if e > max(b[EPS_THETA] for b in bases)
                    and self.model.nx == 4 and not run.shot]
        stats = accepted = None
        for stage, eps in enumerate(schedule + [None]):
            # smoothing continuation: one pass at each wider eps_theta, then passes at the model's own
            final = eps is None
            stage_bases = [b if final else _with(b, EPS_THETA, eps) for b in bases]
            if stage:       # orbits at this stage's smoothing (from the last stage's), on meshes adapted to them
                warm = None
                if accepted is not None:
                    V, widths = self.layout.unpack(accepted[0].x), self.parameter_layout.unpack(accepted[1])
                    warm = [Orbit(V[f"Z{j}"], widths[f"h{j}"], b) for j, b in enumerate(stage_bases)]
                started = self._start_orbits(stage_bases, values, run, f"design of smoothing stage {stage}", warm)
                if started is None:
                    return run
                orbits, w = started
            P = self._parameters([replace(o, p=b) for o, b in zip(orbits, stage_bases)])
            radius = self.trust_radius if space is None else np.inf     # the reduced spaces need none
            center, accepted, last_cost = w[sl].copy(), None, np.inf
            for _ in range(max_passes if final else 1):
                # trust region (full space): the scaled design may move by radius * max(|s|, 1) per pass
                lbx, ubx = self.pin_unheld(lbx0, ubx0, w)
                width = radius * np.maximum(np.abs(center), 1.0)
                lbx[sl] = np.maximum(lbx0[sl], center - width)
                ubx[sl] = np.minimum(ubx0[sl], center + width)
                stats = (space.solve(w, P, lbx, ubx, [o.p for o in orbits], accepted and accepted[0])
                         if space is not None else self.nlp.solve(w, P, self.lbg, self.ubg, lbx, ubx))
                run.iterations += stats.iterations
                run.time_s += stats.time_s
                run.passes += 1
                if tick:
                    tick(run.passes)
                if not stats.success:
                    radius /= 4
                    if radius < MIN_TRUST_RADIUS or not np.isfinite(radius):
                        break
                    continue
                s_new = stats.x[sl]
                values = np.atleast_1d(s_new) * self.scale
                tol = 1e-6 * np.maximum(np.abs(s_new), 1.0)
                limited = bool(np.any((s_new - lbx[sl] < tol) & (lbx[sl] > lbx0[sl]))
                               or np.any((ubx[sl] - s_new < tol) & (ubx[sl] < ubx0[sl])))
                moved = float(np.max(np.abs(s_new - center) / np.maximum(np.abs(center), 1.0)))
                settled = abs(stats.f - last_cost) <= COST_CHANGE * abs(stats.f)
                floquet = space.floquet if space is not None else (np.zeros(0), np.zeros(0))
                accepted, center, last_cost = (stats, P, floquet), s_new.copy(), stats.f
                # shot orbits: CVODES samples them and integrates their means, whatever the mesh; one pass
                run.trust_region_limited = limited or (moved >= DESIGN_CHANGE and not settled and not run.shot)
                if not final or not run.trust_region_limited:
                    break
                if limited:
                    radius = min(2 * radius, MAX_TRUST_RADIUS)
                # re-adapt the mesh to the new orbits and continue from them
                V = self.layout.unpack(stats.x)
                new = []
                for j, base in enumerate(stage_bases):
                    orb = Orbit(V[f"Z{j}"], orbits[j].widths, self.design_parameters(base, values))
                    h = self.orbit_solver.widths_for(orb)
                    new.append(Orbit(self.orbit_solver.interpolate(orb, h), h, orb.p))
                ms = [{name: float(V[f"M{j}"][i]) for i, name in enumerate(MEANS)} for j in range(len(new))]
                w = self._guess(new, values, ms)
                P = self._parameters([replace(o, p=b) for o, b in zip(new, stage_bases)])
                orbits = new
        if accepted is None:
            why = f": {stats.message}" if stats.status == "Error" and stats.message else ""
            run.message = (f"IPOPT did not converge from this start ({stats.status}{why})"
                           + (SHOT_HINT if run.shot else ""))
            return run
        stats, P, run.floquet = accepted
        V = self.layout.unpack(stats.x)
        s = np.atleast_1d(V["s"])
        values = s * self.scale
        run.design = dict(zip(names, (float(x) for x in values)))
        run.orbits = [Orbit(V[f"Z{j}"], P_h, self.design_parameters(b, values)) for j, (b, P_h) in
                         enumerate(zip(bases, [self.parameter_layout.unpack(P)[f"h{j}"] for j in range(len(bases))]))]
        g = np.asarray(self._g(stats.x, P)).ravel()
        # shot orbits: the rows the reduced space keeps (their nodes are CVODES samples, not collocated)
        rows = self.interval_constraints.size + space.rows if run.shot else np.arange(g.size)
        violation = np.maximum(self.lbg - g, 0) + np.maximum(g - self.ubg, 0)
        run.violation = float(np.max(violation[rows], initial=0.0))
        run.stats = stats
        return run

    def held_solver(self) -> "CodesignSolver":
        """The twin NLP with the rows of `held_springs` (`parts.limits`), built on first use."""
        if self._held_solver is None:
            self._held_solver = CodesignSolver(**self._held_args)
        return self._held_solver

    def _hold_parts(self, bases, best: _Run, runs: list, max_passes: int) -> _Run:
        """Where the optimum's springs cannot all be made with the fatigue factor (`parts.springs.size`,
        over the optimum's deflections at the collocation points), the co-design again from it with each
        spring of `held_springs` held (`parts.limits`, the twin NLP `held_solver`) to one part: its k-th of
        the largest fatigue factor at that optimum, k = 1 .. MAX_HOLDS, until a held co-design converges.
        That run, else the best without."""
        ranked, passing = self._ranked_parts(best.stats.x, best.orbits)
        if passing:
            return best
        held_nlp = self.held_solver()
        for k in range(MAX_HOLDS):
            constants, held = held_nlp._parts_off.copy(), {}
            for i, (limit, parts) in enumerate(zip(self.held_springs, ranked)):
                if not parts:
                    held[limit.name] = f"not held: no {limit.form} of the catalog fits the envelope or gives the law"
                    continue
                part = parts[min(k, len(parts) - 1)]
                constants[:, i] = limits.constants(limit.form, part)
                held[limit.name] = (f"{part.material.label}, d = {1e3 * part.diameter:.3g} mm, fatigue factor "
                                    f"{part.fatigue_safety_factor:.3g} at the design it was chosen at")
            held_nlp.part_constants = constants
            run = held_nlp._solve_from(bases, [best.design[v.name] for v in self.variables], max_passes)
            run.held, run.owner = held, held_nlp
            runs.append(run)
            if run.stats is not None and run.stats.success:
                return run
        return best

    def _ranked_parts(self, w: np.ndarray, orbits: list[Orbit]) -> tuple[list[list], bool]:
        """(each spring's parts that fit, largest fatigue factor first; whether every spring has one that
        passes) over the deflections of unknowns w at the orbits' parameters."""
        q = PARAM_LAYOUT.unpack(orbits[0].p)
        ranked, passing = [], True
        for limit in self.held_springs:
            samples = [self.deflection_samples(limit.name, w, j) for j in range(len(orbits))]
            span = (min(s.min() for s in samples), max(s.max() for s in samples))
            K1, K2 = (q[k] for k in SPRING_LAWS[limit.name])
            parts = ranked_parts(limit.form, K1, K2, samples[0], span, limit.envelope, limit.materials, limit.cycles)
            ranked.append(parts)
            passing &= any(c.passes(limit.safety_factor) for c in parts)
        return ranked, passing

    def _verify(self, orb: Orbit, cost: float, verify: bool, shot: bool = False) -> PointResult:
        """Verification of the orbit (`orbit.solver`; where its residual misses the tolerance, re-solved
        on finer meshes, `OrbitSolver.refined`; a shot orbit by shooting from its state at tau = 0) and
        its start-up from rest (`orbit.startup`)."""
        if shot:
            result = self.orbit_solver.shooting(orb.p, orb.Z[:, 0], settle=False)
            result = replace(result, solver={**result.solver, "start": "codesign optimum, shot"})
        else:
            result = self.orbit_solver.result_of(orb, {"start": "codesign optimum"})
        if not shot and self.orbit_solver.needs_finer_mesh(result):
            fine, _ = self.orbit_solver.refined(result)
            if fine.success and fine.orbit.widths.size > self.mesh.intervals:
                result = replace(fine, solver={**fine.solver, "start": (
                    f"codesign optimum, re-solved on {fine.orbit.widths.size} intervals: on {self.mesh.intervals} "
                    f"its residual {result.periodicity_residual:.1e} or energy balance error "
                    f"{result.energy_balance_error:.1e} missed its tolerance")})
        return PointResult(result, cost, startup_of(self.orbit_solver, result) if verify else None)

    def sensitivities(self, stats: SolveStats, orbits: list[Orbit], floquet=(np.zeros(0), np.zeros(0))) -> list[dict]:
        """d(optimal cost)/d(bound) of every active design bound and requirement (`sensitivities`)."""
        return _sensitivities.sensitivities(self, stats, orbits, floquet)


def _with(p: np.ndarray, index: int, value: float) -> np.ndarray:
    q = np.array(p, dtype=float)
    q[index] = value
    return q
