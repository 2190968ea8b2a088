"""Depth textures in llvmpipe's sampler: depth texels, DEPTH_TEXTURE_MODE, shadow compare.

What Mesa 22.3 llvmpipe does (measured with conformance/probe.py unless
marked "source"; see tests/test_sampler_shadow.py):

* **Texels.** A depth texture is sampled on the float ("SoA") path only
  (``util_format_fits_8unorm`` is false for every Z format). The depth is
  channel X; ``lp_build_unsigned_norm_to_float`` (lp_bld_conv.c) converts
  Z16 and Z24 (Z24X8, Z24S8) as ``fl(v * fl(1 / (2^b - 1)))`` and Z32_UNORM,
  whose 32 bits exceed float32's mantissa, as
  ``fl(fl(bits((v >> 9) | 0x3F800000) - 1) * fl(2^23 / (2^23 - 1)))``.
  Z32_FLOAT and the depth of Z32_FLOAT_S8X24 are read as stored (a
  denormal is returned unchanged under NEAREST).
* **DEPTH_TEXTURE_MODE** is a format swizzle that Mesa composes under the
  user's TEXTURE_SWIZZLE (main/teximage.c ``compute_texture_format_swizzle``,
  main/texobj.c ``swizzle_swizzle``): LUMINANCE (X, X, X, 1), INTENSITY
  (X, X, X, X), RED (X, 0, 0, 1); ALPHA is (X, X, X, X) for GLSL 1.30+
  shaders (measured) and (0, 0, 0, X) for older lookups (source only)
  (:func:`depth_swizzle`). The compatibility profile's default is LUMINANCE.
* **Border colour.** Only X takes the border's red component
  (lp_bld_sample_soa.c ``lp_build_sample_texel_soa``), clamped to [0, 1]
  for unorm depth formats and unclamped for float depth
  (``lp_build_clamp_border_color``).
* **Compare** (COMPARE_REF_TO_TEXTURE, ``lp_build_sample_comparefunc``):
  ``result = ref FUNC texel``, an ordered comparison for every function but
  NOTEQUAL (unordered: NaN compares not-equal); denormal references and
  texels compare as 0 (DAZ). The reference is first clamped as
  ``max(min(ref, 1), 0)`` unless the depth channel is float
  (``lp_build_sample_common``, ``lp_build_clamp``), SSE semantics making a
  NaN reference 1. Each texel (border texels included) is compared before
  filtering: NEAREST selects 1.0 / 0.0; LINEAR reduces the x axis with
  ``lp_build_masklerp`` -- ``fl((m0 ? fl(1 - w) : 0) + (m1 ? w : 0))``,
  bitwise the same as the ``fma`` lerp on 0 / 1 inputs -- and the y axis
  and the mip blend with the ordinary ``fma`` lerp
  (``lp_build_masklerp2d``). The result goes to all four channels before
  the swizzle; a GLSL shadow lookup returns the swizzled R.
* **Stencil** (DEPTH_STENCIL_TEXTURE_MODE = STENCIL_INDEX): see
  :func:`sample_stencil`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..linearf import flush_denormals
from .state import ENUMS

F32 = np.float32

__all__ = ["NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS",
           "COMPARE_FUNCS", "DEPTH_KINDS", "is_depth", "float_depth", "depth_values",
           "depth_texels", "depth_border", "clamp_ref", "compare_mask", "masklerp",
           "compare_nearest", "filter_compared", "depth_swizzle", "compose_swizzle",
           "effective_swizzle", "stencil_texels", "sample_stencil"]

NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS = range(0x0200, 0x0208)
COMPARE_FUNCS = {"NEVER": NEVER, "LESS": LESS, "EQUAL": EQUAL, "LEQUAL": LEQUAL, "GREATER": GREATER,
                 "NOTEQUAL": NOTEQUAL, "GEQUAL": GEQUAL, "ALWAYS": ALWAYS}

#: InternalFormat.kind values of textures holding depth
DEPTH_KINDS = ("depth", "depth_float", "depth_stencil")

# GL enums
_RED, _GREEN, _BLUE, _ALPHA, _ZERO, _ONE = 0x1903, 0x1904, 0x1905, 0x1906, 0, 1
_LUMINANCE, _INTENSITY = 0x1909, 0x8049
_DEPTH_MODES = {"LUMINANCE": _LUMINANCE, "INTENSITY": _INTENSITY, "ALPHA": _ALPHA, "RED": _RED}


def is_depth(fmt) -> bool:
    """True for a format whose samples are its depth (DEPTH_COMPONENT*, DEPTH*_STENCIL8)."""
    return fmt.kind in DEPTH_KINDS


def float_depth(fmt) -> bool:
    """True when the depth channel is float32 (Z32_FLOAT, Z32_FLOAT_S8X24_UINT)."""
    return fmt.pipe.startswith("Z32_FLOAT")


def depth_values(fmt, stored: np.ndarray) -> np.ndarray:
    """(..., channels) stored depth texels -> (...,) float32 depths as llvmpipe fetches them."""
    d = np.asarray(stored)[..., 0]
    if float_depth(fmt):
        return d.astype(F32)
    b = fmt.bits[0]
    d = d.astype(np.uint32)
    if b <= 24:
        # lp_build_unsigned_norm_to_float, src_width <= 24: sitofp * fl(1/(2^b-1))
        return (d.astype(F32) * F32(1.0 / ((1 << b) - 1))).astype(F32)
    # 32 bits: the top 23 bits become a float in [1, 2), minus 1, rescaled
    m = ((d >> np.uint32(9)) | np.uint32(0x3F800000)).view(F32)
    return ((m - F32(1)).astype(F32) * F32(2.0 ** 23 / (2.0 ** 23 - 1))).astype(F32)


def depth_texels(fmt, stored: np.ndarray) -> np.ndarray:
    """(..., 4) float32 (D, D, D, D); the depth mode's swizzle is applied after filtering."""
    d = depth_values(fmt, stored)
    return np.repeat(d[..., None], 4, axis=-1)


