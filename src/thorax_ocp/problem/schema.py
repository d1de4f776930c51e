"""Validated problem specification (the problem file of docs/problem-files.md).

A problem file (YAML, read by :mod:`thorax_ocp.problem.files`) is parsed into a frozen
:class:`ProblemSpec` by :func:`parse_problem`. Everything the user can write is
declared here, with SI units in the field descriptions (angles in degrees only
under keys ending in ``_deg``); :func:`problem_json_schema` prints it as a JSON
schema. Unknown keys, strings where numbers belong and booleans used as
numbers are errors; integers are accepted wherever a float is expected.

Invalid input raises :class:`ProblemError`, whose ``issues`` list names, for
every problem found, the dotted key path, the value given and what was
expected in plain words.
"""

from __future__ import annotations

import re
from typing import Annotated, Any, Literal, Optional, Union, get_args, get_origin

from pydantic import (
    BaseModel,
    Discriminator,
    Field,
    Tag,
    ValidationError,
    field_validator,
    model_serializer,
    model_validator,
)

from thorax_ocp.model.four_bar import grashof_crank_rocker
from thorax_ocp.problem import drive_rules
from thorax_ocp.problem.catalog import DESIGN_NAMES, ROTATIONAL_DESIGN, canonical_key_path
from thorax_ocp.problem.fields import MISSING, Int, NonNegNum, Num, PosNum, ProblemError, _problem, _Spec
from thorax_ocp.problem.study_sections import (
    PLANNED_STUDY_KINDS,
    STUDY_KINDS,
    CodesignStudy,
    DesignVariableSpec,
    ObjectiveSpec,
    OperatingPointSpec,
    OrbitStudy,
    RequirementsSpec,
    SweepStudy,
)

__all__ = [
    "MISSING", "ProblemError", "parse_problem", "problem_json_schema",
    "ProblemSpec", "ModelSpec", "WingSpec", "EllipticChord", "TableChord", "InertiaSpec",
    "PterostigmaSpec", "FlapSpringSpec", "RotationSpringSpec", "AeroSpec", "ExcitationSpec",
    "SmoothingSpec", "DiscretizationSpec", "VerificationSpec", "OrbitStudy", "SweepStudy",
    "CodesignStudy", "DesignVariableSpec", "OperatingPointSpec", "ObjectiveSpec", "RequirementsSpec",
]

# ---------------------------------------------------------------------------
# Specification models (the studies: module study_spec)
# ---------------------------------------------------------------------------

class EllipticChord(_Spec):
    """Elliptic planform: c(r) = root * sqrt(1 - (r/span)^2)."""

    shape: Literal["elliptic"] = Field(description="the planform form: elliptic")
    root: Num = Field(gt=0, description="root chord at r = 0 (m)")


class TableChord(_Spec):
    """Tabulated chord c(r), linearly interpolated at the element midpoints.

    `r` starts at >= 0 and increases strictly; outside [r[0], r[-1]] the chord
    is clamped to the end values (the table need not cover [0, span]).
    """

    r: list[NonNegNum] = Field(min_length=2, description="span stations (m), strictly increasing")
    c: list[NonNegNum] = Field(min_length=2, description="chord at each station (m)")

    @model_validator(mode="after")
    def _check_table(self) -> "TableChord":
        if len(self.c) != len(self.r):
            raise _problem(("c",), self.c, f"a list of {len(self.r)} numbers (one per entry of r)")
        for i in range(1, len(self.r)):
            if self.r[i] <= self.r[i - 1]:
                raise _problem(("r", i), self.r[i],
                               f"a number > {self.r[i - 1]:g} (r must increase strictly)")
        return self


CHORD_EXPECTED = ("a positive number (rectangular chord, m), {shape: elliptic, root: ...} "
                  "or {r: [...], c: [...]}")


