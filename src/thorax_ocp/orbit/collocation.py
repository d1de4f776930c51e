"""Direct collocation of the periodic orbit (transcription; no solver here).

One cycle, phase time `tau in [0, 2 pi]`, is cut into `intervals` intervals
whose widths are NLP parameters (uniform by default). On each the scaled
state is a polynomial of `degree` d through the interval start and d
collocation points (Radau IIA or Gauss-Legendre). The NLP constraints are

* collocation: the polynomial's derivative equals `rhs(z, tau, p)` at the d points;
* continuity: the polynomial's end value equals the next interval's start;
  the last interval continues into the first, which is the periodicity
  condition x(T) = x(0) of docs/model.md §6.

Cycle means use the scheme's quadrature, exact for the collocation
polynomials. All decision variables live in one `Layout` (`Z`, the states at
every node, shape nx x intervals*(d+1)). `Transcription.constraint_jacobian`
assembles the constraint Jacobian from compiled interval Jacobians (`scatter`).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Literal

import casadi as ca
import numpy as np

from thorax_ocp.kernels.machine_code import compiled
from thorax_ocp.model.layout import Layout
from thorax_ocp.model.thorax import OUTPUT_NAMES, PARAM_LAYOUT, ThoraxModel

TWO_PI = 2 * np.pi


@dataclass(frozen=True)
class Mesh:
    """Collocation mesh structure: interval count, polynomial degree and scheme."""

    intervals: int = 300
    degree: int = 3
    scheme: Literal["radau", "legendre"] = "radau"

    @cached_property
    def roots(self) -> np.ndarray:
        """Interval-local nodes in [0, 1]: 0 then the d collocation points."""
        return np.append(0.0, ca.collocation_points(self.degree, self.scheme))

    @cached_property
    def coefficients(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(C, D, B): derivative matrix, end-value weights, quadrature weights."""
        d, tau = self.degree, self.roots
        C = np.zeros((d + 1, d + 1))
        D = np.zeros(d + 1)
        B = np.zeros(d + 1)
        for j in range(d + 1):
            poly = np.poly1d([1.0])
            for r in range(d + 1):
                if r != j:
                    poly *= np.poly1d([1.0, -tau[r]]) / (tau[j] - tau[r])
            D[j] = poly(1.0)
            dpoly = np.polyder(poly)
            for r in range(d + 1):
                C[j, r] = dpoly(tau[r])
            B[j] = np.polyint(poly)(1.0)
        return C, D, B

    @cached_property
    def weights(self) -> np.ndarray:
        """Quadrature weights on [0, 1] of the d collocation points (Gauss / Radau rule)."""
        pts = self.roots[1:]
        out = np.zeros(self.degree)
        for j in range(self.degree):
            poly = np.poly1d([1.0])
            for r in range(self.degree):
                if r != j:
                    poly *= np.poly1d([1.0, -pts[r]]) / (pts[j] - pts[r])
            out[j] = np.polyint(poly)(1.0)
        return out

    @property
    def nodes(self) -> int:
        return self.intervals * (self.degree + 1)

    def uniform(self) -> np.ndarray:
        """Equal interval widths over one cycle."""
        return np.full(self.intervals, TWO_PI / self.intervals)

    def node_phases(self, widths: np.ndarray) -> np.ndarray:
        """Phase of every node, interval by interval."""
        starts = np.concatenate([[0.0], np.cumsum(widths)[:-1]])
        return (starts[:, None] + widths[:, None] * self.roots[None, :]).ravel()

    @cached_property
    def distinct_nodes(self) -> np.ndarray:
        """Indices of the nodes at distinct phases (Radau: an interval's end node is the next start)."""
        d = self.degree
        nodes = np.arange(self.nodes)
        if self.roots[-1] == 1.0:
            return nodes[(nodes % (d + 1) != d) | (nodes == self.nodes - 1)]
        return nodes

    @cached_property
    def collocation_columns(self) -> np.ndarray:
        """Node indices of the collocation points (every node but the intervals' starts)."""
        d = self.degree
        return np.array([k * (d + 1) + c for k in range(self.intervals) for c in range(1, d + 1)])

    def collocation_phases(self, widths: np.ndarray) -> np.ndarray:
        """Phase of every collocation point, interval by interval."""
        return self.node_phases(widths)[self.collocation_columns]

    def quadrature(self, widths: np.ndarray) -> np.ndarray:
        """Weights of the collocation points for the cycle mean (they sum to 1)."""
        return (np.asarray(widths)[:, None] * self.weights[None, :]).ravel() / TWO_PI

    def interpolate(self, Z: np.ndarray, widths: np.ndarray, phases: np.ndarray) -> np.ndarray:
        """Values at `phases` of the collocation polynomials with node values Z (nx x nodes) on the
        intervals of `widths` (any count: the mesh gives the degree and scheme)."""
        edges = np.concatenate([[0.0], np.cumsum(widths)])
        phases = np.mod(np.asarray(phases, dtype=float), TWO_PI)
        k = np.clip(np.searchsorted(edges, phases, side="right") - 1, 0, len(widths) - 1)
        s = (phases - edges[k]) / widths[k]
        tau = self.roots
        out = np.zeros((Z.shape[0], phases.size))
        for j in range(self.degree + 1):
            basis = np.ones_like(s)
            for r in range(self.degree + 1):
                if r != j:
                    basis *= (s - tau[r]) / (tau[j] - tau[r])
            out += Z[:, k * (self.degree + 1) + j] * basis
        return out


