/* The condensed periodic Newton step of thorax_ocp.newton (docs/model.md §6: the collocation
   equations with x(T) = x(0)): the chain of the interval maps around the cycle, the condensed
   (nx + 1 + ne) x (nx + 1 + ne) step, and a whole Newton iteration (interval kernel, chain, step) as
   one call. Loaded with ctypes (thorax_ocp.kernels.machine_code.packaged_library); numpy twins in orbit/newton.py
   (_chain, _step) are used when no compiler works.

   The exported names are the library's own: a plain `step` would bind to glibc's regexp `step`.
   Layouts: `col` as Linearization.columns (row-major rows x N, one column per interval), G row-major
   (N+1) x nx x w, w = nx + ne + 2; per interval the events at its segment's ends (lo, hi; -1: none)
   and coef = (dh/de_lo, dh/de_hi, dt/de_lo, dt/de_hi). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
void condensed_chain(long N, long nx, long ne, const double* col, const long* lo, const long* hi, const double* coef,
           double* G) {
  long w = nx + ne + 2, a = nx * nx, R = w - 1;
  double out[nx * w];                                  /* G_{k+1}, built apart from G_k (no aliasing) */
  memset(G, 0, sizeof(double) * nx * w);
  for (long r = 0; r < nx; ++r) G[r * w + r] = 1.0;
  for (long k = 0; k < N; ++k) {
    const double* g = G + k * nx * w;
    const double* cf = coef + 4 * k;
    long last = hi[k] >= 0 ? nx + 1 + hi[k] : R - 1;     /* later events' columns are still zero */
    memset(out, 0, sizeof out);
    for (long r = 0; r < nx; ++r) {
      double* o = out + r * w;
      for (long j = 0; j < nx; ++j) {
        double m = col[(j * nx + r) * N + k];
        const double* in = g + j * w;
        for (long c = 0; c <= last; ++c) o[c] += m * in[c];
        o[R] += m * in[R];
      }
      o[nx] += col[(a + r) * N + k];
      o[R] += col[(a + 3 * nx + r) * N + k];
      double fh = col[(a + nx + r) * N + k], ft = col[(a + 2 * nx + r) * N + k];
      if (lo[k] >= 0) o[nx + 1 + lo[k]] += fh * cf[0] + ft * cf[2];
      if (hi[k] >= 0) o[nx + 1 + hi[k]] += fh * cf[1] + ft * cf[3];
    }
    memcpy(G + (k + 1) * nx * w, out, sizeof out);
  }
}
/* rowZ: nx x nodes (row-major); m right-hand sides (flag_i, r_i); event q holds z[ecomp] at the start
   of interval enode[q] (residual eres[q], target slope edl[q] per unit lambda); dZ: m x nx x nodes,
   de: m x ne;
   returns 1 if the cycle system is singular (2 if out of memory). The arclength row
   sum_k e_k^T G_k is accumulated by the adjoint recursion y_k = e_k + M_k^T y_{k+1} (y_N = 0),
   the interval starts G_k v rebuilt by the chain's own recursion (G is read only at the end
   and at the events); the stage terms are loops over the intervals, in SIMD. */
