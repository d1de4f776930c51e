"""From a co-design study of a problem to its objects (docs/model.md §7): design variables and
their bounds, operating points, the objective of eq. (5) or another, the requirements, and the
`CodesignSolver` of `design.solver` with its NLP method.
"""
from __future__ import annotations

import numpy as np

from thorax_ocp.design.solver import CodesignSolver
from thorax_ocp.design.types import DesignVariable, Objective, OperatingPoint, Requirements
from thorax_ocp.model.metrics import GRAM_FORCE
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.parts.build import held_springs
from thorax_ocp.problem import catalog, model_values
from thorax_ocp.problem.model_values import DEG
from thorax_ocp.problem.schema import ProblemSpec

NLP_METHODS = {"reduced": "ipopt on the design (limited-memory Hessian), orbits by Newton, exact gradients",
               "full": "ipopt on design and orbits (structured exact Hessian)"}


def codesign_solver(spec: ProblemSpec, custom=()) -> CodesignSolver:
    st = spec.study
    p = model_values.parameter_vector(spec)
    return CodesignSolver(model_values.model_structure(spec), orbit_inputs.mesh(spec),
                          design_variables(spec, p), operating_points(spec),
                          objective(spec), requirements(spec), list(custom),
                          orbit_inputs.verification_options(spec), ipopt={"max_iter": st.max_iterations},
                          method=st.method, smoothing_schedule=st.smoothing_schedule,
                          max_intervals=spec.discretization.max_intervals)


# -- co-design ---------------------------------------------------------------
def design_variables(spec: ProblemSpec, p: np.ndarray) -> list:
    """The design variables of a codesign study, with bounds and starting values (file units)."""
    q = PARAM_LAYOUT.unpack(p)
    out = []
    for name, v in spec.study.variables.items():
        s = catalog.design(name)
        out.append(DesignVariable(name, s.lower if v.lower is None else v.lower,
                                  s.upper if v.upper is None else v.upper,
                                  s.from_si(q[s.parameter]) if v.initial is None else v.initial))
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
    c, parts = spec.study.constraints, getattr(spec.study, "parts", None)
    return Requirements(
        min_lift_N=None if c.min_lift_gf is None else c.min_lift_gf * GRAM_FORCE,
        max_aero_power_W=c.max_aero_power_W,
        max_stroke_amplitude=None if c.max_stroke_amplitude_deg is None else c.max_stroke_amplitude_deg * DEG,
        max_rotation_amplitude=None if c.max_rotation_amplitude_deg is None else c.max_rotation_amplitude_deg * DEG,
        max_floquet_modulus=c.max_floquet_modulus, require_stable=c.stable,
        max_crank_torque=c.max_crank_torque_N_m, max_drive_power_W=c.max_drive_power_W,
        max_motor_current_A=c.max_motor_current_A, drive_train=model_values.drive_train(spec),
        springs=held_springs(parts.options(), spec.model.type == "full") if parts is not None and parts.constrain else ())
