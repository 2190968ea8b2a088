"""Run the conformance families against Mesa and write the report."""
from __future__ import annotations

import argparse
import random
import time
from pathlib import Path

from . import fuzz_state
from .report import FamilyResult, Progress, table, write


def run_state_fuzz(sequences: int, length: int, seed: int) -> FamilyResult:
    """The differential fuzzer of texture state: ``sequences`` random sequences."""
    import pygl_soft
    from pygl_soft import GL as soft_gl
    from pygl_soft.reference import fresh_mesa, open_mesa

    mesa_gl = open_mesa()
    available = {name for name in fuzz_state._GENERATORS if hasattr(soft_gl, name)}
    result = FamilyResult("texture-state-fuzz", notes=f"seed {seed}, {length} calls per sequence; "
                                                      f"calls: {', '.join(sorted(available))}")

    def new_contexts():
        pygl_soft.create_context(64, 64)
        fresh_mesa()

    progress = Progress("state fuzz", sequences)
    start = time.perf_counter()
    for i in range(sequences):
        rng = random.Random(seed * 1_000_003 + i)
        seq = fuzz_state.random_sequence(rng, length, available)
        out = fuzz_state.run_sequence(seq, soft_gl, mesa_gl, new_contexts)
        result.cases += 1
        result.compared += out.compared
        result.agreed += out.compared - len(out.mismatches)
        result.mismatches += [(i,) + m for m in out.mismatches]
        progress.update(i + 1, f"sequences, {result.compared} calls, {len(result.mismatches)} mismatches")
    result.soft_seconds = time.perf_counter() - start  # both devices interleaved
    result.mesa_seconds = float("nan")
    result.notes += "; time is both devices together (calls interleave)"
    return result


def main(argv=None) -> int:
    """``pygl-soft conformance``: run the suite, print the table, write the report."""
    parser = argparse.ArgumentParser(prog="pygl-soft conformance", description=__doc__)
    parser.add_argument("--report", default="report", help="folder for the report (default: report/)")
    parser.add_argument("--fuzz-sequences", type=int, default=2000, help="state fuzzer sequences (default 2000)")
    parser.add_argument("--fuzz-length", type=int, default=50, help="calls per fuzzer sequence (default 50)")
    parser.add_argument("--seed", type=int, default=1, help="fuzzer seed (default 1)")
    args = parser.parse_args(argv)
    results = [run_state_fuzz(args.fuzz_sequences, args.fuzz_length, args.seed)]
    print(table(results))
    from pygl_soft.reference import open_mesa

    gl = open_mesa()
    meta = {"reference": (gl.glGetString(gl.GL_RENDERER) or b"").decode() + " / "
            + (gl.glGetString(gl.GL_VERSION) or b"").decode(),
            "fuzz_sequences": args.fuzz_sequences, "fuzz_length": args.fuzz_length, "seed": args.seed}
    write(Path(args.report), results, meta)
    print(f"report written to {Path(args.report).resolve()}/index.html")
    return 0 if all(r.share == 1.0 for r in results) else 1
