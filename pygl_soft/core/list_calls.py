"""Display lists: glGenLists, glNewList / glEndList, glCallList, glCallLists, glListBase, glDeleteLists, glIsList.

A list records the calls made between glNewList and glEndList as the GL
entry points that made them (the call log mechanism: every public entry
point of :mod:`pygl_soft.GL` is wrapped by :func:`compiling`) and replays
them on glCallList. While a list is compiled, the calls go to the
context's call log as usual (the Mesa replay compiles the same list); the
calls a list replays do not (Mesa replays them itself).

Which calls are compiled follows Mesa 22.3's dispatch tables: the
functions whose ``exec`` flavour in ``src/mapi/glapi/gen/*.xml`` is
``dlist`` or ``beginend`` (``_mesa_init_dispatch_save`` starts from the
execute table and overrides exactly those; :data:`COMPILED`). Everything
else executes at once, even inside glNewList: glGen*/glDelete*/glIs*,
glGet*, glPixelStore, glReadPixels, the gl*Pointer calls,
glEnable/DisableClientState, glClientActiveTexture, glInterleavedArrays,
the buffer-object calls, glGenerateMipmap, glTexStorage*, glGenLists,
glDeleteLists, glIsList, glEndList. A few compiled calls capture data when
they are compiled, as Mesa does:

* glDrawArrays / glDrawElements / glDrawRangeElements / glArrayElement
  read the arrays at compile time (``vbo_save_api.c`` turns them into
  ``_mesa_array_element`` calls, so the values get glColor's conversions,
  not the draw-time vertex fetch's) and replay as immediate-mode
  vertices; compile-time errors (bad mode: INVALID_ENUM, count < 0:
  INVALID_VALUE, a bad element type: INVALID_VALUE -- Mesa's quirk) are
  stored in the list and raised when it runs (and at once in
  COMPILE_AND_EXECUTE).
* glTexImage* / glTexSubImage* unpack with the pixel-store state of
  compile time; a proxy target executes immediately instead.

How a list draws (measured): vbo_save stores a list's vertices with an
index buffer, so glCallList draws them indexed (GL_QUADS split as
(0, 1, 3), (1, 2, 3), ``ListState.replaying`` tells pipeline/draw.py);
COMPILE_AND_EXECUTE runs the vertices through the immediate-mode loopback
instead (not indexed), and only when the vertex list closes (the next
other compiled command, or glEndList): until then the context is not
inside glBegin/glEnd. A draw compiled from arrays does not change the
current attributes when the list runs (``no_current_update``); the
attributes whose arrays were disabled at compile time take their current
values when the list runs.

Errors (``dlist.c``): glNewList(0) INVALID_VALUE, then a mode other than
COMPILE / COMPILE_AND_EXECUTE INVALID_ENUM, then a list already being
compiled INVALID_OPERATION; glEndList without glNewList INVALID_OPERATION;
glGenLists(< 0) / glDeleteLists(range < 0) INVALID_VALUE; glCallList(0)
INVALID_VALUE; glCallLists: a type outside GL_BYTE..GL_4_BYTES
INVALID_ENUM, then n < 0 INVALID_VALUE. An undefined list runs as an empty
one. Nesting: a list called from a list runs while the call depth is below
GL_MAX_LIST_NESTING (64), the application's own glCallList counting as the
first level (measured: a list calling itself runs 64 times); deeper calls
are skipped silently. glGenLists
creates empty lists (glIsList is TRUE for them, measured); a list exists
from its glEndList on.
"""
from __future__ import annotations

import copy
import functools

import numpy as np

from . import enums as E
from .entry import current_context, entry, _snapshot
from .errors import GLErrorSignal, invalid_enum, invalid_operation, invalid_value
from .names import NameTable

__all__ = ["glGenLists", "glNewList", "glEndList", "glCallList", "glCallLists", "glListBase", "glDeleteLists",
           "glIsList"]

MAX_LIST_NESTING = 64

