"""Study `sweep` against independent references.

* The collocation monodromy against CVODES.
* The hardening decoupled model (a Duffing-type oscillator with quadratic
  damping, eq. 4): fold frequencies and the response curve against
  one-harmonic balance, solved here independently by a scan over phase.
* Stable branch points against CVODES time-marching; unstable ones have a
  Floquet multiplier outside the unit circle and time-marching leaves them.
* A slow up-sweep simulated by CVODES jumps near the computed fold.
* The shipped sweeps on the paper's lock form: stable points against the independent model's
  marches from rest.
"""
import dataclasses

import numpy as np
import pytest
import yaml
from cases import ROOT, SWEEP_PROBLEMS
from independent_model import march_from_rest

from thorax_ocp.continuation.branch import ContinuationSettings
from thorax_ocp.continuation.sweep import SweepSolver
from thorax_ocp.model.thorax import PARAM_LAYOUT, ThoraxModel
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.orbit.cvodes import CycleIntegrator, march_to_steady_state
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file
from thorax_ocp.studies.run import run_problem

FOLD_PROBLEM = ROOT / "problems" / "hardening_fold.yaml"
DEG = np.pi / 180
SLOW_SWEEPS = ("sweep_case_a", "sweep_case_b", "sweep_case_a_paper", "sweep_case_b_paper")   # 600 intervals, full model
CHECKED_ELSEWHERE = ("hysteresis_case_b",)            # solved and checked by test_hysteresis


@pytest.fixture(scope="module")
def fold_sweep():
    spec = load_problem_file(FOLD_PROBLEM)
    return spec, run_problem(spec)


def harmonic_balance_curve(model, p, amplitudes):
    """(amplitude, frequency) pairs of one-harmonic balance of eq. (4).

    theta_f = a cos(tau + phi): with k = K1 + 3/4 K2 |Theta_e - a e^{i phi}|^2 and
    c = 8/(3 pi) C_a omega a, the balance (k - J w^2 + i c w) a e^{i phi} = k Theta_e
    gives w^2 = -k Theta_e sin(phi) / (c1 a^2) and one real equation in phi, whose
    roots are found by a scan over phi in (-pi, 0)."""
    q, d = PARAM_LAYOUT.unpack(p), model.derived_values(p)
    J, c1 = d["J_flap"], 8 / (3 * np.pi) * d["C_a"]
    K1, K2, Te = float(q["K_f1"]), float(q["K_f2"]), float(q["Theta_e"])
    phis = np.linspace(-np.pi + 1e-9, -1e-9, 40001)
    out = []
    for a in amplitudes:
        k = K1 + 0.75 * K2 * (Te ** 2 + a ** 2 - 2 * a * Te * np.cos(phis))
        w2 = -k * Te * np.sin(phis) / (c1 * a ** 2)
        R = k - J * w2 - k * Te / a * np.cos(phis)
        for i in np.nonzero(np.sign(R[:-1]) != np.sign(R[1:]))[0]:
            f = R[i] / (R[i] - R[i + 1])
            out.append((a, np.sqrt(w2[i] + f * (w2[i + 1] - w2[i])) / (2 * np.pi)))
    return np.array(out)


def hb_folds(curve):
    """Turning points in frequency of the harmonic-balance curve, on its right (high-frequency) side."""
    order = np.argsort(curve[:, 0])
    a, f = curve[order, 0], curve[order, 1]
    right = {}
    for ai, fi in zip(a, f):          # the larger frequency of each amplitude: the side that folds
        right[ai] = max(right.get(ai, 0.0), fi)
    amps = np.array(sorted(right))
    freqs = np.array([right[x] for x in amps])
    turns = np.nonzero(np.sign(np.diff(freqs[:-1])) != np.sign(np.diff(freqs[1:])))[0] + 1
    return [(freqs[i], amps[i]) for i in turns]


