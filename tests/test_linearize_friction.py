"""Model.linearize at an operating point with stick–slip elements: a held clutch is rigid, a
slipping one passes its constant capacity (no stiffness), against the closed forms of the two
systems (simulation/operating_point.py)."""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

import powerbond
from powerbond.cli import main
from powerbond.errors import ModelError

J1, J2, K, T_C = 0.5, 0.2, 100.0, 50.0   # examples/clutch_on_a_spring.yaml
# a driving inertia J1, a clutch of capacity T_c to an output inertia J2 on a spring k to ground:
# held, (J1 + J2) on k; slipping, J2 alone on k (the clutch's torque does not depend on the states)
EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "clutch_on_a_spring.yaml"
HELD = math.sqrt(K / (J1 + J2))      # 11.952 rad/s
SLIPPING = math.sqrt(K / J2)         # 22.361 rad/s


@pytest.fixture(scope="module")
def model():
    clutch = powerbond.load(EXAMPLE)
    values = clutch.parameter_values()
    assert (values["J1"], values["J2"], values["k"], values["T_c"]) == (J1, J2, K, T_C)
    return EXAMPLE, clutch


def frequency(linear) -> float:
    return float(np.max(np.abs(linear.eigenvalues().imag)))


def test_at_rest_within_capacity_the_clutch_is_held(model):
    _, clutch = model
    assert frequency(clutch.linearize()) == pytest.approx(HELD, rel=1e-12)
    # a preload the clutch still holds: k q = 40 N m on J2, the hold J1/(J1 + J2) x 40 = 28.6 < 50
    assert frequency(clutch.linearize(at={"spring.q": 0.4})) == pytest.approx(HELD, rel=1e-12)


def test_a_hold_beyond_capacity_or_a_slip_makes_it_slip(model):
    _, clutch = model
    # k q = 1000 N m: the hold 714 N m > T_c, so it slips at once
    assert frequency(clutch.linearize(at={"spring.q": 10.0})) == pytest.approx(SLIPPING, rel=1e-12)
    # the two sides turning apart (J_a.p = J1 x 1 rad/s, J_b at rest)
    assert frequency(clutch.linearize(at={"J_a.p": J1})) == pytest.approx(SLIPPING, rel=1e-12)


def test_a_clutch_of_no_capacity_holds_nothing(model):
    """T_c = 0 (a released clutch) at rest with the spring preloaded: the hold 28.6 N m is beyond
    its zero capacity either way, so it slips (and is not taken for a freewheel, whose slipping
    effort is also a single value)."""
    _, clutch = model
    linear = clutch.linearize(at={"spring.q": 0.4}, params={"T_c": 0.0})
    assert frequency(linear) == pytest.approx(SLIPPING, rel=1e-12)


def test_the_mode_can_be_set_as_part_of_the_operating_point(model):
    _, clutch = model
    assert frequency(clutch.linearize(at={"clutch.stuck": 0})) == pytest.approx(SLIPPING, rel=1e-12)
    assert frequency(clutch.linearize(at={"J_a.p": J1, "clutch.stuck": 1})) == pytest.approx(HELD, rel=1e-12)
    with pytest.raises(ModelError, match="no such state or discrete variable"):
        clutch.linearize(at={"clutch.stuk": 1})


def test_the_command_line_takes_the_mode_in_at(model):
    path, _ = model
    result = CliRunner().invoke(main, ["linearize", str(path), "--json", "--at", "clutch.stuck=0"])
    assert result.exit_code == 0, result.output
    imag = max(abs(v[1]) for v in json.loads(result.output)["eigenvalues"])
    assert imag == pytest.approx(SLIPPING, rel=1e-12)
