"""glTexParameter* / glGetTexParameter* against Mesa 22.3 llvmpipe.

Each sequence makes a fresh texture of one target on both devices and sets
one pname through one variant with every value of that pname's table
(valid, invalid, wrong type, out of range, NaN/Inf, huge). After every call
it compares glGetError and that pname read back through glGetTexParameter
{iv,fv,Iiv,Iuiv}; at the end of the sequence it compares every pname in
every variant. The DSA entry points run the same sequences on three targets.

On Mesa an RGBA8 framebuffer object is bound (and validated) so that
glGetTexParameterfv(GL_TEXTURE_BORDER_COLOR) clamps as it does on
pygl_soft's RGBA8 framebuffer.
"""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

import pygl_soft
from pygl_soft.core import enums as E
from pygl_soft.core import queries, samplers, texparam, textures
from pygl_soft.core.texparam import (
    GL_MIRROR_CLAMP_EXT,
    GL_MIRROR_CLAMP_TO_BORDER_EXT,
    GL_TEXTURE_REDUCTION_MODE,
    GL_TEXTURE_TILING_EXT,
    GL_WEIGHTED_AVERAGE,
)

pytestmark = pytest.mark.mesa

NAN, INF = float("nan"), float("inf")
SNAN = np.array([0x7F800001], np.uint32).view(np.float32)[0]
I32_MIN, I32_MAX = -(2**31), 2**31 - 1

TARGETS = (
    E.GL_TEXTURE_1D,
    E.GL_TEXTURE_2D,
    E.GL_TEXTURE_3D,
    E.GL_TEXTURE_CUBE_MAP,
    E.GL_TEXTURE_1D_ARRAY,
    E.GL_TEXTURE_2D_ARRAY,
    E.GL_TEXTURE_RECTANGLE,
    E.GL_TEXTURE_CUBE_MAP_ARRAY,
    E.GL_TEXTURE_2D_MULTISAMPLE,
    E.GL_TEXTURE_2D_MULTISAMPLE_ARRAY,
)
DSA_TARGETS = (E.GL_TEXTURE_2D, E.GL_TEXTURE_RECTANGLE, E.GL_TEXTURE_2D_MULTISAMPLE)

# ---------------------------------------------------------------------------
# Value tables.
# ---------------------------------------------------------------------------

#: Float values every enum/int pname also gets through glTexParameterf[v].
FLOAT_JUNK = [NAN, INF, -INF, 3e9, -3e9, 2147483648.0, -2147483648.0, 0.4, -0.4, -0.6, 1e30]
FLOATS = [
    2.5, 2.6, -2.5, -2.6, 0.5, -0.5, 1.5, 3.49999, 1 / 3, 0.3, 1e-10, 0.999, 1.0, 0.0, -0.0, 16.0,
    17.3, 20.0, -20.0, 1000.0, -1000.0, 2147483520.0, 2147483648.0, 3e9, -3e9, 1e19, 1e30, NAN, INF, -INF,
]
FLOAT_INTS = [0, 1, -1, 2, 16, 17, 1000, -1000, 16777217, I32_MAX, I32_MIN, 2**32 + 5]


def _enum_table(valid, invalid):
    """Valid enums, invalid ints, then floats near the first valid ones."""
    floats = [v + d for v in valid[:2] for d in (0.4, 0.5, -0.5, 0.6, -0.6)]
    return list(valid) + list(invalid) + floats + FLOAT_JUNK


WRAPS = [E.GL_CLAMP_TO_EDGE, E.GL_REPEAT, E.GL_CLAMP, E.GL_CLAMP_TO_BORDER, E.GL_MIRRORED_REPEAT,
         GL_MIRROR_CLAMP_EXT, E.GL_MIRROR_CLAMP_TO_EDGE, GL_MIRROR_CLAMP_TO_BORDER_EXT]
MINS = [E.GL_NEAREST, E.GL_LINEAR, E.GL_NEAREST_MIPMAP_NEAREST, E.GL_LINEAR_MIPMAP_NEAREST,
        E.GL_NEAREST_MIPMAP_LINEAR, E.GL_LINEAR_MIPMAP_LINEAR]
