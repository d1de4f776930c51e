"""C source of a batched kernel: a CasADi SX function written as the body of one SIMD loop over many
points (`#pragma omp simd`), the elementary functions of glibc's vector math library (libmvec),
with OpenMP blocks of BLOCK points for threads. Text only: `kernels.machine_code` compiles it.
"""
from __future__ import annotations

import functools
import inspect
import math

import casadi as ca

BLOCK = 64                      # points of a batched loop that one thread takes at a time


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
