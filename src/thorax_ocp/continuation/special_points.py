"""Special points of a branch of periodic orbits: their test functions and their location.

A branch point of `continuation.tracer` carries the Floquet multipliers mu of its
discrete orbit (the eigenvalues of the collocation monodromy matrix M of
`newton`, docs/model.md §6: the orbit is stable when every |mu| < 1) and its
unit tangent. Between consecutive points a sign change of
a test function marks a special point:

* fold (turning point): the tangent's lambda component;
* period doubling: det(M + I) = prod(mu + 1);
* Neimark-Sacker: the bialternate product prod_{i<j}(mu_i mu_j - 1), kept
  only with a complex pair on the unit circle (else a neutral saddle);
* branch point: det(M - I) = prod(mu - 1), where no fold is.

Each is located by the Illinois (regula falsi) method on its test function
along the arclength, the orbits at trial arclengths corrected by the tracer
(`locate`'s `step`). Points that a step over a fold reached (`jumps`) start no
stretch of the branch: nothing is looked for between them and the point before.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable

import numpy as np

if TYPE_CHECKING:
    from thorax_ocp.continuation.branch import BranchPoint

SPECIAL_KINDS = ("fold", "period_doubling", "neimark_sacker", "branch_point")
LOCATE_ITERATIONS = 12          # secant iterations locating a special point
LOCATE_TOLERANCE = 1e-3         # located once its test function is this fraction of the smaller at the ends
UNIT_CIRCLE_TOLERANCE = 0.05    # |mu| of a Neimark-Sacker pair at its located point, within this of 1


@dataclass(frozen=True)
class SpecialPoint:
    kind: str                       # one of SPECIAL_KINDS
    index: int                      # it lies between branch points index - 1 and index
    point: BranchPoint
    located: bool                   # the test function was driven to zero (else interpolated)
    stepped_over: bool = False      # a fold that `fold_check` rejected: the branch jumps past it


def indicators(point: BranchPoint) -> dict[str, float]:
    """The test function of each of SPECIAL_KINDS at a branch point."""
    mu = point.multipliers
    pairs = [mu[i] * mu[j] - 1 for i in range(mu.size) for j in range(i + 1, mu.size)]
    return {"fold": float(point.tangent[1]),
            "period_doubling": float(np.real(np.prod(mu + 1))),
            "neimark_sacker": float(np.real(np.prod(pairs))),
            "branch_point": float(np.real(np.prod(mu - 1)))}


def sorted_multipliers(M: np.ndarray) -> np.ndarray:
    """The eigenvalues of a monodromy matrix, largest modulus first."""
    mu = np.linalg.eigvals(M)
    return mu[np.argsort(-np.abs(mu))]


def on_unit_circle(mu: np.ndarray) -> bool:
    """Whether the multipliers have a complex pair within UNIT_CIRCLE_TOLERANCE of |mu| = 1."""
    complex_pair = [m for m in mu if abs(m.imag) > 1e-8 and abs(abs(m) - 1) < UNIT_CIRCLE_TOLERANCE]
    return len(complex_pair) >= 2


def locate(a: BranchPoint, b: BranchPoint, kind: str,
           step: Callable[[float], BranchPoint | None]) -> BranchPoint | None:
    """Zero of the test function `kind` between a and b by the Illinois (regula falsi) method, until
    it is LOCATE_TOLERANCE of its smaller value at a and b (or the bracket closes); `step(s)` is the
    branch point at arclength s from a (None if the corrector fails: the best point so far is
    returned)."""
    s_lo, s_hi = 0.0, b.arclength - a.arclength
    f_lo, f_hi = indicators(a)[kind], indicators(b)[kind]
    scale = min(abs(f_lo), abs(f_hi))
    best, side = None, 0
    for _ in range(LOCATE_ITERATIONS):
        s = (s_lo * f_hi - s_hi * f_lo) / (f_hi - f_lo)
        pt = step(s)
        if pt is None:
            return best
        best = pt
        f = indicators(pt)[kind]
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


def special_points(points, folds: dict, jumps: set,
                   locate_between: Callable[[BranchPoint, BranchPoint, str], BranchPoint | None]
                   ) -> list[SpecialPoint]:
    """Special points between consecutive branch points; `folds` holds folds already located
    (by the index of the point after them); `jumps`: indices of points that a step over a fold
    reached (no stretch of the branch leads to them); `locate_between(a, b, kind)` locates one
    (`locate`)."""
    found = []
    values = [indicators(pt) for pt in points]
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
                located = locate_between(points[i - 1], points[i], kind)
            if located is None:
                found.append(SpecialPoint(kind, i, points[i], False))
                continue
            if kind == "neimark_sacker" and not on_unit_circle(located.multipliers):
                continue            # a real pair with mu_i mu_j = 1 (neutral saddle), not a bifurcation
            found.append(SpecialPoint(kind, i, located, True))
    return found


__all__ = ["SPECIAL_KINDS", "SpecialPoint", "indicators", "sorted_multipliers", "on_unit_circle", "locate",
           "special_points"]
