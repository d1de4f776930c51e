"""Starting guesses and meshes of an orbit solve (`orbit.solver`).

* `harmonic_balance`: the one-harmonic balance of the decoupled model, eq. (4) of
  docs/model.md §5, with the equivalent linear spring and damping of the hardening
  spring and the quadratic aerodynamic damping: the cold start of every orbit.
* `adapted_widths`: interval widths that equidistribute the pitch acceleration along a
  seed cycle, so that the lock's contacts (docs/model.md §2, §4) get narrow intervals.
* `mesh_variants`: uniform and deterministically perturbed widths, tried in turn where
  the collocation equations do not converge on the first mesh.
"""
from __future__ import annotations

import numpy as np

from thorax_ocp.model.thorax import PARAM_LAYOUT, ThoraxModel
from thorax_ocp.orbit.collocation import TWO_PI

MONITOR_SCALE = 5.0         # pitch acceleration (scaled) at which the mesh is twice as dense
MONITOR_SMOOTHING = 41      # samples of the moving average over the monitor


def adapted_widths(model: ThoraxModel, seed, p: np.ndarray, intervals: int) -> np.ndarray:
    """Interval widths equidistributing 1 + |pitch acceleration| / MONITOR_SCALE along a seed cycle.

    The lock's contacts and ringing get intervals several times narrower than
    the free flight (dz4/dtau is O(100) in contact, O(1) in flight).
    """
    phases, zs = seed
    dz = model.along("rhs", zs, phases, p)
    monitor = 1 + np.abs(dz[-1]) / MONITOR_SCALE
    k = MONITOR_SMOOTHING
    monitor = np.convolve(np.concatenate([monitor[-k:], monitor, monitor[:k]]), np.ones(2 * k + 1) / (2 * k + 1),
                          "valid")
    cumulative = np.concatenate([[0.0], np.cumsum(monitor)]) * (phases[1] - phases[0])
    edges = np.interp(np.linspace(0, cumulative[-1], intervals + 1), cumulative, np.append(phases, TWO_PI))
    return np.diff(edges)


def mesh_variants(intervals: int) -> list[tuple[str, np.ndarray]]:
    """Uniform widths, then deterministic perturbations tried when IPOPT fails."""
    k = np.arange(intervals)
    shapes = [("uniform", np.ones(intervals)),
              ("graded sin(2k)", 1 + 0.3 * np.sin(4 * np.pi * k / intervals + 1)),
              ("jittered", 1 + 0.2 * np.random.default_rng(1).uniform(-1, 1, intervals)),
              ("graded sin(k)", 1 + 0.3 * np.sin(2 * np.pi * k / intervals))]
    return [(name, TWO_PI * w / w.sum()) for name, w in shapes]


def harmonic_balance(model: ThoraxModel, p: np.ndarray, iterations: int = 200) -> tuple[complex, complex]:
    """Complex amplitudes of theta_f and dtheta_f/omega_e of the decoupled model, eq. (4).

    One-harmonic balance theta_f = Re(A e^{i tau}) with the equivalent linear
    spring k = K_f1 + 3/4 K_f2 |Theta_e - A|^2 and damping c = 8/(3 pi) C_a omega |A|;
    solved by damped fixed-point iteration from the undamped linear response.
    """
    q = PARAM_LAYOUT.unpack(p)
    d = model.derived_values(p)          # J and C_a of eq. (4), for either model kind
    omega, theta_e = float(q["omega_e"]), float(q["Theta_e"])
    J, C_a = d["J_flap"], d["C_a"]
    A = complex(theta_e)
    for _ in range(iterations):
        U = theta_e - A
        k = float(q["K_f1"]) + 0.75 * float(q["K_f2"]) * abs(U) ** 2
        c = 8 / (3 * np.pi) * C_a * omega * abs(A)
        A_new = k * theta_e / (k - J * omega ** 2 + 1j * omega * c)
        if abs(A_new - A) < 1e-12:
            A = A_new
            break
        A = 0.5 * A + 0.5 * A_new
    return A, 1j * A


__all__ = ["adapted_widths", "mesh_variants", "harmonic_balance"]
