"""What every way of solving a periodic orbit shares: the verification options, the orbit on its mesh
and the result of a solve, verified by CVODES (docs/model.md §6)."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class VerificationOptions:
    """Tolerances of an orbit's CVODES verification (the problem file's `verification`)."""

    periodicity_tolerance: float = 1e-2
    """Largest periodicity residual of a verified orbit."""
    energy_tolerance: float = 1e-3
    """Largest relative error of its energy balance."""
    integrator_tolerance: float = 1e-10
    """CVODES relative and absolute tolerance of the re-integration."""


@dataclass(frozen=True)
class Orbit:
    """A collocated orbit: node states (scaled), interval widths and its parameters."""

    Z: np.ndarray
    """Node states, scaled, nx x intervals * (degree + 1)."""
    widths: np.ndarray
    """Interval widths in phase, summing to 2 pi."""
    p: np.ndarray
    """The model parameter vector (`model.thorax.PARAM_LAYOUT`)."""


@dataclass(frozen=True)
class OrbitResult:
    """Outcome of one orbit solve; a failure is a result with `success=False`."""

    success: bool
    """Whether the orbit converged and passed its verification."""
    status: str
    """verified | not_converged | not_periodic | verification_failed | unverified."""
    message: str
    """What happened, and what to do where it failed."""
    frequency_hz: float
    """The drive frequency omega_e / 2 pi (Hz)."""
    initial_state: np.ndarray
    """x(0) = (theta_f, theta_r, dtheta_f, dtheta_r) at t = 0 (rad, rad/s)."""
    metrics: dict
    """Cycle metrics in SI units and rad (keys of `model.metrics.orbit_metrics`)."""
    floquet_multipliers: np.ndarray
    """The four Floquet multipliers of the CVODES monodromy matrix (complex)."""
    stable: bool
    """All Floquet multipliers inside the unit circle."""
    periodicity_residual: float
    """||x(T) - x(0)|| in the scaled state after a CVODES march over one cycle from x(0)."""
    energy_balance_error: float
    """|P_in - P_aero - P_damp| / P_in over the cycle."""
    orbit: Orbit = field(repr=False)
    """The collocated (or shot) trajectory: nodes, mesh and parameters."""
    solver: dict = field(default_factory=dict)
    """How the orbit was found: method, meshes tried, iterations and times."""
