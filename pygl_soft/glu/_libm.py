"""glibc's double ``sin`` / ``cos`` as libGLU calls them, NaN sign included.

``math.sin`` raises on an infinity where C returns NaN; glibc returns ``x - x``
for non-finite arguments: the argument itself for a NaN, and the x86 default
NaN (sign bit set) for an infinity.
"""
import math

_DEFAULT_NAN = -math.nan  # x86 SSE's default NaN: 0xFFF8000000000000


def sin(x: float) -> float:
    """glibc sin(x)."""
    if math.isfinite(x):
        return math.sin(x)
    return x if math.isnan(x) else _DEFAULT_NAN


def cos(x: float) -> float:
    """glibc cos(x)."""
    if math.isfinite(x):
        return math.cos(x)
    return x if math.isnan(x) else _DEFAULT_NAN
