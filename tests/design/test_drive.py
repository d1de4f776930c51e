"""Study `drive` (design.drive, docs/model.md §11): the shipped problems/drive_case_b.yaml solved by
the real command, its result against the contract's keys and its own kinematics; the excitation it
reports drives an orbit problem; an envelope that holds no crank-rocker is an honest failure."""
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from cases import ROOT

from thorax_ocp.model import four_bar
from thorax_ocp.problem.schema import parse_problem

_EXE = Path(sys.executable).with_name("thorax-ocp")
PROBLEM = ROOT / "problems" / "drive_case_b.yaml"


def solve(tmp_path: Path, data: dict) -> tuple[subprocess.CompletedProcess, Path]:
    path = tmp_path / f"{data['name']}.yaml"
    path.write_text(yaml.safe_dump(data))
    proc = subprocess.run([str(_EXE), "solve", path.name, "--out", "out"], cwd=tmp_path, capture_output=True,
                          text=True, timeout=120)
    return proc, tmp_path / "out" / f"{data['name']}.yaml"


def test_shipped_drive_problem(tmp_path):
    data = yaml.safe_load(PROBLEM.read_text())
    proc, result = solve(tmp_path, data)
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "out" / "drive_case_b.png").read_bytes().startswith(b"\x89PNG")
    doc = yaml.safe_load(result.read_text())
    assert doc["status"]["code"] == "optimal"
    drive = doc["drive"]
    links = drive["links"]
    assert set(links) == set(four_bar.LINKS)
    assert drive["amplitude_deg"] == pytest.approx(30.0, abs=1e-8)
    assert data["study"]["min_link_m"] * (1 - 1e-6) <= min(links.values())
    assert max(links.values()) <= data["study"]["max_link_m"] * (1 + 1e-6)
    lo, hi = drive["transmission_angle_deg"]
    assert 40 - 1e-6 <= lo and hi <= 140 + 1e-6 and drive["grashof"]
    assert [h["order"] for h in drive["harmonics"]] == [1, 2, 3, 4, 5]
    assert drive["second_harmonic_pct"] < 3 and drive["scan"]["optimum_at_or_below"]
    again = four_bar.analyse(links)             # the reported kinematics are the links' own
    assert drive["left_right_mismatch_deg"] == pytest.approx(again.left_right_mismatch_deg, rel=1e-9)
    assert drive["time_ratio"] == pytest.approx(again.time_ratio, rel=1e-9)
    # the reported excitation drives the model
    problem = {k: v for k, v in data.items() if k != "study"}
    problem["model"]["excitation"] = drive["excitation"]
    spec = parse_problem({**problem, "study": {"kind": "orbit"}})
    assert spec.model.excitation.kind == "four_bar"


def test_an_envelope_without_a_crank_rocker_is_an_honest_failure(tmp_path):
    data = yaml.safe_load(PROBLEM.read_text())
    data["name"] = "too_small"
    data["study"].update(max_link_m=0.0045)
    proc, result = solve(tmp_path, data)
    assert proc.returncode == 1
    doc = yaml.safe_load(result.read_text())
    assert doc["status"]["success"] is False and doc["status"]["code"] == "not_converged"
    assert "drive" not in doc