def depth_border(fmt, border) -> np.ndarray:
    """(4,) float32 border as a depth texel: its red, clamped to [0, 1] unless float depth."""
    r = F32(np.asarray(border, F32).reshape(4)[0])
    if not float_depth(fmt):
        r = np.clip(r, F32(0), F32(1))
    return np.full(4, r, F32)


def clamp_ref(fmt, ref) -> np.ndarray:
    """The reference as compared: flushed (DAZ) and clamped to [0, 1] for unorm depth.

    ``lp_build_clamp`` is ``max(min(ref, 1), 0)`` with SSE semantics (the
    second operand wins when one is NaN), so a NaN reference becomes 1
    (measured: NaN and -NaN compare as 1.0 on Z16; unclamped on Z32_FLOAT).
    """
    r = flush_denormals(np.asarray(ref, F32))
    if float_depth(fmt):
        return r
    with np.errstate(invalid="ignore"):
        r = np.where(r < F32(1), r, F32(1)).astype(F32)  # minps(r, 1)
        return np.where(r > F32(0), r, F32(0)).astype(F32)  # maxps(r, 0)


def compare_mask(func: int, ref: np.ndarray, texel: np.ndarray) -> np.ndarray:
    """``ref FUNC texel`` per sample (bool), denormals compared as zero (DAZ).

    Ordered (false on NaN) for every function but NOTEQUAL, which is
    unordered (``lp_build_sample_comparefunc``).
    """
    p = flush_denormals(ref)
    t = flush_denormals(texel)
    with np.errstate(invalid="ignore"):
        if func == NEVER:
            return np.zeros(np.broadcast(p, t).shape, bool)
        if func == ALWAYS:
            return np.ones(np.broadcast(p, t).shape, bool)
        op = {LESS: np.less, EQUAL: np.equal, LEQUAL: np.less_equal, GREATER: np.greater,
              NOTEQUAL: np.not_equal, GEQUAL: np.greater_equal}[func]
        return op(p, t)


