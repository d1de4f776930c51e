"""Study `fit` against independent references: parameters recovered from CVODES bench sweeps at
known values, the covariance against the spread over noise realizations, the Jacobian against
finite differences, Student's t against scipy, rank deficiency, and bad data files (exit 2)."""
import importlib.util
import subprocess
import sys

import numpy as np
import pytest
import yaml
from cases import FLAP, ROOT
from scipy import stats

from thorax_ocp.api import Problem, load_data
from thorax_ocp.calibration import inputs as calibration_inputs
from thorax_ocp.calibration.statistics import student_t_quantile
from thorax_ocp.problem.files import load_problem_file

CMD = [sys.executable, "-m", "thorax_ocp.cli"]
SPEC = importlib.util.spec_from_file_location("make_fit_data", ROOT / "examples" / "make_fit_data.py")
make_fit_data = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(make_fit_data)

FREQUENCIES = np.arange(7.0, 13.01, 0.75)
TRUTH = {"model.flap_spring.K1": 0.0085, "model.aero.force_scale": 0.9}
SD = {"stroke_amplitude_deg": 0.5, "mean_lift_gf": 0.05, "aero_power_W": 0.004}


def flap_fit(directory, rows: list[dict], parameters: dict, **study) -> Problem:
    """The decoupled flap (60 intervals) fitted to `rows` (a CSV of the SD columns) in `directory`."""
    lines = ["frequency_hz," + ",".join(SD)] + [",".join(f"{v:.10g}" for v in (f, *(r[c] for c in SD)))
                                                for f, r in zip(FREQUENCIES, rows)]
    (directory / "data.csv").write_text("\n".join(lines) + "\n")
    data = yaml.safe_load(FLAP.read_text())
    data.update(name="flap_fit", discretization={"intervals": 60, "degree": 3, "scheme": "radau"},
                study={"kind": "fit", "data": "data.csv", "parameters": parameters, "sd": SD, **study})
    path = directory / "flap_fit.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return Problem.from_yaml(path)


@pytest.fixture(scope="module")
def truth_rows():
    """The metrics of a CVODES bench sweep of the decoupled flap at TRUTH (no noise)."""
    spec = load_problem_file(FLAP).with_updates("discretization.intervals", 60)
    return make_fit_data.bench_sweep(spec, TRUTH, FREQUENCIES, tol=1e-9)


def noisy(rows, seed: int) -> list[dict]:
    rng = np.random.default_rng(seed)
    return [{c: r[c] + sd * rng.standard_normal() for c, sd in SD.items()} for r in rows]


BOUNDS = {"model.flap_spring.K1": {"lower": 0.004, "upper": 0.016},
          "model.aero.force_scale": {"lower": 0.3, "upper": 2.0}}


def test_fit_recovers_marched_parameters_within_two_standard_errors(truth_rows, tmp_path):
    outcome = flap_fit(tmp_path, noisy(truth_rows, 0), BOUNDS).solve()
    fit = outcome.document["fit"]
    assert outcome.success and fit["identifiable"] is True
    for path, truth in TRUTH.items():
        p = fit["parameters"][path]
        assert abs(p["estimate"] - truth) < 2 * p["standard_error"], (path, p)
        assert p["ci95"][0] < p["estimate"] < p["ci95"][1] and p["at_bound"] is False
    assert fit["dof"] == 3 * FREQUENCIES.size - 2
    assert fit["chi2"] == pytest.approx(sum(v["residual"] ** 2 for pt in fit["points"] for k, v in pt.items()
                                            if k in SD), rel=1e-9)
    assert fit["chi2"] < fit["initial_chi2"]
    assert all(pt["stable"] and pt["verification"] == "verified" for pt in fit["points"])
    assert outcome.document["provenance"]["data"]["values"] == 3 * FREQUENCIES.size


def test_noise_free_data_give_the_truth(truth_rows, tmp_path):
    fit = flap_fit(tmp_path, truth_rows, BOUNDS).solve().document["fit"]
    for path, truth in TRUTH.items():
        assert fit["parameters"][path]["estimate"] == pytest.approx(truth, rel=2e-4)
    assert fit["chi2"] < 1e-2


