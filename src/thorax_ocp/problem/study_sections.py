"""The study sections of a problem file: `orbit`, `sweep`, `codesign`, `fit`, `ensemble` and `drive`
(docs/problem-files.md).

Each is a frozen pydantic model; `STUDY_KINDS` tags them by `kind` for `problem.schema.ProblemSpec`."""
from __future__ import annotations

import re
from typing import Annotated, Literal, Optional, Union

import numpy as np
from pydantic import Discriminator, Field, Tag, field_validator, model_validator

from thorax_ocp.model.metrics import DRIVE_REQUIREMENTS, REQUIREMENTS
from thorax_ocp.problem.parts_section import PartsSpec
from thorax_ocp.problem import catalog
from thorax_ocp.problem.catalog import DESIGN, DESIGN_NAMES, FREQUENCY_KEY, KEY_PATHS
from thorax_ocp.problem.fields import MISSING, NORMAL_975, DesignName, Int, NonNegNum, Num, PosNum, _problem, _Spec
from thorax_ocp.problem.measurements import COLUMNS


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
    max_crank_torque_N_m: Optional[Num] = Field(None, gt=0, description=(
        "peak |crank torque| of both sides <= this, N m (excitation kind four_bar; docs/model.md §12)"))
    max_drive_power_W: Optional[Num] = Field(None, gt=0, description=(
        "the motor's mean electrical input V I <= this, W (needs model.drive_train)"))
    max_motor_current_A: Optional[Num] = Field(None, gt=0, description=(
        "the motor's peak |current| <= this, A (needs model.drive_train; above its no-load current)"))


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
    tolerances: Optional["TolerancesSpec"] = Field(None, description=(
        "tolerance bands of the tuned parts that keep the requirements at a yield (docs/model.md §10); "
        "written into the spec"))
    samples: Int = Field(201, ge=11, description="time samples of each orbit written to the result")
    parts: Optional[PartsSpec] = Field(None, description=(
        "size the tuned mechanism's springs, lock and pterostigma as parts (docs/model.md §13); written into the spec"))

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
        if self.tolerances is not None:
            r = self.tolerances.requirements or self.constraints
            if all(getattr(r, n) is None for n in REQUIREMENTS):
                raise _problem(("tolerances", "requirements"), MISSING, "the requirements the bands keep ("
                               + ", ".join(REQUIREMENTS) + "): the co-design has no constraints")
            if "frequency_hz" in self.variables or "amplitude_deg" in self.variables:
                raise _problem(("tolerances",), "...", "no tolerances where the drive is a design variable")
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


class GridRange(_Spec):
    """Grid values from `from` to `to`: `count` of them, evenly spaced (or geometrically, with `log`)."""

    start: Num = Field(alias="from", description="first value")
    stop: Num = Field(alias="to", description="last value")
    count: Int = Field(ge=2, description="number of values")
    log: bool = Field(False, strict=True, description="geometric spacing (from and to > 0)")

    @model_validator(mode="after")
    def _range(self) -> "GridRange":
        if self.start == self.stop:
            raise _problem(("to",), self.stop, f"a value different from from ({self.start:g})")
        if self.log and min(self.start, self.stop) <= 0:
            raise _problem(("from",), self.start, "values > 0 (log spacing)")
        return self

    def values(self) -> list[float]:
        make = np.geomspace if self.log else np.linspace
        return [float(v) for v in make(self.start, self.stop, self.count)]


DISTRIBUTIONS = ("normal", "lognormal", "uniform")


