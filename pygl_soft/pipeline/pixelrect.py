"""glBitmap, glDrawPixels and glCopyPixels as Mesa 22.3's state tracker draws them on llvmpipe.

**glBitmap** (``main/drawpix.c`` ``_mesa_bitmap``, ``st_cb_bitmap.c``): the
window position is ``ifloor(fl(fl(RasterPos + 0.0001) - orig))``; the
raster position then advances by (xmove, ymove) even when nothing is drawn
(width or height 0: the move-only idiom). An invalid raster position makes
the whole call a no-op (no move either). The bitmap becomes a texture
(``_mesa_expand_bitmap``: set bits mark the fragments kept) drawn as a quad
over whole pixels ``[x, x + w) x [y, y + h)``, with the raster colour and
the raster z, through the current fragment operations (fog with a fog
coordinate of 0, alpha test, stencil -- the back state on a framebuffer
object, the front one on a window: measured --, depth, blending, colour
mask, scissor). An incomplete draw framebuffer makes glBitmap, glDrawPixels
and glCopyPixels GL_INVALID_OPERATION (``DrawPixValid``; measured).

Bitmaps called directly are *cached* (``accum_bitmap``): consecutive ones of
the same raster colour and z (``|dz| <= 1e-6``) that fit a 512 x 32 pixel
box (the first one centred vertically: ``ypos = y - (32 - h) / 2``) are
or-ed into one mask and drawn once, when the cache is flushed: by a draw,
glClear, glReadPixels, glDrawPixels, glCopyPixels, glFlush / glFinish, the
end of a frame, or a bitmap that does not fit (``st_flush_bitmap_cache``).
The flush validates nothing, so the batch is drawn with the state of the
last glBitmap call (measured: an alpha test enabled after the last bitmap
does not apply; :class:`_Snapshot`). Bitmaps in display lists are unpacked at
compile time (``save_Bitmap``) and drawn one by one, uncached (after a
flush).

**glDrawPixels** (``st_cb_drawpixels.c``): at ``lroundf(RasterPos)``; the
image is a texture (``make_texture``, :func:`drawpix_format`): the Mesa
format matching (format, type) when llvmpipe samples it
(``st_choose_matching_format``: RGBA / UNSIGNED_SHORT is RGBA16, SHORT
RGBA16_SNORM, HALF_FLOAT RGBA16F, FLOAT RGBA32F, luminance L16 ..., the
packed types their own layouts), else ``internal_format()``'s (RGB16 is not
sampled: RGBA16; UNSIGNED_INT RGBA16, INT RGBA16_SNORM; depth Z16 / Z32 /
Z32F / Z24, stencil S8, DEPTH_STENCIL Z24S8 / Z32F_S8); the client data is
stored into it as glTexImage2D stores (``_mesa_texstore`` with the unpack
state, no transfer ops: :func:`drawpix_texture`) and sampled NEAREST --
formats that fit 8-bit unorm through llvmpipe's 8-bit path (bits
replicated, then ``c * fl(1/255)``), the others through the float path
(unorm ``c * fl(1/(2^b-1))``, snorm, halves and floats as stored, NaN, Inf
and denormals kept) (measured bit for bit on an RGBA32F target, every
format and type: tests/test_pixelrect.py ``test_drawpixels_*_types``). The
image is drawn as a textured quad through an always-inverted
viewport: on a framebuffer object (Y_0_BOTTOM) the quad's top is
``(int)(y + h * zoomY)`` (C truncation: with a fractional zoom the quad
shifts down, measured), on a window (Y_0_TOP) the quad spans ``y .. y + h *
zoomY``. llvmpipe rasterises it with ``bottom_edge_rule`` set (columns ``X0 <=
256 px < X1``, storage rows ``Y0 < 256 py <= Y1``, :mod:`.raster`) and samples
the image NEAREST at the interpolated coordinates. Scale and bias
(glPixelTransfer) run in the shader on the texel: ``fl(fl(c * scale) +
bias)`` on all four channels, denormals flushed before and after the
multiply and after the add. The colour then goes through the texture environments (see
*Texturing*), the alpha test, depth (the raster z), stencil, blending. Fog
reads a fog coordinate of 0 (measured: GL_LINEAR fog leaves the image
unchanged). A depth image takes the depth scale / bias in texstore
(``_mesa_unpack_depth_span`` reads it from the context) and writes the
sampled depth, denormals flushed, with the raster colour; GL_DEPTH_STENCIL
writes depth (depth func ALWAYS, under the depth mask, with or without
GL_DEPTH_TEST) and stencil (REPLACE under the write mask) and no colour.
Swapped bytes: a swapped depth upload is never a memcpy (Z16 from
UNSIGNED_SHORT takes the float path), and UNSIGNED_INT_24_8's depth ignores
the swap (``_mesa_unpack_depth_span``'s special case); colour data with
UNPACK_SWAP_BYTES on 2- / 4-byte elements and a skip or a short row length
is read from undefined memory by Mesa (not modelled, below).

**glCopyPixels** (``st_CopyPixels``): with zoom 1 and, for GL_COLOR, no
pixel transfer, blending, alpha test, depth writes or test, fog, stencil
writes, it is a blit (``blit_copy_pixels``): clipped to the read and draw
buffers and the scissor box, ignoring texturing and glColorMask; otherwise
(or when the source and destination overlap) the source becomes a texture
drawn as glDrawPixels draws.

**Texturing** (never the raster texture coordinates): all three run the
current fixed-function fragment program (``st->fp``) as a variant, behind the
pass-through vertex shader that writes only position, colour and TEX0 = the
quad's own (s, t, 0, 1) (``st_make_passthrough_vertex_shader``).
``filter_fp_input_mask`` (``ff_fragment_shader.cpp``) makes the program read
unit u's coordinate as a varying when the last draw's vertices carried it
(``VertexProgram._VaryingInputs``), when texgen or a texture matrix is on
for it, or GL_POINT_SPRITE is enabled; otherwise as the constant
``ctx->Current`` coordinate, uploaded when the quad is drawn. Hence, measured
on float targets with texels holding their coordinates:

* glBitmap (``nir_lower_bitmap``): a varying unit 0 samples the quad's
  coordinates -- across the bitmap, or across the 512 x 32 cache box for a
  batch -- with the LOD of their derivatives; a varying unit 1..7 reads
  (0, 0, 0, 0), the draw module's zeros for an output the shader does not
  write: NaN once projected; a constant unit the current coordinate.
* glDrawPixels / glCopyPixels' draw path: ``_mesa_set_vp_override`` makes
  every input of the program a varying; ``nir_lower_drawpixels`` rewrites
  the TEX0 reads to ``STATE_CURRENT_ATTRIB``: unit 0 samples the current
  coordinate, units 1..7 (0, 0, 0, 0), and the colour sum adds zero.
* GL_COLOR_SUM without lighting on a bitmap adds the current secondary
  colour, clamped, when the last draw's vertices carried none, else zero
  (:func:`secondary_mode`).
* "Current" is Mesa's ``ctx->Current``, which the vbo module updates lazily
  (:class:`pygl_soft.core.vbo_exec.VboExec`, which replays its flush flags over the call log): a
  glTexCoord right before a glBitmap is often not seen.
* A batch of bitmaps draws with the program (modes), sampler states and, for
  glReadPixels / glClear / glFlush / glFinish flushes, textures of the last
  glBitmap, the textures bound at a draw's flush, and the constants current
  at the flush (GL_TEXTURE_ENV_COLOR; :func:`_flush_units`).

Not modelled (NotImplementedError): logic ops on bitmaps and pixel
rectangles; a constant texture coordinate whose value in Mesa's context the
call log does not tell (set by glArrayElement since the vbo last copied it,
or changed otherwise than the log shows); a colour-sum secondary colour the
vbo has not copied yet (Mesa uses an older one); glCopyPixels' draw path from
float colour buffers other than GL_RGBA32F; a batch of textured bitmaps
flushed after a texture it samples was disabled (Mesa 22.3 crashes in such
sequences: measured), rebound (other than by the flushes above) or its image
changed (Mesa draws the batch before the upload; here it would be drawn with
the new image); colour index data (GL_COLOR_INDEX, pixel maps, index
shift / offset); glDrawPixels of GL_STENCIL_INDEX / GL_BITMAP (Mesa 22.3
accepts it and then fails in texstore, printing "Unsupported format/type"
for minutes: measured); colour images with UNPACK_SWAP_BYTES on 2- or
4-byte elements (other than 8_8_8_8(_REV)) and a SKIP_PIXELS / SKIP_ROWS or a
ROW_LENGTH below the width (Mesa reads undefined memory:
:func:`_check_swap_skips`); depth, stencil and depth-stencil images under a
pixel zoom, depth images under GL_FOG; glCopyPixels of depth under a depth scale / bias;
glCopyPixels of GL_DEPTH_STENCIL (and the
NV_copy_depth_to_color types), a source rectangle outside the read buffer on
the draw path (Mesa draws undefined pixels).

Which calls copy the current values, and the approximations left there:
:mod:`pygl_soft.core.vbo_exec`. glPopClientAttrib of
GL_CLIENT_VERTEX_ARRAY_BIT (measured) and glBindVertexArray (from the
source) clear the varying inputs (``_mesa_set_draw_vao(EmptyVAO)``).
"""
from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field