def interval_symbols(model: ThoraxModel, mesh: Mesh):
    """The collocation equations of one interval, as SX.

    Returns the symbols (Zk: nx x (d+1) node states, hk: width, tk: start
    phase, pk: model parameters), the collocation phases tau_k (1 x d) and the
    collocation residual Zk C - hk rhs(Zk, tau_k, pk) (nx x d).
    """
    nx, d = model.nx, mesh.degree
    C, _, _ = mesh.coefficients
    Zk = ca.SX.sym("Zk", nx, d + 1)
    hk, tk = ca.SX.sym("hk"), ca.SX.sym("tk")
    pk = ca.SX.sym("pk", PARAM_LAYOUT.size)
    tau_k = (tk + hk * ca.DM(mesh.roots[1:])).T
    dz = model.rhs.map(d)(Zk[:, 1:], tau_k, ca.repmat(pk, 1, d))
    return Zk, hk, tk, pk, tau_k, ca.mtimes(Zk, ca.DM(C[:, 1:])) - hk * dz


def scatter(shape, rows, cols, index, nonzeros, upper: bool = False):
    """Global sparse MX matrix from per-block local nonzeros (duplicates summed).

    Block b has local nonzeros at (rows, cols), mapped to global rows index[b][0][rows] and
    columns index[b][1][cols]; `nonzeros` stacks the blocks' nonzero vectors. With `upper`,
    entries are mirrored into the upper triangle (a symmetric matrix's triu).
    """
    gr, gc = [], []
    for row_index, col_index in index:
        gr.append(row_index[rows])
        gc.append(col_index[cols])
    gr, gc = np.concatenate(gr), np.concatenate(gc)
    if upper:
        gr, gc = np.minimum(gr, gc), np.maximum(gr, gc)
    sp, position = ca.Sparsity.triplet(shape[0], shape[1], gr.tolist(), gc.tolist(), True)
    gather = ca.DM(ca.Sparsity.triplet(sp.nnz(), gr.size, list(position), list(range(gr.size))),
                   np.ones(gr.size))
    return ca.MX(sp, ca.mtimes(gather, nonzeros))


