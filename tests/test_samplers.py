"""Sampler objects against Mesa 22.3 llvmpipe.

The parameter tables run as in tests/test_texparam.py: a fresh sampler per
(pname, variant) sequence, every value in turn with glGetError and the
pname read back through glGetSamplerParameter{iv,fv,Iiv,Iuiv} after each
call, and every pname in every variant at the end. Names, binding, deletion
and the unit/texture interplay are compared call by call.
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

import pygl_soft
from pygl_soft.core import enums as E
from pygl_soft.core import queries, samplers, texparam, textures
from pygl_soft.core.samplers import effective_sampler, get_sampler_binding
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
MAX_UNITS = 192  # GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS on llvmpipe

FLOAT_JUNK = [NAN, INF, -INF, 3e9, -3e9, 2147483648.0, 0.4, -0.4, -0.6, 1e30]
FLOATS = [
    2.5, 2.6, -2.5, -2.6, 0.5, -0.5, 1.5, 1 / 3, 1e-10, 0.999, 1.0, 0.0, -0.0, 16.0, 17.3, 20.0, -20.0,
    1000.0, -1000.0, 2147483520.0, 2147483648.0, 3e9, -3e9, 5e9, 4294967296.0, 1e19, -1e19, 1e30, NAN, INF, -INF,
]
FLOAT_INTS = [0, 1, -1, 2, 16, 17, 1000, -1000, 16777217, I32_MAX, I32_MIN, 2**32 + 5, 2**32 - 1]


def _enum_table(valid, invalid):
    floats = [v + d for v in valid[:2] for d in (0.4, 0.5, -0.5, 0.7, -0.7)]
    return list(valid) + list(invalid) + floats + FLOAT_JUNK


WRAPS = [E.GL_CLAMP_TO_EDGE, E.GL_REPEAT, E.GL_CLAMP, E.GL_CLAMP_TO_BORDER, E.GL_MIRRORED_REPEAT,
         GL_MIRROR_CLAMP_EXT, E.GL_MIRROR_CLAMP_TO_EDGE, GL_MIRROR_CLAMP_TO_BORDER_EXT]
MINS = [E.GL_NEAREST, E.GL_LINEAR, E.GL_NEAREST_MIPMAP_NEAREST, E.GL_LINEAR_MIPMAP_NEAREST,
        E.GL_NEAREST_MIPMAP_LINEAR, E.GL_LINEAR_MIPMAP_LINEAR]
FUNCS = [E.GL_NEVER, E.GL_LESS, E.GL_EQUAL, E.GL_LEQUAL, E.GL_GREATER, E.GL_NOTEQUAL, E.GL_GEQUAL, E.GL_ALWAYS]

TABLES = {
    **{p: _enum_table(WRAPS, [0, -1, 0x1234, E.GL_NEAREST]) for p in
       (E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_WRAP_T, E.GL_TEXTURE_WRAP_R)},
    E.GL_TEXTURE_MIN_FILTER: _enum_table(MINS, [E.GL_CLAMP_TO_EDGE, 0, -1]),
    E.GL_TEXTURE_MAG_FILTER: _enum_table([E.GL_NEAREST, E.GL_LINEAR], [E.GL_LINEAR_MIPMAP_LINEAR, 10497, -5]),
    E.GL_TEXTURE_COMPARE_MODE: _enum_table([E.GL_COMPARE_REF_TO_TEXTURE, E.GL_NONE], [E.GL_LEQUAL, 1]),
    E.GL_TEXTURE_COMPARE_FUNC: _enum_table(FUNCS, [E.GL_NONE, 0x1234]),
    E.GL_TEXTURE_SRGB_DECODE_EXT: _enum_table([E.GL_SKIP_DECODE_EXT, E.GL_DECODE_EXT], [0x1234, 0, -1]),
    GL_TEXTURE_REDUCTION_MODE: _enum_table([E.GL_MIN, E.GL_MAX, GL_WEIGHTED_AVERAGE], [0x1234, 0]),
    E.GL_TEXTURE_CUBE_MAP_SEAMLESS: [1, 0, 2, 256, 257, -1, -256, 0, 1.9, 2.0, 256.0, 257.0, -1.0, 0.5, NAN,
                                     3e9, -0.5, 0.0, 255.0, 511.0],
    **{p: FLOAT_INTS + FLOATS for p in
       (E.GL_TEXTURE_MIN_LOD, E.GL_TEXTURE_MAX_LOD, E.GL_TEXTURE_LOD_BIAS, E.GL_TEXTURE_MAX_ANISOTROPY)},
    E.GL_TEXTURE_BORDER_COLOR: [
        (2.0, -1.0, 0.5, NAN), (1 / 3, 0.7, 1e-10, 0.999999), (-0.0, INF, -INF, 1e30), (SNAN, 0.25, 1.0, 0.0),
        (I32_MAX, I32_MIN, 0, 1), (1073741823, 1073741824, -1, -I32_MAX), (16777217, 12345, -3, 7),
        (1, -1, 1065353216, I32_MAX), (0x7F800001, -2**31, 0x3F000000, 2**32 - 1),
    ],
    # Texture-only, read-only and foreign pnames: INVALID_ENUM for samplers.
    **{p: [0, 1, 2.0] for p in
       (E.GL_TEXTURE_BASE_LEVEL, E.GL_TEXTURE_MAX_LEVEL, E.GL_TEXTURE_SWIZZLE_R, E.GL_TEXTURE_SWIZZLE_RGBA,
        E.GL_TEXTURE_PRIORITY, E.GL_GENERATE_MIPMAP, E.GL_DEPTH_TEXTURE_MODE, E.GL_DEPTH_STENCIL_TEXTURE_MODE,
        GL_TEXTURE_TILING_EXT, E.GL_TEXTURE_RESIDENT, E.GL_TEXTURE_IMMUTABLE_FORMAT, 0x1234)},
}

GET_PNAMES = (
    E.GL_TEXTURE_WRAP_S, E.GL_TEXTURE_WRAP_T, E.GL_TEXTURE_WRAP_R, E.GL_TEXTURE_MIN_FILTER,
    E.GL_TEXTURE_MAG_FILTER, E.GL_TEXTURE_MIN_LOD, E.GL_TEXTURE_MAX_LOD, E.GL_TEXTURE_LOD_BIAS,
    E.GL_TEXTURE_COMPARE_MODE, E.GL_TEXTURE_COMPARE_FUNC, E.GL_TEXTURE_MAX_ANISOTROPY, E.GL_TEXTURE_BORDER_COLOR,
    E.GL_TEXTURE_CUBE_MAP_SEAMLESS, E.GL_TEXTURE_SRGB_DECODE_EXT, GL_TEXTURE_REDUCTION_MODE,
    # not sampler state: INVALID_ENUM
    E.GL_TEXTURE_BASE_LEVEL, E.GL_TEXTURE_MAX_LEVEL, E.GL_TEXTURE_SWIZZLE_RGBA, E.GL_TEXTURE_PRIORITY,
    GL_TEXTURE_TILING_EXT, E.GL_TEXTURE_RESIDENT,
)
SETTERS = ("i", "f", "iv", "fv", "Iiv", "Iuiv")
GETTERS = {"iv": np.int32, "fv": np.float32, "Iiv": np.int32, "Iuiv": np.uint32}


def soft_gl():
    """pygl_soft's entry points, gathered from the modules that define them."""
    ns = SimpleNamespace()
    for module in (textures, texparam, samplers, queries):
        for name in module.__all__:
            setattr(ns, name, getattr(module, name))
    return ns