import numpy as np

from ..core import enums as E
from ..core.entry import entry
from ..core.errors import invalid_enum, invalid_operation, invalid_value
from .vbo_shadow import UNKNOWN, current_secondary, current_texcoord, reads_varying, secondary_mode

F32 = np.float32

__all__ = ["glBitmap", "glDrawPixels", "glCopyPixels"]

#: st_cb_bitmap.c
BITMAP_CACHE_WIDTH, BITMAP_CACHE_HEIGHT = 512, 32
Z_EPSILON = F32(1e-6)
_DS_TO_RGBA, _DS_TO_BGRA = 0x886E, 0x886F  # GL_DEPTH_STENCIL_TO_RGBA_NV / _BGRA_NV
_INV255 = F32(1.0 / 255.0)


# --------------------------------------------------------------------------
# the fragment state a cached batch is drawn with

@dataclass
class _Snapshot:
    """The state st_Bitmap validated last: what a cache flush draws with (it validates nothing)."""

    enables: set
    texture_enables: dict
    depth_func: int
    depth_mask: bool
    fragment: object
    stencil: object
    geom: object
    surfaces: object
    #: the units the validated fragment program samples, where their coordinates come from, and
    #: what they sampled (:func:`_texture_key`)
    units: list = field(default_factory=list)
    modes: dict = field(default_factory=dict)
    tex_key: tuple = ()
    texenv: list = field(default_factory=list)
    sec_mode: str | None = None

    @classmethod
    def take(cls, ctx, units=(), modes=None, key=None, sec_mode=None) -> "_Snapshot":
        from .fragstate import fragment_state
        from .geomstate import stored_geom_state
        from .stencil import stencil_state

        ff = ctx.ff
        return cls(set(ff.enables), copy.deepcopy(ff.texture_enables), ff.depth_func, ff.depth_mask,
                   copy.deepcopy(fragment_state(ctx)), copy.deepcopy(stencil_state(ctx)),
                   copy.deepcopy(stored_geom_state(ctx)), ctx.draw_surfaces,
                   [(u, (t, tex, copy.copy(st), v)) for u, (t, tex, st, v) in units], dict(modes or {}),
                   _texture_key(ctx, units) if key is None else key, copy.deepcopy(ff.texenv) if units else [],
                   sec_mode)

    def swap(self, ctx) -> "_Snapshot":
        """Install this state on ``ctx``; returns the state it replaced."""
        from .fragstate import fragment_state
        from .geomstate import stored_geom_state
        from .stencil import stencil_state

        ff = ctx.ff
        old = _Snapshot(ff.enables, ff.texture_enables, ff.depth_func, ff.depth_mask, fragment_state(ctx),
                        stencil_state(ctx), stored_geom_state(ctx), ctx.draw_surfaces)
        ff.enables, ff.texture_enables = self.enables, self.texture_enables
        ff.depth_func, ff.depth_mask = self.depth_func, self.depth_mask
        ff.fragment, ctx.stencil_state, ff.geom = self.fragment, self.stencil, self.geom
        ctx.draw_surfaces = self.surfaces
        return old


@dataclass
class BitmapCache:
    """``st_bitmap_cache``: the batched bitmaps (a 512 x 32 mask, rows bottom-up)."""

    empty: bool = True
    xpos: int = 0
    ypos: int = 0
    zpos: F32 = F32(0)
    color: np.ndarray = field(default_factory=lambda: np.zeros(4, F32))
    mask: np.ndarray = field(default_factory=lambda: np.zeros((BITMAP_CACHE_HEIGHT, BITMAP_CACHE_WIDTH), bool))
    state: _Snapshot | None = None


def _cache(ctx) -> BitmapCache:
    c = getattr(ctx.ff, "bitmap_cache", None)
    if c is None:
        c = ctx.ff.bitmap_cache = BitmapCache()
    return c


def _texture_key(ctx, units) -> tuple:
    """What the units sample: binding, sampler state, environment and a checksum of the images."""
    import zlib

    from .fragstate import fragment_state

    key = []
    for unit, (target, tex, state, verdict) in units:
        crc = 0
        for face in tex.images:
            for img in face:
                data = getattr(img, "data", None)
                if data is not None:
                    crc = zlib.crc32(np.ascontiguousarray(data).view(np.uint8).reshape(-1), crc)
        key.append((unit, target, id(tex), repr(state), repr(ctx.ff.texenv[unit]),
                    repr(fragment_state(ctx).combine[unit]), crc))
    return tuple(key)


#: calls whose bitmap-cache flush samples the textures of the last glBitmap (measured: a rebinding,
#: a disabled unit after the batch do not show); a draw's flush samples the objects bound then
_FLUSH_KEEPS_TEXTURES = ("glReadPixels", "glReadnPixels", "glClear", "glFlush", "glFinish")
_FLUSH_DRAWS = re.compile(r"gl(Begin|End|(Multi)?Draw(Arrays|Elements|RangeElements))")


def _flush_units(ctx, state: "_Snapshot") -> list:
    """The units a cache flush samples: the program, sampler states and modes of the last glBitmap.

    Measured (``setup_render_state``): the fragment program (environment
    modes) and the sampler states are the validated ones; constants such as
    GL_TEXTURE_ENV_COLOR are uploaded at the flush (the current ones); the
    sampler views of a rebound unit are the last glBitmap's when glReadPixels,
    glClear, glFlush or glFinish flush the batch, the ones bound now when a
    draw does (after ``_mesa_update_state``). A texture upload flushes the
    batch first (``st_TexSubImage``), which pygl_soft does not: a changed
    image raises. Mesa 22.3 crashes (segfault) when a draw, glDrawPixels and
    in some sequences glReadPixels flush a textured batch after its unit was
    disabled: that raises too.
    """
    if not state.units:
        return []
    from .fragment import unit_texture
    from ..core.completeness import check

    now = [(u, unit_texture(ctx, u)) for u, _ in state.units]
    same = all(found is not None and found[1] is old[1] for (u, found), (_, old) in zip(now, state.units))
    caller = ctx.call_log[-1][0] if ctx.call_log else ""
    crcs = [k[-1] for k in _texture_key(ctx, [(u, f if f is not None and f[1] is o[1] else o)
                                              for (u, f), (_, o) in zip(now, state.units)])]
    if crcs != [k[-1] for k in state.tex_key]:
        raise NotImplementedError("the flush of a batch of textured glBitmap calls: a texture image it samples "
                                  "changed since (Mesa draws the batch before the upload); not modelled")
    if same:
        return state.units
    if any(found is None for _, found in now):
        raise NotImplementedError("the flush of a batch of textured glBitmap calls after a unit it samples was "
                                  "disabled is not modelled (Mesa 22.3 crashes in such sequences: measured)")
    if caller.startswith(_FLUSH_KEEPS_TEXTURES):
        return state.units
    if _FLUSH_DRAWS.match(caller):
        out = []
        for (u, (target, tex, _, _)), (_, (_, _, old_state, _)) in zip(now, state.units):
            verdict = check(tex, old_state) if tex.target is not None and tex.images else None
            if verdict is None or not verdict.complete:
                break
            out.append((u, (target, tex, old_state, verdict)))
        else:
            return out
    raise NotImplementedError(f"the flush of a batch of textured glBitmap calls by {caller or 'a frame end'} "
                              "after the textures it samples were rebound is not modelled")


def _env_at_flush(ctx, state: "_Snapshot"):
    """The environments a flush runs: the snapshot's modes with the colours current now (uploaded constants)."""
    envs = copy.deepcopy(state.texenv)
    for u, env in enumerate(envs):
        env.color = ctx.ff.texenv[u].color
    return envs


