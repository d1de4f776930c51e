"""The command line `thorax-ocp` (docs/problem-files.md "Command line"), run as a real subprocess.

Every test works in pytest's ``tmp_path`` (also the working directory, so a
default ``results/`` would land there too). Solves use ``decoupled_flap.yaml``
on a coarse 40x3 Radau mesh, which takes about a second.
"""
from __future__ import annotations

import json
import os
import random
import subprocess
import sys
import threading
from pathlib import Path

import pytest
import yaml
from cases import ROOT
from invalid_inputs import CORPUS

from thorax_ocp.output.result_keys import RESULT_KEYS, documented_keys

PROBLEMS = sorted((ROOT / "problems").glob("*.yaml"))
FLAP = ROOT / "problems" / "decoupled_flap.yaml"
COARSE = {"intervals": 40, "degree": 3, "scheme": "radau"}

_EXE = Path(sys.executable).with_name("thorax-ocp")
CMD = [str(_EXE)] if _EXE.exists() else [sys.executable, "-m", "thorax_ocp.cli"]

METRICS = ["stroke_amplitude_deg", "mean_lift_N", "mean_lift_gf", "mean_drag_N", "lift_to_drag",
           "lift_coefficient", "aero_power_W", "damping_power_W", "input_power_W",
           "rotation_amplitude_deg", "alpha_midstroke_deg", "flip_phase_deg", "flip_duration",
           "floquet_multipliers", "stable", "periodicity_residual"]
