"""A problem in, its study's outcome out: `run_problem` dispatches to the study kinds (orbit, sweep,
codesign, fit, drive) under the problem's build policy for the compiled kernels. No YAML or CLI here.
"""
from __future__ import annotations

from thorax_ocp.kernels import build_cache
from thorax_ocp.problem.measurements import Measurements
from thorax_ocp.problem.schema import ProblemSpec
from thorax_ocp.studies.codesign_study import run_codesign
from thorax_ocp.studies.drive_study import run_drive
from thorax_ocp.studies.fit_study import run_fit
from thorax_ocp.studies.orbit_study import run_orbit
from thorax_ocp.studies.outcome import StudyOutcome
from thorax_ocp.studies.sweep_study import run_sweep


def run_problem(spec: ProblemSpec, progress=None, data: Measurements | None = None) -> StudyOutcome:
    """Run the problem's study and return its result document.

    An orbit does not wait for kernels that are not compiled yet (they run on the virtual
    machine and are compiled in the background); sweeps, co-designs and fits, which evaluate them
    many times, wait (environment THORAX_OCP_BUILD overrides). `progress(phase, done, total)`
    is called as a sweep advances. `data`: a fit's measurements (default: `study.data` read
    relative to the working directory)."""
    if spec.study.kind == "drive":             # kinematics alone: no orbit, no kernels
        return run_drive(spec, progress)
    run = {"sweep": run_sweep, "codesign": run_codesign, "fit": run_fit}.get(spec.study.kind)
    with build_cache.building(build_cache.study_policy("background" if run is None else "wait")):
        if run is run_fit:
            return run_fit(spec, progress, data)
        return run_orbit(spec) if run is None else run(spec, progress)
