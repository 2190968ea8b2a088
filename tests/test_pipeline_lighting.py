"""Fixed-function lighting against Mesa llvmpipe: per-vertex colours bit for bit, whole scenes, errors, queries.

The per-vertex tests draw GL_POINTS into an RGBA32F framebuffer object on Mesa
with GL_CLAMP_VERTEX_COLOR off (or on), read the colours back as floats and
compare them with :func:`pygl_soft.pipeline.lighting.light_vertices` (bit for
bit, NaN equal to NaN). The scene tests run conformance/scenes_lighting.py.
"""
import math

import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL as P
from pygl_soft.core import enums as E
from pygl_soft.pipeline.lighting import clamp_lit, light_vertices, log2_gallivm, pow_gallivm
from pygl_soft.pipeline.validate import update_state
from pygl_soft.reference import fresh_mesa

F32 = np.float32
W = 32


def _ortho(w, h, n=-1000.0, f=1000.0):
    m = np.eye(4)
    m[0, 0], m[1, 1], m[2, 2] = 2.0 / w, 2.0 / h, -2.0 / (f - n)
    m[0, 3], m[1, 3], m[2, 3] = -1, -1, -(f + n) / (f - n)
    return m


def _probe(setup, normals, colors, z, modelview=None, clamp=False):
    """(Mesa's per-vertex colours (N, 4), pygl_soft's Lit) for the same state and vertices."""
    n = len(normals)
    h = (n + W - 1) // W
    gl = fresh_mesa(W, h)
    fbo = gl.glGenFramebuffers(1)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    rb = gl.glGenRenderbuffers(1)
    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, rb)
    gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, gl.GL_RGBA32F, W, h)
    gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0, gl.GL_RENDERBUFFER, rb)
    gl.glViewport(0, 0, W, h)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    if not clamp:
        gl.glClampColor(gl.GL_CLAMP_VERTEX_COLOR, gl.GL_FALSE)
    ctx = pygl_soft.create_context(W, h)
    try:
        for g in (gl, P):
            g.glMatrixMode(g.GL_MODELVIEW)
            g.glLoadIdentity()
            if modelview:
                modelview(g)
        mv = np.array(ctx.ff.matrices.modelview.top.m, np.float64).reshape(4, 4).T
        k = np.arange(n)
        eye = np.stack([k % W + 0.5, k // W + 0.5, z, np.ones(n)], 1)
        pos = (np.linalg.inv(mv) @ eye.T).T.astype(F32)  # object positions landing on pixel centres
        for g in (gl, P):
            setup(g)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadMatrixd(_ortho(W, h).T.copy())
        normals, colors = np.asarray(normals, F32), np.asarray(colors, F32)
        gl.glBegin(gl.GL_POINTS)
        for i in range(n):
            gl.glColor4fv(colors[i])
            gl.glNormal3fv(normals[i])
            gl.glVertex4fv(pos[i])
        gl.glEnd()
        out = np.frombuffer(gl.glReadPixels(0, 0, W, h, gl.GL_RGBA, gl.GL_FLOAT), F32).reshape(-1, 4)[:n].copy()
        assert gl.glGetError() == 0
        update_state(ctx)
        return out, light_vertices(ctx, pos, normals, colors)
    finally:
        pygl_soft.make_current(None)


def _same(a, b):
    a, b = np.asarray(a, F32), np.asarray(b, F32)
    return (a.view(np.uint32) == b.view(np.uint32)) | (np.isnan(a) & np.isnan(b))


def _light0(g, pos=(0.3, 0.5, 1.0, 0.0), shininess=17.3):
    g.glEnable(g.GL_LIGHTING)
    g.glEnable(g.GL_LIGHT0)
    g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, pos)
    g.glLightfv(g.GL_LIGHT0, g.GL_AMBIENT, [0.1, 0.2, 0.3, 1.0])
    g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_SPECULAR, [0.7, 0.6, 0.5, 1])
    g.glMaterialf(g.GL_FRONT_AND_BACK, g.GL_SHININESS, shininess)


