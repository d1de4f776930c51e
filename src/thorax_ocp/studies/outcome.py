"""What every study gives: the `StudyOutcome` (its result document and the solver results behind it),
and the blocks of result documents that several study kinds share: an orbit's mapping, complex
numbers as pairs, the provenance (versions, mesh, times), the orbit problem file of a tuned or
fitted model (docs/problem-files.md).
"""
from __future__ import annotations

import platform
import time
from dataclasses import dataclass, field
from importlib import metadata

import casadi as ca
import numpy as np

from thorax_ocp.calibration.fit import FitResult
from thorax_ocp.continuation.branch import SweepResult
from thorax_ocp.design.types import CodesignResult
from thorax_ocp.kernels import build_cache, machine_code
from thorax_ocp.model.four_bar import DriveAnalysis
from thorax_ocp.model.metrics import result_metrics
from thorax_ocp.orbit import drive
from thorax_ocp.orbit.results import OrbitResult
from thorax_ocp.orbit.solver import OrbitSolver
from thorax_ocp.orbit.startup import Startup
from thorax_ocp.problem import model_values
from thorax_ocp.problem.schema import ProblemSpec, parse_problem

RESULT_FORMAT = "thorax-ocp-result/1"


PLOT_SAMPLES = 2001      # figures resolve the lock's pitch ringing


@dataclass(frozen=True)
class StudyOutcome:
    """What a study gives: its result document and the solver results behind it (those of its kind;
    the others None). A solver failure is an outcome with `success` False."""

    success: bool
    """Whether the study succeeded (the result file's `status.success`)."""
    document: dict
    """The result file as a mapping (docs/problem-files.md lists every key)."""
    orbit: OrbitResult | None = None
    """orbit: the periodic steady state."""
    plot_samples: dict = field(default_factory=dict, repr=False)
    """orbit: dense samples of one cycle for the Fig. 2 figure (t, theta_f, theta_r, theta_e, lift_N)."""
    sweep: SweepResult | None = None
    """sweep: the branch, its special points and the bench sweeps."""
    codesign: CodesignResult | None = None
    """codesign: the optimum design and its orbits."""
    spec_document: dict | None = None
    """codesign: the tuned mechanism as a problem file (`<name>.spec.yaml`)."""
    robust_spec_document: dict | None = None
    """codesign with `study.tolerances.robust_band_pct`: the robust optimum as a problem file."""
    fit: FitResult | None = None
    """fit: estimates, their statistics and the orbits at the estimate."""
    fitted_document: dict | None = None
    """fit: the model with the estimates as a problem file (`<name>.fitted.yaml`)."""
    table: object | None = None
    """ensemble: one row a sample, failures included (a pyarrow Table)."""
    drive: DriveAnalysis | None = None
    """drive: the synthesized linkage's kinematics."""

    @property
    def status(self) -> str:
        """The result file's `status.code` (e.g. verified, complete, optimal, converged)."""
        return self.document["status"]["code"]

    @property
    def message(self) -> str:
        """The result file's `status.message`: what happened, and what to do where it failed."""
        return self.document["status"]["message"]


def orbit_block(result: OrbitResult, samples: dict | None, startup: Startup | None = None,
                drive: dict | None = None) -> dict:
    """The `orbit` mapping of a result file (without `samples` if None; `startup: null` without a
    start-up march; `drive`: its crank torque and motor, `drive_of`)."""
    metrics = result_metrics(result.metrics)
    metrics["floquet_multipliers"] = complex_pairs(result.floquet_multipliers)
    metrics["stable"] = result.stable
    metrics["periodicity_residual"] = result.periodicity_residual
    return {
        "frequency_hz": result.frequency_hz,
        "initial_state": [float(v) for v in result.initial_state],
        "metrics": metrics,
        "verification": {
            "status": result.status,
            "energy_balance_error": result.energy_balance_error,
            "intervals": int(result.orbit.widths.size),     # the mesh it verified on (it refines itself)
        },
        **({} if samples is None else {"samples": {k: np.asarray(v, dtype=float).tolist()
                                                   for k, v in samples.items() if k != "theta_e"}}),
        "startup": None if startup is None else startup.block(),
        **({} if drive is None else {"drive": drive}),
    }


def drive_of(spec: ProblemSpec, solver: OrbitSolver, result: OrbitResult) -> dict | None:
    """An orbit's crank torque, power and motor operating point under a four-bar drive (`orbit.drive`)."""
    return drive.drive_of(solver, result, model_values.drive_train(spec))


def drive_samples(spec: ProblemSpec, solver: OrbitSolver, result: OrbitResult, count: int) -> dict:
    """The crank torque (and the motor current) at `count` phases, for the figure (`orbit.drive`)."""
    return drive.drive_samples(solver, result, model_values.drive_train(spec), count)


def complex_pairs(values) -> list[list[float]]:
    """Complex numbers as [re, im] pairs (docs/problem-files.md floquet_multipliers)."""
    return [[float(z.real), float(z.imag)] for z in values]


@dataclass(frozen=True)
class Clock:
    """When a study started: the wall clock and the time this process had waited for the C compiler."""

    wall: float = field(default_factory=time.perf_counter)
    compiling: float = field(default_factory=build_cache.waited)

    def times(self, build_time: float) -> dict:
        """The provenance's times since the start (the solver's build, the compiler's waits within
        the build or later: once per machine and model structure, and the wall time), the kernels
        that ran and the date."""
        return {"build_time_s": build_time, "compile_time_s": build_cache.waited() - self.compiling,
                "kernels": machine_code.kernels(), "wall_time_s": time.perf_counter() - self.wall,
                "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}


def provenance(solver: OrbitSolver, result: OrbitResult, clock: Clock) -> dict:
    return {
        **versions(),
        # the mesh the orbit verified on (finer than the problem's where it refined itself)
        "mesh": {"intervals": int(result.orbit.widths.size), "degree": solver.mesh.degree,
                 "scheme": solver.mesh.scheme, "widths": result.solver["mesh"],
                 "smallest_interval": float(result.orbit.widths.min()),
                 "largest_interval": float(result.orbit.widths.max())},
        "solver": dict(result.solver),
        "integrator": {"name": "cvodes", "tolerance": solver.verification.integrator_tolerance},
        **clock.times(solver.build_time),
    }


def versions() -> dict:
    """The versions of thorax_ocp, CasADi, numpy and Python, for a result's provenance."""
    return {"thorax_ocp": metadata.version("thorax-ocp"), "casadi": ca.__version__,
            "numpy": np.__version__, "python": platform.python_version()}


def orbit_problem(data: dict, name: str, description: str, study: dict, **extra) -> dict:
    """A problem file of the model in `data` (a problem as a dict, its discretization and verification
    kept) with the given name, description and orbit study; checked to load back as a problem file."""
    problem = {"format": data["format"], "name": name, "description": description, "model": data["model"],
               "discretization": data["discretization"], "verification": data["verification"], "study": study,
               **extra}
    parse_problem(problem)
    return problem
