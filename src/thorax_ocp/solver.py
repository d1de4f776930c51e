"""IPOPT wrapper: build an NLP solver once, solve it many times.

`NLPSolver` holds one CasADi `nlpsol` (IPOPT) for a fixed NLP structure;
every solve passes new parameter values and a warm start. A failed solve is a
`SolveStats` with `success=False`, never an exception.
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