SAMPLES = ["t", "theta_f", "theta_r", "dtheta_f", "dtheta_r", "lift_N", "drag_N"]
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def run(cwd: Path, *args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([*CMD, *map(str, args)], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout)


def flap_data(**top) -> dict:
    """decoupled_flap.yaml as loaded, on the coarse mesh, with top-level keys `top` set."""
    data = yaml.safe_load(FLAP.read_text(encoding="utf-8"))
    data["discretization"] = dict(COARSE)
    data.update(top)
    return data


def write_problem(directory: Path, data, filename: str = "decoupled_flap.yaml") -> Path:
    path = directory / filename
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return path


def load_result(path: Path) -> dict:
    return yaml.safe_load(path.read_text(encoding="utf-8"))


def tree(directory: Path) -> set[str]:
    return {str(p.relative_to(directory)) for p in directory.rglob("*")}


# ---------------------------------------------------------------------------
# validate on the shipped problems
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("problem", PROBLEMS, ids=lambda p: p.name)
def test_validate_shipped_problem(problem, tmp_path):
    proc = run(tmp_path, "validate", problem)
    assert proc.returncode == 0, proc.stderr
    assert "valid" in proc.stdout
    assert "invalid" not in proc.stdout + proc.stderr
    assert tree(tmp_path) == set()


# ---------------------------------------------------------------------------
# invalid inputs: exit 2, the key path (and value) on stderr, nothing written
# ---------------------------------------------------------------------------

def _edit(change):
    """A case that writes decoupled_flap with `change(data)` applied."""
    def make(directory: Path) -> Path:
        data = flap_data()
        change(data)
        return write_problem(directory, data, "bad.yaml")
    return make


def _text(text: str):
    def make(directory: Path) -> Path:
        path = directory / "bad.yaml"
        path.write_text(text, encoding="utf-8")
        return path
    return make


def _random_bytes(directory: Path) -> Path:
    path = directory / "bad.yaml"
    # 0xff never occurs in UTF-8, so the file is certainly not text
    path.write_bytes(b"\xff\xfe\x00" + random.Random(1234).randbytes(509))
    return path


def _nonexistent(directory: Path) -> Path:
    return directory / "no_such_dir" / "missing.yaml"


def _set(path: str, value):
    def change(data):
        *parents, last = path.split(".")
        node = data
        for key in parents:
            node = node[key]
        node[last] = value
    return change


def _delete(path: str):
    def change(data):
        *parents, last = path.split(".")
        node = data
        for key in parents:
            node = node[key]
        del node[last]
    return change


# id -> (how to make the bad file, strings the message must contain; "{path}" = the file's name)
INVALID = {
    "unknown_top_level_key": (_edit(_set("spam", 1)), ["spam", "unknown key"]),
    "unknown_nested_key": (_edit(_set("model.wing.spam", 1)), ["model.wing.spam", "unknown key"]),
    "wrong_type": (_edit(_set("model.wing.span", "long")), ["model.wing.span", "long"]),
    "negative_span": (_edit(_set("model.wing.span", -0.13)), ["model.wing.span", "-0.13"]),
    "missing_required": (_edit(_delete("model.excitation.frequency_hz")),
                         ["model.excitation.frequency_hz", "missing"]),
    "wrong_format_tag": (_edit(_set("format", "thorax-ocp/2")), ["format", "thorax-ocp/2", "thorax-ocp/1"]),
    "yaml_syntax": (_text("format: [unclosed\n"), ["{path}", "YAML"]),
    "binary_file": (_random_bytes, ["{path}"]),
    "top_level_list": (_text(yaml.safe_dump([flap_data()])), ["top level"]),
    "nonexistent_file": (_nonexistent, ["{path}"]),
}


@pytest.mark.parametrize("command", ["validate", "solve"])
@pytest.mark.parametrize("case", list(INVALID))
def test_invalid_input_exits_2_and_writes_nothing(case, command, tmp_path):
    make, expected = INVALID[case]
    bad = make(tmp_path)
    proc = _refused(command, bad.name if bad.parent == tmp_path else bad, tmp_path)
    for text in expected:
        text = text.format(path=bad.name)
        assert text in proc.stderr, f"{text!r} not in stderr:\n{proc.stderr}"


@pytest.mark.parametrize("command", ["validate", "solve"])
@pytest.mark.parametrize("case", list(CORPUS))
def test_corpus_of_bad_files_exits_2_without_traceback(case, command, tmp_path):
    make, _ = CORPUS[case]
    _refused(command, make(tmp_path), tmp_path)


def _refused(command: str, bad, tmp_path):
    """Run `command` on the bad file: exit 2 with a message and no traceback, nothing written
    (no --out directory, no results/, nothing else)."""
    before = tree(tmp_path)
    args = [command, bad] + (["--out", tmp_path / "out"] if command == "solve" else [])
    proc = run(tmp_path, *args)
    assert proc.returncode == 2, (proc.stdout, proc.stderr)
    assert proc.stderr.strip() and "Traceback" not in proc.stderr, proc.stderr
    assert "valid (" not in proc.stdout
    assert not (tmp_path / "out").exists()
    assert tree(tmp_path) == before
    return proc


def test_solve_into_a_path_below_a_file_exits_2_before_solving(tmp_path):
    write_problem(tmp_path, flap_data())
    (tmp_path / "a_file").write_text("")
    before = tree(tmp_path)
    proc = run(tmp_path, "solve", "decoupled_flap.yaml", "--out", "a_file/out")
    assert proc.returncode == 2, (proc.stdout, proc.stderr)
    assert proc.stderr.strip() and "Traceback" not in proc.stderr
    assert "solving" not in proc.stderr
    assert tree(tmp_path) == before


def test_solve_one_valid_one_invalid_writes_nothing(tmp_path):
    good = write_problem(tmp_path, flap_data(), "a.yaml")
    bad = write_problem(tmp_path, flap_data(spam=1), "bad.yaml")
    before = tree(tmp_path)
    for order in ([good, bad], [bad, good]):
        proc = run(tmp_path, "solve", *(p.name for p in order), "--out", tmp_path / "out")
        assert proc.returncode == 2, (proc.stdout, proc.stderr)
        assert "bad.yaml" in proc.stderr and "spam" in proc.stderr
        assert not (tmp_path / "out").exists()
        assert tree(tmp_path) == before


@pytest.mark.parametrize("value", ["-3", "0"])
def test_solve_nonpositive_frequency_exits_2(value, tmp_path):
    write_problem(tmp_path, flap_data())
    before = tree(tmp_path)
    proc = run(tmp_path, "solve", "decoupled_flap.yaml", "--frequency", value, "--out", tmp_path / "out")
    assert proc.returncode == 2, (proc.stdout, proc.stderr)
    assert "--frequency" in proc.stderr and value in proc.stderr
    assert not (tmp_path / "out").exists()
    assert tree(tmp_path) == before


def test_solve_infinite_frequency_exits_2(tmp_path):
    write_problem(tmp_path, flap_data())
    proc = run(tmp_path, "solve", "decoupled_flap.yaml", "--frequency", "inf", "--no-plot",
               "--out", tmp_path / "out")
    assert proc.returncode == 2, (proc.stdout, proc.stderr)
    assert not (tmp_path / "out").exists()


# ---------------------------------------------------------------------------
# solve end to end
# ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def solved(tmp_path_factory):
    """One 10 Hz solve of decoupled_flap (with the figure): (process, out dir)."""
    work = tmp_path_factory.mktemp("solve10")
    write_problem(work, flap_data())
    out = work / "out"
    proc = run(work, "solve", "decoupled_flap.yaml", "--out", out)
    return proc, out


def test_solve_exit_and_output_files(solved):
    proc, out = solved
    assert proc.returncode == 0, (proc.stdout, proc.stderr)
    assert "stroke amplitude" in proc.stdout
    assert sorted(p.name for p in out.iterdir()) == ["decoupled_flap.png", "decoupled_flap.yaml"]
    assert not [p for p in out.iterdir() if p.name.startswith(".tmp-")]
    assert (out / "decoupled_flap.png").read_bytes().startswith(PNG_MAGIC)


def test_solve_result_file(solved):
    proc, out = solved
    assert proc.returncode == 0, (proc.stdout, proc.stderr)
    doc = load_result(out / "decoupled_flap.yaml")
    assert doc["format"] == "thorax-ocp-result/1"
    assert doc["name"] == "decoupled_flap"
    assert doc["status"]["success"] is True
    assert doc["status"]["message"]

    orbit = doc["orbit"]
    assert orbit["frequency_hz"] == pytest.approx(10, rel=1e-12)
    assert set(METRICS) <= set(orbit["metrics"]), set(METRICS) - set(orbit["metrics"])
    m = orbit["metrics"]
    assert m["stable"] is True
    assert all(len(z) == 2 for z in m["floquet_multipliers"])
    assert len(orbit["initial_state"]) == 4
    assert all(isinstance(x, float) for x in orbit["initial_state"])
    samples = orbit["samples"]
    assert set(SAMPLES) <= set(samples)
    lengths = {k: len(samples[k]) for k in SAMPLES}
    assert len(set(lengths.values())) == 1, lengths
    assert lengths["t"] > 1

    problem = doc["problem"]
    assert problem["format"] == "thorax-ocp/1"
    assert problem["name"] == "decoupled_flap"
    assert problem["model"]["aero"]["velocity_point"] == 0.75        # default filled in
    assert problem["model"]["aero"]["pressure_center"] == 0.5        # default filled in
    assert problem["model"]["excitation"]["frequency_hz"] == 10
    assert problem["discretization"]["intervals"] == 40
    assert problem["study"]["kind"] == "orbit"

    prov = doc["provenance"]
    import casadi
    assert prov["casadi"] == casadi.__version__
    assert prov["mesh"]["intervals"] == 40
    assert prov["mesh"]["degree"] == 3
    assert prov["mesh"]["scheme"] == "radau"


def test_solve_result_has_exactly_the_documented_keys(solved):
    proc, out = solved
    assert proc.returncode == 0, (proc.stdout, proc.stderr)
    doc = load_result(out / "decoupled_flap.yaml")
    assert check_documented_keys("orbit", doc) > 40


def test_solve_stdout_amplitude_matches_result(solved):
    proc, out = solved
    doc = load_result(out / "decoupled_flap.yaml")
    amp = doc["orbit"]["metrics"]["stroke_amplitude_deg"]
    assert f"stroke amplitude {amp:.2f}" in proc.stdout


def test_solve_frequency_override(solved, tmp_path):
    write_problem(tmp_path, flap_data())
    out = tmp_path / "out"
    proc = run(tmp_path, "solve", "decoupled_flap.yaml", "--frequency", "11", "--out", out)
    assert proc.returncode == 0, (proc.stdout, proc.stderr)
    doc = load_result(out / "decoupled_flap.yaml")
    assert doc["status"]["success"] is True
    # orbit.frequency_hz is recomputed as omega_e / 2 pi (10.999999999999998 for 11), hence approx
    assert doc["orbit"]["frequency_hz"] == pytest.approx(11, rel=1e-12)
    assert doc["problem"]["model"]["excitation"]["frequency_hz"] == 11
    ref = load_result(solved[1] / "decoupled_flap.yaml")
    amp10 = ref["orbit"]["metrics"]["stroke_amplitude_deg"]
    amp11 = doc["orbit"]["metrics"]["stroke_amplitude_deg"]
    assert abs(amp11 - amp10) > 0.1, (amp10, amp11)
    # the problem file itself is untouched
    assert yaml.safe_load((tmp_path / "decoupled_flap.yaml").read_text())["model"]["excitation"][
        "frequency_hz"] == 10


def test_solve_not_successful_exits_1_and_writes_result(tmp_path):
    write_problem(tmp_path, flap_data(verification={"periodicity_tolerance": 1.0e-14}))
    out = tmp_path / "out"
    proc = run(tmp_path, "solve", "decoupled_flap.yaml", "--out", out)
    assert proc.returncode == 1, (proc.stdout, proc.stderr)
    result = out / "decoupled_flap.yaml"
    assert result.exists()
    doc = load_result(result)
    assert doc["format"] == "thorax-ocp-result/1"
    assert doc["status"]["success"] is False
    assert isinstance(doc["status"]["message"], str) and doc["status"]["message"].strip()
    assert doc["problem"]["verification"]["periodicity_tolerance"] == 1.0e-14
    assert not [p for p in out.iterdir() if p.name.startswith(".tmp-")]


def test_solve_no_plot_writes_no_png(tmp_path):
    write_problem(tmp_path, flap_data())
    out = tmp_path / "out"
    proc = run(tmp_path, "solve", "decoupled_flap.yaml", "--no-plot", "--out", out)
    assert proc.returncode == 0, (proc.stdout, proc.stderr)
    assert sorted(p.name for p in out.iterdir()) == ["decoupled_flap.yaml"]


def test_solve_default_out_is_results(tmp_path):
    write_problem(tmp_path, flap_data())
    proc = run(tmp_path, "solve", "decoupled_flap.yaml", "--no-plot")
    assert proc.returncode == 0, (proc.stdout, proc.stderr)
    assert (tmp_path / "results" / "decoupled_flap.yaml").exists()


# ---------------------------------------------------------------------------
# schema and help
# ---------------------------------------------------------------------------

def test_schema_prints_json(tmp_path):
    proc = run(tmp_path, "schema")
    assert proc.returncode == 0, proc.stderr
    schema = json.loads(proc.stdout)
    assert isinstance(schema, dict)
    assert "model" in proc.stdout and "discretization" in proc.stdout
    assert {"model", "discretization"} <= set(schema.get("properties", {}))


REGENERATE = "docs/problem-files.md is out of date: regenerate it with `thorax-ocp schema --markdown > docs/problem-files.md`"


def test_schema_markdown_is_the_committed_reference(tmp_path):
    proc = run(tmp_path, "schema", "--markdown")
    assert proc.returncode == 0, proc.stderr
    committed = (ROOT / "docs" / "problem-files.md").read_text(encoding="utf-8")
    assert proc.stdout == committed, REGENERATE


def check_documented_keys(kind: str, node, prefix: str = "") -> int:
    """Assert that `node` (a result document, or a part of it at key path `prefix`) has every required key
    of RESULT_KEYS[kind] and no undocumented one, down to where the table stops; returns the keys checked."""
    required, optional = documented_keys(kind, prefix)
    if not required | optional:
        return 0
    if required == {"<name>"}:
        return sum(check_documented_keys(kind, v, f"{prefix}.<name>") for v in node.values())
    assert isinstance(node, dict), (prefix, node)
    assert required <= set(node), f"{kind}: {prefix or '(top level)'} lacks {sorted(required - set(node))}"
    assert set(node) <= required | optional, \
        f"{kind}: {prefix or '(top level)'} has undocumented {sorted(set(node) - required - optional)}"
    checked = len(node)
    for key, value in node.items():
        sub = f"{prefix}.{key}" if prefix else key
        if isinstance(value, dict):
            checked += check_documented_keys(kind, value, sub)
        elif isinstance(value, list) and value and isinstance(value[0], dict):
            checked += sum(check_documented_keys(kind, item, sub + "[]") for item in value)
    return checked


COMMITTED_RESULTS = sorted((ROOT / "results").glob("*.yaml"))


@pytest.mark.parametrize("path", COMMITTED_RESULTS, ids=lambda p: p.name)
def test_committed_results_have_exactly_the_documented_keys(path):
    doc = load_result(path)
    kind = ("spec" if path.name.endswith(".spec.yaml") else "fitted" if path.name.endswith(".fitted.yaml")
            else doc["problem"]["study"]["kind"])
    assert kind in RESULT_KEYS
    assert check_documented_keys(kind, doc) > (5 if kind == "fitted" else 20)


@pytest.mark.parametrize("args", [["--help"], ["solve", "--help"], ["validate", "--help"]],
                         ids=" ".join)
def test_help(args, tmp_path):
    proc = run(tmp_path, *args)
    assert proc.returncode == 0, proc.stderr
    assert "Usage" in proc.stdout


# ---------------------------------------------------------------------------
# Study kind sweep and `compare`
# ---------------------------------------------------------------------------

def test_solve_sweep_writes_branch_and_figure(tmp_path):
    problem = tmp_path / "hardening_fold.yaml"
    problem.write_text((ROOT / "problems" / "hardening_fold.yaml").read_text())
    proc = run(tmp_path, "solve", problem.name, "--out", "out")
    assert proc.returncode == 0, proc.stderr
    assert "2 folds" in proc.stdout and "jump down" in proc.stdout and "jump up" in proc.stdout
    assert "\r" not in proc.stderr and "continuation:" not in proc.stderr   # no progress bar off a terminal
    doc = load_result(tmp_path / "out" / "hardening_fold.yaml")
    assert doc["status"]["success"] is True and doc["status"]["code"] == "complete"
    sweep = doc["sweep"]
    assert [sp["kind"] for sp in sweep["special_points"]].count("fold") == 2
    (band,) = sweep["hysteresis_band"]
    assert band[0] < band[1] and sweep["gaps"] == []
    assert {(j["sweep"], j["direction"]) for j in sweep["jumps"]} == {("increasing", "down"), ("decreasing", "up")}
    assert len(doc["orbits"]) == sweep["points"]
    first = doc["orbits"][0]
    assert first["parameter"] == 12.0 and first["frequency_hz"] == 12.0
    assert "samples" not in first and len(first["metrics"]["floquet_multipliers"]) == 2
    assert (tmp_path / "out" / "hardening_fold.png").read_bytes()[:4] == b"\x89PNG"

    proc = run(tmp_path, "compare", "out/hardening_fold.yaml", "out/hardening_fold.yaml", "--out", "cmp.png")
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "cmp.png").read_bytes()[:4] == b"\x89PNG"
    proc = run(tmp_path, "compare", *["out/hardening_fold.yaml"] * 2, "--columns", "2", "--out", "side.png")
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "side.png").read_bytes()[:4] == b"\x89PNG"
    proc = run(tmp_path, "compare", *["out/hardening_fold.yaml"] * 3, "--columns", "2", "--out", "odd.png")
    assert proc.returncode == 2 and not (tmp_path / "odd.png").exists()


