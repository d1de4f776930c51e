"""Periodic orbits by shooting on the CVODES cycle map `z(2 pi) = Phi(z(0))` (docs/model.md §6).

`shoot` is the fallback of `orbit.solver.OrbitSolver` where the collocation equations do
not converge on any mesh up to the cap. The paper's lock form jumps by K_r3 theta_r*
within eps_theta of the stop (docs/model.md §4): each contact is a stiff impact that
lasts about 1e-3 of the cycle, and Newton's method and IPOPT on the collocation
equations stall even from the exact orbit (their steps carry nodes deep into the
saturated switch, where the wall's stiffness vanishes from the Jacobian). CVODES's error
control resolves each impact in time. From a seed state the map is iterated until it
moves the state by less than SHOOT_MARCH_CHANGE (stable orbits attract; the lock's
orbits have multipliers of 0.1-0.5), then Newton's method `z <- z - (M - I)^-1 (Phi(z) -
z)` (M the monodromy from the variational equations) converges to the fixed point.

`shot_sensitivities` differentiates a shot orbit along parameter directions, for studies that need
derivatives (fits, co-designs): the implicit-function theorem on the fixed point, with the cycle's
sensitivities to z(0) and to the parameters from CVODES.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from thorax_ocp.kernels.machine_code import concurrently
from thorax_ocp.orbit.cvodes import CycleIntegrator

SHOOT_MARCH_CYCLES = 60         # cycles marched at most before Newton's method takes over
SHOOT_MARCH_CHANGE = 1e-4       # ... or once the cycle map moves the state by less
SHOOT_MAX_ITER = 8              # Newton iterations on the cycle map
SHOOT_COARSE = ((1e-7, 3e-2), (1e-8, 3e-4))    # (CVODES tolerance, miss): Newton's iterations integrate
                                # the cycle map at the tolerance while the last miss is above the miss (the
                                # map's own error there is 30 times smaller; paper lock: 0.07 s and 0.13 s a
                                # cycle with the monodromy, 0.23 s at the tolerance of the check, 1e-10)
SHOOT_DENSE_BELOW = 3e-4        # below the last of them, at the check's tolerance, with the dense output and
                                # the means (Newton's iterations there miss by 2-7 times the square of the
                                # miss before: the iterate converges)
STROKE_SAMPLES = 4000          # dense samples of a cycle where the stroke's extremes are found
QUICK_FLOQUET_BELOW = 0.9       # `quick_floquet`: the default variational tolerance's multipliers (1-2 % off
                                # on the paper lock) decide stability below this modulus
SHOOT_CHECK_TOLERANCE = 1e-10   # CVODES tolerance of the converged orbit's cycle map at the loosest (`OrbitSolver`)
SHOOT_TOLERANCE = 5e-6          # converged when the cycle map misses the state by less (CVODES's own
                                # round-off at 1e-10 is 1e-8-1e-7 on the paper lock; the monodromy's error at
                                # 1e-8 makes Newton's method converge linearly below 1e-4, by about 1e-2 an
                                # iteration; the verification's default periodicity tolerance is 1e-2)


@dataclass(frozen=True)
class Shot:
    """Outcome of `shoot`: the fixed point z (scaled state at tau = 0) if `success`."""

    success: bool
    message: str
    state: np.ndarray
    residual: float             # ||Phi(z) - z||
    cycles: int                 # cycles marched
    iterations: int             # Newton iterations
    monodromy: np.ndarray | None = None     # dPhi/dz at z (the CVODES check of the orbit, done here)
    dense: tuple | None = None      # (phases, states, cycle means) of `CycleIntegrator.dense_means` at z


def shoot(integrator: CycleIntegrator, p: np.ndarray, z0: np.ndarray,
          march: CycleIntegrator | None = None, settle: bool = True, samples: int | None = None,
          coarse: tuple = (), floquet: bool = True, jacobian: np.ndarray | None = None,
          quick_floquet: bool = False) -> Shot:
    """The periodic orbit through the fixed point of the cycle map near the orbit reached from z0;
    `march`: the integrator of the march (default `integrator`, that of Newton's method and of the
    converged orbit). `coarse`: (integrator, miss) pairs, loosest first, for Newton's iterations
    while the last miss is above the miss (`SHOOT_COARSE`). Without `settle`, Newton's method starts
    from z0 itself (extrapolated along a branch of orbits), with no march, and stops where the miss
    grows. With `samples` (a number of uniform phases, or the phases: `CycleIntegrator.dense_means`),
    the cycle map is integrated with the dense output and the means (`Shot.dense`, which the orbit
    needs) where it should converge, and with `floquet` the monodromy
    there by `CycleIntegrator.precise` (`Shot.monodromy`: the orbit's Floquet multipliers). With
    `jacobian` (a nearby orbit's monodromy), Newton's method is the chord method on it: no variational
    equations are integrated but, with `floquet`, the converged orbit's; without `floquet`, `Shot.monodromy`
    is that matrix. `quick_floquet`: the orbit's monodromy at the variational equations' default tolerance
    where every multiplier lies below QUICK_FLOQUET_BELOW, by `CycleIntegrator.precise` only nearer the
    unit circle."""
    z = np.asarray(z0, dtype=float)
    cycles, change = 0, np.inf
    try:
        for cycles in range(1, SHOOT_MARCH_CYCLES + 1 if settle else 1):
            z_next, _ = (march or integrator).cycle(z, p)
            change = float(np.linalg.norm(z_next - z))
            z = z_next
            if change < SHOOT_MARCH_CHANGE or not np.all(np.isfinite(z)):
                break
        # one level of the ladder at a time, never back: a coarser level's miss is off by its own error.
        # The dense output only from a miss measured at the top
        ladder, top = [coarser for coarser, _ in coarse] + [integrator], len(coarse)
        residual, monodromy, last, dense = np.inf, None, change, None       # last: the march's last move
        level = next((i for i, (_, miss) in enumerate(coarse) if last > miss), top)
        for iteration in range(SHOOT_MAX_ITER + 1):
            before = level
            if iteration and level < top and not last > coarse[level][1]:
                level += 1
            at = ladder[level]
            dense_stage = samples is not None and level == before == top and iteration and last < SHOOT_DENSE_BELOW
            if jacobian is not None and not (dense_stage and floquet):
                monodromy = jacobian
                *dense, z_next = integrator.dense_means(z, p, samples) if dense_stage else (at.cycle(z, p)[0],)
            elif dense_stage:
                integrator.variational                  # built here, not in a thread
                if floquet:
                    integrator.precise().variational
                (*dense, z_next), monodromy = concurrently(
                    lambda: integrator.dense_means(z, p, samples),
                    lambda: _floquet(integrator, z, p, quick_floquet) if floquet else integrator.monodromy(z, p))
            else:
                (z_next, _), monodromy = concurrently(lambda: at.cycle(z, p), lambda: at.monodromy(z, p))
            r = z_next - z
            residual = float(np.linalg.norm(r))
            if residual < SHOOT_TOLERANCE and at is integrator or iteration == SHOOT_MAX_ITER \
                    or not (settle or residual < last or level != before):
                break
            last = residual
            z = z - np.linalg.solve(monodromy - np.eye(z.size), r)
    except (RuntimeError, np.linalg.LinAlgError) as err:
        return Shot(False, f"shooting failed: {err}", z, np.inf, cycles, 0)
    if residual < SHOOT_TOLERANCE and at is integrator:
        if jacobian is not None and floquet and monodromy is jacobian:     # converged before the dense stage
            monodromy = _floquet(integrator, z, p, quick_floquet)
        return Shot(True, "cycle map converged", z, residual, cycles, iteration, monodromy,
                    tuple(dense) if dense else None)
    return Shot(False, f"Newton's method on the cycle map stalled at {residual:.1e}", z, residual, cycles, iteration)


def _floquet(integrator: CycleIntegrator, z: np.ndarray, p: np.ndarray, quick: bool) -> np.ndarray:
    """The monodromy whose eigenvalues are the orbit's Floquet multipliers (`shoot`, `quick_floquet`)."""
    if quick:
        monodromy = integrator.monodromy(z, p)
        if np.max(np.abs(np.linalg.eigvals(monodromy))) < QUICK_FLOQUET_BELOW:
            return monodromy
    return integrator.precise().monodromy(z, p)


def shooting_lanes(integrator: CycleIntegrator, n: int) -> tuple[list, list]:
    """n lanes for shooting in threads: the integrator and n - 1 copies with CVODES memories of their own,
    and each lane's `coarse` ladder (`SHOOT_COARSE`)."""
    lanes = [integrator] + [integrator.copy() for _ in range(n - 1)]
    return lanes, [tuple((lane.with_tolerance(tol), miss) for tol, miss in SHOOT_COARSE) for lane in lanes]


@dataclass(frozen=True)
class ShotSensitivities:
    """First-order sensitivities of a shot orbit along k parameter directions (the columns of dp/ds)."""

    state: np.ndarray           # dz*/ds (nx x k): the fixed point's
    monodromy: np.ndarray       # dPhi/dz at the fixed point
    means: dict                 # name of QUADRATURES -> (cycle mean, d/ds (k))
    stroke_amplitude: tuple     # (half the range of theta_f over the cycle (rad), d/ds (k))


def shot_sensitivities(integrator: CycleIntegrator, z: np.ndarray, p: np.ndarray, directions: np.ndarray,
                       samples: int = STROKE_SAMPLES) -> ShotSensitivities:
    """The derivatives of a shot orbit (z: the cycle map's fixed point at p) along the parameter
    directions: the implicit-function theorem on z* = Phi(z*, p(s)) gives dz*/ds = (I - M)^-1 dPhi/ds,
    and every quantity of the cycle from z* moves by d/dz0 dz*/ds + d/ds (CVODES forward sensitivities,
    `CycleIntegrator.parametric`, one integration with the dense output). The stroke amplitude's
    derivative is that of theta_f at the extremes of its `samples`-point dense cycle (an extreme does not
    move to first order)."""
    grid = np.linspace(0.0, 2 * np.pi, samples + 1)[1:-1]      # one integration: the dense cycle and 2 pi
    out = integrator.parametric(z, p, directions, grid)
    monodromy, dphi = out["dz0"][-1], out["ds"][-1]
    dz = np.linalg.solve(np.eye(z.size) - monodromy, dphi)
    theta = np.concatenate([[z[0]], out["z"][0, :-1]])          # theta_f at 0 and at every grid phase

    def theta_f(i):             # value and derivative along s of theta_f at sample i of the cycle from z*
        if i == 0:
            return z[0], dz[0]
        return theta[i], out["dz0"][i - 1][0] @ dz + out["ds"][i - 1][0]

    extremes = (int(np.argmax(theta)), int(np.argmin(theta)))
    (high, d_high), (low, d_low) = theta_f(extremes[0]), theta_f(extremes[1])
    means = {name: (value, d_z0 @ dz + d_s) for name, (value, d_z0, d_s) in out["means"].items()}
    return ShotSensitivities(dz, monodromy, means, (0.5 * (high - low), 0.5 * (d_high - d_low)))


__all__ = ["Shot", "shoot", "shooting_lanes", "ShotSensitivities", "shot_sensitivities"]
