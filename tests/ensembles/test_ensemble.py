"""Study `ensemble`: bad sampling plans exit 2 naming the key; every sample equals its variant
solved alone (a cold orbit solve of that one problem, the shipped ensembles' samples included); a
2-worker LocalCluster gives the rows of a 1-worker one; a worker killed mid-run loses and
duplicates no sample; a sample that kills every worker it meets gets status worker_lost; resume
skips the chunks written; the yield and its interval against scipy; on the paper's lock form the samples
are shot and equal independent marches from rest."""
import math
import os
import subprocess
import sys

import numpy as np
import pyarrow.parquet as pq
import pytest
import yaml
from cases import COEXISTING, ROOT, case_a_data
from independent_model import march_from_rest

from thorax_ocp.ensembles import inputs as ensemble_inputs
from thorax_ocp.ensembles.cluster import check_workers, versions
from thorax_ocp.ensembles.samples import FAULT_ENV, ORBIT_METRICS, Rows, SampleSolver, chunks, orbit_metrics, tour
from thorax_ocp.orbit.inputs import build_solver
from thorax_ocp.problem import model_values
from thorax_ocp.problem.fields import ProblemError
from thorax_ocp.problem.files import load_problem_file
from thorax_ocp.problem.schema import parse_problem
from thorax_ocp.studies.ensemble_study import parts_directory, run_ensemble, schema
from thorax_ocp.studies.run import run_problem

TOLERANCE = ROOT / "problems" / "tolerance_case_a.yaml"
DESIGN_MAP = ROOT / "problems" / "design_map_case_a.yaml"
#: metrics a sample and its variant solved alone share to this relative error (the cold solve's mesh
#: is adapted to its own seed, the sample's is the nominal orbit's event mesh)
AGREEMENT = 1e-4
COMPARED = ("mean_lift_gf", "aero_power_W", "stroke_amplitude_deg", "lift_to_drag", "rotation_amplitude_deg")


def small_ensemble(samples: int = 8, chunk_size: int = 3, **study) -> dict:
    data = yaml.safe_load(TOLERANCE.read_text())
    data["name"] = "small_ensemble"
    data["study"] = {"kind": "ensemble", "base": {"kind": "orbit"}, "samples": samples, "seed": 3,
                     "chunk_size": chunk_size,
                     "parameters": {"model.flap_spring.K1": {"distribution": "normal", "relative_sd": 0.05},
                                    "model.alpha_star_deg": {"distribution": "uniform", "half_width": 1.0}},
                     "requirements": {"min_lift_gf": 3.9, "stable": True}, **study}
    return data


