"""A spinning textured cube with a text HUD drawn by glutBitmapCharacter while GL_TEXTURE_2D is still
enabled (a common slip in tutorial code): the bitmaps come out textured. The first line follows the cube
(whose vertices carried texture coordinates), the second a plain panel (they did not); every two frames
the environment switches between GL_MODULATE and GL_REPLACE."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

WIDTH, HEIGHT = 200, 150
FACES = (
    ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)),
    ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1)),
    ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1)),
    ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)),
    ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)),
    ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)),
)
TEXCOORDS = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))
frame = 0


def make_texture():
    # stripes and a colour ramp, 64 x 64 RGBA, mipmapped by GLU
    j, i = np.mgrid[0:64, 0:64]
    img = np.zeros((64, 64, 4), np.uint8)
    img[..., 0] = 60 + (i * 3) % 196
    img[..., 1] = np.where((i // 8 + j // 8) % 2 == 0, 220, 40)
    img[..., 2] = 255 - j * 3
    img[..., 3] = 255
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    return tex


def init():
    make_texture()
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_DEPTH_TEST)
    glClearColor(0.1, 0.1, 0.2, 1.0)


def draw_cube():
    glBegin(GL_QUADS)
    for k, face in enumerate(FACES):
        glColor3f(1.0, 0.75 + 0.05 * k, 0.7)
        for (s, t), v in zip(TEXCOORDS, face):
            glTexCoord2f(s, t)
            glVertex3f(*v)
    glEnd()


def hud_text(x, y, text):
    glRasterPos2i(x, y)
    for ch in text:
        glutBitmapCharacter(GLUT_BITMAP_8_BY_13, ord(ch))


def display():
    global frame
    frame += 1
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    mode = GL_MODULATE if (frame // 2) % 2 == 0 else GL_REPLACE
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(t * 40.0, 1.0, 0.0, 0.0)
    glRotatef(t * 65.0, 0.0, 1.0, 0.0)
    draw_cube()
    # the HUD: an orthographic projection, no depth test, texturing left on
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    gluOrtho2D(0, WIDTH, 0, HEIGHT)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glDisable(GL_DEPTH_TEST)
    glColor3f(1.0, 1.0, 0.3)
    hud_text(6, HEIGHT - 18, "FRAME %03d" % frame)
    # a panel without texture coordinates: the next line samples the current coordinate
    glColor3f(0.2, 0.2, 0.45)
    glBegin(GL_QUADS)
    glVertex2f(2, 2)
    glVertex2f(WIDTH - 2, 2)
    glVertex2f(WIDTH - 2, 22)
    glVertex2f(2, 22)
    glEnd()
    glTexCoord2f(0.3 + 0.1 * np.sin(t), 0.6)
    glColor3f(0.6, 1.0, 0.8)
    hud_text(8, 8, "T=%.2f %s" % (t, "MOD" if mode == GL_MODULATE else "REP"))
    glEnable(GL_DEPTH_TEST)
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h or 1), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(WIDTH, HEIGHT)
glutCreateWindow(b"textured text")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
