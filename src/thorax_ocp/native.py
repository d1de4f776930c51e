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

It knows nothing of the model or the NLP: `model` (outputs along an orbit),
`simulate` (the CVODES right-hand sides), `collocation` (interval Jacobians),
`newton` (the Newton kernels), `orbit` and `codesign` use it.

Binaries are kept in the kernel cache of module `build` (once per machine); what happens
where one is missing (compile now, compile in the background, or not at all) is its build
policy. Where a kernel is not compiled, the function runs on CasADi's virtual machine (and
the hand-written C on its numpy twin): the same operations, equal to round-off (the compiler
may fuse multiply-adds). `compiled_soon` compiles whatever the policy (but `never`), for a
function whose every bit matters. `kernels()` says which ran.
"""
from __future__ import annotations

import ctypes
import functools
import inspect
import math
import os
import subprocess
from concurrent.futures import ThreadPoolExecutor
from importlib import resources
from pathlib import Path
from typing import Callable

import casadi as ca
import numpy as np

from . import build
from .build import Job, NotBuilt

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
BLOCK = 64                      # points of a batched loop that one thread takes at a time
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
        path = build.soon(job) if soon and not jit else functools.partial(_load, job, jit)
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
        with build.building("wait"):
            return build.load(job)
    return build.load(job)


def _ran(name: str, kernel, how: str):
    _KERNELS[name] = how
    return kernel


def pointer(array: np.ndarray) -> ctypes.c_void_p:
    """The address of a contiguous float64 array, for a C function (the caller keeps the array
    referenced until the call returns)."""
    return ctypes.c_void_p(array.ctypes.data)


# --------------------------------------------------------------------------
# Batched evaluation
# --------------------------------------------------------------------------
_UNARY = {ca.OP_ASSIGN: "{0}", ca.OP_NEG: "(-{0})", ca.OP_SQ: "({0}*{0})", ca.OP_TWICE: "(2.0*{0})",
          ca.OP_INV: "(1.0/{0})", ca.OP_NOT: "(double)(!{0})", ca.OP_SIGN: "(double)(({0}>0)-({0}<0))"}
_BINARY = {ca.OP_ADD: "({0}+{1})", ca.OP_SUB: "({0}-{1})", ca.OP_MUL: "({0}*{1})", ca.OP_DIV: "({0}/{1})",
           ca.OP_LT: "(double)({0}<{1})", ca.OP_LE: "(double)({0}<={1})", ca.OP_EQ: "(double)({0}=={1})",
           ca.OP_NE: "(double)({0}!={1})", ca.OP_AND: "(double)({0}&&{1})", ca.OP_OR: "(double)({0}||{1})",
           ca.OP_IF_ELSE_ZERO: "({0}?{1}:0.0)"}
# elementary functions: C name, arity, has a libmvec vector variant
_MATH = {ca.OP_SQRT: ("sqrt", 1, False), ca.OP_FABS: ("fabs", 1, False), ca.OP_FLOOR: ("floor", 1, False),
         ca.OP_CEIL: ("ceil", 1, False), ca.OP_FMIN: ("fmin", 2, False), ca.OP_FMAX: ("fmax", 2, False),
         ca.OP_COPYSIGN: ("copysign", 2, False),
         ca.OP_SIN: ("sin", 1, True), ca.OP_COS: ("cos", 1, True), ca.OP_TAN: ("tan", 1, True),
         ca.OP_EXP: ("exp", 1, True), ca.OP_LOG: ("log", 1, True), ca.OP_POW: ("pow", 2, True),
         ca.OP_ASIN: ("asin", 1, True), ca.OP_ACOS: ("acos", 1, True), ca.OP_ATAN: ("atan", 1, True),
         ca.OP_ATAN2: ("atan2", 2, True), ca.OP_SINH: ("sinh", 1, True), ca.OP_COSH: ("cosh", 1, True),
         ca.OP_TANH: ("tanh", 1, True), ca.OP_ERF: ("erf", 1, True)}


def _constant(value: float) -> str:
    if math.isnan(value):
        return "NAN"
    if math.isinf(value):
        return "INFINITY" if value > 0 else "(-INFINITY)"
    return repr(float(value))


def batched_source(function: ca.Function, shared: frozenset[int]) -> str:
    """C source of `name(n, stride, inputs..., outputs...)`: the SX `function` (vector inputs and
    outputs) at n points, as one loop over the points; nonzero k of batched input j at point i is
    a_j[k*stride + i], of shared inputs a_j[k]; outputs r_j[k*stride + i]. Raises
    NotImplementedError for an instruction it does not know."""
    name, body, vector_math = function.name(), [], set()
    constant_of: dict[int, float] = {}
    for k in range(function.n_instructions()):
        op, i, o = function.instruction_id(k), function.instruction_input(k), function.instruction_output(k)
        w = [f"w{j}" for j in i]
        if op == ca.OP_OUTPUT:
            body.append(f"r{o[0]}[{o[1]}*s] = w{i[0]};")
            continue
        if op == ca.OP_CONST:
            expression = _constant(function.instruction_constant(k))
        elif op == ca.OP_INPUT:
            expression = f"a{i[0]}[{i[1]}]" if i[0] in shared else f"a{i[0]}[{i[1]}*s]"
        elif op == ca.OP_CONSTPOW and constant_of.get(i[1]) in (2.0, 3.0):
            expression = "*".join([w[0]] * int(constant_of[i[1]]))
        elif op == ca.OP_CONSTPOW:
            expression = f"pow({w[0]},{w[1]})"
            vector_math.add("pow")
        elif op in _UNARY:
            expression = _UNARY[op].format(*w)
        elif op in _BINARY:
            expression = _BINARY[op].format(*w)
        elif op in _MATH:
            c_name, arity, vector = _MATH[op]
            expression = f"{c_name}({', '.join(w[:arity])})"
            if vector:
                vector_math.add(c_name)
        else:
            raise NotImplementedError(f"SX operation {op} in {name}")
        constant_of.pop(o[0], None)
        if op == ca.OP_CONST:
            constant_of[o[0]] = function.instruction_constant(k)
        body.append(f"w{o[0]} = {expression};")
    arity = {c_name: a for c_name, a, _ in _MATH.values()}
    n_in, n_out = function.n_in(), function.n_out()
    parameters = ", ".join(["long n", "long s", "int threads"]
                           + [f"const double* restrict a{j}" if j in shared else f"const double* restrict a{j}_"
                              for j in range(n_in)]
                           + [f"double* restrict r{j}_" for j in range(n_out)])
    return "\n".join([
        "#include <math.h>",
        *(f"#pragma omp declare simd notinbranch\nextern double {f}({', '.join(['double'] * arity[f])});"
          for f in sorted(vector_math)),
        f"void {name}({parameters}) {{",
        # blocks of BLOCK points, handed to the threads as they come free (a core slowed by another
        # process does not hold the others up); the same blocks on any number of threads, so the
        # same points fall in a vector loop's remainder and the results do not depend on it
        f"  long blocks = (n + {BLOCK - 1}) / {BLOCK};",
        "  #pragma omp parallel for schedule(dynamic, 1) num_threads(threads)",
        "  for (long b = 0; b < blocks; ++b) {",
        f"    long lo = b * {BLOCK}, hi = lo + {BLOCK} < n ? lo + {BLOCK} : n;",
        "    #pragma omp simd",
        "    for (long i = lo; i < hi; ++i) {",
        *(f"      const double* a{j} = a{j}_ + i;" for j in range(n_in) if j not in shared),
        *(f"      double* r{j} = r{j}_ + i;" for j in range(n_out)),
        f"      double {', '.join(f'w{j}' for j in range(function.sz_w()))};",
        *("      " + line for line in body),
        "    }", "  }", "}", ""])


@functools.lru_cache(maxsize=1)
def _generator_identity() -> str:
    """The code generator of the batched loops (its binaries are identified by their functions)."""
    return inspect.getsource(batched_source) + repr((_UNARY, _BINARY, _MATH, BLOCK))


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
    evaluates, e.g. two CVODES integrations); the first exception raised is raised."""
    if THREADS == 1 or len(calls) == 1:
        return [call() for call in calls]
    futures = [_pool().submit(call) for call in calls]
    return [future.result() for future in futures]


@functools.lru_cache(maxsize=1)
def _pool() -> ThreadPoolExecutor:
    return ThreadPoolExecutor(THREADS, thread_name_prefix="thorax_ocp")


__all__ = ["compiled", "compiled_soon", "library", "packaged_library", "packaged_source", "VECTOR_FLAGS", "PARALLEL_FLAGS", "pointer",
           "Batched", "InPlace", "batched_source", "concurrently", "kernels", "THREADS"]
