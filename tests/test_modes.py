"""Linear modes against closed forms: a mass–spring–damper and the half car's hand-built A matrix."""

import json
import math

import numpy as np
import pytest
from click.testing import CliRunner

import powerbond
from powerbond.analysis import modes
from powerbond.cli import main
from powerbond.graph import BondGraph, C, I, One, R


def test_a_mass_spring_damper_has_its_textbook_frequency_and_damping():
    m, k, c = 2.0, 800.0, 8.0
    graph = BondGraph.from_parts("msd", [One("v"), I("mass", inertia=m), C("spring", stiffness=k),
                                         R("damper", resistance=c)], [("v", "mass"), ("v", "spring"), ("v", "damper")])
    (mode,) = modes(powerbond.Model(graph).linearize())
    assert mode.frequency_hz == pytest.approx(math.sqrt(k / m) / (2 * math.pi), rel=1e-12)
    assert mode.damping_ratio == pytest.approx(c / (2 * math.sqrt(k * m)), rel=1e-12)
    assert {name for name, _ in mode.participation} == {"mass.p", "spring.q"}
    assert sum(share for _, share in mode.participation) == pytest.approx(1.0)


def test_the_half_car_modes_are_those_of_its_hand_built_state_matrix():
    """States (spring_f.q, spring_r.q, body.p, body_J.p), docs/examples.md: with v = p/m, w = p_J/J,
    F_f = k_f q_f + c_f (−v − b w), F_r = k_r q_r + c_r (−v + a w)."""
    m, J, a, b, kf, cf, kr, cr = 1080.0, 250.0, 1.1, 0.9, 20000.0, 100.0, 20000.0, 100.0
    A = np.array([
        [0, 0, -1 / m, -b / J],
        [0, 0, -1 / m, a / J],
        [kf, kr, -(cf + cr) / m, (-cf * b + cr * a) / J],
        [b * kf, -a * kr, (-cf * b + cr * a) / m, -(cf * b * b + cr * a * a) / J],
    ])
    expected = sorted((v for v in np.linalg.eigvals(A) if v.imag >= 0), key=abs)
    found = modes(powerbond.load("examples/half_car.yaml").linearize())
    assert len(found) == 2
    for mode, value in zip(found, expected):
        assert mode.eigenvalue == pytest.approx(value, rel=1e-9)
        assert mode.frequency_hz == pytest.approx(abs(value) / (2 * math.pi), rel=1e-9)
        assert mode.damping_ratio == pytest.approx(-value.real / abs(value), rel=1e-9)
    assert found[0].participation[0][0] == "body.p"     # heave first, then pitch
    assert found[1].participation[0][0] == "body_J.p"


def test_the_modes_command_prints_the_contract_json():
    result = CliRunner().invoke(main, ["modes", "examples/half_car.yaml", "--json"])
    assert result.exit_code == 0, result.output
    entries = json.loads(result.output)
    for entry in entries:
        re, im = entry["eigenvalue"]
        magnitude = math.hypot(re, im)
        assert entry["frequency_hz"] == pytest.approx(magnitude / (2 * math.pi))
        assert entry["damping_ratio"] == pytest.approx(-re / magnitude)
    assert [math.hypot(*e["eigenvalue"]) for e in entries] == sorted(math.hypot(*e["eigenvalue"]) for e in entries)
