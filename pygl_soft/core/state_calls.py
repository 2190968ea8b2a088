"""Fixed-function state: glViewport, glDepthRange, glEnable/glDisable/glIsEnabled, glTexEnv, glShadeModel.

Validation as ``src/mesa/main/viewport.c``, ``enable.c`` and ``texenv.c``
(Mesa 22.3):

* glViewport: negative width or height is GL_INVALID_VALUE; sizes are
  clamped to GL_MAX_VIEWPORT_DIMS (16384), x and y to
  GL_VIEWPORT_BOUNDS_RANGE [-32768, 32767], and stored as floats.
* glDepthRange: both values clamped to [0, 1].
* glEnable(GL_TEXTURE_1D/2D/3D/CUBE_MAP/RECTANGLE) acts on the active unit's
  fixed-function enables; on a unit >= 8 (GL_MAX_TEXTURE_COORDS) it is
  silently ignored (``_mesa_get_fixedfunc_tex_unit`` returns NULL), and
  glIsEnabled there answers false.
* glTexEnv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) sets the active
  unit's LOD bias (any unit);
* glTexEnv(GL_TEXTURE_ENV, ...) on a unit >= 8 is silently ignored;
  GL_TEXTURE_ENV_MODE accepts MODULATE, BLEND, DECAL, REPLACE, ADD, COMBINE
  (else GL_INVALID_ENUM); GL_TEXTURE_ENV_COLOR is stored clamped to [0, 1].

* glCullFace (FRONT, BACK, FRONT_AND_BACK), glFrontFace (CW, CCW),
  glPolygonMode (face FRONT/BACK/FRONT_AND_BACK; mode POINT/LINE/FILL):
  other enums GL_INVALID_ENUM; glPolygonOffset stores its floats (no
  error); glScissor: negative width or height GL_INVALID_VALUE; the state
  lives in ``ctx.ff.geom`` (pipeline/geomstate.py). The reference
  context's stand-in window (an FBO) starts with GL_SCISSOR_BOX (0, 0, 0,
  0) (measured); pygl_soft starts with the window's size, as for a real
  window.
* glClipPlane: ``GL_CLIP_PLANE0 + i``, i < 8, else GL_INVALID_ENUM; the
  equation, cast to float, times the inverse modelview (analysed first);
  glGetClipPlane returns it as doubles (measured bit for bit).

Capabilities other than the texture targets are recorded only; a draw
refuses (NotImplementedError) the ones whose stages do not exist yet.
"""
from __future__ import annotations

import numpy as np

from . import enums as E
from .entry import entry
from .combine_calls import COMBINE_PNAMES as _COMBINE_PNAMES, get_combine, set_combine
from .errors import invalid_enum, invalid_operation, invalid_value
from ..pipeline.fragstate import fragment_state
from ..pipeline.geomstate import MAX_CLIP_PLANES, stored_geom_state as geom_state
from ..pipeline.state import MAX_TEXTURE_COORDS

F32 = np.float32

__all__ = ["glFlush", "glFinish", "glViewport", "glDepthRange", "glEnable", "glDisable", "glIsEnabled", "glTexEnvi", "glTexEnvf",
           "glTexEnviv", "glTexEnvfv", "glGetTexEnviv", "glGetTexEnvfv", "glShadeModel", "glDepthFunc",
           "glDepthMask", "glCullFace", "glFrontFace", "glPolygonMode", "glPolygonOffset", "glScissor",
           "glClipPlane", "glGetClipPlane"]

_DEPTH_FUNCS = {E.GL_NEVER, E.GL_LESS, E.GL_EQUAL, E.GL_LEQUAL, E.GL_GREATER, E.GL_NOTEQUAL, E.GL_GEQUAL,
                E.GL_ALWAYS}

_MAX_VIEWPORT = 16384

#: the fixed-function texture enables (``TEXTURE_*_BIT``)
TEXTURE_TARGET_CAPS = (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP,
                       E.GL_TEXTURE_RECTANGLE)

