"""The fixed-function state a context keeps for drawing (``ctx.ff``).

Plain data; the GL entry points (``core/*_calls.py``) validate and write it,
the drawing stages (:mod:`.draw`) read it.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .stacks import MatrixStacks

F32 = np.float32

__all__ = ["PipelineState", "TexEnv", "MAX_TEXTURE_COORDS", "MAX_TEXTURE_UNITS"]

#: GL_MAX_TEXTURE_COORDS and GL_MAX_TEXTURE_UNITS of Mesa 22.3 llvmpipe (measured: 8 and 8)
MAX_TEXTURE_COORDS = 8
MAX_TEXTURE_UNITS = 8

GL_MODULATE = 0x2100


@dataclass
class TexEnv:
    """One unit's GL_TEXTURE_ENV state (only what the implemented modes read)."""

    mode: int = GL_MODULATE
    color: tuple = (0.0, 0.0, 0.0, 0.0)


@dataclass
class Immediate:
    """glBegin/glEnd state: the primitive being built and its vertices."""

    mode: int | None = None
    positions: list = field(default_factory=list)
    colors: list = field(default_factory=list)
    texcoords: list = field(default_factory=list)  # one (units, 4) row per vertex


class PipelineState:
    """Everything the fixed-function draw reads, with GL's initial values.

    Parameters
    ----------
    width, height : int
        The default framebuffer's size (the initial viewport).
    """

    def __init__(self, width: int, height: int):
        self.matrices = MatrixStacks()
        #: glViewport as Mesa stores it (floats)
        self.viewport = (0.0, 0.0, float(width), float(height))
        #: glDepthRange, clamped to [0, 1]
        self.depth_range = (0.0, 1.0)
        #: current vertex attributes (GL 4.6 compatibility, section 10.2.2)
        self.color = np.array([1, 1, 1, 1], F32)
        self.texcoord = np.tile(np.array([0, 0, 0, 1], F32), (MAX_TEXTURE_COORDS, 1))
        self.immediate = Immediate()
        #: capabilities enabled with glEnable per texture unit: unit -> set of targets
        self.texture_enables: dict[int, set] = {}
        #: other glEnable capabilities
        self.enables: set = set()
        #: capabilities enabled by default (GL_DITHER, GL_MULTISAMPLE) that were disabled
        self.disabled_defaults: set = set()
        self.texenv = [TexEnv() for _ in range(MAX_TEXTURE_UNITS)]
        self.shade_model = 0x1D01  # GL_SMOOTH
        #: GL_TEXTURE_LOD_BIAS of glTexEnv(GL_TEXTURE_FILTER_CONTROL) per unit, as given
        self.unit_lod_bias: dict[int, float] = {}
        #: glDepthFunc / glDepthMask (the test itself is glEnable(GL_DEPTH_TEST))
        self.depth_func = 0x0201  # GL_LESS
        self.depth_mask = True
        #: glActiveTexture unit changes so far (each flags a texture-state update in Mesa)
        self.texture_state_events = 0
        #: what the last texture-state update saw (:mod:`.validate`): its signature and the
        #: units that had a complete texture then (Mesa's ``_Current``)
        self.texture_signature = None
        self.current_units: set = set()

    @property
    def inside_begin_end(self) -> bool:
        """True between glBegin and glEnd."""
        return self.immediate.mode is not None
