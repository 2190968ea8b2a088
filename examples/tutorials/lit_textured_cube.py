"""A lit, textured, spinning cube: two lights, GL_COLOR_MATERIAL, a specular highlight, GL_MODULATE."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

FACES = (
    ((0.0, 0.0, 1.0), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
    ((0.0, 0.0, -1.0), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
    ((0.0, 1.0, 0.0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
    ((0.0, -1.0, 0.0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
    ((1.0, 0.0, 0.0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
    ((-1.0, 0.0, 0.0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))),
)
COLORS = ((1.0, 0.9, 0.8), (0.8, 1.0, 0.8), (0.8, 0.8, 1.0), (1.0, 1.0, 0.7), (1.0, 0.8, 1.0), (0.8, 1.0, 1.0))
TEXCOORDS = ((0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0))


def make_texture():
    # a brick-like pattern, 32x32 RGB
    img = np.zeros((32, 32, 3), np.uint8)
    img[:] = (170, 70, 50)
    img[::8, :] = (220, 220, 210)
    for row in range(4):
        offset = 0 if row % 2 == 0 else 8
        img[row * 8:(row + 1) * 8, offset::16] = (220, 220, 210)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    return tex


def init():
    make_texture()
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glClearColor(0.05, 0.05, 0.1, 1.0)
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.15, 0.15, 0.15, 1.0))
    # a white directional key light and a warm positional fill light
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.6, 0.4, 0.2, 1.0))
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0)


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    # the lights are placed in eye space (before the cube's transform)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (-2.0, -1.0, -2.0, 1.0))
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(300.0 * t, 1.0, 0.0, 0.0)
    glRotatef(190.0 * t, 0.0, 1.0, 0.0)
    glBegin(GL_QUADS)
    for (normal, quad), color in zip(FACES, COLORS):
        glNormal3fv(normal)
        glColor3fv(color)
        for tc, v in zip(TEXCOORDS, quad):
            glTexCoord2fv(tc)
            glVertex3fv(v)
    glEnd()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(128, 96)
glutCreateWindow(b"lit textured cube")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