def flush_bitmap_cache(ctx) -> None:
    """``st_flush_bitmap_cache``: draw the batched bitmaps (with the state of the last glBitmap) and empty it."""
    c = getattr(ctx.ff, "bitmap_cache", None)
    if c is None or c.empty:
        return
    mask, state = c.mask, c.state
    units = _flush_units(ctx, state)
    envs = _env_at_flush(ctx, state) if units else None
    consts = _constant_coords(ctx, state.modes, "glBitmap") if units else None  # uploaded now
    secondary = None
    if state.sec_mode is not None:
        secondary = np.zeros(4, F32) if state.sec_mode == "zero" else current_secondary(ctx)
    c.empty, c.mask, c.state = True, np.zeros_like(c.mask), None
    old = state.swap(ctx)
    saved_env = ctx.ff.texenv
    if envs is not None:
        ctx.ff.texenv = envs
    try:
        _draw_bitmap(ctx, c.xpos, c.ypos, c.zpos, mask, c.color, units, state.modes, consts, state.sec_mode,
                     secondary)
    finally:
        ctx.ff.texenv = saved_env
        old.swap(ctx)


# --------------------------------------------------------------------------
# unpacking

def _client_bytes(data, what: str) -> np.ndarray:
    if data is None:
        raise ValueError(f"{what}: no client data (a pixel-unpack buffer is not supported here)")
    if isinstance(data, (bytes, bytearray, memoryview)):
        return np.frombuffer(bytes(data), np.uint8)
    a = np.asarray(data)
    if a.dtype != np.uint8:
        a = a.astype(np.uint8)
    return np.ascontiguousarray(a).reshape(-1)


def unpack_bitmap(unpack, width: int, height: int, data) -> np.ndarray:
    """(height, width) bool of the set bits (``_mesa_expand_bitmap`` under the unpack state); rows bottom-up."""
    raw = _client_bytes(data, "glBitmap")
    rowlen = unpack.row_length if unpack.row_length > 0 else width
    align = unpack.alignment
    stride = align * -(-rowlen // (8 * align))
    rows = np.arange(height)[:, None] + unpack.skip_rows
    bits = np.arange(width)[None, :] + unpack.skip_pixels
    index = rows * stride + bits // 8
    if index.size and int(index.max()) >= raw.size:
        raise ValueError(f"glBitmap: the bitmap needs {int(index.max()) + 1} bytes, {raw.size} given")
    byte = raw[index] if index.size else np.zeros((height, width), np.uint8)
    shift = (bits & 7) if unpack.lsb_first else (7 - (bits & 7))
    return ((byte >> shift) & 1).astype(bool)


# --------------------------------------------------------------------------
# fragments

def _storage_rows(ctx, gl_rows):
    """GL window rows -> rows of the draw buffer's arrays (a y-inverted window stores its top row first)."""
    return (ctx.height - 1 - gl_rows) if ctx.draw_surfaces.flip_y else gl_rows


def _quad_z(z) -> F32:
    """The raster z as the quad's window z: ``z * 2 - 1`` (st_cb_*.c), through the viewport's 0.5 scale/bias."""
    from ..soft.linearf import fma_f32

    zc = F32(F32(F32(z) * F32(2)) - F32(1))
    return F32(fma_f32(np.array([zc], F32), F32(0.5), F32(0.5))[0])


def _check_fragment_support(ctx, what: str) -> list:
    """The units that sample (``(unit, (target, tex, state, verdict))``); raises for what is not modelled."""
    from .fragment import unit_texture
    from .state import MAX_TEXTURE_UNITS

    units = [(u, unit_texture(ctx, u)) for u in range(MAX_TEXTURE_UNITS)]
    units = [(u, found) for u, found in units if found is not None]
    if E.GL_COLOR_LOGIC_OP in ctx.ff.enables:
        raise NotImplementedError(f"{what} with GL_COLOR_LOGIC_OP is not modelled")
    return units


def _shade(ctx, px, py, color, zwin, units=(), tcs=None, fog=True, depth=None, face=0, texels=None,
           secondary=None) -> None:
    """Run the fragment operations on pixels (px, py) (storage rows) with colours ``color`` (N, 4).

    ``zwin``: the quad's window z (a constant) or None; ``depth``: per-fragment window z overriding it
    (glDrawPixels of depth); ``units``/``tcs``: texture units sampled at the constant coordinates
    ``tcs[unit]`` (s, t, r, q); ``texels``: unit -> (N, 4) texels already sampled per fragment;
    ``secondary``: the colour sum's constant (4,) secondary colour, or None.
    """
    from .depthstore import depth_values, store
    from .fragment import alpha_passes, apply_units, color_ops, sample_unit
    from .geomstate import scissored

    w, h = ctx.width, ctx.height
    inside = (px >= 0) & (px < w) & (py >= 0) & (py < h)
    cov = scissored(ctx, px, py, inside)
    px, py, color = px[cov], py[cov], np.asarray(color, F32)[cov] if np.ndim(color) == 2 else color
    if depth is not None:
        depth = depth[cov]
    texels = {u: t[cov] for u, t in (texels or {}).items()}
    n = px.size
    if n == 0:
        return
    color = np.broadcast_to(np.asarray(color, F32), (n, 4))
    for unit, (target, tex, state, verdict) in units:
        if unit in texels:
            continue
        coords = np.tile(np.asarray(tcs[unit], F32), (8, 1))  # one 4x2 group of quads
        with np.errstate(all="ignore"):
            coords = (coords * (F32(1) / coords[:, 3:4]).astype(F32)).astype(F32)
        t = sample_unit(target, tex, state, verdict, coords, 4, ctx.ff.unit_lod_bias.get(unit, 0.0),
                        seamless=E.GL_TEXTURE_CUBE_MAP_SEAMLESS in ctx.ff.enables)
        texels[unit] = np.broadcast_to(np.asarray(t)[0], (n,) + np.asarray(t).shape[1:])
    out = apply_units(ctx, units, texels, np.ascontiguousarray(color, F32)) if units else np.array(color, F32)
    extras = {}
    if secondary is not None:
        extras["secondary"] = np.broadcast_to(np.asarray(secondary, F32), (n, 4))
    if fog and E.GL_FOG in ctx.ff.enables:
        v = np.zeros((n, 4), F32)  # the quad's vertex shader writes no fog coordinate: it reads 0
        v[:, 3] = 1
        extras["fog"] = v
    out = color_ops(ctx, np.array(out, F32), extras)
    passed = alpha_passes(ctx, out)
    if passed is not None:
        px, py, out = px[passed], py[passed], out[passed]
        if depth is not None:
            depth = depth[passed]
    zi = None
    if E.GL_DEPTH_TEST in ctx.ff.enables and ctx.depth is not None:
        z = depth if depth is not None else np.full(px.size, zwin, F32)
        zi = depth_values(z, ctx)
    store(ctx, face, px, py, zi, np.ascontiguousarray(out, F32))
    ctx.draw_surfaces.written()


def _draw_bitmap(ctx, x: int, y: int, z, mask: np.ndarray, color, units=(), modes=None, consts=None,
                 sec_mode=None, secondary=None) -> None:
    """``draw_bitmap_quad``: the set pixels of ``mask`` (rows bottom-up) at GL window (x, y).

    ``units`` / ``modes``: the sampling units and where their coordinates come
    from (:func:`_texturing`, decided when the state was validated); the
    constant ones are read now (``setup_render_state`` uploads the constants) unless ``consts`` has them;
    ``sec_mode`` / ``secondary``: the colour sum (:func:`secondary_mode`) and its constant, likewise.
    """
    if sec_mode is not None and secondary is None:
        secondary = np.zeros(4, F32) if sec_mode == "zero" else current_secondary(ctx)
    # the quad's viewport is inverted only on a Y_0_TOP window; st's bitmap rasterizer state has
    # front_ccw = 0, so on a framebuffer object the quad is back-facing (measured: the back stencil state)
    face = 0 if ctx.draw_surfaces.flip_y else 1
    if units:
        if consts is None:
            consts = _constant_coords(ctx, modes, "glBitmap")
        _draw_bitmap_textured(ctx, int(x), int(y), z, mask, color, units, modes, consts, face, secondary)
        return
    gy, gx = np.nonzero(mask)
    gx = gx + int(x)
    gy = gy + int(y)
    keep = (gx >= 0) & (gx < ctx.width) & (gy >= 0) & (gy < ctx.height)
    gx, gy = gx[keep], gy[keep]
    if gx.size == 0:
        return
    _shade(ctx, gx.astype(np.int64), _storage_rows(ctx, gy).astype(np.int64), np.asarray(color, F32),
           _quad_z(z), face=face, secondary=secondary)


def _texturing(ctx, what: str):
    """(units, modes): the sampling units and where each unit's coordinate comes from, decided now.

    glBitmap: a varying unit 0 ``"quad"`` (the quad's TEX0), a varying unit
    1..7 ``"zero"`` (an output the pass-through shader does not write), a
    constant one ``"const"`` (``ctx->Current``'s, read when the quad is
    drawn). glDrawPixels / glCopyPixels: unit 0 ``"const"``, the others
    ``"zero"`` (``nir_lower_drawpixels``; measured).
    """
    units = _check_fragment_support(ctx, what)
    modes = {}
    for unit, _ in units:
        if what == "glBitmap" and reads_varying(ctx, unit):
            modes[unit] = "quad" if unit == 0 else "zero"
        elif what != "glBitmap" and unit != 0:
            modes[unit] = "zero"
        else:
            modes[unit] = "const"
    return units, modes


def _constant_coords(ctx, modes: dict, what: str) -> dict:
    """unit -> (s, t, r, q) for the units whose coordinate is a constant (``ctx->Current``'s, or zeros)."""
    out = {}
    for unit, mode in modes.items():
        if mode == "zero":
            out[unit] = np.zeros(4, F32)
        elif mode == "const":
            v = current_texcoord(ctx, unit)
            if v is UNKNOWN:
                raise NotImplementedError(f"{what} with texturing: the current texture coordinate of unit {unit} "
                                          "that Mesa's vbo has copied into the context is not known (set by "
                                          "glArrayElement, or differently from what the call log shows)")
            out[unit] = np.asarray(v, F32)
    return out


def _quad_window(ctx, x0, y0, x1, y1, invert: bool) -> np.ndarray:
    """``st_draw_quad``'s four vertices (lower-left, lower-right, upper-right, upper-left) in window space.

    Clip coordinates ``v / fb_size * 2 - 1`` (float), then
    ``cso_set_viewport_dims``' viewport (scale (W/2, -+H/2), translate (W/2, H/2)).
    """
    from ..soft.linearf import fma_f32

    W, H = ctx.width, ctx.height

    def clip(v, size):
        return F32(F32(F32(F32(v) / F32(size)) * F32(2)) - F32(1))

    cx = np.array([clip(x0, W), clip(x1, W), clip(x1, W), clip(x0, W)], F32)
    cy = np.array([clip(y1, H), clip(y1, H), clip(y0, H), clip(y0, H)], F32)
    win = np.zeros((4, 4), F32)
    win[:, 0] = fma_f32(cx, F32(0.5 * W), F32(0.5 * W))
    win[:, 1] = fma_f32(cy, F32(-0.5 * H if invert else 0.5 * H), F32(0.5 * H))
    win[:, 3] = 1
    return win


def _shaded_groups(s):
    """The 4x2 pixel groups of a triangle's box that hold a covered pixel, stacked as rows of 4 (2x2 quads
    whole, as llvmpipe shades them): (xs, ys, covered), as pipeline/draw.py's triangles are shaded."""
    from . import raster

    x0, y0, x1, y1 = s.bbox
    bx0, by0, bx1, by1 = x0 & ~3, y0 & ~1, x1 | 3, y1 | 1
    gw, gh = (bx1 - bx0 + 1) // 4, (by1 - by0 + 1) // 2
    ys, xs = np.mgrid[by0:by1 + 1, bx0:bx1 + 1]
    cov = raster.coverage(s, xs, ys) & (xs >= x0) & (xs <= x1) & (ys >= y0) & (ys <= y1)

    def groups(a):  # (gh*2, gw*4) -> (gh, gw, 2, 4)
        return a.reshape(gh, 2, gw, 4).transpose(0, 2, 1, 3)

    keep = groups(cov).any(axis=(2, 3))
    return tuple(groups(a)[keep].reshape(-1) for a in (xs, ys, cov))


def _draw_bitmap_textured(ctx, x, y, z, mask, color, units, modes, consts, face, secondary=None) -> None:
    """The bitmap quad rasterised (two triangles, the bottom-edge rule) and every unit sampled on its 2x2 quads.

    TEX0 is the quad's (s, t, 0, 1): s = 0 .. 1 from x to x + w, t = 0 at
    GL row y, 1 at y + h (``draw_bitmap_quad``: sLeft, tBot at the lower
    vertices of ``st_draw_quad``'s upper clip edge); llvmpipe interpolates it
    on the triangle's planes, so a varying unit 0 takes its LOD from the
    quad's own texel size (measured: a 512 x 32 cache batch samples a 64 x 64
    texture's column 0 and every second row).
    """
    from . import interp, raster
    from .fragment import sample_unit

    h, w = mask.shape
    win = _quad_window(ctx, x, y, x + w, y + h, ctx.draw_surfaces.flip_y)
    st = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], F32)
    flip = ctx.draw_surfaces.flip_y
    seamless = E.GL_TEXTURE_CUBE_MAP_SEAMLESS in ctx.ff.enables
    pxs, pys, texs = [], [], {u: [] for u, _ in units}
    for tri in ((0, 1, 2), (0, 2, 3)):
        s = raster.setup_triangle(win, tri, ctx.width, ctx.height, bottom_edge=True)
        if s is None:
            continue
        bx0, by0, bx1, by1 = s.bbox
        if bx1 < bx0 or by1 < by0:
            continue
        xs, ys, cov = _shaded_groups(s)
        gy = (ctx.height - 1 - ys) if flip else ys
        mx, my = xs - x, gy - y
        inside = (mx >= 0) & (mx < w) & (my >= 0) & (my < h)
        keep = cov & inside
        keep[keep] = mask[my[keep], mx[keep]]
        if not keep.any():
            continue
        order = list(s.order)
        terms = interp.plane_setup(win[order])
        quad_st = interp.evaluate(interp.planes(terms, st[order]), xs, ys).astype(F32)
        n = xs.size
        for unit, (target, tex, state, verdict) in units:
            if modes[unit] == "quad":
                tc = np.zeros((n, 4), F32)
                tc[:, :2] = quad_st[:, :2]
                tc[:, 3] = 1
            else:
                tc = np.broadcast_to(consts[unit], (n, 4)).astype(F32)
            with np.errstate(all="ignore"):
                coords = (tc * (F32(1) / tc[:, 3:4]).astype(F32)).astype(F32)
            t = sample_unit(target, tex, state, verdict, coords, 4, ctx.ff.unit_lod_bias.get(unit, 0.0),
                            seamless=seamless)
            texs[unit].append(np.asarray(t, F32)[keep])
        pxs.append(xs[keep])
        pys.append(ys[keep])
    if not pxs:
        return
    texels = {u: np.concatenate(v) for u, v in texs.items()}
    _shade(ctx, np.concatenate(pxs).astype(np.int64), np.concatenate(pys).astype(np.int64),
           np.asarray(color, F32), _quad_z(z), units, face=face, texels=texels, secondary=secondary)


