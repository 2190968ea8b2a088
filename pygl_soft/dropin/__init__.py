"""Run legacy PyOpenGL + GLUT programs unmodified, headless: ``pygl-soft run`` and ``pygl-soft compare``.

- :mod:`.finder` and :mod:`.pyopengl`: ``import OpenGL...`` resolves to
  pygl_soft, with PyOpenGL's conventions (error checking, extension modules);
- :mod:`.runner`: one program, one backend, one frame;
- :mod:`.compare`: the same program on pygl_soft and on real PyOpenGL + Mesa,
  the frames compared.
"""
