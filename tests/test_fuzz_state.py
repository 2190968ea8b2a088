"""A fixed-seed slice of the texture-state differential fuzzer (the long run is
``pygl-soft conformance --fuzz-sequences N``)."""
import os
import random

import pytest

SEQUENCES = int(os.environ.get("PYGL_FUZZ_SEQUENCES", "60"))


@pytest.mark.parametrize("seed", [1, 2])
def test_fuzz_slice_agrees_with_mesa(soft, mesa, seed):
    import pygl_soft
    from conformance import fuzz_state
    from pygl_soft.reference import fresh_mesa

    available = {name for name in fuzz_state._GENERATORS if hasattr(soft, name)}

    def new_contexts():
        pygl_soft.create_context(64, 64)
        fresh_mesa()

    mismatches, compared = [], 0
    for i in range(SEQUENCES // 2):
        rng = random.Random(seed * 1_000_003 + i)
        seq = fuzz_state.random_sequence(rng, 40, available)
        out = fuzz_state.run_sequence(seq, soft, mesa, new_contexts)
        compared += out.compared
        mismatches += [(i,) + m for m in out.mismatches]
    assert compared > 0
    assert not mismatches, f"{len(mismatches)} of {compared} calls disagree; first: {mismatches[:5]}"
