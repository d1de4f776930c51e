"""Shared test cases: paths of the shipped problems, the reference parameters of docs/model.md §8, the
coexisting-orbits wing and the small co-design problem of the decoupled flap."""
from pathlib import Path

import numpy as np
import yaml

from thorax_ocp.api import Problem
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.problem.files import load_problem_file

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = sorted((ROOT / "problems").glob("*.yaml"))
#: shipped problems by study kind
ORBIT_PROBLEMS = [p for p in PROBLEMS if load_problem_file(p).study.kind == "orbit"]
SWEEP_PROBLEMS = [p for p in PROBLEMS if load_problem_file(p).study.kind == "sweep"]
CODESIGN_PROBLEMS = [p for p in PROBLEMS if load_problem_file(p).study.kind == "codesign"]
DEG = np.pi / 180
FLAP = ROOT / "problems" / "decoupled_flap.yaml"

CASE_A = dict(rho=1.2, span=0.13, chord=0.02, Jx=1.516e-6, Jy=1.6e-8, Jz=1.5e-6, Jyz=7.2e-8,
              m_pt=0.0, r_pt=0.0, zeta_pt=0.0, delta_Jy=1.0, delta_Jyz=1.0, K_f1=0.008, K_f2=0.001,
              K_r1=1e-4, K_r2=5e-5, K_r3=0.2, mu_r=2e-7, alpha_star=25 * DEG, v_point=0.75, p_cp=0.5, kappa=1.0,
              Theta_e=30 * DEG, omega_e=2 * np.pi * 10, eps_theta=1e-3, eps_V=1e-3,
              L_ground=1.0, L_crank=1.0, L_coupler=1.0, L_rocker=1.0)   # links: unused by the cosine


def params(**changes) -> np.ndarray:
    return PARAM_LAYOUT.pack({**CASE_A, **changes})


#: two stable period-1 orbits of case A's mechanism with the paper's lock, about 4 deg of stroke apart;
#: the problem's own solve finds the one start-up from rest does not reach
COEXISTING = {"wing": {"span": 0.1374, "chord": 0.01584, "elements": 9},
              "flap_spring": {"K1": 0.01083, "K2": 0.002361},
              "rotation_spring": {"K1": 9.463e-5, "K2": 8.765e-5, "K3": 0.1176, "lock_form": "paper",
                                  "damping": 2.008e-7},
              "alpha_star_deg": 18.01, "excitation": {"amplitude_deg": 26.76, "frequency_hz": 14.52}}


def case_a_data(model: dict) -> dict:
    """problems/delaware_case_a.yaml as a mapping, its model sections updated by `model`."""
    data = yaml.safe_load((ROOT / "problems" / "delaware_case_a.yaml").read_text())
    for key, value in model.items():
        data["model"][key] = {**data["model"][key], **value} if isinstance(value, dict) else value
    return data


def flap_problem(tmp_path, study: dict, **model) -> Problem:
    """The decoupled flap problem with a linear spring as a codesign study (60 intervals)."""
    data = yaml.safe_load(FLAP.read_text())
    data["name"] = "flap_codesign"
    data["model"]["flap_spring"]["K2"] = 0.0            # linear spring: a smooth, known optimum
    data["model"].update(model)
    data["discretization"] = {"intervals": 60, "degree": 3, "scheme": "radau"}
    data["study"] = {"kind": "codesign", **study}
    path = tmp_path / "flap_codesign.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return Problem.from_yaml(path)