def _positional(g):
    _light0(g, pos=(10, 20, 30, 1.0))


def _attenuated(g):
    _positional(g)
    g.glLightf(g.GL_LIGHT0, g.GL_LINEAR_ATTENUATION, 0.01)
    g.glLightf(g.GL_LIGHT0, g.GL_QUADRATIC_ATTENUATION, 0.001)


def _spot(g):
    _attenuated(g)
    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, 60)
    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_EXPONENT, 3.5)
    g.glLightfv(g.GL_LIGHT0, g.GL_SPOT_DIRECTION, [0.1, -0.2, -1])


def _eight(g):
    _light0(g)
    for i in range(1, 8):
        g.glEnable(g.GL_LIGHT0 + i)
        g.glLightfv(g.GL_LIGHT0 + i, g.GL_POSITION, [i, -i, 3, float(i % 2)])
        g.glLightfv(g.GL_LIGHT0 + i, g.GL_DIFFUSE, [0.1 * i, 0.05, 0.3, 1])
        g.glLightfv(g.GL_LIGHT0 + i, g.GL_SPECULAR, [0.2, 0.1 * i, 0.3, 1])


def _zero_shininess_attenuated(g):
    # every shininess 0 with an attenuated light: LIT runs on (n.L, n.L, n.L, n.L), pow(n.L, n.L)
    _light0(g, pos=(3, -4, 2, 1.0), shininess=0.0)
    g.glLightf(g.GL_LIGHT0, g.GL_LINEAR_ATTENUATION, 0.05)


def _rot(g):
    g.glRotatef(30, 1, 2, 3)
    g.glTranslatef(1, 2, 3)


def _rotscale(g):
    g.glRotatef(20, 0, 1, 0)
    g.glScalef(2, 2, 2)


def _texgen_without_texture(g):
    # texgen on a unit without an enabled texture is not in _EnabledCoordUnits: object space stays
    _light0(g)
    g.glTexGeni(g.GL_S, g.GL_TEXTURE_GEN_MODE, g.GL_SPHERE_MAP)
    g.glEnable(g.GL_TEXTURE_GEN_S)


def _texgen_with_texture(g):
    _texgen_without_texture(g)
    t = g.glGenTextures(1)
    g.glBindTexture(g.GL_TEXTURE_2D, t)
    g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA8, 1, 1, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, b"\xff\xff\xff\xff")
    g.glEnable(g.GL_TEXTURE_2D)


def _point_attenuation(g):
    _light0(g)
    g.glPointParameterfv(g.GL_POINT_DISTANCE_ATTENUATION, [1, 0.1, 0])


PROBES = {
    "texgen-no-texture-object-space": (_texgen_without_texture, _rot),
    "texgen-texture-eye-space": (_texgen_with_texture, _rot),
    "point-attenuation-eye-space": (_point_attenuation, _rot),
    "directional": (_light0, None),
    "directional-object-space": (_light0, _rot),
    "directional-eye-space-scaled": (_light0, _rotscale),
    "positional": (_positional, None),
    "attenuated": (_attenuated, None),
    "spot": (_spot, None),
    "spot-rotated": (_spot, _rot),
    "local-viewer": (lambda g: (_positional(g), g.glLightModeli(g.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)), None),
    "normalize-scaled": (lambda g: (_light0(g), g.glEnable(g.GL_NORMALIZE)), _rotscale),
    "rescale-scaled": (lambda g: (_light0(g), g.glEnable(g.GL_RESCALE_NORMAL)), _rotscale),
    "color-material": (lambda g: (_light0(g), g.glEnable(g.GL_COLOR_MATERIAL)), None),
    "color-material-specular": (lambda g: (_light0(g), g.glColorMaterial(g.GL_FRONT, g.GL_SPECULAR),
                                           g.glEnable(g.GL_COLOR_MATERIAL)), None),
    "eight-lights": (_eight, _rot),
    "shininess-0-attenuated": (_zero_shininess_attenuated, None),
    "shininess-128": (lambda g: _light0(g, shininess=128.0), None),
    "emission-model-ambient": (lambda g: (_light0(g), g.glLightModelfv(g.GL_LIGHT_MODEL_AMBIENT, [0.4, 0.3, 0.2, 0.9]),
                                          g.glMaterialfv(g.GL_FRONT, g.GL_EMISSION, [0.3, 0.1, 0.2, 0.5])), None),
    "no-lights": (lambda g: g.glEnable(g.GL_LIGHTING), None),
}