def _check_drawpix_valid(ctx, what: str) -> None:
    """``ctx->DrawPixValid``: false on an incomplete draw framebuffer, GL_INVALID_OPERATION (measured)."""
    from ..core.fbo_objects import framebuffer_status

    st = getattr(ctx, "fbo", None)
    if st is not None and st.draw is not None and framebuffer_status(st.draw) != E.GL_FRAMEBUFFER_COMPLETE:
        raise invalid_operation(what)


def _check_read_complete(ctx, what: str) -> None:
    from ..core.fbo_objects import check_read_complete

    check_read_complete(ctx, what)


# --------------------------------------------------------------------------
# glBitmap

def _accumulate(ctx, x, y, width, height, mask, rs) -> None:
    """``accum_bitmap`` (the caller checked the size fits)."""
    c = _cache(ctx)
    z = F32(rs.pos[2])
    if not c.empty:
        px, py = x - c.xpos, y - c.ypos
        if (px < 0 or px + width > BITMAP_CACHE_WIDTH or py < 0 or py + height > BITMAP_CACHE_HEIGHT
                or not np.array_equal(rs.color, c.color) or abs(F32(z - c.zpos)) > Z_EPSILON):
            flush_bitmap_cache(ctx)
    if c.empty:
        px, py = 0, (BITMAP_CACHE_HEIGHT - height) // 2
        c.xpos, c.ypos, c.zpos = x, y - py, z
        c.empty = False
        c.color = np.array(rs.color, F32)
    c.mask[py:py + height, px:px + width] |= mask


