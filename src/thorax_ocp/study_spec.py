"""The study sections of a problem file: `orbit`, `sweep`, `codesign` and `fit` (docs/problem-files.md).

Each is a frozen pydantic model; `STUDY_KINDS` tags them by `kind` for `problem.ProblemSpec`."""
from __future__ import annotations

from typing import Literal, Optional

from pydantic import Field, field_validator, model_validator

from .catalog import DESIGN, DESIGN_NAMES, FREQUENCY_KEY, KEY_PATHS
from .measurements import COLUMNS
from .spec_base import MISSING, DesignName, Int, NonNegNum, Num, PosNum, _problem, _Spec


class OrbitStudy(_Spec):
    """Study `orbit`: the periodic steady state at the file's drive frequency."""

    kind: Literal["orbit"] = Field("orbit", description="the study kind (omitted: orbit)")
    samples: Int = Field(201, ge=11, description="time samples of the orbit written to the result")
    solver: Literal["auto", "ipopt"] = Field("auto", description=(
        "auto: Newton's method on the square collocation equations first (condensed; full model), "
        "IPOPT where it fails; ipopt: IPOPT alone (the same equations, slower)"))
    startup: bool = Field(True, strict=True, description=(
        "march from rest (the mechanism's start-up) and report the orbit it reaches as `orbit`, any "
        "other solved orbit under `coexisting_orbits`; false: the orbit solved from the problem, "
        "`startup: null`"))


class SweepStudy(_Spec):
    """Study `sweep`: the branch of periodic orbits over a parameter range, by
    pseudo-arclength continuation (through folds), with stability and special points,
    and the bench sweeps up and down it: their jumps, hysteresis bands and micro-folds.

    The branch starts from the orbit at `start` (the problem's own value of the
    parameter is replaced) and ends at `stop`. Steps are arclength steps in a
    norm where a change of the parameter by one `scale` weighs as much as a
    change of the scaled state by one (rms over the collocation nodes).
    """

    kind: Literal["sweep"] = Field(description="the study kind")
    parameter: str = Field("frequency_hz", strict=True, description=(
        "continuation parameter: frequency_hz (= model.excitation.frequency_hz) or the key path "
        "of any scalar model parameter, e.g. model.flap_spring.K2"))
    start: Num = Field(description="first parameter value (file units of the parameter)")
    stop: Num = Field(description="last parameter value")
    step: Num = Field(0.05, gt=0, description="initial arclength step (parameter units)")
    min_step: Num = Field(1e-5, gt=0, description="the sweep stops if the corrector fails below this step")
    max_step: Num = Field(0.5, gt=0, description="largest arclength step")
    scale: Optional[Num] = Field(None, gt=0, description=(
        "parameter change that weighs as much as a unit state change (default |stop - start| / 10)"))
    max_points: Int = Field(2000, ge=3, description="the sweep stops after this many branch points")
    newton_tolerance: Num = Field(1e-9, gt=0, description="largest Newton correction at convergence")
    max_newton_iterations: Int = Field(10, ge=2, description="Newton iterations per step before the step is halved")
    target_newton_iterations: Int = Field(6, ge=1, description="the step grows below, shrinks above")
    verify: Literal["all", "special", "none"] = Field("all", description=(
        "CVODES verification (periodicity residual, Floquet multipliers): every branch point, "
        "only the ends, the special points and the branch points either side of them, or none "
        "(multipliers of the collocation monodromy)"))
    samples: Int = Field(0, ge=0, description="time samples written per orbit (0: none)")
    min_jump_deg: Num = Field(5.0, gt=0, description=(
        "a change of stroke amplitude (deg) at the end of a stable stretch of this or more is a jump; "
        "smaller ones are micro-folds"))
    startup: bool = Field(False, strict=True, description=(
        "march from rest at every CVODES-verified branch point and say whether it ends there "
        "(`startup` of each orbit; false: `startup: null`)"))

    @field_validator("parameter")
    @classmethod
    def _known_parameter(cls, v: str) -> str:
        if v != "frequency_hz" and v not in KEY_PATHS:
            raise ValueError("frequency_hz or the key path of a scalar model parameter: " + ", ".join(KEY_PATHS))
        return v

    @model_validator(mode="after")
    def _range(self) -> "SweepStudy":
        if self.start == self.stop:
            raise _problem(("stop",), self.stop, f"a value different from start ({self.start:g})")
        if not self.min_step <= self.step <= self.max_step:
            raise _problem(("step",), self.step,
                           f"a step between min_step ({self.min_step:g}) and max_step ({self.max_step:g})")
        return self


