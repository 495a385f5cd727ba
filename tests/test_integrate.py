"""Integrators (section III): order of accuracy measured on a known ODE; AB3 starts with RK2."""

import numpy as np
import pytest

from acdef.dynamics.integrate import AB3, EULER, METHODS, RK2, RK4, integrate

W = 2.0


def f(x, u):
    # harmonic oscillator driven by u(t) = cos(t): x'' = -W^2 x + cos t
    return np.stack([x[..., 1], -W**2 * x[..., 0] + u[..., 0]], axis=-1)


def exact(t):
    # x(0) = 1, x'(0) = 0: x = A cos Wt + cos t / (W^2 - 1)
    a = 1.0 - 1.0 / (W**2 - 1)
    return a * np.cos(W * t) + np.cos(t) / (W**2 - 1)


def err(method, dt):
    t = np.arange(0, 2.0 + dt / 2, dt)
    x = integrate(f, np.array([1.0, 0.0]), t, lambda tt: np.array([np.cos(tt)]), method)
    return abs(x[-1, 0] - exact(t[-1]))


@pytest.mark.parametrize("method", ["euler", "rk2", "rk4", "ab3"])
def test_global_order_of_accuracy(method):
    order = METHODS[method].order
    e1, e2 = err(method, 0.01), err(method, 0.005)
    measured = np.log2(e1 / e2)
    assert measured == pytest.approx(order, abs=0.25)


def test_methods_are_data():
    assert RK4.b == (1 / 6, 1 / 3, 1 / 3, 1 / 6)
    assert RK2.c == (0.0, 0.5)  # eq. (24) evaluates u at t + dt/2
    assert AB3.beta == (23 / 12, -16 / 12, 5 / 12) and AB3.starter is RK2
    assert EULER.order == 1


def test_batch_equals_single():
    t = np.arange(0, 1.0, 0.01)
    def u(tt):
        return np.array([np.cos(tt)])

    single = integrate(f, np.array([1.0, 0.0]), t, u, "rk4")
    batch = integrate(f, np.array([[1.0, 0.0], [1.0, 0.0]]), t, lambda tt: np.array([[np.cos(tt)]] * 2), "rk4")
    np.testing.assert_array_equal(batch[:, 0], single)


def test_unknown_method():
    with pytest.raises(ValueError, match="unknown method"):
        integrate(f, np.array([1.0, 0.0]), np.arange(3.0), lambda t: np.array([0.0]), "rk45")
