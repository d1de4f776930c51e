"""Pseudo-arclength continuation of collocated periodic orbits in one scalar parameter.

The unknowns are the node states Z of the collocation equations g(Z, lambda) = 0
of `collocation` (docs/model.md §6: x(T) = x(0)) and the continuation parameter
lambda, a scalar model parameter in file units (p[i] = factor * lambda). One
equation closes the system, the pseudo-arclength condition

    <t, u - (u_prev + ds t)>_W = 0,    u = (Z, lambda),

with `t` the unit tangent of the branch at the previous point and W the
weights of `BranchMetric`. Turning points (folds) are passed in either
direction: lambda is an unknown like the states. Newton starts from the
tangent predictor, bent by the curvature through the point before (where it
lies on the same mesh): u_prev + ds t + c ds^2, an O(ds^3) error.

Newton's method solves it by condensation, as in AUTO: on every interval the
d stage states are eliminated (a batch of small dense solves), which leaves
each interval's discrete variational map z_{k+1} = M_k z_k + ...; chaining
them reduces the Newton step to one (nx + 1) x (nx + 1) system. The product of
the M_k is the monodromy matrix of the discrete orbit, so every point's
Floquet multipliers come with its last Newton step, and so does the tangent.

For the full model the branch is traced on event meshes (`events`): the
lock's contact entries and exits are pinned to interval edges whose phases are
unknowns too, each held by its event condition (one more row of the condensed
system per event), so contacts do not move across the nodes. A point's event
mesh is renewed (the orbit moved onto a new one and corrected there) when a
contact appears or fades, or a segment has shrunk or grown by half.

The interval linearization runs as one SIMD loop over the intervals
(`native.Batched`; for second-order models the stage velocities are eliminated
first, `_stage_solve`), the chain and the condensed step as the packaged C
file csrc/condensed.c (`native.packaged_library`): the step's arclength row by the adjoint recursion
y_k = e_k + M_k^T y_{k+1}, its corrections rebuilt by the chain's recursion,
and a whole Newton iteration (loop, chain, step) one call; both are cached on
disk, compiled once per machine.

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
from typing import Callable, Iterable

import casadi as ca
import numpy as np

from .collocation import Mesh, interval_symbols
from .events import Alignment, align, consistent, stop_angle
from .model import PARAM_LAYOUT, ThoraxModel
from .native import PARALLEL_FLAGS, VECTOR_FLAGS, Batched, packaged_library, pointer

SPECIAL_KINDS = ("fold", "period_doubling", "neimark_sacker", "branch_point")
LOCATE_ITERATIONS = 12          # secant iterations locating a special point
LOCATE_TOLERANCE = 1e-3         # located once its test function is this fraction of the smaller at the ends
QUADRATIC_CONTRACTION = 0.1    # Newton's convergence test trusts the quadratic model below this contraction
STALL_SIZE, STALL_CONTRACTION = 0.03, 0.7   # the tracer's corrector has stalled once two corrections in a row
                                # below STALL_SIZE shrink by less than STALL_CONTRACTION (it creeps: e.g. on a grazing
                                # contact; measured on cases A and B: no converging corrector does this, the stalled
                                # ones failed after up to 10 iterations; the branches are unchanged)
UNIT_CIRCLE_TOLERANCE = 0.05    # |mu| of a Neimark-Sacker pair at its located point, within this of 1
@dataclass(frozen=True)
class Linearization:
    """Condensed Newton system of the collocation equations at one (Z, lambda, event phases)."""

    columns: np.ndarray     # the interval kernel's outputs, (nx^2 + 4 nx + nx d (nx+4)) x N: per interval
                            # vec(M), vec(forcing per unit (lambda, h_k, t_k, Newton residual)) and
                            # vec(stages per unit (start, lambda, h_k, t_k, Newton residual))
    G: np.ndarray           # (N+1) x nx x (nx+ne+2): interval starts per unit (dz0, dlambda, de, residual)
    coupling: tuple         # EventMesh.coupling: (lo, hi, coef) per interval
    events: tuple           # (node interval, residual, d target / d lambda) per event (empty arrays: none)
    addresses: tuple = field(default=(), repr=False)    # for the C step: of columns, G, coupling, events and
                                                        # the events' components (arrays this object holds)

    @property
    def monodromy(self) -> np.ndarray:
        """d z_N / d z_0 of the discrete orbit: the product of the interval maps, and on an event
        mesh with the events' phases following z_0 (held by their event conditions), so that
        det(M - I) vanishes where the condensed system is singular."""
        nx = self.G.shape[1]
        M = self.G[-1, :, :nx]
        nodes = self.events[0]
        if nodes.size:
            E = self.G[nodes, 1, :]                 # the event conditions' rows (theta_r at the events)
            ev = slice(nx + 1, nx + 1 + nodes.size)
            M = M - self.G[-1, :, ev] @ np.linalg.solve(E[:, ev], E[:, :nx])
        return M

    def stages(self) -> np.ndarray:
        """N x nx*d x (nx+4): stage states per unit (start change, dlambda, dh, dt, Newton residual)."""
        nx, N = self.G.shape[1], self.columns.shape[1]
        return self.columns[nx * nx + 4 * nx:].reshape(nx + 4, -1, N).transpose(2, 1, 0)


_LONG, _INT, _DOUBLE, _PTR = ctypes.c_long, ctypes.c_int, ctypes.c_double, ctypes.c_void_p
# (restype, *argtypes) of csrc/condensed.c's functions; arrays by address (`native.pointer`)
_CONDENSED_SIGNATURES = {
    "condensed_chain": (None, _LONG, _LONG, _LONG, *[_PTR] * 5),
    "condensed_step": (_INT, *[_LONG] * 4, *[_PTR] * 10, _DOUBLE, _LONG, *[_PTR] * 5),
    "condensed_iterate": (_INT, *[_LONG] * 4, _PTR, _INT, *[_PTR] * 10, _DOUBLE, _PTR, _PTR, _DOUBLE, _DOUBLE,
                          *[_PTR] * 7),
}


class PeriodicNewton:
    """Newton steps of the periodic collocation equations with one free model parameter.

    `parameter` is a name of `model.PARAMETERS`; lambda is in the caller's
    units, p[parameter] = factor * lambda. Per interval one SX function
    evaluates the residuals and Jacobian and eliminates the stages, as one SIMD
    loop over the intervals (`native.Batched`); C code chains the interval maps
    around the cycle and solves the condensed system. On an event mesh
    (`events.Alignment`) the pinned events' phases are unknowns too, held by
    their event conditions. `jit`: True requires the compiler, None uses it when
    it works (else CasADi's virtual machine and numpy), False never.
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
        # stages per unit start change, lambda, width, start phase, and the Newton correction
        sol = -_stage_solve(model, J[:, nx:], ca.horzcat(J[:, :nx], ca.jtimes(rc, pk, dp), ca.jacobian(rc, hk),
                                                         ca.jacobian(rc, tk), rc), hk, d)
        DS = ca.DM(np.hstack([D[j] * np.eye(nx) for j in range(1, d + 1)]))
        continuity = z_next - ca.mtimes(Zk, ca.DM(D))
        M = D[0] * ca.DM.eye(nx) + ca.mtimes(DS, sol[:, :nx])
        forcing = ca.horzcat(ca.mtimes(DS, sol[:, nx:nx + 3]), ca.mtimes(DS, sol[:, nx + 3]) - continuity)
        column = ca.vertcat(ca.vec(M), ca.vec(forcing), ca.vec(sol))
        # one SIMD loop over the intervals (p and dp shared by all)
        self._interval = Batched("interval_newton_events", [Zk, z_next, hk, tk, pk, dp], [column], shared=(4, 5),
                                 jit=jit)
        # the chain G_{k+1} = M_k G_k + [0 | forcing_k] and the condensed step
        self._c = (packaged_library("condensed.c", _CONDENSED_SIGNATURES, None if jit is not False else False,
                                    PARALLEL_FLAGS)
                   or packaged_library("condensed.c", _CONDENSED_SIGNATURES, jit, VECTOR_FLAGS))
        self._dp = np.zeros(PARAM_LAYOUT.size)
        self._dp[self.index] = self.factor
        self._next = np.array([((k + 1) % N) * (d + 1) for k in range(N)])
        self._no_events = (np.full(N, -1, dtype=np.int64), np.full(N, -1, dtype=np.int64), np.zeros((N, 4)))
        self._components: dict[int, np.ndarray] = {}
        self._workspaces: dict[int, list] = {}

    def parameters(self, p: np.ndarray, lam: float) -> np.ndarray:
        """The model parameter vector p with the continuation parameter set to lambda."""
        q = np.array(p, dtype=float)
        q[self.index] = self.factor * lam
        return q

    def value(self, p: np.ndarray) -> float:
        """lambda of a model parameter vector."""
        return float(p[self.index]) / self.factor

    def linearize(self, Z: np.ndarray, p: np.ndarray, h: np.ndarray | Alignment,
                  dp: np.ndarray | None = None) -> Linearization:
        """The condensed system at (Z, p) on the mesh h (widths, or an event mesh whose event phases
        are then unknowns); lambda moves the parameters along `dp` (default: the continuation
        parameter, dp = factor e_parameter)."""
        nx, N, d = self.model.nx, self.mesh.intervals, self.mesh.degree
        dp = self._dp if dp is None else dp
        coupling, nodes, _, slopes = self._mesh_events(h, dp)
        events = (nodes, h.mesh.residuals(Z, p, d) if isinstance(h, Alignment) else np.zeros(0), slopes)
        h = h.widths if isinstance(h, Alignment) else h
        ne = nodes.size
        starts = np.concatenate([[0.0], np.cumsum(h)[:-1]])
        (cols,) = self._interval(Z.reshape(nx, N, d + 1).transpose(2, 0, 1).reshape((d + 1) * nx, N),
                                 Z[:, self._next], h[None, :], starts[None, :], p, dp)
        cols = np.ascontiguousarray(cols, dtype=float)
        if self._c is None:
            return Linearization(cols, _chain(cols, nx, ne, *coupling), coupling, events)
        G = np.empty((N + 1, nx, nx + ne + 2))
        lin = self._linearization(cols, G, coupling, events)
        self._c.condensed_chain(ctypes.c_long(N), ctypes.c_long(nx), ctypes.c_long(ne), lin.addresses[0],
                                *lin.addresses[2:5], lin.addresses[1])
        return lin

    def _linearization(self, cols, G, coupling, events) -> Linearization:
        """The Linearization of these arrays, with the addresses the C step reads (`addresses`)."""
        components = self._components.setdefault(events[0].size, np.ones(events[0].size, dtype=np.int64))  # theta_r
        nodes, residuals, slopes = events
        return Linearization(cols, G, coupling, events,
                             tuple(pointer(a) for a in (cols, G, *coupling, nodes, components, residuals, slopes)))

    def correct(self, Z, lam, p, h, row, target, max_iterations: int, tolerance: float, max_step: float = 1.0,
                stall: bool = False):
        """Newton on g(Z, lambda) = 0 and <row, u> = target from (Z, lam); row = (row_Z, row_lam);
        h: widths or an `Alignment` (its event phases solved for too). The linearization returned
        holds work space of the compiled path: valid until the corrector after the next one.

        Returns (status, Z, lam, h, linearization, iterations), h the mesh of Z; status
        is `converged` (no correction larger than `tolerance`, or, once Newton contracts
        quadratically, a next correction |du_k|^3 / |du_k-1|^2 predicted below it), `diverged`
        (a correction larger than `max_step`, not finite, or a singular system), `stalled`
        (with `stall`: see STALL_SIZE) or `max_iterations`."""
        row_Z, row_lam = row
        lin, previous, creeping = None, None, 0
        iterate = self._iteration(h, row_Z, row_lam)
        for it in range(1, max_iterations + 1):
            q = self.parameters(p, lam)
            arc = float(np.vdot(row_Z, Z)) + row_lam * lam - target
            try:
                if iterate is None:
                    lin = self.linearize(Z, q, h)
                    ((dZ, dlam, de),) = self.solve(lin, row_Z, row_lam, [(True, -arc)])
                else:
                    lin, (dZ, dlam, de) = iterate(Z, q, h, -arc)
            except np.linalg.LinAlgError:           # a singular cycle map (or a non-finite one)
                return "diverged", Z, lam, h, lin, it
            size = max(float(np.abs(dZ).max()), abs(dlam), float(np.abs(de).max(initial=0.0)))
            if not np.isfinite(size) or size > max_step:
                return "diverged", Z, lam, h, lin, it
            Z, lam = Z + dZ, lam + dlam
            if isinstance(h, Alignment):
                h = h.moved(de)
                if np.any(h.widths <= 0):
                    return "diverged", Z, lam, h, lin, it
            if size < tolerance or (previous is not None and size < QUADRATIC_CONTRACTION * previous
                                    and size ** 3 < tolerance * previous ** 2):
                return "converged", Z, lam, h, lin, it
            creeping = creeping + 1 if previous is not None and STALL_CONTRACTION * previous < size < STALL_SIZE else 0
            if stall and creeping == 2:
                return "stalled", Z, lam, h, lin, it
            previous = size
        return "max_iterations", Z, lam, h, lin, max_iterations

    def _workspace(self, ne: int) -> "_Workspace":
        """The next of the two work spaces for meshes with ne events (in turn: see `_Iteration`)."""
        ring = self._workspaces.setdefault(ne, [_Workspace(self, ne), _Workspace(self, ne)])
        ring.reverse()
        return ring[0]

    def _iteration(self, h, row_Z: np.ndarray, row_lam: float) -> "_Iteration | None":
        """`linearize` then `solve` of one Newton step as one C call, with the work space of one
        corrector on the mesh h; None without the compiled kernels."""
        if self._c is None or self._interval.address is None:
            return None
        return _Iteration(self, h, row_Z, row_lam)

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
              rhs: list[tuple[bool, float]]) -> list[tuple[np.ndarray, float, np.ndarray]]:
        """Solutions (dZ, dlambda, d event phases) of the linearized equations plus one row
        <row, du> = r, for each (newton, r) in `rhs`: newton=True includes the
        residuals of the equations (a Newton step), False makes them zero (a
        tangent)."""
        nx, N, d = self.model.nx, self.mesh.intervals, self.mesh.degree
        flags = np.array([1.0 if newton else 0.0 for newton, _ in rhs])
        values = np.array([r for _, r in rhs], dtype=float)
        if self._c is None:
            return _step(lin, nx, N, d, row_Z, row_lam, flags, values)
        ne = lin.events[0].size
        dZ, dlam, de = np.empty((len(rhs), nx, N * (d + 1))), np.empty(len(rhs)), np.empty((len(rhs), ne))
        row = np.ascontiguousarray(row_Z, dtype=float)     # referenced until the call returns
        _checked(self._c.condensed_step(ctypes.c_long(N), ctypes.c_long(nx), ctypes.c_long(d), ctypes.c_long(ne),
                                        *lin.addresses, pointer(row), ctypes.c_double(row_lam), ctypes.c_long(len(rhs)),
                                        pointer(flags), pointer(values), pointer(dZ), pointer(dlam), pointer(de)))
        return [(dZ[i], float(dlam[i]), de[i]) for i in range(len(rhs))]

    def _mesh_events(self, h, dp: np.ndarray) -> tuple:
        """(coupling, event nodes, stop signs, target slopes d(s theta_r*)/d lambda) of the mesh h."""
        if not isinstance(h, Alignment):
            return self._no_events, np.zeros(0, dtype=np.int64), np.zeros(0), np.zeros(0)
        signs = h.mesh.signs.astype(float)
        return (h.mesh.coupling, h.mesh.edges.astype(np.int64), signs,
                signs * -float(dp[PARAM_LAYOUT.index("alpha_star")]))


