"""The plant samples of the robustness Monte Carlo: one generator per (sample, parameter).

Sample ``i`` of plant ``P`` redraws parameter ``q`` from
``numpy.random.default_rng(SeedSequence(seed, spawn_key=(crc32(P), i, crc32(q))))``: a
seed per sample and parameter, never per shard or per batch, so a sample is the same in
any shard, every controller of one plant sees the same N plants (a paired comparison),
and adding a parameter leaves the others' draws alone.

:func:`draw` builds that generator (one sample, the reference); :func:`draws` gives the
same numbers, bit for bit, for many samples at once: the SeedSequence hash of numpy's
``bit_generator`` (Salmon's seed mixing, the pool of 4 words) runs on arrays, the PCG64
seeding (``pcg64_set_seed``: 128-bit state and increment, two LCG steps) on Python
integers, and one reused Generator draws each value from its state (a third of the time
of building a SeedSequence and a Generator per value). ``tests/robustness/test_sampling.py``
checks the two against each other.
"""
from __future__ import annotations

import math
import zlib

import numpy as np

__all__ = ["key", "draw", "draws", "seed_states"]

_INIT_A, _MULT_A = 0x43B0D7E5, 0x931E8875
_INIT_B, _MULT_B = 0x8B51F9DD, 0x58F38DED
_MIX_L, _MIX_R = 0xCA01F9DD, 0x4973F715
_POOL = 4
_PCG_MULT = 0x2360ED051FC65DA44385DF649FCCF645
_MASK128 = (1 << 128) - 1


def key(name: str) -> int:
    """The spawn-key word of a plant or parameter name: crc32 of its UTF-8 bytes."""
    return zlib.crc32(name.encode())


def _value(d, nominal: float, rng) -> float:
    if d.dist == "lognormal":
        return float(nominal * math.exp(d.sigma * float(rng.standard_normal())))
    if d.dist == "uniform_rel":
        return float(nominal * rng.uniform(d.lo, d.hi))
    return float(rng.uniform(d.lo, d.hi))


def draw(plant, nominal: dict, seed: int, i: int) -> dict:
    """Sample ``i`` of ``plant`` (:class:`~replicate.robustness.params.Plant`): the nominal
    parameters with each distributed one redrawn from its own generator."""
    out = dict(nominal)
    for d in plant.parameters:
        rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(key(plant.name), i, key(d.name))))
        out[d.name] = _value(d, nominal[d.name], rng)
    return out


def _words(x: int) -> list:
    """numpy's ``_coerce_to_uint32_array`` of a non-negative int: 32-bit words, low first."""
    out = []
    while True:
        out.append(x & 0xFFFFFFFF)
        x >>= 32
        if not x:
            return out


def seed_states(seed: int, spawn_keys) -> np.ndarray:
    """``SeedSequence(seed, spawn_key=k).generate_state(4, numpy.uint64)`` for each row ``k``
    of ``spawn_keys`` ((M, w) integers below 2**32), as an (M, 4) uint64 array."""
    keys = np.asarray(spawn_keys, dtype=np.uint64)
    if keys.ndim != 2 or (keys.size and int(keys.max()) >= 2**32):
        raise ValueError("spawn keys must be an (M, w) array of 32-bit words")
    keys = keys.astype(np.uint32)
    m = keys.shape[0]
    run = _words(int(seed))
    run += [0] * (_POOL - len(run))
    entropy = [np.full(m, w, dtype=np.uint32) for w in run] + [keys[:, j] for j in range(keys.shape[1])]
    u32 = np.uint32
    hash_const = [u32(_INIT_A)]

    def hashmix(v):
        v = v ^ hash_const[0]
        hash_const[0] = u32(int(hash_const[0]) * _MULT_A & 0xFFFFFFFF)
        v = v * hash_const[0]
        return v ^ (v >> u32(16))

    def mix(x, y):
        r = u32(_MIX_L) * x - u32(_MIX_R) * y
        return r ^ (r >> u32(16))

    with np.errstate(over="ignore"):
        pool = [hashmix(entropy[j]) if j < len(entropy) else hashmix(np.zeros(m, np.uint32)) for j in range(_POOL)]
        for src in range(_POOL):
            for dst in range(_POOL):
                if src != dst:
                    pool[dst] = mix(pool[dst], hashmix(pool[src]))
        for src in range(_POOL, len(entropy)):
            for dst in range(_POOL):
                pool[dst] = mix(pool[dst], hashmix(entropy[src]))
        hb = _INIT_B
        words = np.empty((m, 8), dtype=np.uint32)
        for j in range(8):
            v = pool[j % _POOL] ^ u32(hb)
            hb = hb * _MULT_B & 0xFFFFFFFF
            v = v * u32(hb)
            words[:, j] = v ^ (v >> u32(16))
    return words.astype("<u4").view("<u8")


def _pcg64_state(st, doc: dict) -> dict:
    """PCG64's state after seeding from ``st`` = generate_state(4, uint64) (pcg64_set_seed),
    written into ``doc`` (a ``bit_generator.state`` dict, reused)."""
    s = (int(st[0]) << 64) | int(st[1])
    inc = (((int(st[2]) << 64) | int(st[3])) << 1 | 1) & _MASK128
    state = (inc + s) & _MASK128  # first LCG step from state 0 gives inc; then += initstate
    doc["state"]["state"] = (state * _PCG_MULT + inc) & _MASK128
    doc["state"]["inc"] = inc
    return doc


def draws(plant, nominal: dict, seed: int, samples) -> dict:
    """:func:`draw` for every sample index in ``samples`` (-1: the nominal plant), as
    ``{parameter: (M,) float array}`` over the plant's nominal parameters."""
    samples = np.asarray(samples, dtype=np.int64)
    out = {q: np.full(samples.size, float(v)) for q, v in nominal.items()}
    drawn = np.flatnonzero(samples >= 0)
    if drawn.size == 0 or not plant.parameters:
        return out
    bg = np.random.PCG64(0)
    rng = np.random.Generator(bg)
    doc = {"bit_generator": "PCG64", "state": {"state": 0, "inc": 1}, "has_uint32": 0, "uinteger": 0}
    for d in plant.parameters:
        keys = np.column_stack([np.full(drawn.size, key(plant.name)), samples[drawn], np.full(drawn.size, key(d.name))])
        states = seed_states(seed, keys)
        col = out[d.name]
        nom = float(nominal[d.name])
        for j, st in zip(drawn, states):
            bg.state = _pcg64_state(st, doc)
            col[j] = _value(d, nom, rng)
    return out
