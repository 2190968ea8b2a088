"""The sampler specialised from its state: one plan per (target, format, state), not per sample.

:func:`plan_for` looks at the state once (and caches the answer, so a
state that does not change is not looked at again) and decides which
stages a sample goes through, as llvmpipe's JIT decides which code to emit
(``lp_build_sample_soa_code``):

* ``lod``: ``"none"`` when the min filter has no mipmaps and equals the
  mag filter -- no derivatives, no log2, the base level is sampled
  (llvmpipe emits no LOD code then either: ``lp_build_sample_soa`` only
  computes a LOD for ``min_img_filter != mag_img_filter`` or a mip filter);
  otherwise ``"explicit"`` / ``"implicit"`` by the call;
* ``path``: llvmpipe's 8-bit AoS path or its float path (as
  :func:`.sample2d.uses_aos` / :func:`.sample_nd.uses_aos_nd` decide);
* ``convert``: ``None`` when the stored texels are already what the path
  filters (RGBA8 on the 8-bit path), else the conversion applied -- to the
  levels a call samples only;
* ``border``: whether the border colour can be reached (CLAMP_TO_BORDER, or
  CLAMP with a LINEAR filter);
* ``swizzle``: ``None`` for the identity.

:meth:`SamplerPlan.sample` then runs only those stages: the RGBA8 2D
plans go through :mod:`.sample2d`'s packed fast path, every other plan
through :func:`.sample_nd.sample_nd`.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .sample2d import sample_2d, sample_2d_implicit
from .sample_nd import sample_nd, uses_aos_nd
from .state import CLAMP, CLAMP_TO_BORDER, LINEAR, REPEAT, SamplerParams, image_filter, mip_filter

F32 = np.float32

__all__ = ["SamplerPlan", "plan_for"]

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
    lod : {'none', 'per-sample'}
        ``'none'``: no LOD stage at all (whatever the call asks for).
    path : {'aos8', 'float'}
        The path an explicit-LOD call takes (implicit-LOD calls on the
        8-bit formats may take the 8-bit path with differing filters too,
        deciding per quad).
    convert : str or None
    border : bool
    fast_2d : bool
        RGBA8 2D: :mod:`.sample2d`'s packed path.
    """

    target: str
    fmt: object
    params: SamplerParams
    wrap_r: int
    swizzle: tuple | None
    lod: str
    path: str
    convert: str | None
    border: bool
    fast_2d: bool

    def stages(self) -> list[str]:
        """The stages a sample goes through, in order, for reports and teaching."""
        out = []
        if self.lod != "none":
            out.append("lod")
        out.append("texel fetch (" + ("8-bit" if self.path == "aos8" else "float") + ")")
        if self.convert:
            out.append("convert " + self.convert)
        if self.border:
            out.append("border colour")
        f = image_filter(self.params.min_filter), image_filter(self.params.mag_filter)
        out.append("filter " + "/".join("LINEAR" if x == LINEAR else "NEAREST" for x in f))
        if mip_filter(self.params.min_filter) == LINEAR:
            out.append("mip blend")
        if self.swizzle:
            out.append("swizzle")
        return out

    def _nd_params(self):
        if self.wrap_r == REPEAT and self.swizzle is None:
            return self.params
        return {**_as_dict(self.params), "wrap_r": self.wrap_r, "swizzle": self.swizzle}

    def sample(self, levels, coords, lod=None, *, width: int | None = None, groups=None) -> np.ndarray:
        """Sample ``levels`` at ``coords`` (N, k) float32 -> (N, 4) float32.

        Parameters
        ----------
        levels : list of numpy.ndarray
            Stored texels per level (see :func:`.sample_nd.sample_nd`).
        coords : numpy.ndarray
        lod : numpy.ndarray, optional
            Explicit LODs (``textureLod``); ignored when the plan has no LOD stage.
        width : int, optional
            For ``texture()`` (implicit LOD): the width of the fragment grid
            the samples fill row by row (whole rows of 2x2 quads). Only the
            2D RGBA8 plans model it so far.
        groups : numpy.ndarray, optional
            SIMD-vector ids for explicit-LOD calls (:func:`.sample2d.fragment_groups`).
        """
        n = len(coords)
        if self.lod == "none":
            # one level, one filter: no LOD is computed (the level-0 LOD
            # selects the base level and the mag filter, which is the min filter)
            lod, width = np.zeros(n, F32), None
        if width is not None:
            if not self.fast_2d:
                raise NotImplementedError("plan.sample: implicit LOD is modelled for 2D RGBA8 only so far")
            return sample_2d_implicit(levels, self.params, coords, width=width)
        if lod is None:
            raise ValueError("plan.sample: an explicit LOD (lod=) or a fragment grid (width=) is needed")
        if self.fast_2d:
            return sample_2d(levels, self.params, coords, lod, groups=groups)
        return sample_nd(levels, self.fmt, self._nd_params(), coords, lod, target=self.target, groups=groups)


def _as_dict(params: SamplerParams) -> dict:
    return {k: getattr(params, k) for k in params.__dataclass_fields__}


@lru_cache(maxsize=256)
def _plan(target, fmt, params, wrap_r, swizzle):
    from .sample_nd import TARGET_DIMS

    d, _ = TARGET_DIMS[target]
    wraps = [params.wrap_s, params.wrap_t, wrap_r][:d]
    if target == "CUBE":
        wraps = []  # faces are clamped to the edge (seamless filtering off)
    minf, magf = image_filter(params.min_filter), image_filter(params.mag_filter)
    no_lod = mip_filter(params.min_filter) is None and minf == magf or target == "RECT"
    aos = uses_aos_nd(fmt, params, wraps)
    linear = LINEAR in (minf, magf)
    border = any(w == CLAMP_TO_BORDER or (w == CLAMP and linear) for w in wraps)
    rgba8 = fmt.pipe == _RGBA8_PIPE
    if aos:
        convert = None if rgba8 else "to 8-bit codes"
    else:
        convert = "to float"
    fast = target == "2D" and rgba8 and swizzle is None
    return SamplerPlan(target, fmt, params, wrap_r, swizzle, "none" if no_lod else "per-sample",
                       "aos8" if aos else "float", convert, border, fast)


def plan_for(target: str, fmt, params, *, wrap_r: int = REPEAT, swizzle=None) -> SamplerPlan:
    """The (cached) plan for sampling a ``target`` texture of ``fmt`` with ``params``.

    Parameters
    ----------
    target : str
    fmt : pygl_soft.formats.internal.InternalFormat
    params : SamplerParams or dict
    wrap_r : int
    swizzle : sequence of 4 GL enums, optional
        TEXTURE_SWIZZLE_RGBA; the identity is the same as ``None``.
    """
    if isinstance(params, dict):
        params = SamplerParams.from_dict(params)
    sw = None if swizzle is None or tuple(int(s) for s in swizzle) == _IDENTITY_SWIZZLE else tuple(
        int(s) for s in swizzle)
    return _plan(target, fmt, params, int(wrap_r), sw)

