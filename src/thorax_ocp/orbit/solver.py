"""The orbit solver: the periodic steady state of one model structure and mesh, computed directly
and verified.

`OrbitSolver` builds the collocation NLP of one model structure and mesh once
(model parameters and interval widths are NLP parameters) and solves it for
any parameter vector, warm-started from a previous orbit when one is given.

Without a previous orbit it starts robustly from the problem alone:

1. harmonic balance of the decoupled model (`starting_guesses`, eq. 4) gives the flap
   motion, the wing held at -theta_r* sign(dtheta_f);
2. for the full model, up to SEED_CYCLES CVODES cycles from that state give a
   dynamically consistent seed (a simulated guess, not a march to the steady
   state: it stops once the cycle map moves the state by < SEED_CHANGE);
3. the collocation equations are solved from the seed: the full model's by the
   condensed Newton of the warm re-solves (below), first on a mesh adapted to the
   seed (intervals equidistribute the pitch acceleration, so the lock's contacts
   and ringing are resolved), then on uniform and perturbed meshes (the widths
   are NLP parameters: no rebuild); the decoupled model's by IPOPT. Near the
   stiff lock whether Newton converges depends on where the nodes fall relative
   to the contact events;
4. then the mesh refinement and the shooting below, and IPOPT last.

A warm re-solve (a previous orbit at nearby parameters) first runs Newton's method on the same
collocation equations, condensed (`newton`: IPOPT's step without its barrier and filter), for
the full model on the event mesh of the previous orbit (`event_meshes`: the lock's contacts pinned to
interval edges whose phases are unknowns; case A from 10 Hz: 3-5 iterations at 9.9-10.2 Hz, where
on the previous mesh itself it diverges beyond +-0.02 Hz), then on the previous mesh. Its orbit is
kept if it verifies; otherwise a seed is re-simulated from the previous x(0) (CVODES at 1e-5
first, then at the cold seed's tolerance) and Newton, then IPOPT, solve from it on a mesh adapted
to it (from one seed the equations can have several solutions).

A solve refines its own mesh: an orbit that converges but misses x(0) by more
than the periodicity tolerance, or the energy balance by more than its
tolerance, is re-solved on a mesh twice as fine, adapted to it and
warm-started, up to `max_intervals` (default MAX_INTERVALS). Where no mesh
verifies an orbit (the paper's lock form: `shooting`), the orbit is found by
shooting on the CVODES cycle map and sampled on the mesh.

Every orbit is then verified (docs/model.md §6): one cycle is re-integrated from x(0) by CVODES
at tight tolerance (`periodicity_residual`), the monodromy matrix gives the Floquet multipliers
(`stable`; the variational equations, integrated beside the cycle on two threads), and the energy
balance P_in = P_aero + P_damp is checked. `success` requires a converged solve and a residual below
`periodicity_tolerance`.
"""
from __future__ import annotations

import time
from dataclasses import replace

import casadi as ca
import numpy as np

from thorax_ocp.kernels.machine_code import concurrently
from thorax_ocp.model.layout import Layout
from thorax_ocp.model.metrics import orbit_metrics
from thorax_ocp.model.thorax import OUTPUT_NAMES, PARAM_LAYOUT, ModelStructure, ThoraxModel
from thorax_ocp.orbit.collocation import TWO_PI, Mesh, Transcription
from thorax_ocp.orbit.cvodes import CycleIntegrator
from thorax_ocp.orbit.event_meshes import Alignment, align, consistent
from thorax_ocp.orbit.ipopt import NLPSolver, SolveStats
from thorax_ocp.orbit.newton import PeriodicNewton
from thorax_ocp.orbit.results import Orbit, OrbitResult, VerificationOptions
from thorax_ocp.orbit.shooting import SHOOT_CHECK_TOLERANCE, SHOOT_COARSE, shoot
from thorax_ocp.orbit.starting_guesses import adapted_widths, harmonic_balance, mesh_variants

SHAPE_SAMPLES = 4000        # dense sampling for the shape metrics and seeds
SEED_CYCLES = 30            # CVODES cycles at most for the simulated seed (full model)
SEED_TOLERANCE = 1e-7       # CVODES tolerance of the seed (the verification uses its own)
SEED_CHANGE = 1e-4          # a seed need not be converged: stop when the cycle map moves it less
QUICK_MAX_ITER = 15         # IPOPT iterations of a try that has a fallback
WARM_RESEED_CYCLES = 4      # cycles re-simulated from a warm orbit whose direct re-solve failed,
WARM_RESEED_TOLERANCE = 1e-5    # first at this CVODES tolerance, then at SEED_TOLERANCE (case A, 9-11 Hz
                                # from the 10 Hz orbit: at 1e-7 alone 8 of 11 re-solves verified in 270 ms,
                                # at 1e-5 alone 9 of 11 in 130 ms; the case-C scan lost 2 of 17 at 1e-5 alone)