# Generated from Mesa 22.3.6's src/mapi/glapi/gen/*.xml: every function with exec="dlist" or
# exec="beginend" (ARB/EXT suffix dropped), less glNewList (its save_ version only reports the error).
_COMPILED_NAMES = """
Accum ActiveStencilFace ActiveTexture AlphaFunc ArrayElement Begin BeginConditionalRender BeginQuery
BeginQueryIndexed BeginTransformFeedback BindMultiTexture BindProgram BindSampler BindTexture
BindTransformFeedback Bitmap BlendColor BlendEquation BlendEquationSeparate BlendEquationSeparatei
BlendEquationi BlendFunc BlendFuncSeparate BlendFuncSeparatei BlendFunci BlitFramebuffer CallList CallLists
ClampColor Clear ClearAccum ClearBufferfi ClearBufferfv ClearBufferiv ClearBufferuiv ClearColor ClearColorIi
ClearColorIui ClearDepth ClearIndex ClearStencil ClipControl ClipPlane Color3b Color3bv Color3d Color3dv
Color3f Color3fv Color3i Color3iv Color3s Color3sv Color3ub Color3ubv Color3ui Color3uiv Color3us Color3usv
Color4b Color4bv Color4d Color4dv Color4f Color4fv Color4i Color4iv Color4s Color4sv Color4ub Color4ubv
Color4ui Color4uiv Color4us Color4usv ColorMask ColorMaski ColorMaterial ColorP3ui ColorP3uiv ColorP4ui
ColorP4uiv CompressedMultiTexImage1D CompressedMultiTexImage2D CompressedMultiTexImage3D
CompressedMultiTexSubImage1D CompressedMultiTexSubImage2D CompressedMultiTexSubImage3D CompressedTexImage1D
CompressedTexImage2D CompressedTexImage3D CompressedTexSubImage1D CompressedTexSubImage2D
CompressedTexSubImage3D CompressedTextureImage1D CompressedTextureImage2D CompressedTextureImage3D
CompressedTextureSubImage1D CompressedTextureSubImage2D CompressedTextureSubImage3D CopyMultiTexImage1D
CopyMultiTexImage2D CopyMultiTexSubImage1D CopyMultiTexSubImage2D CopyMultiTexSubImage3D CopyPixels
CopyTexImage1D CopyTexImage2D CopyTexSubImage1D CopyTexSubImage2D CopyTexSubImage3D CopyTextureImage1D
CopyTextureImage2D CopyTextureSubImage1D CopyTextureSubImage2D CopyTextureSubImage3D CullFace DepthBounds
DepthFunc DepthMask DepthRange DepthRangeArrayv DepthRangeIndexed Disable Disablei DispatchCompute
DispatchComputeIndirect DrawArrays DrawArraysIndirect DrawArraysInstanced DrawArraysInstancedBaseInstance
DrawBuffer DrawBuffers DrawElements DrawElementsBaseVertex DrawElementsIndirect DrawElementsInstanced
DrawElementsInstancedBaseInstance DrawElementsInstancedBaseVertex DrawElementsInstancedBaseVertexBaseInstance
DrawPixels DrawRangeElements DrawRangeElementsBaseVertex DrawTransformFeedback DrawTransformFeedbackInstanced
DrawTransformFeedbackStream DrawTransformFeedbackStreamInstanced EdgeFlag EdgeFlagv Enable Enablei End
EndConditionalRender EndQuery EndQueryIndexed EndTransformFeedback EvalCoord1d EvalCoord1dv EvalCoord1f
EvalCoord1fv EvalCoord2d EvalCoord2dv EvalCoord2f EvalCoord2fv EvalMesh1 EvalMesh2 EvalPoint1 EvalPoint2
FogCoordd FogCoorddv FogCoordf FogCoordfv Fogf Fogfv Fogi Fogiv FrontFace Frustum Hint IndexMask Indexd
Indexdv Indexf Indexfv Indexi Indexiv Indexs Indexsv Indexub Indexubv InitNames LightModelf LightModelfv
LightModeli LightModeliv Lightf Lightfv Lighti Lightiv LineStipple LineWidth ListBase LoadIdentity LoadMatrixd
LoadMatrixf LoadName LoadTransposeMatrixd LoadTransposeMatrixf LogicOp Map1d Map1f Map2d Map2f MapGrid1d
MapGrid1f MapGrid2d MapGrid2f Materialf Materialfv Materiali Materialiv MatrixFrustum MatrixLoadIdentity
MatrixLoadTransposed MatrixLoadTransposef MatrixLoadd MatrixLoadf MatrixMode MatrixMultTransposed
MatrixMultTransposef MatrixMultd MatrixMultf MatrixOrtho MatrixPop MatrixPush MatrixRotated MatrixRotatef
MatrixScaled MatrixScalef MatrixTranslated MatrixTranslatef MultMatrixd MultMatrixf MultTransposeMatrixd
MultTransposeMatrixf MultiDrawArrays MultiDrawArraysIndirect MultiDrawElements MultiDrawElementsBaseVertex
MultiDrawElementsIndirect MultiTexCoord1d MultiTexCoord1dv MultiTexCoord1f MultiTexCoord1fv MultiTexCoord1i
MultiTexCoord1iv MultiTexCoord1s MultiTexCoord1sv MultiTexCoord2d MultiTexCoord2dv MultiTexCoord2f
MultiTexCoord2fv MultiTexCoord2i MultiTexCoord2iv MultiTexCoord2s MultiTexCoord2sv MultiTexCoord3d
MultiTexCoord3dv MultiTexCoord3f MultiTexCoord3fv MultiTexCoord3i MultiTexCoord3iv MultiTexCoord3s
MultiTexCoord3sv MultiTexCoord4d MultiTexCoord4dv MultiTexCoord4f MultiTexCoord4fv MultiTexCoord4i
MultiTexCoord4iv MultiTexCoord4s MultiTexCoord4sv MultiTexCoordP1ui MultiTexCoordP1uiv MultiTexCoordP2ui
MultiTexCoordP2uiv MultiTexCoordP3ui MultiTexCoordP3uiv MultiTexCoordP4ui MultiTexCoordP4uiv MultiTexEnvf
MultiTexEnvfv MultiTexEnvi MultiTexEnviv MultiTexImage1D MultiTexImage2D MultiTexImage3D MultiTexParameterIiv
MultiTexParameterIuiv MultiTexParameterf MultiTexParameterfv MultiTexParameteri MultiTexParameteriv
MultiTexSubImage1D MultiTexSubImage2D MultiTexSubImage3D NamedProgramLocalParameter4d
NamedProgramLocalParameter4dv NamedProgramLocalParameter4f NamedProgramLocalParameter4fv NamedProgramString
Normal3b Normal3bv Normal3d Normal3dv Normal3f Normal3fv Normal3i Normal3iv Normal3s Normal3sv NormalP3ui
NormalP3uiv Ortho PassThrough PatchParameterfv PatchParameteri PauseTransformFeedback PixelMapfv PixelMapuiv
PixelMapusv PixelTransferf PixelTransferi PixelZoom PointParameterf PointParameterfv PointParameteri
PointParameteriv PointSize PolygonMode PolygonOffset PolygonOffsetClamp PolygonStipple PopAttrib PopMatrix
PopName PrimitiveBoundingBox PrioritizeTextures ProgramEnvParameter4d ProgramEnvParameter4dv
ProgramEnvParameter4f ProgramEnvParameter4fv ProgramEnvParameters4fv ProgramLocalParameter4d
ProgramLocalParameter4dv ProgramLocalParameter4f ProgramLocalParameter4fv ProgramLocalParameters4fv
ProgramString ProgramUniform1d ProgramUniform1dv ProgramUniform1f ProgramUniform1fv ProgramUniform1i
ProgramUniform1i64 ProgramUniform1i64v ProgramUniform1iv ProgramUniform1ui ProgramUniform1ui64
ProgramUniform1ui64v ProgramUniform1uiv ProgramUniform2d ProgramUniform2dv ProgramUniform2f ProgramUniform2fv
ProgramUniform2i ProgramUniform2i64 ProgramUniform2i64v ProgramUniform2iv ProgramUniform2ui
ProgramUniform2ui64 ProgramUniform2ui64v ProgramUniform2uiv ProgramUniform3d ProgramUniform3dv
ProgramUniform3f ProgramUniform3fv ProgramUniform3i ProgramUniform3i64 ProgramUniform3i64v ProgramUniform3iv
ProgramUniform3ui ProgramUniform3ui64 ProgramUniform3ui64v ProgramUniform3uiv ProgramUniform4d
ProgramUniform4dv ProgramUniform4f ProgramUniform4fv ProgramUniform4i ProgramUniform4i64 ProgramUniform4i64v
ProgramUniform4iv ProgramUniform4ui ProgramUniform4ui64 ProgramUniform4ui64v ProgramUniform4uiv
ProgramUniformMatrix2dv ProgramUniformMatrix2fv ProgramUniformMatrix2x3dv ProgramUniformMatrix2x3fv
ProgramUniformMatrix2x4dv ProgramUniformMatrix2x4fv ProgramUniformMatrix3dv ProgramUniformMatrix3fv
ProgramUniformMatrix3x2dv ProgramUniformMatrix3x2fv ProgramUniformMatrix3x4dv ProgramUniformMatrix3x4fv
ProgramUniformMatrix4dv ProgramUniformMatrix4fv ProgramUniformMatrix4x2dv ProgramUniformMatrix4x2fv
ProgramUniformMatrix4x3dv ProgramUniformMatrix4x3fv ProvokingVertex PushAttrib PushMatrix PushName
QueryCounter RasterPos2d RasterPos2dv RasterPos2f RasterPos2fv RasterPos2i RasterPos2iv RasterPos2s
RasterPos2sv RasterPos3d RasterPos3dv RasterPos3f RasterPos3fv RasterPos3i RasterPos3iv RasterPos3s
RasterPos3sv RasterPos4d RasterPos4dv RasterPos4f RasterPos4fv RasterPos4i RasterPos4iv RasterPos4s
RasterPos4sv ReadBuffer Rectdv Rectf Rectfv Recti Rectiv Rects Rectsv ResumeTransformFeedback Rotated Rotatef
SampleCoverage SamplerParameterIiv SamplerParameterIuiv SamplerParameterf SamplerParameterfv SamplerParameteri
SamplerParameteriv Scaled Scalef Scissor ScissorArrayv ScissorIndexed ScissorIndexedv SecondaryColor3b
SecondaryColor3bv SecondaryColor3d SecondaryColor3dv SecondaryColor3f SecondaryColor3fv SecondaryColor3i
SecondaryColor3iv SecondaryColor3s SecondaryColor3sv SecondaryColor3ub SecondaryColor3ubv SecondaryColor3ui
SecondaryColor3uiv SecondaryColor3us SecondaryColor3usv SecondaryColorP3ui SecondaryColorP3uiv ShadeModel
StencilFunc StencilFuncSeparate StencilMask StencilMaskSeparate StencilOp StencilOpSeparate TexCoord1d
TexCoord1dv TexCoord1f TexCoord1fv TexCoord1i TexCoord1iv TexCoord1s TexCoord1sv TexCoord2d TexCoord2dv
TexCoord2f TexCoord2fv TexCoord2i TexCoord2iv TexCoord2s TexCoord2sv TexCoord3d TexCoord3dv TexCoord3f
TexCoord3fv TexCoord3i TexCoord3iv TexCoord3s TexCoord3sv TexCoord4d TexCoord4dv TexCoord4f TexCoord4fv
TexCoord4i TexCoord4iv TexCoord4s TexCoord4sv TexCoordP1ui TexCoordP1uiv TexCoordP2ui TexCoordP2uiv
TexCoordP3ui TexCoordP3uiv TexCoordP4ui TexCoordP4uiv TexEnvf TexEnvfv TexEnvi TexEnviv TexGend TexGendv
TexGenf TexGenfv TexGeni TexGeniv TexImage1D TexImage2D TexImage3D TexParameterIiv TexParameterIuiv
TexParameterf TexParameterfv TexParameteri TexParameteriv TexSubImage1D TexSubImage2D TexSubImage3D
TextureImage1D TextureImage2D TextureImage3D TextureParameterIiv TextureParameterIuiv TextureParameterf
TextureParameterfv TextureParameteri TextureParameteriv TextureSubImage1D TextureSubImage2D TextureSubImage3D
Translated Translatef Uniform1d Uniform1dv Uniform1f Uniform1fv Uniform1i Uniform1i64 Uniform1i64v Uniform1iv
Uniform1ui Uniform1ui64 Uniform1ui64v Uniform1uiv Uniform2d Uniform2dv Uniform2f Uniform2fv Uniform2i
Uniform2i64 Uniform2i64v Uniform2iv Uniform2ui Uniform2ui64 Uniform2ui64v Uniform2uiv Uniform3d Uniform3dv
Uniform3f Uniform3fv Uniform3i Uniform3i64 Uniform3i64v Uniform3iv Uniform3ui Uniform3ui64 Uniform3ui64v
Uniform3uiv Uniform4d Uniform4dv Uniform4f Uniform4fv Uniform4i Uniform4i64 Uniform4i64v Uniform4iv Uniform4ui
Uniform4ui64 Uniform4ui64v Uniform4uiv UniformBlockBinding UniformMatrix2dv UniformMatrix2fv
UniformMatrix2x3dv UniformMatrix2x3fv UniformMatrix2x4dv UniformMatrix2x4fv UniformMatrix3dv UniformMatrix3fv
UniformMatrix3x2dv UniformMatrix3x2fv UniformMatrix3x4dv UniformMatrix3x4fv UniformMatrix4dv UniformMatrix4fv
UniformMatrix4x2dv UniformMatrix4x2fv UniformMatrix4x3dv UniformMatrix4x3fv UniformSubroutinesuiv UseProgram
UseProgramStages Vertex2d Vertex2dv Vertex2f Vertex2fv Vertex2i Vertex2iv Vertex2s Vertex2sv Vertex3d
Vertex3dv Vertex3f Vertex3fv Vertex3i Vertex3iv Vertex3s Vertex3sv Vertex4d Vertex4dv Vertex4f Vertex4fv
Vertex4i Vertex4iv Vertex4s Vertex4sv VertexAttrib1d VertexAttrib1dv VertexAttrib1f VertexAttrib1fv
VertexAttrib1s VertexAttrib1sv VertexAttrib2d VertexAttrib2dv VertexAttrib2f VertexAttrib2fv VertexAttrib2s
VertexAttrib2sv VertexAttrib3d VertexAttrib3dv VertexAttrib3f VertexAttrib3fv VertexAttrib3s VertexAttrib3sv
VertexAttrib4Nbv VertexAttrib4Niv VertexAttrib4Nsv VertexAttrib4Nub VertexAttrib4Nubv VertexAttrib4Nuiv
VertexAttrib4Nusv VertexAttrib4bv VertexAttrib4d VertexAttrib4dv VertexAttrib4f VertexAttrib4fv
VertexAttrib4iv VertexAttrib4s VertexAttrib4sv VertexAttrib4ubv VertexAttrib4uiv VertexAttrib4usv
VertexAttribDivisor VertexAttribI1i VertexAttribI1iv VertexAttribI1ui VertexAttribI1uiv VertexAttribI2i
VertexAttribI2iv VertexAttribI2ui VertexAttribI2uiv VertexAttribI3i VertexAttribI3iv VertexAttribI3ui
VertexAttribI3uiv VertexAttribI4bv VertexAttribI4i VertexAttribI4iv VertexAttribI4sv VertexAttribI4ubv
VertexAttribI4ui VertexAttribI4uiv VertexAttribI4usv VertexAttribL1d VertexAttribL1dv VertexAttribL1ui64
VertexAttribL1ui64v VertexAttribL2d VertexAttribL2dv VertexAttribL3d VertexAttribL3dv VertexAttribL4d
VertexAttribL4dv VertexAttribP1ui VertexAttribP1uiv VertexAttribP2ui VertexAttribP2uiv VertexAttribP3ui
VertexAttribP3uiv VertexAttribP4ui VertexAttribP4uiv VertexP2ui VertexP2uiv VertexP3ui VertexP3uiv VertexP4ui
VertexP4uiv Viewport ViewportArrayv ViewportIndexedf ViewportIndexedfv WaitSync WindowPos2d WindowPos2dv
WindowPos2f WindowPos2fv WindowPos2i WindowPos2iv WindowPos2s WindowPos2sv WindowPos3d WindowPos3dv
WindowPos3f WindowPos3fv WindowPos3i WindowPos3iv WindowPos3s WindowPos3sv WindowRectangles
"""

