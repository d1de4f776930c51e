"""Tolerance bands of a co-design (`study.tolerances`): on the decoupled flap (60 intervals), K_f1 and
K_f2 tuned for L/D with a lift requirement 0.1 gf below the optimum's, the air density scattered by
2 %. An independent ensemble (another seed) drawn uniformly within the reported bands meets the
yield within its interval; bands widened by 50 % miss it; the sensitivities agree with cold solves
of the tuned spec. An active requirement (the shipped problems/codesign_flap_multipoint.yaml: the worst
lift of three frequencies maximized under a 90 deg stroke limit) reports the margin it needs instead of a
band, and its robust optimum backs the limit off until a 2 % band holds."""
import copy

import pytest
import yaml
from cases import FLAP, ROOT

from thorax_ocp.api import Problem
from thorax_ocp.problem.fields import ProblemError
from thorax_ocp.problem.schema import parse_problem
from thorax_ocp.studies.ensemble_study import run_ensemble
from thorax_ocp.studies.run import run_problem
from thorax_ocp.studies.tolerance_study import (
    BAND_CAP,
    CONFIRMATIONS,
    RESOLUTION,
    ROBUST_PASSES,
    ROBUST_SLACK,
    ensemble_problem,
)

YIELD, SAMPLES = 0.9, 300
ACTIVE_SAMPLES = 100        # the shipped co-design's confirming ensembles
SCATTER = {"model.air_density": {"distribution": "normal", "relative_sd": 0.02}}


def flap(study: dict) -> dict:
    data = yaml.safe_load(FLAP.read_text())
    data["name"] = "flap_tolerances"
    data["discretization"] = {"intervals": 60, "degree": 3, "scheme": "radau"}
    data["study"] = {"kind": "codesign", "variables": {"K_f1": {}, "K_f2": {}}, **study}
    return data


def banded(tmp_path):
    """The co-design with its tolerance study, and its spec."""
    optimum = Problem(parse_problem(flap({"objective": {"kind": "max_lift_to_drag"}}))).solve()
    lift = optimum.document["codesign"]["operating_points"][0]["metrics"]["mean_lift_gf"]
    data = flap({"objective": {"kind": "max_lift_to_drag"}, "constraints": {"min_lift_gf": lift - 0.1},
                 "tolerances": {"yield": YIELD, "samples": SAMPLES, "scatter": SCATTER}})
    spec = parse_problem(data)
    return spec, Problem(spec).solve(out_dir=tmp_path)


def independent_yield(spec, outcome, widen: float, tmp_path) -> tuple[float, list[float]]:
    bands = {p: widen * b / 100 for p, b in outcome.document["codesign"]["tolerances"]["bands_pct"].items()}
    problem = ensemble_problem(spec, outcome.spec_document, {}, bands, SAMPLES, seed=99)
    block = run_ensemble(problem, out_dir=tmp_path, workers=2).document["ensemble"]
    return block["yield"], block["yield_ci95"]


