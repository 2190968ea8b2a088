"""A texture updated with glTexSubImage2D every frame: a moving bar painted into a 64x64 image."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

tex = None
frame = 0


def init():
    global tex
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    base = np.full((64, 64, 4), (20, 60, 20, 255), np.uint8)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, base)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)


def display():
    global frame
    x = (frame * 5) % 56
    bar = np.zeros((64, 8, 4), np.uint8)
    bar[..., 0] = (frame * 40) % 256
    bar[..., 1] = np.arange(64)[:, None] * 4
    bar[..., 2] = 200
    bar[..., 3] = 255
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexSubImage2D(GL_TEXTURE_2D, 0, x, 0, 8, 64, GL_RGBA, GL_UNSIGNED_BYTE, bar)
    frame += 1
    glClear(GL_COLOR_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex2f(-0.9, -0.9)
    glTexCoord2f(1, 0); glVertex2f(0.9, -0.7)
    glTexCoord2f(1, 1); glVertex2f(0.8, 0.9)
    glTexCoord2f(0, 1); glVertex2f(-0.9, 0.8)
    glEnd()
    glutSwapBuffers()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(96, 96)
glutCreateWindow(b"glTexSubImage2D")
init()
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
