"""A raster font drawn with glBitmap (Red Book 'font.c' style): one display list per glyph,
glListBase + glCallLists to print strings at glRasterPos2i, a blinking cursor drawn directly."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

# 5 x 7 glyph shapes, top row first; each becomes an 8 x 13 raster (rows bottom-up, two rows of descent)
SHAPES = {
    "A": ["01110", "10001", "10001", "11111", "10001", "10001", "10001"],
    "B": ["11110", "10001", "10001", "11110", "10001", "10001", "11110"],
    "D": ["11110", "10001", "10001", "10001", "10001", "10001", "11110"],
    "E": ["11111", "10000", "10000", "11110", "10000", "10000", "11111"],
    "F": ["11111", "10000", "10000", "11110", "10000", "10000", "10000"],
    "G": ["01110", "10001", "10000", "10111", "10001", "10001", "01111"],
    "H": ["10001", "10001", "10001", "11111", "10001", "10001", "10001"],
    "I": ["01110", "00100", "00100", "00100", "00100", "00100", "01110"],
    "L": ["10000", "10000", "10000", "10000", "10000", "10000", "11111"],
    "M": ["10001", "11011", "10101", "10101", "10001", "10001", "10001"],
    "N": ["10001", "11001", "10101", "10011", "10001", "10001", "10001"],
    "O": ["01110", "10001", "10001", "10001", "10001", "10001", "01110"],
    "P": ["11110", "10001", "10001", "11110", "10000", "10000", "10000"],
    "R": ["11110", "10001", "10001", "11110", "10100", "10010", "10001"],
    "S": ["01111", "10000", "10000", "01110", "00001", "00001", "11110"],
    "T": ["11111", "00100", "00100", "00100", "00100", "00100", "00100"],
    "W": ["10001", "10001", "10001", "10101", "10101", "11011", "10001"],
    "Y": ["10001", "10001", "01010", "00100", "00100", "00100", "00100"],
    "0": ["01110", "10011", "10101", "10101", "10101", "11001", "01110"],
    "1": ["00100", "01100", "00100", "00100", "00100", "00100", "01110"],
    "2": ["01110", "10001", "00001", "00010", "00100", "01000", "11111"],
    "3": ["11110", "00001", "00001", "01110", "00001", "00001", "11110"],
    "!": ["00100", "00100", "00100", "00100", "00100", "00000", "00100"],
    " ": ["00000"] * 7,
}

font_base = 0
CURSOR = bytes([0xFE] * 14)


def raster(shape):
    """16 bytes, bottom row first: two rows of descent, then the 5 x 7 shape at double height."""
    rows = [0, 0]
    for line in reversed(shape):
        byte = int(line, 2) << 2  # 5 pixels in bits 6..2; the MSB is the leftmost pixel
        rows += [byte, byte]
    return bytes(rows)


def make_raster_font():
    global font_base
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    font_base = glGenLists(128)
    for ch, shape in SHAPES.items():
        glNewList(font_base + ord(ch), GL_COMPILE)
        glBitmap(8, 16, 0.0, 2.0, 10.0, 0.0, raster(shape))
        glEndList()


def print_string(text):
    glListBase(font_base)
    glCallLists(np.frombuffer(text.encode("ascii"), np.uint8))


def init():
    glShadeModel(GL_FLAT)
    make_raster_font()


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glClearColor(0.05, 0.05, 0.15, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    # a backdrop strip, then text over it
    glColor3f(0.2, 0.3, 0.5)
    glBegin(GL_QUADS)
    glVertex2f(0.0, 40.0)
    glVertex2f(200.0, 40.0)
    glVertex2f(200.0, 62.0)
    glVertex2f(0.0, 62.0)
    glEnd()
    glColor3f(1.0, 1.0, 1.0)
    lines = ["HELLO WORLD!", "PYGL SOFT", "BITMAP FONT 0123"]
    for i, text in enumerate(lines):
        x = int(8 + 6 * np.sin(t * 2.0 + i))
        glColor3f(1.0, 0.6 + 0.4 * (i == 1), 0.3 * i)
        glRasterPos2i(x, 72 - 24 * i)
        print_string(text)
    # a translucent, blinking cursor after the last line, drawn with glBitmap directly: the raster
    # colour is latched by glRasterPos / glWindowPos, so the new colour needs the position again
    x, y = glGetFloatv(GL_CURRENT_RASTER_POSITION)[:2]
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glColor4f(0.3, 1.0, 0.3, 0.5 + 0.4 * np.cos(t * 3.0))
    glWindowPos2f(x, y)
    glBitmap(8, 14, 0.0, 0.0, 4.0, 0.0, CURSOR)
    glBitmap(8, 14, 0.0, 0.0, 10.0, 0.0, CURSOR)  # overlaps the first: one batch, blended once
    glDisable(GL_BLEND)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(180, 96)
glutCreateWindow(b"bitmap font")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