class DistributionSpec(_Spec):
    """How one sampled parameter (or a group's factor) scatters, in file units: a distribution about
    its nominal value (the problem's), or grid values (method grid)."""

    distribution: Optional[Literal[DISTRIBUTIONS]] = Field(None, description=(
        "normal: `sd` or `relative_sd` about `mean` (default the nominal value), truncated at the "
        "catalog's bounds (e.g. >= 0 for a stiffness); lognormal: `median` (default nominal) and "
        "`relative_sd`; uniform: `lower` and `upper`, or `half_width` or `relative_half_width` about "
        "the nominal value"))
    grid: Optional[Union[list[Num], GridRange]] = Field(None, description=(
        "method grid only: the values, a list or {from, to, count, log}"))
    mean: Optional[Num] = Field(None, description="normal: the mean (default: the nominal value)")
    median: Optional[PosNum] = Field(None, description="lognormal: the median (default: the nominal value)")
    sd: Optional[PosNum] = Field(None, description="normal: the standard deviation (file units)")
    relative_sd: Optional[PosNum] = Field(None, description=(
        "normal: sd / nominal value; lognormal: standard deviation / mean"))
    lower: Optional[Num] = Field(None, description="uniform: the lower end")
    upper: Optional[Num] = Field(None, description="uniform: the upper end")
    half_width: Optional[PosNum] = Field(None, description="uniform: nominal -/+ this")
    relative_half_width: Optional[PosNum] = Field(None, description="uniform: nominal x (1 -/+ this)")

    @model_validator(mode="after")
    def _one_form(self) -> "DistributionSpec":
        given = {k for k in ("mean", "median", "sd", "relative_sd", "lower", "upper", "half_width",
                             "relative_half_width") if getattr(self, k) is not None}
        if self.grid is not None:
            if self.distribution is not None or given:
                key = "distribution" if self.distribution is not None else sorted(given)[0]
                raise _problem((key,), getattr(self, key), "nothing beside grid values")
            if isinstance(self.grid, list) and len(set(self.grid)) < len(self.grid) or not self.grid:
                raise _problem(("grid",), self.grid, "distinct values (at least one)")
            return self
        if self.distribution is None:
            raise _problem(("distribution",), MISSING, "one of " + ", ".join(DISTRIBUTIONS) + " (or grid values)")
        allowed = {"normal": ({"sd", "relative_sd"}, {"mean"}), "lognormal": ({"relative_sd"}, {"median"}),
                   "uniform": ({"lower", "half_width", "relative_half_width"}, {"upper"})}[self.distribution]
        for key in sorted(given - allowed[0] - allowed[1]):
            raise _problem((key,), getattr(self, key), f"no {key} for a {self.distribution} distribution")
        scale = given & allowed[0]
        if len(scale) != 1:
            names = " or ".join(sorted(allowed[0]))
            raise _problem((sorted(scale)[1] if scale else sorted(allowed[0])[0],),
                           getattr(self, sorted(scale)[1]) if len(scale) > 1 else MISSING,
                           f"exactly one of {names}" + (" (with upper)" if self.distribution == "uniform" else ""))
        if self.distribution == "uniform" and (self.lower is None) != (self.upper is None):
            raise _problem(("upper" if self.upper is None else "lower",), MISSING, "lower and upper together")
        if self.lower is not None and self.upper is not None and self.lower >= self.upper:
            raise _problem(("upper",), self.upper, f"a value > lower ({self.lower:g})")
        return self

    def grid_values(self) -> list[float] | None:
        if self.grid is None:
            return None
        return self.grid.values() if isinstance(self.grid, GridRange) else [float(v) for v in self.grid]


class GroupSpec(DistributionSpec):
    """Key paths scaled together by one draw of a factor (nominal 1): `relative_sd` is the factor's sd."""

    paths: list[str] = Field(min_length=1, description="key paths of scalar model parameters")

    @field_validator("paths")
    @classmethod
    def _known_paths(cls, v: list[str]) -> list[str]:
        for i, path in enumerate(v):
            if path not in KEY_PATHS:
                raise _problem((i,), path, "the key path of a scalar model parameter")
        return v


