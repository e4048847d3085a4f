"""The vendored numpy standard normal (fmus/native/npy_normal.c): with msk_sensors.c's PCG64 and seeding it
draws numpy's ``default_rng(seed).standard_normal`` bit for bit, through every branch of the ziggurat."""

from __future__ import annotations

import ctypes
import sys
from ctypes import POINTER, c_double, c_int64, c_uint64
from pathlib import Path

import numpy as np
import pytest

from fmus.native import NATIVE_SOURCES
from plant.compiled import compile_shared

#: ziggurat_nor_r (numpy/random/src/distributions/ziggurat_constants.h): only the tail branch returns beyond it
ZIGGURAT_NOR_R = 3.6541528853610088
#: the draws per seed, and the seeds: one and two 32-bit words of SeedSequence entropy, and the largest
N = 2_000_000
SEEDS = (0, 1, 20240607, 2**32 + 7, 2**64 - 1)
NPYRANDOM = Path(np.__file__).parent / "random" / "lib" / "libnpyrandom.a"

#: The probe: the Plant FMU's draws (msk_pcg64_seed, then msk_standard_normal, as msk_measure draws them),
#: and random_standard_normal fed numpy's own raw PCG64 outputs by a bit generator that counts which
#: branches ran: a single next_double between two next_uint64 is a wedge test (accepted when the draw
#: returns after it, rejected when another next_uint64 follows), pairs of next_double are the tail.
SHIM = r"""
#include "msk_sensors.h"

double random_standard_normal(msk_bitgen *bitgen_state);

static void words(const msk_pcg64 *rng, uint64_t *out)
{
    out[0] = (uint64_t)(rng->state >> 64);
    out[1] = (uint64_t)rng->state;
    out[2] = (uint64_t)(rng->inc >> 64);
    out[3] = (uint64_t)rng->inc;
}

void fmu_normals(uint64_t seed, int64_t n, double *out, uint64_t *state)
{
    msk_pcg64 rng;
    msk_pcg64_seed(&rng, seed);
    words(&rng, state);
    for (int64_t i = 0; i < n; i++) out[i] = msk_standard_normal(&rng);
    words(&rng, state + 4);
}

typedef struct {
    const uint64_t *raw;
    int64_t size, used, run, accepted, rejected, tail, overrun;
} tape;

static uint64_t take(tape *t)
{
    if (t->used < t->size) return t->raw[t->used++];
    t->overrun = 1;
    return (uint64_t)1 << 63; /* ends any loop: a 0 from the rectangle, 0.5 to the tail */
}

static uint64_t tape_uint64(void *st)
{
    tape *t = st;
    if (t->run == 1) t->rejected++;
    else if (t->run > 1) t->tail++;
    t->run = 0;
    return take(t);
}

static double tape_double(void *st)
{
    tape *t = st;
    t->run++;
    return (double)(take(t) >> 11) * (1.0 / 9007199254740992.0); /* numpy's pcg64_next_double */
}

void tape_normals(const uint64_t *raw, int64_t size, int64_t n, double *out, int64_t *counts)
{
    tape t = {raw, size, 0, 0, 0, 0, 0, 0};
    msk_bitgen bitgen = {&t, tape_uint64, 0, tape_double, tape_uint64}; /* normals never take 32 bits */
    for (int64_t i = 0; i < n; i++) {
        out[i] = random_standard_normal(&bitgen);
        if (t.run == 1) t.accepted++;
        else if (t.run > 1) t.tail++;
        t.run = 0;
    }
    counts[0] = t.used;
    counts[1] = t.accepted;
    counts[2] = t.rejected;
    counts[3] = t.tail;
    counts[4] = t.overrun;
}
"""


