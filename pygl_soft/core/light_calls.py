"""Lighting state: glLight*, glLightModel*, glMaterial*, glColorMaterial and their queries (Mesa 22.3 ``main/light.c``).

State lives in :class:`LightState` (``ctx.ff.light``, created on first use
by :func:`light_state`), stored as Mesa stores it:

* glLight(GL_POSITION) keeps ``TRANSFORM_POINT(m, p)`` (the modelview at
  the call, float32, left to right: ``m0*p0 + m4*p1 + m8*p2 + m12*p3``);
  GL_SPOT_DIRECTION keeps ``TRANSFORM_DIRECTION`` (``m0*d0 + m4*d1 +
  m8*d2``); GL_SPOT_CUTOFF also keeps ``_CosCutoff = cosf(c * M_PI /
  180.0)`` (the double argument rounded to float), clamped at 0.
* glLighti/iv, glLightModeli/iv, glMateriali/iv convert colours with
  ``INT_TO_FLOAT`` and every other value with ``(GLfloat)``; the scalar
  forms pass ``(p, 0, 0, 0)`` to the vector ones, so glLightf(GL_AMBIENT, x)
  sets (x, 0, 0, 0) without an error, as Mesa does.
* Errors (light.c, vbo_exec_api.c ``_mesa_Materialfv``): a light outside
  GL_LIGHT0..7 or a bad pname is INVALID_ENUM; SPOT_EXPONENT outside
  [0, 128], SPOT_CUTOFF outside [0, 90] other than 180, a negative
  attenuation, SHININESS outside [0, 128] are INVALID_VALUE (NaN passes every
  one of these checks); glMaterial checks the face first (FRONT, BACK,
  FRONT_AND_BACK), then the pname; glColorMaterial's mode may not be
  SHININESS or COLOR_INDEXES.
* With GL_COLOR_MATERIAL enabled, glMaterial leaves the tracked components
  alone (no vbo attribute at all) and the current colour is copied into them
  (``_mesa_update_color_material``) when Mesa's vbo copies the colour into the
  context, with the glColorMaterial mode of that moment, at
  glEnable(GL_COLOR_MATERIAL) and at a glColorMaterial while enabled: the vbo
  model of :mod:`pygl_soft.core.attrib_calls` follows the calls, and
  :func:`sync_color_material` brings it up to date where the material is read
  (a draw's lighting, a raster position, glGetMaterial). A glMaterial still
  in the vbo is copied back over the colour at the next full flush (measured).

The material is ``Attrib[12][4]`` in Mesa's order (:data:`MAT_ATTRIB`):
front/back ambient, diffuse, specular, emission, shininess, colour indexes.
"""
from __future__ import annotations

import math

import numpy as np

from . import enums as E
from .entry import entry
from .errors import invalid_enum, invalid_value

F32 = np.float32

__all__ = ["glLightf", "glLighti", "glLightfv", "glLightiv", "glLightModelf", "glLightModeli", "glLightModelfv",
           "glLightModeliv", "glMaterialf", "glMateriali", "glMaterialfv", "glMaterialiv", "glColorMaterial",
           "glGetLightfv", "glGetLightiv", "glGetMaterialfv", "glGetMaterialiv"]

MAX_LIGHTS = 8
#: MAT_ATTRIB_* indices (mtypes.h): attrib = 2 * property + side
FRONT_AMBIENT, BACK_AMBIENT, FRONT_DIFFUSE, BACK_DIFFUSE = 0, 1, 2, 3
FRONT_SPECULAR, BACK_SPECULAR, FRONT_EMISSION, BACK_EMISSION = 4, 5, 6, 7
FRONT_SHININESS, BACK_SHININESS, FRONT_INDEXES, BACK_INDEXES = 8, 9, 10, 11
_PROPERTY = {E.GL_AMBIENT: (0,), E.GL_DIFFUSE: (1,), E.GL_SPECULAR: (2,), E.GL_EMISSION: (3,),
             E.GL_SHININESS: (4,), E.GL_COLOR_INDEXES: (5,), E.GL_AMBIENT_AND_DIFFUSE: (0, 1)}