def masklerp(w: np.ndarray, m0: np.ndarray, m1: np.ndarray) -> np.ndarray:
    """``lp_build_masklerp``: ``fl((m0 ? fl(1 - w) : 0) + (m1 ? w : 0))`` in float32."""
    w = np.asarray(w, F32)
    w2 = (F32(1) - w).astype(F32)
    return flush_denormals((np.where(m0, w2, F32(0)) + np.where(m1, w, F32(0))).astype(F32))


def compare_nearest(texel: np.ndarray, compare) -> np.ndarray:
    """NEAREST: (M, 4) fetched texels (border applied) -> (M, 4) 1.0 / 0.0."""
    func, ref = compare
    m = compare_mask(func, ref, texel[:, 0])
    return np.repeat(m.astype(F32)[:, None], 4, axis=1)


def filter_compared(vals: dict, weights: list, compare, lerp) -> np.ndarray:
    """LINEAR: compare each corner, masklerp along x, ``lerp`` along y and z.

    Parameters
    ----------
    vals : dict
        Corner tuple (x bit first) -> (M, 4) fetched texels, border applied.
    weights : list of numpy.ndarray
        (M, 1) float32 weight per axis, x first.
    compare : tuple
        (func, (M,) clamped references).
    lerp : callable
        ``lerp(w, a, b)``, the sampler's float lerp (``fma``, DAZ).
    """
    func, ref = compare
    d = len(weights)
    masks = {k: compare_mask(func, ref, v[:, 0]) for k, v in vals.items()}
    w0 = weights[0][:, 0]
    red = {}
    for k, m1 in masks.items():
        if k[0] == 0:
            red[k[1:]] = masklerp(w0, m1, masks[(1,) + k[1:]])
    for k in range(1, d):
        nv = {}
        for bits, a in red.items():
            if bits[0] == 0:
                nv[bits[1:]] = lerp(weights[k][:, 0], a, red[(1,) + bits[1:]]).astype(F32)
        red = nv
    return np.repeat(red[()][:, None], 4, axis=1).astype(F32)


def depth_swizzle(depth_mode, glsl130: bool = True) -> tuple:
    """The format swizzle of DEPTH_TEXTURE_MODE (GL enums or names), as four GL swizzle enums.

    ``glsl130=False`` is for fixed function / old-style shadow lookups,
    where ALPHA gives (0, 0, 0, X); GLSL 1.30+ shaders get (X, X, X, X).
    """
    m = _DEPTH_MODES.get(depth_mode, depth_mode) if isinstance(depth_mode, str) else int(depth_mode)
    if m == _LUMINANCE:
        return (_RED, _RED, _RED, _ONE)
    if m == _INTENSITY:
        return (_RED, _RED, _RED, _RED)
    if m == _ALPHA:
        return (_RED, _RED, _RED, _RED) if glsl130 else (_ZERO, _ZERO, _ZERO, _RED)
    if m == _RED:
        return (_RED, _ZERO, _ZERO, _ONE)
    raise ValueError(f"depth_swizzle: bad DEPTH_TEXTURE_MODE {depth_mode!r}")


def compose_swizzle(user, fmt_swz) -> tuple:
    """``swizzle_swizzle``: user swizzle term R/G/B/A picks the format swizzle's term."""
    pick = {_RED: 0, _GREEN: 1, _BLUE: 2, _ALPHA: 3}
    if user is None:
        return tuple(fmt_swz)
    return tuple(fmt_swz[pick[int(s)]] if int(s) in pick else int(s) for s in user)


def effective_swizzle(fmt, swizzle, depth_mode=None):
    """The swizzle sample_nd applies last: the user's, composed over the depth mode for depth.

    ``depth_mode`` may be a GL enum / name (default LUMINANCE, the
    compatibility profile's) or an already resolved 4-tuple of swizzle enums
    (e.g. ``depth_swizzle(GL_ALPHA, glsl130=False)``).
    """
    if not is_depth(fmt):
        return swizzle
    if depth_mode is None:
        depth_mode = _LUMINANCE
    fs = tuple(depth_mode) if isinstance(depth_mode, (tuple, list)) else depth_swizzle(depth_mode)
    return compose_swizzle(swizzle, fs)


