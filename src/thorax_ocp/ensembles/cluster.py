"""An ensemble's chunks on Dask (`dask.distributed`): a local cluster or an existing scheduler.

Without an address, a `LocalCluster` on this machine: one worker process per core with one thread
each (IPOPT's MUMPS is not thread-safe) and the native kernels on one thread. With an address
(`study.scheduler` or `--scheduler`), the workers of that cluster, which must run the client's
thorax_ocp and CasADi with one thread each: checked before any sample.

Each chunk of samples (`samples.chunks`) is one task with an explicit key. A worker builds the
base study's solver once (cached in its process) and solves its chunks with it. Results stream
back as chunks complete (`as_completed`). A chunk whose workers died `allowed-failures` times
(the scheduler's setting) is split into one task a sample, and a sample that still kills every
worker it meets gets its row with status `worker_lost`. No equation of docs/model.md here.
"""
from __future__ import annotations

import hashlib
import json
import logging
import os
import time
import uuid
from concurrent.futures import CancelledError
from contextlib import contextmanager
from importlib import metadata
from typing import Callable, Iterator

import casadi as ca
from distributed.diagnostics.plugin import WorkerPlugin

from thorax_ocp.ensembles.samples import Rows, SampleSolver, chunks
from thorax_ocp.problem.fields import ProblemError
from thorax_ocp.problem.schema import ProblemSpec, parse_problem

#: worker deaths a task survives on a local cluster before it counts as lost (the scheduler's
#: `distributed.scheduler.allowed-failures`; an existing cluster keeps its own)
LOCAL_ALLOWED_FAILURES = 2
STALL_S = 120                   # a cluster without any worker this long loses the samples still out
RESUBMISSIONS = 3               # a task whose result was lost after it ended is submitted again this often
#: environment of the local cluster's workers: the native kernels on one thread
WORKER_ENV = {"THORAX_OCP_THREADS": "1", "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
              "THORAX_OCP_BUILD": "wait"}

_SOLVERS: dict[str, SampleSolver] = {}     # on a worker: the solver of the ensemble it runs
_PROBLEMS: dict[str, dict] = {}            # on a worker: the problems given by ProblemPlugin


def versions() -> dict:
    """What a worker must share with the client, and its native kernels' threads."""
    from thorax_ocp.kernels import machine_code
    return {"thorax_ocp": metadata.version("thorax-ocp"), "casadi": ca.__version__, "threads": machine_code.THREADS}


def problem_key(data: dict) -> str:
    return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()[:16]


class ProblemPlugin(WorkerPlugin):
    """A Dask worker plugin that gives every worker, restarted ones included, the ensemble's problem
    (its validated mapping), so that tasks name it by its key instead of carrying it."""

    def __init__(self, data: dict):
        self.data, self.key = data, problem_key(data)
        self.name = f"thorax-ocp-problem-{self.key}"

    def setup(self, worker) -> None:
        _PROBLEMS[self.key] = self.data

    def teardown(self, worker) -> None:
        _PROBLEMS.pop(self.key, None)


def run_chunk(key: str, ids: list[int]) -> list[dict]:
    """A task: the rows of samples `ids` of the ensemble problem `key` (its solver built once per
    worker process)."""
    from distributed import get_worker
    if key not in _SOLVERS:
        _SOLVERS.clear()
        _SOLVERS[key] = SampleSolver(parse_problem(_PROBLEMS[key]))
    try:
        worker = get_worker().address
    except ValueError:
        worker = "local"
    return _SOLVERS[key].run(ids, worker)


@contextmanager
def connect(address: str | None, workers: int | None = None) -> Iterator:
    """A `distributed.Client`: of a local cluster (`workers` processes, default one per core), or of
    the scheduler at `address`, whose workers are checked (ProblemError naming study.scheduler)."""
    import dask
    from distributed import Client, LocalCluster
    if address is None:
        n = workers or os.cpu_count() or 1
        # the workers are spawned with this environment (the native kernels read it on import, before a
        # nanny's own `env` applies) and without the statistical profiler (it samples every 10 ms)
        saved = {k: os.environ.get(k) for k in WORKER_ENV}
        os.environ.update(WORKER_ENV)
        try:
            # a worker holds one task at a time (Dask's default saturation gives a one-thread worker
            # two): a worker that dies takes no queued chunk down with it
            with dask.config.set({"distributed.scheduler.allowed-failures": LOCAL_ALLOWED_FAILURES,
                                  "distributed.scheduler.worker-saturation": 1.0,
                                  "distributed.worker.daemon": False, "distributed.worker.profile.enabled": False}):
                with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, env=WORKER_ENV,
                                  dashboard_address=":0",      # any free port, never a clash at 8787
                                  silence_logs=logging.ERROR) as cluster, \
                        Client(cluster) as client:
                    check_workers(client, "local")
                    yield client
        finally:
            for k, v in saved.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v
        return
    try:
        client = Client(address)          # waits Dask's distributed.comm.timeouts.connect
    except (OSError, TimeoutError) as err:
        raise ProblemError([("study.scheduler", address, f"the address of a running Dask scheduler ({err})")]) \
            from None
    with client:
        check_workers(client, address)
        yield client