def _inputs(n=192, seed=5):
    rng = np.random.default_rng(seed)
    nrm = rng.normal(size=(n, 3)).astype(F32)  # non-unit normals
    nrm[:4] = 0  # zero normals
    nrm[4] = [np.nan, 0, 1]
    nrm[5] = [np.inf, 0, 0]
    nrm[6] = [1e30, 1e30, 1e30]
    col = rng.random((n, 4)).astype(F32)
    col[7] = [np.nan, 0.5, np.inf, -np.inf]
    col[8] = [2, -1, 0.5, np.nan]
    return nrm, col, rng.uniform(-50, 10, n)


@pytest.mark.parametrize("name", sorted(PROBES))
def test_vertex_colours_bit_exact(mesa, name):
    setup, mv = PROBES[name]
    nrm, col, z = _inputs()
    out, lit = _probe(setup, nrm, col, z, mv)
    assert _same(out, lit.front).all(), np.flatnonzero(~_same(out, lit.front).all(1))[:8]


@pytest.mark.parametrize("name", ["directional", "spot", "color-material"])
def test_vertex_colours_clamped(mesa, name):
    """GL_CLAMP_VERTEX_COLOR: [0, 1], NaN -> 1."""
    setup, mv = PROBES[name]
    nrm, col, z = _inputs(seed=9)
    out, lit = _probe(setup, nrm, col, z, mv, clamp=True)
    assert _same(out, clamp_lit(lit.front)).all()


@pytest.mark.parametrize("positional", [False, True])
def test_separate_specular_sum(mesa, positional):
    """Separate specular: the fragment shader adds COL1 to COL0 (unclamped here)."""
    def setup(g):
        g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR)
        (_attenuated if positional else _light0)(g)

    nrm, col, z = _inputs(seed=3)
    out, lit = _probe(setup, nrm, col, z)
    want = lit.front.copy()
    want[:, :3] = (want[:, :3] + lit.front_secondary[:, :3]).astype(F32)
    assert _same(out, want).all()
    assert (lit.front_secondary[:, 3] == 1).all()


