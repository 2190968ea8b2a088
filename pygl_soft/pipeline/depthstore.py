"""The per-fragment tests and writes after shading: stencil, depth, colour (one place for every primitive).

Order as llvmpipe's fragment shader runs them (the alpha test came
before): the stencil test (:mod:`.stencil`) with the depth test on the
fragments that pass it, the depth write through glDepthMask, then
blending and the colour mask (:func:`.fragment.write_colors`). Without a
depth (or stencil) buffer the test is not done, as GL says.
"""
from __future__ import annotations

import numpy as np

from ..core import enums as E

F32 = np.float32

__all__ = ["DEPTH_TESTS", "DEPTH_KINDS", "depth_kind", "depth_values", "depth_mrd", "float_depth_units", "clear_value",
           "sampled_depth", "unpack_float", "unpack_uint", "to_working", "from_working", "half_rtz", "write_float_colors",
           "float_clear_values", "ColorCodec", "write_other_colors", "write_unorm16_colors", "write_all_buffers",
           "alpha_test_float", "r11g11b10_pack",
           "r11g11b10_unpack", "store"]

#: glDepthFunc's comparisons of a fragment's depth value against the buffer's (working values: DEPTH_KINDS)
DEPTH_TESTS = {
    E.GL_NEVER: lambda a, b: np.zeros(a.shape, bool), E.GL_LESS: np.less, E.GL_EQUAL: np.equal,
    E.GL_LEQUAL: np.less_equal, E.GL_GREATER: np.greater, E.GL_NOTEQUAL: np.not_equal,
    E.GL_GEQUAL: np.greater_equal, E.GL_ALWAYS: lambda a, b: np.ones(a.shape, bool)}


#: the working depth array's encoding for each depth pipe format: every working depth array is
#: uint32 and holds the value the format compares (llvmpipe's depth test compares in the buffer's own
#: format, lp_bld_depth.c lp_build_depth_stencil_test): the unorm value for Z16 / Z24 / Z32, the
#: float32's bits for Z32F (order-preserving for the non-negative values the clamp leaves)
DEPTH_KINDS = {"Z16_UNORM": "z16", "Z24X8_UNORM": "z24", "X8Z24_UNORM": "z24", "Z24_UNORM_S8_UINT": "z24",
               "S8_UINT_Z24_UNORM": "z24", "Z32_UNORM": "z32", "Z32_FLOAT": "z32f", "Z32_FLOAT_S8X24_UINT": "z32f"}
_BITS = {"z16": 16, "z24": 24, "z32": 32}


def depth_kind(surfaces) -> str:
    """The encoding of ``surfaces``' working depth array ('z16', 'z24', 'z32' or 'z32f'; the window: 'z24')."""
    return getattr(surfaces, "depth_kind", "z24")


def depth_values(z: np.ndarray, ctx=None) -> np.ndarray:
    """lp_bld_depth: the fragment z, NaN as 0, clamped to [0, 1], in the draw buffer's depth format (uint32).

    The clamp is ``restrict_depth_values`` (always on in GL: lp_state_fs.c), for float depth too.
    The conversion is ``lp_build_clamped_float_to_unsigned_norm`` (lp_bld_conv.c): Z24 (the mantissa's
    width + 1) ``round_half_even(fl(z * 16777215))``; Z16 the magic-bias form ``bits(fl(fl(z *
    65535/65536) + 128)) & 0xffff``; Z32 ``r = fptoui(z * 2^31)``, ``(r << 1) - (r >> 31)`` mod 2^32;
    Z32F the float itself (its bits). ``ctx`` None: Z24.
    """
    kind = "z24" if ctx is None else depth_kind(ctx.draw_surfaces)
    with np.errstate(invalid="ignore"):
        z = np.clip(np.nan_to_num(z, nan=0.0), F32(0), F32(1)).astype(F32)
        if kind == "z24":
            return np.rint((z * F32(16777215)).astype(F32)).astype(np.uint32)
        if kind == "z16":
            biased = ((z * F32(65535.0 / 65536.0)).astype(F32) + F32(128)).astype(F32)
            return biased.view(np.uint32) & np.uint32(0xFFFF)
        if kind == "z32":
            r = (z.astype(np.float64) * 2.0 ** 31).astype(np.uint64)
            return (((r << np.uint64(1)) - (r >> np.uint64(31))) & np.uint64(0xFFFFFFFF)).astype(np.uint32)
        return (z + F32(0)).view(np.uint32)  # -0 as +0: the same key for equal values


