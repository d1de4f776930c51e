"""Benchmark: do `thorax-ocp solve` frequency sweeps find the jumps and bands of random hardening wings?

Random full-model designs, `--designs` of each lock form: the wing of bench_robustness.design
(its `RANGES`, numpy's default_rng((seed, index))) with a hardening flap spring: K2 = r K1, r
uniform in `HARDENING_K2_OVER_K1` (its own stream, default_rng((seed, index, 1)); drawn as a share
of K1, since the band's place in units of f0 follows K2/K1). The sweep range is `RANGE_OVER_F0`
times the linear natural frequency f0 = sqrt(K_f1 / J_flap) / 2 pi, each end rounded to `STEP`.

Each design is first swept by the independent model of tests/independent_model.py: march_sweep,
a slow bench sweep in steps of STEP = 0.25 Hz (IDAS, tol 1e-8, each frequency marched from the
previous one's last state until a cycle changes the scaled state by < 1e-6, at most 600 cycles;
the first from rest), up (ascending) and down (descending), the two in parallel (`--jobs` workers).
A design is kept when the up march drops and the down march rises by more than MIN_JUMP_DEG in one
step (the largest change; both ends of that step period-1 steady states) and the band between the
two steps' midpoints spans at least two steps; otherwise the slot is redrawn with the next sub-seed
(index + REDRAW_STRIDE, logged with its reason), at most MAX_REDRAWS times.

Each kept design is then written as a problem file of study kind `sweep` (frequency; discretization,
verification and study settings of problems/hysteresis_case_b.yaml, start/stop the design's range)
and swept by the real command, `thorax-ocp solve <file> --out <dir>`, one subprocess after another,
with one fresh kernel cache (THORAX_OCP_CACHE) for the whole run. continuation_s is that
subprocess's wall time less the one-time compile of its model structure's kernels (the result's
provenance.compile_time_s, the time it waited for the compiler in the solver's build or later: a
machine compiles them once, and a design of a new element count or chord law is a new structure); march_s the wall times of the design's up and down march sweeps,
summed.

Classification (`classify`):
  right           status.success, and for each sweep direction exactly one jump of more than
                  MIN_JUMP_DEG, in the march's direction, its parameter within the march's jump step
                  (at most WITHIN = half a step outside it); a hysteresis band [low, high] with low
                  within the down march's jump step and high within the up march's; and at every marched frequency (but those of period != 1 and
                  the two ends of the jump step, and those inside one of the walk's micro-folds) a
                  stretch of that direction's walk covering it whose interpolated stroke amplitude is
                  within AMPLITUDE_TOL_DEG of the march's.
  honest_failure  status.success false (also: no result file).
  wrong_success   status.success true but not right (the reasons are printed per design).

Targets (not asserted): right = sweeps, wrong_success = 0, and each sweep at least 10x faster than
its two march sweeps (continuation_s * 10 <= march_s).

Run: python benchmarks/bench_sweep_robustness.py [--designs 4] [--seed 1] [--only stop|paper]
                                                 [--report PATH] [--keep DIR] [--jobs 2]
                                                 [--march-cache DIR]
Last line: bench_sweep_robustness: sweeps=<m> right=<s> wrong_success=<w>
           continuation_s_median=<x> march_s_median=<y>
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import multiprocessing
import os
import shutil
import statistics
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import yaml

sys.path[:0] = [str(Path(__file__).resolve().parent), str(Path(__file__).resolve().parents[1] / "tests")]
import independent_model  # noqa: E402  (tests/independent_model.py)
from bench_robustness import LOCK_FORMS, ROOT, _round, design, key_parameters, solve  # noqa: E402

SETTINGS = ROOT / "problems" / "hysteresis_case_b.yaml"    # discretization, verification, study
HARDENING_K2_OVER_K1 = (0.8, 1.6)    # rad^-2, K2 0.004-0.019 N m/rad^3 (bench_robustness's K2 <= 0.003)
RANGE_OVER_F0 = (1.4, 3.0)           # sweep range / f0 (case B, K2/K1 = 1.25: band at 2.02-2.10 f0)
STEP = 0.25                          # Hz, march sweeps
MIN_JUMP_DEG = 10.0
AMPLITUDE_TOL_DEG = 1.5
MAX_REDRAWS = 6
REDRAW_STRIDE = 1000                 # redraw r of slot i is design index i + r * REDRAW_STRIDE
SLACK = 1e-9                         # Hz, on the ends of a march step
WITHIN = STEP / 2                    # "within that step": a jump or band edge at most this far outside the
                                     # march's jump step (the study places a jump at its last stable orbit)


def hardening_design(seed: int, index: int, lock_form: str) -> dict:
    """The sweep problem file of design `index`: bench_robustness's wing with a hardening K2."""
    model = design(seed, index, lock_form)["model"]
    rng = np.random.default_rng((seed, index, 1))
    model["flap_spring"]["K2"] = _round(float(rng.uniform(*HARDENING_K2_OVER_K1)) * model["flap_spring"]["K1"])
    f0 = math.sqrt(model["flap_spring"]["K1"] / independent_model.Design.from_model(model).flap_inertia()) / (2 * math.pi)
    start, stop = (STEP * round(r * f0 / STEP) for r in RANGE_OVER_F0)
    model["excitation"]["frequency_hz"] = start
    settings = yaml.safe_load(SETTINGS.read_text())
    return {"format": "thorax-ocp/1", "name": f"sweep_{lock_form}_{index:04d}",
            "description": f"bench_sweep_robustness design {index} (seed {seed}), f0 {f0:.3f} Hz",
            "model": model, "discretization": settings["discretization"], "verification": settings["verification"],
            "study": {**settings["study"], "start": start, "stop": stop}, "f0": f0}


