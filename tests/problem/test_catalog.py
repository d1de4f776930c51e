"""The catalog of scalar parameters and design variables (`catalog`) against the problem schema
(`problem`), the model's parameters (`model.PARAMETERS`) and the problem files.

- every key path is a numeric field of the schema, with the same unit in its description;
- the schema's numeric model fields are exactly the catalog's key paths, and a sweep accepts
  exactly those (plus the alias frequency_hz);
- every design variable maps to a model parameter; bounds and scales are consistent with the
  schema's own limits and the study's defaults;
- the parameter vector of a problem file against values written out here by hand.
"""
from __future__ import annotations

import math
import re
from typing import Union, get_args, get_origin

import numpy as np
import pytest
from cases import ROOT
from pydantic import BaseModel

from thorax_ocp.design import inputs as design_inputs
from thorax_ocp.model.thorax import PARAM_LAYOUT, PARAMETER_NAMES
from thorax_ocp.problem import catalog, model_values
from thorax_ocp.problem.fields import DesignName, ProblemError
from thorax_ocp.problem.files import load_problem_file
from thorax_ocp.problem.schema import ProblemSpec, parse_problem

CASE_B = ROOT / "problems" / "delaware_case_b.yaml"


def _model_class(annotation):
    for a in (annotation, *get_args(annotation)):
        if isinstance(a, type) and issubclass(a, BaseModel):
            return a
    return None


def schema_field(path: str):
    """The pydantic field of a dotted key path of the problem schema."""
    cls, field = ProblemSpec, None
    for key in path.split("."):
        assert cls is not None and key in cls.model_fields, f"{path}: no key {key!r}"
        field = cls.model_fields[key]
        cls = _model_class(field.annotation)
    return field


def numeric_leaves(cls=ProblemSpec.model_fields["model"].annotation, prefix="model") -> set[str]:
    """Key paths of every scalar number (float) field below `model` of the schema."""
    out = set()
    for name, field in cls.model_fields.items():
        sub = _model_class(field.annotation)
        if sub is not None:
            out |= numeric_leaves(sub, f"{prefix}.{name}")
        elif field.annotation is float or (get_origin(field.annotation) is Union
                                           and float in get_args(field.annotation)
                                           and len(get_args(field.annotation)) == 2):
            out.add(f"{prefix}.{name}")
    return out


def schema_limits(field) -> tuple[float, float]:
    lo, hi = -math.inf, math.inf
    for m in field.metadata:
        for attr in ("gt", "ge"):
            if getattr(m, attr, None) is not None:
                lo = getattr(m, attr)
        for attr in ("lt", "le"):
            if getattr(m, attr, None) is not None:
                hi = getattr(m, attr)
    return lo, hi


@pytest.mark.parametrize("path", list(catalog.KEY_PATHS), ids=str)
def test_key_path_is_a_schema_field_with_the_same_unit(path):
    field = schema_field(path)
    units = re.findall(r"\(([^()]*)\)\s*$", field.description or "")
    assert units, f"{path}: no unit in {field.description!r}"
    assert units[-1] == catalog.KEY_PATHS[path].unit


def test_schema_numbers_are_exactly_the_catalog_key_paths():
    """The chord (a number or a shape) is the one scalar-like key outside the catalog, besides the drive
    train's, which enter no equation of motion (an orbit's motor is worked out after it is solved)."""
    leaves = {p for p in numeric_leaves() if not p.startswith("model.drive_train.")}
    assert leaves - {"model.wing.chord"} == set(catalog.KEY_PATHS)


def test_every_scalar_is_a_model_parameter_and_every_design_variable_too():
    names = [s.parameter for s in catalog.SCALARS]
    assert len(set(names)) == len(names) and set(names) <= set(PARAMETER_NAMES)
    assert set(PARAMETER_NAMES) - set(names) == {"chord"}
    for name, s in catalog.DESIGN.items():
        assert s.design == name and s.parameter in PARAMETER_NAMES
        assert catalog.by_parameter(s.parameter) is s
    assert get_args(DesignName) == catalog.DESIGN_NAMES
    assert len(catalog.DESIGN_NAMES) == 11
    assert set(catalog.ROTATIONAL_DESIGN) == {"K_r1", "K_r2", "delta_Jy", "delta_Jyz", "mu_r"}
    assert catalog.design("frequency_hz").to_si(10.0) == pytest.approx(20 * np.pi)
    assert catalog.design("alpha_star_deg").from_si(np.pi / 4) == pytest.approx(45.0)


@pytest.mark.parametrize("scalar", catalog.SCALARS, ids=lambda s: s.parameter)
def test_bounds_and_scales_are_consistent(scalar):
    assert scalar.lower < scalar.upper
    assert scalar.lower <= scalar.scale <= scalar.upper and scalar.scale > 0
    assert scalar.factor > 0
    if scalar.key_path is not None:
        lo, hi = schema_limits(schema_field(scalar.key_path))
        assert lo <= scalar.lower and scalar.upper <= hi, (lo, hi)


