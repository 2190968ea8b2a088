"""A fixed-seed slice of the texture-state differential fuzzer (the long run is
``pygl-soft conformance --fuzz-sequences N``)."""
import os

SEQUENCES = int(os.environ.get("PYGL_FUZZ_SEQUENCES", "80"))


def test_fuzz_slice_agrees_with_mesa(mesa):
    from conformance import fuzz_state

    totals = fuzz_state.run_many(seed=7, count=SEQUENCES, length=40)
    assert totals.sequences + len(totals.mesa_crashes) == SEQUENCES
    assert totals.compared > 10_000
    assert not totals.mesa_crashes, f"sequences that crash Mesa: {totals.mesa_crashes}"
    assert not totals.mismatches, (f"{len(totals.mismatches)} of {totals.compared} calls disagree; "
                                   f"first: {totals.mismatches[:5]}")


def test_hypothesis_drawn_sequences_agree_with_mesa(mesa):
    """The same generator driven by hypothesis (fixed database-free derandomized run)."""
    from hypothesis import HealthCheck, given, settings, strategies as st

    import pygl_soft
    from conformance import fuzz_state
    from pygl_soft import GL as soft
    from pygl_soft.reference import fresh_mesa

    available = {name for name in fuzz_state._GENERATORS if hasattr(soft, name)}

    def new_contexts():
        pygl_soft.create_context(64, 64)
        fresh_mesa()

    @settings(max_examples=25, derandomize=True, deadline=None, database=None,
              suppress_health_check=list(HealthCheck))
    @given(rng=st.randoms(use_true_random=False), length=st.integers(1, 40))
    def check(rng, length):
        seq = fuzz_state.random_sequence(rng, length, available)
        out = fuzz_state.run_sequence(seq, soft, mesa, new_contexts)
        assert not out.mismatches, out.mismatches[:3]

    check()
