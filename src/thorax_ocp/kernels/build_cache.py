"""The kernel cache: C sources compiled to shared libraries once per machine, in CACHE.

A kernel is described by a `Job` (plain data: the kind of source, serialized CasADi
functions or C text, the compiler flags to try). `binary(job)` is its library in CACHE,
named by a hash of the job, the CasADi version, the compiler and the processor.

How a missing kernel is handled is the build policy (`policy`, environment
THORAX_OCP_BUILD, or the `building` context):

* `wait`: compiled on the spot (sweeps and co-designs, where the compiled kernels
  repay their build time);
* `background`: not waited for. The caller falls back to CasADi's virtual machine,
  and one builder process (`python -m thorax_ocp.kernels.build_cache`, at idle priority) compiles
  the missing kernels, smallest first, while this process runs. It is stopped, with
  its compiler and partial files, when this process exits: what it finished is kept.
  A kernel needed with all its bits (`soon`) is compiled anyway, its compiler started
  at once and waited for only where the kernel is first used; meanwhile the builder
  holds back.
* `never`: the virtual machine only.

Libraries are written through a temporary file and a rename, under a lock file per
kernel, so several processes can build the same kernel at once. Nothing is written
outside CACHE; where CACHE is not writable the kernels run on the virtual machine.
"""
from __future__ import annotations

import atexit
import contextlib
import fcntl
import functools
import hashlib
import json
import logging
import os
import platform
import queue
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable

import casadi as ca

COMPILER = os.environ.get("CC") or "gcc"
CACHE = Path(os.environ.get("THORAX_OCP_CACHE")
             or Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "thorax_ocp")
POLICIES = ("wait", "background", "never")
LOG = logging.getLogger(__name__)
_IDLE: list = []            # tasks for the time spent waiting for a compiler
_URGENT: queue.SimpleQueue = queue.SimpleQueue()     # kernels of `soon`, in the order asked
_WAITED = [0.0]             # seconds this process has waited for compilers (`waited`)


def _environment_policy() -> str | None:
    value = os.environ.get("THORAX_OCP_BUILD") or None
    if value is not None and value not in POLICIES:
        LOG.warning("THORAX_OCP_BUILD=%s is not a build policy (%s): ignored", value, ", ".join(POLICIES))
        return None
    return value


_policy = _environment_policy() or "wait"


class NotBuilt(OSError):
    """The kernel is not in the cache and the policy does not wait for it."""


@dataclass(frozen=True)
class Job:
    """A kernel to build. `kind`: `casadi` (CasADi's C code of the serialized `functions`),
    `batched` (the SIMD loop of `machine_code.batched_source` over the serialized function
    `functions[0]`, with inputs `shared` shared by all points) or `c` (the C text `source`).
    `flags`: compiler flag sets, tried in turn (the first that compiles is used)."""
    kind: str
    name: str
    flags: tuple[tuple[str, ...], ...]
    functions: tuple[str, ...] = ()
    shared: tuple[int, ...] = ()
    source: str = ""
    generator: str = ""         # identity of the code generator (batched)

    def key(self, flags: tuple[str, ...]) -> str:
        identity = self.source or "\0".join((self.generator, str(self.shared), *self.functions))
        return hashlib.sha256("\0".join([ca.__version__, COMPILER, *flags, _processor(), self.kind, identity])
                              .encode()).hexdigest()[:24]

    def binary(self, flags: tuple[str, ...]) -> Path:
        return CACHE / f"{self.name}_{self.key(flags)}.so"

    @property
    def size(self) -> int:
        return len(self.source) + sum(len(f) for f in self.functions)


def policy() -> str:
    return _policy


def study_policy(default: str) -> str:
    """The policy a study asks for, unless the environment (THORAX_OCP_BUILD) sets one."""
    return _environment_policy() or default


@contextlib.contextmanager
def building(mode: str):
    """The build policy `mode` within the block."""
    global _policy
    if mode not in POLICIES:
        raise ValueError(f"build policy {mode!r}: expected one of {', '.join(POLICIES)}")
    before, _policy = _policy, mode
    try:
        yield
    finally:
        _policy = before


def load(job: Job) -> Path:
    """The library of `job`: from the cache, else built there now (policy `wait`); raises
    NotBuilt where the policy does not wait (the build is handed to the builder process
    with `background`), OSError or SubprocessError where no flag set compiles."""
    for flags in job.flags:
        if job.binary(flags).exists():
            return job.binary(flags)
    if _policy == "never" or not _writable():
        raise NotBuilt(f"{job.name}: not compiled")
    if _policy == "background":
        _builder().submit(job)
        raise NotBuilt(f"{job.name}: compiling in the background")
    LOG.info("compiling %s with %s (once per machine, kept in %s; this study waits for it: faster overall)",
             job.name, COMPILER, CACHE)
    start = time.perf_counter()
    try:
        return build(job)
    finally:
        _WAITED[0] += time.perf_counter() - start


