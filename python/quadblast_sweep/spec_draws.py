"""The random numbers of a sweep's draws (docs/sweeps.md, "Random numbers"): :func:`mix`,
:func:`fnv1a`, :class:`Stream` and :func:`draw`."""

from __future__ import annotations

import math

from .spec_file import DISTRIBUTIONS, MASK64, SweepError

GOLDEN = 0x9E3779B97F4A7C15
FNV_OFFSET = 0xCBF29CE484222325
FNV_PRIME = 0x100000001B3
TWO_POW_M53 = 2.0 ** -53
MAX_TRIES = 10_000


def mix(z: int) -> int:
    """SplitMix64's finaliser on an unsigned 64-bit integer (arithmetic modulo 2^64)."""
    z &= MASK64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK64
    return z ^ (z >> 31)


def fnv1a(name: str) -> int:
    """64-bit FNV-1a of ``name`` in UTF-8."""
    h = FNV_OFFSET
    for b in name.encode("utf-8"):
        h = ((h ^ b) * FNV_PRIME) & MASK64
    return h


class Stream:
    """The generator of draw ``j`` of parameter ``name``: ``s = mix(seed ^ key(name)) ^ mix(j)``;
    each value is ``s = s + 0x9E3779B97F4A7C15 (mod 2^64)``, then ``mix(s)``.

    ``name`` is the parameter's canonical name (``charge_mass`` for ``W``,
    ``drag_coefficient`` for ``C_D``, ``air_density`` for ``rho``)."""

    __slots__ = ("s",)

    def __init__(self, seed: int, name: str, j: int):
        self.s = mix((seed ^ fnv1a(name)) & MASK64) ^ mix(j)

    def next_u64(self) -> int:
        self.s = (self.s + GOLDEN) & MASK64
        return mix(self.s)

    def uniform(self) -> float:
        """``(value >> 11) * 2^-53``, in [0, 1)."""
        return (self.next_u64() >> 11) * TWO_POW_M53


def _normal_z(st: Stream) -> float:
    u1 = st.uniform()
    u2 = st.uniform()
    return math.sqrt(-2.0 * math.log(1.0 - u1)) * math.cos(2.0 * math.pi * u2)


def draw(dist: dict, seed: int, name: str, j: int) -> float:
    """Draw ``j`` of a random parameter. ``dist`` is the file's object, e.g.
    ``{"lognormal": {"median": 10, "sigma": 0.3}, "max": 50}``.

    * uniform: ``low + (high - low) * u``
    * normal: ``z = sqrt(-2.0 * log(1.0 - u1)) * cos((2.0 * pi) * u2)`` (u1 then u2, the
      next two values of the generator); ``mean + std * z``
    * lognormal: ``median * exp(sigma * z)``, ``z`` as for the normal
    * ``min``/``max``: the whole draw is repeated with the next values of the same
      generator until ``min <= value <= max``; the 10,000th try outside stops the sweep.

    ``log``, ``cos``, ``exp``, ``sqrt`` are CPython's ``math`` functions (the C library's).
    """
    kind = next(k for k in DISTRIBUTIONS if k in dist)
    p = {k: float(v) for k, v in dist[kind].items()}
    lo = float(dist["min"]) if "min" in dist else -math.inf
    hi = float(dist["max"]) if "max" in dist else math.inf
    st = Stream(seed, name, j)
    for _ in range(MAX_TRIES):
        if kind == "uniform":
            v = p["low"] + (p["high"] - p["low"]) * st.uniform()
        elif kind == "normal":
            v = p["mean"] + p["std"] * _normal_z(st)
        else:
            v = p["median"] * math.exp(p["sigma"] * _normal_z(st))
        if lo <= v <= hi:
            return v
    raise SweepError(
        f'"parameters": "{name}": draw {j} is still outside [{lo!r}, {hi!r}] after {MAX_TRIES} tries '
        f"(seed {seed}): widen the truncation"
    )