def test_fold_frequencies_and_response_match_harmonic_balance(fold_sweep):
    spec, outcome = fold_sweep
    result = outcome.sweep
    assert result.success, result.message
    folds = sorted(sp.point.parameter for sp in result.special_points if sp.kind == "fold")
    assert len(folds) == 2
    model = ThoraxModel(model_values.model_structure(spec))
    p = model_values.parameter_vector(spec)
    curve = harmonic_balance_curve(model, p, np.linspace(10, 110, 401) * DEG)
    reference = sorted(f for f, _ in hb_folds(curve))
    assert len(reference) == 2
    # one harmonic of a strongly nonlinear oscillator: folds within 2 %
    assert folds == pytest.approx(reference, rel=0.02)
    # the response: at equal stroke amplitude, the frequency of every branch point agrees with
    # harmonic balance within 3 % on either side of the resonance, away from the flat top
    # (amplitudes within 10 deg of the balance's peak, where one harmonic underestimates the
    # amplitude by about 4.5 deg); the peak itself within 5 deg and 6 %
    a_peak = curve[:, 0].max()
    peak = result.peaks["stroke_amplitude"]
    assert peak["value"] == pytest.approx(a_peak, abs=5 * DEG)
    assert peak["frequency_hz"] == pytest.approx(curve[np.argmax(curve[:, 0]), 1], rel=0.06)
    sides = {}
    for a, f in curve:
        lo, hi = sides.get(a, (np.inf, 0.0))
        sides[a] = (min(lo, f), max(hi, f))
    amps = np.array(sorted(sides))
    left, right = (np.array([sides[a][j] for a in amps]) for j in (0, 1))
    i_peak = peak["index"]
    checked = 0
    for i, pt in enumerate(result.points):
        a = pt.result.metrics["stroke_amplitude"]
        if a > a_peak - 10 * DEG or a < amps[0]:
            continue
        f_hb = np.interp(a, amps, left if i < i_peak else right)
        assert pt.parameter == pytest.approx(f_hb, rel=0.03), (pt.parameter, np.degrees(a))
        checked += 1
    assert checked >= 20            # the slopes of the resonance, the unstable branch and the lower branch
    # the fold points are turning points: a Floquet multiplier at +1 (discrete and CVODES)
    for sp in result.special_points:
        assert sp.confirmed is True
        assert np.min(np.abs(sp.point.collocation_multipliers - 1)) < 1e-5     # located to 1e-3 of t_lambda
        assert np.min(np.abs(sp.point.result.floquet_multipliers - 1)) < 1e-3


def test_collocation_multipliers_match_cvodes_on_smooth_model(fold_sweep):
    _, outcome = fold_sweep
    for pt in outcome.sweep.points[::7]:
        assert pt.result.status == "verified"
        mu_c = np.sort_complex(pt.collocation_multipliers)
        mu_v = np.sort_complex(pt.result.floquet_multipliers)
        assert np.allclose(mu_c, mu_v, atol=1e-4)


@pytest.mark.slow
def test_branch_stability_against_time_marching(fold_sweep):
    spec, outcome = fold_sweep
    points = outcome.sweep.points
    model = ThoraxModel(model_values.model_structure(spec))
    integrator = CycleIntegrator(model, tol=1e-9)
    stable = [pt for pt in points if pt.stable]
    unstable = [pt for pt in points if not pt.stable]
    assert len(unstable) >= 3 and len(stable) >= 20
    for pt in stable[::6]:
        z0 = pt.result.orbit.Z[:, 0]
        march = march_to_steady_state(integrator, pt.result.orbit.p, z0, tol=1e-9, max_cycles=200)
        assert np.max(np.abs(march.initial_state - z0)) < 1e-5, march.message    # it stays
        assert march.means["lift"] == pytest.approx(pt.result.metrics["mean_lift"], rel=1e-5)
    for pt in unstable[1:-1:2]:
        assert np.max(np.abs(pt.result.floquet_multipliers)) > 1
        z0 = pt.result.orbit.Z[:, 0]
        march = march_to_steady_state(integrator, pt.result.orbit.p, z0 + 1e-6, tol=1e-9, max_cycles=300)
        assert np.max(np.abs(march.initial_state - z0)) > 1e-2      # it leaves the unstable orbit