class DesignVariableSpec(_Spec):
    """Bounds and starting value of one design variable (file units); omitted: the defaults."""

    lower: Optional[Num] = Field(None, description="lower bound (default: eqs. 6-7, or 0)")
    upper: Optional[Num] = Field(None, description="upper bound (default: eqs. 6-7, or none)")
    initial: Optional[Num] = Field(None, description="starting value (default: the model's value)")


class OperatingPointSpec(_Spec):
    """One drive condition of a multi-point design; omitted keys keep the model's excitation."""

    frequency_hz: Optional[Num] = Field(None, gt=0, description="drive frequency, Hz")
    amplitude_deg: Optional[Num] = Field(None, gt=0, description="drive amplitude Theta_e, deg")
    weight: Num = Field(1.0, gt=0, description="weight in the weighted objective")


class ObjectiveSpec(_Spec):
    """Objective per operating point, aggregated over the points."""

    kind: Literal["eq5", "max_lift", "max_lift_to_drag", "min_power"] = Field("eq5", description=(
        "eq5: w1 (L_ref/L)^2 + w2 (D/L)^2 (paper eq. 5); max_lift: -L/L_ref; max_lift_to_drag: -L/D; "
        "min_power: mean aero power (W), with constraints.min_lift_gf"))
    w1: NonNegNum = Field(1.0, description="weight of (L_ref/L)^2 (eq5)")
    w2: NonNegNum = Field(1.0, description="weight of (D/L)^2 (eq5)")
    L_ref_gf: Num = Field(1.0, gt=0, description="reference lift L_ref, gf (docs/model.md §7)")
    aggregate: Literal["weighted", "worst"] = Field("weighted", description=(
        "weighted mean over the operating points, or the worst point (epigraph)"))


class RequirementsSpec(_Spec):
    """Constraints every operating point must meet (omitted: none)."""

    min_lift_gf: Optional[NonNegNum] = Field(None, description="mean lift >= this weight, gf")
    max_aero_power_W: Optional[Num] = Field(None, gt=0, description=(
        "mean aero power <= the actuator's power, W (the paper's motor: 1.5 W)"))
    max_stroke_amplitude_deg: Optional[Num] = Field(None, gt=0, description="stroke amplitude Theta_f <= this, deg")
    max_rotation_amplitude_deg: Optional[Num] = Field(None, gt=0, description="max |theta_r| <= this, deg")
    max_floquet_modulus: Optional[Num] = Field(None, gt=0, description=(
        "largest |Floquet multiplier| <= this at every operating point: a stability margin kept at "
        "every iterate (< 1: stable; method reduced)"))
    stable: bool = Field(True, strict=True, description=(
        "the optimum counts as a success only if it is stable and the attracting steady state"))