def depth_mrd(ctx):
    """``util_get_depth_format_mrd`` of the draw buffer's depth format (a double), None for float depth.

    ``1 / (2^bits - 1)`` for unorm depth; 24 bits without a depth buffer (u_format.c).
    Float depth has no fixed mrd: :func:`float_depth_units` (lp_state_setup.c).
    """
    surfaces = ctx.draw_surfaces
    kind = depth_kind(surfaces) if surfaces.depth is not None else "z24"
    if kind == "z32f":
        return None
    return 1.0 / ((1 << _BITS[kind]) - 1)


def float_depth_units(units, zs: np.ndarray) -> np.ndarray:
    """lp_state_setup.c with a float depth buffer: ``units * 2^(exponent(max |z|) - 23)`` per triangle.

    ``zs`` (T, 3) the window z of each triangle's vertices; the exponent field minus 23 is clamped to
    0 (tiny z: no units term), then used as a float's bits; float32 products.
    """
    maxz = np.abs(np.asarray(zs, F32)).max(axis=-1).astype(F32)
    e = (maxz.view(np.int32) & np.int32(0xFF << 23)) - np.int32(23 << 23)
    scale = np.maximum(e, np.int32(0)).astype(np.int32).view(F32)
    return (scale * F32(units)).astype(F32)


def clear_value(kind: str, depth: float) -> np.uint32:
    """``util_pack_z`` of the clear depth (a double, already clamped to [0, 1]) as the working value.

    Z16 ``lrint(z * 0xffff)``, Z24 ``lrint(z * 0xffffff)``, Z32 ``llrint(z * 0xffffffff)`` (1.0 exactly
    the maximum), Z32F the double rounded to float.
    """
    if kind == "z32f":
        return np.array(depth, F32).view(np.uint32)[()]
    top = (1 << _BITS[kind]) - 1
    return np.uint32(top if depth == 1.0 else int(np.rint(depth * float(top))))


def sampled_depth(kind: str, v: np.ndarray) -> np.ndarray:
    """The float a texture fetch reads from working values ``v`` (docs: the sampler's depth texels).

    Z16 / Z24 ``fl(v * fl(1 / (2^b - 1)))``; Z32 ``fl(fl(asfloat((v >> 9) | 0x3F800000) - 1) *
    fl(2^23 / (2^23 - 1)))``; Z32F as stored. (A blit -- glCopyTexImage of depth -- reads this.)
    """
    v = np.asarray(v, np.uint32)
    if kind == "z32f":
        return v.view(F32)
    if kind == "z32":
        one = ((v >> np.uint32(9)) | np.uint32(0x3F800000)).view(F32)
        return ((one - F32(1)).astype(F32) * F32(2.0 ** 23 / (2.0 ** 23 - 1))).astype(F32)
    return (v.astype(F32) * F32(1.0 / ((1 << _BITS[kind]) - 1))).astype(F32)


def unpack_float(kind: str, v: np.ndarray) -> np.ndarray:
    """``util_format_unpack_z_float`` (u_format_zs.c): what glReadPixels' float path reads.

    Z16 ``(float)(z * (1.0f / 0xffff))`` in float; Z24 and Z32 in double; Z32F as stored.
    """
    v = np.asarray(v, np.uint32)
    if kind == "z32f":
        return v.view(F32)
    if kind == "z16":
        return (v.astype(F32) * F32(1.0 / 0xFFFF)).astype(F32)
    return (v.astype(np.float64) * (1.0 / ((1 << _BITS[kind]) - 1))).astype(F32)


