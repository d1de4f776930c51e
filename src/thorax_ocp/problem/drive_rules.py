"""The problem rules of the four-bar drive (docs/model.md §11-12): under a harmonics or four_bar
excitation nothing sets or varies the drive amplitude; requirements on the crank torque need a
four-bar, those on the motor its drive train.
"""
from __future__ import annotations

from thorax_ocp.model.metrics import DRIVE_REQUIREMENTS, MOTOR_REQUIREMENTS
from thorax_ocp.problem.fields import _problem

AMPLITUDE_KEY = "model.excitation.amplitude_deg"


def drive_requirements_fit_model(spec) -> None:
    """Requirements on the crank torque need a four-bar drive; those on the motor, its drive train
    (and a current limit above its no-load current)."""
    st = spec.study
    found = [(("study", "constraints"), getattr(st, "constraints", None)),
             (("study", "requirements"), getattr(st, "requirements", None)),
             (("study", "base", "constraints"), getattr(getattr(st, "base", None), "constraints", None)),
             (("study", "tolerances", "requirements"),
              getattr(getattr(st, "tolerances", None), "requirements", None))]
    train = spec.model.drive_train
    for where, r in found:
        for key in DRIVE_REQUIREMENTS if r is not None else ():
            value = getattr(r, key)
            if value is None:
                continue
            if spec.model.excitation.kind != "four_bar":
                raise _problem(where + (key,), value, "no drive requirement: the crank torque and the motor "
                               "exist under model.excitation kind four_bar")
            if key in MOTOR_REQUIREMENTS and train is None:
                raise _problem(("model", "drive_train"), None, f"a drive_train (gears and motor) for {key}")
            if key == "max_motor_current_A" and value <= train.no_load_current_A:
                raise _problem(where + (key,), value, "a current above the motor's no-load current "
                               f"({train.no_load_current_A:g} A)")


def no_drive_amplitude(spec) -> None:
    """With a harmonics or four_bar drive, nothing in the study may set or vary amplitude_deg."""
    def walk(node, loc):
        if isinstance(node, dict):
            for key, value in node.items():
                if key in ("amplitude_deg", AMPLITUDE_KEY) and value is not None:
                    raise _problem(loc + (key,), value, "no drive amplitude: the model's excitation is "
                                   f"kind {spec.model.excitation.kind}, which sets theta_e itself")
                walk(value, loc + (key,))
        elif isinstance(node, (list, tuple)):
            for i, value in enumerate(node):
                walk(value, loc + (i,))
        elif node in ("amplitude_deg", AMPLITUDE_KEY):
            raise _problem(loc, node, "another parameter: the model's excitation is kind "
                           f"{spec.model.excitation.kind}, which has no amplitude_deg")
    walk(spec.study.model_dump(mode="python", by_alias=True), ("study",))