def soon(job: Job) -> Callable[[], Path]:
    """`load` for a kernel needed a little later, compiled also where the policy is `background`
    (a kernel whose every bit matters): the compiler starts now and the returned function waits
    for it, doing the tasks of `while_waiting` first. Raises NotBuilt only with `never`."""
    for flags in job.flags:
        if job.binary(flags).exists():
            return functools.partial(job.binary, flags)
    if _policy != "background" or not _writable():
        return functools.partial(_load_as, _policy, job)
    LOG.info("compiling %s with %s (once per machine, kept in %s)", job.name, COMPILER, CACHE)
    outcome: dict = {"done": threading.Event()}
    _builder().hold()
    _URGENT.put((job, source(job), outcome))
    _urgent_worker()

    def wait() -> Path:
        while _IDLE and not outcome["done"].is_set():
            _IDLE.pop(0)()
        start = time.perf_counter()
        outcome["done"].wait()
        _WAITED[0] += time.perf_counter() - start
        if "error" in outcome:
            raise outcome["error"]
        return outcome["path"]
    return wait


@functools.lru_cache(maxsize=1)
def _urgent_worker() -> threading.Thread:
    """The thread compiling the kernels of `soon`, one after the other in the order asked (a
    compiler and a rename: no CasADi in it)."""
    def run():
        while True:
            job, text, outcome = _URGENT.get()
            try:
                outcome["path"] = build(job, text=text)
            except (OSError, subprocess.SubprocessError) as exc:
                outcome["error"] = exc
            finally:
                outcome["done"].set()
                _builder().release()
    worker = threading.Thread(target=run, daemon=True, name="thorax_ocp-compile")
    worker.start()
    return worker


def _load_as(mode: str, job: Job) -> Path:
    with building(mode):
        return load(job)


def waited() -> float:
    """Seconds this process has waited for compilers so far (kernels of the cache it built or
    waited for: none where the cache has them)."""
    return _WAITED[0]


def while_waiting(task: Callable[[], object]) -> None:
    """A task for the time this process waits for a compiler (e.g. imports it will need)."""
    _IDLE.append(task)


def build(job: Job, partial_tag: str = "", text: str | None = None) -> Path:
    """Compile `job` (its C source `text`, generated if not given) into the cache, under its lock
    (a binary another process finished meanwhile is taken as it is), and return the library."""
    error: Exception | None = None
    for flags in job.flags:
        binary = job.binary(flags)
        with _locked(binary):
            if binary.exists():
                return binary
            try:
                _compile(source(job) if text is None else text, flags, binary, partial_tag)
                return binary
            except (OSError, subprocess.SubprocessError) as exc:
                error = exc
    raise error or OSError(f"{job.name}: no flags to compile with")


def source(job: Job) -> str:
    """The C source of a job (the same text whichever process builds it)."""
    if job.kind == "c":
        return job.source
    functions = [ca.Function.deserialize(f) for f in job.functions]
    if job.kind == "batched":
        from thorax_ocp.kernels.c_source import batched_source
        plain = functions[0]
        inputs = plain.sx_in()
        cse = ca.Function(plain.name(), inputs, plain.call(inputs), {"cse": True})
        return batched_source(cse, frozenset(job.shared))
    with tempfile.TemporaryDirectory(dir=CACHE) as scratch:
        generator = ca.CodeGenerator(job.name + ".c", {"with_header": False})
        for f in functions:
            generator.add(f)
        generator.generate(scratch + os.sep)
        return Path(scratch, job.name + ".c").read_text()


def _compile(text: str, flags: tuple[str, ...], binary: Path, partial_tag: str) -> None:
    with tempfile.TemporaryDirectory(dir=CACHE, prefix=f"build{partial_tag}-") as scratch:
        path = Path(scratch, binary.stem + ".c")
        path.write_text(text)
        partial = Path(scratch, binary.name)
        subprocess.run([COMPILER, *flags, "-o", str(partial), str(path), "-lm"], check=True, capture_output=True)
        os.replace(partial, binary)         # whole or not at all


@contextlib.contextmanager
def _locked(binary: Path, blocking: bool = True):
    with open(binary.with_suffix(".lock"), "a") as handle:
        fcntl.flock(handle, fcntl.LOCK_EX if blocking else fcntl.LOCK_EX | fcntl.LOCK_NB)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def _writable() -> bool:
    try:
        CACHE.mkdir(parents=True, exist_ok=True)
        return os.access(CACHE, os.W_OK)
    except OSError:
        return False