def test_pow_matches_llvmpipe(mesa):
    """POW = exp2(log2(x) * y) with gallivm's polynomials (log2 of degree 4): the specular term alone."""
    rng = np.random.default_rng(2)
    n = 256
    v = np.concatenate([rng.uniform(0, 1, n // 2), rng.uniform(0, 4, n // 2)]).astype(F32)
    nrm = np.stack([np.zeros(n), np.zeros(n), v], 1).astype(F32)
    for s in (1.0, 7.5, 128.0):
        def setup(g, s=s):
            g.glEnable(g.GL_LIGHTING)
            g.glEnable(g.GL_LIGHT0)
            g.glLightModelfv(g.GL_LIGHT_MODEL_AMBIENT, [0, 0, 0, 0])
            for pname, val in ((g.GL_AMBIENT, [0, 0, 0, 0]), (g.GL_DIFFUSE, [0, 0, 0, 0]),
                               (g.GL_SPECULAR, [1, 1, 1, 1])):
                g.glMaterialfv(g.GL_FRONT_AND_BACK, pname, val)
            g.glMaterialf(g.GL_FRONT_AND_BACK, g.GL_SHININESS, s)

        out, _ = _probe(setup, nrm, np.ones((n, 4), F32), np.zeros(n))
        assert _same(out[:, 0], pow_gallivm(v, F32(s))).all()
    assert log2_gallivm(np.array([0, np.inf, -1], F32)).tolist()[:2] == [-np.inf, np.inf]


# ----------------------------------------------------------------------------------------------
# scenes (conformance/scenes_lighting.py)

def _scene_ids():
    from conformance.scenes_lighting import cases

    return [c.id for c in cases()]


@pytest.mark.parametrize("cid", _scene_ids())
def test_scene_exact(mesa, cid):
    from conformance.scenes_lighting import EXPECTED_FAILURES, cases, run_case

    case = next(c for c in cases() if c.id == cid)
    fig = run_case(case)
    if cid in EXPECTED_FAILURES:
        pytest.xfail(EXPECTED_FAILURES[cid][1])
    assert fig.exact == fig.pixels, fig
    assert fig.errors == (0, 0)


def test_lighting_off_pays_nothing(soft, monkeypatch):
    """A draw without GL_LIGHTING never calls the lighting stage."""
    from pygl_soft.pipeline import lighting

    def boom(*a, **k):
        raise AssertionError("lighting computed")

    monkeypatch.setattr(lighting, "light_vertices", boom)
    soft.glLightfv(E.GL_LIGHT0, E.GL_POSITION, (1, 1, 1, 0))
    soft.glEnable(E.GL_LIGHT0)
    soft.glBegin(E.GL_TRIANGLES)
    for v in ((-1, -1), (1, -1), (0, 1)):
        soft.glVertex2f(*v)
    soft.glEnd()
    soft.glFinish()


# ----------------------------------------------------------------------------------------------
# errors and queries, call for call against Mesa

L0, L7 = E.GL_LIGHT0, E.GL_LIGHT0 + 7
_ERROR_CALLS = [
    ("glLightf", (L0 + 8, E.GL_SPOT_EXPONENT, 1.0)),
    ("glLightf", (L0 - 1, E.GL_SPOT_EXPONENT, 1.0)),
    ("glLightf", (L0, E.GL_SHININESS, 1.0)),
    ("glLightf", (L0, E.GL_SPOT_EXPONENT, -1.0)),
    ("glLightf", (L0, E.GL_SPOT_EXPONENT, 128.5)),
    ("glLightf", (L0, E.GL_SPOT_EXPONENT, 128.0)),
    ("glLightf", (L0, E.GL_SPOT_CUTOFF, 90.5)),
    ("glLightf", (L0, E.GL_SPOT_CUTOFF, -0.5)),
    ("glLightf", (L0, E.GL_SPOT_CUTOFF, 180.0)),
    ("glLightf", (L0, E.GL_SPOT_CUTOFF, 45.0)),
    ("glLightf", (L0, E.GL_SPOT_CUTOFF, float("nan"))),
    ("glLightf", (L0, E.GL_CONSTANT_ATTENUATION, -0.1)),
    ("glLightf", (L7, E.GL_QUADRATIC_ATTENUATION, 0.25)),
    ("glLighti", (L7, E.GL_LINEAR_ATTENUATION, 3)),
    ("glLightf", (L0, E.GL_AMBIENT, 0.5)),  # a vector pname: (0.5, 0, 0, 0), no error
    ("glLightiv", (L0, E.GL_DIFFUSE, [2147483647, -2147483648, 1 << 30, 0])),
    ("glLightiv", (L0, E.GL_POSITION, [1, 2, 3, 0])),
    ("glLightfv", (L0, E.GL_SPOT_DIRECTION, [0.5, 1.5, -2.0])),
    ("glLightModelf", (E.GL_LIGHT_MODEL_TWO_SIDE, 2.0)),
    ("glLightModeli", (E.GL_LIGHT_MODEL_COLOR_CONTROL, E.GL_SEPARATE_SPECULAR_COLOR)),
    ("glLightModeli", (E.GL_LIGHT_MODEL_COLOR_CONTROL, E.GL_FRONT)),
    ("glLightModeli", (E.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)),
    ("glLightModeli", (E.GL_SHININESS, 1)),
    ("glLightModeliv", (E.GL_LIGHT_MODEL_AMBIENT, [1 << 30, 0, -(1 << 30), 2147483647])),
    ("glMaterialf", (E.GL_FRONT, E.GL_SHININESS, 128.5)),
    ("glMaterialf", (E.GL_FRONT, E.GL_SHININESS, -1.0)),
    ("glMaterialf", (E.GL_BACK, E.GL_SHININESS, 64.25)),
    ("glMaterialf", (E.GL_LEFT, E.GL_SHININESS, 5.0)),
    ("glMaterialf", (E.GL_FRONT, E.GL_POSITION, 5.0)),
    ("glMaterialfv", (E.GL_FRONT_AND_BACK, E.GL_AMBIENT_AND_DIFFUSE, [0.1, 0.2, 0.3, 0.4])),
    ("glMaterialfv", (E.GL_BACK, E.GL_EMISSION, [0.5, 0.6, 0.7, 0.8])),
    ("glMaterialiv", (E.GL_FRONT, E.GL_SPECULAR, [1 << 30, 1 << 29, 0, 2147483647])),
    ("glMateriali", (E.GL_FRONT, E.GL_SHININESS, 33)),
    ("glMaterialfv", (E.GL_FRONT, E.GL_COLOR_INDEXES, [1.5, 2.5, 3.5, 0])),
    ("glColorMaterial", (E.GL_FRONT, E.GL_SHININESS)),
    ("glColorMaterial", (E.GL_LEFT, E.GL_DIFFUSE)),
    ("glColorMaterial", (E.GL_BACK, E.GL_SPECULAR)),
    ("glColor4f", (0.25, 0.5, 0.75, 1.0)),
    ("glEnable", (E.GL_COLOR_MATERIAL,)),
    ("glMaterialfv", (E.GL_BACK, E.GL_SPECULAR, [0.9, 0.9, 0.9, 0.9])),  # tracked: ignored
    ("glColor4f", (0.125, 0.25, 0.375, 0.5)),
    ("glEnable", (E.GL_LIGHTING,)),
    ("glEnable", (E.GL_LIGHT0 + 3,)),
    ("glEnable", (E.GL_NORMALIZE,)),
]


def _queries(g):
    out = []
    for light in (L0, E.GL_LIGHT0 + 1, L7):
        for pname in (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_POSITION, E.GL_SPOT_DIRECTION,
                      E.GL_SPOT_EXPONENT, E.GL_SPOT_CUTOFF, E.GL_CONSTANT_ATTENUATION, E.GL_LINEAR_ATTENUATION,
                      E.GL_QUADRATIC_ATTENUATION):
            out.append(("lf", light, pname, np.asarray(g.glGetLightfv(light, pname), F32).reshape(-1)))
            out.append(("li", light, pname, np.asarray(g.glGetLightiv(light, pname), np.int64).reshape(-1)))
    for face in (E.GL_FRONT, E.GL_BACK):
        for pname in (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION, E.GL_SHININESS, E.GL_COLOR_INDEXES):
            out.append(("mf", face, pname, np.asarray(g.glGetMaterialfv(face, pname), F32).reshape(-1)))
            out.append(("mi", face, pname, np.asarray(g.glGetMaterialiv(face, pname), np.int64).reshape(-1)))
    for pname in (E.GL_LIGHT_MODEL_AMBIENT, E.GL_LIGHT_MODEL_LOCAL_VIEWER, E.GL_LIGHT_MODEL_TWO_SIDE,
                  E.GL_LIGHT_MODEL_COLOR_CONTROL, E.GL_COLOR_MATERIAL_FACE, E.GL_COLOR_MATERIAL_PARAMETER,
                  E.GL_MAX_LIGHTS):
        out.append(("f", pname, np.asarray(g.glGetFloatv(pname), F32).reshape(-1)))
        out.append(("i", pname, np.asarray(g.glGetIntegerv(pname), np.int64).reshape(-1)))
        out.append(("b", pname, np.asarray(g.glGetBooleanv(pname), np.int64).reshape(-1)))
    for cap in (E.GL_LIGHTING, E.GL_LIGHT0, E.GL_LIGHT0 + 3, E.GL_COLOR_MATERIAL, E.GL_NORMALIZE, E.GL_RESCALE_NORMAL):
        out.append(("e", cap, int(g.glIsEnabled(cap))))
    return out


def _run_calls(g):
    errors = []
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glRotatef(30, 1, 0.5, 0.25)
    g.glTranslatef(1, -2, 0.5)
    for name, args in _ERROR_CALLS:
        getattr(g, name)(*args)
        errors.append(int(g.glGetError()))
    return errors


def _eq(a, b):
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and bool(_same(a, b).all()) if a.dtype == F32 else np.array_equal(a, b)
    return a == b


def test_errors_and_queries_match_mesa(mesa):
    gl = fresh_mesa(8, 8)
    theirs_err = _run_calls(gl)
    theirs = _queries(gl)
    assert gl.glGetError() == 0
    pygl_soft.create_context(8, 8)
    try:
        ours_err = _run_calls(P)
        ours = _queries(P)
        assert P.glGetError() == 0
    finally:
        pygl_soft.make_current(None)
    assert ours_err == theirs_err, [(c[0], c[1], o, t) for c, o, t in zip(_ERROR_CALLS, ours_err, theirs_err) if o != t]
    bad = [(o[:-1], o[-1], t[-1]) for o, t in zip(ours, theirs) if not _eq(o[-1], t[-1])]
    assert not bad, bad[:6]


def test_defaults_match_mesa(mesa):
    gl = fresh_mesa(8, 8)
    theirs = _queries(gl)
    pygl_soft.create_context(8, 8)
    try:
        ours = _queries(P)
    finally:
        pygl_soft.make_current(None)
    bad = [(o[:-1], o[-1], t[-1]) for o, t in zip(ours, theirs) if not _eq(o[-1], t[-1])]
    assert not bad, bad[:6]


def test_get_light_errors(mesa, soft):
    gl = fresh_mesa(8, 8)
    for g in (gl, soft):
        g.glGetLightfv(E.GL_LIGHT0 + 8, E.GL_AMBIENT)
        assert g.glGetError() == E.GL_INVALID_ENUM
        g.glGetMaterialfv(E.GL_FRONT_AND_BACK, E.GL_AMBIENT)
        assert g.glGetError() == E.GL_INVALID_ENUM


def test_material_between_begin_end_is_per_vertex(mesa):
    """glMaterial inside glBegin/glEnd colours each vertex (the vbo's material attributes)."""
    from conformance.scenes_lighting import cases, run_case

    fig = run_case(next(c for c in cases() if c.id == "cube-material-per-vertex"))
    assert fig.exact == fig.pixels
    assert math.isfinite(fig.max_diff)


# ----------------------------------------------------------------------------------------------
# glRasterPos: Mesa lights the raster position on the CPU (rastpos.c shade_rastpos)

def _rp_spot(g):
    _positional(g)
    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, 70)
    g.glLightf(g.GL_LIGHT0, g.GL_SPOT_EXPONENT, 3)


RASTPOS = {
    "directional": _light0,
    "positional-attenuated": _attenuated,
    "spot": _rp_spot,
    "separate-local-viewer": lambda g: (_attenuated(g), g.glLightModeli(g.GL_LIGHT_MODEL_LOCAL_VIEWER, 1),
                                        g.glLightModeli(g.GL_LIGHT_MODEL_COLOR_CONTROL, g.GL_SEPARATE_SPECULAR_COLOR)),
    "color-material": lambda g: (_light0(g), g.glEnable(g.GL_COLOR_MATERIAL)),
}


@pytest.mark.parametrize("name", sorted(RASTPOS))
@pytest.mark.parametrize("mv", [None, _rot, lambda g: g.glScalef(1.5, 0.7, 1.2)], ids=["identity", "rotated", "scaled"])
def test_rastpos_lighting_matches_mesa(mesa, name, mv):
    from pygl_soft.pipeline.lighting import rastpos_lighting

    gl = fresh_mesa(8, 8)
    ctx = pygl_soft.create_context(8, 8)
    rng = np.random.default_rng(3)
    try:
        for g in (gl, P):
            g.glMatrixMode(g.GL_PROJECTION)
            g.glOrtho(-100, 100, -100, 100, -100, 100)
            g.glMatrixMode(g.GL_MODELVIEW)
            if mv:
                mv(g)
            RASTPOS[name](g)
        for _ in range(24):
            v = rng.uniform(-3, 3, 3).astype(F32)
            nn = rng.normal(size=3).astype(F32)
            c = rng.random(4).astype(F32)
            for g in (gl, P):
                g.glColor4fv(c)
                g.glNormal3fv(nn)
            gl.glRasterPos3fv(v)
            P.glRasterPos3fv(v)  # its flush copies the colour into the colour material (as Mesa's does)
            theirs = np.asarray(gl.glGetFloatv(gl.GL_CURRENT_RASTER_COLOR), F32)
            theirs2 = np.zeros(4, F32)
            gl.glGetFloatv(gl.GL_CURRENT_RASTER_SECONDARY_COLOR, theirs2)
            update_state(ctx)
            ours, ours2 = rastpos_lighting(ctx, np.array([*v, 1], F32), nn)
            assert _same(ours, theirs).all() and _same(ours2, theirs2).all()
    finally:
        pygl_soft.make_current(None)


# ----------------------------------------------------------------------------------------------
# GL_COLOR_MATERIAL and the attribute stack: the material Mesa's vbo leaves (core/vbo_exec.py, the vbo
# model), seen through the lit colours of a draw with GL_COLOR_MATERIAL off

def _settled(g):
    """:func:`_light0` plus a diffuse, copied into the context and the vbo reset (a query, glFlush)."""
    _light0(g)
    g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_DIFFUSE, [0.8, 0.3, 0.25, 1.0])
    g.glGetMaterialfv(g.GL_FRONT, g.GL_AMBIENT)
    g.glFlush()


def _cm_mode_change(g):
    _settled(g)
    g.glColorMaterial(g.GL_FRONT, g.GL_DIFFUSE)
    g.glEnable(g.GL_COLOR_MATERIAL)
    g.glColor4f(0.3, 0.3, 0.7, 0.5)
    g.glColorMaterial(g.GL_FRONT, g.GL_SPECULAR)  # the colour reaches SPECULAR, not DIFFUSE
    g.glDisable(g.GL_COLOR_MATERIAL)


def _cm_enable_copies(g):
    _settled(g)
    g.glColor4f(0.2, 0.6, 0.3, 1.0)
    g.glEnable(g.GL_COLOR_MATERIAL)  # copies the colour at once
    g.glDisable(g.GL_COLOR_MATERIAL)


def _cm_pending_material_wins(g):
    _light0(g)
    g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_AMBIENT, [0.1, 0.5, 0.2, 1.0])
    g.glColor4f(0.9, 0.8, 0.7, 1.0)
    g.glEnable(g.GL_COLOR_MATERIAL)
    g.glDisable(g.GL_COLOR_MATERIAL)  # the glMaterial still in the vbo is copied back over the colour


