"""Machine code for the numerical kernels: CasADi SX functions compiled with the C compiler.

* `compiled`: a function as CasADi's own generated C code (a casadi Function), optionally
  with its Jacobian (e.g. the right-hand side of the CVODES integrators).
* `Batched`: a function evaluated at many points at once (e.g. every collocation
  interval), SIMD across the points. Its SX instructions are written as the body
  of one C loop that the compiler vectorizes (`#pragma omp simd`), the elementary
  functions taken from glibc's vector math library (libmvec); OpenMP hands large
  batches to THREADS threads in blocks of BLOCK points (the results do not depend on
  the number of threads).
* `library`: hand-written C (e.g. the condensed Newton step of `newton`, shipped as
  csrc/condensed.c and loaded by `packaged_library`), its functions typed for ctypes.
* `concurrently`: independent evaluations (e.g. two CVODES integrations) on THREADS threads.

It knows nothing of the model or the NLP: `model.thorax` (outputs along an orbit),
`orbit.cvodes` (the CVODES right-hand sides), `collocation` (interval Jacobians),
`orbit.newton` (the Newton kernels), `orbit.solver` and `design` use it.

Binaries are kept in the kernel cache of module `kernels.build_cache` (once per machine); what happens
where one is missing (compile now, compile in the background, or not at all) is its build
policy. Where a kernel is not compiled, the function runs on CasADi's virtual machine (and
the hand-written C on its numpy twin): the same operations, equal to round-off (the compiler
may fuse multiply-adds). `compiled_soon` compiles whatever the policy (but `never`), for a
function whose every bit matters. `kernels()` says which ran.
"""
from __future__ import annotations

import ctypes
import functools
import os
import subprocess
import threading
from concurrent.futures import ThreadPoolExecutor
from importlib import resources
from pathlib import Path
from typing import Callable

import casadi as ca
import numpy as np

from thorax_ocp.kernels import build_cache
from thorax_ocp.kernels.build_cache import Job, NotBuilt
from thorax_ocp.kernels.c_source import _generator_identity

COMPILER_FLAGS = ("-O2", "-march=native", "-shared", "-fPIC")      # -march=native: 10-15 % faster (measured)


VECTOR_FLAGS = ("-O3", "-march=native", "-shared", "-fPIC")         # hand-written loops over the intervals, vectorized


PARALLEL_FLAGS = VECTOR_FLAGS + ("-fopenmp",)                       # ... and OpenMP


# batched loops: vectorized (AVX-512 where the processor has it); no errno from sqrt, and sin and
# cos stay separate calls (GCC would merge them into a complex sincos, which it cannot vectorize);
# reassociation and reciprocals allowed, infinities and NaNs kept (the interval Newton kernel on
# 600 intervals, AVX2: 0.60 ms against 0.74 ms)
BATCHED_FLAGS = ("-O3", "-march=native", "-mprefer-vector-width=512", "-fno-math-errno", "-fno-builtin-sin",
                 "-fno-builtin-cos", "-fopenmp", "-fno-trapping-math", "-fno-signed-zeros",
                 "-fassociative-math", "-freciprocal-math", "-shared", "-fPIC")


SERIAL_BATCHED_FLAGS = tuple("-fopenmp-simd" if f == "-fopenmp" else f for f in BATCHED_FLAGS)   # no OpenMP runtime


# threads evaluating batched functions (environment THORAX_OCP_THREADS overrides; 1 where
# processes already share the cores, e.g. parallel test workers)
THREADS = max(1, int(os.environ.get("THORAX_OCP_THREADS") or min(os.cpu_count() or 1, 4)))


MIN_WORK_PER_THREAD = 400_000   # SX instructions x points: below, starting a thread costs more than it saves


                                # (measured: the full model's interval kernel on 100 intervals, 1.2e6, 2 threads
                                # 147 us against 200 us; the decoupled model's, 1.9e5, 51 us against 36 us)
