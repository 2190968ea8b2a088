"""GLU quadrics: the same glBegin / glNormal3f / glTexCoord2f / glVertex3f calls, in
the same order and with the same float values, as libGLU's ``src/libutil/quad.c``.

Precision, as compiled in libglu1-mesa 9.0.2 (x86-64, SSE, no FMA; measured by
recording the GL calls libGLU makes, see the report / docs):

- angles are computed in double and stored into a ``GLfloat``; ``sin``/``cos``
  take that float widened to double (libm ``sincos``), the result is stored as
  float (times ``radius`` in double first, for the sphere's position caches);
- radii and texture coordinates mix float and double exactly as the C
  expressions do (``baseRadius - deltaRadius * ((float) j / stacks)`` is a
  float product subtracted from a double, then rounded to float).

Here a double is a Python ``float`` and a float is a ``numpy.float32``; every
promotion is written out (NumPy 2 would otherwise keep ``float32 * float`` in
float32).

Where libGLU reads caches it never filled (FLAT normals with GLU_POINT or
GLU_SILHOUETTE, and the sphere's bottom apex normal ``sinCache2a[stacks]`` when
``stacks > slices``) it emits whatever the stack held; these emit the smooth
normals, and 0 for the out-of-range entries, instead.
"""
from __future__ import annotations

import math

import numpy as np

from . import _backend, _libm
from .constants import (GLU_ERROR, GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_INVALID_ENUM, GLU_INVALID_VALUE,
                        GLU_LINE, GLU_NONE, GLU_OUTSIDE, GLU_POINT, GLU_SILHOUETTE, GLU_SMOOTH)

__all__ = ["GLUQuadric", "GLUquadric", "gluNewQuadric", "gluDeleteQuadric", "gluQuadricCallback",
           "gluQuadricNormals", "gluQuadricTexture", "gluQuadricOrientation", "gluQuadricDrawStyle",
           "gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk"]

F = np.float32
PI = 3.14159265358979323846  # quad.c PI
CACHE_SIZE = 240  # quad.c: slices (and the sphere's stacks) are clamped to CACHE_SIZE - 1

GL_POINTS, GL_LINE_STRIP, GL_TRIANGLE_FAN, GL_QUAD_STRIP = 0x0000, 0x0003, 0x0006, 0x0008


class GLUQuadric:
    """A quadric's state (quad.c struct GLUquadric) with gluNewQuadric's defaults."""

    def __init__(self):
        self.normals = GLU_SMOOTH
        self.textureCoords = False
        self.orientation = GLU_OUTSIDE
        self.drawStyle = GLU_FILL
        self.errorCallback = None
        self.callbacks = {}

    def addCallback(self, which, function):
        """Register ``function(errorCode)`` for GLU_ERROR (PyOpenGL's GLUQuadric method)."""
        if int(which) != GLU_ERROR:
            raise ValueError(f"Don't have a registered callback type for {which!r}")
        self.errorCallback = function
        self.callbacks[int(which)] = function
        return function

    def error(self, code: int) -> None:
        """quad.c gluQuadricError: call the error callback, if any."""
        if self.errorCallback is not None:
            self.errorCallback(code)


GLUquadric = GLUQuadric


def gluNewQuadric():
    """Return a new quadric (GLU_SMOOTH normals, no texture coordinates, GLU_OUTSIDE, GLU_FILL)."""
    return GLUQuadric()


def gluDeleteQuadric(quad):
    """Release a quadric (nothing to free here)."""


def gluQuadricCallback(quad, which=GLU_ERROR, function=None):
    """Set the quadric's GLU_ERROR callback; another ``which`` reports GLU_INVALID_ENUM."""
    if int(which) != GLU_ERROR:
        quad.error(GLU_INVALID_ENUM)
        return None
    return quad.addCallback(which, function)


def gluQuadricNormals(quad, normals):
    """GLU_NONE, GLU_FLAT or GLU_SMOOTH; another value reports GLU_INVALID_ENUM."""
    if int(normals) not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.normals = int(normals)


