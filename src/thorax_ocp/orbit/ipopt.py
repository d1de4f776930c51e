"""IPOPT wrapper: build an NLP solver once, solve it many times.

`NLPSolver` holds one CasADi `nlpsol` (IPOPT) for a fixed NLP structure;
every solve passes new parameter values and a warm start. A failed solve is a
`SolveStats` with `success=False`, never an exception. `callback_nlp` builds
one whose values and first derivatives come from Python (a reduced-space NLP).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

#: IPOPT return statuses that count as converged
CONVERGED = ("Solve_Succeeded", "Solved_To_Acceptable_Level")

DEFAULT_IPOPT = {
    "print_level": 0,
    "sb": "yes",
    "tol": 1e-9,
    "acceptable_tol": 1e-6,
    "acceptable_iter": 5,
    "max_iter": 200,
}


@dataclass(frozen=True)
class SolveStats:
    success: bool
    status: str
    message: str
    iterations: int
    time_s: float
    x: np.ndarray = field(repr=False)
    lam_g: np.ndarray = field(repr=False)
    lam_x: np.ndarray = field(repr=False)
    f: float = 0.0


class NLPSolver:
    """IPOPT on `min f(x, p) s.t. lbg <= g(x, p) <= ubg, lbx <= x <= ubx`.

    `square=True` marks a feasibility problem with as many equations as
    unknowns; its Newton step does not depend on the Lagrangian Hessian, so a
    limited-memory Hessian is used and no second derivatives are built.
    `nlpsol_options` go to `casadi.nlpsol`, e.g. a structured `hess_lag`.
    """

    def __init__(self, x, p, g, f=None, *, square: bool = False, ipopt: dict | None = None,
                 expand: bool = True, name: str = "nlp", nlpsol_options: dict | None = None):
        opts = dict(DEFAULT_IPOPT)
        if square:
            opts["hessian_approximation"] = "limited-memory"
        opts.update(ipopt or {})
        nlp = {"x": x, "p": p, "g": g, "f": 0 if f is None else f}
        self._solver = ca.nlpsol(name, "ipopt", nlp,
                                 {"ipopt": opts, "print_time": False, "expand": expand,
                                  "error_on_fail": False, **(nlpsol_options or {})})
        self.nx, self.ng = x.numel(), g.numel()

    def solve(self, x0, p, lbg=0.0, ubg=0.0, lbx=-np.inf, ubx=np.inf,
              lam_g0=None, lam_x0=None) -> SolveStats:
        args = {"x0": x0, "p": p, "lbg": lbg, "ubg": ubg, "lbx": lbx, "ubx": ubx}
        if lam_g0 is not None:
            args["lam_g0"] = lam_g0
        if lam_x0 is not None:
            args["lam_x0"] = lam_x0
        start = time.perf_counter()
        try:
            out = self._solver(**args)
        except RuntimeError as err:        # evaluation errors (NaN, integrator) are results too
            return SolveStats(False, "Error", str(err), 0, time.perf_counter() - start,
                              np.asarray(x0, dtype=float).ravel(), np.zeros(self.ng), np.zeros(self.nx))
        elapsed = time.perf_counter() - start
        stats = self._solver.stats()
        status = stats.get("return_status", "unknown")
        x = np.asarray(out["x"]).ravel()
        ok = status in CONVERGED and bool(np.all(np.isfinite(x)))
        return SolveStats(ok, status, f"IPOPT: {status}", int(stats.get("iter_count", 0)), elapsed,
                          x, np.asarray(out["lam_g"]).ravel(), np.asarray(out["lam_x"]).ravel(),
                          float(out["f"]))


class EvaluationError(RuntimeError):
    """A callback NLP is not defined at the point asked for: IPOPT shortens its step."""


class _Values(ca.Callback):
    """(f, g) of u from `evaluate(u, False)`; its Jacobian from `evaluate(u, True)`."""

    def __init__(self, name: str, n: int, m: int, evaluate):
        ca.Callback.__init__(self)
        self.n, self.m, self.evaluate, self._jacobian = n, m, evaluate, None
        self.construct(name, {"enable_fd": False})

    def get_n_in(self):
        return 1

    def get_n_out(self):
        return 2

    def get_sparsity_in(self, i):
        return ca.Sparsity.dense(self.n, 1)

    def get_sparsity_out(self, i):
        return ca.Sparsity.dense(1, 1) if i == 0 else ca.Sparsity.dense(self.m, 1)

    def eval(self, arg):
        f, g = self.evaluate(np.asarray(arg[0]).ravel(), False)[:2]
        return [f, g]

    def has_jacobian(self):
        return True

    def get_jacobian(self, name, inames, onames, opts):
        self._jacobian = _Jacobian(name, self.n, self.m, self.evaluate, opts)
        return self._jacobian


class _Jacobian(ca.Callback):
    """Inputs (u, f, g), outputs (df/du, dg/du): the Jacobian function CasADi asks a callback for."""

    def __init__(self, name: str, n: int, m: int, evaluate, opts):
        ca.Callback.__init__(self)
        self.n, self.m, self.evaluate = n, m, evaluate
        self.construct(name, opts)

    def get_n_in(self):
        return 3

    def get_n_out(self):
        return 2

    def get_sparsity_in(self, i):
        return ca.Sparsity.dense([self.n, 1, self.m][i], 1)

    def get_sparsity_out(self, i):
        return ca.Sparsity.dense(1 if i == 0 else self.m, self.n)

    def eval(self, arg):
        _, _, df, dg = self.evaluate(np.asarray(arg[0]).ravel(), True)
        return [np.reshape(df, (1, self.n)), np.reshape(dg, (self.m, self.n))]


def callback_nlp(n: int, m: int, evaluate, ipopt: dict | None = None, name: str = "reduced") -> NLPSolver:
    """IPOPT on min f(u) s.t. lbg <= g(u) <= ubg, lbx <= u <= ubx, for few unknowns u.

    `evaluate(u, jacobian)` returns (f, g, df/du, dg/du) as numpy arrays (the last two
    only when `jacobian`); it raises `EvaluationError` where the NLP is not defined.
    The Hessian is IPOPT's limited-memory approximation.
    """
    values = _Values(name + "_values", n, m, evaluate)
    u = ca.MX.sym("u", n)
    f, g = values(u)
    solver = NLPSolver(u, ca.MX.sym("p", 0), g, f, expand=False, name=name,
                       ipopt={"hessian_approximation": "limited-memory", **(ipopt or {})},
                       nlpsol_options={"show_eval_warnings": False})    # NaN trial points are expected
    solver.callback = values            # the nlpsol holds a reference only: keep it alive
    return solver
