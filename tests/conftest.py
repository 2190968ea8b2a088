"""Shared fixtures: a fresh pygl_soft context and the Mesa reference device.

Tests that compare against Mesa use the ``mesa`` fixture. It never skips: a
missing Mesa is an error with a message naming the packages to install.
"""
from pathlib import Path

import pytest

import pygl_soft


def pytest_collection_modifyitems(session, config, items):
    """Run the modules that compare denormals with a new process's llvmpipe first, the others after them.

    Those are the sampler modules (tests/test_sampler_*.py) and the pixel
    rectangles' (tests/test_pixelrect*.py: glDrawPixels' denormal float
    texels and depths). Measured: after some draws into half-float
    attachments (the alpha test into RGBA16F; conformance/scenes_fbo.py's
    format-rgba16f-z32f), llvmpipe stops flushing denormals in every context
    of the process, a new one included: a negative denormal coordinate under
    CLAMP_TO_BORDER samples as negative (190 sampler tests failed when they
    ran after tests/test_pipeline_fbo*.py), and glDrawPixels keeps denormal
    texels and depths (2 pixel-rectangle tests failed there). pygl_soft
    models a new process, as a program run on its own meets llvmpipe.
    """
    first = ("test_sampler", "test_pixelrect")
    items.sort(key=lambda item: 0 if Path(str(item.fspath)).name.startswith(first) else 1)


@pytest.fixture
def soft():
    """A fresh, current pygl_soft context (64x64); yields ``pygl_soft.GL``."""
    pygl_soft.create_context(64, 64)
    from pygl_soft import GL

    yield GL
    pygl_soft.make_current(None)


@pytest.fixture(scope="session")
def mesa():
    """``OpenGL.GL`` on a current llvmpipe context, error checking off.

    The context lives for the whole session: a test must create its own
    objects and leave the error flag clear (``mesa_clean`` does that).
    """
    from pygl_soft.reference import open_mesa

    return open_mesa()


@pytest.fixture
def mesa_clean(mesa):
    """``mesa`` with the error flag cleared before and checked clear after."""
    while mesa.glGetError():
        pass
    yield mesa
    while mesa.glGetError():
        pass
