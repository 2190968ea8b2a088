"""The wrap modes side by side: REPEAT, CLAMP, CLAMP_TO_EDGE, MIRRORED_REPEAT, CLAMP_TO_BORDER."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

MODES = [GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER]
textures = []


def init():
    img = np.zeros((8, 8, 4), np.uint8)
    y, x = np.mgrid[0:8, 0:8]
    img[..., 0] = x * 32
    img[..., 1] = y * 32
    img[..., 2] = 128
    img[..., 3] = 255
    img[0, :] = (255, 255, 255, 255)
    for mode in MODES:
        tex = glGenTextures(1)
        glBindTexture(GL_TEXTURE_2D, tex)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, mode)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, mode)
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, (1.0, 0.5, 0.0, 1.0))
        textures.append(tex)


def display():
    shift = glutGet(GLUT_ELAPSED_TIME) / 4000.0
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    for k, tex in enumerate(textures):
        glBindTexture(GL_TEXTURE_2D, tex)
        x0 = -1.0 + k * 0.4
        glBegin(GL_QUADS)
        glTexCoord2f(-1.0 + shift, -1.0); glVertex2f(x0 + 0.02, -0.6)
        glTexCoord2f(2.0 + shift, -1.0); glVertex2f(x0 + 0.38, -0.6)
        glTexCoord2f(2.0 + shift, 2.0); glVertex2f(x0 + 0.38, 0.6)
        glTexCoord2f(-1.0 + shift, 2.0); glVertex2f(x0 + 0.02, 0.6)
        glEnd()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(200, 80)
glutCreateWindow(b"wrap modes")
init()
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