#: the entry points that are compiled into a list instead of executed
COMPILED = frozenset("gl" + n for n in _COMPILED_NAMES.split())

_PROXY_TARGETS = {E.GL_PROXY_TEXTURE_1D, E.GL_PROXY_TEXTURE_2D, E.GL_PROXY_TEXTURE_3D,
                  E.GL_PROXY_TEXTURE_CUBE_MAP, E.GL_PROXY_TEXTURE_RECTANGLE, E.GL_PROXY_TEXTURE_1D_ARRAY,
                  E.GL_PROXY_TEXTURE_2D_ARRAY, E.GL_PROXY_TEXTURE_CUBE_MAP_ARRAY}


class DisplayList:
    """A compiled list: the operations to replay, in order."""

    def __init__(self, name: int):
        self.name = name
        self.ops: list = []


class ListState:
    """The context's display-list state (``ctx.lists``)."""

    def __init__(self):
        self.table = NameTable()
        #: the list being compiled (None outside glNewList/glEndList) and its mode
        self.current: DisplayList | None = None
        self.mode = 0
        #: glListBase
        self.base = 0
        #: nesting depth of lists called from lists (Mesa's ListState.CallDepth)
        self.depth = 0
        #: > 0 while glCallList replays a list: its vertices draw indexed (pipeline/draw.py)
        self.replaying = 0
        #: COMPILE_AND_EXECUTE: vertex commands compiled but not yet executed (vbo_save runs
        #: them when the vertex list is flushed: at the next other command or glEndList)
        self.pending: list = []


