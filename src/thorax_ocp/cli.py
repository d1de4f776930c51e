"""Command line `thorax-ocp` (docs/problem-files.md): solve, validate, schema, compare.

Exit status: 0 success; 1 the study ran but did not succeed (the result file
says why); 2 invalid input (the message names the key path, the value given
and what was expected; nothing is written).
"""
from __future__ import annotations

import importlib
import json
import logging
import os
import sys
from pathlib import Path

import click

from thorax_ocp.output.files import atomic_write_bytes
from thorax_ocp.output.sweep_summary import min_jump_of, summary_lines
from thorax_ocp.problem.fields import ProblemError
from thorax_ocp.problem.files import load_problem_file, load_yaml_file
from thorax_ocp.problem.schema import problem_json_schema

EXIT_OK, EXIT_FAILED, EXIT_INVALID = 0, 1, 2

def _log_to_stderr() -> None:
    """The package's progress notes (e.g. a first-use compilation) on stderr."""
    logger = logging.getLogger("thorax_ocp")
    if not logger.handlers:
        handler = logging.StreamHandler(sys.stderr)
        handler.setFormatter(logging.Formatter("  %(message)s"))
        logger.addHandler(handler)
        logger.setLevel(logging.INFO)


def _load(path: str, frequency: float | None = None, exit_invalid: bool = True):
    """The validated problem of a file, and a fit's measurements (None for other studies); on invalid
    input, print why and exit 2 (or, with exit_invalid False, return None)."""
    from thorax_ocp.api import load_data
    try:
        spec = load_problem_file(path)
        if frequency is not None:
            spec = spec.with_updates("model.excitation.frequency_hz", frequency)
        return spec, load_data(spec, Path(path).parent)
    except ProblemError as err:
        click.echo(f"{path}: invalid problem file:", err=True)
        for line in str(err).splitlines():
            click.echo(f"  {line}", err=True)
        if all(issue[0] == "<file>" for issue in err.issues):
            click.echo("Give a problem file: UTF-8 YAML text, a mapping of keys (format, name, model, ...).",
                       err=True)
        else:
            click.echo("Fix the keys above; `thorax-ocp schema --markdown` lists every key with its units.",
                       err=True)
        if exit_invalid:
            sys.exit(EXIT_INVALID)
        return None


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="thorax-ocp")
def main() -> None:
    """Steady-state cycles and design of insect-thorax flapping mechanisms."""


