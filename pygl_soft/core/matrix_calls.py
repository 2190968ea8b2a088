"""Matrix entry points: glMatrixMode, glLoad/Mult*, glTranslate/Rotate/Scale, glFrustum/Ortho, push/pop.

Validation follows ``src/mesa/main/matrix.c`` (Mesa 22.3), the arithmetic
:mod:`pygl_soft.pipeline.matrices`. Measured on Mesa:

* glMatrixMode accepts MODELVIEW, PROJECTION, TEXTURE and GL_MATRIX0_ARB ..
  GL_MATRIX7_ARB; GL_TEXTURE0 + i (i < 8) is accepted *and ignored* (no
  error, the mode does not change); anything else is GL_INVALID_ENUM.
* glFrustum: GL_INVALID_VALUE if near <= 0, far <= 0, near == far,
  left == right or bottom == top (tested in double); glOrtho: if
  left == right, bottom == top or near == far.
* glLoadMatrix of a matrix bit-equal to the current one, and glMultMatrix
  of the bit-exact identity, change nothing (not even the flags).
* glRotate with angle 0 is a no-op.
"""
from __future__ import annotations

import numpy as np

from . import enums as E
from .entry import entry
from .errors import GLErrorSignal, invalid_enum, invalid_value
from . import queries
from ..pipeline import stacks as S
from ..pipeline.matrices import IDENTITY

__all__ = ["glMatrixMode", "glLoadIdentity", "glLoadMatrixf", "glLoadMatrixd", "glMultMatrixf", "glMultMatrixd",
           "glLoadTransposeMatrixf", "glLoadTransposeMatrixd", "glMultTransposeMatrixf", "glMultTransposeMatrixd",
           "glTranslatef", "glTranslated", "glRotatef", "glRotated", "glScalef", "glScaled", "glFrustum", "glOrtho",
           "glPushMatrix", "glPopMatrix",
           "GL_MATRIX0_ARB", "GL_CURRENT_MATRIX_ARB", "GL_CURRENT_MATRIX_STACK_DEPTH_ARB",
           "GL_TRANSPOSE_CURRENT_MATRIX_ARB", "GL_MAX_PROGRAM_MATRICES_ARB", "GL_MAX_PROGRAM_MATRIX_STACK_DEPTH_ARB"]

GL_MATRIX0_ARB = 0x88C0
GL_CURRENT_MATRIX_STACK_DEPTH_ARB = 0x8640
GL_CURRENT_MATRIX_ARB = 0x8641
GL_TRANSPOSE_CURRENT_MATRIX_ARB = 0x88B7
GL_MAX_PROGRAM_MATRICES_ARB = 0x862F
GL_MAX_PROGRAM_MATRIX_STACK_DEPTH_ARB = 0x862E

#: GL_MAX_TEXTURE_COORDS: glMatrixMode(GL_TEXTURE0 + i) is accepted (as a no-op) below this
_MAX_TEXTURE_COORDS = 8

F32 = np.float32


def stacks(ctx) -> S.MatrixStacks:
    """The context's matrix stacks."""
    return ctx.ff.matrices


def current_stack(ctx) -> S.MatrixStack:
    """The stack the matrix mode addresses (GL_TEXTURE: the active unit's)."""
    st = stacks(ctx)
    mode = st.mode
    if mode == E.GL_MODELVIEW:
        return st.modelview
    if mode == E.GL_PROJECTION:
        return st.projection
    if mode == E.GL_TEXTURE:
        return st.texture(ctx.active_unit)
    return st.program[mode - GL_MATRIX0_ARB]


def _changed(ctx, stack) -> None:
    """Mark the stack's state flag (``_NEW_MODELVIEW`` / ``_NEW_TEXTURE_MATRIX``)."""
    st = stacks(ctx)
    if stack is st.modelview:
        st.modelview_changed = True
    elif stack.max_depth == S.TEXTURE_DEPTH:
        st.texture_changed = True


def _matrix_arg(m, name: str) -> np.ndarray:
    """16 values in memory order (a 4x4 array is read row by row, as PyOpenGL passes it)."""
    a = np.asarray(m, dtype=np.float64).reshape(-1)
    if a.size < 16:
        raise ValueError(f"{name}: a matrix needs 16 values, got {a.size}")
    return a[:16].astype(F32)