# --------------------------------------------------------------------------
# operations a list replays

class _Call:
    """Replay one entry point with the arguments it was compiled with."""

    def __init__(self, fn, args):
        self.fn, self.args = fn, args

    def run(self, ctx):
        self.fn(*self.args)


class _Error:
    """A compile-time error, raised when the list runs (OPCODE_ERROR)."""

    def __init__(self, code, message):
        self.code, self.message = code, message

    def run(self, ctx):
        ctx.record_error(self.code, self.message)


class _WithUnpack(_Call):
    """A pixel upload replayed with the pixel-store (unpack) state of compile time."""

    def __init__(self, fn, args, unpack):
        super().__init__(fn, args)
        self.unpack = unpack

    def run(self, ctx):
        saved = ctx.unpack
        ctx.unpack = copy.deepcopy(self.unpack)
        try:
            self.fn(*self.args)
        finally:
            ctx.unpack = saved


class _CallList:
    """glCallList compiled in a list: runs while the depth is below GL_MAX_LIST_NESTING."""

    def __init__(self, name):
        self.name = name

    def run(self, ctx):
        ls = ctx.lists
        if ls.depth < MAX_LIST_NESTING:
            ls.depth += 1
            try:
                execute(ctx, self.name)
            finally:
                ls.depth -= 1