@pytest.mark.slow
def test_reported_bands_meet_the_yield_and_bands_half_again_as_wide_miss_it(tmp_path):
    """Every check of one co-design's bands in one test (a module fixture would be solved again on
    each pytest worker)."""
    spec, outcome = banded(tmp_path)
    block = outcome.document["codesign"]["tolerances"]
    assert outcome.success
    assert block["achieved"]["yield_ci95"][0] >= YIELD and block["achieved"]["samples"] == SAMPLES
    assert set(block["bands_pct"]) == {"flap_spring.K1", "flap_spring.K2"}
    assert all(0 < b < 100 * BAND_CAP for b in block["bands_pct"].values())
    # the widest factor of the stack-up's bands that holds is within RESOLUTION of one that misses
    lo, hi = block["scale_of_stack_up"], block["scale_that_misses"]
    assert hi is not None and lo < hi <= (1 + RESOLUTION) * lo and block["confirming_ensembles"] <= CONFIRMATIONS
    # independent ensembles (another seed): within the bands consistent with the asked yield, within
    # bands widened by 50 % not
    value, (low, high) = independent_yield(spec, outcome, 1.0, tmp_path / "as_reported")
    assert high >= YIELD
    value, (low, high) = independent_yield(spec, outcome, 1.5, tmp_path / "wider")
    assert high < YIELD
    # the spec states each part's band and sensitivities in its section, to 4 significant digits
    mech = outcome.spec_document["mechanism"]
    for key in ("K1", "K2"):
        band = block["bands_pct"][f"flap_spring.{key}"]
        assert mech["flap_spring"][f"{key}_tolerance_pct"] == pytest.approx(band, rel=5e-4)
        sens = block["sensitivity_per_percent"][f"flap_spring.{key}"]["min_lift_gf"]
        assert list(sens) == ["10 Hz"]
        assert mech["flap_spring"][f"{key}_sensitivity_per_percent"]["min_lift_gf"]["10 Hz"] == pytest.approx(
            sens["10 Hz"], rel=5e-4)
    assert mech["tolerances"]["achieved"]["samples"] == SAMPLES
    assert mech["tolerances"]["achieved"]["yield"] == pytest.approx(block["achieved"]["yield"], rel=5e-4)
    # the change of the lift per 1 % of each part (central differences at +-1 % of orbits predicted
    # from the tuned one) against cold solves of the tuned spec at +-0.5 %
    tuned = parse_problem({k: v for k, v in outcome.spec_document.items() if k != "mechanism"})
    for key in ("K1", "K2"):
        path = f"model.flap_spring.{key}"
        value = getattr(tuned.model.flap_spring, key)
        lift = [run_problem(tuned.with_updates(path, value * (1 + sign * 0.005))).document["orbit"]["metrics"]
                ["mean_lift_gf"] for sign in (1, -1)]
        reported = block["sensitivity_per_percent"][f"flap_spring.{key}"]["min_lift_gf"]["10 Hz"]
        assert reported == pytest.approx(lift[0] - lift[1], rel=5e-3, abs=1e-6), key


@pytest.mark.slow
def test_an_active_requirement_reports_the_margin_it_needs_and_the_robust_optimum_keeps_it(tmp_path):
    """The shipped multi-point flap co-design (its tolerance study with 100-sample ensembles)."""
    problem = Problem.from_yaml(ROOT / "problems" / "codesign_flap_multipoint.yaml").with_updates(
        "study.tolerances.samples", ACTIVE_SAMPLES)
    target = problem.spec.study.tolerances.target_yield
    outcome = problem.solve(out_dir=tmp_path)
    block = outcome.document["codesign"]["tolerances"]
    assert block["bands_pct"] is None and block["achieved"] is None
    (check,) = [r for r in block["requirements"] if not r["holds"]]
    assert (check["requirement"], check["operating_point"]) == ("max_stroke_amplitude_deg", "9 Hz")
    assert abs(check["margin"]) < 1e-2            # deg: the stroke limit is active at the optimum
    needed = check["needed_margin"]
    assert 0 < needed["1%"] < needed["2%"] < needed["5%"]
    # the robust optimum: first the limit tightened by the margin 2 % bands need, then the back-off moved
    # until the confirmed band is about 2 %
    robust = outcome.document["codesign"]["robust"]
    first, *more = robust["passes"]
    assert first["back_off"]["max_stroke_amplitude_deg"] == pytest.approx(needed["2%"])
    assert 1 <= len(robust["passes"]) <= ROBUST_PASSES
    limit = robust["constraints"]["max_stroke_amplitude_deg"]
    assert robust["success"] and limit < 90
    for pt in robust["operating_points"]:
        assert pt["metrics"]["stroke_amplitude_deg"] <= limit * (1 + 1e-3)
    assert robust["cost"] > outcome.document["codesign"]["objective"]["value"]     # it lifts less
    bands = robust["tolerances"]["bands_pct"]
    assert set(bands) == {"flap_spring.K1"}
    assert 2.0 * (1 - RESOLUTION) <= bands["flap_spring.K1"] <= 2.0 * (1 + ROBUST_SLACK)
    checks = robust["tolerances"]["requirements"]
    assert all(r["holds"] for r in checks) and len(checks) == len(block["requirements"])
    assert all(r["limit"] == 90 for r in checks if r["requirement"] == "max_stroke_amplitude_deg")
    assert robust["tolerances"]["achieved"]["yield_ci95"][0] >= target
    name = problem.spec.name
    written = {p.name for p in problem.write(outcome, tmp_path / "out")}
    assert written == {f"{name}.yaml", f"{name}.spec.yaml", f"{name}.robust.spec.yaml", f"{name}.png",
                       f"{name}_tolerances.png", f"{name}_robust_tolerances.png"}
    spec = yaml.safe_load((tmp_path / "out" / f"{name}.robust.spec.yaml").read_text())
    assert spec["mechanism"]["flap_spring"]["K1_tolerance_pct"] == pytest.approx(bands["flap_spring.K1"], rel=5e-4)
    assert spec["mechanism"]["source"]["robust"] is True
    # an independent ensemble (another seed) of the robust mechanism within its band is consistent with the yield
    robust_spec = parse_problem({k: v for k, v in spec.items() if k != "mechanism"})
    independent = ensemble_problem(problem.spec, spec, {}, {"flap_spring.K1": bands["flap_spring.K1"] / 100},
                                   SAMPLES, seed=99)
    assert robust_spec.model.flap_spring.K1 == independent.model.flap_spring.K1
    low, high = run_ensemble(independent, out_dir=tmp_path / "check", workers=2).document["ensemble"]["yield_ci95"]
    assert high >= target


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


