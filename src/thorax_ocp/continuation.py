"""Pseudo-arclength continuation of collocated periodic orbits in one scalar parameter.

The unknowns are the node states Z of the collocation equations g(Z, lambda) = 0
of `collocation` (MODEL.md §6: x(T) = x(0)) and the continuation parameter
lambda, a scalar model parameter in file units (p[i] = factor * lambda). One
equation closes the system, the pseudo-arclength condition

    <t, u - (u_prev + ds t)>_W = 0,    u = (Z, lambda),

with `t` the unit tangent of the branch at the previous point and W the
weights of `BranchMetric`. Turning points (folds) are passed in either
direction: lambda is an unknown like the states.

Newton's method solves it by condensation, as in AUTO: on every interval the
d stage states are eliminated (a batch of small dense solves), which leaves
each interval's discrete variational map z_{k+1} = M_k z_k + ...; chaining
them reduces the Newton step to one (nx + 1) x (nx + 1) system. The product of
the M_k is the monodromy matrix of the discrete orbit, so every point's
Floquet multipliers come with its last Newton step, and so does the tangent.

The interval linearization runs as one SIMD loop over the intervals
(`native.Batched`; for second-order models the stage velocities are eliminated
first, `_stage_solve`), the chain and the condensed step as a small C file
(`native.library`); both are cached on disk, compiled once per machine.

Special points are located by the secant method along the arclength on their
test functions: folds (the tangent's lambda component), period doubling
(det(M + I)), Neimark-Sacker (the bialternate product prod_{i<j}(mu_i mu_j - 1)
with a complex pair on the unit circle) and branch points (det(M - I) without a
fold).
"""
from __future__ import annotations

import ctypes
import time
from dataclasses import dataclass, field
from typing import Callable

import casadi as ca
import numpy as np

from .collocation import Mesh, interval_symbols
from .model import PARAM_LAYOUT, ThoraxModel
from .native import Batched, library, pointer

SPECIAL_KINDS = ("fold", "period_doubling", "neimark_sacker", "branch_point")
LOCATE_ITERATIONS = 12          # secant iterations locating a special point
QUADRATIC_CONTRACTION = 0.1    # Newton's convergence test trusts the quadratic model below this contraction
UNIT_CIRCLE_TOLERANCE = 0.05    # |mu| of a Neimark-Sacker pair at its located point, within this of 1
@dataclass(frozen=True)
class Linearization:
    """Condensed Newton system of the collocation equations at one (Z, lambda)."""

    columns: np.ndarray     # the interval kernel's outputs, (nx^2 + 2 nx + nx d (nx+2)) x N: per interval
                            # vec(M), vec(forcing), vec(stages per unit (start, lambda, Newton residual))
    G: np.ndarray           # (N+1) x nx x (nx+2): interval starts per unit (dz0, dlambda, Newton residual)

    @property
    def monodromy(self) -> np.ndarray:
        """d z_N / d z_0 of the discrete orbit (the product of the interval maps)."""
        nx = self.G.shape[1]
        return self.G[-1, :, :nx]

    def stages(self) -> np.ndarray:
        """N x nx*d x (nx+2): stage states per unit (start change, dlambda, Newton residual)."""
        nx, N = self.G.shape[1], self.columns.shape[1]
        return self.columns[nx * nx + 2 * nx:].reshape(nx + 2, -1, N).transpose(2, 1, 0)


