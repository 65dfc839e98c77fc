"""ops.ARRAY.clip (the ufunc behind np.clip, called directly) gives np.clip's bits."""
from __future__ import annotations

import numpy as np
from hypothesis import given, strategies as st
from hypothesis.extra.numpy import arrays

from blocks.core.model import ops

floats = st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from([0.0, -0.0])
bounds = st.floats(allow_nan=False, allow_infinity=True) | st.sampled_from([0.0, -0.0])


@given(arrays(float, st.integers(0, 20), elements=floats), bounds, bounds,
       st.booleans())
def test_clip_is_np_clip_bit_for_bit(x, lo, hi, per_lane):
    if per_lane:  # bounds that differ by variant, as a swept saturation's
        lo, hi = np.full(x.shape, lo), np.full(x.shape, hi)
    got, want = ops.ARRAY.clip(x, lo, hi), np.clip(x, lo, hi)
    assert got.shape == want.shape
    assert np.array_equal(np.asarray(got).view(np.int64), np.asarray(want).view(np.int64))


def test_clip_of_a_scalar_and_of_nan():
    assert ops.ARRAY.clip(3.0, -1.0, 1.0) == np.clip(3.0, -1.0, 1.0) == 1.0
    assert np.isnan(ops.ARRAY.clip(np.array([np.nan]), -1.0, 1.0)).all()
