"""Three filters chosen by key press ('f' cycles NEAREST, LINEAR, LINEAR_MIPMAP_LINEAR), as in the classic lesson."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

FILTERS = [(GL_NEAREST, GL_NEAREST), (GL_LINEAR, GL_LINEAR), (GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR)]
choice = 0
angle = 0.0


def init():
    rng = np.random.default_rng(42)
    img = rng.integers(0, 256, (32, 32, 3), dtype=np.uint8)
    img[::8] = 255
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glGenerateMipmap(GL_TEXTURE_2D)
    glEnable(GL_TEXTURE_2D)


def display():
    min_f, mag_f = FILTERS[choice]
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_f)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag_f)
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.0)
    glRotatef(-60.0, 1.0, 0.0, 0.0)
    glRotatef(angle, 0.0, 0.0, 1.0)
    glBegin(GL_QUADS)
    glTexCoord2f(0, 0); glVertex3f(-2, -2, 0)
    glTexCoord2f(3, 0); glVertex3f(2, -2, 0)
    glTexCoord2f(3, 3); glVertex3f(2, 2, 0)
    glTexCoord2f(0, 3); glVertex3f(-2, 2, 0)
    glEnd()
    glutSwapBuffers()


def idle():
    global angle
    angle = glutGet(GLUT_ELAPSED_TIME) * 0.02
    glutPostRedisplay()


def keyboard(key, x, y):
    global choice
    if key == b"f":
        choice = (choice + 1) % len(FILTERS)
    elif key == b"\x1b":
        sys.exit(0)


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(128, 96)
glutCreateWindow(b"filters")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutIdleFunc(idle)
glutMainLoop()
