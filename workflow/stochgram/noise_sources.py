"""Process noise for batched simulation: the diffusion factor, seeded streams and the
Wiener increments a batch draws (:class:`NoiseSource`).

Noise streams
-------------
Noise comes from a list of ``numpy.random.Generator`` objects, one per index of the
first batch axis (a "stream", e.g. one per Gramian build). Each stream draws its
standard normals in blocks of steps, so a trajectory's noise depends only on its
stream, never on how many other trajectories are batched with it or on the block
size. Memory is bounded by the block, not by the horizon.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

#: Steps of noise a stream draws at once: the default of :class:`NoiseSource` and of
#: :func:`iterate`. A trajectory's draws do not depend on it; their scaling by the step
#: length is bit-identical between two sources only when their blocks are equal.
NOISE_BLOCK = 64

__all__ = ["NOISE_BLOCK", "NoiseSource", "diffusion_factor", "noise_streams"]


def diffusion_factor(Q: np.ndarray | None, G: np.ndarray | None, n: int) -> np.ndarray | None:
    """Return the n x q matrix ``L`` with ``L L^T = G Q G^T`` (None when noise-free).

    Parameters
    ----------
    Q : (q, q) array_like or None
        Covariance rate of the Wiener increments (units of w squared per unit time).
        Must be symmetric positive semi-definite.
    G : (n, q) array_like or None
        Noise input matrix. None means the identity (then ``q == n``).
    n : int
        State dimension.

    Raises
    ------
    ValueError
        On a wrong shape, a non-symmetric or non-PSD ``Q``, or non-finite entries.
    """
    if Q is None:
        return None
    Q = np.atleast_2d(np.asarray(Q, dtype=float))
    if Q.ndim != 2 or Q.shape[0] != Q.shape[1]:
        raise ValueError(f"Q must be a square (q, q) matrix, got shape {Q.shape}")
    if not np.all(np.isfinite(Q)):
        raise ValueError("Q has non-finite entries")
    q = Q.shape[0]
    if G is None:
        G = np.eye(n)
    G = np.asarray(G, dtype=float)
    if G.ndim == 1:
        G = G[:, None]
    if G.shape != (n, q):
        raise ValueError(f"G must have shape (n, q) = ({n}, {q}) to match x0 and Q, got {G.shape}")
    scale = max(np.max(np.abs(Q)), np.finfo(float).tiny)
    if np.max(np.abs(Q - Q.T)) > 1e-12 * scale:
        raise ValueError("Q must be symmetric")
    lam, vec = np.linalg.eigh(Q)
    if lam.min() < -1e-10 * scale:
        raise ValueError(
            f"Q must be positive semi-definite; its smallest eigenvalue is {lam.min():.3g}"
        )
    if not np.any(Q):
        return None
    sqrtQ = vec * np.sqrt(np.clip(lam, 0.0, None))
    return G @ sqrtQ


def noise_streams(seed, count: int) -> list[np.random.Generator]:
    """``count`` independent generators derived from ``seed``.

    Parameters
    ----------
    seed : int, sequence of int or numpy.random.SeedSequence
        Root of the streams. Stream ``i`` is the child with spawn key ``(..., i)`` of
        ``SeedSequence(seed)``, so stream ``i`` is the same whatever ``count`` is. A given
        SeedSequence is not advanced (unlike ``SeedSequence.spawn``): passing the same one
        twice gives the same streams.
    count : int
        Number of streams.
    """
    ss = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    return [
        np.random.default_rng(
            np.random.SeedSequence(
                ss.entropy, spawn_key=(*ss.spawn_key, i), pool_size=ss.pool_size
            )
        )
        for i in range(count)
    ]


class NoiseSource:
    """Scaled Wiener increments ``L z sqrt(h)`` for a batch, drawn stream by stream.

    Only the rows of ``L`` that are not identically zero (the noise-driven states)
    are formed; :attr:`rows` says which state components they are.

    Parameters
    ----------
    factor : (n, q) ndarray
        ``L`` from :func:`diffusion_factor`.
    batch : tuple of int
        Batch shape of the state (without the trailing ``n``). ``batch[0]`` must
        equal the number of streams.
    rngs : sequence of numpy.random.Generator
        One generator per index of the first batch axis.
    block : int
        Number of steps drawn at once.
    common : bool
        One noise path per stream, shared by every trajectory of the stream (common random
        numbers); otherwise every trajectory has its own path.
    fill : callable, optional
        ``fill(z)`` sets ``z[i]`` to the next standard normals of ``rngs[i]`` for every
        ``i``, as ``rngs[i].standard_normal(out=z[i])`` would (for example
        :func:`stochgram.compiled.normals.filler`, the same numbers drawn faster). Default:
        NumPy, stream by stream.
    """

    def __init__(
        self,
        factor,
        batch,
        rngs: Sequence[np.random.Generator],
        block: int = NOISE_BLOCK,
        common: bool = False,
        fill: Callable[[np.ndarray], None] | None = None,
    ):
        if len(batch) == 0:
            batch = (1,)
        if len(rngs) != batch[0]:
            raise ValueError(
                f"need one noise stream per index of the first batch axis: "
                f"{len(rngs)} streams for batch shape {tuple(batch)}"
            )
        factor = np.asarray(factor, dtype=float)
        active = np.flatnonzero(np.any(factor != 0, axis=1))
        contiguous = active.size and np.all(np.diff(active) == 1)
        #: State components that receive noise: a slice when contiguous, else an index array.
        self.rows = slice(active[0], active[-1] + 1) if contiguous else active
        self.factor_T = np.ascontiguousarray(factor[active].T)  # (q, n_active)
        self.batch = tuple(batch)
        self.rngs = list(rngs)
        self.block = int(block)
        q = self.factor_T.shape[0]
        inner = tuple(1 for _ in self.batch[1:]) if common else self.batch[1:]
        self._z = np.empty((self.batch[0], self.block, *inner, q))
        fT = self.factor_T
        #: With a diagonal factor the increment is z scaled per component (no product).
        self._diag = fT.shape[0] == fT.shape[1] and not np.any(fT - np.diag(np.diag(fT)))
        self._scale = np.diag(fT).copy() if self._diag else np.ones(fT.shape[1])
        self._buf = self._z if self._diag else np.empty((*self._z.shape[:-1], fT.shape[1]))
        self._pos = self.block
        self._fill = fill

    def _refill(self, h: float):
        if self._fill is not None:
            self._fill(self._z)
        else:
            for i, g in enumerate(self.rngs):
                g.standard_normal(out=self._z[i])
        if not self._diag:
            np.matmul(self._z, self.factor_T, out=self._buf)
        # Pre-scale the block for this step length; other step lengths rescale on the fly.
        # The per-component factors tiled along a stream's whole row: the same products as
        # broadcasting them, without an inner loop of length n_active.
        rows = self._buf.reshape(self._buf.shape[0], -1)
        rows *= np.tile(self._scale * np.sqrt(h), rows.shape[1] // self._scale.size)
        self._h = h
        self._pos = 0

    def __call__(self, h: float) -> np.ndarray:
        """Return the next increment (active rows only), for a step of length ``h``."""
        if self._pos == self.block:
            self._refill(h)
        out = self._buf[:, self._pos]
        self._pos += 1
        return out if h == self._h else out * np.sqrt(h / self._h)

    def take(self, hs: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """The increments of ``len(hs)`` consecutive steps of lengths ``hs`` at once.

        Returns shape ``(streams, len(hs), *inner, n_active)``: exactly what that many
        calls of the instance would return, in the same order (so a compiled stepper
        sees the same noise as the plain one). ``out``, an array of at least that many
        elements, receives them (a caller that takes block after block reuses one buffer
        instead of faulting in fresh pages for each).
        """
        hs = np.asarray(hs, dtype=float)
        shape = (self._buf.shape[0], hs.size, *self._buf.shape[2:])
        if out is None:
            out = np.empty(shape)
        else:
            if out.size < np.prod(shape) or not out.flags.c_contiguous:
                raise ValueError(f"out needs room for {shape} (C-contiguous), got {out.shape}")
            out = out.reshape(-1)[: np.prod(shape)].reshape(shape)
        # Streams' rows, flat: a step is ``per`` consecutive values of a row.
        per = int(np.prod(shape[2:]))
        src, dst = self._buf.reshape(shape[0], -1), out.reshape(shape[0], -1)
        i = 0
        while i < hs.size:
            if self._pos == self.block:
                self._refill(float(hs[i]))
            n = min(self.block - self._pos, hs.size - i)
            seg = src[:, self._pos * per : (self._pos + n) * per]
            ratio = hs[i : i + n] / self._h
            if np.all(ratio == 1.0):  # x * 1.0 is exact: a copy
                dst[:, i * per : (i + n) * per] = seg
            else:
                scale = np.where(ratio == 1.0, 1.0, np.sqrt(ratio))
                np.multiply(seg, np.repeat(scale, per), out=dst[:, i * per : (i + n) * per])
            self._pos += n
            i += n
        return out
