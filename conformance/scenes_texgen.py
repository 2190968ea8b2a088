"""Texture coordinate generation, cube maps and shadow lookups: pygl_soft against Mesa llvmpipe, every pixel.

Each case is one GL call stream (:func:`draw`) drawn by pygl_soft, whose
call log is replayed on a fresh Mesa context; the read-backs are compared
pixel by pixel (:func:`conformance.scenes_quads.compare`).

Scenes:

* ``sphere-SPHERE_MAP``: a tessellated unit sphere (glNormal per vertex) in
  perspective, S and T from SPHERE_MAP into a mip-mapped 2D texture;
* ``sphere-REFLECTION_MAP`` / ``sphere-NORMAL_MAP``: S, T, R into a cube
  map (seamless or not);
* ``floor-EYE_LINEAR`` / ``floor-OBJECT_LINEAR``: a projected texture on a
  receding floor, S, T and Q generated, a texture matrix on top;
* ``shadow-*``: a depth texture with COMPARE_MODE looked up through
  EYE_LINEAR S, T, R, Q and a light's texture matrix, under each
  DEPTH_TEXTURE_MODE.

Variants scale the modelview (GL_NORMALIZE, GL_RESCALE_NORMAL) and rotate
it, so that Mesa's inverse (the flags pick the routine) is exercised.

Run as a script for the table: ``python -m conformance.scenes_texgen``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import pygl_soft
from pygl_soft import GL
from pygl_soft.core import enums as E

from .scenes_quads import mip_chain, run_stream, run_table

#: known inexact cases: id -> (figures, reason); must stay empty to resolve issue 4
EXPECTED_FAILURES: dict = {}


@dataclass(frozen=True)
class Case:
    """One scene: ``kind`` names the draw, the rest its variations."""

    kind: str
    mode: str = "SPHERE_MAP"
    viewport: tuple = (64, 64)
    normals: str = "none"  # 'none', 'NORMALIZE', 'RESCALE_NORMAL' (the modelview is then scaled)
    rotate: tuple = (30.0, 1.0, 1.0, 0.0)
    seamless: bool = False
    #: GL_TEXTURE_CUBE_MAP_SEAMLESS as the texture's own parameter (ARB_seamless_cubemap_per_texture)
    seamless_tex: bool = False
    depth_mode: str = "LUMINANCE"
    compare_func: str = "LEQUAL"
    env: str = "REPLACE"
    seed: int = 3

    @property
    def id(self) -> str:
        extra = "" if self.normals == "none" else f"-{self.normals}"
        extra += "-seamless" if self.seamless else ""
        extra += "-seamless_tex" if self.seamless_tex else ""
        if self.kind in ("shadow", "shadowquad", "shadowcube"):
            extra += f"-{self.depth_mode}-{self.compare_func}"
        rx = ",".join(f"{v:g}" for v in self.rotate)
        return f"{self.kind}-{self.mode}{extra}-rot{rx}-vp{self.viewport[0]}x{self.viewport[1]}"


def sphere_triangles(stacks: int = 10, slices: int = 14):
    """(positions, normals) of a unit sphere as a triangle list, float32 (3 vertices per triangle)."""
    pts = []
    for i in range(stacks):
        t0, t1 = math.pi * i / stacks, math.pi * (i + 1) / stacks
        for j in range(slices):
            p0, p1 = 2 * math.pi * j / slices, 2 * math.pi * (j + 1) / slices

            def v(t, p):
                return (math.sin(t) * math.cos(p), math.cos(t), math.sin(t) * math.sin(p))

            a, b, c, d = v(t0, p0), v(t1, p0), v(t1, p1), v(t0, p1)
            if i > 0:
                pts += [a, b, d]
            if i < stacks - 1:
                pts += [b, c, d]
    p = np.array(pts, np.float32)
    return p, p.copy()


def _texture_2d(g, size, seed, min_filter=E.GL_LINEAR_MIPMAP_LINEAR):
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    for level, img in enumerate(mip_chain(size, seed)):
        g.glTexImage2D(E.GL_TEXTURE_2D, level, E.GL_RGBA8, img.shape[1], img.shape[0], 0, E.GL_RGBA,
                       E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, min_filter)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    return tex


def _texture_cube(g, size, seed):
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_CUBE_MAP, tex)
    for face in range(6):
        for level, img in enumerate(mip_chain((size, size), seed * 7 + face)):
            g.glTexImage2D(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, E.GL_RGBA8, img.shape[1], img.shape[0],
                           0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
    g.glTexParameteri(E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR_MIPMAP_LINEAR)
    g.glTexParameteri(E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    return tex


def _camera(g, case: Case, distance=3.0):
    vw, vh = case.viewport
    g.glViewport(0, 0, vw, vh)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    g.glTranslatef(0.0, 0.0, -distance)
    if case.rotate[0]:
        g.glRotatef(*case.rotate)
    if case.normals == "NORMALIZE":
        g.glScalef(1.25, 0.75, 1.5)
        g.glEnable(E.GL_NORMALIZE)
    elif case.normals == "RESCALE_NORMAL":
        g.glScalef(0.625, 0.625, 0.625)
        g.glEnable(E.GL_RESCALE_NORMAL)


def _draw_sphere(g, case: Case):
    pos, nrm = sphere_triangles()
    if case.normals == "NORMALIZE":
        pos = pos * np.float32(0.8)
    g.glBegin(E.GL_TRIANGLES)
    for p, n in zip(pos, nrm):
        # unnormalised normals when GL_NORMALIZE is on (the normalisation is what is tested)
        k = 1.0 if case.normals == "none" else 1.5
        g.glNormal3f(float(n[0] * k), float(n[1] * k), float(n[2] * k))
        g.glVertex3f(float(p[0]), float(p[1]), float(p[2]))
    g.glEnd()


def _sphere(g, case: Case):
    mode = getattr(E, "GL_" + case.mode)
    if case.mode == "SPHERE_MAP":
        _texture_2d(g, (32, 32), case.seed)
        g.glEnable(E.GL_TEXTURE_2D)
        coords = ((E.GL_S, E.GL_TEXTURE_GEN_S), (E.GL_T, E.GL_TEXTURE_GEN_T))
    else:
        _texture_cube(g, 16, case.seed)
        g.glEnable(E.GL_TEXTURE_CUBE_MAP)
        # a 2D texture enabled too: the cube map takes precedence on the unit
        g.glEnable(E.GL_TEXTURE_2D)
        coords = ((E.GL_S, E.GL_TEXTURE_GEN_S), (E.GL_T, E.GL_TEXTURE_GEN_T), (E.GL_R, E.GL_TEXTURE_GEN_R))
        if case.seamless:
            g.glEnable(E.GL_TEXTURE_CUBE_MAP_SEAMLESS)
    for coord, cap in coords:
        g.glTexGeni(coord, E.GL_TEXTURE_GEN_MODE, mode)
        g.glEnable(cap)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, getattr(E, "GL_" + case.env))
    g.glEnable(E.GL_DEPTH_TEST)
    _camera(g, case)
    _draw_sphere(g, case)


def _floor(g, case: Case, color, corners=((-1.5, -1.0, 1.0), (1.5, -1.0, 1.0), (1.5, -1.0, -3.0),
                                           (-1.5, -1.0, -3.0)), n=4):
    """A tessellated floor quad (n x n quads) with normal +Y.

    The colour is given inside glBegin/glEnd: Mesa's fixed-function fragment
    shader reads a colour that no vertex carries as a constant (the current
    colour, ``filter_fp_input_mask``), not interpolated.
    """
    c = np.array(corners, np.float32)
    g.glNormal3f(0.0, 1.0, 0.0)
    g.glBegin(E.GL_QUADS)
    g.glColor4f(*color)
    for i in range(n):
        for j in range(n):
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                u, v = (i + di) / n, (j + dj) / n
                p = (c[0] * (1 - u) * (1 - v) + c[1] * u * (1 - v) + c[2] * u * v + c[3] * (1 - u) * v)
                g.glVertex3f(float(p[0]), float(p[1]), float(p[2]))
    g.glEnd()


def _projector_matrix(g):
    """Texture matrix: bias (0.5) * a projector frustum * the projector's view."""
    g.glMatrixMode(E.GL_TEXTURE)
    g.glLoadIdentity()
    g.glTranslatef(0.5, 0.5, 0.5)
    g.glScalef(0.5, 0.5, 0.5)
    g.glFrustum(-0.4, 0.4, -0.4, 0.4, 1.0, 8.0)
    g.glRotatef(35.0, 1.0, 0.0, 0.0)
    g.glTranslatef(0.25, -2.0, -2.5)
    g.glMatrixMode(E.GL_MODELVIEW)


