"""freeglut's geometric objects: the same GL calls, vertices, normals, texture coordinates and order.

Follows freeglut 3.4.0 (``src/fg_geometry.c``, ``src/fg_teapot.c``; the
library Debian 12 ships as libglut3.12), its OpenGL 1.1 path, which it takes
when no shader attribute locations are set (``glutSetVertexAttribCoord3``
and friends: not provided here):

* every object is drawn from client vertex arrays: ``glEnableClientState``
  (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, and GL_TEXTURE_COORD_ARRAY for the
  solid teapot, teacup and teaspoon), ``glVertexPointer(3, GL_FLOAT, 0)``,
  ``glNormalPointer(GL_FLOAT, 0)``, ``glTexCoordPointer(2, GL_FLOAT, 0)``,
  the draws, then ``glDisableClientState`` of the same arrays (the pointers
  stay set, as freeglut leaves them);
* solid polyhedra with triangular faces: one ``glDrawArrays(GL_TRIANGLES)``;
  with square or pentagonal faces: one ``glDrawElements(GL_TRIANGLES,
  GL_UNSIGNED_SHORT)`` of the faces split as (0,1,2)(0,2,3) or
  (0,1,2)(0,2,4)(4,2,3); wire polyhedra: one ``glDrawArrays(GL_LINE_LOOP)``
  per face;
* sphere, cone, cylinder, torus: one ``glDrawElements(GL_TRIANGLE_STRIP)``
  per stack / side when solid; when wire, one ``glDrawElements`` per slice
  or stack (GL_LINE_STRIP / GL_LINES / GL_LINE_LOOP), then one
  ``GL_LINE_LOOP`` per loop of the other direction;
* teapot, teacup, teaspoon: Bezier patches evaluated on the CPU (8 x 8
  points per patch when solid, 10 x 10 when wire; no evaluators), drawn as
  one ``glDrawElements(GL_TRIANGLES)`` (solid, with texture coordinates)
  or one ``glDrawElements(GL_LINE_STRIP)`` per row and column of every
  patch (wire).

All arithmetic is done in float32 in freeglut's order of operations (C
float expressions; ``sin``/``cos``/``sqrt`` in double, then rounded to
float), so the arrays equal freeglut's bit for bit
(tests/test_glut_shapes.py reads the library's own arrays back through
``glGetPointerv`` and compares). freeglut caches some results the way
this module does: the teapot family's normals are computed once, at the
first call, from that call's scale.

The calls go to the GLUT backend's GL (pygl_soft.GL, or PyOpenGL on Mesa
for ``pygl-soft compare``), so the same code draws on both.

The polyhedron tables below are freeglut's (fg_geometry.c, Copyright (c)
1999-2000 Pawel W. Olszta, MIT/X licence: see :mod:`.teapot_data` for the
notice); the teapot family's control points are in :mod:`.teapot_data`.
"""
from __future__ import annotations

import math

import numpy as np

from ..core import enums as E
from .state import GLUT

F = np.float32
U16 = np.uint16

__all__ = [
    "glutSolidCube", "glutWireCube", "glutSolidSphere", "glutWireSphere", "glutSolidCone", "glutWireCone",
    "glutSolidCylinder", "glutWireCylinder", "glutSolidTorus", "glutWireTorus",
    "glutSolidDodecahedron", "glutWireDodecahedron", "glutSolidOctahedron", "glutWireOctahedron",
    "glutSolidTetrahedron", "glutWireTetrahedron", "glutSolidIcosahedron", "glutWireIcosahedron",
    "glutSolidRhombicDodecahedron", "glutWireRhombicDodecahedron",
    "glutSolidSierpinskiSponge", "glutWireSierpinskiSponge",
    "glutSolidTeapot", "glutWireTeapot", "glutSolidTeacup", "glutWireTeacup",
    "glutSolidTeaspoon", "glutWireTeaspoon",
]


def _need_init(name: str) -> None:
    if not GLUT.initialised:
        # FREEGLUT_EXIT_IF_NOT_INITIALISED: fgError, and freeglut exits
        raise RuntimeError(f"freeglut ERROR: Function <{name}> called without first calling 'glutInit'.")


# -- drawing (fghDrawGeometrySolid11 / fghDrawGeometryWire11) -----------------------------------------

def draw_solid(vertices, normals, texcoords, num_vertices, indices, num_parts, per_part) -> None:
    """fghDrawGeometrySolid11: triangles from client arrays (see the module docstring)."""
    gl = GLUT.backend.gl
    gl.glEnableClientState(E.GL_VERTEX_ARRAY)
    gl.glEnableClientState(E.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, E.GL_FLOAT, 0, vertices)
    gl.glNormalPointer(E.GL_FLOAT, 0, normals)
    if texcoords is not None:
        gl.glEnableClientState(E.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, E.GL_FLOAT, 0, texcoords)
    if indices is None:
        gl.glDrawArrays(E.GL_TRIANGLES, 0, num_vertices)
    elif num_parts > 1:
        for i in range(num_parts):
            gl.glDrawElements(E.GL_TRIANGLE_STRIP, per_part, E.GL_UNSIGNED_SHORT,
                              indices[i * per_part:(i + 1) * per_part])
    else:
        gl.glDrawElements(E.GL_TRIANGLES, per_part, E.GL_UNSIGNED_SHORT, indices)
    gl.glDisableClientState(E.GL_VERTEX_ARRAY)
    gl.glDisableClientState(E.GL_NORMAL_ARRAY)
    if texcoords is not None:
        gl.glDisableClientState(E.GL_TEXTURE_COORD_ARRAY)