class _CallLists:
    """glCallLists compiled in a list (the names copied at compile time; glListBase of run time)."""

    def __init__(self, n, type_, data):
        self.n, self.type, self.data = n, type_, data

    def run(self, ctx):
        ls = ctx.lists
        if ls.depth < MAX_LIST_NESTING:
            ls.depth += 1
            try:
                _call_lists(ctx, self.n, self.type, self.data)
            finally:
                ls.depth -= 1


class _Vertices:
    """A draw compiled from the arrays: the vertices as vbo_save stores them (glColor's conversions).

    Only the enabled arrays' attributes are stored (``col`` None, ``units``
    without a unit: the vertex list lacks that attribute and the draw uses
    the current value when the list runs).
    """

    def __init__(self, mode, pos, col, units, extras):
        self.mode, self.pos, self.col, self.units, self.extras = mode, pos, col, units, extras

    def run(self, ctx):
        from ..pipeline.draw import draw_arrays
        from ..pipeline.validate import update_state
        from .array_calls import feed_extras

        if ctx.ff.inside_begin_end:
            ctx.record_error(E.GL_INVALID_OPERATION, "glCallList: draw inside glBegin/glEnd")
            return
        update_state(ctx)
        if self.pos is None or self.pos.shape[0] == 0:
            return
        n = self.pos.shape[0]
        col = self.col if self.col is not None else np.tile(ctx.ff.color, (n, 1)).astype(np.float32)
        tc = np.tile(ctx.ff.texcoord[None, :, :], (n, 1, 1)).astype(np.float32)
        for unit, values in self.units.items():
            tc[:, unit] = values
        # save_DrawArrays opens the vertex list with no_current_update: the current
        # attributes stay as they were (measured: GL_CURRENT_COLOR unchanged)
        normals = feed_extras(ctx, {k: v.copy() for k, v in self.extras.items()})
        draw_arrays(ctx, self.mode, self.pos, col, tc, normals=normals)


