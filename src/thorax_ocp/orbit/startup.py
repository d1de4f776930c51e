"""The mechanism's start-up: the march from rest, and which periodic orbit it reaches (docs/model.md §6).

A forced oscillator with a hardening spring and a stiff lock can have several
stable periodic orbits at one drive. The orbit a built mechanism runs is the one
its start-up reaches: the march from rest (theta = dtheta = 0 at t = 0) by CVODES,
cycle after cycle. `march_from_rest` runs it and says whether it ends on a given
orbit (`startup` of a result); `reached_orbit` makes the orbit study report the
orbit start-up reaches, with any other it solved under `coexisting_orbits`.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from thorax_ocp.orbit.cvodes import CycleIntegrator
from thorax_ocp.orbit.results import OrbitResult
from thorax_ocp.orbit.solver import OrbitSolver

STARTUP_TOLERANCE = 1e-8        # CVODES tolerance of the march (100x below STARTUP_CHANGE: the noise)
STARTUP_CHANGE = 1e-6           # the march has settled once a cycle moves the scaled state by less
STARTUP_CYCLES = 600            # cycles of start-up at most
ATTRACTION = 10.0               # the march ends on an orbit within this many periodicity residuals of x(0),
MATCH = 1e-4                    # or within this (scaled state): CVODES at STARTUP_TOLERANCE and the orbit's
                                # own verification at 1e-10 place a paper-lock orbit 1e-6-1e-5 apart


@dataclass(frozen=True)
class Startup:
    """The march from rest: the cycles it took, the state it ended at, and whether that is on the
    orbit it was compared with (`attracting`). `periodic`: it settled on a period-1 steady state."""

    attracting: bool
    periodic: bool
    cycles: int
    state: np.ndarray           # scaled state at the end of the march
    change: float               # how far its last cycle moved the state
    distance: float             # from the compared orbit's x(0) (inf without one)

    def block(self) -> dict:
        """The `startup` mapping of an orbit block."""
        return {"attracting": self.attracting, "cycles": self.cycles}


def march_from_rest(integrator: CycleIntegrator, p: np.ndarray, target: np.ndarray | None = None,
                    residual: float = 0.0, z0: np.ndarray | None = None,
                    max_cycles: int | None = None, settle: float = STARTUP_CHANGE) -> Startup:
    """Cycles from rest (or z0) until the state is within max(ATTRACTION x residual, MATCH)
    of `target` (an orbit's scaled x(0)) and a cycle moves it by no more, or until it settles
    elsewhere (a cycle moves it by less than `settle`), or for `max_cycles` (default STARTUP_CYCLES)."""
    max_cycles = STARTUP_CYCLES if max_cycles is None else max_cycles
    z = np.zeros(integrator.model.nx) if z0 is None else np.asarray(z0, dtype=float)
    threshold = max(ATTRACTION * residual, MATCH)
    change = distance = np.inf
    for n in range(1, max_cycles + 1):
        try:
            z_next, _ = integrator.cycle(z, p)
        except RuntimeError:
            return Startup(False, False, n, z, np.inf, np.inf)
        change, z = float(np.linalg.norm(z_next - z)), z_next
        if not np.all(np.isfinite(z)):
            return Startup(False, False, n, z, np.inf, np.inf)
        if target is not None:
            distance = float(np.linalg.norm(z - target))
            if distance < threshold and change < threshold:
                return Startup(True, True, n, z, change, distance)
        if change < settle:
            return Startup(False, True, n, z, change, distance)
    return Startup(False, False, max_cycles, z, change, distance)


def startup_of(solver: OrbitSolver, result: OrbitResult, integrator: CycleIntegrator | None = None) -> Startup:
    """The start-up march compared with a solved orbit (with nothing, if it failed); `integrator`:
    the solver's at STARTUP_TOLERANCE (made here if None)."""
    integrator = integrator or solver.integrator.with_tolerance(STARTUP_TOLERANCE)
    ok = result.status == "verified"
    return march_from_rest(integrator, result.orbit.p, result.orbit.Z[:, 0] if ok else None,
                           result.periodicity_residual if ok else 0.0)


def reached_orbit(solver: OrbitSolver, p: np.ndarray,
                  result: OrbitResult) -> tuple[OrbitResult, Startup, list[OrbitResult]]:
    """The orbit start-up reaches, its start-up, and the other orbits solved (`coexisting_orbits`).

    Where start-up ends on `result`, that is the orbit. Where it settles elsewhere, the orbit there
    is solved from the march's last state; `result` is a coexisting orbit if it is distinct: stable
    and a march from its own x(0) does not end on the reached one, or unstable and apart from it."""
    integrator = solver.integrator.with_tolerance(STARTUP_TOLERANCE)
    march = startup_of(solver, result, integrator)
    if march.attracting:
        return result, march, []
    if not march.periodic:
        note = (f"start-up from rest reaches no period-1 orbit within {march.cycles} cycles (its last cycle "
                f"moved the state by {march.change:.1e}): the mechanism may run a subharmonic, quasi-periodic "
                "or chaotic motion; this orbit is " + ("stable" if result.stable else "unstable"))
        return replace(result, message=f"{result.message}; {note}"), march, []
    reached = solver.solve(p, state=march.state)
    found = reached.status == "verified" and march_from_rest(
        integrator, p, reached.orbit.Z[:, 0], reached.periodicity_residual, z0=march.state, max_cycles=1).attracting
    if not found:
        note = (f"start-up from rest settles in {march.cycles} cycles on a period-1 state that is not this "
                f"orbit, and its orbit could not be solved there ({reached.message})")
        return replace(result, message=f"{result.message}; {note}"), march, []
    startup = replace(march, attracting=True, distance=float(np.linalg.norm(march.state - reached.orbit.Z[:, 0])))
    coexisting = []
    if result.status == "verified":
        threshold = max(ATTRACTION * (reached.periodicity_residual + result.periodicity_residual), MATCH)
        if result.stable:
            back = march_from_rest(integrator, p, reached.orbit.Z[:, 0], reached.periodicity_residual,
                                   z0=result.orbit.Z[:, 0])
            distinct = not back.attracting
        else:
            distinct = float(np.linalg.norm(result.orbit.Z[:, 0] - reached.orbit.Z[:, 0])) > threshold
        coexisting = [result] if distinct else []
    message = reached.message
    if coexisting:
        others = ", ".join(f"{'stable' if o.stable else 'unstable'} with stroke amplitude "
                           f"{np.degrees(o.metrics['stroke_amplitude']):.2f} deg" for o in coexisting)
        message += (f"; several periodic orbits coexist: start-up from rest reaches this one "
                    f"({'stable' if reached.stable else 'unstable'}, stroke amplitude "
                    f"{np.degrees(reached.metrics['stroke_amplitude']):.2f} deg) in {march.cycles} cycles; "
                    f"also {others} (coexisting_orbits)")
    return replace(reached, message=message), startup, coexisting


__all__ = ["Startup", "march_from_rest", "startup_of", "reached_orbit", "STARTUP_TOLERANCE", "ATTRACTION"]
