"""Pseudo-arclength continuation of collocated periodic orbits in one scalar parameter.

The unknowns are the node states Z of the collocation equations g(Z, lambda) = 0
of `collocation` (docs/model.md §6: x(T) = x(0)) and the continuation parameter
lambda, a scalar model parameter in file units (p[i] = factor * lambda). One
equation closes the system, the pseudo-arclength condition

    <t, u - (u_prev + ds t)>_W = 0,    u = (Z, lambda),

with `t` the unit tangent of the branch at the previous point and W the
weights of `BranchMetric`. Turning points (folds) are passed in either
direction: lambda is an unknown like the states. The corrector is the condensed
Newton method of `newton` (`PeriodicNewton`), which gives every point's Floquet
multipliers and tangent with its last step. It starts from the tangent
predictor, bent by the curvature through the point before (where it lies on the
same mesh): u_prev + ds t + c ds^2, an O(ds^3) error.

For the full model the branch is traced on event meshes (`events`): the
lock's contact entries and exits are pinned to interval edges whose phases are
unknowns of the corrector too. A point's event mesh is renewed (the orbit moved
onto a new one and corrected there) when a contact appears or fades, or a
segment has shrunk or grown by half.

Special points (folds, period doubling, Neimark-Sacker, branch points) are
found and located by `bifurcation`; a fold that an independent check rejects
is stepped over (the branch jumps past it, as a slow sweep would).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from thorax_ocp.orbit.event_meshes import Alignment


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
class Branch:
    """Outcome of a continuation; a failure is a result with `success=False`."""

    success: bool
    status: str                     # complete | stopped | left_range | step_too_small | max_points | start_failed
    message: str
    points: tuple
    special_points: tuple
    stats: dict = field(default_factory=dict)
