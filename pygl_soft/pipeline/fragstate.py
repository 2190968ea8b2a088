"""Per-fragment fixed-function state: texture combiners, fog, alpha test, blending, colour mask.

Plain data with GL's initial values, kept on the context as
``ctx.ff.fragment`` (:func:`fragment_state` creates it on first use). The
entry points in ``core/state_calls.py`` (combiners), ``core/fog_calls.py``
and ``core/blend_calls.py`` validate and write it; :mod:`.texenv`,
:mod:`.fog` and :mod:`.blend` read it at draw time.
"""
from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Combine", "FogState", "BlendState", "FragmentState", "fragment_state"]

GL_MODULATE, GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT = 0x2100, 0x1702, 0x8578, 0x8576
GL_SRC_COLOR, GL_SRC_ALPHA = 0x0300, 0x0302


@dataclass
class Combine:
    """One unit's GL_COMBINE state (``default_combine_state``, ``main/texstate.c``).

    Four terms each: the fourth is NV_texture_env_combine4's (llvmpipe
    exposes it).
    """

    mode_rgb: int = GL_MODULATE
    mode_a: int = GL_MODULATE
    source_rgb: list = field(default_factory=lambda: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_CONSTANT])
    source_a: list = field(default_factory=lambda: [GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT, GL_CONSTANT])
    operand_rgb: list = field(default_factory=lambda: [GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA, GL_SRC_ALPHA])
    operand_a: list = field(default_factory=lambda: [GL_SRC_ALPHA] * 4)
    #: log2 of GL_RGB_SCALE / GL_ALPHA_SCALE (0, 1, 2)
    shift_rgb: int = 0
    shift_a: int = 0


@dataclass
class FogState:
    """glFog state (``main/fog.c`` initial values)."""

    mode: int = 0x0800  # GL_EXP
    density: float = 1.0
    start: float = 0.0
    end: float = 1.0
    #: clamped colour (what the fixed-function path uses) and the colour as given
    color: tuple = (0.0, 0.0, 0.0, 0.0)
    color_unclamped: tuple = (0.0, 0.0, 0.0, 0.0)
    index: float = 0.0
    coord_src: int = 0x8452  # GL_FRAGMENT_DEPTH
    distance_mode: int = 0x855C  # GL_EYE_PLANE_ABSOLUTE_NV
    #: glHint(GL_FOG_HINT)
    hint: int = 0x1100  # GL_DONT_CARE
    #: the current fog coordinate (glFogCoord)
    coord: float = 0.0


@dataclass
class BlendState:
    """Alpha test, blending and colour mask (``main/blend.c`` initial values)."""

    alpha_func: int = 0x0207  # GL_ALWAYS
    alpha_ref: float = 0.0
    src_rgb: int = 1  # GL_ONE
    dst_rgb: int = 0  # GL_ZERO
    src_a: int = 1
    dst_a: int = 0
    eq_rgb: int = 0x8006  # GL_FUNC_ADD
    eq_a: int = 0x8006
    #: clamped colour and the colour as given
    color: tuple = (0.0, 0.0, 0.0, 0.0)
    color_unclamped: tuple = (0.0, 0.0, 0.0, 0.0)
    color_mask: tuple = (True, True, True, True)


class FragmentState:
    """Everything past texture sampling that a draw reads.

    Parameters
    ----------
    units : int
        Fixed-function texture units (GL_MAX_TEXTURE_COORDS).
    """

    def __init__(self, units: int):
        self.combine = [Combine() for _ in range(units)]
        self.fog = FogState()
        self.blend = BlendState()
        #: glTexEnv(GL_POINT_SPRITE, GL_COORD_REPLACE) per unit, a bit mask
        self.coord_replace = 0
        #: glHint target -> mode (GL_DONT_CARE when absent)
        self.hints: dict = {}
        #: the current secondary colour (glSecondaryColor), alpha always 1 here
        self.secondary = (0.0, 0.0, 0.0, 1.0)
        #: per-vertex values given inside glBegin/glEnd: (vertex index, value), in call order;
        #: ``begin_values`` holds what was current when the first one came
        self.vertex_events: dict = {"fog": [], "secondary": []}
        self.begin_values: dict = {}


def fragment_state(ctx) -> FragmentState:
    """The context's :class:`FragmentState` (created with GL's initial values on first use)."""
    fs = getattr(ctx.ff, "fragment", None)
    if fs is None:
        from .state import MAX_TEXTURE_COORDS

        fs = FragmentState(MAX_TEXTURE_COORDS)
        ctx.ff.fragment = fs
    return fs
