"""MORA reduction: the removal rules against hand-reduced graphs and limits of the complete model,
the threshold rule, and the ``powerbond reduce`` contract."""

from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

import powerbond
from powerbond.cli import main
from powerbond.graph import BondGraph, C, Kind, One, R, Sf, Zero, signal
from powerbond.reduction import plan_removal, remove_elements
from powerbond.simulation.activity import Activity


def test_removing_the_dampers_is_the_half_car_without_damping():
    """Dampers on 1-junctions: zero damper force, i.e. the complete model with c_f = c_r = 0; the
    strut junctions left with one bond in and one out collapse."""
    model = powerbond.load("examples/half_car.yaml")
    reduced = remove_elements(model.graph, ["damper_f", "damper_r"])
    assert "strut_f" not in reduced.elements and "strut_r" not in reduced.elements
    assert len(reduced.elements) == len(model.graph.elements) - 4
    undamped = model.simulate(5.0, method="rk4", dt=1e-3, output_dt=0.01, params={"c_f": 0.0, "c_r": 0.0})
    removed = powerbond.Model(reduced).simulate(5.0, method="rk4", dt=1e-3, output_dt=0.01)
    for name in ("body.p", "body_J.p", "spring_f.q", "spring_r.q"):
        assert np.allclose(removed[name], undamped[name], rtol=1e-9, atol=1e-12)


def test_removing_a_resistor_on_a_zero_junction_leaves_its_flow_zero():
    """A current source into a capacitor parallel to a resistor: without the resistor the capacitor
    integrates the whole current, q = ∫ i dt = 2 t."""
    graph = BondGraph.from_parts("rc", [Sf("source", 2.0), Zero("node"), C("cap", compliance=1e-3),
                                        R("leak", resistance=10.0)],
                                 [("source", "node"), ("node", "cap"), ("node", "leak")])
    reduced = remove_elements(graph, ["leak"])
    result = powerbond.Model(reduced).simulate(1.0, method="rk4", dt=1e-3, output_dt=0.1)
    assert np.allclose(result["cap.q"], 2.0 * result.t, atol=1e-12)


def test_a_zero_source_passes_through_a_gear_and_the_empty_side_collapses():
    model = powerbond.load("examples/gear_pair.yaml")
    reduced = remove_elements(model.graph, ["J_out", "friction"])
    # shaft_out is left with the gear alone: zero effort; through the TF zero effort on shaft_in: dropped;
    # shaft_in is then a pass-through (one bond in, one out): the motor drives J_in directly
    assert set(reduced.elements) == {"motor", "J_in"}
    assert [(b.tail, b.head) for b in reduced.bonds] == [("motor", "J_in")]
    result = powerbond.Model(reduced).simulate(2.0, method="rk4", dt=1e-3, output_dt=0.1)
    assert np.allclose(result["J_in.f"], 10.0 / 0.02 * result.t, rtol=1e-12)


def test_an_element_an_expression_uses_cannot_be_removed():
    model = powerbond.load("examples/half_car.yaml")
    model.graph.add_signal(signal("bounce", "damper_f.e"))
    with pytest.raises(powerbond.ModelError, match="damper_f.*expression uses"):
        remove_elements(model.graph, ["damper_f"])


def test_the_threshold_removes_from_the_least_active_and_never_a_pinned_element():
    ranked = Activity("m", 1.0, (("a", "I", 60.0), ("b", "C", 25.0), ("c", "R", 10.0), ("d", "R", 3.0),
                                 ("e", "C", 2.0)), (), ())
    assert plan_removal(ranked, keep=0.95) == (["e", "d"], pytest.approx(0.95))
    assert plan_removal(ranked, keep=0.98) == (["e"], pytest.approx(0.98))
    removed, retained = plan_removal(ranked, keep=0.85, pinned={"d"})
    assert removed == ["e", "c"] and retained == pytest.approx(0.88)
    assert plan_removal(ranked, keep=1.0) == ([], 1.0)
    with pytest.raises(powerbond.ModelError, match="--keep"):
        plan_removal(ranked, keep=1.5)


def test_the_reduce_command_writes_a_model_that_checks_and_simulates(tmp_path):
    out = tmp_path / "reduced.yaml"
    result = CliRunner().invoke(main, ["reduce", "examples/half_car.yaml", "--keep", "0.98", "--t-end", "10",
                                       "--out", str(out), "--report", str(tmp_path / "report")])
    assert result.exit_code == 0, result.output
    assert "retained" in result.output and "0.98" in result.output
    assert CliRunner().invoke(main, ["check", str(out)]).exit_code == 0
    assert CliRunner().invoke(main, ["simulate", str(out), "--out", str(tmp_path / "r.csv")]).exit_code == 0
    text = (tmp_path / "report" / "report.md").read_text()
    assert "NRMSE" in text and (tmp_path / "report" / "body_f.png").exists()
    reduced = powerbond.load(out)
    complete = powerbond.load("examples/half_car.yaml")
    ranked = complete.activity(10.0)
    kept = [name for name, _, _ in ranked.elements if name in reduced.graph.elements
            and reduced.graph.elements[name].kind in (Kind.I, Kind.C, Kind.R)]
    assert ranked.retained(kept) >= 0.98


def test_a_sweep_writes_one_model_per_threshold(tmp_path):
    out = tmp_path / "reduced.yaml"
    result = CliRunner().invoke(main, ["reduce", "examples/half_car.yaml", "--keep", "0.99", "--keep", "0.97",
                                       "--pin", "damper_r", "--t-end", "10", "--out", str(out), "--method", "rk4",
                                       "--dt", "0.001"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "reduced_0.99.yaml").exists() and (tmp_path / "reduced_0.97.yaml").exists()
    strict = powerbond.load(tmp_path / "reduced_0.97.yaml").graph
    assert "damper_r" in strict.elements and "damper_f" not in strict.elements
    bad = CliRunner().invoke(main, ["reduce", "examples/half_car.yaml", "--keep", "0.9", "--pin", "road_f",
                                    "--out", str(out)])
    assert bad.exit_code == 2 and "road_f" in bad.output
