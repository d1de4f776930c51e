"""Benchmark: does `thorax-ocp solve` find the right steady state of random wings, or say it failed?

Random full-model designs spread around the reference values of docs/model.md §8 (the ranges are
`RANGES` below), `--designs` of each lock form: design i of `stop` and design i of `paper` are the
same wing, drawn from numpy's default_rng((seed, i)). Each is written as a problem file (study
kind orbit, no discretization block: the default settings) and solved by the real command,
`thorax-ocp solve <file> --out <dir>`, one subprocess after another, with one fresh kernel cache
(THORAX_OCP_CACHE) for the whole run and the default build policy: the first design of each model
structure pays its compile. Each solve is timed from start to exit (median_first_s).

The reference is the independent model of tests/independent_model.py: its own equations from
docs/model.md, marched with IDAS from rest until one cycle changes the scaled state by less than
1e-8 (at most `--max-cycles` cycles), the §6 metrics of the steady cycle from its quadratures.
The marches run first, `--jobs` at a time, before any timed solve.

Classification (`classify`):
  right           status.success and the result agrees with the reference: stroke amplitude
                  within 0.2 deg, mean lift and aero power within 0.5 % (relative), and stable
                  (orbit.metrics.stable; the reference steady state attracts). If the reference
                  reaches no period-1 steady state, right only if the result says start-up
                  reaches none (orbit.startup.attracting false).
  honest_failure  status.success false: the tool says it failed (also: no result file at all).
  wrong           status.success true but disagreeing.
Each wrong design with an orbit is then diagnosed by marching the independent model from the
tool's x(0): it stays there (a second stable steady state that start-up from rest does not
reach), returns to the start-up steady state (the tool's metrics are inaccurate), or neither.

Each design's line and each lock form's count say how the tool solved its orbit (the result's
provenance.solver.method: newton or ipopt on the collocation equations, or shooting on the CVODES
cycle map).

Run: python benchmarks/bench_robustness.py [--designs 30] [--seed 1] [--only stop|paper]
                                           [--report PATH] [--keep DIR] [--jobs 2]
Last line: bench_robustness: designs=<n> right=<r> honest_failures=<h> wrong=<w>
           right_paper_lock=<p>/<q> median_first_s=<x>
"""
from __future__ import annotations

import argparse
import collections
import json
import math
import multiprocessing
import os
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
import independent_model  # noqa: E402  (tests/independent_model.py)

COMMAND = [str(Path(sys.executable).with_name("thorax-ocp"))]
LOCK_FORMS = ("stop", "paper")
#: where the random designs spread (uniform in each range unless stated), around docs/model.md §8
RANGES = {
    "span_m": (0.10, 0.16),
    "chord_shape": ("rectangular", "elliptic", "table"),     # equally likely
    "chord_m": (0.015, 0.025),           # mean chord c; elliptic: root 1.3 c; table: see taper
    "table_taper": (0.4, 0.8),           # table r = (0, 0.2 R, R), c = (0.8, 1, taper) x root, mean c
    "elements": (6, 20),                 # integers, both ends included
    "normal_coefficient": independent_model.LAWS,
    "wing_mass_g": (0.20, 0.35),         # J_z = m R^2 / 3
    "membrane_mass_g": (0.07, 0.13),     # J_y = m c^2 / 3, J_yz = m (R/2)(c/2)
    "inertia_spread": (0.8, 1.2),        # each of J_z, J_y, J_yz times its own factor; J_x = J_z + J_y
    "flap_K1_N_m_per_rad": (0.005, 0.012),
    "flap_K2_N_m_per_rad3": (0.0, 0.003),
    "rotation_K1_N_m_per_rad": (0.3e-4, 3e-4),
    "rotation_K2_N_m_per_rad3": (0.0, 1e-4),
    "rotation_K3_N_m_per_rad": (0.1, 0.4),
    "damping_N_m_s_per_rad": (1e-7, 4e-7),
    "alpha_star_deg": (15.0, 35.0),
    "pterostigma_share": 0.5,            # probability that a design has one
    "pterostigma_mass_g": (0.02, 0.08),
    "pterostigma_span_fraction": (0.8, 1.0),     # of R
    "pterostigma_chord_fraction": (0.0, 0.3),    # of c
    "amplitude_deg": (20.0, 35.0),
    "frequency_ratio": (0.8, 1.15),      # f = ratio sqrt(K_f1 / J_flap) / 2 pi, J_flap with pterostigma
}
#: agreement with the reference
TOLERANCES = {"stroke_amplitude_deg": 0.2, "mean_lift_rel": 5e-3, "aero_power_rel": 5e-3}
GRAM = 1e-3


