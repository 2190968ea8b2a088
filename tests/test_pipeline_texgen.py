"""glNormal, glTexGen and the texgen vertex stage against Mesa llvmpipe (conformance/scenes_texgen.py).

* glNormal3{b,d,f,i,s}[v]: the current normal read back bit for bit;
* glTexGen{i,f,d}[v] / glGetTexGen{iv,fv,dv} and glEnable(GL_TEXTURE_GEN_*):
  every value and error code after each call of a script equals Mesa's,
  eye planes bit for bit under modelviews of every matrix type;
* generated coordinates (after the texture matrix) bit for bit with Mesa's,
  captured with GL feedback mode: every mode, NORMALIZE / RESCALE_NORMAL,
  eight modelviews (Mesa's inverse routine follows the matrix flags);
* pixels: spheres with SPHERE_MAP, projected EYE_LINEAR / OBJECT_LINEAR
  textures, every pixel equal.
"""
import numpy as np
import pytest

from conformance import scenes_texgen as T
from pygl_soft.core import enums as E
from pygl_soft.pipeline.texgen import GEN_CAPS

F32 = np.float32


def _both(mesa_fn_script):
    """Run ``script(g, out)`` on pygl_soft and on a fresh Mesa context; return both observation lists."""
    import pygl_soft
    from pygl_soft import GL
    from pygl_soft.reference import fresh_mesa

    pygl_soft.create_context(16, 16)
    ours = []
    mesa_fn_script(GL, ours)
    pygl_soft.make_current(None)
    gl = fresh_mesa(16, 16)
    theirs = []
    mesa_fn_script(gl, theirs)
    while gl.glGetError():
        pass
    return ours, theirs


def _value(v):
    if isinstance(v, (int, str)):
        return v
    a = np.asarray(v)
    return (a.dtype.kind, np.asarray(v, np.float64).tobytes())  # exact for float32 values, signed zeros kept


def _obs(g, out, *values):
    out.append(tuple(_value(v) for v in values))