def _is_int(v) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool)


def _vector(value):
    return tuple(value) if isinstance(value, tuple) else (value, 0, 0, 0)


def _array(vec, dtype):
    out = np.zeros(4, dtype)
    for i, v in enumerate(vec):
        if dtype == np.float32:
            out[i] = v
        elif dtype == np.uint32:
            out[i] = int(v) & 0xFFFFFFFF
        else:
            out[i] = ((int(v) + 2**31) & 0xFFFFFFFF) - 2**31
    return out


def variant_values(variant: str, table) -> list:
    if variant in ("i", "iv", "Iiv", "Iuiv"):
        return [v for v in table if all(_is_int(x) for x in _vector(v))]
    return [v for v in table if variant == "fv" or not isinstance(v, tuple)] or [v[0] for v in table]


class Recorder:
    """Runs sampler calls on one device and records what GL answered."""

    def __init__(self, gl):
        self.gl, self.log = gl, []

    def error(self, label):
        self.log.append((label, "error", int(self.gl.glGetError())))

    def value(self, label, value):
        self.log.append((label, "value", value))

    def set(self, sampler, variant, pname, value):
        gl, vec = self.gl, _vector(value)
        if variant == "i":
            gl.glSamplerParameteri(sampler, pname, int(vec[0]))
        elif variant == "f":
            gl.glSamplerParameterf(sampler, pname, float(vec[0]))
        else:
            dtype = {"iv": np.int32, "fv": np.float32, "Iiv": np.int32, "Iuiv": np.uint32}[variant]
            getattr(gl, "glSamplerParameter" + variant)(sampler, pname, _array(vec, dtype))
        self.error(("set", pname, variant, repr(value)))

    def get(self, sampler, pname, variant, label=None):
        out = np.zeros(4, GETTERS[variant])
        getattr(self.gl, "glGetSamplerParameter" + variant)(sampler, pname, out)
        label = label or ("get", pname, variant)
        self.value(label, tuple(out.view(np.uint32).tolist()))
        self.error(label)

    def get_all(self, sampler, pnames=GET_PNAMES):
        for pname in pnames:
            for variant in GETTERS:
                self.get(sampler, pname, variant)

    def binding(self, unit):
        """GL_SAMPLER_BINDING of ``unit`` (relative to ``self.base``)."""
        self.gl.glActiveTexture(E.GL_TEXTURE0 + unit)
        if isinstance(self.gl, SimpleNamespace):
            name = get_sampler_binding(pygl_soft.current_context())[0]
        else:
            name = int(self.gl.glGetIntegerv(E.GL_SAMPLER_BINDING))
        self.gl.glActiveTexture(E.GL_TEXTURE0)
        self.value(("binding", unit), name - self.base if name else 0)
        self.error(("binding", unit))