def _round(x: float, digits: int = 5) -> float:
    return float(f"{x:.{digits}g}")


def design(seed: int, index: int, lock_form: str) -> dict:
    """The problem file of design `index` (the same wing for both lock forms)."""
    rng = np.random.default_rng((seed, index))
    u = lambda key: float(rng.uniform(*RANGES[key]))      # noqa: E731
    R, c = _round(u("span_m")), _round(u("chord_m"))
    shape = RANGES["chord_shape"][int(rng.integers(3))]
    if shape == "rectangular":
        chord = c
    elif shape == "elliptic":
        chord = {"shape": "elliptic", "root": _round(1.3 * c)}
    else:
        taper = u("table_taper")
        root = c / (0.2 * 0.9 + 0.8 * (1 + taper) / 2)
        chord = {"r": [0.0, _round(0.2 * R), R], "c": [_round(0.8 * root), _round(root), _round(taper * root)]}
    elements = int(rng.integers(RANGES["elements"][0], RANGES["elements"][1] + 1))
    law = RANGES["normal_coefficient"][int(rng.integers(len(RANGES["normal_coefficient"])))]
    m_wing, m_membrane = u("wing_mass_g") * GRAM, u("membrane_mass_g") * GRAM
    Jz = _round(m_wing * R ** 2 / 3 * u("inertia_spread"))
    Jy = _round(m_membrane * c ** 2 / 3 * u("inertia_spread"))
    Jyz = _round(m_membrane * (R / 2) * (c / 2) * u("inertia_spread"))
    wing = {"span": R, "chord": chord, "elements": elements,
            "inertia": {"Jx": _round(Jz + Jy), "Jy": Jy, "Jz": Jz, "Jyz": Jyz}}
    has_pterostigma = rng.uniform() < RANGES["pterostigma_share"]
    pterostigma = {"mass": _round(u("pterostigma_mass_g") * GRAM),
                   "span_position": _round(u("pterostigma_span_fraction") * R),
                   "chord_position": _round(u("pterostigma_chord_fraction") * c)}
    if has_pterostigma:
        wing["pterostigma"] = pterostigma
    model = {
        "type": "full",
        "wing": wing,
        "flap_spring": {"K1": _round(u("flap_K1_N_m_per_rad")), "K2": _round(u("flap_K2_N_m_per_rad3"))},
        "rotation_spring": {"K1": _round(u("rotation_K1_N_m_per_rad")), "K2": _round(u("rotation_K2_N_m_per_rad3")),
                            "K3": _round(u("rotation_K3_N_m_per_rad")), "lock_form": lock_form,
                            "damping": _round(u("damping_N_m_s_per_rad"))},
        "alpha_star_deg": _round(u("alpha_star_deg"), 4),
        "aero": {"normal_coefficient": law},
        "excitation": {"amplitude_deg": _round(u("amplitude_deg"), 4), "frequency_hz": 1.0},
    }
    ratio = u("frequency_ratio")
    J_flap = independent_model.Design.from_model(model).flap_inertia()
    model["excitation"]["frequency_hz"] = _round(ratio * math.sqrt(model["flap_spring"]["K1"] / J_flap) / (2 * math.pi))
    return {"format": "thorax-ocp/1", "name": f"robust_{lock_form}_{index:03d}",
            "description": f"bench_robustness design {index} (seed {seed}), frequency ratio {ratio:.3f}",
            "model": model, "study": {"kind": "orbit"}}


def reference(job: tuple[dict, int]) -> dict:
    """The independent march of one problem (run in a worker process)."""
    problem, max_cycles = job
    try:
        return independent_model.march_from_rest(problem["model"], max_cycles=max_cycles).as_dict()
    except Exception as error:          # reported, never fatal for the benchmark
        return {"converged": False, "period": None, "failed": True, "message": f"reference failed: {error!r}"}


