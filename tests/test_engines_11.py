"""Engine placement (format 1.1, issue #9 item 4a): each engine's thrust acts at a position
(x, y, z) ft from the c.g. in body axes (x forward, y right, z down) along a direction set by
cant (up) and toe (right), deg, so it makes forces in three axes and moments about the c.g.

Checked against things nobody here wrote:
* the moment of a force about a point, M = r x F (numpy.cross), and its textbook special cases:
  a thrust line offset z below the c.g. gives the pitching moment M = T z exactly; symmetric twins
  give no rolling or yawing moment; one engine out gives the yawing moment N = T y_e of the live
  engine (Etkin & Reid, *Dynamics of Flight*, 3rd ed., sec. on asymmetric thrust; Roskam,
  *Airplane Flight Dynamics* Part I, one-engine-inoperative trim), balanced in trim by rudder;
* Euler's equation for the rigid body with a spinning rotor, I w' = M - w x (I w + h), solved
  directly (numpy.linalg.solve) instead of the c1..c9 constants of eq. (7);
* every back end (interpreter, generated NumPy and C) agrees on the new model.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import MINI, MINI_ENGINE, assert_back_ends_agree, assert_back_ends_agree_at_single_states

from acdef.backends import backend
from acdef.backends.cache import find_compiler
from acdef.compile import build
from acdef.dynamics.plant import Plant
from acdef.dynamics.trim import trim
from acdef.errors import ModelError

#: test-only placement: engines 8 ft either side, 2 ft ahead of and 1.5 ft below the c.g.
YE, XE, ZE = 8.0, 2.0, 1.5

TWIN_CONTROLS = """\
  - {name: throttle_left, symbol: dthl, units: nd, min: 0, max: 1, trim_guess: 0.5, source: test}
  - {name: throttle_right, symbol: dthr, units: nd, min: 0, max: 1, trim_guess: 0.5, source: test}
"""
ONE_CONTROL = "  - {name: throttle, symbol: dth, units: nd, min: 0, max: 1, trim_guess: 0.5, source: test}\n"
ONE_ENGINE = ("  - {name: main, file: mini-engine.yaml, scale: 1.0, throttle: throttle, state: power,"
              " source: test}\n")


def twin(cant: float = 0.0, toe: float = 0.0, version: str = "1.1", ye: float = YE) -> str:
    """MINI (tests/conftest.py) with two placed engines, each on its own throttle."""
    t = MINI.replace("format_version: 1\n", f"format_version: {version}\n")
    assert ONE_CONTROL in t and ONE_ENGINE in t
    t = t.replace(ONE_CONTROL, TWIN_CONTROLS)
    eng = ""
    for side, y, sign in (("left", -ye, -1), ("right", ye, 1)):
        eng += (f"  - {{name: {side}, file: mini-engine.yaml, throttle: throttle_{side}, state: power_{side},"
                f" position: {{x: {XE}, y: {y}, z: {ZE}}}, orientation: {{cant: {cant}, toe: {sign * toe}}},"
                f" source: test}}\n")
    return t.replace(ONE_ENGINE, eng)


#: MINI_ENGINE in format 1.1 with rotating parts: H = sense * Ir * power (test-only numbers)
SPIN_ENGINE = MINI_ENGINE.replace("format_version: 1\n", "format_version: 1.1\n").replace(
    "values: {tmax: 15000}", "values: {tmax: 15000, Ir: 2.5, sense: 1}") + 'angular_momentum: "sense*Ir*power"\n'


def spinning(text: str, left_sense: float = 1.0) -> str:
    """A twin whose engines use SPIN_ENGINE (the left one turning with ``left_sense``), MINI's h_eng kept."""
    t = text.replace("file: mini-engine.yaml", "file: spin-engine.yaml")
    return t.replace("throttle: throttle_left,", f"throttle: throttle_left, parameters: {{sense: {left_sense}}},")


