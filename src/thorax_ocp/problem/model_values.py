"""The model values a problem gives: its model structure (full or decoupled, blade elements, chord
shape, normal-force coefficient, lock form, excitation kind), its parameter vector on `model.thorax.PARAMETERS` (SI,
radians) through the catalog of scalars (`problem.catalog`), the value under a key path (e.g.
`model.flap_spring.K2`), the model parameter and unit factor of a scalar key path, and the drive train.
"""
from __future__ import annotations

import math

import numpy as np

from thorax_ocp.model import four_bar
from thorax_ocp.model.drive_train import DriveTrain
from thorax_ocp.model.thorax import PARAM_LAYOUT, ModelStructure
from thorax_ocp.problem import catalog
from thorax_ocp.problem.schema import EllipticChord, ProblemSpec, TableChord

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
        lock_form=m.rotation_spring.lock_form if m.rotation_spring else "stop",
        excitation=m.excitation.kind, harmonics=tuple(
            (h.order, math.radians(h.amplitude_deg), math.radians(h.phase_deg)) for h in m.excitation.harmonics or ()),
        **kwargs)


def resolve(spec: ProblemSpec, path: str):
    """The value (file units) of the dotted key `path` of a problem; None where an optional
    section on the way is absent (e.g. model.wing.pterostigma.mass without a pterostigma)."""
    node = spec
    for key in catalog.canonical_key_path(path).split("."):
        if node is None:
            return None
        if key not in type(node).model_fields:
            raise KeyError(f"no key {key!r} in {path!r}")
        node = getattr(node, key)
    return node


def parameter_vector(spec: ProblemSpec) -> np.ndarray:
    """The model parameter vector p of a problem (docs/model.md units: SI, rad): every scalar of the
    catalog from its key path (its `absent` value where the file has none), and the chord."""
    chord = spec.model.wing.chord
    values = {"chord": chord.root if isinstance(chord, EllipticChord) else
              (0.0 if isinstance(chord, TableChord) else chord)}
    for s in catalog.SCALARS:
        value = None if s.key_path is None else resolve(spec, s.key_path)
        values[s.parameter] = s.absent if value is None else s.to_si(value)
    drive = spec.model.excitation
    if drive.kind == "four_bar":        # Theta_e: the linkage's (starting guesses take it)
        values["Theta_e"] = float(four_bar.amplitude(tuple(values[k] for k in four_bar.LINK_PARAMETERS)))
    elif drive.kind == "harmonics":
        values["Theta_e"] = math.radians(max(h.amplitude_deg for h in drive.harmonics))
    return PARAM_LAYOUT.pack(values)


def key_path_parameter(path: str) -> tuple[str, float]:
    """(model parameter name, factor from file units to SI/rad) of a key path or alias."""
    s = catalog.key_path(path)
    return s.parameter, s.factor


def drive_train(spec: ProblemSpec) -> DriveTrain | None:
    """The model's gears and motor (docs/model.md §12); None without `model.drive_train`."""
    t = spec.model.drive_train
    return None if t is None else DriveTrain(
        t.gear_ratio, t.efficiency, t.torque_constant_N_m_per_A, t.resistance_ohm, t.no_load_current_A,
        t.supply_voltage_V, t.shaft_damping_N_m_s, t.rocker_inertia_kg_m2)