class TolerancesSpec(_Spec):
    """Tolerance bands of a co-design's tuned parts (springs, damper, inertias): relative bands, every
    part uniform within its band and `scatter` drawn as given, that keep the requirements at the
    operating points at the asked yield (the Wilson lower bound of an ensemble)."""

    target_yield: Num = Field(0.95, alias="yield", gt=0, lt=1, description="the yield the bands keep")
    requirements: Optional[RequirementsSpec] = Field(None, description=(
        "the requirements the yield counts (the co-design's constraint names; default: its constraints)"))
    scatter: dict[str, DistributionSpec] = Field(default_factory=dict, description=(
        "parameters that are not tuned parts (key paths, e.g. model.alpha_star_deg), each a distribution"))
    samples: Int = Field(1000, ge=50, description="samples of each confirming ensemble")
    objective: Literal["smallest", "product"] = Field("smallest", description=(
        "maximize the smallest band (all equal) or the product of bands (wide where insensitive)"))
    seed: Int = Field(1, ge=0, description="the ensembles' seed")
    robust_band_pct: Optional[Num] = Field(None, gt=0, le=50, description=(
        "where a requirement cannot hold at the yield (an active constraint, or a margin the scatter uses "
        "up): re-run the co-design with its limit backed off until every part gets a band of about this "
        "size, and give that robust optimum (its spec <name>.robust.spec.yaml); null: only report the margin"))

    @field_validator("scatter")
    @classmethod
    def _known_scatter(cls, v: dict) -> dict:
        for path, d in v.items():
            if catalog.canonical_key_path(path) not in KEY_PATHS:
                raise _problem((path,), path, "the key path of a scalar model parameter")
            if d.grid is not None:
                raise _problem((path, "grid"), d.grid_values(), "a distribution (normal, lognormal or uniform)")
        return v

    @model_validator(mode="after")
    def _enough_samples(self) -> "TolerancesSpec":
        # a confirming ensemble whose samples all meet the requirements has a Wilson lower bound of
        # n / (n + z^2) (95 %): below the yield, no band could ever be confirmed
        needed = int(np.ceil(self.target_yield * NORMAL_975 ** 2 / (1 - self.target_yield)))
        if self.samples < needed:
            raise _problem(("samples",), self.samples, f"at least {needed} samples to confirm a yield of "
                           f"{self.target_yield:g} (the 95 % Wilson lower bound of n of n samples is n / (n + 3.84))")
        return self


class EnsembleOrbitBase(OrbitStudy):
    """An ensemble's orbit base: each sample's orbit, marched from rest only where asked."""

    startup: bool = Field(False, strict=True, description=(
        "march every sample from rest (the mechanism's start-up) and take the orbit it reaches; the "
        "table's `attracting` says whether start-up ends there (false: the orbit solved, `attracting` "
        "null; marching costs about as much again as the solve)"))


CodesignStudy.model_rebuild()
_BASE_KINDS = {"orbit": EnsembleOrbitBase, "sweep": SweepStudy, "codesign": CodesignStudy}
BaseStudy = Annotated[Union[tuple(Annotated[cls, Tag(kind)] for kind, cls in _BASE_KINDS.items())],
                      Discriminator(lambda v: v.get("kind", "orbit") if isinstance(v, dict) else getattr(v, "kind", None))]
_ADDRESS = re.compile(r"(tcp|tls|inproc|ws|wss|ucx)://\S+")


