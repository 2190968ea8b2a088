"""Fixed-function texture environments (GL_TEXTURE_ENV_MODE), as Mesa's generated shader computes them.

Mesa turns each legacy mode into a combiner per texture base format
(``calculate_derived_texenv``, ``main/texstate.c``); the combiner ops are
float32, each operation rounded (``ff_fragment_shader.cpp``; the shared
notes measured 16 modes x 4,194,304 samples, 100%). With ``t`` the
texel, ``p`` the previous unit's colour (the primary colour for unit 0)
and ``C`` GL_TEXTURE_ENV_COLOR:

=========  ===========================  ==================================
mode       rgb                          alpha
=========  ===========================  ==================================
REPLACE    t  (ALPHA: p)                ta  (L, RGB-like: pa)
MODULATE   t*p  (ALPHA: p)              ta*pa  (L, RGB-like: pa)
DECAL      RGBA: t*ta + p*(1 - ta);     pa
           RGB-like: t; others: p
BLEND      C*t + p*(1 - t) (ALPHA: p)   ta*pa (L, RGB-like: pa;
                                        INTENSITY: Ca*ta + pa*(1 - ta))
ADD        sat(t + p)  (ALPHA: p)       ta*pa (L, RGB-like: pa;
                                        INTENSITY: sat(ta + pa))
=========  ===========================  ==================================

"RGB-like" is RGB, RG, RED and LUMINANCE; "others" in DECAL are ALPHA,
LUMINANCE, LUMINANCE_ALPHA and INTENSITY.

GL_COMBINE (:func:`apply_combine`) follows ``emit_texenv`` /
``emit_combine`` of ``ff_fragment_shader.cpp``: every source is a vec4
(TEXTUREn of a unit without a complete texture is 0, PREVIOUS of unit 0 the
primary colour, CONSTANT this unit's GL_TEXTURE_ENV_COLOR); operands
``1 - x`` and ``x.a``; the RGB and the alpha combination each computed in
float32 with every operation rounded:

=====================  =================================================
REPLACE                s0
MODULATE               s0*s1
ADD                    sat(s0 + s1)
ADD_SIGNED             sat(s1 + (s0 - 0.5))  (reassociated by the compiler,
                       unless CSE shares a sum: :func:`plan_folds`)
INTERPOLATE            s0*s2 + s1*(1 - s2)
SUBTRACT               sat(s0 - s1)
DOT3_RGB(A)            sat((pz + py) + px), p = (2*s0 - 1)*(2*s1 - 1)
=====================  =================================================

With GL_RGB_SCALE or GL_ALPHA_SCALE above 1 nothing is clamped before the
scale and all four channels are ``sat(v * scale)`` after it. DOT3_RGBA puts
the dot product into alpha too; the _EXT variants ignore the scales
(DOT3_RGB_EXT keeps ALPHA_SCALE for the separate alpha).
"""
from __future__ import annotations

import numpy as np

F32 = np.float32

__all__ = ["apply_env", "apply_combine", "plan_folds", "texture_sources", "Value"]

GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD = 0x2100, 0x2101, 0x0BE2, 0x1E01, 0x0104
GL_ALPHA, GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA = 0x1906, 0x1907, 0x1908, 0x1909, 0x190A
GL_INTENSITY, GL_RED, GL_RG = 0x8049, 0x1903, 0x8227
_RGB_LIKE = (GL_RGB, GL_RG, GL_RED, GL_LUMINANCE)


def _interp(s0, s1, s2):
    """INTERPOLATE: ``s0*s2 + s1*(1 - s2)``, each operation rounded."""
    return ((s0 * s2).astype(F32) + (s1 * (F32(1) - s2).astype(F32)).astype(F32)).astype(F32)