#: name -> how each kernel built in this process runs: compiled | virtual machine | numpy
_KERNELS: dict[str, str] = {}


def kernels() -> dict[str, str]:
    """How the kernels built so far in this process run (name -> compiled, virtual machine or
    numpy), for a result's provenance."""
    return dict(sorted(_KERNELS.items()))


def compiled(function: ca.Function, jit: bool | None, jacobian: ca.Function | bool = False) -> ca.Function:
    """An SX function as machine code from the system C compiler unless `jit` is False; with
    jit=None, the function itself (the virtual machine) when no compiler works.

    `jacobian`: True compiles `function.jacobian()` with it, a Function compiles that one
    in its place (same signature: e.g. the Newton matrix of an integrator); the compiled
    function then has derivatives (CasADi finds `jac_<name>` in the library), else none.
    Build `function` without CasADi's "cse" option: the compiler eliminates common
    subexpressions itself, and CasADi's takes longer than the rest of the build.
    """
    return compiled_soon(function, jit, jacobian, soon=False)()


def compiled_soon(function: ca.Function, jit: bool | None, jacobian: ca.Function | bool = False,
                  soon: bool = True) -> Callable[[], ca.Function]:
    """`compiled`, as a function returning it, for a kernel needed a little later whose every bit
    matters: compiled also where the build policy does not wait (`background`), the compiler
    starting now. E.g. the right-hand side of the seed integration, whose round-off decides an
    orbit's adapted mesh: so an orbit is the same whether or not the other kernels are compiled."""
    name = function.name()
    virtual = functools.partial(_virtual, function, jacobian)
    if jit is False:
        return virtual
    parts = [function] + ([] if jacobian is False else [function.jacobian() if jacobian is True else jacobian])
    job = Job("casadi", name, (COMPILER_FLAGS,), functions=tuple(part.serialize() for part in parts))

    def external(path) -> ca.Function:
        try:
            return _ran(name, ca.external(name, str(path())), "compiled")
        except (OSError, RuntimeError, subprocess.SubprocessError):
            if jit:
                raise
            return virtual()
    try:
        path = build_cache.soon(job) if soon and not jit else functools.partial(_load, job, jit)
    except (OSError, subprocess.SubprocessError):
        if jit:
            raise
        return virtual
    return functools.partial(external, path)


def _virtual(function: ca.Function, jacobian: ca.Function | bool) -> ca.Function:
    """`function` on CasADi's virtual machine; with a `jacobian` Function (e.g. an approximate Newton
    matrix), one whose derivative is that function, as the compiled library's is."""
    if isinstance(jacobian, ca.Function):
        names = (function.name_in(), function.name_out())
        inner = ca.Function(function.name(), function.sx_in(), function.call(function.sx_in()), *names,
                            {"custom_jacobian": jacobian, "jac_penalty": 0})
        symbols = [ca.MX.sym(n, function.sparsity_in(i)) for i, n in enumerate(names[0])]
        function = ca.Function(function.name(), symbols, inner.call(symbols), *names)
    return _ran(function.name(), function, "virtual machine")


def library(name: str, source: str, jit: bool | None = None, flags: tuple[str, ...] = COMPILER_FLAGS,
            signatures: dict[str, tuple] | None = None) -> ctypes.CDLL | None:
    """The hand-written C `source` as a loaded shared library (ctypes), compiled once per machine
    with `flags`; None if jit is False, or if no compiler works and jit is None. `signatures`:
    (restype, *argtypes) of each function used, by name."""
    lib = None
    if jit is not False:
        try:
            lib = ctypes.CDLL(str(_load(Job("c", name, (flags,), source=source), jit)))
        except (OSError, subprocess.SubprocessError):
            if jit:
                raise
    if lib is None:
        return _ran(name, None, "numpy")
    for function, (restype, *argtypes) in (signatures or {}).items():
        getattr(lib, function).restype = restype
        getattr(lib, function).argtypes = argtypes
    return _ran(name, lib, "compiled")


