"""Run the conformance families against Mesa and write the report."""
from __future__ import annotations

import argparse
import time
from pathlib import Path

from . import fuzz_state
from .report import FamilyResult, Progress, sampler_table, scene_strip, table, write


def run_state_fuzz(sequences: int, length: int, seed: int) -> FamilyResult:
    """The differential fuzzer of texture state: ``sequences`` random sequences."""
    progress = Progress("state fuzz", sequences)
    start = time.perf_counter()
    totals = fuzz_state.run_many(seed, sequences, length, progress=lambda t: progress.update(
        t.sequences, f"sequences, {t.compared} calls compared, {len(t.mismatches)} mismatches"))
    result = FamilyResult("texture-state-fuzz", cases=totals.sequences, compared=totals.compared,
                          agreed=totals.compared - len(totals.mismatches), mismatches=totals.mismatches)
    result.soft_seconds = time.perf_counter() - start
    result.mesa_seconds = float("nan")
    result.notes = (f"seed {seed}, {length} calls per sequence, {totals.calls} calls issued; "
                    f"{len(totals.mesa_crashes)} sequences crash Mesa itself {totals.mesa_crashes[:10]}; "
                    f"{totals.flaky_crashes} one-off Mesa crashes retried; time is both devices, 2 workers")
    return result


def run_mipmaps(long: bool) -> FamilyResult:
    """glGenerateMipmap cases (conformance/mipgen_cases.py): every stored value compared."""
    from pygl_soft.reference import fresh_mesa

    from . import mipgen_cases

    cases = mipgen_cases.cases(long)
    result = FamilyResult("mipmap-generation", notes="long sweep" if long else "default slice")
    progress = Progress("mipmaps", len(cases))
    start = time.perf_counter()
    gl = fresh_mesa()
    worst = 0.0
    for i, case in enumerate(cases):
        figures = mipgen_cases.run_case(gl, case)
        result.cases += 1
        result.compared += figures.compared
        result.agreed += figures.exact
        if figures.exact != figures.compared:
            expected = case.id in mipgen_cases.EXPECTED_FAILURES
            result.mismatches.append((case.id, str(figures), "expected failure" if expected else "NEW"))
            worst = max(worst, figures.max_diff)
        progress.update(i + 1, f"cases, {result.compared} values, {len(result.mismatches)} inexact")
    result.soft_seconds = time.perf_counter() - start
    result.mesa_seconds = float("nan")
    result.notes += f"; largest difference {worst:g} (stored units); time is both devices"
    return result


def run_format_sweeps() -> list:
    """glGetTexImage / glTexImage2D over every (internal format, format, type)."""
    from . import getteximage_sweep as G

    out = []
    for name, fn in (("getteximage-combinations", G.run), ("teximage-upload-combinations", G.run_uploads)):
        start = time.perf_counter()
        tried, accepted, exact, mismatches = fn()
        result = FamilyResult(name, cases=tried, compared=accepted, agreed=exact)
        known = getattr(G, "KNOWN_UPLOAD_GAPS", {})
        for m in mismatches:
            key = (int(m[1], 16), int(m[2], 16)) if len(m) > 2 else None
            result.mismatches.append(m + (("expected failure: " + known[key]) if key in known else "NEW",))
        result.soft_seconds = time.perf_counter() - start
        result.mesa_seconds = float("nan")
        result.notes = (f"{tried} combinations tried, {accepted} accepted by Mesa, {exact} byte-exact; "
                        "time is both devices")
        out.append(result)
    return out