def apply_env(mode: int, t: np.ndarray, p: np.ndarray, env_color=(0.0, 0.0, 0.0, 0.0),
              base_format: int = GL_RGBA) -> np.ndarray:
    """(N, 4) float32 colour after one unit's environment ``mode`` for a texture of ``base_format``."""
    t = np.asarray(t, F32)
    p = np.asarray(p, F32)
    C = np.asarray(env_color, F32)
    out = np.empty((t.shape[0], 4), F32)
    alpha_tex = base_format == GL_ALPHA
    rgb_like = base_format in _RGB_LIKE
    with np.errstate(all="ignore"):
        tr, ta, pr, pa = t[:, :3], t[:, 3], p[:, :3], p[:, 3]
        if mode == GL_REPLACE:
            out[:, :3] = pr if alpha_tex else tr
            out[:, 3] = pa if rgb_like else ta
        elif mode == GL_MODULATE:
            out[:, :3] = pr if alpha_tex else (tr * pr).astype(F32)
            out[:, 3] = pa if rgb_like else (ta * pa).astype(F32)
        elif mode == GL_DECAL:
            if base_format == GL_RGBA:
                out[:, :3] = _interp(tr, pr, ta[:, None])
            else:
                out[:, :3] = tr if base_format in (GL_RGB, GL_RG, GL_RED) else pr
            out[:, 3] = pa
        elif mode == GL_BLEND:
            out[:, :3] = pr if alpha_tex else _interp(C[:3], pr, tr)
            if rgb_like:
                out[:, 3] = pa
            elif base_format == GL_INTENSITY:
                out[:, 3] = _interp(C[3], pa, ta)
            else:
                out[:, 3] = (ta * pa).astype(F32)
        elif mode == GL_ADD:
            out[:, :3] = pr if alpha_tex else np.clip((tr + pr).astype(F32), F32(0), F32(1))
            if rgb_like:
                out[:, 3] = pa
            elif base_format == GL_INTENSITY:
                out[:, 3] = np.clip((ta + pa).astype(F32), F32(0), F32(1))
            else:
                out[:, 3] = (ta * pa).astype(F32)
        else:
            raise NotImplementedError(f"texture environment mode 0x{mode:04X} (GL_COMBINE) is not implemented yet")
    return out


# ----------------------------------------------------------------------------------------------
# GL_COMBINE

GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS = 0x1702, 0x8576, 0x8577, 0x8578
GL_TEXTURE0, GL_ZERO, GL_ONE = 0x84C0, 0x0000, 0x0001
GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA = 0x0300, 0x0301, 0x0302, 0x0303
GL_ADD_SIGNED, GL_INTERPOLATE, GL_SUBTRACT = 0x8574, 0x8575, 0x84E7
GL_DOT3_RGB, GL_DOT3_RGBA, GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT = 0x86AE, 0x86AF, 0x8740, 0x8741
GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI, GL_MODULATE_SUBTRACT_ATI = 0x8744, 0x8745, 0x8746
GL_COMBINE4_NV, GL_COMBINE = 0x8503, 0x8570
_DOT3 = (GL_DOT3_RGB, GL_DOT3_RGBA, GL_DOT3_RGB_EXT, GL_DOT3_RGBA_EXT)
#: modes whose result is clamped when no scale applies (``need_saturate``)
_SATURATED = {GL_ADD, GL_ADD_SIGNED, GL_SUBTRACT, GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI,
              GL_MODULATE_SUBTRACT_ATI} | set(_DOT3)
#: texstate.c: sources read per mode (COMBINE4_NV turns ADD and ADD_SIGNED into four-term sums)
_NUM_ARGS = {GL_REPLACE: 1, GL_MODULATE: 2, GL_ADD: 2, GL_ADD_SIGNED: 2, GL_SUBTRACT: 2, GL_INTERPOLATE: 3,
             GL_MODULATE_ADD_ATI: 3, GL_MODULATE_SIGNED_ADD_ATI: 3, GL_MODULATE_SUBTRACT_ATI: 3,
             **{m: 2 for m in _DOT3}}


def _sat(x):
    return np.clip(x, F32(0), F32(1)).astype(F32)


def texture_sources(comb, unit: int) -> set:
    """Units whose texels the combiner of ``unit`` reads (TEXTURE and TEXTUREn sources)."""
    used = set()
    for srcs, mode in ((comb.source_rgb, comb.mode_rgb), (comb.source_a, comb.mode_a)):
        for src in srcs[:_NUM_ARGS.get(mode, 4)]:
            if src == GL_TEXTURE:
                used.add(unit)
            elif GL_TEXTURE0 <= src < GL_TEXTURE0 + 8:
                used.add(src - GL_TEXTURE0)
    return used


#: what NIR sees of a value (per channel group): a plain value (None), an fmul ("mul"), or
#: ``1 - x`` (("om", x), x the (N, 4) inner value); its constant folding depends on it
LEAF, MUL = None, "mul"


