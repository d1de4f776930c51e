"""Domain types of the co-design (study codesign): design variables, operating points,
requirements, objectives, custom terms and the results.

The objective kinds are those of docs/model.md §7 (eq. 5: w1 (L_ref/L̄)² + w2 (D̄/L̄)²)
and max L̄, max L̄/D̄, min P̄_a, on the cycle means of §6 (`MEANS`). Results are
frozen dataclasses with success, status and message.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Literal

import numpy as np

from thorax_ocp.model.drive_train import DriveTrain
from thorax_ocp.model.metrics import GRAM_FORCE
from thorax_ocp.orbit.results import OrbitResult
from thorax_ocp.orbit.startup import Startup
from thorax_ocp.parts.limits import SpringLimit

OBJECTIVES = ("eq5", "max_lift", "max_lift_to_drag", "min_power")
#: lifted cycle means of every operating point
MEANS = ("mean_lift", "mean_drag", "aero_power", "input_power", "damping_power")


@dataclass(frozen=True)
class DesignVariable:
    name: str                   # a design-variable name of the catalog (`catalog.DESIGN`)
    lower: float
    upper: float
    initial: float              # file units


@dataclass(frozen=True)
class OperatingPoint:
    """One drive condition of a multi-point design: model-parameter overrides (SI) and a weight."""

    overrides: dict
    weight: float = 1.0
    label: str = ""


@dataclass(frozen=True)
class Requirements:
    min_lift_N: float | None = None
    max_aero_power_W: float | None = None
    max_stroke_amplitude: float | None = None     # rad
    max_rotation_amplitude: float | None = None   # rad (full model)
    max_floquet_modulus: float | None = None      # max |mu| of the collocation monodromy (reduced space)
    require_stable: bool = True
    max_crank_torque: float | None = None         # N m, |T_s| of both sides (four-bar drive, docs/model.md §12)
    max_drive_power_W: float | None = None        # mean V I of the motor (with drive_train)
    max_motor_current_A: float | None = None      # |I| of the motor (with drive_train)
    drive_train: DriveTrain | None = None         # the gears and motor the last two need
    springs: tuple[SpringLimit, ...] = ()         # parts held to their fatigue factor (docs/model.md §13)

    @property
    def on_drive(self) -> bool:
        """Whether any requirement bounds the drive (the crank torque or the motor)."""
        return any(v is not None for v in (self.max_crank_torque, self.max_drive_power_W, self.max_motor_current_A))


@dataclass(frozen=True)
class Objective:
    kind: Literal["eq5", "max_lift", "max_lift_to_drag", "min_power"] = "eq5"
    w1: float = 1.0
    w2: float = 1.0
    L_ref: float = GRAM_FORCE                     # N
    aggregate: Literal["weighted", "worst"] = "weighted"

    def value(self, m: dict):
        """The per-point objective from the cycle means (SX or float)."""
        L, D, P = m["mean_lift"], m["mean_drag"], m["aero_power"]
        if self.kind == "eq5":
            return self.w1 * (self.L_ref / L) ** 2 + self.w2 * (D / L) ** 2
        if self.kind == "max_lift":
            return -L / self.L_ref
        if self.kind == "max_lift_to_drag":
            return -L / D
        return P                                  # min_power (W), with a lift requirement


@dataclass(frozen=True)
class OrbitSymbols:
    """The symbolic orbit of one operating point, for custom constraints and objective terms.

    All entries are CasADi SX expressions of the NLP unknowns:
    `Z` node states (scaled, nx x nodes: interval start then its collocation points);
    `states` unscaled (theta_f, theta_r, dtheta_f, dtheta_r) at the collocation points;
    `outputs` name -> 1 x (intervals*degree) at the collocation points (model.OUTPUT_NAMES:
    lift, drag, powers, theta_e, flap_torque, ...); `metrics` the cycle means (MEANS) and
    `stroke_amplitude` if a stroke limit is set; `design` physical design values (file units);
    `phase` the phase omega_e t of every collocation point; `weights` its quadrature weight (sum 1).
    """

    point: int
    Z: object
    states: object
    outputs: dict
    metrics: dict
    design: dict
    phase: object
    weights: object


@dataclass(frozen=True)
class CustomTerm:
    function: Callable[[OrbitSymbols], object]
    lower: float = -np.inf
    upper: float = np.inf
    weight: float = 1.0
    name: str = "custom"
    points: tuple[int, ...] | None = None          # None: every operating point


@dataclass(frozen=True)
class PointResult:
    """The verified optimum orbit at one operating point."""

    orbit: OrbitResult
    """The orbit at the optimum design, verified by CVODES."""
    cost: float
    """This operating point's share of the objective."""
    startup: Startup | None
    """The march from rest to this orbit (None: not verified)."""

    @property
    def attracting(self) -> bool:
        """Start-up from rest reaches this orbit (True where it was not marched)."""
        return self.startup is None or self.startup.attracting


@dataclass(frozen=True)
class CodesignResult:
    """Outcome of a co-design; a failure is a result with `success=False` and the design it reached."""

    success: bool
    """The NLP converged and every operating point's orbit is verified (and stable where required)."""
    status: str
    """optimal | not_converged | not_verified | unstable."""
    message: str
    """What happened, and what to do where it failed."""
    design: dict
    """Design variable name -> optimum value (file units)."""
    initial_design: dict
    """Design variable name -> starting value (file units)."""
    cost: float
    """The objective at the optimum."""
    initial_cost: float
    """The objective at the starting design."""
    points: tuple[PointResult, ...]
    """The verified optimum orbit of every operating point."""
    sensitivities: tuple[dict, ...]
    """d cost / d bound of every active bound and constraint."""
    kkt: dict
    """IPOPT's final status, iterations, times and KKT residuals."""
    starts: tuple[dict, ...] = ()
    """The starts tried (multi-start) and their costs."""
    parameters: tuple[np.ndarray, ...] = field(default=(), repr=False)
    """The model parameter vector of every operating point at the optimum."""


__all__ = ["DesignVariable", "OperatingPoint", "Requirements", "Objective", "OrbitSymbols", "CustomTerm",
           "PointResult", "CodesignResult", "OBJECTIVES", "MEANS"]
