"""Propeller engines (format 1.1, issue #9 item 4c): an engine file's ``propeller:`` block, the
propeller rpm a state of its own from the power balance I dOmega/dt = Q_engine - Q_prop.

Checked against things nobody here wrote:
* the propeller relations T = CT rho n^2 D^4, P = CP rho n^3 D^5, J = V/(nD) (McCormick,
  *Aerodynamics, Aeronautics and Flight Mechanics*, 2nd ed., ch. 6; JSBSim's FGPropeller uses the
  same), applied by hand in the test to JSBSim's c172p propeller tables (prop_75in2f.xml; the
  test compares the copy below with the installed jsbsim package's file when it is installed);
* momentum theory of the actuator disc, T = 2 rho A (V + v_i) v_i, so static v_i = sqrt(T/(2 rho A))
  (McCormick ch. 6; Glauert);
* JSBSim's FGPropeller itself (when jsbsim is installed), on its c172p at three (J, rpm, altitude);
* the Gagg-Ferrar altitude factor of a normally aspirated piston engine, P/P_SL = sigma - (1 - sigma)/7.55
  (Gagg & Ferrar 1934, as given by Gudmundsson, *General Aviation Aircraft Design*, 2014, sec. 7.2);
* every back end (interpreter, generated NumPy and C) agrees on the model.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from conftest import MINI, assert_back_ends_agree, assert_back_ends_agree_at_single_states

from acdef.backends import backend
from acdef.backends.cache import find_compiler
from acdef.compile import build
from acdef.dynamics.plant import Plant
from acdef.dynamics.simulate import simulate
from acdef.dynamics.trim import trim
from acdef.errors import ModelError

#: JSBSim's prop_75in2f.xml (the c172p's propeller): J, CT and J, CP (the tables in use, not the comments)
CT_J = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9,
        2.0, 2.1, 2.2, 2.3, 5.0]
CT = [0.073, 0.073, 0.072, 0.071, 0.069, 0.066, 0.062, 0.055, 0.045, 0.034, 0.024, 0.013, -0.006, -0.013,
      -0.024, -0.034, -0.045, -0.055, -0.062, -0.066, -0.069, -0.071, -0.072, -0.073, -0.073]
CP_J = CT_J[:-1] + [2.4, 5.0]
CP = [0.0660, 0.0700, 0.0700, 0.0660, 0.0600, 0.0530, 0.0501, 0.0469, 0.0426, 0.0360, 0.0282, 0.0191, 0.0155,
      0.0191, 0.0282, 0.0360, 0.0426, 0.0469, 0.0501, 0.0516, 0.0525, 0.0525, 0.0522, 0.0511, 0.0504, 0.0493]
D, I_PROP = 75.0 / 12, 1.67  # ft, slug ft^2 (prop_75in2f.xml)
HP_MAX, RPM_MAX = 160.0, 2700.0  # test-only engine numbers
RHO0 = 0.0023769  # slug/ft^3, sea-level standard (the atmosphere of eq. 12)

PROP_ENGINE = f"""\
format_version: 1.1
kind: engine
meta:
  name: Propeller test engine
  references:
    - {{id: test, citation: "test-only engine; propeller tables from JSBSim prop_75in2f.xml"}}
constants:
  - {{source: test, values: {{hp_max: {HP_MAX}, rpm_max: {RPM_MAX}}}}}
tables:
  CT:
    axes: [{{name: J, breakpoints: {CT_J}, extrapolate: clamp}}]
    data: {CT}
    source: test
  CP:
    axes: [{{name: J, breakpoints: {CP_J}, extrapolate: clamp}}]
    data: {CP}
    source: test
variables:
  sigma: "rho/{RHO0}"
command: "100*throttle"
power_dot: "5*(command - power)"
thrust: "prop_thrust"
propeller:
  diameter: {D!r}
  ct: "CT(J)"
  cp: "CP(J)"
  inertia: {I_PROP}
  power_hp: "hp_max*power/100*min(engine_rpm/rpm_max, 1)*(sigma - (1 - sigma)/7.55)"
  initial_rpm: 2400