def single(engine_extra: str, version: str = "1.1") -> str:
    """MINI with its one engine given ``engine_extra`` keywords (e.g. a position)."""
    t = MINI.replace("format_version: 1\n", f"format_version: {version}\n")
    return t.replace("state: power, source: test}", f"state: power, {engine_extra} source: test}}")


def write(tmp_path, text: str, name: str = "ac.yaml"):
    (tmp_path / "mini-engine.yaml").write_text(MINI_ENGINE)
    (tmp_path / "spin-engine.yaml").write_text(SPIN_ENGINE)
    p = tmp_path / name
    p.write_text(text)
    return p


def state(plant: Plant, **values: float) -> np.ndarray:
    """A state vector: 500 ft/s at 10,000 ft, alpha 0.05 rad, given rates and power levels."""
    base = {"vt": 500.0, "alpha": 0.05, "beta": 0.02, "theta": 0.05, "h": 10000.0, "p": 0.1, "q": -0.05,
            "r": 0.2}
    base.update(values)
    return np.array([base.get(n, 0.0) for n in plant.state_names])


def controls(plant: Plant, **values: float) -> np.ndarray:
    return np.array([values.get(c.name, 0.0) for c in plant.built.controls])


def test_thrust_line_offset_gives_M_equal_T_times_offset(tmp_path):
    """An engine 1.5 ft below the c.g., thrust along +x: M = T * 1.5 exactly; q-dot gains M / Iy."""
    placed = Plant(build.load(write(tmp_path, single(f"position: {{z: {ZE}}},"), "placed.yaml")))
    plain = Plant(build.load(write(tmp_path, single(""), "plain.yaml")))
    x, u = state(placed, power=60.0), controls(placed, throttle=0.6)
    out, ref = placed.evaluate(x, u), plain.evaluate(x, u)
    T = out["thrust"]
    assert T == 15000 * 0.6 and out["thrust.M"] == T * ZE
    assert (out["thrust.X"], out["thrust.Y"], out["thrust.Z"], out["thrust.L"], out["thrust.N"]) == (T, 0, 0, 0, 0)
    # eq. (7): c7 = 1 / Iy (MINI: Iy = 55814)
    assert out["xdot.q"] - ref["xdot.q"] == pytest.approx(T * ZE / 55814, rel=1e-12)
    for k in ("xdot.vt", "xdot.alpha", "xdot.p", "xdot.r"):
        assert out[k] == ref[k]


def test_symmetric_twins_make_no_roll_or_yaw(tmp_path):
    plant = Plant(build.load(write(tmp_path, twin(cant=2.0, toe=3.0))))
    x = state(plant, power_left=70.0, power_right=70.0)
    out = plant.evaluate(x, controls(plant, throttle_left=0.7, throttle_right=0.7))
    assert out["thrust_left"] == out["thrust_right"] == 15000 * 0.7
    assert out["thrust.Y"] == 0.0 and out["thrust.L"] == 0.0 and out["thrust.N"] == 0.0
    assert out["thrust"] == 2 * 15000 * 0.7


def test_one_engine_out_gives_the_textbook_yawing_moment(tmp_path):
    """Right engine out (power 0): the left engine at y = -8 ft gives N = T * 8 ft, nose right."""
    plant = Plant(build.load(write(tmp_path, twin())))
    x = state(plant, power_left=80.0, power_right=0.0)
    out = plant.evaluate(x, controls(plant, throttle_left=0.8))
    T = 15000 * 0.8
    assert out["thrust_left"] == T and out["thrust_right"] == 0.0
    assert out["thrust.N"] == T * YE and out["thrust.M"] == T * ZE and out["thrust.L"] == 0.0