def test_covariance_matches_the_spread_over_noise_realizations(truth_rows, tmp_path):
    estimates, errors = [], []
    for seed in range(1, 13):
        fit = flap_fit(tmp_path, noisy(truth_rows, seed), BOUNDS).solve().document["fit"]
        estimates.append([fit["parameters"][p]["estimate"] for p in TRUTH])
        errors.append([fit["parameters"][p]["standard_error"] for p in TRUTH])
    spread, predicted = np.std(estimates, axis=0, ddof=1), np.mean(errors, axis=0)
    # 12 realizations: the sample sd is within [0.55, 1.45] of the true one at 95 %
    assert np.all((0.55 < spread / predicted) & (spread / predicted < 1.5)), (spread, predicted)


def test_equal_weights_scale_the_covariance_and_use_student_t(truth_rows, tmp_path):
    outcome = flap_fit(tmp_path, noisy(truth_rows, 0), BOUNDS, weights="equal").solve()
    fit = outcome.document["fit"]
    assert fit["covariance"]["scaled_by_reduced_chi2"] is True and fit["covariance"]["intervals"] == "student_t"
    q = stats.t.ppf(0.975, fit["dof"])
    for p in fit["parameters"].values():
        assert (p["ci95"][1] - p["ci95"][0]) / 2 == pytest.approx(q * p["standard_error"], rel=1e-9)
    assert all(v["sd"] == 1.0 for pt in fit["points"] for k, v in pt.items() if k in SD)


def test_force_scale_and_air_density_together_are_not_identifiable(truth_rows, tmp_path):
    parameters = {"model.aero.force_scale": {"lower": 0.3, "upper": 2.0},
                  "model.air_density": {"lower": 0.5, "upper": 2.0}}
    outcome = flap_fit(tmp_path, noisy(truth_rows, 0), parameters).solve()
    doc = outcome.document
    assert outcome.success is False and doc["status"]["code"] == "not_identifiable"
    assert doc["fit"]["identifiable"] is False and doc["status"]["identifiable"] is False
    assert all(path in doc["fit"]["message"] for path in parameters)
    assert all(p["standard_error"] is None for p in doc["fit"]["parameters"].values())


@pytest.mark.parametrize("problem", ["flap", "case_b"])
def test_jacobian_matches_central_differences(problem, truth_rows, tmp_path):
    if problem == "flap":
        spec = flap_fit(tmp_path, truth_rows, BOUNDS).spec
        data = load_data(spec, tmp_path)
    else:                                   # the full model, 600 intervals, at 9 Hz (contacts on the lock)
        spec = load_problem_file(ROOT / "problems" / "fit_synthetic_b.yaml")
        data = load_data(spec, ROOT / "problems")
        data = type(data)(data.source, data.frequency_hz[4:5], data.direction[4:5],
                          {k: v[4:5] for k, v in data.values.items()}, {k: v[4:5] for k, v in data.sd.items()},
                          data.lines[4:5])
    solver = calibration_inputs.fit_solver(spec, data)
    base = calibration_inputs.fit_start(spec)
    k = len(solver.parameters)
    points, _ = solver.start(base, np.zeros(k))
    points, r, J = solver.evaluate(points, base, np.zeros(k), True, follow=False)
    # the decoupled model: central differences; the full model: the slope of a least-squares line through
    # +-1, 2, 4, 8 x 1e-4 (each orbit converged to Newton's tolerance on an event mesh pinned to the
    # nearest edges: single differences scatter by a few per cent)
    steps = np.array([-1e-5, 1e-5]) if problem == "flap" else 1e-4 * np.array([-8, -4, -2, -1, 1, 2, 4, 8])
    tolerance = 2e-3 if problem == "flap" else 2e-2
    for i in range(k):
        rows = []
        for step in steps:
            e = np.zeros(k)
            e[i] = step
            moved, r_step, _ = solver.evaluate(points, base, e, False)
            assert moved is not None
            rows.append(r_step)
        slope = np.polyfit(steps, np.array(rows), 1)[0]
        assert np.max(np.abs(slope - J[:, i])) < tolerance * np.max(np.abs(J[:, i])), (i, slope, J[:, i])


