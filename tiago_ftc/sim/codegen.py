"""Compile the closed-loop step to C with a horizon driver, and call it through ctypes.

CasADi's virtual machine already runs ``mapaccum`` without Python per step; generated C is
faster, and a small C driver that loops over the samples lets the whole horizon run on NumPy
buffers with no conversion (CasADi's DM ↔ NumPy conversions cost more than the simulation).

This module generates the source and loads a built library; compiling and caching the shared
object is the pipeline's job (:mod:`tiago_ftc.pipeline.compile_cache`).
"""

from __future__ import annotations

import ctypes
import os
import shutil
from pathlib import Path

import casadi as ca
import numpy as np

from tiago_ftc.sim.lanes import lanes_declaration, lanes_source, lanes_unit
from tiago_ftc.sim.recipe import BatchInputs

__all__ = [
    "compiler_available",
    "CompiledLoop",
    "generate_source",
    "generate_sources",
    "CFLAGS",
    "loop_cflags",
]

#: Symbol of the optional premise function compiled beside the step (batched sweeps).
PREMISES_NAME = "true_premises"

#: No -march=native and no FMA contraction: results do not depend on the CPU's extensions.
#: -O2: as fast as -O3 and faster than -O1 on the loops, at a modest compile time. A batch
#: that would spend longer compiling than simulating runs hybrid instead (pipeline.batch).
CFLAGS = ["-O2", "-ffp-contract=off", "-fPIC", "-shared"]


def loop_cflags() -> list[str]:
    """:data:`CFLAGS` with the optimisation level of ``$TIAGO_FTC_OPT_LEVEL`` (0–3) if set.

    -O0 compiles about twice as fast and runs about five times slower (short runs, tests);
    without FMA contraction every level gives the same numbers. Part of the compile-cache key.
    """
    level = os.environ.get("TIAGO_FTC_OPT_LEVEL")
    if level is None:
        return list(CFLAGS)
    if level not in ("0", "1", "2", "3"):
        raise ValueError(f"TIAGO_FTC_OPT_LEVEL must be 0, 1, 2 or 3, got {level!r}")
    return [f"-O{level}", *CFLAGS[1:]]


_DRIVER = r"""
#include <stdlib.h>
#include <string.h>

/* Run N samples: s(k+1), log(k) = {name}(s(k), u(k)); row-major buffers. */
CASADI_SYMBOL_EXPORT int tiago_ftc_run(const casadi_real* x0, const casadi_real* U,
                                       casadi_real* S, casadi_real* Y, long long N) {{
  const casadi_real* arg[{sz_arg}];
  casadi_real* res[{sz_res}];
  casadi_int* iw = (casadi_int*) malloc(sizeof(casadi_int) * ({sz_iw} + 1));
  casadi_real* w = (casadi_real*) malloc(sizeof(casadi_real) * ({sz_w} + 1));
  casadi_real s[{ns}];
  long long k;
  int flag = 0;
  if (!iw || !w) {{ free(iw); free(w); return -1; }}
  memcpy(s, x0, sizeof(casadi_real) * {ns});
  for (k = 0; k < N; ++k) {{
    arg[0] = s;
    arg[1] = U + k * {nu};
    res[0] = S + k * {ns};
    res[1] = Y + k * {ny};
    if ({name}(arg, res, iw, w, 0)) {{ flag = 1; break; }}
    memcpy(s, S + k * {ns}, sizeof(casadi_real) * {ns});
  }}
  free(iw);
  free(w);
  return flag;
}}
"""


