"""Problem file validation (problem.py) and file helpers (io.py)."""

import dataclasses
import os

import numpy as np
import pytest
import yaml

from thorax_ocp.output import files as output_files
from thorax_ocp.output.files import atomic_write_bytes, atomic_write_text, dump_yaml, to_builtin
from thorax_ocp.problem.fields import MISSING, ProblemError
from thorax_ocp.problem.files import load_problem_file, load_yaml_file
from thorax_ocp.problem.schema import EllipticChord, TableChord, parse_problem, problem_json_schema
from thorax_ocp.problem.study_sections import OrbitStudy


def case_a() -> dict:
    """Case A of docs/model.md §8 (no pterostigma)."""
    return {
        "format": "thorax-ocp/1",
        "name": "delaware_case_a",
        "model": {
            "wing": {
                "span": 0.13, "chord": 0.020, "elements": 10,
                "inertia": {"Jx": 1.516e-6, "Jy": 1.6e-8, "Jz": 1.5e-6, "Jyz": 7.2e-8},
            },
            "flap_spring": {"K1": 0.008, "K2": 0.001},
            "rotation_spring": {"K1": 1e-4, "K2": 5e-5, "K3": 0.2, "damping": 2e-7},
            "alpha_star_deg": 25,
            "excitation": {"amplitude_deg": 30, "frequency_hz": 10},
        },
    }


def errors_of(data) -> ProblemError:
    with pytest.raises(ProblemError) as info:
        parse_problem(data)
    return info.value


def edited(change) -> dict:
    data = case_a()
    change(data)
    return data


# --- valid input -----------------------------------------------------------

def test_valid_parse_fills_defaults():
    spec = parse_problem(case_a())
    m = spec.model
    assert m.type == "full" and m.air_density == 1.2
    assert m.wing.chord == 0.02 and m.wing.pterostigma is None
    assert m.rotation_spring.K3 == 0.2 and m.rotation_spring.lock_form == "stop"
    assert m.aero.normal_coefficient == "dickinson1999" and m.aero.velocity_point == 0.75
    assert m.smoothing.eps_angle == 1e-3 and m.smoothing.eps_velocity == 1e-3
    assert isinstance(m.alpha_star_deg, float) and m.alpha_star_deg == 25.0  # int accepted
    assert spec.discretization.intervals == 300 and spec.discretization.scheme == "radau"  # README: why 300
    assert spec.verification.periodicity_tolerance == 1e-2
    assert isinstance(spec.study, OrbitStudy) and spec.study.samples == 201
    assert spec.description == ""


def test_spec_is_frozen():
    spec = parse_problem(case_a())
    with pytest.raises(Exception):
        spec.name = "other"


def test_to_dict_round_trip():
    spec = parse_problem(case_a())
    d = spec.to_dict()
    assert d["model"]["aero"]["pressure_center"] == 0.5  # defaults filled in
    assert d["study"] == {"kind": "orbit", "samples": 201, "solver": "auto", "startup": True}
    assert d["discretization"] == {"intervals": 300, "degree": 3, "scheme": "radau", "max_intervals": 2400}
    assert parse_problem(d) == spec
    # plain types only: survives a YAML round trip unchanged
    assert parse_problem(yaml.safe_load(dump_yaml(d))) == spec


@pytest.mark.parametrize("chord, cls", [
    ({"shape": "elliptic", "root": 0.05}, EllipticChord),
    ({"r": [0, 0.065, 0.13], "c": [0.02, 0.025, 0.0]}, TableChord),
])
def test_chord_forms(chord, cls):
    spec = parse_problem(edited(lambda d: d["model"]["wing"].update(chord=chord)))
    assert isinstance(spec.model.wing.chord, cls)
    assert parse_problem(spec.to_dict()) == spec


def test_decoupled_needs_no_rotation_spring():
    data = edited(lambda d: d["model"].update(type="decoupled"))
    del data["model"]["rotation_spring"]
    assert parse_problem(data).model.rotation_spring is None