#: capabilities accepted and recorded (their stages are not all modelled yet)
OTHER_CAPS = {getattr(E, n) for n in (
    "GL_ALPHA_TEST", "GL_AUTO_NORMAL", "GL_BLEND", "GL_CLIP_PLANE0", "GL_CLIP_PLANE1", "GL_CLIP_PLANE2",
    "GL_CLIP_PLANE3", "GL_CLIP_PLANE4", "GL_CLIP_PLANE5", "GL_CLIP_DISTANCE6", "GL_CLIP_DISTANCE7", "GL_COLOR_LOGIC_OP", "GL_COLOR_MATERIAL",
    "GL_CULL_FACE", "GL_DEPTH_TEST", "GL_DITHER", "GL_FOG", "GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT1",
    "GL_LIGHT2", "GL_LIGHT3", "GL_LIGHT4", "GL_LIGHT5", "GL_LIGHT6", "GL_LIGHT7", "GL_LINE_SMOOTH",
    "GL_LINE_STIPPLE", "GL_MULTISAMPLE", "GL_NORMALIZE", "GL_POINT_SMOOTH", "GL_POLYGON_OFFSET_FILL",
    "GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT", "GL_POLYGON_SMOOTH", "GL_POLYGON_STIPPLE",
    "GL_RESCALE_NORMAL", "GL_SCISSOR_TEST", "GL_STENCIL_TEST", "GL_TEXTURE_GEN_S", "GL_TEXTURE_GEN_T",
    "GL_TEXTURE_GEN_R", "GL_TEXTURE_GEN_Q", "GL_COLOR_SUM", "GL_DEPTH_CLAMP", "GL_SAMPLE_ALPHA_TO_COVERAGE",
    "GL_SAMPLE_COVERAGE", "GL_VERTEX_PROGRAM_POINT_SIZE", "GL_FRAMEBUFFER_SRGB", "GL_PRIMITIVE_RESTART",
    "GL_TEXTURE_CUBE_MAP_SEAMLESS", "GL_PROGRAM_POINT_SIZE", "GL_POINT_SPRITE")
    if hasattr(E, n)}

#: enabled by default (GL 4.6 compatibility state tables)
DEFAULT_ON = {E.GL_DITHER, E.GL_MULTISAMPLE}

_ENV_MODES = {E.GL_MODULATE, E.GL_BLEND, E.GL_DECAL, E.GL_REPLACE, E.GL_ADD, E.GL_COMBINE, 0x8503}  # + COMBINE4_NV
GL_REPLACE_EXT = 0x8062


@entry()
def glViewport(ctx, x, y, width, height):
    """Set the viewport (stored as floats; sizes clamped to 16384)."""
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width < 0 or height < 0:
        raise invalid_value(f"glViewport({x}, {y}, {width}, {height})")
    # viewport.c clamp_viewport: x and y into GL_VIEWPORT_BOUNDS_RANGE [-32768, 32767] (measured)
    x, y = min(max(x, -32768), 32767), min(max(y, -32768), 32767)
    ctx.ff.viewport = (float(x), float(y), float(min(width, _MAX_VIEWPORT)), float(min(height, _MAX_VIEWPORT)))


def _flush_bitmaps(ctx):
    """st_glFlush / st_glFinish: batched glBitmap calls are drawn (pipeline/pixelrect.py)."""
    if getattr(ctx.ff, "bitmap_cache", None) is not None:
        from ..pipeline.pixelrect import flush_bitmap_cache

        flush_bitmap_cache(ctx)


@entry()
def glFlush(ctx):
    """Draw what is queued: the primitives glEnd held back (``FLUSH_VERTICES``); rendering is synchronous."""
    from .immediate_calls import flush_vertices

    flush_vertices(ctx)
    _flush_bitmaps(ctx)


@entry()
def glFinish(ctx):
    """As glFlush: every command has completed when it returns."""
    from .immediate_calls import flush_vertices

    flush_vertices(ctx)
    _flush_bitmaps(ctx)


@entry()
def glDepthRange(ctx, nearVal, farVal):
    """Set the depth range, each end clamped to [0, 1]."""
    n = min(max(float(nearVal), 0.0), 1.0)
    f = min(max(float(farVal), 0.0), 1.0)
    ctx.ff.depth_range = (float(F32(n)), float(F32(f)))