class _Workspace:
    """The arrays one corrector's C calls write (`_Iteration`): the kernel's inputs, its columns, the
    chain's G, the events' residuals and the corrections."""

    def __init__(self, newton: PeriodicNewton, ne: int):
        nx, N, d = newton.model.nx, newton.mesh.intervals, newton.mesh.degree
        self.work = np.empty(((d + 3) * nx + 2) * N)
        self.cols, self.G = np.empty((newton._interval.sizes_out[0], N)), np.empty((N + 1, nx, nx + ne + 2))
        self.residuals = np.empty(ne)
        self.dZ, self.dlam, self.de = np.empty((nx, N * (d + 1))), np.empty(1), np.empty(ne)


class _Iteration:
    """One Newton step of `PeriodicNewton.correct` as one C call (`condensed_iterate`: the interval
    kernel, the chain and the condensed step): `iteration(Z, p, mesh, rhs)` returns (linearization,
    (dZ, dlambda, d event phases)), arrays that the next call overwrites. Its work space is one of
    two that consecutive correctors take in turn (`PeriodicNewton._workspace`): a corrector's
    linearization stays valid through the next corrector. It holds every array whose address it
    passes."""

    def __init__(self, newton: PeriodicNewton, h, row_Z: np.ndarray, row_lam: float):
        nx, N, d = newton.model.nx, newton.mesh.intervals, newton.mesh.degree
        self.newton, self.dp = newton, newton._dp
        coupling, nodes, self.signs, slopes = newton._mesh_events(h, self.dp)
        ne = nodes.size
        self.space = ws = newton._workspace(ne)
        self.row = np.ascontiguousarray(row_Z, dtype=float)
        self.lin = newton._linearization(ws.cols, ws.G, coupling, (nodes, ws.residuals, slopes))
        self.head = (ctypes.c_long(N), ctypes.c_long(nx), ctypes.c_long(d), ctypes.c_long(ne),
                     ctypes.c_void_p(newton._interval.address), ctypes.c_int(newton._interval.threads(N)))
        self.events = (*self.lin.addresses[2:7], pointer(self.signs))
        self.arclength = (pointer(self.row), ctypes.c_double(row_lam))
        self.buffers = tuple(pointer(a) for a in (ws.work, ws.cols, ws.G, ws.residuals, ws.dZ, ws.dlam, ws.de))

    def __call__(self, Z: np.ndarray, p: np.ndarray, mesh, rhs: float):
        Z = np.ascontiguousarray(Z, dtype=float)
        widths = np.ascontiguousarray(mesh.widths if isinstance(mesh, Alignment) else mesh, dtype=float)
        _checked(self.newton._c.condensed_iterate(
            *self.head, pointer(Z), pointer(widths), pointer(p), pointer(self.dp), *self.events,
            ctypes.c_double(stop_angle(p)), self.lin.addresses[-1], *self.arclength, ctypes.c_double(rhs),
            *self.buffers))
        ws = self.space
        return self.lin, (ws.dZ, float(ws.dlam[0]), ws.de)


