"""glPixelTransfer, glPixelZoom and glPixelMap state (``main/pixel.c``).

glPixelTransfer validates its pname as ``_mesa_PixelTransferf`` does (a
bad one is GL_INVALID_ENUM) and stores every parameter. The colour and
depth scale/bias are applied where Mesa 22.3 applies them, with the helpers
here (:func:`scale_bias_rgba`, :func:`scale_bias_depth`,
:func:`scale_bias_depth_uint`): glDrawPixels and glCopyPixels
(:mod:`pygl_soft.pipeline.pixelrect`), glReadPixels (:mod:`.readpixels`),
glTexImage / glTexSubImage (:mod:`.teximage`) and glCopyTexImage /
glCopyTexSubImage (:mod:`.framebuffer`); glGetTexImage applies none
(texgetimage.c). The few cases those modules do not model raise
NotImplementedError. GL_MAP_COLOR,
GL_MAP_STENCIL, GL_INDEX_SHIFT and GL_INDEX_OFFSET other than their defaults,
and glPixelMap, raise NotImplementedError at once.

glPixelZoom stores (xfactor, yfactor) as floats (any value, negative
included; GL_ZOOM_X / GL_ZOOM_Y read them back).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import enums as E
from . import queries
from .entry import entry
from .errors import invalid_enum

__all__ = ["glPixelTransferf", "glPixelTransferi", "glPixelZoom", "glPixelMapfv", "glPixelMapuiv",
           "glPixelMapusv"]

F32 = np.float32

#: glPixelTransfer pnames (pixel.c ``_mesa_PixelTransferf``) and their defaults.
TRANSFER_DEFAULTS = {
    E.GL_MAP_COLOR: 0, E.GL_MAP_STENCIL: 0, E.GL_INDEX_SHIFT: 0, E.GL_INDEX_OFFSET: 0,
    E.GL_RED_SCALE: 1.0, E.GL_RED_BIAS: 0.0, E.GL_GREEN_SCALE: 1.0, E.GL_GREEN_BIAS: 0.0,
    E.GL_BLUE_SCALE: 1.0, E.GL_BLUE_BIAS: 0.0, E.GL_ALPHA_SCALE: 1.0, E.GL_ALPHA_BIAS: 0.0,
    E.GL_DEPTH_SCALE: 1.0, E.GL_DEPTH_BIAS: 0.0,
}
_SCALES = (E.GL_RED_SCALE, E.GL_GREEN_SCALE, E.GL_BLUE_SCALE, E.GL_ALPHA_SCALE)
_BIASES = (E.GL_RED_BIAS, E.GL_GREEN_BIAS, E.GL_BLUE_BIAS, E.GL_ALPHA_BIAS)


@dataclass
class PixelState:
    """``ctx->Pixel``: the transfer parameters (float32 as stored) and the zoom."""

    values: dict = field(default_factory=lambda: {k: float(F32(v)) for k, v in TRANSFER_DEFAULTS.items()})
    zoom: tuple = (1.0, 1.0)

    @property
    def scale(self) -> np.ndarray:
        return np.array([self.values[k] for k in _SCALES], F32)

    @property
    def bias(self) -> np.ndarray:
        return np.array([self.values[k] for k in _BIASES], F32)

    @property
    def color_transfer(self) -> bool:
        """``IMAGE_SCALE_BIAS_BIT``: any colour scale != 1 or bias != 0."""
        return any(self.values[k] != 1.0 for k in _SCALES) or any(self.values[k] != 0.0 for k in _BIASES)

    @property
    def depth_transfer(self) -> bool:
        return self.values[E.GL_DEPTH_SCALE] != 1.0 or self.values[E.GL_DEPTH_BIAS] != 0.0


def pixel_state(ctx) -> PixelState:
    """The context's :class:`PixelState` (created on first use)."""
    ps = getattr(ctx.ff, "pixel", None)
    if ps is None:
        ps = PixelState()
        ctx.ff.pixel = ps
    return ps


def transfer_state(ctx):
    """The context's :class:`PixelState` if it has any colour or depth scale/bias, else None (fast check)."""
    ps = getattr(ctx.ff, "pixel", None)
    if ps is not None and (ps.color_transfer or ps.depth_transfer):
        return ps
    return None


