"""The ``pygl-soft`` command: ``pygl-soft conformance`` (more subcommands follow)."""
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


COMMANDS = {"conformance": _conformance}


def main(argv=None) -> int:
    """Entry point of the console script."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help") or argv[0] not in COMMANDS:
        print("usage: pygl-soft {" + ",".join(COMMANDS) + "} [options]\n"
              "  conformance   run the conformance suite against Mesa and write a report", file=sys.stderr)
        return 0 if argv and argv[0] in ("-h", "--help") else 2
    return COMMANDS[argv[0]](argv[1:])


if __name__ == "__main__":
    sys.exit(main())