def _checked(code: int) -> None:
    """Raises for a nonzero return code of the C step: 1 a singular cycle system, 2 no memory."""
    if code == 2:
        raise MemoryError("the condensed Newton step's work space")
    if code:
        raise np.linalg.LinAlgError("singular cycle system")


def _chain(cols: np.ndarray, nx: int, ne: int, lo, hi, coef) -> np.ndarray:
    """The C `chain` in numpy."""
    N, a = cols.shape[1], nx * nx
    M = cols[:a].T.reshape(N, nx, nx).transpose(0, 2, 1)
    F = cols[a:a + 4 * nx].T.reshape(N, 4, nx).transpose(0, 2, 1)       # lambda, h, t, residual
    w = nx + ne + 2
    G = np.zeros((N + 1, nx, w))
    G[0, :, :nx] = np.eye(nx)
    for k in range(N):
        G[k + 1] = M[k] @ G[k]
        G[k + 1, :, nx] += F[k, :, 0]
        G[k + 1, :, w - 1] += F[k, :, 3]
        if lo[k] >= 0:
            G[k + 1, :, nx + 1 + lo[k]] += F[k, :, 1] * coef[k, 0] + F[k, :, 2] * coef[k, 2]
        if hi[k] >= 0:
            G[k + 1, :, nx + 1 + hi[k]] += F[k, :, 1] * coef[k, 1] + F[k, :, 2] * coef[k, 3]
    return G