_FACES = {E.GL_FRONT: (0,), E.GL_BACK: (1,), E.GL_FRONT_AND_BACK: (0, 1)}
_COLOR_PNAMES = (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR)


class Light:
    """One ``gl_light_uniforms`` (light.c ``init_light``)."""

    def __init__(self, n: int):
        one = np.array([1, 1, 1, 1], F32) if n == 0 else np.array([0, 0, 0, 1], F32)
        self.ambient = np.array([0, 0, 0, 1], F32)
        self.diffuse = one.copy()
        self.specular = one.copy()
        self.position = np.array([0, 0, 1, 0], F32)  # eye coordinates
        self.spot_direction = np.array([0, 0, -1], F32)  # eye coordinates
        self.spot_exponent = F32(0)
        self.spot_cutoff = F32(180)
        self.cos_cutoff = F32(0)
        self.attenuation = np.array([1, 0, 0], F32)  # constant, linear, quadratic


class LightState:
    """``gl_light`` state of a context (light.c ``_mesa_init_lighting``)."""

    def __init__(self):
        self.lights = [Light(i) for i in range(MAX_LIGHTS)]
        self.model_ambient = np.array([0.2, 0.2, 0.2, 1.0], F32)
        self.local_viewer = False
        self.two_side = False
        self.color_control = E.GL_SINGLE_COLOR
        mat = np.zeros((12, 4), F32)
        mat[:, 3] = 1
        mat[FRONT_AMBIENT] = mat[BACK_AMBIENT] = (0.2, 0.2, 0.2, 1.0)
        mat[FRONT_DIFFUSE] = mat[BACK_DIFFUSE] = (0.8, 0.8, 0.8, 1.0)
        mat[FRONT_INDEXES] = mat[BACK_INDEXES] = (0, 1, 1, 1)
        mat[FRONT_SHININESS, 3] = mat[BACK_SHININESS, 3] = 0
        self.material = mat
        self.cm_face = E.GL_FRONT_AND_BACK
        self.cm_mode = E.GL_AMBIENT_AND_DIFFUSE
        self.cm_bitmask = (1 << FRONT_AMBIENT) | (1 << BACK_AMBIENT) | (1 << FRONT_DIFFUSE) | (1 << BACK_DIFFUSE)


def light_state(ctx) -> LightState:
    """The context's :class:`LightState` (created with GL's defaults on first use)."""
    st = getattr(ctx.ff, "light", None)
    if st is None:
        st = ctx.ff.light = LightState()
    return st


def sync_color_material(ctx) -> None:
    """Bring the material up to the calls made so far (Mesa's vbo copies and ``_mesa_update_color_material``).

    With GL_COLOR_MATERIAL on, the tracked components take the current colour
    when Mesa's vbo copies it into the context (a flush), with the
    glColorMaterial mode of that moment, and at glEnable(GL_COLOR_MATERIAL)
    itself: :func:`pygl_soft.core.attrib_calls.vbo_sync` advances the context's replay of Mesa's vbo
    (:mod:`pygl_soft.core.vbo_exec`) over the calls.
    """
    from .attrib_calls import vbo_sync

    vbo_sync(ctx)


def _bitmask(face: int, pname: int, legal: int) -> int:
    """``_mesa_material_bitmask`` (glColorMaterial): INVALID_ENUM for a bad pname, face or an illegal bit."""
    if pname not in _PROPERTY:
        raise invalid_enum("glColorMaterial(mode)")
    if face not in _FACES:
        raise invalid_enum("glColorMaterial(face)")
    bits = 0
    for p in _PROPERTY[pname]:
        for s in _FACES[face]:
            bits |= 1 << (2 * p + s)
    if bits & ~legal:
        raise invalid_enum("glColorMaterial(mode)")
    return bits


# ----------------------------------------------------------------------------------------------
# conversions

def _int_to_float(i) -> np.float32:
    """``INT_TO_FLOAT``: ``((2.0f*i) + 1.0f) * (1.0f/4294967294.0)`` (the product in double)."""
    from .immediate_calls import _color_float

    return _color_float(int(i), "i")


