"""Benchmark of study `ensemble` (issue 22): 1000 orbit samples of tolerance_case_a's plan on a
2-worker LocalCluster against two serial loops on one core, in the same run.

* ensemble: the real command, `thorax-ocp solve <problem> --out <tmp> --no-plot`, on
  problems/tolerance_case_a.yaml with `samples: 1000` (the shipped plan's first 1000 samples: sample i
  draws from default_rng([i, seed])). `ensemble_s` runs from the command's start to the result and the
  table written: the interpreter's start, the cluster's, the workers' solvers and nominal orbits
  included.
* serial (cold): each variant as its own orbit problem, one after another in this process on one
  core (THORAX_OCP_THREADS=1): its solver built, its orbit solved from the problem alone and verified
  (`orbit_inputs.build_solver`, `OrbitSolver.solve`). The kernel cache is warm for both.
* serial warm: one `ensemble.SampleSolver` in this process on one core, over the same chunks in the
  same order, warm-starting as the workers do.
* The samples' cycle metrics (COMPARED) against the cold loop's, relative; the Floquet modulus and
  alpha at mid-stroke are reported apart (their resolution: the variational equations' tolerance and
  the dense sampling of the cycle).
* The scheduler's overhead per task: TINY_TASKS tasks that do nothing, on the same kind of cluster.
  With `--scaling`, the ensemble also runs on 1 worker (through the API).

With `--lock paper` the same plan runs on the paper's lock form (`lock_form: paper`, every orbit shot on
the CVODES cycle map), `--samples` 200 by default. A cold paper-lock orbit takes seconds, so the cold
loop solves every `--cold-every`-th sample only (10 by default there, 1 on the stop lock); serial_s is
its mean time a sample times the samples, and the metrics are compared on those samples.

Run: python benchmarks/bench_ensemble.py [--samples N] [--scaling] [--lock stop|paper] [--cold-every K]
Last line: bench_ensemble: [lock=paper ]samples=<n> succeeded=<s> workers=<w> ensemble_s=<x> serial_s=<y>
serial_warm_s=<v> speedup=<r> per_sample_ms=<z> lost=<k>
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ["THORAX_OCP_THREADS"] = "1"          # the serial loops on one core
os.environ.setdefault("THORAX_OCP_BUILD", "wait")

import pyarrow.parquet as pq  # noqa: E402
import yaml  # noqa: E402

from thorax_ocp.ensembles import inputs as ensemble_inputs
from thorax_ocp.ensembles.samples import SampleSolver, chunks, orbit_metrics  # noqa: E402
from thorax_ocp.orbit import inputs as orbit_inputs
from thorax_ocp.problem import model_values
from thorax_ocp.problem.schema import parse_problem  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
PROBLEM = ROOT / "problems" / "tolerance_case_a.yaml"
COMPARED = ("stroke_amplitude_deg", "rotation_amplitude_deg", "mean_lift_gf", "mean_drag_N", "lift_to_drag",
            "aero_power_W", "input_power_W", "flip_phase_deg")
APART = ("max_floquet_modulus", "alpha_midstroke_deg")
AGREEMENT = 1e-4
TINY_TASKS = 5000


def noop(i):
    return i


def scheduler_overhead() -> float:
    """Seconds per task of TINY_TASKS tasks that do nothing, on a 2-worker local cluster."""
    from distributed import wait

    from thorax_ocp.ensembles.cluster import connect
    with connect(None, 2) as client:
        client.gather(client.map(noop, range(100)))          # warm
        t0 = time.perf_counter()
        futures = client.map(noop, range(TINY_TASKS), pure=False)
        wait(futures)
        return (time.perf_counter() - t0) / TINY_TASKS


def main() -> None:
    args = argparse.ArgumentParser()
    args.add_argument("--samples", type=int)
    args.add_argument("--scaling", action="store_true", help="also run the ensemble on 1 worker")
    args.add_argument("--lock", choices=("stop", "paper"), default="stop")
    args.add_argument("--cold-every", type=int, help="the cold loop solves every K-th sample")
    opts = args.parse_args()
    paper = opts.lock == "paper"
    opts.samples = opts.samples or (200 if paper else 1000)
    every = opts.cold_every or (10 if paper else 1)
    data = yaml.safe_load(PROBLEM.read_text())
    data["study"]["samples"] = opts.samples
    if paper:
        data["model"]["rotation_spring"]["lock_form"] = "paper"
    data["name"] = "bench_ensemble"
    spec = parse_problem(data)

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench_ensemble.yaml"
        path.write_text(yaml.safe_dump(data, sort_keys=False))
        env = {k: v for k, v in os.environ.items() if k != "THORAX_OCP_THREADS"}
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-m", "thorax_ocp.cli", "solve", str(path), "--out", tmp,
                               "--no-plot"], capture_output=True, text=True, env=env)
        ensemble_s = time.perf_counter() - t0
        if proc.returncode != 0:
            sys.exit(f"the ensemble failed:\n{proc.stderr}")
        table = pq.read_table(Path(tmp) / "bench_ensemble.samples.parquet").to_pylist()
        block = yaml.safe_load((Path(tmp) / "bench_ensemble.yaml").read_text())["ensemble"]
    ids = [r["sample_id"] for r in table]
    by_id = {r["sample_id"]: r for r in table}
    lost = len(set(range(opts.samples)) - set(ids)) + (len(ids) - len(set(ids))) + \
        sum(r["status"] == "worker_lost" for r in table)
    print(f"ensemble: {ensemble_s:.1f} s, {block['succeeded']} of {opts.samples} solved on {block['workers']} workers, "
          f"starts {block['starts']}")

    # serial warm: one solver, the same chunks in the same order
    t0 = time.perf_counter()
    warm_solver = SampleSolver(spec)
    warm_rows = [row for chunk in chunks(opts.samples, spec.study.chunk_size) for row in warm_solver.run(chunk)]
    serial_warm_s = time.perf_counter() - t0
    print(f"serial warm: {serial_warm_s:.1f} s")

    # serial cold: each variant built, solved and verified on its own
    base = ensemble_inputs.base_problem(spec)
    t0 = time.perf_counter()
    cold, cold_ids = [], range(0, opts.samples, every)
    for i in cold_ids:
        variant = base
        for key, value in warm_solver.plan.values(i).items():
            if not key.startswith("group:"):
                variant = variant.with_updates(key, value)
        result = orbit_inputs.build_solver(variant).solve(model_values.parameter_vector(variant))
        cold.append((result.success, orbit_metrics(result)))
    serial_s = (time.perf_counter() - t0) * opts.samples / len(cold_ids)
    print(f"serial cold: {serial_s:.1f} s, {sum(ok for ok, _ in cold)} of {len(cold_ids)} solved"
          + (f" (every {every}th sample, its mean time a sample times {opts.samples})" if every > 1 else ""))

    worst = {name: 0.0 for name in COMPARED + APART}
    for row, (ok, m) in zip([by_id.get(i, {"success": False}) for i in cold_ids], cold):
        if ok and row["success"]:
            for name in worst:
                worst[name] = max(worst[name], abs(row[name] - m[name]) / max(abs(m[name]), 1e-300))
    same = all(abs(a[name] - b[name]) <= 1e-9 * max(abs(b[name]), 1e-300) for a, b in zip(table, warm_rows)
               for name in COMPARED if a["success"] and b["success"])
    print("largest relative difference from the cold loop: " + ", ".join(f"{k} {v:.1e}" for k, v in worst.items()))
    print(f"cycle metrics within {AGREEMENT:g} of the cold loop: {max(worst[n] for n in COMPARED) <= AGREEMENT}; "
          f"the serial warm loop's rows equal the ensemble's within 1e-9: {same}")
    overhead = scheduler_overhead()
    print(f"scheduler overhead: {overhead * 1e3:.2f} ms a task ({TINY_TASKS} tasks that do nothing); "
          f"a chunk of {spec.study.chunk_size} samples costs about {1e3 * ensemble_s / opts.samples * spec.study.chunk_size:.0f} ms")
    if opts.scaling:
        from thorax_ocp.studies.ensemble_study import run_ensemble
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            run_ensemble(spec, out_dir=tmp, workers=1)
            one = time.perf_counter() - t0
        print(f"scaling: 1 worker {one:.1f} s in-process, 2 workers {ensemble_s:.1f} s by the command "
              f"({one / ensemble_s:.2f}x)")
    succeeded = int(block["succeeded"])
    cold_succeeded = sum(ok for ok, _ in cold)
    on_cold = sum(by_id.get(i, {}).get("success", False) for i in cold_ids)
    print(f"the cold loop's samples: {on_cold} solved by the ensemble, {cold_succeeded} by the cold loop")
    print(f"bench_ensemble: {'lock=paper ' if paper else ''}samples={opts.samples} succeeded={succeeded} workers={block['workers']} "
          f"ensemble_s={ensemble_s:.3f} serial_s={serial_s:.3f} serial_warm_s={serial_warm_s:.3f} "
          f"speedup={serial_s / ensemble_s:.2f} per_sample_ms={1e3 * ensemble_s / opts.samples:.2f} lost={lost}")


if __name__ == "__main__":
    main()