class Value:
    """A vec4 with the expression kinds of its rgb and alpha parts (see :data:`LEAF`)."""

    __slots__ = ("v", "k_rgb", "k_a")

    def __init__(self, v, k_rgb=LEAF, k_a=LEAF):
        self.v, self.k_rgb, self.k_a = v, k_rgb, k_a


def _source(src, unit, n, texels, prev: Value, primary, env_color) -> Value:
    if src == GL_TEXTURE:
        return Value(texels[unit])
    if GL_TEXTURE0 <= src < GL_TEXTURE0 + 8:
        t = texels.get(src - GL_TEXTURE0)
        # load_texture writes only .x of a unit without a texture: the rest is undefined (measured:
        # 0 read directly, (1, 0, 0) through ONE_MINUS_SRC_COLOR); modelled as 0
        return Value(np.zeros((n, 4), F32) if t is None else t)
    if src == GL_CONSTANT:
        return Value(np.broadcast_to(np.asarray(env_color, F32), (n, 4)))
    if src == GL_PRIMARY_COLOR:
        return Value(primary)
    if src == GL_PREVIOUS:
        return prev
    return Value(np.full((n, 4), F32(1 if src == GL_ONE else 0)))


class _Arg:
    """An operand: its value, its expression kind and an identity ``key`` (same key: same SSA value)."""

    __slots__ = ("v", "kind", "key")

    def __init__(self, v, kind=LEAF, key=None):
        self.v, self.kind, self.key = v, kind, key

    @property
    def x(self):
        return self.kind[1] if isinstance(self.kind, tuple) else None


def _operand(val: Value, op) -> _Arg:
    """``emit_combine_source``: the operand; ``1 - (1 - x)`` folds to ``x`` exactly (nir_opt_algebraic)."""
    v = val.v
    if op in (GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR):
        kind = val.k_rgb
    else:
        v = np.repeat(v[:, 3:4], 4, axis=1)
        kind = val.k_a
        if isinstance(kind, tuple):
            kind = ("om", np.repeat(kind[1][:, 3:4], 4, axis=1))
    if op in (GL_SRC_COLOR, GL_SRC_ALPHA):
        return _Arg(v, kind)
    if isinstance(kind, tuple):
        return _Arg(kind[1])
    return _Arg((F32(1) - v).astype(F32), ("om", v))


#: the operand ``1 - x`` is to ``x`` (for identity keys)
_TOGGLE = {GL_SRC_COLOR: GL_ONE_MINUS_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR: GL_SRC_COLOR,
           GL_SRC_ALPHA: GL_ONE_MINUS_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA: GL_SRC_ALPHA}


def _source_id(src, unit, first: bool):
    """Which shader value a source is: TEXTURE is TEXTUREn of its own unit, PREVIOUS of the first unit gl_Color."""
    if src == GL_TEXTURE:
        return ("tex", unit)
    if GL_TEXTURE0 <= src < GL_TEXTURE0 + 8:
        return ("tex", src - GL_TEXTURE0)
    if src == GL_PREVIOUS:
        return "primary" if first else ("prev", unit)
    if src == GL_PRIMARY_COLOR:
        return "primary"
    if src == GL_CONSTANT:
        return ("const", unit)
    return src


def _interpolate(args):
    """``s0*s2 + s1*(1 - s2)``; with a factor common to both products, NIR's ``a*b + a*c -> a*(b + c)``."""
    s0, s1, s2 = args
    om = _one_minus(s2)
    om_key = None if s2.key is None else (s2.key[0], _TOGGLE[s2.key[1]])
    if s0.key is not None and s0.key == s1.key:
        return (s0.v * (s2.v + om).astype(F32)).astype(F32)
    if s2.key is not None and s2.key == s1.key:
        return (s2.v * (s0.v + om).astype(F32)).astype(F32)
    if s0.key is not None and s0.key == om_key:
        return (om * (s2.v + s1.v).astype(F32)).astype(F32)
    return ((s0.v * s2.v).astype(F32) + (s1.v * om).astype(F32)).astype(F32)


def _minus_half(a: _Arg):
    """``a + -0.5`` as NIR leaves it: ``(1 - x) + -0.5`` folds to ``0.5 - x``."""
    if a.x is not None:
        return (F32(0.5) - a.x).astype(F32)
    return (a.v - F32(0.5)).astype(F32)