def _floats(values, n: int = 4) -> np.ndarray:
    v = np.asarray(values, np.float64).reshape(-1)
    if v.size < 1:
        raise ValueError("no values given")
    out = np.zeros(4, F32)
    with np.errstate(all="ignore"):
        out[:min(n, v.size)] = v[:n].astype(F32)
    return out


def _ints(values) -> list:
    v = np.asarray(values).reshape(-1)
    if v.size < 1:
        raise ValueError("no values given")
    out = [int(np.array(int(x) & 0xFFFFFFFF, np.uint32).view(np.int32)) for x in v[:4]]
    return out + [0] * (4 - len(out))


def _to_int(x) -> int:
    """``(GLint) x`` (C truncation; out-of-range values give INT_MIN as on x86)."""
    x = float(x)
    if math.isnan(x) or not -2147483648.0 <= x < 2147483648.0:
        return -2147483648
    return int(x)


def _float_to_int(x) -> int:
    """``FLOAT_TO_INT``: ``(GLint)(2147483647.0 * x)`` in double (truncated; out of range -2^31)."""
    from .queries import _float_to_int as f2i  # the shared conversion (glGetIntegerv)

    return int(f2i(float(x)))


# ----------------------------------------------------------------------------------------------
# glLight

def _light_index(light) -> int:
    i = int(light) - E.GL_LIGHT0
    if not 0 <= i < MAX_LIGHTS:
        raise invalid_enum(f"glLight(light=0x{int(light):x})")
    return i


def _lightfv(ctx, light, pname, p: np.ndarray):
    i = _light_index(light)
    pname = int(pname)
    L = light_state(ctx).lights[i]
    mv = ctx.ff.matrices.modelview.top
    m = np.asarray(mv.m, F32)
    with np.errstate(all="ignore"):
        if pname in _COLOR_PNAMES:
            {E.GL_AMBIENT: L.ambient, E.GL_DIFFUSE: L.diffuse, E.GL_SPECULAR: L.specular}[pname][:] = p
        elif pname == E.GL_POSITION:
            from ..pipeline.lighting import _transform_point_c

            L.position = _transform_point_c(m, p)  # TRANSFORM_POINT(temp, m, params), C float
        elif pname == E.GL_SPOT_DIRECTION:
            mv.analyse()  # _math_matrix_analyse when dirty (no effect on m)
            q = np.zeros(3, F32)
            for r in range(3):
                q[r] = F32(F32(F32(p[0] * m[r]) + F32(p[1] * m[4 + r])) + F32(p[2] * m[8 + r]))
            L.spot_direction = q
        elif pname == E.GL_SPOT_EXPONENT:
            if p[0] < 0 or p[0] > 128:
                raise invalid_value("glLight(GL_SPOT_EXPONENT)")
            L.spot_exponent = F32(p[0])
        elif pname == E.GL_SPOT_CUTOFF:
            if (p[0] < 0 or p[0] > 90) and p[0] != 180:
                raise invalid_value("glLight(GL_SPOT_CUTOFF)")
            from ..pipeline.matrices import cosf

            L.spot_cutoff = F32(p[0])
            c = cosf(F32(float(F32(p[0])) * math.pi / 180.0))
            L.cos_cutoff = F32(0) if c < 0 else c
        elif pname in (E.GL_CONSTANT_ATTENUATION, E.GL_LINEAR_ATTENUATION, E.GL_QUADRATIC_ATTENUATION):
            if p[0] < 0:
                raise invalid_value("glLight(attenuation)")
            L.attenuation[pname - E.GL_CONSTANT_ATTENUATION] = p[0]
        else:
            raise invalid_enum(f"glLight(pname=0x{pname:x})")


@entry()
def glLightfv(ctx, light, pname, params):
    """``glLightfv``: set a light's parameter (GL_POSITION / GL_SPOT_DIRECTION through the modelview)."""
    _lightfv(ctx, light, pname, _floats(params))


@entry()
def glLightf(ctx, light, pname, param):
    """``glLightf``: ``glLightfv`` with ``(param, 0, 0, 0)``."""
    _lightfv(ctx, light, pname, _floats([param, 0, 0, 0]))


