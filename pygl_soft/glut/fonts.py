"""freeglut's bitmap and stroke fonts: the same GL calls and glyph data as freeglut 3.4.0 (fg_font.c).

Bitmap fonts (glutBitmapCharacter, glutBitmapString) draw each glyph with
one ``glBitmap(width, font height, xorig, yorig, width, 0, rows)`` between
``glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT)`` and
``glPopClientAttrib()``, after setting ``GL_UNPACK_SWAP_BYTES`` 0,
``GL_UNPACK_LSB_FIRST`` 0, ``GL_UNPACK_ROW_LENGTH`` 0,
``GL_UNPACK_SKIP_ROWS`` 0, ``GL_UNPACK_SKIP_PIXELS`` 0 and
``GL_UNPACK_ALIGNMENT`` 1 in that order (measured in the installed
libglut.so.3.12's machine code: the non-Apple GL 1.1 path). A newline in
glutBitmapString is ``glBitmap(0, 0, 0, 0, -x, -height, NULL)``: back to
the line's start and one font height down.

Stroke fonts (glutStrokeCharacter, glutStrokeString) draw each strip as
``glBegin(GL_LINE_STRIP)`` / ``glVertex2f`` ... / ``glEnd``; with the
option GLUT_STROKE_FONT_DRAW_JOIN_DOTS, glutStrokeCharacter (only it)
draws the strip's vertices again as GL_POINTS. Then
``glTranslatef(advance, 0, 0)``; a newline in glutStrokeString is
``glTranslatef(-line length, -font height, 0)``.

The font handles (GLUT_BITMAP_HELVETICA_18, GLUT_STROKE_ROMAN, ...) are
:class:`Font` objects; freeglut's Windows-style integer ids (0 for
GLUT_STROKE_ROMAN ... 8 for GLUT_BITMAP_HELVETICA_18) are accepted too.
Anything else gets freeglut's warning on stderr and draws nothing.

The glyphs are freeglut's (generated modules :mod:`.font_data` and
:mod:`.stroke_data`, extracted from the library by
scripts/extract_freeglut_data.py; MIT/X licence notice there).
"""
from __future__ import annotations

import sys

import numpy as np

from ..core import enums as E
from .state import GLUT

F = np.float32

__all__ = [
    "GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_8_BY_13",
    "GLUT_BITMAP_TIMES_ROMAN_10", "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10",
    "GLUT_BITMAP_HELVETICA_12", "GLUT_BITMAP_HELVETICA_18",
    "glutBitmapCharacter", "glutBitmapString", "glutBitmapWidth", "glutBitmapLength", "glutBitmapHeight",
    "glutStrokeCharacter", "glutStrokeString", "glutStrokeWidth", "glutStrokeWidthf", "glutStrokeLength",
    "glutStrokeLengthf", "glutStrokeHeight",
]


class Font:
    """A GLUT font handle (what ``GLUT_BITMAP_HELVETICA_18`` and the others are)."""

    __slots__ = ("name", "kind", "symbol", "font_id")

    def __init__(self, name: str, kind: str, symbol: str, font_id: int):
        self.name, self.kind, self.symbol, self.font_id = name, kind, symbol, font_id

    def __repr__(self) -> str:
        return f"<GLUT font {self.name}>"


GLUT_STROKE_ROMAN = Font("GLUT_STROKE_ROMAN", "stroke", "fgStrokeRoman", 0)
GLUT_STROKE_MONO_ROMAN = Font("GLUT_STROKE_MONO_ROMAN", "stroke", "fgStrokeMonoRoman", 1)
GLUT_BITMAP_9_BY_15 = Font("GLUT_BITMAP_9_BY_15", "bitmap", "fgFontFixed9x15", 2)
GLUT_BITMAP_8_BY_13 = Font("GLUT_BITMAP_8_BY_13", "bitmap", "fgFontFixed8x13", 3)
GLUT_BITMAP_TIMES_ROMAN_10 = Font("GLUT_BITMAP_TIMES_ROMAN_10", "bitmap", "fgFontTimesRoman10", 4)
GLUT_BITMAP_TIMES_ROMAN_24 = Font("GLUT_BITMAP_TIMES_ROMAN_24", "bitmap", "fgFontTimesRoman24", 5)
GLUT_BITMAP_HELVETICA_10 = Font("GLUT_BITMAP_HELVETICA_10", "bitmap", "fgFontHelvetica10", 6)
GLUT_BITMAP_HELVETICA_12 = Font("GLUT_BITMAP_HELVETICA_12", "bitmap", "fgFontHelvetica12", 7)
GLUT_BITMAP_HELVETICA_18 = Font("GLUT_BITMAP_HELVETICA_18", "bitmap", "fgFontHelvetica18", 8)