@pytest.mark.parametrize("cant,toe", [(0.0, 0.0), (4.0, 0.0), (-3.0, 2.5), (10.0, -7.0)])
def test_forces_and_moments_are_r_cross_F(tmp_path, cant, toe):
    """Each engine's force along (cos c cos t, cos c sin t, -sin c) and M = sum r x F (numpy.cross)."""
    plant = Plant(build.load(write(tmp_path, twin(cant, toe))))
    pl, pr = 90.0, 35.0
    out = plant.evaluate(state(plant, power_left=pl, power_right=pr),
                         controls(plant, throttle_left=0.9, throttle_right=0.35))
    F = np.zeros(3)
    M = np.zeros(3)
    for y, sign, power in ((-YE, -1, pl), (YE, 1, pr)):
        c, t = math.radians(cant), math.radians(sign * toe)
        # rotate +x by the cant (nose-up pitch: x -> x cos c - z sin c) and then the toe about z
        d = np.array([[math.cos(t), -math.sin(t), 0], [math.sin(t), math.cos(t), 0], [0, 0, 1]]) @ \
            np.array([math.cos(c), 0.0, -math.sin(c)])
        f = 15000 * power / 100 * d
        F += f
        M += np.cross([XE, y, ZE], f)
    got = [out[f"thrust.{k}"] for k in ("X", "Y", "Z", "L", "M", "N")]
    np.testing.assert_allclose(got, [*F, *M], rtol=1e-13, atol=1e-9)


def test_body_rates_solve_eulers_equation_with_thrust_moments(tmp_path):
    """p-dot, q-dot, r-dot equal a direct solve of I w' = M_aero + M_thrust - w x (I w + h)."""
    plant = Plant(build.load(write(tmp_path, twin(cant=3.0, toe=2.0))))
    x = state(plant, power_left=90.0, power_right=20.0)
    out = plant.evaluate(x, controls(plant, throttle_left=0.9, throttle_right=0.2, elevator=-2, rudder=4))
    Ix, Iy, Iz, Ixz, h_eng, S, b, cbar = 9496, 55814, 63100, 982, 160, 300, 30, 11.32
    inertia = np.array([[Ix, 0, -Ixz], [0, Iy, 0], [-Ixz, 0, Iz]])
    w = np.array([0.1, -0.05, 0.2])
    qS = out["qbar"] * S
    m_total = np.array([qS * b * out["Cl"] + out["thrust.L"], qS * cbar * out["Cm"] + out["thrust.M"],
                        qS * b * out["Cn"] + out["thrust.N"]])
    wdot = np.linalg.solve(inertia, m_total - np.cross(w, inertia @ w + [h_eng, 0, 0]))
    np.testing.assert_allclose([out["xdot.p"], out["xdot.q"], out["xdot.r"]], wdot, rtol=1e-12)
    assert abs(out["thrust.N"]) > 1e4  # the asymmetric thrust is exercised


def test_forces_enter_the_translational_equations(tmp_path):
    """u-dot, v-dot, w-dot (eq. 1) gain the thrust components over the mass (MINI: 20500 lb)."""
    placed = Plant(build.load(write(tmp_path, single("orientation: {cant: 5, toe: 3},"), "placed.yaml")))
    plain = Plant(build.load(write(tmp_path, single(""), "plain.yaml")))
    x, u = state(placed, power=50.0), controls(placed, throttle=0.5)
    out, ref = placed.evaluate(x, u), plain.evaluate(x, u)
    mass = 20500 / 32.174
    T = 7500.0
    c, t = math.radians(5), math.radians(3)
    for k, comp in (("udot", T * math.cos(c) * math.cos(t) - T), ("vdot", T * math.cos(c) * math.sin(t)),
                    ("wdot", -T * math.sin(c))):
        assert out[k] - ref[k] == pytest.approx(comp / mass, rel=1e-9, abs=1e-12)


