"""The independent full model (tests/independent_model.py) against thorax_ocp's model.

The independent right-hand side is written in physical time for x = (theta_f, theta_r, dtheta_f,
dtheta_r); the package's in the phase tau = omega_e t for z = (theta_f, theta_r, dtheta_f/omega_e,
dtheta_r/omega_e), dz/dtau = rhs(z, tau, p). So dx/dt = (omega_e z3, omega_e z4, omega_e² dz3/dtau,
omega_e² dz4/dtau) at tau = omega_e t. The structures cover both lock forms, the three chord shapes,
the four C_1 laws, a pterostigma behind the leading edge, the delta_Jy/delta_Jyz scalings, kappa
and wider smoothing; the states include slow sections (speeds of order eps_V) and pitch angles
within a few eps_theta of the lock threshold.
"""
from __future__ import annotations

import functools
import math
from dataclasses import replace

import numpy as np
import pytest
import yaml
from cases import ROOT
from independent_model import DEG, GF, OUTPUTS, Design, functions, march_from_rest

from thorax_ocp.model.thorax import OUTPUT_NAMES, PARAM_LAYOUT, ModelStructure, ThoraxModel
from thorax_ocp.problem.files import load_problem_file
from thorax_ocp.problem.model_values import model_structure, parameter_vector

#: docs/model.md §8, case A
BASE = Design(span=0.13, chord=0.02, Jx=1.516e-6, Jy=1.6e-8, Jz=1.5e-6, Jyz=7.2e-8, K_f1=0.008, K_f2=0.001,
              K_r1=1e-4, K_r2=5e-5, K_r3=0.2, mu_r=2e-7, alpha_star=25 * DEG, frequency_hz=10.0)
TAPER = ((0.0, 0.03, 0.13), (0.018, 0.024, 0.010))
STRUCTURES = {
    "stop_rectangular_dickinson": BASE,
    "paper_elliptic_whitney_pterostigma": replace(
        BASE, lock_form="paper", chord_shape="elliptic", chord=0.026, law="whitney2010",
        m_pt=5e-5, r_pt=0.12, zeta_pt=0.004, alpha_star=18 * DEG, frequency_hz=8.5),
    "stop_table_khan_scaled": replace(
        BASE, chord_shape="table", chord=None, chord_table=TAPER, law="khan2005", elements=13,
        delta_Jy=1.6, delta_Jyz=0.7, kappa=0.8, m_pt=3e-5, r_pt=0.13, Theta_e=22 * DEG),
    "paper_table_sine_clamped": replace(          # the table ends inside the span: clamped chords
        BASE, lock_form="paper", chord_shape="table", chord=None, chord_table=((0.01, 0.1), (0.02, 0.012)),
        law="sine", elements=7, K_r1=0.0, K_r2=0.0, delta_Jyz=1.8, alpha_star=33 * DEG),
    "stop_elliptic_sine_wide_smoothing": replace(
        BASE, chord_shape="elliptic", chord=0.025, law="sine", elements=20, eps_theta=0.02, eps_V=0.05,
        v_point=0.6, p_cp=0.3, rho=1.1),
    "paper_rectangular_dickinson_pterostigma": replace(
        BASE, lock_form="paper", m_pt=5e-5, r_pt=0.13, zeta_pt=0.0, span=0.11, K_r3=0.35),
    "stop_elliptic_khan_pterostigma": replace(
        BASE, chord_shape="elliptic", chord=0.024, law="khan2005", m_pt=7e-5, r_pt=0.1, zeta_pt=0.006,
        delta_Jy=0.6, kappa=1.3),
}


def package_model(d: Design) -> tuple[ThoraxModel, np.ndarray]:
    """thorax_ocp's model of the same design: a ModelStructure and PARAM_LAYOUT.pack(...)."""
    kwargs = {"chord_table": d.chord_table, "table_span": d.span} if d.chord_shape == "table" else {}
    structure = ModelStructure(kind="full", elements=d.elements, chord_shape=d.chord_shape,
                               normal_coefficient=d.law, lock_form=d.lock_form, **kwargs)
    links = dict(zip(("L_ground", "L_crank", "L_coupler", "L_rocker"), d.links or (1.0,) * 4))
    values = {name: links[name] if name in links else getattr(d, name) for name in PARAM_LAYOUT.names
              if name not in ("chord", "omega_e")}
    values["chord"] = d.chord if d.chord is not None else 0.0
    values["omega_e"] = d.omega_e
    return _model(structure), PARAM_LAYOUT.pack(values)


@functools.lru_cache(maxsize=None)
def _model(structure: ModelStructure) -> ThoraxModel:
    return ThoraxModel(structure)


def states(d: Design, seed: int, n: int = 20):
    """n random (x, t): generic flapping states, slow ones (element speeds ~ eps_V) and pitch
    angles within a few eps_theta of +-theta_r*."""
    rng = np.random.default_rng(seed)
    for k in range(n):
        theta_f, theta_r = rng.uniform(-1.4, 1.4), rng.uniform(-1.45, 1.45)
        rates = rng.uniform(-150, 150, 2)
        if k % 4 == 1:
            rates = rng.uniform(-1, 1, 2) * d.eps_V / d.span * rng.choice([0.3, 3.0, 30.0])
        if k % 4 == 2:
            theta_r = rng.choice([-1, 1]) * d.theta_r_star + rng.uniform(-4, 4) * d.eps_theta
        yield np.array([theta_f, theta_r, *rates]), rng.uniform(0, d.period)