def _signed_sum(a: _Arg, b: _Arg, fold: int = 2):
    """``(a + b) + -0.5`` after nir_opt_algebraic.

    ``(x + y) + #c`` becomes ``(x + #c) + y`` where y is preferably an fmul
    (the rule for fmuls comes first, and commutative operands are tried in
    order): the constant joins ``a`` unless only ``a`` is an fmul. Those
    rules need both fadds used once (``is_used_once``); the rule for a sum
    of two fmuls (``a*b + c*d`` then ``+ #e``) only the inner one. ``fold``
    (:func:`plan_folds`): 2 both used once, 1 the inner sum used once (the
    outer one shared), 0 the inner sum shared; a sum not reassociated stays
    literal, ``(a + b) + -0.5`` (measured: RGBA32F targets, bit for bit).
    """
    if fold == 0 or (fold == 1 and not (a.kind == MUL and b.kind == MUL)):
        return ((a.v + b.v).astype(F32) - F32(0.5)).astype(F32)
    if a.kind == MUL and b.kind != MUL:
        a, b = b, a
    return (_minus_half(a) + b.v).astype(F32)


#: the signed sums and the unsigned sums they contain: ``(s0 + s1) + -0.5`` holds ADD's ``s0 + s1``
_SIGNED = {GL_ADD_SIGNED: GL_ADD, GL_MODULATE_SIGNED_ADD_ATI: GL_MODULATE_ADD_ATI}


def _n_args(mode, env_mode):
    return 4 if env_mode == GL_COMBINE4_NV and mode in (GL_ADD, GL_ADD_SIGNED) else _NUM_ARGS.get(mode, 0)


def _shifts(comb):
    """(rgb shift, alpha shift) as ``emit_texenv`` applies them (the _EXT dot products ignore some)."""
    if comb.mode_rgb == GL_DOT3_RGB_EXT:
        return 0, comb.shift_a
    if comb.mode_rgb == GL_DOT3_RGBA_EXT:
        return 0, 0
    return comb.shift_rgb, comb.shift_a


def _sum_signature(mode, sources, operands, n, unit, first, rgb: bool):
    """Which scalar sum one group's combiner computes, as NIR's CSE sees it (None: not a shared scalar).

    The sum itself for ADD and MODULATE_ADD_ATI, the inner sum for their
    signed forms. The rgb group is a scalar (smeared to .xyz) only when
    every operand is an alpha operand; commutative operands are compared in
    either order (``nir_instrs_equal``).
    """
    base = _SIGNED.get(mode, mode)
    if base not in (GL_ADD, GL_MODULATE_ADD_ATI):
        return None
    if rgb and any(op in (GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR) for op in operands[:n]):
        return None
    keys = [(_source_id(sources[i], unit, first), operands[i]) for i in range(n)]
    if n == 4:  # COMBINE4_NV: s0*s1 + s2*s3
        terms = sorted((tuple(sorted(keys[:2], key=repr)), tuple(sorted(keys[2:], key=repr))), key=repr)
    elif base == GL_MODULATE_ADD_ATI:  # s0*s2 + s1
        terms = (tuple(sorted((keys[0], keys[2]), key=repr)), keys[1])
    else:
        terms = sorted(keys, key=repr)
    return n, base, tuple(terms)


def _args_match(comb, n) -> bool:
    """``args_match`` of ``ff_fragment_shader.cpp``: the same sources (as enums) and operand polarities."""
    for i in range(n):
        if comb.source_a[i] != comb.source_rgb[i]:
            return False
        if (comb.operand_a[i] == GL_ONE_MINUS_SRC_ALPHA) != (comb.operand_rgb[i] in (GL_ONE_MINUS_SRC_COLOR,
                                                                                  GL_ONE_MINUS_SRC_ALPHA)):
            return False
    return True


