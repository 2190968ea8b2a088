"""Mipmap levels given by hand, one colour each, on a floor receding into the distance: the LOD made visible."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

COLOURS = [(255, 255, 255), (255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (0, 255, 255), (255, 0, 255)]


def make_mipmaps():
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)  # the 2x2 and 1x1 RGB levels have rows of 6 and 3 bytes
    size, level = 64, 0
    while size >= 1:
        img = np.empty((size, size, 3), np.uint8)
        img[:] = COLOURS[level % len(COLOURS)]
        if size >= 4:  # a darker grid on the larger levels
            img[::4] //= 2
            img[:, ::4] //= 2
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB8, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
        size //= 2
        level += 1
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, -1.0, -2.0 - t)
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-4.0, 0.0, 2.0)
    glTexCoord2f(8.0, 0.0); glVertex3f(4.0, 0.0, 2.0)
    glTexCoord2f(8.0, 40.0); glVertex3f(4.0, 0.0, -60.0)
    glTexCoord2f(0.0, 40.0); glVertex3f(-4.0, 0.0, -60.0)
    glEnd()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5, 0.5, -0.4, 0.4, 0.5, 100.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(128, 128)
glutCreateWindow(b"mipmap levels")
make_mipmaps()
glClearColor(0.2, 0.2, 0.2, 1.0)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
