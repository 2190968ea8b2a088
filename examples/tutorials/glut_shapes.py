"""GLUT's own objects: solid and wire shapes, a lit textured teapot, a stroke-font and a bitmap-font line, spinning."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

angle = 0.0


def init():
    # a checkerboard for the teapot: freeglut's solid teapot has texture coordinates (one square per patch)
    y, x = np.mgrid[0:16, 0:16]
    check = ((x // 4 + y // 4) % 2).astype(np.uint8)
    img = np.dstack([200 + 55 * check, 90 + 120 * check, 40 + 40 * check, np.full((16, 16), 255)]).astype(np.uint8)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glClearColor(0.08, 0.08, 0.15, 1.0)
    glEnable(GL_DEPTH_TEST)
    # one white directional light; glColor sets the solid shapes' ambient and diffuse material
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.25, 0.25, 0.25, 1.0))
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glEnable(GL_LIGHT0)


def at(x, y, z):
    glPushMatrix()
    glTranslatef(x, y, z)
    glRotatef(angle, 0.3, 1.0, 0.2)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glLightfv(GL_LIGHT0, GL_POSITION, (0.4, 0.7, 1.0, 0.0))
    glTranslatef(0.0, 0.0, -7.0)

    glEnable(GL_LIGHTING)
    glEnable(GL_TEXTURE_2D)
    glColor3f(1.0, 1.0, 1.0)
    at(0.0, 0.2, 0.0)
    glutSolidTeapot(0.9)
    glPopMatrix()
    glDisable(GL_TEXTURE_2D)
    glColor3f(1.0, 0.4, 0.25)
    at(2.2, 1.2, 0.0)
    glutSolidTorus(0.18, 0.45, 10, 18)
    glPopMatrix()
    glColor3f(0.85, 0.65, 1.0)
    at(2.2, -1.0, 0.0)
    glutSolidCone(0.45, 0.9, 10, 3)
    glPopMatrix()
    glDisable(GL_LIGHTING)

    glColor3f(0.25, 0.8, 1.0)
    at(-2.2, 1.2, 0.0)
    glutWireSphere(0.6, 12, 8)
    glPopMatrix()
    glColor3f(0.45, 1.0, 0.4)
    at(-2.2, -1.0, 0.0)
    glutWireCube(0.9)
    glPopMatrix()
    glColor3f(1.0, 0.85, 0.25)
    at(0.0, -1.6, 0.5)
    glScalef(0.4, 0.4, 0.4)
    glutWireIcosahedron()
    glPopMatrix()

    # a line of stroke text, flat on the screen
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    glOrtho(0, 160, 0, 120, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glLoadIdentity()
    glDisable(GL_DEPTH_TEST)
    glColor3f(1.0, 1.0, 1.0)
    glTranslatef(4.0, 4.0, 0.0)
    glScalef(0.09, 0.09, 1.0)
    glutStrokeString(GLUT_STROKE_ROMAN, b"freeglut")
    glLoadIdentity()
    glColor3f(1.0, 0.85, 0.25)
    glRasterPos2f(56.0, 104.0)
    glutBitmapString(GLUT_BITMAP_HELVETICA_18, b"teapot")
    glEnable(GL_DEPTH_TEST)
    glPopMatrix()
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glMatrixMode(GL_MODELVIEW)
    glutSwapBuffers()


def idle():
    global angle
    angle = glutGet(GLUT_ELAPSED_TIME) * 0.5
    glutPostRedisplay()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.55 * w / h, 0.55 * w / h, -0.55, 0.55, 1.5, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 120)
glutCreateWindow(b"glut shapes")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