_IDENT_PLANES = ((E.GL_S, E.GL_TEXTURE_GEN_S, (1, 0, 0, 0)), (E.GL_T, E.GL_TEXTURE_GEN_T, (0, 1, 0, 0)),
                 (E.GL_R, E.GL_TEXTURE_GEN_R, (0, 0, 1, 0)), (E.GL_Q, E.GL_TEXTURE_GEN_Q, (0, 0, 0, 1)))


def _projected(g, case: Case):
    """A projected texture on the floor: S, T, Q (and R) generated, the projector in the texture matrix."""
    _texture_2d(g, (32, 32), case.seed)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_S, E.GL_CLAMP_TO_EDGE)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_T, E.GL_CLAMP_TO_EDGE)
    g.glEnable(E.GL_TEXTURE_2D)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, getattr(E, "GL_" + case.env))
    mode = getattr(E, "GL_" + case.mode)
    plane_name = E.GL_EYE_PLANE if case.mode == "EYE_LINEAR" else E.GL_OBJECT_PLANE
    _camera(g, case, distance=0.5)
    # the eye planes are set under the camera's modelview: stored times its inverse
    for coord, cap, plane in _IDENT_PLANES:
        g.glTexGeni(coord, E.GL_TEXTURE_GEN_MODE, mode)
        g.glTexGenfv(coord, plane_name, np.array(plane, np.float32))
        g.glEnable(cap)
    _projector_matrix(g)
    _floor(g, case, (0.75, 0.5, 1.0, 1.0))