def compare(mesa_log, soft_log):
    """Assert the two logs agree; return the number of results compared."""
    assert len(mesa_log) == len(soft_log)
    bad = [(m, s) for m, s in zip(mesa_log, soft_log) if m != s]
    detail = "\n".join(f"  {m[0]}: mesa {m[2]!r} soft {s[2]!r}" for m, s in bad[:15])
    assert not bad, f"{len(bad)} of {len(mesa_log)} results differ:\n{detail}"
    return len(mesa_log)


@pytest.fixture
def soft():
    """A fresh current context; overrides conftest's ``soft`` to hand out the
    entry points straight from their modules (:func:`soft_gl`)."""
    pygl_soft.create_context(8, 8)
    yield soft_gl()
    pygl_soft.make_current(None)


def _both(mesa, soft, script):
    logs = []
    for gl in (mesa, soft):
        rec = Recorder(gl)
        script(gl, rec)
        logs.append(rec.log)
    return compare(*logs)


@pytest.mark.parametrize("variant", SETTERS)
def test_sampler_parameter_tables_match_mesa(mesa_clean, soft, variant):
    def script(gl, rec):
        for pname, table in TABLES.items():
            sampler = gl.glGenSamplers(1)
            for value in variant_values(variant, table):
                rec.set(sampler, variant, pname, value)
                if pname in GET_PNAMES:
                    for getter in GETTERS:
                        rec.get(sampler, pname, getter)
            rec.get_all(sampler)
            gl.glDeleteSamplers(1, np.array([sampler], np.uint32))

    count = _both(mesa_clean, soft, script)
    print(f"glSamplerParameter{variant}: {count} results compared")