def _chord_tag(v: Any) -> Optional[str]:
    """Which chord form `v` is meant to be (None: none recognisable)."""
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return "rect"
    if isinstance(v, dict):
        if "shape" in v or "root" in v:
            return "elliptic"
        if "r" in v or "c" in v:
            return "table"
        return None
    return {EllipticChord: "elliptic", TableChord: "table"}.get(type(v))


Chord = Annotated[
    Union[
        Annotated[PosNum, Tag("rect")],
        Annotated[EllipticChord, Tag("elliptic")],
        Annotated[TableChord, Tag("table")],
    ],
    Discriminator(_chord_tag, custom_error_type="chord", custom_error_message=CHORD_EXPECTED),
]


class InertiaSpec(_Spec):
    """Wing inertia in the wing frame at the base B (docs/model.md §1-2)."""

    Jx: Num = Field(gt=0, description="moment of inertia about the wing normal x_w (kg m^2)")
    Jy: Num = Field(gt=0, description="moment of inertia about the leading edge y_w (kg m^2)")
    Jz: Num = Field(gt=0, description="moment of inertia about z_w, the flap inertia at theta_r = 0 (kg m^2)")
    Jyz: Num = Field(ge=0, description="product of inertia, integral of r*zeta dm (kg m^2)")


class PterostigmaSpec(_Spec):
    """Optional point mass on the wing (added to the inertias, docs/problem-files.md)."""

    mass: Num = Field(ge=0, description="point mass (kg)")
    span_position: Num = Field(ge=0, description="span position r of the mass (m)")
    chord_position: Num = Field(0.0, ge=0, description="distance zeta behind the leading edge (m)")


class WingSpec(_Spec):
    """Wing geometry and inertia (docs/model.md §1, §3)."""

    span: Num = Field(gt=0, description="wing span R (m)")
    chord: Chord = Field(description="chord (m): number, {shape: elliptic, root} or {r, c} table")
    elements: Int = Field(10, ge=1, le=200, description="number of blade elements of equal width")
    inertia: InertiaSpec
    pterostigma: Optional[PterostigmaSpec] = Field(None, description="optional point mass (null: none)")

    @model_validator(mode="after")
    def _check_pterostigma(self) -> "WingSpec":
        p = self.pterostigma
        if p is not None and p.span_position > self.span:
            raise _problem(("pterostigma", "span_position"), p.span_position,
                           f"a number <= span ({self.span:g} m)")
        return self


class FlapSpringSpec(_Spec):
    """Flap spring between drive and wing: G_f = -K1 d - K2 d^3, d = theta_e - theta_f."""

    K1: Num = Field(gt=0, description="linear flap stiffness K_f1 (N m/rad)")
    K2: Num = Field(0.0, ge=0, description="cubic flap stiffness K_f2 (N m/rad^3)")


class RotationSpringSpec(_Spec):
    """Rotation spring and lock of the wing pitch theta_r (full model only)."""

    K1: Num = Field(0.0, ge=0, description="linear rotation stiffness K_r1 (N m/rad)")
    K2: Num = Field(0.0, ge=0, description="cubic rotation stiffness K_r2 (N m/rad^3)")
    K3: Num = Field(ge=0, description="lock stiffness K_r3 (N m/rad)")
    lock_form: Literal["stop", "paper"] = Field("stop", description=(
        "stop: a one-sided stiff spring beyond theta_r*; paper: K3 theta_r where |theta_r| >= theta_r* "
        "(docs/model.md §2)"))
    damping: Num = Field(0.0, ge=0, description="rotational damping mu_r (N m s/rad)")


class AeroSpec(_Spec):
    """Quasi-steady blade-element aerodynamics (docs/model.md §3)."""

    normal_coefficient: Literal["dickinson1999", "whitney2010", "khan2005", "sine"] = Field(
        "dickinson1999", description="normal-force coefficient C_1(alpha) (docs/model.md §3)")
    velocity_point: Num = Field(0.75, ge=0, le=1, description="chord fraction v where velocity is taken (1)")
    pressure_center: Num = Field(0.5, ge=0, le=1, description="chord fraction p of the centre of pressure (1)")
    force_scale: Num = Field(1.0, gt=0, description=(
        "empirical factor kappa on the quasi-steady blade-element force, docs/model.md §3 (1)"))