#define STEP_WORK(N, nx, d) (((nx) * (d) + 2 * (nx) + 6) * (N))      /* doubles of work space of a step */
/* the arclength row (w = nx + ne + 2 entries): needs the columns, not G */
static void step_row(long N, long nx, long d, long ne, const double* col, const long* lo, const long* hi,
                     const double* coef, const double* rowZ, double row_lam, double* work, double* row) {
  long w = nx + ne + 2, R = w - 1, ns = nx * d, a = nx * nx, b = a + 4 * nx;
  double y[nx], yk[nx];
  double *W = work, *E = W + ns * N, *S = E + nx * N;
  for (long x = 0; x < nx; ++x)            /* the row's weights per interval: start E, stages W */
    for (long k = 0; k < N; ++k) {
      const double* rz = rowZ + x * N * (d + 1) + k * (d + 1);
      E[x * N + k] = rz[0];
      for (long j = 0; j < d; ++j) W[(j * nx + x) * N + k] = rz[1 + j];
    }
  for (long x = 0; x < nx + 4; ++x) {      /* e_k, then the stages' own (lambda, h, t, residual) terms */
    double* out = x < nx ? E + x * N : S + (x - nx) * N;
    if (x >= nx) memset(out, 0, sizeof(double) * N);
    for (long s = 0; s < ns; ++s) {
      const double* cs = col + (b + x * ns + s) * N;
      const double* ws = W + s * N;
      for (long k = 0; k < N; ++k) out[k] += cs[k] * ws[k];
    }
  }
  memset(row, 0, sizeof(double) * w);
  memset(y, 0, sizeof y);
  for (long k = N - 1; k >= 0; --k) {
    const double* cf = coef + 4 * k;
    double fl = S[k], fh = S[N + k], ft = S[2 * N + k], fr = S[3 * N + k];
    for (long x = 0; x < nx; ++x) {                     /* y_{k+1}^T (forcing of interval k) */
      fl += y[x] * col[(a + x) * N + k];
      fh += y[x] * col[(a + nx + x) * N + k];
      ft += y[x] * col[(a + 2 * nx + x) * N + k];
      fr += y[x] * col[(a + 3 * nx + x) * N + k];
    }
    row[nx] += fl;
    row[R] += fr;
    if (lo[k] >= 0) row[nx + 1 + lo[k]] += fh * cf[0] + ft * cf[2];
    if (hi[k] >= 0) row[nx + 1 + hi[k]] += fh * cf[1] + ft * cf[3];
    for (long j = 0; j < nx; ++j) {
      double acc = E[j * N + k];
      for (long r = 0; r < nx; ++r) acc += col[(j * nx + r) * N + k] * y[r];
      yk[j] = acc;
    }
    memcpy(y, yk, sizeof y);
  }
  for (long x = 0; x < nx; ++x) row[x] = y[x];           /* G_0 = [I | 0] */
  row[nx] += row_lam;
}
/* the rest of the step, from the row: the cycle system at G's end and events, and the corrections */
static int step_solve(long N, long nx, long d, long ne, const double* col, const double* G, const long* lo,
                      const long* hi, const double* coef, const long* enode, const long* ecomp, const double* eres,
                      const double* edl, const double* row, long m, const double* flag, const double* rhs,
                      double* work, double* dZ, double* dlam, double* de) {
  long w = nx + ne + 2, R = w - 1, n1 = nx + 1 + ne, ns = nx * d, a = nx * nx, b = a + 4 * nx;
  double A[n1 * n1], B[n1 * m], start[nx], v[n1];
  double *W = work, *X = W + (ns + nx + 4) * N, *DH = X + nx * N, *DT = DH + N;
  const double* gN = G + N * nx * w;
  for (long r = 0; r < nx; ++r) {
    for (long c = 0; c < n1; ++c) A[r * n1 + c] = gN[r * w + c] - (r == c);
    for (long i = 0; i < m; ++i) B[r * m + i] = -gN[r * w + R] * flag[i];
  }
  for (long c = 0; c < n1; ++c) A[nx * n1 + c] = row[c];
  for (long i = 0; i < m; ++i) B[nx * m + i] = rhs[i] - row[R] * flag[i];
  for (long q = 0; q < ne; ++q) {
    const double* gq = G + enode[q] * nx * w + ecomp[q] * w;
    long r = nx + 1 + q;
    for (long c = 0; c < n1; ++c) A[r * n1 + c] = gq[c];
    A[r * n1 + nx] -= edl[q];
    for (long i = 0; i < m; ++i) B[r * m + i] = -(eres[q] + gq[R]) * flag[i];
  }
  for (long c = 0; c < n1; ++c) {          /* Gaussian elimination, partial pivoting */
    long p = c;
    for (long r = c + 1; r < n1; ++r) if (fabs(A[r * n1 + c]) > fabs(A[p * n1 + c])) p = r;
    if (!(fabs(A[p * n1 + c]) > 0.0) || !isfinite(A[p * n1 + c])) return 1;
    if (p != c) {
      for (long j = 0; j < n1; ++j) { double t = A[c * n1 + j]; A[c * n1 + j] = A[p * n1 + j]; A[p * n1 + j] = t; }
      for (long i = 0; i < m; ++i) { double t = B[c * m + i]; B[c * m + i] = B[p * m + i]; B[p * m + i] = t; }
    }
    for (long r = c + 1; r < n1; ++r) {
      double f = A[r * n1 + c] / A[c * n1 + c];
      for (long j = c; j < n1; ++j) A[r * n1 + j] -= f * A[c * n1 + j];
      for (long i = 0; i < m; ++i) B[r * m + i] -= f * B[c * m + i];
    }
  }
  for (long c = n1 - 1; c >= 0; --c)
    for (long i = 0; i < m; ++i) {
      double acc = B[c * m + i];
      for (long j = c + 1; j < n1; ++j) acc -= A[c * n1 + j] * B[j * m + i];
      B[c * m + i] = acc / A[c * n1 + c];
    }
  for (long i = 0; i < m; ++i) {
    double f = flag[i];
    for (long c = 0; c < n1; ++c) v[c] = B[c * m + i];
    double dl = B[nx * m + i];                          /* = v[nx] */
    double* out = dZ + i * N * (d + 1) * nx;
    dlam[i] = dl;
    for (long q = 0; q < ne; ++q) de[i * ne + q] = v[nx + 1 + q];
    for (long x = 0; x < nx; ++x) start[x] = v[x];      /* G_0 v */
    for (long k = 0; k < N; ++k) {                      /* G_{k+1} v = M_k G_k v + forcing_k */
      const double* cf = coef + 4 * k;
      double dh = 0.0, dt = 0.0;
      if (lo[k] >= 0) { dh += cf[0] * v[nx + 1 + lo[k]]; dt += cf[2] * v[nx + 1 + lo[k]]; }
      if (hi[k] >= 0) { dh += cf[1] * v[nx + 1 + hi[k]]; dt += cf[3] * v[nx + 1 + hi[k]]; }
      DH[k] = dh;
      DT[k] = dt;
      for (long x = 0; x < nx; ++x) X[x * N + k] = out[x * N * (d + 1) + k * (d + 1)] = start[x];
      for (long r = 0; r < nx; ++r) {
        double acc = col[(a + r) * N + k] * dl + col[(a + nx + r) * N + k] * dh
                   + col[(a + 2 * nx + r) * N + k] * dt + col[(a + 3 * nx + r) * N + k] * f;
        for (long j = 0; j < nx; ++j) acc += col[(j * nx + r) * N + k] * X[j * N + k];
        start[r] = acc;
      }
    }
    for (long s = 0; s < ns; ++s) {                     /* the stages, interval by interval */
      const double *cl = col + (b + nx * ns + s) * N, *ch = col + (b + (nx + 1) * ns + s) * N,
                   *ct = col + (b + (nx + 2) * ns + s) * N, *cr = col + (b + (nx + 3) * ns + s) * N;
      double* acc = W + s * N;
      for (long k = 0; k < N; ++k) acc[k] = cl[k] * dl + ch[k] * DH[k] + ct[k] * DT[k] + cr[k] * f;
      for (long c = 0; c < nx; ++c) {
        const double *cs = col + (b + c * ns + s) * N, *xs = X + c * N;
        for (long k = 0; k < N; ++k) acc[k] += cs[k] * xs[k];
      }
      double* o = out + (s % nx) * N * (d + 1) + 1 + s / nx;      /* stage s / nx, component s % nx */
      for (long k = 0; k < N; ++k) o[k * (d + 1)] = acc[k];
    }
  }
  return 0;
}
int condensed_step(long N, long nx, long d, long ne, const double* col, const double* G, const long* lo,
                   const long* hi, const double* coef, const long* enode, const long* ecomp, const double* eres,
                   const double* edl, const double* rowZ, double row_lam, long m, const double* flag,
                   const double* rhs, double* dZ, double* dlam, double* de) {
  double row[nx + ne + 2];
  double* work = malloc(sizeof(double) * STEP_WORK(N, nx, d));
  if (!work) return 2;
  step_row(N, nx, d, ne, col, lo, hi, coef, rowZ, row_lam, work, row);
  int code = step_solve(N, nx, d, ne, col, G, lo, hi, coef, enode, ecomp, eres, edl, row, m, flag, rhs, work,
                        dZ, dlam, de);
  free(work);
  return code;
}
typedef void (*kernel_t)(long, long, int, const double*, const double*, const double*, const double*,
                         const double*, const double*, double*);