# the chain of interval maps and the condensed Newton step, in C (numpy when no compiler works);
# `columns` as in Linearization (row-major rows x N), G row-major (N+1) x nx x (nx+2)
_CONDENSED_C = r"""
#include <math.h>
#include <string.h>
void chain(long N, long nx, const double* col, double* G) {
  long w = nx + 2, a = nx * nx;
  memset(G, 0, sizeof(double) * nx * w);
  for (long r = 0; r < nx; ++r) G[r * w + r] = 1.0;
  for (long k = 0; k < N; ++k) {
    const double* g = G + k * nx * w;
    double* next = G + (k + 1) * nx * w;
    for (long r = 0; r < nx; ++r)
      for (long c = 0; c < w; ++c) {
        double acc = c >= nx ? col[(a + (c - nx) * nx + r) * N + k] : 0.0;
        for (long j = 0; j < nx; ++j) acc += col[(j * nx + r) * N + k] * g[j * w + c];
        next[r * w + c] = acc;
      }
  }
}
/* m right-hand sides (flag_i, r_i); dZ: m x nodes x nx; returns 1 if the cycle system is singular */
int step(long N, long nx, long d, const double* col, const double* G, const double* rowZ, double row_lam,
         long m, const double* flag, const double* rhs, double* dZ, double* dlam) {
  long w = nx + 2, n1 = nx + 1, ns = nx * d, b = nx * nx + 2 * nx;
  double row[w], A[n1 * n1], B[n1 * m], e[nx], start[nx];
  memset(row, 0, sizeof row);
  for (long k = 0; k < N; ++k) {
    const double* rz = rowZ + nx * k * (d + 1);
    const double* g = G + k * nx * w;
    for (long x = 0; x < nx; ++x) {
      double acc = rz[x];
      for (long s = 0; s < ns; ++s) acc += col[(b + x * ns + s) * N + k] * rz[nx + s];
      e[x] = acc;
    }
    for (long c = 0; c < w; ++c)
      for (long x = 0; x < nx; ++x) row[c] += e[x] * g[x * w + c];
    for (long s = 0; s < ns; ++s) {
      row[nx] += rz[nx + s] * col[(b + nx * ns + s) * N + k];
      row[nx + 1] += rz[nx + s] * col[(b + (nx + 1) * ns + s) * N + k];
    }
  }
  row[nx] += row_lam;
  const double* gN = G + N * nx * w;
  for (long r = 0; r < nx; ++r) {
    for (long c = 0; c < n1; ++c) A[r * n1 + c] = gN[r * w + c] - (r == c);
    for (long i = 0; i < m; ++i) B[r * m + i] = -gN[r * w + nx + 1] * flag[i];
  }
  for (long c = 0; c < n1; ++c) A[nx * n1 + c] = row[c];
  for (long i = 0; i < m; ++i) B[nx * m + i] = rhs[i] - row[nx + 1] * flag[i];
  for (long c = 0; c < n1; ++c) {          /* Gaussian elimination, partial pivoting */
    long p = c;
    for (long r = c + 1; r < n1; ++r) if (fabs(A[r * n1 + c]) > fabs(A[p * n1 + c])) p = r;
    if (!(fabs(A[p * n1 + c]) > 0.0) || !isfinite(A[p * n1 + c])) return 1;
    if (p != c) {
      for (long j = 0; j < n1; ++j) { double t = A[c * n1 + j]; A[c * n1 + j] = A[p * n1 + j]; A[p * n1 + j] = t; }
      for (long i = 0; i < m; ++i) { double t = B[c * m + i]; B[c * m + i] = B[p * m + i]; B[p * m + i] = t; }
    }
    for (long r = c + 1; r < n1; ++r) {
      double f = A[r * n1 + c] / A[c * n1 + c];
      for (long j = c; j < n1; ++j) A[r * n1 + j] -= f * A[c * n1 + j];
      for (long i = 0; i < m; ++i) B[r * m + i] -= f * B[c * m + i];
    }
  }
  for (long c = n1 - 1; c >= 0; --c)
    for (long i = 0; i < m; ++i) {
      double acc = B[c * m + i];
      for (long j = c + 1; j < n1; ++j) acc -= A[c * n1 + j] * B[j * m + i];
      B[c * m + i] = acc / A[c * n1 + c];
    }
  for (long i = 0; i < m; ++i) {
    double dl = B[nx * m + i], f = flag[i];
    double* out = dZ + i * N * (d + 1) * nx;
    dlam[i] = dl;
    for (long k = 0; k < N; ++k) {
      const double* g = G + k * nx * w;
      for (long x = 0; x < nx; ++x) {
        double acc = g[x * w + nx] * dl + g[x * w + nx + 1] * f;
        for (long c = 0; c < nx; ++c) acc += g[x * w + c] * B[c * m + i];
        start[x] = acc;
        out[k * (d + 1) * nx + x] = acc;
      }
      for (long s = 0; s < ns; ++s) {
        double acc = col[(b + nx * ns + s) * N + k] * dl + col[(b + (nx + 1) * ns + s) * N + k] * f;
        for (long c = 0; c < nx; ++c) acc += col[(b + c * ns + s) * N + k] * start[c];
        out[(k * (d + 1) + 1) * nx + s] = acc;
      }
    }
  }
  return 0;
}
"""