def bitmap(ctx, width, height, xorig, yorig, xmove, ymove, data=None, mask=None) -> None:
    """``_mesa_bitmap``; ``mask`` (a display list's compiled bitmap) draws uncached."""
    from ..core.rasterpos_calls import raster_state

    width, height = int(width), int(height)
    if width < 0 or height < 0:
        raise invalid_value("glBitmap(width or height < 0)")
    rs = raster_state(ctx)
    if not rs.valid:
        return  # do nothing, not even the move
    _check_drawpix_valid(ctx, "glBitmap")
    if width > 0 and height > 0:
        if mask is None:
            mask = unpack_bitmap(ctx.unpack, width, height, data)
        units, modes = _texturing(ctx, "glBitmap")
        sec_mode = secondary_mode(ctx, "glBitmap")
        eps = F32(0.0001)
        x = int(np.floor(F32(F32(F32(rs.pos[0]) + eps) - F32(xorig))))
        y = int(np.floor(F32(F32(F32(rs.pos[1]) + eps) - F32(yorig))))
        if not _from_list(mask):
            # st_Bitmap validates the state first: a batch flushed from here on draws with it
            c = _cache(ctx)
            key = _texture_key(ctx, units)
            if not c.empty:
                old = c.state.units
                same = len(old) == len(units) and all(a[0] == b[0] and a[1][1] is b[1][1] for a, b in zip(old, units))
                if old and [k[-1] for k in (key if same else _texture_key(ctx, old))] != \
                        [k[-1] for k in c.state.tex_key]:
                    # Mesa flushed the batch when the texture image changed (st_TexSubImage)
                    raise NotImplementedError("glBitmap: a texture image a pending batch of textured bitmaps "
                                              "samples changed since; not modelled")
                c.state = _Snapshot.take(ctx, units, modes, key, sec_mode)
            if width <= BITMAP_CACHE_WIDTH and height <= BITMAP_CACHE_HEIGHT:
                _accumulate(ctx, x, y, width, height, mask, rs)
                c.state = _Snapshot.take(ctx, units, modes, key, sec_mode)
            else:
                # too big to cache: drawn at once, the batch stays pending (drawn later, over it)
                _draw_bitmap(ctx, x, y, rs.pos[2], mask, rs.color, units, modes, sec_mode=sec_mode)
        else:
            flush_bitmap_cache(ctx)  # a list's bitmap: the batch first, with the state validated before
            _draw_bitmap(ctx, x, y, rs.pos[2], np.asarray(mask), rs.color, units, modes, sec_mode=sec_mode)
    rs.pos = rs.pos.copy()
    with np.errstate(all="ignore"):
        rs.pos[0] = F32(rs.pos[0] + F32(xmove))
        rs.pos[1] = F32(rs.pos[1] + F32(ymove))


class _ListMask(np.ndarray):
    """A bitmap unpacked when a display list was compiled (``save_Bitmap``'s texture)."""


def _from_list(mask) -> bool:
    return isinstance(mask, _ListMask)


@entry()
def glBitmap(ctx, width, height, xorig, yorig, xmove, ymove, bitmap_data):
    """Draw a bitmap at the raster position and move it (``_mesa_Bitmap``)."""
    bitmap(ctx, width, height, xorig, yorig, xmove, ymove, data=bitmap_data)


class CompiledBitmap:
    """glBitmap in a display list: the bitmap unpacked at compile time, drawn uncached when the list runs."""

    fn = None

    def __init__(self, ctx, args):
        width, height, xorig, yorig, xmove, ymove, data = args
        self.args = (int(width), int(height), xorig, yorig, xmove, ymove)
        w, h = self.args[:2]
        self.mask = None
        if w > 0 and h > 0:
            self.mask = unpack_bitmap(ctx.unpack, w, h, data).view(_ListMask)

    def run(self, ctx):
        from ..core.errors import GLErrorSignal

        if ctx.ff.inside_begin_end:
            ctx.record_error(E.GL_INVALID_OPERATION, "glCallList -> glBitmap inside Begin/End")
            return
        w, h, xo, yo, xm, ym = self.args
        try:
            bitmap(ctx, w, h, xo, yo, xm, ym, mask=self.mask if self.mask is not None else None)
        except GLErrorSignal as signal:
            ctx.record_error(signal.code, f"glBitmap: {signal.message}")


def compile_bitmap(ctx, args) -> CompiledBitmap:
    """The display-list operation for ``glBitmap(*args)`` (core/list_calls.py)."""
    return CompiledBitmap(ctx, args)


# --------------------------------------------------------------------------
# glDrawPixels

_COLOR_FORMATS = {E.GL_RGBA: "RGBA", E.GL_RGB: "RGB", E.GL_LUMINANCE: "L", E.GL_LUMINANCE_ALPHA: "LA",
                  E.GL_ALPHA: "A", E.GL_RED: "R", E.GL_GREEN: "G", E.GL_BLUE: "B", E.GL_BGRA: "BGRA",
                  E.GL_BGR: "BGR", E.GL_RG: "RG"}


# --------------------------------------------------------------------------
# glDrawPixels: the temporary texture (st_cb_drawpixels.c make_texture)

#: ``internal_format()`` (st_cb_drawpixels.c) for non-integer colour formats, by type; the
#: default (GL_UNSIGNED_BYTE, 8_8_8_8(_REV) and anything else) is GL_RGBA8
_COLOR_INTERNAL = {
    E.GL_UNSIGNED_BYTE_3_3_2: E.GL_R3_G3_B2, E.GL_UNSIGNED_BYTE_2_3_3_REV: E.GL_R3_G3_B2,
    E.GL_UNSIGNED_SHORT_4_4_4_4: E.GL_RGBA4, E.GL_UNSIGNED_SHORT_4_4_4_4_REV: E.GL_RGBA4,
    E.GL_UNSIGNED_SHORT_5_6_5: E.GL_RGB565, E.GL_UNSIGNED_SHORT_5_6_5_REV: E.GL_RGB565,
    E.GL_UNSIGNED_SHORT_5_5_5_1: E.GL_RGB5_A1, E.GL_UNSIGNED_SHORT_1_5_5_5_REV: E.GL_RGB5_A1,
    E.GL_UNSIGNED_INT_10_10_10_2: E.GL_RGB10_A2, E.GL_UNSIGNED_INT_2_10_10_10_REV: E.GL_RGB10_A2,
    E.GL_UNSIGNED_SHORT: E.GL_RGBA16, E.GL_UNSIGNED_INT: E.GL_RGBA16,
    E.GL_BYTE: E.GL_RGBA8_SNORM, E.GL_SHORT: E.GL_RGBA16_SNORM, E.GL_INT: E.GL_RGBA16_SNORM,
    E.GL_HALF_FLOAT: E.GL_RGBA16F, E.GL_FLOAT: E.GL_RGBA32F,
    E.GL_UNSIGNED_INT_5_9_9_9_REV: E.GL_RGB9_E5, E.GL_UNSIGNED_INT_10F_11F_11F_REV: E.GL_R11F_G11F_B10F,
}
_DEPTH_INTERNAL = {E.GL_UNSIGNED_SHORT: E.GL_DEPTH_COMPONENT16, E.GL_UNSIGNED_INT: E.GL_DEPTH_COMPONENT32,
                   E.GL_FLOAT: E.GL_DEPTH_COMPONENT32F}
#: _mesa_swap_bytes_in_type_enum: the types a swapped upload can still match a format for
_SWAPPED_TYPE = {E.GL_UNSIGNED_INT_8_8_8_8: E.GL_UNSIGNED_INT_8_8_8_8_REV,
                 E.GL_UNSIGNED_INT_8_8_8_8_REV: E.GL_UNSIGNED_INT_8_8_8_8,
                 E.GL_BYTE: E.GL_BYTE, E.GL_UNSIGNED_BYTE: E.GL_UNSIGNED_BYTE}


def drawpix_format(format: int, type: int, swap_bytes: bool = False):
    """The :class:`~pygl_soft.formats.internal.InternalFormat` of glDrawPixels' temporary texture.

    ``make_texture``: ``st_choose_matching_format`` first -- the Mesa format
    that matches (format, type) for a memcpy (``_mesa_format_from_format_and_type``),
    if llvmpipe samples it; under UNPACK_SWAP_BYTES only 8-bit array types and
    8_8_8_8(_REV) (swapped) can match -- else ``internal_format()``'s choice
    through ``st_choose_format`` (e.g. RGB / UNSIGNED_SHORT -> RGBA16, INT ->
    RGBA16_SNORM, UNSIGNED_INT -> RGBA16). The texture's base format is the
    chosen Mesa format's.
    """
    from ..formats import internal as I

    t = type
    if swap_bytes:
        t = _SWAPPED_TYPE.get(type)
    mf = I.matching_mformat(format, t) if t is not None else None
    if mf is not None and I._llvmpipe_supported(mf):
        if mf.name == "S8_UINT_Z24_UNORM":
            # the same (depth, stencil) values as Z24_UNORM_S8_UINT, the layout pygl_soft's texstore writes
            return I._make(E.GL_DEPTH24_STENCIL8, "Z24_UNORM_S8_UINT")
        return I._make(I._NAME_BASES[mf.base], mf.name)
    if format == E.GL_DEPTH_COMPONENT:
        intf = _DEPTH_INTERNAL.get(type, E.GL_DEPTH_COMPONENT)
    elif format == E.GL_DEPTH_STENCIL:
        intf = E.GL_DEPTH32F_STENCIL8 if type == E.GL_FLOAT_32_UNSIGNED_INT_24_8_REV else E.GL_DEPTH24_STENCIL8
    elif format == E.GL_STENCIL_INDEX:
        intf = E.GL_STENCIL_INDEX
    else:
        intf = _COLOR_INTERNAL.get(type, E.GL_RGBA8)
    fmt = I.lookup(intf, format, type)
    if fmt is None:
        raise NotImplementedError(f"glDrawPixels: no texture format for format 0x{format:04X} type 0x{type:04X}")
    return fmt