@main.command()
@click.argument("problems", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option("--out", "out_dir", default="results", show_default=True, type=click.Path(file_okay=False),
              help="Directory for <name>.yaml and <name>.png.")
@click.option("--frequency", type=float, default=None, help="Override model.excitation.frequency_hz (Hz).")
@click.option("--plot/--no-plot", default=True, show_default=True, help="Write the time-history figure.")
@click.option("--scheduler", default=None, metavar="ADDRESS",
              help="An ensemble on the Dask cluster of this scheduler (e.g. tcp://host:8786; default: "
                   "study.scheduler, or a local cluster).")
@click.option("--resume", is_flag=True, help="An ensemble: skip the chunks of samples already written in --out.")
def solve(problems: tuple[str, ...], out_dir: str, frequency: float | None, plot: bool, scheduler: str | None,
          resume: bool) -> None:
    """Run the study of each PROBLEM file and write its result file.

    All files are validated first: if any is invalid, the issues of every file are
    printed and nothing is written.
    """
    if frequency is not None and frequency <= 0:
        click.echo(f"--frequency: got {frequency:g}; expected a number > 0 (Hz)", err=True)
        sys.exit(EXIT_INVALID)
    loaded = [_load(path, frequency, exit_invalid=False) for path in problems]     # every file's issues
    if None in loaded:
        sys.exit(EXIT_INVALID)
    if scheduler is not None:
        try:
            loaded = [(spec.with_updates("study.scheduler", scheduler) if spec.study.kind == "ensemble" else spec, data)
                      for spec, data in loaded]
        except ProblemError as err:
            click.echo(f"--scheduler: {err}", err=True)
            sys.exit(EXIT_INVALID)
    _check_out_dir(out_dir)
    from thorax_ocp.api import Problem  # heavy imports only when solving
    from thorax_ocp.kernels.build_cache import while_waiting

    if plot:
        while_waiting(lambda: importlib.import_module("thorax_ocp.output.plots"))

    _log_to_stderr()

    failed = 0
    for spec, data in loaded:
        what = (f"{spec.study.parameter} from {spec.study.start:g} to {spec.study.stop:g}"
                if spec.study.kind == "sweep" else
                f"variables {', '.join(spec.study.variables)}" if spec.study.kind == "codesign" else
                f"{', '.join(spec.study.parameters)} to {data.count} values of {data.source}"
                if spec.study.kind == "fit" else
                f"{spec.study.method} over {', '.join([*spec.study.parameters, *spec.study.groups])}, "
                f"base {spec.study.base.kind}" if spec.study.kind == "ensemble" else
                f"{spec.model.excitation.frequency_hz:g} Hz")
        if spec.study.kind == "drive":
            click.echo(f"{spec.name}: solving drive (links {spec.study.min_link_m:g}-{spec.study.max_link_m:g} m)",
                       err=True)
        else:
            click.echo(f"{spec.name}: solving {spec.study.kind} ({spec.model.type} model, {what}, "
                       f"{spec.discretization.intervals}x{spec.discretization.degree} {spec.discretization.scheme})",
                       err=True)
        problem = Problem(spec, data=data)
        try:
            outcome = problem.solve(out_dir=out_dir, resume=resume)
        except ProblemError as err:        # an ensemble's cluster that cannot run it
            for line in str(err).splitlines():
                click.echo(f"{spec.name}: {line}", err=True)
            sys.exit(EXIT_INVALID)
        try:
            written = problem.write(outcome, out_dir, plot)
        except OSError as err:
            click.echo(f"--out {out_dir}: cannot write the result files ({err}); give a writable directory",
                       err=True)
            sys.exit(EXIT_INVALID)
        result_path = written[0]
        if outcome.spec_document is not None:
            click.echo(f"  wrote {written[1]} (the tuned mechanism; solve it as a problem file)")
        if outcome.robust_spec_document is not None:
            click.echo(f"  wrote {written[2]} (the robust mechanism; solve it as a problem file)")
        if outcome.fitted_document is not None:
            click.echo(f"  wrote {written[1]} (the fitted model; solve it as a problem file)")
        click.echo(f"{spec.name}: {'success' if outcome.success else 'FAILED'}: "
                   f"{outcome.document['status']['message']}")
        if "ensemble" in outcome.document:
            _echo_ensemble(outcome.document["ensemble"])
            click.echo(f"  wrote {written[1]} (one row a sample)")
        elif "sweep" in outcome.document:
            _echo_sweep(outcome.document)
        elif "fit" in outcome.document:
            _echo_fit(outcome.document["fit"])
        elif "codesign" in outcome.document:
            _echo_codesign(outcome.document["codesign"])
        elif outcome.orbit is not None:
            m = outcome.document["orbit"]["metrics"]
            mu = max(abs(complex(*z)) for z in m["floquet_multipliers"])
            click.echo(f"  stroke amplitude {m['stroke_amplitude_deg']:.2f} deg, mean lift {m['mean_lift_gf']:.3f} gf, "
                       f"aero power {m['aero_power_W']:.4f} W, L/D {m['lift_to_drag']:.3f}, "
                       f"flip phase {m['flip_phase_deg']:.1f} deg, "
                       f"{'stable' if m['stable'] else 'unstable'} (max |mu| {mu:.3f})")
        click.echo(f"  wrote {result_path}")
        failed += not outcome.success
    sys.exit(EXIT_FAILED if failed else EXIT_OK)


def _check_out_dir(out_dir: str) -> None:
    """Exit 2 unless `out_dir` is, or can be made as, a writable directory (checked before solving)."""
    path = Path(out_dir).absolute()
    existing = next(p for p in (path, *path.parents) if p.exists())
    if not existing.is_dir() or not os.access(existing, os.W_OK | os.X_OK):
        what = "is not a directory" if not existing.is_dir() else "is not writable"
        click.echo(f"--out {out_dir}: {existing} {what}; give a writable directory", err=True)
        sys.exit(EXIT_INVALID)


def _echo_codesign(codesign: dict) -> None:
    obj = codesign["objective"]
    click.echo(f"  objective {obj['kind']}: {obj['initial_value']:.6g} -> {obj['value']:.6g}")
    for name, v in codesign["variables"].items():
        bound = f" (at {v['at_bound']} bound)" if v["at_bound"] else ""
        click.echo(f"  {name} = {v['value']:.6g} (from {v['initial']:.6g}){bound}")
    for pt in codesign["operating_points"]:
        m = pt["metrics"]
        click.echo(f"  {pt['label']}: mean lift {m['mean_lift_gf']:.3f} gf, L/D {m['lift_to_drag']:.3f}, "
                   f"aero power {m['aero_power_W']:.4f} W, stroke {m['stroke_amplitude_deg']:.2f} deg, "
                   f"{'stable' if m['stable'] else 'unstable'}, "
                   f"{_startup_words(pt['startup'])}")
    for sens in codesign["sensitivities"]:
        click.echo(f"  active: {sens['constraint']}: d cost / d bound = {sens['d_cost_d_bound']:.4g} {sens['unit']}")
    for pat in codesign.get("patterns", []):
        click.echo(f"  pattern {pat['pattern']}: C_L {pat['lift_coefficient']:.3f}, L/D {pat['lift_to_drag']:.3f}, "
                   f"flip phase {pat['flip_phase_deg']:.1f} deg" + ("" if pat["success"] else
                   f" (orbit {pat['status']}: residual {pat['periodicity_residual']:.1e})"))
    for name, part in codesign.get("parts", {}).items():
        click.echo(f"  part {name}: {part['form']}, {'passes' if part['passes'] else 'FAILS'}: {part['message']}")
    if codesign.get("tolerances"):
        _echo_tolerances(codesign["tolerances"])
    robust = codesign.get("robust")
    if robust:
        limits = ", ".join(f"{n} {v:.4g}" for n, v in robust["constraints"].items() if n != "stable")
        click.echo(f"  robust optimum ({limits}): {'success' if robust['success'] else 'FAILED'}, "
                   f"cost {robust['cost']:.6g}")
        if robust["tolerances"]:
            _echo_tolerances(robust["tolerances"])


def _echo_tolerances(block: dict) -> None:
    if block["bands_pct"]:
        a = block["achieved"]
        bands = ", ".join(f"{part} +-{b:.3g} %" for part, b in block["bands_pct"].items())
        click.echo(f"  tolerances: {bands}; yield {a['yield']:.3f} (95 % {a['yield_ci95'][0]:.3f}-"
                   f"{a['yield_ci95'][1]:.3f}, {a['samples']} samples; asked {block['target_yield']:g})")
        return
    failing = [check for check in block["requirements"] if not check["holds"]]
    for check in failing:
        needed = ", ".join(f"{m:.3g} with bands of {b}" for b, m in check["needed_margin"].items())
        click.echo(f"  tolerances: {check['requirement']} at {check['operating_point']} cannot hold at the "
                   f"yield {block['target_yield']:g} (margin {check['margin']:.3g}); it needs a margin of {needed}")
    if not failing:
        click.echo(f"  tolerances: {block['message']}")


def _echo_ensemble(block: dict) -> None:
    lo, hi = block["yield_ci95"]
    click.echo(f"  {block['samples']} samples on {block['workers']} workers: {block['succeeded']} solved, "
               f"failures {', '.join(f'{k} {v}' for k, v in block['failures'].items() if v) or 'none'}; "
               f"yield {block['yield']:.3f} (95 % {lo:.3f}-{hi:.3f})")
    for name, entry in block["requirements"].items():
        most = f", most influential: {entry['most_influential']}" if entry.get("most_influential") else ""
        click.echo(f"  {name} {entry['limit']}: met by {entry['met']:.3f}{most}")


def _echo_fit(fit: dict) -> None:
    for path, v in fit["parameters"].items():
        spread = (f" +- {v['standard_error']:.3g}, 95 % [{v['ci95'][0]:.6g}, {v['ci95'][1]:.6g}]"
                  if v["standard_error"] is not None else " (not determined)")
        bound = f" (at {v['at_bound']} bound)" if v["at_bound"] else ""
        click.echo(f"  {path} = {v['estimate']:.6g}{spread} (from {v['initial']:.6g}){bound}")
    click.echo(f"  chi2 {fit['chi2']:.4g} on {fit['dof']} degrees of freedom (from {fit['initial_chi2']:.4g})")


def _echo_sweep(document: dict) -> None:
    for line in summary_lines(document["sweep"], min_jump_of(document)):
        click.echo(f"  {line}")


@main.command()
@click.argument("results", nargs=-1, required=True, type=click.Path(exists=True, dir_okay=False))
@click.option("--out", "out_path", required=True, type=click.Path(dir_okay=False),
              help="PNG file of the figure.")
@click.option("--title", default="", help="Figure title.")
@click.option("--columns", default=1, show_default=True, type=click.IntRange(min=1),
              help="Columns side by side: the RESULTS in order fill them in equal shares.")
def compare(results: tuple[str, ...], out_path: str, title: str, columns: int) -> None:
    """Overlay the frequency responses of sweep RESULTS files (Fig. 12 style) in one figure."""
    if len(results) % columns:
        click.echo(f"--columns {columns}: {len(results)} result files do not fill {columns} columns evenly; "
                   f"give a multiple of {columns} files", err=True)
        sys.exit(EXIT_INVALID)
    documents = []
    for path in results:
        try:
            doc = load_yaml_file(path)
        except ProblemError as err:
            doc = err
        if not isinstance(doc, dict) or "sweep" not in doc or "orbits" not in doc:
            why = f" ({str(doc).splitlines()[0]})" if isinstance(doc, ProblemError) else ""
            click.echo(f"{path}: not a sweep result file{why}; run `thorax-ocp solve` on a problem with "
                       "study kind sweep first", err=True)
            sys.exit(EXIT_INVALID)
        documents.append(doc)
    from thorax_ocp.output.plots import frequency_response
    atomic_write_bytes(Path(out_path), frequency_response(documents, title, columns))
    click.echo(f"wrote {out_path}")


@main.command()
@click.argument("problem", type=click.Path(dir_okay=False))
def validate(problem: str) -> None:
    """Check PROBLEM and print what is wrong (exit 2) or a summary (exit 0)."""
    spec, _ = _load(problem)
    click.echo(f"{problem}: valid ({spec.name}: {spec.model.type} model, study {spec.study.kind})")


@main.command()
@click.option("--markdown", is_flag=True, help="Print the reference docs/problem-files.md instead: every key "
              "of problem and result files, and the command line.")
def schema(markdown: bool) -> None:
    """Print the JSON schema of problem files (every key, its type, units and default)."""
    if markdown:
        from thorax_ocp.output.reference_page import markdown as reference
        click.echo(reference(main), nl=False)
        return
    click.echo(json.dumps(problem_json_schema(), indent=2))


if __name__ == "__main__":
    main()


def _startup_words(startup: dict | None) -> str:
    """What a `startup` block says, in words."""
    if startup is None:
        return "start-up not marched"
    if startup["attracting"]:
        return f"start-up from rest reaches it in {startup['cycles']} cycles"
    return "start-up from rest does NOT reach it"
