"""The sampler specialised from its state: one plan per (target, format, state), not per sample.

This is the sampler's one entry point. :func:`plan_for` looks at the state
once (and caches the answer, so a state that does not change is not looked
at again) and decides which stages a sample goes through, as llvmpipe's
JIT decides which code to emit (``lp_build_sample_soa_code``):

* ``lod``: ``"none"`` when the min filter has no mipmaps and equals the
  mag filter -- no derivatives, no log2, the base level is sampled
  (llvmpipe emits no LOD code then either: ``lp_build_sample_soa`` only
  computes a LOD for ``min_img_filter != mag_img_filter`` or a mip filter);
  otherwise the LOD comes from the call (explicit, derivatives, gradients,
  bias);
* ``path``: llvmpipe's 8-bit AoS path or its float path (as
  :func:`.sample_nd.uses_aos_nd` decides), or the integer path;
* ``convert``: ``None`` when the stored texels are already what the path
  filters (RGBA8 on the 8-bit path), else the conversion applied -- to the
  levels a call samples only;
* ``border``, ``seamless``, ``compare``, ``swizzle``, ``aniso``: present
  only when the state uses them.

:meth:`SamplerPlan.sample` runs ``texture`` / ``textureLod`` /
``textureGrad`` / biased lookups, :meth:`SamplerPlan.fetch` ``texelFetch``
and :meth:`SamplerPlan.size` ``textureSize``; each routes to the module
that models exactly that state (:mod:`.sample2d`'s packed RGBA8 path,
:mod:`.sample_nd`, :mod:`.derivs`, :mod:`.cube`, :mod:`.aniso`,
:mod:`.fetch`, :mod:`.shadow`), or to :mod:`.spec` under the ``spec``
profile.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .state import CLAMP, CLAMP_TO_BORDER, CLAMP_TO_EDGE, LINEAR, REPEAT, SamplerParams, image_filter, mip_filter

F32 = np.float32


def c_order(a: np.ndarray) -> np.ndarray:
    """``np.ascontiguousarray`` of a 2-D array, column by column (numpy's own copy of a transposed
    array with a short row is an order of magnitude slower)."""
    a = np.asarray(a)
    if a.flags.c_contiguous or a.ndim != 2:
        return np.ascontiguousarray(a)
    return np.stack([a[:, k] for k in range(a.shape[1])], axis=1)

__all__ = ["SamplerPlan", "plan_for", "linear_twin", "PROFILES"]

PROFILES = ("llvmpipe", "spec")
_IDENTITY_SWIZZLE = (0x1903, 0x1904, 0x1905, 0x1906)
_RGBA8_PIPE = "R8G8B8A8_UNORM"


@dataclass(frozen=True)
class SamplerPlan:
    """What sampling one texture with one state involves (see the module docstring).

    Attributes
    ----------
    target : str
        '1D', '2D', '3D', '1D_ARRAY', '2D_ARRAY', 'RECT' or 'CUBE'.
    fmt : InternalFormat
    params : SamplerParams
    wrap_r : int
    swizzle : tuple of 4 int or None
    compare_func : int or None
        The COMPARE_FUNC when COMPARE_MODE is COMPARE_REF_TO_TEXTURE.
    depth_mode : int or None
        DEPTH_TEXTURE_MODE of a depth texture (None: the default).
    seamless : bool
        Seamless cube filtering (the context's enable OR the texture's flag).
    max_anisotropy : float
    profile : {'llvmpipe', 'spec'}
    lod : {'none', 'per-sample'}
        ``'none'``: no LOD stage at all (whatever the call asks for).
    path : {'aos8', 'float', 'integer'}
        The path an explicit-LOD call takes.
    convert : str or None
    border : bool
    fast_2d : bool
        RGBA8 2D, no swizzle, isotropic: :mod:`.sample2d`'s packed path.
    """

    target: str
    fmt: object
    params: SamplerParams
    wrap_r: int
    swizzle: tuple | None
    compare_func: int | None
    depth_mode: int | None
    seamless: bool
    max_anisotropy: float
    profile: str
    lod: str
    path: str
    convert: str | None
    border: bool
    fast_2d: bool

    def quad_local(self, unit_bias: float = 0.0) -> bool:
        """Whether ``texture()`` (:meth:`sample` with an implicit LOD) gives each 2x2 quad what the quad alone gives.

        True on the paths that decide per quad or per sample: no LOD stage
        with one 2D RGBA8 filter (:func:`.sample2d.sample_2d`, no vector), or
        the 8-bit ``texture()`` path with REPEAT / CLAMP_TO_EDGE wraps
        (:func:`.sample2d.sample_2d_implicit`: a LOD per quad, the min / mag
        choice per quad). The float path decides min / mag per 8-wide
        vector, so there a quad's neighbours matter (False).
        """
        if self.profile != "llvmpipe" or not self.fast_2d or self.compare_func is not None or self.aniso:
            return False
        if self.lod == "none":
            return True
        simple = (REPEAT, CLAMP_TO_EDGE)
        return unit_bias == 0.0 and self.params.wrap_s in simple and self.params.wrap_t in simple

    def stages(self) -> list[str]:
        """The stages a sample goes through, in order, for reports and teaching."""
        out = []
        if self.lod != "none":
            out.append("lod")
        out.append("texel fetch (" + {"aos8": "8-bit", "float": "float", "integer": "integer"}[self.path] + ")")
        if self.convert:
            out.append("convert " + self.convert)
        if self.border:
            out.append("border colour")
        if self.seamless:
            out.append("seamless cube edges")
        if self.compare_func is not None:
            out.append("depth compare")
        if self.aniso:
            out.append("anisotropic filter")
        else:
            f = image_filter(self.params.min_filter), image_filter(self.params.mag_filter)
            out.append("filter " + "/".join("LINEAR" if x == LINEAR else "NEAREST" for x in f))
            if mip_filter(self.params.min_filter) == LINEAR:
                out.append("mip blend")
        if self.swizzle:
            out.append("swizzle")
        return out

    @property
    def aniso(self) -> bool:
        """Anisotropic filtering in use (gallium keeps max_anisotropy as an integer: 1 <= a < 2 is off)."""
        return self.max_anisotropy >= 2.0 and self.target not in ("1D", "1D_ARRAY", "RECT")

    def _dict(self, **extra):
        d = {k: getattr(self.params, k) for k in self.params.__dataclass_fields__}
        d.update(wrap_r=self.wrap_r, swizzle=self.swizzle, **extra)
        return d

    def _compare(self, refs, n):
        if self.compare_func is None:
            return None
        if refs is None:
            raise ValueError("plan.sample: a shadow sampler needs reference values (refs=)")
        return self.compare_func, np.broadcast_to(np.asarray(refs, F32), (n,))

    def sample(self, levels, coords, lod=None, *, width: int | None = None, bias=None, grads=None,
               refs=None, offsets=None, unit_bias: float = 0.0, groups=None, packed: bool = False) -> np.ndarray:
        """Sample ``levels`` at ``coords`` -> (N, 4) float32 (int32 / uint32 for integer formats).

        Parameters
        ----------
        levels : list of numpy.ndarray
            Stored texels per level (see :func:`.sample_nd.sample_nd`); an
            empty list is an incomplete texture.
        coords : numpy.ndarray
            (N, k) float32 coordinates (a direction for cube maps).
        lod : numpy.ndarray, optional
            Explicit LODs (``textureLod``). Without ``lod`` and ``grads`` the
            LOD comes from the fragment grid's 2x2 quads (``texture()``).
        width : int, optional
            Width of the fragment grid the samples fill row by row (default
            256, the probe's); implicit derivatives need whole rows of quads.
        bias : numpy.ndarray, optional
            Shader bias (``texture(s, P, bias)``).
        grads : tuple of numpy.ndarray, optional
            ``(dPdx, dPdy)`` (``textureGrad``).
        refs : numpy.ndarray, optional
            Depth reference values of a shadow sampler.
        offsets : sequence of int, optional
            Texel offsets (``textureOffset`` / ``textureLodOffset``).
        unit_bias : float
            The texture unit's GL_TEXTURE_LOD_BIAS.
        groups : numpy.ndarray, optional
            SIMD-vector ids (default: those of the fragment grid).
        packed : bool
            Where the 8-bit quad-plane path serves ``texture()``, return its
            (N,) uint64 unorm8 codes in 16-bit lanes instead of floats
            (:func:`.sample2d.sample_2d_implicit`); the caller checks the dtype.
        """
        n = len(coords)
        width = 256 if width is None else width
        # texture() on the 2-D fast path reads the coordinates by column (either memory order of an
        # (N, 2) array serves it); every other path reads them by row
        if not (self.profile != "spec" and self.fast_2d and self.lod != "none" and lod is None and bias is None
                and grads is None and offsets is None and self.compare_func is None and not self.aniso
                and unit_bias == 0.0):
            coords = c_order(coords)
        if self.profile == "spec":
            return self._sample_spec(levels, coords, lod, width, bias, grads, refs, offsets, unit_bias)
        if not levels:
            # an incomplete texture samples (0, 0, 0, 1); through an
            # isampler / usampler the same bits, (0, 0, 0, 0x3F800000) (measured)
            from .fetch import fetch_dtype
            from .sample_nd import incomplete_result
            out = incomplete_result(n)
            return out.view(fetch_dtype(self.fmt)) if self.path == "integer" else out
        if self.lod == "none" and not self.aniso:
            # one level, one filter: no LOD is computed
            lod, bias, grads, unit_bias = np.zeros(n, F32), None, None, 0.0
            if self.fast_2d and offsets is None and self.compare_func is None:
                # min filter == mag filter: no per-vector decision, no SIMD groups
                from .sample2d import sample_2d
                return sample_2d(levels, self.params, coords, F32(0))
        compare = self._compare(refs, n)
        implicit = lod is None
        simple = offsets is None and compare is None and not self.aniso and unit_bias == 0.0
        if self.fast_2d and simple and bias is None and grads is None and implicit:
            from .sample2d import sample_2d_implicit
            return sample_2d_implicit(levels, self.params, coords, width=width, packed=packed)
        if groups is None:
            from .sample2d import fragment_groups
            groups = fragment_groups(np.arange(n), width)
        if self.path == "integer":
            from .fetch import sample_integer
            if implicit:
                raise NotImplementedError("plan.sample: texture() on integer textures needs an explicit LOD so far")
            return sample_integer(levels, self.fmt, self._dict(), coords, lod, target=self.target, groups=groups,
                                  offsets=offsets)
        if self.target == "CUBE" and not implicit and bias is None and unit_bias:
            raise NotImplementedError("plan.sample: cube-map textureLod with a unit LOD bias is not modelled")
        if self.target == "CUBE" and (implicit or bias is not None):
            from .cube import sample_cube_implicit
            ddx, ddy = (None, None) if grads is None else grads
            return sample_cube_implicit(levels, self.fmt, self._dict(), coords, width=width, seamless=self.seamless,
                                        groups=groups, ddx=ddx, ddy=ddy, bias=bias, compare=compare,
                                        depth_mode=self.depth_mode)
        if self.fast_2d and simple and bias is None and grads is None:
            from .sample2d import sample_2d
            return sample_2d(levels, self.params, coords, lod, groups=groups)
        if self.target not in ("CUBE", "RECT") and (implicit or bias is not None or unit_bias or self.aniso):
            if offsets is not None:
                raise NotImplementedError("plan.sample: offsets with implicit LOD / bias / anisotropy not modelled")
            from .derivs import sample_nd_implicit
            return sample_nd_implicit(levels, self.fmt, self._dict(max_anisotropy=self.max_anisotropy), coords,
                                      target=self.target, bias=bias, grads=grads, lod=lod, unit_bias=unit_bias,
                                      groups=groups, width=width, compare=compare, depth_mode=self.depth_mode)
        from .sample_nd import sample_nd
        return sample_nd(levels, self.fmt, self._dict(), coords, 0.0 if lod is None else lod, target=self.target,
                         groups=groups, seamless=self.seamless, compare=compare, depth_mode=self.depth_mode,
                         offsets=offsets)

    def _sample_spec(self, levels, coords, lod, width, bias, grads, refs, offsets, unit_bias):
        """The same lookup by the GL 4.6 formulas in float64 (:mod:`.spec`)."""
        from .spec import entry as S

        p = self._dict()
        compare = self._compare(refs, len(coords))
        extras = dict(offsets=offsets, compare=compare, depth_mode=self.depth_mode)
        implicit = lod is None or bias is not None or grads is not None
        if implicit and self.max_anisotropy > 1.0 and self.target != "CUBE":
            if any(v is not None for v in extras.values()):
                raise NotImplementedError("spec profile: anisotropy with offsets / compare / depth mode")
            return S.sample_aniso(levels, self.fmt, p, coords, self.max_anisotropy, width=width, target=self.target,
                                  grads=grads, bias=bias)
        if grads is not None:
            return S.sample_grad(levels, self.fmt, p, coords, grads[0], grads[1], self.target, offsets=offsets,
                                 compare=compare, seamless=self.seamless, unit_bias=unit_bias)
        if lod is None:
            return S.sample_implicit(levels, self.fmt, p, coords, width, self.target, bias=bias,
                                     seamless=self.seamless, unit_bias=unit_bias, **extras)
        return S.sample(levels, self.fmt, p, coords, lod, self.target, seamless=self.seamless, unit_bias=unit_bias,
                        **extras)

    def fetch(self, levels, coords, lod=0, *, offsets=None) -> np.ndarray:
        """``texelFetch`` / ``texelFetchOffset`` (:func:`.fetch.texel_fetch`; :mod:`.spec` under ``spec``)."""
        if self.profile == "spec":
            from .spec.entry import texel_fetch
        else:
            from .fetch import texel_fetch
        return texel_fetch(levels, self.fmt, coords, lod, target=self.target, base_level=self.params.base_level,
                           max_level=self.params.max_level, offsets=offsets, swizzle=self.swizzle)

    def size(self, levels, lod=0, *, groups=None) -> np.ndarray:
        """``textureSize`` (:func:`.fetch.texture_size`; :mod:`.spec` under ``spec``)."""
        kw = dict(target=self.target, base_level=self.params.base_level, max_level=self.params.max_level)
        if self.profile == "spec":
            from .spec.entry import texture_size
            return texture_size(levels, lod, **kw)
        from .fetch import texture_size
        return texture_size(levels, lod, groups=groups, **kw)


@lru_cache(maxsize=512)
def _plan(target, fmt, params, wrap_r, swizzle, compare_func, depth_mode, seamless, max_anisotropy, profile):
    from .fetch import fetch_dtype
    from .sample_nd import TARGET_DIMS, uses_aos_nd

    d, _ = TARGET_DIMS[target]
    wraps = [params.wrap_s, params.wrap_t, wrap_r][:d]
    if target == "CUBE":
        wraps = []  # faces are clamped to the edge, or joined (seamless)
    minf, magf = image_filter(params.min_filter), image_filter(params.mag_filter)
    no_lod = (mip_filter(params.min_filter) is None and minf == magf) or target == "RECT"
    integer = np.dtype(fetch_dtype(fmt)).kind in "iu"
    aos = (not integer and uses_aos_nd(fmt, params, wraps) and compare_func is None
           and not (seamless and LINEAR in (minf, magf)) and max_anisotropy < 2.0)
    linear = LINEAR in (minf, magf)
    border = any(w == CLAMP_TO_BORDER or (w == CLAMP and linear) for w in wraps)
    rgba8 = fmt.pipe == _RGBA8_PIPE
    path = "integer" if integer else "aos8" if aos else "float"
    convert = {"integer": "to integers", "float": "to float"}.get(path, None if rgba8 else "to 8-bit codes")
    fast = target == "2D" and rgba8 and swizzle is None and max_anisotropy < 2.0
    return SamplerPlan(target, fmt, params, wrap_r, swizzle, compare_func, depth_mode, seamless and target == "CUBE",
                       max_anisotropy, profile, "none" if no_lod else "per-sample", path, convert, border, fast)


def linear_twin(fmt):
    """The linear (unorm) twin of an sRGB format: what GL_SKIP_DECODE_EXT samples.

    The sampler view then has the UNORM format (st_get_sampler_view_format),
    so an 8-bit sRGB texture can take the 8-bit AoS path.
    """
    from dataclasses import replace

    return replace(fmt, kind="unorm", pipe=fmt.pipe.replace("SRGB", "UNORM"))


def plan_for(target: str, fmt, params, *, wrap_r: int = REPEAT, swizzle=None, compare_func=None,
             depth_mode=None, seamless: bool = False, max_anisotropy: float = 1.0,
             profile: str = "llvmpipe", srgb_decode: bool = True) -> SamplerPlan:
    """The (cached) plan for sampling a ``target`` texture of ``fmt`` with ``params``.

    Parameters
    ----------
    target : str
    fmt : pygl_soft.formats.internal.InternalFormat
    params : SamplerParams or dict
    wrap_r : int
    swizzle : sequence of 4 GL enums, optional
        TEXTURE_SWIZZLE_RGBA; the identity is the same as ``None``.
    compare_func : int, optional
        COMPARE_FUNC when COMPARE_MODE is COMPARE_REF_TO_TEXTURE (a shadow sampler).
    depth_mode : int, optional
        DEPTH_TEXTURE_MODE.
    seamless : bool
        GL_TEXTURE_CUBE_MAP_SEAMLESS (context) OR the texture's own flag.
    max_anisotropy : float
    profile : {'llvmpipe', 'spec'}
    srgb_decode : bool
        False for GL_TEXTURE_SRGB_DECODE_EXT = GL_SKIP_DECODE_EXT: sRGB
        texels are sampled as their linear twin's (:func:`linear_twin`).
    """
    if not srgb_decode and fmt.kind == "srgb":
        fmt = linear_twin(fmt)
    if profile not in PROFILES:
        raise ValueError(f"plan_for: unknown profile {profile!r} (known: {', '.join(PROFILES)})")
    if isinstance(params, dict):
        params = SamplerParams.from_dict(params)
    sw = None if swizzle is None or tuple(int(s) for s in swizzle) == _IDENTITY_SWIZZLE else tuple(
        int(s) for s in swizzle)
    return _plan(target, fmt, params, int(wrap_r), sw, None if compare_func is None else int(compare_func),
                 None if depth_mode is None else int(depth_mode), bool(seamless), float(max_anisotropy), profile)
