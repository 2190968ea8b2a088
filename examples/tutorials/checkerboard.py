import sys
from OpenGL.GL import *
from OpenGL.GLUT import *
import numpy as np

angle = 0.0

def make_texture():
    img = np.zeros((64, 64, 3), np.uint8)
    c = ((np.arange(64)[:, None] // 8 + np.arange(64)[None, :] // 8) % 2).astype(bool)
    img[c] = (255, 255, 255)
    img[~c] = (200, 40, 40)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, img)
    return tex

def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1, 1, -1, 1, 1.5, 20)
    glMatrixMode(GL_MODELVIEW)

def display():
    glClearColor(0.1, 0.1, 0.2, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0, 0, -4)
    glRotatef(angle, 0.3, 1, 0.1)
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)
    for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)), ((-1, -1), (1, -1), (1, 1), (-1, 1))):
        glTexCoord2f(s, t); glVertex3f(x, y, 0)
    glEnd()
    glutSwapBuffers()

def idle():
    global angle
    angle = glutGet(GLUT_ELAPSED_TIME) * 0.05
    glutPostRedisplay()

def key(k, x, y):
    if k == b'\x1b':
        sys.exit(0)

glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(128, 96)
glutCreateWindow(b"checker")
make_texture()
glEnable(GL_DEPTH_TEST)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutKeyboardFunc(key)
glutMainLoop()