def from_tool_state(job: tuple[dict, list, int]) -> dict:
    """The independent march from the tool's x(0) (a worker process): is its orbit an attractor?"""
    problem, x0, max_cycles = job
    try:
        return independent_model.march(problem["model"], x0, max_cycles=max_cycles).as_dict()
    except Exception as error:
        return {"converged": False, "period": None, "failed": True, "message": f"march failed: {error!r}"}


def agrees(metrics: dict, ref: dict) -> bool:
    return (abs(metrics["stroke_amplitude_deg"] - ref["stroke_amplitude_deg"]) <= TOLERANCES["stroke_amplitude_deg"]
            and _relative(metrics["mean_lift_N"], ref["mean_lift_N"]) <= TOLERANCES["mean_lift_rel"]
            and _relative(metrics["aero_power_W"], ref["aero_power_W"]) <= TOLERANCES["aero_power_rel"])


def diagnosis(item: dict, march: dict) -> str:
    """Where the independent model goes from the tool's x(0), for a wrong design."""
    metrics = item["tool"]["result"]["orbit"]["metrics"]
    ref = item["reference"]
    if not march.get("converged"):
        return f"from the tool's x(0) the reference reaches no period-1 steady state: {march['message']}"
    found = (f"(from the tool's x(0) the reference settles at {march['stroke_amplitude_deg']:.2f} deg, "
             f"{march['mean_lift_gf']:.3f} gf, {march['aero_power_W']:.4f} W, |mu| {march['max_multiplier']:.2f}, "
             f"after {march['cycles']} cycles)")
    if agrees(metrics, march) and not (ref.get("converged") and agrees(march, ref)):
        return "the tool's orbit is a second stable steady state of the model; start-up from rest reaches another " + found
    if ref.get("converged") and agrees(march, ref):
        return "the tool's orbit is the start-up steady state, its metrics inaccurate " + found
    return "the tool's orbit is not a steady state of the model " + found


def solve(problem_path: Path, out: Path, env: dict, timeout: float) -> dict:
    start = time.perf_counter()
    try:
        done = subprocess.run([*COMMAND, "solve", str(problem_path), "--out", str(out)], env=env,
                              capture_output=True, text=True, timeout=timeout)
        code, stderr = done.returncode, done.stderr
    except subprocess.TimeoutExpired as expired:
        code, stderr = None, f"timed out after {timeout:.0f} s; {expired.stderr or ''}"
    wall = time.perf_counter() - start
    path = out / f"{problem_path.stem}.yaml"
    result = yaml.safe_load(path.read_text()) if code is not None and path.exists() else None
    return {"exit": code, "wall_s": wall, "result": result, "stderr_tail": (stderr or "").strip()[-2000:]}


def _relative(a: float, b: float) -> float:
    return abs(a - b) / max(abs(b), 1e-300)


def classify(ref: dict, run: dict) -> tuple[str, list[str]]:
    """(class, reasons) of one design; see the module docstring."""
    result = run["result"]
    if result is None:
        return "honest_failure", [f"no result file (exit {run['exit']})"]
    if not result["status"]["success"]:
        return "honest_failure", []
    orbit = result.get("orbit") or {}
    attracting = (orbit.get("startup") or {}).get("attracting")
    if ref.get("failed"):
        return "wrong", ["the reference march failed; the tool reports success"]
    if not ref["converged"]:
        if attracting is False:
            return "right", []
        return "wrong", ["the reference reaches no period-1 steady state, the tool reports one"
                         + ("" if attracting is None else " and says start-up reaches it")]
    metrics = orbit.get("metrics") or {}
    reasons = []
    d_theta = abs(metrics["stroke_amplitude_deg"] - ref["stroke_amplitude_deg"])
    if not d_theta <= TOLERANCES["stroke_amplitude_deg"]:
        reasons.append(f"stroke amplitude off by {d_theta:.3f} deg")
    for key, tol, label in (("mean_lift_N", TOLERANCES["mean_lift_rel"], "mean lift"),
                            ("aero_power_W", TOLERANCES["aero_power_rel"], "aero power")):
        rel = _relative(metrics[key], ref[key])
        if not rel <= tol:
            reasons.append(f"{label} off by {100 * rel:.2f} %")
    if not metrics.get("stable"):
        reasons.append("the tool's orbit is not stable; the reference attracts")
    if attracting is False:
        reasons.append("the tool says start-up reaches no period-1 orbit; the reference does")
    return ("right" if not reasons else "wrong"), reasons