class PeriodicNewton:
    """Newton steps of the periodic collocation equations with one free model parameter.

    `parameter` is a name of `model.PARAMETERS`; lambda is in the caller's
    units, p[parameter] = factor * lambda. Per interval one SX function
    evaluates the residuals and Jacobian and eliminates the stages, as one SIMD
    loop over the intervals (`native.Batched`); C code chains the interval maps
    around the cycle and solves the condensed system. `jit`: True requires the
    compiler, None uses it when it works (else CasADi's virtual machine and
    numpy), False never.
    """

    def __init__(self, model: ThoraxModel, mesh: Mesh, parameter: str, factor: float = 1.0,
                 jit: bool | None = None):
        self.model, self.mesh = model, mesh
        self.index, self.factor = PARAM_LAYOUT.index(parameter), float(factor)
        nx, N, d = model.nx, mesh.intervals, mesh.degree
        _, D, _ = mesh.coefficients
        Zk, hk, tk, pk, _, coll = interval_symbols(model, mesh)
        z_next, dp = ca.SX.sym("z_next", nx), ca.SX.sym("dp", PARAM_LAYOUT.size)
        rc = ca.vec(coll)
        J = ca.jacobian(rc, ca.vec(Zk))
        # stages per unit start change, per unit lambda, and the Newton correction
        sol = -_stage_solve(model, J[:, nx:], ca.horzcat(J[:, :nx], ca.jtimes(rc, pk, dp), rc), hk, d)
        DS = ca.DM(np.hstack([D[j] * np.eye(nx) for j in range(1, d + 1)]))
        continuity = z_next - ca.mtimes(Zk, ca.DM(D))
        M = D[0] * ca.DM.eye(nx) + ca.mtimes(DS, sol[:, :nx])
        forcing = ca.horzcat(ca.mtimes(DS, sol[:, nx]), ca.mtimes(DS, sol[:, nx + 1]) - continuity)
        column = ca.vertcat(ca.vec(M), ca.vec(forcing), ca.vec(sol))
        # one SIMD loop over the intervals (p and dp shared by all)
        self._interval = Batched("interval_newton", [Zk, z_next, hk, tk, pk, dp], [column], shared=(4, 5), jit=jit)
        # the chain G_{k+1} = M_k G_k + [0 | forcing_k] and the condensed step
        self._c = library("condensed", _CONDENSED_C, jit)
        self._dp = np.zeros(PARAM_LAYOUT.size)
        self._dp[self.index] = self.factor
        self._next = np.array([((k + 1) % N) * (d + 1) for k in range(N)])

    def parameters(self, p: np.ndarray, lam: float) -> np.ndarray:
        """The model parameter vector p with the continuation parameter set to lambda."""
        q = np.array(p, dtype=float)
        q[self.index] = self.factor * lam
        return q

    def value(self, p: np.ndarray) -> float:
        """lambda of a model parameter vector."""
        return float(p[self.index]) / self.factor

    def linearize(self, Z: np.ndarray, p: np.ndarray, h: np.ndarray, dp: np.ndarray | None = None) -> Linearization:
        """The condensed system at (Z, p); lambda moves the parameters along `dp` (default: the
        continuation parameter, dp = factor e_parameter)."""
        nx, N, d = self.model.nx, self.mesh.intervals, self.mesh.degree
        starts = np.concatenate([[0.0], np.cumsum(h)[:-1]])
        dp = self._dp if dp is None else dp
        (cols,) = self._interval(Z.reshape(nx, N, d + 1).transpose(2, 0, 1).reshape((d + 1) * nx, N),
                                 Z[:, self._next], h[None, :], starts[None, :], p, dp)
        cols = np.ascontiguousarray(cols, dtype=float)
        G = np.empty((N + 1, nx, nx + 2))
        if self._c is not None:
            self._c.chain(ctypes.c_long(N), ctypes.c_long(nx), pointer(cols), pointer(G))
        else:
            a = nx * nx
            M = cols[:a].T.reshape(N, nx, nx).transpose(0, 2, 1)
            F = cols[a:a + 2 * nx].T.reshape(N, 2, nx).transpose(0, 2, 1)
            G[0] = np.hstack([np.eye(nx), np.zeros((nx, 2))])
            for k in range(N):
                G[k + 1] = M[k] @ G[k]
                G[k + 1, :, nx:] += F[k]
        return Linearization(cols, G)

    def correct(self, Z, lam, p, h, row, target, max_iterations: int, tolerance: float, max_step: float = 1.0):
        """Newton on g(Z, lambda) = 0 and <row, u> = target from (Z, lam); row = (row_Z, row_lam).

        Returns (status, Z, lam, linearization, iterations); status is `converged`
        (no correction larger than `tolerance`, or, once Newton contracts quadratically,
        a next correction |du_k|^3 / |du_k-1|^2 predicted below it), `diverged` (a
        correction larger than `max_step`, not finite, or a singular system) or
        `max_iterations`."""
        row_Z, row_lam = row
        lin, previous = None, None
        for it in range(1, max_iterations + 1):
            lin = self.linearize(Z, self.parameters(p, lam), h)
            arc = float(np.sum(row_Z * Z)) + row_lam * lam - target
            try:
                ((dZ, dlam),) = self.solve(lin, row_Z, row_lam, [(True, -arc)])
            except np.linalg.LinAlgError:           # a singular cycle map (or a non-finite one)
                return "diverged", Z, lam, lin, it
            size = max(float(np.abs(dZ).max()), abs(dlam))
            if not np.isfinite(size) or size > max_step:
                return "diverged", Z, lam, lin, it
            Z, lam = Z + dZ, lam + dlam
            if size < tolerance or (previous is not None and size < QUADRATIC_CONTRACTION * previous
                                    and size ** 3 < tolerance * previous ** 2):
                return "converged", Z, lam, lin, it
            previous = size
        return "max_iterations", Z, lam, lin, max_iterations

    def sensitivities(self, Z: np.ndarray, p: np.ndarray, h: np.ndarray, directions):
        """dZ/dt of the orbit Z(p + t dp) at t = 0 for each direction dp of the model parameters
        (implicit-function theorem on the collocation equations; Z must solve them at p), and the
        orbit's monodromy (the same linearization)."""
        zero, out, lin = np.zeros_like(Z), [], None
        for dp in directions:
            lin = self.linearize(Z, p, h, dp)
            out.append(self.solve(lin, zero, 1.0, [(False, 1.0)])[0][0])
        return out, (lin if lin is not None else self.linearize(Z, p, h)).monodromy

    def solve(self, lin: Linearization, row_Z: np.ndarray, row_lam: float,
              rhs: list[tuple[bool, float]]) -> list[tuple[np.ndarray, float]]:
        """Solutions (dZ, dlambda) of the linearized equations plus one row
        <row, du> = r, for each (newton, r) in `rhs`: newton=True includes the
        residuals of the equations (a Newton step), False makes them zero (a
        tangent)."""
        nx, N, d = self.model.nx, self.mesh.intervals, self.mesh.degree
        flags = np.array([1.0 if newton else 0.0 for newton, _ in rhs])
        values = np.array([r for _, r in rhs], dtype=float)
        if self._c is not None:
            dZ, dlam = np.empty((len(rhs), N * (d + 1), nx)), np.empty(len(rhs))
            row = np.asfortranarray(row_Z, dtype=float)        # referenced until the call returns
            if self._c.step(ctypes.c_long(N), ctypes.c_long(nx), ctypes.c_long(d), pointer(lin.columns),
                            pointer(lin.G), pointer(row),
                            ctypes.c_double(row_lam), ctypes.c_long(len(rhs)), pointer(flags), pointer(values),
                            pointer(dZ), pointer(dlam)):
                raise np.linalg.LinAlgError("singular cycle system")
            return [(dZ[i].T, float(dlam[i])) for i in range(len(rhs))]
        G, stages = lin.G, lin.stages()
        X, v, y = stages[:, :, :nx], stages[:, :, nx], stages[:, :, nx + 1]
        rows = row_Z.reshape(nx, N, d + 1).transpose(1, 2, 0)
        r_start, r_stage = rows[:, 0, :], rows[:, 1:, :].reshape(N, d * nx)
        e = r_start + np.einsum("kab,ka->kb", X, r_stage)
        row = np.einsum("kx,kxc->c", e, G[:N])            # coefficients of (dz0, dlambda, residual)
        row[nx] += float(np.sum(r_stage * v)) + row_lam
        row[nx + 1] += float(np.sum(r_stage * y))
        A = np.empty((nx + 1, nx + 1))
        A[:nx, :nx] = G[N, :, :nx] - np.eye(nx)
        A[:nx, nx] = G[N, :, nx]
        A[nx] = row[:nx + 1]
        B = np.empty((nx + 1, len(rhs)))
        B[:nx] = -np.outer(G[N, :, nx + 1], flags)
        B[nx] = values - row[nx + 1] * flags
        sol = np.linalg.solve(A, B)
        out = []
        for i, flag in enumerate(flags):
            dz0, dlam = sol[:nx, i], sol[nx, i]
            starts = G[:N, :, :nx] @ dz0 + G[:N, :, nx] * dlam + G[:N, :, nx + 1] * flag
            stage = np.einsum("kab,kb->ka", X, starts) + v * dlam + y * flag
            dZ = np.concatenate([starts[:, None, :], stage.reshape(N, d, nx)], axis=1)
            out.append((dZ.transpose(2, 0, 1).reshape(nx, N * (d + 1)), float(dlam)))
        return out