def _build(folder: Path, sources: list[Path], libraries: list[Path]) -> ctypes.CDLL:
    folder.mkdir(parents=True, exist_ok=True)
    shim = folder / "probe.c"
    shim.write_text(SHIM)
    target = folder / "libprobe.so"
    # -Bsymbolic: each probe calls its own random_standard_normal, though both define one
    compile_shared([*sources, NATIVE_SOURCES / "msk_sensors.c", shim], target, [NATIVE_SOURCES], libraries, "$ORIGIN", ["-Wl,-Bsymbolic"])
    lib = ctypes.CDLL(str(target))
    lib.fmu_normals.argtypes = [c_uint64, c_int64, POINTER(c_double), POINTER(c_uint64)]
    lib.fmu_normals.restype = None
    lib.tape_normals.argtypes = [POINTER(c_uint64), c_int64, c_int64, POINTER(c_double), POINTER(c_int64)]
    lib.tape_normals.restype = None
    return lib


def _fmu_normals(lib: ctypes.CDLL, seed: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    out = np.empty(n)
    state = np.empty(8, dtype=np.uint64)
    lib.fmu_normals(seed, n, out.ctypes.data_as(POINTER(c_double)), state.ctypes.data_as(POINTER(c_uint64)))
    return out, state


def _words(state: dict) -> list[int]:
    """numpy's PCG64 state dict as msk_pcg64's (state, inc), high and low 64 bits each."""
    s, inc = state["state"]["state"], state["state"]["inc"]
    return [s >> 64, s & (2**64 - 1), inc >> 64, inc & (2**64 - 1)]


@pytest.fixture(scope="module")
def vendored(tmp_path_factory) -> ctypes.CDLL:
    return _build(tmp_path_factory.mktemp("npy-normal"), [NATIVE_SOURCES / "npy_normal.c"], [])


@pytest.mark.parametrize("seed", SEEDS)
def test_native_normals_equal_numpy_default_rng_bit_for_bit_through_tail_and_wedge(vendored, seed):
    generator = np.random.Generator(np.random.PCG64(seed))  # what plant.faults.Sensors draws from
    seeded = _words(generator.bit_generator.state)
    expected = generator.standard_normal(N)

    native, state = _fmu_normals(vendored, seed, N)
    assert state[:4].tolist() == seeded  # msk_pcg64_seed is SeedSequence + PCG64 seeding
    assert np.array_equal(native.view(np.uint64), expected.view(np.uint64))  # every bit, signed zeros too
    assert state[4:].tolist() == _words(generator.bit_generator.state)  # and the same raw draws consumed
    assert np.abs(native).max() > ZIGGURAT_NOR_R  # the idx == 0 tail returned

    # the same algorithm on numpy's raw outputs, counting the branches that ran for these N draws
    raw = np.random.PCG64(seed).random_raw(N + N // 20 + 1000)
    taped = np.empty(N)
    counts = np.zeros(5, dtype=np.int64)
    vendored.tape_normals(raw.ctypes.data_as(POINTER(c_uint64)), raw.size, N, taped.ctypes.data_as(POINTER(c_double)), counts.ctypes.data_as(POINTER(c_int64)))
    used, accepted, rejected, tail, overrun = counts.tolist()
    assert not overrun
    assert np.array_equal(taped.view(np.uint64), expected.view(np.uint64))
    ahead = np.random.PCG64(seed)
    ahead.advance(used)
    assert _words(ahead.state) == state[4:].tolist()  # the probe consumed what the FMU's generator did
    assert accepted > 0 and rejected > 0  # the wedge test both accepted and rejected
    assert tail == np.count_nonzero(np.abs(expected) > ZIGGURAT_NOR_R) > 0  # every tail draw, and only those, beyond r


@pytest.mark.skipif(not NPYRANDOM.is_file() or not sys.platform.startswith("linux"), reason="numpy's libnpyrandom.a is linked here only on Linux")
def test_vendored_normal_equals_numpy_libnpyrandom_build(vendored, tmp_path):
    own = _build(tmp_path, [], [NPYRANDOM])
    for seed in SEEDS[:2]:
        mine, state = _fmu_normals(vendored, seed, N)
        theirs, their_state = _fmu_normals(own, seed, N)
        assert np.array_equal(mine.view(np.uint64), theirs.view(np.uint64))
        assert np.array_equal(state, their_state)
