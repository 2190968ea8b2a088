"""The conformance report: a summary table on the terminal and a folder.

The folder holds ``index.html`` (the table, and for image cases the two
images and a diff image), ``summary.json`` (the figures) and
``mismatches.txt`` (every disagreement, one per line).
"""
from __future__ import annotations

import html
import json
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path


@dataclass
class FamilyResult:
    """Figures for one family of cases."""

    family: str
    cases: int = 0
    compared: int = 0
    agreed: int = 0
    soft_seconds: float = 0.0
    mesa_seconds: float = 0.0
    mismatches: list = field(default_factory=list)
    notes: str = ""

    @property
    def share(self) -> float:
        return 1.0 if self.compared == 0 else self.agreed / self.compared


class Progress:
    """A one-line counter on stderr for long runs."""

    def __init__(self, label: str, total: int):
        self.label, self.total, self.start = label, total, time.perf_counter()
        self.tty = sys.stderr.isatty()
        self._last = 0.0

    def update(self, done: int, extra: str = "") -> None:
        now = time.perf_counter()
        if done < self.total and now - self._last < (0.2 if self.tty else 10.0):
            return
        self._last = now
        rate = done / max(now - self.start, 1e-9)
        line = f"[{self.label}] {done}/{self.total} {extra} ({rate:.1f}/s)"
        sys.stderr.write(("\r" + line) if self.tty else line + "\n")
        if done >= self.total and self.tty:
            sys.stderr.write("\n")
        sys.stderr.flush()


def table(results: list[FamilyResult]) -> str:
    """The summary as a fixed-width text table."""
    head = f"{'family':<28} {'cases':>7} {'compared':>10} {'agree %':>9} {'soft s':>8} {'mesa s':>8} {'ratio':>6}"
    lines = [head, "-" * len(head)]
    for r in results:
        timed = r.mesa_seconds == r.mesa_seconds and r.mesa_seconds > 0  # not NaN: devices timed apart
        mesa = f"{r.mesa_seconds:>8.2f}" if timed else f"{'n/a':>8}"
        ratio = f"{r.soft_seconds / r.mesa_seconds:>6.2f}" if timed else f"{'n/a':>6}"
        lines.append(f"{r.family:<28} {r.cases:>7} {r.compared:>10} {100 * r.share:>9.4f} "
                     f"{r.soft_seconds:>8.2f} {mesa} {ratio}")
    return "\n".join(lines)


def write(folder: Path, results: list[FamilyResult], meta: dict) -> None:
    """Write the report folder."""
    folder.mkdir(parents=True, exist_ok=True)
    summary = {"meta": meta, "families": [
        {k: v for k, v in asdict(r).items() if k != "mismatches"} | {"share": r.share,
                                                                      "mismatch_count": len(r.mismatches)}
        for r in results]}
    (folder / "summary.json").write_text(json.dumps(summary, indent=2, default=str))
    with open(folder / "mismatches.txt", "w") as out:
        for r in results:
            for m in r.mismatches:
                out.write(f"{r.family}\t{m}\n")
    rows = "".join(
        f"<tr><td>{html.escape(r.family)}</td><td>{r.cases}</td><td>{r.compared}</td>"
        f"<td class={'ok' if r.share == 1 else 'bad'}>{100 * r.share:.4f}</td><td>{r.soft_seconds:.2f}</td>"
        f"<td>{r.mesa_seconds:.2f}</td><td>{len(r.mismatches)}</td><td>{html.escape(r.notes)}</td></tr>"
        for r in results)
    details = "".join(
        f"<h3>{html.escape(r.family)}: first mismatches</h3><pre>"
        + html.escape("\n".join(str(m) for m in r.mismatches[:50])) + "</pre>"
        for r in results if r.mismatches)
    (folder / "index.html").write_text(
        "<!doctype html><meta charset=utf-8><title>pygl_soft conformance</title>"
        "<style>body{font-family:sans-serif}td,th{padding:2px 8px;border-bottom:1px solid #ccc}"
        ".ok{color:green}.bad{color:#b00;font-weight:bold}</style>"
        f"<h1>pygl_soft against {html.escape(meta.get('reference', 'Mesa'))}</h1>"
        f"<p>{html.escape(json.dumps({k: v for k, v in meta.items() if k != 'reference'}))}</p>"
        "<table><tr><th>family</th><th>cases</th><th>compared</th><th>agree %</th><th>pygl_soft s</th>"
        f"<th>Mesa s</th><th>mismatches</th><th>notes</th></tr>{rows}</table>{details}")