def frequencies(problem: dict) -> np.ndarray:
    study = problem["study"]
    return np.round(np.arange(study["start"], study["stop"] + STEP / 2, STEP), 9)


def march_job(job: tuple[dict, list, str | None]) -> dict:
    """One march sweep of the independent model (a worker process), timed; with a cache directory,
    a sweep of the same model and frequencies is read from it, with its recorded wall time."""
    model, fs, cache = job
    if cache:
        key = hashlib.sha256(json.dumps([model, fs], sort_keys=True).encode()).hexdigest()[:20]
        path = Path(cache) / f"{key}.json"
        if path.exists():
            return json.loads(path.read_text())
        done = march_job((model, fs, None))
        if not done.get("failed"):
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(done))
        return done
    start = time.perf_counter()
    try:
        marches = independent_model.march_sweep(model, fs)
    except Exception as error:          # reported, never fatal for the benchmark
        return {"frequencies": fs, "failed": f"march sweep failed: {error!r}", "wall_s": time.perf_counter() - start}
    return {"frequencies": fs, "amplitude": [m.stroke_amplitude_deg for m in marches],
            "period": [m.period for m in marches], "cycles": [m.cycles for m in marches],
            "wall_s": time.perf_counter() - start}


def marched_jump(march: dict, sign: int) -> tuple[float, float, float, bool] | None:
    """(low f, high f, amplitude change, both ends period 1) of the march's largest change of
    sign `sign` (-1 drop, +1 rise) between consecutive frequencies (in march order)."""
    a = np.array(march["amplitude"], dtype=float)
    change = sign * np.diff(a)
    if not np.any(np.isfinite(change)):
        return None
    k = int(np.nanargmax(change))
    f = march["frequencies"]
    ends_ok = march["period"][k] == 1 and march["period"][k + 1] == 1
    return min(f[k], f[k + 1]), max(f[k], f[k + 1]), float(a[k + 1] - a[k]), ends_ok


def rejection(draft: dict) -> str | None:
    """Why a drawn design does not qualify (None: it does); also stores its march jumps and band."""
    up, down = draft["up"], draft["down"]
    for name, march in (("up", up), ("down", down)):
        if march.get("failed"):
            return f"{name}: {march['failed']}"
    draft["up_jump"], draft["down_jump"] = marched_jump(up, -1), marched_jump(down, +1)
    for name, jump, sign in (("up", draft["up_jump"], -1), ("down", draft["down_jump"], +1)):
        if jump is None or sign * jump[2] <= MIN_JUMP_DEG:
            largest = "none" if jump is None else f"{sign * jump[2]:.1f} deg at {jump[0]:g}-{jump[1]:g} Hz"
            return f"the {name} march {'drops' if sign < 0 else 'rises'} by at most {MIN_JUMP_DEG:g} deg (largest {largest})"
        if not jump[3]:
            return f"the {name} march's jump step {jump[0]:g}-{jump[1]:g} Hz has an end that is no period-1 steady state"
    draft["band_hz"] = draft["up_jump"][0] - draft["down_jump"][0]     # between the steps' midpoints
    if draft["band_hz"] < 2 * STEP - SLACK:
        return (f"marched band {draft['band_hz']:.2f} Hz < {2 * STEP:g} Hz (down jump {draft['down_jump'][0]:g}-"
                f"{draft['down_jump'][1]:g}, up jump {draft['up_jump'][0]:g}-{draft['up_jump'][1]:g} Hz)")
    return None


