"""glGetTexImage and glTexImage2D over every (internal format, format, type), against Mesa.

The whole sweep is fast (about 15 s), so the test runs all of it: every
read-back pair of every internal format (two uploads each), and every
upload pair of every internal format read back in its natural pairs. The
known gaps (conformance/getteximage_sweep.py, KNOWN_UPLOAD_GAPS, empty at
present) are the only combinations allowed to differ, and their count is
pinned; combinations GL leaves undefined are not compared.
"""
from conformance import getteximage_sweep as G
from pygl_soft.core import enums as E


def test_every_readback_combination_is_byte_exact(mesa):
    tried, accepted, exact, mismatches = G.run()
    assert tried == 81624 and accepted > 15000
    assert not mismatches, f"{len(mismatches)} differ, first: {mismatches[:5]}"
    assert exact == accepted


def test_every_upload_combination_is_byte_exact_but_the_known_gaps(mesa):
    tried, accepted, exact, mismatches = G.run_uploads()
    assert tried == 41040 and accepted == 7582
    unexplained = [m for m in mismatches if (int(m[1], 16), int(m[2], 16)) not in G.KNOWN_UPLOAD_GAPS]
    assert not unexplained, f"{len(unexplained)} unexplained, first: {unexplained[:5]}"
    # The known gaps, with their current figures: a fix must update them.
    assert accepted - exact == len(mismatches) == 0, (accepted, exact, len(mismatches))