class LinksSpec(_Spec):
    """The crank-rocker's link lengths (m), docs/model.md §11."""

    ground_m: Num = Field(gt=0, description="ground link d: the crank and rocker pivots' distance (m)")
    crank_m: Num = Field(gt=0, description="crank a (m)")
    coupler_m: Num = Field(gt=0, description="coupler b (m)")
    rocker_m: Num = Field(gt=0, description="rocker c (m)")

    @model_validator(mode="after")
    def _crank_rocker(self) -> "LinksSpec":
        links = (self.ground_m, self.crank_m, self.coupler_m, self.rocker_m)
        if not grashof_crank_rocker(links):
            raise _problem(("crank_m",), self.crank_m, "the shortest link, with shortest + longest <= the "
                           "sum of the other two (Grashof: a crank that turns fully, a rocker that rocks)")
        return self


class HarmonicSpec(_Spec):
    """One term A cos(k omega_e t + phi) of theta_e."""

    order: Int = Field(ge=1, le=50, description="k (1: the drive frequency)")
    amplitude_deg: Num = Field(ge=0, lt=180, description="A (deg)")
    phase_deg: Num = Field(0.0, description="phi (deg)")


class ExcitationSpec(_Spec):
    """Drive theta_e(t): kind cosine, Theta_e cos(omega_e t); harmonics, a sum of them; four_bar, the
    crank-rocker's rocker at constant crank speed (docs/model.md §11)."""

    kind: Literal["cosine", "harmonics", "four_bar"] = Field("cosine", description=(
        "cosine (amplitude_deg), harmonics (harmonics) or four_bar (links)"))
    amplitude_deg: Num = Field(30.0, gt=0, lt=180, description="drive amplitude Theta_e, kind cosine only (deg)")
    frequency_hz: Num = Field(gt=0, description="drive frequency f = omega_e / 2 pi (Hz)")
    links: Optional[LinksSpec] = Field(None, description="kind four_bar: the link lengths (m)")
    harmonics: Optional[list[HarmonicSpec]] = Field(None, description="kind harmonics: the terms, orders distinct")

    @model_validator(mode="after")
    def _kind_keys(self) -> "ExcitationSpec":
        if self.kind == "cosine":
            for key in ("links", "harmonics"):
                if getattr(self, key) is not None:
                    raise _problem((key,), getattr(self, key), f"no {key} (kind cosine: amplitude_deg); "
                                   f"set kind: {'four_bar' if key == 'links' else 'harmonics'}")
            return self
        if "amplitude_deg" in self.model_fields_set:
            raise _problem(("amplitude_deg",), self.amplitude_deg, f"no amplitude_deg: kind {self.kind} sets "
                           "theta_e by its " + ("links" if self.kind == "four_bar" else "harmonics"))
        need = "links" if self.kind == "four_bar" else "harmonics"
        other = "harmonics" if need == "links" else "links"
        if getattr(self, other) is not None:
            raise _problem((other,), getattr(self, other), f"no {other} (kind {self.kind} takes {need})")
        if not getattr(self, need):
            raise _problem((need,), MISSING if getattr(self, need) is None else getattr(self, need),
                           "{ground_m, crank_m, coupler_m, rocker_m}" if need == "links"
                           else "a list of {order, amplitude_deg, phase_deg}, at least one")
        if need == "harmonics":
            orders = [h.order for h in self.harmonics]
            if len(set(orders)) != len(orders):
                raise _problem(("harmonics",), orders, "distinct orders")
        return self

    @model_serializer(mode="wrap")
    def _keys_of_its_kind(self, handler):
        """Only the keys the kind takes (a cosine as {amplitude_deg, frequency_hz})."""
        data = {k: v for k, v in handler(self).items() if v is not None}
        if data.get("kind") == "cosine":
            del data["kind"]
        else:
            del data["amplitude_deg"]
        return data


