"""Texture coordinates generated from planes: OBJECT_LINEAR on the left, EYE_LINEAR on the right, turning."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *


def init():
    stripes = np.zeros((16, 16, 3), np.uint8)
    stripes[:, :8] = (255, 200, 0)
    stripes[:, 8:] = (30, 30, 160)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_DEPTH_TEST)


def slab():
    """A tessellated square, so the generated coordinates vary across it."""
    n = 6
    for i in range(n):
        glBegin(GL_QUAD_STRIP)
        for j in range(n + 1):
            for di in (0, 1):
                x, y = -1.0 + 2.0 * (i + di) / n, -1.0 + 2.0 * j / n
                glVertex3f(x, y, 0.3 * x * y)
        glEnd()


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for side, mode in ((-1.2, GL_OBJECT_LINEAR), (1.2, GL_EYE_LINEAR)):
        glLoadIdentity()
        if mode == GL_EYE_LINEAR:  # eye planes are taken through the modelview at the time they are set
            glTexGenfv(GL_S, GL_EYE_PLANE, (1.5, 0.0, 0.5, 0.0))
            glTexGenfv(GL_T, GL_EYE_PLANE, (0.0, 1.5, 0.0, 0.0))
        else:
            glTexGenfv(GL_S, GL_OBJECT_PLANE, (1.5, 0.0, 0.5, 0.0))
            glTexGenfv(GL_T, GL_OBJECT_PLANE, (0.0, 1.5, 0.0, 0.0))
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode)
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode)
        glEnable(GL_TEXTURE_GEN_S)
        glEnable(GL_TEXTURE_GEN_T)
        glTranslatef(side, 0.0, -5.0)
        glRotatef(30.0 * t, 0.0, 1.0, 0.3)
        slab()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, 2.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 90)
glutCreateWindow(b"texgen planes")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
