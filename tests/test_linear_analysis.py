"""Frequency response, transfer functions, python-control and LQR against closed forms."""

import math

import numpy as np
import pytest
from click.testing import CliRunner

import powerbond
from powerbond.analysis import frequency_response, lqr, to_control, transfer_function
from powerbond.cli import main
from powerbond.graph import BondGraph, C, I, One, R, Se

M, K, CD = 2.0, 800.0, 8.0


def forced_oscillator():
    return powerbond.Model(BondGraph.from_parts(
        "msd", [Se("push", 0.0), One("v"), I("mass", inertia=M), C("spring", stiffness=K), R("damper", resistance=CD)],
        [("push", "v"), ("v", "mass"), ("v", "spring"), ("v", "damper")]))


def test_the_velocity_response_of_a_forced_oscillator_is_s_over_its_characteristic_polynomial():
    linear = forced_oscillator().linearize()
    frequencies = np.array([0.1, 1.0, math.sqrt(K / M) / (2 * math.pi), 10.0, 100.0])
    magnitude, phase = frequency_response(linear, "push", "mass.f", frequencies)
    s = 2j * np.pi * frequencies
    expected = s / (M * s**2 + CD * s + K)
    assert np.allclose(magnitude, np.abs(expected), rtol=1e-12)
    assert np.allclose(phase, np.degrees(np.angle(expected)), atol=1e-9)
    tf = transfer_function(linear, "push", "mass.f")
    num, den = np.array(tf.num[0][0], dtype=float), np.array(tf.den[0][0], dtype=float)
    assert np.allclose(num / den[0], [1 / M, 0.0], atol=1e-12)
    assert np.allclose(den / den[0], [1.0, CD / M, K / M], rtol=1e-12)


def test_python_control_sees_the_same_half_car():
    import control

    linear = powerbond.load("examples/half_car.yaml").linearize()
    system = to_control(linear)
    assert system.input_labels == ["road_f", "road_r"] and "body_J_f" in system.output_labels
    assert np.allclose(sorted(np.linalg.eigvals(linear.A), key=abs),
                       sorted(control.poles(system), key=abs), rtol=1e-9)
    magnitude, _ = frequency_response(linear, "road_f", "body_J.f", [2.0])
    row = system.output_labels.index("body_J_f")
    assert abs(control.evalfr(system[row, 0], 2j * np.pi * 2.0)) == pytest.approx(magnitude[0], rel=1e-9)
    # at low frequency the body follows the road: pitch rate = front road velocity / wheelbase
    low, _ = frequency_response(linear, "road_f", "body_J.f", [1e-4])
    assert low[0] == pytest.approx(1 / (1.1 + 0.9), rel=1e-6)


def test_lqr_of_a_double_integrator_is_the_closed_form_gain():
    """x = (momentum, position) of a unit mass pushed by u: Q = I, R = 1 gives K = [√3, 1]."""
    model = powerbond.Model(BondGraph.from_parts(
        "double_integrator", [Se("push", 0.0), One("v"), I("mass", inertia=1.0), C("position", stiffness=0.0)],
        [("push", "v"), ("v", "mass"), ("v", "position")]))
    linear = model.linearize()
    assert linear.states == ("mass.p", "position.q")
    gain = lqr(linear, inputs=["push"], Q=np.eye(2), R=1.0)
    assert np.allclose(gain, [[math.sqrt(3), 1.0]], rtol=1e-9)


def test_the_bode_command_writes_its_table_and_plot(tmp_path):
    out, plot = tmp_path / "bode.csv", tmp_path / "bode.png"
    result = CliRunner().invoke(main, ["bode", "examples/half_car.yaml", "--input", "road_f", "--output", "body_J.f",
                                       "--out", str(out), "--plot", str(plot), "--points", "50"])
    assert result.exit_code == 0, result.output
    import pandas as pd

    frame = pd.read_csv(out)
    assert list(frame.columns) == ["frequency_hz", "magnitude", "phase_deg"] and len(frame) == 50
    assert plot.stat().st_size > 1000
    bad = CliRunner().invoke(main, ["bode", "examples/half_car.yaml", "--input", "nope", "--output", "body_J.f"])
    assert bad.exit_code == 2 and "road_f" in bad.output
