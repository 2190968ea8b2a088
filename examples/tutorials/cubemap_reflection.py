"""A sphere reflecting a cube map through GL_REFLECTION_MAP texgen (the sphere tessellated by hand)."""
import math
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *

FACES = [GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X, GL_TEXTURE_CUBE_MAP_POSITIVE_Y,
         GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z]
COLOURS = [(230, 60, 60), (60, 230, 230), (60, 200, 60), (200, 60, 200), (60, 60, 230), (230, 230, 60)]


def init():
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex)
    for face, colour in zip(FACES, COLOURS):
        img = np.empty((16, 16, 3), np.uint8)
        img[:] = colour
        img[::4] = (255, 255, 255)
        img[:, ::4] = (255, 255, 255)
        glTexImage2D(face, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    for coord in (GL_S, GL_T, GL_R):
        glTexGeni(coord, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_GEN_R)
    glEnable(GL_TEXTURE_CUBE_MAP)
    glEnable(GL_DEPTH_TEST)


def sphere(stacks=12, slices=16):
    for i in range(stacks):
        lat0, lat1 = math.pi * (i / stacks - 0.5), math.pi * ((i + 1) / stacks - 0.5)
        glBegin(GL_QUAD_STRIP)
        for j in range(slices + 1):
            lon = 2 * math.pi * j / slices
            for lat in (lat1, lat0):
                x, y, z = math.cos(lat) * math.cos(lon), math.sin(lat), math.cos(lat) * math.sin(lon)
                glNormal3f(x, y, z)
                glVertex3f(x, y, z)
        glEnd()


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -3.5)
    glRotatef(25.0 * t, 0.3, 1.0, 0.0)
    sphere()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(112, 112)
glutCreateWindow(b"cube map reflection")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