class _ArrayElement:
    """glArrayElement compiled: the attribute values read at compile time."""

    def __init__(self, values):
        self.values = values

    def run(self, ctx):
        from .array_calls import apply_array_element

        apply_array_element(ctx, self.values)


def execute(ctx, name: int) -> None:
    """Run list ``name`` (nothing if it does not exist), keeping its calls out of the call log."""
    dl = ctx.lists.table.get(int(name)) if int(name) else None
    if dl is None:
        return
    saved = ctx.call_log
    ctx.call_log = []
    ctx.lists.replaying += 1
    try:
        for run in _vertex_runs(dl.ops):
            if len(run) > 1 or _op_name(run[0]) == "glBegin":
                # a vertex list (vbo_save node): one that begins primitives is skipped whole, with
                # GL_INVALID_OPERATION, when the list is called between glBegin and glEnd (measured)
                if ctx.ff.inside_begin_end and any(_op_name(op) == "glBegin" for op in run):
                    ctx.record_error(E.GL_INVALID_OPERATION, "glCallList: draw operation inside glBegin/End")
                    continue
            for op in run:
                op.run(ctx)
    finally:
        ctx.call_log = saved
        ctx.lists.replaying -= 1


def _op_name(op) -> str:
    fn = getattr(op, "fn", None)
    return getattr(fn, "gl_name", "") if fn is not None else ""


def _vertex_runs(ops):
    """The ops grouped: each maximal run of immediate-mode vertex commands together, others alone."""
    runs, current = [], []
    for op in ops:
        if isinstance(op, _Call) and _is_vertex_command(_op_name(op)):
            current.append(op)
            continue
        if current:
            runs.append(current)
            current = []
        runs.append([op])
    if current:
        runs.append(current)
    return runs


# --------------------------------------------------------------------------
# compiling

def _compile_draw(ctx, fn, name, args):
    """glDrawArrays / glDrawElements / glDrawRangeElements / glArrayElement at compile time."""
    from . import array_calls as AC
    from ..pipeline.validate import update_state

    if name == "glArrayElement":
        return _ArrayElement(AC.array_element_values(ctx, int(args[0])))
    mode = int(args[0])
    # vbo_save_api.c: _mesa_is_valid_prim_mode (any supported mode, GL_PATCHES included)
    if mode >= 32 or mode > AC.GL_PATCHES:
        return _Error(E.GL_INVALID_ENUM, f"{name}(mode)")
    if name == "glDrawArrays":
        first, count = int(args[1]), int(args[2])
        if count < 0:
            return _Error(E.GL_INVALID_VALUE, "glDrawArrays(count<0)")
        idx = np.arange(first, first + count, dtype=np.int64)
    else:
        if name == "glDrawElements":
            count, type_, indices = int(args[1]), int(args[2]), args[3]
            end_lt_start = False
        else:
            start, end = int(args[1]) & 0xFFFFFFFF, int(args[2]) & 0xFFFFFFFF
            count, type_, indices = int(args[3]), int(args[4]), args[5]
            end_lt_start = end < start
        if count < 0:
            return _Error(E.GL_INVALID_VALUE, f"{name}(count<0)")
        if type_ not in (E.GL_UNSIGNED_BYTE, E.GL_UNSIGNED_SHORT, E.GL_UNSIGNED_INT):
            # save_DrawElementsBaseVertex reports a bad type as GL_INVALID_VALUE ("count<0")
            code = E.GL_INVALID_ENUM if name == "glDrawRangeElements" else E.GL_INVALID_VALUE
            return _Error(code, f"{name}(type)")
        if end_lt_start:
            return _Error(E.GL_INVALID_VALUE, "glDrawRangeElements(end < start)")
        idx = AC.element_indices(ctx, count, type_, indices, name == "glDrawElements", name)
        if idx is None:
            idx = np.zeros(0, np.int64)
    update_state(ctx)  # "Make sure to process any VBO binding changes"
    pos, col, tc = AC.gather(ctx, idx, "immediate", name)
    a = ctx.arrays
    units = {u: tc[:, u].copy() for u, arr in enumerate(a.texcoord) if arr.enabled}
    extras = AC.gather_extras(ctx, idx, "immediate", name)
    return _Vertices(mode, pos, col if a.color.enabled else None, units, extras)


_DRAWS = {"glDrawArrays", "glDrawElements", "glDrawRangeElements", "glArrayElement"}
_UPLOADS = {"glTexImage1D", "glTexImage2D", "glTexImage3D", "glTexSubImage1D", "glTexSubImage2D", "glTexSubImage3D"}


