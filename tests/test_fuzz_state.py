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