@pytest.mark.slow
def test_slow_up_sweep_by_time_marching_jumps_at_the_fold(fold_sweep):
    spec, outcome = fold_sweep
    result = outcome.sweep
    upper = max(sp.point.parameter for sp in result.special_points if sp.kind == "fold")
    jump = next(j for j in result.jumps if j.sweep == "increasing")
    assert jump.direction == "down" and jump.parameter == pytest.approx(upper)
    model = ThoraxModel(model_values.model_structure(spec))
    integrator = CycleIntegrator(model, tol=1e-8)
    start = next(pt for pt in result.points if pt.parameter > upper - 0.6 and pt.stable)
    z = start.result.orbit.Z[:, 0]
    amplitudes, frequencies = [], np.arange(upper - 0.4, upper + 0.41, 0.05)
    for f in frequencies:
        p = model_values.parameter_vector(spec.with_updates("model.excitation.frequency_hz", float(f)))
        march = march_to_steady_state(integrator, p, z, tol=1e-7, max_cycles=400)
        z = march.initial_state
        _, zs, _ = integrator.dense(z, p, 1000)
        amplitudes.append(0.5 * np.ptp(zs[0]))
    drops = -np.diff(amplitudes)
    k = int(np.argmax(drops))
    assert drops[k] > 30 * DEG                             # the jump down
    assert frequencies[k] <= upper + 0.05 and frequencies[k + 1] >= upper - 0.05


def test_sweep_in_a_model_parameter():
    """Continuation in the drive amplitude (key path model.excitation.amplitude_deg) ends on the
    orbit that a direct solve finds at the end value."""
    spec = load_problem_file(ROOT / "problems" / "decoupled_flap.yaml").with_updates(
        "discretization.intervals", 60)
    name, factor = model_values.key_path_parameter("model.excitation.amplitude_deg")
    solver = SweepSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec), name, factor, jit=False)
    result = solver.solve(model_values.parameter_vector(spec), ContinuationSettings(20.0, 35.0, step=0.5, max_step=2.0),
                          verify="special")
    assert result.success, result.message
    last = result.points[-1]
    assert last.parameter == pytest.approx(35.0)
    direct = solver.orbit_solver.solve(model_values.parameter_vector(
        spec.with_updates("model.excitation.amplitude_deg", 35.0)))
    assert direct.success
    assert last.result.metrics["mean_lift"] == pytest.approx(direct.metrics["mean_lift"], rel=1e-8)
    amplitudes = [pt.result.metrics["stroke_amplitude"] for pt in result.points]
    assert np.all(np.diff(amplitudes) > 0)               # a larger drive flaps more


@pytest.mark.parametrize("path", [pytest.param(p, marks=pytest.mark.slow) if p.stem in SLOW_SWEEPS else p
                                  for p in SWEEP_PROBLEMS if p.stem not in CHECKED_ELSEWHERE],
                         ids=lambda p: p.stem)
def test_shipped_sweep_problem_solves(path):
    spec = load_problem_file(path)
    outcome = run_problem(spec)
    doc = outcome.document
    assert outcome.success, doc["status"]["message"]
    assert doc["sweep"]["points"] == len(doc["orbits"]) >= 20
    for entry in doc["orbits"]:
        assert {"parameter", "frequency_hz", "initial_state", "metrics", "stable"} <= set(entry)
        assert "floquet_multipliers" in entry["metrics"]
    assert {"stroke_amplitude", "mean_lift"} <= set(doc["sweep"]["peaks"])
    if getattr(spec.model.rotation_spring, "lock_form", None) == "paper":    # stable points against marches
        for hz in (6.0, 10.0):
            entry = min((o for o in doc["orbits"] if o["stable"]), key=lambda o: abs(o["frequency_hz"] - hz))
            model = yaml.safe_load(yaml.safe_dump(doc["problem"]["model"]))
            model["excitation"]["frequency_hz"] = entry["frequency_hz"]
            marched = march_from_rest(model, tol=1e-9, change_tol=1e-6, multipliers=False)
            assert marched.converged and marched.period == 1
            metrics = entry["metrics"]
            assert abs(metrics["stroke_amplitude_deg"] - marched.stroke_amplitude_deg) < 0.1
            assert metrics["mean_lift_gf"] == pytest.approx(marched.mean_lift_gf, rel=5e-3)


