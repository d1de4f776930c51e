"""Write the measurements of `problems/fit_synthetic_b.yaml` (or of `fit_paper_lock_a.yaml`): a bench
sweep by CVODES marching at a known "true" parameter set, plus seeded Gaussian noise.

    .venv/bin/python examples/make_fit_data.py [--problem fit_paper_lock_a] [--out FILE]   # default: its data file

The truth differs from the problem file's starting values (docs/model.md §8):

    model.flap_spring.K1     0.0088 N m/rad    (start 0.008)
    model.aero.force_scale   0.8               (start 1.0)
    model.alpha_star_deg     28 deg            (start 25)

At each frequency, 7 to 12.5 Hz in steps of 0.5 Hz, the march starts from the last frequency's steady
state (the first from rest) and runs until a cycle moves the state by less than 1e-7; the stroke
amplitude, mean lift and aero power of the last cycle (docs/model.md §6) get noise of standard deviation
0.5 deg, 0.05 gf and 0.004 W (numpy's default_rng(2026)), and those standard deviations are the file's
*_sd columns.

`fit_paper_lock_a` is case A with the paper's lock form, whose orbits only shooting finds: force_scale
0.9 and alpha_star_deg 27 (start 1.0 and 25), at 8.5 to 11.5 Hz in steps of 1 Hz, the same noise from
default_rng(7).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from thorax_ocp.model.metrics import GRAM_FORCE, orbit_metrics
from thorax_ocp.model.thorax import PARAM_LAYOUT, ThoraxModel
from thorax_ocp.orbit.cvodes import CycleIntegrator, march_to_steady_state
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file

ROOT = Path(__file__).resolve().parents[1]
TRUTH = {"model.flap_spring.K1": 0.0088, "model.aero.force_scale": 0.8, "model.alpha_star_deg": 28.0}
FREQUENCIES = np.arange(7.0, 12.51, 0.5)
SD = {"stroke_amplitude_deg": 0.5, "mean_lift_gf": 0.05, "aero_power_W": 0.004}
SEED = 2026
#: problem -> (what its data are of, truth, frequencies, seed)
DATASETS = {"fit_synthetic_b": ("case B", TRUTH, FREQUENCIES, SEED),
            "fit_paper_lock_a": ("case A with the paper lock", {"model.aero.force_scale": 0.9,
                                                                "model.alpha_star_deg": 27.0},
                                 np.arange(8.5, 11.51, 1.0), 7)}


def bench_sweep(spec, truth: dict, frequencies, tol: float = 1e-7) -> list[dict]:
    """The metrics (file units) of the steady states of a CVODES bench sweep up `frequencies`."""
    for path, value in truth.items():
        spec = spec.with_updates(path, value)
    model = ThoraxModel(model_values.model_structure(spec))
    integrator = CycleIntegrator(model, tol=1e-10)
    p0 = model_values.parameter_vector(spec)
    q = PARAM_LAYOUT.unpack(p0)
    z, out = np.zeros(model.nx), []
    for f in frequencies:
        q["omega_e"] = 2 * np.pi * f
        p = PARAM_LAYOUT.pack(q)
        march = march_to_steady_state(integrator, p, z, tol=tol, max_cycles=3000)
        if not march.success:
            raise RuntimeError(f"{f:g} Hz: {march.message}")
        z = march.initial_state
        phases, zs, means, _ = integrator.dense_means(z, p, 4000)
        x = model.full_state(zs, model.along("outputs", zs, phases, p), 2 * np.pi * f)
        m = orbit_metrics(phases, x, means, rho=float(q["rho"]), S_2=model.derived_values(p)["S_2"],
                          frequency_hz=float(f))
        out.append({"stroke_amplitude_deg": np.degrees(m["stroke_amplitude"]),
                    "mean_lift_gf": m["mean_lift"] / GRAM_FORCE, "aero_power_W": m["aero_power"]})
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problem", default="fit_synthetic_b", choices=sorted(DATASETS))
    parser.add_argument("--out", default=None, help="the CSV file to write (default: the problem's data file)")
    args = parser.parse_args()
    what, truth, frequencies, seed = DATASETS[args.problem]
    problem = ROOT / "problems" / f"{args.problem}.yaml"
    spec = load_problem_file(problem)
    rng = np.random.default_rng(seed)
    lines = [f"# Synthetic bench sweep of {what}: CVODES marching at " +
             ", ".join(f"{k} = {v:g}" for k, v in truth.items()) +
             f", plus Gaussian noise (seed {seed}); written by examples/make_fit_data.py",
             "frequency_hz," + ",".join(f"{c},{c}_sd" for c in SD)]
    for f, m in zip(frequencies, bench_sweep(spec, truth, frequencies)):
        cells = [f"{f:g}"]
        for c, sd in SD.items():
            cells += [f"{m[c] + sd * rng.standard_normal():.5g}", f"{sd:g}"]
        lines.append(",".join(cells))
    path = Path(args.out) if args.out else problem.parent / spec.study.data
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
