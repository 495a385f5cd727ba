"""Format 1.1: declared states in trim (equilibrium / fixed / free), actuators, configuration
controls and the trim modes (spec, zero-sideslip), against hand-derived and textbook results."""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from conftest import MINI, MINI_ENGINE

from acdef.cli.main import main
from acdef.compile import build
from acdef.dynamics.integrate import integrate
from acdef.dynamics.linearize import linearize, partitions
from acdef.dynamics.plant import Plant
from acdef.dynamics.states import State
from acdef.dynamics.trim import HeldNameError, TrimError, trim
from acdef.errors import ModelError

ELEVATOR = "{name: elevator, symbol: de, units: deg, min: -25, max: 25, source: test}"
FLAP = "  - {name: flap, symbol: df, units: deg, min: 0, max: 40, trim_guess: 10, config: true, source: test}\n"


def model(tmp_path: Path, *, version: str = "1.1", actuator: str | None = None, lag_trim: str = '"de"',
          asymmetric: bool = False, flap: bool = False, extra: str = "", name: str = "m.yaml") -> Path:
    """MINI (tests/conftest.py) with its lag state feeding Cm (so its trim value matters), and options."""
    (tmp_path / "mini-engine.yaml").write_text(MINI_ENGINE)
    t = MINI.replace("format_version: 1\n", f"format_version: {version}\n", 1)
    t = t.replace('trim: "de"}', f"trim: {lag_trim}}}").replace("- 0.012*de", "- 0.012*de - 0.003*lag")
    if actuator is not None:
        t = t.replace(ELEVATOR, ELEVATOR[:-14] + f"actuator: {actuator}, source: test}}")
    if asymmetric:  # a constant yawing moment: the trim needs rudder
        t = t.replace('Cn: "0.1*beta', 'Cn: "0.001 + 0.1*beta')
    if flap:
        t = t.replace("engines:\n", FLAP + "engines:\n").replace("- 5*qhat", "- 5*qhat - 0.005*df")
    t = t.replace("outputs:\n", extra + "outputs:\n")
    p = tmp_path / name
    p.write_text(t)
    return p


def load(path: Path) -> Plant:
    return Plant(build.load(path))


def issues(path: Path) -> list:
    with pytest.raises(ModelError) as exc:
        build.load(path)
    return exc.value.issues


def col(pl: Plant, name: str) -> int:
    return pl.state_names.index(name)


# -- item 2: declared states in trim ---------------------------------------------------------

def test_equilibrium_state_trims_like_the_v1_rule(tmp_path):
    """lag' = 2 (de - lag): at equilibrium lag = de, the same point as the v1 rule trim: "de"."""
    rule = trim(load(model(tmp_path, version="1", name="v1.yaml")))
    pl = load(model(tmp_path, lag_trim="equilibrium"))
    eq = trim(pl)
    assert eq.converged and rule.converged
    assert "lag" in eq.free and "lag_dot" in eq.residuals
    i = col(pl, "lag")
    assert eq.x[i] == pytest.approx(eq.u[1], abs=1e-9)  # lag = de
    assert abs(pl.deriv(eq.x, eq.u)[i]) < 1e-8
    np.testing.assert_allclose(eq.x, rule.x, atol=1e-9)
    np.testing.assert_allclose(eq.u, rule.u, atol=1e-9)


def test_fixing_an_equilibrium_state_drops_its_equation(tmp_path):
    pl = load(model(tmp_path, lag_trim="equilibrium"))
    res = trim(pl, fix={"lag": 1.0})
    assert res.converged and "lag" not in res.free and "lag_dot" not in res.residuals
    assert res.x[col(pl, "lag")] == 1.0


def test_fixed_state_is_held_at_its_initial_value(tmp_path):
    pl = load(model(tmp_path, lag_trim="fixed, initial: 2"))
    res = trim(pl)
    assert res.converged and "lag" not in res.free
    i = col(pl, "lag")
    assert res.x[i] == 2.0
    assert pl.deriv(res.x, res.u)[i] == pytest.approx(2 * (res.u[1] - 2.0))  # not at equilibrium: held