def method_of(run: dict) -> str:
    """How the tool solved the orbit (its result's provenance.solver.method), or '-'."""
    return str((((run["result"] or {}).get("provenance") or {}).get("solver") or {}).get("method", "-"))


def key_parameters(problem: dict) -> str:
    m = problem["model"]
    w, chord = m["wing"], m["wing"]["chord"]
    shape = "rect" if not isinstance(chord, dict) else ("ellip" if "shape" in chord else "table")
    pt = w.get("pterostigma")
    return (f"R={w['span']:.3f} {shape:5s} N={w['elements']:2d} {m['aero']['normal_coefficient']:13s} "
            f"pt={'%.3fg' % (pt['mass'] / GRAM) if pt else '  -   '} a*={m['alpha_star_deg']:4.1f} "
            f"Te={m['excitation']['amplitude_deg']:4.1f} f={m['excitation']['frequency_hz']:6.2f}Hz "
            f"K3={m['rotation_spring']['K3']:.3f}")


def _numbers(theta, lift_gf, power) -> str:
    if theta is None or not math.isfinite(theta):
        return "      -                   "
    return f"{theta:6.2f}deg {lift_gf:6.3f}gf {power:7.4f}W"


def line(item: dict) -> str:
    ref, run = item["reference"], item["tool"]
    if ref.get("converged"):
        ref_text = (f"ref {_numbers(ref['stroke_amplitude_deg'], ref['mean_lift_gf'], ref['aero_power_W'])} "
                    f"{ref['cycles']:4d}cyc |mu|{ref['max_multiplier']:.2f}")
    else:
        ref_text = f"ref none: {ref.get('message', '')[:60]}"
    result = run["result"]
    if result is not None:
        metrics = (result.get("orbit") or {}).get("metrics") or {}
        tool_text = (f"tool {_numbers(metrics.get('stroke_amplitude_deg'), metrics.get('mean_lift_gf'), metrics.get('aero_power_W'))}"
                     f" {'stable' if metrics.get('stable') else 'UNSTABLE' if metrics else '-'}")
        status = f"{result['status'].get('code')}: {result['status'].get('message', '')}"
    else:
        tool_text, status = "tool -", f"exit {run['exit']}: {run['stderr_tail'].splitlines()[-1:] or ''}"
    status = " ".join(str(status).split())
    reasons = f" [{'; '.join(item['reasons'])}]" if item["reasons"] else ""
    return (f"{item['index']:3d} {item['lock_form']:5s} {key_parameters(item['problem'])} | {item['class']:14s} | "
            f"{ref_text} | {tool_text} {run['wall_s']:5.2f}s by {method_of(run)} | {status[:90]}{reasons}")