def covering_amplitudes(doc: dict, walk: str, f: float) -> list[float]:
    """Stroke amplitudes (deg) at f of the stretches of the sweep's walk `walk` that cover f
    (linear between their orbits, from where the stretch begins; as walk_amplitudes of
    tests/continuation/test_hysteresis.py)."""
    orbits, found = doc["orbits"], []
    for stretch in doc["sweep"]["walks"][walk]:
        points = orbits[stretch["points"][0]:stretch["points"][1] + 1]
        lam, amp = zip(*sorted((o["parameter"], o["metrics"]["stroke_amplitude_deg"]) for o in points))
        if len(lam) > 1 and stretch["from"] <= f <= stretch["to"]:
            found.append(float(np.interp(f, lam, amp)))
    return found


def coverage(doc: dict, walk: str, march: dict, jump: tuple) -> list[str]:
    """Reasons: marched frequencies where the walk has no orbit within AMPLITUDE_TOL_DEG (but those
    inside one of its micro-folds: a stretch it crossed by an S of the branch or a short landing march,
    where it changes stroke amplitude by less than min_jump_deg)."""
    misses = []
    crossed = [(m["from"], m["to"]) for m in doc["sweep"]["micro_folds"] if m["sweep"] == walk]
    for f, a, period in zip(march["frequencies"], march["amplitude"], march["period"]):
        if period != 1 or f in jump[:2] or any(lo <= f <= hi for lo, hi in crossed):
            continue
        covered = covering_amplitudes(doc, walk, f)
        if not covered or min(abs(c - a) for c in covered) > AMPLITUDE_TOL_DEG:
            misses.append(f"{f:g} Hz march {a:.1f} deg walk [{', '.join(f'{c:.1f}' for c in covered)}]")
    if not misses:
        return []
    return [f"{walk} walk off at {len(misses)} marched frequencies: {'; '.join(misses[:4])}"
            + (" ..." if len(misses) > 4 else "")]


def classify(doc: dict | None, draft: dict) -> tuple[str, list[str]]:
    """(class, reasons) of one sweep; see the module docstring."""
    if doc is None:
        return "honest_failure", ["no result file"]
    if not doc["status"]["success"]:
        return "honest_failure", []
    reasons = []
    for walk, march, jump, direction in (("increasing", draft["up"], draft["up_jump"], "down"),
                                         ("decreasing", draft["down"], draft["down_jump"], "up")):
        big = [j for j in doc["sweep"]["jumps"] if j["sweep"] == walk
               and abs(j["to_stroke_amplitude_deg"] - j["from_stroke_amplitude_deg"]) > MIN_JUMP_DEG]
        if len(big) != 1 or big[0]["direction"] != direction or not (
                jump[0] - WITHIN <= big[0]["parameter"] <= jump[1] + WITHIN):
            reasons.append(f"{walk} sweep jumps " + (", ".join(
                f"{j['direction']} at {j['parameter']:.3f} Hz ({j['from_stroke_amplitude_deg']:.1f} -> "
                f"{j['to_stroke_amplitude_deg']:.1f} deg)" for j in big) or "nowhere")
                + f"; the march jumps {direction} in {jump[0]:g}-{jump[1]:g} Hz ({jump[2]:+.1f} deg)")
        reasons += coverage(doc, walk, march, jump)
    low, high = draft["down_jump"], draft["up_jump"]
    bands = doc["sweep"]["hysteresis_band"] or []
    if not any(low[0] - WITHIN <= b[0] <= low[1] + WITHIN and high[0] - WITHIN <= b[1] <= high[1] + WITHIN
               for b in bands):
        reasons.append(f"no hysteresis band from {low[0]:g}-{low[1]:g} to {high[0]:g}-{high[1]:g} Hz; the sweep's: "
                       + (", ".join(f"{b[0]:.3f}-{b[1]:.3f}" for b in bands) or "none"))
    return ("right" if not reasons else "wrong_success"), reasons


