"""Keep the frame's large temporaries in the heap: glibc's malloc thresholds, set once per process.

A frame of the pipeline allocates and frees arrays of megabytes (a
fragment batch's coordinates, texels, colours). glibc serves a block that
large with a fresh ``mmap`` and returns it with ``munmap`` when freed (or
trims the heap top), so the next frame maps the pages afresh: measured on
the 512x512 pipeline benchmarks, some 6,000 page faults (24 MB) a frame,
7-12 ms of system time and colder caches, a fifth of the quad's time.

:func:`tune` fixes ``M_MMAP_THRESHOLD`` at 32 MiB (the most glibc's own
dynamic threshold reaches on 64-bit Linux) and ``M_TRIM_THRESHOLD`` at 128
MiB, so such blocks come from the heap and up to 128 MiB of freed memory is
kept there for the next frame: the effect of llvmpipe keeping its scene
and tile buffers between frames. It is process-wide (the same as setting
``MALLOC_MMAP_THRESHOLD_`` and ``MALLOC_TRIM_THRESHOLD_`` in the
environment): :func:`pygl_soft.create_context` calls it unless the
environment has ``PYGL_SOFT_TUNE_MALLOC=0``. Elsewhere than glibc it does
nothing.
"""
from __future__ import annotations

import os

__all__ = ["tune", "MMAP_THRESHOLD", "TRIM_THRESHOLD", "wanted"]

MMAP_THRESHOLD = 32 << 20
TRIM_THRESHOLD = 128 << 20
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3    # malloc.h
_done: bool | None = None


def wanted() -> bool:
    """False when the environment says ``PYGL_SOFT_TUNE_MALLOC=0`` (leave malloc as it is)."""
    return os.environ.get("PYGL_SOFT_TUNE_MALLOC", "1").strip() not in ("0", "no", "false", "off")


def tune(mmap_threshold: int = MMAP_THRESHOLD, trim_threshold: int = TRIM_THRESHOLD) -> bool:
    """Set glibc's ``M_MMAP_THRESHOLD`` and ``M_TRIM_THRESHOLD`` (``mallopt``); True if it took effect.

    The first call decides (later calls return its outcome): False where
    the C library is not glibc.
    """
    global _done
    if _done is not None:
        return _done
    import ctypes
    import ctypes.util

    _done = False
    name = ctypes.util.find_library("c")
    if name is None:
        return False
    try:
        libc = ctypes.CDLL(name)
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    _done = bool(mallopt(_M_MMAP_THRESHOLD, int(mmap_threshold))) and bool(mallopt(_M_TRIM_THRESHOLD,
                                                                                     int(trim_threshold)))
    return _done