class EnsembleStudy(_Spec):
    """Study `ensemble`: many variants of one problem, each solved by the base study, on Dask.

    Samples are drawn by Monte Carlo, a Latin hypercube or a full grid over scalar key paths (file
    units); groups scale several paths by one factor. Each sample's outcome (metrics of its base
    study, whether it meets the requirements) is a row of the table `<name>.samples.parquet`; the
    result holds the yield with its Wilson interval, quantiles and standardized regression
    coefficients.
    """

    kind: Literal["ensemble"] = Field(description="the study kind")
    base: BaseStudy = Field(default_factory=OrbitStudy, description=(
        "the study each sample runs: {kind: orbit | sweep | codesign, ...its keys}"))
    samples: Int = Field(1000, ge=1, description="Monte Carlo / Latin hypercube size (a grid sets its own)")
    method: Literal["monte_carlo", "latin_hypercube", "grid"] = Field("monte_carlo", description=(
        "monte_carlo | latin_hypercube (distributions through their inverse CDF) | grid (full factorial)"))
    seed: Int = Field(1, ge=0, description="sample i draws from numpy.random.default_rng([i, seed])")
    parameters: dict[str, DistributionSpec] = Field(default_factory=dict, description=(
        "sampled parameters: key paths of scalar model parameters (as a sweep's parameter), each a "
        "distribution or grid values"))
    groups: dict[str, GroupSpec] = Field(default_factory=dict, description=(
        "name -> {paths, distribution of the factor}: several paths scaled by one draw"))
    requirements: RequirementsSpec = Field(default_factory=RequirementsSpec, description=(
        "what counts for the yield: " + ", ".join(REQUIREMENTS) + ", stable (the co-design's constraint names)"))
    scheduler: Optional[str] = Field(None, strict=True, description=(
        "null: a local cluster on this machine (one worker process per core); or the address of a "
        "running Dask scheduler, e.g. tcp://host:8786 (--scheduler overrides)"))
    chunk_size: Int = Field(50, ge=1, le=100_000, description=(
        "samples per Dask task (fixed by the plan, not by the workers; each warm-starts along its chunk)"))
    table: Literal["parquet", "csv"] = Field("parquet", description="format of the samples table")

    @field_validator("parameters")
    @classmethod
    def _known_parameters(cls, v: dict) -> dict:
        for path in v:
            if catalog.canonical_key_path(path) not in KEY_PATHS:
                raise _problem((path,), path, "the key path of a scalar model parameter: " + ", ".join(KEY_PATHS))
        return v

    @field_validator("scheduler")
    @classmethod
    def _address(cls, v: str | None) -> str | None:
        if v is not None and not _ADDRESS.fullmatch(v):
            raise ValueError("null or a scheduler address such as tcp://host:8786")
        return v

    @model_validator(mode="after")
    def _consistent(self) -> "EnsembleStudy":
        if not self.parameters and not self.groups:
            raise _problem(("parameters",), {}, "at least one sampled parameter or group")
        entries = [(("parameters", k), d) for k, d in self.parameters.items()] + \
                  [(("groups", k), d) for k, d in self.groups.items()]
        for where, d in entries:
            if self.method == "grid" and d.grid is None:
                raise _problem(where + ("grid",), MISSING, "grid values (method grid samples a full grid)")
            if self.method != "grid" and d.grid is not None:
                raise _problem(where + ("grid",), d.grid_values(),
                               f"a distribution ({self.method} draws samples; grid values need method grid)")
        base = self.base
        if base.kind == "sweep":
            swept = catalog.canonical_key_path(base.parameter)
            for path in self.parameters:
                if catalog.canonical_key_path(path) == swept:
                    raise _problem(("parameters", path), path, f"a parameter other than the base sweep's ({base.parameter})")
        if base.kind == "codesign":
            tuned = {DESIGN[n].key_path for n in base.variables}
            for path in self.parameters:
                if catalog.canonical_key_path(path) in tuned:
                    raise _problem(("parameters", path), path, "a parameter the base co-design does not tune")
        if base.kind == "sweep":
            for key in ("max_aero_power_W", "max_rotation_amplitude_deg", "max_floquet_modulus", *DRIVE_REQUIREMENTS):
                if getattr(self.requirements, key) is not None:
                    raise _problem(("requirements", key), getattr(self.requirements, key),
                                   "requirements on a sweep's peaks: min_lift_gf, max_stroke_amplitude_deg, stable")
        return self


class DriveStudy(_Spec):
    """Study `drive`: the crank-rocker's link lengths for a rocker amplitude (docs/model.md §11)."""

    kind: Literal["drive"]
    amplitude_deg: Optional[Num] = Field(None, gt=0, lt=90, description=(
        "rocker amplitude Theta_e to synthesize (deg; default: the model's model.excitation.amplitude_deg)"))
    min_link_m: PosNum = Field(description="the shortest link a builder can make (m): the crank ends there")
    max_link_m: PosNum = Field(description="the longest link the mechanism has room for (m)")
    transmission_angle_deg: tuple[Num, Num] = Field((40.0, 140.0), description=(
        "[smallest, largest] transmission angle over the crank's turn (deg)"))

    @model_validator(mode="after")
    def _envelope(self) -> "DriveStudy":
        if self.max_link_m <= 2 * self.min_link_m:
            raise _problem(("max_link_m",), self.max_link_m, f"a value > 2 min_link_m ({2 * self.min_link_m:g}): "
                           "a crank-rocker's rocker is longer than its crank, its ground and coupler longer still")
        lo, hi = self.transmission_angle_deg
        if not 0 < lo < 90 < hi < 180:
            raise _problem(("transmission_angle_deg",), [lo, hi], "[smallest, largest] with 0 < smallest < 90 "
                           "< largest < 180 (deg)")
        return self


# Studies form a union tagged by `kind` (missing kind = orbit); add members here.
STUDY_KINDS = {"orbit": OrbitStudy, "sweep": SweepStudy, "codesign": CodesignStudy, "fit": FitStudy,
               "ensemble": EnsembleStudy, "drive": DriveStudy}
PLANNED_STUDY_KINDS: tuple[str, ...] = ()