def test_free_state_is_an_unknown_without_an_equation(tmp_path):
    extra = '  - {name: bias, units: nd, derivative: "0", trim: free, initial: 0.25}\n'
    p = model(tmp_path)
    p.write_text(p.read_text().replace("breakpoints:\n", extra + "breakpoints:\n", 1))
    res = trim(load(p))
    assert res.converged and "bias" in res.free and "bias_dot" not in res.residuals
    assert res.x[col(load(p), "bias")] == 0.25  # it enters no equation: the minimum-norm step leaves it


def test_trim_words_need_format_1_1(tmp_path):
    found = issues(model(tmp_path, version="1", lag_trim="equilibrium"))
    assert [(i.code, i.loc) for i in found] == [("needs_1_1", ("states", 0, "trim"))]
    assert "needs format_version: 1.1" in found[0].message and found[0].line > 0


def test_v1_trim_word_naming_a_constant_stays_an_expression(tmp_path):
    p = model(tmp_path, version="1", lag_trim="free")
    p.write_text(p.read_text().replace("breakpoints:\n", "constants:\n  - {source: test, values: {free: 1.5}}\n"
                                       "breakpoints:\n", 1))
    pl = load(p)
    res = trim(pl)
    assert res.converged and res.x[col(pl, "lag")] == 1.5 and "lag" not in res.free


# -- item 6: actuators -------------------------------------------------------------------------

def _from_trim(pl: Plant, step: float) -> tuple[np.ndarray, np.ndarray, float]:
    res = trim(pl).require_converged()
    u = res.u.copy()
    u[1] += step
    return res.x, u, res.u[1]


def test_first_order_step_is_rk4_of_the_lag(tmp_path):
    """pos' = (u - pos)/tau.  Exact: 1 - exp(-t/tau).  One RK4 step multiplies the error u - pos by
    R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24, z = -dt/tau, so after k steps u - pos = R(z)^k exactly,
    and the global error against the exact solution is O(dt^4)."""
    tau = 0.1
    pl = load(model(tmp_path, actuator=f"{{order: 1, time_constant: {tau}}}"))
    x0, u, de0 = _from_trim(pl, 1.0)
    i = col(pl, "elevator_pos")
    errs = []
    for dt in (0.02, 0.01):
        t = np.arange(0, 0.5 + dt / 2, dt)
        xs = integrate(pl.deriv, x0, t, lambda _t: u, "rk4")
        z = -dt / tau
        R = 1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24
        np.testing.assert_allclose(u[1] - xs[:, i], R ** np.arange(len(t)), rtol=1e-10)
        errs.append(abs(xs[-1, i] - (de0 + 1 - math.exp(-0.5 / tau))))
    assert 14 < errs[0] / errs[1] < 18  # fourth order: halving dt divides the error by 2^4


def test_rate_limited_ramp(tmp_path):
    """tau = 0.05 s, rate limit 10 deg/s, a 5 deg step: (u - pos)/tau = 100 deg/s saturates, so
    pos = pos0 + 10 t exactly until u - pos < 10*tau = 0.5 deg (t = 0.45 s), then the lag ends it."""
    pl = load(model(tmp_path, actuator="{order: 1, time_constant: 0.05, rate_limit: 10}"))
    x0, u, de0 = _from_trim(pl, 5.0)
    i = col(pl, "elevator_pos")
    t = np.arange(0, 2.0 + 1e-9, 0.01)
    xs = integrate(pl.deriv, x0, t, lambda _t: u, "rk4")
    ramp = t <= 0.44
    np.testing.assert_allclose(xs[ramp, i], de0 + 10 * t[ramp], atol=1e-12)
    assert np.all(np.diff(xs[:, i]) <= 10 * 0.01 + 1e-12)  # never faster than the limit
    assert xs[-1, i] == pytest.approx(u[1], abs=1e-9)  # exp(-(2 - 0.45)/0.05) ~ 3e-14 left