def _cm_mode_change_enabled(g):
    _settled(g)
    g.glEnable(g.GL_COLOR_MATERIAL)
    g.glColor4f(0.9, 0.5, 0.1, 1.0)
    g.glColorMaterial(g.GL_FRONT_AND_BACK, g.GL_EMISSION)  # EMISSION takes the colour now
    g.glColor4f(0.1, 0.1, 0.3, 1.0)
    g.glDisable(g.GL_COLOR_MATERIAL)  # and this one, at the disable's flush


def _cm_material_tracked_ignored(g):
    _settled(g)
    g.glEnable(g.GL_COLOR_MATERIAL)
    g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_DIFFUSE, [0.0, 1.0, 0.0, 1.0])  # tracked: a no-op
    g.glColor4f(0.4, 0.4, 0.9, 1.0)
    g.glDisable(g.GL_COLOR_MATERIAL)


def _push_current_lighting_material(g):
    _settled(g)
    g.glPushAttrib(g.GL_CURRENT_BIT | g.GL_LIGHTING_BIT)
    g.glMaterialfv(g.GL_FRONT_AND_BACK, g.GL_DIFFUSE, [0.2, 0.3, 0.9, 1.0])
    g.glPopAttrib()  # the material stays (the vbo copies it back over the restored one)


