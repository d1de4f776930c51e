"""The catalog of scalar model parameters and co-design variables.

One entry per scalar of `model.PARAMETERS` that a study can name: its key path
in the problem file (docs/problem-files.md), the symbol of docs/model.md, the
model parameter, the factor from file units to SI/rad, the unit, a typical
value (to scale NLP unknowns), default bounds and, where it is one, its
co-design variable name (the design variables of docs/model.md §7, eqs. 5-7,
and the drive, wing and lock parameters the co-design may also vary).

Everything that names such scalars derives from this table: the problem
schema (sweep parameters, design-variable names and default bounds), the
translation of a problem into the parameter vector (`configure`), the
co-design (scaling, parameter directions, units of sensitivities) and the
Fig. 8 patterns of `studies`. This module sits below `problem` and
`codesign`: it imports only `model` (for the parameter names).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from thorax_ocp.model.thorax import PARAMETER_NAMES

__all__ = ["Scalar", "SCALARS", "KEY_PATHS", "FREQUENCY_KEY", "DESIGN", "DESIGN_NAMES",
           "ROTATIONAL_DESIGN", "by_parameter", "design", "key_path", "canonical_key_path", "unit_of"]

_DEG = math.pi / 180
INF = math.inf


@dataclass(frozen=True)
class Scalar:
    """One scalar parameter: where it is written, what it is, how it is scaled and bounded."""

    parameter: str                  # name in model.PARAMETERS
    symbol: str                     # symbol of docs/model.md
    key_path: str | None            # dotted key in the problem file; None: no key (a design scaling)
    unit: str                       # unit in the problem file ("1": dimensionless)
    scale: float                    # typical value, file units (scales an NLP unknown whose start is 0)
    factor: float = 1.0             # file units -> SI/rad
    lower: float = -INF             # default bounds, file units
    upper: float = INF
    design: str | None = None       # co-design variable name, if it is one
    rotational: bool = False        # acts only through the wing rotation (none in the decoupled model)
    absent: float = 0.0             # value where the problem file has no such key (optional section)

    def to_si(self, value: float) -> float:
        return self.factor * value

    def from_si(self, value: float) -> float:
        return value / self.factor


#: the scalars in problem-file order (the chord, a number or a shape, is not a scalar key)
SCALARS: tuple[Scalar, ...] = (
    Scalar("rho", "rho", "model.air_density", "kg/m^3", 1.2, lower=0.0),
    Scalar("span", "R", "model.wing.span", "m", 0.13, lower=0.0),
    Scalar("Jx", "J_x", "model.wing.inertia.Jx", "kg m^2", 1.5e-6, lower=0.0),
    Scalar("Jy", "J_y", "model.wing.inertia.Jy", "kg m^2", 1.6e-8, lower=0.0),
    Scalar("Jz", "J_z", "model.wing.inertia.Jz", "kg m^2", 1.5e-6, lower=0.0),
    Scalar("Jyz", "J_yz", "model.wing.inertia.Jyz", "kg m^2", 7.2e-8, lower=0.0),
    Scalar("delta_Jy", "delta_Jy", None, "1", 1.0, lower=0.5, upper=2.0, design="delta_Jy",
           rotational=True, absent=1.0),
    Scalar("delta_Jyz", "delta_Jyz", None, "1", 1.0, lower=0.5, upper=2.0, design="delta_Jyz",
           rotational=True, absent=1.0),
    Scalar("m_pt", "m_pt", "model.wing.pterostigma.mass", "kg", 5e-5, lower=0.0, design="pterostigma_mass"),
    Scalar("r_pt", "r_pt", "model.wing.pterostigma.span_position", "m", 0.13, lower=0.0),
    Scalar("zeta_pt", "zeta_pt", "model.wing.pterostigma.chord_position", "m", 1e-3, lower=0.0),
    Scalar("K_f1", "K_f1", "model.flap_spring.K1", "N m/rad", 8e-3, lower=0.0, design="K_f1"),
    Scalar("K_f2", "K_f2", "model.flap_spring.K2", "N m/rad^3", 1e-3, lower=0.0, design="K_f2"),
    Scalar("K_r1", "K_r1", "model.rotation_spring.K1", "N m/rad", 1e-4, lower=0.0, design="K_r1",
           rotational=True),
    Scalar("K_r2", "K_r2", "model.rotation_spring.K2", "N m/rad^3", 5e-5, lower=0.0, design="K_r2",
           rotational=True),
    Scalar("K_r3", "K_r3", "model.rotation_spring.K3", "N m/rad", 0.2, lower=0.0),
    Scalar("mu_r", "mu_r", "model.rotation_spring.damping", "N m s/rad", 2e-7, lower=0.0, design="mu_r",
           rotational=True),
    Scalar("alpha_star", "alpha*", "model.alpha_star_deg", "deg", 25.0, factor=_DEG, lower=0.0, upper=90.0,
           design="alpha_star_deg"),
    Scalar("v_point", "v", "model.aero.velocity_point", "1", 0.75, lower=0.0, upper=1.0),
    Scalar("p_cp", "p", "model.aero.pressure_center", "1", 0.5, lower=0.0, upper=1.0),
    Scalar("kappa", "kappa", "model.aero.force_scale", "1", 1.0, lower=0.0, absent=1.0),
    Scalar("Theta_e", "Theta_e", "model.excitation.amplitude_deg", "deg", 30.0, factor=_DEG, lower=0.0,
           upper=90.0, design="amplitude_deg"),
    Scalar("omega_e", "f", "model.excitation.frequency_hz", "Hz", 10.0, factor=2 * math.pi, lower=0.0,
           design="frequency_hz"),
    Scalar("eps_theta", "eps_theta", "model.smoothing.eps_angle", "rad", 1e-3, lower=0.0),
    Scalar("eps_V", "eps_V", "model.smoothing.eps_velocity", "m/s", 1e-3, lower=0.0),
    # the four-bar drive's links (excitation kind four_bar, docs/model.md §11); unused by the other kinds
    Scalar("L_ground", "d", "model.excitation.links.ground_m", "m", 0.03, lower=0.0, absent=1.0),
    Scalar("L_crank", "a", "model.excitation.links.crank_m", "m", 0.003, lower=0.0, absent=1.0),
    Scalar("L_coupler", "b", "model.excitation.links.coupler_m", "m", 0.03, lower=0.0, absent=1.0),
    Scalar("L_rocker", "c", "model.excitation.links.rocker_m", "m", 0.006, lower=0.0, absent=1.0),
)

#: key path -> scalar, in problem-file order (a sweep may continue in any of them)
KEY_PATHS: dict[str, Scalar] = {s.key_path: s for s in SCALARS if s.key_path is not None}
FREQUENCY_KEY = "model.excitation.frequency_hz"
#: co-design variable name -> scalar: the rotational variables first (the paper's), then the rest
DESIGN: dict[str, Scalar] = {s.design: s for s in sorted((s for s in SCALARS if s.design),
                                                           key=lambda s: not s.rotational)}
DESIGN_NAMES: tuple[str, ...] = tuple(DESIGN)
#: design variables that act only through the rotational dynamics (no effect in the decoupled model)
ROTATIONAL_DESIGN: tuple[str, ...] = tuple(name for name, s in DESIGN.items() if s.rotational)
_BY_PARAMETER = {s.parameter: s for s in SCALARS}

if len(KEY_PATHS) + sum(s.key_path is None for s in SCALARS) != len(SCALARS) or \
        len(_BY_PARAMETER) != len(SCALARS) or not set(_BY_PARAMETER) <= set(PARAMETER_NAMES):
    raise ImportError("catalog: key paths and parameters must be unique names of model.PARAMETERS")


def by_parameter(name: str) -> Scalar:
    """The scalar of a model parameter (a name of model.PARAMETERS)."""
    return _BY_PARAMETER[name]


def design(name: str) -> Scalar:
    """The scalar of a co-design variable."""
    return DESIGN[name]


def canonical_key_path(path: str) -> str:
    """The key path of a parameter named by a key path or by the alias `frequency_hz`."""
    return FREQUENCY_KEY if path == "frequency_hz" else path


def key_path(path: str) -> Scalar:
    """The scalar of a key path (or of the alias `frequency_hz`)."""
    return KEY_PATHS[canonical_key_path(path)]


def unit_of(name: str) -> str:
    """The unit of a design variable as a sensitivity states it ("cost per <unit>")."""
    unit = DESIGN[name].unit
    return "unit (scaling factor)" if unit == "1" else unit
