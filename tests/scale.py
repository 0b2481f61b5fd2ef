"""The size of the heavy end-to-end tests: VESSELTUNE_TEST_SCALE (default 1)
multiplies their evaluation counts, horizons and ensemble sizes. scripts/sanitize
sets it below 1 for the sanitizer builds, many times slower than the release
build, so that the same code paths run there in a bounded time."""
import os

SCALE = float(os.environ.get("VESSELTUNE_TEST_SCALE", "1"))
if not 0 < SCALE <= 1:
    raise SystemExit("VESSELTUNE_TEST_SCALE must be in (0, 1], not %r" % os.environ["VESSELTUNE_TEST_SCALE"])


def scaled(n, least=1):
    """n times the scale, rounded, and at least `least` (what the test needs to mean anything)."""
    return max(least, int(round(n * SCALE)))