def _pop_lighting_with_color_material(g):
    _settled(g)
    g.glColorMaterial(g.GL_FRONT, g.GL_SPECULAR)
    g.glPushAttrib(g.GL_LIGHTING_BIT)
    g.glColorMaterial(g.GL_FRONT_AND_BACK, g.GL_DIFFUSE)
    g.glEnable(g.GL_COLOR_MATERIAL)
    g.glColor4f(0.9, 0.9, 0.1, 1.0)
    g.glShadeModel(g.GL_FLAT)
    g.glPopAttrib()  # mode, enable and material back


def _pop_enable_with_color_material(g):
    _settled(g)
    g.glColor4f(0.8, 0.2, 0.6, 1.0)
    g.glPushAttrib(g.GL_ENABLE_BIT)
    g.glEnable(g.GL_COLOR_MATERIAL)
    g.glPopAttrib()  # off again; the material keeps the colour


CM_CORNERS = {"mode-change": _cm_mode_change, "enable-copies": _cm_enable_copies,
              "pending-material-wins": _cm_pending_material_wins, "mode-change-enabled": _cm_mode_change_enabled,
              "material-tracked-ignored": _cm_material_tracked_ignored,
              "push-current-lighting-material": _push_current_lighting_material,
              "pop-lighting-with-color-material": _pop_lighting_with_color_material,
              "pop-enable-with-color-material": _pop_enable_with_color_material}


