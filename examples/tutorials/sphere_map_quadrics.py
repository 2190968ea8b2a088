"""Sphere-mapped quadrics: gluSphere, gluCylinder and gluDisk with GL_SPHERE_MAP texgen, as the classic lesson."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

quadric = None


def init():
    global quadric
    y, x = np.mgrid[0:64, 0:64]
    sky = np.clip(255 - y * 3, 60, 255)
    env = np.dstack([sky * 0.6, sky * 0.8, sky]).astype(np.uint8)
    env[40:] = (np.array([120, 90, 50]) + (x[40:, :, None] % 8) * 8).astype(np.uint8)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, env)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_2D)
    glEnable(GL_DEPTH_TEST)
    quadric = gluNewQuadric()
    gluQuadricNormals(quadric, GLU_SMOOTH)


def display():
    t = glutGet(GLUT_ELAPSED_TIME) / 1000.0
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.5, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glPushMatrix()
    glTranslatef(-1.3, 0.0, 0.0)
    glRotatef(40.0 * t, 0.0, 1.0, 0.0)
    gluSphere(quadric, 0.9, 20, 14)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.3, -0.8, 0.0)
    glRotatef(-90.0, 1.0, 0.0, 0.0)
    glRotatef(30.0 * t, 0.0, 0.0, 1.0)
    gluCylinder(quadric, 0.6, 0.3, 1.5, 16, 3)
    gluDisk(quadric, 0.0, 0.6, 16, 2)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / float(h), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(160, 100)
glutCreateWindow(b"sphere-mapped quadrics")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
