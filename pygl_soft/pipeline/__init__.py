"""The fixed-function pipeline (issue 4), bit-exact with Mesa 22.3 llvmpipe.

State and matrices: :mod:`.state` (``ctx.ff``), :mod:`.fragstate` (fog,
alpha test, blend state), :mod:`.matrices` (Mesa's float32 matrix
arithmetic and type flags), :mod:`.inverse` (matrix types and inverses),
:mod:`.stacks` (the matrix stacks), :mod:`.validate` (what a state update
derives: matrix analysis, which texture matrices apply).

Vertices: :mod:`.arrays` (vertex-array fetch and conversion),
:mod:`.normals` (eye-space normals), :mod:`.texgen` (texture coordinate
generation), :mod:`.transform` (MVP, viewport), :mod:`.fog` (fog
coordinates and factors).

Drawing: :mod:`.draw` (the stages in order), :mod:`.primitives` (triangle
order on the direct path), :mod:`.clip` (the draw module's pipeline and
clipper), :mod:`.raster` (setup, fill rule, coverage), :mod:`.interp`
(attribute planes), :mod:`.fragment` (texture units through
:func:`pygl_soft.soft.sampler.plan_for`, colour sum, fog, tests, colour
store), :mod:`.texenv` (texture environments and combiners),
:mod:`.blend` (alpha test, unorm8 blending). Points and lines, culling and
clip planes are being added (see the modules present).

The GL entry points live in ``pygl_soft/core/*_calls.py`` (matrices,
immediate mode, state, arrays, buffers, lists, texgen, combiners, fog,
blending, secondary colour).
"""
