"""Mean-value replacement of a switched part (reduction/averaging.py), against closed forms of the
chopper-charged capacitor (examples/pwm_charger.yaml): v = V_s (1 − exp(−D t/(R C))) for the mean,
the same curve at every period's start for the switched circuit, and the ripple's exact share."""

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

import powerbond
from powerbond.cli import main
from powerbond.errors import ModelError
from powerbond.graph import event
from powerbond.modelfile import loads_graph
from powerbond.modelfile.writer import dumps_graph
from powerbond.reduction.averaging import average, judged_activity, mean_power, switched_variables
from powerbond.simulation.model import Model

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "pwm_charger.yaml"
V_S, R_SW, C, T, D = 12.0, 1.0, 0.01, 1e-3, 0.25


def charge(t):
    return V_S * (1 - np.exp(-D * np.asarray(t) / (R_SW * C)))


@pytest.fixture(scope="module")
def charger():
    return powerbond.load(EXAMPLE)


def test_the_switched_circuit_is_on_the_mean_curve_at_every_period(charger):
    """Shut, the capacitor holds its charge; closed for D T it relaxes with R C: at t = k T the
    switched circuit is exactly where the mean circuit is."""
    result = charger.simulate()
    assert len(result.events) == 2 * round(0.2 / T)
    assert np.max(np.abs(result["capacitor.e"] - charge(result.t))) < 1e-8


def test_the_averaged_circuit_is_the_mean_curve_and_has_no_events(charger):
    averaged = Model(average(charger.graph, ["open"]), settings=charger.settings)
    assert "open" not in averaged.graph.discrete and not averaged.graph.events
    result = averaged.simulate(dt=1e-4)
    assert len(result.events) == 0
    assert np.max(np.abs(result["capacitor.e"] - charge(result.t))) < 1e-10


def test_the_ripple_activity_is_its_closed_form(charger):
    """Per period, open: |P − P_mean| = (1 − D) e²/R with e = e_k exp(−s/RC); shut: D e²/R at the held
    e: A_ripple / A_switch = (1 − D)(1 + x/(eˣ − 1)), x = 2 D T/(R C) (→ 2(1 − D) for short periods)."""
    activity, (record,), _ = judged_activity(charger, threshold=1.0, settings={})
    x = 2 * D * T / (R_SW * C)
    expected = (1 - D) * (1 + x / math.expm1(x))
    switch = next(a for name, _, a in activity.elements if name == "switch")
    assert record.ripple / switch == pytest.approx(expected, rel=1e-6)
    assert record.share == pytest.approx(record.ripple / activity.total, rel=1e-12)
    assert record.applied and record.events == ("switch_on", "switch_off") and record.elements == ("switch",)


def test_a_ripple_above_the_threshold_keeps_the_part_switched(charger):
    _, (record,), _ = judged_activity(charger, threshold=1e-3, settings={})
    assert not record.applied and "kept switched open" in record.line()


def test_the_mean_power_is_the_law_at_the_same_conjugate_variable(charger):
    assert str(mean_power(charger.graph, "switch", {"open": switched_variables(charger.graph)["open"]})) == \
        "switch.e * (D * switch.e / R_sw)"


def test_averaging_refuses_an_event_that_also_assigns_something_else(charger):
    graph = replace(charger.graph, events=dict(charger.graph.events))
    graph.events["switch_off"] = event("switch_off", "sin(2*pi*(t/T - D))", {"open": 0, "capacitor.q": 0})
    with pytest.raises(ModelError, match=r"event 'switch_off'.*also assigns capacitor.q"):
        average(graph, ["open"])
    with pytest.raises(ModelError, match="not a discrete variable with a declared mean"):
        average(charger.graph, ["gear"])


def test_a_storage_law_reading_a_switched_variable_is_refused(charger):
    graph, _ = loads_graph(EXAMPLE.read_text().replace("compliance: C}", "compliance: C*(1 + open)}"),
                           source="switched.yaml")
    with pytest.raises(ModelError, match="element 'capacitor'.*only an R's effort: or flow: law"):
        mean_power(graph, "capacitor", switched_variables(graph))


def test_the_mean_survives_a_file_round_trip(charger):
    text = dumps_graph(charger.graph, charger.settings)
    assert 'open: {initial: "1", mean: "D"}' in text
    graph, _ = loads_graph(text, source="again.yaml")
    assert str(graph.discrete["open"].mean) == "D"


def test_the_cli_averages_where_the_threshold_allows(tmp_path):
    out = tmp_path / "reduced.yaml"
    outcome = CliRunner().invoke(main, ["reduce", str(EXAMPLE), "--keep", "1", "--out", str(out),
                                        "--average-below", "1"])
    assert outcome.exit_code == 0, outcome.output
    assert "averaged open -> D" in outcome.output
    reduced = powerbond.load(out)
    assert not reduced.graph.events and str(reduced.graph.signals["open"].expr) == "D"
    outcome = CliRunner().invoke(main, ["reduce", str(EXAMPLE), "--keep", "1", "--out", str(out)])
    assert outcome.exit_code == 0 and "kept switched open (ripple 7.46e-01" in outcome.output
    assert powerbond.load(out).graph.events
    outcome = CliRunner().invoke(main, ["reduce", str(EXAMPLE), "--keep", "1", "--out", str(out),
                                        "--average-below", "2"])
    assert outcome.exit_code == 2 and "--average-below" in outcome.output


def test_the_averaged_injectors_meter_the_ecus_demand_and_lose_their_crank_angle():
    """The fuel delivery system (seed 000 ch. 2) with its four needles averaged (θ_on/720 each): the
    crank angle, read only by the injectors' events, goes with them; the ECU's pulse width
    θ_on = 360 ṁ_air/(n_s AFR ρ Q_static) then meters ρ Q(Δp) θ_on/720 = (ṁ_air/AFR/4) Q(Δp)/Q_static
    at each nozzle continuously, Q(Δp) = C_d A √(2Δp/ρ), and over one second it delivers what the pulsed injectors deliver, within the
    part-pulses at the ends (27 pulses)."""
    delivery = powerbond.load(Path(powerbond.__file__).parent / "vehicles" / "parts" / "fuel_delivery.yaml")
    switched = list(switched_variables(delivery.graph))
    assert switched == [f"inj{k}.open" for k in range(1, 5)]
    graph = average(delivery.graph, switched)
    assert not graph.events and "crank" not in graph.signals and "inj1.crank" not in graph.signals
    assert "theta_on" in graph.signals
    averaged = Model(graph, settings=delivery.settings).simulate(dt=1e-4)
    for k in range(1, 5):
        nozzle = np.asarray(averaged[f"inj{k}.valve.e"])
        demand = 3.0e-3 / 14.7 / 4 * 1.05e-7 * np.sqrt(2 * nozzle / 745) / 3.0e-6
        assert np.allclose(745 * np.asarray(averaged[f"inj{k}.valve.f"]), demand, rtol=1e-9)
    pulsed = delivery.simulate()
    assert pulsed["injected_mass"][-1] == pytest.approx(averaged["injected_mass"][-1], rel=0.02)