def summary_of_result(result: dict | None) -> dict | None:
    """What the report keeps of a result file: all but the samples and the echoed problem."""
    if result is None:
        return None
    keep = {k: v for k, v in result.items() if k not in ("problem", "orbit")}
    if result.get("orbit"):
        keep["orbit"] = {k: v for k, v in result["orbit"].items() if k != "samples"}
    return keep


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--designs", type=int, default=30, help="designs per lock form")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--only", choices=LOCK_FORMS)
    parser.add_argument("--report", type=Path, help="JSON report of every design")
    parser.add_argument("--keep", type=Path, help="directory for the problem files of the failing designs")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="reference marches at a time")
    parser.add_argument("--max-cycles", type=int, default=3000, help="reference march cycles at most")
    parser.add_argument("--timeout", type=float, default=900.0, help="seconds per solve")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    forms = (args.only,) if args.only else LOCK_FORMS
    problems = [(i, form, design(args.seed, i, form)) for form in forms for i in range(args.designs)]

    t0 = time.perf_counter()
    jobs = [(problem, args.max_cycles) for _, _, problem in problems]
    with ProcessPoolExecutor(max_workers=max(1, args.jobs), mp_context=multiprocessing.get_context("spawn")) as pool:
        references = list(pool.map(reference, jobs))
    march_s = time.perf_counter() - t0
    print(f"reference marches: {len(references)} in {march_s:.1f} s ({args.jobs} at a time), "
          f"{sum(bool(r.get('converged')) for r in references)} reach a period-1 steady state", flush=True)

    items = []
    with tempfile.TemporaryDirectory() as scratch:
        scratch = Path(scratch)
        env = {**os.environ, "THORAX_OCP_CACHE": str(scratch / "cache")}
        env.pop("THORAX_OCP_BUILD", None)
        for (index, form, problem), ref in zip(problems, references):
            path = scratch / "problems" / f"{problem['name']}.yaml"
            path.parent.mkdir(exist_ok=True)
            path.write_text(yaml.safe_dump(problem, sort_keys=False))
            run = solve(path, scratch / "results", env, args.timeout)
            kind, reasons = classify(ref, run)
            item = {"index": index, "lock_form": form, "problem": problem, "reference": ref, "tool": run,
                    "class": kind, "reasons": reasons}
            print(line(item), flush=True)
            items.append(item)
    suspects = [item for item in items if item["class"] == "wrong"
                and ((item["tool"]["result"] or {}).get("orbit") or {}).get("initial_state")]
    if suspects:
        jobs = [(item["problem"], item["tool"]["result"]["orbit"]["initial_state"], args.max_cycles)
                for item in suspects]
        with ProcessPoolExecutor(max_workers=max(1, args.jobs), mp_context=multiprocessing.get_context("spawn")) as pool:
            for item, march in zip(suspects, pool.map(from_tool_state, jobs)):
                item["from_tool_state"] = march
                item["diagnosis"] = diagnosis(item, march)
                print(f"{item['index']:3d} {item['lock_form']:5s} wrong: {item['diagnosis']}", flush=True)
    total_s = time.perf_counter() - started

    count = {k: sum(item["class"] == k for item in items) for k in ("right", "honest_failure", "wrong")}
    paper = [item for item in items if item["lock_form"] == "paper"]
    right_paper = sum(item["class"] == "right" for item in paper)
    median_first = statistics.median(item["tool"]["wall_s"] for item in items)
    for form in forms:
        mine = [item for item in items if item["lock_form"] == form]
        methods = collections.Counter(method_of(item["tool"]) for item in mine)
        print(f"{form}: " + ", ".join(f"{k} {sum(item['class'] == k for item in mine)}" for k in count)
              + f" of {len(mine)}; solved by " + ", ".join(f"{m} {n}" for m, n in sorted(methods.items())))
    print(f"wall time {total_s:.1f} s (reference marches {march_s:.1f} s, solves "
          f"{sum(item['tool']['wall_s'] for item in items):.1f} s)")
    failing = [item for item in items if item["class"] != "right"]
    if args.keep and failing:
        args.keep.mkdir(parents=True, exist_ok=True)
        for item in failing:
            (args.keep / f"{item['problem']['name']}.yaml").write_text(yaml.safe_dump(item["problem"], sort_keys=False))
    if args.report:
        report = {"seed": args.seed, "designs_per_lock_form": args.designs, "lock_forms": list(forms),
                  "ranges": RANGES, "tolerances": TOLERANCES, "max_cycles": args.max_cycles,
                  "counts": count, "right_paper_lock": [right_paper, len(paper)], "median_first_s": median_first,
                  "wall_s": total_s, "march_s": march_s,
                  "designs": [{**item, "tool": {**item["tool"], "result": summary_of_result(item["tool"]["result"])}}
                              for item in items]}
        args.report.parent.mkdir(parents=True, exist_ok=True)
        args.report.write_text(json.dumps(report, indent=1, default=str))
    print(f"bench_robustness: designs={len(items)} right={count['right']} honest_failures={count['honest_failure']} "
          f"wrong={count['wrong']} right_paper_lock={right_paper}/{len(paper)} median_first_s={median_first:.3f}")


if __name__ == "__main__":
    main()