@entry()
def glLightiv(ctx, light, pname, params):
    """``glLightiv``: colours by INT_TO_FLOAT, the rest by ``(GLfloat)``."""
    v = _ints(params)
    if int(pname) in _COLOR_PNAMES:
        p = np.array([_int_to_float(x) for x in v], F32)
    else:
        p = np.array(v, np.float64).astype(F32)
    _lightfv(ctx, light, pname, p)


@entry()
def glLighti(ctx, light, pname, param):
    """``glLighti``: ``glLightiv`` with ``(param, 0, 0, 0)``."""
    _lighti(ctx, light, pname, param)


def _lighti(ctx, light, pname, param):
    v = _ints([param, 0, 0, 0])
    if int(pname) in _COLOR_PNAMES:
        p = np.array([_int_to_float(x) for x in v], F32)
    else:
        p = np.array(v, np.float64).astype(F32)
    _lightfv(ctx, light, pname, p)


_LIGHT_SIZES = {E.GL_AMBIENT: 4, E.GL_DIFFUSE: 4, E.GL_SPECULAR: 4, E.GL_POSITION: 4, E.GL_SPOT_DIRECTION: 3,
                E.GL_SPOT_EXPONENT: 1, E.GL_SPOT_CUTOFF: 1, E.GL_CONSTANT_ATTENUATION: 1,
                E.GL_LINEAR_ATTENUATION: 1, E.GL_QUADRATIC_ATTENUATION: 1}


def _get_light(ctx, light, pname) -> np.ndarray:
    i = int(light) - E.GL_LIGHT0
    if not 0 <= i < MAX_LIGHTS:
        raise invalid_enum("glGetLight(light)")
    pname = int(pname)
    L = light_state(ctx).lights[i]
    if pname not in _LIGHT_SIZES:
        raise invalid_enum("glGetLight(pname)")
    return {E.GL_AMBIENT: L.ambient, E.GL_DIFFUSE: L.diffuse, E.GL_SPECULAR: L.specular,
            E.GL_POSITION: L.position, E.GL_SPOT_DIRECTION: L.spot_direction,
            E.GL_SPOT_EXPONENT: np.array([L.spot_exponent], F32), E.GL_SPOT_CUTOFF: np.array([L.spot_cutoff], F32),
            E.GL_CONSTANT_ATTENUATION: L.attenuation[0:1], E.GL_LINEAR_ATTENUATION: L.attenuation[1:2],
            E.GL_QUADRATIC_ATTENUATION: L.attenuation[2:3]}[pname].copy()


def _result(v: np.ndarray):
    """PyOpenGL's shape: a scalar for one value, else an array."""
    return v[0] if v.size == 1 else v


@entry()
def glGetLightfv(ctx, light, pname):
    """``glGetLightfv``: the stored value (positions and directions in eye coordinates)."""
    return _result(_get_light(ctx, light, pname).astype(F32))


@entry()
def glGetLightiv(ctx, light, pname):
    """``glGetLightiv``: colours by FLOAT_TO_INT, the rest truncated by ``(GLint)``."""
    v = _get_light(ctx, light, pname)
    if int(pname) in _COLOR_PNAMES:
        out = np.array([_float_to_int(x) for x in v], np.int32)
    else:
        out = np.array([_to_int(x) for x in v], np.int32)
    return _result(out)


# ----------------------------------------------------------------------------------------------
# glLightModel

def _light_modelfv(ctx, pname, p: np.ndarray):
    st = light_state(ctx)
    pname = int(pname)
    if pname == E.GL_LIGHT_MODEL_AMBIENT:
        st.model_ambient = p.astype(F32).copy()
    elif pname == E.GL_LIGHT_MODEL_LOCAL_VIEWER:
        st.local_viewer = bool(p[0] != 0)
    elif pname == E.GL_LIGHT_MODEL_TWO_SIDE:
        st.two_side = bool(p[0] != 0)
    elif pname == E.GL_LIGHT_MODEL_COLOR_CONTROL:
        if p[0] == F32(E.GL_SINGLE_COLOR):
            st.color_control = E.GL_SINGLE_COLOR
        elif p[0] == F32(E.GL_SEPARATE_SPECULAR_COLOR):
            st.color_control = E.GL_SEPARATE_SPECULAR_COLOR
        else:
            raise invalid_enum("glLightModel(param)")
    else:
        raise invalid_enum(f"glLightModel(pname=0x{pname:x})")