class Transcription:
    """Collocation equations and cycle means of one model on one mesh.

    The mesh is `intervals` intervals of widths `h`, an NLP parameter, so a
    refined mesh needs no rebuild. `p` is the model-parameter vector as an SX
    expression; by default a free symbol (an NLP parameter). Studies may pass
    an expression of other unknowns instead (continuation, co-design).
    The decision vector has one block, `Z` (nx x nodes); model outputs are
    evaluated at the collocation nodes. Symbols are MX.
    """

    def __init__(self, model: ThoraxModel, mesh: Mesh, p=None, prefix: str = ""):
        self.model, self.mesh = model, mesh
        nx, N, d = model.nx, mesh.intervals, mesh.degree
        self.p = ca.MX.sym(prefix + "p", PARAM_LAYOUT.size) if p is None else p
        self.h = ca.MX.sym(prefix + "h", N)
        self.layout = Layout.of(Z=(nx, mesh.nodes))
        self.w, blocks = self.layout.symbols(prefix + "w", kind=ca.MX)
        Z = self.Z = blocks["Z"]

        # one interval as an SX function, mapped over the mesh in an MX graph:
        # fast to build, and its derivatives are maps of the interval's own
        Zk, hk, tk, pk, tau_k, coll = interval_symbols(model, mesh)
        z_next = ca.SX.sym("z_next", nx)
        _, D, _ = mesh.coefficients
        y = model.outputs.map(d)(Zk[:, 1:], tau_k, ca.repmat(pk, 1, d))
        interval = ca.Function("interval", [Zk, z_next, hk, tk, pk],
                               [coll, z_next - ca.mtimes(Zk, ca.DM(D)), y, tau_k], {"cse": True})
        starts = ca.vertcat(0, ca.cumsum(self.h)[:-1])
        next_cols = [((k + 1) % N) * (d + 1) for k in range(N)]
        coll, cont, self.outputs, self.tau = interval.map(N)(
            Z, Z[:, next_cols], self.h.T, starts.T, ca.repmat(self.p, 1, N))
        self.quadrature = ca.vec(ca.mtimes(ca.DM(mesh.weights), self.h.T)) / TWO_PI

        self.constraint_layout = Layout.of(collocation=(nx, N * d), continuity=(nx, N))
        self.g = self.constraint_layout.concat({"collocation": coll, "continuity": cont})
        self._next_cols = next_cols

    def constraint_jacobian(self, jit: bool | None = None) -> ca.Function:
        """`nlp_jac_g(x=w, p=[p; h]) -> (g, dg/dw)`, for IPOPT's `jac_g` option.

        Each interval's Jacobian nonzeros come from one compiled SX function
        (`machine_code.compiled`, once per machine), mapped over the mesh and scattered
        into the sparse Jacobian: CasADi's own MX Jacobian of the mapped graph is
        evaluated by its virtual machine, 58 ms a call against 5 ms (case A, 300 x 3).
        Valid only where `p` is a free symbol (an NLP parameter), not an expression of `w`.
        """
        if not self.p.is_symbolic():
            raise ValueError("constraint_jacobian needs the model parameters as a free symbol")
        model, mesh = self.model, self.mesh
        nx, N, d = model.nx, mesh.intervals, mesh.degree
        Zk, hk, tk, pk, _, coll = interval_symbols(model, mesh)
        z_next = ca.SX.sym("z_next", nx)
        _, D, _ = mesh.coefficients
        J = ca.jacobian(ca.vertcat(ca.vec(coll), z_next - ca.mtimes(Zk, ca.DM(D))), ca.vertcat(ca.vec(Zk), z_next))
        rows, cols = (np.array(a, dtype=int) for a in J.sparsity().get_triplet())
        nonzeros = compiled(ca.Function("orbit_interval_jacobian", [Zk, z_next, hk, tk, pk],
                                        [ca.vertcat(*J.nonzeros())], {}), jit)
        Z, h = self.Z, self.h
        starts = ca.vertcat(0, ca.cumsum(h)[:-1])
        values = nonzeros.map(N)(Z, Z[:, self._next_cols], h.T, starts.T, ca.repmat(self.p, 1, N))
        g_rows = {name: block.astype(int) for name, block in
                  self.constraint_layout.unpack(np.arange(self.constraint_layout.size)).items()}
        w_index = self.layout.unpack(np.arange(self.layout.size))["Z"].astype(int)
        index = [(np.concatenate([g_rows["collocation"][:, k * d:(k + 1) * d].ravel(order="F"),
                                  g_rows["continuity"][:, k]]),
                  np.concatenate([w_index[:, k * (d + 1):(k + 1) * (d + 1)].ravel(order="F"),
                                  w_index[:, self._next_cols[k]]]))
                 for k in range(N)]
        jacobian = scatter((self.g.numel(), self.w.numel()), rows, cols, index, ca.vec(values))
        return ca.Function("nlp_jac_g", [self.w, ca.vertcat(self.p, self.h)], [self.g, jacobian],
                           ["x", "p"], ["g", "jac_g_x"])

    # ------------------------------------------------------------------
    def mean(self, name: str):
        """Cycle mean of an output (OUTPUT_NAMES), by the collocation quadrature."""
        return ca.mtimes(self.output(name), self.quadrature)

    def output(self, name: str):
        """An output at every collocation node (1 x intervals*degree)."""
        return self.outputs[OUTPUT_NAMES.index(name), :]
