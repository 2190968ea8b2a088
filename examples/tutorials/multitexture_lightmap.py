"""Multitexture with a lightmap, written with the ARB extension names of the era."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GL.ARB.multitexture import *
from OpenGL.GLUT import *
from PIL import Image

base = light = None


def init():
    global base, light
    if not glInitMultitextureARB():
        print("GL_ARB_multitexture is not supported")
        sys.exit(1)
    bricks = np.asarray(Image.open("data/bricks.png").convert("RGB"))[::-1].copy()
    y, x = np.mgrid[0:16, 0:16]
    spot = np.clip(1.2 - np.hypot(x - 7.5, y - 7.5) / 8.0, 0.15, 1.0)
    lightmap = (np.dstack([spot, spot * 0.9, spot * 0.7]) * 255).astype(np.uint8)
    base, light = glGenTextures(2)
    glActiveTextureARB(GL_TEXTURE0_ARB)
    glBindTexture(GL_TEXTURE_2D, base)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, bricks)
    glGenerateMipmap(GL_TEXTURE_2D)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glActiveTextureARB(GL_TEXTURE1_ARB)
    glBindTexture(GL_TEXTURE_2D, light)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, lightmap)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)


def wall(x0, x1, z0, z1):
    glBegin(GL_QUADS)
    for (u, v), (x, y, z) in zip(((0, 0), (1, 0), (1, 1), (0, 1)),
                                 ((x0, -1, z0), (x1, -1, z1), (x1, 1, z1), (x0, 1, z0))):
        glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 3 * u, 2 * v)
        glMultiTexCoord2fARB(GL_TEXTURE1_ARB, u, v)
        glVertex3f(x, y, z)
    glEnd()


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glRotatef(20.0 * np.sin(t), 0.0, 1.0, 0.0)
    wall(-2, 2, -4, -4)
    wall(-2, -2, -1, -4)
    wall(2, 2, -4, -1)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6 * w / h, 0.6 * w / h, -0.6, 0.6, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(128, 96)
glutCreateWindow(b"lightmap")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