def stencil_texels(fmt, stored: np.ndarray) -> np.ndarray:
    """(..., 4) uint32 stencil of a DEPTH_STENCIL texture (DEPTH_STENCIL_TEXTURE_MODE = STENCIL_INDEX).

    llvmpipe samples the stencil-only view (``util_format_stencil_only``,
    X24S8_UINT / X32_S8X24_UINT) through an unsigned integer sampler: (S, S,
    S, S) before the depth mode's swizzle.
    """
    s = np.asarray(stored)[..., 1].astype(np.uint32)
    return np.repeat(s[..., None], 4, axis=-1)


@dataclass(frozen=True)
class _StencilView:
    """The stencil-only view as sample_nd sees it: one exact float channel, rebased as I."""

    pipe: str = "S8_UINT"
    kind: str = "float"
    channel_names: tuple = ("I",)
    bits: tuple = (32,)
    is_integer: bool = False  # filtered as float: every stencil value is exact in float32


#: GL filter enums allowed on a stencil view (others make the texture incomplete)
_NEAREST_FILTERS = (0x2600, 0x2700)  # NEAREST, NEAREST_MIPMAP_NEAREST


def sample_stencil(levels, fmt, params: dict, coords, lod, *, target: str = "2D", groups=None,
                   depth_mode=None, border_color_i=(0, 0, 0, 0)) -> np.ndarray:
    """``textureLod`` on a ``usampler`` of a DEPTH_STENCIL texture in STENCIL_INDEX mode -> (N, 4) uint32.

    Measured (Mesa 22.3 llvmpipe, DEPTH24_STENCIL8 and DEPTH32F_STENCIL8):
    the stencil index comes back as (S, S, S, 1) under the default
    LUMINANCE depth mode -- DEPTH_TEXTURE_MODE and TEXTURE_SWIZZLE compose
    as for depth; COMPARE_MODE is ignored (``st_convert_sampler`` sets no
    compare when stencil sampling); a min filter other than NEAREST /
    NEAREST_MIPMAP_NEAREST or a mag filter other than NEAREST makes the
    texture incomplete, which an unsigned sampler returns as (0, 0, 0,
    0x3F800000) (the bits of float 1.0); the integer border colour is
    clamped to 255 (``lp_build_clamp_border_color``, 8-bit uint).

    Parameters
    ----------
    levels, coords, lod, target, groups
        As :func:`.sample_nd.sample_nd` (stored DEPTH_STENCIL texels).
    params : dict
        Sampler state (sample_nd's keys); ``border_color`` is ignored,
        ``border_color_i`` (GL_TEXTURE_BORDER_COLOR set with
        glTexParameterIiv) is used instead.
    depth_mode : optional
        DEPTH_TEXTURE_MODE (default LUMINANCE).
    """
    from .sample_nd import sample_nd  # sample_nd imports this module

    n = len(coords)
    d = dict(params)
    filt = [ENUMS.get(d.get(k), d.get(k)) for k in ("min_filter", "mag_filter")]
    minf = 0x2702 if filt[0] is None else filt[0]
    magf = 0x2601 if filt[1] is None else filt[1]
    if minf not in _NEAREST_FILTERS or magf != 0x2600:
        out = np.zeros((n, 4), np.uint32)
        out[:, 3] = 0x3F800000
        return out
    b = np.asarray(border_color_i, np.int64).reshape(4) & 0xFFFFFFFF  # the GL ints as uint
    d["border_color"] = tuple(float(min(int(v), 255)) for v in b)
    user = d.pop("swizzle", None)
    fs = depth_swizzle(_LUMINANCE if depth_mode is None else depth_mode) \
        if not isinstance(depth_mode, (tuple, list)) else tuple(depth_mode)
    d["swizzle"] = compose_swizzle(user, fs)
    stencil = [np.asarray(lv)[..., 1:2].astype(F32) for lv in levels]
    res = sample_nd(stencil, _StencilView(), d, coords, lod, target=target, groups=groups)
    return res.astype(np.uint32)