def test_second_order_step_and_overshoot(tmp_path):
    """pos'' = wn^2 (u - pos) - 2 zeta wn pos'.  Unit step response (Ogata, Modern Control Engineering,
    sec. 5-3): 1 - exp(-zeta wn t) (cos wd t + zeta/sqrt(1 - zeta^2) sin wd t), wd = wn sqrt(1 - zeta^2);
    peak overshoot exp(-zeta pi / sqrt(1 - zeta^2)) = 0.1630 for zeta = 0.5, at t = pi/wd."""
    wn, zeta = 20.0, 0.5
    pl = load(model(tmp_path, actuator=f"{{order: 2, natural_frequency: {wn}, damping: {zeta}}}"))
    x0, u, de0 = _from_trim(pl, 1.0)
    assert x0[col(pl, "elevator_rate")] == 0.0
    i = col(pl, "elevator_pos")
    t = np.arange(0, 1.0 + 1e-9, 0.002)
    xs = integrate(pl.deriv, x0, t, lambda _t: u, "rk4")
    wd = wn * math.sqrt(1 - zeta**2)
    exact = 1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t))
    np.testing.assert_allclose(xs[:, i] - de0, exact, atol=1e-6)
    overshoot = np.max(xs[:, i] - de0) - 1
    assert overshoot == pytest.approx(math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2)), abs=5e-5)
    assert t[np.argmax(xs[:, i])] == pytest.approx(math.pi / wd, abs=0.002)


def test_second_order_rate_limit_saturates_the_output_rate(tmp_path):
    pl = load(model(tmp_path, actuator="{order: 2, natural_frequency: 20, damping: 0.7, rate_limit: 30}"))
    x0, u, _ = _from_trim(pl, 10.0)
    i = col(pl, "elevator_pos")
    xs = integrate(pl.deriv, x0, np.arange(0, 1.0, 0.005), lambda _t: u, "rk4")
    assert np.max(np.diff(xs[:, i])) == pytest.approx(30 * 0.005, rel=1e-9)  # reached and held at the limit


def test_trim_with_actuator_at_equilibrium(tmp_path):
    """At trim pos = command (rate = 0): the same operating point as without the actuator.  The lag's
    rule trim: "de" now reads the actuator's output, itself held: the chain of held rules is resolved."""
    bare = trim(load(model(tmp_path, name="bare.yaml")))
    pl = load(model(tmp_path, actuator="{order: 2, natural_frequency: 20, damping: 0.7, rate_limit: 60}"))
    res = trim(pl)
    assert res.converged
    assert res.x[col(pl, "elevator_pos")] == res.u[1] and res.x[col(pl, "elevator_rate")] == 0.0
    xd = pl.deriv(res.x, res.u)
    assert xd[col(pl, "elevator_pos")] == 0.0 and xd[col(pl, "elevator_rate")] == 0.0
    np.testing.assert_allclose(res.x[:bare.x.size], bare.x, atol=1e-9)
    np.testing.assert_allclose(res.u, bare.u, atol=1e-9)
    with pytest.raises(HeldNameError, match="actuator at equilibrium"):
        trim(pl, fix={"elevator_pos": 1.0})


def test_actuated_throttle_feeds_the_engine_rule(tmp_path):
    """The engine's P_c = 100 throttle reads the throttle actuator's output, itself held at the command."""
    p = model(tmp_path)
    act = "trim_guess: 0.5, actuator: {order: 1, time_constant: 0.2},"
    p.write_text(p.read_text().replace("trim_guess: 0.5,", act))
    pl = load(p)
    res = trim(pl)
    assert res.converged and res.x[col(pl, "throttle_pos")] == res.u[0]
    assert res.x[col(pl, "power")] == pytest.approx(100 * res.u[0], rel=1e-12)
    np.testing.assert_allclose(res.u, trim(load(model(tmp_path, name="bare.yaml"))).u, atol=1e-9)


def test_linearized_first_order_actuator_pole(tmp_path):
    """d(pos')/d(pos) = -1/tau and d(pos')/d(u) = 1/tau."""
    pl = load(model(tmp_path, actuator="{order: 1, time_constant: 0.04}"))
    lm = linearize(pl, trim(pl).require_converged())
    i = col(pl, "elevator_pos")
    assert lm.A[i, i] == pytest.approx(-25.0, rel=1e-9) and lm.B[i, 1] == pytest.approx(25.0, rel=1e-9)