FONTS = (GLUT_STROKE_ROMAN, GLUT_STROKE_MONO_ROMAN, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_8_BY_13,
         GLUT_BITMAP_TIMES_ROMAN_10, GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10,
         GLUT_BITMAP_HELVETICA_12, GLUT_BITMAP_HELVETICA_18)


def _need_init(name: str) -> None:
    if not GLUT.initialised:
        raise RuntimeError(f"freeglut ERROR: Function <{name}> called without first calling 'glutInit'.")


def _warn(text: str) -> None:
    """freeglut's fgWarning: a line on stderr, and the call goes on (or returns)."""
    print(f"freeglut: {text}", file=sys.stderr)


def _lookup(font, kind: str):
    if isinstance(font, Font):
        return font if font.kind == kind else None
    if isinstance(font, (int, np.integer)) and not isinstance(font, bool) and 0 <= int(font) < len(FONTS):
        found = FONTS[int(font)]
        return found if found.kind == kind else None
    return None


def bitmap_font(font):
    """(height, xorig, yorig, glyphs) of a bitmap font handle, or None (fghFontByID)."""
    found = _lookup(font, "bitmap")
    if found is None:
        return None
    from .font_data import FONTS as DATA

    _, height, xorig, yorig, glyphs = DATA[found.symbol]
    return height, xorig, yorig, glyphs


def stroke_font(font):
    """(height, characters) of a stroke font handle, or None (fghStrokeByID)."""
    found = _lookup(font, "stroke")
    if found is None:
        return None
    from .stroke_data import FONTS as DATA

    _, height, chars = DATA[found.symbol]
    return F(height), chars


def _c_string(string) -> bytes:
    """The bytes a C ``unsigned char *`` would hold: up to the first NUL."""
    if string is None:
        return b""
    data = string.encode("latin-1") if isinstance(string, str) else bytes(string)
    return data.split(b"\0", 1)[0]


def _gl_pixel_calls():
    gl = GLUT.backend.gl
    missing = [n for n in ("glBitmap", "glPushClientAttrib", "glPopClientAttrib") if not hasattr(gl, n)]
    if missing:
        raise NotImplementedError(f"GLUT bitmap fonts need {', '.join(missing)}, which the GL in use "
                                  "does not provide yet")
    return gl


def _unpack_for_glyphs(gl) -> None:
    gl.glPushClientAttrib(E.GL_CLIENT_PIXEL_STORE_BIT)
    gl.glPixelStorei(E.GL_UNPACK_SWAP_BYTES, 0)
    gl.glPixelStorei(E.GL_UNPACK_LSB_FIRST, 0)
    gl.glPixelStorei(E.GL_UNPACK_ROW_LENGTH, 0)
    gl.glPixelStorei(E.GL_UNPACK_SKIP_ROWS, 0)
    gl.glPixelStorei(E.GL_UNPACK_SKIP_PIXELS, 0)
    gl.glPixelStorei(E.GL_UNPACK_ALIGNMENT, 1)


def _glyph(gl, height, xorig, yorig, face: bytes) -> None:
    width = face[0]
    gl.glBitmap(width, height, xorig, yorig, float(width), 0.0, face[1:])


def glutBitmapCharacter(font, character) -> None:
    """Draw one character of a bitmap font at the raster position, and advance it."""
    _need_init("glutBitmapCharacter")
    data = bitmap_font(font)
    if data is None:
        _warn(f"glutBitmapCharacter: bitmap font {font!r} not found. Make sure you're not passing a stroke font.")
        return
    character = int(character)
    if not 1 <= character < 256:
        return
    height, xorig, yorig, glyphs = data
    gl = _gl_pixel_calls()
    _unpack_for_glyphs(gl)
    _glyph(gl, height, xorig, yorig, glyphs[character])
    gl.glPopClientAttrib()


def glutBitmapString(font, string) -> None:
    """Draw a string in a bitmap font; a newline goes back to the line's start, one font height down."""
    _need_init("glutBitmapString")
    data = bitmap_font(font)
    if data is None:
        _warn(f"glutBitmapString: bitmap font {font!r} not found. Make sure you're not passing a stroke font.")
        return
    text = _c_string(string)
    if not text:
        return
    height, xorig, yorig, glyphs = data
    gl = _gl_pixel_calls()
    _unpack_for_glyphs(gl)
    x = F(0)
    for c in text:
        if c == 10:
            gl.glBitmap(0, 0, 0.0, 0.0, float(-x), float(-F(height)), None)
            x = F(0)
        else:
            _glyph(gl, height, xorig, yorig, glyphs[c])
            x = x + F(glyphs[c][0])
    gl.glPopClientAttrib()


def glutBitmapWidth(font, character) -> int:
    """The advance of a bitmap font's character in pixels (0 for a character outside 1..255)."""
    _need_init("glutBitmapWidth")
    character = int(character)
    if not 0 < character < 256:
        return 0
    data = bitmap_font(font)
    if data is None:
        _warn(f"glutBitmapWidth: bitmap font {font!r} not found. Make sure you're not passing a stroke font.")
        return 0
    return int(data[3][character][0])