def describe(draft: dict) -> str:
    problem = draft["problem"]
    m, study = problem["model"], problem["study"]
    return (f"{draft['lock_form']:5s} {draft['index']:4d} {key_parameters(problem)} K1={m['flap_spring']['K1']:.4f} "
            f"K2={m['flap_spring']['K2']:.4f} f0={problem['f0']:5.2f}Hz range {study['start']:g}-{study['stop']:g}Hz")


def line(item: dict) -> str:
    draft, doc = item["draft"], item["tool"]["result"]
    up, down = draft["up_jump"], draft["down_jump"]
    march_text = f"march down {up[0]:g}-{up[1]:g} up {down[0]:g}-{down[1]:g}Hz"
    if doc is not None:
        sweep = doc.get("sweep") or {}
        tool_text = ("tool " + " ".join(f"{j['direction']}@{j['parameter']:.3f}" for j in sweep.get("jumps") or [])
                     + " band " + (",".join(f"{b[0]:.3f}-{b[1]:.3f}" for b in sweep.get("hysteresis_band") or []) or "-"))
        status = " ".join(f"{doc['status'].get('code')}: {doc['status'].get('message', '')}".split())
    else:
        tool_text, status = "tool -", f"exit {item['tool']['exit']}: {item['tool']['stderr_tail'][-200:]}"
    reasons = f" [{'; '.join(item['reasons'])}]" if item["reasons"] else ""
    return (f"{describe(draft)} | {item['class']:14s} | {march_text} | {tool_text} | "
            f"{item['continuation_s']:5.1f}s vs march {item['march_s']:6.1f}s ({item['march_s'] / item['continuation_s']:4.1f}x)"
            f" | {status[:300]}{reasons}")


def report_of(item: dict) -> dict:
    """What the JSON report keeps of one sweep: no echoed problem, orbits as parameter/amplitude."""
    doc = item["tool"]["result"]
    keep = None
    if doc is not None:
        keep = {k: v for k, v in doc.items() if k not in ("problem", "orbits")}
        keep["orbits"] = [{"parameter": o["parameter"], "piece": o.get("piece"), "stable": o.get("stable"),
                           "stroke_amplitude_deg": o["metrics"]["stroke_amplitude_deg"]} for o in doc.get("orbits") or []]
    return {**item, "tool": {**item["tool"], "result": keep}}


