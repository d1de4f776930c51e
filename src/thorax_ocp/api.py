"""Python API: load a problem file, add custom constraints and objective terms, solve, write.

    from thorax_ocp import Problem
    problem = Problem.from_yaml("problems/codesign_case_a.yaml")
    problem.add_constraint(lambda orbit: orbit.outputs["flap_torque"], lower=-0.02, upper=0.02,
                           name="peak flap torque")
    outcome = problem.solve()
    problem.write(outcome, "results")

A fit's measurements (`study.data`) are read relative to the problem file
(`from_yaml`), or to the working directory for a `Problem` built from a spec.

A constraint or objective term is a function of the symbolic orbit of one
operating point (`thorax_ocp.OrbitSymbols`: node states, outputs at the
collocation points, cycle means, design values, all CasADi SX expressions).
Constraints and terms apply to the co-design NLP (study kind `codesign`);
`write` writes the same files as `thorax-ocp solve`.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from thorax_ocp.calibration.inputs import fit_sd
from thorax_ocp.design.types import CustomTerm, OrbitSymbols
from thorax_ocp.output.files import atomic_write_bytes, atomic_write_text, dump_yaml
from thorax_ocp.problem.fields import ProblemError
from thorax_ocp.problem.files import load_problem_file
from thorax_ocp.problem.measurements import Measurements, read_measurements
from thorax_ocp.problem.schema import ProblemSpec
from thorax_ocp.studies.codesign_study import run_codesign
from thorax_ocp.studies.fit_study import fit_responses
from thorax_ocp.studies.outcome import StudyOutcome
from thorax_ocp.studies.progress import REPORTING_KINDS, ProgressReport
from thorax_ocp.studies.run import run_problem

SPEC_HEADER = ("# Mechanism spec written by thorax-ocp (study codesign): a problem file with the tuned\n"
               "# parameters; `mechanism` holds what a builder needs (stiffness laws, deflection ranges,\n"
               "# peak torques and energies, inertia targets). Solve it: thorax-ocp solve <this file>\n")
FITTED_HEADER = ("# Fitted model written by thorax-ocp (study fit): the problem's model with the estimated\n"
                 "# parameters, as an orbit problem; sweeps and co-designs can start from it.\n"
                 "# Solve it: thorax-ocp solve <this file>\n")


def load_data(spec: ProblemSpec, directory: str | os.PathLike = ".") -> Measurements | None:
    """A fit's measurements (`study.data` relative to `directory`), checked against the study (raises
    `ProblemError` naming the line and column); None for the other studies."""
    if spec.study.kind != "fit":
        return None
    data = read_measurements(Path(directory) / spec.study.data)
    fit_sd(spec, data)
    return data


@dataclass
class Problem:
    """A validated problem plus the custom terms added from Python."""

    spec: ProblemSpec
    custom: list[CustomTerm] = field(default_factory=list)
    data: Measurements | None = None        # a fit's measurements (default: read when solved)

    @classmethod
    def from_yaml(cls, path: str | os.PathLike) -> "Problem":
        """Read and validate a problem file, and a fit's data file beside it (raises `ProblemError`
        naming the key path, or the data file's line and column)."""
        spec = load_problem_file(path)
        return cls(spec, data=load_data(spec, Path(path).parent))

    def with_updates(self, path: str, value: object) -> "Problem":
        """A copy with one key path set, e.g. `("model.excitation.frequency_hz", 9.0)`."""
        return Problem(self.spec.with_updates(path, value), list(self.custom), self.data)

    def add_constraint(self, function: Callable[[OrbitSymbols], object], lower: float = -np.inf,
                       upper: float = np.inf, name: str = "custom constraint",
                       points: tuple[int, ...] | None = None) -> "Problem":
        """Require lower <= function(orbit) <= upper (elementwise) at every operating point
        (or at `points`, indices into the study's operating points)."""
        if not (np.isfinite(lower) or np.isfinite(upper)):
            raise ProblemError([(f"add_constraint({name})", (lower, upper), "a finite lower or upper bound")])
        self._require_codesign("add_constraint")
        self.custom.append(CustomTerm(function, float(lower), float(upper), 1.0, name,
                                      None if points is None else tuple(points)))
        return self

    def add_objective_term(self, function: Callable[[OrbitSymbols], object], weight: float = 1.0,
                           name: str = "custom objective term",
                           points: tuple[int, ...] | None = None) -> "Problem":
        """Add weight * sum(function(orbit)) to the objective of every operating point (or `points`)."""
        self._require_codesign("add_objective_term")
        self.custom.append(CustomTerm(function, -np.inf, np.inf, float(weight), name,
                                      None if points is None else tuple(points)))
        return self

    def _require_codesign(self, what: str) -> None:
        if self.spec.study.kind != "codesign":
            raise ProblemError([("study.kind", self.spec.study.kind,
                                 f"codesign ({what} acts on the co-design NLP)")])

    def solve(self, progress: Callable | str | None = "auto", out_dir: str | os.PathLike | None = None,
              scheduler: str | None = None, resume: bool = False, workers: int | None = None) -> StudyOutcome:
        """Run the study; a solver failure is an outcome with success False, not an exception.
        `progress`: "auto" reports as `thorax-ocp solve` does (a bar on a terminal, the logger
        `thorax_ocp.progress` otherwise), a callable `progress(phase, done, total)` is called instead,
        None reports nothing. An ensemble writes its table's parts to `out_dir` (default the working
        directory) as chunks complete, on the Dask cluster at `scheduler` (default study.scheduler,
        or a local cluster of `workers` processes); `resume` skips the chunks already written there."""
        if progress == "auto":
            if self.spec.study.kind not in REPORTING_KINDS:
                return self.solve(None, out_dir, scheduler, resume, workers)
            with ProgressReport(self.spec.name) as report:
                return self.solve(report, out_dir, scheduler, resume, workers)
        if self.spec.study.kind == "ensemble":
            from thorax_ocp.studies.ensemble_study import run_ensemble
            return run_ensemble(self.spec, progress, out_dir, scheduler, resume, workers)
        if self.spec.study.kind == "codesign":
            outcome = run_codesign(self.spec, progress, self.custom)
            tolerances = self.spec.study.tolerances
            if tolerances is not None and outcome.spec_document is not None:
                from thorax_ocp.studies.tolerance_study import with_robust, with_tolerances
                outcome = with_tolerances(self.spec, outcome, out_dir, workers)
                if tolerances.robust_band_pct is not None:
                    outcome = with_robust(self.spec, outcome, out_dir, workers, self.custom)
            return outcome
        data = self.data if self.data is not None else load_data(self.spec)
        return run_problem(self.spec, progress, data)

    def write(self, outcome: StudyOutcome, out_dir: str | os.PathLike = "results", plot: bool = True) -> list[Path]:
        """Write `<name>.yaml` (and `<name>.spec.yaml` or `<name>.fitted.yaml`, figures) as `thorax-ocp solve`
        does (a fit's figure sweeps its initial and fitted models first)."""
        out = Path(out_dir)
        name = self.spec.name
        written = [out / f"{name}.yaml"]
        atomic_write_text(written[0], dump_yaml(outcome.document))
        if outcome.spec_document is not None:
            written.append(out / f"{name}.spec.yaml")
            atomic_write_text(written[-1], SPEC_HEADER + dump_yaml(outcome.spec_document))
        if outcome.robust_spec_document is not None:
            written.append(out / f"{name}.robust.spec.yaml")
            atomic_write_text(written[-1], SPEC_HEADER + dump_yaml(outcome.robust_spec_document))
        if outcome.fitted_document is not None:
            written.append(out / f"{name}.fitted.yaml")
            atomic_write_text(written[-1], FITTED_HEADER + dump_yaml(outcome.fitted_document))
        if outcome.drive is not None:
            if plot:
                from thorax_ocp.output.drive_plots import drive_figure
                written.append(out / f"{name}.png")
                atomic_write_bytes(written[-1], drive_figure(outcome.drive, f"{name}: the crank-rocker drive"))
            return written
        if outcome.table is not None:
            from thorax_ocp.studies.ensemble_study import grid_shape, write_table
            written.append(write_table(self.spec, outcome.table, out))
            if plot:
                from thorax_ocp.output.plots import ensemble_figures
                for suffix, figure in ensemble_figures(outcome.document, outcome.table, grid_shape(self.spec),
                                                       name).items():
                    written.append(out / f"{name}_{suffix}.png")
                    atomic_write_bytes(written[-1], figure)
            return written
        if plot:
            from thorax_ocp.output.plots import (
                fit_response,
                frequency_response,
                rotation_patterns,
                time_history,
                tolerance_bands,
            )
            if outcome.fit is not None:
                if outcome.fit.orbits:
                    written.append(out / f"{name}.png")
                    atomic_write_bytes(written[-1], fit_response(outcome.document, fit_responses(self.spec, outcome),
                                                                 name))
            elif outcome.sweep is not None and outcome.sweep.points:
                written.append(out / f"{name}.png")
                atomic_write_bytes(written[-1], frequency_response([outcome.document], name))
            elif outcome.plot_samples:
                written.append(out / f"{name}.png")
                atomic_write_bytes(written[-1], time_history(outcome.plot_samples, name))
            codesign = outcome.document.get("codesign", {})
            if codesign and "crank_torque_N_m" in outcome.plot_samples:
                from thorax_ocp.model.four_bar import analyse
                from thorax_ocp.output.drive_plots import drive_figure
                links = self.spec.model.excitation.links.model_dump()
                written.append(out / f"{name}_drive.png")
                atomic_write_bytes(written[-1], drive_figure(analyse(links), f"{name}: the drive of the tuned "
                                                             "mechanism", outcome.plot_samples))
            if codesign.get("patterns"):
                written.append(out / f"{name}_patterns.png")
                atomic_write_bytes(written[-1], rotation_patterns(codesign["patterns"],
                                                                  f"{name}: rotational patterns (Fig. 8)"))
            for suffix, block in (("tolerances", codesign.get("tolerances")),
                                  ("robust_tolerances", (codesign.get("robust") or {}).get("tolerances"))):
                if block and block["sensitivity_per_percent"]:
                    written.append(out / f"{name}_{suffix}.png")
                    atomic_write_bytes(written[-1], tolerance_bands(block, f"{name}: {suffix.replace('_', ' ')}"))
        return written


__all__ = ["Problem", "OrbitSymbols", "load_data"]
