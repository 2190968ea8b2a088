"""Run fuzzer sequences in this process and print one JSON line per sequence.

``python -m conformance.fuzz_worker SEED LENGTH I [I ...]``

The parent (:func:`conformance.fuzz_state.run_many`) runs workers as
subprocesses so that a crash inside Mesa ends one worker, not the run.
"""
from __future__ import annotations

import json
import random
import sys


def main(argv) -> int:
    import pygl_soft
    from pygl_soft import GL as soft_gl
    from pygl_soft.reference import fresh_mesa, open_mesa

    from . import fuzz_state

    seed, length, indices = int(argv[0]), int(argv[1]), [int(a) for a in argv[2:]]
    mesa_gl = open_mesa()
    available = sorted(name for name in fuzz_state._GENERATORS if hasattr(soft_gl, name))

    def new_contexts():
        pygl_soft.create_context(64, 64)
        fresh_mesa()

    for i in indices:
        rng = random.Random(fuzz_state.sequence_seed(seed, i))
        seq = fuzz_state.random_sequence(rng, length, set(available))
        out = fuzz_state.run_sequence(seq, soft_gl, mesa_gl, new_contexts)
        line = {"i": i, "calls": out.calls, "compared": out.compared,
                "mismatches": [repr(m) for m in out.mismatches]}
        sys.stdout.write(json.dumps(line) + "\n")
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
