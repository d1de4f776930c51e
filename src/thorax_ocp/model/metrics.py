"""Cycle metrics of a periodic orbit from its samples (docs/model.md §6).

Shape metrics (stroke and rotation amplitude, angle of attack at mid-stroke,
flip phase and duration) are read off a dense uniform sampling of one cycle;
cycle means come from quadrature and are passed in. The same functions serve
the collocated orbit and the CVODES reference, so the two are compared on
equal terms.
"""
from __future__ import annotations

import numpy as np

TWO_PI = 2 * np.pi
GRAM_FORCE = 9.80665e-3   # N per gf


def _crossings(phase: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Phases of the zero crossings of a periodic sampled signal, and their directions (+1 up)."""
    y_next = np.roll(y, -1)
    phase_next = np.append(phase[1:], phase[0] + TWO_PI)
    idx = np.nonzero((y <= 0) & (y_next > 0) | (y >= 0) & (y_next < 0))[0]
    frac = y[idx] / (y[idx] - y_next[idx])
    at = np.mod(phase[idx] + frac * (phase_next[idx] - phase[idx]), TWO_PI)
    return at, np.sign(y_next[idx] - y[idx])


def _circular(a: float) -> float:
    """Map a phase difference to (-pi, pi]."""
    return (a + np.pi) % TWO_PI - np.pi


def flip_phase(phase, theta_r, dtheta_f) -> float:
    """phi_r (rad): mean lead of each flip (theta_r = 0) over the nearest stroke reversal."""
    reversals, _ = _crossings(phase, dtheta_f)
    flips, _ = _crossings(phase, theta_r)
    if reversals.size == 0 or flips.size == 0:
        return float("nan")
    leads = [min((_circular(rev - f) for f in flips), key=abs) for rev in reversals]
    return float(np.mean(leads))


def flip_duration(phase, theta_r) -> float:
    """Delta T / T: mean length of the spans with |theta_r| < 0.9 max|theta_r| around each flip."""
    inside = np.abs(theta_r) < 0.9 * np.max(np.abs(theta_r))
    if inside.all() or not inside.any():
        return float("nan")
    start = np.argmin(inside)          # a sample outside: spans do not wrap at the roll point
    inside = np.roll(inside, -start)
    dphi = phase[1] - phase[0]
    lengths, run = [], 0
    for flag in inside:
        if flag:
            run += 1
        elif run:
            lengths.append(run)
            run = 0
    if run:
        lengths.append(run)
    # one flip per half stroke: keep the longest spans, one per reversal
    lengths = sorted(lengths, reverse=True)[:2]
    return float(np.mean(lengths) * dphi / TWO_PI)


def shape_metrics(phase: np.ndarray, x: np.ndarray) -> dict[str, float]:
    """Amplitudes, alpha at mid-stroke, flip phase and duration from x = (theta_f, theta_r, dtheta_f, dtheta_r)."""
    theta_f, theta_r, dtheta_f = x[0], x[1], x[2]
    mid = int(np.argmax(np.abs(dtheta_f)))
    return {
        "stroke_amplitude": 0.5 * float(np.max(theta_f) - np.min(theta_f)),
        "rotation_amplitude": float(np.max(np.abs(theta_r))),
        "alpha_midstroke": float(np.pi / 2 - abs(theta_r[mid])),
        "flip_phase": flip_phase(phase, theta_r, dtheta_f),
        "flip_duration": flip_duration(phase, theta_r),
    }


def orbit_metrics(phase: np.ndarray, x: np.ndarray, means: dict[str, float], *, rho: float,
                  S_2: float, frequency_hz: float) -> dict[str, float]:
    """All scalar metrics of §6 (SI, angles in rad) from samples and cycle means.

    `means` holds lift, abs_drag, aero_power, damping_power, input_power.
    """
    shape = shape_metrics(phase, x)
    lift, drag = means["lift"], means["abs_drag"]
    velocity = np.pi * frequency_hz * shape["stroke_amplitude"]
    return {
        **shape,
        "mean_lift": lift,
        "mean_drag": drag,
        "lift_to_drag": lift / drag if drag > 0 else float("nan"),
        "lift_coefficient": lift / (0.5 * rho * S_2 * velocity ** 2) if rho * velocity > 0 else float("nan"),
        "aero_power": means["aero_power"],
        "damping_power": means["damping_power"],
        "input_power": means["input_power"],
    }


def result_metrics(m: dict[str, float]) -> dict[str, float]:
    """The `metrics` block of a result file (docs/problem-files.md): units in the key names."""
    deg = 180 / np.pi
    return {
        "stroke_amplitude_deg": m["stroke_amplitude"] * deg,
        "mean_lift_N": m["mean_lift"],
        "mean_lift_gf": m["mean_lift"] / GRAM_FORCE,
        "mean_drag_N": m["mean_drag"],
        "lift_to_drag": m["lift_to_drag"],
        "lift_coefficient": m["lift_coefficient"],
        "aero_power_W": m["aero_power"],
        "damping_power_W": m["damping_power"],
        "input_power_W": m["input_power"],
        "rotation_amplitude_deg": m["rotation_amplitude"] * deg,
        "alpha_midstroke_deg": m["alpha_midstroke"] * deg,
        "flip_phase_deg": m["flip_phase"] * deg,
        "flip_duration": m["flip_duration"],
    }


#: requirements on an orbit (the co-design's constraints and an ensemble's yield; `stable` apart):
#: name in a problem file -> (key of `result_metrics`, an orbit's `max_floquet_modulus` or a key of
#: `drive_metrics`, sense)
REQUIREMENTS: dict[str, tuple[str, str]] = {
    "min_lift_gf": ("mean_lift_gf", ">="),
    "max_aero_power_W": ("aero_power_W", "<="),
    "max_stroke_amplitude_deg": ("stroke_amplitude_deg", "<="),
    "max_rotation_amplitude_deg": ("rotation_amplitude_deg", "<="),
    "max_floquet_modulus": ("max_floquet_modulus", "<="),
    "max_crank_torque_N_m": ("crank_torque_peak_N_m", "<="),
    "max_drive_power_W": ("drive_power_W", "<="),
    "max_motor_current_A": ("motor_current_A", "<="),
}
#: the requirements on the four-bar's drive (docs/model.md §12), and those that need a drive train
DRIVE_REQUIREMENTS = ("max_crank_torque_N_m", "max_drive_power_W", "max_motor_current_A")
MOTOR_REQUIREMENTS = ("max_drive_power_W", "max_motor_current_A")


def drive_metrics(drive: dict | None) -> dict[str, float]:
    """The metrics the drive requirements bound, from an orbit's `drive` block (none without one; the
    motor's without a drive train): the crank torque's peak, the motor's mean electrical input power
    and its peak current."""
    if drive is None:
        return {}
    out = {"crank_torque_peak_N_m": drive["crank_torque_peak_N_m"]}
    if "motor" in drive:
        out.update(drive_power_W=drive["motor"]["electrical_power_W"], motor_current_A=drive["motor"]["current_A"])
    return out


def meets(name: str, limit: float, value: float) -> bool:
    """Whether `value` of the metric of requirement `name` meets `limit` (False where it is NaN)."""
    return bool(value >= limit) if REQUIREMENTS[name][1] == ">=" else bool(value <= limit)
