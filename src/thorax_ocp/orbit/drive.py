"""An orbit's drive under the four-bar (docs/model.md §12): the crank torque of both sides over the
cycle from the orbit's flap torque and the linkage's velocity ratio, its power, and with a drive train
the motor's operating point; and the metrics the drive requirements bound.
"""
from __future__ import annotations

import numpy as np

from thorax_ocp.model import four_bar
from thorax_ocp.model.drive_train import DriveTrain, crank_torque, drive_block, motor
from thorax_ocp.model.metrics import drive_metrics
from thorax_ocp.model.thorax import OUTPUT_NAMES, PARAM_LAYOUT
from thorax_ocp.orbit.results import OrbitResult

DRIVE_SAMPLES = 720     # phases of a cycle for the crank torque (its peak within 1e-5 of 7200, case B)


def _inputs(solver, result: OrbitResult, train: DriveTrain | None, tau: np.ndarray):
    """(tau_e, dtheta_e/dtheta_s, d2theta_e/dtheta_s2, omega_e, train) of an orbit at the phases tau, with
    the orbit's own links (a sweep or an ensemble may vary them); None without a four-bar or an orbit."""
    if solver.model.structure.excitation != "four_bar" or result.orbit is None \
            or not np.all(np.isfinite(result.initial_state)):
        return None
    _, y = solver.sample(result.orbit, tau)
    q = PARAM_LAYOUT.unpack(result.orbit.p)
    _, ratio, curvature = four_bar.excitation_derivatives([float(q[k]) for k in four_bar.LINK_PARAMETERS], tau)
    return y[OUTPUT_NAMES.index("flap_torque")], ratio, curvature, 2 * np.pi * result.frequency_hz, train


def drive_of(solver, result: OrbitResult, train: DriveTrain | None) -> dict | None:
    """The `drive` block of an orbit (`drive_train.drive_block`, DRIVE_SAMPLES phases); None under another
    excitation or for an orbit not solved."""
    inputs = _inputs(solver, result, train, np.linspace(0.0, 2 * np.pi, DRIVE_SAMPLES, endpoint=False))
    return None if inputs is None else drive_block(*inputs)


def drive_values(solver, result: OrbitResult, train: DriveTrain | None) -> dict[str, float]:
    """The metrics the drive requirements bound (`metrics.drive_metrics`); {} without a four-bar."""
    return drive_metrics(drive_of(solver, result, train))


def drive_samples(solver, result: OrbitResult, train: DriveTrain | None, count: int) -> dict:
    """The crank torque (and the motor current) at `count` uniform phases over [0, 2 pi], for the figure;
    {} without a four-bar drive."""
    inputs = _inputs(solver, result, train, np.linspace(0.0, 2 * np.pi, count))
    if inputs is None:
        return {}
    tau_e, ratio, curvature, omega_e, train = inputs
    T = crank_torque(tau_e, ratio, curvature, omega_e, train.rocker_inertia if train else 0.0)
    return {"crank_torque_N_m": T, **({} if train is None else {"motor_current_A": motor(T, omega_e, train)[1]})}


__all__ = ["DRIVE_SAMPLES", "drive_of", "drive_samples", "drive_values"]
