"""Activity (MORA's ranking) against closed forms; independence of the output interval; the CLI contract."""

import math

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

import powerbond
from powerbond.cli import main
from powerbond.graph import BondGraph, I, One, R, Se

F, M, CD, T = 10.0, 2.0, 4.0, 3.0


def pushed_mass():
    return powerbond.Model(BondGraph.from_parts(
        "pushed", [Se("push", F), One("v"), I("mass", inertia=M), R("drag", resistance=CD)],
        [("push", "v"), ("v", "mass"), ("v", "drag")]))


def test_activities_of_a_pushed_damped_mass_match_the_closed_form():
    """From rest, v = (F/c)(1 − e^{−t/τ}), τ = m/c. The mass only speeds up: A_I = ∫ m v' v dt = m v(T)²/2;
    A_R = ∫ c v² dt = (F²/c)[T − 2τ(1 − e^{−T/τ}) + (τ/2)(1 − e^{−2T/τ})]; the source gives ∫ F v dt."""
    tau = M / CD
    v_end = F / CD * (1 - math.exp(-T / tau))
    a_mass = M * v_end**2 / 2
    a_drag = F**2 / CD * (T - 2 * tau * (1 - math.exp(-T / tau)) + tau / 2 * (1 - math.exp(-2 * T / tau)))
    a_push = F * F / CD * (T - tau * (1 - math.exp(-T / tau)))
    ranked = pushed_mass().activity(T, method="rk4", dt=1e-3, bonds=True)
    values = {name: value for name, _, value in ranked.elements}
    assert values["mass"] == pytest.approx(a_mass, rel=1e-10)
    assert values["drag"] == pytest.approx(a_drag, rel=1e-10)
    assert dict(ranked.sources)["push"] == pytest.approx(a_push, rel=1e-10)
    assert a_push == pytest.approx(a_mass + a_drag, rel=1e-12)  # the energy balance the activities obey here
    assert ranked.index("drag") == pytest.approx(a_drag / (a_mass + a_drag), rel=1e-10)
    assert [name for name, _, _ in ranked.elements] == ["drag", "mass"]  # ranked, sources not in it
    bonds = dict(ranked.bonds)
    assert bonds["bond1"] == pytest.approx(a_push, rel=1e-10) and bonds["bond3"] == pytest.approx(a_drag, rel=1e-10)


def test_activity_does_not_depend_on_the_output_interval():
    model = powerbond.load("examples/half_car.yaml")
    fine = model.activity(10.0, method="rk4", dt=1e-3, output_dt=0.01).to_dataframe().set_index("element")
    coarse = model.activity(10.0, method="rk4", dt=1e-3, output_dt=0.1).to_dataframe().set_index("element")
    assert np.max(np.abs(fine["index"] - coarse.loc[fine.index, "index"])) < 1e-3
    lsoda = model.activity(10.0, method="LSODA", output_dt=1.0, rtol=1e-9, atol=1e-9).to_dataframe()
    assert np.allclose(lsoda.set_index("element").loc[fine.index, "index"], fine["index"], atol=1e-3)


def test_the_activity_command_writes_the_contract_table(tmp_path):
    out, plot = tmp_path / "activity.csv", tmp_path / "activity.png"
    result = CliRunner().invoke(main, ["activity", "examples/half_car.yaml", "--t-end", "10", "--out", str(out),
                                       "--plot", str(plot)])
    assert result.exit_code == 0, result.output
    frame = pd.read_csv(out)
    assert list(frame.columns[:4]) == ["element", "activity", "index", "cumulative"]
    assert set(frame["element"]) == {"body", "body_J", "spring_f", "spring_r", "damper_f", "damper_r"}
    assert list(frame["index"]) == sorted(frame["index"], reverse=True)
    assert frame["index"].sum() == pytest.approx(1.0)
    assert frame["cumulative"].iloc[-1] == pytest.approx(1.0)
    assert plot.stat().st_size > 1000
    assert "road_f" in result.output  # the sources are reported beside the table
    bad = CliRunner().invoke(main, ["activity", "examples/half_car.yaml", "--out", str(tmp_path / "a.parquet")])
    assert bad.exit_code == 2