def draw_wire(vertices, normals, indices, num_parts, per_part, mode, indices2=None, num_parts2=0,
              per_part2=0) -> None:
    """fghDrawGeometryWire11: one draw per part, then GL_LINE_LOOPs of the second index list."""
    gl = GLUT.backend.gl
    gl.glEnableClientState(E.GL_VERTEX_ARRAY)
    gl.glEnableClientState(E.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, E.GL_FLOAT, 0, vertices)
    gl.glNormalPointer(E.GL_FLOAT, 0, normals)
    if indices is None:
        for i in range(num_parts):
            gl.glDrawArrays(mode, i * per_part, per_part)
    else:
        for i in range(num_parts):
            gl.glDrawElements(mode, per_part, E.GL_UNSIGNED_SHORT, indices[i * per_part:(i + 1) * per_part])
    if indices2 is not None:
        for i in range(num_parts2):
            gl.glDrawElements(E.GL_LINE_LOOP, per_part2, E.GL_UNSIGNED_SHORT,
                              indices2[i * per_part2:(i + 1) * per_part2])
    gl.glDisableClientState(E.GL_VERTEX_ARRAY)
    gl.glDisableClientState(E.GL_NORMAL_ARRAY)


def _u16(values) -> np.ndarray:
    """GLushort index array (freeglut's indices wrap past 65535, as a C cast does)."""
    return np.ascontiguousarray(np.asarray(values, np.int64).astype(U16))


# -- polyhedra ---------------------------------------------------------------------------------------