def _stage_solve(model: ThoraxModel, A, B, h, degree: int):
    """A^{-1} B for the stage Jacobian A of one interval (rows and columns stage by stage, nx
    each). A second-order model (dz[:m] = z[m:], the velocities) has position rows
    [C_q | -h I]: the stage velocities are eliminated and a system half the size remains,
    (h E + F C_q) x_q = h b_v + F b_q, x_v = (C_q x_q - b_q) / h."""
    nx = model.nx
    m = nx // 2
    z, tau, p = ca.SX.sym("z", nx), ca.SX.sym("tau"), ca.SX.sym("p", PARAM_LAYOUT.size)
    dz = model.rhs(z, tau, p)
    if nx % 2 or not all(ca.is_equal(dz[i], z[m + i]) for i in range(m)):
        return ca.solve(A, B)
    q = [j * nx + i for j in range(degree) for i in range(m)]
    v = [j * nx + i for j in range(degree) for i in range(m, nx)]
    Cq, E, F = A[q, q], A[v, q], A[v, v]
    bq, bv = B[q, :], B[v, :]
    xq = ca.solve(h * E + ca.mtimes(F, Cq), h * bv + ca.mtimes(F, bq))
    x = ca.SX.zeros(A.shape[0], B.shape[1])
    x[q, :] = xq
    x[v, :] = (ca.mtimes(Cq, xq) - bq) / h
    return x


