"""The conformance report: a summary table on the terminal and a folder.

The folder holds ``index.html`` (the table, and for image cases the two
images and a diff image), ``summary.json`` (the figures) and
``mismatches.txt`` (every disagreement, one per line). With sampler-suite
figures (conformance/sampler_suite.py) the page also gets the per-profile,
per-family table and the plot of error against run time
(:func:`error_time_svg`, plain SVG written here: no plotting library).
"""
from __future__ import annotations

import html
import json
import math
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np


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
    #: image cases: one dict per case (id, pixels, exact, max_diff, worst, soft_ms, mesa_ms, image)
    scenes: list = field(default_factory=list)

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


def sampler_table(rows: list[dict]) -> str:
    """The sampler suite's per-profile, per-family figures as a fixed-width text table."""
    head = (f"{'profile':<9} {'family':<36} {'cases':>6} {'samples':>8} {'exact %':>8} {'max/255':>10} "
            f"{'rmse/255':>9} {'nonfin':>6} {'raised':>6} {'soft s/M':>9} {'mesa s/M':>9}")
    lines = [head, "-" * len(head)]
    for r in rows:
        lines.append(f"{r['profile']:<9} {r['family']:<36} {r['cases']:>6} {r['samples']:>8} "
                     f"{100 * r['exact_share']:>8.3f} {r['max_diff_255']:>10.4g} {r['rmse_255']:>9.4g} "
                     f"{r['nonfinite_mismatches']:>6} {r.get('raised', 0):>6} {r['soft_s_per_msample']:>9.3f} "
                     f"{r['mesa_s_per_msample']:>9.3f}")
    return "\n".join(lines)


#: plot colours per profile (and Mesa's own timings)
_COLOURS = {"llvmpipe": "#1f77b4", "spec": "#ff7f0e", "mesa": "#555555"}


def _log_range(values, lo_cap, hi_cap):
    v = [x for x in values if x > 0 and math.isfinite(x)]
    lo = max(min(v), lo_cap) if v else lo_cap
    hi = min(max(v), hi_cap) if v else 1.0
    a, b = math.floor(math.log10(lo)), math.ceil(math.log10(hi))
    return a, max(b, a + 1)