def write(tmp_path, data: dict, name: str = "ensemble.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


# ---------------------------------------------------------------------------
# Plans
# ---------------------------------------------------------------------------

BAD_PLANS = [
    ({"parameters": {"model.flap_spring.K9": {"distribution": "normal", "sd": 1e-4}}},
     "study.parameters.model.flap_spring.K9"),
    ({"parameters": {"model.flap_spring.K1": {"distribution": "normal", "sd": -1e-4}}},
     "study.parameters.model.flap_spring.K1.sd"),
    ({"parameters": {"model.flap_spring.K1": {"grid": [0.006]}}}, "study.parameters.model.flap_spring.K1.grid"),
    ({"method": "grid"}, "study.parameters.model.flap_spring.K1.grid"),
    ({"parameters": {"model.flap_spring.K1": {"distribution": "uniform", "lower": 0.007, "upper": 0.006}}},
     "study.parameters.model.flap_spring.K1.upper"),
    ({"parameters": {"model.flap_spring.K1": {"distribution": "lognormal", "sd": 1e-4}}},
     "study.parameters.model.flap_spring.K1.sd"),
    ({"groups": {"membrane": {"paths": ["model.wing.inertia.Jq"], "distribution": "normal",
                              "relative_sd": 0.1}}}, "study.groups.membrane.paths[0]"),
    ({"scheduler": "host:8786"}, "study.scheduler"),
    ({"base": {"kind": "fit"}}, "study.base.kind"),
]


@pytest.mark.parametrize("change, key", BAD_PLANS)
def test_bad_plans_are_refused_naming_the_key(change, key):
    data = small_ensemble()
    data["study"].update(change)
    with pytest.raises(ProblemError) as err:
        parse_problem(data)
    assert key in [issue[0] for issue in err.value.issues]


def test_bad_plans_exit_2_naming_the_key_with_nothing_written(tmp_path):
    paths = []
    for k, (change, key) in enumerate(BAD_PLANS):
        data = small_ensemble()
        data["study"].update(change)
        data["name"] = f"bad_{k}"
        paths.append(str(write(tmp_path, data, f"bad_{k}.yaml")))
    proc = subprocess.run([sys.executable, "-m", "thorax_ocp.cli", "validate", paths[0]], capture_output=True,
                          text=True, cwd=tmp_path)
    assert proc.returncode == 2 and BAD_PLANS[0][1] in proc.stderr
    proc = subprocess.run([sys.executable, "-m", "thorax_ocp.cli", "solve", *paths, "--out", "out"],
                          capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 2 and not (tmp_path / "out").exists()
    for path, (change, key) in zip(paths, BAD_PLANS):            # every file's issues are reported
        assert key in proc.stderr, path


def test_grid_plan_is_the_full_factorial_in_row_major_order():
    spec = load_problem_file(DESIGN_MAP)
    plan = ensemble_inputs.ensemble_plan(spec)
    assert plan.count == 625
    k1 = np.linspace(5e-3, 1e-2, 25)
    kr = np.geomspace(3e-5, 4e-4, 25)
    for i in (0, 1, 24, 25, 312, 624):
        v = plan.values(i)
        assert v["model.flap_spring.K1"] == pytest.approx(k1[i // 25], rel=1e-12)
        assert v["model.rotation_spring.K1"] == pytest.approx(kr[i % 25], rel=1e-12)
    assert [list(c) for c in chunks(plan.count, 25)][1] == list(range(25, 50))


def test_tolerance_plan_draws_the_issue_scatter():
    spec = load_problem_file(TOLERANCE)
    plan = ensemble_inputs.ensemble_plan(spec)
    names, X = plan.table()
    col = {n: X[:, j] for j, n in enumerate(names)}
    nominal = {p: model_values.resolve(spec, p) for p in names if not p.startswith("group:")}
    for path in ("model.flap_spring.K1", "model.flap_spring.K2", "model.rotation_spring.K1",
                 "model.rotation_spring.K2"):
        assert np.std(col[path]) / nominal[path] == pytest.approx(0.05, rel=0.08)
    assert col["model.alpha_star_deg"].min() >= 23 and col["model.alpha_star_deg"].max() <= 27
    factor = col["group:membrane"]
    assert np.std(factor) == pytest.approx(0.1, rel=0.08)
    np.testing.assert_allclose(col["model.wing.inertia.Jy"] / nominal["model.wing.inertia.Jy"], factor, rtol=1e-12)
    np.testing.assert_allclose(col["model.wing.inertia.Jyz"] / nominal["model.wing.inertia.Jyz"], factor, rtol=1e-12)


def test_tour_visits_every_sample_of_a_chunk_once():
    plan = ensemble_inputs.ensemble_plan(load_problem_file(TOLERANCE))
    ids = list(range(50, 100))
    order = tour(plan, ids)
    assert sorted(order) == ids


# ---------------------------------------------------------------------------
# Samples against their variants solved alone
# ---------------------------------------------------------------------------

def alone(spec, values: dict):
    """A sample's variant as its own orbit problem, solved cold by a solver built for it."""
    base = ensemble_inputs.base_problem(spec)
    for path, value in values.items():
        if not path.startswith("group:"):
            base = base.with_updates(path, value)
    solver = build_solver(base)
    return solver.solve(model_values.parameter_vector(base))


@pytest.mark.parametrize("path, ids", [(TOLERANCE, range(6)), (DESIGN_MAP, (0, 24, 312, 337, 600, 624))],
                         ids=["tolerance_case_a", "design_map_case_a"])
def test_shipped_samples_equal_their_variants_solved_alone(path, ids):
    spec = load_problem_file(path)
    solver = SampleSolver(spec)
    rows = solver.run(list(ids))
    assert [r["sample_id"] for r in rows] == list(ids)
    for row in rows:
        assert row["status"] == "ok", row["message"]
        values = {k: row[k] for k in solver.rows.inputs}
        result = alone(spec, values)
        assert result.success, result.message
        m = orbit_metrics(result)
        for name in COMPARED:
            assert row[name] == pytest.approx(m[name], rel=AGREEMENT), (row["sample_id"], name)
        assert row["stable"] == result.stable
        lift_ok = m["mean_lift_gf"] >= 3.8
        assert row["meets_requirements"] == (lift_ok and result.stable)


def test_paper_lock_samples_are_shot_and_equal_independent_marches():
    """On the paper's lock form the nominal orbit is shot, and every sample by the chord method from the
    fixed point the nominal's sensitivities predict: its metrics against the independent model's IDAS
    march from rest at the sample's values."""
    data = small_ensemble(samples=2, chunk_size=2)
    data["model"]["rotation_spring"]["lock_form"] = "paper"
    data["verification"] = {}           # CVODES at its default tolerance: the paper lock's impacts need it
    solver = SampleSolver(parse_problem(data))
    assert solver._nominal.solver["method"] == "shooting"
    for row in solver.run(range(2)):
        assert row["status"] == "ok" and row["start"] == "predicted" and row["floquet_from"] == "cvodes"
        assert row["periodicity_residual"] < 5e-6 and row["stable"]
        model = yaml.safe_load(yaml.safe_dump(data["model"]))
        model["flap_spring"]["K1"], model["alpha_star_deg"] = row["model.flap_spring.K1"], row["model.alpha_star_deg"]
        marched = march_from_rest(model, tol=1e-9, change_tol=1e-6, multipliers=False)
        assert marched.converged and marched.period == 1
        for name in ("mean_lift_gf", "aero_power_W", "stroke_amplitude_deg"):
            assert row[name] == pytest.approx(getattr(marched, name), rel=1e-6), name
        assert row["rotation_amplitude_deg"] == pytest.approx(marched.rotation_amplitude_deg, rel=AGREEMENT)


# ---------------------------------------------------------------------------
# On a LocalCluster
# ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def cluster_runs(tmp_path_factory):
    """The small ensemble on 1 worker, on 2, and on 2 with the worker that meets sample 4 killed."""
    spec = parse_problem(small_ensemble())
    out = {}
    for label, workers, fault in (("one", 1, None), ("two", 2, None), ("killed", 2, "4")):
        d = tmp_path_factory.mktemp(label)
        if fault:
            os.environ[FAULT_ENV] = f"{fault}@{d}"
        try:
            outcome = run_ensemble(spec, out_dir=d, workers=workers)
        finally:
            os.environ.pop(FAULT_ENV, None)
        out[label] = (outcome, d)
    return spec, out


@pytest.mark.slow
def test_two_workers_give_the_rows_of_one(cluster_runs):
    spec, runs = cluster_runs
    one, two = (runs[k][0].table.to_pylist() for k in ("one", "two"))
    assert runs["one"][0].document["ensemble"]["workers"] == 1
    assert runs["two"][0].document["ensemble"]["workers"] == 2
    assert [r["sample_id"] for r in one] == list(range(8)) == [r["sample_id"] for r in two]
    assert len({r["worker"] for r in two}) == 2
    for a, b in zip(one, two):
        assert a["status"] == b["status"] == "ok"
        assert (a["start"], a["warm_from"]) == (b["start"], b["warm_from"])
        for name in ORBIT_METRICS:
            assert b[name] == pytest.approx(a[name], rel=1e-9, abs=1e-15), name


@pytest.mark.slow
def test_a_worker_killed_mid_run_loses_and_duplicates_no_sample(cluster_runs):
    spec, runs = cluster_runs
    killed = runs["killed"][0].table.to_pylist()
    clean = runs["two"][0].table.to_pylist()
    assert [r["sample_id"] for r in killed] == list(range(8))
    assert all(r["status"] == "ok" for r in killed)
    assert (runs["killed"][1] / "died-on-sample-4").exists()          # the worker did die
    assert killed[4]["attempts"] >= 2 and killed[3]["attempts"] >= 2     # sample 4's chunk ran again
    assert killed[0]["attempts"] == 1
    for a, b in zip(killed, clean):
        for name in COMPARED:
            assert a[name] == pytest.approx(b[name], rel=1e-9), name


@pytest.mark.slow
def test_the_table_and_the_yield(cluster_runs):
    from scipy.stats import binomtest
    spec, runs = cluster_runs
    outcome, d = runs["two"]
    block = outcome.document["ensemble"]
    met = sum(r["meets_requirements"] for r in outcome.table.to_pylist())
    assert block["yield"] == pytest.approx(met / 8)
    ci = binomtest(met, 8).proportion_ci(0.95, method="wilson")
    assert block["yield_ci95"] == pytest.approx([ci.low, ci.high], rel=1e-9)
    assert block["succeeded"] == 8 and block["failures"] == {"solver_failed": 0, "exception": 0,
                                                              "worker_lost": 0, "timeout": 0}
    parts = sorted(parts_directory(spec, d).glob("chunk-*.parquet"))
    assert len(parts) == 3
    assert pq.read_schema(parts[0]).equals(schema(Rows(spec)))


@pytest.mark.slow
def test_resume_runs_only_the_chunks_not_written(cluster_runs):
    spec, runs = cluster_runs
    outcome, d = runs["one"]
    (parts_directory(spec, d) / "chunk-000001.parquet").unlink()
    again = run_ensemble(spec, out_dir=d, workers=1, resume=True)
    assert again.document["ensemble"]["resumed_chunks"] == 2
    for a, b in zip(again.table.to_pylist(), outcome.table.to_pylist(), strict=True):
        for key in set(a) - {"worker", "wall_s"}:
            assert a[key] == (pytest.approx(b[key], rel=1e-9) if isinstance(b[key], float) else b[key]), key


@pytest.mark.slow
def test_a_sample_that_kills_every_worker_is_worker_lost(tmp_path, monkeypatch):
    spec = parse_problem(small_ensemble(samples=4, chunk_size=4))
    monkeypatch.setenv(FAULT_ENV, "2")
    rows = run_ensemble(spec, out_dir=tmp_path, workers=2).table.to_pylist()
    assert [r["sample_id"] for r in rows] == [0, 1, 2, 3]
    assert [r["status"] for r in rows] == ["ok", "ok", "worker_lost", "ok"]
    assert math.isnan(rows[2]["mean_lift_gf"]) and rows[2]["meets_requirements"] is False
    assert rows[2]["attempts"] > rows[0]["attempts"]


@pytest.mark.slow
def test_cli_writes_the_result_table_and_figures(tmp_path):
    path = write(tmp_path, small_ensemble(samples=6, chunk_size=3, table="csv"))
    proc = subprocess.run([sys.executable, "-m", "thorax_ocp.cli", "solve", path.name, "--out", "out"],
                          capture_output=True, text=True, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "out"
    doc = yaml.safe_load((out / "small_ensemble.yaml").read_text())
    assert doc["ensemble"]["samples"] == 6 and doc["ensemble"]["table"] == "small_ensemble.samples.csv"
    import csv
    with open(out / "small_ensemble.samples.csv") as f:
        table = list(csv.DictReader(f))
    assert [int(r["sample_id"]) for r in table] == list(range(6))
    assert {p.name for p in out.iterdir()} == {"small_ensemble.yaml", "small_ensemble.samples.csv",
                                              "small_ensemble_histograms.png", "small_ensemble_scatter.png"}


def test_an_unreachable_scheduler_exits_2_with_nothing_written(tmp_path):
    path = write(tmp_path, small_ensemble())
    proc = subprocess.run([sys.executable, "-m", "thorax_ocp.cli", "solve", path.name, "--out", "out",
                           "--scheduler", "tcp://127.0.0.1:9"], capture_output=True, text=True, cwd=tmp_path,
                          env={**os.environ, "DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT": "1s"})
    assert proc.returncode == 2
    assert "study.scheduler" in proc.stderr
    assert not (tmp_path / "out").exists() or not list((tmp_path / "out").glob("*.yaml"))


class _Client:
    """A stand-in for a distributed.Client whose workers run other versions or threads."""

    def __init__(self, theirs: dict, threads: int):
        self.theirs, self.threads = theirs, threads

    def wait_for_workers(self, n, timeout=None):
        pass

    def run(self, function):
        return {"tcp://10.0.0.2:4000": self.theirs}

    def nthreads(self):
        return {"tcp://10.0.0.2:4000": self.threads}


def test_workers_with_other_versions_or_threads_stop_the_run():
    mine = versions()
    check_workers(_Client(mine, 1), "tcp://host:8786")
    for theirs, threads in (({**mine, "casadi": "3.5.5"}, 1), ({**mine, "thorax_ocp": "0.0.1"}, 1), (mine, 4)):
        with pytest.raises(ProblemError) as err:
            check_workers(_Client(theirs, threads), "tcp://host:8786")
        assert [issue[0] for issue in err.value.issues] == ["study.scheduler"]


def test_multipliers_of_the_event_mesh_match_tight_cvodes():
    """A predicted sample's Floquet multipliers (its event mesh's collocation monodromy) against CVODES's
    variational equations at 1e-9 from the same x(0)."""
    solver = SampleSolver(load_problem_file(TOLERANCE))
    tight = solver.solver.integrator.with_tolerance(1e-10, 1e-9)
    checked = 0
    for i in range(8):
        _, p = solver.parameters(i)
        result, _, start = solver.orbit(p)
        assert result.success
        if result.solver.get("multipliers") != "event mesh":
            continue
        reference = np.linalg.eigvals(tight.monodromy(result.orbit.Z[:, 0], p))
        assert np.max(np.abs(result.floquet_multipliers)) == pytest.approx(np.max(np.abs(reference)), rel=2e-3)
        assert result.stable == bool(np.all(np.abs(reference) < 1))
        checked += 1
    assert checked >= 5


def test_sweep_samples_equal_their_sweeps_solved_alone():
    """Base study sweep: each sample's peaks and jumps are those of its variant's own sweep study."""
    from thorax_ocp.studies.sweep_study import run_sweep
    data = yaml.safe_load((ROOT / "problems" / "hardening_fold.yaml").read_text())
    sweep = {**data["study"], "verify": "special"}
    data["study"] = {"kind": "ensemble", "base": sweep, "samples": 2, "seed": 2,
                     "parameters": {"model.flap_spring.K2": {"distribution": "normal", "relative_sd": 0.05}},
                     "requirements": {"min_lift_gf": 20.0, "stable": True}}
    spec = parse_problem(data)
    solver = SampleSolver(spec)
    for row in solver.run([0, 1]):
        assert row["status"] == "ok", row["message"]
        variant = ensemble_inputs.base_problem(spec).with_updates("model.flap_spring.K2", row["model.flap_spring.K2"])
        alone_doc = run_sweep(variant).document["sweep"]
        assert row["peak_lift_gf"] == pytest.approx(alone_doc["peaks"]["mean_lift"]["value_gf"], rel=1e-9)
        assert row["peak_stroke_amplitude_deg"] == pytest.approx(
            alone_doc["peaks"]["stroke_amplitude"]["value_deg"], rel=1e-9)
        assert row["jumps"] == len(alone_doc["jumps"]) == 2
        up = [j["parameter"] for j in alone_doc["jumps"] if j["sweep"] == "increasing"]
        down = [j["parameter"] for j in alone_doc["jumps"] if j["sweep"] == "decreasing"]
        assert row["first_jump_sweeping_up"] == pytest.approx(min(up), rel=1e-9)
        assert row["first_jump_sweeping_down"] == pytest.approx(max(down), rel=1e-9)
        assert row["hysteresis_width"] == pytest.approx(sum(b - a for a, b in alone_doc["hysteresis_band"]), rel=1e-9)
        assert row["meets_requirements"] == (row["peak_lift_gf"] >= 20.0 and row["stable"])


def test_codesign_samples_equal_their_codesigns_solved_alone(tmp_path):
    """Base study codesign (the decoupled flap, K_f1 tuned for lift): each sample's optimum is that of
    its variant's own co-design."""
    from cases import flap_problem

    from thorax_ocp.studies.codesign_study import run_codesign
    problem = flap_problem(tmp_path, {"variables": {"K_f1": {}}, "objective": {"kind": "max_lift"}})
    data = problem.spec.to_dict()
    data["study"] = {"kind": "ensemble", "base": data["study"], "samples": 2, "seed": 4,
                     "parameters": {"model.air_density": {"distribution": "uniform", "lower": 1.0, "upper": 1.3}},
                     "requirements": {"min_lift_gf": 0.0, "stable": True}}
    spec = parse_problem(data)
    solver = SampleSolver(spec)
    for row in solver.run([0, 1]):
        assert row["status"] == "ok", row["message"]
        variant = ensemble_inputs.base_problem(spec).with_updates("model.air_density", row["model.air_density"])
        alone_doc = run_codesign(variant).document["codesign"]
        assert row["cost"] == pytest.approx(alone_doc["objective"]["value"], rel=1e-6)
        assert row["design.K_f1"] == pytest.approx(alone_doc["variables"]["K_f1"]["value"], rel=1e-5)
        point = alone_doc["operating_points"][0]["metrics"]
        assert row["point0.mean_lift_gf"] == pytest.approx(point["mean_lift_gf"], rel=1e-6)


@pytest.mark.parametrize("startup", [True, False])
def test_an_orbit_base_with_startup_takes_the_orbit_start_up_reaches(startup):
    """With base.startup, each sample is the orbit start-up from rest reaches (`attracting` true), as an
    orbit study of the variant reports it; without, the orbit solved from the problem (`attracting`
    null), as the variant's study without start-up reports it."""
    data = case_a_data(COEXISTING)
    data["name"] = "coexisting_ensemble"
    data["study"] = {"kind": "ensemble", "base": {"kind": "orbit", "startup": startup}, "samples": 2, "seed": 1,
                     "parameters": {"model.air_density": {"distribution": "uniform", "relative_half_width": 0.002}},
                     "requirements": {"stable": True}}
    spec = parse_problem(data)
    rows = SampleSolver(spec).run([0, 1])
    for row in rows:
        assert row["status"] == "ok", row["message"]
        assert row["attracting"] is (True if startup else None)
        variant = spec.with_updates("model.air_density", row["model.air_density"])
        alone = parse_problem({**variant.to_dict(), "study": {"kind": "orbit", "startup": startup}})
        reported = run_problem(alone).document["orbit"]["metrics"]
        # the same orbit of the two, 4 deg of stroke apart (the paper's lock form: a sample's collocated
        # orbit and the study's shooting one agree to 1e-3)
        assert row["stroke_amplitude_deg"] == pytest.approx(reported["stroke_amplitude_deg"], rel=2e-3)
        assert row["mean_lift_gf"] == pytest.approx(reported["mean_lift_gf"], rel=2e-3)
        assert row["meets_requirements"] is True
    if startup:
        assert {row["start"] for row in rows} == {"start-up"}      # the solved orbit was the other one