"""

LIGHT = (MINI.replace("format_version: 1\n", "format_version: 1.1\n")
         .replace("geometry: {S: 300, b: 30, cbar: 11.32, source: test}",
                  "geometry: {S: 174, b: 36, cbar: 4.9, source: test}")
         .replace("weight: 20500, Ix: 9496, Iy: 55814, Iz: 63100, Ixz: 982,",
                  "weight: 1600, Ix: 948, Iy: 1346, Iz: 1967, Ixz: 0,")
         .replace("h_eng: 160, ", "")
         .replace("file: mini-engine.yaml, scale: 1.0, throttle: throttle, state: power,",
                  "file: prop-engine.yaml, throttle: throttle, state: power, rpm_state: rpm, position: {z: 1.0},")
         .replace("trim: {vt: 500, h: 10000}", "trim: {vt: 150, h: 3000}")
         .replace('thrust_lb: "thrust"', 'thrust_lb: "thrust"\n  wash: "v_induced_main"'))


def write(tmp_path: Path, aircraft: str = LIGHT, engine: str = PROP_ENGINE) -> Path:
    (tmp_path / "prop-engine.yaml").write_text(engine)
    p = tmp_path / "light.yaml"
    p.write_text(aircraft)
    return p


def state(plant: Plant, **values: float) -> np.ndarray:
    base = {"vt": 150.0, "alpha": 0.08, "beta": 0.03, "theta": 0.08, "h": 3000.0, "q": 0.02, "r": 0.1,
            "power": 75.0, "rpm": 2400.0}
    base.update(values)
    return np.array([base.get(n, 0.0) for n in plant.state_names])


def controls(plant: Plant, **values: float) -> np.ndarray:
    base = {"throttle": 0.75}
    base.update(values)
    return np.array([base.get(c.name, 0.0) for c in plant.built.controls])


@pytest.fixture(scope="module")
def plant(tmp_path_factory) -> Plant:
    return Plant(build.load(write(tmp_path_factory.mktemp("prop"))))


def by_hand(out: dict, vt: float, alpha: float, beta: float, rpm: float, power: float) -> dict[str, float]:
    """The propeller relations applied to the tables with numpy (clamped ends, as the file says)."""
    rho = out["rho"]
    V = vt * math.cos(alpha) * math.cos(beta)  # u: the thrust line is +x body
    n = rpm / 60
    nf = max(rpm, 60.0) / 60
    J = V / (nf * D)
    ct, cp = np.interp(J, CT_J, CT), np.interp(J, CP_J, CP)
    T = ct * rho * n**2 * D**4
    q_prop = cp * rho * n**3 * D**5 / (2 * math.pi * n) if n else 0.0
    sigma = rho / RHO0
    hp = HP_MAX * power / 100 * min(rpm / RPM_MAX, 1) * (sigma - (1 - sigma) / 7.55)
    q_eng = 550 * hp / (2 * math.pi * nf)
    area = math.pi * D**2 / 4
    v_i = 0.5 * (-V + math.sqrt(max(V * V + 2 * T / (rho * area), 0.0)))
    rpm_dot = (q_eng - q_prop) / I_PROP * 60 / (2 * math.pi)
    return {"J": J, "T": T, "Q": q_prop, "hp": hp, "Qe": q_eng, "rpm_dot": rpm_dot, "v_i": v_i}


@pytest.mark.parametrize("vt, h, rpm, power", [(150.0, 3000.0, 2400.0, 75.0), (80.0, 0.0, 2700.0, 100.0),
                                               (200.0, 8000.0, 2100.0, 40.0), (120.0, 5000.0, 1800.0, 60.0)])
def test_thrust_torque_and_rpm_rate_follow_the_propeller_relations(plant, vt, h, rpm, power):
    x = state(plant, vt=vt, h=h, rpm=rpm, power=power)
    out = plant.evaluate(x, controls(plant))
    want = by_hand(out, vt, 0.08, 0.03, rpm, power)
    assert out["main.J"] == pytest.approx(want["J"], rel=1e-13)
    assert out["main.prop_thrust"] == pytest.approx(want["T"], rel=1e-12)
    assert out["thrust_main"] == pytest.approx(want["T"], rel=1e-12)
    assert out["main.prop_torque"] == pytest.approx(want["Q"], rel=1e-12)
    assert out["main.shaft_power_hp"] == pytest.approx(want["hp"], rel=1e-12)
    assert out["main.engine_torque"] == pytest.approx(want["Qe"], rel=1e-12)
    assert out["xdot.rpm"] == pytest.approx(want["rpm_dot"], rel=1e-12, abs=1e-9)
    assert out["main.v_induced"] == pytest.approx(want["v_i"], rel=1e-12)
    assert out["wash"] == out["main.v_induced"]  # the aircraft's expressions see v_induced_main
    # the thrust acts 1 ft below the c.g.: M = T * 1 ft
    assert out["thrust.M"] == pytest.approx(want["T"], rel=1e-12)


def test_a_worked_point_by_arithmetic(plant):
    """Sea level, V = 0 (vt tiny is not 0: use alpha = 90 deg so u = 0), 2400 rpm: J = 0, CT = 0.073,
    n = 40 rev/s, T = 0.073 * 0.0023769 * 1600 * 6.25^4 = 423.6 lb; CP = 0.066,
    Q = 0.066 * 0.0023769 * 1600 * 6.25^5 / (2 pi) = 381.0 ft lb (to the atmosphere's rho, 1e-4)."""
    x = state(plant, vt=1.0, alpha=math.pi / 2, beta=0.0, h=0.0, rpm=2400.0)
    out = plant.evaluate(x, controls(plant))
    assert abs(out["main.J"]) < 1e-15
    assert out["main.prop_thrust"] == pytest.approx(0.073 * RHO0 * 1600 * 6.25**4, rel=1e-4)
    assert out["main.prop_thrust"] == pytest.approx(423.6, rel=1e-4)
    assert out["main.prop_torque"] == pytest.approx(381.0, rel=1e-4)


def test_induced_velocity_is_momentum_theory(plant):
    """v_i solves T = 2 rho A (V + v_i) v_i; static, v_i = sqrt(T / (2 rho A))."""
    area = math.pi * D**2 / 4
    for vt, alpha in ((1.0, math.pi / 2), (60.0, 0.0), (150.0, 0.05)):
        out = plant.evaluate(state(plant, vt=vt, alpha=alpha, beta=0.0, h=0.0), controls(plant))
        T, rho, v_i = out["main.prop_thrust"], out["rho"], out["main.v_induced"]
        V = vt * math.cos(alpha)
        assert T > 0 and v_i > 0
        assert 2 * rho * area * (V + v_i) * v_i == pytest.approx(T, rel=1e-12)
        if alpha == math.pi / 2:
            assert v_i == pytest.approx(math.sqrt(T / (2 * rho * area)), rel=1e-12)


def test_zero_rpm_divides_by_nothing(plant):
    """n -> 0: J and Q_engine use max(rpm, 60); thrust and prop torque vanish, the start-up torque is finite."""
    out = plant.evaluate(state(plant, rpm=0.0), controls(plant))
    assert out["main.prop_thrust"] == 0.0 and out["main.prop_torque"] == 0.0
    assert out["main.angular_momentum"] == 0.0 and out["main.v_induced"] == 0.0
    assert out["main.shaft_power_hp"] == 0.0  # min(engine_rpm/rpm_max, 1) = 0 at rest
    for k in ("main.J", "main.engine_torque", "xdot.rpm"):
        assert math.isfinite(out[k])
    out = plant.evaluate(state(plant, rpm=30.0), controls(plant))
    assert out["main.engine_torque"] == pytest.approx(550 * out["main.shaft_power_hp"] / (2 * math.pi), rel=1e-12)


def test_gagg_ferrar_altitude_factor(plant):
    """At 8000 ft, sigma = rho/rho0 and the power is the sea-level power times sigma - (1 - sigma)/7.55."""
    sl = plant.evaluate(state(plant, h=0.0), controls(plant))
    hi = plant.evaluate(state(plant, h=8000.0), controls(plant))
    sigma = hi["rho"] / sl["rho"]
    assert 0.78 < sigma < 0.80  # the standard atmosphere at 8000 ft: 0.786
    for out in (sl, hi):
        s = out["rho"] / RHO0  # the file's sigma, to its rho0
        assert out["main.shaft_power_hp"] == pytest.approx(HP_MAX * 0.75 * (2400 / RPM_MAX) * (s - (1 - s) / 7.55),
                                                           rel=1e-12)


def test_angular_momentum_is_I_omega_and_makes_the_gyroscopic_moment(plant):
    out = plant.evaluate(state(plant, rpm=2400.0, p=0.0, q=0.0, r=0.2), controls(plant))
    H = I_PROP * 2400 * 2 * math.pi / 60
    assert out["main.angular_momentum"] == pytest.approx(H, rel=1e-14)
    # -w x h with h = (H, 0, 0), w = (0, 0, r): (0, -r H, 0): a right yaw pitches the nose down
    assert out["gyro.M"] == pytest.approx(-0.2 * H, rel=1e-14)
    assert out["gyro.L"] == 0.0 and out["gyro.N"] == 0.0


def test_trim_holds_rpm_at_equilibrium(plant):
    """Trim frees rpm and adds rpm_dot = 0: engine torque equals propeller torque at the trim."""
    res = trim(plant)
    rpm = res.x[plant.state_names.index("rpm")]
    out = plant.evaluate(res.x, res.u)
    assert 1000 < rpm < 3000
    assert abs(out["xdot.rpm"]) < 1e-6
    assert out["main.engine_torque"] == pytest.approx(out["main.prop_torque"], rel=1e-8)
    assert out["main.prop_thrust"] > 0


def test_tables_are_jsbsims_c172p_propeller():
    """The tables above are those of the installed JSBSim's prop_75in2f.xml (when jsbsim is installed)."""
    jsbsim = pytest.importorskip("jsbsim")
    f = Path(jsbsim.__file__).parent / "engine" / "prop_75in2f.xml"
    root = ET.parse(f).getroot()
    assert float(root.findtext("diameter")) / 12 == D and float(root.findtext("ixx")) == I_PROP
    tables = {t.get("name"): np.array(t.findtext("tableData").split(), float).reshape(-1, 2)
              for t in root.findall("table")}
    np.testing.assert_array_equal(tables["C_THRUST"], np.column_stack([CT_J, CT]))
    np.testing.assert_array_equal(tables["C_POWER"], np.column_stack([CP_J, CP]))


def jsbsim_c172p(jsbsim, h: float, u: float, throttle: float) -> dict[str, float]:
    """JSBSim's c172p, engine running, 20 steps from (h ft, u ft/s, level): FGPropeller's state."""
    f = jsbsim.FGFDMExec(None)
    f.set_debug_level(0)
    f.load_model("c172p")
    for k, v in (("ic/h-sl-ft", h), ("ic/u-fps", u), ("ic/v-fps", 0), ("ic/w-fps", 0), ("ic/theta-deg", 0)):
        f[k] = v
    f.run_ic()
    f["propulsion/set-running"] = -1
    f["fcs/throttle-cmd-norm"], f["fcs/mixture-cmd-norm"] = throttle, 0.9
    for _ in range(20):
        f.run()
    names = ("advance-ratio", "propeller-rpm", "thrust-lbs", "propeller-power-ftlbps", "prop-induced-velocity_fps",
             "helical-tip-Mach")
    return {n: f[f"propulsion/engine/{n}"] for n in names} | {"rho": f["atmosphere/rho-slugs_ft3"]}


@pytest.mark.parametrize("h, u, throttle", [(3000.0, 150.0, 0.8), (0.0, 80.0, 1.0), (8000.0, 150.0, 0.5)])
def test_thrust_power_and_wash_agree_with_jsbsims_fgpropeller(plant, h, u, throttle):
    """At JSBSim's (J, rpm, altitude), acdef's thrust, absorbed power (Q_prop * Omega) and induced
    velocity are FGPropeller's, scaled by the density ratio (the two atmospheres differ by up to ~1e-3).
    FGPropeller updates rpm after computing thrust, so the rpm it reports is a step later: 1e-3."""
    jsbsim = pytest.importorskip("jsbsim")
    j = jsbsim_c172p(jsbsim, h, u, throttle)
    assert j["helical-tip-Mach"] < 0.85  # below 0.85 its CT_MACH and CP_MACH factors are 1
    n = j["propeller-rpm"] / 60
    V = j["advance-ratio"] * n * D
    out = plant.evaluate(state(plant, vt=V, alpha=0.0, beta=0.0, h=h, rpm=j["propeller-rpm"]), controls(plant))
    assert out["main.J"] == pytest.approx(j["advance-ratio"], rel=1e-12)
    k = j["rho"] / out["rho"]
    assert k == pytest.approx(1.0, abs=2e-3)
    assert out["main.prop_thrust"] * k == pytest.approx(j["thrust-lbs"], rel=1e-3)
    assert out["main.prop_torque"] * 2 * math.pi * n * k == pytest.approx(j["propeller-power-ftlbps"], rel=1e-3)
    assert out["main.v_induced"] == pytest.approx(j["prop-induced-velocity_fps"], rel=1e-3)


def test_variable_pitch_blade_angle(tmp_path):
    """blade_angle (deg) is visible in ct and cp: CT(J, beta) = CT(J) * beta / 22 here."""
    eng = PROP_ENGINE.replace('ct: "CT(J)"', 'ct: "CT(J)*blade_angle/22"').replace(
        'cp: "CP(J)"', 'cp: "CP(J)*blade_angle/22"\n  blade_angle: "15 + 10*throttle"')
    (tmp_path / "fixed").mkdir()
    p2 = Plant(build.load(write(tmp_path, engine=eng)))
    base = Plant(build.load(write(tmp_path / "fixed", engine=PROP_ENGINE)))
    x = state(p2)
    u = controls(p2, throttle=0.7)
    out, ref = p2.evaluate(x, u), base.evaluate(x, u)
    assert out["main.prop_thrust"] == pytest.approx(ref["main.prop_thrust"], rel=1e-12)  # blade angle 22
    u = controls(p2, throttle=0.2)
    out, ref = p2.evaluate(x, u), base.evaluate(x, u)
    assert out["main.prop_thrust"] == pytest.approx(ref["main.prop_thrust"] * 17 / 22, rel=1e-12)
    assert out["main.prop_torque"] == pytest.approx(ref["main.prop_torque"] * 17 / 22, rel=1e-12)


def test_fixing_rpm_drops_its_equation(plant):
    """Fixed at the free trim's rpm, trim drops rpm_dot = 0 and finds the same state (a fixed-pitch
    propeller's thrust is then set by rpm and V alone; the throttle moves nothing but rpm_dot)."""
    free = trim(plant)
    i = plant.state_names.index("rpm")
    res = trim(plant, fix={"rpm": float(free.x[i])})
    assert res.converged and "rpm_dot" not in res.residuals and "rpm" not in res.free
    assert res.x[i] == free.x[i]
    keep = [k for k, n in enumerate(plant.state_names) if n != "power"]  # power = 100*throttle: undetermined
    np.testing.assert_allclose(res.x[keep], free.x[keep], atol=1e-6)


def test_gear_ratio_feeds_engine_rpm(tmp_path):
    """engine_rpm = gear_ratio * rpm in power_hp; torque at the propeller shaft is P / Omega_prop."""
    eng = PROP_ENGINE.replace("  inertia:", "  gear_ratio: 2\n  inertia:")
    geared = Plant(build.load(write(tmp_path, engine=eng)))
    out = geared.evaluate(state(geared, rpm=1200.0), controls(geared))
    s = out["rho"] / RHO0
    hp = HP_MAX * 0.75 * (2400 / RPM_MAX) * (s - (1 - s) / 7.55)
    assert out["main.shaft_power_hp"] == pytest.approx(hp, rel=1e-12)
    assert out["main.engine_torque"] == pytest.approx(550 * hp / (2 * math.pi * 20), rel=1e-12)


def test_it_flies(plant):
    """From the trim, a 10 s run stays at the trim rpm and airspeed (the rpm state integrates)."""
    res = trim(plant)
    t = np.linspace(0.0, 10.0, 501)
    run = simulate(plant, res.x, t, np.tile(res.u, (t.size, 1)))
    i = plant.state_names.index("rpm")
    assert abs(run.x[-1][i] - res.x[i]) < 1e-3 and abs(run.x[-1][0] - 150.0) < 1e-3


def codes(path: Path) -> list[str]:
    with pytest.raises(ModelError) as exc:
        build.load(path)
    return [i.code for i in exc.value.issues]


def test_propeller_needs_format_1_1(tmp_path):
    assert "needs_1_1" in codes(write(tmp_path, engine=PROP_ENGINE.replace("format_version: 1.1", "format_version: 1")))
    v1 = LIGHT.replace("format_version: 1.1\n", "format_version: 1\n").replace(" position: {z: 1.0},", "")
    assert "needs_1_1" in codes(write(tmp_path, aircraft=v1))


def test_a_propeller_engine_file_validates_on_its_own(tmp_path):
    from acdef.compile.engine_files import validate_engine_file
    f = tmp_path / "prop-engine.yaml"
    f.write_text(PROP_ENGINE)
    assert validate_engine_file(f) == []
    f.write_text(PROP_ENGINE.replace("format_version: 1.1", "format_version: 1"))
    assert [i.code for i in validate_engine_file(f)] == ["needs_1_1"]


def test_propeller_and_rpm_state_go_together(tmp_path):
    assert "missing_key" in codes(write(tmp_path, aircraft=LIGHT.replace(" rpm_state: rpm,", "")))
    plain = PROP_ENGINE.split("propeller:")[0].replace('thrust: "prop_thrust"', 'thrust: "100*power"')
    assert "unknown_name" in codes(write(tmp_path, engine=plain))
    taken = LIGHT.replace("rpm_state: rpm,", "rpm_state: lag,")
    assert "duplicate_name" in codes(write(tmp_path, aircraft=taken))
    shadow = PROP_ENGINE.replace('sigma: "rho/', 'J: "0.5"\n  sigma: "rho/')  # J is the propeller's
    assert "duplicate_name" in codes(write(tmp_path, engine=shadow))


@pytest.fixture(scope="module")
def back_ends(tmp_path_factory):
    d = tmp_path_factory.mktemp("prop-be")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("XDG_CACHE_HOME", str(d / "cache"))
        plant = Plant(build.load(write(d)))
        kinds = ["numpy"] + (["c"] if find_compiler() is not None else [])
        yield plant, [backend(plant, k) for k in kinds]


COMPARED = ("main.J", "main.prop_thrust", "main.prop_torque", "main.engine_torque", "main.v_induced",
            "main.angular_momentum", "gyro.M", "thrust.M", "xdot.rpm")


def test_back_ends_agree_on_propeller_engines(back_ends):
    plant, bes = back_ends
    rng = np.random.default_rng(4)
    n = 300
    names = plant.state_names
    lo = {"vt": 1, "alpha": -0.5, "beta": -0.5, "p": -1, "q": -1, "r": -1, "h": 0, "power": 0, "rpm": 0}
    hi = {"vt": 400, "alpha": 1.6, "beta": 0.5, "p": 1, "q": 1, "r": 1, "h": 20000, "power": 100, "rpm": 3000}
    x = rng.uniform([lo.get(k, -1) for k in names], [hi.get(k, 1) for k in names], (n, plant.n))
    x[:10, names.index("rpm")] = 0.0  # the n -> 0 guard
    u = rng.uniform(plant.u_min, plant.u_max, (n, plant.m))
    assert_back_ends_agree(plant, bes, x, u, COMPARED, atol_deriv=1e-10)


def test_back_ends_agree_on_propeller_engines_at_single_states(back_ends):
    plant, bes = back_ends
    bounds = {"vt": (1, 600), "alpha": (-0.9, 1.6), "beta": (-0.8, 0.8), "p": (-3, 3), "q": (-3, 3), "r": (-3, 3),
              "h": (-1000, 30000), "power": (0, 100), "rpm": (0, 3500)}
    lo, hi = zip(*[bounds.get(n, (-2, 2)) for n in plant.state_names])
    assert_back_ends_agree_at_single_states(plant, bes, lo, hi, COMPARED)