def test_actuator_states_join_their_controls_partition(tmp_path):
    p = model(tmp_path, actuator="{order: 1, time_constant: 0.04}")
    p.write_text(p.read_text().replace("{name: aileron, symbol: da, units: deg, min: -20, max: 20,",
                                       "{name: aileron, symbol: da, units: deg, min: -20, max: 20,"
                                       " actuator: {order: 1, time_constant: 0.1},"))
    pl = load(p)
    parts = partitions(pl, linearize(pl, trim(pl).require_converged()))
    assert "elevator_pos" in parts["lon"].states and "aileron_pos" in parts["lat"].states
    lat = parts["lat"]
    i, j = lat.states.index("aileron_pos"), lat.controls.index("aileron")
    assert lat.B[i, j] == pytest.approx(10.0, rel=1e-9)  # 1/tau
    assert lat.A[lat.states.index("p"), i] != 0.0  # the deflection rolls the aircraft


def test_aerodynamics_see_the_actuator_output(tmp_path):
    pl = load(model(tmp_path, actuator="{order: 1, time_constant: 0.1}"))
    x, u = pl.default_x(), pl.default_u()
    x[col(pl, "elevator_pos")], u[1] = 3.0, -7.0
    out = pl.evaluate(x, u)
    # CZ = CZa(alpha_deg) - 0.01*de - 5*qhat at alpha = q = 0: the deflection is the state's 3, not -7
    assert out["CZ"] == pytest.approx(-0.03)


@pytest.mark.parametrize("actuator, message", [
    ("{order: 1}", "first-order actuator takes time_constant"),
    ("{order: 2, natural_frequency: 10}", "second-order actuator takes natural_frequency and damping"),
    ("{order: 1, time_constant: 0.1, damping: 0.5}", "first-order actuator"),
    ("{order: 1, time_constant: -1}", "greater than 0"),
])
def test_bad_actuators_are_located_errors(tmp_path, actuator, message):
    found = issues(model(tmp_path, actuator=actuator))
    assert any(message in i.message and i.line > 0 for i in found), found


def test_actuator_state_name_taken(tmp_path):
    extra = '  elevator_pos: "1"\n'
    p = model(tmp_path, actuator="{order: 1, time_constant: 0.1}")
    p.write_text(p.read_text().replace("variables:\n", "variables:\n" + extra))
    assert any(i.code == "duplicate_name" for i in issues(p))


def test_config_control_is_held_by_trim(tmp_path):
    pl = load(model(tmp_path, flap=True))
    res = trim(pl)
    assert res.converged and "flap" not in res.free and res.u[pl.control_names.index("flap")] == 10.0
    res20 = trim(pl, fix={"df": 20.0})
    assert res20.converged and res20.u[pl.control_names.index("flap")] == 20.0
    assert res20.x[State.ALPHA] != pytest.approx(res.x[State.ALPHA])  # the flap matters


@pytest.mark.parametrize("kwargs, key", [({"actuator": "{order: 1, time_constant: 0.1}"}, "actuator"),
                                         ({"flap": True}, "config")])
def test_actuator_and_config_need_format_1_1(tmp_path, kwargs, key):
    found = issues(model(tmp_path, version="1", **kwargs))
    assert [(i.code, i.loc[-1]) for i in found] == [("needs_1_1", key)]


# -- item 7: trim modes -------------------------------------------------------------------------

def test_spec_mode_wings_level_with_sideslip(tmp_path):
    """phi = 0, beta free.  Straight steady flight: body rates 0 and the body forces balance, so with
    phi = 0 gravity has no body-y part and CY = 0, Cl = 0, Cn = 0 (thrust on the x axis, no rates):
      CY = -0.9 beta + 0.002 dr = 0,  Cl = -0.1 beta - 0.002 da = 0,  Cn = 0.001 + 0.1 beta - 0.001 dr = 0
    -> beta = dr/450, 0.001 = dr (0.001 - 0.1/450) = dr * 0.007/9 -> dr = 9/7 deg, beta = 0.02/7 rad,
    da = -50 beta = -1/7 deg."""
    pl = load(model(tmp_path, asymmetric=True))
    res = trim(pl, mode="spec")
    assert res.converged and res.mode == "spec"
    assert abs(res.x[State.PHI]) < 1e-12
    assert res.x[State.BETA] == pytest.approx(0.02 / 7, rel=1e-9)
    assert res.u[3] == pytest.approx(9 / 7, rel=1e-9) and res.u[2] == pytest.approx(-1 / 7, rel=1e-9)


