"""pygl_soft.core.allocator: glibc's malloc thresholds, set by the first context unless told not to."""
import ctypes.util

from pygl_soft.core import allocator


def test_tune_is_idempotent_and_takes_effect_on_glibc():
    first = allocator.tune()
    assert allocator.tune() is first
    assert first == (ctypes.util.find_library("c") is not None)


def test_environment_opt_out(monkeypatch):
    monkeypatch.setenv("PYGL_SOFT_TUNE_MALLOC", "0")
    assert not allocator.wanted()
    monkeypatch.setenv("PYGL_SOFT_TUNE_MALLOC", "1")
    assert allocator.wanted()
    monkeypatch.delenv("PYGL_SOFT_TUNE_MALLOC")
    assert allocator.wanted()