def test_independent_throttles(tmp_path):
    """Each engine's command follows its own throttle control."""
    plant = Plant(build.load(write(tmp_path, twin())))
    x = state(plant, power_left=10.0, power_right=10.0)
    out = plant.evaluate(x, controls(plant, throttle_left=0.3, throttle_right=0.9))
    assert out["left.command"] == 30.0 and out["right.command"] == 90.0
    assert out["xdot.power_left"] == 5 * (30 - 10) and out["xdot.power_right"] == 5 * (90 - 10)


def test_one_engine_inoperative_trim_needs_rudder(tmp_path):
    """Right throttle 0: the trim balances N = T_left * 2 ft with rudder and sideslip; symmetric
    twins need neither.  (MINI's rudder power, Cn = -0.001 dr, is small: engines 2 ft out keep the
    rudder inside its limits.)  Straight flight, wings level (phi = 0, beta free)."""
    ye = 2.0
    plant = Plant(build.load(write(tmp_path, twin(ye=ye))))
    free = ["alpha", "beta", "theta", "p", "q", "r", "elevator", "aileron", "rudder"]
    sym = trim(plant, fix={"throttle_right": 0.5, "throttle_left": 0.5, "phi": 0.0}, free=[*free, "gamma"])
    oei = trim(plant, fix={"throttle_right": 0.0, "phi": 0.0}, free=[*free, "throttle_left"])
    assert sym.converged, sym.message
    assert oei.converged, oei.message
    rudder = [c.name for c in plant.built.controls].index("rudder")
    assert abs(sym.u[rudder]) < 1e-9
    out = plant.evaluate(oei.x, oei.u)
    assert out["thrust.N"] == pytest.approx(out["thrust_left"] * ye, rel=1e-12) and out["thrust_right"] == 0.0
    # yaw balance: qbar S b Cn + N_T = 0 (p = q = r = 0 in straight flight: no gyroscopic term)
    assert out["qbar"] * 300 * 30 * out["Cn"] + out["thrust.N"] == pytest.approx(0.0, abs=1e-3)
    assert out["thrust.N"] > 1e3 and oei.u[rudder] > 1.0  # Cn = -0.001 dr: +dr yaws the nose left


def test_placement_needs_format_1_1(tmp_path):
    t = single("position: {z: 1},", version="1")
    with pytest.raises(ModelError) as ei:
        build.load(write(tmp_path, t))
    (issue,) = ei.value.issues
    assert "needs format_version: 1.1" in issue.message and issue.code == "needs_1_1"
    line = next(k for k, ln in enumerate(t.splitlines(), 1) if "position:" in ln)
    assert issue.line == line and issue.col == t.splitlines()[line - 1].index("position") + 1


def test_unplaced_1_1_engines_pay_nothing(tmp_path, mini_yaml):
    """A 1.1 file without position/orientation builds the version-1 equations (bit-equal derivatives)."""
    v1 = Plant(build.load(mini_yaml))
    v11 = Plant(build.load(write(tmp_path, single(""))))
    x, u = state(v1, power=40.0), controls(v1, throttle=0.4, elevator=3)
    np.testing.assert_array_equal(v11.deriv(x, u), v1.deriv(x, u))
    assert "thrust.M" not in v11.evaluate(x, u)


@pytest.fixture(scope="module")
def placed_back_ends(tmp_path_factory):
    """The placed, spinning, counter-rotating twin in the interpreter, generated NumPy and C."""
    d = tmp_path_factory.mktemp("engines11")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("XDG_CACHE_HOME", str(d / "cache"))
        plant = Plant(build.load(write(d, spinning(twin(cant=2.0, toe=-1.5), left_sense=-1.0))))
        kinds = ["numpy"] + (["c"] if find_compiler() is not None else [])
        yield plant, [backend(plant, k) for k in kinds]


COMPARED = ("thrust.X", "thrust.Y", "thrust.Z", "thrust.L", "thrust.M", "thrust.N", "gyro.L", "gyro.M",
            "gyro.N", "left.angular_momentum")