def _step(lin: Linearization, nx, N, d, row_Z, row_lam, flags, values):
    """The C `step` in numpy."""
    lo, hi, coef = lin.coupling
    nodes, residuals, slopes = lin.events
    ne = nodes.size
    G, stages = lin.G, lin.stages()
    w, n1 = nx + ne + 2, nx + ne + 1
    X, v, hcol, tcol, y = (stages[:, :, :nx], stages[:, :, nx], stages[:, :, nx + 1], stages[:, :, nx + 2],
                           stages[:, :, nx + 3])
    # interval width and start changes per unit event change: (N, ne)
    dh, dt = np.zeros((N, ne)), np.zeros((N, ne))
    k = np.arange(N)
    for side, (ch, ct) in ((lo, (0, 2)), (hi, (1, 3))):
        has = side >= 0
        dh[k[has], side[has]] += coef[has, ch]
        dt[k[has], side[has]] += coef[has, ct]
    rows = row_Z.reshape(nx, N, d + 1).transpose(1, 2, 0)
    r_start, r_stage = rows[:, 0, :], rows[:, 1:, :].reshape(N, d * nx)
    e = r_start + np.einsum("kab,ka->kb", X, r_stage)
    row = np.einsum("kx,kxc->c", e, G[:N])            # coefficients of (dz0, dlambda, de, residual)
    row[nx] += float(np.sum(r_stage * v)) + row_lam
    row[w - 1] += float(np.sum(r_stage * y))
    row[nx + 1:w - 1] += np.sum(r_stage * hcol, axis=1) @ dh + np.sum(r_stage * tcol, axis=1) @ dt
    A = np.empty((n1, n1))
    A[:nx] = G[N, :, :n1] - np.eye(nx, n1)
    A[nx] = row[:n1]
    B = np.empty((n1, len(flags)))
    B[:nx] = -np.outer(G[N, :, w - 1], flags)
    B[nx] = values - row[w - 1] * flags
    if ne:
        A[nx + 1:] = G[nodes, 1, :n1]
        A[nx + 1:, nx] -= slopes
        B[nx + 1:] = -np.outer(residuals + G[nodes, 1, w - 1], flags)
    sol = np.linalg.solve(A, B)
    out = []
    for i, flag in enumerate(flags):
        dlam, de = sol[nx, i], sol[nx + 1:, i]
        starts = G[:N, :, :n1] @ sol[:, i] + G[:N, :, w - 1] * flag
        stage = (np.einsum("kab,kb->ka", X, starts) + v * dlam + hcol * (dh @ de)[:, None]
                 + tcol * (dt @ de)[:, None] + y * flag)
        dZ = np.concatenate([starts[:, None, :], stage.reshape(N, d, nx)], axis=1)
        out.append((dZ.transpose(2, 0, 1).reshape(nx, N * (d + 1)), float(dlam), de))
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
    tangent: tuple = field(repr=False)      # (tZ, tlambda, t event phases), (tZ, tlambda) unit in BranchMetric
    multipliers: np.ndarray = field(repr=False)     # of the discrete orbit (collocation monodromy)
    iterations: int = 0
    arclength: float = 0.0
    alignment: Alignment | None = field(default=None, repr=False)      # the event mesh of Z, if any

    @property
    def mesh(self) -> np.ndarray | Alignment:
        """The mesh to correct on: the event mesh, else the widths."""
        return self.widths if self.alignment is None else self.alignment

    def predicted_mesh(self, ds: float) -> np.ndarray | Alignment:
        """The mesh at arclength ds along the tangent (events moved along theirs)."""
        return self.widths if self.alignment is None else self.alignment.moved(ds * self.tangent[2])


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
        self.realignments = 0
        self.events = newton.model.structure.kind == "full"     # the lock's contacts pin the mesh
        self._base = None       # the mesh that event meshes are made from: the starting orbit's

    # ------------------------------------------------------------------
    def correct(self, Z, lam, p, h, row, target, settings: ContinuationSettings):
        """Newton on g = 0 and <row, u> = target from (Z, lam). Returns
        (Z, lam, mesh, linearization, iterations) or None if it does not converge."""
        status, Z, lam, h, lin, it = self.newton.correct(Z, lam, p, h, row, target, settings.max_iterations,
                                                         settings.tolerance, stall=True)
        self.evaluations += it
        return (Z, lam, h, lin, it) if status == "converged" else None

    def point(self, Z, lam, p, h, lin, previous, metric: BranchMetric, settings: ContinuationSettings, iterations,
              arclength):
        """A branch point with its tangent (oriented along the tangent of the point `previous` on the
        same mesh, or along `previous` = (tZ, tlambda) given on it) and multipliers.

        For the full model the orbit is then moved onto the event mesh of its contacts
        (`events.align`) and corrected there, if its mesh is not one already or its contacts no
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
                    Z, lam, h, lin, it = out
                    iterations += it
                    tangent = self._tangent(lin, np.zeros_like(Z), tangent[1], metric)
        widths = h.widths if isinstance(h, Alignment) else h
        return BranchPoint(float(lam), Z, widths, q, tangent, _sorted_multipliers(lin.monodromy), iterations,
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
        Z, lam, h, lin, it = out
        return self.point(Z, lam, point.p, h, lin, point, metric, settings, it, point.arclength + ds)

    # ------------------------------------------------------------------
    def trace(self, Z0: np.ndarray, p0: np.ndarray, h: np.ndarray, settings: ContinuationSettings,
              progress: Callable[[BranchPoint], None] | None = None,
              fold_check: Callable[[BranchPoint], bool] | None = None,
              jump_seed: Callable[[BranchPoint, float], Iterable[np.ndarray]] | None = None) -> Branch:
        """The branch from the converged orbit Z0 at p0 (lambda = settings.start) to the end of the range.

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
        Z, lam, h, lin, it = out
        first = self.point(Z, lam, p0, h, lin, (np.zeros_like(Z0), direction), metric, settings, it, 0.0)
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
            ds = min(ds * _step_factor(new.iterations, settings.target_iterations), settings.max_step)
        special = self._special_points(points, metric, settings, folds, {sp.index for sp in stepped}) + stepped
        special.sort(key=lambda sp: sp.index)
        return Branch(status == "complete", status, message, tuple(points), tuple(special),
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
                Z, lam, h, lin, it = out
                return self.point(Z, lam, point.p, h, lin, (np.zeros_like(Z), sign), metric, settings, it,
                                  point.arclength + distance)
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
        Z, lam, h, lin, it = out
        return self.point(Z, lam, point.p, h, lin, point, metric, settings, it, point.arclength + ds)

    def _stats(self, t0, rejected) -> dict:
        return {"time_s": time.perf_counter() - t0, "jacobian_evaluations": self.evaluations,
                "rejected_steps": rejected, "event_mesh_renewals": self.realignments}

    # ------------------------------------------------------------------
    def _special_points(self, points, metric, settings, folds: dict, jumps: set) -> list[SpecialPoint]:
        """Special points between consecutive branch points; `folds` holds folds already
        located during the trace (by the index of the point after them); `jumps`: indices of
        points that a step over a fold reached (no stretch of the branch leads to them)."""
        found = []
        values = [_test_values(pt) for pt in points]
        for i in range(1, len(points)):
            if i in jumps:
                continue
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
        """Zero of the test function between a and b by the Illinois (regula falsi) method, until it
        is LOCATE_TOLERANCE of its smaller value at a and b (or the bracket closes)."""
        s_lo, s_hi = 0.0, b.arclength - a.arclength
        f_lo, f_hi = _test_values(a)[kind], _test_values(b)[kind]
        scale = min(abs(f_lo), abs(f_hi))
        best, side = None, 0
        for _ in range(LOCATE_ITERATIONS):
            s = (s_lo * f_hi - s_hi * f_lo) / (f_hi - f_lo)
            pt = self.step_from(a, s, metric, settings, b)
            if pt is None:
                return best
            best = pt
            f = _test_values(pt)[kind]
            if abs(s_hi - s_lo) < 1e-6 * max(1.0, abs(s_hi)) or abs(f) <= LOCATE_TOLERANCE * scale:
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


def _on_unit_circle(mu: np.ndarray) -> bool:
    complex_pair = [m for m in mu if abs(m.imag) > 1e-8 and abs(abs(m) - 1) < UNIT_CIRCLE_TOLERANCE]
    return len(complex_pair) >= 2


__all__ = ["PeriodicNewton", "ContinuationTracer", "ContinuationSettings", "Branch", "BranchPoint",
           "SpecialPoint", "BranchMetric", "SPECIAL_KINDS"]
