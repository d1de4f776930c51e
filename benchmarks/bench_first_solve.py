"""Benchmark: the first `thorax-ocp solve` of a model structure never compiled before.

With a fresh, empty kernel cache (THORAX_OCP_CACHE), three full-model structures derived
from problems/delaware_case_a.yaml (the paper's lock form, a table chord, 20 blade
elements) are solved one after the other by the real command, each timed from start to
exit with the verified result and the figure written. Then every kernel is compiled
(THORAX_OCP_BUILD=wait, untimed) and each structure is solved again from the full cache.

Checks, per structure: the first run succeeds and writes its files, no builder or
compiler outlives the command, and the metrics and Floquet multipliers of the first
run (mostly on the virtual machine) agree with those of the compiled kernels (largest
relative differences printed).

Run: python benchmarks/bench_first_solve.py
Last line: bench_first_solve: structures=<n> first_s_max=<x> first_s_median=<y> cached_s_median=<z>
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from thorax_ocp.kernels import build_cache

ROOT = Path(__file__).resolve().parents[1]
BASE = ROOT / "problems" / "delaware_case_a.yaml"
COMMAND = [str(Path(sys.executable).with_name("thorax-ocp"))]
STRUCTURES = {
    "paper_lock": {"rotation_spring": {"lock_form": "paper"}},
    "table_chord": {"wing": {"chord": {"r": [0.0, 0.13], "c": [0.022, 0.016]}}},        # tapered
    "elements_20": {"wing": {"elements": 20}},
}


def merged(base: dict, changes: dict) -> dict:
    out = dict(base)
    for key, value in changes.items():
        out[key] = merged(base[key], value) if isinstance(value, dict) and isinstance(base.get(key), dict) \
            and key != "chord" else value
    return out


def solve(problem: Path, out: Path, env: dict) -> tuple[float, dict]:
    start = time.perf_counter()
    done = subprocess.run([*COMMAND, "solve", str(problem), "--out", str(out)], env=env, capture_output=True,
                          text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"{problem.name}: exit {done.returncode}\n{done.stderr}")
    result = yaml.safe_load((out / f"{problem.stem}.yaml").read_text())
    if not (out / f"{problem.stem}.png").exists():
        raise SystemExit(f"{problem.name}: no figure written")
    return wall, result


def main() -> None:
    base = yaml.safe_load(BASE.read_text())
    with tempfile.TemporaryDirectory() as scratch:
        scratch = Path(scratch)
        cache = scratch / "cache"
        env = {**os.environ, "THORAX_OCP_CACHE": str(cache)}
        env.pop("THORAX_OCP_BUILD", None)
        problems = {}
        for name, changes in STRUCTURES.items():
            problem = merged(base, {"name": f"first_{name}", "model": changes})
            problems[name] = scratch / f"first_{name}.yaml"
            problems[name].write_text(yaml.safe_dump(problem, sort_keys=False))

        first, cached = {}, {}
        for name, path in problems.items():
            first[name] = solve(path, scratch / "first", env)
            left = build_cache.processes(cache)
            if left:
                raise SystemExit(f"{name}: processes {left} still running after the command exited")
        for name, path in problems.items():
            solve(path, scratch / "compiled", {**env, "THORAX_OCP_BUILD": "wait"})
        for name, path in problems.items():
            cached[name] = solve(path, scratch / "cached", env)

        for name in problems:
            (wall, vm), (wall_c, full) = first[name], cached[name]
            kernels = vm["provenance"]["kernels"]
            compiled = sum(how == "compiled" for how in kernels.values())
            metrics, reference = vm["orbit"]["metrics"], full["orbit"]["metrics"]
            difference = max(abs(metrics[k] - reference[k]) / max(abs(reference[k]), 1e-300)
                             for k, v in reference.items() if isinstance(v, float) and k != "periodicity_residual")
            multipliers = max(abs(complex(*a) - complex(*b)) / abs(complex(*b)) for a, b in
                              zip(metrics["floquet_multipliers"], reference["floquet_multipliers"]))
            print(f"{name}: first {wall:.2f} s ({compiled}/{len(kernels)} kernels compiled, "
                  f"{vm['status']['code']}), cached {wall_c:.2f} s "
                  f"({sum(h == 'compiled' for h in full['provenance']['kernels'].values())}/"
                  f"{len(full['provenance']['kernels'])} compiled), "
                  f"metrics differ by {difference:.1e}, Floquet multipliers by {multipliers:.1e} (relative)")
    firsts = [wall for wall, _ in first.values()]
    cacheds = [wall for wall, _ in cached.values()]
    print(f"bench_first_solve: structures={len(problems)} first_s_max={max(firsts):.3f} "
          f"first_s_median={statistics.median(firsts):.3f} cached_s_median={statistics.median(cacheds):.3f}")


if __name__ == "__main__":
    main()