@dataclass(frozen=True)
class BranchMetric:
    """The arclength norm, in parameter units: ||du||^2 = dlambda^2 + scale^2 * (mean over
    nodes of |dz|^2): a unit change of the scaled state weighs as much as `scale`."""

    nodes: int
    scale: float

    def inner(self, Z1, l1, Z2, l2) -> float:
        return l1 * l2 + self.scale ** 2 * float(np.sum(Z1 * Z2)) / self.nodes

    def normalized(self, Z, lam) -> tuple[np.ndarray, float]:
        n = np.sqrt(self.inner(Z, lam, Z, lam))
        return Z / n, lam / n

    def row(self, Z, lam) -> tuple[np.ndarray, float]:
        """The coefficients of <(Z, lam), .> as a row of the linear system."""
        return Z * (self.scale ** 2 / self.nodes), lam


@dataclass(frozen=True)
class ContinuationSettings:
    """Range and step control of a continuation, in the parameter's file units."""

    start: float
    stop: float
    step: float = 0.05              # initial arclength step (BranchMetric: parameter units)
    min_step: float = 1e-5
    max_step: float = 0.5           # largest arclength step
    max_points: int = 500
    tolerance: float = 1e-9         # Newton: largest correction of a scaled state or of lambda
    max_iterations: int = 7
    target_iterations: int = 4      # Newton iterations per step: the step grows below, shrinks above
    scale: float | None = None      # lambda scale of the arclength norm; default |stop - start| / 10