def _sum_uses(comb, unit, first, env_mode, live=(True, True)):
    """The scalar sums a combiner's live groups compute: [(group 0 rgb / 1 alpha, signed, signature, consumer)].

    ``consumer`` is what reads the sum (the signed form's outer sum for a
    signed group): ``sat(x)`` or ``x * scale``. ``emit_texenv`` builds one
    combine for both groups when the modes are equal and ``args_match``,
    saturated before the scales when the rgb scale is 1 (every channel then
    reads ``sat(x)``); two combines otherwise, each saturated when unscaled.
    """
    mr, ma = comb.mode_rgb, comb.mode_a
    if mr in (GL_DOT3_RGBA, GL_DOT3_RGBA_EXT):  # no alpha combine (and the rgb one is no sum)
        return []
    shift_rgb, shift_a = _shifts(comb)
    one = mr == ma and _args_match(comb, _n_args(mr, env_mode))
    out = []
    for g, (mode, srcs, ops, shift) in enumerate(((mr, comb.source_rgb, comb.operand_rgb, shift_rgb),
                                                  (ma, comb.source_a, comb.operand_a, shift_a))):
        if not live[g]:
            continue
        sig = _sum_signature(mode, srcs, ops, _n_args(mode, env_mode), unit, first, g == 0)
        if sig is not None:
            consumer = "sat" if (one and shift_rgb == 0) or shift == 0 else ("mul", shift)
            out.append((g, mode in _SIGNED, sig, consumer))
    return out


def _folds_from(mine, uses):
    """(fold_rgb, fold_a) of one unit's signed groups ``mine``, given every live sum use ``uses`` of the shader."""
    inner, outer = {}, {}
    for _, signed, sig, consumer in uses:
        # a signed group uses its inner sum once, through the outer sum (the same node for all of them)
        inner.setdefault(sig, set()).add("outer" if signed else consumer)
        if signed:
            outer.setdefault(sig, set()).add(consumer)
    folds = [2, 2]
    for g, signed, sig, _ in mine:
        if signed:
            folds[g] = 0 if len(inner[sig]) > 1 else (2 if len(outer[sig]) == 1 else 1)
    return tuple(folds)


def _signed_folds(comb, unit, first, env_mode):
    """:func:`plan_folds` for one unit on its own (sums shared with other units not looked at)."""
    mine = _sum_uses(comb, unit, first, env_mode)
    return _folds_from(mine, mine)


#: legacy environments: which channels of the previous colour (rgb, alpha) each output group reads
def _legacy_reads(mode, base):
    alpha_tex, rgb_like = base == GL_ALPHA, base in _RGB_LIKE
    rgb = not ((mode == GL_REPLACE and not alpha_tex) or (mode == GL_DECAL and base in (GL_RGB, GL_RG, GL_RED)))
    a = not (mode == GL_REPLACE and not rgb_like)
    return ((rgb, False), (False, a))


def _combine_reads(comb, env_mode):
    """Which channels of PREVIOUS (rgb, alpha) each group (rgb, alpha) of a combiner reads."""
    reads = []
    dot3a = comb.mode_rgb in (GL_DOT3_RGBA, GL_DOT3_RGBA_EXT)
    for g, (mode, srcs, ops) in enumerate(((comb.mode_rgb, comb.source_rgb, comb.operand_rgb),
                                           (comb.mode_a, comb.source_a, comb.operand_a))):
        if g == 1 and dot3a:  # the dot product is the alpha too
            mode, srcs, ops = comb.mode_rgb, comb.source_rgb, comb.operand_rgb
        n = _n_args(mode, env_mode)
        prev = [ops[i] for i in range(n) if srcs[i] == GL_PREVIOUS]
        reads.append((any(op in (GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR) for op in prev),
                      any(op in (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) for op in prev)))
    return reads