def test_back_ends_agree_on_placed_engines_in_batches(placed_back_ends):
    plant, bes = placed_back_ends
    rng = np.random.default_rng(11)
    n = 200
    lo = [250, -0.3, -0.3, -1, -1, -1, -1.5, -1.5, -1.5, -1e4, -1e4, 0, 0, 0, -20]
    hi = [900, 0.3, 0.3, 1, 1, 1, 1.5, 1.5, 1.5, 1e4, 1e4, 30000, 100, 100, 20]
    x = rng.uniform(lo, hi, (n, plant.n))
    u = rng.uniform(plant.u_min, plant.u_max, (n, plant.m))
    assert_back_ends_agree(plant, bes, x, u, COMPARED, atol_deriv=1e-12)


def test_back_ends_agree_on_placed_engines_at_single_states(placed_back_ends):
    plant, bes = placed_back_ends
    lo = [5, -0.9, -0.8, -4, -1.5, -4, -3, -3, -3, -1e5, -1e5, -8000, -20, -20, -30]
    hi = [2500, 1.6, 0.8, 4, 1.5, 4, 3, 3, 3, 1e5, 1e5, 60000, 130, 130, 30]
    assert_back_ends_agree_at_single_states(plant, bes, lo, hi, COMPARED)


# -- each engine's own angular momentum (item 4b) ------------------------------------------------

def test_each_engines_spin_enters_eulers_equation(tmp_path):
    """I w' = M_aero + M_thrust - w x (I w + h_eng x_body + sum H_i d_i), H_i = sense_i * 2.5 * power_i
    from each engine's own state (direct solve, numpy), counter-rotating engines, canted and toed."""
    cant, toe = 3.0, 2.0
    plant = Plant(build.load(write(tmp_path, spinning(twin(cant, toe), left_sense=-1.0))))
    pl, pr = 90.0, 40.0
    x = state(plant, power_left=pl, power_right=pr)
    out = plant.evaluate(x, controls(plant, throttle_left=0.9, throttle_right=0.4, elevator=-2, rudder=4))
    Ix, Iy, Iz, Ixz, h_eng, S, b, cbar = 9496, 55814, 63100, 982, 160, 300, 30, 11.32
    inertia = np.array([[Ix, 0, -Ixz], [0, Iy, 0], [-Ixz, 0, Iz]])
    w = np.array([0.1, -0.05, 0.2])
    h = np.array([h_eng, 0.0, 0.0])
    for sign, sense, power in ((-1, -1.0, pl), (1, 1.0, pr)):
        c, t = math.radians(cant), math.radians(sign * toe)
        h += sense * 2.5 * power * np.array([math.cos(c) * math.cos(t), math.cos(c) * math.sin(t), -math.sin(c)])
    assert out["left.angular_momentum"] == -2.5 * pl and out["right.angular_momentum"] == 2.5 * pr
    np.testing.assert_allclose([out["h_engines.x"], out["h_engines.y"], out["h_engines.z"]], h - [h_eng, 0, 0],
                               rtol=1e-13)
    qS = out["qbar"] * S
    m_total = np.array([qS * b * out["Cl"] + out["thrust.L"], qS * cbar * out["Cm"] + out["thrust.M"],
                        qS * b * out["Cn"] + out["thrust.N"]])
    wdot = np.linalg.solve(inertia, m_total - np.cross(w, inertia @ w + h))
    np.testing.assert_allclose([out["xdot.p"], out["xdot.q"], out["xdot.r"]], wdot, rtol=1e-12)
    # the gyroscopic moment alone is -w x h (engines' part)
    np.testing.assert_allclose([out["gyro.L"], out["gyro.M"], out["gyro.N"]],
                               -np.cross(w, h - [h_eng, 0, 0]), rtol=1e-13)