FUNCS = [E.GL_NEVER, E.GL_LESS, E.GL_EQUAL, E.GL_LEQUAL, E.GL_GREATER, E.GL_NOTEQUAL, E.GL_GEQUAL, E.GL_ALWAYS]
SWZ = [E.GL_GREEN, E.GL_RED, E.GL_BLUE, E.GL_ALPHA, E.GL_ZERO, E.GL_ONE]
LEVELS = [1, 0, 2, 14, 15, 1000, 999, -1, -2, I32_MAX, I32_MIN, 2**32 + 5]
LEVEL_FLOATS = [2.5, 2.4, -0.5, -0.4, 3.5, -1.5, 1000.5, 0.49999997, NAN, 3e9, -3e9, 2147483648.0, INF]

TABLES = {
    **{p: _enum_table(WRAPS, [0, -1, 0x1234, E.GL_NEAREST]) for p in
       (E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_WRAP_T, E.GL_TEXTURE_WRAP_R)},
    E.GL_TEXTURE_MIN_FILTER: _enum_table(MINS, [E.GL_CLAMP_TO_EDGE, 0, -1]),
    E.GL_TEXTURE_MAG_FILTER: _enum_table([E.GL_NEAREST, E.GL_LINEAR], [E.GL_NEAREST_MIPMAP_NEAREST,
                                                                      E.GL_LINEAR_MIPMAP_LINEAR, 0]),
    E.GL_TEXTURE_COMPARE_MODE: _enum_table([E.GL_COMPARE_REF_TO_TEXTURE, E.GL_NONE], [E.GL_LEQUAL, 1]),
    E.GL_TEXTURE_COMPARE_FUNC: _enum_table(FUNCS, [E.GL_NONE, 0x1234]),
    E.GL_DEPTH_TEXTURE_MODE: _enum_table([E.GL_RED, E.GL_LUMINANCE, E.GL_INTENSITY, E.GL_ALPHA],
                                         [E.GL_RGBA, E.GL_DEPTH_COMPONENT, 0]),
    E.GL_DEPTH_STENCIL_TEXTURE_MODE: _enum_table([E.GL_STENCIL_INDEX, E.GL_DEPTH_COMPONENT], [E.GL_RED, 0]),
    **{p: _enum_table(SWZ, [E.GL_RGBA, 0x1234, -1]) for p in texparam.SWIZZLE_PNAMES},
    E.GL_TEXTURE_SRGB_DECODE_EXT: _enum_table([E.GL_SKIP_DECODE_EXT, E.GL_DECODE_EXT], [0x1234, 0]),
    GL_TEXTURE_REDUCTION_MODE: _enum_table([E.GL_MIN, E.GL_MAX, GL_WEIGHTED_AVERAGE], [0x1234, 0]),
    E.GL_TEXTURE_CUBE_MAP_SEAMLESS: _enum_table([1, 0], [2, 256, -1, 257, 0]),
    E.GL_GENERATE_MIPMAP: _enum_table([1, 0], [2, -1, 256, 0]),
    E.GL_TEXTURE_BASE_LEVEL: LEVELS + LEVEL_FLOATS + [0],
    E.GL_TEXTURE_MAX_LEVEL: [5] + LEVELS + LEVEL_FLOATS + [0, 1000],
    GL_TEXTURE_TILING_EXT: [0x9581, 0x9582, 0x1234, -3, 0x12345, 0, 38274.6, -3.0, NAN, 70000.7],
    **{p: FLOAT_INTS + FLOATS for p in
       (E.GL_TEXTURE_MIN_LOD, E.GL_TEXTURE_MAX_LOD, E.GL_TEXTURE_LOD_BIAS,
        E.GL_TEXTURE_MAX_ANISOTROPY, E.GL_TEXTURE_PRIORITY)},
    E.GL_TEXTURE_BORDER_COLOR: [
        (2.0, -1.0, 0.5, NAN), (1 / 3, 0.7, 1e-10, 0.999999), (-0.0, INF, -INF, 1e30), (SNAN, 0.25, 1.0, 0.0),
        (I32_MAX, I32_MIN, 0, 1), (1073741823, 1073741824, -1, -I32_MAX), (16777217, 12345, -3, 7),
        (1, -1, 1065353216, I32_MAX), (0x7F800001, -2**31, 0x3F000000, 2**32 - 1),
    ],
    E.GL_TEXTURE_SWIZZLE_RGBA: [
        (E.GL_ONE, E.GL_ZERO, E.GL_BLUE, E.GL_RED), (E.GL_ALPHA, E.GL_ONE, 0x1234, E.GL_GREEN),
        (0x1234, E.GL_RED, E.GL_RED, E.GL_RED), (E.GL_RED, E.GL_GREEN, E.GL_BLUE, -1),
        (E.GL_ONE + 0.7, E.GL_ZERO, E.GL_BLUE + 0.2, E.GL_RED - 0.3),
    ],
    # Read-only or foreign pnames: every setter refuses them.
    **{p: [0, 1, 2.0] for p in
       (E.GL_TEXTURE_RESIDENT, E.GL_TEXTURE_IMMUTABLE_FORMAT, E.GL_TEXTURE_IMMUTABLE_LEVELS,
        E.GL_TEXTURE_VIEW_MIN_LEVEL, E.GL_TEXTURE_VIEW_NUM_LAYERS, E.GL_IMAGE_FORMAT_COMPATIBILITY_TYPE,
        0x1006, 0x8B9D, E.GL_TEXTURE_WIDTH, 0x1234, 0x91A6)},
}

