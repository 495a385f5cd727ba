"""The 6-DOF equations against hand-computed cases from section II, eqs. (1)-(12)."""

import math

import numpy as np
import pytest

from acdef.compile.eom import G0, inertia_constants
from acdef.dynamics.plant import Plant


def rho_ref(h):  # eq. (12), written out here independently
    return 0.002377 * (1 - 0.703e-5 * h) ** 4.14


@pytest.mark.parametrize("h", [0.0, 10000.0, 34999.0, 35000.0, 45000.0])
def test_atmosphere_eq12(mini_yaml, h):
    pl = Plant.load(mini_yaml)
    x = pl.default_x()
    x[0], x[11] = 600.0, h
    out = pl.evaluate(x, pl.default_u())
    tstar = 1 - 0.703e-5 * h
    a = math.sqrt(1.4 * 1716.3 * 390) if h >= 35000 else math.sqrt(1.4 * 1716.3 * 519 * tstar)
    assert out["rho"] == pytest.approx(rho_ref(h), rel=1e-14)
    assert out["mach"] == pytest.approx(600.0 / a, rel=1e-14)
    assert out["qbar"] == pytest.approx(0.5 * rho_ref(h) * 600.0**2, rel=1e-14)


def test_sea_level_density_and_mach(mini_yaml):
    # eq. (12) at h = 0: rho = 0.002377 slug/ft^3, a = sqrt(1.4*1716.3*519) = 1116.7 ft/s (the model's numbers)
    pl = Plant.load(mini_yaml)
    x = pl.default_x()
    x[0], x[11] = 1116.72, 0.0
    out = pl.evaluate(x, pl.default_u())
    assert out["rho"] == 0.002377
    assert out["mach"] == pytest.approx(1.0, abs=1e-5)
    assert out["qbar"] == pytest.approx(0.5 * 0.002377 * 1116.72**2, rel=1e-14)


def reference_xdot(x, c, T, ac):
    """Equations (1), (4)-(9) coded directly from the report, for comparison."""
    vt, al, be, ph, th, ps, p, q, r = x[:9]
    g = G0
    m = ac.mass.weight / g
    S, b, cb = ac.geometry.S, ac.geometry.b, ac.geometry.cbar
    qbar = 0.5 * rho_ref(x[11]) * vt**2
    u, v, w = vt * math.cos(al) * math.cos(be), vt * math.sin(be), vt * math.sin(al) * math.cos(be)
    ud = r * v - q * w - g * math.sin(th) + (qbar * S * c["CX"] + T) / m
    vd = p * w - r * u + g * math.cos(th) * math.sin(ph) + qbar * S * c["CY"] / m
    wd = q * u - p * v + g * math.cos(th) * math.cos(ph) + qbar * S * c["CZ"] / m
    vtd = (u * ud + v * vd + w * wd) / vt
    ald = (u * wd - w * ud) / (u * u + w * w)
    bed = (vt * vd - v * vtd) / (vt**2 * math.sqrt(1 - (v / vt) ** 2))
    Ix, Iy, Iz, Ixz, he = ac.mass.Ix, ac.mass.Iy, ac.mass.Iz, ac.mass.Ixz, ac.mass.h_eng
    # solve eq. (2) as a linear system rather than through c1..c9
    L = qbar * S * b * c["Cl"] - q * r * (Iz - Iy) + q * p * Ixz
    M = qbar * S * cb * c["Cm"] - p * r * (Ix - Iz) - (p * p - r * r) * Ixz - r * he
    N = qbar * S * b * c["Cn"] - p * q * (Iy - Ix) - q * r * Ixz + q * he
    pd, rd = np.linalg.solve([[Ix, -Ixz], [-Ixz, Iz]], [L, N])
    qd = M / Iy
    phd = p + math.tan(th) * (q * math.sin(ph) + r * math.cos(ph))
    thd = q * math.cos(ph) - r * math.sin(ph)
    psd = (q * math.sin(ph) + r * math.cos(ph)) / math.cos(th)
    sps, cps, sth, cth, sph, cph = math.sin(ps), math.cos(ps), math.sin(th), math.cos(th), math.sin(ph), math.cos(ph)
    xed = u * cps * cth + v * (cps * sth * sph - sps * cph) + w * (cps * sth * cph + sps * sph)
    yed = u * sps * cth + v * (sps * sth * sph + cps * cph) + w * (sps * sth * cph - cps * sph)
    hd = u * sth - v * cth * sph - w * cth * cph
    return np.array([vtd, ald, bed, phd, thd, psd, pd, qd, rd, xed, yed, hd])


