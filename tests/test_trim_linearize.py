"""Trim (Newton-Raphson, section III) and linearization (central differences, eq. 20)."""

import math

import numpy as np
import pytest

from acdef.dynamics.linearize import LinearModel, linearize, partitions, perturbations
from acdef.dynamics.plant import Plant
from acdef.dynamics.trim import trim


@pytest.fixture(scope="module")
def f16():
    return Plant.load("f16")


def test_f16_trim_matches_stevens_lewis_sea_level_case(f16):
    # Stevens & Lewis (1992) F-16 trim, sea level, VT = 502 ft/s, xcg = 0.35 (quoted in
    # ../shared/reference/README.md): alpha = 0.03691 rad, throttle = 0.1385, elevator = -0.7588 deg.
    # Morelli's tables differ from the book in two damping entries, so allow small differences.
    r = trim(f16, vt=502.0, h=0.0)
    assert r.converged
    assert r.x[1] == pytest.approx(0.03691, abs=1e-4)
    assert r.u[0] == pytest.approx(0.1385, abs=2e-4)
    assert r.u[1] == pytest.approx(-0.7588, abs=2e-3)


def test_f16_spec_climbing_turn_converges_below_1e8():
    # Section III example: Vt 500 ft/s, h 10,000 ft, gamma 20 deg, turn 3 deg/s, xcg 0.3
    pl = Plant.load("f16", {"mass.xcg": 0.3})
    r = trim(pl, 500.0, 10000.0, 20.0, 3.0)
    assert r.converged and r.iterations < 50
    assert max(abs(v) for v in r.residuals.values()) < 1e-8
    xd = pl.deriv(r.x, r.u)
    assert np.max(np.abs(xd[[0, 1, 2, 6, 7, 8]])) < 1e-8
    # the trimmed state really climbs at gamma and turns at psi-dot
    assert math.asin(xd[11] / 500.0) == pytest.approx(math.radians(20), abs=1e-9)
    assert xd[5] == pytest.approx(math.radians(3), abs=1e-9)
    # P_a = P_c during trim (tgear: 217.38 th - 117.38 above 0.77)
    th = r.u[0]
    pc = 64.94 * th if th <= 0.77 else 217.38 * th - 117.38
    assert r.x[12] == pytest.approx(pc, rel=1e-12)


def test_trim_respects_limits_and_reports_failure(f16):
    # 150 ft/s at 40,000 ft cannot be trimmed inside the elevator/throttle limits
    r = trim(f16, 150.0, 40000.0)
    assert not r.converged
    assert "did not converge" in r.message
    assert np.all(r.u >= f16.u_min) and np.all(r.u <= f16.u_max)


def test_trim_fixed_and_free_sets(f16):
    r = trim(f16, 500.0, 10000.0, free=["alpha", "theta", "throttle", "elevator"], fix={"aileron": 0.0})
    assert r.converged
    assert r.x[2] == 0.0 and r.u[2] == 0.0
    with pytest.raises(KeyError):
        trim(f16, 500.0, 10000.0, free=["nonsense"])


class LinearPlant:
    """xdot = A x + B u exactly: central differences must return A and B."""

    state_names = ["a", "b", "c"]
    control_names = ["u1", "u2"]

    def __init__(self):
        self.A = np.array([[-1.0, 2.0, 0.0], [0.5, -3.0, 1.0], [0.0, 0.0, -0.2]])
        self.B = np.array([[1.0, 0.0], [0.0, 2.0], [0.3, -0.1]])

    def deriv(self, X, U):
        return X @ self.A.T + U @ self.B.T + np.array([0.0, 0.0, 0.0]) * (X[..., :1] ** 2)


def test_linearize_recovers_analytic_linear_model():
    lp = LinearPlant()
    lm = linearize(lp, np.array([1.0, 0.0, -2.0]), np.array([0.0, 3.0]))
    np.testing.assert_allclose(lm.A, lp.A, atol=1e-12)
    np.testing.assert_allclose(lm.B, lp.B, atol=1e-12)
    np.testing.assert_array_equal(lm.C, np.eye(3))
    np.testing.assert_array_equal(lm.D, np.zeros((3, 2)))


def test_perturbation_rule_is_one_percent_or_001():
    np.testing.assert_array_equal(perturbations(np.array([500.0, 0.0, -2.0])), [5.0, 0.01, 0.02])


def test_linearize_quadratic_exact_with_central_differences():
    class Quad(LinearPlant):
        def deriv(self, X, U):
            return np.stack([X[..., 0] ** 2, X[..., 1] * U[..., 0], X[..., 2]], axis=-1)

    lm = linearize(Quad(), np.array([3.0, 2.0, 1.0]), np.array([4.0, 0.0]))
    assert lm.A[0, 0] == pytest.approx(6.0, rel=1e-12)  # d(x^2)/dx at 3
    assert lm.B[1, 0] == pytest.approx(2.0, rel=1e-12)


def test_modes_frequency_damping_time_constant():
    wn, zeta = 3.0, 0.4
    A = np.array([[0.0, 1.0, 0.0], [-wn**2, -2 * zeta * wn, 0.0], [0.0, 0.0, -0.5]])
    lm = LinearModel(A, np.zeros((3, 1)), np.eye(3), np.zeros((3, 1)), ["a", "b", "c"], ["u"], ["a", "b", "c"])
    modes = lm.modes()
    osc = [m for m in modes if m["kind"] == "oscillatory"][0]
    assert osc["wn"] == pytest.approx(wn) and osc["zeta"] == pytest.approx(zeta)
    real = [m for m in modes if m["kind"] == "real"][0]
    assert real["time_constant"] == pytest.approx(2.0)


def test_f16_level_trim_decouples_lon_and_lat(f16):
    r = trim(f16, 500.0, 10000.0)
    lm = linearize(f16, r.x, r.u)
    parts = partitions(f16, lm)
    assert parts["lon"].states[:4] == ["vt", "alpha", "theta", "q"]
    assert parts["lon"].controls == ["throttle", "elevator"]
    assert parts["lat"].controls == ["aileron", "rudder"]
    lon = [lm.states.index(s) for s in ("vt", "alpha", "theta", "q")]
    lat = [lm.states.index(s) for s in ("beta", "phi", "p", "r")]
    cross = lm.A[np.ix_(lon, lat)].copy()
    # the only lon<-lat coupling is the engine gyroscopic term of eq. (6): dq/dr = -h_eng / Iy
    assert cross[3, 3] == pytest.approx(-160.0 / 55814.0, rel=1e-6)
    cross[3, 3] = 0.0
    assert np.max(np.abs(cross)) < 1e-6
    lat_lon = lm.A[np.ix_(lat, lon)].copy()
    # and dr/dq = +c9 h_eng (with the c4 h_eng term in dp/dq)
    lat_lon[2:, 3] = 0.0
    assert np.max(np.abs(lat_lon)) < 1e-6
    # F-16 lateral: a lightly damped Dutch roll exists
    dr = [m for m in parts["lat"].modes() if m["kind"] == "oscillatory"]
    assert dr and 1.0 < dr[0]["wn"] < 6.0 and 0.0 < dr[0]["zeta"] < 0.6


def test_a_trim_result_is_an_operating_point_for_linearize(f16):
    r = trim(f16, 500.0, 10000.0)
    np.testing.assert_array_equal(linearize(f16, r).A, linearize(f16, r.x, r.u).A)
    with pytest.raises(TypeError):
        linearize(f16, r.x)
