"""Problem files that are not problem files: the corpus of tests/problem/test_files.py and tests/test_cli.py.

`CORPUS` maps a case id to (make, path): `make(directory)` writes the input in
`directory` and returns its path; `path` is the key path of the first issue
that loading it must report (``<file>`` for the file as a whole).
"""
from __future__ import annotations

import random
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
FLAP = ROOT / "problems" / "decoupled_flap.yaml"
DEPTH = 5000

BILLION_LAUGHS = "a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n" + "".join(
    f"{k}: &{k} [{', '.join([f'*{prev}'] * 9)}]\n" for prev, k in zip("abcdefgh", "bcdefghi"))


def text(content: str):
    def make(directory: Path) -> Path:
        path = directory / "bad.yaml"
        path.write_text(content, encoding="utf-8")
        return path
    return make


def raw(content: bytes):
    def make(directory: Path) -> Path:
        path = directory / "bad.yaml"
        path.write_bytes(content)
        return path
    return make


def flap(old: str, new: str):
    """decoupled_flap.yaml with the line fragment `old` replaced by `new`."""
    def make(directory: Path) -> Path:
        source = FLAP.read_text(encoding="utf-8")
        assert old in source, old
        return text(source.replace(old, new, 1))(directory)
    return make


def directory(directory: Path) -> Path:
    path = directory / "a_directory.yaml"
    path.mkdir()
    return path


def missing(directory: Path) -> Path:
    return directory / "no_such_dir" / "missing.yaml"


LINKS = "links: {ground_m: 0.03, crank_m: 0.002, coupler_m: 0.029, rocker_m: 0.004}"


def _four_bar_sweep(directory: Path) -> Path:
    """decoupled_flap.yaml driven by a four-bar, its study a sweep of the drive amplitude."""
    source = FLAP.read_text(encoding="utf-8").split("study:")[0].replace(
        "{amplitude_deg: 30, frequency_hz: 10}", "{kind: four_bar, frequency_hz: 10, links: {ground_m: 0.03, "
        "crank_m: 0.002, coupler_m: 0.029, rocker_m: 0.004}}")
    return text(source + "study: {kind: sweep, parameter: amplitude_deg, start: 20, stop: 30}\n")(directory)


def _codesign_on(excitation: str, constraints: str, drive_train: str = ""):
    """decoupled_flap.yaml under `excitation` (and a `drive_train`), its study a co-design of K_f1 with
    `constraints`."""
    def make(directory: Path) -> Path:
        source = FLAP.read_text(encoding="utf-8").split("study:")[0].replace(
            "{amplitude_deg: 30, frequency_hz: 10}", excitation)
        if drive_train:
            source += f"  drive_train: {drive_train}\n"
        return text(source + "study: {kind: codesign, variables: {K_f1: {}}, constraints: " + constraints + "}\n")(
            directory)
    return make


FOUR_BAR = "{kind: four_bar, frequency_hz: 10, " + LINKS + "}"
MOTOR = ("{gear_ratio: 20, efficiency: 0.8, torque_constant_N_m_per_A: 1.18e-3, resistance_ohm: 1.5, "
         "no_load_current_A: 0.04, supply_voltage_V: 3.7}")

