"""The excitation kinds of the model (docs/model.md §2, §11): the orbit under a four-bar drive against
the independent model, whose rocker is found by intersecting the coupler's and the rocker's circles;
one harmonic of order 1 against the cosine; and the drive amplitude refused wherever a study would
set or vary it under a drive that fixes theta_e itself."""
import copy

import pytest
import yaml
from cases import ROOT
from independent_model import march_from_rest

from thorax_ocp.problem.fields import ProblemError
from thorax_ocp.problem.schema import parse_problem
from thorax_ocp.studies.run import run_problem

QUICK_RETURN = {"ground_m": 0.035, "crank_m": 0.01, "coupler_m": 0.04, "rocker_m": 0.02}   # time ratio 1.2


def case_b(excitation: dict, intervals: int = 300) -> dict:
    data = yaml.safe_load((ROOT / "problems" / "delaware_case_b.yaml").read_text())
    data["model"]["excitation"] = excitation
    data["discretization"] = {"intervals": intervals, "degree": 3, "scheme": "radau"}
    data["name"] = "excitation"
    return data


def test_four_bar_orbit_matches_the_independent_model():
    data = case_b({"kind": "four_bar", "frequency_hz": 10, "links": QUICK_RETURN})
    doc = run_problem(parse_problem(data)).document
    assert doc["status"]["code"] == "verified"
    metrics = doc["orbit"]["metrics"]
    marched = march_from_rest(data["model"], tol=1e-9, change_tol=1e-7, multipliers=False)
    assert marched.converged and marched.period == 1
    assert metrics["stroke_amplitude_deg"] == pytest.approx(marched.stroke_amplitude_deg, abs=0.05)
    assert metrics["mean_lift_gf"] == pytest.approx(marched.mean_lift_gf, rel=1e-3)
    assert metrics["input_power_W"] == pytest.approx(marched.input_power_W, rel=1e-3)


def test_one_harmonic_is_the_cosine():
    def flap(excitation):
        data = yaml.safe_load((ROOT / "problems" / "decoupled_flap.yaml").read_text())
        data["model"]["excitation"] = excitation
        return run_problem(parse_problem(data)).document
    cosine = flap({"amplitude_deg": 30, "frequency_hz": 10})
    harmonic = flap({"kind": "harmonics", "frequency_hz": 10, "harmonics": [{"order": 1, "amplitude_deg": 30}]})
    for key in ("stroke_amplitude_deg", "mean_lift_gf", "aero_power_W"):
        assert harmonic["orbit"]["metrics"][key] == pytest.approx(cosine["orbit"]["metrics"][key], rel=1e-9), key


@pytest.mark.parametrize("study, where", [
    ({"kind": "codesign", "variables": {"amplitude_deg": {}, "K_f1": {}}, "objective": {"kind": "max_lift"}},
     "study.variables.amplitude_deg"),
    ({"kind": "codesign", "variables": {"K_f1": {}}, "objective": {"kind": "max_lift"},
      "operating_points": [{"frequency_hz": 9, "amplitude_deg": 25}]}, "study.operating_points[0].amplitude_deg"),
    ({"kind": "ensemble", "base": {"kind": "orbit"}, "samples": 4,
      "parameters": {"model.excitation.amplitude_deg": {"distribution": "normal", "relative_sd": 0.01}}},
     "study.parameters.model.excitation.amplitude_deg"),
])
def test_the_drive_amplitude_is_refused_under_a_four_bar(study, where):
    data = case_b({"kind": "four_bar", "frequency_hz": 10, "links": QUICK_RETURN})
    data["study"] = copy.deepcopy(study)
    with pytest.raises(ProblemError) as err:
        parse_problem(data)
    assert err.value.issues[0][0] == where