@dataclass(frozen=True)
class BranchPoint:
    parameter: float                # lambda, file units
    Z: np.ndarray = field(repr=False)
    widths: np.ndarray = field(repr=False)
    p: np.ndarray = field(repr=False)
    tangent: tuple = field(repr=False)      # (tZ, tlambda), unit in BranchMetric
    multipliers: np.ndarray = field(repr=False)     # of the discrete orbit (collocation monodromy)
    iterations: int = 0
    arclength: float = 0.0


@dataclass(frozen=True)
class SpecialPoint:
    kind: str                       # one of SPECIAL_KINDS
    index: int                      # it lies between branch points index - 1 and index
    point: BranchPoint
    located: bool                   # the test function was driven to zero (else interpolated)
    stepped_over: bool = False      # a fold that `fold_check` rejected: the branch jumps past it


@dataclass(frozen=True)
class Branch:
    """Outcome of a continuation; a failure is a result with `success=False`."""

    success: bool
    status: str                     # complete | left_range | step_too_small | max_points | start_failed
    message: str
    points: tuple
    special_points: tuple
    stats: dict = field(default_factory=dict)


def _test_values(point: BranchPoint) -> dict[str, float]:
    mu = point.multipliers
    pairs = [mu[i] * mu[j] - 1 for i in range(mu.size) for j in range(i + 1, mu.size)]
    return {"fold": float(point.tangent[1]),
            "period_doubling": float(np.real(np.prod(mu + 1))),
            "neimark_sacker": float(np.real(np.prod(pairs))),
            "branch_point": float(np.real(np.prod(mu - 1)))}


def _sorted_multipliers(M: np.ndarray) -> np.ndarray:
    mu = np.linalg.eigvals(M)
    return mu[np.argsort(-np.abs(mu))]


