"""The crank torque and the motor (model.drive_train, docs/model.md §12): power balance at every sample
against finite differences of the rockers' kinetic energy, the velocity ratio against finite differences
of theta_e, eq. (8) reducing to the crank's mean input power for an ideal motor, and the orbit's drive
block against the orbit's own input power."""
import numpy as np
import pytest
import yaml
from cases import ROOT

from thorax_ocp.model import four_bar
from thorax_ocp.model.drive_train import DriveTrain, crank_torque, drive_block
from thorax_ocp.problem.schema import parse_problem
from thorax_ocp.studies.run import run_problem

LINKS = (0.035, 0.01, 0.04, 0.02)          # a quick return: time ratio 1.2
N = 3600
TAU = np.linspace(0, 2 * np.pi, N, endpoint=False)
OMEGA = 2 * np.pi * 10


def test_velocity_ratio_and_power_balance():
    theta, ratio, curvature = four_bar.excitation_derivatives(LINKS, TAU)
    h = 1e-5
    plus = np.array(four_bar.excitation(LINKS, TAU + h)).ravel()
    minus = np.array(four_bar.excitation(LINKS, TAU - h)).ravel()
    assert np.max(np.abs(ratio - (plus - minus) / (2 * h))) < 1e-8
    assert np.max(np.abs(curvature - (plus - 2 * theta + minus) / h ** 2)) < 1e-4
    tau_e = 0.004 * np.sin(TAU + 0.3) + 0.001 * np.cos(3 * TAU)       # any torque history
    J = 2e-9
    T = crank_torque(tau_e, ratio, curvature, OMEGA, J)
    # T_s theta_s' = 2 (tau_e theta_e' + d/dt (J theta_e'^2 / 2)), the energy's rate by central differences
    energy = 0.5 * J * (OMEGA * ratio) ** 2
    dt = 2 * np.pi / N / OMEGA
    rate = (np.roll(energy, -1) - np.roll(energy, 1)) / (2 * dt)
    balance = 2 * (tau_e * OMEGA * ratio + rate)
    assert np.max(np.abs(T * OMEGA - balance)) < 1e-4 * np.max(np.abs(T * OMEGA))


def test_an_ideal_motor_makes_eq_8_the_cranks_input_power():
    _, ratio, curvature = four_bar.excitation_derivatives(LINKS, TAU)
    tau_e = 0.004 * np.sin(TAU + 0.3)
    ideal = DriveTrain(20, 1.0, 1.2e-3, 1.5, 0.0, 3.7)
    block = drive_block(tau_e, ratio, curvature, OMEGA, ideal)
    assert block["motor"]["bench_aero_power_W"] == pytest.approx(block["input_power_mean_W"], rel=1e-12)
    lossy = drive_block(tau_e, ratio, curvature, OMEGA, DriveTrain(20, 0.8, 1.2e-3, 1.5, 0.04, 3.7, 2e-7))
    assert lossy["motor"]["bench_aero_power_W"] > block["input_power_mean_W"]      # eq. (8) counts the losses
    assert lossy["motor"]["speed_rpm"] == pytest.approx(20 * 600)


def test_the_orbits_drive_block_is_twice_its_input_power():
    data = yaml.safe_load((ROOT / "problems" / "delaware_case_b_four_bar.yaml").read_text())
    data["discretization"] = {"intervals": 300, "degree": 3, "scheme": "radau"}
    outcome = run_problem(parse_problem(data))
    doc = outcome.document
    orbit = doc["orbit"]
    drive = orbit["drive"]
    assert drive["input_power_mean_W"] == pytest.approx(2 * orbit["metrics"]["input_power_W"], rel=1e-4)
    assert 0 < drive["negative_torque_fraction"] < 0.5
    motor = drive["motor"]
    assert motor["torque_over_stall"] == pytest.approx(motor["torque_N_m"] / motor["stall_torque_N_m"])
    assert motor["bench_aero_power_W"] > 2 * orbit["metrics"]["aero_power_W"]
    # the figure's histories (2001 phases) against the block's 720
    torque, current = outcome.plot_samples["crank_torque_N_m"], outcome.plot_samples["motor_current_A"]
    assert np.max(np.abs(torque)) == pytest.approx(drive["crank_torque_peak_N_m"], rel=1e-4)
    assert np.max(np.abs(current)) == pytest.approx(motor["current_A"], rel=1e-4)
