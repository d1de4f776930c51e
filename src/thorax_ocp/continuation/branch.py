"""The types of a traced branch: the weighted metric of the pseudo-arclength condition, the
continuation's settings, one point of a branch, the branch, and the result of a sweep
(docs/model.md §6). No solver here: `continuation.tracer` and `continuation.sweep` make them.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from thorax_ocp.orbit.event_meshes import Alignment
from thorax_ocp.orbit.results import OrbitResult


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


@dataclass(frozen=True)
class SweepResult:
    """Outcome of a sweep; a failure is a result with `success=False`."""

    success: bool
    """Both bench sweeps cover the whole range and the branch was traced."""
    status: str
    """complete | gaps | start_failed (the result file's `status.code`)."""
    message: str
    """What was found, and what to do where the sweep fell short."""
    points: tuple = ()
    """The branch's points (`continuation.branch.BranchPoint`), in order along the branch."""
    special_points: tuple = ()
    """Folds, period doublings, Neimark-Sacker points and branch points met on the branch."""
    peaks: dict = field(default_factory=dict)
    """Largest stroke amplitude and mean lift on stable stretches of the branch."""
    jumps: tuple = ()
    """The jumps of both bench sweeps (`continuation.bench_sweeps.Jump`)."""
    start: OrbitResult | None = None
    """The orbit the branch starts from."""
    stats: dict = field(default_factory=dict)
    """Continuation statistics: steps, rejected steps, corrector iterations, times."""
    pieces: tuple = ()
    """Pieces of the branch (`continuation.bench_sweeps.Piece`): traced, or solved orbit by orbit."""
    walks: tuple = ()
    """The increasing and the decreasing bench sweep (`continuation.bench_sweeps.Walk`)."""
    micro_folds: tuple = ()
    """Spans where a bench sweep's stroke amplitude changes by less than the jump threshold."""
    gaps: tuple = ()
    """Stretches no bench sweep could cover."""
    unstable_stretches: tuple = ()
    """Stretches with no stable period-1 orbit."""
    hysteresis_bands: tuple = ()
    """[low, high] ranges where the two bench sweeps are on different orbits."""
