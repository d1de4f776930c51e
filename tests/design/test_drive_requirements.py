"""The drive requirements of a co-design and an ensemble (docs/model.md §12) under a four-bar: the
verified orbit meets each limit, the crank-torque limit's multiplier is the finite difference of the
optimal cost in the limit, and an ensemble that scatters the links counts the drive's metrics."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from thorax_ocp.ensembles.samples import SampleSolver
from thorax_ocp.problem.schema import parse_problem
from thorax_ocp.studies.run import run_problem

ROOT = Path(__file__).resolve().parents[2]
LINKS = {"ground_m": 0.03, "crank_m": 0.002, "coupler_m": 0.02938, "rocker_m": 0.004029}
MOTOR = {"gear_ratio": 20, "efficiency": 0.8, "torque_constant_N_m_per_A": 1.18e-3, "resistance_ohm": 1.5,
         "no_load_current_A": 0.04, "supply_voltage_V": 3.7, "shaft_damping_N_m_s": 2e-7,
         "rocker_inertia_kg_m2": 2e-9}


def _flap_codesign(constraints: dict) -> dict:
    """The decoupled flap model under the four-bar and motor: K_f1, K_f2 tuned for eq. (5)."""
    data = yaml.safe_load((ROOT / "problems" / "decoupled_flap.yaml").read_text())
    data["model"]["excitation"] = {"kind": "four_bar", "frequency_hz": 10, "links": LINKS}
    data["model"]["drive_train"] = MOTOR
    data["discretization"] = {"intervals": 100}
    data["study"] = {"kind": "codesign", "variables": {"K_f1": {}, "K_f2": {}}, "objective": {"kind": "eq5"},
                     "constraints": constraints}
    return data


def _solve(constraints: dict) -> dict:
    outcome = run_problem(parse_problem(_flap_codesign(constraints)))
    assert outcome.success, outcome.message
    return outcome.document["codesign"]


def _active(doc: dict, name: str) -> dict:
    (entry,) = [s for s in doc["sensitivities"] if s["constraint"].startswith(name)]
    return entry


def test_the_crank_torque_limit_holds_and_its_multiplier_is_the_costs_derivative():
    limit, h = 0.012, 1e-4
    doc = _solve({"max_crank_torque_N_m": limit})
    drive = doc["operating_points"][0]["drive"]
    # bounded at the collocation points, verified on 720 phases of the CVODES orbit
    assert drive["crank_torque_peak_N_m"] == pytest.approx(limit, rel=1e-3)
    entry = _active(doc, "max_crank_torque")
    assert entry["bound"] == limit and entry["value"] == pytest.approx(limit, rel=1e-6)
    costs = [_solve({"max_crank_torque_N_m": limit + s})["objective"]["value"] for s in (h, -h)]
    assert entry["d_cost_d_bound"] < 0
    assert entry["d_cost_d_bound"] == pytest.approx((costs[0] - costs[1]) / (2 * h), rel=0.02)


@pytest.mark.parametrize(("requirement", "limit", "metric"), [("max_motor_current_A", 0.7, "current_A"),
                                                                ("max_drive_power_W", 0.8, "electrical_power_W")])
def test_the_motor_current_and_power_limits_hold_on_the_verified_orbit(requirement, limit, metric):
    doc = _solve({requirement: limit})
    # the peak current at the collocation points, the mean power with the branch switch smoothed
    assert doc["operating_points"][0]["drive"]["motor"][metric] == pytest.approx(limit, rel=1e-3)
    entry = _active(doc, requirement.rsplit("_", 1)[0])
    assert entry["bound"] == limit and entry["d_cost_d_bound"] < 0


def test_an_ensemble_scatters_the_links_and_counts_the_drive_requirements():
    data = yaml.safe_load((ROOT / "problems" / "delaware_case_b_four_bar.yaml").read_text())
    data["discretization"] = {"intervals": 300}
    data["name"] = "links"
    data["study"] = {"kind": "ensemble", "base": {"kind": "orbit"}, "samples": 4, "seed": 3,
                     "parameters": {"model.excitation.links.coupler_m": {"distribution": "uniform",
                                                                         "relative_half_width": 0.01}},
                     "requirements": {"max_crank_torque_N_m": 0.0166, "max_motor_current_A": 0.95}}
    rows = SampleSolver(parse_problem(data)).run(range(4))
    table = {k: [r[k] for r in rows] for k in rows[0]}
    assert all(table["success"])
    for i, coupler in enumerate(table["model.excitation.links.coupler_m"]):
        # each sample against an orbit study of its own linkage
        one = dict(data, study={"kind": "orbit"})
        one["model"] = dict(data["model"], excitation=dict(data["model"]["excitation"],
                                                           links=dict(LINKS, coupler_m=coupler)))
        drive = run_problem(parse_problem(one)).document["orbit"]["drive"]
        assert table["crank_torque_peak_N_m"][i] == pytest.approx(drive["crank_torque_peak_N_m"], rel=1e-4)
        assert table["motor_current_A"][i] == pytest.approx(drive["motor"]["current_A"], rel=1e-4)
        assert table["meets_max_crank_torque_N_m"][i] == (drive["crank_torque_peak_N_m"] <= 0.0166)
    assert np.ptp(table["crank_torque_peak_N_m"]) > 1e-4       # the links move the torque
