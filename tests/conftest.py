"""Shared fixtures: a fresh pygl_soft context and the Mesa reference device.

Tests that compare against Mesa use the ``mesa`` fixture. It never skips: a
missing Mesa is an error with a message naming the packages to install.
"""
from pathlib import Path

import pytest

import pygl_soft


def pytest_collection_modifyitems(session, config, items):
    """Run the sampler modules (tests/test_sampler_*.py) first, the others after them in their order.

    The sampler tests compare with llvmpipe's sampler as a new process has it.
    Measured: after some draws into half-float attachments (the alpha test into
    RGBA16F; conformance/scenes_fbo.py's format-rgba16f-z32f), llvmpipe
    samples a negative denormal coordinate under CLAMP_TO_BORDER as negative
    in every context of the process, a new one included, and 190 sampler
    tests failed when they ran after tests/test_pipeline_fbo*.py.
    """
    items.sort(key=lambda item: 0 if Path(str(item.fspath)).name.startswith("test_sampler") else 1)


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
