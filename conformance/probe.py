"""A GLSL probe of llvmpipe's texture sampler (the reference for pygl_soft.soft.sampler).

The sampler is isolated from the rasteriser: the coordinates (and LODs) are
packed into an RGBA32F texture that a fragment shader reads with
``texelFetch`` at its own pixel, so the sampler receives exactly the float32
values given here; the sampled value is written to an RGBA32F colour
attachment and read back bit for bit (see
/work/shared/reference/llvmpipe-texturing.md, "Measuring the reference").

The probe draws on an llvmpipe context of its own, made current for each
probe and the process's ``pygl_soft.reference.open_mesa()`` context made
current again afterwards: GL state that other code leaves on the shared
context (measured: tests/test_pipeline_state.py's state sweep then made 146
probe cases of tests/test_sampler_probe.py fail) cannot reach it. moderngl
is attached to it (``moderngl.create_context()`` without ``standalone``) for
the shader and framebuffer plumbing, while the sampler state moderngl does
not expose is set with PyOpenGL on the texture's ``.glo`` name.
"""
from __future__ import annotations

import numpy as np

__all__ = ["probe_2d", "probe_tex", "probe_glsl", "GL_ENUMS"]

#: Names accepted in ``sampler_state`` values, mapped to GL enums.
GL_ENUMS = {
    "NEAREST": 0x2600,
    "LINEAR": 0x2601,
    "NEAREST_MIPMAP_NEAREST": 0x2700,
    "LINEAR_MIPMAP_NEAREST": 0x2701,
    "NEAREST_MIPMAP_LINEAR": 0x2702,
    "LINEAR_MIPMAP_LINEAR": 0x2703,
    "REPEAT": 0x2901,
    "CLAMP": 0x2900,
    "CLAMP_TO_EDGE": 0x812F,
    "CLAMP_TO_BORDER": 0x812D,
    "MIRRORED_REPEAT": 0x8370,
}

_WIDTH = 256  # framebuffer width in texels; rows as needed

_VS = """
#version 330
in vec2 pos;
void main() { gl_Position = vec4(pos, 0.0, 1.0); }
"""

_FS = """
#version 330
uniform sampler2D tex;
uniform sampler2D coords;   // RGBA32F: (s, t, lod, unused)
out vec4 color;
void main() {
    vec4 c = texelFetch(coords, ivec2(gl_FragCoord.xy), 0);
    color = %s;
}
"""

_state = {}


def _context():
    """The probe's own llvmpipe context, made current, its moderngl attachment and programs.

    :func:`back_to_main` makes the process's context current again (the
    probes do it when they finish).
    """
    from pygl_soft.reference import open_mesa
    from pygl_soft.reference.egl import EGLContext

    gl = open_mesa()  # PyOpenGL loaded, the process's context made
    if "egl" not in _state:
        _state["egl"] = EGLContext()
    _state["egl"].make_current()
    if "ctx" not in _state:
        import moderngl

        # create_context() without standalone attaches to the current context
        # through moderngl's default-context slot (only while that slot is
        # empty: later calls go through glcontext's GLX detection, which
        # fails on a surfaceless EGL context), so the slot is emptied first.
        moderngl._store.default_context = None
        ctx = moderngl.create_context()
        quad = np.array([-1, -1, 1, -1, -1, 1, 1, 1], "f4")
        progs = {
            "lod": ctx.program(vertex_shader=_VS, fragment_shader=_FS % "textureLod(tex, c.xy, c.z)"),
            "implicit": ctx.program(vertex_shader=_VS, fragment_shader=_FS % "texture(tex, c.xy)"),
        }
        vbo = ctx.buffer(quad.tobytes())
        vaos = {k: ctx.vertex_array(p, [(vbo, "2f", "pos")]) for k, p in progs.items()}
        for p in progs.values():
            p["tex"].value = 0
            p["coords"].value = 1
        _state.update(ctx=ctx, progs=progs, vaos=vaos, vbo=vbo)
    return gl, _state["ctx"], _state["vaos"]