_BATCH_DRIVER = r"""
#include <math.h>

#define TFTC_L {lanes}
#define TFTC_NS {ns}
#define TFTC_NU {nu}
#define TFTC_NY {ny}
#define TFTC_NP {np}

/* Run R runs of N samples (sweeps): run r starts from X0 + r*ns. Its inputs come in parts
   (tiago_ftc.sim.recipe): entry j of sample k's input vector is, for recipe row (kind, a, b),
     0: G[k*g + a]                         shared by every run (the reference),
     1: P[(r*N + k)*p + a]                 the run's own per-sample values,
     2: C[r*c + a]                         the run's constants,
     3: P[(r*N + k)*p + a] * C[r*c + b]    (the force components, the scaled noise),
     4: -(P[(r*N + k)*p + a] * C[r*c + b]),
   the products NumPy forms when it builds a single run's inputs: the same bits.
   Each sample's signals are x = [log (ny), premises of the plant's true state (np), evaluated
   on the state the log describes: by {prem}, or within the vector step]. The run diverges at the first sample whose log
   is not finite or where |x[dcol[d]]*dpar[2d]| > dpar[2d+1] for a rule d; that sample is its
   last: nvalid[r] = k + 1 (N without divergence), and the run stops there. It keeps the m
   entries cols[] of x as signals (signal j of run r at sample k is Y[(r*m + j)*N + k], NaN
   after the last valid sample): the metrics are computed from them (tiago_ftc.evaluate.batch).
   The runs go TFTC_L at a time, one per lane of the vector step tiago_ftc_lanes (tiago_ftc.sim
   .lanes); a group with few runs still running (the last group, or after divergences) steps
   them one by one on {name}, the same function as in tiago_ftc_run. Every lane does the scalar
   step's operations: the same numbers, bit for bit, either way. */
CASADI_SYMBOL_EXPORT int tiago_ftc_run_batch(const casadi_real* X0, const long long* recipe,
                                             const casadi_real* G, long long g,
                                             const casadi_real* P, long long p,
                                             const casadi_real* C, long long c,
                                             const long long* cols, long long m, casadi_real* Y,
                                             const long long* dcol, const casadi_real* dpar,
                                             long long nd, long long* nvalid,
                                             long long R, long long N) {{
  const casadi_real* arg[{sz_arg}];
  casadi_real* res[{sz_res}];
  casadi_int* iw = (casadi_int*) malloc(sizeof(casadi_int) * ({sz_iw} + 1));
  casadi_real* w = (casadi_real*) malloc(sizeof(casadi_real) * ({sz_w} + 1));
  /* lane l of every vector is run r0 + l: state, next state, input, and the signals x =
     [log, premises] (the vector step's own layout; one-lane drivers use one-element arrays) */
  tiago_ftc_vd sv[TFTC_NS], s1v[TFTC_NS], uv[TFTC_NU], xv[TFTC_NY + TFTC_NP];
  /* one lane stepped alone: its state, input, next state, log and premises */
  casadi_real s0[TFTC_NS], u0[TFTC_NU], s10[TFTC_NS], y0[TFTC_NY], z0[TFTC_NP];
  casadi_real cx[TFTC_L][TFTC_NU];  /* per lane: the constants of the product entries */
  int live[TFTC_L], fin[TFTC_L];
  /* the recipe as blocks of consecutive entries (j0, a0, b0, db, len) by kind, read once:
     per sample only contiguous copies and products remain */
  long long blk[5][TFTC_NU][5], nb[5] = {{0, 0, 0, 0, 0}};
  long long r0, k, j, i, q;
  int flag = 0, whole = (p == TFTC_NU), l;
  if (!iw || !w) {{ free(iw); free(w); return -1; }}
  for (j = 0; j < TFTC_NU; ++j) {{
    const long long kind = recipe[3 * j], a = recipe[3 * j + 1], b = recipe[3 * j + 2];
    long long* last;
    if (kind < 0 || kind > 4) {{ free(iw); free(w); return -2; }}
    whole = whole && kind == 1 && a == j;
    last = nb[kind] ? blk[kind][nb[kind] - 1] : 0;
    if (last && last[0] + last[4] == j && last[1] + last[4] == a
        && (last[4] == 1 ? (b - last[2] == 0 || b - last[2] == 1)
                         : b == last[2] + last[3] * last[4])) {{
      if (last[4] == 1) last[3] = b - last[2];
      ++last[4];
    }} else {{
      long long* n = blk[kind][nb[kind]++];
      n[0] = j; n[1] = a; n[2] = b; n[3] = 0; n[4] = 1;
    }}
  }}
  for (j = 0; j < nd; ++j) {{
    if (dcol[j] < 0 || dcol[j] >= {ny} + {np}) {{ free(iw); free(w); return -3; }}
  }}
  for (j = 0; j < m; ++j) {{
    if (cols[j] < 0 || cols[j] >= {ny} + {np}) {{ free(iw); free(w); return -3; }}
  }}
#define TFTC_X(i) xv[(i)][l]  /* entry i of lane l's signals */
  for (r0 = 0; r0 < R && !flag; r0 += TFTC_L) {{
    const int nl = R - r0 < TFTC_L ? (int) (R - r0) : TFTC_L;  /* lanes of this group */
    int running = nl;
    for (l = 0; l < nl; ++l) {{
      const long long r = r0 + l;
      const casadi_real* cr = C + r * c;
      for (j = 0; j < TFTC_NS; ++j) sv[j][l] = X0[r * TFTC_NS + j];
      for (i = 0; i < nb[2]; ++i)
        for (q = 0; q < blk[2][i][4]; ++q) uv[blk[2][i][0] + q][l] = cr[blk[2][i][1] + q];
      for (j = 3; j <= 4; ++j)
        for (i = 0; i < nb[j]; ++i)
          for (q = 0; q < blk[j][i][4]; ++q)
            cx[l][blk[j][i][0] + q] = cr[blk[j][i][2] + blk[j][i][3] * q];
      nvalid[r] = N;
      live[l] = 1;
    }}
    for (k = 0; k < N && running; ++k) {{
      const casadi_real* gk = G + k * g;
      /* one vector step while it costs less than stepping the running lanes one by one
         (8 lanes cost about five scalar steps, 2 about one and a half) */
      const int vec = TFTC_L > 1 && 3 * running > 2 * TFTC_L;
      for (l = 0; l < nl; ++l) {{  /* the sample's inputs, in place in the lanes */
        const casadi_real* pk = P + ((r0 + l) * N + k) * p;
        const casadi_real* cl = cx[l];
        if (!live[l]) continue;
        if (whole) {{  /* whole inputs (every entry the run's own, in order) */
          if (vec) for (j = 0; j < TFTC_NU; ++j) uv[j][l] = pk[j];
          continue;
        }}
        for (i = 0; i < nb[0]; ++i) {{
          const long long* e = blk[0][i];
          for (q = 0; q < e[4]; ++q) uv[e[0] + q][l] = gk[e[1] + q];
        }}
        for (i = 0; i < nb[1]; ++i) {{
          const long long* e = blk[1][i];
          for (q = 0; q < e[4]; ++q) uv[e[0] + q][l] = pk[e[1] + q];
        }}
        for (i = 0; i < nb[3]; ++i) {{
          const long long* e = blk[3][i];
          for (q = 0; q < e[4]; ++q) uv[e[0] + q][l] = pk[e[1] + q] * cl[e[0] + q];
        }}
        for (i = 0; i < nb[4]; ++i) {{
          const long long* e = blk[4][i];
          for (q = 0; q < e[4]; ++q) uv[e[0] + q][l] = -(pk[e[1] + q] * cl[e[0] + q]);
        }}
      }}
#if TFTC_L > 1
      if (vec) {{
        /* an idle lane steps a running lane's sample (finite, and its result dropped) */
        int p0 = 0;
        while (!live[p0]) ++p0;
        for (l = 0; l < TFTC_L; ++l) {{
          if (l < nl && live[l]) continue;
          for (j = 0; j < TFTC_NS; ++j) sv[j][l] = sv[j][p0];
          for (j = 0; j < TFTC_NU; ++j) uv[j][l] = uv[j][p0];
        }}
        tiago_ftc_lanes(sv, uv, s1v, xv, xv + TFTC_NY);
      }} else
#endif
      {{
        for (l = 0; l < nl; ++l) {{
          if (!live[l]) continue;
          for (j = 0; j < TFTC_NS; ++j) s0[j] = sv[j][l];
          if (!whole) for (j = 0; j < TFTC_NU; ++j) u0[j] = uv[j][l];
          arg[0] = s0;
          res[0] = z0;
          if ({prem}(arg, res, iw, w, 0)) {{ flag = 2; break; }}
          arg[0] = s0;
          arg[1] = whole ? P + ((r0 + l) * N + k) * p : u0;
          res[0] = s10;
          res[1] = y0;
          if ({name}(arg, res, iw, w, 0)) {{ flag = 1; break; }}
          for (j = 0; j < TFTC_NS; ++j) s1v[j][l] = s10[j];
          for (j = 0; j < TFTC_NY; ++j) xv[j][l] = y0[j];
          for (j = 0; j < TFTC_NP; ++j) xv[TFTC_NY + j][l] = z0[j];
        }}
        if (flag) break;
      }}
#if TFTC_L > 1
      {{  /* x − x is 0 where x is finite, NaN where not: their sum tests every lane's log */
        tiago_ftc_vd bad = xv[0] - xv[0];
        for (j = 1; j < TFTC_NY; ++j) bad += xv[j] - xv[j];
        for (l = 0; l < TFTC_L; ++l) fin[l] = bad[l] == 0.0;
      }}
#else
      for (l = 0; l < nl; ++l)
        for (fin[l] = 1, j = 0; j < TFTC_NY && fin[l]; ++j) fin[l] = isfinite(xv[j][l]);
#endif
      for (l = 0; l < nl; ++l) {{
        const long long r = r0 + l;
        int stop = 0;
        if (!live[l]) continue;
        for (j = 0; j < m; ++j) Y[(r * m + j) * N + k] = TFTC_X(cols[j]);
        stop = !fin[l];
        for (j = 0; j < nd; ++j) stop |= fabs(TFTC_X(dcol[j]) * dpar[2 * j]) > dpar[2 * j + 1];
        if (stop) {{  /* its last sample: the lane is idle from here */
          nvalid[r] = k + 1;
          for (j = 0; j < m; ++j)
            for (q = k + 1; q < N; ++q) Y[(r * m + j) * N + q] = NAN;
          live[l] = 0;
          --running;
        }}
      }}
      memcpy(sv, s1v, sizeof(sv));
    }}
    if (flag) break;  /* a failed evaluation: no numbers for this batch */
  }}
  free(iw);
  free(w);
  return flag;
}}
"""