def error_time_svg(rows: list[dict], width: int = 760, height: int = 460) -> str:
    """An SVG scatter plot: error (RMSE and max difference, 1/255 steps, log) against
    run time (seconds per million samples, log), one point per profile and family.

    Filled circles are RMSE, open triangles the largest difference; exact
    families (error 0) sit on the "0 (exact)" line below the axis, errors past
    the top of the scale (float textures holding 3e38) on the "off scale"
    line above it. Grey squares mark llvmpipe's own time for the same samples.
    Each point carries a ``<title>`` with its family and figures. Families
    compared in integer units are left out (their figures are in the table).
    """
    # integer families ('[int units]') measure error in integer units, not
    # 1/255 steps: they stay in the table and out of this plot
    rows = [r for r in rows if r.get("units", "1/255") == "1/255"]
    ml, mr, mt, mb = 70, 170, 30, 50
    pw, ph = width - ml - mr, height - mt - mb
    xs = [r["soft_s_per_msample"] for r in rows] + [r["mesa_s_per_msample"] for r in rows]
    ys = [r["rmse_255"] for r in rows] + [r["max_diff_255"] for r in rows]
    x0, x1 = _log_range(xs, 1e-4, 1e6)
    y0, y1 = _log_range(ys, 1e-6, 1e4)
    floor_y, over_y = mt + ph + 18, mt - 14

    def X(v):
        v = min(max(v, 10.0 ** x0), 10.0 ** x1)
        return ml + (math.log10(v) - x0) / (x1 - x0) * pw

    def Y(v):
        if not v > 0:
            return floor_y
        if not math.isfinite(v) or v > 10.0 ** y1:
            return over_y
        return mt + ph - (math.log10(max(v, 10.0 ** y0)) - y0) / (y1 - y0) * ph

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height + 20}" '
           f'font-family="sans-serif" font-size="11">',
           f'<rect x="{ml}" y="{mt}" width="{pw}" height="{ph}" fill="none" stroke="#000"/>']
    for e in range(x0, x1 + 1):
        x = ml + (e - x0) / (x1 - x0) * pw
        out.append(f'<line x1="{x:.1f}" y1="{mt}" x2="{x:.1f}" y2="{mt + ph}" stroke="#ddd"/>'
                   f'<text x="{x:.1f}" y="{mt + ph + 34}" text-anchor="middle">1e{e}</text>')
    for e in range(y0, y1 + 1):
        y = mt + ph - (e - y0) / (y1 - y0) * ph
        out.append(f'<line x1="{ml}" y1="{y:.1f}" x2="{ml + pw}" y2="{y:.1f}" stroke="#ddd"/>'
                   f'<text x="{ml - 6}" y="{y + 4:.1f}" text-anchor="end">1e{e}</text>')
    out.append(f'<text x="{ml - 6}" y="{floor_y + 4}" text-anchor="end">0 (exact)</text>'
               f'<line x1="{ml}" y1="{floor_y}" x2="{ml + pw}" y2="{floor_y}" stroke="#bbb" stroke-dasharray="3,3"/>'
               f'<text x="{ml - 6}" y="{over_y + 4}" text-anchor="end">off scale</text>'
               f'<line x1="{ml}" y1="{over_y}" x2="{ml + pw}" y2="{over_y}" stroke="#bbb" stroke-dasharray="3,3"/>')
    out.append(f'<text x="{ml + pw / 2}" y="{height + 12}" text-anchor="middle">'
               'run time, seconds per million samples (log)</text>'
               f'<text transform="translate(14,{mt + ph / 2}) rotate(-90)" text-anchor="middle">'
               'error against llvmpipe, 1/255 steps (log)</text>')
    seen_mesa = set()
    for r in rows:
        col = _COLOURS.get(r["profile"], "#2ca02c")
        x = X(r["soft_s_per_msample"])
        tip = html.escape(f"{r['family']} / {r['profile']}: {100 * r['exact_share']:.2f}% exact, "
                          f"RMSE {r['rmse_255']:.4g}, max {r['max_diff_255']:.4g} (1/255), "
                          f"{r['soft_s_per_msample']:.3g} s/Msample (llvmpipe {r['mesa_s_per_msample']:.3g})")
        ym, yr = Y(r["max_diff_255"]), Y(r["rmse_255"])
        out.append(f'<g><title>{tip}</title>'
                   f'<path d="M{x - 4:.1f},{ym + 3:.1f} L{x + 4:.1f},{ym + 3:.1f} L{x:.1f},{ym - 4:.1f} Z" '
                   f'fill="none" stroke="{col}"/>'
                   f'<circle cx="{x:.1f}" cy="{yr:.1f}" r="3.5" fill="{col}" fill-opacity="0.75"/></g>')
        if r["family"] not in seen_mesa:
            seen_mesa.add(r["family"])
            xm = X(r["mesa_s_per_msample"])
            out.append(f'<g><title>{html.escape(r["family"])} / llvmpipe (Mesa): '
                       f'{r["mesa_s_per_msample"]:.3g} s/Msample</title>'
                       f'<rect x="{xm - 3:.1f}" y="{floor_y - 3}" width="6" height="6" fill="{_COLOURS["mesa"]}"/></g>')
    lx = ml + pw + 14
    legend = [("llvmpipe", "circle", "llvmpipe profile, RMSE"), ("llvmpipe", "tri", "llvmpipe profile, max"),
              ("spec", "circle", "spec profile, RMSE"), ("spec", "tri", "spec profile, max"),
              ("mesa", "rect", "Mesa llvmpipe time")]
    for i, (p, shape, label) in enumerate(legend):
        y = mt + 10 + 18 * i
        col = _COLOURS[p]
        if shape == "circle":
            out.append(f'<circle cx="{lx}" cy="{y}" r="3.5" fill="{col}"/>')
        elif shape == "tri":
            out.append(f'<path d="M{lx - 4},{y + 3} L{lx + 4},{y + 3} L{lx},{y - 4} Z" fill="none" stroke="{col}"/>')
        else:
            out.append(f'<rect x="{lx - 3}" y="{y - 3}" width="6" height="6" fill="{col}"/>')
        out.append(f'<text x="{lx + 10}" y="{y + 4}">{label}</text>')
    out.append("</svg>")
    return "\n".join(out)


def _sampler_html(rows: list[dict]) -> str:
    if not rows:
        return ""
    def cls(r):  # the llvmpipe profile must be exact; the spec profile is not expected to be
        return "ok" if r["exact_share"] == 1 else ("bad" if r["profile"] == "llvmpipe" else "x")

    body = "".join(
        f"<tr><td>{html.escape(r['profile'])}</td><td>{html.escape(r['family'])}</td><td>{r['cases']}</td>"
        f"<td>{r['samples']}</td><td class={cls(r)}>"
        f"{100 * r['exact_share']:.3f}</td><td>{r['max_diff_255']:.4g}</td><td>{r['rmse_255']:.4g}</td>"
        f"<td>{r['nonfinite_mismatches']}</td><td>{r.get('raised', 0)}</td><td>{r['soft_s_per_msample']:.3f}</td>"
        f"<td>{r['mesa_s_per_msample']:.3f}</td></tr>" for r in rows)
    return ("<h2>Sampler: error against run time, per profile and family</h2>"
            "<p>Exact: all four channels bit-equal to llvmpipe's. Differences in 1/255 steps over the "
            "channels where both values are finite; <i>non-finite</i>: channels where one side is NaN or "
            "infinite and the other is not (or the infinities differ); <i>cases raised</i>: cases where "
            "the profile raised an exception (left out of the other figures). Times: pygl_soft's sampling of the "
            "same samples, and llvmpipe's draw + read-back (one timed draw after a warm-up draw), in "
            "seconds per million samples.</p>"
            "<table><tr><th>profile</th><th>family</th><th>cases</th><th>samples</th><th>exact %</th>"
            "<th>max diff</th><th>RMSE</th><th>non-finite</th><th>cases raised</th><th>pygl_soft s/Msample</th>"
            f"<th>llvmpipe s/Msample</th></tr>{body}</table>"
            f"<h3>Error against run time</h3>{error_time_svg(rows)}")