def test_counter_rotating_twins_at_equal_rpm_cancel(tmp_path):
    plant = Plant(build.load(write(tmp_path, spinning(twin(cant=4.0), left_sense=-1.0))))
    x = state(plant, power_left=75.0, power_right=75.0)
    out = plant.evaluate(x, controls(plant, throttle_left=0.75, throttle_right=0.75))
    assert (out["gyro.L"], out["gyro.M"], out["gyro.N"]) == (0.0, 0.0, 0.0)


def test_an_engine_spin_equal_to_h_eng_reproduces_the_version_1_term(tmp_path, mini_yaml):
    """One unplaced engine with H = 160 slug ft^2/s and h_eng = 0 gives eq. (7) with h_eng = 160."""
    engine = SPIN_ENGINE.replace('"sense*Ir*power"', '"160"')
    (tmp_path / "h-engine.yaml").write_text(engine)
    t = single("").replace("h_eng: 160", "h_eng: 0").replace("file: mini-engine.yaml", "file: h-engine.yaml")
    v11 = Plant(build.load(write(tmp_path, t)))
    v1 = Plant(build.load(mini_yaml))
    x, u = state(v1, power=40.0), controls(v1, throttle=0.4, elevator=3)
    np.testing.assert_allclose(v11.deriv(x, u), v1.deriv(x, u), rtol=1e-14, atol=1e-15)


def test_angular_momentum_needs_a_1_1_engine_file(tmp_path):
    engine = MINI_ENGINE + 'angular_momentum: "2*power"\n'
    p = write(tmp_path, single(""))
    (tmp_path / "mini-engine.yaml").write_text(engine)
    with pytest.raises(ModelError) as ei:
        build.load(p)
    (issue,) = ei.value.issues
    assert issue.code == "needs_1_1" and issue.file.endswith("mini-engine.yaml")
    assert issue.line == len(engine.splitlines()) and "angular_momentum" in issue.message


def test_full_inertia_tensor_with_spinning_placed_engines(tmp_path):
    """With Ixy and Iyz (format 1.1 mass), thrust and gyroscopic moments of placed, spinning engines
    still give I w' = M_aero + M_thrust - w x (I w + h): direct solve with the full tensor
    J = [[Ix, -Ixy, -Ixz], [-Ixy, Iy, -Iyz], [-Ixz, -Iyz, Iz]] (products as positive integrals)."""
    Ixy, Iyz = 150.0, -80.0  # test-only products of inertia
    text = spinning(twin(3.0, 2.0), left_sense=-1.0).replace("Ixz: 982,", f"Ixz: 982, Ixy: {Ixy}, Iyz: {Iyz},")
    plant = Plant(build.load(write(tmp_path, text)))
    x = state(plant, power_left=70.0, power_right=30.0)
    out = plant.evaluate(x, controls(plant, throttle_left=0.7, throttle_right=0.3, elevator=-2, rudder=4))
    Ix, Iy, Iz, Ixz, h_eng, S, b, cbar = 9496, 55814, 63100, 982, 160, 300, 30, 11.32
    inertia = np.array([[Ix, -Ixy, -Ixz], [-Ixy, Iy, -Iyz], [-Ixz, -Iyz, Iz]])
    w = np.array([0.1, -0.05, 0.2])
    h = np.array([h_eng, 0.0, 0.0]) + [out["h_engines.x"], out["h_engines.y"], out["h_engines.z"]]
    qS = out["qbar"] * S
    m_total = np.array([qS * b * out["Cl"] + out["thrust.L"], qS * cbar * out["Cm"] + out["thrust.M"],
                        qS * b * out["Cn"] + out["thrust.N"]])
    wdot = np.linalg.solve(inertia, m_total - np.cross(w, inertia @ w + h))
    np.testing.assert_allclose([out["xdot.p"], out["xdot.q"], out["xdot.r"]], wdot, rtol=1e-12)
    assert abs(out["thrust.N"]) > 1e4 and np.abs(h[1:]).max() > 1.0  # asymmetric thrust and canted spin exercised