def _transposed(m: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(m.reshape(4, 4).T).reshape(-1)


@entry()
def glMatrixMode(ctx, mode):
    """Select the matrix stack that later matrix calls act on."""
    mode = int(mode)
    st = stacks(ctx)
    if E.GL_TEXTURE0 <= mode < E.GL_TEXTURE0 + _MAX_TEXTURE_COORDS:
        return  # matrix.c: accepted but ignored (stack = NULL)
    if mode in (E.GL_MODELVIEW, E.GL_PROJECTION, E.GL_TEXTURE) or \
            GL_MATRIX0_ARB <= mode < GL_MATRIX0_ARB + S.PROGRAM_MATRICES:
        st.mode = mode
        return
    raise invalid_enum("glMatrixMode")


@entry()
def glLoadIdentity(ctx):
    """Replace the current matrix with the identity (its type flags survive, as in Mesa)."""
    stack = current_stack(ctx)
    stack.top.set_identity()
    _changed(ctx, stack)


def _load(ctx, m):
    stack = current_stack(ctx)
    if not np.array_equal(m.view(np.uint32), stack.top.m.view(np.uint32)):
        stack.top.loadf(m)
        _changed(ctx, stack)


def _mult(ctx, m):
    if np.array_equal(m.view(np.uint32), IDENTITY.view(np.uint32)):
        return
    stack = current_stack(ctx)
    stack.top.mul_floats(m)
    _changed(ctx, stack)


@entry()
def glLoadMatrixf(ctx, m):
    """Replace the current matrix with ``m`` (16 values, column-major)."""
    _load(ctx, _matrix_arg(m, "glLoadMatrixf"))


@entry()
def glLoadMatrixd(ctx, m):
    """As glLoadMatrixf; the doubles are cast to float first."""
    _load(ctx, _matrix_arg(m, "glLoadMatrixd"))


@entry()
def glMultMatrixf(ctx, m):
    """Multiply the current matrix by ``m`` on the right."""
    _mult(ctx, _matrix_arg(m, "glMultMatrixf"))


@entry()
def glMultMatrixd(ctx, m):
    """As glMultMatrixf; the doubles are cast to float first."""
    _mult(ctx, _matrix_arg(m, "glMultMatrixd"))


@entry()
def glLoadTransposeMatrixf(ctx, m):
    """glLoadMatrixf of the transpose of ``m`` (row-major input)."""
    _load(ctx, _transposed(_matrix_arg(m, "glLoadTransposeMatrixf")))


@entry()
def glLoadTransposeMatrixd(ctx, m):
    """glLoadMatrixd of the transpose of ``m``."""
    _load(ctx, _transposed(_matrix_arg(m, "glLoadTransposeMatrixd")))


@entry()
def glMultTransposeMatrixf(ctx, m):
    """glMultMatrixf of the transpose of ``m``."""
    _mult(ctx, _transposed(_matrix_arg(m, "glMultTransposeMatrixf")))


@entry()
def glMultTransposeMatrixd(ctx, m):
    """glMultMatrixd of the transpose of ``m``."""
    _mult(ctx, _transposed(_matrix_arg(m, "glMultTransposeMatrixd")))


def _translate(ctx, x, y, z):
    stack = current_stack(ctx)
    stack.top.translate(F32(x), F32(y), F32(z))
    _changed(ctx, stack)


@entry()
def glTranslatef(ctx, x, y, z):
    """Multiply the current matrix by a translation."""
    _translate(ctx, x, y, z)


@entry()
def glTranslated(ctx, x, y, z):
    """glTranslatef of the arguments cast to float."""
    _translate(ctx, x, y, z)


def _scale(ctx, x, y, z):
    stack = current_stack(ctx)
    stack.top.scale(F32(x), F32(y), F32(z))
    _changed(ctx, stack)


@entry()
def glScalef(ctx, x, y, z):
    """Multiply the current matrix by a scale."""
    _scale(ctx, x, y, z)


@entry()
def glScaled(ctx, x, y, z):
    """glScalef of the arguments cast to float."""
    _scale(ctx, x, y, z)


def _rotate(ctx, angle, x, y, z):
    angle = F32(angle)
    if angle == 0:
        return
    stack = current_stack(ctx)
    stack.top.rotate(angle, F32(x), F32(y), F32(z))
    _changed(ctx, stack)


@entry()
def glRotatef(ctx, angle, x, y, z):
    """Multiply the current matrix by a rotation of ``angle`` degrees about (x, y, z)."""
    _rotate(ctx, angle, x, y, z)


@entry()
def glRotated(ctx, angle, x, y, z):
    """glRotatef of the arguments cast to float."""
    _rotate(ctx, angle, x, y, z)


@entry()
def glFrustum(ctx, left, right, bottom, top, zNear, zFar):
    """Multiply the current matrix by a perspective projection."""
    l, r, b, t, n, f = (float(v) for v in (left, right, bottom, top, zNear, zFar))
    if n <= 0 or f <= 0 or n == f or l == r or t == b:
        raise invalid_value("glFrustum")
    stack = current_stack(ctx)
    stack.top.frustum(l, r, b, t, n, f)
    _changed(ctx, stack)


@entry()
def glOrtho(ctx, left, right, bottom, top, zNear, zFar):
    """Multiply the current matrix by an orthographic projection."""
    l, r, b, t, n, f = (float(v) for v in (left, right, bottom, top, zNear, zFar))
    if l == r or b == t or n == f:
        raise invalid_value("glOrtho")
    stack = current_stack(ctx)
    stack.top.ortho(l, r, b, t, n, f)
    _changed(ctx, stack)


@entry()
def glPushMatrix(ctx):
    """Push a copy of the current matrix (GL_STACK_OVERFLOW when full)."""
    stack = current_stack(ctx)
    if not stack.can_push():
        raise GLErrorSignal(E.GL_STACK_OVERFLOW, "glPushMatrix")
    stack.push()


@entry()
def glPopMatrix(ctx):
    """Pop the current stack (GL_STACK_UNDERFLOW at depth 1)."""
    stack = current_stack(ctx)
    popped = stack.top
    if not stack.pop():
        raise GLErrorSignal(E.GL_STACK_UNDERFLOW, "glPopMatrix")
    # pop_matrix: the state flag is set only when the matrix below differs (memcmp)
    if not popped.same_as(stack.top):
        _changed(ctx, stack)


# --------------------------------------------------------------------------
# Queries (get.c). Matrices come back in memory (column-major) order, the
# TRANSPOSE_ forms transposed.


class _MatrixElement:
    """A matrix element as glGet converts it (get.c ``TYPE_MATRIX``).

    Float and double queries see the float32 value, boolean queries
    ``value != 0``; integer queries see ``FLOAT_TO_INT`` (main/macros.h),
    ``(GLint)(2147483647.0 * x)``, not the rounding other float state gets:
    measured 1.0 -> 2147483647, 0.5 -> 1073741823, 2.0 -> -2147483648 (the
    x86 conversion of an out-of-range value), 1e-9 -> 2.
    """

    __slots__ = ("value",)

    def __init__(self, value):
        self.value = float(value)

    def __float__(self):
        return self.value

    def __bool__(self):
        return self.value != 0

    def __int__(self):
        v = 2147483647.0 * self.value
        if not -2147483649.0 < v < 2147483648.0:  # out of range or NaN: cvttsd2si's 0x80000000
            return -2147483648
        return int(v)


def _matrix_values(m) -> list:
    return [_MatrixElement(v) for v in np.asarray(m, F32)]


def _texture_unit_ok(ctx, what):
    if ctx.active_unit >= _MAX_TEXTURE_COORDS:
        from .errors import invalid_operation
        raise invalid_operation(f"glGet(texture {ctx.active_unit})")


def _get_texture_matrix(transpose):
    def get(ctx):
        _texture_unit_ok(ctx, "GL_TEXTURE_MATRIX")
        st = stacks(ctx).texture(ctx.active_unit)
        m = st.top.m
        return _matrix_values(_transposed(m) if transpose else m)
    return get


def _register_queries():
    reg = queries.register
    st = stacks

    def mat(pname, getter):  # PyOpenGL returns matrices as (4, 4) arrays
        reg(pname, getter, shape=(4, 4))

    mat(E.GL_MODELVIEW_MATRIX, lambda ctx: _matrix_values(st(ctx).modelview.top.m))
    mat(E.GL_PROJECTION_MATRIX, lambda ctx: _matrix_values(st(ctx).projection.top.m))
    mat(E.GL_TEXTURE_MATRIX, _get_texture_matrix(False))
    mat(E.GL_TRANSPOSE_MODELVIEW_MATRIX, lambda ctx: _matrix_values(_transposed(st(ctx).modelview.top.m)))
    mat(E.GL_TRANSPOSE_PROJECTION_MATRIX, lambda ctx: _matrix_values(_transposed(st(ctx).projection.top.m)))
    mat(E.GL_TRANSPOSE_TEXTURE_MATRIX, _get_texture_matrix(True))
    mat(GL_CURRENT_MATRIX_ARB, lambda ctx: _matrix_values(current_stack(ctx).top.m))
    mat(GL_TRANSPOSE_CURRENT_MATRIX_ARB, lambda ctx: _matrix_values(_transposed(current_stack(ctx).top.m)))
    reg(E.GL_MODELVIEW_STACK_DEPTH, lambda ctx: [st(ctx).modelview.depth])
    reg(E.GL_PROJECTION_STACK_DEPTH, lambda ctx: [st(ctx).projection.depth])

    def tex_depth(ctx):
        _texture_unit_ok(ctx, "GL_TEXTURE_STACK_DEPTH")
        return [st(ctx).texture(ctx.active_unit).depth]

    reg(E.GL_TEXTURE_STACK_DEPTH, tex_depth)
    reg(GL_CURRENT_MATRIX_STACK_DEPTH_ARB, lambda ctx: [current_stack(ctx).depth])
    reg(E.GL_MAX_MODELVIEW_STACK_DEPTH, lambda ctx: [S.MODELVIEW_DEPTH])
    reg(E.GL_MAX_PROJECTION_STACK_DEPTH, lambda ctx: [S.PROJECTION_DEPTH])
    reg(E.GL_MAX_TEXTURE_STACK_DEPTH, lambda ctx: [S.TEXTURE_DEPTH])
    reg(GL_MAX_PROGRAM_MATRICES_ARB, lambda ctx: [S.PROGRAM_MATRICES])
    reg(GL_MAX_PROGRAM_MATRIX_STACK_DEPTH_ARB, lambda ctx: [S.PROGRAM_DEPTH])
    reg(E.GL_MATRIX_MODE, lambda ctx: [st(ctx).mode])


_register_queries()