def test_compare_rejects_a_file_that_is_not_a_sweep_result(tmp_path):
    problem = write_problem(tmp_path, flap_data())
    proc = run(tmp_path, "compare", problem.name, "--out", "cmp.png")
    assert proc.returncode == 2
    assert "not a sweep result file" in proc.stderr
    assert not (tmp_path / "cmp.png").exists()


def test_solve_codesign_writes_result_spec_and_figure_and_the_spec_solves(tmp_path):
    data = flap_data(name="flap_design", study={"kind": "codesign", "variables": {"K_f1": {}},
                                                "objective": {"kind": "max_lift"}})
    problem = write_problem(tmp_path, data, "flap_design.yaml")
    proc = run(tmp_path, "solve", problem, "--out", "out")
    assert proc.returncode == 0, proc.stderr
    assert {"out/flap_design.yaml", "out/flap_design.spec.yaml", "out/flap_design.png"} <= tree(tmp_path)
    result = load_result(tmp_path / "out" / "flap_design.yaml")
    assert result["status"]["success"] and result["codesign"]["variables"]["K_f1"]["value"] > 0
    assert "K_f1 =" in proc.stdout
    proc = run(tmp_path, "solve", "out/flap_design.spec.yaml", "--out", "again")
    assert proc.returncode == 0, proc.stderr
    again = load_result(tmp_path / "again" / "flap_design_tuned.yaml")
    assert again["orbit"]["metrics"]["mean_lift_gf"] == pytest.approx(
        result["orbit"]["metrics"]["mean_lift_gf"], rel=1e-4)