def test_names_and_is_sampler(mesa_clean, soft):
    """glGenSamplers' return conventions, MaxKey+1 names, glIsSampler."""

    def script(gl, rec):
        first = gl.glGenSamplers(1)
        rec.base = int(first)
        rec.value("type 1", (type(first).__name__, np.asarray(first).dtype.name))
        three = gl.glGenSamplers(3)
        rec.value("gen 3", (type(three).__name__, three.dtype.name, [int(v) - rec.base for v in three]))
        none = gl.glGenSamplers(0)
        rec.value("gen 0", (type(none).__name__, none.dtype.name, none.shape))
        with pytest.raises(ValueError):
            gl.glGenSamplers(-1)
        rec.error("gen")
        rec.value("is", [int(gl.glIsSampler(n)) for n in (first, *three, 0, rec.base + 100)])
        gl.glDeleteSamplers(2, np.array([three[1], three[2]], np.uint32))
        rec.error("delete")
        rec.value("is after delete", [int(gl.glIsSampler(n)) for n in (first, *three)])
        again = gl.glGenSamplers(2)
        rec.value("names not reused", [int(v) - rec.base for v in again])
        gl.glDeleteSamplers(-1, np.array([first], np.uint32))
        rec.error("delete -1")
        gl.glDeleteSamplers(3, np.array([0, rec.base + 1000, three[1]], np.uint32))
        rec.error("delete 0, unknown, deleted")
        gl.glDeleteSamplers(0, np.array([first], np.uint32))
        rec.value("delete 0 names", int(gl.glIsSampler(first)))
        gl.glDeleteSamplers(4, np.array([first, three[0], *again], np.uint32))
        rec.error("delete rest")
        # A texture name is not a sampler name.
        tex = gl.glGenTextures(1)
        gl.glBindTexture(E.GL_TEXTURE_2D, tex)
        rec.value("texture is not sampler", int(gl.glIsSampler(rec.base + 200)))
        gl.glBindTexture(E.GL_TEXTURE_2D, 0)
        gl.glDeleteTextures(np.array([tex], np.uint32))
        rec.error("end")

    _both(mesa_clean, soft, script)