def plan_folds(chain) -> dict:
    """How NIR folds the signed sums of a whole fixed-function fragment shader.

    nir_opt_algebraic moves the -0.5 of ``(s0 + s1) + -0.5`` into the sum
    only when both fadds are used once (:func:`_signed_sum`). After
    ``nir_lower_alu_to_scalar``, ``nir_opt_dce`` and ``nir_opt_cse``, which
    run before it in ``gl_nir_opts``, a sum has two uses when two live
    groups, of one unit or of two, compute the same scalar sum (the rgb
    group is a scalar when all its operands are alpha operands; TEXTURE of
    unit n is TEXTUREn, PREVIOUS of the first unit the primary colour):

    * the same signed sum consumed differently (``x * 4`` and ``sat(x)``):
      the outer sum has two uses;
    * a signed sum whose inner sum is another group's unsigned one (ADD
      against ADD_SIGNED, MODULATE_ADD_ATI against
      MODULATE_SIGNED_ADD_ATI): the inner sum has two uses.

    A group is live when the shader's output depends on it (the last unit;
    an earlier unit's rgb / alpha when the next one reads PREVIOUS's).
    Measured on RGBA32F render targets (``tests/test_pipeline_combine.py``).

    Parameters
    ----------
    chain : list
        The units with a texture, in order: (unit, env mode, Combine or
        None, base format of a legacy environment's texture).

    Returns
    -------
    dict
        unit -> (fold_rgb, fold_a) for :func:`apply_combine`'s ``folds``.
    """
    live = [(True, True)] * len(chain)
    for k in range(len(chain) - 2, -1, -1):
        _, mode, comb, base = chain[k + 1]
        reads = _combine_reads(comb, mode) if mode in (GL_COMBINE, GL_COMBINE4_NV) else _legacy_reads(mode, base)
        nxt = live[k + 1]
        live[k] = (any(nxt[g] and reads[g][0] for g in (0, 1)), any(nxt[g] and reads[g][1] for g in (0, 1)))
    per_unit, uses = {}, []
    for k, (unit, mode, comb, _) in enumerate(chain):
        if mode in (GL_COMBINE, GL_COMBINE4_NV):
            per_unit[unit] = _sum_uses(comb, unit, k == 0, mode, live[k])
            uses += per_unit[unit]
    return {unit: _folds_from(mine, uses) for unit, mine in per_unit.items()}


def _one_minus(a: _Arg):
    """``1 - a``; ``1 - (1 - x)`` folds to ``x`` exactly."""
    return a.x if a.x is not None else (F32(1) - a.v).astype(F32)


def _combine(mode, args, env_mode, fold=2):
    """One combiner function over the operands ``args``: (float32 values, each operation rounded, kind).

    Constant folding as NIR does it on the generated shader (llvmpipe runs
    nir_opt_algebraic, no fused multiply-add): see :func:`_signed_sum`
    (``fold``: whether its signed sum may be reassociated); in INTERPOLATE
    ``1 - s2`` of a ``1 - x`` operand is ``x``.
    """
    s = [a.v for a in args]
    if mode == GL_REPLACE:
        return s[0], args[0].kind
    if env_mode == GL_COMBINE4_NV and mode in (GL_ADD, GL_ADD_SIGNED):
        # NV_texture_env_combine4: s0*s1 + s2*s3 (- 0.5); NIR moves the constant next to the first
        # product: (s0*s1 + -0.5) + s2*s3 (nir_opt_algebraic's fmul-chain reassociation)
        p01, p23 = (s[0] * s[1]).astype(F32), (s[2] * s[3]).astype(F32)
        if mode == GL_ADD_SIGNED:
            if fold == 0:  # two fmuls: the inner sum used once is enough
                return ((p01 + p23).astype(F32) - F32(0.5)).astype(F32), LEAF
            return ((p01 - F32(0.5)).astype(F32) + p23).astype(F32), LEAF
        # a factor common to both products: a*b + a*c -> a*(b + c)
        for i, j in ((0, 2), (0, 3), (1, 2), (1, 3)):
            if args[i].key is not None and args[i].key == args[j].key:
                return (s[i] * (s[1 - i] + s[5 - j]).astype(F32)).astype(F32), LEAF
        return (p01 + p23).astype(F32), LEAF
    if mode == GL_MODULATE:
        return (s[0] * s[1]).astype(F32), MUL
    if mode == GL_ADD:
        return (s[0] + s[1]).astype(F32), LEAF
    if mode == GL_ADD_SIGNED:
        return _signed_sum(args[0], args[1], fold), LEAF
    if mode == GL_INTERPOLATE:
        return _interpolate(args), LEAF
    if mode == GL_SUBTRACT:
        return (s[0] - s[1]).astype(F32), LEAF
    if mode in _DOT3:
        a = ((s[0] * F32(2)).astype(F32) - F32(1)).astype(F32)
        b = ((s[1] * F32(2)).astype(F32) - F32(1)).astype(F32)
        p = (a[:, :3] * b[:, :3]).astype(F32)
        d = ((p[:, 2] + p[:, 1]).astype(F32) + p[:, 0]).astype(F32)
        return np.repeat(d[:, None], 4, axis=1), LEAF
    prod = _Arg((s[0] * s[2]).astype(F32), MUL)
    if mode == GL_MODULATE_ADD_ATI:
        return (prod.v + s[1]).astype(F32), LEAF
    if mode == GL_MODULATE_SIGNED_ADD_ATI:
        return _signed_sum(prod, args[1], fold), LEAF
    if mode == GL_MODULATE_SUBTRACT_ATI:
        return (prod.v - s[1]).astype(F32), LEAF
    raise NotImplementedError(f"combine mode 0x{mode:04X}")