#: Every pname read back at the end of a sequence (the last four are
#: INVALID_ENUM on Mesa's compatibility profile).
GET_PNAMES = (
    E.GL_TEXTURE_MAG_FILTER, E.GL_TEXTURE_MIN_FILTER, E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_WRAP_T,
    E.GL_TEXTURE_WRAP_R, E.GL_TEXTURE_BORDER_COLOR, E.GL_TEXTURE_RESIDENT, E.GL_TEXTURE_PRIORITY,
    E.GL_TEXTURE_MIN_LOD, E.GL_TEXTURE_MAX_LOD, E.GL_TEXTURE_BASE_LEVEL, E.GL_TEXTURE_MAX_LEVEL,
    E.GL_TEXTURE_MAX_ANISOTROPY, E.GL_GENERATE_MIPMAP, E.GL_TEXTURE_COMPARE_MODE, E.GL_TEXTURE_COMPARE_FUNC,
    E.GL_DEPTH_TEXTURE_MODE, E.GL_DEPTH_STENCIL_TEXTURE_MODE, E.GL_TEXTURE_LOD_BIAS,
    *texparam.SWIZZLE_PNAMES, E.GL_TEXTURE_SWIZZLE_RGBA, E.GL_TEXTURE_CUBE_MAP_SEAMLESS,
    E.GL_TEXTURE_IMMUTABLE_FORMAT, E.GL_TEXTURE_IMMUTABLE_LEVELS, E.GL_TEXTURE_VIEW_MIN_LEVEL,
    E.GL_TEXTURE_VIEW_NUM_LEVELS, E.GL_TEXTURE_VIEW_MIN_LAYER, E.GL_TEXTURE_VIEW_NUM_LAYERS,
    E.GL_TEXTURE_SRGB_DECODE_EXT, GL_TEXTURE_REDUCTION_MODE, E.GL_IMAGE_FORMAT_COMPATIBILITY_TYPE,
    GL_TEXTURE_TILING_EXT, 0x1006, 0x8B9D, E.GL_TEXTURE_WIDTH, 0x91A6,
)
SETTERS = ("i", "f", "iv", "fv", "Iiv", "Iuiv")
GETTERS = {"iv": np.int32, "fv": np.float32, "Iiv": np.int32, "Iuiv": np.uint32}


# ---------------------------------------------------------------------------
# The harness: the same calls on both devices, every result recorded.
# ---------------------------------------------------------------------------


