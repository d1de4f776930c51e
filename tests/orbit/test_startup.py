"""Which orbit the mechanism runs, on any wing: start-up from rest, coexisting orbits, self-refining
meshes and the shooting fallback (modules `startup`, `shooting`, `orbit`).

The reference is CVODES time-marching from rest until the cycle map changes the state by less than
1e-8 (`cvodes.reference_steady_state`), independent of the collocation and of the study's own start-up
march (which stops within the orbit's accuracy). Both wings are full models with the paper's lock form,
from a random draw around docs/model.md §8."""
from __future__ import annotations

import numpy as np
import pytest
import yaml
from cases import COEXISTING, ROOT, case_a_data

from thorax_ocp.api import Problem
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.orbit import startup
from thorax_ocp.orbit.cvodes import reference_steady_state
from thorax_ocp.orbit.inputs import build_solver
from thorax_ocp.orbit.results import VerificationOptions
from thorax_ocp.orbit.shooting import SHOOT_TOLERANCE
from thorax_ocp.orbit.solver import OrbitSolver
from thorax_ocp.orbit.starting_guesses import adapted_widths
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file

GRAM = 9.80665e-3
CASE_A = load_problem_file(ROOT / "problems" / "delaware_case_a.yaml")
#: collocation does not converge on its lock's impacts on any mesh: the orbit comes from shooting
PAPER_LOCK = {"wing": {"span": 0.1369, "chord": 0.01884, "elements": 13},
              "flap_spring": {"K1": 0.01198, "K2": 0.002943},
              "rotation_spring": {"K1": 2.151e-4, "K2": 6.505e-5, "K3": 0.3065, "lock_form": "paper",
                                  "damping": 2.167e-7},
              "alpha_star_deg": 17.70, "excitation": {"amplitude_deg": 30.82, "frequency_hz": 13.93}}


def problem(tmp_path, name: str, model: dict, **sections) -> Problem:
    data = case_a_data(model)
    data["name"] = name
    data.update(sections)
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return Problem.from_yaml(path)


def marched(prob: Problem, z0=None):
    """CVODES from rest (or z0) to a cycle-map change of 1e-8."""
    march = reference_steady_state(build_solver(prob.spec), model_values.parameter_vector(prob.spec), z0=z0,
                                   max_cycles=600)
    assert march.success, march.message
    return march


def assert_matches(metrics: dict, march, stroke_deg: float):
    """Stroke within 0.2 deg, mean lift and aero power within 0.5 %."""
    assert metrics["mean_lift_gf"] == pytest.approx(march.means["lift"] / GRAM, rel=5e-3)
    assert metrics["aero_power_W"] == pytest.approx(march.means["aero_power"], rel=5e-3)
    assert metrics["stroke_amplitude_deg"] == pytest.approx(stroke_deg, abs=0.2)


def stroke_of(prob: Problem, march) -> float:
    """Stroke amplitude (deg) of the marched cycle, from dense CVODES output."""
    solver = build_solver(prob.spec)
    _, zs, _ = solver.integrator.dense(march.initial_state, model_values.parameter_vector(prob.spec), 4000)
    return float(np.degrees(zs[0].max() - zs[0].min()) / 2)


def scaled(initial_state, frequency_hz: float) -> np.ndarray:
    omega = 2 * np.pi * frequency_hz
    x = np.asarray(initial_state, dtype=float)
    return np.array([x[0], x[1], x[2] / omega, x[3] / omega])


def test_paper_lock_orbit_from_the_problem_alone(tmp_path):
    prob = problem(tmp_path, "paper_lock", PAPER_LOCK)
    outcome = prob.solve()
    doc = outcome.document
    assert doc["status"]["success"] and doc["orbit"]["metrics"]["stable"]
    assert doc["provenance"]["solver"]["method"] == "shooting"
    assert doc["orbit"]["metrics"]["periodicity_residual"] < SHOOT_TOLERANCE
    assert doc["orbit"]["verification"]["intervals"] == 300
    assert doc["orbit"]["startup"]["attracting"] and doc["coexisting_orbits"] == []
    march = marched(prob)
    assert_matches(doc["orbit"]["metrics"], march, stroke_of(prob, march))


def test_coexisting_orbits_report_the_one_start_up_reaches(tmp_path):
    prob = problem(tmp_path, "coexisting", COEXISTING)
    doc = prob.solve().document
    assert doc["status"]["success"]
    orbit, (other,) = doc["orbit"], doc["coexisting_orbits"]
    assert orbit["startup"]["attracting"] and not other["startup"]["attracting"]
    assert orbit["metrics"]["stable"] and other["metrics"]["stable"]
    march = marched(prob)
    assert_matches(orbit["metrics"], march, stroke_of(prob, march))
    gap = other["metrics"]["stroke_amplitude_deg"] - orbit["metrics"]["stroke_amplitude_deg"]
    assert abs(gap) > 2
    # the other orbit is a steady state too: a march from its x(0) stays on it
    stay = marched(prob, z0=scaled(other["initial_state"], other["frequency_hz"]))
    assert_matches(other["metrics"], stay, stroke_of(prob, stay))
    # without start-up, the orbit solved from the problem alone, and nothing said about start-up
    off = problem(tmp_path, "coexisting_off", COEXISTING, study={"kind": "orbit", "startup": False}).solve()
    assert off.document["orbit"]["startup"] is None and off.document["coexisting_orbits"] == []
    assert off.document["orbit"]["metrics"]["stroke_amplitude_deg"] == pytest.approx(
        other["metrics"]["stroke_amplitude_deg"], abs=0.05)