#: enable.c _mesa_set_enable / _mesa_IsEnabled: in the compatibility profile the client arrays
#: are capabilities too, glEnable(GL_VERTEX_ARRAY) acting as glEnableClientState
_CLIENT_ARRAY_CAPS = (E.GL_VERTEX_ARRAY, E.GL_NORMAL_ARRAY, E.GL_COLOR_ARRAY, E.GL_TEXTURE_COORD_ARRAY,
                      E.GL_INDEX_ARRAY, E.GL_EDGE_FLAG_ARRAY, E.GL_FOG_COORD_ARRAY, E.GL_SECONDARY_COLOR_ARRAY)


def _check_cap(cap):
    cap = int(cap)
    if cap not in TEXTURE_TARGET_CAPS and cap not in OTHER_CAPS and cap not in _CLIENT_ARRAY_CAPS:
        raise invalid_enum(f"glEnable/glDisable(0x{cap:04X})")
    return cap


_TEXGEN_CAPS = (E.GL_TEXTURE_GEN_S, E.GL_TEXTURE_GEN_T, E.GL_TEXTURE_GEN_R, E.GL_TEXTURE_GEN_Q)


def _set_cap(ctx, cap, state):
    if cap in _CLIENT_ARRAY_CAPS:  # the texture coordinate array of the client active unit
        ctx.arrays.by_cap(cap).enabled = bool(state)
        return
    if cap in _TEXGEN_CAPS:  # per coordinate unit (pipeline/texgen.py)
        from ..pipeline import texgen

        texgen.set_enabled(ctx, cap, state)
        return
    if cap in TEXTURE_TARGET_CAPS:
        if ctx.active_unit >= MAX_TEXTURE_COORDS:
            return
        s = ctx.ff.texture_enables.setdefault(ctx.active_unit, set())
        (s.add if state else s.discard)(cap)
        return
    if cap in DEFAULT_ON:
        (ctx.ff.disabled_defaults.discard if state else ctx.ff.disabled_defaults.add)(cap)
    else:
        (ctx.ff.enables.add if state else ctx.ff.enables.discard)(cap)


@entry()
def glEnable(ctx, cap):
    """Enable a capability (texture targets act on the active unit)."""
    _set_cap(ctx, _check_cap(cap), True)


@entry()
def glDisable(ctx, cap):
    """Disable a capability."""
    _set_cap(ctx, _check_cap(cap), False)


@entry(default=np.uint8(0))
def glIsEnabled(ctx, cap):
    """Whether a capability is enabled (GL_TRUE / GL_FALSE)."""
    cap = _check_cap(cap)
    if cap in _CLIENT_ARRAY_CAPS:
        return np.uint8(ctx.arrays.by_cap(cap).enabled)
    if cap in _TEXGEN_CAPS:
        from ..pipeline import texgen

        return np.uint8(texgen.is_enabled(ctx, cap))
    if cap in TEXTURE_TARGET_CAPS:
        if ctx.active_unit >= MAX_TEXTURE_COORDS:
            return np.uint8(0)
        return np.uint8(cap in ctx.ff.texture_enables.get(ctx.active_unit, ()))
    if cap in DEFAULT_ON:
        return np.uint8(cap not in ctx.ff.disabled_defaults)
    return np.uint8(cap in ctx.ff.enables)