@entry()
def glLightModelfv(ctx, pname, params):
    """``glLightModelfv``."""
    _light_modelfv(ctx, pname, _floats(params))


@entry()
def glLightModelf(ctx, pname, param):
    """``glLightModelf``: ``glLightModelfv`` with ``(param, 0, 0, 0)``."""
    _light_modelfv(ctx, pname, _floats([param, 0, 0, 0]))


def _light_modeliv(ctx, pname, v):
    if int(pname) == E.GL_LIGHT_MODEL_AMBIENT:
        p = np.array([_int_to_float(x) for x in v], F32)
    elif int(pname) in (E.GL_LIGHT_MODEL_LOCAL_VIEWER, E.GL_LIGHT_MODEL_TWO_SIDE, E.GL_LIGHT_MODEL_COLOR_CONTROL):
        p = np.array([v[0], 0, 0, 0], np.float64).astype(F32)
    else:
        p = np.zeros(4, F32)
    _light_modelfv(ctx, pname, p)


@entry()
def glLightModeliv(ctx, pname, params):
    """``glLightModeliv``: the ambient by INT_TO_FLOAT, the rest by ``(GLfloat)``."""
    _light_modeliv(ctx, pname, _ints(params))


@entry()
def glLightModeli(ctx, pname, param):
    """``glLightModeli``."""
    _light_modeliv(ctx, pname, _ints([param, 0, 0, 0]))


# ----------------------------------------------------------------------------------------------
# glMaterial

def _materialfv(ctx, face, pname, p: np.ndarray):
    """``_mesa_Materialfv`` (vbo_exec_api.c): returns the updated attribute indices, having set them."""
    from .immediate_calls import note_material

    st = light_state(ctx)
    face, pname = int(face), int(pname)
    update = ~st.cm_bitmask if E.GL_COLOR_MATERIAL in ctx.ff.enables else 0xFFF
    if face not in _FACES:
        raise invalid_enum("glMaterial(invalid face)")
    if pname not in _PROPERTY:
        raise invalid_enum("glMaterialfv(pname)")
    if pname == E.GL_SHININESS and (p[0] < 0 or p[0] > 128):
        raise invalid_value("glMaterial(invalid shininess)")
    attribs = [2 * prop + s for prop in _PROPERTY[pname] for s in _FACES[face] if update >> (2 * prop + s) & 1]
    note_material(ctx, attribs)  # the vbo treats materials as vertex attributes
    rows = {}
    for a in attribs:
        row = st.material[a].copy()
        if a in (FRONT_SHININESS, BACK_SHININESS):
            row[:] = (p[0], 0, 0, 1)
        elif a in (FRONT_INDEXES, BACK_INDEXES):
            row[:3] = p[:3]
        else:
            row[:] = p
        rows[a] = row
    from .attrib_calls import vbo_attr

    # the vbo's values: copied into the context (marking GL_LIGHTING_BIT) at the next flush (core/vbo_exec.py)
    vbo_attr(ctx, rows=rows)
    for a, row in rows.items():
        st.material[a] = row


@entry()
def glMaterialfv(ctx, face, pname, params):
    """``glMaterialfv`` (allowed between glBegin and glEnd: per-vertex material)."""
    _materialfv(ctx, face, pname, _floats(params))


@entry()
def glMaterialf(ctx, face, pname, param):
    """``glMaterialf``: ``glMaterialfv`` with ``(param, ...)``."""
    _materialfv(ctx, face, pname, _floats([param, 0, 0, 0]))


def _materialiv(ctx, face, pname, v):
    pn = int(pname)
    if pn in (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION, E.GL_AMBIENT_AND_DIFFUSE):
        p = np.array([_int_to_float(x) for x in v], F32)
    else:
        p = np.array(v, np.float64).astype(F32)
    _materialfv(ctx, face, pname, p)