def test_pterostigma_and_optional_sections():
    data = case_a()
    data["model"]["wing"]["pterostigma"] = {"mass": 5e-5, "span_position": 0.13}
    data["discretization"] = {"intervals": 40, "degree": 4, "scheme": "legendre"}
    data["study"] = {"samples": 101}  # kind defaults to orbit
    spec = parse_problem(data)
    assert spec.model.wing.pterostigma.chord_position == 0.0
    assert spec.discretization.degree == 4 and spec.study.kind == "orbit"


# --- invalid input: message names the path and the value -------------------

def assert_issue(err: ProblemError, path: str, value_text: str, expected_part: str = ""):
    lines = [line for line in str(err).splitlines() if line.startswith(path + ":")]
    assert lines, f"no issue for {path!r} in:\n{err}"
    assert value_text in lines[0] and expected_part in lines[0], lines[0]


def test_unknown_key_top_level():
    err = errors_of(edited(lambda d: d.update(spam=1)))
    assert_issue(err, "spam", "got 1", "unknown key; expected one of: format, name")


def test_unknown_key_nested():
    err = errors_of(edited(lambda d: d["model"]["wing"].update(spam="eggs")))
    assert_issue(err, "model.wing.spam", "'eggs'", "one of: span, chord, elements, inertia")
    assert err.issues == [("model.wing.spam", "eggs",
                           "unknown key; expected one of: span, chord, elements, inertia, pterostigma")]


def test_string_for_number():
    err = errors_of(edited(lambda d: d["model"]["wing"].update(span="long")))
    assert str(err) == "model.wing.span: got 'long'; expected a number"


def test_bool_for_number_and_integer():
    err = errors_of(edited(lambda d: d["model"]["wing"].update(span=True, elements=False)))
    assert_issue(err, "model.wing.span", "got True", "a number")
    assert_issue(err, "model.wing.elements", "got False", "an integer")


def test_float_for_integer():
    err = errors_of(edited(lambda d: d.update(discretization={"intervals": 60.5})))
    assert_issue(err, "discretization.intervals", "60.5", "an integer")


def test_negative_span():
    err = errors_of(edited(lambda d: d["model"]["wing"].update(span=-0.1)))
    assert str(err) == "model.wing.span: got -0.1; expected a number > 0"


@pytest.mark.parametrize("key, value, expected", [
    ("alpha_star_deg", 90, "< 90"),
    ("air_density", 0, "> 0"),
    ("type", "simple", "one of: full, decoupled"),
])
def test_bad_model_values(key, value, expected):
    err = errors_of(edited(lambda d: d["model"].update({key: value})))
    assert_issue(err, f"model.{key}", repr(value), expected)


def test_missing_span():
    err = errors_of(edited(lambda d: d["model"]["wing"].pop("span")))
    assert err.issues[0][:2] == ("model.wing.span", MISSING)
    assert_issue(err, "model.wing.span", "got nothing (required key missing)", "a number > 0")


def test_missing_rotation_spring_for_full():
    err = errors_of(edited(lambda d: d["model"].pop("rotation_spring")))
    assert_issue(err, "model.rotation_spring", "required key missing", "type: full")


def test_several_issues_reported_together():
    err = errors_of(edited(lambda d: (d["model"]["wing"].pop("span"),
                                      d["model"]["excitation"].update(frequency_hz=-1))))
    assert [i[0] for i in err.issues] == ["model.wing.span", "model.excitation.frequency_hz"]


def test_wrong_format_tag():
    err = errors_of(edited(lambda d: d.update(format="thorax-ocp/2")))
    assert str(err) == "format: got 'thorax-ocp/2'; expected thorax-ocp/1"


def test_missing_format_and_unsafe_name():
    err = errors_of(edited(lambda d: (d.pop("format"), d.update(name="../evil"))))
    assert_issue(err, "format", "required key missing")
    assert_issue(err, "name", "'../evil'", "file-safe name")


