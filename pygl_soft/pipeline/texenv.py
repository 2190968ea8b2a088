"""Fixed-function texture environments (GL_TEXTURE_ENV_MODE), as Mesa's generated shader computes them.

Mesa turns each legacy mode into a combiner per texture base format
(``calculate_derived_texenv``, ``main/texstate.c``); the combiner ops are
float32, each operation rounded (``ff_fragment_shader.cpp``; the shared
notes measured 16 modes x 4,194,304 samples, 100%). With ``t`` the
texel, ``p`` the previous unit's colour (the primary colour for unit 0)
and ``C`` GL_TEXTURE_ENV_COLOR:

=========  ===========================  ==================================
mode       rgb                          alpha
=========  ===========================  ==================================
REPLACE    t  (ALPHA: p)                ta  (L, RGB-like: pa)
MODULATE   t*p  (ALPHA: p)              ta*pa  (L, RGB-like: pa)
DECAL      RGBA: t*ta + p*(1 - ta);     pa
           RGB-like: t; others: p
BLEND      C*t + p*(1 - t) (ALPHA: p)   ta*pa (L, RGB-like: pa;
                                        INTENSITY: Ca*ta + pa*(1 - ta))
ADD        sat(t + p)  (ALPHA: p)       ta*pa (L, RGB-like: pa;
                                        INTENSITY: sat(ta + pa))
=========  ===========================  ==================================

"RGB-like" is RGB, RG, RED and LUMINANCE; "others" in DECAL are ALPHA,
LUMINANCE, LUMINANCE_ALPHA and INTENSITY.
"""
from __future__ import annotations

import numpy as np

F32 = np.float32

__all__ = ["apply_env"]

GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD = 0x2100, 0x2101, 0x0BE2, 0x1E01, 0x0104
GL_ALPHA, GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA = 0x1906, 0x1907, 0x1908, 0x1909, 0x190A
GL_INTENSITY, GL_RED, GL_RG = 0x8049, 0x1903, 0x8227
_RGB_LIKE = (GL_RGB, GL_RG, GL_RED, GL_LUMINANCE)


def _interp(s0, s1, s2):
    """INTERPOLATE: ``s0*s2 + s1*(1 - s2)``, each operation rounded."""
    return ((s0 * s2).astype(F32) + (s1 * (F32(1) - s2).astype(F32)).astype(F32)).astype(F32)


def apply_env(mode: int, t: np.ndarray, p: np.ndarray, env_color=(0.0, 0.0, 0.0, 0.0),
              base_format: int = GL_RGBA) -> np.ndarray:
    """(N, 4) float32 colour after one unit's environment ``mode`` for a texture of ``base_format``."""
    t = np.asarray(t, F32)
    p = np.asarray(p, F32)
    C = np.asarray(env_color, F32)
    out = np.empty((t.shape[0], 4), F32)
    alpha_tex = base_format == GL_ALPHA
    rgb_like = base_format in _RGB_LIKE
    with np.errstate(all="ignore"):
        tr, ta, pr, pa = t[:, :3], t[:, 3], p[:, :3], p[:, 3]
        if mode == GL_REPLACE:
            out[:, :3] = pr if alpha_tex else tr
            out[:, 3] = pa if rgb_like else ta
        elif mode == GL_MODULATE:
            out[:, :3] = pr if alpha_tex else (tr * pr).astype(F32)
            out[:, 3] = pa if rgb_like else (ta * pa).astype(F32)
        elif mode == GL_DECAL:
            if base_format == GL_RGBA:
                out[:, :3] = _interp(tr, pr, ta[:, None])
            else:
                out[:, :3] = tr if base_format in (GL_RGB, GL_RG, GL_RED) else pr
            out[:, 3] = pa
        elif mode == GL_BLEND:
            out[:, :3] = pr if alpha_tex else _interp(C[:3], pr, tr)
            if rgb_like:
                out[:, 3] = pa
            elif base_format == GL_INTENSITY:
                out[:, 3] = _interp(C[3], pa, ta)
            else:
                out[:, 3] = (ta * pa).astype(F32)
        elif mode == GL_ADD:
            out[:, :3] = pr if alpha_tex else np.clip((tr + pr).astype(F32), F32(0), F32(1))
            if rgb_like:
                out[:, 3] = pa
            elif base_format == GL_INTENSITY:
                out[:, 3] = np.clip((ta + pa).astype(F32), F32(0), F32(1))
            else:
                out[:, 3] = (ta * pa).astype(F32)
        else:
            raise NotImplementedError(f"texture environment mode 0x{mode:04X} (GL_COMBINE) is not implemented yet")
    return out