class CodesignStudy(_Spec):
    """Study `codesign`: design variables and periodic orbits in one NLP (eqs. 5-7).

    Any subset of the design variables, with bounds; an objective; requirements;
    one or several operating points (each its own periodic orbit in the NLP).
    The result holds the optimum, its verification at every operating point and
    the sensitivity of the optimal cost to every active bound and requirement; a
    mechanism spec `<name>.spec.yaml` (a problem file) is written beside it.
    """

    kind: Literal["codesign"] = Field(description="the study kind")
    variables: dict[DesignName, DesignVariableSpec] = Field(description=(
        "design variables: " + ", ".join(DESIGN_NAMES) + "; each {lower, upper, initial} (all optional)"))
    objective: ObjectiveSpec = ObjectiveSpec()
    constraints: RequirementsSpec = RequirementsSpec()
    operating_points: list[OperatingPointSpec] = Field(default_factory=list, description=(
        "drive conditions the one design must serve (default: the model's excitation)"))
    starts: list[dict[DesignName, Num]] = Field(default_factory=list, description=(
        "further starting designs (values of some variables); every start is solved and reported"))
    method: Literal["auto", "reduced", "full"] = Field("auto", description=(
        "reduced: IPOPT on the design, each iterate's orbits solved by Newton on the collocation "
        "equations, exact gradients by the implicit-function theorem; full: IPOPT on design and orbits "
        "together (full space, exact Hessian, trust-region passes); auto: reduced for the full model "
        "(its stiff lock) and with constraints.max_floquet_modulus, full otherwise"))
    smoothing_schedule: list[PosNum] = Field(default_factory=lambda: [1e-2], description=(
        "wider eps_angle values (rad) the design passes through, one NLP solve each, before the "
        "model's own (only those above it are used; [] for none)"))
    max_passes: Int = Field(20, ge=1, description=(
        "NLP solves at the model's smoothing, each on meshes re-adapted to the last orbits"))
    max_iterations: Int = Field(150, ge=1, description="IPOPT iterations per pass")
    patterns: bool = Field(False, strict=True, description=(
        "also solve the paper's Fig. 8 patterns: K_r1 = K_r2 = 0 with the optimal and with the original inertias"))
    samples: Int = Field(201, ge=11, description="time samples of each orbit written to the result")

    @model_validator(mode="after")
    def _consistent(self) -> "CodesignStudy":
        if not self.variables:
            raise _problem(("variables",), {}, "at least one design variable")
        for name, v in self.variables.items():
            lower = DESIGN[name].lower if v.lower is None else v.lower
            upper = DESIGN[name].upper if v.upper is None else v.upper
            if lower > upper:
                raise _problem(("variables", name, "upper"), upper, f"a value >= lower ({lower:g})")
            if v.initial is not None and not (lower <= v.initial <= upper):
                raise _problem(("variables", name, "initial"), v.initial,
                               f"a value within the bounds [{lower:g}, {upper:g}]")
        if self.objective.kind == "min_power" and self.constraints.min_lift_gf is None:
            raise _problem(("constraints", "min_lift_gf"), MISSING,
                           "a required lift, gf (objective min_power minimises power for a required lift)")
        for key, name in (("frequency_hz", "frequency_hz"), ("amplitude_deg", "amplitude_deg")):
            for i, pt in enumerate(self.operating_points):
                if getattr(pt, key) is not None and name in self.variables:
                    raise _problem(("operating_points", i, key), getattr(pt, key),
                                   f"no {key} here: {name} is a design variable")
        for i, start in enumerate(self.starts):
            for name in start:
                if name not in self.variables:
                    raise _problem(("starts", i, name), start[name], "a value of one of the design variables: "
                                   + ", ".join(self.variables))
        if self.constraints.max_floquet_modulus is not None and self.method == "full":
            raise _problem(("method",), self.method, "reduced or auto: constraints.max_floquet_modulus "
                           "needs the orbit's monodromy at every iterate (the reduced space)")
        if self.patterns and not {"K_r1", "K_r2"} & set(self.variables):
            raise _problem(("patterns",), True, "false, or design variables including K_r1 or K_r2")
        return self