LINKS = {"ground_m": 0.03, "crank_m": 0.002, "coupler_m": 0.02938, "rocker_m": 0.004029}
LINK_YIELD, LINK_SAMPLES = 0.8, 60


def test_a_four_bar_codesign_bands_its_links_as_parts(tmp_path):
    """Under a four-bar the links are parts too: each gets a band (in the spec's `mechanism.drive`) that the
    confirming ensembles hold, and its change per 1 % (a central difference at +-1 %, within 2.3 % of the
    derivative here: the linkage's Theta_e is curved in its links) agrees with cold orbit solves of the tuned
    spec at +-1 %."""
    def four_bar(study: dict) -> dict:
        data = flap({"objective": {"kind": "max_lift_to_drag"}, **study})
        data["model"]["excitation"] = {"kind": "four_bar", "frequency_hz": 10, "links": LINKS}
        return data

    optimum = Problem(parse_problem(four_bar({}))).solve()
    lift = optimum.document["codesign"]["operating_points"][0]["metrics"]["mean_lift_gf"]
    spec = parse_problem(four_bar({"tolerances": {"yield": LINK_YIELD, "samples": LINK_SAMPLES,
                                                  "requirements": {"min_lift_gf": lift - 0.1}}}))
    outcome = Problem(spec).solve(out_dir=tmp_path)
    assert outcome.success, outcome.document["status"]["message"]
    block = outcome.document["codesign"]["tolerances"]
    links = {f"drive.{link}" for link in LINKS}
    assert set(block["bands_pct"]) == {"flap_spring.K1", "flap_spring.K2"} | links
    assert all(0 < b <= 100 * BAND_CAP for b in block["bands_pct"].values())
    assert block["achieved"]["yield_ci95"][0] >= LINK_YIELD and block["achieved"]["samples"] == LINK_SAMPLES
    drive = outcome.spec_document["mechanism"]["drive"]
    tuned = parse_problem({k: v for k, v in outcome.spec_document.items() if k != "mechanism"})
    for link in LINKS:
        assert drive[f"{link}_tolerance_pct"] == pytest.approx(block["bands_pct"][f"drive.{link}"], rel=5e-4)
        path = f"model.excitation.links.{link}"
        lift = [run_problem(tuned.with_updates(path, LINKS[link] * (1 + sign * 0.01))).document["orbit"]["metrics"]
                ["mean_lift_gf"] for sign in (1, -1)]
        reported = block["sensitivity_per_percent"][f"drive.{link}"]["min_lift_gf"]["10 Hz"]
        assert reported == pytest.approx((lift[0] - lift[1]) / 2, rel=2e-3, abs=1e-6), link