def soft_gl():
    """pygl_soft's entry points, gathered from the modules that define them."""
    ns = SimpleNamespace()
    for module in (textures, texparam, samplers, queries):
        for name in module.__all__:
            setattr(ns, name, getattr(module, name))
    return ns


def _wrap(v: int) -> int:
    return ((int(v) + 2**31) & 0xFFFFFFFF) - 2**31


def _is_int(v) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool)


def _vector(value):
    return tuple(value) if isinstance(value, tuple) else (value, 0, 0, 0)


def _array(vec, dtype):
    out = np.zeros(4, dtype)
    for i, v in enumerate(vec):
        if dtype == np.float32:
            out[i] = v  # a numpy float32 (the signalling NaN) keeps its bits
        elif dtype == np.uint32:
            out[i] = int(v) & 0xFFFFFFFF
        else:
            out[i] = _wrap(v)
    return out


def variant_values(variant: str, table) -> list:
    """The table entries a setter variant can pass (ints for the int ones)."""
    if variant in ("i", "iv", "Iiv", "Iuiv"):
        return [v for v in table if all(_is_int(x) for x in _vector(v))]
    return [v for v in table if variant == "fv" or not isinstance(v, tuple)] or [v[0] for v in table]


class Recorder:
    """Runs calls on one device and records what GL answered."""

    def __init__(self, gl, dsa: bool):
        self.gl, self.dsa, self.log = gl, dsa, []

    def error(self, label):
        self.log.append((label, "error", int(self.gl.glGetError())))

    def set(self, handle, target, variant, pname, value):
        gl, vec = self.gl, _vector(value)
        prefix = "glTextureParameter" if self.dsa else "glTexParameter"
        first = handle if self.dsa else target
        if variant == "i":
            getattr(gl, prefix + "i")(first, pname, int(vec[0]))
        elif variant == "f":
            scalar = vec[0]
            getattr(gl, prefix + "f")(first, pname, float(scalar))
        else:
            dtype = {"iv": np.int32, "fv": np.float32, "Iiv": np.int32, "Iuiv": np.uint32}[variant]
            getattr(gl, prefix + variant)(first, pname, _array(vec, dtype))
        self.error(("set", target, pname, variant, repr(value)))

    def get(self, handle, target, pname, variant):
        out = np.zeros(4, GETTERS[variant])
        name = ("glGetTextureParameter" if self.dsa else "glGetTexParameter") + variant
        getattr(self.gl, name)(handle if self.dsa else target, pname, out)
        label = ("get", target, pname, variant)
        self.log.append((label, "value", tuple(out.view(np.uint32).tolist())))
        self.error(label)

    def get_all(self, handle, target, pnames):
        for pname in pnames:
            for variant in GETTERS:
                self.get(handle, target, pname, variant)


def new_texture(gl, target):
    name = gl.glGenTextures(1)
    gl.glBindTexture(target, name)
    return int(name)


def run_sequence(rec: Recorder, target, pname, variant, values):
    """One fresh texture, every value in turn, then a full read-back."""
    handle = new_texture(rec.gl, target)
    for value in values:
        rec.set(handle, target, variant, pname, value)
        for getter in GETTERS:
            if pname in GET_PNAMES:
                rec.get(handle, target, pname, getter)
    rec.get_all(handle, target, GET_PNAMES)
    rec.gl.glBindTexture(target, 0)
    rec.gl.glDeleteTextures(np.array([handle], np.uint32))


def compare(mesa_log, soft_log):
    """Assert the two logs agree; return the number of results compared."""
    assert len(mesa_log) == len(soft_log)
    bad = [(m, s) for m, s in zip(mesa_log, soft_log) if m != s]
    detail = "\n".join(f"  {m[0]}: mesa {m[1]}={_show(m)} soft {_show(s)}" for m, s in bad[:15])
    assert not bad, f"{len(bad)} of {len(mesa_log)} results differ:\n{detail}"
    return len(mesa_log)


def _show(entry):
    if entry[1] == "error":
        return hex(entry[2])
    return "[" + ", ".join(hex(v) for v in entry[2]) + "]"