@pytest.mark.parametrize("name", sorted(CM_CORNERS))
def test_color_material_corners_lit_bit_exact(mesa, name):
    """The lit colours after each corner equal Mesa's, bit for bit (the draw's own glBegin flushes first)."""
    corner = CM_CORNERS[name]

    def setup(g):
        corner(g)
        if g is P:  # Mesa's glBegin in _probe flushes the vbo: the same flush on pygl_soft's side
            P.glBegin(P.GL_POINTS)
            P.glEnd()

    nrm, col, z = _inputs(64, seed=11)
    out, lit = _probe(setup, nrm, col, z)
    assert _same(out, lit.front).all(), np.flatnonzero(~_same(out, lit.front).all(1))[:8]


def test_color_material_queries_match_mesa(mesa):
    """glGetMaterialfv of every component after each corner equals Mesa's."""
    pn = (E.GL_AMBIENT, E.GL_DIFFUSE, E.GL_SPECULAR, E.GL_EMISSION, E.GL_SHININESS)

    def query(g):
        return [[float(x) for x in np.ravel(g.glGetMaterialfv(face, p))] for face in (E.GL_FRONT, E.GL_BACK)
                for p in pn]

    for name, corner in CM_CORNERS.items():
        pygl_soft.create_context(8, 8)
        try:
            corner(P)
            ours = query(P)
        finally:
            pygl_soft.make_current(None)
        gl = fresh_mesa(8, 8)
        corner(gl)
        assert ours == query(gl), name
