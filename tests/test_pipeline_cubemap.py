"""Fixed-function cube maps and depth-texture comparison against Mesa llvmpipe (conformance/scenes_texgen.py).

* REFLECTION_MAP and NORMAL_MAP spheres into a cube map (seamless or not,
  NORMALIZE / RESCALE_NORMAL), a cube map sampled with explicit (s, t, r, q)
  (the direction is divided by q), texgen on unit 1 only;
* target precedence on a unit: CUBE_MAP over 3D over 2D over 1D, incomplete
  targets skipped;
* shadow lookups in fixed function: EYE_LINEAR S, T, R, Q through a light's
  texture matrix, and explicit coordinates on 1D (reference t/q) and 2D
  (reference r/q) depth textures and on a depth cube map (reference
  q * (1/q)), under each DEPTH_TEXTURE_MODE; the per-texture seamless flag.

Every pixel must equal Mesa's.
"""
import pytest

from conformance import scenes_texgen as T

CASES = ([c for c in T.sphere_cases() if c.mode != "SPHERE_MAP"] + T.cube_quad_cases() + T.multi_unit_cases()
         + T.precedence_cases() + T.shadow_cases() + T.shadow_quad_cases() + T.shadow_cube_cases())


@pytest.mark.mesa
@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_cube_and_shadow_pixel_exact(mesa, case):
    fig = T.run_case(case)
    assert fig.errors == (0, 0)
    assert fig.exact == fig.pixels, str(fig)


def test_every_scene_is_tested():

    covered = {c.id for c in CASES} | {c.id for c in T.sphere_cases() if c.mode == "SPHERE_MAP"} | {
        c.id for c in T.projected_cases()}
    assert covered == {c.id for c in T.all_cases()}