def scene_strip(ours: bytes, theirs: bytes, diff, path: Path) -> None:
    """Write one scene's images side by side as a PNG: pygl_soft's, Mesa's, and the difference.

    The read-backs are RGBA8 rows bottom to top (flipped here to look as on
    screen, alpha dropped); the difference panel is black where the pixel is
    exact and red where it is not, brighter for larger differences (64 +
    16 x the largest channel difference, saturated).
    """
    from PIL import Image

    h, w = diff.shape
    a = np.frombuffer(ours, np.uint8).reshape(h, w, 4)[::-1, :, :3]
    b = np.frombuffer(theirs, np.uint8).reshape(h, w, 4)[::-1, :, :3]
    d = np.zeros((h, w, 3), np.uint8)
    d[..., 0] = np.where(diff[::-1] > 0, np.minimum(64 + 16 * diff[::-1].astype(np.int32), 255), 0)
    gap = np.full((h, 2, 3), 255, np.uint8)
    Image.fromarray(np.concatenate([a, gap, b, gap, d], axis=1)).save(path, optimize=False, compress_level=1)


def _scenes_html(r: FamilyResult) -> str:
    """The per-case page of an image family: figures and the strip of each case."""
    def row(c):
        bad = c["exact"] != c["pixels"] or c.get("errors", (0, 0))[0] != c.get("errors", (0, 0))[1]
        img = (f"<img loading=lazy src='{html.escape(c['image'])}' style='height:96px;image-rendering:pixelated'>"
               if c.get("image") else "")
        return (f"<tr><td>{html.escape(c['id'])}</td><td>{c['pixels']}</td>"
                f"<td class={'bad' if bad else 'ok'}>{100 * c['exact'] / max(c['pixels'], 1):.3f}</td>"
                f"<td>{c['max_diff']}</td><td>{html.escape(str(c.get('worst') or ''))}</td>"
                f"<td>{c['soft_ms']:.1f}</td><td>{c['mesa_ms']:.1f}</td><td>{html.escape(str(c.get('errors')))}</td>"
                f"<td>{img}</td></tr>")
    return ("<!doctype html><meta charset=utf-8><title>" + html.escape(r.family) + "</title>"
            "<style>body{font-family:sans-serif}td,th{padding:2px 8px;border-bottom:1px solid #ccc}"
            ".ok{color:green}.bad{color:#b00;font-weight:bold}</style>"
            f"<h1>{html.escape(r.family)}</h1><p>{html.escape(r.notes)}</p>"
            "<p>Each strip: pygl_soft | Mesa | difference (black: exact; red: differs).</p>"
            "<table><tr><th>case</th><th>values</th><th>exact %</th><th>max diff</th><th>worst (x, y)</th>"
            "<th>pygl_soft ms</th><th>Mesa ms</th><th>GL errors (soft, Mesa)</th><th>images</th></tr>"
            + "".join(row(c) for c in r.scenes) + "</table>")


def _family_cell(family: str, pages: dict) -> str:
    if family in pages:
        return f"<a href='{html.escape(pages[family])}'>{html.escape(family)}</a>"
    return html.escape(family)


def write(folder: Path, results: list[FamilyResult], meta: dict, sampler: list | None = None) -> None:
    """Write the report folder; ``sampler``: the sampler suite's rows (``Figures.row()``)."""
    folder.mkdir(parents=True, exist_ok=True)
    sampler = sampler or []
    summary = {"meta": meta, "families": [
        {k: v for k, v in asdict(r).items() if k != "mismatches"} | {"share": r.share,
                                                                      "mismatch_count": len(r.mismatches)}
        for r in results], "sampler": sampler}
    pages = {}
    for r in results:
        if r.scenes:
            pages[r.family] = f"scenes-{r.family}.html"
            (folder / pages[r.family]).write_text(_scenes_html(r))
    if sampler:
        (folder / "error_time.svg").write_text(error_time_svg(sampler))
    (folder / "summary.json").write_text(json.dumps(summary, indent=2, default=str))
    with open(folder / "mismatches.txt", "w") as out:
        for r in results:
            for m in r.mismatches:
                out.write(f"{r.family}\t{m}\n")
    rows = "".join(
        f"<tr><td>{_family_cell(r.family, pages)}</td><td>{r.cases}</td><td>{r.compared}</td>"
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
        f"<th>Mesa s</th><th>mismatches</th><th>notes</th></tr>{rows}</table>{_sampler_html(sampler)}{details}")