def apply_combine(comb, unit: int, texels: dict, prev, primary: np.ndarray,
                  env_color=(0.0, 0.0, 0.0, 0.0), env_mode: int = 0x8570, first: bool = False,
                  folds=None) -> Value:
    """Unit ``unit``'s GL_COMBINE environment: a :class:`Value` ((N, 4) float32 in ``.v``).

    Parameters
    ----------
    comb : pygl_soft.pipeline.fragstate.Combine
        The unit's combiner state.
    texels : dict
        unit -> (N, 4) float32 texels of every unit with a complete texture.
    prev : Value or ndarray
        The previous unit's colour (the primary colour for the first unit).
    primary : ndarray
        The primary colour, (N, 4) float32.
    first : bool
        Whether this is the first unit with a texture (its PREVIOUS is the primary colour itself).
    folds : tuple, optional
        (fold_rgb, fold_a) from :func:`plan_folds` over the whole unit chain;
        by default this unit's own groups alone decide.
    """
    if not isinstance(prev, Value):
        prev = Value(np.asarray(prev, F32))
    n = prev.v.shape[0]
    mode_rgb, mode_a = comb.mode_rgb, comb.mode_a
    shift_rgb, shift_a = comb.shift_rgb, comb.shift_a
    if mode_rgb == GL_DOT3_RGB_EXT:
        shift_rgb = 0
    elif mode_rgb == GL_DOT3_RGBA_EXT:
        shift_rgb = shift_a = 0

    def args(sources, operands, mode):
        k = _NUM_ARGS[mode] if not (env_mode == GL_COMBINE4_NV and mode in (GL_ADD, GL_ADD_SIGNED)) else 4
        out = []
        for i in range(k):
            a = _operand(_source(sources[i], unit, n, texels, prev, primary, env_color), operands[i])
            if not isinstance(prev.k_rgb, tuple) and not isinstance(prev.k_a, tuple):
                a.key = (_source_id(sources[i], unit, first), operands[i])
            out.append(a)
        return out

    fold_rgb, fold_a = _signed_folds(comb, unit, first, env_mode) if folds is None else folds
    with np.errstate(all="ignore"):
        rgb, k_rgb = _combine(mode_rgb, args(comb.source_rgb, comb.operand_rgb, mode_rgb), env_mode, fold_rgb)
        if mode_rgb in (GL_DOT3_RGBA, GL_DOT3_RGBA_EXT):
            alpha, k_a = rgb[:, 3], LEAF
            mode_a_eff = mode_rgb
        else:
            a4, k_a = _combine(mode_a, args(comb.source_a, comb.operand_a, mode_a), env_mode, fold_a)
            alpha = a4[:, 3]
            mode_a_eff = mode_a
        out = np.empty((n, 4), F32)
        out[:, :3] = rgb[:, :3]
        out[:, 3] = alpha
        if shift_rgb or shift_a:
            scale = np.array([1 << shift_rgb] * 3 + [1 << shift_a], F32)
            return Value(_sat((out * scale).astype(F32)))
        if mode_rgb in _SATURATED:
            out[:, :3] = _sat(out[:, :3])
            k_rgb = LEAF
        if mode_a_eff in _SATURATED:
            out[:, 3] = _sat(out[:, 3])
            k_a = LEAF
    if isinstance(k_rgb, tuple) or isinstance(k_a, tuple):
        # keep the inner values of "1 - x" parts as one (N, 4) array per group
        k_rgb = ("om", _full(k_rgb[1])) if isinstance(k_rgb, tuple) else k_rgb
        k_a = ("om", _full(k_a[1])) if isinstance(k_a, tuple) else k_a
    return Value(out, k_rgb, k_a)


def _full(x):
    return np.ascontiguousarray(x, F32)
