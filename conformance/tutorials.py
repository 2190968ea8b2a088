"""The tutorial corpus (issue 5): each program of examples/tutorials/ compared with Mesa at several frames.

Each case runs ``pygl-soft compare`` on one program at one frame: the
program unmodified on pygl_soft, and under real PyOpenGL on Mesa's llvmpipe
with the headless GLUT's EGL pbuffer as its window. A case is exact when
every pixel (all four channels) is equal; the known gaps are listed in
``EXPECTED_FAILURES`` with their figures and reason.

Run as a script for the table: ``python -m conformance.tutorials``.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT / "examples" / "tutorials"

#: known inexact cases: id -> (figures, reason)
EXPECTED_FAILURES: dict = {}


@dataclass(frozen=True)
class Case:
    """One program at one frame, with its scripted keys."""

    program: str
    frame: int
    keys: str | None = None
    size: tuple | None = None

    @property
    def id(self) -> str:
        return f"{Path(self.program).stem}@{self.frame}" + (f"+{self.keys}" if self.keys else "")


#: the corpus: program -> (frames, scripted keys)
PROGRAMS = {
    "checkerboard.py": ((1, 5, 30), None),
    "two_textures.py": ((1, 4, 20), None),
    "mipmap_levels.py": ((1, 3, 12), None),
    "wrap_modes.py": ((1, 6), None),
    "texgen_planes.py": ((1, 5), None),
    "subimage_update.py": ((1, 3, 9), None),
    "filters_keys.py": ((1, 3, 5), "2:f,4:f"),
    "fog_floor.py": ((1, 3, 5), "2:m,4:m"),
    "particles.py": ((2, 10), None),
    "display_lists.py": ((1, 3, 8), None),
    "multitexture_lightmap.py": ((1, 3), None),
    "cubemap_reflection.py": ((1, 3), None),
    "sphere_map_quadrics.py": ((1, 6), None),
    "glut_shapes.py": ((1, 3), None),
    "lit_textured_cube.py": ((1, 5, 12), None),
    "bitmap_font.py": ((1, 4), None),
    "reshape_window.py": ((2, 4, 5, 9), None),
    "textured_text.py": ((1, 3, 40), None),
}


def cases() -> list:
    """Every corpus case."""
    return [Case(program, f, keys) for program, (frames, keys) in PROGRAMS.items() for f in frames]


def run_case(case: Case, output=None):
    """Compare one case; returns :class:`pygl_soft.dropin.compare.Comparison`."""
    from pygl_soft.dropin.compare import compare

    return compare(CORPUS / case.program, [], case.frame, case.size, case.keys, output=output)


def main() -> int:
    """Print one line per case and the unexpected failures."""
    bad = []
    for case in cases():
        result = run_case(case)
        known = case.id in EXPECTED_FAILURES
        print(f"{case.id}: {result}" + ("  [expected failure]" if known and not result.identical else ""))
        if not result.identical and not known:
            bad.append(case.id)
    print(f"{len(bad)} unexpected inexact cases: {bad}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