def _shadow(g, case: Case):
    """A shadow-map lookup: a depth texture compared with r/q of the projected eye-linear coordinates."""
    rng = np.random.default_rng(case.seed)
    size = 16
    depth = rng.uniform(0.55, 0.95, (size, size)).astype(np.float32)
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_DEPTH_COMPONENT24, size, size, 0, E.GL_DEPTH_COMPONENT, E.GL_FLOAT,
                   depth)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_S, E.GL_CLAMP_TO_EDGE)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_T, E.GL_CLAMP_TO_EDGE)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_COMPARE_MODE, E.GL_COMPARE_REF_TO_TEXTURE)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_COMPARE_FUNC, getattr(E, "GL_" + case.compare_func))
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_DEPTH_TEXTURE_MODE, getattr(E, "GL_" + case.depth_mode))
    g.glEnable(E.GL_TEXTURE_2D)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, getattr(E, "GL_" + case.env))
    _camera(g, case, distance=0.5)
    for coord, cap, plane in _IDENT_PLANES:
        g.glTexGeni(coord, E.GL_TEXTURE_GEN_MODE, E.GL_EYE_LINEAR)
        g.glTexGenfv(coord, E.GL_EYE_PLANE, np.array(plane, np.float32))
        g.glEnable(cap)
    _projector_matrix(g)
    _floor(g, case, (0.9, 0.6, 0.3, 0.8))


def _quad_coords(g, case: Case, coords):
    """A perspective quad (glFrustum, rotated) whose corners carry the texture coordinates ``coords``."""
    _camera(g, case, distance=2.0)
    corners = ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0))
    g.glBegin(E.GL_QUADS)
    for (x, y), tc in zip(corners, coords):
        g.glColor4f(0.8, 0.4, 0.6, 0.9)
        g.glTexCoord4f(*tc)
        g.glVertex2f(x, y)
    g.glEnd()


def _cube_quad(g, case: Case):
    """A cube map sampled with explicit (s, t, r, q), q != 1: the direction is (s, t, r) * (1/q)."""
    _texture_cube(g, 16, case.seed)
    if case.seamless:
        g.glEnable(E.GL_TEXTURE_CUBE_MAP_SEAMLESS)
    if case.seamless_tex:
        g.glTexParameteri(E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_CUBE_MAP_SEAMLESS, 1)
    # precedence: CUBE_MAP over 3D over 2D over 1D (the 3D and 1D targets hold nothing complete)
    for cap in (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP):
        g.glEnable(cap)
    _texture_2d(g, (8, 8), case.seed + 1)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, getattr(E, "GL_" + case.env))
    _quad_coords(g, case, ((-1.0, -0.8, 0.6, 0.5), (1.2, -0.7, 0.4, 1.5), (0.9, 1.1, -0.5, 2.0),
                           (-0.6, 0.9, -0.9, 0.75)))