class DriveTrainSpec(_Spec):
    """Gears, DC motor and friction behind the four-bar's crank (docs/model.md §12)."""

    gear_ratio: PosNum = Field(description="N: motor turns per crank turn (1)")
    efficiency: Num = Field(1.0, gt=0, le=1, description="eta of the gears (1)")
    torque_constant_N_m_per_A: PosNum = Field(description="K_t, also the back-emf constant (N m/A)")
    resistance_ohm: PosNum = Field(description="R_m, the winding's resistance (ohm)")
    no_load_current_A: NonNegNum = Field(0.0, description="I_0 (A)")
    supply_voltage_V: PosNum = Field(description="the supply, which sets the stall torque K_t V / R_m (V)")
    shaft_damping_N_m_s: NonNegNum = Field(0.0, description=(
        "B_s: the friction of the mechanism without the wings, at the crank (N m s/rad)"))
    rocker_inertia_kg_m2: NonNegNum = Field(0.0, description="J_r of each rocker about its pivot (kg m^2)")


class SmoothingSpec(_Spec):
    """Widths of the smooth approximations of sign, abs and max (docs/model.md)."""

    eps_angle: Num = Field(1e-3, gt=0, description="smoothing width for angle arguments eps_theta (rad)")
    eps_velocity: Num = Field(1e-3, gt=0, description="smoothing width for velocity arguments eps_V (m/s)")


class ModelSpec(_Spec):
    """The mechanism: wing, springs, aerodynamics and drive, SI units."""

    type: Literal["full", "decoupled"] = Field("full", description=(
        "full: flap and wing rotation (eq. 1); decoupled: flap only, the wing held at alpha* (eq. 4)"))
    air_density: Num = Field(1.2, gt=0, description="air density rho (kg/m^3)")
    wing: WingSpec
    flap_spring: FlapSpringSpec
    rotation_spring: Optional[RotationSpringSpec] = Field(None, description="required for type: full")
    alpha_star_deg: Num = Field(gt=0, lt=90, description="locked angle of attack alpha* (deg)")
    aero: AeroSpec = AeroSpec()
    excitation: ExcitationSpec
    drive_train: Optional[DriveTrainSpec] = Field(None, description=(
        "the gears and motor behind a four-bar drive (excitation kind four_bar): each orbit's motor operating point"))
    smoothing: SmoothingSpec = SmoothingSpec()

    @model_serializer(mode="wrap")
    def _without_absent_drive_train(self, handler):
        """A model without a drive train is written as before there was one."""
        data = handler(self)
        if data.get("drive_train", 0) is None:
            del data["drive_train"]
        return data

    @model_validator(mode="after")
    def _drive_train_for_four_bar(self) -> "ModelSpec":
        if self.drive_train is not None and self.excitation.kind != "four_bar":
            raise _problem(("drive_train",), {}, "no drive_train: it drives the crank of excitation kind four_bar "
                           f"(the excitation is kind {self.excitation.kind})")
        return self

    @model_validator(mode="after")
    def _rotation_spring_for_full(self) -> "ModelSpec":
        if self.type == "full" and self.rotation_spring is None:
            given = None if "rotation_spring" in self.model_fields_set else MISSING
            raise _problem(("rotation_spring",), given,
                           "a mapping with keys: K1, K2, K3, lock_form, damping (required for type: full)")
        return self


class DiscretizationSpec(_Spec):
    """Collocation mesh of one period."""

    intervals: Int = Field(300, ge=4, description="number of collocation intervals per period")
    degree: Int = Field(3, ge=1, le=9, description="collocation polynomial degree")
    scheme: Literal["radau", "legendre"] = Field("radau", description="collocation points")
    max_intervals: Int = Field(2400, ge=4, description=(
        "cap of the self-refining mesh: an orbit whose CVODES re-integration misses x(0) by more than "
        "verification.periodicity_tolerance is re-solved on a mesh twice as fine, up to this many intervals"))

    @model_validator(mode="after")
    def _cap(self) -> "DiscretizationSpec":
        if self.max_intervals < self.intervals:
            raise _problem(("max_intervals",), self.max_intervals, f"a value >= intervals ({self.intervals})")
        return self