def glutBitmapLength(font, string) -> int:
    """The width in pixels of a string's longest line in a bitmap font."""
    _need_init("glutBitmapLength")
    data = bitmap_font(font)
    if data is None:
        _warn(f"glutBitmapLength: bitmap font {font!r} not found. Make sure you're not passing a stroke font.")
        return 0
    length = line = 0
    for c in _c_string(string):
        if c != 10:
            line += data[3][c][0]
        else:
            length, line = max(length, line), 0
    return int(max(length, line))


def glutBitmapHeight(font) -> int:
    """A bitmap font's line height in pixels."""
    _need_init("glutBitmapHeight")
    data = bitmap_font(font)
    if data is None:
        _warn(f"glutBitmapHeight: bitmap font {font!r} not found. Make sure you're not passing a stroke font.")
        return 0
    return int(data[0])


def _strips(gl, strips, mode) -> None:
    for strip in strips:
        gl.glBegin(mode)
        for k in range(0, len(strip), 2):
            gl.glVertex2f(strip[k], strip[k + 1])
        gl.glEnd()


def glutStrokeCharacter(font, character) -> None:
    """Draw one character of a stroke font (line strips in model units), then translate by its advance."""
    _need_init("glutStrokeCharacter")
    data = stroke_font(font)
    if data is None:
        _warn(f"glutStrokeCharacter: stroke font {font!r} not found. Make sure you're not passing a bitmap font.")
        return
    character = int(character)
    chars = data[1]
    if not 0 <= character < len(chars) or chars[character] is None:
        return
    right, strips = chars[character]
    gl = GLUT.backend.gl
    dots = bool(getattr(GLUT, "stroke_join_dots", False))
    for strip in strips:
        _strips(gl, (strip,), E.GL_LINE_STRIP)
        if dots:  # fgState.StrokeFontDrawJoinDots
            _strips(gl, (strip,), E.GL_POINTS)
    gl.glTranslatef(right, 0.0, 0.0)


def glutStrokeString(font, string) -> None:
    """Draw a string in a stroke font; a newline goes back by the line's length and down by the font height."""
    _need_init("glutStrokeString")
    data = stroke_font(font)
    if data is None:
        _warn(f"glutStrokeString: stroke font {font!r} not found. Make sure you're not passing a bitmap font.")
        return
    height, chars = data
    gl = GLUT.backend.gl
    length = F(0)
    for c in _c_string(string):
        if c >= len(chars):
            continue
        if c == 10:
            gl.glTranslatef(float(-length), float(-height), 0.0)
            length = F(0)
        elif chars[c] is not None:
            right, strips = chars[c]
            _strips(gl, strips, E.GL_LINE_STRIP)
            length = length + F(right)
            gl.glTranslatef(right, 0.0, 0.0)


def glutStrokeWidthf(font, character) -> float:
    """The advance of a stroke font's character in model units (0.0 when it has none)."""
    _need_init("glutStrokeWidth")
    data = stroke_font(font)
    if data is None:
        _warn(f"glutStrokeWidth: stroke font {font!r} not found. Make sure you're not passing a bitmap font.")
        return 0.0
    character = int(character)
    chars = data[1]
    if not 0 <= character < len(chars) or chars[character] is None:
        return 0.0
    return float(chars[character][0])


def glutStrokeWidth(font, character) -> int:
    """glutStrokeWidthf rounded: ``(int)(width + 0.5f)``."""
    return int(F(glutStrokeWidthf(font, character)) + F(0.5))


def glutStrokeLengthf(font, string) -> float:
    """The length in model units of a string's longest line in a stroke font."""
    _need_init("glutStrokeLength")
    data = stroke_font(font)
    if data is None:
        _warn(f"glutStrokeLength: stroke font {font!r} not found. Make sure you're not passing a bitmap font.")
        return 0.0
    chars = data[1]
    length = line = F(0)
    for c in _c_string(string):
        if c >= len(chars):
            continue
        if c == 10:
            length, line = max(length, line), F(0)
        elif chars[c] is not None:
            line = line + F(chars[c][0])
    return float(max(length, line))


def glutStrokeLength(font, string) -> int:
    """glutStrokeLengthf rounded: ``(int)(length + 0.5f)``."""
    return int(F(glutStrokeLengthf(font, string)) + F(0.5))


def glutStrokeHeight(font) -> float:
    """A stroke font's height in model units."""
    _need_init("glutStrokeHeight")
    data = stroke_font(font)
    if data is None:
        _warn(f"glutStrokeHeight: stroke font {font!r} not found. Make sure you're not passing a bitmap font.")
        return 0.0
    return float(data[0])