def _shadow_quad(g, case: Case):
    """A depth texture with COMPARE_MODE and explicit (s, t, r, q): 1D compares with t/q, 2D with r/q."""
    rng = np.random.default_rng(case.seed)
    size = 16
    one_d = case.mode == "1D"
    target = E.GL_TEXTURE_1D if one_d else E.GL_TEXTURE_2D
    depth = rng.uniform(0.2, 0.8, (1 if one_d else size, size)).astype(np.float32)
    tex = g.glGenTextures(1)
    g.glBindTexture(target, tex)
    if one_d:
        g.glTexImage1D(target, 0, E.GL_DEPTH_COMPONENT24, size, 0, E.GL_DEPTH_COMPONENT, E.GL_FLOAT, depth)
    else:
        g.glTexImage2D(target, 0, E.GL_DEPTH_COMPONENT24, size, size, 0, E.GL_DEPTH_COMPONENT, E.GL_FLOAT, depth)
    g.glTexParameteri(target, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR)
    g.glTexParameteri(target, E.GL_TEXTURE_MAG_FILTER, E.GL_LINEAR)
    g.glTexParameteri(target, E.GL_TEXTURE_COMPARE_MODE, E.GL_COMPARE_REF_TO_TEXTURE)
    g.glTexParameteri(target, E.GL_TEXTURE_COMPARE_FUNC, getattr(E, "GL_" + case.compare_func))
    g.glTexParameteri(target, E.GL_DEPTH_TEXTURE_MODE, getattr(E, "GL_" + case.depth_mode))
    g.glEnable(target)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, getattr(E, "GL_" + case.env))
    # the reference sweeps across [0, 1] over the quad, in the coordinate after the target's ones
    if one_d:
        coords = ((0.0, 0.1, 5.0, 1.0), (1.5, 0.3, -5.0, 1.5), (1.0, 1.8, 0.0, 2.0), (0.0, 0.7, 9.0, 1.0))
    else:
        coords = ((0.0, 0.0, 0.1, 1.0), (1.5, 0.0, 0.3, 1.5), (2.0, 2.0, 1.8, 2.0), (0.0, 1.0, 0.7, 1.0))
    _quad_coords(g, case, coords)


def _multi_unit(g, case: Case):
    """Unit 0: a 2D texture with the vertex's coordinates; unit 1: a cube map by texgen (per-unit state)."""
    g.glActiveTexture(E.GL_TEXTURE1)
    _texture_cube(g, 16, case.seed)
    g.glEnable(E.GL_TEXTURE_CUBE_MAP)
    for coord in (E.GL_S, E.GL_T, E.GL_R):
        g.glTexGeni(coord, E.GL_TEXTURE_GEN_MODE, getattr(E, "GL_" + case.mode))
        g.glEnable(E.GL_TEXTURE_GEN_S + coord - E.GL_S)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
    g.glActiveTexture(E.GL_TEXTURE0)
    _texture_2d(g, (16, 16), case.seed + 5)
    g.glEnable(E.GL_TEXTURE_2D)
    # texgen enabled on unit 2, which samples nothing: no effect
    g.glActiveTexture(E.GL_TEXTURE2)
    g.glEnable(E.GL_TEXTURE_GEN_S)
    g.glActiveTexture(E.GL_TEXTURE0)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, getattr(E, "GL_" + case.env))
    _camera(g, case, distance=2.0)
    corners = ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0))
    g.glBegin(E.GL_QUADS)
    for k, (x, y) in enumerate(corners):
        g.glNormal3f(0.3 * x, 0.3 * y, 1.0)
        g.glTexCoord2f(0.5 + x, 0.25 + y)
        g.glVertex2f(x, y)
    g.glEnd()


_PRECEDENCE_TARGETS = {"1D": E.GL_TEXTURE_1D, "2D": E.GL_TEXTURE_2D, "3D": E.GL_TEXTURE_3D,
                       "CUBE": E.GL_TEXTURE_CUBE_MAP}


def _precedence(g, case: Case):
    """Several targets enabled on unit 0, some incomplete: the first complete of CUBE, 3D, 2D, 1D is used.

    ``case.mode`` lists ``TARGET:complete`` pairs, e.g. ``"CUBE:0,3D:1,2D:1"``; an incomplete texture has
    a mipmapping min filter and only level 0.
    """
    rng = np.random.default_rng(case.seed)
    for item in case.mode.split(","):
        name, complete = item.split(":")
        target = _PRECEDENCE_TARGETS[name]
        if name == "CUBE":
            tex = _texture_cube(g, 8, case.seed)
        elif name == "2D":
            tex = _texture_2d(g, (8, 8), case.seed + 1)
        else:
            tex = g.glGenTextures(1)
            g.glBindTexture(target, tex)
            if name == "1D":
                img = rng.integers(0, 256, (8, 4), dtype=np.uint8)
                g.glTexImage1D(target, 0, E.GL_RGBA8, 8, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
            else:
                img = rng.integers(0, 256, (4, 8, 8, 4), dtype=np.uint8)
                g.glTexImage3D(target, 0, E.GL_RGBA8, 8, 8, 4, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE, img)
            g.glTexParameteri(target, E.GL_TEXTURE_MIN_FILTER, E.GL_LINEAR)
        if complete == "0":
            g.glTexParameteri(target, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST_MIPMAP_NEAREST)
            if name in ("CUBE", "2D"):
                g.glTexParameteri(target, E.GL_TEXTURE_MAX_LEVEL, 1000)
                g.glTexParameteri(target, E.GL_TEXTURE_BASE_LEVEL, 0)
                # drop the chain's completeness: a level 1 of the wrong size
                face = E.GL_TEXTURE_CUBE_MAP_POSITIVE_X if name == "CUBE" else target
                g.glTexImage2D(face, 1, E.GL_RGBA8, 3, 3, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                               np.zeros((3, 3, 4), np.uint8))
        g.glEnable(target)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_REPLACE)
    _quad_coords(g, case, ((-0.7, -0.6, 0.3, 1.0), (1.3, -0.5, 0.6, 1.0), (1.1, 1.2, 0.9, 1.0),
                           (-0.4, 0.9, -0.8, 1.0)))