def _texgen_script(g, out):
    S, T_, R, Q = E.GL_S, E.GL_T, E.GL_R, E.GL_Q
    err = lambda: int(g.glGetError())  # noqa: E731

    def state():
        for c in (S, T_, R, Q):
            _obs(g, out, int(g.glGetTexGeniv(c, E.GL_TEXTURE_GEN_MODE)), g.glGetTexGenfv(c, E.GL_OBJECT_PLANE),
                 g.glGetTexGenfv(c, E.GL_EYE_PLANE), g.glGetTexGendv(c, E.GL_EYE_PLANE),
                 g.glGetTexGeniv(c, E.GL_OBJECT_PLANE), float(g.glGetTexGenfv(c, E.GL_TEXTURE_GEN_MODE)),
                 float(g.glGetTexGendv(c, E.GL_TEXTURE_GEN_MODE)))
        for cap in GEN_CAPS:
            _obs(g, out, int(g.glIsEnabled(cap)))
        _obs(g, out, err())

    state()
    calls = [
        ("glTexGeni", (R, E.GL_TEXTURE_GEN_MODE, E.GL_SPHERE_MAP)),
        ("glTexGeni", (Q, E.GL_TEXTURE_GEN_MODE, E.GL_SPHERE_MAP)),
        ("glTexGeni", (Q, E.GL_TEXTURE_GEN_MODE, E.GL_REFLECTION_MAP)),
        ("glTexGeni", (Q, E.GL_TEXTURE_GEN_MODE, E.GL_NORMAL_MAP)),
        ("glTexGeni", (S, E.GL_TEXTURE_GEN_MODE, 0x1234)),
        ("glTexGeni", (0x1234, E.GL_TEXTURE_GEN_MODE, E.GL_EYE_LINEAR)),
        ("glTexGeni", (S, 0x1234, E.GL_EYE_LINEAR)),
        ("glTexGeni", (S, E.GL_TEXTURE_GEN_MODE, E.GL_SPHERE_MAP)),
        ("glTexGenf", (T_, E.GL_TEXTURE_GEN_MODE, float(E.GL_REFLECTION_MAP))),
        ("glTexGend", (R, E.GL_TEXTURE_GEN_MODE, float(E.GL_NORMAL_MAP))),
        ("glTexGeniv", (Q, E.GL_TEXTURE_GEN_MODE, np.array([E.GL_OBJECT_LINEAR], np.int32))),
        ("glTexGenfv", (R, E.GL_TEXTURE_GEN_MODE, np.array([E.GL_REFLECTION_MAP + 0.75], F32))),
        ("glTexGendv", (R, E.GL_TEXTURE_GEN_MODE, np.array([E.GL_EYE_LINEAR], np.float64))),
        ("glTexGenf", (S, E.GL_OBJECT_PLANE, 5.0)),
        ("glTexGenfv", (S, E.GL_OBJECT_PLANE, np.array([1.7, -2.5, 3.5, -0.4], F32))),
        ("glTexGeniv", (T_, E.GL_OBJECT_PLANE, np.array([3, -7, 11, 2], np.int32))),
        ("glTexGendv", (R, E.GL_OBJECT_PLANE, np.array([0.1, 0.2, 0.3, 1e300], np.float64))),
        ("glTexGendv", (Q, E.GL_EYE_PLANE, np.array([0.1, -0.2, 0.3, 0.4], np.float64))),
        ("glTexGenfv", (Q, 0x1234, np.array([1, 2, 3, 4], F32))),
        ("glEnable", (E.GL_TEXTURE_GEN_S,)),
        ("glEnable", (E.GL_TEXTURE_GEN_Q,)),
        ("glActiveTexture", (E.GL_TEXTURE3,)),
        ("glEnable", (E.GL_TEXTURE_GEN_T,)),
        ("glTexGeni", (S, E.GL_TEXTURE_GEN_MODE, E.GL_OBJECT_LINEAR)),
        ("glActiveTexture", (E.GL_TEXTURE8,)),
        ("glTexGeni", (S, E.GL_TEXTURE_GEN_MODE, E.GL_OBJECT_LINEAR)),
        ("glEnable", (E.GL_TEXTURE_GEN_S,)),
        ("glActiveTexture", (E.GL_TEXTURE0,)),
        ("glDisable", (E.GL_TEXTURE_GEN_S,)),
    ]
    for name, args in calls:
        getattr(g, name)(*args)
        _obs(g, out, name, err())
        if g.glGetIntegerv(E.GL_ACTIVE_TEXTURE) < E.GL_TEXTURE8:
            state()
    # unit 8: queries fail too
    g.glActiveTexture(E.GL_TEXTURE8)
    g.glGetTexGeniv(S, E.GL_TEXTURE_GEN_MODE)
    _obs(g, out, err())
    _obs(g, out, int(g.glIsEnabled(E.GL_TEXTURE_GEN_S)), err())
    g.glActiveTexture(E.GL_TEXTURE3)
    state()
    g.glActiveTexture(E.GL_TEXTURE0)


@pytest.mark.mesa
def test_texgen_state_and_errors_match_mesa(mesa):
    ours, theirs = _both(_texgen_script)
    assert len(ours) == len(theirs)
    for i, (a, b) in enumerate(zip(ours, theirs)):
        assert a == b, f"observation {i}: {a} != {b}"


def _enable_script(g, out):
    for unit in (0, 1, 7):
        g.glActiveTexture(E.GL_TEXTURE0 + unit)
        for k, cap in enumerate(GEN_CAPS):
            if (unit + k) % 2:
                g.glEnable(cap)
    for unit in (0, 1, 7):
        g.glActiveTexture(E.GL_TEXTURE0 + unit)
        _obs(g, out, *[int(g.glIsEnabled(cap)) for cap in GEN_CAPS], int(g.glGetError()))
    g.glActiveTexture(E.GL_TEXTURE0)


