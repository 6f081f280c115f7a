"""NumPy's standard normals, drawn in compiled code: the same numbers, about twice as fast.

:meth:`numpy.random.Generator.standard_normal` draws with a ziggurat from the bit
generator's 64-bit integers. Its C loop negates half of the values behind a branch that
the processor cannot predict (the sign is a random bit); that costs more than the draw
(on an AMD EPYC about 12 ns per value against 3.6 ns for a uniform double, ``python
benchmarks/uav_throughput.py``). The loop here is
the same algorithm with the sign applied by a multiplication by +-1.0 (exact) and one
compiled call for all streams of a block. It reads the integers through the bit
generator's ctypes interface, so the generators advance exactly as NumPy's own draws
would advance them: each value, and the state left behind, is NumPy's bit for bit
(tests/test_compiled_normals.py, against NumPy on millions of values, the rare tail
included). The ziggurat tables are numba's copy of NumPy's
(``numba.np.random._constants``).

numba is optional; without it (or for generators this module does not know)
:func:`filler` returns None and the caller draws with NumPy.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["filler"]

_KERNELS: dict = {}


def _make_fill(bitgen_type):
    """The jitted ``fill(states, z)`` for generators whose bit generator is ``bitgen_type``:
    row ``i`` of the 2-D ``z`` gets the next ``z.shape[1]`` standard normals of the generator
    whose state is at address ``states[i]``."""
    import numba
    from numba.np.random import _constants as zig

    probe = bitgen_type(0).ctypes
    next_u64, next_double = probe.next_uint64, probe.next_double
    wi, ki, fi = zig.wi_double, zig.ki_double, zig.fi_double
    r_tail, inv_r_tail = zig.ziggurat_nor_r, zig.ziggurat_nor_inv_r

    @numba.njit(cache=False)
    def tail(state, rabs):
        """The base strip beyond r (NumPy's loop for idx 0)."""
        while True:
            xx = -inv_r_tail * np.log1p(-next_double(state))
            yy = -np.log1p(-next_double(state))
            if yy + yy > xx * xx:
                return -(r_tail + xx) if (rabs >> 8) & 0x1 else r_tail + xx

    @numba.njit(cache=False, inline="always")
    def normal(state):
        while True:
            r = next_u64(state)
            idx = r & 0xFF
            r >>= 8
            rabs = (r >> 1) & 0x000FFFFFFFFFFFFF
            x = (rabs * wi[idx]) * (1.0 - 2.0 * (r & 0x1))  # the sign without a branch
            if rabs < ki[idx]:  # about 99 % of the draws
                return x
            if idx == 0:
                return tail(state, rabs)
            if (fi[idx - 1] - fi[idx]) * next_double(state) + fi[idx] < np.exp(-0.5 * x * x):
                return x

    @numba.njit(cache=False)
    def fill(states, z):
        for i in range(z.shape[0]):
            state = states[i]
            for j in range(z.shape[1]):
                z[i, j] = normal(state)

    return fill


class _Fill:
    """``fill(z)``: row ``i`` of ``z`` from generator ``i`` (holds the generators, so the
    state addresses stay valid)."""

    def __init__(self, kernel, rngs):
        self.kernel, self.rngs = kernel, list(rngs)
        self.states = np.array(
            [g.bit_generator.ctypes.state_address for g in self.rngs], dtype=np.uintp
        )

    def __call__(self, z: np.ndarray) -> None:
        if z.shape[0] != self.states.size or not z.flags.c_contiguous or z.dtype != float:
            raise ValueError(
                f"fill needs a C-contiguous float64 array with one row per generator "
                f"({self.states.size}), got {z.dtype} of shape {z.shape}"
            )
        self.kernel(self.states, z.reshape(self.states.size, -1))


def filler(rngs: Sequence[np.random.Generator]) -> Callable[[np.ndarray], None] | None:
    """A function ``fill(z)`` that sets ``z[i]`` to the next standard normals of
    ``rngs[i]``, as ``rngs[i].standard_normal(out=z[i])`` would, for every ``i``.

    Parameters
    ----------
    rngs : sequence of numpy.random.Generator
        One generator per index of ``z``'s first axis. The fill advances their states
        directly, without the lock NumPy takes: not for generators that other threads draw
        from at the same time.

    Returns
    -------
    callable or None
        None when numba is missing or the generators are not all of one built-in bit
        generator type (PCG64, PCG64DXSM, SFC64, Philox, MT19937); the caller then draws with
        NumPy.
    """
    kinds = {type(g.bit_generator) for g in rngs}
    builtin = (np.random.PCG64, np.random.PCG64DXSM, np.random.SFC64, np.random.Philox,
               np.random.MT19937)  # fmt: skip
    if len(kinds) != 1 or next(iter(kinds)) not in builtin:
        return None
    kind = next(iter(kinds))
    if kind not in _KERNELS:
        try:
            _KERNELS[kind] = _make_fill(kind)
        except ImportError:
            return None
    return _Fill(_KERNELS[kind], rngs)
