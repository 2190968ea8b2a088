"""The ``pygl-soft`` command: ``conformance``, ``run`` and ``compare``."""
from __future__ import annotations

import sys
from pathlib import Path


def _conformance(argv) -> int:
    root = Path(__file__).resolve().parents[1]
    if not (root / "conformance" / "run.py").exists():
        print("pygl-soft conformance: the conformance/ folder of a pygl_soft checkout is needed "
              f"(looked in {root})", file=sys.stderr)
        return 2
    sys.path.insert(0, str(root))
    from conformance.run import main

    return main(argv)


_RUN_OPTIONS = {"--frame": None, "--output": None, "--size": None, "--keys": None, "--step-ms": "16",
                "--screen": None}

_RUN_USAGE = ("usage: pygl-soft {cmd} PROGRAM.py [program args] --frame K {out}[--size WxH] "
              "[--keys FRAME:KEY,...] [--step-ms MS] [--screen WxH]")


def _program_options(cmd: str, argv, output_required: bool):
    from .dropin.runner import parse_keys, parse_size, split_args

    usage = _RUN_USAGE.format(cmd=cmd, out="--output OUT.png " if output_required else "[--output DIR] ")
    if not argv or argv[0] in ("-h", "--help"):
        print(usage, file=sys.stderr)
        return None
    program, rest = argv[0], argv[1:]
    try:
        values, args = split_args(rest, _RUN_OPTIONS)
        if values["--frame"] is None or not str(values["--frame"]).isdigit() or int(values["--frame"]) < 1:
            raise ValueError("--frame K (a frame number from 1) is required")
        if output_required and not values["--output"]:
            raise ValueError("--output OUT.png is required")
        parse_keys(values["--keys"]), parse_size(values["--size"]), parse_size(values["--screen"], "--screen")
        if not str(values["--step-ms"]).isdigit():
            raise ValueError("--step-ms takes a whole number of milliseconds")
    except ValueError as exc:
        print(f"pygl-soft {cmd}: {exc}\n{usage}", file=sys.stderr)
        return None
    if not Path(program).is_file():
        print(f"pygl-soft {cmd}: no such program: {program}", file=sys.stderr)
        return None
    return program, args, values


def _run(argv) -> int:
    """Run an unmodified PyOpenGL + GLUT program on pygl_soft and write frame K as a PNG."""
    parsed = _program_options("run", argv, output_required=True)
    if parsed is None:
        return 2
    program, args, v = parsed
    from .dropin.runner import parse_keys, parse_size, run_program, save_png

    output = str(Path(v["--output"]).resolve())
    result = run_program(program, args, int(v["--frame"]), "soft", parse_size(v["--size"]), parse_keys(v["--keys"]),
                         int(v["--step-ms"]), parse_size(v["--screen"], "--screen"))
    if result.error:
        print(f"pygl-soft run: {result.error}", file=sys.stderr)
        return 1
    save_png(result.frame, output)
    print(f"frame {v['--frame']} ({result.size[0]}x{result.size[1]}) written to {output} "
          f"in {result.seconds:.3f} s")
    return 0


def _compare(argv) -> int:
    """Run a program on pygl_soft and on real PyOpenGL + Mesa; exit 0 only when frame K is identical."""
    parsed = _program_options("compare", argv, output_required=False)
    if parsed is None:
        return 2
    program, args, v = parsed
    from .dropin.compare import compare
    from .dropin.runner import parse_size

    out = v["--output"] or f"pygl-soft-compare-{Path(program).stem}-frame{v['--frame']}"
    result = compare(program, args, int(v["--frame"]), parse_size(v["--size"]), v["--keys"], int(v["--step-ms"]),
                     out, parse_size(v["--screen"], "--screen"))
    print(result)
    print(f"images and figures written to {Path(out).resolve()}/")
    return 0 if result.identical else 1


COMMANDS = {"conformance": _conformance, "run": _run, "compare": _compare}


def main(argv=None) -> int:
    """Entry point of the console script."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help") or argv[0] not in COMMANDS:
        print("usage: pygl-soft {" + ",".join(COMMANDS) + "} [options]\n"
              "  conformance   run the conformance suite against Mesa and write a report\n"
              "  run           run a PyOpenGL + GLUT program headless on pygl_soft, write frame K as PNG\n"
              "  compare       run it on pygl_soft and on PyOpenGL + Mesa, compare frame K", file=sys.stderr)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    return COMMANDS[argv[0]](argv[1:])


if __name__ == "__main__":
    sys.exit(main())