def _texenv(ctx, target, pname, values):
    # texenv.c (_mesa_texenvfv_indexed): every parameter arrives as floats, enums as (GLint) param[0]
    target, pname = int(target), int(pname)
    if target == E.GL_TEXTURE_FILTER_CONTROL:
        # texenv.c: the unit's LOD bias, for any texture image unit
        if pname != E.GL_TEXTURE_LOD_BIAS:
            raise invalid_enum(f"glTexEnv(pname=0x{pname:04X})")
        ctx.ff.unit_lod_bias[ctx.active_unit] = float(F32(values[0]))
        return
    if target == E.GL_POINT_SPRITE:
        if ctx.active_unit >= MAX_TEXTURE_COORDS:
            raise invalid_operation(f"glTexEnv(texunit={ctx.active_unit})")
        if pname != E.GL_COORD_REPLACE:
            raise invalid_enum(f"glTexEnv(pname=0x{pname:04X})")
        flag = _as_enum(values[0])
        if flag not in (0, 1):
            raise invalid_value(f"glTexEnv(param=0x{flag:x})")
        fs = fragment_state(ctx)
        bit = 1 << ctx.active_unit
        fs.coord_replace = (fs.coord_replace | bit) if flag else (fs.coord_replace & ~bit)
        return
    if target != E.GL_TEXTURE_ENV:
        raise invalid_enum(f"glTexEnv(target=0x{target:04X})")
    if ctx.active_unit >= MAX_TEXTURE_COORDS:
        return  # texenv.c: calls for non-fixed-function units are ignored
    env = ctx.ff.texenv[ctx.active_unit]
    if pname == E.GL_TEXTURE_ENV_MODE:
        mode = _as_enum(values[0])
        if mode == GL_REPLACE_EXT:
            mode = E.GL_REPLACE
        if mode not in _ENV_MODES:
            raise invalid_enum(f"glTexEnv(param=0x{mode:04X})")
        env.mode = mode
    elif pname == E.GL_TEXTURE_ENV_COLOR:
        vals = (list(values) + [0.0] * 4)[:4]  # glTexEnvf/i: the other three are 0
        env.color = tuple(float(min(max(F32(v), F32(0)), F32(1))) for v in vals)
    elif pname in _COMBINE_PNAMES:
        set_combine(fragment_state(ctx).combine[ctx.active_unit], pname, F32(values[0]))
    else:
        raise invalid_enum(f"glTexEnv(pname=0x{pname:04X})")


def _as_enum(v) -> int:
    """(GLint) of the float parameter, as texenv.c converts it."""
    f = float(F32(v))
    if f != f or abs(f) >= 2.0 ** 31:
        return -2 ** 31  # x86 cvttss2si's "integer indefinite"
    return int(f)


@entry()
def glTexEnvi(ctx, target, pname, param):
    """Set a texture environment parameter (integer)."""
    _texenv(ctx, target, pname, [int(param)])


@entry()
def glTexEnvf(ctx, target, pname, param):
    """Set a texture environment parameter (float; enums are truncated to int)."""
    _texenv(ctx, target, pname, [float(param)])


@entry()
def glTexEnviv(ctx, target, pname, params):
    """Set a texture environment parameter from integers (colours are normalised: i / (2^31 - 1))."""
    vals = list(np.asarray(params).reshape(-1))
    if int(pname) == E.GL_TEXTURE_ENV_COLOR:
        # texenv.c: INT_TO_FLOAT for the colour
        vals = [F32(float(F32(F32(F32(2.0) * F32(int(v))) + F32(1.0))) * (1.0 / 4294967294.0)) for v in vals]
    _texenv(ctx, target, pname, vals)


@entry()
def glTexEnvfv(ctx, target, pname, params):
    """Set a texture environment parameter from floats."""
    _texenv(ctx, target, pname, [float(v) for v in np.asarray(params, dtype=np.float64).reshape(-1)])


def _get_texenv(ctx, target, pname):
    # texenv.c (get_texenvi): a bad pname records GL_INVALID_ENUM and writes nothing
    target, pname = int(target), int(pname)
    if target == E.GL_TEXTURE_FILTER_CONTROL:
        if pname != E.GL_TEXTURE_LOD_BIAS:
            raise invalid_enum(f"glGetTexEnv(pname=0x{pname:04X})")
        return [ctx.ff.unit_lod_bias.get(ctx.active_unit, 0.0)]
    if target == E.GL_POINT_SPRITE:
        if pname == E.GL_COORD_REPLACE and ctx.active_unit >= MAX_TEXTURE_COORDS:
            raise invalid_operation(f"glGetTexEnv(texunit={ctx.active_unit})")
        if pname != E.GL_COORD_REPLACE:
            raise invalid_enum(f"glGetTexEnv(pname=0x{pname:04X})")
        return [int(bool(fragment_state(ctx).coord_replace >> ctx.active_unit & 1))]
    if target != E.GL_TEXTURE_ENV:
        raise invalid_enum(f"glGetTexEnv(target=0x{target:04X})")
    if ctx.active_unit >= MAX_TEXTURE_COORDS:
        # texenv.c: no fixed-function unit, nothing written (PyOpenGL's zeroed output; measured 0)
        return [0] * (4 if pname == E.GL_TEXTURE_ENV_COLOR else 1)
    env = ctx.ff.texenv[ctx.active_unit]
    if pname == E.GL_TEXTURE_ENV_MODE:
        return [env.mode]
    if pname == E.GL_TEXTURE_ENV_COLOR:
        return list(env.color)
    if pname in _COMBINE_PNAMES:
        return [get_combine(fragment_state(ctx).combine[ctx.active_unit], pname)]
    raise invalid_enum(f"glGetTexEnv(pname=0x{pname:04X})")


