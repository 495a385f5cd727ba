"""Control histories (dynamics/inputs.py), the simulation's interpolation, and file output (acdef/io)."""

import csv
import subprocess
import sys

import numpy as np
import pytest

from acdef.dynamics import inputs
from acdef.dynamics.inputs import InputSpec, control_history
from acdef.dynamics.simulate import Trajectory, control_function
from acdef.errors import UsageError
from acdef.io.csvout import csv_bytes, write_csv
from acdef.io.plot import Panel, plot_bytes, plot_formats, write_plot

CONTROLS = ["throttle", "elevator", "aileron"]
SYMBOLS = ["dth", "de", "da"]
U_TRIM = np.array([0.2, -1.0, 0.0])


def test_mksqw_doublet_and_3211_in_whole_steps():
    t, u = inputs.mksqw(1.0, 2.0, [1, 1], 3.0, 0.025, 10.0)
    assert len(t) == 401 and t[-1] == 10.0
    assert u[119] == 0.0 and u[120] == 1.0 and u[199] == 1.0 and u[200] == -1.0 and u[279] == -1.0 and u[280] == 0.0
    _, u = inputs.mksqw(2.0, 0.5, [3, 2, 1, 1], 1.0, 0.1, 6.0)
    assert list(u[10:25]) == [2.0] * 15 and list(u[25:35]) == [-2.0] * 10  # 1.5 s, then 1 s
    assert list(u[35:40]) == [2.0] * 5 and list(u[40:45]) == [-2.0] * 5 and u[9] == u[45] == 0.0


@pytest.mark.parametrize("kind", ["doublet", "step", "pulse"])
def test_control_history_adds_the_input_to_trim_on_one_control(kind):
    spec = InputSpec(kind, "de", amplitude=2.0, width=1.0, delay=1.0)
    t, U = control_history(spec, U_TRIM, CONTROLS, SYMBOLS, 0.05, 4.0)
    assert len(t) == 81 and U.shape == (81, 3)
    np.testing.assert_array_equal(U[:, [0, 2]], np.repeat(U_TRIM[None, [0, 2]], 81, axis=0))
    want = {"doublet": inputs.mksqw(2.0, 1.0, [1, 1], 1.0, 0.05, 4.0)[1], "step": inputs.step(2.0, 1.0, 0.05, 4.0)[1],
            "pulse": inputs.pulse(2.0, 1.0, 1.0, 0.05, 4.0)[1]}[kind]
    np.testing.assert_array_equal(U[:, 1], -1.0 + want)


def test_control_history_defaults_hold_and_unknown_control():
    t, U = control_history(InputSpec(), U_TRIM, CONTROLS, SYMBOLS, 0.025)
    assert len(t) == 401 and np.all(U == U_TRIM)  # 10 s by default
    with pytest.raises(UsageError, match=r"--doublet: unknown control 'flaps' \(have: throttle, elevator, aileron\)"):
        control_history(InputSpec("doublet", "flaps"), U_TRIM, CONTROLS, SYMBOLS, 0.025)
    with pytest.raises(UsageError, match="--dt and --duration must be positive"):
        control_history(InputSpec(), U_TRIM, CONTROLS, SYMBOLS, 0.0)


def test_control_history_from_a_file(tmp_path):
    f = tmp_path / "in.csv"
    f.write_text("# comment\ntime,delta_de,dth\n0,0,0.3\n1,2,0.5\n2,0,0.5\n")
    t, U = control_history(InputSpec("file", path=str(f)), U_TRIM, CONTROLS, SYMBOLS, 0.25)
    assert t[-1] == 2.0 and len(t) == 9  # the file's length unless --duration says otherwise
    np.testing.assert_allclose(U[:, 0], np.interp(t, [0, 1, 2], [0.3, 0.5, 0.5]))  # absolute
    np.testing.assert_allclose(U[:, 1], -1.0 + np.interp(t, [0, 1, 2], [0, 2, 0]))  # increment on trim
    t, U = control_history(InputSpec("file", path=str(f)), U_TRIM, CONTROLS, SYMBOLS, 0.25, 3.0)
    assert t[-1] == 3.0 and U[-1, 0] == 0.5  # held beyond the file's end
    f.write_text("time,de,elevator\n0,1,1\n1,1,1\n")
    with pytest.raises(UsageError, match="two columns give elevator"):
        control_history(InputSpec("file", path=str(f)), U_TRIM, CONTROLS, SYMBOLS, 0.25)


