"""Table lookup: exact at nodes, linear between, each extrapolation mode (spec section II)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import RegularGridInterpolator

from acdef.backends.interp import prepare_table, table_array, table_scalar
from acdef.errors import EvaluationError
from acdef.ir import TableData


def make(values, *bps, mode="linear"):
    bps = [np.asarray(b, float) for b in bps]
    return prepare_table(TableData("T", bps, np.asarray(values, float), [mode] * len(bps)))


T1 = make([1.0, 3.0, 2.0, 6.0], [0, 1, 3, 4])


def test_exact_at_nodes_1d():
    for x, v in zip([0, 1, 3, 4], [1.0, 3.0, 2.0, 6.0]):
        assert table_scalar(T1, [float(x)]) == v
        assert table_array(T1, [np.array([x])])[0] == v


def test_linear_between_nodes_1d():
    assert table_scalar(T1, [2.0]) == pytest.approx(2.5)
    assert table_scalar(T1, [0.25]) == pytest.approx(1.5)


def test_linear_extrapolation_uses_the_end_segments():
    # section II: "extrapolated linearly using the nearest data points"
    assert table_scalar(T1, [5.0]) == pytest.approx(10.0)
    assert table_scalar(T1, [-1.0]) == pytest.approx(-1.0)


def test_clamp_holds_end_values():
    t = make([1.0, 3.0, 2.0, 6.0], [0, 1, 3, 4], mode="clamp")
    assert table_scalar(t, [5.0]) == 6.0
    assert table_scalar(t, [-1.0]) == 1.0
    assert table_array(t, [np.array([-9.0, 9.0])]).tolist() == [1.0, 6.0]


def test_error_mode_raises_outside_and_not_inside():
    t = make([1.0, 3.0], [0, 1], mode="error")
    assert table_scalar(t, [0.5]) == 2.0
    with pytest.raises(EvaluationError):
        table_scalar(t, [1.5])
    with pytest.raises(EvaluationError):
        table_array(t, [np.array([0.5, -0.1])])


grid = st.floats(-20, 60, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(grid, grid, st.floats(-5, 5))
def test_3d_matches_scipy_inside_and_scalar_equals_array(a, b, c):
    rng = np.random.default_rng(1)
    bp = ([-10, 0, 10, 25, 45], [-30, 0, 30], [-2, 0, 1, 3])
    v = rng.normal(size=(5, 3, 4))
    t = make(v, *bp)
    ref = RegularGridInterpolator(bp, v, method="linear", bounds_error=False, fill_value=None)
    s = table_scalar(t, [a, b, c])
    arr = table_array(t, [np.array([a]), np.array([b]), np.array([c])])[0]
    assert s == pytest.approx(arr, rel=1e-13, abs=1e-13)
    inside = -10 <= a <= 45 and -30 <= b <= 30 and -2 <= c <= 3
    if inside:
        assert s == pytest.approx(float(ref([[a, b, c]])[0]), rel=1e-11, abs=1e-11)


def test_2d_bilinear_by_hand():
    t = make([[0.0, 1.0], [2.0, 5.0]], [0, 1], [0, 1])
    # f(x, y) = 2x + y + 2xy at (0.5, 0.5) = 1 + 0.5 + 0.5
    assert table_scalar(t, [0.5, 0.5]) == pytest.approx(2.0)
    # linear extrapolation continues the bilinear form: (2, 0.5) -> 4 + 0.5 + 2
    assert table_scalar(t, [2.0, 0.5]) == pytest.approx(6.5)