def unpack_uint(kind: str, v: np.ndarray) -> np.ndarray:
    """``util_format_unpack_z_32unorm``: Z16 ``z << 16 | z``, Z24 ``z << 8 | z >> 16``, Z32 itself,
    Z32F ``(uint32)(double(clamp(z, 0, 1)) * 0xffffffff)``."""
    v = np.asarray(v, np.uint32).astype(np.uint64)
    if kind == "z16":
        return ((v << np.uint64(16)) | v).astype(np.uint32)
    if kind == "z24":
        return ((v << np.uint64(8)) | (v >> np.uint64(16))).astype(np.uint32)
    if kind == "z32":
        return v.astype(np.uint32)
    f = np.clip(v.astype(np.uint32).view(F32), F32(0), F32(1)).astype(np.float64)
    return (f * 4294967295.0).astype(np.uint64).astype(np.uint32)


def to_working(kind: str, plane: np.ndarray) -> np.ndarray:
    """The working uint32 array from a stored depth channel (float depth: its float32 bits)."""
    if kind == "z32f":
        return np.ascontiguousarray(plane.astype(F32)).view(np.uint32)
    return np.ascontiguousarray(plane).astype(np.uint32)


def from_working(kind: str, work: np.ndarray, dtype) -> np.ndarray:
    """The stored depth channel (of ``dtype``) from a working array."""
    if kind == "z32f":
        return np.ascontiguousarray(work).view(F32).astype(dtype)
    return work.astype(dtype)


def half_rtz(x: np.ndarray) -> np.ndarray:
    """float32 -> the nearest float16 toward zero, as float32 (``lp_build_float_to_half``: vcvtps2ph
    with rounding mode 3, truncate; Inf and NaN kept, finite overflow to +-65504)."""
    x = np.asarray(x, F32)
    bits = x.view(np.uint32)
    with np.errstate(all="ignore"):
        # normal halves: keep 10 mantissa bits; below 2^-14 the half ulp is 2^-24 (denormals)
        normal = (bits & np.uint32(~np.uint32((1 << 13) - 1) & np.uint32(0xFFFFFFFF))).view(F32)
        tiny = (np.trunc(x.astype(np.float64) * 2.0 ** 24) * 2.0 ** -24).astype(F32)
        y = np.where(np.abs(x) < F32(2.0 ** -14), tiny, normal)
        y = np.where(np.isfinite(x) & (np.abs(y) > F32(65504)), np.copysign(F32(65504), x), y)
    return y.astype(np.float16).astype(F32)