@pytest.mark.parametrize("chord", ["wide", -0.02, True, [0.02], {"width": 1}])
def test_bad_chord_gives_one_message(chord):
    err = errors_of(edited(lambda d: d["model"]["wing"].update(chord=chord)))
    assert len(err.issues) == 1
    assert_issue(err, "model.wing.chord", repr(chord), "a positive number (rectangular chord, m)")


def test_bad_chord_table():
    err = errors_of(edited(lambda d: d["model"]["wing"].update(
        chord={"r": [0.0, 0.1, 0.05], "c": [0.02, 0.02, 0.01]})))
    assert_issue(err, "model.wing.chord.r[2]", "0.05", "increase strictly")
    err = errors_of(edited(lambda d: d["model"]["wing"].update(
        chord={"r": [0.0, 0.1], "c": [0.02, -0.01]})))
    assert_issue(err, "model.wing.chord.c[1]", "-0.01", ">= 0")
    err = errors_of(edited(lambda d: d["model"]["wing"].update(
        chord={"r": [0.0, 0.1, 0.13], "c": [0.02, 0.01]})))
    assert_issue(err, "model.wing.chord.c", "[0.02, 0.01]", "3 numbers")


def test_bad_elliptic_chord():
    err = errors_of(edited(lambda d: d["model"]["wing"].update(
        chord={"shape": "circle", "root": 0})))
    assert_issue(err, "model.wing.chord.shape", "'circle'", "elliptic")
    assert_issue(err, "model.wing.chord.root", "got 0", "> 0")


def test_study_kind_unknown_and_codesign_checks():
    err = errors_of(edited(lambda d: d.update(study={"kind": "optimise"})))
    assert str(err) == "study.kind: got 'optimise'; expected one of: orbit, sweep, codesign, fit, ensemble, drive"
    err = errors_of(edited(lambda d: d.update(study={"kind": "codesign"})))
    assert_issue(err, "study.variables", "got nothing", "design variables")
    err = errors_of(edited(lambda d: d.update(study={"kind": "codesign", "variables": {"K_r9": {}}})))
    assert_issue(err, "study.variables.K_r9", "", "K_r1")
    err = errors_of(edited(lambda d: d.update(study={"kind": "codesign", "variables": {
        "delta_Jy": {"lower": 2.5, "upper": 1.0}}})))
    assert_issue(err, "study.variables.delta_Jy.upper", "got 1", ">= lower (2.5)")
    err = errors_of(edited(lambda d: d.update(study={"kind": "codesign", "variables": {"K_f1": {}},
                                                    "objective": {"kind": "min_power"}})))
    assert_issue(err, "study.constraints.min_lift_gf", "got nothing", "required lift")
    err = errors_of(edited(lambda d: d.update(study={"kind": "codesign", "variables": {"frequency_hz": {}},
                                                    "operating_points": [{"frequency_hz": 9}]})))
    assert_issue(err, "study.operating_points[0].frequency_hz", "got 9", "design variable")
    err = errors_of(edited(lambda d: d.update(study={"kind": "codesign", "variables": {"K_f1": {}}, "method": "full",
                                                    "constraints": {"max_floquet_modulus": 0.5}})))
    assert_issue(err, "study.method", "got 'full'", "max_floquet_modulus")
    err = errors_of(edited(lambda d: d.update(study={"kind": "orbit", "samples": 5})))
    assert_issue(err, "study.samples", "got 5", "an integer >= 11")


def test_not_a_mapping():
    err = errors_of(["format", "thorax-ocp/1"])
    assert err.issues[0][0] == "(top level)" and "a mapping" in str(err)
    err = errors_of(edited(lambda d: d["model"].update(wing=3)))
    assert_issue(err, "model.wing", "got 3", "a mapping with keys: span, chord")


