"""The matrix stacks of a context (``src/mesa/main/matrix.c``).

Depths as Mesa 22.3 (``main/config.h``), measured with glGetIntegerv:
MODELVIEW and PROJECTION 32, TEXTURE 10, the ARB program matrices
(GL_MATRIX0_ARB .. GL_MATRIX7_ARB) 4. A push fails with GL_STACK_OVERFLOW
when ``depth + 1 >= max`` (so 31 pushes succeed on the modelview stack) and
a pop at depth 0 with GL_STACK_UNDERFLOW.
"""
from __future__ import annotations

from .matrices import DIRTY, Matrix

__all__ = ["MatrixStack", "MatrixStacks", "MODELVIEW_DEPTH", "PROJECTION_DEPTH", "TEXTURE_DEPTH",
           "PROGRAM_DEPTH", "PROGRAM_MATRICES", "TEXTURE_STACKS"]

MODELVIEW_DEPTH, PROJECTION_DEPTH, TEXTURE_DEPTH, PROGRAM_DEPTH = 32, 32, 10, 4
#: GL_MAX_PROGRAM_MATRICES_ARB
PROGRAM_MATRICES = 8
#: Mesa has MAX_TEXTURE_UNITS (32) texture matrix stacks; units past that
#: index past the array in Mesa (undefined); here they get stacks of their own.
TEXTURE_STACKS = 32


class MatrixStack:
    """One ``gl_matrix_stack``: matrices bottom first, the top last."""

    def __init__(self, max_depth: int):
        self.max_depth = max_depth
        self.stack = [Matrix()]

    @property
    def top(self) -> Matrix:
        """The current matrix."""
        return self.stack[-1]

    @property
    def depth(self) -> int:
        """What GL_*_STACK_DEPTH reports (1 when nothing is pushed)."""
        return len(self.stack)

    def can_push(self) -> bool:
        """``push_matrix``: fails when ``Depth + 1 >= MaxDepth``."""
        return len(self.stack) < self.max_depth

    def push(self) -> None:
        """``_math_matrix_push_copy``: the source is analysed first, then copied."""
        src = self.stack[-1]
        if src.flags & DIRTY:
            src.analyse()
        self.stack.append(src.copy())

    def pop(self) -> bool:
        """Pop; False (nothing changed) at depth 0."""
        if len(self.stack) == 1:
            return False
        self.stack.pop()
        return True


class MatrixStacks:
    """Every matrix stack of a context and the current matrix mode."""

    def __init__(self):
        self.modelview = MatrixStack(MODELVIEW_DEPTH)
        self.projection = MatrixStack(PROJECTION_DEPTH)
        self._texture: dict[int, MatrixStack] = {}
        self.program = [MatrixStack(PROGRAM_DEPTH) for _ in range(PROGRAM_MATRICES)]
        self.mode = 0x1700  # GL_MODELVIEW
        #: True once the modelview changed since the last state update (_NEW_MODELVIEW)
        self.modelview_changed = False
        #: True once a texture matrix changed since the last state update (_NEW_TEXTURE_MATRIX)
        self.texture_changed = False
        #: units whose texture matrix the vertex stage applies (Mesa's _TexMatEnabled)
        self.texmat_enabled: set = set()

    def texture(self, unit: int) -> MatrixStack:
        """The texture matrix stack of ``unit`` (created on first use)."""
        st = self._texture.get(unit)
        if st is None:
            st = self._texture[unit] = MatrixStack(TEXTURE_DEPTH)
        return st

    def texture_if_any(self, unit: int):
        """The texture stack of ``unit`` if it was ever touched, else None (identity)."""
        return self._texture.get(unit)
