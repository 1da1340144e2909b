"""The Mersenne Twister MT19937 (Matsumoto & Nishimura 1998, ACM TOMACS 8, 3-30): the
32-bit generator of C++'s ``std::mt19937``, which DualSPHysics 5.4 seeds with
``randomseed`` for the phases and the ``random`` discretisation of its spectrum paddles.

State: 624 words x_k (uint32).  Seeding (``init_genrand``):
    x_0 = seed,  x_k = 1812433253 (x_(k-1) xor (x_(k-1) >> 30)) + k   (mod 2^32)
Each block of 624 outputs regenerates the state (twist), for k = 0 .. 623:
    y = (x_k & 0x80000000) | (x_(k+1) & 0x7fffffff)
    x_k = x_(k+397) xor (y >> 1) xor (0x9908b0df if y odd)        (indices mod 624)
and tempers each word: y ^= y >> 11; y ^= (y << 7) & 0x9d2c5680; y ^= (y << 15) & 0xefc60000;
y ^= y >> 18.  Outputs are integers in [0, 2^32).
"""

from __future__ import annotations

import numpy as np

_N, _M = 624, 397
_MATRIX_A, _UPPER, _LOWER = np.uint64(0x9908B0DF), 0x80000000, 0x7FFFFFFF


def _seeded_state(seed: int) -> np.ndarray:
    state = np.empty(_N, dtype=np.uint64)
    x = int(seed) & 0xFFFFFFFF
    for k in range(_N):
        state[k] = x
        x = (1812433253 * (x ^ (x >> 30)) + k + 1) & 0xFFFFFFFF
    return state


def _twist(state: np.ndarray) -> None:
    """Regenerates the 624 words in place, as the sequential loop does: x_k reads the
    x_(k+397 mod 624) this pass has already renewed, so the words are renewed in runs of 227
    (each run reads only words renewed by the runs before it)."""
    for lo, hi in ((0, _N - _M), (_N - _M, 2 * (_N - _M)), (2 * (_N - _M), _N - 1)):
        k = np.arange(lo, hi)
        y = (state[k] & _UPPER) | (state[k + 1] & _LOWER)
        state[k] = state[(k + _M) % _N] ^ (y >> 1) ^ np.where(y & 1, _MATRIX_A, np.uint64(0))
    y = (state[_N - 1] & _UPPER) | (state[0] & _LOWER)
    state[_N - 1] = state[_M - 1] ^ (y >> 1) ^ (_MATRIX_A if y & 1 else np.uint64(0))


def _temper(y: np.ndarray) -> np.ndarray:
    y = y ^ (y >> 11)
    y = y ^ ((y << 7) & 0x9D2C5680)
    y = y ^ ((y << 15) & 0xEFC60000)
    return (y ^ (y >> 18)) & 0xFFFFFFFF


def outputs(seed: int, count: int) -> np.ndarray:
    """The first ``count`` outputs (uint64 holding 32-bit values) of MT19937(seed)."""
    state = _seeded_state(seed)
    blocks = []
    for _ in range(-(-count // _N)):
        _twist(state)
        blocks.append(_temper(state.copy()))
    return np.concatenate(blocks)[:count] if blocks else np.empty(0, dtype=np.uint64)