CORPUS = {
    "deep_list": (text("x: " + "[" * DEPTH + "]" * DEPTH + "\n"), "<file>"),
    "deep_mapping": (text("x: " + "{k: " * DEPTH + "1" + "}" * DEPTH + "\n"), "<file>"),
    "deep_block_mapping": (text("".join("  " * i + "k:\n" for i in range(300)) + "  " * 300 + "x: 1\n"), "<file>"),
    "alias_bomb": (text(BILLION_LAUGHS), None),
    "recursive_alias": (text("a: &a [1, *a]\n"), "a[1]"),
    "alias_deeper_than_limit": (text("a: &a [[[[[[[[[[1]]]]]]]]]]\n" + "".join(
        f"{k}: &{k} [[[[[[[[[[*{prev}]]]]]]]]]]\n" for prev, k in zip("abcde", "bcdef"))), None),
    "non_utf8": (raw(b"format: thorax-ocp/1\nname: caf\xe9\n"), "<file>"),
    "utf16": (raw("format: thorax-ocp/1\n".encode("utf-16")), "<file>"),
    "nul_bytes": (raw(b"format: thorax-ocp/1\nname: \x00\x00\n"), "<file>"),
    "binary": (raw(b"\x7fELF\x02\x01\x01\x00" + random.Random(1).randbytes(4096)), "<file>"),
    "empty": (text(""), "(top level)"),
    "comments_only": (text("# nothing here\n"), "(top level)"),
    "directory": (directory, "<file>"),
    "missing": (missing, "<file>"),
    "duplicate_top_level_key": (flap("name: decoupled_flap\n", "name: decoupled_flap\nname: again\n"), "name"),
    "duplicate_nested_key": (flap("    span: 0.13\n", "    span: 0.13\n    span: 0.2\n"), "model.wing.span"),
    "python_object": (text("x: !!python/object:collections.OrderedDict {}\n"), "x"),
    "python_object_apply": (text("x: !!python/object/apply:os.system ['echo hi']\n"), "x"),
    "python_name": (text("x: !!python/name:os.system\n"), "x"),
    "python_tuple": (text("x: !!python/tuple [1, 2]\n"), "x"),
    "binary_tag": (flap("name: decoupled_flap", "name: !!binary aGVsbG8="), "name"),
    "set_tag": (text("x: !!set {a, b}\n"), "x"),
    "local_tag": (text("x: !custom 1\n"), "x"),
    "bad_float_tag": (flap("    span: 0.13", "    span: !!float abc"), "model.wing.span"),
    "bad_bool_tag": (text("x: !!bool maybe\n"), "x"),
    "huge_integer": (flap("    span: 0.13", "    span: " + "9" * 5000), "model.wing.span"),
    "1e999": (flap("    span: 0.13", "    span: 1e999"), "model.wing.span"),
    "inf": (flap("    span: 0.13", "    span: .inf"), "model.wing.span"),
    "minus_inf": (flap("frequency_hz: 10", "frequency_hz: -.inf"), "model.excitation.frequency_hz"),
    "nan": (flap("    span: 0.13", "    span: .nan"), "model.wing.span"),
    "inf_integer": (flap("name: decoupled_flap\n", "name: decoupled_flap\ndiscretization: {intervals: .inf}\n"),
                    "discretization.intervals"),
    "huge_file": (text("format: thorax-ocp/1\n# " + "x" * (2 << 20) + "\n"), "<file>"),
    "top_level_list": (text("- format: thorax-ocp/1\n- name: x\n"), "(top level)"),
    "top_level_scalar": (text("42\n"), "(top level)"),
    "top_level_string": (text("just a string\n"), "(top level)"),
    "two_documents": (text("format: thorax-ocp/1\n---\nformat: thorax-ocp/1\n"), "<file>"),
    "unhashable_key": (text("? [a, b]\n: 1\n"), "<file>"),
    "yaml_syntax": (text("format: [unclosed\n"), "<file>"),
    "four_bar_without_links": (flap("{amplitude_deg: 30, frequency_hz: 10}", "{kind: four_bar, frequency_hz: 10}"),
                               "model.excitation.links"),
    "four_bar_with_amplitude": (flap("{amplitude_deg: 30, frequency_hz: 10}",
                                     "{kind: four_bar, amplitude_deg: 30, frequency_hz: 10, " + LINKS + "}"),
                                "model.excitation.amplitude_deg"),
    "four_bar_not_a_crank_rocker": (flap("{amplitude_deg: 30, frequency_hz: 10}",
                                         "{kind: four_bar, frequency_hz: 10, " + LINKS.replace("0.002", "0.005") + "}"),
                                    "model.excitation.links.crank_m"),
    "harmonics_repeated_order": (flap("{amplitude_deg: 30, frequency_hz: 10}", "{kind: harmonics, frequency_hz: 10, "
                                      "harmonics: [{order: 1, amplitude_deg: 30}, {order: 1, amplitude_deg: 2}]}"),
                                 "model.excitation.harmonics"),
    "four_bar_sweeps_amplitude": (_four_bar_sweep,
                                  "study.parameter"),
    "crank_torque_without_four_bar": (_codesign_on("{amplitude_deg: 30, frequency_hz: 10}",
                                                   "{max_crank_torque_N_m: 0.01}"),
                                      "study.constraints.max_crank_torque_N_m"),
    "motor_current_without_drive_train": (_codesign_on(FOUR_BAR, "{max_motor_current_A: 0.8}"), "model.drive_train"),
    "motor_current_below_no_load": (_codesign_on(FOUR_BAR, "{max_motor_current_A: 0.03}", MOTOR),
                                    "study.constraints.max_motor_current_A"),
}