@pytest.mark.mesa
def test_texgen_enables_are_per_unit(mesa):
    ours, theirs = _both(_enable_script)
    assert ours == theirs
    assert ours[0][:4] == (0, 1, 0, 1)


def _eye_plane_script(g, out):
    for name, calls in T.MODELVIEWS.items():
        g.glMatrixMode(E.GL_MODELVIEW)
        g.glLoadIdentity()
        for fn, args in calls:
            getattr(g, fn)(*args)
        for k, coord in enumerate((E.GL_S, E.GL_T, E.GL_R, E.GL_Q)):
            g.glTexGenfv(coord, E.GL_EYE_PLANE, T._PLANES[k])
            _obs(g, out, name, g.glGetTexGenfv(coord, E.GL_EYE_PLANE))
    g.glLoadIdentity()


@pytest.mark.mesa
def test_eye_planes_bit_exact(mesa):
    ours, theirs = _both(_eye_plane_script)
    assert ours == theirs


_NORMAL_CALLS = [
    ("glNormal3b", (127, -128, 5)), ("glNormal3bv", (np.array([-1, 0, 64], np.int8),)),
    ("glNormal3s", (32767, -32768, 5)), ("glNormal3sv", (np.array([-1, 0, 1000], np.int16),)),
    ("glNormal3i", (2147483647, -2147483648, 5)), ("glNormal3iv", (np.array([-1, 0, 123456789], np.int32),)),
    ("glNormal3f", (0.1, -2.5, 1e30)), ("glNormal3fv", (np.array([0.3, 0.0, -0.0], F32),)),
    ("glNormal3d", (0.1, 1e300, -2.5)), ("glNormal3dv", (np.array([1.0 / 3.0, -1e-300, 7.0]),)),
]


def _normal_script(g, out):
    _obs(g, out, g.glGetFloatv(E.GL_CURRENT_NORMAL))
    for name, args in _NORMAL_CALLS:
        getattr(g, name)(*args)
        _obs(g, out, name, g.glGetFloatv(E.GL_CURRENT_NORMAL), g.glGetDoublev(E.GL_CURRENT_NORMAL), int(g.glGetError()))
    # between glBegin and glEnd glNormal is allowed, glTexGen is not
    g.glBegin(E.GL_TRIANGLES)
    g.glNormal3f(0.25, 0.5, 0.75)
    g.glTexGeni(E.GL_S, E.GL_TEXTURE_GEN_MODE, E.GL_OBJECT_LINEAR)
    g.glEnd()
    _obs(g, out, int(g.glGetError()), g.glGetFloatv(E.GL_CURRENT_NORMAL),
         int(g.glGetTexGeniv(E.GL_S, E.GL_TEXTURE_GEN_MODE)))


@pytest.mark.mesa
def test_normal_entry_points_bit_exact(mesa):
    ours, theirs = _both(_normal_script)
    assert ours == theirs


@pytest.mark.mesa
@pytest.mark.parametrize("case", T.vertex_cases(), ids=lambda c: f"{c[0][0]}-{c[1]}{'-texmat' if c[2] else ''}")
def test_generated_coordinates_bit_exact(mesa, case):
    config, modelview, texmat = case
    exact, total, ulps = T.run_vertex_case(config, modelview, texmat)
    assert exact == total, f"{exact}/{total} components exact, worst {ulps} ulps"


@pytest.mark.mesa
@pytest.mark.parametrize("case", [c for c in T.sphere_cases() if c.mode == "SPHERE_MAP"] + T.projected_cases(),
                         ids=lambda c: c.id)
def test_texgen_scene_pixel_exact(mesa, case):
    fig = T.run_case(case)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)


def test_no_expected_failures():
    assert not T.EXPECTED_FAILURES
