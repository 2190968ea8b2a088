"""Two textures bound in turn: a crate loaded from a file and a generated checker, on two spinning quads."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *
from PIL import Image

textures = []


def load_textures():
    crate = np.asarray(Image.open("data/crate.png").convert("RGB"))[::-1].copy()
    checker = np.zeros((16, 16, 4), np.uint8)
    on = (np.add.outer(np.arange(16) // 4, np.arange(16) // 4) % 2).astype(bool)
    checker[on] = (40, 90, 200, 255)
    checker[~on] = (230, 230, 80, 255)
    for image, fmt in ((crate, GL_RGB), (checker, GL_RGBA)):
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
        glTexImage2D(GL_TEXTURE_2D, 0, fmt, image.shape[1], image.shape[0], 0, fmt, GL_UNSIGNED_BYTE, image)
        textures.append(tex)


def quad():
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, 0.0)
    glEnd()


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    for k, tex in enumerate(textures):
        glLoadIdentity()
        glTranslatef(-1.2 + 2.4 * k, 0.0, -5.0)
        glRotatef(40.0 * t * (1 + k), 0.2, 1.0, 0.0)
        glBindTexture(GL_TEXTURE_2D, tex)
        quad()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.8 * w / h, 0.8 * w / h, -0.8, 0.8, 2.0, 50.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 100)
glutCreateWindow(b"two textures")
load_textures()
glEnable(GL_DEPTH_TEST)
glClearColor(0.0, 0.0, 0.0, 0.0)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
