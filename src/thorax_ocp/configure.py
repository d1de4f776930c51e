"""From a validated problem to the numerical objects: model structure, parameter vector, mesh.

Maps the docs/problem-files.md problem keys onto `model.PARAMETERS` (SI, radians), and
resolves the problem key paths of scalar parameters (`problem.KEY_PATHS`, e.g.
`model.flap_spring.K2`) for the studies that vary one (continuation), and turns
a codesign study into the objects of module `codesign`.
"""
from __future__ import annotations

import numpy as np

from .codesign import DESIGN_VARIABLES, DesignVariable, Objective, OperatingPoint, Requirements
from .collocation import Mesh
from .metrics import GRAM_FORCE
from .model import PARAM_LAYOUT, ModelStructure
from .problem import DESIGN_BOUNDS, FREQUENCY_KEY, KEY_PATHS, EllipticChord, ProblemSpec, TableChord

DEG = np.pi / 180


def model_structure(spec: ProblemSpec) -> ModelStructure:
    m = spec.model
    chord = m.wing.chord
    kwargs = {}
    if isinstance(chord, EllipticChord):
        shape = "elliptic"
    elif isinstance(chord, TableChord):
        shape = "table"
        kwargs = {"chord_table": (tuple(chord.r), tuple(chord.c)), "table_span": m.wing.span}
    else:
        shape = "rectangular"
    return ModelStructure(
        kind=m.type, elements=m.wing.elements, chord_shape=shape,
        normal_coefficient=m.aero.normal_coefficient,
        lock_form=m.rotation_spring.lock_form if m.rotation_spring else "stop", **kwargs)


def parameter_vector(spec: ProblemSpec) -> np.ndarray:
    """The model parameter vector p of a problem (docs/model.md units: SI, rad)."""
    m = spec.model
    chord = m.wing.chord
    rs = m.rotation_spring
    pt = m.wing.pterostigma
    values = {
        "rho": m.air_density, "span": m.wing.span,
        "chord": chord.root if isinstance(chord, EllipticChord) else (0.0 if isinstance(chord, TableChord) else chord),
        "Jx": m.wing.inertia.Jx, "Jy": m.wing.inertia.Jy, "Jz": m.wing.inertia.Jz, "Jyz": m.wing.inertia.Jyz,
        "m_pt": pt.mass if pt else 0.0, "r_pt": pt.span_position if pt else 0.0,
        "zeta_pt": pt.chord_position if pt else 0.0,
        "delta_Jy": 1.0, "delta_Jyz": 1.0,
        "K_f1": m.flap_spring.K1, "K_f2": m.flap_spring.K2,
        "K_r1": rs.K1 if rs else 0.0, "K_r2": rs.K2 if rs else 0.0, "K_r3": rs.K3 if rs else 0.0,
        "mu_r": rs.damping if rs else 0.0,
        "alpha_star": m.alpha_star_deg * DEG,
        "v_point": m.aero.velocity_point, "p_cp": m.aero.pressure_center,
        "kappa": m.aero.force_scale,
        "Theta_e": m.excitation.amplitude_deg * DEG, "omega_e": 2 * np.pi * m.excitation.frequency_hz,
        "eps_theta": m.smoothing.eps_angle, "eps_V": m.smoothing.eps_velocity,
    }
    return PARAM_LAYOUT.pack(values)


def mesh(spec: ProblemSpec) -> Mesh:
    d = spec.discretization
    return Mesh(intervals=d.intervals, degree=d.degree, scheme=d.scheme)


def canonical_key_path(path: str) -> str:
    """The key path of a parameter named by a key path or by the alias `frequency_hz`."""
    return FREQUENCY_KEY if path == "frequency_hz" else path


def key_path_parameter(path: str) -> tuple[str, float]:
    """(model parameter name, factor from file units to SI/rad) of a key path or alias."""
    return KEY_PATHS[canonical_key_path(path)]


# -- co-design ---------------------------------------------------------------
def design_variables(spec: ProblemSpec, p: np.ndarray) -> list:
    """The design variables of a codesign study, with bounds and starting values (file units)."""
    q = PARAM_LAYOUT.unpack(p)
    out = []
    for name, v in spec.study.variables.items():
        param, factor = DESIGN_VARIABLES[name][:2]
        lo, hi = DESIGN_BOUNDS[name]
        out.append(DesignVariable(name, lo if v.lower is None else v.lower,
                                  (np.inf if hi is None else hi) if v.upper is None else v.upper,
                                  q[param] / factor if v.initial is None else v.initial))
    return out


def operating_points(spec: ProblemSpec) -> list:
    points = spec.study.operating_points
    if not points:
        return [OperatingPoint({}, 1.0, f"{spec.model.excitation.frequency_hz:g} Hz")]
    out = []
    for pt in points:
        overrides, label = {}, []
        if pt.frequency_hz is not None:
            overrides["omega_e"] = 2 * np.pi * pt.frequency_hz
            label.append(f"{pt.frequency_hz:g} Hz")
        if pt.amplitude_deg is not None:
            overrides["Theta_e"] = pt.amplitude_deg * DEG
            label.append(f"Theta_e {pt.amplitude_deg:g} deg")
        out.append(OperatingPoint(overrides, pt.weight, ", ".join(label) or "model excitation"))
    return out


def objective(spec: ProblemSpec):
    o = spec.study.objective
    return Objective(o.kind, o.w1, o.w2, o.L_ref_gf * GRAM_FORCE, o.aggregate)


def requirements(spec: ProblemSpec):
    c = spec.study.constraints
    return Requirements(
        min_lift_N=None if c.min_lift_gf is None else c.min_lift_gf * GRAM_FORCE,
        max_aero_power_W=c.max_aero_power_W,
        max_stroke_amplitude=None if c.max_stroke_amplitude_deg is None else c.max_stroke_amplitude_deg * DEG,
        max_rotation_amplitude=None if c.max_rotation_amplitude_deg is None else c.max_rotation_amplitude_deg * DEG,
        max_floquet_modulus=c.max_floquet_modulus, require_stable=c.stable)