@pytest.mark.parametrize("dof", [1, 2, 3, 7, 30, 250])
def test_student_t_quantile_matches_scipy(dof):
    assert student_t_quantile(0.975, dof) == pytest.approx(stats.t.ppf(0.975, dof), rel=1e-9)


# ---------------------------------------------------------------------------
# bad data files and fit parameters: exit 2, the line and column named, nothing written
# ---------------------------------------------------------------------------
GOOD = "frequency_hz,stroke_amplitude_deg,stroke_amplitude_deg_sd,mean_lift_gf\n8,70,0.5,2.1\n9,80,0.5,3.0\n"
BAD_DATA = {
    "missing frequency column": ("stroke_amplitude_deg,mean_lift_gf\n70,2.1\n", ["line 1", "frequency_hz"]),
    "duplicate column": ("frequency_hz,mean_lift_gf,mean_lift_gf\n8,2.1,2.2\n", ["line 1", "column 3"]),
    "sd without its value": ("frequency_hz,mean_lift_gf,aero_power_W_sd\n8,2.1,0.01\n", ["line 1", "column 3"]),
    "unknown column": ("frequency_hz,lift\n8,2.1\n", ["line 1", "column 2"]),
    "non-numeric cell": (GOOD.replace("80,", "eighty,"), ["line 3", "column stroke_amplitude_deg"]),
    "sd not positive": (GOOD.replace("70,0.5", "70,0"), ["line 2", "column stroke_amplitude_deg_sd"]),
    "frequency not positive": (GOOD.replace("\n9,", "\n-9,"), ["line 3", "column frequency_hz"]),
    "too few values": ("frequency_hz,mean_lift_gf\n8,2.1\n", ["study.data"]),
    "a value without sd": ("frequency_hz,aero_power_W\n8,0.1\n9,0.2\n10,0.3\n", ["study.sd.aero_power_W"]),
    "bad direction": (GOOD.replace("mean_lift_gf\n", "mean_lift_gf,direction\n").replace("2.1\n", "2.1,sideways\n")
                      .replace("3.0\n", "3.0,up\n"), ["line 2", "column direction"]),
}


def bad_problem(tmp_path, csv: str, parameters: dict | None = None):
    (tmp_path / "data.csv").write_text(csv)
    data = yaml.safe_load(FLAP.read_text())
    data.update(name="flap_fit", study={"kind": "fit", "data": "data.csv", "sd": {"mean_lift_gf": 0.05},
                                        "parameters": parameters or {"model.flap_spring.K1": {}}})
    path = tmp_path / "flap_fit.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.mark.parametrize("case, command", [(case, "validate") for case in BAD_DATA]
                         + [("non-numeric cell", "solve"), ("too few values", "solve")], ids=str)