SHORT_SWEEP = {"kind": "sweep", "start": 10, "stop": 10.5, "step": 0.1, "max_step": 0.25, "verify": "special"}


def test_short_sweep_captured_stderr_has_no_progress_bar(tmp_path):
    write_problem(tmp_path, flap_data(study=SHORT_SWEEP))
    proc = run(tmp_path, "solve", "decoupled_flap.yaml", "--no-plot", "--out", "out")
    assert proc.returncode == 0, (proc.stdout, proc.stderr)
    assert "\r" not in proc.stderr, repr(proc.stderr)
    assert "%|" not in proc.stderr and "continuation:" not in proc.stderr, proc.stderr
    assert load_result(tmp_path / "out" / "decoupled_flap.yaml")["sweep"]["points"] >= 3


@pytest.mark.skipif(not hasattr(os, "openpty"), reason="needs a pseudo-terminal")
def test_short_sweep_on_a_terminal_shows_the_progress_bar(tmp_path):
    write_problem(tmp_path, flap_data(study=SHORT_SWEEP))
    import fcntl
    import struct
    import termios
    master, slave = os.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))   # tqdm needs a width
    chunks: list[bytes] = []

    def drain():                        # read while the command runs: a full pty would block it
        while True:
            try:
                data = os.read(master, 4096)
            except OSError:             # EIO: the terminal closed
                return
            if not data:
                return
            chunks.append(data)

    reader = threading.Thread(target=drain, daemon=True)
    reader.start()
    try:
        proc = subprocess.run([*CMD, "solve", "decoupled_flap.yaml", "--no-plot", "--out", "out"], cwd=tmp_path,
                              stdout=subprocess.PIPE, stderr=slave, timeout=120)
    finally:
        os.close(slave)
    reader.join(timeout=10)
    os.close(master)
    assert proc.returncode == 0
    assert b"continuation:" in b"".join(chunks)