@entry()
def glMaterialiv(ctx, face, pname, params):
    """``glMaterialiv``: colours by INT_TO_FLOAT, shininess and indexes by ``(GLfloat)``."""
    _materialiv(ctx, face, pname, _ints(params))


@entry()
def glMateriali(ctx, face, pname, param):
    """``glMateriali``: ``glMaterialfv`` with ``(GLfloat) param``."""
    _materialfv(ctx, face, pname, np.array(_ints([param, 0, 0, 0]), np.float64).astype(F32))


def _get_material(ctx, face, pname):
    face, pname = int(face), int(pname)
    from .immediate_calls import flush_vertices

    flush_vertices(ctx)
    sync_color_material(ctx)
    st = light_state(ctx)
    if face == E.GL_FRONT:
        f = 0
    elif face == E.GL_BACK:
        f = 1
    else:
        raise invalid_enum("glGetMaterialfv(face)")
    if pname not in _PROPERTY or pname == E.GL_AMBIENT_AND_DIFFUSE:
        raise invalid_enum("glGetMaterialfv(pname)")
    a = 2 * _PROPERTY[pname][0] + f
    v = st.material[a].copy()
    return pname, (v[:1] if pname == E.GL_SHININESS else v[:3] if pname == E.GL_COLOR_INDEXES else v)


@entry()
def glGetMaterialfv(ctx, face, pname):
    """``glGetMaterialfv``."""
    return _result(_get_material(ctx, face, pname)[1].astype(F32))


@entry()
def glGetMaterialiv(ctx, face, pname):
    """``glGetMaterialiv``: colours by FLOAT_TO_INT, shininess and indexes by ``lroundf``."""
    pname, v = _get_material(ctx, face, pname)
    if pname in (E.GL_SHININESS, E.GL_COLOR_INDEXES):
        out = np.array([_lroundf(x) for x in v], np.int32)
    else:
        out = np.array([_float_to_int(x) for x in v], np.int32)
    return _result(out)


def _lroundf(x) -> int:
    """``lroundf``: half away from zero (truncated to GLint)."""
    x = float(x)
    if math.isnan(x) or abs(x) >= 2.0 ** 63:
        return -2147483648
    r = math.floor(abs(x) + 0.5) * (1 if x >= 0 else -1)
    return int(np.array(r, np.int64).astype(np.int32))


@entry()
def glColorMaterial(ctx, face, mode):
    """``glColorMaterial``: which material components follow glColor while GL_COLOR_MATERIAL is on."""
    legal = 0xFF  # emission, specular, diffuse, ambient, front and back
    bits = _bitmask(int(face), int(mode), legal)
    st = light_state(ctx)
    st.cm_bitmask, st.cm_face, st.cm_mode = bits, int(face), int(mode)
    sync_color_material(ctx)  # while enabled: FLUSH_CURRENT and _mesa_update_color_material (light.c)


# ----------------------------------------------------------------------------------------------
# glGet*

def _register_queries():
    from . import queries

    queries.register(E.GL_LIGHT_MODEL_AMBIENT, lambda ctx: [float(x) for x in light_state(ctx).model_ambient],
                     normalized=True)
    queries.register(E.GL_LIGHT_MODEL_LOCAL_VIEWER, lambda ctx: [bool(light_state(ctx).local_viewer)])
    queries.register(E.GL_LIGHT_MODEL_TWO_SIDE, lambda ctx: [bool(light_state(ctx).two_side)])
    queries.register(E.GL_LIGHT_MODEL_COLOR_CONTROL, lambda ctx: [int(light_state(ctx).color_control)])
    queries.register(E.GL_COLOR_MATERIAL_FACE, lambda ctx: [int(light_state(ctx).cm_face)])
    queries.register(E.GL_COLOR_MATERIAL_PARAMETER, lambda ctx: [int(light_state(ctx).cm_mode)])
    queries.register(E.GL_MAX_LIGHTS, lambda ctx: [MAX_LIGHTS])


_register_queries()