class ContinuationTracer:
    """Traces a branch of periodic orbits with `PeriodicNewton` (build once, trace many)."""

    def __init__(self, newton: PeriodicNewton):
        self.newton = newton
        self.evaluations = 0

    # ------------------------------------------------------------------
    def correct(self, Z, lam, p, h, row, target, settings: ContinuationSettings):
        """Newton on g = 0 and <row, u> = target from (Z, lam). Returns
        (Z, lam, linearization, iterations) or None if it does not converge."""
        status, Z, lam, lin, it = self.newton.correct(Z, lam, p, h, row, target, settings.max_iterations,
                                                      settings.tolerance)
        self.evaluations += it
        return (Z, lam, lin, it) if status == "converged" else None

    def point(self, Z, lam, p, h, lin, previous_tangent, metric: BranchMetric, iterations, arclength):
        """A branch point with its tangent (oriented along `previous_tangent`) and multipliers."""
        tZ, tl = previous_tangent
        ((dZ, dl),) = self.newton.solve(lin, *metric.row(tZ, tl), [(False, 1.0)])
        dZ, dl = metric.normalized(dZ, dl)
        if metric.inner(dZ, dl, tZ, tl) < 0:
            dZ, dl = -dZ, -dl
        return BranchPoint(float(lam), Z, h, self.newton.parameters(p, lam), (dZ, dl),
                           _sorted_multipliers(lin.monodromy), iterations, arclength)

    def step_from(self, point: BranchPoint, ds: float, metric: BranchMetric, settings: ContinuationSettings):
        """The branch point at arclength ds along the tangent from `point`, or None."""
        tZ, tl = point.tangent
        Zp, lp = point.Z + ds * tZ, point.parameter + ds * tl
        row = metric.row(tZ, tl)
        target = float(np.sum(row[0] * Zp)) + row[1] * lp
        out = self.correct(Zp, lp, point.p, point.widths, row, target, settings)
        if out is None:
            return None
        Z, lam, lin, it = out
        return self.point(Z, lam, point.p, point.widths, lin, point.tangent, metric, it, point.arclength + ds)

    # ------------------------------------------------------------------
    def trace(self, Z0: np.ndarray, p0: np.ndarray, h: np.ndarray, settings: ContinuationSettings,
              progress: Callable[[BranchPoint], None] | None = None,
              fold_check: Callable[[BranchPoint], bool] | None = None,
              jump_seed: Callable[[BranchPoint, float], np.ndarray | None] | None = None) -> Branch:
        """The branch from the converged orbit Z0 at p0 (lambda = settings.start) to the end of the range.

        `fold_check(fold)` judges each fold as it is met (located first): False
        marks it as not genuine (e.g. a discretization artifact that an
        independent check does not confirm). The tracer then steps over it:
        the orbit is corrected at a parameter value beyond the fold (natural
        parameter, toward `stop`, at growing distances up to max_step), from the
        node states `jump_seed(point, lambda)` (e.g. time-marched there: where a
        slow sweep lands) or else from the last point's, and the branch goes on
        toward `stop`; the fold is reported with `stepped_over`.
        """
        t0 = time.perf_counter()
        self.evaluations = 0
        direction = 1.0 if settings.stop >= settings.start else -1.0
        lo, hi = sorted((settings.start, settings.stop))
        scale = settings.scale or abs(settings.stop - settings.start) / 10 or 1.0
        metric = BranchMetric(self.newton.mesh.nodes, scale)
        lam0 = settings.start
        fixed = (np.zeros_like(Z0), 1.0)
        out = self.correct(Z0, lam0, p0, h, fixed, lam0, settings)
        if out is None:
            return Branch(False, "start_failed", "Newton did not converge on the starting orbit", (), (),
                          self._stats(t0, 0))
        Z, lam, lin, it = out
        first = self.point(Z, lam, p0, h, lin, (np.zeros_like(Z0), direction), metric, it, 0.0)
        points = [first]
        if progress:
            progress(first)
        ds, rejected, stepped, folds = settings.step, 0, [], {}
        status, message = "max_points", f"stopped after max_points = {settings.max_points} points"
        while len(points) < settings.max_points:
            current = points[-1]
            new = self.step_from(current, ds, metric, settings)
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
            points.append(new)
            if progress:
                progress(new)
            ds = min(ds * _step_factor(new.iterations, settings.target_iterations), settings.max_step)
        special = self._special_points(points, metric, settings, folds) + stepped
        special.sort(key=lambda sp: sp.index)
        return Branch(status == "complete", status, message, tuple(points), tuple(special),
                      {**self._stats(t0, rejected), "folds_stepped_over": len(stepped)})

    def _step_over(self, point: BranchPoint, sign, ds, lo, hi, settings, metric, jump_seed) -> BranchPoint | None:
        """The orbit beyond a fold met after `point`, toward the end of the range (`sign`):
        corrected from jump_seed's (or point's) states at parameter distances ds, 2 ds, ...
        up to max_step."""
        distance = ds
        while True:
            lam = min(max(point.parameter + sign * distance, lo), hi)
            Z0 = jump_seed(point, lam) if jump_seed else None
            Z0 = point.Z if Z0 is None else Z0
            out = self.correct(Z0, lam, point.p, point.widths, (np.zeros_like(Z0), 1.0), lam, settings)
            if out is not None:
                Z, lam, lin, it = out
                return self.point(Z, lam, point.p, point.widths, lin, (np.zeros_like(Z), sign), metric, it,
                                  point.arclength + distance)
            if distance >= settings.max_step or lam in (lo, hi):
                return None
            distance = min(2 * distance, settings.max_step)

    def _at(self, point: BranchPoint, lam: float, metric, settings) -> BranchPoint | None:
        """The orbit at parameter value lam, corrected from `point` (natural parameter)."""
        tZ, tl = point.tangent
        ds = (lam - point.parameter) / tl if tl else 0.0
        Zp = point.Z + ds * tZ
        out = self.correct(Zp, lam, point.p, point.widths, (np.zeros_like(Zp), 1.0), lam, settings)
        if out is None:
            return None
        Z, lam, lin, it = out
        return self.point(Z, lam, point.p, point.widths, lin, point.tangent, metric, it, point.arclength + ds)

    def _stats(self, t0, rejected) -> dict:
        return {"time_s": time.perf_counter() - t0, "jacobian_evaluations": self.evaluations,
                "rejected_steps": rejected}

    # ------------------------------------------------------------------
    def _special_points(self, points, metric, settings, folds: dict) -> list[SpecialPoint]:
        """Special points between consecutive branch points; `folds` holds folds already
        located during the trace (by the index of the point after them)."""
        found = []
        values = [_test_values(pt) for pt in points]
        for i in range(1, len(points)):
            a, b = values[i - 1], values[i]
            fold = a["fold"] * b["fold"] < 0
            for kind in SPECIAL_KINDS:
                if a[kind] * b[kind] >= 0 or (kind == "branch_point" and fold):
                    continue
                if kind == "fold" and i in folds:
                    located = folds[i]
                else:
                    located = self._locate(points[i - 1], points[i], kind, metric, settings)
                if located is None:
                    found.append(SpecialPoint(kind, i, points[i], False))
                    continue
                if kind == "neimark_sacker" and not _on_unit_circle(located.multipliers):
                    continue            # a real pair with mu_i mu_j = 1 (neutral saddle), not a bifurcation
                found.append(SpecialPoint(kind, i, located, True))
        return found

    def _locate(self, a: BranchPoint, b: BranchPoint, kind, metric, settings) -> BranchPoint | None:
        """Zero of the test function between a and b by the Illinois (regula falsi) method."""
        s_lo, s_hi = 0.0, b.arclength - a.arclength
        f_lo, f_hi = _test_values(a)[kind], _test_values(b)[kind]
        best, side = None, 0
        for _ in range(LOCATE_ITERATIONS):
            s = (s_lo * f_hi - s_hi * f_lo) / (f_hi - f_lo)
            pt = self.step_from(a, s, metric, settings)
            if pt is None:
                return best
            best = pt
            f = _test_values(pt)[kind]
            if abs(s_hi - s_lo) < 1e-6 * max(1.0, abs(s_hi)) or f == 0:
                break
            if f * f_hi < 0:
                s_lo, f_lo = s, f
                if side == -1:
                    f_hi *= 0.5
                side = -1
            else:
                s_hi, f_hi = s, f
                if side == 1:
                    f_lo *= 0.5
                side = 1
        return best


def _step_factor(iterations: int, target: int) -> float:
    if iterations < target:
        return 1.3
    return 1.0 if iterations == target else 0.6


def _on_unit_circle(mu: np.ndarray) -> bool:
    complex_pair = [m for m in mu if abs(m.imag) > 1e-8 and abs(abs(m) - 1) < UNIT_CIRCLE_TOLERANCE]
    return len(complex_pair) >= 2


__all__ = ["PeriodicNewton", "ContinuationTracer", "ContinuationSettings", "Branch", "BranchPoint",
           "SpecialPoint", "BranchMetric", "SPECIAL_KINDS"]