def test_bad_data_file_exits_2_naming_line_and_column(case, command, tmp_path):
    csv, named = BAD_DATA[case]
    path = bad_problem(tmp_path, csv, {"model.flap_spring.K1": {}, "model.aero.force_scale": {}}
                       if case == "too few values" else None)
    before = set(tmp_path.iterdir())
    proc = subprocess.run([*CMD, command, str(path), *(["--out", str(tmp_path / "out")] if command == "solve" else [])],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stderr
    assert all(n in proc.stderr for n in named), proc.stderr
    assert "Traceback" not in proc.stderr and set(tmp_path.iterdir()) == before


@pytest.mark.parametrize("parameter", ["model.excitation.frequency_hz", "frequency_hz", "model.flap_spring.K9",
                                       "model.rotation_spring.K1"])
def test_bad_fit_parameter_exits_2_naming_it(parameter, tmp_path):
    path = bad_problem(tmp_path, GOOD, {parameter: {}})
    proc = subprocess.run([*CMD, "validate", str(path)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and f"study.parameters.{parameter}" in proc.stderr, proc.stderr


def test_missing_data_file_exits_2(tmp_path):
    path = bad_problem(tmp_path, GOOD)
    (tmp_path / "data.csv").unlink()
    proc = subprocess.run([*CMD, "validate", str(path)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "study.data" in proc.stderr, proc.stderr


@pytest.mark.slow
def test_shipped_synthetic_fit_recovers_the_truth(tmp_path):
    """problems/fit_synthetic_b.yaml by the real command: the estimates within two standard errors of the
    parameters its data were marched at, every orbit verified and stable, the fitted problem valid."""
    problem = ROOT / "problems" / "fit_synthetic_b.yaml"
    proc = subprocess.run([*CMD, "solve", str(problem), "--out", str(tmp_path), "--no-plot"], capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    doc = yaml.safe_load((tmp_path / "fit_synthetic_b.yaml").read_text())
    fit = doc["fit"]
    assert doc["status"]["success"] and fit["identifiable"] and fit["dof"] == 36 - 3
    for path, truth in make_fit_data.TRUTH.items():
        p = fit["parameters"][path]
        assert abs(p["estimate"] - truth) < 2 * p["standard_error"], (path, p)
        low, high = p["profile_ci95"]
        assert low < p["estimate"] < high
        assert len(fit["profiles"][path]) >= 5
    assert all(pt["stable"] and pt["verification"] == "verified" for pt in fit["points"])
    assert len(doc["orbits"]) == 12 and doc["provenance"]["data"]["rows"] == 12
    fitted = yaml.safe_load((tmp_path / "fit_synthetic_b.fitted.yaml").read_text())
    assert fitted["study"] == {"kind": "orbit"}
    assert fitted["model"]["aero"]["force_scale"] == fit["parameters"]["model.aero.force_scale"]["estimate"]
    assert fitted["model"]["flap_spring"]["K1"] == fit["parameters"]["model.flap_spring.K1"]["estimate"]
    proc = subprocess.run([*CMD, "validate", str(tmp_path / "fit_synthetic_b.fitted.yaml")], capture_output=True,
                          text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert not (tmp_path / "fit_synthetic_b.png").exists()


@pytest.mark.slow
def test_paper_lock_fit_recovers_the_marched_truth(tmp_path):
    """problems/fit_paper_lock_a.yaml: case A with the paper's lock form, whose orbits only shooting
    finds, fitted to CVODES marches at known parameters (the shipped CSV): the estimates within two
    standard errors of the truth, every orbit found by shooting, verified and stable."""
    problem = Problem.from_yaml(ROOT / "problems" / "fit_paper_lock_a.yaml")
    outcome = problem.solve()
    fit = outcome.document["fit"]
    assert outcome.success, outcome.message
    assert fit["identifiable"] and fit["dof"] == 12 - 2
    _, truth, _, _ = make_fit_data.DATASETS["fit_paper_lock_a"]
    for path, value in truth.items():
        p = fit["parameters"][path]
        assert abs(p["estimate"] - value) < 2 * p["standard_error"], (path, p)
        assert p["estimate"] != p["initial"]
    assert all(o.solver["method"] == "shooting" and o.success and o.stable for o in outcome.fit.orbits)
    assert all(pt["stable"] and pt["verification"] == "verified" for pt in fit["points"])
    assert fit["chi2"] < 0.1 * outcome.fit.initial_chi2


def test_shipped_paper_fit_matches_both_values_with_no_degree_of_freedom_left(tmp_path):
    """problems/fit_paper_case_b.yaml: two values, two parameters: an exact fit whose intervals come from
    the assumed standard deviations alone."""
    problem = Problem.from_yaml(ROOT / "problems" / "fit_paper_case_b.yaml")
    outcome = problem.solve()
    fit = outcome.document["fit"]
    assert outcome.success and fit["identifiable"] and fit["dof"] == 0 and fit["reduced_chi2"] is None
    assert fit["chi2"] < 1e-8
    (point,) = fit["points"]
    assert point["mean_lift_gf"]["fitted"] == pytest.approx(4.15, abs=1e-5)
    assert point["aero_power_W"]["fitted"] == pytest.approx(0.24, abs=1e-6)
    assert point["stable"] and point["verification"] == "verified"
    kappa = fit["parameters"]["model.aero.force_scale"]
    assert kappa["estimate"] < 1 and kappa["standard_error"] > 0 and fit["covariance"]["intervals"] == "normal"
    assert outcome.fitted_document["model"]["aero"]["force_scale"] == kappa["estimate"]
    written = problem.write(outcome, tmp_path)
    assert [p.name for p in written] == ["fit_paper_case_b.yaml", "fit_paper_case_b.fitted.yaml", "fit_paper_case_b.png"]
    assert written[2].read_bytes().startswith(b"\x89PNG")


def test_rows_inside_a_hysteresis_band_follow_their_bench_sweep(tmp_path):
    """hardening_fold (eq. 4, a band 18.55-19.85 Hz): rows marked up and down at the same frequencies
    inside the band are compared with the upper and the lower branch, as CVODES bench sweeps up and down
    meet them; the fit from a perturbed start gives back the spring."""
    spec = load_problem_file(ROOT / "problems" / "hardening_fold.yaml")
    truth = {"model.flap_spring.K1": 0.008}
    up, down = [17.0, 18.0, 18.75, 19.25, 19.6], [21.0, 20.5, 19.6, 19.25, 18.75]
    rows = make_fit_data.bench_sweep(spec, truth, up, tol=1e-9) + make_fit_data.bench_sweep(spec, truth, down, tol=1e-9)
    directions = ["up"] * len(up) + ["down"] * len(down)
    lines = ["frequency_hz,direction,stroke_amplitude_deg,mean_lift_gf"] + [
        f"{f:g},{d},{r['stroke_amplitude_deg']:.8g},{r['mean_lift_gf']:.8g}"
        for f, d, r in zip(up + down, directions, rows)]
    (tmp_path / "data.csv").write_text("\n".join(lines) + "\n")
    data = yaml.safe_load((ROOT / "problems" / "hardening_fold.yaml").read_text())
    data.update(name="band_fit", study={"kind": "fit", "data": "data.csv", "sd": {"stroke_amplitude_deg": 0.5,
                                                                                   "mean_lift_gf": 0.05},
                                        "parameters": {"model.flap_spring.K1": {"initial": 0.0081}}})
    path = tmp_path / "band_fit.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    outcome = Problem.from_yaml(path).solve()
    fit = outcome.document["fit"]
    assert outcome.success
    assert fit["parameters"]["model.flap_spring.K1"]["estimate"] == pytest.approx(0.008, rel=1e-4)
    for pt, row in zip(fit["points"], rows):
        assert pt["stroke_amplitude_deg"]["fitted"] == pytest.approx(row["stroke_amplitude_deg"], abs=0.05)
        assert pt["stable"]
    inside = {(pt["frequency_hz"], pt["direction"]): pt["stroke_amplitude_deg"]["fitted"] for pt in fit["points"]}
    for f in (18.75, 19.25, 19.6):
        assert inside[(f, "up")] - inside[(f, "down")] > 20          # the upper branch up, the lower down


def test_a_parameter_ending_at_its_bound_is_flagged(truth_rows, tmp_path):
    bounds = {**BOUNDS, "model.flap_spring.K1": {"lower": 0.004, "upper": 0.0083}}      # the truth is 0.0085
    fit = flap_fit(tmp_path, truth_rows, bounds).solve().document["fit"]
    k1 = fit["parameters"]["model.flap_spring.K1"]
    assert k1["at_bound"] == "upper" and k1["estimate"] == pytest.approx(0.0083, rel=1e-9)
    assert fit["parameters"]["model.aero.force_scale"]["at_bound"] is False