@entry(default=np.int32(0))
def glGetTexEnviv(ctx, target, pname):
    """Read a texture environment parameter as integers."""
    vals = _get_texenv(ctx, target, pname)
    if int(pname) == E.GL_TEXTURE_ENV_COLOR:
        # FLOAT_TO_INT of the clamped colour
        vals = [int(np.clip(np.trunc(2147483647.0 * v), -2147483648, 2147483647)) for v in vals]
    a = np.array(vals, np.int32)
    return a[0] if a.size == 1 else a


@entry(default=np.float32(0))
def glGetTexEnvfv(ctx, target, pname):
    """Read a texture environment parameter as floats."""
    a = np.array(_get_texenv(ctx, target, pname), np.float32)
    return a[0] if a.size == 1 else a


@entry()
def glShadeModel(ctx, mode):
    """GL_FLAT or GL_SMOOTH."""
    mode = int(mode)
    if mode not in (E.GL_FLAT, E.GL_SMOOTH):
        raise invalid_enum(f"glShadeModel(0x{mode:04X})")
    ctx.ff.shade_model = mode


@entry()
def glDepthFunc(ctx, func):
    """The depth comparison (GL_LESS initially)."""
    func = int(func)
    if func not in _DEPTH_FUNCS:
        raise invalid_enum(f"glDepthFunc(0x{func:04X})")
    ctx.ff.depth_func = func


@entry()
def glDepthMask(ctx, flag):
    """Whether passing fragments write the depth buffer."""
    ctx.ff.depth_mask = bool(flag)


_FACES = (E.GL_FRONT, E.GL_BACK, E.GL_FRONT_AND_BACK)


@entry()
def glCullFace(ctx, mode):
    """Which faces GL_CULL_FACE removes: GL_FRONT, GL_BACK or GL_FRONT_AND_BACK (else GL_INVALID_ENUM)."""
    mode = int(mode)
    if mode not in _FACES:
        raise invalid_enum("glCullFace(mode)")
    geom_state(ctx).cull_face = mode


@entry()
def glFrontFace(ctx, mode):
    """The winding of front faces: GL_CW or GL_CCW (else GL_INVALID_ENUM)."""
    mode = int(mode)
    if mode not in (E.GL_CW, E.GL_CCW):
        raise invalid_enum("glFrontFace(mode)")
    geom_state(ctx).front_face = mode


@entry()
def glPolygonMode(ctx, face, mode):
    """GL_POINT, GL_LINE or GL_FILL for GL_FRONT, GL_BACK or GL_FRONT_AND_BACK (polygon.c).

    A bad face or mode is GL_INVALID_ENUM. Drawing an unfilled polygon is
    not modelled yet (pipeline/draw.py raises NotImplementedError).
    """
    face, mode = int(face), int(mode)
    if mode not in (E.GL_POINT, E.GL_LINE, E.GL_FILL):
        raise invalid_enum("glPolygonMode(mode)")
    if face not in _FACES:
        raise invalid_enum("glPolygonMode(face)")
    pm = geom_state(ctx).polygon_mode
    if face in (E.GL_FRONT, E.GL_FRONT_AND_BACK):
        pm[0] = mode
    if face in (E.GL_BACK, E.GL_FRONT_AND_BACK):
        pm[1] = mode


@entry()
def glPolygonOffset(ctx, factor, units):
    """glPolygonOffset's factor and units (stored as floats; polygon.c has no error)."""
    g = geom_state(ctx)
    g.offset_factor, g.offset_units = float(F32(factor)), float(F32(units))


@entry()
def glScissor(ctx, x, y, width, height):
    """The scissor box; a negative width or height is GL_INVALID_VALUE (scissor.c)."""
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width < 0 or height < 0:
        raise invalid_value(f"glScissor({x}, {y}, {width}, {height})")
    geom_state(ctx).scissor = (x, y, width, height)


