"""A batch's per-sample loop inputs in compact form, assembled sample by sample by the loop.

Of a run's per-sample input vector (:class:`~tiago_ftc.sim.layout.LoopLayout`) only the fault
magnitude at the RK4 stage times and the raw noise draws are the run's own signals; the
reference is usually the same for every run of a sweep, and the orientation, noise levels,
plant mismatch and friction scale are constants of the run. Writing the whole ``(R, N,
n_input)`` array costs more than half of what building a run's inputs costs, so a batch
passes the parts instead, with a *recipe* that says where each input entry comes from. The
compiled batch driver assembles one sample's vector at a time (and forms the products there);
:meth:`BatchInputs.expand` forms the same vectors in NumPy with the same operations, so both
give the bits of :func:`~tiago_ftc.sim.run.scenario_inputs`. Pure: no files.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["SHARED", "PER_SAMPLE", "CONSTANT", "PRODUCT", "NEGATED_PRODUCT", "BatchInputs"]

#: Recipe kinds; entry ``j`` of sample ``k`` of run ``r`` is, for ``(kind, a, b)``:
SHARED = 0  #: ``shared[k, a]``, the same for every run (the reference)
PER_SAMPLE = 1  #: ``per_sample[r, k, a]``
CONSTANT = 2  #: ``per_run[r, a]``
PRODUCT = 3  #: ``per_sample[r, k, a] · per_run[r, b]``
NEGATED_PRODUCT = 4  #: ``−(per_sample[r, k, a] · per_run[r, b])``


@dataclass(frozen=True)
class BatchInputs:
    """The inputs of R runs of N samples, by parts.

    Attributes
    ----------
    t : (N,) ndarray
        Sample times, s.
    recipe : (n_input, 3) int64 ndarray
        ``(kind, a, b)`` of every input entry, in the layout's order (kinds above).
    shared : (N, g) ndarray
        Per-sample values every run has (g may be 0).
    per_sample : (R, N, p) ndarray
        Each run's own per-sample values.
    per_run : (R, c) ndarray
        Each run's constants (c may be 0).
    """

    t: np.ndarray
    recipe: np.ndarray
    shared: np.ndarray
    per_sample: np.ndarray
    per_run: np.ndarray

    def __post_init__(self) -> None:
        R, N, p = self.per_sample.shape
        if self.t.shape != (N,) or self.shared.shape[0] != N or self.per_run.shape[0] != R:
            raise ValueError(
                f"inconsistent batch inputs: t {self.t.shape}, shared {self.shared.shape}, "
                f"per_sample {self.per_sample.shape}, per_run {self.per_run.shape}"
            )
        rec = self.recipe
        if rec.ndim != 2 or rec.shape[1] != 3:
            raise ValueError(f"the recipe must have shape (n_input, 3), got {rec.shape}")
        width = {
            SHARED: self.shared.shape[1],
            PER_SAMPLE: p,
            CONSTANT: self.per_run.shape[1],
            PRODUCT: p,
            NEGATED_PRODUCT: p,
        }
        for j, (kind, a, b) in enumerate(rec):
            if int(kind) not in width or not 0 <= a < width[int(kind)]:
                raise ValueError(f"recipe entry {j} ({kind}, {a}, {b}) is out of range")
            if kind in (PRODUCT, NEGATED_PRODUCT) and not 0 <= b < self.per_run.shape[1]:
                raise ValueError(f"recipe entry {j} ({kind}, {a}, {b}) is out of range")

    @property
    def runs(self) -> int:
        return int(self.per_sample.shape[0])

    @property
    def n_input(self) -> int:
        return int(self.recipe.shape[0])

    @classmethod
    def from_array(cls, t: np.ndarray, inputs: np.ndarray) -> BatchInputs:
        """Whole per-sample inputs ``(R, N, n_input)`` as a recipe of per-sample entries."""
        U = np.ascontiguousarray(inputs, dtype=np.float64)
        R, N, n = U.shape
        recipe = np.zeros((n, 3), dtype=np.int64)
        recipe[:, 0] = PER_SAMPLE
        recipe[:, 1] = np.arange(n)
        return cls(
            t=np.asarray(t, float),
            recipe=recipe,
            shared=np.empty((N, 0)),
            per_sample=U,
            per_run=np.empty((R, 0)),
        )

    def expand_run(self, r: int, out: np.ndarray | None = None) -> np.ndarray:
        """Run ``r``'s whole per-sample inputs, (N, n_input): the compiled driver's vectors."""
        N = self.t.size
        U = np.empty((N, self.n_input)) if out is None else out
        P, C = self.per_sample[r], self.per_run[r]
        for j, (kind, a, b) in enumerate(self.recipe):
            if kind == SHARED:
                U[:, j] = self.shared[:, a]
            elif kind == PER_SAMPLE:
                U[:, j] = P[:, a]
            elif kind == CONSTANT:
                U[:, j] = C[a]
            else:
                np.multiply(P[:, a], C[b], out=U[:, j])
                if kind == NEGATED_PRODUCT:
                    np.negative(U[:, j], out=U[:, j])
        return U

    def expand(self) -> np.ndarray:
        """Every run's whole per-sample inputs, (R, N, n_input)."""
        U = np.empty((self.runs, self.t.size, self.n_input))
        for r in range(self.runs):
            self.expand_run(r, out=U[r])
        return U
