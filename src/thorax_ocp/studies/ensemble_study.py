"""Study `ensemble` (docs/problem-files.md): its samples run on Dask (`cluster`), their table and
the result block: the yield with its Wilson interval, quantiles of the metrics, and standardized
regression coefficients of every metric on every sampled parameter (docs/model.md §10, by
`sampling`); each sample is solved by its base study (`ensembles.samples`).

The table is written in parts, one file a chunk, as chunks complete (`<name>.samples.parts/`), so
a run of 10^5-10^6 samples holds little in flight and `resume` skips the chunks already written;
the whole table `<name>.samples.parquet` (or `.csv`) is written from them at the end.
"""
from __future__ import annotations

import math
import shutil
import time
from contextlib import nullcontext
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pa_csv
import pyarrow.parquet as pq

from thorax_ocp.ensembles import inputs as ensemble_inputs
from thorax_ocp.ensembles.cluster import connect, run_chunks
from thorax_ocp.ensembles.samples import STATUSES, Rows, chunks
from thorax_ocp.ensembles.sampling import standardized_regression, wilson_interval
from thorax_ocp.kernels import build_cache
from thorax_ocp.output.files import atomic_write_bytes
from thorax_ocp.problem.schema import ProblemSpec
from thorax_ocp.studies.outcome import RESULT_FORMAT, StudyOutcome, versions

QUANTILES = {"p05": 5, "p50": 50, "p95": 95}


def schema(layout: Rows) -> pa.Schema:
    """The table's explicit schema (a column of NaN or nulls keeps its type), in the rows' order."""
    fields = [("sample_id", pa.int64())] + [(n, pa.float64()) for n in layout.inputs]
    fields += [("success", pa.bool_()), ("status", pa.string()), ("message", pa.string()), ("stable", pa.bool_()),
               ("attracting", pa.bool_())]
    fields += [(m, pa.float64()) for m in layout.metric_names]
    fields += [(f"meets_{r}", pa.bool_()) for r in layout.requirements] + [("meets_requirements", pa.bool_())]
    fields += [("worker", pa.string()), ("attempts", pa.int32()), ("warm_from", pa.int64()), ("start", pa.string()),
               ("floquet_from", pa.string()), ("wall_s", pa.float64())]
    return pa.schema(fields)


def parts_directory(spec: ProblemSpec, out_dir: str | Path) -> Path:
    return Path(out_dir) / f"{spec.name}.samples.parts"


def table_name(spec: ProblemSpec) -> str:
    return f"{spec.name}.samples.{spec.study.table}"