@pytest.mark.parametrize("seed", range(8))
def test_rigid_body_derivatives_match_equations_1_to_9(mini_yaml, seed):
    rng = np.random.default_rng(seed)
    pl = Plant.load(mini_yaml)
    x = pl.default_x()
    x[:12] = [rng.uniform(200, 900), rng.uniform(-0.3, 0.6), rng.uniform(-0.3, 0.3), rng.uniform(-3, 3),
              rng.uniform(-1.4, 1.4), rng.uniform(-3, 3), rng.uniform(-1, 1), rng.uniform(-1, 1),
              rng.uniform(-1, 1), 0.0, 0.0, rng.uniform(0, 40000)]
    x[12] = rng.uniform(0, 100)
    u = np.array([rng.uniform(0, 1), rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20)])
    out = pl.evaluate(x, u)
    got = pl.deriv(x, u)[:12]
    want = reference_xdot(x, out, out["thrust"], pl.built.aircraft)
    np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-10)


def test_c8_follows_from_eq2_not_the_garbled_print():
    # spec text prints c8 = ((Ix-Iy)Ix - Ixz^2)/Gamma; r-dot from eq. (2) has + Ixz^2 (Stevens & Lewis)
    Ix, Iy, Iz, Ixz = 9496.0, 55814.0, 63100.0, 982.0
    gam = Ix * Iz - Ixz**2
    assert inertia_constants(Ix, Iy, Iz, Ixz)[7] == pytest.approx(((Ix - Iy) * Ix + Ixz**2) / gam)


def test_inertia_constants_invert_eq2():
    Ix, Iy, Iz, Ixz = 9496.0, 55814.0, 63100.0, 982.0  # F-16, Table 1
    c = inertia_constants(Ix, Iy, Iz, Ixz)
    # c3, c4, c9 are the inverse of [[Ix, -Ixz], [-Ixz, Iz]]
    inv = np.linalg.inv([[Ix, -Ixz], [-Ixz, Iz]])
    assert c[2] == pytest.approx(inv[0, 0]) and c[3] == pytest.approx(inv[0, 1]) and c[8] == pytest.approx(inv[1, 1])
    assert c[6] == 1 / Iy


def test_gyroscopic_term_couples_pitch_and_yaw(mini_yaml):
    # eq. (2): -r h_eng in the pitch equation, +q h_eng in the yaw equation
    pl = Plant.load(mini_yaml, {"mass.h_eng": 0.0})
    pl2 = Plant.load(mini_yaml, {"mass.h_eng": 1000.0})
    x = pl.default_x()
    x[8] = 0.1  # r
    u = pl.default_u()
    dq = pl2.deriv(x, u)[7] - pl.deriv(x, u)[7]
    assert dq == pytest.approx(-0.1 * 1000.0 / 55814.0, rel=1e-9)


def test_theta_is_kept_off_90_degrees(mini_yaml):
    pl = Plant.load(mini_yaml)
    x = pl.default_x()
    x[4] = math.pi / 2
    x[7] = 0.1
    xd = pl.deriv(x, pl.default_u())
    assert np.all(np.isfinite(xd))
    # |1/cos(theta)| is limited to about 5730 (spec): psi-dot = q sin(phi)... here q=0.1, phi=0 -> 0; use r
    x[7], x[8] = 0.0, 1.0
    psidot = pl.deriv(x, pl.default_u())[5]
    assert 5000 < abs(psidot) < 6000


def test_single_state_and_batch_are_one_code_path(mini_yaml):
    pl = Plant.load(mini_yaml)
    rng = np.random.default_rng(3)
    X = np.repeat(pl.default_x()[None], 5, axis=0)
    X[:, 1] = rng.uniform(-0.2, 0.5, 5)
    U = np.repeat(pl.default_u()[None], 5, axis=0)
    batch = pl.deriv(X, U)
    for i in range(5):
        np.testing.assert_allclose(pl.deriv(X[i], U[i]), batch[i], rtol=1e-14, atol=1e-14)


def test_body_accelerations_eq10(mini_yaml):
    pl = Plant.load(mini_yaml)
    x, u = pl.default_x(), pl.default_u()
    out = pl.evaluate(x, u)
    mg = pl.built.aircraft.mass.weight
    qS = out["qbar"] * pl.built.aircraft.geometry.S
    assert out["ax"] == pytest.approx((qS * out["CX"] + out["thrust"]) / mg, rel=1e-9)
    assert out["az"] == pytest.approx(qS * out["CZ"] / mg, rel=1e-9)
    assert out["nz"] == -out["az"]