@pytest.fixture(scope="module")
def mesa_fbo(mesa):
    """Bind a validated RGBA8 FBO on Mesa for the module (border clamping)."""
    gl = mesa
    while gl.glGetError():
        pass
    fbo, rbo = gl.glGenFramebuffers(1), gl.glGenRenderbuffers(1)
    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, rbo)
    gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, gl.GL_RGBA8, 4, 4)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_RENDERBUFFER, rbo)
    assert gl.glCheckFramebufferStatus(gl.GL_FRAMEBUFFER) == gl.GL_FRAMEBUFFER_COMPLETE
    yield gl
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    gl.glDeleteFramebuffers(1, [fbo])
    gl.glDeleteRenderbuffers(1, [rbo])
    while gl.glGetError():
        pass


@pytest.fixture
def soft():
    """A fresh current context; overrides conftest's ``soft`` to hand out the
    entry points straight from their modules (:func:`soft_gl`)."""
    pygl_soft.create_context(8, 8)
    yield soft_gl()
    pygl_soft.make_current(None)


def _run_target(mesa_gl, soft, target, dsa, setters=SETTERS):
    logs = []
    for gl in (mesa_gl, soft):
        rec = Recorder(gl, dsa)
        for pname, table in TABLES.items():
            for variant in setters:
                run_sequence(rec, target, pname, variant, variant_values(variant, table))
        logs.append(rec.log)
    return compare(*logs)


@pytest.mark.parametrize("target", TARGETS, ids=lambda t: f"0x{t:04X}")
def test_tex_parameter_tables_match_mesa(mesa_fbo, soft, target):
    count = _run_target(mesa_fbo, soft, target, dsa=False)
    print(f"target 0x{target:04X}: {count} results compared")


@pytest.mark.parametrize("target", DSA_TARGETS, ids=lambda t: f"0x{t:04X}")
def test_texture_parameter_dsa_tables_match_mesa(mesa_fbo, soft, target):
    count = _run_target(mesa_fbo, soft, target, dsa=True)
    print(f"DSA target 0x{target:04X}: {count} results compared")


# ---------------------------------------------------------------------------
# Targets, units, objects and conventions.
# ---------------------------------------------------------------------------


def _both(mesa_gl, soft, script):
    """Run ``script(gl, rec)`` on both devices and compare the records."""
    logs = []
    for gl in (mesa_gl, soft):
        rec = Recorder(gl, dsa=False)
        script(gl, rec)
        logs.append(rec.log)
    return compare(*logs)