def scale_bias_rgba(ps: PixelState, rgba: np.ndarray) -> np.ndarray:
    """``_mesa_scale_and_bias_rgba`` (pixeltransfer.c) on float32 RGBA, shape (n, 4): a new array.

    Each channel whose scale is not 1 or bias not 0 becomes ``fl(fl(c * scale) + bias)``
    in float32 (Mesa's C, compiled without FMA); the others are left as they are
    (so -0.0 and NaN stay). No clamping here: callers clamp where Mesa does.
    """
    out = np.array(rgba, dtype=F32, copy=True).reshape(-1, 4)
    scale, bias = ps.scale, ps.bias
    for k in range(4):
        if scale[k] != F32(1) or bias[k] != F32(0):
            out[:, k] = (out[:, k] * scale[k]).astype(F32) + bias[k]
    return out


def scale_bias_depth(ps: PixelState, z: np.ndarray) -> np.ndarray:
    """``_mesa_scale_and_bias_depth``: ``CLAMP(fl(fl(z * scale) + bias), 0, 1)`` in float32."""
    s, b = F32(ps.values[E.GL_DEPTH_SCALE]), F32(ps.values[E.GL_DEPTH_BIAS])
    d = (np.asarray(z, F32) * s).astype(F32) + b
    return np.minimum(np.maximum(d, F32(0)), F32(1)).astype(F32)


def scale_bias_depth_uint(ps: PixelState, z32: np.ndarray) -> np.ndarray:
    """``_mesa_scale_and_bias_depth_uint``: 32-bit unorm depths, in double, clamped, truncated."""
    top = float(0xFFFFFFFF)
    d = z32.astype(np.float64) * ps.values[E.GL_DEPTH_SCALE] + ps.values[E.GL_DEPTH_BIAS] * top
    return np.minimum(np.maximum(d, 0.0), top).astype(np.uint32)


def _pixel_transfer(ctx, pname, value: float, name: str) -> None:
    pname = int(pname)
    if pname not in TRANSFER_DEFAULTS:
        raise invalid_enum(f"{name}(pname)")
    if pname in (E.GL_MAP_COLOR, E.GL_MAP_STENCIL):
        is_default = value == 0.0
    elif pname in (E.GL_INDEX_SHIFT, E.GL_INDEX_OFFSET):
        is_default = np.isfinite(value) and int(value) == 0  # (GLint) param
    else:
        is_default = True
    if not is_default:
        raise NotImplementedError(f"{name}(0x{pname:04X}, {value!r}): pixel maps and index shift/offset are not "
                                  "modelled (only their default values are accepted)")
    pixel_state(ctx).values[pname] = float(F32(value))


@entry()
def glPixelTransferf(ctx, pname, param):
    """Set a pixel-transfer parameter (scale/bias stored and applied by glDrawPixels / glCopyPixels)."""
    _pixel_transfer(ctx, pname, float(F32(param)), "glPixelTransferf")


@entry()
def glPixelTransferi(ctx, pname, param):
    """As :func:`glPixelTransferf`, for an integer parameter (``(GLfloat) param``)."""
    _pixel_transfer(ctx, pname, float(F32(int(param))), "glPixelTransferi")


@entry()
def glPixelZoom(ctx, xfactor, yfactor):
    """Set the pixel zoom factors (``_mesa_PixelZoom``: stored as given)."""
    pixel_state(ctx).zoom = (float(F32(xfactor)), float(F32(yfactor)))


def _pixel_map(name):
    raise NotImplementedError(f"{name}: pixel maps are not modelled")


@entry()
def glPixelMapfv(ctx, map, mapsize, values=None):
    """Not modelled: raises NotImplementedError."""
    _pixel_map("glPixelMapfv")


@entry()
def glPixelMapuiv(ctx, map, mapsize, values=None):
    """Not modelled: raises NotImplementedError."""
    _pixel_map("glPixelMapuiv")


@entry()
def glPixelMapusv(ctx, map, mapsize, values=None):
    """Not modelled: raises NotImplementedError."""
    _pixel_map("glPixelMapusv")


for _pname in TRANSFER_DEFAULTS:
    if _pname in (E.GL_MAP_COLOR, E.GL_MAP_STENCIL):
        queries.register(_pname, (lambda p: lambda ctx: [int(pixel_state(ctx).values[p])])(_pname))
    elif _pname in (E.GL_INDEX_SHIFT, E.GL_INDEX_OFFSET):
        queries.register(_pname, (lambda p: lambda ctx: [int(pixel_state(ctx).values[p])])(_pname))
    else:
        queries.register(_pname, (lambda p: lambda ctx: [pixel_state(ctx).values[p]])(_pname))
queries.register(E.GL_ZOOM_X, lambda ctx: [pixel_state(ctx).zoom[0]])
queries.register(E.GL_ZOOM_Y, lambda ctx: [pixel_state(ctx).zoom[1]])
del _pname