def _clip_plane_index(plane, name):
    p = int(plane) - E.GL_CLIP_PLANE0
    if not 0 <= p < MAX_CLIP_PLANES:
        raise invalid_enum(f"{name}(plane)")
    return p


@entry()
def glClipPlane(ctx, plane, equation):
    """Set user clip plane ``plane``: the equation (as floats) times the inverse modelview (clip.c).

    ``GL_CLIP_PLANE0 + i`` with i >= 8 (GL_MAX_CLIP_PLANES) is GL_INVALID_ENUM.
    The modelview is analysed first (its inverse), as for glTexGen's eye planes.
    """
    p = _clip_plane_index(plane, "glClipPlane")
    eq = np.asarray(equation, np.float64).reshape(-1)
    if eq.size < 4:
        raise ValueError("glClipPlane: the equation needs 4 values")
    from ..pipeline.texgen import eye_plane

    with np.errstate(all="ignore"):
        geom_state(ctx).eye_planes[p] = eye_plane(ctx, eq[:4].astype(F32))


@entry(default=np.zeros(4, np.float64))
def glGetClipPlane(ctx, plane):
    """The eye-space equation of ``plane`` as doubles (PyOpenGL returns it as an array)."""
    p = _clip_plane_index(plane, "glGetClipPlane")
    return geom_state(ctx).eye_planes[p].astype(np.float64)


def _register_queries():
    from . import queries

    reg = queries.register
    reg(E.GL_VIEWPORT, lambda ctx: [int(v) for v in ctx.ff.viewport])
    # get_hash_params.py: DEPTH_RANGE and the clear values are normalized (TYPE_DOUBLEN, FLOATN)
    reg(E.GL_DEPTH_RANGE, lambda ctx: list(ctx.ff.depth_range), normalized=True)
    reg(E.GL_DEPTH_CLEAR_VALUE, lambda ctx: [float(getattr(ctx, "clear_depth", 1.0))], normalized=True)
    # get.c: the clear colour reads back clamped to [0, 1] for a fixed-point colour buffer
    # (_mesa_get_clamp_fragment_color; measured: (0.5, 2, -3, NaN) -> (0.5, 1, 0, 0))
    reg(E.GL_COLOR_CLEAR_VALUE, lambda ctx: [float(np.nan_to_num(np.clip(np.float32(v), 0, 1), nan=0.0))
                                             for v in getattr(ctx, "clear_color", (0.0,) * 4)], normalized=True)
    reg(E.GL_SHADE_MODEL, lambda ctx: [ctx.ff.shade_model])
    reg(E.GL_CURRENT_COLOR, lambda ctx: [float(v) for v in ctx.ff.color], normalized=True)
    reg(E.GL_CURRENT_TEXTURE_COORDS,
        lambda ctx: [float(v) for v in ctx.ff.texcoord[min(ctx.active_unit, MAX_TEXTURE_COORDS - 1)]])
    reg(E.GL_MAX_VIEWPORT_DIMS, lambda ctx: [_MAX_VIEWPORT, _MAX_VIEWPORT])
    reg(E.GL_DEPTH_FUNC, lambda ctx: [ctx.ff.depth_func])
    reg(E.GL_DEPTH_WRITEMASK, lambda ctx: [int(ctx.ff.depth_mask)])
    reg(E.GL_CULL_FACE_MODE, lambda ctx: [geom_state(ctx).cull_face])
    reg(E.GL_FRONT_FACE, lambda ctx: [geom_state(ctx).front_face])
    reg(E.GL_POLYGON_MODE, lambda ctx: list(geom_state(ctx).polygon_mode))
    reg(E.GL_POLYGON_OFFSET_FACTOR, lambda ctx: [geom_state(ctx).offset_factor])
    reg(E.GL_POLYGON_OFFSET_UNITS, lambda ctx: [geom_state(ctx).offset_units])
    reg(E.GL_SCISSOR_BOX, lambda ctx: list(geom_state(ctx).scissor))
    reg(E.GL_MAX_CLIP_PLANES, lambda ctx: [MAX_CLIP_PLANES])
    reg(0x825D, lambda ctx: [-32768.0, 32767.0])  # GL_VIEWPORT_BOUNDS_RANGE (measured)


_register_queries()