def run_readpixels(long: bool) -> FamilyResult:
    """glReadPixels over every (format, type), pack states, pack buffers, clipped rectangles, depth and stencil."""
    from . import readpixels_sweep as R

    result = FamilyResult("readpixels-combinations", notes="long sweep" if long else "default slice")
    for case, ok, fig in R.run(long):
        result.cases += 1
        result.compared += fig.bytes
        result.agreed += fig.equal
        result.soft_seconds += fig.soft_seconds
        result.mesa_seconds += fig.mesa_seconds
        if not ok:
            name = str(getattr(case, "id", case))
            known = name in R.EXPECTED_FAILURES
            result.mismatches.append((name, f"errors {fig.soft_error}/{fig.mesa_error}, {fig.equal}/{fig.bytes} "
                                      "bytes equal", "expected failure" if known else "NEW"))
    result.notes += "; compared: the bytes written, and the GL error of every case"
    return result


def run_tutorials() -> FamilyResult:
    """The tutorial corpus (conformance/tutorials.py): unmodified GLUT programs, pygl_soft against PyOpenGL + Mesa."""
    from . import tutorials as T

    result = FamilyResult("tutorial-programs")
    for case in T.cases():
        fig = T.run_case(case)
        result.cases += 1
        result.compared += fig.pixels
        result.agreed += fig.exact
        result.soft_seconds += fig.soft_seconds if fig.soft_seconds == fig.soft_seconds else 0.0
        result.mesa_seconds += fig.mesa_seconds if fig.mesa_seconds == fig.mesa_seconds else 0.0
        if not fig.identical:
            known = case.id in T.EXPECTED_FAILURES
            result.mismatches.append((case.id, str(fig), "expected failure" if known else "NEW"))
    result.notes = (f"{len(T.PROGRAMS)} programs of examples/tutorials/, each run in its own process on both sides "
                    "(times: the program's run up to the frame)")
    return result


def run_pipeline_bench(repeat: int) -> list:
    """The pipeline benchmarks (conformance/bench_pipeline.py): 512x512 frames on both devices in the same run.

    One family row each: the per-frame medians of draw + glReadPixels, their
    ratio, and the comparison of the last frames (a fast wrong image is
    worthless, so the frames must be equal).
    """
    from . import bench_pipeline as P

    out = []
    for name, fig in P.run(repeat).items():
        r = FamilyResult(f"bench:{name}", cases=repeat, compared=fig["pixels"], agreed=fig["exact"],
                         soft_seconds=fig["soft_ms"] / 1e3, mesa_seconds=fig["mesa_ms"] / 1e3)
        r.notes = (f"median of {repeat} frames: pygl_soft {fig['soft_ms']:.1f} ms, Mesa {fig['mesa_ms']:.1f} ms, "
                   f"ratio {fig['ratio']:.1f}x (goal 10x; best frames {fig['ratio_best']:.1f}x, frame by frame "
                   f"{fig['ratio_paired']:.1f}x); max diff {fig['max_diff']}")
        if fig["exact"] != fig["pixels"]:
            r.mismatches.append((name, f"{fig['exact']}/{fig['pixels']} exact, max diff {fig['max_diff']}", "NEW"))
        out.append(r)
    return out


#: sampler cases run by ``--quick`` when ``--sampler-cases`` is not given
QUICK_SAMPLER_CASES = 300


def run_sampler(n_cases: int | None, seed: int = 1):
    """The sampler suite (conformance/sampler_suite.py) under both profiles.

    Returns
    -------
    (FamilyResult, list of dict)
        The main-table row (the llvmpipe profile: cases, samples compared,
        samples exact, both devices' times; every inexact case a mismatch,
        NEW unless listed in ``sampler_suite.EXPECTED_FAILURES``) and the
        per-profile, per-family rows of the report.
    """
    from . import sampler_suite as S

    entries = S.select(S.registry(), n_cases, seed)
    progress = Progress("sampler", len(entries))
    start = time.perf_counter()
    figs, failures = S.run_suite(entries, progress=lambda done, nfail: progress.update(
        done, f"cases, {nfail} llvmpipe-profile failures"))
    wall = time.perf_counter() - start
    ll = [f for f in figs if f.profile == "llvmpipe"]
    result = FamilyResult("sampler-suite (llvmpipe profile)", cases=sum(f.cases for f in ll),
                          compared=sum(f.samples for f in ll), agreed=sum(f.exact for f in ll),
                          mismatches=failures)
    result.soft_seconds = sum(f.soft_seconds for f in ll)
    result.mesa_seconds = sum(f.mesa_seconds for f in ll)
    spec = [f for f in figs if f.profile == "spec"]
    result.notes = (f"{len(entries)} of {len(S.registry())} cases ({len({f.family for f in figs})} families), "
                    f"samples compared bitwise; spec profile {sum(f.exact for f in spec)} of "
                    f"{sum(f.samples for f in spec)} exact, {sum(f.soft_seconds for f in spec):.2f} s; "
                    f"Mesa time is one timed draw + read-back per case; wall {wall:.1f} s")
    return result, [f.row() for f in figs]


