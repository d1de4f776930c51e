"""From a validated problem to the numerical objects: model structure, parameter vector, mesh.

Maps the docs/problem-files.md problem keys onto `model.PARAMETERS` (SI, radians)
through the catalog of scalars (`catalog`), resolves the problem key paths of
scalar parameters (e.g. `model.flap_spring.K2`) for the studies that vary one
(continuation), and turns a codesign study into the objects of the package
`codesign`, a fit study into those of `fit` and an ensemble into its sampling plan.
"""
from __future__ import annotations

import numpy as np

from . import catalog
from .codesign import DesignVariable, Objective, OperatingPoint, Requirements
from .collocation import Mesh
from .fit import FitParameter
from .measurements import COLUMNS, Measurements
from .metrics import GRAM_FORCE
from .model import PARAM_LAYOUT, ModelStructure
from .problem import EllipticChord, ProblemSpec, TableChord
from .sampling import Distribution, Group, Plan
from .spec_base import MISSING, ProblemError

DEG = np.pi / 180


def model_structure(spec: ProblemSpec) -> ModelStructure:
    m = spec.model
    chord = m.wing.chord
    kwargs = {}
    if isinstance(chord, EllipticChord):
        shape = "elliptic"
    elif isinstance(chord, TableChord):
        shape = "table"
        kwargs = {"chord_table": (tuple(chord.r), tuple(chord.c)), "table_span": m.wing.span}
    else:
        shape = "rectangular"
    return ModelStructure(
        kind=m.type, elements=m.wing.elements, chord_shape=shape,
        normal_coefficient=m.aero.normal_coefficient,
        lock_form=m.rotation_spring.lock_form if m.rotation_spring else "stop", **kwargs)


def resolve(spec: ProblemSpec, path: str):
    """The value (file units) of the dotted key `path` of a problem; None where an optional
    section on the way is absent (e.g. model.wing.pterostigma.mass without a pterostigma)."""
    node = spec
    for key in catalog.canonical_key_path(path).split("."):
        if node is None:
            return None
        if key not in type(node).model_fields:
            raise KeyError(f"no key {key!r} in {path!r}")
        node = getattr(node, key)
    return node


def parameter_vector(spec: ProblemSpec) -> np.ndarray:
    """The model parameter vector p of a problem (docs/model.md units: SI, rad): every scalar of the
    catalog from its key path (its `absent` value where the file has none), and the chord."""
    chord = spec.model.wing.chord
    values = {"chord": chord.root if isinstance(chord, EllipticChord) else
              (0.0 if isinstance(chord, TableChord) else chord)}
    for s in catalog.SCALARS:
        value = None if s.key_path is None else resolve(spec, s.key_path)
        values[s.parameter] = s.absent if value is None else s.to_si(value)
    return PARAM_LAYOUT.pack(values)


def mesh(spec: ProblemSpec) -> Mesh:
    d = spec.discretization
    return Mesh(intervals=d.intervals, degree=d.degree, scheme=d.scheme)


def key_path_parameter(path: str) -> tuple[str, float]:
    """(model parameter name, factor from file units to SI/rad) of a key path or alias."""
    s = catalog.key_path(path)
    return s.parameter, s.factor


# -- co-design ---------------------------------------------------------------
def design_variables(spec: ProblemSpec, p: np.ndarray) -> list:
    """The design variables of a codesign study, with bounds and starting values (file units)."""
    q = PARAM_LAYOUT.unpack(p)
    out = []
    for name, v in spec.study.variables.items():
        s = catalog.design(name)
        out.append(DesignVariable(name, s.lower if v.lower is None else v.lower,
                                  s.upper if v.upper is None else v.upper,
                                  s.from_si(q[s.parameter]) if v.initial is None else v.initial))
    return out


def operating_points(spec: ProblemSpec) -> list:
    points = spec.study.operating_points
    if not points:
        return [OperatingPoint({}, 1.0, f"{spec.model.excitation.frequency_hz:g} Hz")]
    out = []
    for pt in points:
        overrides, label = {}, []
        if pt.frequency_hz is not None:
            overrides["omega_e"] = 2 * np.pi * pt.frequency_hz
            label.append(f"{pt.frequency_hz:g} Hz")
        if pt.amplitude_deg is not None:
            overrides["Theta_e"] = pt.amplitude_deg * DEG
            label.append(f"Theta_e {pt.amplitude_deg:g} deg")
        out.append(OperatingPoint(overrides, pt.weight, ", ".join(label) or "model excitation"))
    return out


def objective(spec: ProblemSpec):
    o = spec.study.objective
    return Objective(o.kind, o.w1, o.w2, o.L_ref_gf * GRAM_FORCE, o.aggregate)