_PHI, _IPHI = 1.61803398875, 0.61803398875
_POLYHEDRA = {
    # name: (vertices, face normals, vertex indices per face, edges per face); freeglut's tables
    "cube": (
        [(.5, .5, .5), (-.5, .5, .5), (-.5, -.5, .5), (.5, -.5, .5), (.5, -.5, -.5), (.5, .5, -.5),
         (-.5, .5, -.5), (-.5, -.5, -.5)],
        [(0, 0, 1), (1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (0, 0, -1)],
        [0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5], 4),
    "dodecahedron": (
        [(0, _PHI, _IPHI), (-1, 1, 1), (-_IPHI, 0, _PHI), (_IPHI, 0, _PHI), (1, 1, 1), (0, _PHI, -_IPHI),
         (1, 1, -1), (_IPHI, 0, -_PHI), (-_IPHI, 0, -_PHI), (-1, 1, -1), (0, -_PHI, _IPHI), (1, -1, 1),
         (-1, -1, 1), (0, -_PHI, -_IPHI), (-1, -1, -1), (1, -1, -1), (_PHI, -_IPHI, 0), (_PHI, _IPHI, 0),
         (-_PHI, _IPHI, 0), (-_PHI, -_IPHI, 0)],
        [(0, .525731112119, .850650808354), (0, .525731112119, -.850650808354),
         (0, -.525731112119, .850650808354), (0, -.525731112119, -.850650808354),
         (.850650808354, 0, .525731112119), (-.850650808354, 0, .525731112119),
         (.850650808354, 0, -.525731112119), (-.850650808354, 0, -.525731112119),
         (.525731112119, .850650808354, 0), (.525731112119, -.850650808354, 0),
         (-.525731112119, .850650808354, 0), (-.525731112119, -.850650808354, 0)],
        [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15, 3, 11, 16, 17, 4, 2, 1, 18, 19, 12,
         7, 6, 17, 16, 15, 8, 14, 19, 18, 9, 17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9,
         19, 14, 13, 10, 12], 5),
    "icosahedron": (
        [(1, 0, 0), (.447213595500, .894427191000, 0), (.447213595500, .276393202252, .850650808354),
         (.447213595500, -.723606797748, .525731112119), (.447213595500, -.723606797748, -.525731112119),
         (.447213595500, .276393202252, -.850650808354), (-.447213595500, -.894427191000, 0),
         (-.447213595500, -.276393202252, .850650808354), (-.447213595500, .723606797748, .525731112119),
         (-.447213595500, .723606797748, -.525731112119), (-.447213595500, -.276393202252, -.850650808354),
         (-1, 0, 0)],
        [(0.760845213037948, 0.470228201835026, 0.341640786498800),
         (0.760845213036861, -0.179611190632978, 0.552786404500000),
         (0.760845213033849, -0.581234022404097, 0),
         (0.760845213036861, -0.179611190632978, -0.552786404500000),
         (0.760845213037948, 0.470228201835026, -0.341640786498800),
         (0.179611190628666, 0.760845213037948, 0.552786404498399),
         (0.179611190634277, -0.290617011204044, 0.894427191000000),
         (0.179611190633958, -0.940456403667806, 0),
         (0.179611190634278, -0.290617011204044, -0.894427191000000),
         (0.179611190628666, 0.760845213037948, -0.552786404498399),
         (-0.179611190633958, 0.940456403667806, 0),
         (-0.179611190634277, 0.290617011204044, 0.894427191000000),
         (-0.179611190628666, -0.760845213037948, 0.552786404498399),
         (-0.179611190628666, -0.760845213037948, -0.552786404498399),
         (-0.179611190634277, 0.290617011204044, -0.894427191000000),
         (-0.760845213036861, 0.179611190632978, -0.552786404500000),
         (-0.760845213033849, 0.581234022404097, 0),
         (-0.760845213036861, 0.179611190632978, 0.552786404500000),
         (-0.760845213037948, -0.470228201835026, 0.341640786498800),
         (-0.760845213037948, -0.470228201835026, -0.341640786498800)],
        [0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5, 5, 9, 1, 1, 9, 8,
         2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7, 11, 10, 6], 3),
    "octahedron": (
        [(1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1)],
        [(a * .577350269189, b * .577350269189, c * .577350269189)
         for a, b, c in ((1, 1, 1), (1, 1, -1), (1, -1, 1), (1, -1, -1), (-1, 1, 1), (-1, 1, -1), (-1, -1, 1),
                         (-1, -1, -1))],
        [0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4], 3),
    "rhombicdodecahedron": (
        [(0, 0, 1), (.707106781187, 0, .5), (0, .707106781187, .5), (-.707106781187, 0, .5),
         (0, -.707106781187, .5), (.707106781187, .707106781187, 0), (-.707106781187, .707106781187, 0),
         (-.707106781187, -.707106781187, 0), (.707106781187, -.707106781187, 0), (.707106781187, 0, -.5),
         (0, .707106781187, -.5), (-.707106781187, 0, -.5), (0, -.707106781187, -.5), (0, 0, -1)],
        [(.353553390594, .353553390594, .5), (-.353553390594, .353553390594, .5),
         (-.353553390594, -.353553390594, .5), (.353553390594, -.353553390594, .5), (0, 1, 0), (-1, 0, 0),
         (0, -1, 0), (1, 0, 0), (.353553390594, .353553390594, -.5), (-.353553390594, .353553390594, -.5),
         (-.353553390594, -.353553390594, -.5), (.353553390594, -.353553390594, -.5)],
        [0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3, 7, 12, 8, 4, 8, 9, 5, 1,
         5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9], 4),
    "tetrahedron": (
        [(1, 0, 0), (-.333333333333, .942809041582, 0), (-.333333333333, -.471404520791, .816496580928),
         (-.333333333333, -.471404520791, -.816496580928)],
        [(-1, 0, 0), (.333333333333, -.942809041582, 0), (.333333333333, .471404520791, -.816496580928),
         (.333333333333, .471404520791, .816496580928)],
        [1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2], 3),
}

#: fghGenerateGeometryWithIndexArray's triangulations of a quad and a pentagon
_DECOMPOSE = {4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}
_polyhedron_cache: dict = {}


def polyhedron_arrays(name: str):
    """(vertices (n*3,), normals (n*3,), indices or None, edges per face) of a polyhedron, as freeglut caches them."""
    if name not in _polyhedron_cache:
        v, n, vi, edges = _POLYHEDRA[name]
        v, n, vi = np.asarray(v, F), np.asarray(n, F), np.asarray(vi, np.int64)
        faces = len(vi) // edges
        verts = np.ascontiguousarray(v[vi].reshape(-1))
        norms = np.ascontiguousarray(np.repeat(n[:faces], edges, axis=0).reshape(-1))
        idx = None
        if edges in _DECOMPOSE:
            idx = _u16((np.arange(faces)[:, None] * edges + np.asarray(_DECOMPOSE[edges])[None, :]).reshape(-1))
        _polyhedron_cache[name] = (verts, norms, idx, edges)
    return _polyhedron_cache[name]


def _polyhedron(name: str, wire: bool, vertices=None) -> None:
    verts, norms, idx, edges = polyhedron_arrays(name)
    if vertices is not None:
        verts = vertices
    count = len(norms) // 3
    if wire:
        draw_wire(verts, norms, None, count // edges, edges, E.GL_LINE_LOOP)
    else:
        draw_solid(verts, norms, None, count, idx, 1, count if idx is None else len(idx))


def _cube(size, wire: bool) -> None:
    size = F(size)
    verts = polyhedron_arrays("cube")[0]
    _polyhedron("cube", wire, None if size == F(1) else np.ascontiguousarray(size * verts))


def glutSolidCube(size) -> None:
    """A solid cube of edge ``size`` centred at the origin."""
    _need_init("glutSolidCube")
    _cube(size, False)


def glutWireCube(size) -> None:
    """A wire cube of edge ``size`` centred at the origin."""
    _need_init("glutWireCube")
    _cube(size, True)


def _shape_pair(name: str, label: str):
    def solid() -> None:
        _need_init("glutSolid" + label)
        _polyhedron(name, False)

    def wire() -> None:
        _need_init("glutWire" + label)
        _polyhedron(name, True)

    for fn, kind in ((solid, "Solid"), (wire, "Wire")):
        fn.__name__ = fn.__qualname__ = f"glut{kind}{label}"
        fn.__doc__ = f"A {kind.lower()} {name} (freeglut's, unit circumradius)."
    return solid, wire


glutSolidDodecahedron, glutWireDodecahedron = _shape_pair("dodecahedron", "Dodecahedron")
glutSolidIcosahedron, glutWireIcosahedron = _shape_pair("icosahedron", "Icosahedron")
glutSolidOctahedron, glutWireOctahedron = _shape_pair("octahedron", "Octahedron")
glutSolidTetrahedron, glutWireTetrahedron = _shape_pair("tetrahedron", "Tetrahedron")
glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron = _shape_pair("rhombicdodecahedron",
                                                                        "RhombicDodecahedron")


# -- Sierpinski sponge ---------------------------------------------------------------------------------

def sponge_arrays(levels: int, offset, scale):
    """fghSierpinskiSpongeGenerate: (vertices, normals) of 4**levels tetrahedra."""
    tv, tn, tvi, _ = _POLYHEDRA["tetrahedron"]
    tv, tn, tvi = np.asarray(tv, F), np.asarray(tn, F), np.asarray(tvi, np.int64)
    verts, norms = [], []

    def gen(n, off, sc):
        if n == 0:
            # (GLfloat)offset + scale * v: the product in float, the sum in float
            verts.append(np.asarray(off, np.float64).astype(F)[None, :] + sc * tv[tvi])
            norms.append(np.repeat(tn, 3, axis=0))
        else:
            sc = F(float(sc) / 2.0)
            for i in range(4):
                # a double offset plus the float product scale * v
                gen(n - 1, [off[k] + float(sc * tv[i, k]) for k in range(3)], sc)

    gen(levels, [float(o) for o in offset], F(scale))
    return (np.ascontiguousarray(np.concatenate(verts).reshape(-1)),
            np.ascontiguousarray(np.concatenate(norms).reshape(-1)))


def _sponge(levels, offset, scale, wire: bool) -> None:
    levels = int(levels)
    if levels < 0:
        return  # no sponge for levels below 0
    verts, norms = sponge_arrays(levels, list(offset), scale)
    count = len(verts) // 3
    if wire:
        draw_wire(verts, norms, None, count // 3, 3, E.GL_LINE_LOOP)
    else:
        draw_solid(verts, norms, None, count, None, 1, 0)


def glutSolidSierpinskiSponge(num_levels, offset, scale) -> None:
    """A solid Sierpinski sponge of 4**num_levels tetrahedra."""
    _need_init("glutSolidSierpinskiSponge")
    _sponge(num_levels, offset, scale, False)


def glutWireSierpinskiSponge(num_levels, offset, scale) -> None:
    """A wire Sierpinski sponge of 4**num_levels tetrahedra."""
    _need_init("glutWireSierpinskiSponge")
    _sponge(num_levels, offset, scale, True)


# -- round objects ----------------------------------------------------------------------------------

def circle_table(n: int, half: bool):
    """fghCircleTable: (sin, cos) float32 tables of abs(n) + 1 entries (the last repeats the first, or is pi)."""
    size = abs(n)
    angle = F(F(1 if half else 2) * F(math.pi)) / F(n if n != 0 else 1)
    sint = np.zeros(size + 1, F)
    cost = np.zeros(size + 1, F)
    sint[0], cost[0] = 0.0, 1.0
    # angle * i in float, sin / cos in double (the C library's), rounded to float
    steps = [float(angle * F(i)) for i in range(1, size)]
    sint[1:size] = [math.sin(a) for a in steps]
    cost[1:size] = [math.cos(a) for a in steps]
    if half:
        sint[size], cost[size] = 0.0, -1.0
    else:
        sint[size], cost[size] = sint[0], cost[0]
    return sint, cost


def _check_counts(name: str, *values) -> None:
    for v in values:
        if v < 0:
            raise ValueError(f"{name}: a negative subdivision count ({v}) is undefined in freeglut "
                             "(its allocation size goes negative)")


def sphere_arrays(radius, slices: int, stacks: int):
    """fghGenerateSphere: (vertices, normals, count); count 0 when nothing is drawn."""
    radius = F(radius)
    if slices == 0 or stacks < 2:
        return None, None, 0
    n = slices * (stacks - 1) + 2
    sint1, cost1 = circle_table(-slices, False)
    sint2, cost2 = circle_table(stacks, True)
    x = cost1[None, :slices] * sint2[1:stacks, None]
    y = sint1[None, :slices] * sint2[1:stacks, None]
    z = np.broadcast_to(cost2[1:stacks, None], x.shape)
    ring_n = np.stack([x, y, z], -1).reshape(-1, 3)
    verts = np.concatenate([[[0, 0, radius]], ring_n * radius, [[0, 0, -radius]]]).astype(F)
    norms = np.concatenate([[[0, 0, 1]], ring_n, [[0, 0, -1]]]).astype(F)
    return np.ascontiguousarray(verts.reshape(-1)), np.ascontiguousarray(norms.reshape(-1)), n


def _sphere(radius, slices, stacks, wire: bool) -> None:
    slices, stacks = int(slices), int(stacks)
    _check_counts("glutSphere", slices, stacks)
    verts, norms, n = sphere_arrays(radius, slices, stacks)
    if n == 0:
        return
    j = np.arange(slices)
    if wire:
        stack_idx = (1 + np.arange(stacks - 1)[:, None] * slices + j[None, :]).reshape(-1)
        inner = 1 + j[:, None] + np.arange(stacks - 1)[None, :] * slices
        slice_idx = np.concatenate([np.zeros((slices, 1), np.int64), inner,
                                    np.full((slices, 1), n - 1)], axis=1).reshape(-1)
        draw_wire(verts, norms, _u16(slice_idx), slices, stacks + 1, E.GL_LINE_STRIP,
                  _u16(stack_idx), stacks - 1, slices)
        return
    parts = [np.stack([np.append(j + 1, 1), np.zeros(slices + 1, np.int64)], 1)]
    for i in range(stacks - 2):
        off = 1 + i * slices
        parts.append(np.stack([np.append(off + j + slices, off + slices), np.append(off + j, off)], 1))
    off = 1 + (stacks - 2) * slices
    parts.append(np.stack([np.full(slices + 1, n - 1), np.append(off + j, off)], 1))
    idx = _u16(np.concatenate(parts).reshape(-1))
    draw_solid(verts, norms, None, n, idx, stacks, (slices + 1) * 2)


def glutSolidSphere(radius, slices, stacks) -> None:
    """A solid sphere: ``slices`` around the z axis, ``stacks`` along it."""
    _need_init("glutSolidSphere")
    _sphere(radius, slices, stacks, False)


def glutWireSphere(radius, slices, stacks) -> None:
    """A wire sphere: ``slices`` around the z axis, ``stacks`` along it."""
    _need_init("glutWireSphere")
    _sphere(radius, slices, stacks, True)


def cone_arrays(base, height, slices: int, stacks: int):
    """fghGenerateCone: (vertices, normals, count)."""
    base, height = F(base), F(height)
    if slices == 0 or stacks < 1:
        return None, None, 0
    z, r = F(0), base
    z_step = height / F(stacks if stacks > 0 else 1)
    r_step = base / F(stacks if stacks > 0 else 1)
    hyp = math.sqrt(float(height * height + base * base))  # float sum, double sqrt
    cosn, sinn = F(float(height) / hyp), F(float(base) / hyp)
    n = slices * (stacks + 2) + 1
    sint, cost = circle_table(-slices, False)
    s, c = sint[:slices], cost[:slices]
    verts = [np.array([[0, 0, z]], F), np.stack([c * r, s * r, np.full(slices, z, F)], 1)]
    norms = [np.array([[0, 0, -1]], F), np.tile(np.array([0, 0, -1], F), (slices, 1))]
    side_n = np.stack([c * cosn, s * cosn, np.full(slices, sinn, F)], 1)
    for _ in range(stacks + 1):
        verts.append(np.stack([c * r, s * r, np.full(slices, z, F)], 1))
        norms.append(side_n)
        z = z + z_step
        r = r - r_step
    return (np.ascontiguousarray(np.concatenate(verts).astype(F).reshape(-1)),
            np.ascontiguousarray(np.concatenate(norms).astype(F).reshape(-1)), n)


def _slice_lines(slices: int, stacks: int) -> np.ndarray:
    """The GL_LINES index list of the cone's and cylinder's slices."""
    off = 1 + np.arange(slices)
    return np.stack([off + slices, off + (stacks + 1) * slices], 1).reshape(-1)


def _strip_band(off: int, slices: int) -> np.ndarray:
    j = np.arange(slices)
    return np.stack([np.append(off + j, off), np.append(off + j + slices, off + slices)], 1)


def _cone(base, height, slices, stacks, wire: bool) -> None:
    slices, stacks = int(slices), int(stacks)
    _check_counts("glutCone", slices, stacks)
    verts, norms, n = cone_arrays(base, height, slices, stacks)
    if n == 0:
        return
    j = np.arange(slices)
    if wire:
        stack_idx = (1 + (np.arange(stacks)[:, None] + 1) * slices + j[None, :]).reshape(-1)
        draw_wire(verts, norms, _u16(_slice_lines(slices, stacks)), 1, slices * 2, E.GL_LINES,
                  _u16(stack_idx), stacks, slices)
        return
    parts = [np.stack([np.zeros(slices + 1, np.int64), np.append(j + 1, 1)], 1)]
    parts += [_strip_band(1 + (i + 1) * slices, slices) for i in range(stacks)]
    draw_solid(verts, norms, None, n, _u16(np.concatenate(parts).reshape(-1)), stacks + 1, (slices + 1) * 2)


def glutSolidCone(base, height, slices, stacks) -> None:
    """A solid cone along +z: base radius ``base`` at z = 0, apex at z = ``height``."""
    _need_init("glutSolidCone")
    _cone(base, height, slices, stacks, False)


def glutWireCone(base, height, slices, stacks) -> None:
    """A wire cone along +z: base radius ``base`` at z = 0, apex at z = ``height``."""
    _need_init("glutWireCone")
    _cone(base, height, slices, stacks, True)


def cylinder_arrays(radius, height, slices: int, stacks: int):
    """fghGenerateCylinder: (vertices, normals, count)."""
    radius, height = F(radius), F(height)
    if slices == 0 or stacks < 1:
        return None, None, 0
    z_step = height / F(stacks if stacks > 0 else 1)
    n = slices * (stacks + 3) + 2
    sint, cost = circle_table(-slices, False)
    s, c = sint[:slices], cost[:slices]
    z = F(0)
    ring = np.stack([c * radius, s * radius], 1)
    verts = [np.array([[0, 0, 0]], F), np.column_stack([ring, np.full(slices, z, F)])]
    norms = [np.array([[0, 0, -1]], F), np.tile(np.array([0, 0, -1], F), (slices, 1))]
    side_n = np.stack([c, s, np.zeros(slices, F)], 1)
    for _ in range(stacks + 1):
        verts.append(np.column_stack([ring, np.full(slices, z, F)]))
        norms.append(side_n)
        z = z + z_step
    z = z - z_step
    verts += [np.column_stack([ring, np.full(slices, z, F)]), np.array([[0, 0, height]], F)]
    norms += [np.tile(np.array([0, 0, 1], F), (slices, 1)), np.array([[0, 0, 1]], F)]
    return (np.ascontiguousarray(np.concatenate(verts).astype(F).reshape(-1)),
            np.ascontiguousarray(np.concatenate(norms).astype(F).reshape(-1)), n)


def _cylinder(radius, height, slices, stacks, wire: bool) -> None:
    slices, stacks = int(slices), int(stacks)
    _check_counts("glutCylinder", slices, stacks)
    verts, norms, n = cylinder_arrays(radius, height, slices, stacks)
    if n == 0:
        return
    j = np.arange(slices)
    if wire:
        stack_idx = (1 + (np.arange(stacks + 1)[:, None] + 1) * slices + j[None, :]).reshape(-1)
        draw_wire(verts, norms, _u16(_slice_lines(slices, stacks)), 1, slices * 2, E.GL_LINES,
                  _u16(stack_idx), stacks + 1, slices)
        return
    parts = [np.stack([np.zeros(slices + 1, np.int64), np.append(j + 1, 1)], 1)]
    parts += [_strip_band(1 + (i + 1) * slices, slices) for i in range(stacks)]
    off = 1 + (stacks + 2) * slices
    parts.append(np.stack([np.append(off + j, off), np.full(slices + 1, n - 1)], 1))
    draw_solid(verts, norms, None, n, _u16(np.concatenate(parts).reshape(-1)), stacks + 2, (slices + 1) * 2)


def glutSolidCylinder(radius, height, slices, stacks) -> None:
    """A solid closed cylinder along +z from z = 0 to ``height``."""
    _need_init("glutSolidCylinder")
    _cylinder(radius, height, slices, stacks, False)


def glutWireCylinder(radius, height, slices, stacks) -> None:
    """A wire cylinder along +z from z = 0 to ``height``."""
    _need_init("glutWireCylinder")
    _cylinder(radius, height, slices, stacks, True)


def torus_arrays(inner, outer, sides: int, rings: int):
    """fghGenerateTorus: (vertices, normals, count)."""
    ir, orad = F(inner), F(outer)
    if sides < 2 or rings < 2:
        return None, None, 0
    spsi, cpsi = circle_table(rings, False)
    sphi, cphi = circle_table(-sides, False)
    cp, sp = cpsi[:rings, None], spsi[:rings, None]
    ch, sh = cphi[None, :sides], sphi[None, :sides]
    rad = orad + ch * ir
    shape = (rings, sides)
    verts = np.stack([cp * rad, sp * rad, np.broadcast_to(sh * ir, shape)], -1)
    norms = np.stack([cp * ch, sp * ch, np.broadcast_to(sh, shape)], -1)
    return (np.ascontiguousarray(verts.astype(F).reshape(-1)), np.ascontiguousarray(norms.astype(F).reshape(-1)),
            sides * rings)


def _torus(inner, outer, sides, rings, wire: bool) -> None:
    sides, rings = int(sides), int(rings)
    _check_counts("glutTorus", sides, rings)
    verts, norms, n = torus_arrays(inner, outer, sides, rings)
    if n == 0:
        return
    grid = np.arange(rings)[:, None] * sides + np.arange(sides)[None, :]  # [ring j, side i]
    if wire:
        draw_wire(verts, norms, _u16(grid.reshape(-1)), rings, sides, E.GL_LINE_LOOP,
                  _u16(grid.T.reshape(-1)), sides, rings)
        return
    parts = []
    for i in range(sides):
        ioff = -i if i == sides - 1 else 1
        col = np.append(grid[:, i], i)
        parts.append(np.stack([col, col + ioff], 1))
    draw_solid(verts, norms, None, n, _u16(np.concatenate(parts).reshape(-1)), sides, (rings + 1) * 2)


def glutSolidTorus(inner_radius, outer_radius, sides, rings) -> None:
    """A solid torus around the z axis."""
    _need_init("glutSolidTorus")
    _torus(inner_radius, outer_radius, sides, rings, False)


def glutWireTorus(inner_radius, outer_radius, sides, rings) -> None:
    """A wire torus around the z axis."""
    _need_init("glutWireTorus")
    _torus(inner_radius, outer_radius, sides, rings, True)


# -- teapot, teacup, teaspoon (fg_teapot.c) ----------------------------------------------------------

SOLID_SUBDIV, WIRE_SUBDIV = 8, 10


def bernstein(n_sub: int):
    """pregenBernstein: (B (n_sub, 4), B' (n_sub, 4)) float32, bernstein3's expressions."""
    x = np.arange(n_sub).astype(F) / F(n_sub - 1)
    inv = F(1) - x
    b0, b1 = np.zeros((n_sub, 4), F), np.zeros((n_sub, 4), F)
    t = inv * inv
    b0[:, 0], b1[:, 0] = inv * t, F(-3) * t
    b0[:, 1], b1[:, 1] = F(3) * x * t, F(3) * t - F(6) * x * inv
    t = x * x
    b0[:, 2], b1[:, 2] = F(3) * t * inv, F(6) * x * inv - F(3) * t
    b0[:, 3], b1[:, 3] = x * t, F(3) * t
    return b0, b1


def _eval_patch(cp, b0, b1, with_normals: bool):
    """evalBezierWithNorm / evalBezier for one patch: (verts (n, n, 3), normals or None), [u, v]."""
    n = len(b0)
    verts = np.zeros((n, n, 3), F)
    tan1 = np.zeros((n, n, 3), F)
    tan2 = np.zeros((n, n, 3), F)
    for i in range(4):
        v0 = np.zeros((n, 3), F)  # per v
        v1 = np.zeros((n, 3), F)
        for j in range(4):
            v0 = v0 + b0[:, j, None] * cp[i, j][None, :]
            v1 = v1 + b1[:, j, None] * cp[i, j][None, :]
        verts = verts + b0[:, i, None, None] * v0[None, :, :]
        if with_normals:
            tan1 = tan1 + b0[:, i, None, None] * v1[None, :, :]
            tan2 = tan2 + b1[:, i, None, None] * v0[None, :, :]
    if not with_normals:
        return verts, None
    nx = tan1[..., 1] * tan2[..., 2] - tan1[..., 2] * tan2[..., 1]
    ny = tan1[..., 2] * tan2[..., 0] - tan1[..., 0] * tan2[..., 2]
    nz = tan1[..., 0] * tan2[..., 1] - tan1[..., 1] * tan2[..., 0]
    length = np.sqrt((nx * nx + ny * ny + nz * nz).astype(np.float64)).astype(F)  # float sum, double sqrt
    with np.errstate(invalid="ignore", divide="ignore"):
        # degenerate points (the lid's tip, the bottom's centre) give 0/0 = NaN in C as here;
        # freeglut then replaces those rows (normalFix)
        norms = np.stack([nx / length, ny / length, nz / length], -1)
    return verts, norms


def _rot_or_reflect(flag: int, vals: np.ndarray) -> np.ndarray:
    """rotOrReflect: a patch's (n, n, 3) values and their 3 rotations about y (4) or z-flipped copy (2)."""
    x, y, z = vals[..., 0], vals[..., 1], vals[..., 2]
    if flag == 4:
        return np.stack([vals, np.stack([z, y, -x], -1), np.stack([-x, y, -z], -1),
                         np.stack([-z, y, x], -1)])
    if flag == 2:
        flipped = vals[::-1].copy()  # rows reversed (keeps the winding), z negated
        flipped[..., 2] = -flipped[..., 2]
        return np.stack([vals, flipped])
    return vals[None]


class _Teaset:
    """One object of the tea set in one mode, with freeglut's caches (fghTeaset's static arrays)."""

    def __init__(self, patches, cpdata, normal_fix: bool, rot_flip: bool, z_offset: float, wire: bool):
        self.patches, self.cpdata = np.asarray(patches, np.int64), np.asarray(cpdata, F)
        self.normal_fix, self.rot_flip, self.z_offset, self.wire = normal_fix, rot_flip, F(z_offset), wire
        self.n_sub = WIRE_SUBDIV if wire else SOLID_SUBDIV
        self.inited, self.last_scale = False, F(0)
        self.verts = self.norms = self.texcs = self.indices = None
        self.n_patches = 0

    def _control_points(self, p: int, scale) -> np.ndarray:
        pts = self.cpdata[self.patches[p]]  # (16, 3)
        half = F(2)
        cp = np.stack([pts[:, 0] * scale / half, (pts[:, 2] - self.z_offset) * scale / half,
                       -pts[:, 1] * scale / half], -1)
        return cp.reshape(4, 4, 3)

    def arrays(self, scale):
        """(vertices, normals, texcoords or None, indices) for ``scale``, regenerated as freeglut does."""
        scale = F(scale)
        if self.inited and scale == self.last_scale:
            return self.verts, self.norms, self.texcs, self.indices
        b0, b1 = bernstein(self.n_sub)
        first = not self.inited
        verts, norms = [], []
        for p in range(len(self.patches)):
            flag = (4 if p < 6 else 2) if self.rot_flip else 1
            fix = (1 if p == 3 else 2 if p == 5 else 0) if self.normal_fix else 0
            v, nrm = _eval_patch(self._control_points(p, scale), b0, b1, first)
            verts.append(_rot_or_reflect(flag, v))
            if first:
                if fix:  # the first row's normals are degenerate: straight up (lid) or down (bottom)
                    nrm[0] = (0.0, 1.0 if fix == 1 else -1.0, 0.0)
                norms.append(_rot_or_reflect(flag, nrm))
        self.verts = np.ascontiguousarray(np.concatenate(verts).astype(F).reshape(-1))
        self.last_scale = scale
        if first:
            self.norms = np.ascontiguousarray(np.concatenate(norms).astype(F).reshape(-1))
            n, self.n_patches = self.n_sub, len(self.verts) // (3 * self.n_sub * self.n_sub)
            base = np.arange(self.n_patches)[:, None, None] * n * n
            if not self.wire:
                t = np.arange(n).astype(F) / F(n - 1)
                one = np.stack(np.broadcast_arrays(t[:, None], t[None, :]), -1).reshape(-1, 2)
                self.texcs = np.ascontiguousarray(np.tile(one, (self.n_patches, 1)).astype(F).reshape(-1))
                r = np.arange(n - 1)
                row1 = base + r[None, :, None] * n + r[None, None, :]  # [p, r, c]
                row2 = row1 + n
                tri = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], -1)
                self.indices = _u16(tri.reshape(-1))
            else:
                r = np.arange(n)
                cols = base + r[None, None, :] * n + r[None, :, None]  # [p, c, r]: along u
                rows = base + r[None, :, None] * n + r[None, None, :]  # [p, r, c]: along v
                self.indices = _u16(np.concatenate([cols.reshape(-1), rows.reshape(-1)]))
            self.inited = True
        return self.verts, self.norms, self.texcs, self.indices

    def draw(self, scale) -> None:
        verts, norms, texcs, idx = self.arrays(scale)
        n_verts = len(verts) // 3
        if self.wire:
            draw_wire(verts, norms, idx, self.n_patches * self.n_sub * 2, self.n_sub, E.GL_LINE_STRIP)
        else:
            draw_solid(verts, norms, texcs, n_verts, idx, 1, len(idx))


_teasets: dict = {}


def teaset(name: str, wire: bool) -> _Teaset:
    """The cached teapot / teacup / teaspoon of one mode (created on first use)."""
    key = (name, wire)
    if key not in _teasets:
        from . import teapot_data as T

        spec = {"teapot": (T.TEAPOT_PATCHES, T.TEAPOT_POINTS, True, True, 1.575),
                "teacup": (T.TEACUP_PATCHES, T.TEACUP_POINTS, False, True, 1.5121),
                "teaspoon": (T.TEASPOON_PATCHES, T.TEASPOON_POINTS, False, False, -0.0315)}[name]
        _teasets[key] = _Teaset(*spec, wire=wire)
    return _teasets[key]


def glutSolidTeapot(size) -> None:
    """The solid teapot (with texture coordinates), ``size`` its scale."""
    _need_init("glutSolidTeapot")
    teaset("teapot", False).draw(F(size))


def glutWireTeapot(size) -> None:
    """The wire teapot, ``size`` its scale."""
    _need_init("glutWireTeapot")
    teaset("teapot", True).draw(F(size))


def glutSolidTeacup(size) -> None:
    """The solid teacup (freeglut scales it by size / 2.5)."""
    _need_init("glutSolidTeacup")
    teaset("teacup", False).draw(F(size) / F(2.5))


def glutWireTeacup(size) -> None:
    """The wire teacup (freeglut scales it by size / 2.5)."""
    _need_init("glutWireTeacup")
    teaset("teacup", True).draw(F(size) / F(2.5))


def glutSolidTeaspoon(size) -> None:
    """The solid teaspoon (freeglut scales it by size / 2.5)."""
    _need_init("glutSolidTeaspoon")
    teaset("teaspoon", False).draw(F(size) / F(2.5))


def glutWireTeaspoon(size) -> None:
    """The wire teaspoon (freeglut scales it by size / 2.5)."""
    _need_init("glutWireTeaspoon")
    teaset("teaspoon", True).draw(F(size) / F(2.5))


def reset_caches() -> None:
    """Forget freeglut's caches (the teapot family's first-call normals): a new process's state."""
    _teasets.clear()