class FitParameterSpec(_Spec):
    """Bounds and starting value of one fitted parameter (file units); omitted: the catalog's bounds
    (e.g. >= 0 for a stiffness) and the model's value."""

    lower: Optional[Num] = Field(None, description="lower bound (default: the catalog's, e.g. 0)")
    upper: Optional[Num] = Field(None, description="upper bound (default: the catalog's, or none)")
    initial: Optional[Num] = Field(None, description="starting value (default: the model's value)")


class FitStudy(_Spec):
    """Study `fit`: weighted least squares of measured frequency responses over the periodic orbits
    at every measured frequency (Gauss-Newton on exact orbit sensitivities), with the Gauss-Newton
    covariance of the estimates, their intervals and, on request, profile likelihoods.

    The result holds the estimates, standard errors, 95 % intervals, correlations, chi2, the
    residuals of every data value, and the verified orbit of every measured frequency; the model
    with the estimates is written beside it as an orbit problem `<name>.fitted.yaml`.
    """

    kind: Literal["fit"] = Field(description="the study kind")
    data: str = Field(strict=True, min_length=1, description=(
        "CSV file of measurements, relative to the problem file: frequency_hz, then any of "
        + ", ".join(COLUMNS) + ", each with an optional <name>_sd column, and an optional direction "
        "(up | down: the bench sweep of the row)"))
    parameters: dict[str, FitParameterSpec] = Field(description=(
        "the fitted parameters: key paths of scalar model parameters (as a sweep's parameter, not "
        "the drive frequency), each {lower, upper, initial} (all optional)"))
    weights: Literal["sd", "equal"] = Field("sd", description=(
        "sd: the *_sd columns (or study.sd) are absolute 1-sigma errors and the covariance is not "
        "rescaled; equal: unit weights, the covariance scaled by the reduced chi2"))
    sd: dict[Literal[tuple(COLUMNS)], PosNum] = Field(default_factory=dict, description=(
        "standard deviation of each column where a row has no <name>_sd value (file units)"))
    profiles: bool = Field(False, strict=True, description=(
        "also trace the profile likelihood (chi2 with the other parameters refitted) along each parameter"))
    profile_points: Int = Field(6, ge=2, le=50, description="profile points on each side of the estimate")
    max_iterations: Int = Field(50, ge=1, description="Gauss-Newton (Levenberg-Marquardt) iterations")
    tolerance: Num = Field(1e-6, gt=0, description=(
        "convergence: a Gauss-Newton step would lower chi2 by less than this (relative), or the last step "
        "changed chi2 by less and the parameters by less than its square root (relative)"))

    @field_validator("parameters")
    @classmethod
    def _known_parameters(cls, v: dict) -> dict:
        for path in v:
            if path in (FREQUENCY_KEY, "frequency_hz"):
                raise _problem((path,), path, "a model parameter other than the drive frequency (the data's "
                               "frequency_hz column sets it)")
            if path not in KEY_PATHS:
                raise _problem((path,), path, "the key path of a scalar model parameter: "
                               + ", ".join(k for k in KEY_PATHS if k != FREQUENCY_KEY))
        return v

    @model_validator(mode="after")
    def _consistent(self) -> "FitStudy":
        if not self.parameters:
            raise _problem(("parameters",), {}, "at least one fitted parameter")
        for path, v in self.parameters.items():
            lower = KEY_PATHS[path].lower if v.lower is None else v.lower
            upper = KEY_PATHS[path].upper if v.upper is None else v.upper
            if lower >= upper:
                raise _problem(("parameters", path, "upper"), upper, f"a value > lower ({lower:g})")
            if v.initial is not None and not (lower <= v.initial <= upper):
                raise _problem(("parameters", path, "initial"), v.initial,
                               f"a value within the bounds [{lower:g}, {upper:g}]")
        return self


# Studies form a union tagged by `kind` (missing kind = orbit); add members here.
STUDY_KINDS = {"orbit": OrbitStudy, "sweep": SweepStudy, "codesign": CodesignStudy, "fit": FitStudy}
PLANNED_STUDY_KINDS: tuple[str, ...] = ()