def requirements(spec: ProblemSpec):
    c = spec.study.constraints
    return Requirements(
        min_lift_N=None if c.min_lift_gf is None else c.min_lift_gf * GRAM_FORCE,
        max_aero_power_W=c.max_aero_power_W,
        max_stroke_amplitude=None if c.max_stroke_amplitude_deg is None else c.max_stroke_amplitude_deg * DEG,
        max_rotation_amplitude=None if c.max_rotation_amplitude_deg is None else c.max_rotation_amplitude_deg * DEG,
        max_floquet_modulus=c.max_floquet_modulus, require_stable=c.stable)


# -- fit ---------------------------------------------------------------------
def fit_parameters(spec: ProblemSpec) -> list[FitParameter]:
    """The fitted parameters of a fit study, with bounds and starting values (file units)."""
    out = []
    for path, v in spec.study.parameters.items():
        s = catalog.key_path(path)
        out.append(FitParameter(path, s.lower if v.lower is None else v.lower, s.upper if v.upper is None else v.upper,
                                resolve(spec, path) if v.initial is None else v.initial))
    return out


def fit_start(spec: ProblemSpec) -> np.ndarray:
    """The model parameter vector with the fitted parameters at their starting values."""
    q = PARAM_LAYOUT.unpack(parameter_vector(spec))
    for par in fit_parameters(spec):
        q[par.scalar.parameter] = par.scalar.to_si(par.initial)
    return PARAM_LAYOUT.pack(q)


def fit_sd(spec: ProblemSpec, data: Measurements) -> np.ndarray:
    """The standard deviation of every data value (rows x `measurements.COLUMNS`, NaN where none is
    measured): weights sd: the row's <name>_sd, else study.sd; equal: 1. Raises `ProblemError` where a
    value has none, or where the data hold fewer values than the fit has parameters (weights equal:
    no more)."""
    st, n = spec.study, data.frequency_hz.size
    sd = np.full((n, len(COLUMNS)), np.nan)
    issues = []
    for i, name in enumerate(COLUMNS):
        if name not in data.values:
            continue
        measured = np.isfinite(data.values[name])
        if st.weights == "equal":
            sd[measured, i] = 1.0
            continue
        column = np.where(np.isfinite(data.sd[name]), data.sd[name], st.sd.get(name, np.nan))
        missing = measured & ~np.isfinite(column)
        if missing.any():
            line = data.lines[int(np.argmax(missing))]
            issues.append((f"study.sd.{name}", MISSING, f"a standard deviation of {name} (file units): {data.source} "
                           f"line {line} has a value and no {name}_sd; or weights: equal"))
        sd[measured, i] = column[measured]
    k = len(st.parameters)
    needed = k + 1 if st.weights == "equal" else k
    if data.count < needed:
        issues.append(("study.data", f"{data.count} values in {data.source}",
                       f"at least {needed} measured values for {k} fitted parameter(s)"
                       + (" (weights equal estimate the scatter too)" if st.weights == "equal" else "")))
    if issues:
        raise ProblemError(issues)
    return sd


# -- ensemble ----------------------------------------------------------------
def base_problem(spec: ProblemSpec) -> ProblemSpec:
    """The problem each sample of an ensemble varies: the file's, its study the ensemble's base."""
    return spec.model_copy(update={"study": spec.study.base})


def _distribution(d, nominal: float, lower: float, upper: float) -> Distribution:
    """A plan's distribution of one sampled value (file units) about its nominal value, truncated
    at [lower, upper] (normal)."""
    if d.grid is not None:
        return Distribution.grid(d.grid_values())
    if d.distribution == "normal":
        sd = d.sd if d.sd is not None else d.relative_sd * abs(nominal)
        return Distribution.normal(nominal if d.mean is None else d.mean, sd, lower, upper)
    if d.distribution == "lognormal":
        return Distribution.lognormal(nominal if d.median is None else d.median, d.relative_sd)
    if d.lower is not None:
        return Distribution.uniform(d.lower, d.upper)
    half = d.half_width if d.half_width is not None else d.relative_half_width * abs(nominal)
    return Distribution.uniform(nominal - half, nominal + half)


def ensemble_plan(spec: ProblemSpec) -> Plan:
    """The sampling plan of an ensemble study: its parameters (key paths, file units, about the
    problem's values, a normal truncated at the catalog's bounds) and groups (factors about 1)."""
    st = spec.study
    parameters = []
    for path, d in st.parameters.items():
        s = catalog.key_path(path)
        parameters.append((catalog.canonical_key_path(path), _distribution(d, resolve(spec, path), s.lower, s.upper)))
    groups, nominal = [], {}
    for name, g in st.groups.items():
        values = {path: resolve(spec, path) for path in g.paths}
        nominal.update(values)
        # the factor stays where every path stays within its bounds
        lower = max(catalog.key_path(p).lower / v if v > 0 else -np.inf for p, v in values.items())
        upper = min(catalog.key_path(p).upper / v if v > 0 else np.inf for p, v in values.items())
        groups.append(Group(name, tuple(g.paths), _distribution(g, 1.0, max(lower, 0.0), upper)))
    return Plan(st.method, st.samples, st.seed, tuple(parameters), tuple(groups), tuple(nominal.items()))
