"""glGet of float state as integers, and the client arrays as capabilities, against Mesa.

Mesa converts float state read with glGetIntegerv in two ways (get.c):
normalized values (colours, the normal, depth range and clear values:
``TYPE_FLOATN`` / ``TYPE_DOUBLEN``) by ``FLOAT_TO_INT``, the rest by
``IROUND``. Each case sets the same state on both devices and compares
the integers bit for bit.
"""
import numpy as np
import pytest

import pygl_soft
from pygl_soft import GL
from pygl_soft.core import enums as E

NAN, INF = float("nan"), float("inf")

#: (setter name, arguments, pname)
CASES = [
    ("glColor4f", (0.5, 2.0, -3.0, NAN), E.GL_CURRENT_COLOR),
    ("glColor4f", (0.25, 1.0, -1.0, 0.1), E.GL_CURRENT_COLOR),
    ("glNormal3f", (0.5, 2.0, -0.3), E.GL_CURRENT_NORMAL),
    ("glClearColor", (0.5, 2.0, -3.0, NAN), E.GL_COLOR_CLEAR_VALUE),
    ("glClearColor", (0.1, 0.7, 0.3, 0.9), E.GL_COLOR_CLEAR_VALUE),
    ("glClearDepth", (0.3,), E.GL_DEPTH_CLEAR_VALUE),
    ("glDepthRange", (0.3, 0.7), E.GL_DEPTH_RANGE),
    ("glBlendColor", (0.5, 0.3, 0.2, 0.1), 0x8005),  # GL_BLEND_COLOR
    ("glFogfv", (E.GL_FOG_COLOR, (0.5, 0.3, 0.2, 0.1)), E.GL_FOG_COLOR),
    ("glAlphaFunc", (E.GL_LESS, 0.3), E.GL_ALPHA_TEST_REF),
    ("glSecondaryColor3f", (0.5, 0.3, 0.2), E.GL_CURRENT_SECONDARY_COLOR),
    ("glTexCoord4f", (-2.5, 0.49999997, 2.5, -0.5), E.GL_CURRENT_TEXTURE_COORDS),
    ("glTexCoord4f", (1e10, -1e10, 3e9, -3e9), E.GL_CURRENT_TEXTURE_COORDS),
    ("glTexCoord4f", (NAN, INF, -INF, 2147483520.0), E.GL_CURRENT_TEXTURE_COORDS),
    ("glTexCoord4f", (1.5, -1.5, 0.5, 2147483648.0), E.GL_CURRENT_TEXTURE_COORDS),
]


@pytest.mark.parametrize("setter,args,pname", CASES, ids=[f"{c[0]}-{i}" for i, c in enumerate(CASES)])
@pytest.mark.parametrize("getter", ["glGetIntegerv", "glGetFloatv"])
def test_get_as_integer_matches_mesa(mesa_clean, setter, args, pname, getter):
    # the stand-in window is bound: the clear colour reads back clamped for its RGBA8 buffer
    from pygl_soft.reference import fresh_mesa

    gl = fresh_mesa(8, 8)
    getattr(gl, setter)(*args)
    theirs = np.asarray(getattr(gl, getter)(pname))
    pygl_soft.create_context(8, 8)
    try:
        getattr(GL, setter)(*args)
        ours = np.asarray(getattr(GL, getter)(pname))
        assert GL.glGetError() == 0
    finally:
        pygl_soft.make_current(None)
    if pname == E.GL_CURRENT_SECONDARY_COLOR:  # PyOpenGL returns its first value only; pygl_soft all four
        ours = ours[0]
    assert ours.dtype.kind == theirs.dtype.kind and ours.shape == theirs.shape
    assert ours.tobytes() == theirs.tobytes(), (ours, theirs)


CLIENT_CAPS = [E.GL_VERTEX_ARRAY, E.GL_NORMAL_ARRAY, E.GL_COLOR_ARRAY, E.GL_TEXTURE_COORD_ARRAY,
               E.GL_INDEX_ARRAY, E.GL_EDGE_FLAG_ARRAY, E.GL_FOG_COORD_ARRAY, E.GL_SECONDARY_COLOR_ARRAY]


@pytest.mark.parametrize("cap", CLIENT_CAPS)
def test_client_arrays_are_capabilities(mesa_clean, cap):
    """enable.c: glEnable / glDisable / glIsEnabled take the client arrays (the compatibility profile)."""
    gl = mesa_clean
    seen = {}
    for name, dev in (("mesa", gl), ("soft", None)):
        if dev is None:
            pygl_soft.create_context(8, 8)
            dev = GL
        try:
            dev.glClientActiveTexture(E.GL_TEXTURE1)
            dev.glEnable(cap)
            on = (int(dev.glIsEnabled(cap)), int(dev.glIsEnabled(E.GL_VERTEX_ARRAY)))
            dev.glClientActiveTexture(E.GL_TEXTURE0)
            unit0 = int(dev.glIsEnabled(cap))
            dev.glClientActiveTexture(E.GL_TEXTURE1)
            dev.glDisable(cap)
            off = int(dev.glIsEnabled(cap))
            dev.glClientActiveTexture(E.GL_TEXTURE0)
            seen[name] = (on, unit0, off, int(dev.glGetError()))
        finally:
            if name == "soft":
                pygl_soft.make_current(None)
    assert seen["soft"] == seen["mesa"]


def test_glenable_vertex_array_draws(mesa_clean):
    """glEnable(GL_VERTEX_ARRAY) then glDrawArrays draws as glEnableClientState does."""
    from conformance.scenes_quads import run_stream

    verts = np.array([[-1, -1], [1, -1], [0, 1]], np.float32)

    def draw(g):
        g.glClearColor(0.1, 0.2, 0.3, 1.0)
        g.glClear(E.GL_COLOR_BUFFER_BIT)
        g.glEnable(E.GL_VERTEX_ARRAY)
        g.glVertexPointer(2, E.GL_FLOAT, 0, verts)
        g.glColor4f(0.9, 0.5, 0.1, 1.0)
        g.glDrawArrays(E.GL_TRIANGLES, 0, 3)
        g.glDisable(E.GL_VERTEX_ARRAY)
        return g.glReadPixels(0, 0, 16, 16, E.GL_RGBA, E.GL_UNSIGNED_BYTE)

    fig = run_stream(draw, (16, 16))
    assert fig.exact == fig.pixels and fig.errors == (0, 0), str(fig)