def gluQuadricTexture(quad, texture):
    """Whether texture coordinates are generated."""
    quad.textureCoords = bool(texture)


def gluQuadricOrientation(quad, orientation):
    """GLU_OUTSIDE or GLU_INSIDE; another value reports GLU_INVALID_ENUM."""
    if int(orientation) not in (GLU_OUTSIDE, GLU_INSIDE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.orientation = int(orientation)


def gluQuadricDrawStyle(quad, draw):
    """GLU_POINT, GLU_LINE, GLU_FILL or GLU_SILHOUETTE; another value reports GLU_INVALID_ENUM."""
    if int(draw) not in (GLU_POINT, GLU_LINE, GLU_FILL, GLU_SILHOUETTE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.drawStyle = int(draw)


class _Emitter:
    """Issue the immediate-mode calls to the backend GL (float32 values as Python floats)."""

    def __init__(self):
        g = _backend.gl()
        self.begin, self.end = g.glBegin, g.glEnd
        self._normal, self._tex, self._vertex = g.glNormal3f, g.glTexCoord2f, g.glVertex3f

    def normal(self, x, y, z):
        self._normal(float(F(x)), float(F(y)), float(F(z)))

    def tex(self, s, t):
        self._tex(float(F(s)), float(F(t)))

    def vertex(self, x, y, z):
        self._vertex(float(F(x)), float(F(y)), float(F(z)))


def _sin(angle: F) -> float:
    """libm sin of a float angle widened to double (the result is still a double)."""
    return _libm.sin(float(angle))


def _cos(angle: F) -> float:
    return _libm.cos(float(angle))


def _ratio(i: int, n: int) -> F:
    """``(float) i / n``: a float division."""
    return F(i) / F(n)


def _slice_caches(slices: int, offset: float = 0.0):
    """sin/cos of ``angle = 2*PI*(i + offset)/slices`` (float angle), for i < slices, as floats."""
    sin, cos = [], []
    for i in range(slices):
        angle = F(2 * PI * (i + offset) / slices)
        sin.append(F(_sin(angle)))
        cos.append(F(_cos(angle)))
    return sin, cos


# --------------------------------------------------------------------------
# gluCylinder


def gluCylinder(quad, base, top, height, slices, stacks):
    """Draw a cylinder (or cone) along +z from radius ``base`` at z=0 to ``top`` at z=``height``."""
    base, top, height = float(base), float(top), float(height)
    slices, stacks = int(slices), int(stacks)
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
        quad.error(GLU_INVALID_VALUE)
        return
    delta_radius = F(base - top)
    # SQRT is libm sqrt: a float square plus a double square, in double
    length = F(math.sqrt(float(delta_radius * delta_radius) + height * height))
    if length == 0.0:
        quad.error(GLU_INVALID_VALUE)
        return
    with np.errstate(all="ignore"):
        _cylinder(quad, base, height, slices, stacks, delta_radius, length)


def _cylinder(quad, base, height, slices, stacks, delta_radius, length):
    z_normal = delta_radius / length
    ratio = F(height / float(length))
    sign = 1.0 if quad.orientation == GLU_OUTSIDE else -1.0
    sin_c, cos_c = [], []
    sin2, cos2, sin3, cos3 = [], [], [], []
    for i in range(slices):
        angle = F(2 * PI * i / slices)
        sin2.append(F(sign * float(ratio) * _sin(angle)))
        cos2.append(F(sign * float(ratio) * _cos(angle)))
        sin_c.append(F(_sin(angle)))
        cos_c.append(F(_cos(angle)))
    for i in range(slices):
        angle = F(2 * PI * (i - 0.5) / slices)
        sin3.append(F(sign * float(ratio) * _sin(angle)))
        cos3.append(F(sign * float(ratio) * _cos(angle)))
    for cache in (sin_c, cos_c, sin2, cos2, sin3, cos3):
        cache.append(cache[0])

    e = _Emitter()
    normals, tex, outside = quad.normals, quad.textureCoords, quad.orientation == GLU_OUTSIDE

    def z_at(j):
        return F(j * height / stacks)

    def radius_at(j):
        return F(base - float(delta_radius * _ratio(j, stacks)))

    def face_normal(i):
        if normals == GLU_FLAT:
            e.normal(sin3[i], cos3[i], z_normal)
        elif normals == GLU_SMOOTH:
            e.normal(sin2[i], cos2[i], z_normal)

    def s_at(i):
        return F(1) - _ratio(i, slices)

    style = quad.drawStyle
    if style == GLU_FILL:
        for j in range(stacks):
            z_low, z_high = z_at(j), z_at(j + 1)
            r_low, r_high = radius_at(j), radius_at(j + 1)
            e.begin(GL_QUAD_STRIP)
            for i in range(slices + 1):
                face_normal(i)
                first, second = ((r_low, z_low, j), (r_high, z_high, j + 1))
                if not outside:
                    first, second = second, first
                for r, z, jj in (first, second):
                    if tex:
                        e.tex(s_at(i), _ratio(jj, stacks))
                    e.vertex(r * sin_c[i], r * cos_c[i], z)
            e.end()
    elif style == GLU_POINT:
        e.begin(GL_POINTS)
        for i in range(slices):
            if normals in (GLU_FLAT, GLU_SMOOTH):
                e.normal(sin2[i], cos2[i], z_normal)
            for j in range(stacks + 1):
                r = radius_at(j)
                if tex:
                    e.tex(s_at(i), _ratio(j, stacks))
                e.vertex(r * sin_c[i], r * cos_c[i], z_at(j))
        e.end()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        rings = list(range(1, stacks)) if style == GLU_LINE else []
        rings += [0, stacks]  # the silhouette loop: j = 0 to stacks in steps of stacks
        for j in rings:
            z, r = z_at(j), radius_at(j)
            e.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                face_normal(i)
                if tex:
                    e.tex(s_at(i), _ratio(j, stacks))
                e.vertex(r * sin_c[i], r * cos_c[i], z)
            e.end()
        for i in range(slices):
            if normals in (GLU_FLAT, GLU_SMOOTH):
                e.normal(sin2[i], cos2[i], 0.0)
            e.begin(GL_LINE_STRIP)
            for j in range(stacks + 1):
                r = radius_at(j)
                if tex:
                    e.tex(s_at(i), _ratio(j, stacks))
                e.vertex(r * sin_c[i], r * cos_c[i], z_at(j))
            e.end()


# --------------------------------------------------------------------------
# gluDisk / gluPartialDisk


def gluDisk(quad, inner, outer, slices, loops):
    """Draw a disk in the z=0 plane (gluPartialDisk from 0 sweeping 360 degrees)."""
    gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    """Draw an arc of a disk in the z=0 plane; angles in degrees clockwise from +y."""
    inner, outer, start, sweep = float(inner), float(outer), float(start), float(sweep)
    slices, loops = int(slices), int(loops)
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
        quad.error(GLU_INVALID_VALUE)
        return
    if sweep < -360.0:
        sweep = 360.0  # sic: quad.c maps a sweep below -360 to +360
    if sweep > 360.0:
        sweep = 360.0
    if sweep < 0:
        start += sweep
        sweep = -sweep
    with np.errstate(all="ignore"):
        _partial_disk(quad, inner, outer, slices, loops, start, sweep)


def _partial_disk(quad, inner, outer, slices, loops, start, sweep):
    slices2 = slices if sweep == 360.0 else slices + 1
    delta_radius = F(outer - inner)
    angle_offset = F(start / 180.0 * PI)
    sin_c, cos_c = [], []
    for i in range(slices + 1):
        angle = F(float(angle_offset) + ((PI * sweep) / 180.0) * i / slices)
        sin_c.append(F(_sin(angle)))
        cos_c.append(F(_cos(angle)))
    if sweep == 360.0:
        sin_c[slices], cos_c[slices] = sin_c[0], cos_c[0]

    e = _Emitter()
    normals, tex, outside = quad.normals, quad.textureCoords, quad.orientation == GLU_OUTSIDE
    if normals in (GLU_FLAT, GLU_SMOOTH):
        e.normal(0.0, 0.0, 1.0 if outside else -1.0)

    def radius_at(j):
        return F(outer - float(delta_radius * _ratio(j, loops)))

    def tex_scale(r):
        return F(float(r) / outer / 2)

    def point(r, t, i):
        """A texture coordinate (float product plus a double 0.5) and a vertex of the disk."""
        if tex:
            e.tex(float(t * sin_c[i]) + 0.5, float(t * cos_c[i]) + 0.5)
        e.vertex(r * sin_c[i], r * cos_c[i], 0.0)

    style = quad.drawStyle
    if style == GLU_FILL:
        if inner == 0.0:
            finish = loops - 1
            e.begin(GL_TRIANGLE_FAN)
            if tex:
                e.tex(0.5, 0.5)
            e.vertex(0.0, 0.0, 0.0)
            r = F(outer - float(delta_radius * _ratio(loops - 1, loops)))
            t = tex_scale(r) if tex else F(0)
            order = range(slices, -1, -1) if outside else range(slices + 1)
            for i in order:
                point(r, t, i)
            e.end()
        else:
            finish = loops
        for j in range(finish):
            r_low, r_high = radius_at(j), radius_at(j + 1)
            t_low, t_high = (tex_scale(r_low), tex_scale(r_high)) if tex else (F(0), F(0))
            e.begin(GL_QUAD_STRIP)
            for i in range(slices + 1):
                if outside:
                    point(r_low, t_low, i)
                    point(r_high, t_high, i)
                else:
                    point(r_high, t_high, i)
                    point(r_low, t_low, i)
            e.end()
    elif style == GLU_POINT:
        e.begin(GL_POINTS)
        for i in range(slices2):
            for j in range(loops + 1):
                r = radius_at(j)
                point(r, tex_scale(r) if tex else F(0), i)
        e.end()
    elif style == GLU_LINE:
        if inner == outer:
            e.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                if tex:
                    e.tex(float(sin_c[i] / F(2)) + 0.5, float(cos_c[i] / F(2)) + 0.5)
                # innerRadius * sinCache[i]: a double product
                e.vertex(inner * float(sin_c[i]), inner * float(cos_c[i]), 0.0)
            e.end()
            return
        for j in range(loops + 1):
            r = radius_at(j)
            t = tex_scale(r) if tex else F(0)
            e.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                point(r, t, i)
            e.end()
        for i in range(slices2):
            e.begin(GL_LINE_STRIP)
            for j in range(loops + 1):
                r = radius_at(j)
                point(r, tex_scale(r) if tex else F(0), i)
            e.end()
    elif style == GLU_SILHOUETTE:
        if sweep < 360.0:
            for i in (0, slices):
                e.begin(GL_LINE_STRIP)
                for j in range(loops + 1):
                    r = radius_at(j)
                    point(r, tex_scale(r) if tex else F(0), i)
                e.end()
        for j in (0, loops):
            r = radius_at(j)
            t = tex_scale(r) if tex else F(0)
            e.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                point(r, t, i)
            e.end()
            if inner == outer:
                break


# --------------------------------------------------------------------------
# gluSphere


def gluSphere(quad, radius, slices, stacks):
    """Draw a sphere of ``radius`` around the origin, its axis along z (stacks from +z to -z)."""
    radius, slices, stacks = float(radius), int(slices), int(stacks)
    if slices >= CACHE_SIZE:
        slices = CACHE_SIZE - 1
    if stacks >= CACHE_SIZE:
        stacks = CACHE_SIZE - 1
    if slices < 2 or stacks < 1 or radius < 0.0:
        quad.error(GLU_INVALID_VALUE)
        return
    with np.errstate(all="ignore"):
        _sphere(quad, radius, slices, stacks)


def _sphere(quad, radius, slices, stacks):
    outside = quad.orientation == GLU_OUTSIDE
    sign = 1.0 if outside else -1.0
    sin1a, cos1a = _slice_caches(slices)
    sin3a, cos3a = _slice_caches(slices, -0.5)
    sin1b, cos1b, sin2b, cos2b, sin3b, cos3b = [], [], [], [], [], []
    for j in range(stacks + 1):
        angle = F(PI * j / stacks)
        sin2b.append(F(sign * _sin(angle)))
        cos2b.append(F(sign * _cos(angle)))
        sin1b.append(F(radius * _sin(angle)))
        cos1b.append(F(radius * _cos(angle)))
        angle = F(PI * (j - 0.5) / stacks)
        sin3b.append(F(sign * _sin(angle)))
        cos3b.append(F(sign * _cos(angle)))
    sin1b[0] = sin1b[stacks] = F(0)  # "make sure it comes to a point"
    for cache in (sin1a, cos1a, sin3a, cos3a):
        cache.append(cache[0])
    sin2a, cos2a = sin1a, cos1a

    def a_entry(cache, k):
        # sinCache2a[stacks]: quad.c indexes the slice cache by stacks (unfilled past slices)
        return cache[k] if k <= slices else F(0)

    e = _Emitter()
    normals, tex = quad.normals, quad.textureCoords

    def s_at(i):
        return F(1) - _ratio(i, slices)

    def t_at(j):
        return F(1) - _ratio(j, stacks)

    style = quad.drawStyle
    if style == GLU_FILL:
        if not tex:
            start, finish = 1, stacks - 1
            # the +z cap (j == 0)
            s2, z_high = sin1b[1], cos1b[1]
            s3 = c3 = F(0)
            if normals == GLU_FLAT:
                s3, c3 = sin3b[1], cos3b[1]
            elif normals == GLU_SMOOTH:
                s3, c3 = sin2b[1], cos2b[1]
                e.normal(sin2a[0] * sin2b[0], cos2a[0] * sin2b[0], cos2b[0])
            e.begin(GL_TRIANGLE_FAN)
            e.vertex(0.0, 0.0, radius)
            _sphere_cap(e, normals, outside, slices, s2, z_high, s3, c3, sin1a, cos1a, sin3a, cos3a, top=True)
            e.end()
            # the -z cap (j == stacks - 1)
            s2, z_high = sin1b[stacks - 1], cos1b[stacks - 1]
            if normals == GLU_FLAT:
                s3, c3 = sin3b[stacks], cos3b[stacks]
            elif normals == GLU_SMOOTH:
                s3, c3 = sin2b[stacks - 1], cos2b[stacks - 1]
                e.normal(a_entry(sin2a, stacks) * sin2b[stacks], a_entry(cos2a, stacks) * sin2b[stacks],
                         cos2b[stacks])
            e.begin(GL_TRIANGLE_FAN)
            e.vertex(0.0, 0.0, -radius)
            _sphere_cap(e, normals, outside, slices, s2, z_high, s3, c3, sin1a, cos1a, sin3a, cos3a, top=False)
            e.end()
        else:
            start, finish = 0, stacks
        for j in range(start, finish):
            z_low, z_high = cos1b[j], cos1b[j + 1]
            s1, s2 = sin1b[j], sin1b[j + 1]
            s3 = c3 = s4 = c4 = F(0)
            if normals == GLU_FLAT:
                s4, c4 = sin3b[j + 1], cos3b[j + 1]
            elif normals == GLU_SMOOTH:
                if outside:
                    s3, c3, s4, c4 = sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]
                else:
                    s3, c3, s4, c4 = sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]
            e.begin(GL_QUAD_STRIP)
            for i in range(slices + 1):
                if normals == GLU_SMOOTH:
                    e.normal(sin2a[i] * s3, cos2a[i] * s3, c3)
                if outside:
                    if tex:
                        e.tex(s_at(i), t_at(j + 1))
                    e.vertex(s2 * sin1a[i], s2 * cos1a[i], z_high)
                else:
                    if tex:
                        e.tex(s_at(i), t_at(j))
                    e.vertex(s1 * sin1a[i], s1 * cos1a[i], z_low)
                if normals == GLU_SMOOTH:
                    e.normal(sin2a[i] * s4, cos2a[i] * s4, c4)
                elif normals == GLU_FLAT:
                    e.normal(sin3a[i] * s4, cos3a[i] * s4, c4)
                if outside:
                    if tex:
                        e.tex(s_at(i), t_at(j))
                    e.vertex(s1 * sin1a[i], s1 * cos1a[i], z_low)
                else:
                    if tex:
                        e.tex(s_at(i), t_at(j + 1))
                    e.vertex(s2 * sin1a[i], s2 * cos1a[i], z_high)
            e.end()
    elif style == GLU_POINT:
        e.begin(GL_POINTS)
        for j in range(stacks + 1):
            s1, c1 = sin1b[j], cos1b[j]
            s2, c2 = sin2b[j], cos2b[j]
            for i in range(slices):
                if normals in (GLU_FLAT, GLU_SMOOTH):
                    e.normal(sin2a[i] * s2, cos2a[i] * s2, c2)
                if tex:
                    e.tex(s_at(i), t_at(j))
                e.vertex(s1 * sin1a[i], s1 * cos1a[i], c1)
        e.end()
    elif style in (GLU_LINE, GLU_SILHOUETTE):
        for j in range(1, stacks):
            s1, c1 = sin1b[j], cos1b[j]
            s2, c2 = sin2b[j], cos2b[j]
            e.begin(GL_LINE_STRIP)
            for i in range(slices + 1):
                if normals == GLU_FLAT:
                    e.normal(sin3a[i] * s2, cos3a[i] * s2, c2)
                elif normals == GLU_SMOOTH:
                    e.normal(sin2a[i] * s2, cos2a[i] * s2, c2)
                if tex:
                    e.tex(s_at(i), t_at(j))
                e.vertex(s1 * sin1a[i], s1 * cos1a[i], c1)
            e.end()
        for i in range(slices):
            s1, c1 = sin1a[i], cos1a[i]
            s2, c2 = sin2a[i], cos2a[i]
            e.begin(GL_LINE_STRIP)
            for j in range(stacks + 1):
                if normals == GLU_FLAT:
                    e.normal(s2 * sin3b[j], c2 * sin3b[j], cos3b[j])
                elif normals == GLU_SMOOTH:
                    e.normal(s2 * sin2b[j], c2 * sin2b[j], cos2b[j])
                if tex:
                    e.tex(s_at(i), t_at(j))
                e.vertex(s1 * sin1b[j], c1 * sin1b[j], cos1b[j])
            e.end()


def _sphere_cap(e, normals, outside, slices, s2, z_high, s3, c3, sin1a, cos1a, sin3a, cos3a, top):
    """One polar triangle fan's ring (quad.c's j == 0 and j == stacks-1 iterations)."""
    # the +z cap walks the ring backwards from outside; the -z cap forwards
    backwards = outside == top
    order = range(slices, -1, -1) if backwards else range(slices + 1)
    for i in order:
        if normals == GLU_SMOOTH:
            e.normal(sin1a[i] * s3, cos1a[i] * s3, c3)
        elif normals == GLU_FLAT:
            if backwards:
                if i != slices:
                    e.normal(sin3a[i + 1] * s3, cos3a[i + 1] * s3, c3)
            else:
                e.normal(sin3a[i] * s3, cos3a[i] * s3, c3)
        e.vertex(s2 * sin1a[i], s2 * cos1a[i], z_high)