def test_start_up_that_settles_on_no_period_one_orbit_says_so(tmp_path, monkeypatch):
    """Start-up cut to 2 cycles has not settled: the result keeps the solved orbit and says so."""
    monkeypatch.setattr(startup, "STARTUP_CYCLES", 2)
    doc = problem(tmp_path, "case_a", {}).solve().document
    assert doc["status"]["success"]
    assert doc["orbit"]["startup"] == {"attracting": False, "cycles": 2}
    assert doc["orbit"]["metrics"]["floquet_multipliers"] and doc["coexisting_orbits"] == []


def test_mesh_refines_itself_up_to_the_cap(tmp_path):
    """Case A at a periodicity tolerance of 3e-3 on the 300 intervals adapted to its seed: the lock's
    ringing leaves a residual of about 6e-3 there; the solve goes on to 600 intervals, where it
    verifies. Capped at 300, the solve fails (without fallbacks), or finds the orbit by shooting."""
    prob = problem(tmp_path, "refined", {}, verification={"periodicity_tolerance": 3e-3})
    spec, p = prob.spec, model_values.parameter_vector(prob.spec)

    def solver(cap: int) -> OrbitSolver:
        return OrbitSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec),
                           build_solver(spec).verification, max_intervals=cap)

    fine = solver(2400)
    adapted = adapted_widths(fine.model, fine._seed(p)[0], p, 300)
    coarse = fine.solve_on_mesh(p, widths=adapted)
    assert coarse.status == "not_periodic" and coarse.periodicity_residual > 3e-3
    result = fine.solve(p, widths=adapted)
    assert result.success and result.orbit.widths.size == 600 and result.periodicity_residual < 3e-3
    assert result.solver["meshes"] == ["300 intervals: not_periodic", "600 intervals: verified"]
    march = marched(prob)
    assert result.metrics["mean_lift"] == pytest.approx(march.means["lift"], rel=5e-3)
    assert result.metrics["aero_power"] == pytest.approx(march.means["aero_power"], rel=5e-3)
    failed = solver(300).solve(p, widths=adapted, fallbacks=False)
    assert failed.status == "not_periodic" and failed.orbit.widths.size == 300
    shot = solver(300).solve(p, widths=adapted)
    assert shot.success and shot.solver["method"] == "shooting"
    assert shot.solver["meshes"] == ["300 intervals: not_periodic", "shooting: verified"]
    assert shot.metrics["mean_lift"] == pytest.approx(march.means["lift"], rel=1e-5)


def test_energy_balance_beyond_its_tolerance_refines_the_mesh():
    """Case A on 300 intervals verifies with an energy balance error of about 1.3e-4; with an
    energy_tolerance of 5e-5 the solve goes on to 600 intervals, where the error is about 1e-5."""
    solver = OrbitSolver(model_values.model_structure(CASE_A), orbit_inputs.mesh(CASE_A),
                         VerificationOptions(energy_tolerance=5e-5))
    result = solver.solve(model_values.parameter_vector(CASE_A))
    assert result.success and result.orbit.widths.size == 600
    assert abs(result.energy_balance_error) < 5e-5
    assert result.solver["meshes"] == ["300 intervals: verified", "600 intervals: verified"]


def test_sweep_start_up_reaches_one_stable_branch_inside_the_hysteresis_band(tmp_path):
    """The decoupled hardening spring across its hysteresis band, with `study.startup: true`: outside
    the band start-up from rest reaches every stable point; inside it two stable branches coexist and
    start-up reaches one of them at each frequency (the upper one up to about 18.7 Hz, the lower one
    above: the rest state crosses the basin boundary), the other's points are stable but not reached;
    unstable points are never reached."""
    data = yaml.safe_load((ROOT / "problems" / "hardening_fold.yaml").read_text())
    data["study"].update(start=17.0, stop=21.0, startup=True)
    path = tmp_path / "fold.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    doc = Problem.from_yaml(path).solve().document
    (band,) = doc["sweep"]["hysteresis_band"]
    assert doc["status"]["success"]
    points = doc["orbits"]
    assert len(points) > 20 and all(o["startup"] is not None for o in points)   # verify: all
    assert not any(o["startup"]["attracting"] for o in points if not o["metrics"]["stable"])
    stable = [(o["parameter"], o["metrics"]["stroke_amplitude_deg"], o["startup"]["attracting"])
              for o in points if o["metrics"]["stable"]]
    inside = lambda f: band[0] - 0.05 < f < band[1] + 0.05        # noqa: E731
    assert all(reached for f, _, reached in stable if not inside(f))
    missed = [(f, a) for f, a, reached in stable if not reached]
    reached = [(f, a) for f, a, reached in stable if reached]
    assert missed and all(inside(f) for f, _ in missed)
    for f, a in missed:          # at its frequency start-up reaches the other stable branch
        assert any(abs(f - g) < 0.25 and abs(a - b) > 20 for g, b in reached), (f, a)
    for f, a in reached:         # and only one: no two reached orbits of different branches side by side
        assert all(abs(a - b) < 10 for g, b in reached if abs(f - g) < 0.1), (f, a)