def test_zero_sideslip_mode_banks_against_the_rudder_side_force(tmp_path):
    """beta = 0, bank free.  Cn = 0.001 - 0.001 dr = 0 -> dr = 1 deg; Cl = -0.002 da = 0 -> da = 0;
    the body-y force balance qbar S CY + W cos(theta) sin(phi) = 0 with CY = 0.002 dr gives the bank."""
    pl = load(model(tmp_path, asymmetric=True))
    res = trim(pl, mode="zero-sideslip")
    assert res.converged and res.mode == "zero-sideslip" and "beta" not in res.free
    assert "coordinated_turn" not in res.residuals
    assert res.x[State.BETA] == 0.0
    assert res.u[3] == pytest.approx(1.0, rel=1e-9) and abs(res.u[2]) < 1e-9
    qbar = pl.evaluate(res.x, res.u)["qbar"]
    sin_phi = -qbar * 300 * 0.002 / (20500 * math.cos(res.x[State.THETA]))
    assert math.sin(res.x[State.PHI]) == pytest.approx(sin_phi, rel=1e-7)
    assert sin_phi < -1e-3  # a real bank, not a trivial zero


def test_zero_sideslip_turn_keeps_beta_zero(tmp_path):
    pl = load(model(tmp_path, asymmetric=True))
    res = trim(pl, turn_rate_deg=3.0, mode="zero-sideslip")
    assert res.converged and res.x[State.BETA] == 0.0
    assert res.x[State.R] == pytest.approx(math.radians(3) * math.cos(res.x[State.THETA]) *
                                           math.cos(res.x[State.PHI]), abs=1e-9)


def test_mode_from_the_file_and_the_request_wins(tmp_path):
    p = model(tmp_path, asymmetric=True)
    p.write_text(p.read_text().replace("trim: {vt: 500, h: 10000}", "trim: {vt: 500, h: 10000, mode: zero-sideslip}"))
    pl = load(p)
    assert trim(pl).mode == "zero-sideslip"
    assert trim(pl, mode="spec").x[State.BETA] == pytest.approx(0.02 / 7, rel=1e-9)
    with pytest.raises(TrimError, match="beta cannot be free"):
        trim(pl, free=["alpha", "beta", "theta", "phi", "throttle", "elevator", "aileron", "rudder"])
    with pytest.raises(TrimError, match="unknown trim mode"):
        trim(pl, mode="level")


def test_mode_needs_format_1_1(tmp_path):
    p = model(tmp_path, version="1")
    p.write_text(p.read_text().replace("trim: {vt: 500, h: 10000}", "trim: {vt: 500, h: 10000, mode: spec}"))
    assert [(i.code, i.loc) for i in issues(p)] == [("needs_1_1", ("trim", "mode"))]


def test_cli_mode_on_trim_linearize_and_sim(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    p = str(model(tmp_path, asymmetric=True, actuator="{order: 1, time_constant: 0.05, rate_limit: 40}"))
    assert main(["trim", p, "--mode", "zero-sideslip", "--json"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj["mode"] == "zero-sideslip" and obj["x"][State.BETA] == 0.0
    assert obj["u"][3] == pytest.approx(1.0, rel=1e-9)
    assert main(["linearize", p, "--mode", "zero-sideslip", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["trim"]["mode"] == "zero-sideslip"
    assert main(["sim", p, "--mode", "zero-sideslip", "--step", "elevator", "--delay", "0.2", "--duration", "1",
                 "--out", "run.csv", "--plot", ""]) == 0
    capsys.readouterr()
    head = (tmp_path / "run.csv").read_text().splitlines()[0].split(",")
    assert "elevator_pos" in head
    assert main(["trim", p, "--mode", "sideways"]) == 2
