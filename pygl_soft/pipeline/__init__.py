"""The fixed-function pipeline (issue 4), bit-exact with Mesa 22.3 llvmpipe.

State and matrices: :mod:`.state` (``ctx.ff``), :mod:`.matrices` (Mesa's
float32 matrix arithmetic and type flags), :mod:`.inverse` (matrix types
and inverses), :mod:`.stacks` (the matrix stacks), :mod:`.validate` (what
a state update derives: matrix analysis, which texture matrices apply).

Drawing: :mod:`.draw` (the stages in order), :mod:`.transform` (MVP,
viewport), :mod:`.primitives` (triangle order on the direct path),
:mod:`.clip` (the draw module's pipeline and clipper), :mod:`.raster`
(setup, fill rule, coverage), :mod:`.interp` (attribute planes),
:mod:`.fragment` (texture units, sampling, colour store), :mod:`.texenv`
(texture environments).

The GL entry points live in ``pygl_soft/core/matrix_calls.py``,
``immediate_calls.py`` and ``state_calls.py``.
"""
