"""SplitMix64: the small integer generator behind the wave synthesis (Python == C, bit for bit).

The generator (Steele, Lea & Flood 2014; the seeding generator of xoshiro) keeps one 64-bit
state. Each draw, in unsigned 64-bit arithmetic (wrap-around; masked here in Python):

    state = state + 0x9E3779B97F4A7C15
    z = state
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9
    z = (z ^ (z >> 27)) * 0x94D049BB133111EB
    return z ^ (z >> 31)

A double in [0, 1) is `(z >> 11) * 2**-53` (53 random bits, exact in binary64). The seed is any
Python int, reduced modulo 2**64 (so a negative FMU Integer seed s maps to (uint64_t)(int64_t)s,
as the C code does). numpy's generators are deliberately not used: the FMU's C code
(fmu_src/sk_waves.c) must draw exactly the same numbers.
"""

from __future__ import annotations

MASK64 = (1 << 64) - 1
_GOLDEN = 0x9E3779B97F4A7C15
_MIX1 = 0xBF58476D1CE4E5B9
_MIX2 = 0x94D049BB133111EB
_TO_UNIT = 2.0**-53


class SplitMix64:
    """SplitMix64 generator; `next_u64()` integers, `next_double()` doubles in [0, 1)."""

    __slots__ = ("state",)

    def __init__(self, seed: int) -> None:
        self.state = int(seed) & MASK64

    def next_u64(self) -> int:
        """The next 64-bit unsigned integer."""
        self.state = (self.state + _GOLDEN) & MASK64
        z = self.state
        z = ((z ^ (z >> 30)) * _MIX1) & MASK64
        z = ((z ^ (z >> 27)) * _MIX2) & MASK64
        return z ^ (z >> 31)

    def next_double(self) -> float:
        """The next double, uniform in [0, 1): the top 53 bits times 2**-53."""
        return (self.next_u64() >> 11) * _TO_UNIT
