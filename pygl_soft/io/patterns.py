"""Procedural test textures: the Red Book's checkerboard and its relatives.

The arrays here are in the order they are handed to glTexImage2D: row 0 is
the first row GL reads (t = 0, the bottom of the texture), exactly like the
Red Book's ``checkImage[i][j]`` with ``i`` the row. (A 64x64 board of 8x8
checks is *not* symmetric under a vertical flip: it swaps the two colours.)
"""
from __future__ import annotations

import numpy as np

__all__ = ["checkerboard", "red_book_check_image"]


def red_book_check_image() -> np.ndarray:
    """The Red Book's ``makeCheckImage`` texture, exactly.

    OpenGL Programming Guide, chapter 9 (checker.c)::

        c = ((((i&0x8)==0)^((j&0x8))==0))*255;
        checkImage[i][j] = {c, c, c, 255};

    Returns
    -------
    numpy.ndarray
        uint8, shape (64, 64, 4): ``[i, j] = (c, c, c, 255)`` with ``i`` the
        row, ``j`` the column; (0, 0) is black.
    """
    i = np.arange(64)[:, None]
    j = np.arange(64)[None, :]
    c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)).astype(np.uint8) * np.uint8(255)
    out = np.empty((64, 64, 4), dtype=np.uint8)
    out[..., :3] = c[..., None]
    out[..., 3] = 255
    return out


def _colour(value, channels: int) -> np.ndarray:
    """One colour as ``channels`` uint8 samples.

    A scalar fills every channel; a 4-tuple (RGBA) is cut down to the
    format's channels (L = R, LA = R and A, RGB); otherwise the length must
    equal ``channels``.
    """
    v = np.asarray(value)
    if v.ndim == 0:
        v = np.full(channels, v)
    elif v.ndim == 1 and v.size == 4 and channels != 4:
        v = v[{1: [0], 2: [0, 3], 3: [0, 1, 2]}[channels]]
    if v.shape != (channels,):
        raise ValueError(
            f"a colour for {channels} channels needs {channels} (or 4, or 1) values; "
            f"got {value!r}"
        )
    if v.dtype.kind not in "uib" or v.min() < 0 or v.max() > 255:
        raise ValueError(f"colour samples must be integers in 0..255; got {value!r}")
    return v.astype(np.uint8)


def checkerboard(
    width: int = 64,
    height: int = 64,
    *,
    squares: int | None = None,
    check_size: int | None = None,
    colors=((255, 255, 255, 255), (0, 0, 0, 255)),
    channels: int = 4,
) -> np.ndarray:
    """A checkerboard texture, by default the Red Book's ``makeCheckImage``.

    Parameters
    ----------
    width, height : int
        Size in texels (at least 1).
    squares : int, optional
        Number of checks along each axis: texel (i, j) is in check
        ``(i * squares // height, j * squares // width)``. The default, when
        neither ``squares`` nor ``check_size`` is given, is 8.
    check_size : int, optional
        Instead of ``squares``: square checks of this many texels,
        check ``(i // check_size, j // check_size)``.
    colors : pair of colours
        ``colors[0]`` fills the checks whose row + column check index is odd
        (the Red Book's ``c = 1``, white by default), ``colors[1]`` the even
        ones, which include the check at row 0, column 0. Each colour is a
        scalar, a tuple of ``channels`` values, or an RGBA 4-tuple (cut down
        for fewer channels: L = R, LA = R, A).
    channels : int
        1 to 4.

    Returns
    -------
    numpy.ndarray
        uint8, shape (height, width, channels), row 0 first to glTexImage2D.
        ``checkerboard()`` equals :func:`red_book_check_image`.
    """
    if squares is not None and check_size is not None:
        raise ValueError("give squares or check_size, not both")
    if width < 1 or height < 1:
        raise ValueError(f"checkerboard size must be positive; got {width}x{height}")
    if not 1 <= channels <= 4:
        raise ValueError(f"channels must be 1..4; got {channels}")
    if len(colors) != 2:
        raise ValueError("colors must be a pair")
    on, off = (_colour(c, channels) for c in colors)
    i = np.arange(height)[:, None]
    j = np.arange(width)[None, :]
    if check_size is not None:
        if check_size < 1:
            raise ValueError(f"check_size must be at least 1; got {check_size}")
        ci, cj = i // check_size, j // check_size
    else:
        squares = 8 if squares is None else squares
        if squares < 1:
            raise ValueError(f"squares must be at least 1; got {squares}")
        ci, cj = i * squares // height, j * squares // width
    odd = ((ci + cj) & 1).astype(bool)
    return np.where(odd[..., None], on, off)