def test_bad_targets_and_names(mesa_fbo, soft):
    def script(gl, rec):
        for target in (E.GL_TEXTURE_BUFFER, E.GL_PROXY_TEXTURE_2D, 0x1234, E.GL_TEXTURE_CUBE_MAP_POSITIVE_X):
            gl.glTexParameteri(target, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
            rec.error(("seti", target))
            gl.glTexParameterfv(target, E.GL_TEXTURE_BORDER_COLOR, np.zeros(4, np.float32))
            rec.error(("setfv", target))
            rec.get(0, target, E.GL_TEXTURE_BORDER_COLOR, "iv")
            rec.get(0, target, E.GL_TEXTURE_MIN_FILTER, "fv")
        # DSA: unknown name, name 0, a name never bound, a buffer texture.
        fresh = int(gl.glGenTextures(1))
        buf = new_texture(gl, E.GL_TEXTURE_BUFFER)
        gl.glBindTexture(E.GL_TEXTURE_BUFFER, 0)
        rec.dsa = True
        for role, name in (("zero", 0), ("unknown", 987654), ("never bound", fresh), ("buffer", buf)):
            gl.glTextureParameteri(name, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
            rec.error(("dsa seti", role))
            gl.glTextureParameterIiv(name, E.GL_TEXTURE_BORDER_COLOR, np.zeros(4, np.int32))
            rec.error(("dsa Iiv", role))
            rec.get(name, role, E.GL_TEXTURE_MIN_FILTER, "iv")
        gl.glDeleteTextures(np.array([fresh, buf], np.uint32))

    _both(mesa_fbo, soft, script)


def test_active_unit_and_default_object(mesa_fbo, soft):
    """Parameters go to the texture bound on the active unit; name 0 too."""

    def script(gl, rec):
        gl.glActiveTexture(E.GL_TEXTURE3)
        name = new_texture(gl, E.GL_TEXTURE_2D)
        gl.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAX_LEVEL, 7)
        rec.error("set on unit 3")
        rec.get(name, E.GL_TEXTURE_2D, E.GL_TEXTURE_MAX_LEVEL, "iv")
        gl.glActiveTexture(E.GL_TEXTURE0)
        gl.glBindTexture(E.GL_TEXTURE_2D, 0)  # the default object
        rec.get(0, E.GL_TEXTURE_2D, E.GL_TEXTURE_MAX_LEVEL, "iv")
        gl.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAX_LEVEL, 9)
        gl.glTexParameterf(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_LOD, -3.5)
        rec.error("set default")
        rec.get_all(0, E.GL_TEXTURE_2D, GET_PNAMES)
        gl.glActiveTexture(E.GL_TEXTURE3)
        rec.get_all(name, E.GL_TEXTURE_2D, GET_PNAMES)
        # Put the default object back as it was for later tests.
        gl.glActiveTexture(E.GL_TEXTURE0)
        gl.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAX_LEVEL, 1000)
        gl.glTexParameterf(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_LOD, -1000.0)
        gl.glActiveTexture(E.GL_TEXTURE3)
        gl.glBindTexture(E.GL_TEXTURE_2D, 0)
        gl.glActiveTexture(E.GL_TEXTURE0)
        gl.glDeleteTextures(np.array([name], np.uint32))
        rec.error("end")

    _both(mesa_fbo, soft, script)


def test_immutable_texture_clamps_levels(mesa_fbo, soft):
    """ARB_texture_storage: base/max level clamp to the storage's levels and
    TILING is refused. pygl_soft's object is marked immutable by hand (its
    glTexStorage lives in teximage.py)."""

    def script(gl, rec):
        name = new_texture(gl, E.GL_TEXTURE_2D)
        if gl is mesa_fbo:
            gl.glTexStorage2D(E.GL_TEXTURE_2D, 3, E.GL_RGBA8, 4, 4)
        else:
            tex = pygl_soft.current_context().bound_texture(E.GL_TEXTURE_2D)
            # What glTexStorage2D(levels=3) sets on Mesa (view levels/layers too).
            tex.immutable_format, tex.immutable_levels = True, 3
            tex.view_num_levels, tex.view_num_layers = 3, 1
        rec.error("storage")
        for pname, value in ((E.GL_TEXTURE_BASE_LEVEL, 7), (E.GL_TEXTURE_MAX_LEVEL, 0),
                             (E.GL_TEXTURE_MAX_LEVEL, 9), (E.GL_TEXTURE_BASE_LEVEL, 1),
                             (E.GL_TEXTURE_MAX_LEVEL, 0), (E.GL_TEXTURE_BASE_LEVEL, 2),
                             (GL_TEXTURE_TILING_EXT, 0x9582)):
            rec.set(name, E.GL_TEXTURE_2D, "i", pname, value)
            rec.get_all(name, E.GL_TEXTURE_2D, (E.GL_TEXTURE_BASE_LEVEL, E.GL_TEXTURE_MAX_LEVEL))
        rec.get_all(name, E.GL_TEXTURE_2D, GET_PNAMES)
        gl.glDeleteTextures(np.array([name], np.uint32))

    _both(mesa_fbo, soft, script)