def drawpix_texture(ctx, width, height, format, type, pixels, what="glDrawPixels"):
    """glDrawPixels' image as its temporary texture stores it: (fmt, stored (height, width, channels)).

    ``_mesa_texstore`` (or the memcpy) from the client data under the unpack
    state, exactly as glTexImage2D stores into that format, with
    ``_ImageTransferState`` cleared: colour scale / bias run in the shader
    afterwards. The depth scale / bias is read by ``_mesa_unpack_depth_span``
    from the context, not from the transfer state, so a depth image takes it
    here. Rows bottom-up. Raises ValueError for a short buffer.
    """
    from ..core import teximage

    fmt = drawpix_format(format, type, bool(ctx.unpack.swap_bytes))
    ps = None
    if fmt.is_depth and format != E.GL_STENCIL_INDEX:
        ps = teximage.upload_transfer(ctx, fmt, format, what)
    with np.errstate(invalid="ignore", over="ignore"):  # NaN / Inf client floats are valid data
        return _drawpix_store(ctx, fmt, ps, width, height, format, type, pixels, what)


def _drawpix_store(ctx, fmt, ps, width, height, format, type, pixels, what):
    from ..core import teximage

    unpack = ctx.unpack
    raw = teximage._client_values(pixels, format, type, width, height, 1, unpack, 2, what, fmt)
    dst = np.zeros((1, height, width, fmt.channels), fmt.dtype)
    # (a swapped depth image: never the memcpy, as any texstore: teximage._store_swapped_depth)
    teximage._store(dst, fmt, raw, format, type, ps, bool(unpack.swap_bytes))
    return fmt, dst[0]


def _check_swap_skips(ctx, width, height, format, type) -> None:
    """Raise NotImplementedError where Mesa 22.3 reads undefined memory for the image.

    glDrawPixels stores its image with ``_mesa_texstore`` as glTexImage2D
    does, so ``texstore_rgba``'s swapped copy breaks it alike
    (:func:`pygl_soft.core.pixelstore.mesa_swap_unpack_broken`: with
    UNPACK_SWAP_BYTES on 2- or 4-byte elements, any SKIP_PIXELS / SKIP_ROWS,
    or rows that do not fit one image stride; measured here: UNSIGNED_SHORT
    with SKIP_ROWS 2 turns the top two rows to garbage, SKIP_PIXELS 3 the
    last three pixels). The 8-bit and 8_8_8_8(_REV) types are copied whole
    (a swapped format matches them), and depth and stencil images are
    unpacked row by row: unaffected.
    """
    from ..core.pixelstore import mesa_swap_unpack_broken
    from ..formats import client

    if format in (E.GL_DEPTH_COMPONENT, E.GL_STENCIL_INDEX, E.GL_DEPTH_STENCIL):
        return
    lay = client.layout(format, type)
    if mesa_swap_unpack_broken(ctx.unpack, width, height, lay.bytes_per_pixel, lay.element_size, 2,
                               memcpy=type in _SWAPPED_TYPE):
        raise NotImplementedError("glDrawPixels with UNPACK_SWAP_BYTES and a skip or rows that do not fit one "
                                  "image stride: Mesa 22.3 reads undefined memory there (texstore_rgba's "
                                  "swapped copy)")


def drawpix_colors(fmt, stored: np.ndarray) -> np.ndarray:
    """(h, w, 4) float32: the colour the drawpixels shader samples (NEAREST) from ``stored``.

    Formats that fit 8-bit unorm take llvmpipe's AoS path: codes widened to 8
    bits by bit replication, then ``c * fl(1/255)``; every other format the
    float path's conversion (``texels_float``).
    """
    from ..soft.sampler.texels import fits_8unorm, texels_8bit, texels_float

    if fits_8unorm(fmt):
        return (texels_8bit(fmt, stored).astype(F32) * _INV255).astype(F32)
    return texels_float(fmt, stored)


def _rect_pixels(ctx, x, y, width, height, zoom):
    """The pixels of glDrawPixels' quad and the image texel each samples.

    Returns (px, py storage rows, texel col, texel row) int64 arrays.
    """
    from . import interp, raster
    from ..soft.linearf import fma_f32

    zx, zy = F32(zoom[0]), F32(zoom[1])
    W, H = ctx.width, ctx.height
    if not ctx.draw_surfaces.flip_y:
        # Y_0_BOTTOM: gallium window coordinates from the top, the top edge truncated
        yg = H - int(F32(F32(y) + F32(F32(height) * zy)))
        invert_tex = True
    else:
        yg = y
        invert_tex = False
    x0, x1 = F32(x), F32(F32(x) + F32(F32(width) * zx))
    y0, y1 = F32(yg), F32(F32(yg) + F32(F32(height) * zy))

    def clip(v, size):
        return F32(F32(F32(v / F32(size)) * F32(2)) - F32(1))

    cx = np.array([clip(x0, W), clip(x1, W), clip(x1, W), clip(x0, W)], F32)
    cy = np.array([clip(y1, H), clip(y1, H), clip(y0, H), clip(y0, H)], F32)
    # the inverted viewport (cso_set_viewport_dims(..., TRUE)): scale (W/2, -H/2), translate (W/2, H/2)
    wx = fma_f32(cx, F32(0.5 * W), F32(0.5 * W))
    wy = fma_f32(cy, F32(-0.5 * H), F32(0.5 * H))
    win = np.zeros((4, 4), F32)
    win[:, 0], win[:, 1], win[:, 3] = wx, wy, 1
    # texture coordinates: s 0..1 left to right; t0 (tBot) at y1's vertices, t1 (tTop) at y0's
    t_bot, t_top = (F32(0), F32(1)) if invert_tex else (F32(1), F32(0))
    st = np.array([[0, t_bot], [1, t_bot], [1, t_top], [0, t_top]], F32)
    pxs, pys, ss, ts = [], [], [], []
    for tri in ((0, 1, 2), (0, 2, 3)):
        s = raster.setup_triangle(win, tri, W, H, bottom_edge=True)
        if s is None:
            continue
        bx0, by0, bx1, by1 = s.bbox
        if bx1 < bx0 or by1 < by0:
            continue
        ys, xs = np.mgrid[by0:by1 + 1, bx0:bx1 + 1]
        xs, ys = xs.reshape(-1), ys.reshape(-1)
        cov = raster.coverage(s, xs, ys)
        xs, ys = xs[cov], ys[cov]
        if xs.size == 0:
            continue
        order = list(s.order)
        terms = interp.plane_setup(win[order])
        vals = interp.evaluate(interp.planes(terms, st[order]), xs, ys)
        pxs.append(xs)
        pys.append(ys)
        ss.append(vals[:, 0])
        ts.append(vals[:, 1])
    if not pxs:
        e = np.zeros(0, np.int64)
        return e, e, e, e
    px, py = np.concatenate(pxs), np.concatenate(pys)
    s, t = np.concatenate(ss).astype(F32), np.concatenate(ts).astype(F32)
    # NEAREST, CLAMP_TO_EDGE on the width x height texture
    with np.errstate(invalid="ignore"):
        col = np.clip(np.floor((s * F32(width)).astype(F32)), 0, width - 1).astype(np.int64)
        row = np.clip(np.floor((t * F32(height)).astype(F32)), 0, height - 1).astype(np.int64)
    # texture rows: t = 0 is the image's first row (the bottom row in GL)
    return px.astype(np.int64), py.astype(np.int64), col, row


def _draw_image(ctx, x, y, rgba: np.ndarray, units, tcs, zwin, depth_img=None) -> None:
    from ..core.pixeltransfer import pixel_state

    ps = pixel_state(ctx)
    h, w = rgba.shape[:2]
    px, py, col, row = _rect_pixels(ctx, x, y, w, h, ps.zoom)
    if px.size == 0:
        return
    color = rgba[row, col]
    depth = None if depth_img is None else depth_img[row, col]
    _shade(ctx, px, py, color, zwin, units, tcs, depth=depth)


