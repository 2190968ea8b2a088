"""Blended particles: a soft round sprite texture on quads, added together (GL_SRC_ALPHA, GL_ONE)."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

rng = np.random.default_rng(2024)
N = 60
pos = rng.uniform(-1.0, 1.0, (N, 3)) * (1.0, 0.2, 1.0)
vel = rng.uniform(-0.5, 0.5, (N, 3)) + (0.0, 1.5, 0.0)
col = rng.uniform(0.3, 1.0, (N, 3))
last = 0


def init():
    y, x = np.mgrid[0:32, 0:32]
    r = np.hypot(x - 15.5, y - 15.5) / 16.0
    alpha = (np.clip(1.0 - r, 0.0, 1.0) ** 2 * 255).astype(np.uint8)
    img = np.dstack([np.full((32, 32), 255, np.uint8)] * 3 + [alpha])
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)


def step():
    global last
    now = glutGet(GLUT_ELAPSED_TIME)
    dt = (now - last) / 1000.0
    last = now
    pos[:] += vel * dt
    vel[:, 1] -= 1.2 * dt
    dead = pos[:, 1] < -1.2
    pos[dead] = (0.0, -1.0, 0.0)
    vel[dead] = (0.3, 1.6, -0.2)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.0)
    glBegin(GL_QUADS)
    for p, c in zip(pos, col):
        glColor4f(float(c[0]), float(c[1]), float(c[2]), 0.8)
        x, y, z = (float(v) for v in p)
        s = 0.12
        glTexCoord2f(0, 0); glVertex3f(x - s, y - s, z)
        glTexCoord2f(1, 0); glVertex3f(x + s, y - s, z)
        glTexCoord2f(1, 1); glVertex3f(x + s, y + s, z)
        glTexCoord2f(0, 1); glVertex3f(x - s, y + s, z)
    glEnd()
    glutSwapBuffers()


def idle():
    step()
    glutPostRedisplay()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.6 * w / h, 0.6 * w / h, -0.6, 0.6, 1.5, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutInitWindowSize(120, 120)
glutCreateWindow(b"particles")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