def test_long_values_are_truncated():
    err = errors_of(edited(lambda d: d.update(name="x" * 500 + "/")))
    assert len(str(err)) < 250 and "..." in str(err)


# --- with_updates, schema ---------------------------------------------------

def test_with_updates():
    spec = parse_problem(case_a())
    new = spec.with_updates("model.excitation.frequency_hz", 11.0)
    assert new.model.excitation.frequency_hz == 11.0
    assert spec.model.excitation.frequency_hz == 10.0  # original unchanged
    assert new.with_updates("model.excitation.frequency_hz", 10) == spec


@pytest.mark.parametrize("path, value, where", [
    ("model.excitation.frequency_hz", -1.0, "model.excitation.frequency_hz"),
    ("model.excitation.freq", 11.0, "model.excitation.freq"),
    ("model.nosuch.key", 1, "model.nosuch.key"),
    ("model.wing.pterostigma.mass", 1e-5, "model.wing.pterostigma.mass"),  # section is None
])
def test_with_updates_invalid(path, value, where):
    with pytest.raises(ProblemError) as info:
        parse_problem(case_a()).with_updates(path, value)
    assert_issue(info.value, where, repr(value))


def test_json_schema():
    schema = problem_json_schema()
    assert "model" in schema["properties"] and "format" in schema["required"]
    span = schema["$defs"]["WingSpec"]["properties"]["span"]
    assert "(m)" in span["description"]


# --- io: problem files -------------------------------------------------------

def test_load_problem_file(tmp_path):
    path = tmp_path / "a.yaml"
    path.write_text(yaml.safe_dump(case_a()))
    assert load_problem_file(path) == parse_problem(case_a())


def test_load_missing_file(tmp_path):
    with pytest.raises(ProblemError) as info:
        load_problem_file(tmp_path / "nope.yaml")
    assert info.value.issues[0][0] == "<file>"
    assert "an existing readable file" in str(info.value)