def _shadow_cube(g, case: Case):
    """A depth cube map with COMPARE_MODE: the reference is q * (1/q), 1 give or take an ulp.

    The depth texels are 1, 1 - 2^-24 and 0.5 (DEPTH_COMPONENT32F, no clamping), so that the
    rounding of the reference decides EQUAL / LEQUAL / GREATER.
    """
    rng = np.random.default_rng(case.seed)
    size = 8
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_CUBE_MAP, tex)
    values = np.array([1.0, np.nextafter(np.float32(1), np.float32(0)), 0.5], np.float32)
    for face in range(6):
        depth = rng.choice(values, (size, size)).astype(np.float32)
        g.glTexImage2D(E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, E.GL_DEPTH_COMPONENT32F, size, size, 0,
                       E.GL_DEPTH_COMPONENT, E.GL_FLOAT, depth)
    g.glTexParameteri(E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
    g.glTexParameteri(E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_MAG_FILTER, E.GL_NEAREST)
    g.glTexParameteri(E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_COMPARE_MODE, E.GL_COMPARE_REF_TO_TEXTURE)
    g.glTexParameteri(E.GL_TEXTURE_CUBE_MAP, E.GL_TEXTURE_COMPARE_FUNC, getattr(E, "GL_" + case.compare_func))
    g.glTexParameteri(E.GL_TEXTURE_CUBE_MAP, E.GL_DEPTH_TEXTURE_MODE, getattr(E, "GL_" + case.depth_mode))
    g.glEnable(E.GL_TEXTURE_CUBE_MAP)
    g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, getattr(E, "GL_" + case.env))
    _quad_coords(g, case, ((-1.0, -0.8, 0.6, 0.3), (1.2, -0.7, 0.4, 1.7), (0.9, 1.1, -0.5, 3.1),
                           (-0.6, 0.9, -0.9, 0.7)))