NEWTON_MAX_ITER = 12        # condensed Newton iterations of a warm re-solve
NEWTON_TOLERANCE = 1e-9     # Newton has converged when no scaled node state moves by more
NEWTON_MAX_STEP = 5.0       # a larger correction of a scaled node state counts as divergence
MAX_INTERVALS = 2400        # default cap of the self-refining mesh (discretization.max_intervals)
STATE_SEED_CYCLES = 2       # CVODES cycles from a given state (`solve(state=...)`) for the seed


class OrbitSolver:
    """Periodic-orbit solver of one model structure on one mesh (build once, solve many)."""

    def __init__(self, structure: ModelStructure, mesh: Mesh,
                 verification: VerificationOptions = VerificationOptions(), ipopt: dict | None = None,
                 newton: bool = True, max_intervals: int | None = None):
        """The NLP is an MX graph whose constraint Jacobian comes from compiled interval
        Jacobians (instant build; CasADi's SX expansion took 15 s on 300 x 3 and made IPOPT
        no faster, measured on case A). `newton`: False solves every orbit with IPOPT alone (no
        condensed Newton first). `max_intervals`: the cap of the self-refining mesh (`solve`)."""
        build_start = time.perf_counter()
        self.structure, self.mesh, self.verification = structure, mesh, verification
        self.use_newton = newton
        self.max_intervals = max(mesh.intervals, MAX_INTERVALS if max_intervals is None else max_intervals)
        self._ipopt = ipopt
        self._finer: OrbitSolver | None = None
        self._last_seed = None
        self.model = ThoraxModel(structure)
        # first: the compiler of its right-hand side runs while the rest is built
        self.integrator = CycleIntegrator(self.model, tol=verification.integrator_tolerance)
        self.transcription = tr = Transcription(self.model, mesh)
        self.nlp_parameters = Layout.of(p=PARAM_LAYOUT.size, h=mesh.intervals)
        P = ca.vertcat(tr.p, tr.h)
        options = {"jac_g": tr.constraint_jacobian()}
        self.nlp = NLPSolver(tr.w, P, tr.g, square=True, ipopt=ipopt, expand=False, name="orbit",
                             nlpsol_options=options)
        self._nlp_args = (tr.w, P, tr.g, ipopt, options)
        self._quick = None
        self._newton = None
        self._seed_integrator = self.integrator.with_tolerance(SEED_TOLERANCE)
        self._shooting_integrators = tuple((self.integrator.with_tolerance(tol), miss) for tol, miss in SHOOT_COARSE)
        # shooting converges only where CVODES resolves the paper lock's impacts: at SHOOT_CHECK_TOLERANCE
        # at least, whatever the verification's (a looser one is for collocated orbits)
        self.shooting_integrator = self.integrator if self.integrator.tol <= SHOOT_CHECK_TOLERANCE else \
            self.integrator.with_tolerance(SHOOT_CHECK_TOLERANCE)
        self.reseed_integrator = self.integrator.with_tolerance(WARM_RESEED_TOLERANCE)
        self.build_time = time.perf_counter() - build_start

    # ------------------------------------------------------------------
    def solve(self, p: np.ndarray, warm: Orbit | None = None, widths: np.ndarray | None = None,
              fallbacks: bool = True, state: np.ndarray | None = None, ipopt: bool | None = None) -> OrbitResult:
        """The verified periodic orbit at parameters p, on this mesh or a finer one.

        First on this mesh (`solve_on_mesh`; a cold start of the full model by the condensed
        Newton alone). An orbit that converges but misses x(0) by more than the periodicity
        tolerance is re-solved on finer meshes (`refined`) up to `max_intervals`. Where that does
        not verify an orbit (with `fallbacks`), the orbit is found by shooting on the CVODES cycle
        map (`shooting.shoot`) from the last orbit's x(0) (if it converged), or `state`, the warm
        orbit's x(0), or the cold seed's state, and sampled on this mesh; a cold start then tries
        IPOPT last.
        `state` (scaled x(0)): start from CVODES cycles from it instead of the problem alone.
        `ipopt`: whether the first solve may use IPOPT (default: a warm start may).
        """
        p = np.asarray(p, dtype=float)
        t0 = time.perf_counter()
        # a cold start: the condensed Newton first, IPOPT last (full model)
        result = self.solve_on_mesh(p, warm, widths, fallbacks, state, warm is not None if ipopt is None else ipopt)
        tried = [f"{self.mesh.intervals} intervals: {result.status}"]
        result, finer = self.refined(result)
        tried += finer
        if fallbacks and not result.success:
            if result.status == "not_periodic":      # past the cap, or a finer mesh did not converge
                z0 = result.orbit.Z[:, 0]
            elif state is not None or warm is not None:
                z0 = state if state is not None else warm.Z[:, 0]
            else:                                    # the cold seed's state
                z0 = self._seed(p)[0][1][:, 0]
            shot = self.shooting(p, z0, t0)
            tried.append(f"shooting: {shot.status}")
            result = shot if shot.success else result
        if fallbacks and not result.success and warm is None and self.structure.kind == "full":
            last = self.solve_on_mesh(p, None, widths, fallbacks, state, ipopt=True)
            tried.append(f"{self.mesh.intervals} intervals, IPOPT: {last.status}")
            result = last if last.success else result
        if len(tried) > 1:
            result = replace(result, solver={**result.solver, "meshes": tried,
                                             "total_time_s": time.perf_counter() - t0})
        return result

    def refined(self, result: OrbitResult) -> tuple[OrbitResult, list[str]]:
        """An orbit that converges but misses x(0) (`not_periodic`), or verifies with an energy balance
        error above the energy tolerance (an under-resolved mesh too), re-solved on meshes twice, four
        times, ... as fine (adapted to it, warm-started; without the slow fallbacks of a cold solve) up
        to `max_intervals`, until one verifies within both; the best result, and what each mesh gave."""
        solver, tried = self, []
        while self.needs_finer_mesh(result) and 2 * solver.mesh.intervals <= self.max_intervals:
            solver = solver.finer
            fine = solver.solve_on_mesh(result.orbit.p, result.orbit, fallbacks=False, ipopt=False)
            tried.append(f"{solver.mesh.intervals} intervals: {fine.status}")
            if fine.status == "not_converged" or (result.success and not fine.success):
                break
            result = fine
        if result.status == "not_periodic":
            result = replace(result, message=result.message.replace(
                "refine the mesh (discretization.intervals)",
                f"meshes up to discretization.max_intervals ({self.max_intervals}) missed it: raise it"))
        return result, tried

    def needs_finer_mesh(self, result: OrbitResult) -> bool:
        """Whether an orbit calls for a finer mesh (`refined`)."""
        return result.status == "not_periodic" or (
            result.success and abs(result.energy_balance_error) > self.verification.energy_tolerance)

    @property
    def finer(self) -> OrbitSolver:
        """The solver of this model on a mesh twice as fine (built on first use)."""
        if self._finer is None:
            self._finer = OrbitSolver(self.structure, replace(self.mesh, intervals=2 * self.mesh.intervals),
                                      self.verification, self._ipopt, self.use_newton, self.max_intervals)
        return self._finer

    def shooting(self, p: np.ndarray, z0: np.ndarray, t0: float | None = None, settle: bool = True,
                 jacobian: np.ndarray | None = None, quick_floquet: bool = False) -> OrbitResult:
        """The orbit by shooting from z0 (`shooting.shoot`, `settle`; `jacobian`: the chord method on a
        nearby orbit's monodromy; `quick_floquet`), sampled by CVODES at the nodes of this mesh adapted
        to it, with its cycle means from CVODES's quadratures."""
        t0 = time.perf_counter() if t0 is None else t0
        start = time.perf_counter()
        shot = shoot(self.shooting_integrator, p, z0, self._seed_integrator, settle, SHAPE_SAMPLES,
                     self._shooting_integrators, jacobian=jacobian, quick_floquet=quick_floquet)
        info = {"method": "shooting", "status": shot.message, "iterations": shot.iterations,
                "solve_time_s": 0.0, "start": f"{shot.cycles} CVODES cycles, then Newton on the cycle map",
                "mesh": "adapted (sampled by CVODES)", "attempts": [], "total_time_s": 0.0}
        z = shot.state
        if shot.success:
            try:
                phases, zs, means = shot.dense or self.shooting_integrator.dense_means(z, p, SHAPE_SAMPLES)[:3]
                h = adapted_widths(self.model, (phases, zs), p, self.mesh.intervals)
                Z = self.shooting_integrator.states_at(z, p, self.mesh.node_phases(h))
            except RuntimeError:
                shot = replace(shot, success=False, message="CVODES failed sampling the shooting orbit")
        if not shot.success:
            h = self.mesh.uniform()
            Z = np.repeat(np.asarray(z, dtype=float)[:, None], self.mesh.nodes, axis=1)
            means = None
        info["solve_time_s"] = time.perf_counter() - start
        info["total_time_s"] = time.perf_counter() - t0
        return self.result_of(Orbit(Z, h, p), info, converged=shot.success, means=means,
                              solver_message=f"{shot.message} (shooting)",
                              checked=(shot.residual, shot.monodromy) if shot.success else None)

    def solve_on_mesh(self, p: np.ndarray, warm: Orbit | None = None, widths: np.ndarray | None = None,
                      fallbacks: bool = True, state: np.ndarray | None = None, ipopt: bool = True,
                      reseed: bool = True) -> OrbitResult:
        """The verified periodic orbit at parameters p on this solver's mesh (its widths chosen here).

        With `warm` (a previous orbit), on its mesh (or on `widths`): condensed
        Newton from the orbit itself, on its event mesh (full model) and then on
        the mesh itself, kept if its orbit verifies. Otherwise,
        for the full model Newton and then IPOPT start from a seed re-simulated
        from the orbit's x(0) at the new parameters (at WARM_RESEED_TOLERANCE,
        kept if its orbit verifies, then at SEED_TOLERANCE); with `fallbacks`, then
        IPOPT from the orbit itself (a short budget), then from the seed on the
        perturbed meshes. For the decoupled model IPOPT starts from the orbit
        itself. Without `warm`: the robust start of the module docstring (or, with `state`,
        from STATE_SEED_CYCLES CVODES cycles from that state). On the
        meshes tried from a seed, an orbit that converges but does not verify is
        followed by IPOPT on the same mesh (after Newton) and by the next mesh.
        `ipopt` False: the full model by the condensed Newton alone (IPOPT runs 10-100 times
        longer). `reseed` False: a warm start without the re-simulated seeds.
        """
        p = np.asarray(p, dtype=float)
        ipopt = ipopt or self.structure.kind != "full" or not self.use_newton
        t0 = time.perf_counter()
        attempts: list[tuple[str, SolveStats]] = []
        if warm is not None:
            h = warm.widths if widths is None else np.asarray(widths, dtype=float)
            if h.size != self.mesh.intervals:            # a warm orbit on another mesh: one adapted to it
                h = self.widths_for(warm)
            name, seed = "warm mesh", None
            Z_warm = self.interpolate(warm, h)
            # first on the event mesh of the previous orbit's contacts (events.py), the contacts' phases
            # solved for; then on the previous mesh itself
            aligned = align(self.mesh, Z_warm, h, warm.p) if self.structure.kind == "full" else None
            tries = ([("event mesh (Newton)", aligned[0], aligned[1])] if aligned else []) + [("Newton", h, Z_warm)]
            tries = tries if self.use_newton else []
            for label, mesh, Z0 in tries:
                stats, h_new = self._newton_solve(p, mesh, Z0)
                attempts.append((label, stats))
                if stats.success:       # kept if it verifies
                    result = self._result(p, h_new, stats, self._info(
                        stats, attempts, "warm start (Newton)", "event mesh" if mesh is not h else name, t0))
                    if result.success:
                        return result
            h_warm, start = h, "warm start (Newton)"
            # the stiff lock: a seed re-simulated from the previous x(0) places the contact events
            # where they now are, which the previous orbit does not; first a quick one, kept if its
            # orbit verifies, then one at the cold seed's tolerance
            reseeding = self.structure.kind == "full" and reseed
            integrators = (self.reseed_integrator, self._seed_integrator) if reseeding else ()
            for integrator in integrators:
                seed = self.simulated_seed(p, warm.Z[:, 0], WARM_RESEED_CYCLES, integrator)
                if seed is None:
                    continue
                start = (f"warm start re-seeded by {WARM_RESEED_CYCLES} CVODES cycles "
                         f"(tolerance {integrator.tol:g})")
                meshes = [("warm mesh", h_warm)] if widths is not None else [
                    ("adapted", adapted_widths(self.model, seed, p, self.mesh.intervals)), ("warm mesh", h_warm)]
                stats, h, name, result = self._solve_on_meshes(p, seed, meshes, attempts, last_is_final=False,
                                                               newton=self.use_newton, report=(start, t0),
                                                               ipopt_meshes=None if ipopt else 0)
                if result is not None and (result.success or integrator is integrators[-1]):
                    return result
            if ipopt and (seed is None or (fallbacks and not stats.success)):   # quick budget if a fallback follows
                stats = self._solve_nlp(p, h, self.interpolate(warm, h), self.quick_nlp if seed else None)
                attempts.append(("warm", stats))
                start = "warm start"
            if ipopt and fallbacks and not stats.success and seed is not None:
                stats, h, name, _ = self._solve_on_meshes(p, seed, mesh_variants(self.mesh.intervals), attempts)
        else:
            seed = None if state is None else self.simulated_seed(p, state, STATE_SEED_CYCLES)
            start = f"{STATE_SEED_CYCLES} CVODES cycles from the given state"
            if seed is None:
                seed, start = self._seed(p)
            if widths is not None:
                variants = [("given", widths)]
            else:
                variants = mesh_variants(self.mesh.intervals)
                if self.structure.kind == "full":
                    variants.insert(0, ("adapted", adapted_widths(self.model, seed, p, self.mesh.intervals)))
            # the full model: with `ipopt`, IPOPT (quick) on the adapted mesh, Newton alone on the others
            full = self.structure.kind == "full"
            stats, h, name, result = self._solve_on_meshes(
                p, seed, variants, attempts, last_is_final=not full, newton=self.use_newton and full,
                report=(start, t0), ipopt_meshes=(1 if ipopt else 0) if full and self.use_newton else None)
            if result is not None:
                return result
        return self._result(p, h, stats, self._info(stats, attempts, start, name, t0))

    @staticmethod
    def _info(stats: SolveStats, attempts, start: str, mesh: str, t0: float) -> dict:
        """The solver statistics of a result (`OrbitResult.solver`)."""
        return {"method": "newton" if stats.status.startswith("Newton") else "ipopt", "status": stats.status,
                "iterations": sum(a.iterations for _, a in attempts),
                "solve_time_s": sum(a.time_s for _, a in attempts), "start": start, "mesh": mesh,
                "attempts": [f"{name}: {a.status} ({a.iterations} it)" for name, a in attempts],
                "total_time_s": time.perf_counter() - t0}

    def _solve_on_meshes(self, p, seed, meshes, attempts, last_is_final: bool = True, newton: bool = False,
                         report: tuple[str, float] | None = None, ipopt_meshes: int | None = None):
        """IPOPT from a sampled seed on each mesh in turn, until one converges; with `newton`,
        the condensed Newton from the seed first on each mesh. Returns (stats, widths, mesh name,
        result).

        With `report` = (start label, start time), a converged orbit is verified (its OrbitResult is
        the result) and counts only if it verifies: one that does not is followed by IPOPT on the same mesh (after Newton: the same
        equations can have several solutions near a seed, e.g. case A at 10.3 Hz) and then by the next
        mesh; if none verifies, the first converged orbit's result is returned. Without `report`,
        result is None. Every try but a final last one gets the quick budget. `ipopt_meshes`: IPOPT
        only on the first that many meshes (after them Newton alone; all if None)."""
        first = None
        for i, (name, h) in enumerate(meshes):
            final = last_is_final and i == len(meshes) - 1
            Z0 = self.on_mesh(seed, h)
            ipopt = ipopt_meshes is None or i < ipopt_meshes
            for solver in (("Newton", "IPOPT") if newton and ipopt else ("Newton",) if newton else ("IPOPT",)):
                if solver == "Newton":
                    stats, _ = self._newton_solve(p, h, Z0)
                    attempts.append((f"{name} (Newton)", stats))
                else:
                    stats = self._solve_nlp(p, h, Z0, None if final else self.quick_nlp)
                    attempts.append((name, stats))
                if not stats.success:
                    continue
                if report is None:
                    return stats, h, name, None
                result = self._result(p, h, stats, self._info(stats, attempts, report[0], name, report[1]))
                if result.success:
                    return stats, h, name, result
                first = first or (stats, h, name, result)
        return first or (stats, h, name, None)

    @property
    def quick_nlp(self) -> NLPSolver:
        """The same NLP with a short iteration budget (built on first use).

        With the stiff lock a solve from a good seed either converges within a
        few iterations or not at all; tries that have a fallback get this budget.
        """
        if self._quick is None:
            w, P, g, ipopt, options = self._nlp_args
            self._quick = NLPSolver(w, P, g, square=True, expand=False, name="orbit_quick", nlpsol_options=options,
                                    ipopt={**(ipopt or {}), "max_iter": min(
                                        QUICK_MAX_ITER, (ipopt or {}).get("max_iter", QUICK_MAX_ITER))})
        return self._quick

    @property
    def newton(self) -> PeriodicNewton:
        """Condensed Newton steps of the collocation equations (compiled on first use)."""
        if self._newton is None:
            self._newton = PeriodicNewton(self.model, self.mesh, "omega_e")
        return self._newton

    def correct_at(self, Z0: np.ndarray, p: np.ndarray, h, contacts: bool = True):
        """Newton on the collocation equations at fixed p from Z0 on the mesh h (widths, or an `Alignment`):
        its `NewtonResult`, and whether it converged (with `contacts`: its contacts still pinned, `consistent`)."""
        lam = self.newton.value(p)          # held: the row (0, 1) fixes d lambda = 0
        result = self.newton.correct(np.asarray(Z0, dtype=float), lam, p, h, (np.zeros(np.shape(Z0)), 1.0), lam,
                                     NEWTON_MAX_ITER, NEWTON_TOLERANCE, NEWTON_MAX_STEP)
        return result, result.status == "converged" and not (contacts and isinstance(result.h, Alignment)
                                                             and not consistent(result.h, self.mesh, result.Z, p))

    def _newton_solve(self, p, h, Z0) -> tuple[SolveStats, np.ndarray]:
        """Newton's method on the collocation equations at fixed parameters, from Z0, on the mesh h
        (widths, or an event mesh whose events move); returns its statistics and the final widths."""
        start = time.perf_counter()
        result, ok = self.correct_at(Z0, p, h, contacts=False)      # the solve's checks judge the contacts
        x = self.transcription.layout.pack({"Z": result.Z if ok else Z0})
        status = "Newton_" + result.status.capitalize()
        widths = (result.h if ok else h).widths if isinstance(h, Alignment) else h
        return SolveStats(ok, status, f"Newton: {status}", result.iterations, time.perf_counter() - start,
                          x, np.zeros(self.nlp.ng), np.zeros(self.nlp.nx)), widths

    # ------------------------------------------------------------------
    def _solve_nlp(self, p, h, Z0, nlp: NLPSolver | None = None) -> SolveStats:
        x0 = self.transcription.layout.pack({"Z": Z0})
        return (nlp or self.nlp).solve(x0, self.nlp_parameters.pack({"p": p, "h": h}))

    def widths_for(self, orbit: Orbit) -> np.ndarray:
        """Interval widths of this solver's mesh for an orbit: adapted to it (full model), else its own
        (uniform if it has another interval count)."""
        if self.structure.kind != "full":
            return orbit.widths if orbit.widths.size == self.mesh.intervals else self.mesh.uniform()
        phases = np.linspace(0, TWO_PI, SHAPE_SAMPLES, endpoint=False)
        return adapted_widths(self.model, (phases, self.mesh.interpolate(orbit.Z, orbit.widths, phases)), orbit.p,
                              self.mesh.intervals)

    def interpolate(self, orbit: Orbit, h) -> np.ndarray:
        """Node states of `orbit` on the mesh with widths h."""
        if np.array_equal(orbit.widths, h) and orbit.Z.shape[0] == self.model.nx:
            return orbit.Z
        return self.mesh.interpolate(orbit.Z, orbit.widths, self.mesh.node_phases(h))

    def _seed(self, p) -> tuple[tuple[np.ndarray, np.ndarray], str]:
        """A seed cycle (phases, scaled states) from the problem alone (module docstring); the last
        one is kept (a solve's fallbacks start from it again)."""
        key = np.asarray(p, dtype=float).tobytes()
        if self._last_seed is None or self._last_seed[0] != key:
            self._last_seed = (key, self._new_seed(p))
        return self._last_seed[1]

    def _new_seed(self, p) -> tuple[tuple[np.ndarray, np.ndarray], str]:
        phases = np.linspace(0, TWO_PI, SHAPE_SAMPLES, endpoint=False)
        theta, dtheta = harmonic_balance(self.model, p)
        flap = np.real(theta * np.exp(1j * phases)), np.real(dtheta * np.exp(1j * phases))
        if self.structure.kind == "decoupled":
            return (phases, np.vstack(flap)), "harmonic balance"
        theta_r_star = np.pi / 2 - PARAM_LAYOUT.unpack(p)["alpha_star"]
        z0 = np.array([flap[0][0], -theta_r_star * np.sign(flap[1][0] or 1.0), flap[1][0], 0.0])
        seed = self.simulated_seed(p, z0, SEED_CYCLES)
        if seed is not None:
            return seed, "harmonic balance + CVODES cycles"
        theta_r = -theta_r_star * np.tanh(3 * flap[1] / max(abs(dtheta), 1e-12))
        return (phases, np.vstack([flap[0], theta_r, flap[1], np.gradient(theta_r, phases)])), \
            "harmonic balance (simulated seed failed)"

    def simulated_seed(self, p, z0, max_cycles: int, integrator: CycleIntegrator | None = None):
        """The last of up to `max_cycles` CVODES cycles from z0 (stopping once the cycle map
        moves the state by less than SEED_CHANGE), sampled; None if integration fails.
        `integrator`: default the seed's (SEED_TOLERANCE)."""
        integrator = integrator or self._seed_integrator
        z = np.asarray(z0, dtype=float)
        try:
            for _ in range(max_cycles):
                z_next, _ = integrator.cycle(z, p)
                converged = np.linalg.norm(z_next - z) < SEED_CHANGE
                z = z_next
                if converged:
                    break
            phases, zs, _ = integrator.dense(z, p, SHAPE_SAMPLES)
        except RuntimeError:
            return None
        return phases, zs

    def on_mesh(self, seed, h) -> np.ndarray:
        """Node states of a sampled seed cycle on the mesh with widths h."""
        phases, zs = seed
        tau = self.mesh.node_phases(h)
        return np.array([np.interp(tau, phases, row, period=TWO_PI) for row in zs])

    def _result(self, p, h, stats: SolveStats, info: dict) -> OrbitResult:
        Z = self.transcription.layout.unpack(stats.x)["Z"]
        solver_message = f"{stats.message} after {stats.iterations} iterations ({info['start']})"
        return self.result_of(Orbit(Z, h, p), info, converged=stats.success, solver_message=solver_message)

    def result_of(self, orbit: Orbit, info: dict, converged: bool = True, solver_message: str = "",
                  multipliers: np.ndarray | None = None, means: dict | None = None,
                  checked: tuple[float, np.ndarray] | None = None,
                  monodromy: np.ndarray | None = None) -> OrbitResult:
        """Metrics and verification of a collocated orbit (docs/model.md §6).

        With `multipliers` (e.g. of the collocation monodromy) the CVODES
        verification is skipped: the result has status `unverified`, no
        periodicity residual, and stability from the given multipliers.
        `means`: the cycle means (as `cvodes.QUADRATURES`) where they are known better than
        by the mesh's quadrature (a sampled orbit). `checked`: (periodicity residual, monodromy) of
        that same CVODES check, where it was done already (shooting). `monodromy`: the orbit's, known
        already (the collocation monodromy of an event mesh, its contacts following x(0)): CVODES then
        integrates the cycle alone. An orbit that did not converge is not re-integrated.
        """
        info = dict(info)
        Z, p = orbit.Z, orbit.p
        q = PARAM_LAYOUT.unpack(p)
        omega = float(q["omega_e"])
        frequency = float(f"{omega / TWO_PI:.12g}")      # Hz, free of the 2 pi round trip
        if means is None:
            # outputs at the collocation points (one SIMD loop, 0.8 ms on 1200 x 3; the transcription's
            # MX graph took 15 ms) and the scheme's quadrature
            y_nodes = self.model.along("outputs", Z[:, self.mesh.collocation_columns],
                                       self.mesh.collocation_phases(orbit.widths), p)
            weights = self.mesh.quadrature(orbit.widths)
            means = {name: float(y_nodes[OUTPUT_NAMES.index(name)] @ weights)
                     for name in ("lift", "aero_power", "damping_power", "input_power")}
            means["abs_drag"] = float(np.abs(y_nodes[OUTPUT_NAMES.index("drag")]) @ weights)

        dense_phase = np.linspace(0, TWO_PI, SHAPE_SAMPLES, endpoint=False)
        x_dense, _ = self.sample(orbit, dense_phase)
        derived = self.model.derived_values(p)
        metrics = orbit_metrics(dense_phase, x_dense, means, rho=float(q["rho"]),
                                S_2=derived["S_2"], frequency_hz=frequency)
        energy = (means["input_power"] - means["aero_power"] - means["damping_power"]) / max(
            abs(means["input_power"]), 1e-300)

        z0 = Z[:, 0]
        initial_state = self.model.full_state(z0[:, None], self.model.outputs(z0, 0.0, p).full(), omega).ravel()
        tol = self.verification
        if multipliers is not None:
            stable = bool(np.all(np.abs(multipliers) < 1))
            return OrbitResult(converged, "unverified" if converged else "not_converged",
                               "not verified by CVODES (collocation multipliers)" if converged else solver_message,
                               frequency, initial_state, metrics, np.asarray(multipliers), stable, float("nan"),
                               float(energy), orbit, info)
        if not converged:
            residual, multipliers = float("nan"), np.full(self.model.nx, np.nan + 0j)
        elif checked is not None:
            residual, multipliers = float(checked[0]), np.linalg.eigvals(checked[1])
        elif monodromy is not None:
            try:
                residual = float(np.linalg.norm(self.integrator.cycle(z0, p)[0] - z0))
            except RuntimeError as err:
                residual = float("inf")
                info["verification_error"] = str(err)
            multipliers = np.linalg.eigvals(monodromy)
        else:
            try:
                self.integrator.variational             # built here, not in a thread
                (zf, _), monodromy = concurrently(lambda: self.integrator.cycle(z0, p),
                                                  lambda: self.integrator.monodromy(z0, p))
                residual = float(np.linalg.norm(zf - z0))
                multipliers = np.linalg.eigvals(monodromy)
            except RuntimeError as err:
                residual, multipliers = float("inf"), np.full(self.model.nx, np.nan + 0j)
                info["verification_error"] = str(err)
        stable = bool(np.all(np.abs(multipliers) < 1))
        if not converged:
            status, success = "not_converged", False
            message = (f"{solver_message}; collocation and shooting on the cycle map failed: solve a nearby "
                       "problem and continue from it (study sweep), or try discretization.intervals")
        elif not np.isfinite(residual):
            status, success = "verification_failed", False
            message = f"CVODES could not re-integrate the orbit: {info.get('verification_error')}"
        elif residual > tol.periodicity_tolerance:
            status, success = "not_periodic", False
            message = (f"collocation converged but the re-integrated cycle misses x(0) by {residual:.2e} "
                       f"> periodicity_tolerance {tol.periodicity_tolerance:g}; refine the mesh "
                       "(discretization.intervals)")
        else:
            status, success = "verified", True
            message = f"periodic orbit verified (residual {residual:.1e}, {'stable' if stable else 'unstable'})"
        if success and abs(energy) > tol.energy_tolerance:
            message += f"; energy balance error {energy:.1e} exceeds energy_tolerance {tol.energy_tolerance:g}"
        return OrbitResult(success, status, message, frequency, initial_state, metrics, multipliers,
                           stable, residual, float(energy), orbit, info)

    def sample(self, orbit: Orbit, phases: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Unscaled full state (4 x n) and outputs (ny x n) of an orbit at the given phases."""
        z = self.mesh.interpolate(orbit.Z, orbit.widths, phases)
        y = self.model.along("outputs", z, phases, orbit.p)
        omega = float(PARAM_LAYOUT.unpack(orbit.p)["omega_e"])
        return self.model.full_state(z, y, omega), y

    def samples(self, result: OrbitResult, count: int) -> dict[str, np.ndarray]:
        """The `samples` block of a result: t, states, lift and drag at `count` uniform times."""
        phases = np.linspace(0, TWO_PI, count)
        x, y = self.sample(result.orbit, phases)
        omega = TWO_PI * result.frequency_hz
        return {"t": phases / omega, "theta_f": x[0], "theta_r": x[1], "dtheta_f": x[2], "dtheta_r": x[3],
                "lift_N": y[OUTPUT_NAMES.index("lift")], "drag_N": y[OUTPUT_NAMES.index("drag")],
                "theta_e": y[OUTPUT_NAMES.index("theta_e")]}


__all__ = ["OrbitSolver", "OrbitResult", "Orbit", "VerificationOptions", "harmonic_balance", "mesh_variants"]
