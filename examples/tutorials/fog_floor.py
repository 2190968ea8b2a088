"""Fog over a textured floor; 'm' cycles GL_LINEAR, GL_EXP, GL_EXP2."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

MODES = [GL_LINEAR, GL_EXP, GL_EXP2]
mode = 0


def init():
    tiles = np.zeros((16, 16, 3), np.uint8)
    on = (np.add.outer(np.arange(16) // 8, np.arange(16) // 8) % 2).astype(bool)
    tiles[on] = (200, 180, 140)
    tiles[~on] = (90, 60, 40)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, tiles)
    glGenerateMipmap(GL_TEXTURE_2D)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_FOG)
    glFogfv(GL_FOG_COLOR, (0.6, 0.7, 0.8, 1.0))
    glFogf(GL_FOG_START, 2.0)
    glFogf(GL_FOG_END, 25.0)
    glFogf(GL_FOG_DENSITY, 0.12)
    glClearColor(0.6, 0.7, 0.8, 1.0)


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glFogi(GL_FOG_MODE, MODES[mode])
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, -1.0, 0.0)
    glRotatef(10.0 * t, 0.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex3f(-30, 0, 30)
    glTexCoord2f(20, 0); glVertex3f(30, 0, 30)
    glTexCoord2f(20, 20); glVertex3f(30, 0, -30)
    glTexCoord2f(0, 20); glVertex3f(-30, 0, -30)
    glEnd()
    glutSwapBuffers()


def keyboard(key, x, y):
    global mode
    if key == b"m":
        mode = (mode + 1) % 3


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 0.5, 60.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(144, 96)
glutCreateWindow(b"fog")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
