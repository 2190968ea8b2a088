"""A slice of every scene module on a real window: pygl_soft's y-inverted window against a Mesa pbuffer.

conformance/scenes_window.py (main job family ``gl-window-y-inverted``):
Mesa draws window-system framebuffers y-inverted; ``flip_y=True`` makes
pygl_soft's window do the same, as ``pygl-soft run`` uses it.
"""
import pytest

from conformance import scenes_window as W

CASES = W.cases()[::5]


@pytest.mark.mesa
@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_scene_on_a_real_window(mesa, case):
    fig = W.run_case(case)
    assert fig.errors[0] == fig.errors[1]
    assert fig.exact == fig.pixels, str(fig)


def test_slice_covers_every_module():
    assert {c.module for c in CASES} == {c.module for c in W.cases()}
