"""Reading problem and result files (thorax_ocp.io): every bad input is one ProblemError.

The corpus (tests/invalid_inputs.py) holds what a problem file must not be:
nested 5000 levels deep, an alias bomb, not UTF-8, empty, a directory, with
duplicate keys, Python tags, non-finite numbers, too large, binary, not a
mapping. Each must raise ProblemError (no RecursionError, no YAML error, no
waiting for a billion values) naming the key path of what is wrong.
"""
from __future__ import annotations

import math
import time
from pathlib import Path

import pytest
import yaml
from cases import ROOT
from invalid_inputs import CORPUS, FLAP

from thorax_ocp.problem.fields import ProblemError
from thorax_ocp.problem.files import MAX_DEPTH, load_problem_file, load_yaml_file


@pytest.mark.parametrize("case", list(CORPUS))
def test_invalid_input_raises_problem_error(case, tmp_path):
    make, key_path = CORPUS[case]
    path = make(tmp_path)
    start = time.perf_counter()
    with pytest.raises(ProblemError) as info:
        load_problem_file(path)
    assert time.perf_counter() - start < 5
    issues = info.value.issues
    assert issues and all(len(issue) == 3 for issue in issues)
    if key_path is not None:
        assert issues[0][0] == key_path, issues
    assert str(info.value)


@pytest.mark.parametrize("case", ["deep_list", "deep_mapping", "alias_bomb", "python_object_apply"])
def test_result_reader_refuses_the_same(case, tmp_path):
    make, _ = CORPUS[case]
    with pytest.raises(ProblemError):
        load_yaml_file(make(tmp_path))


def flap_with(tmp_path: Path, old: str, new: str) -> Path:
    text = FLAP.read_text(encoding="utf-8")
    assert old in text
    path = tmp_path / "p.yaml"
    path.write_text(text.replace(old, new, 1), encoding="utf-8")
    return path


def test_nesting_up_to_the_limit_is_read(tmp_path):
    # `mechanism` takes any mapping: the file's mapping, then MAX_DEPTH - 2 mappings, then a number
    deep = "{k: " * (MAX_DEPTH - 2) + "1" + "}" * (MAX_DEPTH - 2)
    spec = load_problem_file(flap_with(tmp_path, "name: decoupled_flap\n", f"name: decoupled_flap\nmechanism: {deep}\n"))
    node = spec.mechanism
    for _ in range(MAX_DEPTH - 3):
        node = node["k"]
    assert node == {"k": 1}
    with pytest.raises(ProblemError):
        load_problem_file(flap_with(tmp_path, "name: decoupled_flap\n", f"name: decoupled_flap\nmechanism: [{deep}]\n"))


def test_plain_anchors_and_merge_keys_are_read(tmp_path):
    path = flap_with(tmp_path, "  excitation: {amplitude_deg: 30, frequency_hz: 10}",
                     "  excitation: &drive {amplitude_deg: 30, frequency_hz: 10}\n"
                     "  smoothing: {eps_angle: 1.0e-3, eps_velocity: 1.0e-3}")
    path.write_text(path.read_text() + "mechanism:\n  drive: *drive\n  copy: {<<: *drive, amplitude_deg: 20}\n")
    spec = load_problem_file(path)
    assert spec.mechanism == {"drive": {"amplitude_deg": 30, "frequency_hz": 10},
                              "copy": {"amplitude_deg": 20, "frequency_hz": 10}}


@pytest.mark.parametrize("written, value", [("1e-3", 1e-3), ("2.5e-3", 2.5e-3), ("1.0e-3", 1e-3), ("3E-3", 3e-3)])
def test_exponent_without_point_or_sign_is_a_number(written, value, tmp_path):
    spec = load_problem_file(flap_with(tmp_path, "  excitation: {amplitude_deg: 30, frequency_hz: 10}",
                                       "  excitation: {amplitude_deg: 30, frequency_hz: 10}\n"
                                       f"  smoothing: {{eps_angle: {written}}}"))
    assert spec.model.smoothing.eps_angle == value


def test_dates_stay_strings(tmp_path):
    spec = load_problem_file(flap_with(tmp_path, "name: decoupled_flap\n",
                                       "name: decoupled_flap\nmechanism: {built: 2024-05-01}\n"))
    assert spec.mechanism == {"built": "2024-05-01"}


@pytest.mark.parametrize("name", ["decoupled_flap.yaml", "hardening_fold.yaml", "codesign_case_a.spec.yaml"])
def test_result_reader_reads_committed_results_as_safe_load_does(name):
    path = ROOT / "results" / name
    assert load_yaml_file(path) == yaml.safe_load(path.read_text(encoding="utf-8"))


def test_non_finite_values_name_the_value(tmp_path):
    with pytest.raises(ProblemError) as info:
        load_problem_file(flap_with(tmp_path, "    span: 0.13", "    span: .nan"))
    (path, value, expected), = info.value.issues
    assert path == "model.wing.span" and math.isnan(value) and expected