def run_scenes(family: str, module, cases: list, long: bool, report: Path | None = None) -> FamilyResult:
    """Scenes drawn through the GL API and replayed on Mesa (conformance/scenes_*.py): every pixel compared.

    Each case is one GL call stream: pygl_soft draws it, the same calls run on
    Mesa, both read back with glReadPixels. A case is inexact when a pixel or
    the GL error differs; one listed in the module's ``EXPECTED_FAILURES`` is
    reported as such, with its figures. Every case's figures are kept
    (``result.scenes``) and, with ``report``, its images are written there
    (``images/<family>/<case>.png``: pygl_soft | Mesa | difference).
    """
    expected = getattr(module, "EXPECTED_FAILURES", {})
    case_id = (lambda c: c) if cases and isinstance(cases[0], str) else (lambda c: c.id)
    result = FamilyResult(family, notes="long sweep" if long else "default slice")
    progress = Progress(family, len(cases))
    worst = 0
    images = None
    if report is not None:
        images = Path(report) / "images" / family
        images.mkdir(parents=True, exist_ok=True)
    for i, case in enumerate(cases):
        fig, (ours, theirs, diff) = module.run_case(case, keep_images=True)
        row = {"id": case_id(case), "pixels": fig.pixels, "exact": fig.exact, "max_diff": fig.max_diff,
               "worst": fig.worst, "soft_ms": 1e3 * fig.soft_seconds, "mesa_ms": 1e3 * fig.mesa_seconds,
               "errors": fig.errors}
        if images is not None and ours is not None and theirs is not None:
            name = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in row["id"]) + ".png"
            scene_strip(ours, theirs, diff, images / name)
            row["image"] = f"images/{family}/{name}"
        result.scenes.append(row)
        result.cases += 1
        result.compared += fig.pixels
        result.agreed += fig.exact
        result.soft_seconds += fig.soft_seconds
        result.mesa_seconds += fig.mesa_seconds
        if fig.exact != fig.pixels or fig.errors[0] != fig.errors[1]:
            name = case_id(case)
            known = name in expected
            result.mismatches.append((name, str(fig), ("expected failure: " + str(expected[name])) if known
                                      else "NEW"))
            worst = max(worst, fig.max_diff)
        progress.update(i + 1, f"cases, {result.compared} pixels, {len(result.mismatches)} inexact")
    result.notes += (f"; largest difference {worst} (8-bit steps); times are draw + glReadPixels on each "
                     "device (Mesa's include PyOpenGL's per-call overhead)")
    return result


