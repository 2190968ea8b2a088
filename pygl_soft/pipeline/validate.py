"""Derived state at a state update (``_mesa_update_state``, ``main/state.c``): draws and glReadPixels.

What is modelled, in Mesa's order:

1. ``_NEW_MODELVIEW``: the modelview is analysed (type, flags, inverse).
2. ``_NEW_TEXTURE_MATRIX`` (``_mesa_update_texture_matrices``): every
   *dirty* texture matrix of units 0-7 is analysed, and the set of units
   whose texture matrix the vertex stage applies is rebuilt from those
   dirty matrices only: a unit is in it when it had a complete texture at
   the last texture-state update and its matrix is not the identity.
   A matrix that is not dirty drops out. Measured: glPushMatrix,
   glRotatef, glPopMatrix on a unit's scaled texture matrix makes the next
   draw ignore the scale (the popped-to matrix was analysed by the push).
3. texture state changed (``_mesa_update_texture_state``): the units'
   complete textures are found again and the set is rebuilt from every
   enabled unit whose matrix type is not the identity (measured: a
   glTexParameter or glActiveTexture brings the scale back).

Texture-state changes are detected by comparing a signature of the state
the draw reads (the count of active-unit changes, enables, bound objects,
their sampling state and images, texture environments); Mesa flags them
per call, so a call that changes a value and changes it back between two
draws is the one case this misses.
"""
from __future__ import annotations

import dataclasses

from .matrices import DIRTY

__all__ = ["update_state", "IDENTITY_TYPE"]

IDENTITY_TYPE = 1  # MATRIX_IDENTITY
_COORD_UNITS = 8


def _texture_signature(ctx):
    parts = [ctx.ff.texture_state_events]
    for unit in sorted(ctx.ff.texture_enables):
        targets = ctx.ff.texture_enables[unit]
        if not targets:
            continue
        entry = [unit, tuple(sorted(targets))]
        for target in sorted(targets):
            tex = ctx.bound_texture(target, unit)
            sampler = ctx.units[unit].sampler
            state = sampler.state if sampler is not None else tex.sampler
            entry.append((id(tex), tex.base_level, tex.max_level, dataclasses.astuple(state),
                          tuple(id(i) for face in tex.images for i in face)))
        parts.append(tuple(entry))
    parts.append(tuple((e.mode, e.color) for e in ctx.ff.texenv))
    parts.append(tuple(sorted(ctx.ff.unit_lod_bias.items())))
    return tuple(parts)


def _current_units(ctx):
    from .fragment import unit_texture

    return {u for u in range(_COORD_UNITS) if unit_texture(ctx, u) is not None}


def update_state(ctx) -> None:
    """Bring the derived matrix state up to date, as ``_mesa_update_state`` would now."""
    if getattr(ctx.ff, "bitmap_cache", None) is not None:
        # st_draw.c prepare_draw / st_ReadPixels: batched glBitmap calls are drawn first (pixelrect.py)
        from .pixelrect import flush_bitmap_cache

        flush_bitmap_cache(ctx)
    st = ctx.ff.matrices
    if st.modelview_changed:
        st.modelview.top.analyse()
        st.modelview_changed = False
    if st.texture_changed:
        current = ctx.ff.current_units
        enabled = set()
        for unit in range(_COORD_UNITS):
            stack = st.texture_if_any(unit)
            if stack is not None and stack.top.flags & DIRTY:
                stack.top.analyse()
                if unit in current and stack.top.type != IDENTITY_TYPE:
                    enabled.add(unit)
        st.texmat_enabled = enabled
        st.texture_changed = False
    sig = _texture_signature(ctx)
    if sig != ctx.ff.texture_signature:
        ctx.ff.texture_signature = sig
        ctx.ff.current_units = _current_units(ctx)
        st.texmat_enabled = {u for u in ctx.ff.current_units
                             if st.texture_if_any(u) is not None and st.texture_if_any(u).top.type != IDENTITY_TYPE}
