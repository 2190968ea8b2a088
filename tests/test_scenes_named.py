"""The named scenes of issue 4 (conformance/scenes_named.py): every pixel and glGetError equal Mesa's.

Textured cubes at several rotations, a lightmap by multitexture, DOT3 bump
mapping through GL_COMBINE, an animated texture matrix, fog over a large
floor, blended decals and two sphere variants; each case is drawn by
pygl_soft and replayed on Mesa (about 10 s for all of them, so all run).
A case listed in ``EXPECTED_FAILURES`` is a strict xfail: it fails the
suite once it becomes exact, so that the list is emptied.
"""
import numpy as np
import pytest

from conformance import scenes_named as N

_CASES = N.cases()


def _param(case):
    marks = ()
    if case.id in N.EXPECTED_FAILURES:
        marks = (pytest.mark.xfail(strict=True, reason=N.EXPECTED_FAILURES[case.id][:120]),)
    return pytest.param(case, id=case.id, marks=marks)


@pytest.mark.mesa
@pytest.mark.parametrize("case", [_param(c) for c in _CASES])
def test_named_scene_pixel_exact(mesa, case):
    fig = N.run_case(case)
    assert fig.errors[0] == fig.errors[1], f"glGetError {fig.errors}"
    assert fig.exact == fig.pixels, str(fig)


def test_case_names_unique_and_expected_failures_known():
    ids = [c.id for c in _CASES]
    assert len(ids) == len(set(ids))
    assert set(N.EXPECTED_FAILURES) <= set(ids)


def test_families_cover_the_brief():
    ids = [c.id for c in _CASES]
    for prefix, at_least in (("cube-", 6), ("lightmap-", 2), ("dot3-", 2), ("texmatrix-REPEAT-frame", 2),
                             ("texmatrix-MIRRORED_REPEAT-frame", 2), ("fog-floor-", 9), ("decal-", 3),
                             ("sphere-", 2)):
        assert sum(i.startswith(prefix) for i in ids) >= at_least, prefix
    for mode in ("LINEAR", "EXP", "EXP2"):
        for hint in ("NICEST", "FASTEST", "DONT_CARE"):
            assert f"fog-floor-{mode}-{hint}" in ids


def test_textures_are_deterministic():
    for kind in ("noise", "checker", "gradient", "rings", "normal", "light"):
        a = N.image(kind, (16, 8), 5)
        assert a.shape == (8, 16, 4) and a.dtype == np.uint8
        assert np.array_equal(a, N.image(kind, (16, 8), 5))
        assert a[..., :3].std() > 0 or kind == "rings"
    n = N.image("normal", (32, 32), 1, 3).astype(float) / 255 * 2 - 1
    assert np.allclose(np.linalg.norm(n, axis=-1), 1.0, atol=0.02)


def _two_quads_stream(between):
    """Quad 1 inside the view volume (row 74 of 149 on a texel boundary, t = 0.5), ``between(g, tex)``,
    then quad 2 with vertices outside it: joined into one draw, both take the clipping path."""
    from pygl_soft.core import enums as E

    def fn(g):
        g.glViewport(0, 0, 149, 149)
        tex = g.glGenTextures(1)
        g.glBindTexture(E.GL_TEXTURE_2D, tex)
        img = np.random.default_rng(3).integers(0, 256, (32, 16, 4), dtype=np.uint8)
        g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 16, 32, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
        g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_NEAREST)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glMatrixMode(E.GL_PROJECTION)
        g.glFrustum(-0.625, 0.625, -0.625, 0.625, 1.0, 20.0)
        g.glMatrixMode(E.GL_MODELVIEW)
        g.glRotatef(-15.0, 0.0, 1.0, 0.0)
        g.glBegin(E.GL_QUADS)
        for (s, t), (x, y) in zip(((-0.5, 0), (1.5, 0), (1.5, 1.25), (-0.5, 1.25)), ((-2, -1), (2, -1), (2, 1.5),
                                                                                    (-2, 1.5))):
            g.glTexCoord2f(s, t)
            g.glVertex3f(x, y, -9.0)
        g.glEnd()
        between(g, tex)
        g.glBegin(E.GL_QUADS)
        for x, z in ((-2, -9), (2, -9), (2, -1.2), (-2, -1.2)):
            g.glTexCoord2f(0, 0)
            g.glVertex3f(x, 1.5, z)
        g.glEnd()
        return g.glReadPixels(0, 0, 149, 149, E.GL_RGBA, E.GL_UNSIGNED_BYTE)
    return fn