@functools.lru_cache(maxsize=1)
def _processor() -> str:
    """The processor's identity (-march=native binaries run only where they were compiled)."""
    try:
        info = Path("/proc/cpuinfo").read_text().splitlines()
        return "\n".join(sorted({line for line in info if line.startswith(("model name", "flags"))}))
    except OSError:
        return platform.processor() + platform.machine()


# --------------------------------------------------------------------------
# The background builder
# --------------------------------------------------------------------------
class _Builder:
    """One child process that compiles the submitted jobs, smallest first; stopped at exit. While a
    kernel this process waits for compiles (`soon`), jobs are held back: the cores go to that one."""

    def __init__(self):
        self._process: subprocess.Popen | None = None
        self._submitted: set[str] = set()
        self._held: list[Job] = []
        self._holds = 0
        self._lock = threading.Lock()
        atexit.register(self.stop)

    def submit(self, job: Job) -> None:
        with self._lock:
            if job.name not in self._submitted:
                self._submitted.add(job.name)
                self._held.append(job)
            self._send()

    def hold(self) -> None:
        with self._lock:
            self._holds += 1

    def release(self) -> None:
        with self._lock:
            self._holds -= 1
            self._send()

    def _send(self) -> None:
        if self._holds or not self._held:
            return
        if self._process is None:
            self._process = subprocess.Popen(
                [sys.executable, "-m", "thorax_ocp.kernels.build_cache"], stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL, start_new_session=True, text=True,
                env={**os.environ, "THORAX_OCP_CACHE": str(CACHE)})
            _idle_priority(self._process.pid)
        jobs, self._held = self._held, []
        try:
            self._process.stdin.write("".join(json.dumps(asdict(job)) + "\n" for job in jobs))
            self._process.stdin.flush()
        except OSError:
            pass

    def stop(self) -> None:
        """Stop the builder and its compiler; remove its partial files."""
        process, self._process = self._process, None
        if process is None:
            return
        with contextlib.suppress(OSError):
            os.killpg(process.pid, signal.SIGKILL)
        process.wait()
        deadline = time.monotonic() + 5.0        # its compiler dies a moment after it
        while _group_members(process.pid) and time.monotonic() < deadline:
            time.sleep(0.01)
        for scratch in CACHE.glob(f"build-{process.pid}-*"):
            shutil.rmtree(scratch, ignore_errors=True)


def processes(cache: Path | None = None) -> list[int]:
    """The processes running with `cache` (default CACHE) as their kernel cache, e.g. a builder
    and its compiler still at work (Linux: from /proc; elsewhere none are found)."""
    entry = f"THORAX_OCP_CACHE={cache or CACHE}".encode()
    found = []
    for proc in Path("/proc").glob("[0-9]*"):
        with contextlib.suppress(OSError):
            if entry in (proc / "environ").read_bytes().split(b"\0"):
                found.append(int(proc.name))
    return found


def _group_members(group: int) -> list[int]:
    """The live (not zombie) processes of process group `group` (Linux: from /proc)."""
    members = []
    for proc in Path("/proc").glob("[0-9]*"):
        with contextlib.suppress(OSError, ValueError, IndexError):
            fields = (proc / "stat").read_text().rsplit(")", 1)[1].split()
            if fields[0] != "Z" and int(fields[2]) == group:
                members.append(int(proc.name))
    return members


def _idle_priority(pid: int) -> None:
    """Process `pid` runs only on cores the others leave idle (Linux SCHED_IDLE, else nice 19)."""
    try:
        os.sched_setscheduler(pid, os.SCHED_IDLE, os.sched_param(0))
    except (AttributeError, OSError):
        with contextlib.suppress(AttributeError, OSError):
            os.setpriority(os.PRIO_PROCESS, pid, 19)


@functools.lru_cache(maxsize=1)
def _builder() -> _Builder:
    return _Builder()


def _serve() -> None:
    """The builder process: read jobs (JSON lines) from stdin, build them smallest first, until
    stdin closes."""
    jobs: list[Job] = []
    ready = threading.Condition()

    def read():
        for line in sys.stdin:
            fields = json.loads(line)
            job = Job(**{k: tuple(tuple(f) for f in v) if k == "flags" else tuple(v) if isinstance(v, list) else v
                         for k, v in fields.items()})
            with ready:
                jobs.append(job)
                ready.notify()
        # the process that started this one is gone: so is this one, with its compiler
        for scratch in CACHE.glob(f"build-{os.getpid()}-*"):
            shutil.rmtree(scratch, ignore_errors=True)
        os.killpg(os.getpgid(0), signal.SIGKILL)

    threading.Thread(target=read, daemon=True).start()
    while True:
        with ready:
            while not jobs:
                ready.wait()
            job = min(jobs, key=lambda j: j.size)
            jobs.remove(job)
        with contextlib.suppress(Exception):        # a kernel that does not build stays on the VM
            build(job, partial_tag=f"-{os.getpid()}")


if __name__ == "__main__":
    _serve()
