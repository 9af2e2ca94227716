"""Events: located zero crossings, guards, assignments to states and discrete variables."""

import math

import numpy as np
import pytest

import powerbond
from powerbond.graph import BondGraph, C, I, One, Se, discrete, event, state

G, H0, RESTITUTION = 9.81, 2.0, 0.8


def ball():
    graph = BondGraph.from_parts("ball", [Se("gravity", -G), One("j"), I("ball", inertia=1.0)],
                                 [("gravity", "j"), ("j", "ball")])
    graph.add_signal(state("height", der="ball.f", initial=H0))
    graph.add_discrete(discrete("bounces", 0))
    graph.add_event(event("impact", "-height", {"ball.p": f"-{RESTITUTION}*ball.p", "bounces": "bounces + 1"}))
    return graph


def bounce_times(n: int) -> list[float]:
    """Free fall from H0, then flights of 2 e^k v1 / g: t_k = t1 + Σ_{j<k} 2 e^j v1 / g."""
    t1 = math.sqrt(2 * H0 / G)
    v1 = G * t1
    times = [t1]
    for k in range(1, n):
        times.append(times[-1] + 2 * RESTITUTION**k * v1 / G)
    return times


@pytest.mark.parametrize("method, tolerance", [("rk4", 1e-9), ("RK45", 1e-7), ("DOP853", 1e-7), ("BDF", 1e-5)])
def test_a_bouncing_ball_hits_the_ground_when_the_closed_form_says(method, tolerance):
    result = powerbond.Model(ball()).simulate(4.0, method=method, dt=1e-3, output_dt=0.01, rtol=1e-10, atol=1e-12)
    expected = bounce_times(5)
    assert result.event_times("impact")[:5] == pytest.approx(expected, abs=tolerance * 10)
    after_third = (result.t > expected[2]) & (result.t < expected[3])
    assert np.all(result["bounces"][after_third] == 3)


def test_zero_crossings_of_an_oscillator_are_counted_in_both_directions():
    """x = A sin(w t) (a mass on a spring released at the centre): zero crossings at k π / w."""
    m, k, v0 = 1.0, 4.0, 1.0
    graph = BondGraph.from_parts("oscillator", [One("j"), I("mass", inertia=m, p0=m * v0), C("spring", stiffness=k)],
                                 [("j", "mass"), ("j", "spring")])
    graph.add_discrete(discrete("crossings", 0))
    graph.add_event(event("zero", "spring.q", {"crossings": "crossings + 1"}, direction="both"))
    graph.add_event(event("up", "spring.q", {}, direction="rising"))
    result = powerbond.Model(graph).simulate(10.0, method="rk4", dt=1e-3, output_dt=0.1)
    w = math.sqrt(k / m)
    expected = [n * math.pi / w for n in range(1, int(10 * w / math.pi) + 1)]
    assert result.event_times("zero") == pytest.approx(expected, abs=1e-9)
    assert result.event_times("up") == pytest.approx(expected[1::2], abs=1e-9)
    assert result["crossings"][-1] == len(expected)


def test_a_guard_keeps_an_event_from_firing():
    graph = ball()
    graph.add_discrete(discrete("armed", 0))
    graph.events["impact"] = event("impact", "-height", {"ball.p": "-0.8*ball.p"}, guard="armed == 1")
    result = powerbond.Model(graph).simulate(1.0, method="rk4", dt=1e-3, output_dt=0.01)
    assert len(result.event_times("impact")) == 0
    assert result["height"][-1] == pytest.approx(H0 - G / 2, abs=1e-9)  # it fell through the floor


@pytest.mark.parametrize("method", ["rk4", "RK45"])
def test_events_that_keep_firing_at_one_instant_are_reported_as_chattering(method):
    graph = BondGraph.from_parts("flip", [Se("push", 1.0), One("j"), I("mass", inertia=1.0)],
                                 [("push", "j"), ("j", "mass")])
    graph.add_signal(state("x", der="mass.f", initial=-1.0))
    # each firing puts the state back below zero, so the crossing repeats without time advancing
    graph.add_event(event("reset", "x", {"x": "-1e-300"}))
    with pytest.raises(powerbond.SimulationError, match="chattering") as caught:
        powerbond.Model(graph).simulate(3.0, method=method, dt=1e-3, output_dt=0.1)
    assert caught.value.partial is not None and caught.value.time == pytest.approx(math.sqrt(2.0), abs=1e-3)


def test_a_condition_that_cannot_change_is_an_error_naming_the_event():
    graph = ball()
    graph.add_event(event("never", "bounces - 3", {}))
    with pytest.raises(powerbond.ModelError, match="event 'never'.*never changes"):
        powerbond.Model(graph).equations()


def test_a_condition_that_is_not_a_number_is_an_error_naming_the_event():
    graph = ball()
    graph.add_event(event("vague", "height > 1 and t > 2", {}))
    with pytest.raises(powerbond.ModelError, match="event 'vague'.*not a number"):
        powerbond.Model(graph)
