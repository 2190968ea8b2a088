"""Full-screen textured quads and the lecture's perspective rectangle through the GL API (conformance/scenes_quads.py).

Every min filter x mag filter x wrap (REPEAT, CLAMP, CLAMP_TO_EDGE) over
four geometries (the min/mag switch, minification, magnification, a
non-power-of-two texture on a non-square viewport), REPLACE and MODULATE,
RGBA8 mip chains; DECAL, BLEND and ADD; plus the 24 lecture cases. Every
pixel must equal Mesa's (PYGL_LONG=1: ten geometries, both environments).
"""
import pytest

from conformance import scenes_quads as Q


def _assert_pixel_exact(case):
    """Run ``case`` on both sides: its ``errors`` pair must be (0, 0) and every pixel equal Mesa's."""
    fig = Q.run_case(case)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)


@pytest.mark.mesa
@pytest.mark.parametrize("case", Q.quad_cases(), ids=lambda c: c.id)
def test_quad_pixel_exact(mesa, case):
    _assert_pixel_exact(case)


@pytest.mark.mesa
@pytest.mark.parametrize("case", Q.env_cases(), ids=lambda c: c.id)
def test_other_env_modes_pixel_exact(mesa, case):
    _assert_pixel_exact(case)


@pytest.mark.mesa
@pytest.mark.parametrize("case", Q.lecture_cases(), ids=lambda c: c.id)
def test_lecture_perspective_pixel_exact(mesa, case):
    _assert_pixel_exact(case)


def test_cases_cover_every_filter_and_wrap():
    cases = Q.quad_cases()
    assert {(c.min_filter, c.mag_filter, c.wrap) for c in cases} == {
        (a, b, w) for a in Q.MIN_FILTERS for b in Q.MAG_FILTERS for w in Q.WRAPS}
    assert {c.env for c in cases} == {"REPLACE", "MODULATE"}
    assert not Q.EXPECTED_FAILURES
