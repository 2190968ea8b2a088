"""``pygl-soft compare``: one program on pygl_soft and on real PyOpenGL + Mesa, the frames compared.

Each side runs in its own process (:mod:`.runner`); the frames are
compared pixel by pixel over all four channels: the share of exact pixels,
the largest channel difference and where, and the PSNR (over the RGBA
values; infinite when identical), with both run times (the program's run
up to the captured frame, in its process). Written to the output folder:
``pygl_soft.png``, ``mesa.png``, ``diff.png`` (pygl_soft | Mesa |
difference, black where exact) and ``figures.json``.
"""
from __future__ import annotations

import json
import math
import subprocess
import sys
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np


@dataclass
class Comparison:
    """The figures of one compared frame."""

    program: str
    frame: int
    size: tuple
    pixels: int
    exact: int
    max_diff: int
    worst: tuple | None
    psnr: float
    soft_seconds: float
    mesa_seconds: float
    soft_error: str | None = None
    mesa_error: str | None = None

    @property
    def identical(self) -> bool:
        return self.soft_error is None and self.mesa_error is None and self.exact == self.pixels

    def __str__(self):
        if self.soft_error or self.mesa_error:
            return (f"{self.program} frame {self.frame}: not compared (pygl_soft: {self.soft_error or 'ok'}; "
                    f"Mesa: {self.mesa_error or 'ok'})")
        where = f" at (x, y) = {self.worst}" if self.worst else ""
        return (f"{self.program} frame {self.frame} ({self.size[0]}x{self.size[1]}): {self.exact}/{self.pixels} "
                f"pixels exact ({100 * self.exact / max(self.pixels, 1):.3f}%), max diff {self.max_diff}{where}, "
                f"PSNR {self.psnr:.2f} dB; pygl_soft {self.soft_seconds:.3f} s, Mesa {self.mesa_seconds:.3f} s")


def _run_side(backend, program, args, frame, size, keys, step_ms, tmp: Path, screen=None):
    raw, js = tmp / f"{backend}.npy", tmp / f"{backend}.json"
    cmd = [sys.executable, "-m", "pygl_soft.dropin.runner", "--backend", backend, "--frame", str(frame),
           "--raw", str(raw), "--json", str(js), "--step-ms", str(step_ms)]
    if size:
        cmd += ["--size", f"{size[0]}x{size[1]}"]
    if keys:
        cmd += ["--keys", keys]
    if screen:
        cmd += ["--screen", f"{screen[0]}x{screen[1]}"]
    cmd += [str(program), *args]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    info = json.loads(js.read_text()) if js.exists() else {}
    error = info.get("error")
    if proc.returncode != 0 and not error:
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-12:]
        error = f"exit status {proc.returncode}: " + " | ".join(tail)
    frame_px = np.load(raw) if raw.exists() and not error else None
    return frame_px, info.get("seconds", float("nan")), error


def compare(program, args, frame: int, size=None, keys=None, step_ms: int = 16, output=None,
            screen=None) -> Comparison:
    """Run both sides and compare; write the images and figures to ``output`` (a folder) when given.

    ``screen`` (width, height) is the headless screen's size (the runner's ``--screen``).
    """
    with tempfile.TemporaryDirectory() as tmp:
        ours, soft_s, soft_err = _run_side("soft", program, args, frame, size, keys, step_ms, Path(tmp), screen)
        theirs, mesa_s, mesa_err = _run_side("mesa", program, args, frame, size, keys, step_ms, Path(tmp), screen)
    name = Path(program).name
    if ours is None or theirs is None or ours.shape != theirs.shape:
        if ours is not None and theirs is not None:
            soft_err = f"frame sizes differ: {ours.shape} against Mesa's {theirs.shape}"
        return Comparison(name, frame, (0, 0), 0, 0, 0, None, float("nan"), soft_s, mesa_s, soft_err, mesa_err)
    h, w = ours.shape[:2]
    d = np.abs(ours.astype(np.int16) - theirs.astype(np.int16))
    per_pixel = d.max(axis=-1)
    worst = None
    if per_pixel.max() > 0:
        y, x = np.unravel_index(int(np.argmax(per_pixel)), per_pixel.shape)
        worst = (int(x), int(y))
    mse = float((d.astype(np.float64) ** 2).mean())
    psnr = math.inf if mse == 0 else 10 * math.log10(255.0 ** 2 / mse)
    result = Comparison(name, frame, (w, h), w * h, int((per_pixel == 0).sum()), int(per_pixel.max()), worst, psnr,
                        soft_s, mesa_s)
    if output is not None:
        out = Path(output)
        out.mkdir(parents=True, exist_ok=True)
        from .runner import save_png

        save_png(ours, out / "pygl_soft.png")
        save_png(theirs, out / "mesa.png")
        from PIL import Image

        red = np.zeros((h, w, 3), np.uint8)
        red[..., 0] = np.where(per_pixel > 0, np.minimum(64 + 16 * per_pixel.astype(np.int32), 255), 0)
        gap = np.full((h, 2, 3), 255, np.uint8)
        strip = np.concatenate([ours[::-1, :, :3], gap, theirs[::-1, :, :3], gap, red[::-1]], axis=1)
        Image.fromarray(np.ascontiguousarray(strip)).save(out / "diff.png")
        (out / "figures.json").write_text(json.dumps(asdict(result) | {"identical": result.identical},
                                                     indent=2, default=str))
    return result