@entry()
def glDrawPixels(ctx, width, height, format, type, pixels):
    """Draw a pixel rectangle at the raster position (``_mesa_DrawPixels``, ``st_DrawPixels``)."""
    from ..core.rasterpos_calls import raster_state
    from ..formats import client
    from ..core.teximage import _signal

    width, height, format, type = int(width), int(height), int(format), int(type)
    if width < 0 or height < 0:
        raise invalid_value("glDrawPixels(width or height < 0)")
    _check_drawpix_valid(ctx, "glDrawPixels")  # before the format checks (measured)
    if client.is_integer_format(format):
        raise invalid_operation("glDrawPixels(integer format)")
    _signal(client.check_format_type(format, type))
    if format in (E.GL_STENCIL_INDEX, E.GL_DEPTH_COMPONENT, E.GL_DEPTH_STENCIL):
        missing = ctx.stencil is None if format == E.GL_STENCIL_INDEX else ctx.depth is None
        if format == E.GL_DEPTH_STENCIL:
            missing = ctx.depth is None or ctx.stencil is None
        if missing:
            raise invalid_operation("glDrawPixels(missing dest buffer)")
    # GL_COLOR_INDEX: Mesa's INVALID_OPERATION needs an empty I_TO_R/G/B map; the maps have size 1 at least
    rs = raster_state(ctx)
    if not rs.valid or width == 0 or height == 0:
        return
    if format == E.GL_COLOR_INDEX:
        raise NotImplementedError("glDrawPixels(GL_COLOR_INDEX) is not modelled (colour index data)")
    if type == E.GL_BITMAP:
        # measured: Mesa 22.3 accepts it, then prints "Unsupported format/type: GL_STENCIL_INDEX/<garbage>"
        # for minutes (texstore's stencil unpack has no GL_BITMAP case); no result to match
        raise NotImplementedError("glDrawPixels(GL_STENCIL_INDEX, GL_BITMAP) is not modelled (Mesa 22.3 fails "
                                  "on it: no defined result)")
    kind = "DEPTH" if format == E.GL_DEPTH_COMPONENT else "STENCIL" if format == E.GL_STENCIL_INDEX else \
        "DEPTH_STENCIL" if format == E.GL_DEPTH_STENCIL else _COLOR_FORMATS.get(format)
    if kind is None:
        raise NotImplementedError(f"glDrawPixels(format=0x{format:04X}) is not modelled")
    _check_swap_skips(ctx, width, height, format, type)
    units, modes = _texturing(ctx, "glDrawPixels") if kind not in ("STENCIL", "DEPTH_STENCIL") else ((), {})
    fmt, stored = drawpix_texture(ctx, width, height, format, type, pixels)
    flush_bitmap_cache(ctx)
    # lroundf: half away from zero
    x = int(np.copysign(np.floor(abs(float(rs.pos[0])) + 0.5), float(rs.pos[0])))
    y = int(np.copysign(np.floor(abs(float(rs.pos[1])) + 0.5), float(rs.pos[1])))
    if kind == "STENCIL":
        _draw_stencil(ctx, x, y, stored[..., 0], type)
        return
    if kind == "DEPTH_STENCIL":
        _draw_depth_stencil(ctx, x, y, fmt, stored)
        return
    from ..core.pixeltransfer import pixel_state

    ps = pixel_state(ctx)
    zwin = _quad_z(rs.pos[2])
    if kind == "DEPTH":
        from ..soft.sampler.texels import texels_float

        from ..soft.linearf import flush_denormals

        # gl_FragDepth from the sampled texel, denormals flushed (as the ZS path: measured there)
        d = flush_denormals(texels_float(fmt, stored)[..., 0])
        _draw_depth(ctx, x, y, d, type, rs, zwin, transfer_done=True)
        return
    rgba = drawpix_colors(fmt, stored)
    if ps.color_transfer:
        from ..soft.linearf import flush_denormals

        # the shader's scale and bias: one vec4 MAD, unfused, with denormals flushed (measured: a denormal
        # float texel becomes 0 under any scale / bias, in every channel; without one it is drawn as is)
        with np.errstate(all="ignore"):  # NaN / Inf texels of float and half images
            prod = flush_denormals((flush_denormals(rgba) * ps.scale).astype(F32))
            rgba = flush_denormals((prod + ps.bias).astype(F32))
    _draw_image(ctx, x, y, rgba, units, _constant_coords(ctx, modes, "glDrawPixels"), zwin)


def _draw_depth(ctx, x, y, d: np.ndarray, type, rs, zwin, transfer_done=False) -> None:
    """glDrawPixels(GL_DEPTH_COMPONENT): the raster colour, the image's depth (depth test and write as set).

    ``transfer_done``: the depth scale / bias was applied when the texture was stored (glDrawPixels).
    """
    from ..core.pixeltransfer import pixel_state

    ps = pixel_state(ctx)
    if ps.depth_transfer and not transfer_done:
        raise NotImplementedError("glDrawPixels(GL_DEPTH_COMPONENT) with depth scale/bias is not modelled")
    if ps.zoom != (1.0, 1.0):
        raise NotImplementedError("glDrawPixels(GL_DEPTH_COMPONENT) with a pixel zoom is not modelled")
    if E.GL_FOG in ctx.ff.enables:
        raise NotImplementedError("glDrawPixels(GL_DEPTH_COMPONENT) with GL_FOG is not modelled")
    h, w = d.shape
    rgba = np.broadcast_to(np.asarray(rs.color, F32), (h, w, 4))
    depth = np.clip(d, F32(0), F32(1)).astype(F32)
    px, py, col, row = _rect_pixels(ctx, x, y, w, h, (1.0, 1.0))
    if px.size == 0:
        return
    _shade(ctx, px, py, rgba[row, col], zwin, (), None, fog=False, depth=depth[row, col])


def _draw_stencil(ctx, x, y, s: np.ndarray, type) -> None:
    """glDrawPixels(GL_STENCIL_INDEX): stencil values replace the buffer's under the write mask (no colour)."""
    from ..core.pixeltransfer import pixel_state
    from .geomstate import scissored
    from .stencil import stencil_state

    ps = pixel_state(ctx)
    if ps.zoom != (1.0, 1.0):
        raise NotImplementedError("glDrawPixels(GL_STENCIL_INDEX) with a pixel zoom is not modelled")
    h, w = s.shape
    px, py, col, row = _rect_pixels(ctx, x, y, w, h, (1.0, 1.0))
    cov = scissored(ctx, px, py, (px >= 0) & (px < ctx.width) & (py >= 0) & (py < ctx.height))
    px, py, col, row = px[cov], py[cov], col[cov], row[cov]
    mask = np.uint8(stencil_state(ctx).write_mask[0] & 0xFF) if hasattr(stencil_state(ctx), "write_mask") else \
        np.uint8(0xFF)
    val = s[row, col].astype(np.uint8)
    old = ctx.stencil[py, px]
    ctx.stencil[py, px] = (old & ~mask) | (val & mask)
    ctx.draw_surfaces.written()


def _draw_depth_stencil(ctx, x, y, fmt, stored: np.ndarray) -> None:
    """glDrawPixels(GL_DEPTH_STENCIL): the "drawpixels ZS" program with its own depth / stencil state.

    ``draw_textured_quad`` with write_depth and write_stencil: stencil ALWAYS,
    REPLACE by the sampled stencil under the front write mask; depth enabled
    with func ALWAYS and the depth write mask (whether GL_DEPTH_TEST is on
    or not), gl_FragDepth the sampled depth; no colour (a zeroed blend
    state); the scissor applies (st_cb_drawpixels.c).
    """
    from ..core.pixeltransfer import pixel_state
    from ..soft.linearf import flush_denormals
    from ..soft.sampler.shadow import stencil_texels
    from ..soft.sampler.texels import texels_float
    from .depthstore import depth_values
    from .geomstate import scissored
    from .stencil import stencil_state

    if pixel_state(ctx).zoom != (1.0, 1.0):
        raise NotImplementedError("glDrawPixels(GL_DEPTH_STENCIL) with a pixel zoom is not modelled")
    h, w = stored.shape[:2]
    px, py, col, row = _rect_pixels(ctx, x, y, w, h, (1.0, 1.0))
    cov = scissored(ctx, px, py, (px >= 0) & (px < ctx.width) & (py >= 0) & (py < ctx.height))
    px, py, col, row = px[cov], py[cov], col[cov], row[cov]
    if px.size == 0:
        return
    texel = stored[row, col]
    if ctx.ff.depth_mask:
        # the shader runs with denormals flushed (measured: denormal Z32F texels store 0)
        ctx.depth[py, px] = depth_values(flush_denormals(texels_float(fmt, texel)[:, 0]), ctx)
    st = stencil_state(ctx)
    mask = np.uint8(st.write_mask[0] & 0xFF) if hasattr(st, "write_mask") else np.uint8(0xFF)
    val = (stencil_texels(fmt, texel)[:, 0] & 0xFF).astype(np.uint8)
    old = ctx.stencil[py, px]
    ctx.stencil[py, px] = (old & ~mask) | (val & mask)
    ctx.draw_surfaces.written()