def run_gl_scenes(long: bool, report: Path | None = None) -> list:
    """Every scene family: textured quads (issue 3's GL-API path), fragment stages, texgen, vertex arrays,
    stiff geometry / culling / clip planes, points, lines and polygon modes, the stencil test (colour, stencil
    and depth), framebuffer objects (render to texture, every depth format, other colour formats, several
    draw buffers), the named scenes of issue 4, the y-inverted window; lighting, raster positions and pixel
    rectangles, polygon stipple and the attribute stacks (issue 5)."""
    from . import (scenes_arrays as A, scenes_fragment as F, scenes_geometry as G, scenes_lines as L,
                   scenes_fbo as B, scenes_lighting as LT, scenes_named as N, scenes_pixels as P,
                   scenes_quads as Q, scenes_stencil as S, scenes_stipple as SP, scenes_texgen as T,
                   scenes_window as W)

    quads = Q.quad_cases(long) + Q.env_cases() + Q.lecture_cases(long)
    return [run_scenes("gl-api-textured-quads", Q, quads, long, report),
            run_scenes("gl-fragment-stages", F, F.all_cases(long), long, report),
            run_scenes("gl-texgen-cube-shadow", T, T.all_cases(), long, report),
            run_scenes("gl-vertex-arrays-lists", A, A.path_cases() + A.type_cases(), long, report),
            run_scenes("gl-geometry-stiff-culling-clipping", G, G.cases(), long, report),
            run_scenes("gl-points-lines", L, sorted(L.cases()), long, report),
            run_scenes("gl-stencil", S, S.cases(long), long, report),
            run_scenes("gl-framebuffer-objects", B, B.cases(), long, report),
            run_scenes("gl-named-scenes", N, N.cases(), long, report),
            run_scenes("gl-window-y-inverted", W, W.cases(long), long, report),
            run_scenes("gl-lighting", LT, LT.cases(), long, report),
            run_scenes("gl-pixel-rectangles", P, P.cases(), long, report),
            run_scenes("gl-polygon-stipple-attrib", SP, SP.cases(), long, report)]


def main(argv=None) -> int:
    """``pygl-soft conformance``: run the suite, print the table, write the report."""
    parser = argparse.ArgumentParser(prog="pygl-soft conformance", description=__doc__)
    parser.add_argument("--report", default="report", help="folder for the report (default: report/)")
    parser.add_argument("--fuzz-sequences", type=int, default=2100, help="state fuzzer sequences (default 2100)")
    parser.add_argument("--fuzz-length", type=int, default=50, help="calls per fuzzer sequence (default 50)")
    parser.add_argument("--seed", type=int, default=1, help="fuzzer seed (default 1)")
    parser.add_argument("--quick", action="store_true",
                        help=f"default slices only (no long sweeps; {QUICK_SAMPLER_CASES} sampler cases)")
    parser.add_argument("--sampler-cases", type=int, default=None, metavar="N",
                        help="run N sampler cases spread over every family (default: all)")
    parser.add_argument("--sampler-only", action="store_true", help="run the sampler suite only")
    args = parser.parse_args(argv)
    n_sampler = args.sampler_cases if args.sampler_cases is not None else (
        QUICK_SAMPLER_CASES if args.quick else None)
    sampler_result, sampler_rows = run_sampler(n_sampler, args.seed)
    results = [sampler_result]
    if not args.sampler_only:
        results = [run_state_fuzz(args.fuzz_sequences, args.fuzz_length, args.seed), *run_format_sweeps(),
                   run_readpixels(not args.quick),
                   run_mipmaps(not args.quick), sampler_result, *run_gl_scenes(not args.quick, Path(args.report)),
                   run_tutorials(), *run_pipeline_bench(3 if args.quick else 11)]
    print(table(results))
    print(sampler_table(sampler_rows))
    from pygl_soft.reference import open_mesa

    gl = open_mesa()
    meta = {"reference": (gl.glGetString(gl.GL_RENDERER) or b"").decode() + " / "
            + (gl.glGetString(gl.GL_VERSION) or b"").decode(),
            "fuzz_sequences": args.fuzz_sequences, "fuzz_length": args.fuzz_length, "seed": args.seed}
    meta["sampler_cases"] = sampler_result.cases
    write(Path(args.report), results, meta, sampler_rows)
    print(f"report written to {Path(args.report).resolve()}/index.html")
    new = [m for r in results for m in r.mismatches if "expected failure" not in str(m)]
    return 0 if not new else 1


if __name__ == "__main__":
    raise SystemExit(main())