def run_ensemble(spec: ProblemSpec, progress=None, out_dir: str | Path | None = None, scheduler: str | None = None,
                 resume: bool = False, workers: int | None = None, client=None) -> StudyOutcome:
    """Run an ensemble: every sample's row (chunks written to `out_dir`'s parts directory as they
    complete; with `resume`, chunks already there are not run again), then the result block.
    `scheduler` overrides study.scheduler; `workers`: of the local cluster (default one per core);
    `client`: a connected `distributed.Client` to use instead (`cluster.connect`)."""
    t0 = time.perf_counter()
    layout = Rows(spec)
    tbl_schema = schema(layout)
    all_chunks = chunks(layout.plan.count, spec.study.chunk_size)
    parts = parts_directory(spec, out_dir if out_dir is not None else Path.cwd())
    done = {int(f.stem.split("-")[1]) for f in parts.glob("chunk-*.parquet")} if resume else set()
    todo = [k for k in range(len(all_chunks)) if k not in done]
    finished = sum(len(all_chunks[k]) for k in done)
    address = scheduler or spec.study.scheduler
    if progress:
        progress("ensemble", finished, layout.plan.count)

    def on_rows(k: int, rows: list[dict]) -> None:
        nonlocal finished
        table = pa.Table.from_pylist(rows, schema=tbl_schema)
        sink = pa.BufferOutputStream()
        pq.write_table(table, sink)
        atomic_write_bytes(parts / f"chunk-{k:06d}.parquet", sink.getvalue().to_pybytes())
        finished += len(rows)
        if progress:
            progress("ensemble", finished, layout.plan.count)

    n_workers = 0
    if todo:
        with (nullcontext(client) if client is not None else connect(address, workers)) as client:
            n_workers = len(client.scheduler_info()["workers"])      # connected before anything is written
            parts.mkdir(parents=True, exist_ok=True)
            for old in parts.glob("chunk-*.parquet"):
                if int(old.stem.split("-")[1]) not in done:
                    old.unlink()
            run_chunks(client, spec, todo, on_rows)
    table = pa.concat_tables([pq.read_table(parts / f"chunk-{k:06d}.parquet", schema=tbl_schema)
                              for k in range(len(all_chunks))]).sort_by("sample_id")
    block = summary(spec, layout, table)
    block.update({"table": table_name(spec), "workers": n_workers, "chunks": len(all_chunks),
                  "chunk_size": spec.study.chunk_size, "scheduler": address or "local",
                  "resumed_chunks": len(done)})
    success = block["succeeded"] > 0
    message = (f"{block['samples']} samples: {block['succeeded']} solved, yield {block['yield']:.3f} "
               f"(95 % {block['yield_ci95'][0]:.3f}-{block['yield_ci95'][1]:.3f})")
    document = {
        "format": RESULT_FORMAT,
        "name": spec.name,
        "status": {"success": success, "message": message, "code": "completed" if success else "no_sample_solved"},
        "problem": spec.to_dict(),
        "provenance": {**versions(), "base_study": spec.study.base.kind,
                       "integrator": {"name": "cvodes", "tolerance": spec.verification.integrator_tolerance},
                       "wall_time_s": time.perf_counter() - t0, "compile_time_s": build_cache.waited(),
                       "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())},
        "ensemble": block,
    }
    return StudyOutcome(success, document, table=table)


def summary(spec: ProblemSpec, layout: Rows, table: pa.Table) -> dict:
    """The result block of an ensemble from its table (FORMATS: yield, quantiles, sensitivities)."""
    n = table.num_rows
    status = np.array(table.column("status").to_pylist(), dtype=object)
    ok = status == "ok"
    met = np.array(table.column("meets_requirements").to_pylist(), dtype=bool)
    lo, hi = wilson_interval(int(met.sum()), n)
    metrics = {m: np.asarray(table.column(m).to_numpy(zero_copy_only=False), dtype=float) for m in layout.metric_names}
    quantiles = {}
    for name, values in metrics.items():
        v = values[ok & np.isfinite(values)]
        quantiles[name] = ({k: float(np.percentile(v, q)) for k, q in QUANTILES.items()} | {"mean": float(v.mean())}
                           if v.size else {k: math.nan for k in (*QUANTILES, "mean")})
    dimensions = [name for name, _ in layout.plan.dimensions]
    X = np.column_stack([table.column(d).to_numpy() for d in dimensions]) if n else np.zeros((0, len(dimensions)))
    sensitivities = {d: {} for d in dimensions}
    r2 = {}
    for name, values in metrics.items():
        y = np.where(ok, values, np.nan)
        beta, r2[name] = standardized_regression(X, y) if n else (np.full(len(dimensions), math.nan), math.nan)
        for d, b in zip(dimensions, beta):
            sensitivities[d][name] = float(b)
    requirements = {}
    for name in layout.requirements:
        flags = np.array(table.column(f"meets_{name}").to_pylist(), dtype=bool)
        entry = {"limit": getattr(spec.study.requirements, name), "met": float(flags.mean()) if n else math.nan}
        metric = layout.requirement_metric(name)
        if metric in metrics:
            ranked = sorted(dimensions, key=lambda d: -abs(np.nan_to_num(sensitivities[d][metric])))
            entry.update({"metric": metric, "most_influential": ranked[0] if ranked else None})
        requirements[name] = entry
    stable = np.array([v is True for v in table.column("stable").to_pylist()])
    return {
        "samples": n,
        "method": spec.study.method,
        "seed": spec.study.seed,
        "succeeded": int(ok.sum()),
        "failed": int(n - ok.sum()),
        "failures": {s: int(np.sum(status == s)) for s in STATUSES if s != "ok"},
        "yield": float(met.mean()) if n else math.nan,
        "yield_ci95": [lo, hi],
        "requirements": requirements,
        "stable_fraction": float(stable[ok].mean()) if ok.any() else math.nan,
        "quantiles": quantiles,
        "sensitivities": sensitivities,
        "sensitivities_r2": r2,
        "sensitivity_method": "standardized regression coefficients (linear least squares on the solved samples)",
        "starts": {s: int(np.sum(np.array(table.column("start").to_pylist(), dtype=object) == s))
                   for s in ("predicted", "warm", "cold", "sweep", "codesign")
                   if np.any(np.array(table.column("start").to_pylist(), dtype=object) == s)},
    }


def write_table(spec: ProblemSpec, table: pa.Table, out_dir: str | Path) -> Path:
    """Write the whole table (parquet or CSV, atomically) and remove its parts."""
    path = Path(out_dir) / table_name(spec)
    sink = pa.BufferOutputStream()
    if spec.study.table == "csv":
        pa_csv.write_csv(table, sink)
    else:
        pq.write_table(table, sink)
    atomic_write_bytes(path, sink.getvalue().to_pybytes())
    shutil.rmtree(parts_directory(spec, out_dir), ignore_errors=True)
    return path


def grid_shape(spec: ProblemSpec) -> tuple[int, ...] | None:
    """The sizes of a grid plan's dimensions (None for other methods)."""
    plan = ensemble_inputs.ensemble_plan(spec)
    return tuple(len(d.values) for _, d in plan.dimensions) if plan.method == "grid" else None


__all__ = ["run_ensemble", "summary", "schema", "write_table", "grid_shape", "table_name"]