def _compile_op(ctx, fn, name, args):
    """The operation that replays ``name(*args)``; None: executed now, not compiled."""
    if name in _DRAWS:
        return _compile_draw(ctx, fn, name, args)
    if name == "glCallList":
        return _CallList(int(args[0]))
    if name == "glCallLists":
        n, type_, data = _call_lists_args(args)
        return _CallLists(n, type_, data)
    if name in _UPLOADS:
        if int(args[0]) in _PROXY_TARGETS:
            return None
        return _WithUnpack(fn, args, copy.deepcopy(ctx.unpack))
    if name == "glBitmap":  # save_Bitmap: unpacked at compile time, drawn uncached (pipeline/pixelrect.py)
        from ..pipeline.pixelrect import compile_bitmap

        return compile_bitmap(ctx, args)
    if name in ("glDrawPixels", "glPolygonStipple"):
        # save_DrawPixels / save_PolygonStipple: the image unpacked with the compile-time state
        return _WithUnpack(fn, args, copy.deepcopy(ctx.unpack))
    return _Call(fn, args)


def _compile(ctx, name, fn, args):
    ls = ctx.lists
    snap = tuple(_snapshot(a) for a in args)
    ctx.call_log.append((name, snap))
    try:
        op = _compile_op(ctx, fn, name, snap)
    except GLErrorSignal as signal:
        op = _Error(signal.code, f"{name}: {signal.message}")
    except BaseException:
        ctx.call_log.pop()
        raise
    if op is None:
        # executed immediately (proxy uploads): the entry point logs itself
        ctx.call_log.pop()
        return fn(*args)
    ls.current.ops.append(op)
    if ls.mode == E.GL_COMPILE_AND_EXECUTE:
        if _is_vertex_command(name):
            ls.pending.append(op)
        else:
            flush_pending(ctx)
            _run_unlogged(ctx, [op])
    return None


def _is_vertex_command(name: str) -> bool:
    """Commands vbo_save collects into a vertex list (Mesa's beginend set, less glCallList(s)), and draws."""
    from .immediate_calls import allowed_in_begin_end

    if name in _DRAWS:
        return True
    return allowed_in_begin_end(name) and not name.startswith("glCallList")


def _run_unlogged(ctx, ops):
    saved = ctx.call_log
    ctx.call_log = []
    try:
        for op in ops:
            op.run(ctx)
    finally:
        ctx.call_log = saved


def flush_pending(ctx) -> None:
    """Execute the vertex commands COMPILE_AND_EXECUTE has held back (Mesa: at the vertex list's end).

    Measured: between a compiled-and-executed glBegin and the next other command, the context is
    not inside glBegin/glEnd (glGetIntegerv there answers normally).
    """
    ls = ctx.lists
    if ls.pending:
        ops, ls.pending = ls.pending, []
        _run_unlogged(ctx, ops)


def compiling(fn):
    """Wrap a public entry point: between glNewList and glEndList a compiled call goes into the list."""
    name = getattr(fn, "gl_name", None)
    if name is None or name not in COMPILED:
        return fn

    @functools.wraps(fn)
    def maybe_compile(*args):
        ctx = current_context()
        if ctx.lists.current is None:
            return fn(*args)
        return _compile(ctx, name, fn, args)

    maybe_compile.gl_name = name
    return maybe_compile


# --------------------------------------------------------------------------
# entry points

@entry(default=np.uint32(0))
def glGenLists(ctx, range):
    """Reserve ``range`` consecutive list names (each an empty list); 0 for range 0."""
    n = int(range)
    if n < 0:
        raise invalid_value("glGenLists(range < 0)")
    if n == 0:
        return np.uint32(0)
    names = ctx.lists.table.allocate(n)
    for name in names:
        ctx.lists.table.insert(name, DisplayList(name))
    return np.uint32(names[0])


@entry()
def glNewList(ctx, list, mode):
    """Start compiling list ``list`` (GL_COMPILE or GL_COMPILE_AND_EXECUTE)."""
    name, mode = int(list), int(mode)
    if name == 0:
        raise invalid_value("glNewList(list=0)")
    if mode not in (E.GL_COMPILE, E.GL_COMPILE_AND_EXECUTE):
        raise invalid_enum(f"glNewList(mode=0x{mode:04X})")
    if ctx.lists.current is not None:
        raise invalid_operation("glNewList: a list is already being compiled")
    ctx.lists.current = DisplayList(name)
    ctx.lists.mode = mode


@entry()
def glEndList(ctx):
    """Finish the list being compiled; it replaces any list of that name."""
    ls = ctx.lists
    if ls.current is None:
        raise invalid_operation("glEndList: no list is being compiled")
    flush_pending(ctx)
    ls.table.insert(ls.current.name, ls.current)
    ls.current, ls.mode = None, 0


@entry()
def glCallList(ctx, list):
    """Run list ``list`` (0: GL_INVALID_VALUE; an undefined list does nothing)."""
    name = int(list) & 0xFFFFFFFF
    if name == 0:
        raise invalid_value("glCallList(list==0)")
    _top_level(ctx, execute, name)


def _top_level(ctx, run, *args):
    """Run a glCallList / glCallLists issued by the application: it counts as nesting level 1.

    Measured: a list that calls itself runs 64 times (GL_MAX_LIST_NESTING) in all.
    """
    ls = ctx.lists
    if ls.depth >= MAX_LIST_NESTING:
        return
    ls.depth += 1
    try:
        run(ctx, *args)
    finally:
        ls.depth -= 1