def draw(g, case: Case) -> bytes:
    """Issue the case's calls through ``g`` (``pygl_soft.GL`` or PyOpenGL on Mesa); return the read-back."""
    {"sphere": _sphere, "floor": _projected, "shadow": _shadow, "cubequad": _cube_quad,
     "shadowquad": _shadow_quad, "multiunit": _multi_unit, "precedence": _precedence,
     "shadowcube": _shadow_cube}[case.kind](g, case)
    vw, vh = case.viewport
    return g.glReadPixels(0, 0, vw, vh, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare; returns :class:`Figures` (and images)."""
    return run_stream(lambda g: draw(g, case), case.viewport, keep_images)


def sphere_cases() -> list:
    """SPHERE_MAP, REFLECTION_MAP and NORMAL_MAP on the sphere, with the normal variants."""
    out = []
    for mode in ("SPHERE_MAP", "REFLECTION_MAP", "NORMAL_MAP"):
        out.append(Case("sphere", mode))
        out.append(Case("sphere", mode, normals="NORMALIZE", rotate=(-50.0, 0.3, 1.0, 0.2)))
        out.append(Case("sphere", mode, normals="RESCALE_NORMAL", rotate=(0.0, 0.0, 0.0, 1.0)))
    out.append(Case("sphere", "REFLECTION_MAP", seamless=True, env="MODULATE"))
    out.append(Case("sphere", "SPHERE_MAP", rotate=(90.0, 0.0, 1.0, 0.0), env="MODULATE"))
    return out


def projected_cases() -> list:
    """EYE_LINEAR and OBJECT_LINEAR projected textures on the floor."""
    return [Case("floor", m, rotate=r, env=env) for m in ("EYE_LINEAR", "OBJECT_LINEAR")
            for r, env in (((20.0, 1.0, 0.0, 0.0), "REPLACE"), ((30.0, 1.0, 1.0, 0.0), "MODULATE"))]


def shadow_cases() -> list:
    """A shadow lookup under each DEPTH_TEXTURE_MODE and a few compare functions."""
    return [Case("shadow", "EYE_LINEAR", rotate=(20.0, 1.0, 0.0, 0.0), depth_mode=dm, compare_func=cf, env=env)
            for dm, cf, env in (("LUMINANCE", "LEQUAL", "MODULATE"), ("INTENSITY", "GREATER", "REPLACE"),
                                ("ALPHA", "LEQUAL", "MODULATE"), ("RED", "GEQUAL", "REPLACE"))]


def cube_quad_cases() -> list:
    """Explicit cube-map directions with q != 1, seamless or not."""
    return [Case("cubequad", "CUBE", rotate=(25.0, 0.0, 1.0, 0.0), seamless=sm, seamless_tex=st, env=env)
            for sm, st, env in ((False, False, "REPLACE"), (True, False, "MODULATE"), (False, True, "REPLACE"))]


def shadow_quad_cases() -> list:
    """Shadow lookups with explicit coordinates on 1D and 2D depth textures."""
    return [Case("shadowquad", target, rotate=(25.0, 0.0, 1.0, 0.0), depth_mode=dm, compare_func=cf, env=env)
            for target in ("1D", "2D")
            for dm, cf, env in (("LUMINANCE", "LEQUAL", "MODULATE"), ("ALPHA", "GREATER", "REPLACE"))]


def multi_unit_cases() -> list:
    """Texgen on unit 1 only (REFLECTION_MAP, NORMAL_MAP into a cube map), unit 0 plain."""
    return [Case("multiunit", m, rotate=(35.0, 1.0, 0.5, 0.0), env="REPLACE") for m in ("REFLECTION_MAP", "NORMAL_MAP")]


def shadow_cube_cases() -> list:
    """Shadow lookups on a depth cube map (reference q/q), EQUAL, LEQUAL and GREATER."""
    return [Case("shadowcube", "CUBE", rotate=(25.0, 0.0, 1.0, 0.0), depth_mode=dm, compare_func=cf, env="REPLACE")
            for dm, cf in (("LUMINANCE", "EQUAL"), ("INTENSITY", "LEQUAL"), ("RED", "GREATER"))]


def precedence_cases() -> list:
    """Target precedence on one unit (CUBE_MAP over 3D over 2D over 1D; incomplete targets skipped)."""
    return [Case("precedence", m, rotate=(20.0, 0.0, 1.0, 0.0)) for m in (
        "1D:1,2D:1,3D:1,CUBE:1", "1D:1,2D:1,3D:1,CUBE:0", "1D:1,2D:1,3D:0,CUBE:0", "1D:1,2D:0,3D:0,CUBE:0",
        "1D:1,2D:0,CUBE:1", "2D:1,CUBE:0")]


def all_cases() -> list:
    """Every scene of this module."""
    return (sphere_cases() + projected_cases() + shadow_cases() + cube_quad_cases() + shadow_quad_cases()
            + multi_unit_cases() + precedence_cases() + shadow_cube_cases())


def main() -> int:
    """Print one line per case and the totals."""
    total, exact, bad = run_table(all_cases(), run_case, lambda fig: fig.exact != fig.pixels, show_errors=True)
    print(f"{exact}/{total} pixels exact; {len(bad)} inexact cases")
    comps = same = 0
    for config, modelview, texmat in vertex_cases():
        ok, n, ulps = run_vertex_case(config, modelview, texmat)
        comps, same = comps + n, same + ok
        if ok != n:
            print(f"vertex {config[0]}-{modelview}{'-texmat' if texmat else ''}: {ok}/{n} exact, worst {ulps} ulps")
            bad.append(config[0])
    print(f"vertex sweep: {same}/{comps} generated coordinate components bit-exact")
    return 1 if bad else 0


# --------------------------------------------------------------------------- vertex-level sweep
#
# The pixels above hide most coordinate rounding (an ulp rarely moves an 8-bit texel), so the
# generated coordinates themselves are compared too: Mesa's through GL feedback mode (the draw
# module runs the same vertex program; feedback_vertex reports the TEX0 output as computed),
# pygl_soft's from the vertex stage (texgen, then the texture matrix).

#: modelview builders: (name, calls) with calls a list of (GL function, args)
MODELVIEWS = {
    "translate": [("glTranslatef", (0.5, -1.25, -3.0))],
    "rotate": [("glTranslatef", (0.25, 0.5, -2.0)), ("glRotatef", (37.0, 0.3, -0.8, 0.5))],
    "rotate-axis": [("glRotatef", (-71.0, 0.0, 1.0, 0.0)), ("glTranslatef", (0.0, 0.0, -2.5))],
    "uniform-scale": [("glTranslatef", (0.0, 0.0, -2.0)), ("glRotatef", (20.0, 1.0, 0.0, 0.0)),
                      ("glScalef", (1.75, 1.75, 1.75))],
    "general-scale": [("glTranslatef", (0.1, 0.2, -2.0)), ("glRotatef", (-33.0, 1.0, 2.0, 3.0)),
                      ("glScalef", (0.5, 1.5, 2.25))],
    "scale-2d": [("glScalef", (1.5, 0.75, 1.0)), ("glTranslatef", (0.5, 0.25, 0.0))],
    "loadmatrix-affine": [("glLoadMatrixf", (np.array([0.8, 0.1, -0.3, 0, 0.2, 1.1, 0.4, 0, -0.3, 0.25, 0.9, 0,
                                                        0.5, -0.5, -3.0, 1], np.float32),))],
    "loadmatrix-general": [("glLoadMatrixf", (np.array([0.9, 0.1, -0.2, 0.05, 0.15, 1.2, 0.3, -0.02, -0.25, 0.2,
                                                         0.8, 0.01, 0.4, -0.3, -2.5, 1.1], np.float32),))],
}

#: modelviews applied after the planes are set (the eye planes keep the identity's inverse)
MODELVIEWS["general-scale-after-planes"] = MODELVIEWS["general-scale"]
_AFTER_PLANES = {"general-scale-after-planes"}

#: texgen configurations: (name, {coord index: mode}, normals)
VERTEX_CONFIGS = [
    ("obj-eye", {0: "OBJECT_LINEAR", 1: "EYE_LINEAR", 2: "OBJECT_LINEAR", 3: "EYE_LINEAR"}, "none"),
    ("sphere", {0: "SPHERE_MAP", 1: "SPHERE_MAP"}, "none"),
    ("reflect", {0: "REFLECTION_MAP", 1: "REFLECTION_MAP", 2: "REFLECTION_MAP"}, "none"),
    ("normal", {0: "NORMAL_MAP", 1: "NORMAL_MAP", 2: "NORMAL_MAP"}, "none"),
    ("normal-normalize", {0: "NORMAL_MAP", 1: "NORMAL_MAP", 2: "NORMAL_MAP"}, "NORMALIZE"),
    ("normal-rescale", {0: "NORMAL_MAP", 1: "NORMAL_MAP", 2: "NORMAL_MAP"}, "RESCALE_NORMAL"),
    ("normal-both", {0: "NORMAL_MAP", 1: "NORMAL_MAP", 2: "NORMAL_MAP"}, "BOTH"),
    ("sphere-reflect-rescale", {0: "SPHERE_MAP", 1: "SPHERE_MAP", 2: "REFLECTION_MAP", 3: "OBJECT_LINEAR"},
     "RESCALE_NORMAL"),
    ("mixed-normalize", {0: "REFLECTION_MAP", 1: "SPHERE_MAP", 2: "NORMAL_MAP", 3: "EYE_LINEAR"}, "NORMALIZE"),
]

_PLANES = np.array([[0.3, -0.7, 0.2, 0.5], [-0.45, 0.15, 0.9, -0.25], [0.6, 0.35, -0.55, 0.1],
                    [0.05, -0.2, 0.4, 1.2]], np.float32)


def vertex_points(seed: int, n: int = 256):
    """(positions (N, 4), normals (N, 3), texcoords (N, 4)) float32, seeded."""
    rng = np.random.default_rng(seed)
    pos = np.ones((n, 4), np.float32)
    pos[:, :3] = rng.uniform(-1, 1, (n, 3))
    nrm = rng.normal(size=(n, 3)).astype(np.float32) * rng.uniform(0.5, 2.0, (n, 1)).astype(np.float32)
    tc = rng.uniform(-2, 2, (n, 4)).astype(np.float32)
    return pos, nrm, tc


def vertex_setup(g, config, modelview: str, texmat: bool) -> None:
    """The state calls of one vertex case, on ``g``: a complete texture on unit 0, texgen, matrices."""
    name, modes, normals = config
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    g.glTexImage2D(E.GL_TEXTURE_2D, 0, E.GL_RGBA8, 1, 1, 0, E.GL_RGBA, E.GL_UNSIGNED_BYTE,
                   np.zeros(4, np.uint8))
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, E.GL_NEAREST)
    g.glEnable(E.GL_TEXTURE_2D)
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glOrtho(-16.0, 16.0, -16.0, 16.0, -16.0, 16.0)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()
    if modelview not in _AFTER_PLANES:
        for fn, args in MODELVIEWS[modelview]:
            getattr(g, fn)(*args)
    for k, coord in enumerate((E.GL_S, E.GL_T, E.GL_R, E.GL_Q)):
        g.glTexGenfv(coord, E.GL_OBJECT_PLANE, _PLANES[k])
        g.glTexGenfv(coord, E.GL_EYE_PLANE, _PLANES[(k + 1) % 4])
        if k in modes:
            g.glTexGeni(coord, E.GL_TEXTURE_GEN_MODE, getattr(E, "GL_" + modes[k]))
            g.glEnable(E.GL_TEXTURE_GEN_S + k)
    if modelview in _AFTER_PLANES:
        for fn, args in MODELVIEWS[modelview]:
            getattr(g, fn)(*args)
    if normals in ("NORMALIZE", "BOTH"):
        g.glEnable(E.GL_NORMALIZE)
    if normals in ("RESCALE_NORMAL", "BOTH"):
        g.glEnable(E.GL_RESCALE_NORMAL)
    if texmat:
        g.glMatrixMode(E.GL_TEXTURE)
        g.glTranslatef(0.5, 0.25, 0.125)
        g.glRotatef(15.0, 0.2, 0.4, 1.0)
        g.glScalef(0.5, 2.0, 1.5)
        g.glMatrixMode(E.GL_MODELVIEW)


def soft_vertex_texcoords(config, modelview: str, texmat: bool, seed: int) -> np.ndarray:
    """pygl_soft's unit-0 texture coordinates (N, 4) for the case (vertex stage only)."""
    from pygl_soft.pipeline import transform
    from pygl_soft.pipeline.texgen import generate
    from pygl_soft.pipeline.validate import update_state

    pos, nrm, tc = vertex_points(seed)
    ctx = pygl_soft.create_context(16, 16)
    vertex_setup(GL, config, modelview, texmat)
    update_state(ctx)
    full = np.tile(np.array([0, 0, 0, 1], np.float32), (len(pos), 8, 1))
    full[:, 0] = tc
    out = generate(ctx, [0], pos, nrm, full)[:, 0]
    if 0 in ctx.ff.matrices.texmat_enabled:
        out = transform.transform_points(ctx.ff.matrices.texture(0).top.m, out)
    pygl_soft.make_current(None)
    return out


def mesa_vertex_texcoords(config, modelview: str, texmat: bool, seed: int) -> np.ndarray:
    """Mesa's unit-0 texture coordinates (N, 4) through GL_FEEDBACK (GL_3D_COLOR_TEXTURE points)."""
    import ctypes

    from pygl_soft.reference import fresh_mesa

    pos, nrm, tc = vertex_points(seed)
    gl = fresh_mesa(16, 16)
    vertex_setup(gl, config, modelview, texmat)
    size = len(pos) * 12 + 16
    buf = (ctypes.c_float * size)()
    # the raw entry points: PyOpenGL's wrappers parse the buffer into objects
    from OpenGL.raw.GL.VERSION.GL_1_0 import glFeedbackBuffer, glRenderMode

    glFeedbackBuffer(size, gl.GL_3D_COLOR_TEXTURE, buf)
    glRenderMode(gl.GL_FEEDBACK)
    gl.glBegin(gl.GL_POINTS)
    for p, n, t in zip(pos, nrm, tc):
        gl.glNormal3f(*(float(v) for v in n))
        gl.glTexCoord4f(*(float(v) for v in t))
        gl.glVertex4f(*(float(v) for v in p))
    gl.glEnd()
    count = glRenderMode(gl.GL_RENDER)
    err = gl.glGetError()
    if err or count != len(pos) * 12:
        raise RuntimeError(f"feedback: {count} values (expected {len(pos) * 12}), error 0x{int(err):04X}")
    data = np.frombuffer(buf, np.float32)[:count].reshape(-1, 12)
    return data[:, 8:12].copy()


def vertex_cases() -> list:
    """(config, modelview, texture matrix) triples of the vertex sweep."""
    out = []
    for i, config in enumerate(VERTEX_CONFIGS):
        for j, mv in enumerate(MODELVIEWS):
            out.append((config, mv, (i + j) % 3 == 0))
    return out


def run_vertex_case(config, modelview: str, texmat: bool, seed: int = 11):
    """(exact components, total, max |difference| in ulps) of one vertex case."""
    ours = soft_vertex_texcoords(config, modelview, texmat, seed)
    theirs = mesa_vertex_texcoords(config, modelview, texmat, seed)
    same = (ours.view(np.uint32) == theirs.view(np.uint32)) | (np.isnan(ours) & np.isnan(theirs))
    ulps = np.abs(ours.view(np.int32).astype(np.int64) - theirs.view(np.int32).astype(np.int64))
    return int(same.sum()), int(same.size), int(ulps[~same].max()) if (~same).any() else 0


if __name__ == "__main__":
    raise SystemExit(main())
