"""Point and line state: glPointSize, glLineWidth, glLineStipple and their queries (Mesa 22.3).

Measured on Mesa 22.3 llvmpipe (tests/test_pipeline_points.py, test_pipeline_lines.py):

* glLineWidth / glPointSize with a value <= 0 are GL_INVALID_VALUE and
  change nothing; larger values are stored unclamped (300, 1000, NaN too)
  and read back as given; the draw clamps them (``st_atom_rasterizer.c``:
  line width to [1, 255] = MinLineWidth..MaxLineWidth, point size to
  [GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX] and LP_MAX_POINT_WIDTH 255);
* GL_ALIASED_LINE_WIDTH_RANGE, GL_SMOOTH_LINE_WIDTH_RANGE (= GL_LINE_WIDTH_RANGE),
  GL_ALIASED_POINT_SIZE_RANGE and GL_SMOOTH_POINT_SIZE_RANGE (= GL_POINT_SIZE_RANGE)
  are (1, 255); both granularities 0.1; GL_POINT_SIZE_MIN 0, GL_POINT_SIZE_MAX 255,
  GL_POINT_FADE_THRESHOLD_SIZE 1;
* glLineStipple clamps the factor to [1, 256] (no error for 0 or 300); the
  pattern is the low 16 bits; defaults 0xFFFF and 1.

glPointParameterf/fv/i/iv (``main/points.c``; measured, tests/test_pipeline_polymode.py):

* GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE: a value
  < 0 is GL_INVALID_VALUE; anything else is stored as given (-0.0, NaN, a
  maximum below the minimum);
* GL_POINT_DISTANCE_ATTENUATION: three floats, stored unchecked (negative, NaN);
  the scalar forms are accepted too and store (param, 0, 0);
* GL_POINT_SPRITE_COORD_ORIGIN: ``(GLenum) param`` must be GL_LOWER_LEFT or
  GL_UPPER_LEFT (else GL_INVALID_VALUE; 0x8CA2 + 0.7 truncates to UPPER_LEFT,
  -1.0 is invalid); default GL_UPPER_LEFT;
* any other pname (GL_POINT_SIZE too) is GL_INVALID_ENUM.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum, invalid_value
from .queries import register

F32 = np.float32

__all__ = ["glLineWidth", "glPointSize", "glLineStipple", "glPointParameterf", "glPointParameterfv",
           "glPointParameteri", "glPointParameteriv", "raster_state"]

#: llvmpipe's PIPE_CAPF_MAX_LINE_WIDTH and PIPE_CAPF_MAX_POINT_SIZE (lp_screen.c)
MAX_LINE_WIDTH = 255.0
MAX_POINT_SIZE = 255.0


def _clamp(x, lo, hi):
    """Mesa's ``CLAMP(X, MIN, MAX)``: ``X > MIN ? (X > MAX ? MAX : X) : MIN`` (so NaN gives MIN)."""
    return (hi if x > hi else x) if x > lo else lo


@dataclass
class RasterState:
    """The line and point state (gl_line_attrib, gl_point_attrib)."""

    line_width: float = 1.0
    point_size: float = 1.0
    point_size_min: float = 0.0
    point_size_max: float = MAX_POINT_SIZE
    stipple_pattern: int = 0xFFFF
    stipple_factor: int = 1
    #: the draw module's stipple counter (draw_pipe_stipple.c), kept across draws
    stipple_counter: int = 0
    #: GL_POINT_DISTANCE_ATTENUATION (a, b, c): size / sqrt(a + b*d + c*d^2)
    point_attenuation: tuple = (1.0, 0.0, 0.0)
    point_fade_threshold: float = 1.0
    sprite_origin: int = E.GL_UPPER_LEFT

    @property
    def attenuated(self) -> bool:
        """``ctx->Point._Attenuated``: the attenuation is not (1, 0, 0)."""
        a, b, c = self.point_attenuation
        return a != 1.0 or b != 0.0 or c != 0.0

    def draw_point_size(self) -> float:
        """The size a draw uses: ``CLAMP(size, min, max)`` (st_atom_rasterizer.c; NaN gives min), at most 255."""
        return min(_clamp(self.point_size, self.point_size_min, self.point_size_max), MAX_POINT_SIZE)

    def smooth_point_size(self) -> float:
        """The size of a GL_POINT_SMOOTH draw: ``CLAMP(size, min, max)`` (the aapoint stage has no 255 limit)."""
        return _clamp(self.point_size, self.point_size_min, self.point_size_max)

    def draw_line_width(self) -> float:
        """The width a draw uses: ``CLAMP(width, 1, 255)`` (NaN gives 1)."""
        return _clamp(self.line_width, 1.0, MAX_LINE_WIDTH)


def raster_state(ctx) -> RasterState:
    """The context's :class:`RasterState` (created on first use)."""
    st = getattr(ctx.ff, "raster", None)
    if st is None:
        st = ctx.ff.raster = RasterState()
    return st


@entry()
def glLineWidth(ctx, width):
    """Set the line width (GL_INVALID_VALUE for width <= 0; NaN is accepted, as Mesa's ``width <= 0`` test)."""
    width = float(F32(width))
    if width <= 0.0:
        raise invalid_value("glLineWidth(width <= 0)")
    raster_state(ctx).line_width = width