@pytest.mark.mesa
def test_two_quads_joined_pixel_exact(mesa):
    # the reference for the redundant calls below: nothing between the quads, joined on both sides
    from conformance.scenes_quads import run_stream

    fig = run_stream(_two_quads_stream(lambda g, tex: None), (149, 149))
    assert fig.exact == fig.pixels, str(fig)


@pytest.mark.mesa
def _redundant_calls():
    """Each setter measured on Mesa, called with the value it already has (core/redundant.py)."""
    from pygl_soft.core import enums as E

    T2 = E.GL_TEXTURE_2D
    return {
        "glBindTexture": lambda g, tex: g.glBindTexture(T2, tex),
        "glTexEnvi": lambda g, tex: g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE),
        "glTexEnvfv": lambda g, tex: g.glTexEnvfv(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, (0.0, 0.0, 0.0, 0.0)),
        "glTexParameteri": lambda g, tex: g.glTexParameteri(T2, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST),
        "glFogi": lambda g, tex: g.glFogi(E.GL_FOG_MODE, E.GL_EXP),
        "glFogf": lambda g, tex: g.glFogf(E.GL_FOG_DENSITY, 1.0),
        "glBlendFunc": lambda g, tex: g.glBlendFunc(E.GL_ONE, E.GL_ZERO),
        "glDepthFunc": lambda g, tex: g.glDepthFunc(E.GL_LESS),
        "glActiveTexture": lambda g, tex: g.glActiveTexture(E.GL_TEXTURE0),
        "glHint": lambda g, tex: g.glHint(E.GL_FOG_HINT, E.GL_DONT_CARE),
        "glShadeModel": lambda g, tex: g.glShadeModel(E.GL_SMOOTH),
        "glDepthMask": lambda g, tex: g.glDepthMask(True),
        "glPolygonOffset": lambda g, tex: g.glPolygonOffset(0.0, 0.0),
        "glColorMask": lambda g, tex: g.glColorMask(True, True, True, True),
        "glClearColor": lambda g, tex: g.glClearColor(0.0, 0.0, 0.0, 0.0),
        "glAlphaFunc": lambda g, tex: g.glAlphaFunc(E.GL_ALWAYS, 0.0),
        "glCullFace": lambda g, tex: g.glCullFace(E.GL_BACK),
        "glFrontFace": lambda g, tex: g.glFrontFace(E.GL_CCW),
        "glPixelStorei": lambda g, tex: g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 4),
    }


@pytest.mark.mesa
@pytest.mark.parametrize("call", sorted(_redundant_calls()))
def test_redundant_state_call_keeps_the_batch(mesa, call):
    """A setter that changes nothing keeps the two primitives one draw, as Mesa's early returns do."""
    from conformance.scenes_quads import run_stream

    between = _redundant_calls()[call]
    fig = run_stream(_two_quads_stream(between), (149, 149))
    assert fig.exact == fig.pixels, str(fig)


@pytest.mark.mesa
@pytest.mark.parametrize("call", ["glDepthFunc", "glHint", "glShadeModel"])
def test_state_change_flushes_the_batch(mesa, call):
    """The same setters with a new value flush: the first quad is drawn on its own (both devices agree)."""
    from pygl_soft.core import enums as E
    from conformance.scenes_quads import run_stream

    between = {"glDepthFunc": lambda g, tex: g.glDepthFunc(E.GL_LEQUAL),
               "glHint": lambda g, tex: g.glHint(E.GL_FOG_HINT, E.GL_NICEST),
               "glShadeModel": lambda g, tex: g.glShadeModel(E.GL_FLAT)}[call]
    fig = run_stream(_two_quads_stream(between), (149, 149))
    assert fig.exact == fig.pixels, str(fig)