def write_float_colors(ctx, color: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """(N, 4) float32 to store into a float colour buffer: the fragment colour unclamped (GL_CLAMP_FRAGMENT_COLOR
    is FIXED_ONLY), converted toward zero for 16-bit float formats, the colour mask applied.

    Blending (:func:`_blend_float`) runs in float32 on the stored destination.
    """
    from .fragstate import fragment_state

    out = np.array(color, F32)
    if E.GL_BLEND in ctx.ff.enables:
        out = _blend_float(fragment_state(ctx).blend, out, np.asarray(dst, F32))
    fmt = getattr(ctx.draw_surfaces, "color_format", None)
    if fmt is not None and fmt.kind == "half":
        out = half_rtz(out)
    if fmt is not None and fmt.pipe == "R11G11B10_FLOAT":
        out[:, :3] = r11g11b10_unpack(r11g11b10_pack(out[:, :3]))
    names = "".join(fmt.channel_names) if fmt is not None else "RGBA"
    if names != "RGBA":
        # channels the format lacks read (0, 0, 0, 1) again (for the next fragment's blend)
        for c in range(4):
            if "RGBA"[c] not in names:
                out[:, c] = 1.0 if c == 3 else 0.0
    mask = fragment_state(ctx).blend.color_mask
    if not all(mask):
        keep = ~np.array(mask, bool)
        out[:, keep] = dst[:, keep]
    return out


_ONE_MINUS = {0x0301: 0x0300, 0x0303: 0x0302, 0x0305: 0x0304, 0x0307: 0x0306, 0x8002: 0x8001, 0x8004: 0x8003}


def _float_factor(f: int, src: np.ndarray, dst: np.ndarray, const: np.ndarray, alpha: bool) -> np.ndarray:
    """One blend factor (N, 4) in float32 (``1 - x`` computed in float32)."""
    n = src.shape[0]
    if f == E.GL_ZERO:
        return np.zeros((n, 4), F32)
    if f == E.GL_ONE:
        return np.ones((n, 4), F32)
    if f == E.GL_SRC_ALPHA_SATURATE:
        if alpha:
            return np.ones((n, 4), F32)
        v = np.minimum(src[:, 3], (F32(1) - dst[:, 3]).astype(F32))
        return np.repeat(v[:, None], 4, axis=1)
    base = _ONE_MINUS.get(f, f)
    v = {E.GL_SRC_COLOR: src, E.GL_SRC_ALPHA: np.repeat(src[:, 3:4], 4, axis=1),
         E.GL_DST_COLOR: dst, E.GL_DST_ALPHA: np.repeat(dst[:, 3:4], 4, axis=1),
         E.GL_CONSTANT_COLOR: np.broadcast_to(const, (n, 4)),
         E.GL_CONSTANT_ALPHA: np.broadcast_to(const[3], (n, 4))}.get(base)
    if v is None:
        raise NotImplementedError(f"blend factor 0x{f:04X} into a float colour buffer is not modelled")
    return (F32(1) - v).astype(F32) if base != f else np.asarray(v, F32)


def _blend_float(b, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """llvmpipe's float blend (lp_bld_blend.c ``lp_build_blend``), measured on RGBA32F: ``s*sf + d*df`` as
    separate float32 products and a sum; with equal factors (ADD, SUBTRACT, REVERSE_SUBTRACT) ``(s op d) * f``;
    MIN / MAX ignore the factors. The blend colour is the unclamped one (a float buffer)."""
    const = np.asarray(b.color_unclamped, F32)
    out = np.empty_like(src)
    with np.errstate(all="ignore"):
        for chans, sf, df, eq, alpha in ((slice(0, 3), b.src_rgb, b.dst_rgb, b.eq_rgb, False),
                                         (slice(3, 4), b.src_a, b.dst_a, b.eq_a, True)):
            s, d = src[:, chans], dst[:, chans]
            if eq == E.GL_MIN:
                out[:, chans] = np.minimum(s, d)
                continue
            if eq == E.GL_MAX:
                out[:, chans] = np.maximum(s, d)
                continue
            fs = _float_factor(sf, src, dst, const, alpha)[:, chans]
            if sf == df:
                t = {E.GL_FUNC_ADD: s + d, E.GL_FUNC_SUBTRACT: s - d, E.GL_FUNC_REVERSE_SUBTRACT: d - s}[eq]
                out[:, chans] = (t.astype(F32) * fs).astype(F32)
                continue
            fd = _float_factor(df, src, dst, const, alpha)[:, chans]
            a, c = (s * fs).astype(F32), (d * fd).astype(F32)
            out[:, chans] = {E.GL_FUNC_ADD: a + c, E.GL_FUNC_SUBTRACT: a - c,
                             E.GL_FUNC_REVERSE_SUBTRACT: c - a}[eq].astype(F32)
    return out


def float_clear_values(ctx, rgba, by_quad: bool) -> np.ndarray:
    """The clear colour (4,) stored in the float colour buffer: unclamped; a 16-bit format rounds it
    toward zero (measured: 1.7 -> 1.69921875, 70000 -> 65504), through ``pipe->clear`` and through the
    quad of a scissored or channel-masked clear (``by_quad``) alike."""
    v = np.array(rgba, F32)
    fmt = getattr(ctx.draw_surfaces, "color_format", None)
    if fmt is not None and fmt.kind == "half":
        return half_rtz(v)
    if fmt is not None and fmt.pipe == "R11G11B10_FLOAT":
        v[:3] = r11g11b10_unpack(r11g11b10_pack(v[None, :3]))[0]
    return v


def store(ctx, face: int, px: np.ndarray, py: np.ndarray, zi, out: np.ndarray) -> None:
    """Test and write the fragments at (px, py) with depth values ``zi`` (None: no depth test) and colours ``out``.

    ``face`` selects the stencil state (0 front, 1 back).
    """
    from .fragment import write_colors
    from .stencil import stencil_depth

    if E.GL_STENCIL_TEST in ctx.ff.enables and ctx.stencil is not None:  # no stencil buffer: no test
        test = None if zi is None else (
            lambda sel: DEPTH_TESTS[ctx.ff.depth_func](zi[sel], ctx.depth[py[sel], px[sel]]))
        s_pass, z_pass = stencil_depth(ctx, face, px, py, test)
        passed = s_pass & z_pass
        px, py, out = px[passed], py[passed], out[passed]
        if zi is not None:
            zi = zi[passed]
            if ctx.ff.depth_mask:
                ctx.depth[py, px] = zi
    elif zi is not None:
        passed = DEPTH_TESTS[ctx.ff.depth_func](zi, ctx.depth[py, px])
        px, py, out, zi = px[passed], py[passed], out[passed], zi[passed]
        if ctx.ff.depth_mask:
            ctx.depth[py, px] = zi
    if getattr(ctx.draw_surfaces, "extra_draw_points", None):
        write_all_buffers(ctx, py, px, out)
        return
    ctx.color[py, px] = write_colors(ctx, out, ctx.color[py, px])


def write_all_buffers(ctx, py: np.ndarray, px: np.ndarray, out: np.ndarray) -> None:
    """glDrawBuffers with several buffers: the fragment colour (one output, written to every colour
    buffer: TGSI_PROPERTY_FS_COLOR0_WRITES_ALL_CBUFS) blended and stored into each in its own format."""
    from .fragment import write_colors

    surfaces = ctx.draw_surfaces
    try:
        for point in surfaces.draw_points():
            surfaces.active = point
            color = surfaces.color
            color[py, px] = write_colors(ctx, out, color[py, px])
    finally:
        surfaces.active = None


# --------------------------------------------------------------------------
# Colour formats other than 8-bit unorm (core/fbo_objects.py keeps the working arrays)

def _expand8(v: np.ndarray, bits: int) -> np.ndarray:
    """``scale_bits`` up to 8 bits (lp_state_fs.c, convert_to_blend_type): the stored bits replicated."""
    v = v.astype(np.uint16)
    out = v << (8 - bits)
    n = bits
    while n < 8:  # copy the source bits down until the byte is full
        out = out | (out >> n)
        n *= 2
    return (out & 0xFF).astype(np.uint8)


def _magic(x: np.ndarray, bits: int) -> np.ndarray:
    """``lp_build_clamped_float_to_unsigned_norm`` for ``bits`` <= 23: ``bits(fl(fl(x * m/2^b) + 2^(23-b))) & m``."""
    x = np.clip(np.nan_to_num(np.asarray(x, F32), nan=0.0), F32(0), F32(1)).astype(F32)
    m = (1 << bits) - 1
    t = ((x * F32(m / (1 << bits))).astype(F32) + F32(2.0 ** (23 - bits))).astype(F32)
    return (t.view(np.uint32) & np.uint32(m)).astype(np.uint32)


def _scale_down(u: np.ndarray, src_bits: int, bits: int) -> np.ndarray:
    """``scale_bits`` down from the blend type's ``src_bits`` to a channel of ``bits`` (lp_state_fs.c)."""
    u = u.astype(np.uint32)
    delta = src_bits - bits
    if delta == 0:
        return u
    if delta <= bits:
        if bits == 4:  # through float: unorm -> fl(u * fl(1/m)) -> clamped_float_to_unsigned_norm(4)
            f = (u.astype(F32) * F32(1.0 / ((1 << src_bits) - 1))).astype(F32)
            return _magic(f, 4)
        return u >> np.uint32(delta)  # "approximate the rescaling with a single shift"
    # "more accurate rescaling": ((u >> bits) * (2^bits - 1) + 2^(delta-1)) >> delta
    return (((u >> np.uint32(bits)) * np.uint32((1 << bits) - 1) + np.uint32(1 << (delta - 1)))
            >> np.uint32(delta))


class ColorCodec:
    """How a non-8-bit colour format is rendered (llvmpipe's blend type and store, lp_state_fs.c).

    ``blend`` 8: RGB565, RGBA4, RGB5_A1 -- the working array is uint8 RGBA holding the stored bits
    expanded (what blending reads), the fragment colour converted to unorm8 as for RGBA8, blended in
    8 bits, then ``scale_bits`` down. ``blend`` 16: RGB10_A2, RGBA16 -- the working array is float32
    holding the stored values as ``v / (2^b - 1)``; the colour converted to unorm16 (the magic-number
    conversion) then ``scale_bits`` down; blending there is not modelled. glClear (``pipe->clear``)
    stores ``util_iround(clamp(c) * m) = (int)(fl(c * m) + 0.5f)`` per channel.
    """

    def __init__(self, fmt):
        self.names = fmt.channel_names
        self.bits = tuple(int(b) for b in fmt.bits)
        self.comps = ["RGBA".index(n) for n in self.names]
        self.blend = 8 if max(self.bits) <= 8 else 16
        self.dtype = fmt.dtype

    def to_stored(self, work: np.ndarray) -> np.ndarray:
        """(..., channels) stored values from (..., 4) working values (the draw path's conversion)."""
        if self.blend == 8:
            return np.stack([_scale_down(work[..., c], 8, b) for c, b in zip(self.comps, self.bits)], axis=-1)
        u = _magic(work[..., self.comps], 16)
        return np.stack([_scale_down(u[..., k], 16, b) for k, b in enumerate(self.bits)], axis=-1)

    def from_stored(self, plane: np.ndarray) -> np.ndarray:
        """(h, w, 4) working values from stored (h, w, channels); missing channels read (0, 0, 0, 1)."""
        h, w = plane.shape[:2]
        if self.blend == 8:
            out = np.zeros((h, w, 4), np.uint8)
            out[..., 3] = 255
            for k, (c, b) in enumerate(zip(self.comps, self.bits)):
                out[..., c] = _expand8(plane[..., k], b)
            return out
        out = np.zeros((h, w, 4), F32)
        out[..., 3] = 1
        for k, (c, b) in enumerate(zip(self.comps, self.bits)):
            out[..., c] = (plane[..., k].astype(F32) * F32(1.0 / ((1 << b) - 1))).astype(F32)
        return out

    def requantize(self, work: np.ndarray) -> np.ndarray:
        """Working values (N, 4) as the buffer holds them after the store (a channel the format lacks
        reads its default again: the next fragment's blend sees (0, 0, 0, 1) there)."""
        stored = self.to_stored(work)
        return self.from_stored(stored.reshape(1, -1, len(self.comps))).reshape(-1, 4)

    def clear_values(self, rgba, by_quad: bool) -> np.ndarray:
        """(4,) working values of a clear: ``util_iround`` per channel, or (a quad) the draw conversion."""
        c = np.clip(np.nan_to_num(np.asarray(rgba, F32), nan=0.0), F32(0), F32(1)).astype(F32)
        if by_quad:
            from .fragment import to_unorm8
            work = to_unorm8(c[None])[0] if self.blend == 8 else c
            return self.requantize(np.array(work)[None])[0]
        stored = np.array([np.floor((c[comp] * F32((1 << b) - 1)).astype(F32) + F32(0.5))
                           for comp, b in zip(self.comps, self.bits)])
        work = self.from_stored(stored.reshape(1, 1, -1))[0, 0]
        return work


def write_unorm16_colors(ctx, codec: ColorCodec, color: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """(N, 4) float32 working values for a 16-bit-blend unorm buffer (RGB10_A2, RGBA16): clamped, stored,
    read back; the colour mask keeps ``dst``'s channels."""
    from .fragstate import fragment_state

    if E.GL_BLEND in ctx.ff.enables:
        raise NotImplementedError("blending into RGB10_A2 / RGBA16 (llvmpipe blends in unorm16) is not modelled")
    out = codec.requantize(np.asarray(color, F32))
    mask = fragment_state(ctx).blend.color_mask
    if not all(mask):
        keep = ~np.array(mask, bool)
        out[:, keep] = dst[:, keep]
    return out


def write_other_colors(ctx, color: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """:func:`.fragment.write_colors` for a colour buffer that is not 8-bit unorm (see :class:`ColorCodec`)."""
    codec = getattr(ctx.draw_surfaces, "color_codec", None)
    if codec is None:
        return write_float_colors(ctx, color, dst)
    if codec.blend == 16:
        return write_unorm16_colors(ctx, codec, color, dst)
    from .blend import blend_colors
    from .fragment import to_unorm8
    from .fragstate import fragment_state

    out = blend_colors(fragment_state(ctx).blend, to_unorm8(color), dst, E.GL_BLEND in ctx.ff.enables)
    return codec.requantize(out)  # stored at once: the next fragment's blend reads the stored bits


def alpha_test_float(func: int, ref: float, alpha: np.ndarray) -> np.ndarray:
    """The alpha test in float (``lp_build_alpha_test`` when colour buffer 0 is not an RGBA8 variant --
    R8, RG8, the luminance and alpha formats, RGB565, float formats, ... or no buffer at all):
    ``alpha FUNC fl(ref)``, ordered compares (a NaN alpha passes NOTEQUAL only)."""
    a = np.asarray(alpha, F32)
    r = F32(ref)
    with np.errstate(invalid="ignore"):
        if func == E.GL_NOTEQUAL:
            return ~(a == r)
        return DEPTH_TESTS[func](a, np.full(a.shape, r, F32))


def _to_small_float(x: np.ndarray, mbits: int) -> np.ndarray:
    """``lp_build_float_to_smallfloat`` without a sign (5 exponent bits): ``max(x, 0)``, the mantissa
    truncated to ``mbits``, the exponent rebiased by a float multiply by 2^-112 (denormals kept: measured),
    clamped to the largest finite value; +Inf stays Inf, NaN a quiet NaN."""
    x = np.asarray(x, F32)
    with np.errstate(all="ignore"):
        pos = np.maximum(x, F32(0)).astype(F32)
        m = pos.view(np.uint32) & np.uint32(~((1 << (23 - mbits)) - 1) & 0x7FFFFFFF)
        normal = (m.view(F32) * F32(2.0 ** -112)).astype(F32)
        small_max = np.uint32((30 << 23) | (((1 << mbits) - 1) << (23 - mbits))).view(F32)
        normal = np.minimum(normal, small_max).view(np.uint32)
    expmask = np.uint32(31 << 23)
    special = np.where(np.isnan(x), expmask | np.uint32(1 << 22), expmask)
    bits = np.where(np.isnan(x) | (x == np.inf), special, normal)
    return (bits >> np.uint32(23 - mbits)) & np.uint32((1 << (mbits + 5)) - 1)


def r11g11b10_pack(rgb: np.ndarray) -> np.ndarray:
    """(N, 3) float32 -> (N,) uint32 R11G11B10_FLOAT as llvmpipe stores it (lp_build_float_to_r11g11b10)."""
    rgb = np.asarray(rgb, F32)
    return (_to_small_float(rgb[..., 0], 6) | (_to_small_float(rgb[..., 1], 6) << np.uint32(11))
            | (_to_small_float(rgb[..., 2], 5) << np.uint32(22))).astype(np.uint32)


def r11g11b10_unpack(v: np.ndarray) -> np.ndarray:
    """(...,) uint32 R11G11B10_FLOAT -> (..., 3) float32 (exact)."""
    v = np.asarray(v, np.uint32)
    out = []
    for shift, mbits in ((0, 6), (11, 6), (22, 5)):
        f = (v >> np.uint32(shift)) & np.uint32((1 << (mbits + 5)) - 1)
        e = (f >> np.uint32(mbits)).astype(np.int64)
        m = (f & np.uint32((1 << mbits) - 1)).astype(np.float64)
        val = np.where(e == 0, m * 2.0 ** (-14 - mbits), (1.0 + m / (1 << mbits)) * np.exp2(e - 15.0))
        val = np.where(e == 31, np.where(m == 0, np.inf, np.nan), val)
        out.append(val.astype(F32))
    return np.stack(out, axis=-1)