/* One Newton iteration (PeriodicNewton.correct): the interval kernel at Z (nx x nodes, row-major) on
   the widths h, the chain, the events' residuals z[ecomp](event) - esign * stop, and the step with
   one right-hand side rhs (flag 1); `in`: work space for the kernel's inputs, (d + 3) nx N + 2 N */
int condensed_iterate(long N, long nx, long d, long ne, void* kernel, int threads, const double* Z, const double* h,
            const double* p, const double* dp, const long* lo, const long* hi, const double* coef,
            const long* enode, const long* ecomp, const double* esign, double stop, const double* edl,
            const double* rowZ, double row_lam, double rhs, double* in, double* col, double* G, double* eres,
            double* dZ, double* dlam, double* de) {
  long Nn = N * (d + 1), ni = (d + 1) * nx;
  double *zk = in, *zn = zk + ni * N, *hk = zn + nx * N, *tk = hk + N, t = 0.0, flag = 1.0;
  for (long x = 0; x < nx; ++x)
    for (long k = 0; k < N; ++k) {
      const double* z = Z + x * Nn + k * (d + 1);
      for (long j = 0; j <= d; ++j) zk[(j * nx + x) * N + k] = z[j];
      zn[x * N + k] = Z[x * Nn + ((k + 1) % N) * (d + 1)];
    }
  for (long k = 0; k < N; ++k) { hk[k] = h[k]; tk[k] = t; t += h[k]; }
  ((kernel_t)kernel)(N, N, threads, zk, zn, hk, tk, p, dp, col);
  double row[nx + ne + 2];
  double* work = malloc(sizeof(double) * STEP_WORK(N, nx, d));
  if (!work) return 2;
#ifdef _OPENMP
  #pragma omp parallel sections num_threads(threads > 1 ? 2 : 1)      /* the row needs no G */
#endif
  {
#ifdef _OPENMP
    #pragma omp section
#endif
    condensed_chain(N, nx, ne, col, lo, hi, coef, G);
#ifdef _OPENMP
    #pragma omp section
#endif
    step_row(N, nx, d, ne, col, lo, hi, coef, rowZ, row_lam, work, row);
  }
  for (long q = 0; q < ne; ++q) eres[q] = Z[ecomp[q] * Nn + enode[q] * (d + 1)] - esign[q] * stop;
  int code = step_solve(N, nx, d, ne, col, G, lo, hi, coef, enode, ecomp, eres, edl, row, 1, &flag, &rhs, work,
                        dZ, dlam, de);
  free(work);
  return code;
}