class VerificationSpec(_Spec):
    """Acceptance tolerances of a computed orbit (this project's own section).

    - `periodicity_tolerance`: largest ||x(T) - x(0)|| in the scaled state
      (theta_f, theta_r, dtheta_f/omega_e, dtheta_r/omega_e) after re-integrating
      one period, for the study to count as a success.
    - `energy_tolerance`: relative energy-balance error |P_in - P_aero - P_damp| / P_in
      above which the result is flagged.
    - `integrator_tolerance`: relative and absolute tolerance of the CVODES check integration.
    """

    periodicity_tolerance: Num = Field(1e-2, gt=0, description="max scaled periodicity residual (1)")
    energy_tolerance: Num = Field(1e-3, gt=0, description="max relative energy-balance error (1)")
    integrator_tolerance: Num = Field(1e-10, gt=0, description="CVODES rel/abs tolerance (1)")


def _study_tag(v: Any) -> Optional[str]:
    if isinstance(v, dict):
        return v.get("kind", "orbit")
    return getattr(v, "kind", None)


Study = Annotated[
    Union[tuple(Annotated[cls, Tag(kind)] for kind, cls in STUDY_KINDS.items())],
    Discriminator(_study_tag),
]

_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*")


class ProblemSpec(_Spec):
    """The whole problem file, defaults filled in."""

    format: Literal["thorax-ocp/1"] = Field(description="the format of problem files")
    name: str = Field(strict=True, max_length=200, description="names the result files (letters, digits, _, -, .)")
    description: str = Field("", strict=True, description="free text, copied into the result")
    model: ModelSpec
    discretization: DiscretizationSpec = DiscretizationSpec()
    verification: VerificationSpec = VerificationSpec()
    study: Study = OrbitStudy()
    mechanism: Optional[dict[str, Any]] = Field(None, description=(
        "informational: the builder's data of a tuned mechanism (written into <name>.spec.yaml by a "
        "codesign study); not used by any study"))

    @field_validator("name")
    @classmethod
    def _safe_name(cls, v: str) -> str:
        if not _NAME.fullmatch(v):
            raise ValueError("a file-safe name: letters, digits, _, - and . (not starting with . or -)")
        return v

    @model_validator(mode="after")
    def _study_fits_model(self) -> "ProblemSpec":
        study, where = self.study, ("study",)
        if self.model.excitation.kind != "cosine":
            drive_rules.no_drive_amplitude(self)
        drive_rules.drive_requirements_fit_model(self)
        if study.kind == "ensemble":
            self._ensemble_fits_model()
            study, where = study.base, ("study", "base")
        if study.kind == "fit":
            for path in study.parameters:
                self._nominal(where + ("parameters", path), path)
        if study.kind != "codesign":
            return self
        for name in study.variables:
            if self.model.type == "decoupled" and name in ROTATIONAL_DESIGN:
                raise _problem(where + ("variables", name), {}, "a variable of the decoupled model: "
                               + ", ".join(n for n in DESIGN_NAMES if n not in ROTATIONAL_DESIGN)
                               + f" ({name} acts on the wing rotation, which eq. 4 does not model)")
            if name == "pterostigma_mass" and self.model.wing.pterostigma is None:
                raise _problem(("model", "wing", "pterostigma"), None,
                               "a pterostigma {mass, span_position, chord_position} (its mass is a design variable)")
        if study.patterns and self.model.type != "full":
            raise _problem(where + ("patterns",), True, "false (the Fig. 8 patterns need model type full)")
        return self

    def _nominal(self, where: tuple, path: str) -> float:
        """The model's value of a key path (file units); an error at `where` if its section is absent."""
        node = self
        for key in canonical_key_path(path).split("."):
            node = getattr(node, key) if node is not None else None
        if node is None:
            section = path.rsplit(".", 1)[0]
            raise _problem(where, {}, f"a parameter the model has ({section} is absent"
                           + (": the decoupled model has no rotation spring)" if "rotation_spring" in path else ")"))
        return float(node)

    def _ensemble_fits_model(self) -> None:
        st = self.study
        for path, d in st.parameters.items():
            nominal = self._nominal(("study", "parameters", path), path)
            if nominal == 0 and (d.relative_sd is not None or d.relative_half_width is not None):
                key = "relative_sd" if d.relative_sd is not None else "relative_half_width"
                raise _problem(("study", "parameters", path, key), getattr(d, key),
                               f"sd or half_width: the nominal value of {path} is 0")
            if d.distribution == "lognormal" and d.median is None and nominal <= 0:
                raise _problem(("study", "parameters", path, "median"), MISSING,
                               f"a median > 0 (the nominal value of {path} is {nominal:g})")
        for name, g in st.groups.items():
            for i, path in enumerate(g.paths):
                if self._nominal(("study", "groups", name, "paths", i), path) == 0:
                    raise _problem(("study", "groups", name, "paths", i), path, "a parameter whose nominal value is not 0")

    def to_dict(self) -> dict:
        """Plain dict (defaults filled in), ready to dump as YAML."""
        return self.model_dump(mode="python", by_alias=True)

    def with_updates(self, path: str, value: object) -> "ProblemSpec":
        """A new validated spec with the dotted key `path` set to `value`."""
        data = self.to_dict()
        *parents, last = path.split(".")
        node: Any = data
        for key in parents:
            node = node.get(key) if isinstance(node, dict) else None
        if not isinstance(node, dict) or not last:
            raise ProblemError([(path or "(empty path)", value, "a key path of an existing section, "
                                              "e.g. model.excitation.frequency_hz")])
        node[last] = value
        return parse_problem(data)