@entry()
def glPointSize(ctx, size):
    """Set the point size (GL_INVALID_VALUE for size <= 0)."""
    size = float(F32(size))
    if size <= 0.0:
        raise invalid_value("glPointSize(size <= 0)")
    raster_state(ctx).point_size = size


@entry()
def glLineStipple(ctx, factor, pattern):
    """Set the stipple factor (clamped to [1, 256]) and 16-bit pattern (lines.c)."""
    st = raster_state(ctx)
    st.stipple_factor = min(max(int(factor), 1), 256)
    st.stipple_pattern = int(pattern) & 0xFFFF


def _point_parameter(ctx, pname, p):
    """``_mesa_PointParameterfv`` on float32 values ``p`` (validated before anything changes)."""
    pname = int(pname)
    st = raster_state(ctx)
    if pname == E.GL_POINT_DISTANCE_ATTENUATION:
        st.point_attenuation = tuple(float(v) for v in p[:3])
    elif pname in (E.GL_POINT_SIZE_MIN, E.GL_POINT_SIZE_MAX, E.GL_POINT_FADE_THRESHOLD_SIZE):
        if p[0] < 0.0:
            raise invalid_value("glPointParameter(param < 0)")
        field = {E.GL_POINT_SIZE_MIN: "point_size_min", E.GL_POINT_SIZE_MAX: "point_size_max",
                 E.GL_POINT_FADE_THRESHOLD_SIZE: "point_fade_threshold"}[pname]
        setattr(st, field, float(p[0]))
    elif pname == E.GL_POINT_SPRITE_COORD_ORIGIN:
        f = float(p[0])
        # (GLenum) param: cvttss2si truncation (a NaN or huge value is no enum)
        value = int(f) & 0xFFFFFFFF if f == f and abs(f) < 2.0 ** 63 else -1
        if value not in (E.GL_LOWER_LEFT, E.GL_UPPER_LEFT):
            raise invalid_value("glPointParameter(GL_POINT_SPRITE_COORD_ORIGIN)")
        st.sprite_origin = value
    else:
        raise invalid_enum(f"glPointParameter(pname=0x{pname:04X})")


def _values(params, n):
    vals = [float(F32(v)) for v in np.asarray(params, np.float64).reshape(-1)[:n]]
    return vals + [0.0] * (3 - len(vals))


@entry()
def glPointParameterf(ctx, pname, param):
    """Set a point parameter from one float (GL_POINT_DISTANCE_ATTENUATION takes (param, 0, 0), as Mesa)."""
    _point_parameter(ctx, pname, [float(F32(param)), 0.0, 0.0])


@entry()
def glPointParameteri(ctx, pname, param):
    """Set a point parameter from one integer, converted to float."""
    _point_parameter(ctx, pname, [float(F32(int(param))), 0.0, 0.0])


@entry()
def glPointParameterfv(ctx, pname, params):
    """Set a point parameter from floats (three for GL_POINT_DISTANCE_ATTENUATION)."""
    n = 3 if int(pname) == E.GL_POINT_DISTANCE_ATTENUATION else 1
    _point_parameter(ctx, pname, _values(params, n))


@entry()
def glPointParameteriv(ctx, pname, params):
    """Set a point parameter from integers (three for GL_POINT_DISTANCE_ATTENUATION)."""
    n = 3 if int(pname) == E.GL_POINT_DISTANCE_ATTENUATION else 1
    vals = [float(F32(int(v))) for v in np.asarray(params).reshape(-1)[:n]]
    _point_parameter(ctx, pname, vals + [0.0] * (3 - len(vals)))


for _pname, _get in (
    (E.GL_POINT_DISTANCE_ATTENUATION, lambda ctx: list(raster_state(ctx).point_attenuation)),
    (E.GL_POINT_SPRITE_COORD_ORIGIN, lambda ctx: [raster_state(ctx).sprite_origin]),
    (E.GL_LINE_WIDTH, lambda ctx: [raster_state(ctx).line_width]),
    (E.GL_POINT_SIZE, lambda ctx: [raster_state(ctx).point_size]),
    (E.GL_POINT_SIZE_MIN, lambda ctx: [raster_state(ctx).point_size_min]),
    (E.GL_POINT_SIZE_MAX, lambda ctx: [raster_state(ctx).point_size_max]),
    (E.GL_POINT_FADE_THRESHOLD_SIZE, lambda ctx: [raster_state(ctx).point_fade_threshold]),
    (E.GL_LINE_STIPPLE_PATTERN, lambda ctx: [raster_state(ctx).stipple_pattern]),
    (E.GL_LINE_STIPPLE_REPEAT, lambda ctx: [raster_state(ctx).stipple_factor]),
    (E.GL_ALIASED_LINE_WIDTH_RANGE, lambda ctx: [1.0, MAX_LINE_WIDTH]),
    (E.GL_LINE_WIDTH_RANGE, lambda ctx: [1.0, MAX_LINE_WIDTH]),
    (E.GL_ALIASED_POINT_SIZE_RANGE, lambda ctx: [1.0, MAX_POINT_SIZE]),
    (E.GL_POINT_SIZE_RANGE, lambda ctx: [1.0, MAX_POINT_SIZE]),
    (E.GL_LINE_WIDTH_GRANULARITY, lambda ctx: [0.1]),
    (E.GL_POINT_SIZE_GRANULARITY, lambda ctx: [0.1]),
):
    register(_pname, _get)
del _pname, _get