def test_border_color_without_clamping(mesa_fbo, soft):
    """With GL_CLAMP_FRAGMENT_COLOR FALSE, glGetTexParameterfv returns the
    stored floats (NaN, negatives, > 1) unclamped."""
    ctx = pygl_soft.current_context()

    def script(gl, rec):
        if gl is mesa_fbo:
            gl.glClampColor(E.GL_CLAMP_FRAGMENT_COLOR, E.GL_FALSE)
        else:
            ctx.clamp_fragment_color = E.GL_FALSE
        name = new_texture(gl, E.GL_TEXTURE_2D)
        for value in TABLES[E.GL_TEXTURE_BORDER_COLOR]:
            rec.set(name, E.GL_TEXTURE_2D, "fv", E.GL_TEXTURE_BORDER_COLOR, value)
            rec.get_all(name, E.GL_TEXTURE_2D, (E.GL_TEXTURE_BORDER_COLOR,))
        if gl is mesa_fbo:
            gl.glClampColor(E.GL_CLAMP_FRAGMENT_COLOR, E.GL_FIXED_ONLY)
        gl.glDeleteTextures(np.array([name], np.uint32))
        rec.error("end")

    _both(mesa_fbo, soft, script)


def test_pyopengl_return_conventions(mesa_fbo, soft):
    """Scalars for one value, 4-arrays for vectors, dtypes as PyOpenGL's."""
    for gl in (mesa_fbo, soft):
        new_texture(gl, E.GL_TEXTURE_2D)
    for pname in (E.GL_TEXTURE_MIN_FILTER, E.GL_TEXTURE_MIN_LOD, E.GL_TEXTURE_BORDER_COLOR,
                  E.GL_TEXTURE_SWIZZLE_RGBA, 0x1006):
        for suffix in GETTERS:
            got = [getattr(gl, "glGetTexParameter" + suffix)(E.GL_TEXTURE_2D, pname) for gl in (mesa_fbo, soft)]
            errors = [int(gl.glGetError()) for gl in (mesa_fbo, soft)]
            assert type(got[0]) is type(got[1]), (hex(pname), suffix, got)
            assert np.asarray(got[0]).dtype == np.asarray(got[1]).dtype
            assert np.asarray(got[0]).shape == np.asarray(got[1]).shape
            assert np.array_equal(np.asarray(got[0]).view(np.uint32), np.asarray(got[1]).view(np.uint32))
            assert errors[0] == errors[1]
    # The DSA getters fill the array and return None.
    for gl in (mesa_fbo, soft):
        out = np.zeros(4, np.int32)
        assert gl.glGetTextureParameteriv(int(gl.glGetIntegerv(E.GL_TEXTURE_BINDING_2D)), E.GL_TEXTURE_MIN_FILTER,
                                          out) is None
        assert out[0] == E.GL_NEAREST_MIPMAP_LINEAR
    # glTexParameteri refuses a float argument, as ctypes does.
    for gl in (mesa_fbo, soft):
        with pytest.raises(Exception):
            gl.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAX_LEVEL, 7.0)
        assert gl.glGetError() == 0
        gl.glBindTexture(E.GL_TEXTURE_2D, 0)


def test_conversion_helpers():
    """The C conversions measured on Mesa (see the module docstring)."""
    c = texparam
    assert [c.lclampf(v) for v in (2.5, -2.5, 2.6, NAN, INF, -INF, 3e9)] == [3, -3, 3, I32_MIN, I32_MAX, I32_MIN,
                                                                               I32_MAX]
    assert [c.round_param(v) for v in (2.5, -0.4, -0.5, NAN, 3e9, 2147483648.0)] == [3, 0, -1, I32_MIN, I32_MAX,
                                                                                   I32_MIN]
    assert [c.c_int(v) for v in (2.9, -2.9, NAN, 3e9)] == [2, -2, I32_MIN, I32_MIN]
    assert [c.c_uint(v) for v in (-2.5, 5e9, NAN, 1e19)] == [0xFFFFFFFE, 705032704, 0, 0]
    assert c.wrap_int32(c.lround(3e9)) == -1294967296 and c.wrap_int32(c.lround(NAN)) == 0
    assert c.float_to_int(0.5) == 1073741823 and c.float_to_int(2.0) == I32_MIN
    assert c.int_to_float(16777217) == np.float32(0.0078125) and c.int_to_float(0) == np.float32(2.3283064e-10)
    assert c.clamp01(NAN) == 0.0 and math.copysign(1, c.clamp01(-0.0)) == 1
