"""Semi-implicit Euler splits a step whose I - h J has a negative determinant (docs/conventions.md §8):
there a real mode grows faster than 1/h and (I - h J)^-1 turns its sign.

A mass on a negative damper (an R with e = -c f, which pumps power in), m v' = c v: v = v0 e^(c t / m).
At h = 20 ms, h c/m = 3 and one step gives v0 / (1 - 3) = -v0 / 2: the speed flipped and fell, the
energy the pump puts in (c v^2 >= 0) taken out. Split to 5 ms (h c/m = 0.75) every step gives
v0 / 0.25 = 4 v0, above the true e^0.75 = 2.1 v0 (implicit Euler over-grows a growing mode:
1/(1 - z) >= e^z for 0 <= z < 1), so the run lies above the closed form and never below it."""

import math

import numpy as np
import pytest

import powerbond
from powerbond.modelfile import loads_graph
from powerbond.vehicles.cycles import load_cycle
from powerbond.vehicles.run import simulate_vehicle

NEGATIVE_DAMPER = """
name: negative_damper
parameters: {m: 1.0, c: 150.0}
elements:
  hub: {type: '1'}
  mass: {type: I, inertia: m, p0: 1.0}
  pump: {type: R, effort: -c*f}
bonds:
  - [hub, mass]
  - [hub, pump]
"""


@pytest.mark.parametrize("backend", ["c", "python"])
def test_a_growing_mode_keeps_its_sign_and_grows_at_least_as_the_closed_form(backend):
    graph, _ = loads_graph(NEGATIVE_DAMPER)
    result = powerbond.Model(graph).simulate(0.1, method="euler-si", dt=0.02, output_dt=0.02, backend=backend)
    t, v = np.asarray(result.t), np.asarray(result["mass.f"])
    assert np.all(v > 0) and np.all(np.diff(v) > 0)
    assert np.all(v >= np.exp(150.0 * t) * (1 - 1e-12))
    assert v[1] == pytest.approx(4.0**4)            # four steps of 5 ms: (1 / (1 - 0.75))^4


def test_sedan_planetary_runs_the_whole_udds_at_semi_implicit_euler():
    """The clutches' Stribeck mode (+1094 1/s in the 1-2 upshift, docs/sedan-planetary.md) made
    I - h J negative at 5, 2 and 1 ms, and the runs blew up; split, the 5 ms run follows the trace."""
    _, result, summary = simulate_vehicle("sedan-planetary", "udds", method="euler-si", dt=0.005, energy=False)
    assert result.success and result.t[-1] == pytest.approx(load_cycle("udds").duration)
    assert summary.max_speed_error_mps < 0.6
    assert math.isfinite(summary.fuel_kg) and summary.fuel_kg > 0