def test_load_bad_yaml(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("format: thorax-ocp/1\nname: x\nmodel: [1, 2\n")
    with pytest.raises(ProblemError) as info:
        load_problem_file(path)
    msg = str(info.value)
    assert msg.startswith("<file>:") and "valid YAML (line" in msg and "column" in msg


@pytest.mark.parametrize("junk, expected", [
    (bytes(range(256)) * 4, "UTF-8"),  # not text at all
    (b"format: thorax-ocp/1\nname: \x00\x01\n", "valid YAML (line 2, column 7"),  # control chars
])
def test_load_binary_junk(tmp_path, junk, expected):
    path = tmp_path / "junk.yaml"
    path.write_bytes(junk)
    with pytest.raises(ProblemError) as info:
        load_problem_file(path)
    assert info.value.issues[0][0] == "<file>" and expected in str(info.value)


@pytest.mark.parametrize("text", ["- 1\n- 2\n", "", "just a string\n"])
def test_load_non_mapping(tmp_path, text):
    path = tmp_path / "list.yaml"
    path.write_text(text)
    with pytest.raises(ProblemError) as info:
        load_problem_file(path)
    assert info.value.issues[0][0] == "(top level)"
    assert "a mapping of keys (format, name, model, ...)" in str(info.value)


def test_load_duplicate_keys(tmp_path):
    text = yaml.safe_dump(case_a(), sort_keys=False).replace(
        "  span: 0.13\n", "  span: 0.13\n    span: 0.2\n")
    path = tmp_path / "dup.yaml"
    path.write_text(text)
    with pytest.raises(ProblemError) as info:
        load_problem_file(path)
    assert_issue(info.value, "model.wing.span", "0.2", "duplicate key")


# --- io: writing --------------------------------------------------------------

def test_atomic_write_overwrites(tmp_path):
    path = tmp_path / "sub" / "out.yaml"  # parent is created
    atomic_write_text(path, "old\n")
    atomic_write_text(path, "new\n")
    assert path.read_text() == "new\n"
    atomic_write_bytes(path, b"\x00\x01")
    assert path.read_bytes() == b"\x00\x01"
    assert os.listdir(path.parent) == ["out.yaml"]


def raiser(exc):
    def boom(*args, **kwargs):
        raise exc
    return boom


@pytest.mark.parametrize("exc", [OSError("disk full"), KeyboardInterrupt()])
def test_atomic_write_failure_leaves_nothing(tmp_path, monkeypatch, exc):
    monkeypatch.setattr(output_files.os, "replace", raiser(exc))
    with pytest.raises(type(exc)):
        atomic_write_text(tmp_path / "out.yaml", "half")
    assert os.listdir(tmp_path) == []


def test_atomic_write_failure_keeps_old_file(tmp_path, monkeypatch):
    path = tmp_path / "out.yaml"
    atomic_write_text(path, "old")
    monkeypatch.setattr(output_files.os, "replace", raiser(OSError("x")))
    with pytest.raises(OSError):
        atomic_write_text(path, "new")
    assert path.read_text() == "old" and os.listdir(tmp_path) == ["out.yaml"]


def test_to_builtin_and_dump_yaml(tmp_path):
    @dataclasses.dataclass
    class Metrics:
        amp: np.float64
        mult: np.ndarray
        flags: tuple

    data = {"m": Metrics(np.float64(0.1) + 0.2, np.array([1 + 2j, 0.5]), (np.bool_(True), np.int64(3))),
            "arr": np.linspace(0, 1, 3), "spec": parse_problem(case_a())}
    plain = to_builtin(data)
    assert plain["m"] == {"amp": 0.1 + 0.2, "mult": [[1.0, 2.0], [0.5, 0.0]], "flags": [True, 3]}
    assert type(plain["m"]["amp"]) is float and type(plain["m"]["flags"][1]) is int
    assert plain["spec"] == parse_problem(case_a()).to_dict()
    path = tmp_path / "r.yaml"
    atomic_write_text(path, dump_yaml(data))
    back = load_yaml_file(path)
    assert back["m"]["amp"] == 0.1 + 0.2  # floats round-trip exactly
    assert back["arr"] == [0.0, 0.5, 1.0]
    assert list(back) == ["m", "arr", "spec"]  # order kept
    with pytest.raises(TypeError):
        to_builtin(object())


def test_sweep_study_defaults_and_errors():
    spec = parse_problem(edited(lambda d: d.update(study={"kind": "sweep", "start": 5, "stop": 15})))
    assert spec.study.parameter == "frequency_hz" and spec.study.verify == "all"
    spec = parse_problem(edited(lambda d: d.update(study={"kind": "sweep", "start": 0.01, "stop": 0.001,
                                                          "parameter": "model.flap_spring.K2"})))
    assert spec.study.parameter == "model.flap_spring.K2"
    err = errors_of(edited(lambda d: d.update(study={"kind": "sweep", "start": 5, "stop": 5})))
    assert_issue(err, "study.stop", "got 5", "different from start")
    err = errors_of(edited(lambda d: d.update(study={"kind": "sweep", "start": 5, "stop": 9,
                                                     "parameter": "model.flap_spring.K9"})))
    assert_issue(err, "study.parameter", "got 'model.flap_spring.K9'", "model.flap_spring.K2")
    err = errors_of(edited(lambda d: d.update(study={"kind": "sweep", "start": 5, "stop": 9, "step": 2})))
    assert_issue(err, "study.step", "got 2", "between min_step")
    err = errors_of(edited(lambda d: d.update(study={"kind": "sweep", "stop": 9})))
    assert_issue(err, "study.start", "nothing", "a number")
    err = errors_of(edited(lambda d: d.update(study={"kind": "sweep", "start": 5, "stop": 9, "verify": "x"})))
    assert_issue(err, "study.verify", "got 'x'", "all")
