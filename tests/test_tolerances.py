"""Tolerance bands of a co-design (`study.tolerances`): on the decoupled flap (60 intervals), K_f1 and
K_f2 tuned for L/D with a lift requirement 0.1 gf below the optimum's, the air density scattered by
2 %. An independent ensemble (another seed) drawn uniformly within the reported bands meets the
yield within its interval; bands widened by 50 % miss it; an active requirement (the lift maximized
under a 90 deg stroke limit) reports the margin it needs instead of a band."""
import copy

import pytest
import yaml

from thorax_ocp.api import Problem
from thorax_ocp.ensemble_study import run_ensemble
from thorax_ocp.problem import ProblemError, parse_problem
from thorax_ocp.tolerances import BAND_CAP, ensemble_problem

from conftest import FLAP

YIELD, SAMPLES = 0.9, 300
SCATTER = {"model.air_density": {"distribution": "normal", "relative_sd": 0.02}}


def flap(study: dict) -> dict:
    data = yaml.safe_load(FLAP.read_text())
    data["name"] = "flap_tolerances"
    data["discretization"] = {"intervals": 60, "degree": 3, "scheme": "radau"}
    data["study"] = {"kind": "codesign", "variables": {"K_f1": {}, "K_f2": {}}, **study}
    return data


@pytest.fixture(scope="module")
def banded(tmp_path_factory):
    optimum = Problem(parse_problem(flap({"objective": {"kind": "max_lift_to_drag"}}))).solve()
    lift = optimum.document["codesign"]["operating_points"][0]["metrics"]["mean_lift_gf"]
    data = flap({"objective": {"kind": "max_lift_to_drag"}, "constraints": {"min_lift_gf": lift - 0.1},
                 "tolerances": {"yield": YIELD, "samples": SAMPLES, "scatter": SCATTER}})
    spec = parse_problem(data)
    outcome = Problem(spec).solve(out_dir=tmp_path_factory.mktemp("bands"))
    return spec, outcome


def independent_yield(spec, outcome, widen: float, tmp_path) -> tuple[float, list[float]]:
    bands = {p: widen * b / 100 for p, b in outcome.document["codesign"]["tolerances"]["bands_pct"].items()}
    problem = ensemble_problem(spec, outcome.spec_document, {}, bands, SAMPLES, seed=99)
    block = run_ensemble(problem, out_dir=tmp_path, workers=2).document["ensemble"]
    return block["yield"], block["yield_ci95"]


@pytest.mark.slow
def test_reported_bands_meet_the_yield_in_an_independent_ensemble(banded, tmp_path):
    spec, outcome = banded
    block = outcome.document["codesign"]["tolerances"]
    assert outcome.success
    assert block["achieved"]["yield_ci95"][0] >= YIELD and block["achieved"]["samples"] == SAMPLES
    assert set(block["bands_pct"]) == {"K_f1", "K_f2"}
    assert all(0 < b < 100 * BAND_CAP for b in block["bands_pct"].values())
    assert block["sensitivity_per_percent"]["K_f1"]["min_lift_gf"]["model excitation"] != 0
    value, (low, high) = independent_yield(spec, outcome, 1.0, tmp_path)
    assert high >= YIELD                       # the independent draw is consistent with the asked yield
    # the spec states the bands, to 4 significant digits
    mech = outcome.spec_document["mechanism"]["tolerances"]
    assert mech["bands_pct"]["K_f1"] == pytest.approx(block["bands_pct"]["K_f1"], rel=5e-4)


@pytest.mark.slow
def test_bands_widened_by_half_miss_the_yield(banded, tmp_path):
    spec, outcome = banded
    value, (low, high) = independent_yield(spec, outcome, 1.5, tmp_path)
    assert high < YIELD


@pytest.mark.slow
def test_an_active_requirement_reports_the_margin_it_needs(tmp_path):
    data = flap({"objective": {"kind": "max_lift"}, "constraints": {"max_stroke_amplitude_deg": 90},
                 "tolerances": {"yield": YIELD, "samples": SAMPLES, "scatter": SCATTER}})
    outcome = Problem(parse_problem(data)).solve(out_dir=tmp_path)
    block = outcome.document["codesign"]["tolerances"]
    assert block["bands_pct"] is None and block["achieved"] is None
    (check,) = block["requirements"]
    assert check["requirement"] == "max_stroke_amplitude_deg" and not check["holds"]
    assert abs(check["margin"]) < 1e-2            # deg: the stroke limit is active at the optimum
    needed = check["needed_margin"]
    assert 0 < needed["1%"] < needed["2%"] < needed["5%"]


def test_tolerances_need_requirements():
    data = flap({"objective": {"kind": "max_lift"}, "tolerances": {"yield": 0.9}})
    with pytest.raises(ProblemError) as err:
        parse_problem(data)
    assert [i[0] for i in err.value.issues] == ["study.tolerances.requirements"]
    bad = copy.deepcopy(data)
    bad["study"]["tolerances"] = {"yield": 1.5, "requirements": {"min_lift_gf": 1.0}}
    with pytest.raises(ProblemError) as err:
        parse_problem(bad)
    assert [i[0] for i in err.value.issues] == ["study.tolerances.yield"]