@pytest.mark.parametrize("name", list(STRUCTURES))
def test_independent_rhs_and_outputs_equal_the_package(name):
    """dx/dt and lift, drag, aero, damping and input power agree at 20 states (relative 1e-9)."""
    d = STRUCTURES[name]
    rhs, out = functions(d)
    model, p = package_model(d)
    w = d.omega_e
    for x, t in states(d, seed=len(name)):
        z = np.array([x[0], x[1], x[2] / w, x[3] / w])
        dz = np.asarray(model.rhs(z, w * t, p)).ravel()
        expected = np.array([w * dz[0], w * dz[1], w * w * dz[2], w * w * dz[3]])
        dx = np.asarray(rhs(x, t)).ravel()
        np.testing.assert_allclose(dx[:2], x[2:], rtol=1e-15)
        np.testing.assert_allclose(expected[:2], x[2:], rtol=1e-13)
        np.testing.assert_allclose(dx[2:], expected[2:], rtol=1e-9, atol=1e-11 * np.abs(expected[2:]).max())
        y = dict(zip(OUTPUT_NAMES, np.asarray(model.outputs(z, w * t, p)).ravel()))
        mine = dict(zip(OUTPUTS, np.asarray(out(x, t)).ravel()))
        scale = max(abs(mine[k]) for k in ("lift", "drag")) + 1e-300
        for key in OUTPUTS:
            tol = scale if key in ("lift", "drag") else abs(mine[key]) + 1e-300
            assert mine[key] == pytest.approx(y[key], rel=1e-9, abs=1e-11 * tol), (key, x, t)


def test_structures_cover_every_choice():
    designs = STRUCTURES.values()
    assert {d.lock_form for d in designs} == {"stop", "paper"}
    assert {d.chord_shape for d in designs} == {"rectangular", "elliptic", "table"}
    assert {d.law for d in designs} == {"dickinson1999", "whitney2010", "khan2005", "sine"}
    assert any(d.m_pt > 0 and d.zeta_pt > 0 for d in designs)
    assert any(d.delta_Jy != 1 and d.delta_Jyz != 1 for d in designs) and any(d.kappa != 1 for d in designs)


PROBLEM_MODELS = [
    yaml.safe_load((ROOT / "problems" / "delaware_case_b.yaml").read_text())["model"],
    {"wing": {"span": 0.12, "chord": {"shape": "elliptic", "root": 0.024}, "elements": 14,
              "inertia": {"Jx": 1.3e-6, "Jy": 1.2e-8, "Jz": 1.29e-6, "Jyz": 6e-8},
              "pterostigma": {"mass": 4e-5, "span_position": 0.11, "chord_position": 0.003}},
     "flap_spring": {"K1": 0.007}, "rotation_spring": {"K3": 0.3, "lock_form": "paper", "damping": 3e-7},
     "alpha_star_deg": 28, "aero": {"normal_coefficient": "whitney2010"}, "excitation": {"frequency_hz": 11.5}},
    {"type": "full", "air_density": 1.15,
     "wing": {"span": 0.15, "chord": {"r": [0.0, 0.03, 0.15], "c": [0.02, 0.022, 0.01]},
              "inertia": {"Jx": 2e-6, "Jy": 1.4e-8, "Jz": 1.99e-6, "Jyz": 7e-8}},
     "flap_spring": {"K1": 0.01, "K2": 0.002}, "rotation_spring": {"K1": 2e-4, "K2": 1e-5, "K3": 0.15},
     "alpha_star_deg": 20, "aero": {"normal_coefficient": "sine", "force_scale": 0.9},
     "excitation": {"amplitude_deg": 24, "frequency_hz": 9.0}, "smoothing": {"eps_angle": 2e-3}},
]


@pytest.mark.parametrize("index", range(len(PROBLEM_MODELS)))
def test_problem_file_reads_as_the_package_reads_it(index, tmp_path):
    """Design.from_model gives the structure and parameter vector the package builds from the file."""
    model = PROBLEM_MODELS[index]
    path = tmp_path / "p.yaml"
    path.write_text(yaml.safe_dump({"format": "thorax-ocp/1", "name": "p", "model": model}))
    spec = load_problem_file(path)
    d = Design.from_model(model)
    mine_model, mine_p = package_model(d)
    assert mine_model.structure == model_structure(spec)
    np.testing.assert_allclose(mine_p, parameter_vector(spec), rtol=1e-15, atol=0)


def test_march_from_rest_reaches_the_shipped_case_a_orbit():
    """Case A from rest: a period-1 steady state whose energy balances (P_in = P_a + P_damp) and whose
    metrics are the shipped result's within the robustness benchmark's tolerances."""
    problem = yaml.safe_load((ROOT / "problems" / "delaware_case_a.yaml").read_text())
    result = march_from_rest(problem["model"], tol=1e-9, change_tol=1e-6, multipliers=False)
    assert result.converged and result.period == 1 and result.change < 1e-6
    assert result.input_power_W == pytest.approx(result.aero_power_W + result.damping_power_W, rel=1e-5)
    assert result.mean_lift_gf == pytest.approx(result.mean_lift_N / GF, rel=1e-15)
    shipped = yaml.safe_load((ROOT / "results" / "delaware_case_a.yaml").read_text())["orbit"]["metrics"]
    assert abs(result.stroke_amplitude_deg - shipped["stroke_amplitude_deg"]) < 0.2
    assert result.mean_lift_N == pytest.approx(shipped["mean_lift_N"], rel=5e-3)
    assert result.aero_power_W == pytest.approx(shipped["aero_power_W"], rel=5e-3)
    assert 0 < result.rotation_amplitude_deg < 90 and math.isfinite(result.mean_drag_N)
