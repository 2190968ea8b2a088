"""The pipeline benchmarks (conformance/bench_pipeline.py) run and draw Mesa's image: no timing is asserted."""
import pytest

from conformance import bench_pipeline as P


@pytest.mark.mesa
@pytest.mark.parametrize("name", P.BENCHMARKS)
def test_benchmark_frames_equal_mesa(mesa, name):
    fig = P.bench(name, repeat=1)
    assert fig["errors"] == (0, 0)
    assert fig["exact"] == fig["pixels"], fig["worst"]
    for key in ("ratio", "ratio_best", "ratio_paired"):
        assert fig[key] > 0