# ---------------------------------------------------------------------------
# ValidationError -> ProblemError
# ---------------------------------------------------------------------------

_TAGGED = {"chord": {"rect": None, "elliptic": EllipticChord, "table": TableChord},
           "study": dict(STUDY_KINDS)}


def _submodel(annotation: Any) -> Optional[type[BaseModel]]:
    """The model class of a field annotation (unwrapping Optional)."""
    for a in (annotation, *get_args(annotation)):
        if isinstance(a, type) and issubclass(a, BaseModel):
            return a
    return None


def _walk(loc: tuple) -> tuple[list, Optional[type[BaseModel]], Any]:
    """Path of `loc` without union tags, the model class there and the last field."""
    parts: list = []
    cls: Optional[type[BaseModel]] = ProblemSpec
    field, tags = None, None
    for item in loc:
        if tags is not None and item in tags:  # union tag inserted by pydantic
            cls, tags = tags[item], None
            continue
        parts.append(item)
        field = cls.model_fields.get(item) if cls is not None and isinstance(item, str) else None
        tags = _TAGGED.get(item) if field is not None else None
        cls = _submodel(field.annotation) if field is not None and tags is None else None
    return parts, cls, field


def _path(parts: list) -> str:
    parts = [p for p in parts if p != "[key]"]      # pydantic's marker of a bad mapping key
    text = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in parts).lstrip(".")
    return text or "(top level)"


def _one_of(options) -> str:
    options = [str(o) for o in options]
    return options[0] if len(options) == 1 else "one of: " + ", ".join(options)


def _keys(cls: type[BaseModel]) -> str:
    return ", ".join(cls.model_fields)