def packaged_source(filename: str) -> str:
    """The text of a C file shipped with the package (csrc/)."""
    return resources.files(__package__).joinpath("csrc", filename).read_text()


def packaged_library(filename: str, signatures: dict[str, tuple], jit: bool | None = None,
                     flags: tuple[str, ...] = COMPILER_FLAGS) -> ctypes.CDLL | None:
    """`library` of the packaged C file `filename` (csrc/), named by its stem; cached by a hash of
    its text and the flags like any other source."""
    return library(Path(filename).stem, packaged_source(filename), jit, flags, signatures)


def _load(job: Job, jit: bool | None):
    """The library of a job (jit True: compiled now whatever the build policy)."""
    if jit:
        with build_cache.building("wait"):
            return build_cache.load(job)
    return build_cache.load(job)


def _ran(name: str, kernel, how: str):
    _KERNELS[name] = how
    return kernel


def pointer(array: np.ndarray) -> ctypes.c_void_p:
    """The address of a contiguous float64 array, for a C function (the caller keeps the array
    referenced until the call returns)."""
    return ctypes.c_void_p(array.ctypes.data)


class Batched:
    """An SX function evaluated at n points: `batched(*inputs)` with each batched input an
    (nnz, n) array (one column per point) and each shared input its nonzeros; returns the
    outputs as (nnz, n) arrays (every entry of the outputs, dense).

    `jit`: True requires the SIMD loop; None falls back to CasADi's C code mapped over the
    points (`compiled`), then to the virtual machine; False uses the virtual machine."""

    def __init__(self, name: str, inputs: list, outputs: list, shared=(), jit: bool | None = None):
        self.shared = frozenset(shared)
        inputs, outputs = [ca.vec(x) for x in inputs], [ca.vec(ca.densify(y)) for y in outputs]
        # the binary is identified by the function as given; CasADi's CSE (0.15 s on the interval
        # Newton kernel, against 3 ms without) runs only where code is generated or evaluated
        plain = ca.Function(name, inputs, outputs)
        self.sizes_out = [plain.nnz_out(j) for j in range(plain.n_out())]
        self._work = plain.n_instructions()
        self._native, self._scalar, self._mapped = None, None, {}
        job = Job("batched", name, (BATCHED_FLAGS, SERIAL_BATCHED_FLAGS), functions=(plain.serialize(),),
                  shared=tuple(sorted(self.shared)), generator=_generator_identity())
        fallback = jit
        if jit is not False:
            try:
                self._library = ctypes.CDLL(str(_load(job, jit)))
                self._native = getattr(self._library, name)
                self._native.restype = None
                self._native.argtypes = ([ctypes.c_long, ctypes.c_long, ctypes.c_int]
                                         + [ctypes.c_void_p] * (len(inputs) + len(outputs)))
                _ran(name, self, "compiled")
            except NotImplementedError:
                if jit:
                    raise
            except NotBuilt:
                fallback = False            # not waited for: the virtual machine, no scalar build either
            except (OSError, subprocess.SubprocessError):
                if jit:
                    raise
        if self._native is None:     # CasADi's code mapped over the points, or the virtual machine
            self._scalar = compiled(ca.Function(name + "_scalar", inputs, outputs, {"cse": True}), fallback)
            _ran(name, self, _KERNELS.pop(name + "_scalar"))

    @property
    def native(self) -> bool:
        """Evaluated by the SIMD loop (else by the scalar fallback)."""
        return self._native is not None

    def __call__(self, *inputs) -> list[np.ndarray]:
        n = next(np.shape(x)[1] for j, x in enumerate(inputs) if j not in self.shared)
        if self._native is None:
            if n not in self._mapped:
                self._mapped[n] = self._scalar.map(n, "thread", THREADS) if THREADS > 1 else self._scalar.map(n)
            out = self._mapped[n](*[np.reshape(x, (-1, 1)) if j in self.shared else x
                                    for j, x in enumerate(inputs)])
            return [np.asarray(y) for y in (out if isinstance(out, tuple) else (out,))]
        args = [np.ascontiguousarray(x, dtype=float) for x in inputs]
        results = [np.empty((size, n)) for size in self.sizes_out]
        self._native(ctypes.c_long(n), ctypes.c_long(n), ctypes.c_int(self.threads(n)),
                     *[pointer(a) for a in args], *[pointer(r) for r in results])
        return results

    def threads(self, n: int) -> int:
        """Threads evaluating n points."""
        return min(THREADS, max(1, n * self._work // MIN_WORK_PER_THREAD))

    @property
    def address(self) -> int | None:
        """The SIMD loop's C function `name(n, stride, threads, inputs..., outputs...)`, for C callers
        (None without it)."""
        return None if self._native is None else ctypes.cast(self._native, ctypes.c_void_p).value


class InPlace:
    """A CasADi function evaluated on preallocated numpy arrays, without DM conversions (which
    cost tens of ms for large arrays): `f(*inputs)` returns the outputs as dense arrays, sparse
    ones scattered from their nonzeros."""

    def __init__(self, function: ca.Function):
        self._buffer, self._evaluate = function.buffer()
        self.args = [np.zeros(function.nnz_in(i)) for i in range(function.n_in())]
        self.nonzeros = [np.zeros(function.nnz_out(i)) for i in range(function.n_out())]
        for i, a in enumerate(self.args):
            self._buffer.set_arg(i, memoryview(a))
        for i, r in enumerate(self.nonzeros):
            self._buffer.set_res(i, memoryview(r))
        self._shapes = [function.size_out(i) for i in range(function.n_out())]
        self._triplets = [function.sparsity_out(i).get_triplet() for i in range(function.n_out())]

    def __call__(self, *values) -> list[np.ndarray]:
        for a, v in zip(self.args, values):
            a[:] = np.ravel(v, order="F")
        self._evaluate()
        out = []
        for nz, shape, (rows, cols) in zip(self.nonzeros, self._shapes, self._triplets):
            dense = np.zeros(shape)
            dense[rows, cols] = nz
            out.append(dense)
        return out


def concurrently(*calls):
    """The results of the calls, run on THREADS threads (CasADi releases the GIL while it
    evaluates, e.g. two CVODES integrations); the first exception raised is raised. Called from
    one of those threads, the calls run in it, one after the other (the pool is busy)."""
    if THREADS == 1 or len(calls) == 1 or threading.current_thread().name.startswith(_POOL_PREFIX):
        return [call() for call in calls]
    futures = [_pool().submit(call) for call in calls]
    return [future.result() for future in futures]


def shared_out(function, items: list, lanes: int) -> list:
    """[function(lane, *item) for item in items], the items shared out over `lanes` lanes (item i on
    lane i % lanes, each lane's items one after the other, the lanes `concurrently`)."""
    items = list(items)
    done = concurrently(*(lambda lane=lane: [function(lane, *item) for item in items[lane::lanes]]
                          for lane in range(min(lanes, len(items)))))
    out = [None] * len(items)
    for lane, results in enumerate(done):
        out[lane::lanes] = results
    return out


@functools.lru_cache(maxsize=1)
def _pool() -> ThreadPoolExecutor:
    return ThreadPoolExecutor(THREADS, thread_name_prefix=_POOL_PREFIX)


_POOL_PREFIX = "thorax_ocp_pool"


__all__ = ["compiled", "compiled_soon", "library", "packaged_library", "packaged_source", "VECTOR_FLAGS", "PARALLEL_FLAGS", "pointer",
           "Batched", "InPlace", "concurrently", "shared_out", "kernels", "THREADS"]