def draw(pool: ProcessPoolExecutor, seed: int, slots: list[tuple[str, int]],
         cache: Path | None = None) -> tuple[dict, list[dict]]:
    """Draw every slot's design, redrawing in rounds until its marches qualify: (kept, redraws)."""
    kept, redraws, attempt = {}, [], {slot: 0 for slot in slots}
    pending = list(slots)
    while pending:
        drafts = []
        for form, i in pending:
            problem = hardening_design(seed, i + REDRAW_STRIDE * attempt[form, i], form)
            drafts.append({"slot": [form, i], "lock_form": form, "index": i + REDRAW_STRIDE * attempt[form, i],
                           "problem": problem})
        jobs = [(d["problem"]["model"], [float(f) for f in fs], cache and str(cache)) for d in drafts
                for fs in (frequencies(d["problem"]), frequencies(d["problem"])[::-1])]
        marches = list(pool.map(march_job, jobs))
        pending = []
        for k, d in enumerate(drafts):
            d["up"], d["down"] = marches[2 * k], marches[2 * k + 1]
            d["march_s"] = d["up"]["wall_s"] + d["down"]["wall_s"]
            d["reason"] = rejection(d)
            slot = tuple(d["slot"])
            if d["reason"] is None:
                kept[slot] = d
                print(f"kept   {describe(d)}: band {d['band_hz']:.2f} Hz at {d['down_jump'][0] / d['problem']['f0']:.2f}-"
                      f"{d['up_jump'][1] / d['problem']['f0']:.2f} f0 (marches {d['march_s']:.0f} s)", flush=True)
                continue
            redraws.append({k: d[k] for k in ("lock_form", "index", "reason", "march_s")})
            attempt[slot] += 1
            exhausted = attempt[slot] > MAX_REDRAWS
            print(f"redraw {describe(d)}: {d['reason']}" + (" -- redraws exhausted, slot dropped" if exhausted else ""),
                  flush=True)
            if not exhausted:
                pending.append(slot)
    return kept, redraws


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--designs", type=int, default=4, help="designs per lock form")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--only", choices=LOCK_FORMS)
    parser.add_argument("--report", type=Path, help="JSON report of every design")
    parser.add_argument("--keep", type=Path, help="directory for the problem and result files of the failing designs")
    parser.add_argument("--jobs", type=int, default=2, help="march sweeps at a time")
    parser.add_argument("--march-cache", type=Path, help="directory that keeps the march sweeps for later runs")
    parser.add_argument("--timeout", type=float, default=900.0, help="seconds per sweep solve")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    forms = (args.only,) if args.only else LOCK_FORMS
    slots = [(form, i) for form in forms for i in range(args.designs)]
    with ProcessPoolExecutor(max_workers=max(1, args.jobs), mp_context=multiprocessing.get_context("spawn")) as pool:
        kept, redraws = draw(pool, args.seed, slots, args.march_cache)
    draw_s = time.perf_counter() - started
    print(f"designs: {len(kept)} of {len(slots)} slots kept after {len(redraws)} redraws in {draw_s:.0f} s", flush=True)

    items = []
    with tempfile.TemporaryDirectory() as scratch:
        scratch = Path(scratch)
        env = {**os.environ, "THORAX_OCP_CACHE": str(scratch / "cache")}
        env.pop("THORAX_OCP_BUILD", None)
        (scratch / "problems").mkdir()
        for slot in slots:
            if slot not in kept:
                continue
            draft = kept[slot]
            path = scratch / "problems" / f"{draft['problem']['name']}.yaml"
            path.write_text(yaml.safe_dump({k: v for k, v in draft["problem"].items() if k != "f0"}, sort_keys=False))
            run = solve(path, scratch / "results", env, args.timeout)
            kind, reasons = classify(run["result"], draft)
            compiling = ((run["result"] or {}).get("provenance") or {}).get("compile_time_s", 0.0)
            item = {"draft": draft, "tool": run, "class": kind, "reasons": reasons, "compile_s": compiling,
                    "continuation_s": run["wall_s"] - compiling, "march_s": draft["march_s"]}
            print(line(item), flush=True)
            items.append(item)
            if args.keep and kind != "right":
                args.keep.mkdir(parents=True, exist_ok=True)
                shutil.copy(path, args.keep)
                result = scratch / "results" / path.name
                if result.exists():
                    shutil.copy(result, args.keep / f"{path.stem}.result.yaml")

    count = {k: sum(item["class"] == k for item in items) for k in ("right", "honest_failure", "wrong_success")}
    fast = sum(10 * item["continuation_s"] <= item["march_s"] for item in items)
    median = (lambda key: statistics.median(item[key] for item in items) if items else math.nan)   # noqa: E731
    for form in forms:
        mine = [item for item in items if item["draft"]["lock_form"] == form]
        print(f"{form}: " + ", ".join(f"{k} {sum(item['class'] == k for item in mine)}" for k in count)
              + f" of {len(mine)}")
    print(f"wall time {time.perf_counter() - started:.0f} s (drawing and march sweeps {draw_s:.0f} s, "
          f"{len(redraws)} redraws); {fast} of {len(items)} sweeps at least 10x faster than their march sweeps")
    if args.report:
        report = {"seed": args.seed, "designs_per_lock_form": args.designs, "lock_forms": list(forms),
                  "hardening_K2_over_K1": HARDENING_K2_OVER_K1, "range_over_f0": RANGE_OVER_F0, "step_hz": STEP,
                  "counts": count, "fast": fast, "redraws": redraws, "sweeps": [report_of(item) for item in items]}
        args.report.parent.mkdir(parents=True, exist_ok=True)
        args.report.write_text(json.dumps(report, indent=1, default=str))
    print(f"bench_sweep_robustness: sweeps={len(items)} right={count['right']} wrong_success={count['wrong_success']} "
          f"continuation_s_median={median('continuation_s'):.3f} march_s_median={median('march_s'):.3f}")


if __name__ == "__main__":
    main()
