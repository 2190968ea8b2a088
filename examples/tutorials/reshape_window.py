"""A window that resizes itself: glutReshapeWindow from the idle function, the projection kept to the aspect.

A textured, depth-tested cube spins; after 48 ms of the clock (three
frames) the idle function asks for a wider window. freeglut sends the
request in the next turn: that frame (4) is drawn into the larger window
with the old viewport and projection; the turn after, reshape() is called
with the new size and the cube fills the new window (frame 5 on).
"""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0
resized = False

FACES = (
    ((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
    ((0, 0, -1), ((1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1))),
    ((1, 0, 0), ((1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1))),
    ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))),
    ((0, 1, 0), ((-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1))),
    ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
)
SHADES = ((1.0, 1.0, 1.0), (0.9, 0.7, 0.7), (0.7, 0.9, 0.7), (0.7, 0.7, 0.9), (0.9, 0.9, 0.6), (0.6, 0.9, 0.9))


def make_texture():
    y, x = np.mgrid[0:32, 0:32]
    stripes = ((x + y) // 4) % 2 == 0
    img = np.zeros((32, 32, 3), np.uint8)
    img[stripes] = (240, 200, 60)
    img[~stripes] = (40, 90, 160)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    return tex


def init():
    make_texture()
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_DEPTH_TEST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClearColor(0.05, 0.05, 0.1, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(angle, 1.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    for (normal, corners), shade in zip(FACES, SHADES):
        glColor3f(*shade)
        for (s, t), v in zip(((0, 0), (1, 0), (1, 1), (0, 1)), corners):
            glTexCoord2f(s, t)
            glVertex3f(*v)
    glEnd()
    glutSwapBuffers()


def idle():
    global angle, resized
    angle = glutGet(GLUT_ELAPSED_TIME) * 0.25
    if not resized and glutGet(GLUT_ELAPSED_TIME) >= 48:
        glutReshapeWindow(176, 104)
        resized = True
    glutPostRedisplay()


def keyboard(key, x, y):
    if key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(128, 96)
glutCreateWindow(b"reshape window")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(keyboard)
glutMainLoop()
