"""A run that keeps only the outputs asked for (``Model.simulate(outputs=...)``, ``powerbond simulate
--columns``): the columns kept, their values by hand from the states, none computed for ``[]``, and
a name the model does not have refused before anything runs."""

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

import powerbond
from powerbond.cli import main
from powerbond.errors import ModelError

HALF_CAR = Path(__file__).parent.parent / "examples" / "half_car.yaml"
M, J, B, C_F, H, L, V = 1080.0, 250.0, 0.9, 100.0, 0.1, 0.3, 1.0   # examples/half_car.yaml


def front_strut_velocity(t, heave_momentum, pitch_momentum):
    """The front 0-junction's flows by hand: road = strut + heave + lever input, the lever's input
    b times the pitch rate (TF 1/b), the road the half-cosine bump of the file [m/s]."""
    road = np.where(t <= L / V, H * math.pi * V / L * np.cos(math.pi * V * t / L), 0.0)
    return road - heave_momentum / M - B * pitch_momentum / J


@pytest.mark.parametrize("method, backend", [("rk4", "c"), ("rk4", "python"), ("ros2", "c"), ("LSODA", "c")])
def test_a_run_keeps_the_outputs_its_columns_need_and_they_are_the_hand_computed_ones(method, backend):
    model = powerbond.load(str(HALF_CAR))
    result = model.simulate(1.0, method=method, dt=1e-3 if method != "LSODA" else None, output_dt=0.01,
                            backend=backend, outputs=["damper_f.power", "spring_r.e"])
    assert set(result.output_names) == {"damper_f.e", "damper_f.f", "spring_r.e"}
    assert set(result.columns()) == {"t", "spring_f.q", "spring_r.q", "body.p", "body_J.p", "spring_r.e",
                                     "damper_f.e", "damper_f.f", "damper_f.power"}
    velocity = front_strut_velocity(result.t, result["body.p"], result["body_J.p"])
    assert np.max(np.abs(velocity)) > 0.5                                  # the bump drives it
    np.testing.assert_allclose(result["damper_f.f"], velocity, atol=1e-12)
    np.testing.assert_allclose(result["damper_f.power"], C_F * velocity ** 2, atol=1e-9)
    np.testing.assert_allclose(result["spring_r.e"], result["spring_r.q"] * 20000.0, rtol=1e-12)
    with pytest.raises(KeyError, match="kept only the outputs asked for"):
        result["body.e"]


def test_no_outputs_at_all_keeps_the_states_of_the_full_run():
    model = powerbond.load(str(HALF_CAR))
    full = model.simulate(1.0, method="rk4", dt=1e-3, output_dt=0.01)
    bare = model.simulate(1.0, method="rk4", dt=1e-3, output_dt=0.01, outputs=[])
    assert bare.outputs.shape == (101, 0) and full.outputs.shape[1] > 20
    np.testing.assert_array_equal(bare.states, full.states)
    assert bare.columns() == ["t", "spring_f.q", "spring_r.q", "body.p", "body_J.p"]


def test_a_column_the_model_lacks_is_refused_by_name_with_a_hint():
    model = powerbond.load(str(HALF_CAR))
    with pytest.raises(ModelError, match=r"column 'damper_f.pwr': no such column.*did you mean 'damper_f.power'"):
        model.simulate(1.0, method="rk4", dt=1e-3, outputs=["damper_f.pwr"])


def test_the_command_line_writes_only_the_columns_named(tmp_path):
    out = tmp_path / "out.csv"
    done = CliRunner().invoke(main, ["simulate", str(HALF_CAR), "--t-end", "1", "--method", "rk4", "--dt", "0.001",
                                     "--columns", "damper_f.power, body.p,body_J.p", "--out", str(out)])
    assert done.exit_code == 0, done.output
    frame = pd.read_csv(out)
    assert list(frame.columns) == ["t", "damper_f.power", "body.p", "body_J.p"]
    velocity = front_strut_velocity(frame["t"].to_numpy(), frame["body.p"].to_numpy(), frame["body_J.p"].to_numpy())
    np.testing.assert_allclose(frame["damper_f.power"], C_F * velocity ** 2, rtol=1e-8, atol=1e-9)
    bad = CliRunner().invoke(main, ["simulate", str(HALF_CAR), "--columns", "nothing.e", "--out", str(out)])
    assert bad.exit_code == 2 and "column 'nothing.e': no such column" in bad.output, bad.output


def test_bond_columns_are_kept_through_the_element_they_name():
    """bondN.e/f of a bond at a one-port are that element's NAME.e/f, bondN.power their product
    (Result's own resolution): a run asked for them keeps those outputs and gives the full run's values."""
    model = powerbond.load(str(HALF_CAR))
    full = model.simulate(0.5, method="rk4", dt=1e-3, output_dt=0.01)
    names = ["bond1.e", "bond1.power", "bond2.f", "bond2.power"]
    kept = model.simulate(0.5, method="rk4", dt=1e-3, output_dt=0.01, outputs=names)
    assert len(kept.output_names) < 6
    for name in names:
        np.testing.assert_array_equal(kept[name], full[name])
