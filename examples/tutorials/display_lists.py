"""A textured cube compiled into a display list, drawn several times with different transforms."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *
from PIL import Image

cube_list = None

FACES = [((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
         ((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
         ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1))]


def init():
    global cube_list
    img = np.asarray(Image.open("data/crate.png").convert("RGB"))[::-1].copy()
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glGenerateMipmap(GL_TEXTURE_2D)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    cube_list = glGenLists(1)
    glNewList(cube_list, GL_COMPILE)
    glBegin(GL_QUADS)
    for n, u, v in FACES:
        n, u, v = np.array(n, float), np.array(u, float), np.array(v, float)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            p = n + (2 * s - 1) * u + (2 * t - 1) * v
            glTexCoord2f(s, t)
            glVertex3f(*(0.5 * p))
    glEnd()
    glEndList()
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_CULL_FACE)


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for k in range(3):
        glLoadIdentity()
        glTranslatef(-1.6 + 1.6 * k, 0.0, -5.0 - k)
        glRotatef(50.0 * t + 30 * k, 1.0, 1.0 - 0.3 * k, 0.2)
        glCallList(cube_list)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.8 * w / h, 0.8 * w / h, -0.8, 0.8, 2.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 96)
glutCreateWindow(b"display lists")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
