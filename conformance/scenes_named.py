"""The named scenes of issue 4: pygl_soft against Mesa llvmpipe, every pixel and glGetError.

Each case is one GL call stream (:class:`Case`: ``body(g)`` issues it through
``pygl_soft.GL`` or PyOpenGL on Mesa and returns the read-back), drawn by
pygl_soft and replayed on a fresh Mesa context by
:func:`conformance.scenes_quads.run_stream`; the read-backs are compared pixel
by pixel and the final glGetError of both sides must agree.

Families (each a function returning its cases):

* :func:`cube_cases`: a textured cube under glFrustum, glRotate about
  several axes (edges near-parallel to the view direction among them), the
  depth test GL_LESS, six GL_QUADS faces with texture coordinates,
  LINEAR_MIPMAP_LINEAR and NEAREST;
* :func:`lightmap_cases`: a room (floor and walls), unit 0 a base texture
  MODULATE, unit 1 a low-resolution lightmap LINEAR MODULATE, one
  glMultiTexCoord2f per unit and vertex;
* :func:`dot3_cases`: DOT3 bump mapping: unit 0 a normal map in COMBINE
  DOT3_RGB (or DOT3_RGBA) against the light vector in the primary colour
  (``L * 0.5 + 0.5`` per vertex), unit 1 the base texture modulating PREVIOUS;
* :func:`texmatrix_cases`: an animated texture matrix (translate, rotate,
  scale on glMatrixMode(GL_TEXTURE)), one case per frame, REPEAT and
  MIRRORED_REPEAT;
* :func:`fog_floor_cases`: a large textured floor under LINEAR, EXP and EXP2
  fog, each with the three glHint(GL_FOG_HINT) values;
* :func:`decal_cases`: decals over a textured base quad: alpha textures
  blended with SRC_ALPHA / ONE_MINUS_SRC_ALPHA under glDepthFunc(GL_LEQUAL)
  or glPolygonOffset, and the GL_DECAL environment;
* :func:`sphere_cases`: named variants of :mod:`conformance.scenes_texgen`'s
  sphere (SPHERE_MAP, REFLECTION_MAP into a cube map), drawn by its helpers.

Textures are seeded numpy images of several kinds (noise, checkers,
gradients, rings) and sizes, so every run is the same.

Run as a script for the table: ``python -m conformance.scenes_named``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from pygl_soft.core import enums as E
from conformance.scenes_quads import run_stream, run_table

#: known inexact cases: id -> reason with figures; must stay empty to resolve issue 4
EXPECTED_FAILURES: dict = {}

F32 = np.float32


@dataclass(frozen=True)
class Case:
    """One named scene: ``body(g)`` issues the whole stream after the viewport and clear, returns nothing."""

    id: str
    body: Callable
    viewport: tuple = (64, 64)
    clear: tuple = (0.1, 0.15, 0.2, 1.0)


def draw(g, case: Case) -> bytes:
    """Issue ``case`` through ``g``; return the read-back (RGBA, unsigned bytes)."""
    vw, vh = case.viewport
    g.glViewport(0, 0, vw, vh)
    g.glClearColor(*case.clear)
    g.glClearDepth(1.0)
    g.glClear(E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT)
    case.body(g)
    return g.glReadPixels(0, 0, vw, vh, E.GL_RGBA, E.GL_UNSIGNED_BYTE)


def run_case(case: Case, keep_images: bool = False):
    """Draw ``case`` on pygl_soft, replay it on Mesa, compare; returns Figures (and images)."""
    return run_stream(lambda g: draw(g, case), case.viewport, keep_images)


# ----------------------------------------------------------------------------------------------
# Textures: seeded images of several kinds

def image(kind: str, size, seed: int, channels: int = 4) -> np.ndarray:
    """A seeded (h, w, channels) uint8 image.

    ``kind``: 'noise' (uniform texels), 'checker' (two random colours in
    squares of an eighth of the smaller side), 'gradient' (a smooth ramp plus a little noise), 'rings'
    (concentric rings in colour and, sharper, in alpha: a decal), 'normal' (a bumpy normal
    map, ``n * 0.5 + 0.5`` with n of unit length), 'light' (a smooth
    lightmap with a few bright spots).
    """
    w, h = size
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    u, v = (x + 0.5) / w, (y + 0.5) / h
    if kind == "noise":
        img = rng.integers(0, 256, (h, w, channels))
    elif kind == "checker":
        c = rng.integers(0, 256, (2, channels))
        cell = np.maximum(1, min(w, h) // 8)
        img = c[((x // cell + y // cell) % 2).astype(int)]
    elif kind == "gradient":
        base = rng.uniform(0, 1, (channels, 3))
        ramp = base[:, 0] + base[:, 1] * u[..., None] + base[:, 2] * v[..., None]
        img = np.clip((ramp % 1.0) * 255 + rng.integers(-8, 9, (h, w, channels)), 0, 255)
    elif kind == "rings":
        r = np.hypot(u - 0.5, v - 0.5)
        col = rng.integers(0, 256, channels)
        img = col * (0.7 + 0.3 * np.cos(r * 20))[..., None]
        img[..., -1] = np.clip(255 * (0.6 + 0.6 * np.cos(r * 30)) * (r < 0.45), 0, 255)
    elif kind == "normal":
        # a height field of random bumps; n = normalize(-dh/dx, -dh/dy, 1)
        dx, dy = np.zeros((h, w)), np.zeros((h, w))
        for cx, cy, s, a in rng.uniform((0, 0, 0.05, -1), (1, 1, 0.2, 1), (6, 4)):
            bump = a * np.exp(-((u - cx) ** 2 + (v - cy) ** 2) / (2 * s * s)) / (s * s)
            dx, dy = dx - bump * (u - cx), dy - bump * (v - cy)
        n = np.stack([-dx * 0.15, -dy * 0.15, np.ones_like(dx)], -1)
        n /= np.linalg.norm(n, axis=-1, keepdims=True)
        img = np.rint((n * 0.5 + 0.5) * 255)
        if channels == 4:
            img = np.concatenate([img, rng.integers(0, 256, (h, w, 1))], -1)
    elif kind == "light":
        lum = 0.25 + np.zeros((h, w))
        for cx, cy, s, a in rng.uniform((0, 0, 0.1, 0.3), (1, 1, 0.4, 0.9), (3, 4)):
            lum += a * np.exp(-((u - cx) ** 2 + (v - cy) ** 2) / (2 * s * s))
        tint = rng.uniform(0.7, 1.0, channels)
        img = np.clip(lum[..., None] * tint * 255, 0, 255)
    else:
        raise ValueError(f"unknown image kind {kind!r}")
    return np.ascontiguousarray(img, dtype=np.uint8)


_FORMATS = {1: (E.GL_LUMINANCE8, E.GL_LUMINANCE), 3: (E.GL_RGB8, E.GL_RGB), 4: (E.GL_RGBA8, E.GL_RGBA)}


def texture(g, kind: str, size, seed: int, min_filter=E.GL_LINEAR_MIPMAP_LINEAR, mag_filter=E.GL_LINEAR,
            wrap=E.GL_REPEAT, channels: int = 4, internal=None, mipmaps: bool = True) -> int:
    """Create and bind a 2D texture on the active unit; levels are ``image(kind)`` halved to 1x1.

    Each level is its own seeded image (not a filtered reduction), so a
    wrong level choice shows.
    """
    fmt_internal, fmt = _FORMATS[channels]
    if internal is not None:
        fmt_internal = internal
    if channels == 1 and internal == E.GL_ALPHA8:
        fmt = E.GL_ALPHA
    tex = g.glGenTextures(1)
    g.glBindTexture(E.GL_TEXTURE_2D, tex)
    g.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)
    w, h = size
    level = 0
    while True:
        img = image(kind, (w, h), seed + 101 * level, channels)
        g.glTexImage2D(E.GL_TEXTURE_2D, level, fmt_internal, w, h, 0, fmt, E.GL_UNSIGNED_BYTE, img)
        if not mipmaps or (w == 1 and h == 1):
            break
        w, h, level = max(w // 2, 1), max(h // 2, 1), level + 1
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MIN_FILTER, min_filter)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_MAG_FILTER, mag_filter)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_S, wrap)
    g.glTexParameteri(E.GL_TEXTURE_2D, E.GL_TEXTURE_WRAP_T, wrap)
    return tex


def _projection(g, frustum=(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0)):
    g.glMatrixMode(E.GL_PROJECTION)
    g.glLoadIdentity()
    g.glFrustum(*frustum)
    g.glMatrixMode(E.GL_MODELVIEW)
    g.glLoadIdentity()


def perspective_frustum(fovy: float, aspect: float, near: float, far: float) -> tuple:
    """gluPerspective's view volume as glFrustum's arguments."""
    top = near * math.tan(math.radians(fovy) / 2)
    return (-top * aspect, top * aspect, -top, top, near, far)


def _bilinear(corners, u, v):
    c = np.asarray(corners, np.float64)
    return c[0] * (1 - u) * (1 - v) + c[1] * u * (1 - v) + c[2] * u * v + c[3] * (1 - u) * v


def _grid_quads(g, corners, n, coords, colors=None, extra=None):
    """A quad split into n x n GL_QUADS inside one glBegin/glEnd.

    ``coords``: list of (unit, (s0, t0, s1, t1)) texture coordinate ranges,
    glMultiTexCoord2f per unit and vertex; ``colors``: four corner colours
    (bilinear per vertex) or None; ``extra(g, u, v)`` is called before each
    glVertex (more attributes).
    """
    g.glBegin(E.GL_QUADS)
    for i in range(n):
        for j in range(n):
            for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                u, v = (i + di) / n, (j + dj) / n
                if colors is not None:
                    g.glColor4f(*(float(x) for x in _bilinear(colors, u, v)))
                for unit, (s0, t0, s1, t1) in coords:
                    g.glMultiTexCoord2f(E.GL_TEXTURE0 + unit, s0 + (s1 - s0) * u, t0 + (t1 - t0) * v)
                if extra is not None:
                    extra(g, u, v)
                p = _bilinear(corners, u, v)
                g.glVertex3f(float(p[0]), float(p[1]), float(p[2]))
    g.glEnd()


# ----------------------------------------------------------------------------------------------
# Textured cubes

#: (axis-angle rotations applied in order) per named rotation
CUBE_ROTATIONS = {
    "front": (),
    "y30": ((30.0, 0.0, 1.0, 0.0),),
    "x45-y30": ((45.0, 1.0, 0.0, 0.0), (30.0, 0.0, 1.0, 0.0)),
    "diag": ((54.7356, 1.0, 0.0, -1.0), (45.0, 0.0, 1.0, 0.0)),
    # side faces nearly edge-on: edges almost parallel to the view direction
    "y89.5": ((89.5, 0.0, 1.0, 0.0),),
    "x-0.3-y0.2": ((-0.3, 1.0, 0.0, 0.0), (0.2, 0.0, 1.0, 0.0)),
    "z20-x89.9": ((20.0, 0.0, 0.0, 1.0), (89.9, 1.0, 0.0, 0.0)),
    "axis-123": ((137.0, 1.0, 2.0, 3.0),),
}

# faces: four corners each (no culling: the depth test hides the back faces)
_CUBE_FACES = (
    ((1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)),      # +x
    ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)),  # -x
    ((-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)),      # +y
    ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)),  # -y
    ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)),      # +z
    ((1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)),  # -z
)


def _cube_body(rotations, min_filter, mag_filter, env, seed, distance=3.6, colored=False, fov=None, extra=(),
               generate=False, wrap=E.GL_REPEAT):
    """``extra``: more cubes, (x, y, z, scale, angle) each, drawn after the first (the depth test sorts them);
    ``generate``: level 0 only, the chain by glGenerateMipmap; ``wrap`` GL_CLAMP also sets a border colour."""
    def body(g):
        kinds = ("noise", "checker", "gradient")
        texture(g, kinds[seed % 3], (32, 32), seed, min_filter, mag_filter, wrap=wrap, mipmaps=not generate)
        if generate:
            g.glGenerateMipmap(E.GL_TEXTURE_2D)
        if wrap == E.GL_CLAMP:
            g.glTexParameterfv(E.GL_TEXTURE_2D, E.GL_TEXTURE_BORDER_COLOR, np.array([0.9, 0.2, 0.4, 0.7], F32))
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, env)
        _projection(g, perspective_frustum(fov, 1.5, 1.0, 12.0) if fov else (-0.5, 0.5, -0.5, 0.5, 1.0, 12.0))
        g.glTranslatef(0.0, 0.0, -distance)
        for r in rotations:
            g.glRotatef(*r)
        g.glEnable(E.GL_DEPTH_TEST)
        g.glDepthFunc(E.GL_LESS)
        rng = np.random.default_rng(seed)
        if not colored:
            g.glColor4f(0.9, 0.8, 0.7, 1.0)
        _cube(g, rng, colored)
        for x, y, z, scale, angle in extra:
            g.glLoadIdentity()
            g.glTranslatef(x, y, z)
            g.glRotatef(angle, 0.4, 1.0, 0.2)
            g.glScalef(scale, scale, scale)
            _cube(g, rng, colored)
    return body


def _cube(g, rng, colored):
    """The unit cube (+-1) as six GL_QUADS, each face its own texture coordinate range."""
    g.glBegin(E.GL_QUADS)
    for face in _CUBE_FACES:
        # some ranges beyond [0, 1] (REPEAT), some magnify, some minify
        s0, t0 = (float(x) for x in rng.uniform(-1.0, 1.0, 2))
        ds, dt = (float(x) for x in rng.choice((0.5, 1.0, 2.0), 2))
        for (u, v), p in zip(((0, 0), (1, 0), (1, 1), (0, 1)), face):
            if colored:
                g.glColor4f(*(float(x) for x in rng.uniform(0.2, 1.0, 4)))
            g.glTexCoord2f(s0 + u * ds, t0 + v * dt)
            g.glVertex3f(*(float(x) for x in p))
    g.glEnd()


def cube_cases() -> list:
    """Each rotation under trilinear filtering and NEAREST, plus MODULATE with per-vertex colours."""
    out = []
    for k, (name, rots) in enumerate(CUBE_ROTATIONS.items()):
        out.append(Case(f"cube-{name}-trilinear", _cube_body(rots, E.GL_LINEAR_MIPMAP_LINEAR, E.GL_LINEAR,
                                                              E.GL_REPLACE, 10 + k)))
        out.append(Case(f"cube-{name}-nearest", _cube_body(rots, E.GL_NEAREST, E.GL_NEAREST, E.GL_REPLACE, 20 + k)))
    out.append(Case("cube-x45-y30-modulate-colors", _cube_body(CUBE_ROTATIONS["x45-y30"], E.GL_LINEAR_MIPMAP_LINEAR,
                                                               E.GL_LINEAR, E.GL_MODULATE, 31, colored=True)))
    out.append(Case("cube-close-fov70", _cube_body(CUBE_ROTATIONS["axis-123"], E.GL_LINEAR_MIPMAP_LINEAR,
                                                   E.GL_LINEAR, E.GL_MODULATE, 32, distance=2.6, fov=70.0),
                    viewport=(96, 64)))
    # the other four min filters (LINEAR, the two MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR), LINEAR mag
    for k, minf in enumerate(("LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST", "NEAREST_MIPMAP_LINEAR")):
        out.append(Case(f"cube-diag-{minf}", _cube_body(CUBE_ROTATIONS["diag"], getattr(E, "GL_" + minf), E.GL_LINEAR,
                                                         E.GL_REPLACE, 40 + k)))
    out.append(Case("cube-y30-generated-mipmaps", _cube_body(CUBE_ROTATIONS["y30"], E.GL_LINEAR_MIPMAP_LINEAR,
                                                             E.GL_LINEAR, E.GL_REPLACE, 44, generate=True)))
    out.append(Case("cube-x45-y30-clamp-border", _cube_body(CUBE_ROTATIONS["x45-y30"], E.GL_LINEAR_MIPMAP_LINEAR,
                                                            E.GL_LINEAR, E.GL_MODULATE, 45, wrap=E.GL_CLAMP)))
    # the cube crossing the near plane, corners behind the eye (w < 0): the clipper cuts the faces
    out.append(Case("cube-near-clip", _cube_body(((35.0, 1.0, 1.0, 0.0),), E.GL_LINEAR_MIPMAP_LINEAR, E.GL_LINEAR,
                                                 E.GL_REPLACE, 33, distance=1.7)))
    # three cubes interpenetrating: GL_LESS decides per pixel
    out.append(Case("cube-three-interpenetrating",
                    _cube_body(CUBE_ROTATIONS["y30"], E.GL_LINEAR_MIPMAP_LINEAR, E.GL_LINEAR, E.GL_MODULATE, 34,
                               colored=True, extra=((0.9, 0.4, -3.4, 0.7, 50.0), (-0.8, -0.5, -3.0, 0.6, -20.0))),
                    viewport=(80, 80)))
    return out


# ----------------------------------------------------------------------------------------------
# Lightmap by multitexture: a room, floor and walls

#: the room's surfaces: (corners, base texture index, base texture coordinate range, lightmap atlas cell)
_ROOM = (
    (((-2, -1, -1.2), (2, -1, -1.2), (2, -1, -9), (-2, -1, -9)), 0, (0, 0, 3, 6), (0.0, 0.0, 0.5, 1.0)),  # floor
    (((-2, -1, -9), (-2, -1, -1.2), (-2, 1.5, -1.2), (-2, 1.5, -9)), 1, (0, 0, 4, 1.25), (0.5, 0.0, 0.75, 1.0)),
    (((2, -1, -1.2), (2, -1, -9), (2, 1.5, -9), (2, 1.5, -1.2)), 1, (0, 0, 4, 1.25), (0.75, 0.0, 1.0, 1.0)),
    (((-2, -1, -9), (2, -1, -9), (2, 1.5, -9), (-2, 1.5, -9)), 2, (-0.5, 0, 1.5, 1.25), (0.5, 0.0, 1.0, 0.3)),
    (((-2, 1.5, -9), (2, 1.5, -9), (2, 1.5, -1.2), (-2, 1.5, -1.2)), 2, (0, 0, 2, 4), (0.0, 0.7, 0.5, 1.0)),
)


def _lightmap_body(base_filter=E.GL_LINEAR_MIPMAP_LINEAR, light_channels=3, n=1, overbright=False, colors=False,
                   light_size=(16, 8), seed=40, yaw=0.0, lod_bias=0.0, light_internal=None):
    def body(g):
        g.glActiveTexture(E.GL_TEXTURE1)
        texture(g, "light", light_size, seed, E.GL_LINEAR, E.GL_LINEAR, E.GL_CLAMP_TO_EDGE, light_channels,
                internal=light_internal, mipmaps=False)
        g.glEnable(E.GL_TEXTURE_2D)
        if overbright:
            # the common 2x overbright lightmap: COMBINE MODULATE with RGB_SCALE 2
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_COMBINE)
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_COMBINE_RGB, E.GL_MODULATE)
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE0_RGB, E.GL_PREVIOUS)
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE1_RGB, E.GL_TEXTURE)
            g.glTexEnvf(E.GL_TEXTURE_ENV, E.GL_RGB_SCALE, 2.0)
        else:
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        g.glActiveTexture(E.GL_TEXTURE0)
        bases = [texture(g, kind, size, seed + 1 + k, base_filter, E.GL_LINEAR)
                 for k, (kind, size) in enumerate((("checker", (64, 64)), ("noise", (32, 16)),
                                                   ("gradient", (16, 32))))]
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        if lod_bias:
            g.glTexEnvf(E.GL_TEXTURE_FILTER_CONTROL, E.GL_TEXTURE_LOD_BIAS, lod_bias)
        _projection(g, perspective_frustum(64.0, 1.0, 1.0, 20.0))
        g.glRotatef(yaw, 0.0, 1.0, 0.0)
        g.glEnable(E.GL_DEPTH_TEST)
        g.glColor4f(1.0, 0.95, 0.9, 1.0)
        rng = np.random.default_rng(seed)
        for corners, tex, trange, cell in _ROOM:
            g.glBindTexture(E.GL_TEXTURE_2D, bases[tex])
            cols = rng.uniform(0.5, 1.0, (4, 4)) if colors else None
            _grid_quads(g, corners, n, ((0, trange), (1, cell)), cols)
    return body


def lightmap_cases() -> list:
    """The room: RGB and LUMINANCE lightmaps, tessellated, overbright, coloured, turned, a NEAREST base."""
    return [
        Case("lightmap-room", _lightmap_body()),
        Case("lightmap-room-luminance", _lightmap_body(light_channels=1, seed=41)),
        Case("lightmap-room-tessellated", _lightmap_body(n=4, seed=42), viewport=(80, 64)),
        Case("lightmap-room-overbright", _lightmap_body(overbright=True, seed=43)),
        Case("lightmap-room-colors-yaw", _lightmap_body(colors=True, n=2, seed=44, yaw=23.0)),
        Case("lightmap-room-lodbias", _lightmap_body(lod_bias=-0.75, seed=46)),
        Case("lightmap-room-intensity", _lightmap_body(light_channels=1, light_internal=E.GL_INTENSITY8, seed=47,
                                                       overbright=True)),
        Case("lightmap-room-nearest-base", _lightmap_body(base_filter=E.GL_NEAREST, light_size=(8, 4), seed=45,
                                                          yaw=-15.0)),
        # the same at 149 x 149: row 74 of the back wall sits on a texel boundary, and the room's
        # redundant glBindTexture keeps its quads one draw (core/redundant.py)
        Case("lightmap-room-nearest-base-vp149", _lightmap_body(base_filter=E.GL_NEAREST, light_size=(8, 4),
                                                                seed=45, yaw=-15.0), viewport=(149, 149)),
    ]


# ----------------------------------------------------------------------------------------------
# DOT3 bump mapping through GL_COMBINE

def _dot3_body(mode=E.GL_DOT3_RGB, combine_base=False, corners=((-1.2, -1, -1.6), (1.2, -1, -1.6), (1.2, 0.6, -5),
                                                                   (-1.2, 0.6, -5)),
               light=(0.3, 1.2, -2.0), n=6, seed=50, normal_filter=E.GL_LINEAR_MIPMAP_LINEAR, scale=1.0):
    c = np.asarray(corners, np.float64)
    tangent = (c[1] - c[0]) / np.linalg.norm(c[1] - c[0])
    bitangent = (c[3] - c[0]) / np.linalg.norm(c[3] - c[0])
    normal = np.cross(tangent, bitangent)
    normal /= np.linalg.norm(normal)
    bitangent = np.cross(normal, tangent)
    lpos = np.asarray(light, np.float64)

    def light_color(g, u, v):
        # the light vector in the surface's tangent space, encoded L * 0.5 + 0.5 in the primary colour
        d = lpos - _bilinear(corners, u, v)
        ts = np.array([d @ tangent, d @ bitangent, d @ normal])
        ts /= np.linalg.norm(ts)
        g.glColor4f(*(float(x) for x in ts * 0.5 + 0.5), 0.8)

    def body(g):
        texture(g, "normal", (32, 32), seed, normal_filter, E.GL_LINEAR, channels=4)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_COMBINE)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_COMBINE_RGB, mode)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE0_RGB, E.GL_TEXTURE)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_OPERAND0_RGB, E.GL_SRC_COLOR)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE1_RGB, E.GL_PRIMARY_COLOR)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_OPERAND1_RGB, E.GL_SRC_COLOR)
        if scale != 1.0:
            g.glTexEnvf(E.GL_TEXTURE_ENV, E.GL_RGB_SCALE, scale)
        g.glActiveTexture(E.GL_TEXTURE1)
        texture(g, ("noise", "checker", "gradient")[seed % 3], (32, 32), seed + 1)
        g.glEnable(E.GL_TEXTURE_2D)
        if combine_base:
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_COMBINE)
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_COMBINE_RGB, E.GL_MODULATE)
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE0_RGB, E.GL_TEXTURE)
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE1_RGB, E.GL_PREVIOUS)
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_COMBINE_ALPHA, E.GL_REPLACE)
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE0_ALPHA, E.GL_TEXTURE)
        else:
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        g.glActiveTexture(E.GL_TEXTURE0)
        _projection(g)
        _grid_quads(g, corners, n, ((0, (0, 0, 2, 2)), (1, (0, 0, 2, 2))), extra=light_color)
    return body


def _dot3_crossbar_body(seed=56, light=(0.35, 0.55, 0.76)):
    """Three units: unit 0 the base texture (REPLACE), unit 1 the normal map, DOT3_RGB of TEXTURE1 and the light
    direction in unit 1's CONSTANT colour (a directional light), unit 2 (no texture bound but enabled: a
    texture 2D of its own) COMBINE MODULATE of PREVIOUS and TEXTURE0 (ARB_texture_env_crossbar)."""
    lvec = np.asarray(light) / np.linalg.norm(light)

    def body(g):
        texture(g, "checker", (32, 32), seed)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_REPLACE)
        g.glActiveTexture(E.GL_TEXTURE1)
        texture(g, "normal", (32, 32), seed + 1, channels=3)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_COMBINE)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_COMBINE_RGB, E.GL_DOT3_RGB)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE0_RGB, E.GL_TEXTURE1)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE1_RGB, E.GL_CONSTANT)
        g.glTexEnvfv(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_COLOR, np.array([*(lvec * 0.5 + 0.5), 1.0], F32))
        g.glActiveTexture(E.GL_TEXTURE2)
        texture(g, "gradient", (8, 8), seed + 2)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_COMBINE)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_COMBINE_RGB, E.GL_MODULATE)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE0_RGB, E.GL_PREVIOUS)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_SOURCE1_RGB, E.GL_TEXTURE0)
        g.glActiveTexture(E.GL_TEXTURE0)
        _projection(g)
        g.glColor4f(1.0, 1.0, 1.0, 1.0)
        corners = ((-1.2, -1, -1.6), (1.2, -1, -1.6), (1.2, 0.6, -5), (-1.2, 0.6, -5))
        _grid_quads(g, corners, 3, ((0, (0, 0, 2, 2)), (1, (0, 0, 2, 2)), (2, (0, 0, 1, 1))))
    return body


def dot3_cases() -> list:
    """DOT3_RGB and DOT3_RGBA against the per-vertex light vector, the base by MODULATE or COMBINE."""
    wall = ((-1.5, -1.2, -3.5), (1.0, -1.2, -2.5), (1.0, 1.2, -2.5), (-1.5, 1.2, -3.5))
    return [
        Case("dot3-rgb-floor", _dot3_body()),
        Case("dot3-rgba-floor", _dot3_body(mode=E.GL_DOT3_RGBA, seed=51)),
        Case("dot3-rgb-combine-base", _dot3_body(combine_base=True, seed=52)),
        Case("dot3-rgba-combine-base", _dot3_body(mode=E.GL_DOT3_RGBA, combine_base=True, seed=53)),
        Case("dot3-rgb-wall-near-light", _dot3_body(corners=wall, light=(0.2, 0.1, -1.9), n=8, seed=54)),
        Case("dot3-crossbar-constant-light", _dot3_crossbar_body()),
        Case("dot3-rgb-scale2-nearest", _dot3_body(scale=2.0, normal_filter=E.GL_NEAREST, seed=55)),
    ]


# ----------------------------------------------------------------------------------------------
# An animated texture matrix

FRAMES = 6


def _texmatrix_body(frame: int, wrap: int, seed=60):
    def body(g):
        texture(g, ("gradient", "checker")[wrap == E.GL_REPEAT], (32, 16), seed, wrap=wrap)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        _projection(g)
        g.glTranslatef(0.0, -0.2, -2.2)
        g.glRotatef(-55.0, 1.0, 0.0, 0.0)
        # the animation: scroll, spin about the centre, pulse
        g.glMatrixMode(E.GL_TEXTURE)
        g.glLoadIdentity()
        g.glTranslatef(0.5 + 0.37 * frame, 0.5 - 0.21 * frame, 0.0)
        g.glRotatef(23.0 * frame, 0.0, 0.0, 1.0)
        g.glScalef(1.0 + 0.45 * frame, 1.0 + 0.3 * math.sin(frame), 1.0)
        g.glTranslatef(-0.5, -0.5, 0.0)
        g.glMatrixMode(E.GL_MODELVIEW)
        g.glBegin(E.GL_QUADS)
        for (x, y), (s, t), col in zip(((-1, -1), (1, -1), (1, 1.4), (-1, 1.4)), ((0, 0), (1, 0), (1, 1), (0, 1)),
                                       ((1, 0.8, 0.6, 1), (0.7, 1, 0.9, 1), (0.9, 0.7, 1, 1), (1, 1, 1, 1))):
            g.glColor4f(*col)
            g.glTexCoord2f(s, t)
            g.glVertex3f(x, y, 0.0)
        g.glEnd()
    return body


def _texmatrix2_body(frame: int, seed=65):
    """Two units, each its own texture matrix: unit 0 scrolls (REPEAT), unit 1 spins a MIRRORED_REPEAT
    detail texture over it (ADD), the matrices set through glActiveTexture."""
    def body(g):
        texture(g, "checker", (16, 16), seed)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        g.glActiveTexture(E.GL_TEXTURE1)
        texture(g, "gradient", (32, 32), seed + 1, wrap=E.GL_MIRRORED_REPEAT)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_ADD)
        g.glMatrixMode(E.GL_TEXTURE)
        g.glLoadIdentity()
        g.glRotatef(-31.0 * frame, 0.0, 0.0, 1.0)
        g.glScalef(2.0 - 0.25 * frame, 2.0, 1.0)
        g.glActiveTexture(E.GL_TEXTURE0)
        g.glLoadIdentity()
        g.glTranslatef(0.19 * frame, 0.5 * frame, 0.0)
        _projection(g)
        g.glTranslatef(0.0, -0.2, -2.4)
        g.glRotatef(-60.0, 1.0, 0.0, 0.0)
        g.glColor4f(0.6, 0.5, 0.55, 1.0)
        _grid_quads(g, ((-1, -1, 0), (1, -1, 0), (1, 1.5, 0), (-1, 1.5, 0)), 2,
                    ((0, (0, 0, 3, 3)), (1, (-0.5, -0.5, 1.0, 1.0))))
    return body


def _texmatrix_projective_body(frame: int, seed=67):
    """A glFrustum on the texture matrix (q != 1 from plain glTexCoord2f): a slide projected onto the quad,
    the projector swinging with the frame."""
    def body(g):
        texture(g, "checker", (32, 32), seed, wrap=E.GL_CLAMP)
        g.glTexParameterfv(E.GL_TEXTURE_2D, E.GL_TEXTURE_BORDER_COLOR, np.array([0.2, 0.3, 0.9, 1.0], F32))
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        g.glMatrixMode(E.GL_TEXTURE)
        g.glLoadIdentity()
        g.glTranslatef(0.5, 0.5, 0.0)
        g.glScalef(0.5, 0.5, 1.0)
        g.glFrustum(-0.3, 0.3, -0.3, 0.3, 1.0, 10.0)
        g.glRotatef(10.0 * frame - 20.0, 0.0, 1.0, 0.0)
        g.glTranslatef(0.0, 0.0, -2.0)
        g.glMatrixMode(E.GL_MODELVIEW)
        _projection(g)
        g.glTranslatef(0.0, 0.0, -2.5)
        g.glRotatef(-40.0, 1.0, 0.0, 0.0)
        g.glColor4f(0.9, 0.85, 1.0, 1.0)
        g.glBegin(E.GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            g.glTexCoord3f(x, y, 0.0)  # the object position as (s, t, r): the matrix projects it
            g.glVertex3f(x, y, 0.0)
        g.glEnd()
    return body


def texmatrix_cases() -> list:
    """Frames 0..FRAMES-1 of the animation, under REPEAT and MIRRORED_REPEAT; three frames on two units."""
    out = [Case(f"texmatrix-{name}-frame{f}", _texmatrix_body(f, wrap))
           for name, wrap in (("REPEAT", E.GL_REPEAT), ("MIRRORED_REPEAT", E.GL_MIRRORED_REPEAT))
           for f in range(FRAMES)]
    out += [Case(f"texmatrix-two-units-frame{f}", _texmatrix2_body(f)) for f in range(0, FRAMES, 2)]
    out += [Case(f"texmatrix-projective-frame{f}", _texmatrix_projective_body(f)) for f in range(0, FRAMES, 2)]
    return out


# ----------------------------------------------------------------------------------------------
# Fog over a large textured floor

_FOG_MODES = {
    "LINEAR": ((E.GL_FOG_MODE, E.GL_LINEAR), (E.GL_FOG_START, 3.0), (E.GL_FOG_END, 45.0)),
    "EXP": ((E.GL_FOG_MODE, E.GL_EXP), (E.GL_FOG_DENSITY, 0.07)),
    "EXP2": ((E.GL_FOG_MODE, E.GL_EXP2), (E.GL_FOG_DENSITY, 0.045)),
}
_HINTS = {"NICEST": E.GL_NICEST, "FASTEST": E.GL_FASTEST, "DONT_CARE": E.GL_DONT_CARE}


def _fog_floor_body(mode: str, hint: int, seed=70, n=8, colors=False, radial=False, lod_bias=0.0):
    def body(g):
        texture(g, ("checker", "noise", "gradient")[seed % 3], (64, 64), seed)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        if lod_bias:
            g.glTexEnvf(E.GL_TEXTURE_FILTER_CONTROL, E.GL_TEXTURE_LOD_BIAS, lod_bias)
        if radial:
            g.glFogi(E.GL_FOG_DISTANCE_MODE_NV, E.GL_EYE_RADIAL_NV)
        g.glEnable(E.GL_FOG)
        g.glFogfv(E.GL_FOG_COLOR, np.array([0.55, 0.6, 0.7, 1.0], F32))
        for pname, value in _FOG_MODES[mode]:
            (g.glFogi if isinstance(value, int) else g.glFogf)(pname, value)
        g.glHint(E.GL_FOG_HINT, hint)
        _projection(g, perspective_frustum(60.0, 1.25, 0.5, 100.0))
        g.glRotatef(12.0, 1.0, 0.0, 0.0)
        g.glTranslatef(0.0, -1.5, 0.0)
        g.glEnable(E.GL_DEPTH_TEST)
        cols = ((1, 1, 1, 1), (0.8, 0.9, 1, 1), (1, 0.85, 0.7, 1), (0.9, 1, 0.8, 1)) if colors else None
        if not colors:
            g.glColor4f(1.0, 1.0, 1.0, 1.0)
        corners = ((-40, 0, 2), (40, 0, 2), (40, 0, -90), (-40, 0, -90))
        _grid_quads(g, corners, n, ((0, (0, 0, 40, 46)),), cols)
    return body


def fog_floor_cases() -> list:
    """LINEAR, EXP and EXP2 fog over the floor, each under the three fog hints; one with vertex colours."""
    out = [Case(f"fog-floor-{mode}-{hname}", _fog_floor_body(mode, hint, seed=70 + k), viewport=(80, 64))
           for k, (mode, (hname, hint)) in enumerate((m, h) for m in _FOG_MODES for h in _HINTS.items())]
    out.append(Case("fog-floor-LINEAR-radial-lodbias", _fog_floor_body("LINEAR", E.GL_NICEST, seed=81, radial=True,
                                                                       lod_bias=0.6), viewport=(80, 64)))
    out.append(Case("fog-floor-EXP2-colors-coarse", _fog_floor_body("EXP2", E.GL_NICEST, seed=80, n=2, colors=True),
                    viewport=(80, 64)))
    return out


# ----------------------------------------------------------------------------------------------
# Blended decals

_BASE = ((-1.3, -1.0, -1.8), (1.3, -1.0, -1.8), (1.3, 0.8, -6.0), (-1.3, 0.8, -6.0))


def _decal_body(method: str, seed=90, blocker=True, count=3):
    """``method``: 'lequal' (decals on the base's own vertices), 'offset' (smaller decals, glPolygonOffset),
    'alpha8' (an ALPHA8 mask coloured by glColor), 'env-decal' (GL_DECAL on a second unit), 'env-decal-blend'
    (GL_DECAL textures blended over the base)."""
    def body(g):
        rng = np.random.default_rng(seed)
        base = texture(g, ("checker", "gradient")[seed % 2], (32, 32), seed)
        mask = (texture(g, "rings", (32, 32), seed + 1, channels=1, internal=E.GL_ALPHA8, wrap=E.GL_CLAMP_TO_EDGE)
                if method == "alpha8" else
                texture(g, "rings", (32, 32), seed + 1, wrap=E.GL_CLAMP_TO_EDGE))
        _projection(g)
        g.glEnable(E.GL_DEPTH_TEST)
        g.glEnable(E.GL_TEXTURE_2D)
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        if blocker:
            # an untextured post in front of part of the base: the decals must be hidden behind it
            g.glDisable(E.GL_TEXTURE_2D)
            g.glBegin(E.GL_QUADS)
            g.glColor4f(0.3, 0.5, 0.2, 1.0)
            for p in ((0.2, -1.0, -2.6), (0.55, -1.0, -2.6), (0.55, 0.5, -2.6), (0.2, 0.5, -2.6)):
                g.glVertex3f(*p)
            g.glEnd()
            g.glEnable(E.GL_TEXTURE_2D)
        g.glBindTexture(E.GL_TEXTURE_2D, base)
        if method == "env-decal":
            # one pass: unit 0 the base MODULATE, unit 1 the decal texture in GL_DECAL over PREVIOUS
            g.glActiveTexture(E.GL_TEXTURE1)
            g.glBindTexture(E.GL_TEXTURE_2D, mask)
            g.glEnable(E.GL_TEXTURE_2D)
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_DECAL)
            g.glActiveTexture(E.GL_TEXTURE0)
            _grid_quads(g, _BASE, 2, ((0, (0, 0, 2, 2)), (1, (-0.3, -0.2, 1.6, 1.4))),
                        ((1, 0.9, 0.8, 1), (0.8, 1, 0.9, 1), (0.9, 0.8, 1, 1), (1, 1, 1, 1)))
            return
        g.glColor4f(1.0, 1.0, 1.0, 1.0)
        _grid_quads(g, _BASE, 1, ((0, (0, 0, 2, 2)),))
        g.glBindTexture(E.GL_TEXTURE_2D, mask)
        g.glEnable(E.GL_BLEND)
        g.glBlendFunc(E.GL_SRC_ALPHA, E.GL_ONE_MINUS_SRC_ALPHA)
        if method == "env-decal-blend":
            g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_DECAL)
        if method in ("lequal", "alpha8", "env-decal-blend"):
            g.glDepthFunc(E.GL_LEQUAL)
            for k in range(count):
                # the base's own vertices, the decal placed by its texture coordinates
                s0, t0 = (float(x) for x in rng.uniform(-2.0, -0.5, 2))
                sz = float(rng.uniform(2.5, 4.0))
                col = [float(x) for x in rng.uniform(0.2, 1.0, 3)] + [float(rng.uniform(0.7, 1.0))]
                g.glBegin(E.GL_QUADS)
                for (u, v), p in zip(((0, 0), (1, 0), (1, 1), (0, 1)), _BASE):
                    g.glColor4f(*col)
                    g.glTexCoord2f(s0 + u * sz, t0 + v * sz)
                    g.glVertex3f(*p)
                g.glEnd()
        else:
            # smaller quads on the base's plane, pulled forward by glPolygonOffset
            g.glEnable(E.GL_POLYGON_OFFSET_FILL)
            g.glPolygonOffset(-1.0, -2.0)
            g.glDepthMask(E.GL_FALSE)
            for k in range(count + 1):
                u0, v0 = (float(x) for x in rng.uniform(0.0, 0.7, 2))
                du, dv = (float(x) for x in rng.uniform(0.15, 0.3, 2))
                quad = [_bilinear(_BASE, u0 + a * du, v0 + b * dv) for a, b in ((0, 0), (1, 0), (1, 1), (0, 1))]
                g.glColor4f(*(float(x) for x in rng.uniform(0.3, 1.0, 3)), float(rng.uniform(0.7, 1.0)))
                _grid_quads(g, quad, 1, ((0, (0, 0, 1, 1)),))
    return body


def decal_cases() -> list:
    """Decals by depth LEQUAL, by polygon offset, an ALPHA8 mask, and the GL_DECAL environment."""
    return [
        Case("decal-blend-lequal", _decal_body("lequal")),
        Case("decal-blend-offset", _decal_body("offset", seed=91)),
        Case("decal-blend-alpha8", _decal_body("alpha8", seed=92)),
        Case("decal-env-decal-multitex", _decal_body("env-decal", seed=93)),
        Case("decal-env-decal-blend", _decal_body("env-decal-blend", seed=94)),
        Case("decal-blend-offset-noblocker", _decal_body("offset", seed=95, blocker=False), viewport=(96, 64)),
    ]


# ----------------------------------------------------------------------------------------------
# Named variants of scenes_texgen's sphere

def _sphere_body(mode: str, seed: int, rotate, stacks=16, slices=24, env_rotate=0.0):
    from conformance import scenes_texgen as T

    def body(g):
        if mode == "SPHERE_MAP":
            T._texture_2d(g, (64, 64), seed)
            g.glEnable(E.GL_TEXTURE_2D)
            coords = (E.GL_S, E.GL_T)
        else:
            T._texture_cube(g, 16, seed)
            g.glEnable(E.GL_TEXTURE_CUBE_MAP)
            coords = (E.GL_S, E.GL_T, E.GL_R)
        for coord in coords:
            g.glTexGeni(coord, E.GL_TEXTURE_GEN_MODE, getattr(E, "GL_" + mode))
            g.glEnable(E.GL_TEXTURE_GEN_S + (coord - E.GL_S))
        g.glTexEnvi(E.GL_TEXTURE_ENV, E.GL_TEXTURE_ENV_MODE, E.GL_MODULATE)
        if env_rotate:
            # the environment turned by the texture matrix (a rotating sky in the reflection)
            g.glMatrixMode(E.GL_TEXTURE)
            g.glRotatef(env_rotate, 0.2, 1.0, 0.1)
        _projection(g, (-0.5, 0.5, -0.5, 0.5, 1.0, 10.0))
        g.glTranslatef(0.0, 0.0, -3.0)
        g.glRotatef(*rotate)
        g.glEnable(E.GL_DEPTH_TEST)
        pos, nrm = T.sphere_triangles(stacks, slices)
        g.glBegin(E.GL_TRIANGLES)
        for k, (p, n) in enumerate(zip(pos, nrm)):
            g.glColor4f(0.6 + 0.4 * (k % 3 == 0), 0.7 + 0.3 * (k % 3 == 1), 0.8 + 0.2 * (k % 3 == 2), 1.0)
            g.glNormal3f(*(float(x) for x in n))
            g.glVertex3f(*(float(x) for x in p))
        g.glEnd()
    return body


def sphere_cases() -> list:
    """A finer sphere than scenes_texgen's, coloured per vertex (MODULATE); the cube map turned by the
    texture matrix."""
    return [
        Case("sphere-fine-SPHERE_MAP-modulate", _sphere_body("SPHERE_MAP", 5, (70.0, 1.0, 0.0, 0.0)),
             viewport=(96, 96)),
        Case("sphere-fine-REFLECTION_MAP-envrot", _sphere_body("REFLECTION_MAP", 6, (-30.0, 0.0, 1.0, 1.0),
                                                               env_rotate=40.0), viewport=(96, 96)),
    ]


# ----------------------------------------------------------------------------------------------

FAMILIES = ("cube_cases", "lightmap_cases", "dot3_cases", "texmatrix_cases", "fog_floor_cases", "decal_cases",
            "sphere_cases")


def cases() -> list:
    """Every named case, family by family."""
    out = []
    for name in FAMILIES:
        out += globals()[name]()
    return out


def main() -> int:
    """Print one line per case (figures and both glGetError values) and the totals."""
    total, exact, bad = run_table(cases(), run_case,
                                  lambda fig: fig.exact != fig.pixels or fig.errors[0] != fig.errors[1],
                                  EXPECTED_FAILURES, show_errors=True)
    print(f"{exact}/{total} pixels exact; {len(bad)} unexpected inexact cases: {bad}")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