# --------------------------------------------------------------------------
# glCopyPixels

def _blit_path(ctx, type) -> bool:
    from ..core.pixeltransfer import pixel_state
    from .stencil import stencil_state

    ps = pixel_state(ctx)
    if ps.zoom != (1.0, 1.0):
        return False
    if type != E.GL_COLOR:
        return True
    en = ctx.ff.enables
    st = stencil_state(ctx)
    stencil_keeps = all(op == E.GL_KEEP for op in _front_ops(st))
    return (not ps.color_transfer and E.GL_BLEND not in en and E.GL_ALPHA_TEST not in en
            and E.GL_COLOR_LOGIC_OP not in en
            and (E.GL_DEPTH_TEST not in en or (ctx.ff.depth_func == E.GL_ALWAYS and not ctx.ff.depth_mask))
            and E.GL_FOG not in en and (E.GL_STENCIL_TEST not in en or stencil_keeps))


def _front_ops(st):
    for name in ("fail", "zfail", "zpass"):
        v = getattr(st, name, None)
        if v is None:
            return (None,)
    return tuple(getattr(st, n)[0] for n in ("fail", "zfail", "zpass"))


def _clip_rect(x, y, w, h, x0, y0, x1, y1):
    """``_mesa_clip_readpixels``-style clipping of (x, y, w, h) to [x0, x1) x [y0, y1): (dx, dy, x, y, w, h)."""
    dx = max(0, x0 - x)
    dy = max(0, y0 - y)
    nx, ny = x + dx, y + dy
    nw = min(x + w, x1) - nx
    nh = min(y + h, y1) - ny
    return dx, dy, nx, ny, nw, nh


@entry()
def glCopyPixels(ctx, x, y, width, height, type):
    """Copy a rectangle of the read buffer to the raster position (``_mesa_CopyPixels``, ``st_CopyPixels``)."""
    from ..core.rasterpos_calls import raster_state

    x, y, width, height, type = int(x), int(y), int(width), int(height), int(type)
    if width < 0 or height < 0:
        raise invalid_value("glCopyPixels(width or height < 0)")
    # llvmpipe exposes NV_copy_depth_to_color: GL_DEPTH_STENCIL_TO_RGBA_NV / _BGRA_NV are accepted (measured)
    if type not in (E.GL_COLOR, E.GL_DEPTH, E.GL_STENCIL, E.GL_DEPTH_STENCIL, _DS_TO_RGBA, _DS_TO_BGRA):
        raise invalid_enum(f"glCopyPixels(type=0x{type:04X})")
    _check_drawpix_valid(ctx, "glCopyPixels")
    _check_read_complete(ctx, "glCopyPixels")
    src, dst = ctx.read_surfaces, ctx.draw_surfaces
    src_need, dst_need = {E.GL_COLOR: (("color",), ("color",)), E.GL_DEPTH: (("depth",), ("depth",)),
                          E.GL_STENCIL: (("stencil",), ("stencil",)),
                          E.GL_DEPTH_STENCIL: (("depth", "stencil"), ("depth", "stencil")),
                          _DS_TO_RGBA: (("depth", "stencil"), ("color",)),
                          _DS_TO_BGRA: (("depth", "stencil"), ("color",))}[type]
    if (any(getattr(src, n, None) is None for n in src_need)
            or any(getattr(dst, n, None) is None for n in dst_need)):
        raise invalid_operation("glCopyPixels(missing source or dest buffer)")
    rs = raster_state(ctx)
    if not rs.valid or width == 0 or height == 0:
        return
    if type not in (E.GL_COLOR, E.GL_DEPTH, E.GL_STENCIL):
        raise NotImplementedError(f"glCopyPixels(type=0x{type:04X}) is not modelled")
    flush_bitmap_cache(ctx)
    dx = int(np.copysign(np.floor(abs(float(rs.pos[0])) + 0.5), float(rs.pos[0])))
    dy = int(np.copysign(np.floor(abs(float(rs.pos[1])) + 0.5), float(rs.pos[1])))
    plane = {E.GL_COLOR: "color", E.GL_DEPTH: "depth", E.GL_STENCIL: "stencil"}[type]
    overlap = src is dst and not (x + width <= dx or dx + width <= x or y + height <= dy or dy + height <= y)
    # llvmpipe cannot bind a depth/stencil format as a render target: pipe->blit is refused for them
    # and GL_DEPTH / GL_STENCIL always take the draw path (measured: the raster colour is written)
    if type == E.GL_COLOR and _blit_path(ctx, type) and not overlap:
        _blit(ctx, src, dst, plane, x, y, width, height, dx, dy)
        return
    if x < 0 or y < 0 or x + width > src.width or y + height > src.height:
        raise NotImplementedError("glCopyPixels: a source rectangle outside the read buffer on the draw path "
                                  "(Mesa draws undefined pixels there) is not modelled")
    rows = np.arange(y, y + height)
    if type == E.GL_DEPTH:
        from .depthstore import depth_kind, sampled_depth

        _check_fragment_support(ctx, "glCopyPixels")
        z = src.gl_rows(src.depth)[rows][:, x:x + width]
        d = sampled_depth(depth_kind(src), z).astype(F32)
        _draw_depth(ctx, dx, dy, d, E.GL_FLOAT, rs, _quad_z(rs.pos[2]))
        return
    if type == E.GL_STENCIL:
        st = src.gl_rows(src.stencil)[rows][:, x:x + width]
        _draw_stencil(ctx, dx, dy, np.array(st), E.GL_UNSIGNED_BYTE)
        return
    units, modes = _texturing(ctx, "glCopyPixels")
    from ..core.pixeltransfer import pixel_state

    img = src.gl_rows(src.color)[rows][:, x:x + width]
    if img.dtype == np.uint8:
        rgba = (img.astype(F32) * _INV255).astype(F32)
    elif getattr(getattr(src, "color_format", None), "enum", None) == E.GL_RGBA32F:
        rgba = np.array(img, F32)  # the values as stored (measured: tests/test_pixelrect_textured.py)
    else:
        raise NotImplementedError("glCopyPixels' draw path from a float colour buffer other than GL_RGBA32F is "
                                  "not modelled")
    ps = pixel_state(ctx)
    if ps.color_transfer:
        rgba = ((rgba * ps.scale).astype(F32) + ps.bias).astype(F32)
    _draw_image(ctx, dx, dy, rgba, units, _constant_coords(ctx, modes, "glCopyPixels"), _quad_z(rs.pos[2]))


def _blit(ctx, src, dst, plane, x, y, w, h, dx, dy) -> None:
    """``pipe->blit`` of ``blit_copy_pixels``: clipped to both buffers and the scissor box, no fragment ops."""
    from .geomstate import stored_geom_state

    # _mesa_clip_readpixels: the source against the read buffer
    ox, oy, sx, sy, w2, h2 = _clip_rect(x, y, w, h, 0, 0, src.width, src.height)
    if w2 <= 0 or h2 <= 0:
        return
    tx, ty = dx + ox, dy + oy
    # _mesa_clip_drawpixels: the destination against the draw buffer's bounds (scissor included)
    bx0, by0, bx1, by1 = 0, 0, dst.width, dst.height
    if E.GL_SCISSOR_TEST in ctx.ff.enables:
        s = stored_geom_state(ctx).scissor
        bx0, by0 = max(bx0, s[0]), max(by0, s[1])
        bx1, by1 = min(bx1, s[0] + s[2]), min(by1, s[1] + s[3])
    ex, ey, tx2, ty2, w3, h3 = _clip_rect(tx, ty, w2, h2, bx0, by0, bx1, by1)
    if w3 <= 0 or h3 <= 0:
        return
    sx, sy = sx + ex, sy + ey
    srows = src.gl_rows(getattr(src, plane))
    block = np.array(srows[sy:sy + h3, sx:sx + w3])
    drows = dst.gl_rows(getattr(dst, plane))
    drows[ty2:ty2 + h3, tx2:tx2 + w3] = block
    dst.written()