def check_workers(client, address: str) -> None:
    """Stop before any sample unless every worker runs this thorax_ocp and CasADi, one thread each."""
    client.wait_for_workers(1, timeout=60)
    mine = versions()
    issues = []
    for worker, theirs in client.run(versions).items():
        for name in ("thorax_ocp", "casadi"):
            if theirs[name] != mine[name]:
                issues.append(("study.scheduler", address, f"workers with {name} {mine[name]} (the client's); "
                               f"{worker} runs {theirs[name]}: install the same version there"))
    for worker, threads in client.nthreads().items():
        if threads != 1:
            issues.append(("study.scheduler", address, f"workers with one thread each (MUMPS is not thread-safe); "
                           f"{worker} has {threads}: start them with `dask worker --nthreads 1 --nworkers N`"))
    if issues:
        raise ProblemError(issues)


def run_chunks(client, spec: ProblemSpec, todo: list[int], on_rows: Callable[[int, list[dict]], None]) -> None:
    """Run chunks `todo` (indices into `samples.chunks`) of an ensemble on the client's cluster,
    calling on_rows(chunk, rows) as each completes (rows in sample order, every sample once)."""
    from distributed import as_completed
    from distributed.scheduler import KilledWorker
    plugin = ProblemPlugin(spec.to_dict())
    client.register_plugin(plugin)
    data = plugin.key
    layout = Rows(spec)
    all_chunks = chunks(layout.plan.count, spec.study.chunk_size)
    token = uuid.uuid4().hex[:8]
    futures = {}

    def submit(k: int, ids, key: str, sample: int | None, resubmitted: int = 0):
        future = client.submit(run_chunk, data, list(ids), key=key, pure=False)
        futures[future] = (k, sample, resubmitted)
        return future

    for k in todo:
        submit(k, all_chunks[k], f"thorax-ocp-{spec.name}-{token}-chunk-{k}", None)
    pending = as_completed(list(futures), with_results=True, raise_errors=False)
    split: dict[int, dict[int, dict]] = {}
    before: dict[int, int] = {}             # a split chunk: the runs its workers died in
    for future, result in _completed(client, pending):
        if future is None:                  # no worker left: every sample still out is lost
            for f, (k, sample, resubmitted) in list(futures.items()):
                rows = [layout.failed(i, "worker_lost", f"no worker on the cluster for {STALL_S:g} s", 1 + resubmitted)
                        for i in (all_chunks[k] if sample is None else [sample])]
                if sample is None:
                    on_rows(k, rows)
                else:
                    split[k][sample] = rows[0]
                    if len(split[k]) == len(all_chunks[k]):
                        on_rows(k, [split[k][i] for i in all_chunks[k]])
            break
        k, sample, resubmitted = futures.pop(future)
        attempts = 1 + _suspicious(client, future.key) + (0 if sample is None else before[k])
        error = None
        if future.status == "cancelled":
            error = CancelledError(f"{future.key} cancelled")
        elif future.status == "error":
            error = future.exception()
        future.release()
        if isinstance(error, CancelledError) and resubmitted < RESUBMISSIONS:
            # a result lost with its worker after the task ended, which the scheduler then forgot
            pending.add(submit(k, all_chunks[k] if sample is None else [sample], f"{future.key}-again", sample,
                               resubmitted + 1))
            continue
        if error is None:
            rows = result
            for row in rows:
                row["attempts"] = attempts + resubmitted
        elif isinstance(error, KilledWorker) and sample is None:
            # the chunk's workers died: one task a sample, to find the one that kills them
            split[k], before[k] = {}, attempts + resubmitted
            for i in all_chunks[k]:
                pending.add(submit(k, [i], f"{future.key}-sample-{i}", i))
            continue
        else:
            status = "worker_lost" if isinstance(error, (KilledWorker, CancelledError)) else "exception"
            rows = [layout.failed(i, status, f"{type(error).__name__}: {error}", attempts + resubmitted)
                    for i in (all_chunks[k] if sample is None else [sample])]
        if sample is None:
            on_rows(k, rows)
            continue
        split[k][sample] = rows[0]
        if len(split[k]) == len(all_chunks[k]):
            on_rows(k, [split[k][i] for i in all_chunks[k]])
    client.unregister_worker_plugin(plugin.name)


def _completed(client, pending) -> Iterator[tuple]:
    """(future, result) as each completes; (None, None) once the cluster has had no worker for STALL_S
    (a nanny that could not restart its worker), so that a run never waits forever."""
    checked, alone_since = time.monotonic(), None
    while not pending.is_empty():
        if pending.has_ready():
            alone_since = None
            yield next(pending)
            continue
        time.sleep(0.05)
        if time.monotonic() - checked > 1.0:          # ask the scheduler once a second
            checked = time.monotonic()
            if client.nthreads():
                alone_since = None
            elif alone_since is None:
                alone_since = checked
            elif checked - alone_since > STALL_S:
                yield None, None
                return


def _suspicious(client, key: str) -> int:
    """How many times the task `key` was on a worker that died (0 if the scheduler forgot it)."""
    def count(dask_scheduler, key=key):
        ts = dask_scheduler.tasks.get(key)
        return 0 if ts is None else int(ts.suspicious)
    try:
        return int(client.run_on_scheduler(count))
    except Exception:          # noqa: BLE001 - a scheduler without the attribute: one attempt
        return 0


__all__ = ["connect", "check_workers", "run_chunks", "run_chunk", "versions", "ProblemPlugin", "LOCAL_ALLOWED_FAILURES"]
