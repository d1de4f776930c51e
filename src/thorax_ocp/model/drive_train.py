"""The drive train behind the four-bar (docs/model.md §12): the crank torque an orbit asks for, and the
DC motor and gears that supply it, with the bench's aerodynamic power by the paper's eq. (8).

The crank turns at the drive frequency, theta_s = theta_2,top + omega_e t. Each rocker carries the flap
spring's torque tau_e (the torque the drive puts into the wing, docs/model.md §2) and, where given, its
own inertia J_r about its pivot; the crank torque of both sides together is

    T_s = 2 (tau_e + J_r theta_e'') dtheta_e/dtheta_s,
    T_s theta_s' = 2 (tau_e theta_e' + d/dt(J_r theta_e'^2 / 2))

(both wings taken to run the same orbit: the left one's theta_e differs by the drive's left-right mismatch,
and its orbit is not solved). The motor turns N times faster through gears of efficiency eta, and also
overcomes the mechanism's friction B_s theta_s':

    T_m = (T_s + B_s theta_s') / (N eta) while it drives,  (T_s + B_s theta_s') eta / N while it is driven back,
    I = T_m / K_t + I_0,  V = R_m I + K_t N theta_s'.

The bench's aerodynamic power is eq. (8), mean(V I - I^2 R_m - B_s theta_s'^2): it holds the wing's
damping, the gears' and the motor's no-load losses too, which the model's aero power does not.

The co-design's drive requirements (docs/model.md §12) bound T_s and I at every collocation point
and the mean of V I: |I| <= I_max is exact as two smooth rows, one a branch of T_m; in V I the
switch between the branches is smoothed over LOAD_SMOOTHING of crank torque.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

RPM = 60 / (2 * np.pi)
LOAD_SMOOTHING = 1e-6       # N m at the crank: |load| ~ sqrt(load^2 + this^2) in the power requirement


@dataclass(frozen=True)
class DriveTrain:
    """Gears, DC motor and the mechanism's friction (SI units)."""

    gear_ratio: float                   # N: motor turns per crank turn
    efficiency: float                   # eta of the gears
    torque_constant: float              # K_t, N m/A (also the back-emf constant, V s/rad)
    resistance: float                   # R_m, ohm
    no_load_current: float              # I_0, A
    supply_voltage: float               # V, the stall torque's
    shaft_damping: float = 0.0          # B_s, N m s/rad at the crank
    rocker_inertia: float = 0.0         # J_r, kg m^2, each rocker about its pivot


def crank_torque(tau_e: np.ndarray, ratio: np.ndarray, curvature: np.ndarray, omega_e: float,
                 rocker_inertia: float = 0.0) -> np.ndarray:
    """T_s over the cycle (N m), both sides: tau_e, dtheta_e/dtheta_s (`ratio`) and d2theta_e/dtheta_s2
    (`curvature`) at the same phases."""
    return 2 * (tau_e + rocker_inertia * omega_e ** 2 * curvature) * ratio


def motor(T: np.ndarray, omega_e: float, train: DriveTrain) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The motor's torque T_m, current I and voltage V along a crank torque history T_s."""
    load = T + train.shaft_damping * omega_e
    N, eta = train.gear_ratio, train.efficiency
    T_m = np.where(load >= 0, load / (N * eta), load * eta / N)
    current = T_m / train.torque_constant + train.no_load_current
    return T_m, current, train.resistance * current + train.torque_constant * N * omega_e


def current_branches(T, omega_e: float, train: DriveTrain):
    """The motor current along T_s on each branch of T_m, driving and driven back (numbers or CasADi):
    for I_0 <= I_max, |I| <= I_max exactly where the first is <= I_max and the second >= -I_max."""
    load = T + train.shaft_damping * omega_e
    N, eta, K_t = train.gear_ratio, train.efficiency, train.torque_constant
    return load / (N * eta * K_t) + train.no_load_current, load * eta / (N * K_t) + train.no_load_current


def electrical_power(T, omega_e, train: DriveTrain, weights):
    """The mean electrical input sum(w V I) along T_s (CasADi, quadrature weights w summing to 1), with
    the switch of T_m between its branches smoothed over LOAD_SMOOTHING."""
    load = T + train.shaft_damping * omega_e
    N, eta = train.gear_ratio, train.efficiency
    size = ca.sqrt(load * load + LOAD_SMOOTHING ** 2)
    T_m = 0.5 * (load * (1 / (N * eta) + eta / N) + size * (1 / (N * eta) - eta / N))
    current = T_m / train.torque_constant + train.no_load_current
    voltage = train.resistance * current + train.torque_constant * N * omega_e
    return ca.dot(ca.vec(weights), ca.vec(voltage * current))


def drive_block(tau_e: np.ndarray, ratio: np.ndarray, curvature: np.ndarray, omega_e: float,
                train: DriveTrain | None = None) -> dict:
    """The `drive` block of an orbit: crank torque and power, and with a drive train the motor's
    operating point (samples uniform in phase over one cycle, the last one not repeating the first)."""
    J = train.rocker_inertia if train else 0.0
    T = crank_torque(tau_e, ratio, curvature, omega_e, J)
    power = T * omega_e
    block = {"crank_torque_peak_N_m": float(np.max(np.abs(T))), "crank_torque_rms_N_m": float(np.sqrt(np.mean(T ** 2))),
             "negative_torque_fraction": float(np.mean(T < 0)), "input_power_mean_W": float(np.mean(power)),
             "input_power_peak_W": float(np.max(power))}
    if train is None:
        return block
    T_m, current, voltage = motor(T, omega_e, train)
    speed = train.gear_ratio * omega_e
    electrical = voltage * current
    stall = train.torque_constant * train.supply_voltage / train.resistance
    block["motor"] = {
        "speed_rpm": float(speed * RPM), "torque_N_m": float(np.max(np.abs(T_m))),
        "stall_torque_N_m": float(stall), "torque_over_stall": float(np.max(np.abs(T_m)) / stall),
        "current_A": float(np.max(np.abs(current))), "current_rms_A": float(np.sqrt(np.mean(current ** 2))),
        "voltage_V": float(np.max(voltage)), "electrical_power_W": float(np.mean(electrical)),
        "bench_aero_power_W": float(np.mean(electrical - current ** 2 * train.resistance
                                            - train.shaft_damping * omega_e ** 2)),
    }
    return block


__all__ = ["DriveTrain", "crank_torque", "current_branches", "drive_block", "electrical_power", "motor", "LOAD_SMOOTHING"]