_LIST_DTYPES = {E.GL_BYTE: np.int8, E.GL_UNSIGNED_BYTE: np.uint8, E.GL_SHORT: "<i2", E.GL_UNSIGNED_SHORT: "<u2",
                E.GL_INT: "<i4", E.GL_UNSIGNED_INT: "<u4", E.GL_FLOAT: "<f4"}
_LIST_BYTES = {E.GL_2_BYTES: 2, E.GL_3_BYTES: 3, E.GL_4_BYTES: 4}


def _call_lists_args(args):
    """PyOpenGL's glCallLists(lists) (bytes: UNSIGNED_BYTE, else UNSIGNED_INT) or (n, type, lists)."""
    if len(args) == 1:
        lists = args[0]
        if isinstance(lists, (bytes, bytearray)):
            return len(lists), E.GL_UNSIGNED_BYTE, bytes(lists)
        arr = np.ascontiguousarray(np.asarray(lists).reshape(-1), np.uint32)
        return arr.size, E.GL_UNSIGNED_INT, arr.tobytes()
    if len(args) != 3:
        raise TypeError("glCallLists takes (lists) or (n, type, lists)")
    n, type_, lists = int(args[0]), int(args[1]), args[2]
    if lists is None:
        data = None
    elif isinstance(lists, np.ndarray):
        data = np.ascontiguousarray(lists).tobytes()  # the raw bytes, as the C pointer
    elif isinstance(lists, (bytes, bytearray, memoryview)):
        data = bytes(lists)
    else:
        raise TypeError("glCallLists(n, type, lists): lists must be a numpy array or bytes")
    return n, type_, data


def _list_names(n, type_, data, base):
    if type_ in _LIST_BYTES:
        k = _LIST_BYTES[type_]
        raw = np.frombuffer(data, np.uint8, count=n * k).reshape(n, k).astype(np.int64)
        ids = np.zeros(n, np.int64)
        for j in range(k):
            ids = ids * 256 + raw[:, j]
    else:
        dtype = np.dtype(_LIST_DTYPES[type_])
        vals = np.frombuffer(data, dtype, count=n)
        if type_ == E.GL_FLOAT:
            with np.errstate(invalid="ignore"):
                # (int) of a float: truncation; x86 gives INT_MIN for NaN and out-of-range values
                ok = np.isfinite(vals) & (np.abs(vals) < 2.0 ** 31)
                vals = np.where(ok, np.trunc(np.where(ok, vals, 0)), -2.0 ** 31)
        ids = vals.astype(np.int64)
    return [(base + int(i)) & 0xFFFFFFFF for i in ids]


def _call_lists(ctx, n, type_, data):
    if type_ < E.GL_BYTE or type_ > E.GL_4_BYTES:
        ctx.record_error(E.GL_INVALID_ENUM, "glCallLists(type)")
        return
    if n < 0:
        ctx.record_error(E.GL_INVALID_VALUE, "glCallLists(n < 0)")
        return
    if n == 0 or data is None:
        return
    size = _LIST_BYTES.get(type_) or np.dtype(_LIST_DTYPES[type_]).itemsize
    if len(data) < n * size:
        raise ValueError(f"glCallLists: {n} names of type 0x{type_:04X} need {n * size} bytes, got {len(data)}")
    for name in _list_names(n, type_, data, ctx.lists.base):
        execute(ctx, name)


@entry()
def glCallLists(ctx, *args):
    """Run the lists ``glListBase + lists[i]``; ``lists`` of any glCallLists type (2/3/4_BYTES: big-endian)."""
    n, type_, data = _call_lists_args(args)
    _top_level(ctx, _call_lists, n, type_, data)


@entry()
def glListBase(ctx, base):
    """Set the offset glCallLists adds to every name."""
    ctx.lists.base = int(base) & 0xFFFFFFFF


@entry()
def glDeleteLists(ctx, list, range):
    """Delete lists ``list .. list + range - 1`` (unknown names are ignored)."""
    first, n = int(list), int(range)
    if n < 0:
        raise invalid_value("glDeleteLists(range < 0)")
    for name in np.arange(first, first + n, dtype=np.int64):
        ctx.lists.table.remove(int(name) & 0xFFFFFFFF)


@entry(default=np.uint8(0))
def glIsList(ctx, list):
    """GL_TRUE for a list created by glGenLists or glEndList and not deleted."""
    name = int(list)
    return np.uint8(name != 0 and ctx.lists.table.get(name) is not None)


def _register_queries():
    from . import queries

    queries.register(E.GL_MAX_LIST_NESTING, lambda ctx: [MAX_LIST_NESTING])
    # a GLuint; glGetIntegerv gives its bits as a GLint (values >= 2^31 read negative)
    queries.register(E.GL_LIST_BASE, lambda ctx: [ctx.lists.base - (1 << 32) if ctx.lists.base >= 1 << 31
                                                  else ctx.lists.base])
    queries.register(E.GL_LIST_INDEX, lambda ctx: [ctx.lists.current.name if ctx.lists.current else 0])
    queries.register(E.GL_LIST_MODE, lambda ctx: [ctx.lists.mode])


_register_queries()