def _save_state(gl):
    """Bindings the probe disturbs, so tests sharing the context see no change."""
    g = lambda e: int(gl.glGetIntegerv(e))  # noqa: E731
    unit = g(gl.GL_ACTIVE_TEXTURE)
    binds = []
    for u in (0, 1):
        gl.glActiveTexture(gl.GL_TEXTURE0 + u)
        binds.append(g(gl.GL_TEXTURE_BINDING_2D))
    gl.glActiveTexture(unit)
    return dict(unit=unit, binds=binds, draw=g(gl.GL_DRAW_FRAMEBUFFER_BINDING),
                read=g(gl.GL_READ_FRAMEBUFFER_BINDING), program=g(gl.GL_CURRENT_PROGRAM),
                vao=g(gl.GL_VERTEX_ARRAY_BINDING), align=g(gl.GL_UNPACK_ALIGNMENT),
                viewport=[int(v) for v in gl.glGetIntegerv(gl.GL_VIEWPORT)])


def _restore_state(gl, s):
    for u, name in enumerate(s["binds"]):
        gl.glActiveTexture(gl.GL_TEXTURE0 + u)
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glActiveTexture(s["unit"])
    gl.glBindFramebuffer(gl.GL_DRAW_FRAMEBUFFER, s["draw"])
    gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, s["read"])
    gl.glUseProgram(s["program"])
    gl.glBindVertexArray(s["vao"])
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, s["align"])
    gl.glViewport(*s["viewport"])
    back_to_main()


def back_to_main() -> None:
    """Make the process's llvmpipe context (``open_mesa()``'s) current again after a probe."""
    from pygl_soft import reference

    egl = reference._state.get("egl")
    if egl is not None:
        egl.make_current()


def _gl_value(v):
    return GL_ENUMS[v] if isinstance(v, str) else v