def test_bind_and_delete_unbinds_every_unit(mesa_clean, soft):
    def script(gl, rec):
        a, b = (int(v) for v in gl.glGenSamplers(2))
        rec.base = a
        for unit, name in ((0, a), (5, b), (MAX_UNITS - 1, a), (31, a)):
            gl.glBindSampler(unit, name)
            rec.error(("bind", unit))
        gl.glBindSampler(MAX_UNITS, a)
        rec.error("bind unit 192")
        gl.glBindSampler(2**31, a)
        rec.error("bind unit 2**31")
        gl.glBindSampler(1, a + 1000)
        rec.error("bind unknown name")
        for unit in (0, 1, 5, 31, MAX_UNITS - 1):
            rec.binding(unit)
        gl.glBindSampler(31, 0)
        rec.error("unbind 31")
        rec.binding(31)
        gl.glDeleteSamplers(1, np.array([a], np.uint32))
        rec.error("delete a")
        for unit in (0, 5, MAX_UNITS - 1):
            rec.binding(unit)
        gl.glBindSampler(0, a)
        rec.error("bind deleted")
        # Parameters of a deleted, unknown or zero sampler: INVALID_OPERATION.
        for role, name in (("deleted", a), ("zero", 0), ("unknown", a + 1000)):
            gl.glSamplerParameteri(name, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
            rec.error(("set", role))
            gl.glSamplerParameteri(name, 0x1234, 0)
            rec.error(("set bad pname", role))
            gl.glSamplerParameterfv(name, E.GL_TEXTURE_BORDER_COLOR, np.ones(4, np.float32))
            rec.error(("setfv", role))
            for variant in GETTERS:
                rec.get(name, E.GL_TEXTURE_BORDER_COLOR, variant, ("get", role, variant))
        gl.glDeleteSamplers(1, np.array([b], np.uint32))
        rec.binding(5)

    _both(mesa_clean, soft, script)


def test_sampler_leaves_texture_parameters_alone(mesa_clean, soft):
    """A bound sampler changes what a draw samples with, never what
    glGetTexParameter reports for the texture."""

    def script(gl, rec):
        tex = gl.glGenTextures(1)
        gl.glActiveTexture(E.GL_TEXTURE2)
        gl.glBindTexture(E.GL_TEXTURE_2D, tex)
        gl.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
        sampler = gl.glGenSamplers(1)
        gl.glSamplerParameteri(sampler, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR)
        gl.glSamplerParameterf(sampler, E.GL_TEXTURE_MIN_LOD, 2.0)
        gl.glBindSampler(2, sampler)
        rec.error("setup")
        for pname in (E.GL_TEXTURE_MIN_FILTER, E.GL_TEXTURE_MIN_LOD):
            out = np.zeros(4, np.int32)
            gl.glGetTexParameteriv(E.GL_TEXTURE_2D, pname, out)
            rec.value(("texture", pname), out.tolist())
        gl.glBindSampler(2, 0)
        gl.glBindTexture(E.GL_TEXTURE_2D, 0)
        gl.glActiveTexture(E.GL_TEXTURE0)
        gl.glDeleteSamplers(1, np.array([sampler], np.uint32))
        gl.glDeleteTextures(np.array([tex], np.uint32))
        rec.error("end")

    _both(mesa_clean, soft, script)


def test_effective_sampler(soft):
    """The sampler bound to a unit overrides the texture's sampling state."""
    ctx = pygl_soft.current_context()
    tex_name = soft.glGenTextures(1)
    soft.glBindTexture(E.GL_TEXTURE_2D, tex_name)
    soft.glTexParameterf(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_LOD, 1.0)
    tex = ctx.bound_texture(E.GL_TEXTURE_2D)
    sampler = soft.glGenSamplers(1)
    soft.glSamplerParameterf(sampler, E.GL_TEXTURE_MIN_LOD, 3.0)
    assert effective_sampler(ctx, 2, tex) is tex.sampler
    soft.glBindSampler(2, sampler)
    state = effective_sampler(ctx, 2, tex)
    assert state is ctx.samplers.get(int(sampler)).state and state.min_lod == 3.0
    assert effective_sampler(ctx, 0, tex).min_lod == 1.0
    soft.glActiveTexture(E.GL_TEXTURE2)
    assert get_sampler_binding(ctx) == [int(sampler)]
    soft.glActiveTexture(E.GL_TEXTURE0)
    assert get_sampler_binding(ctx) == [0]
    soft.glBindSampler(2, 0)
    assert effective_sampler(ctx, 2, tex) is tex.sampler
    soft.glBindSampler(2, sampler)
    soft.glDeleteSamplers(1, [sampler])
    assert effective_sampler(ctx, 2, tex) is tex.sampler
    assert soft.glGetError() == E.GL_NO_ERROR


def test_pyopengl_return_conventions(mesa_clean, soft):
    """Scalars for one value, a 4-array for the border colour, dtypes as PyOpenGL's."""
    names = [gl.glGenSamplers(1) for gl in (mesa_clean, soft)]
    for pname in (E.GL_TEXTURE_MIN_FILTER, E.GL_TEXTURE_MIN_LOD, E.GL_TEXTURE_BORDER_COLOR, E.GL_TEXTURE_BASE_LEVEL):
        for suffix in GETTERS:
            got = [getattr(gl, "glGetSamplerParameter" + suffix)(n, pname) for gl, n in zip((mesa_clean, soft), names)]
            errors = [int(gl.glGetError()) for gl in (mesa_clean, soft)]
            assert type(got[0]) is type(got[1]), (hex(pname), suffix, got)
            assert np.asarray(got[0]).dtype == np.asarray(got[1]).dtype
            assert np.asarray(got[0]).shape == np.asarray(got[1]).shape
            assert np.array_equal(np.asarray(got[0]).view(np.uint32), np.asarray(got[1]).view(np.uint32))
            assert errors[0] == errors[1]
    for gl, n in zip((mesa_clean, soft), names):
        assert gl.glIsSampler(n) == 1 and type(gl.glIsSampler(n)) is int
        gl.glDeleteSamplers(1, np.array([n], np.uint32))