def test_input_descriptions_for_plot_titles():
    doublet = InputSpec("doublet", "elevator", 1.0, pattern=(3, 2, 1, 1))
    assert doublet.describe("deg") == "elevator 3-2-1-1 input, 1 deg"
    assert InputSpec("step", "throttle", 0.1).describe("nd") == "throttle step, 0.1"
    assert InputSpec("file", path="in.csv").describe() == "input in.csv" and InputSpec().describe() == "trim hold"


def test_control_function_interpolates_and_holds():
    t = np.array([0.0, 1.0, 2.0])
    U = np.array([[0.0, 10.0], [1.0, 10.0], [3.0, 0.0]])
    u = control_function(t, U)
    np.testing.assert_array_equal(u(-1.0), U[0])
    np.testing.assert_array_equal(u(0.5), [0.5, 10.0])
    np.testing.assert_array_equal(u(1.0), U[1])
    np.testing.assert_array_equal(u(1.75), [2.5, 2.5])
    np.testing.assert_array_equal(u(2.0), U[2])
    np.testing.assert_array_equal(u(9.0), U[2])


def _trajectory(n_states=13, controls=("throttle", "elevator")):
    t = np.linspace(0.0, 1.0, 11)
    names = ["vt", "alpha", "beta", "phi", "theta", "psi", "p", "q", "r", "xe", "ye", "h", "power"][:n_states]
    x = np.outer(1.0 + t, np.arange(1, n_states + 1)) / 7.0
    u = np.outer(t, np.arange(1, len(controls) + 1)) / 3.0
    return Trajectory(t, x, u, {"nz": 1.0 + t, "mach": t / 3.0}, names, list(controls))


def test_write_csv_round_trips_every_bit(tmp_path):
    traj = _trajectory()
    path = tmp_path / "run.csv"
    write_csv(traj, path)
    names, data = traj.columns()
    rows = list(csv.reader(path.read_text().splitlines()))
    assert rows[0] == names == ["time", *traj.state_names, "throttle", "elevator", "nz", "mach"]
    np.testing.assert_array_equal(np.array(rows[1:], dtype=float), data)
    assert list(tmp_path.iterdir()) == [path]  # no temporary file left
    assert csv_bytes(["a", "b"], [[0.1, 1 / 3]]) == b"a,b\n0.1,0.3333333333333333\n"


def test_trajectory_panels_and_plots(tmp_path):
    traj = _trajectory()
    panels = traj.panels()
    assert len(panels) == 8 and panels[0].label == "airspeed [ft/s]"
    np.testing.assert_array_equal(panels[1].lines[0][1], np.degrees(traj.x[:, 1]))
    assert [n for n, _ in panels[-1].lines] == ["throttle", "power / 100"]  # percent, beside a 0..1 throttle
    glider = _trajectory(12, ("elevator", "aileron")).panels()[-1]
    assert glider.lines == [] and glider.empty == "no engine"
    assert plot_bytes(traj)[:4] == b"\x89PNG"
    assert {"png", "pdf", "svg"} <= plot_formats()
    write_plot(traj, tmp_path / "run.svg", "title")
    assert b"<svg" in (tmp_path / "run.svg").read_bytes()


def test_plot_of_any_panels():
    class Two:
        t = np.arange(3.0)

        def panels(self):
            return [Panel("a", [("y", np.arange(3.0))]), Panel("b", empty="nothing")]

    assert plot_bytes(Two(), "png")[:4] == b"\x89PNG"


def test_file_output_does_not_import_the_simulator():
    code = ("import sys, acdef.io.csvout, acdef.io.plot\n"
            "print(sorted(m for m in sys.modules if m.startswith('acdef.') and not m.startswith('acdef.io')))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "dynamics" not in r.stdout and "matplotlib" not in r.stdout