def probe_2d(texture_rgba8, sampler_state: dict, coords: np.ndarray, lod=None, mode: str = "lod") -> np.ndarray:
    """Sample a 2D RGBA8 texture on llvmpipe at the given coordinates.

    Parameters
    ----------
    texture_rgba8 : numpy.ndarray or list of numpy.ndarray
        (H, W, 4) uint8 image, or a list of mip levels (level 0 first); row 0
        is the first row in memory (t = 0). Levels are uploaded as given
        (``glTexImage2D`` per level), so an incomplete chain is the caller's
        business (set ``max_level`` to match).
    sampler_state : dict
        Any of ``min_filter``, ``mag_filter``, ``wrap_s``, ``wrap_t``
        (GL enum ints or the names in :data:`GL_ENUMS`), ``border_color``
        (4 floats), ``min_lod``, ``max_lod``, ``lod_bias``, ``base_level``,
        ``max_level``. Unset entries keep GL's defaults, except
        ``max_level`` which defaults to ``len(levels) - 1``.
    coords : numpy.ndarray
        (N, 2) float32 texture coordinates (s, t).
    lod : numpy.ndarray, optional
        (N,) float32 explicit LODs for ``mode='lod'`` (zero when omitted).
    mode : {'lod', 'implicit'}
        ``textureLod(tex, st, lod)`` or ``texture(tex, st)``. For
        ``'implicit'`` the LOD comes from the probe's own pixel layout:
        sample ``i`` is pixel ``(i % 256, i // 256)`` and each 2x2 quad's
        coordinate differences give its LOD; pass whole rows of quads (N a
        multiple of 512), as padding lanes copy other samples.

    Returns
    -------
    numpy.ndarray
        (N, 4) float32, llvmpipe's sampled values bit for bit.
    """
    gl, ctx, vaos = _context()
    levels = [texture_rgba8] if isinstance(texture_rgba8, np.ndarray) else list(texture_rgba8)
    coords = np.asarray(coords, np.float32).reshape(-1, 2)
    n = len(coords)
    # An even number of rows, and padding lanes copied from the first lane of
    # their SIMD vector: llvmpipe decides some paths per 8-lane vector (4x2
    # pixels, see pygl_soft.soft.sampler.fragment_groups) and counts every lane,
    # even those outside the framebuffer or the sample list, so a padding
    # lane must not differ from a real member of its vector.
    rows = max(2, -(-n // _WIDTH))
    rows += rows % 2
    packed = np.zeros((rows * _WIDTH, 4), np.float32)
    packed[:n, :2] = coords
    if lod is not None:
        packed[:n, 2] = np.asarray(lod, np.float32).reshape(-1)
    pad = np.arange(n, rows * _WIDTH)
    first = (pad // _WIDTH // 2 * 2) * _WIDTH + (pad % _WIDTH) // 4 * 4
    packed[pad] = packed[np.where(first < n, first, 0)]

    saved = _save_state(gl)
    tex = ctx.texture(levels[0].shape[1::-1], 4, np.ascontiguousarray(levels[0], np.uint8).tobytes())
    ctex = ctx.texture((_WIDTH, rows), 4, packed.tobytes(), dtype="f4")
    out = ctx.texture((_WIDTH, rows), 4, dtype="f4")
    fbo = ctx.framebuffer(color_attachments=[out])
    try:
        gl.glBindTexture(gl.GL_TEXTURE_2D, ctex.glo)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex.glo)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        for i, lv in enumerate(levels[1:], 1):
            lv = np.ascontiguousarray(lv, np.uint8)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, i, gl.GL_RGBA8, lv.shape[1], lv.shape[0], 0,
                            gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, lv)
        st = dict(sampler_state)
        st.setdefault("max_level", len(levels) - 1)
        T = gl.GL_TEXTURE_2D
        iparams = {"min_filter": gl.GL_TEXTURE_MIN_FILTER, "mag_filter": gl.GL_TEXTURE_MAG_FILTER,
                   "wrap_s": gl.GL_TEXTURE_WRAP_S, "wrap_t": gl.GL_TEXTURE_WRAP_T,
                   "base_level": gl.GL_TEXTURE_BASE_LEVEL, "max_level": gl.GL_TEXTURE_MAX_LEVEL}
        fparams = {"min_lod": gl.GL_TEXTURE_MIN_LOD, "max_lod": gl.GL_TEXTURE_MAX_LOD,
                   "lod_bias": gl.GL_TEXTURE_LOD_BIAS}
        for key, value in st.items():
            if key in iparams:
                gl.glTexParameteri(T, iparams[key], _gl_value(value))
            elif key in fparams:
                gl.glTexParameterf(T, fparams[key], float(value))
            elif key == "border_color":
                gl.glTexParameterfv(T, gl.GL_TEXTURE_BORDER_COLOR, np.asarray(value, np.float32))
            else:
                raise KeyError(f"probe_2d: unknown sampler_state entry {key!r}")
        err = gl.glGetError()
        if err:
            raise RuntimeError(f"probe_2d: GL error 0x{err:04X} while setting up the texture")
        tex.use(0)
        ctex.use(1)
        fbo.use()
        ctx.viewport = (0, 0, _WIDTH, rows)
        vaos[mode].render(mode=5)  # TRIANGLE_STRIP
        result = np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(-1, 4)
    finally:
        fbo.release()
        out.release()
        ctex.release()
        tex.release()
        _restore_state(gl, saved)
    return result[:n].copy()


# ---------------------------------------------------------------- any target / format / call
#: sampler type, coordinate swizzle of the (s, t, r, lod) texel, texture binding enum
_TARGETS = {
    "1D": ("sampler1D", "c.x", 0x0DE0, 0x8068),
    "2D": ("sampler2D", "c.xy", 0x0DE1, 0x8069),
    "3D": ("sampler3D", "c.xyz", 0x806F, 0x806A),
    "1D_ARRAY": ("sampler1DArray", "c.xy", 0x8C18, 0x8C1C),
    "2D_ARRAY": ("sampler2DArray", "c.xyz", 0x8C1A, 0x8C1D),
    "RECT": ("sampler2DRect", "c.xy", 0x84F5, 0x84F6),
    "CUBE": ("samplerCube", "c.xyz", 0x8513, 0x8514),
    "CUBE_ARRAY": ("samplerCubeArray", "c", 0x9009, 0x900A),
}

_FS_ANY = """
#version 400
uniform %(stype)s tex;
uniform sampler2D in0;   // RGBA32F inputs, one texel per sample
uniform sampler2D in1;
uniform sampler2D in2;
uniform sampler2D in3;
out %(otype)s color;
void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 c = texelFetch(in0, p, 0);
    vec4 c0 = c;
    vec4 c1 = texelFetch(in1, p, 0);
    vec4 c2 = texelFetch(in2, p, 0);
    vec4 c3 = texelFetch(in3, p, 0);
    color = %(expr)s;
}
"""

#: sampler_state keys set with glTexParameteri / glTexParameterf
_IPARAMS = {"min_filter": 0x2801, "mag_filter": 0x2800, "wrap_s": 0x2802, "wrap_t": 0x2803,
            "wrap_r": 0x8072, "base_level": 0x813C, "max_level": 0x813D,
            "compare_mode": 0x884C, "compare_func": 0x884D, "depth_mode": 0x884B,
            "depth_stencil_mode": 0x90EA,
            "cube_map_seamless": 0x884F, "srgb_decode": 0x8A48}  # per texture (AMD/ARB_seamless_cubemap_per_texture)
_FPARAMS = {"min_lod": 0x813A, "max_lod": 0x813B, "lod_bias": 0x8501, "max_anisotropy": 0x84FE}
_GL_ENUMS_MORE = {"COMPARE_REF_TO_TEXTURE": 0x884E, "NONE": 0, "LEQUAL": 0x0203, "GEQUAL": 0x0206,
                  "LESS": 0x0201, "GREATER": 0x0204, "EQUAL": 0x0202, "NOTEQUAL": 0x0205,
                  "ALWAYS": 0x0207, "NEVER": 0x0200, "LUMINANCE": 0x1909, "INTENSITY": 0x8049,
                  "ALPHA": 0x1906, "RED": 0x1903, "MIRROR_CLAMP_TO_EDGE": 0x8743,
                  "DECODE_EXT": 0x8A49, "SKIP_DECODE_EXT": 0x8A4A}
GL_ENUMS.update(_GL_ENUMS_MORE)


def _program(ctx, stype, expr, otype):
    key = ("glsl", stype, expr, otype)
    if key not in _state:
        prog = ctx.program(vertex_shader=_VS, fragment_shader=_FS_ANY % dict(stype=stype, expr=expr, otype=otype))
        for name, unit in (("tex", 0), ("in0", 1), ("in1", 2), ("in2", 3), ("in3", 4)):
            if name in prog:
                prog[name].value = unit
        _state[key] = ctx.vertex_array(prog, [(_state["vbo"], "2f", "pos")])
    return _state[key]


#: packed client types PyOpenGL's image wrappers lack (KeyError in glTexImage*):
#: their data are 32-bit words, uploaded as GL_UNSIGNED_INT arrays
_PACKED_UINT_TYPES = (0x84FA, 0x8DAD, 0x8C3B, 0x8C3E)  # 24_8, 32F_24_8_REV, 10F_11F_11F_REV, 5_9_9_9_REV


def _upload(gl, T, target, levels, internalformat, format, type):
    import OpenGL.images as images

    for t in _PACKED_UINT_TYPES:
        images.TYPE_TO_ARRAYTYPE.setdefault(t, 0x1405)
    for i, lv in enumerate(levels):
        lv = np.ascontiguousarray(lv)
        if target == "1D":
            gl.glTexImage1D(T, i, internalformat, lv.shape[0], 0, format, type, lv)
        elif target in ("2D", "RECT", "1D_ARRAY"):
            gl.glTexImage2D(T, i, internalformat, lv.shape[1], lv.shape[0], 0, format, type, lv)
        elif target == "CUBE":
            for f in range(6):
                gl.glTexImage2D(0x8515 + f, i, internalformat, lv.shape[2], lv.shape[1], 0,
                                format, type, np.ascontiguousarray(lv[f]))
        else:  # 3D, 2D_ARRAY, CUBE_ARRAY (depth = 6 x layers)
            gl.glTexImage3D(T, i, internalformat, lv.shape[2], lv.shape[1], lv.shape[0], 0,
                            format, type, lv)


def probe_glsl(levels, sampler_state: dict, inputs, expr: str, *, target: str = "2D",
               sampler_type: str | None = None, internalformat: int = 0x8058, format: int = 0x1908,
               type: int = 0x1401, out: str = "vec4", seamless: bool = False,
               unit_lod_bias: float = 0.0, timing: bool = False):
    """Evaluate one GLSL expression per sample on llvmpipe, with a texture bound as ``tex``.

    The general probe: :func:`probe_tex` and the feature tests (shadow
    samplers, ``texelFetch``, ``textureGrad``, offsets, bias, sizes) are
    calls of it with their own ``expr``.

    Parameters
    ----------
    levels : list of numpy.ndarray
        Client data per mip level (see :func:`probe_tex` for the shapes).
    sampler_state : dict
        Texture parameters: the keys of :func:`probe_tex` plus
        ``compare_mode``, ``compare_func``, ``depth_mode``
        (DEPTH_TEXTURE_MODE), ``depth_stencil_mode`` and ``max_anisotropy``.
    inputs : list of numpy.ndarray
        Up to four (N, 4) float32 arrays; sample ``i`` sees row ``i`` of
        ``inputs[k]`` as the GLSL ``vec4 c<k>`` (``c`` is ``c0``).
    expr : str
        A GLSL expression of type ``out``, e.g. ``"texture(tex, c.xy, c.w)"``
        or ``"vec4(textureSize(tex, 0), 0, 0)"``.
    target : str
        A key of the target table (1D, 2D, 3D, 1D_ARRAY, 2D_ARRAY, RECT, CUBE, CUBE_ARRAY).
    sampler_type : str, optional
        GLSL sampler type (default: the target's float sampler), e.g.
        ``"sampler2DShadow"`` or ``"isampler2D"``.
    out : {'vec4', 'ivec4', 'uvec4'}
        The render target: RGBA32F, RGBA32I or RGBA32UI.
    seamless : bool
        GL_TEXTURE_CUBE_MAP_SEAMLESS while drawing (restored afterwards).
    unit_lod_bias : float
        The texture unit's bias (``glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS)``).
    timing : bool
        Also return the seconds of one draw + read-back: the quad is drawn
        once untimed first (llvmpipe compiles the shader variant for the
        sampler state at its first draw, and finishes), then drawn and read
        back timed.

    Returns
    -------
    numpy.ndarray
        (N, 4) float32 / int32 / uint32 as llvmpipe returns them; with
        ``timing``, the tuple ``(result, seconds)``.
    """
    gl, ctx, _ = _context()
    stype = sampler_type or _TARGETS[target][0]
    vao = _program(ctx, stype, expr, out)
    _, _, T, binding = _TARGETS[target]
    inputs = [np.asarray(a, np.float32).reshape(len(a), -1) for a in inputs]
    n = len(inputs[0])
    rows = max(2, -(-n // _WIDTH))
    rows += rows % 2
    pad = np.arange(n, rows * _WIDTH)
    # padding lanes copy the first lane of their 4x2 SIMD vector (see probe_2d)
    first = (pad // _WIDTH // 2 * 2) * _WIDTH + (pad % _WIDTH) // 4 * 4
    packs = []
    for a in inputs:
        packed = np.zeros((rows * _WIDTH, 4), np.float32)
        packed[:n, :a.shape[1]] = a
        packed[pad] = packed[np.where(first < n, first, 0)]
        packs.append(packed)

    saved = _save_state(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    saved_target = int(gl.glGetIntegerv(binding))
    was_seamless = bool(gl.glIsEnabled(gl.GL_TEXTURE_CUBE_MAP_SEAMLESS))
    name = int(gl.glGenTextures(1))
    ctexs = [ctx.texture((_WIDTH, rows), 4, p.tobytes(), dtype="f4") for p in packs]
    dtype = {"vec4": "f4", "ivec4": "i4", "uvec4": "u4"}[out]
    target_tex = ctx.texture((_WIDTH, rows), 4, dtype=dtype)
    fbo = ctx.framebuffer(color_attachments=[target_tex])
    try:
        for k, ctex in enumerate(ctexs):
            gl.glActiveTexture(gl.GL_TEXTURE1 + k)
            gl.glBindTexture(gl.GL_TEXTURE_2D, ctex.glo)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glBindTexture(T, name)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        _upload(gl, T, target, levels, internalformat, format, type)
        st = dict(sampler_state)
        if levels and target != "RECT":
            st.setdefault("max_level", len(levels) - 1)
        for key, value in st.items():
            if key in _IPARAMS:
                gl.glTexParameteri(T, _IPARAMS[key], _gl_value(value))
            elif key in _FPARAMS:
                gl.glTexParameterf(T, _FPARAMS[key], float(value))
            elif key == "border_color":
                gl.glTexParameterfv(T, gl.GL_TEXTURE_BORDER_COLOR, np.asarray(value, np.float32))
            elif key == "border_color_i":
                gl.glTexParameterIiv(T, gl.GL_TEXTURE_BORDER_COLOR, np.asarray(value, np.int32))
            elif key == "swizzle":
                gl.glTexParameteriv(T, gl.GL_TEXTURE_SWIZZLE_RGBA, np.asarray(value, np.int32))
            else:
                raise KeyError(f"probe_glsl: unknown sampler_state entry {key!r}")
        gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, float(unit_lod_bias))
        err = gl.glGetError()
        if err:
            raise RuntimeError(f"probe_glsl: GL error 0x{err:04X} while setting up the texture")
        fbo.use()
        ctx.viewport = (0, 0, _WIDTH, rows)
        # moderngl enables GL_TEXTURE_CUBE_MAP_SEAMLESS on the shared
        # context; the GL default (and pygl_soft's model) is off
        (gl.glEnable if seamless else gl.glDisable)(gl.GL_TEXTURE_CUBE_MAP_SEAMLESS)
        if timing:  # warm-up draw: shader variant compiled, pipeline idle
            import time

            vao.render(mode=5)
            ctx.finish()
            t0 = time.perf_counter()
        vao.render(mode=5)  # TRIANGLE_STRIP
        result = np.frombuffer(fbo.read(components=4, dtype=dtype), dtype).reshape(-1, 4)
        if timing:
            seconds = time.perf_counter() - t0
    finally:
        (gl.glEnable if was_seamless else gl.glDisable)(gl.GL_TEXTURE_CUBE_MAP_SEAMLESS)
        gl.glTexEnvf(gl.GL_TEXTURE_FILTER_CONTROL, gl.GL_TEXTURE_LOD_BIAS, 0.0)
        fbo.release()
        target_tex.release()
        for ctex in ctexs:
            ctex.release()
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glBindTexture(T, saved_target)
        gl.glDeleteTextures([name])
        _restore_state(gl, saved)
    if timing:
        return result[:n].copy(), seconds
    return result[:n].copy()


def probe_tex(levels, sampler_state: dict, coords: np.ndarray, lod=None, *, target: str = "2D",
              internalformat: int = 0x8058, format: int = 0x1908, type: int = 0x1401,
              mode: str = "lod", seamless: bool = False) -> np.ndarray:
    """Sample a texture of any format and target with ``textureLod`` / ``texture`` on llvmpipe.

    Parameters
    ----------
    levels : list of numpy.ndarray
        Client data per mip level, uploaded with ``glTexImage{1,2,3}D(level,
        internalformat, ..., format, type, data)``; shape ``(W, C)`` for 1D,
        ``(H, W, C)`` for 2D / RECT / 1D_ARRAY (H = layers), ``(D, H, W, C)``
        for 3D / 2D_ARRAY, and ``(6, S, S, C)`` for CUBE (faces +X, -X, +Y,
        -Y, +Z, -Z); ``C`` is dropped for packed types (one word per
        texel). The dtype must match ``type``. An empty list gives a texture
        with no image (incomplete).
    sampler_state : dict
        As :func:`probe_2d`, plus the keys of :func:`probe_glsl`.
    coords : numpy.ndarray
        (N, k) float32, k = 1, 2 or 3 coordinates.
    lod : numpy.ndarray, optional
        (N,) explicit LODs (``textureLod``; RECT always uses ``texture``).
    target : str
    mode : {'lod', 'implicit'}
    seamless : bool

    Returns
    -------
    numpy.ndarray
        (N, 4) float32 as llvmpipe returns them.
    """
    coords = np.asarray(coords, np.float32)
    coords = coords.reshape(len(coords), -1)
    packed = np.zeros((len(coords), 4), np.float32)
    packed[:, :coords.shape[1]] = coords
    if lod is not None:
        packed[:, 3] = np.asarray(lod, np.float32).reshape(-1)
    cs = _TARGETS[target][1]
    expr = f"texture(tex, {cs})" if target == "RECT" or mode == "implicit" else f"textureLod(tex, {cs}, c.w)"
    return probe_glsl(levels, sampler_state, [packed], expr, target=target, internalformat=internalformat,
                      format=format, type=type, seamless=seamless)
