"""Newton's method on the collocated periodic orbit with one free scalar parameter, condensed.

The unknowns are the node states Z of the collocation equations g(Z, lambda) = 0
of `collocation` (docs/model.md §6: the equations of motion at the collocation
points of every interval, continuity, and the periodicity condition x(T) = x(0))
and a scalar model parameter lambda in file units (p[i] = factor * lambda), with
one more equation <row, u> = target on u = (Z, lambda) that closes the system (the
pseudo-arclength condition of `continuation.tracer`, or lambda fixed). Orbits
(`orbit.solver`), sweeps (`continuation`) and co-design (`design`) solve it here.

Newton's method solves it by condensation, as in AUTO: on every interval the
d stage states are eliminated (a batch of small dense solves), which leaves
each interval's discrete variational map z_{k+1} = M_k z_k + ...; chaining
them reduces the Newton step to one (nx + 1) x (nx + 1) system. The product of
the M_k is the monodromy matrix of the discrete orbit (docs/model.md §6), so
every orbit's Floquet multipliers come with its last Newton step, and so does
the tangent of a branch.

On an event mesh (`event_meshes.Alignment`: the lock's contact entries and exits at
the stops +-theta_r*, docs/model.md §2 and §4, pinned to interval edges) the
events' phases are unknowns too, each held by its event condition (one more row
of the condensed system per event), so contacts do not move across the nodes.

The interval linearization runs as one SIMD loop over the intervals
(`machine_code.Batched`; for second-order models the stage velocities are eliminated
first, `_stage_solve`), the chain and the condensed step as the packaged C file
csrc/condensed.c (`machine_code.packaged_library`): the step's arclength row by the
adjoint recursion y_k = e_k + M_k^T y_{k+1}, its corrections rebuilt by the
chain's recursion, and a whole Newton iteration (loop, chain, step) one call;
both are cached on disk, compiled once per machine. Without a compiler numpy
does the chain and the step (`_chain`, `_step`).
"""
from __future__ import annotations

import ctypes
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from thorax_ocp.kernels.machine_code import PARALLEL_FLAGS, VECTOR_FLAGS, Batched, packaged_library, pointer
from thorax_ocp.model.thorax import PARAM_LAYOUT, ThoraxModel
from thorax_ocp.orbit.collocation import Mesh, interval_symbols
from thorax_ocp.orbit.event_meshes import Alignment, stop_angle

QUADRATIC_CONTRACTION = 0.1    # Newton's convergence test trusts the quadratic model below this contraction
STALL_SIZE, STALL_CONTRACTION = 0.03, 0.7   # the tracer's corrector has stalled once two corrections in a row
                                # below STALL_SIZE shrink by less than STALL_CONTRACTION (it creeps: e.g. on a grazing
                                # contact; measured on cases A and B: no converging corrector does this, the stalled
                                # ones failed after up to 10 iterations; the branches are unchanged)
_LONG, _INT, _DOUBLE, _PTR = ctypes.c_long, ctypes.c_int, ctypes.c_double, ctypes.c_void_p
# (restype, *argtypes) of csrc/condensed.c's functions; arrays by address (`machine_code.pointer`)
_CONDENSED_SIGNATURES = {
    "condensed_chain": (None, _LONG, _LONG, _LONG, *[_PTR] * 5),
    "condensed_step": (_INT, *[_LONG] * 4, *[_PTR] * 10, _DOUBLE, _LONG, *[_PTR] * 5),
    "condensed_iterate": (_INT, *[_LONG] * 4, _PTR, _INT, *[_PTR] * 10, _DOUBLE, _PTR, _PTR, _DOUBLE, _DOUBLE,
                          *[_PTR] * 7),
}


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



@dataclass(frozen=True)
class NewtonResult:
    """Outcome of `PeriodicNewton.correct`: `status` is converged, diverged, stalled or
    max_iterations; (Z, lam) the last iterate, h its mesh (widths or an `Alignment`),
    `linearization` the last one evaluated (None if none was) and `iterations` how many ran."""

    status: str
    Z: np.ndarray = field(repr=False)
    lam: float
    h: np.ndarray | Alignment = field(repr=False)
    linearization: Linearization | None = field(repr=False)
    iterations: int


class PeriodicNewton:
    """Newton steps of the periodic collocation equations with one free model parameter.

    `parameter` is a name of `model.thorax.PARAMETERS`; lambda is in the caller's
    units, p[parameter] = factor * lambda. Per interval one SX function
    evaluates the residuals and Jacobian and eliminates the stages, as one SIMD
    loop over the intervals (`machine_code.Batched`); C code chains the interval maps
    around the cycle and solves the condensed system. On an event mesh
    (`event_meshes.Alignment`) the pinned events' phases are unknowns too, held by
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

        Returns a `NewtonResult`, its h the mesh of Z; status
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
                return NewtonResult("diverged", Z, lam, h, lin, it)
            size = max(float(np.abs(dZ).max()), abs(dlam), float(np.abs(de).max(initial=0.0)))
            if not np.isfinite(size) or size > max_step:
                return NewtonResult("diverged", Z, lam, h, lin, it)
            Z, lam = Z + dZ, lam + dlam
            if isinstance(h, Alignment):
                h = h.moved(de)
                if np.any(h.widths <= 0):
                    return NewtonResult("diverged", Z, lam, h, lin, it)
            if size < tolerance or (previous is not None and size < QUADRATIC_CONTRACTION * previous
                                    and size ** 3 < tolerance * previous ** 2):
                return NewtonResult("converged", Z, lam, h, lin, it)
            creeping = creeping + 1 if previous is not None and STALL_CONTRACTION * previous < size < STALL_SIZE else 0
            if stall and creeping == 2:
                return NewtonResult("stalled", Z, lam, h, lin, it)
            previous = size
        return NewtonResult("max_iterations", Z, lam, h, lin, max_iterations)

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

    def sensitivities(self, Z: np.ndarray, p: np.ndarray, h: np.ndarray | Alignment, directions,
                      events: bool = False):
        """dZ/dt of the orbit Z(p + t dp) at t = 0 for each direction dp of the model parameters
        (implicit-function theorem on the collocation equations; Z must solve them at p), and the
        orbit's monodromy (the same linearization). On an event mesh h (an `Alignment`) the events'
        phases move too; with `event_meshes`, each item is (dZ/dt, d event phases/dt)."""
        zero, out, lin = np.zeros_like(Z), [], None
        for dp in directions:
            lin = self.linearize(Z, p, h, dp)
            dZ, _, de = self.solve(lin, zero, 1.0, [(False, 1.0)])[0]
            out.append((dZ, de) if events else dZ)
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
    """`condensed_chain` of csrc/condensed.c in numpy."""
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
    """`condensed_step` of csrc/condensed.c in numpy."""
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


__all__ = ["PeriodicNewton", "NewtonResult", "Linearization"]