def test_sweep_starts_from_the_problem_frequency_when_the_cold_start_fails(monkeypatch):
    """If no orbit is found at `start`, the sweep solves at the problem's own frequency and
    continues to `start` first; its first point is then the orbit a direct solve finds there."""
    spec = load_problem_file(ROOT / "problems" / "decoupled_flap.yaml").with_updates(
        "discretization.intervals", 60)
    solver = SweepSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec), "omega_e", 2 * np.pi, jit=False)
    solve = solver.orbit_solver.solve
    start_p = model_values.parameter_vector(spec.with_updates("model.excitation.frequency_hz", 8.0))

    def cold_start_fails_at_8_hz(p, **kwargs):
        result = solve(p, **kwargs)
        if np.array_equal(p, start_p):
            return dataclasses.replace(result, success=False, status="not_converged", message="forced failure")
        return result

    monkeypatch.setattr(solver.orbit_solver, "solve", cold_start_fails_at_8_hz)
    result = solver.solve(model_values.parameter_vector(spec), ContinuationSettings(8.0, 12.0, step=0.1, max_step=0.5),
                          verify="special")
    assert result.success, result.message
    assert result.stats["start"].startswith("continued from the orbit at 10")
    first = result.points[0]
    assert first.parameter == 8.0 and result.points[-1].parameter == pytest.approx(12.0)
    direct = solve(start_p)
    assert first.result.metrics["mean_lift"] == pytest.approx(direct.metrics["mean_lift"], rel=1e-7)


def test_folds_that_are_not_confirmed_are_stepped_over(monkeypatch):
    """A fold judged not genuine is stepped over: the first piece of the branch jumps past it, as a
    slow up-sweep does, and the fold is reported as stepped over; the bench sweep up still marches
    across it and lands on the lower branch."""
    spec = load_problem_file(FOLD_PROBLEM).with_updates("discretization.intervals", 60)
    solver = SweepSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec), "omega_e", 2 * np.pi, jit=False)
    monkeypatch.setattr(solver, "_genuine_fold", lambda fold: False)
    result = solver.solve(model_values.parameter_vector(spec), ContinuationSettings(17.0, 22.0, step=0.05, max_step=0.2),
                          verify="special")
    assert result.success, result.message
    first = result.pieces[0]
    lam = np.array([pt.parameter for pt in first.points])
    assert np.all(np.diff(lam) > 0)                                   # never turns back
    stepped = [sp for sp in first.special if sp.stepped_over]
    assert len(stepped) == 1 and stepped[0].kind == "fold"
    assert stepped[0].point.parameter == pytest.approx(19.85, abs=0.05)
    amp = np.array([pt.result.metrics["stroke_amplitude"] for pt in first.points])
    k = stepped[0].index
    assert amp[k - 1] - amp[k] > 40 * DEG                              # the step down
    up = [j for j in result.jumps if j.sweep == "increasing"]
    assert len(up) == 1 and up[0].direction == "down" and up[0].parameter == pytest.approx(19.85, abs=0.05)


def test_a_fold_met_twice_is_reported_as_a_retraced_branch():
    """A branch that turns at the same fold twice, the same way, has retraced nearly coincident
    strands; a pair of folds close together (an S-shape: one turns each way) has not."""
    from types import SimpleNamespace as N

    from thorax_ocp.continuation.sweep import retraced_folds

    def fold(lam, amp_deg, index):
        return N(kind="fold", index=index, point=N(parameter=lam, result=N(metrics={"stroke_amplitude": amp_deg * DEG})))

    lams = [6.8, 6.837, 6.836, 6.834, 6.836, 7.0, 12.0, 6.9, 6.836, 6.8371, 6.83]
    points = [N(parameter=lam) for lam in lams]
    # an S: turning up-to-down at 6.8370 (after point 0 at 6.8), down-to-up at 6.8350
    s_pair = (fold(6.8370, 60.0, 1), fold(6.8350, 60.1, 3))
    assert retraced_folds(points, s_pair) == []
    # ...and the first one met again, from below, later on
    again = s_pair + (fold(6.83700004, 60.0, 9),)
    assert retraced_folds(points, again) == [pytest.approx(6.83700004)]