def compiler_available() -> str | None:
    """Path of the C compiler (``$CC``, ``cc`` or ``gcc``), or None."""
    for name in (os.environ.get("CC"), "cc", "gcc"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


class CompiledLoop:
    """A compiled horizon runner: ``run(x0, U) -> (S, Y)`` on NumPy arrays.

    Parameters
    ----------
    library : Path
        Shared object exporting ``tiago_ftc_run``.
    n_state, n_input, n_output : int
    """

    def __init__(
        self, library: Path, n_state: int, n_input: int, n_output: int, n_premises: int = 0
    ):
        self.library = Path(library)
        self.n_state, self.n_input, self.n_output = n_state, n_input, n_output
        self.n_premises = n_premises
        self._lib = ctypes.CDLL(str(self.library))
        fn = self._lib.tiago_ftc_run
        ptr = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
        fn.argtypes = [ptr, ptr, ptr, ptr, ctypes.c_longlong]
        fn.restype = ctypes.c_int
        self._fn = fn
        self._batch = None
        if n_premises and hasattr(self._lib, "tiago_ftc_run_batch"):
            bfn = self._lib.tiago_ftc_run_batch
            iptr = np.ctypeslib.ndpointer(dtype=np.int64, flags="C_CONTIGUOUS")
            ll = ctypes.c_longlong
            bfn.argtypes = [
                *(ptr, iptr, ptr, ll, ptr, ll, ptr, ll),  # state, recipe, the inputs' parts
                *(iptr, ll, ptr),  # kept signals
                *(iptr, ptr, ll, iptr),  # divergence rules, valid samples
                *(ll, ll),  # runs, samples
            ]
            bfn.restype = ctypes.c_int
            self._batch = bfn

    @property
    def batched(self) -> bool:
        """The library has the batch driver of sweeps."""
        return self._batch is not None

    def run_batch(
        self,
        x0: np.ndarray,
        inputs: BatchInputs,
        columns: np.ndarray,
        divergence: tuple[np.ndarray, np.ndarray],
        out: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Simulate R runs in one call, keeping the signals their metrics need.

        Parameters
        ----------
        x0 : (R, n_state) ndarray
        inputs : BatchInputs
            The R runs' inputs by parts; the driver assembles each sample's vector.
        columns : (m,) int ndarray
            Indices of the signals kept, in ``[log (n_output), true premises (n_premises)]``.
        divergence : ((d,) int64, (d, 2) float) ndarrays
            The divergence rules: signal index, and ``(scale, threshold)``.
        out : (R, m, N) float64 C-contiguous ndarray, optional
            Filled and returned as the signals instead of a new array.

        Returns
        -------
        signals : (R, m, N) ndarray
            The kept signals over the samples, NaN after each run's last valid one.
        n_valid : (R,) int64 ndarray
            Samples up to and including each run's divergence (N without one).
        """
        if self._batch is None:
            raise RuntimeError("this library has no batch driver")
        X0 = np.ascontiguousarray(x0, dtype=np.float64)
        if inputs.n_input != self.n_input or X0.shape != (inputs.runs, self.n_state):
            raise ValueError(
                f"expected x0 (R, {self.n_state}) and {self.n_input} inputs per sample, "
                f"got {X0.shape} and {inputs.n_input}"
            )
        cols = np.ascontiguousarray(columns, dtype=np.int64)
        n_signals = self.n_output + self.n_premises
        if cols.size and (cols.min() < 0 or cols.max() >= n_signals):
            raise ValueError(f"signal indices must lie in [0, {n_signals})")
        di, df = (np.ascontiguousarray(a) for a in divergence)
        R, N = inputs.runs, inputs.t.size
        shape = (R, cols.size, N)
        if out is None:
            Y = np.empty(shape)
        elif out.shape != shape or out.dtype != np.float64 or not out.flags.c_contiguous:
            raise ValueError(f"out must be a C-contiguous float64 array of shape {shape}")
        else:
            Y = out
        G = np.ascontiguousarray(inputs.shared, dtype=np.float64)
        P = np.ascontiguousarray(inputs.per_sample, dtype=np.float64)
        C = np.ascontiguousarray(inputs.per_run, dtype=np.float64)
        recipe = np.ascontiguousarray(inputs.recipe, dtype=np.int64)
        n_valid = np.empty(R, dtype=np.int64)
        flag = self._batch(
            *(X0, recipe, G, G.shape[1], P, P.shape[2], C, C.shape[1]),
            *(cols, cols.size, Y),
            *(di.astype(np.int64), df.astype(np.float64), di.shape[0], n_valid),
            *(R, N),
        )
        if flag != 0:
            raise RuntimeError(f"compiled batch failed with flag {flag}")
        return Y, n_valid

    def run(self, x0: np.ndarray, inputs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Simulate ``inputs.shape[0]`` samples.

        Parameters
        ----------
        x0 : (n_state,) ndarray
        inputs : (N, n_input) ndarray

        Returns
        -------
        S : (N, n_state) ndarray
        Y : (N, n_output) ndarray
        """
        U = np.ascontiguousarray(inputs, dtype=np.float64)
        if U.ndim != 2 or U.shape[1] != self.n_input:
            raise ValueError(f"inputs must have shape (N, {self.n_input}), got {U.shape}")
        n = U.shape[0]
        S = np.empty((n, self.n_state))
        Y = np.empty((n, self.n_output))
        flag = self._fn(np.ascontiguousarray(x0, dtype=np.float64), U, S, Y, n)
        if flag != 0:
            raise RuntimeError(f"compiled loop failed with flag {flag}")
        return S, Y

    def __getstate__(self):  # ctypes handles do not pickle; reload from the cached file
        return {
            "library": str(self.library),
            "n": (self.n_state, self.n_input, self.n_output, self.n_premises),
        }

    def __setstate__(self, st):
        self.__init__(Path(st["library"]), *st["n"])


def generate_source(
    step: ca.Function,
    premises: ca.Function | None = None,
    lanes: int = 1,
    target: str | None = None,
) -> str:
    """C source of ``step(s, u) -> (s⁺, log)`` followed by the horizon driver ``tiago_ftc_run``.

    With ``premises`` (``s -> z``, named :data:`PREMISES_NAME`), also the batch driver
    ``tiago_ftc_run_batch`` of sweeps, stepping ``lanes`` runs per call where the step
    translates to lanes (:func:`~tiago_ftc.sim.lanes.lanes_source`, with GCC ``target`` for
    that function), else one. Deterministic for a given CasADi version, expression graph and
    lanes, so its hash keys the compile cache.
    """
    if premises is None:
        return _head(step, None)
    if premises.name() != PREMISES_NAME:
        raise ValueError(f"the premise function must be named {PREMISES_NAME!r}")
    fused = _fused(step, premises) if lanes > 1 else None
    vector = None if fused is None else lanes_source(fused, LANES_NAME, lanes, target)
    used = 1 if vector is None else lanes
    if vector is None:  # one lane: the driver's lane arrays hold one number each
        vector = "typedef casadi_real tiago_ftc_vd[1];\n"
    return _head(step, premises) + vector + _batch_driver(step, premises, used)


def generate_sources(
    step: ca.Function, premises: ca.Function, lanes: int, target: str | None = None
) -> list[str] | None:
    """The library of :func:`generate_source` with ``lanes`` lanes as two C files compiled in
    parallel: the step, its drivers and the premises; and the vector step on its own
    (:func:`~tiago_ftc.sim.lanes.lanes_unit`), the larger compilation. None where the step
    does not translate (:func:`generate_source` then gives one lane)."""
    if premises.name() != PREMISES_NAME:
        raise ValueError(f"the premise function must be named {PREMISES_NAME!r}")
    fused = _fused(step, premises) if lanes > 1 else None
    unit = None if fused is None else lanes_unit(fused, LANES_NAME, lanes, target)
    if unit is None:
        return None
    main = (
        _head(step, premises)
        + lanes_declaration(fused, LANES_NAME, lanes)
        + _batch_driver(step, premises, lanes)
    )
    return [main, unit]


#: Name of the vector step in the batch driver's library.
LANES_NAME = "tiago_ftc_lanes"


def _head(step: ca.Function, premises: ca.Function | None) -> str:
    """CasADi's C for the step (and the premises) and the horizon driver ``tiago_ftc_run``."""
    cg = ca.CodeGenerator(f"{step.name()}.c")
    cg.add(step)
    if premises is not None:
        cg.add(premises)
    return cg.dump() + _DRIVER.format(
        name=step.name(),
        sz_arg=step.sz_arg(),
        sz_res=step.sz_res(),
        sz_iw=step.sz_iw(),
        sz_w=step.sz_w(),
        ns=step.size1_in(0),
        nu=step.size1_in(1),
        ny=step.size1_out(1),
    )


def _fused(step: ca.Function, premises: ca.Function) -> ca.Function | None:
    """The step and the true premises as one SX function ``(s, u) -> (s_next, log, z)``: one
    vector call per sample for all lanes (the same expressions, so the same numbers)."""
    if not (step.is_a("SXFunction") and premises.is_a("SXFunction")):
        return None
    s = ca.SX.sym("s", step.size1_in(0))
    u = ca.SX.sym("u", step.size1_in(1))
    s_next, log = step(s, u)
    return ca.Function("lanes_step", [s, u], [s_next, log, premises(s)], {"cse": True})


def _batch_driver(step: ca.Function, premises: ca.Function, lanes: int) -> str:
    return _BATCH_DRIVER.format(
        name=step.name(),
        prem=PREMISES_NAME,
        lanes=lanes,
        sz_arg=max(step.sz_arg(), premises.sz_arg()),
        sz_res=max(step.sz_res(), premises.sz_res()),
        sz_iw=max(step.sz_iw(), premises.sz_iw()),
        sz_w=max(step.sz_w(), premises.sz_w()),
        ns=step.size1_in(0),
        nu=step.size1_in(1),
        ny=step.size1_out(1),
        np=premises.size1_out(0),
    )