def test_design_bounds_of_a_study_are_the_catalogs():
    """Default bounds of every design variable as a study fills them in (eqs. 6-7 and positivity)."""
    data = load_problem_file(CASE_B).to_dict()
    data["study"] = {"kind": "codesign", "variables": {name: {} for name in catalog.DESIGN_NAMES}}
    spec = parse_problem(data)
    p = model_values.parameter_vector(spec)
    variables = design_inputs.design_variables(spec, p)
    assert [v.name for v in variables] == list(catalog.DESIGN_NAMES)
    bounds = {v.name: (v.lower, v.upper) for v in variables}
    assert bounds["delta_Jy"] == bounds["delta_Jyz"] == (0.5, 2.0)
    for name in ("K_r1", "K_r2", "mu_r", "K_f1", "K_f2", "frequency_hz", "pterostigma_mass"):
        assert bounds[name] == (0.0, math.inf)
    assert bounds["alpha_star_deg"] == bounds["amplitude_deg"] == (0.0, 90.0)
    initial = {v.name: v.initial for v in variables}
    assert initial["frequency_hz"] == pytest.approx(spec.model.excitation.frequency_hz, rel=1e-15)
    assert initial["alpha_star_deg"] == pytest.approx(spec.model.alpha_star_deg, rel=1e-15)
    assert initial["pterostigma_mass"] == spec.model.wing.pterostigma.mass
    assert initial["delta_Jy"] == 1.0
    # the rotational variables are refused for the decoupled model
    for name in catalog.ROTATIONAL_DESIGN:
        decoupled = {**data, "model": {**data["model"], "type": "decoupled"},
                     "study": {"kind": "codesign", "variables": {name: {}}}}
        with pytest.raises(ProblemError) as err:
            parse_problem(decoupled)
        assert [issue[0] for issue in err.value.issues] == [f"study.variables.{name}"]


def test_sweep_accepts_exactly_the_catalog_key_paths():
    data = load_problem_file(CASE_B).to_dict()

    def sweep(parameter):
        return parse_problem({**data, "study": {"kind": "sweep", "parameter": parameter, "start": 1.0,
                                                "stop": 2.0, "step": 0.05, "max_step": 0.5}})

    for path in [*catalog.KEY_PATHS, "frequency_hz"]:
        assert sweep(path).study.parameter == path
    for path in ("model.wing.chord", "model.wing.elements", "model.aero.normal_coefficient", "model.type",
                 "model.flap_spring", "delta_Jy", "K_r1"):
        with pytest.raises(ProblemError) as err:
            sweep(path)
        path_given, _, expected = err.value.issues[0]
        assert path_given == "study.parameter" and "model.aero.force_scale" in expected   # lists the key paths


def test_force_scale_sweep_validates_and_resolves():
    data = load_problem_file(CASE_B).to_dict()
    spec = parse_problem({**data, "study": {"kind": "sweep", "parameter": "model.aero.force_scale",
                                            "start": 1.0, "stop": 0.6, "step": 0.02, "max_step": 0.1}})
    assert model_values.key_path_parameter(spec.study.parameter) == ("kappa", 1.0)
    assert spec.model.aero.force_scale == 1.0
    bad = {**data, "model": {**data["model"], "aero": {**data["model"]["aero"], "force_scale": 0.0}}}
    with pytest.raises(ProblemError) as err:
        parse_problem(bad)
    assert [(issue[0], issue[1]) for issue in err.value.issues] == [("model.aero.force_scale", 0.0)]


def test_parameter_vector_of_a_problem_file():
    """Case B (pterostigma, rotation spring) against its file's values converted here by hand."""
    spec = load_problem_file(CASE_B)
    m = spec.model
    q = PARAM_LAYOUT.unpack(model_values.parameter_vector(spec))
    expected = {
        "rho": m.air_density, "span": m.wing.span, "chord": m.wing.chord,
        "Jx": m.wing.inertia.Jx, "Jy": m.wing.inertia.Jy, "Jz": m.wing.inertia.Jz, "Jyz": m.wing.inertia.Jyz,
        "m_pt": m.wing.pterostigma.mass, "r_pt": m.wing.pterostigma.span_position,
        "zeta_pt": m.wing.pterostigma.chord_position, "delta_Jy": 1.0, "delta_Jyz": 1.0,
        "K_f1": m.flap_spring.K1, "K_f2": m.flap_spring.K2, "K_r1": m.rotation_spring.K1,
        "K_r2": m.rotation_spring.K2, "K_r3": m.rotation_spring.K3, "mu_r": m.rotation_spring.damping,
        "alpha_star": np.radians(m.alpha_star_deg), "v_point": m.aero.velocity_point, "p_cp": m.aero.pressure_center,
        "kappa": m.aero.force_scale, "Theta_e": np.radians(m.excitation.amplitude_deg),
        "omega_e": 2 * np.pi * m.excitation.frequency_hz, "eps_theta": m.smoothing.eps_angle,
        "eps_V": m.smoothing.eps_velocity, "L_ground": 1.0, "L_crank": 1.0, "L_coupler": 1.0, "L_rocker": 1.0,
    }
    assert set(expected) == set(PARAMETER_NAMES)
    for name, value in expected.items():
        assert q[name] == pytest.approx(value, rel=1e-15), name
    # without the optional sections: no pterostigma, no rotation spring (decoupled model)
    data = spec.to_dict()
    data["model"] = {**data["model"], "type": "decoupled", "rotation_spring": None}
    data["model"]["wing"] = {**data["model"]["wing"], "pterostigma": None}
    q = PARAM_LAYOUT.unpack(model_values.parameter_vector(parse_problem(data)))
    assert all(q[n] == 0.0 for n in ("m_pt", "r_pt", "zeta_pt", "K_r1", "K_r2", "K_r3", "mu_r"))
    assert model_values.resolve(parse_problem(data), "model.wing.pterostigma.mass") is None


def test_sensitivity_units():
    assert catalog.unit_of("K_r2") == "N m/rad^3" and catalog.unit_of("frequency_hz") == "Hz"
    assert catalog.unit_of("delta_Jy") == "unit (scaling factor)"