def _describe(field: Any) -> str:
    """Plain-words description of what a field takes (for missing keys)."""
    if field is WingSpec.model_fields["chord"]:
        return CHORD_EXPECTED
    ann = field.annotation
    if get_origin(ann) is dict:
        return f"a mapping of {field.description}"
    if (cls := _submodel(ann)) is not None:
        return f"a mapping with keys: {_keys(cls)}"
    if get_origin(ann) is Literal:
        return _one_of(get_args(ann))
    text = {int: "an integer", float: "a number", str: "a string"}.get(ann, "a value")
    bounds = [f"{op} {getattr(m, attr):g}" for m in field.metadata
              for attr, op in (("gt", ">"), ("ge", ">="), ("lt", "<"), ("le", "<="))
              if getattr(m, attr, None) is not None]
    if bounds:
        text += " " + " and ".join(bounds)
    return f"{text}, {field.description}" if field.description else text


_TYPE_WORDS = {
    "float_type": "a number", "float_parsing": "a number", "finite_number": "a finite number",
    "int_type": "an integer", "int_parsing": "an integer", "int_from_float": "an integer",
    "string_type": "a string", "bool_type": "true or false", "list_type": "a list",
}
_BOUNDS = {"greater_than": ("gt", ">"), "greater_than_equal": ("ge", ">="),
           "less_than": ("lt", "<"), "less_than_equal": ("le", "<=")}


def _issue(err: dict) -> tuple[str, object, str]:
    """Turn one pydantic error into (path, value, expected)."""
    kind, ctx, value = err["type"], err.get("ctx", {}), err.get("input")
    parts, cls, field = _walk(err["loc"])
    if kind == "missing":
        return _path(parts), MISSING, _describe(field) if field is not None else "a value"
    if kind == "extra_forbidden":
        parent = _walk(err["loc"][:-1])[1]
        allowed = _keys(parent) if parent is not None else "(none)"
        return _path(parts), value, f"unknown key; expected one of: {allowed}"
    if kind == "problem":  # raised by our own validators
        return _path(parts + list(ctx["sub"])), ctx["value"], ctx["expected"]
    if kind == "chord" or err["loc"][-1:] == ("rect",):  # chord form unknown or not > 0
        return _path(parts), value, CHORD_EXPECTED
    if kind == "union_tag_invalid":  # so far only study.kind
        expected = "one of: " + ", ".join(STUDY_KINDS)
        planned = [k for k in PLANNED_STUDY_KINDS if k not in STUDY_KINDS]
        if planned:
            verb = "is" if len(planned) == 1 else "are"
            expected += f" ({' and '.join(planned)} {verb} not available in this version)"
        return _path(parts + ["kind"]), ctx["tag"], expected
    if kind == "union_tag_not_found":  # study given as a non-mapping
        return _path(parts), value, "a mapping such as {kind: orbit}"
    if kind in ("model_type", "dict_type"):
        return _path(parts), value, f"a mapping with keys: {_keys(cls)}" if cls else "a mapping"
    if kind in _BOUNDS:
        attr, op = _BOUNDS[kind]
        noun = "an integer" if field is not None and field.annotation is int else "a number"
        return _path(parts), value, f"{noun} {op} {ctx[attr]:g}"
    if kind == "too_short":
        return _path(parts), value, f"a list of at least {ctx['min_length']} items"
    if kind == "literal_error":
        return _path(parts), value, _one_of(re.findall(r"'([^']*)'", ctx["expected"]))
    if kind == "value_error":
        return _path(parts), value, str(ctx["error"])
    return _path(parts), value, _TYPE_WORDS.get(kind, err["msg"])


def parse_problem(data: object) -> ProblemSpec:
    """Validate a problem (the mapping read from a problem file)."""
    if not isinstance(data, dict):
        raise ProblemError([("(top level)", data, "a mapping of keys (format, name, model, ...)")])
    try:
        return ProblemSpec.model_validate(data)
    except ValidationError as exc:
        raise ProblemError([_issue(e) for e in exc.errors()]) from None


def problem_json_schema() -> dict:
    """JSON schema of the problem file."""
    return ProblemSpec.model_json_schema()
