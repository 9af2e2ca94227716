"""Modulated sources and moduli, state-dependent laws: closed forms for each."""

import math

import numpy as np
import pytest

from powerbond import BondGraph, C, I, Model, One, R, Se, TF, Zero
from powerbond.graph import Element, Kind
from powerbond.graph.elements import as_expr


def build(elements, bonds, parameters=None):
    return Model(BondGraph.from_parts("modulated", elements, bonds, parameters=parameters))


def test_speed_dependent_torque_source():
    """MSe T = T0 (1 − w/w_max) on an inertia: w = w_max (1 − exp(−T0 t / (J w_max)))."""
    model = build([Se("motor", "T0*(1 - shaft.f/w_max)", modulated=True), One("shaft"), I("rotor", inertia="J")],
                  [("motor", "shaft"), ("shaft", "rotor")], {"T0": 2.0, "w_max": 50.0, "J": 0.1})
    result = model.simulate(5.0, method="rk4", dt=1e-3)
    expected = 50.0 * (1 - np.exp(-2.0 * result.t / (0.1 * 50.0)))
    assert np.allclose(result["rotor.f"], expected, atol=1e-9)
    # the modulation is state feedback: linearised, A = −T0/(J w_max) and B = 1/J
    linear = model.linearize()
    assert linear.A[0, 0] == pytest.approx(-2.0 / (0.1 * 50.0))
    assert linear.B[0, 0] == pytest.approx(1.0)


def test_time_varying_transformer_ratio():
    """MTF n(t) = 1 + t between a constant-speed source side and a damper: the force on the damper
    side is e_out = e_in / n; with Sf w0 into the TF: f_out = n w0, e_in = n·e_out = n·c·n·w0."""
    from powerbond import Sf

    model = build([Sf("drive", "w0"), TF("gear", "1 + t", modulated=True), R("load", resistance="c")],
                  [("drive", "gear"), ("gear", "load")], {"w0": 3.0, "c": 2.0})
    result = model.simulate(2.0, method="rk4", dt=1e-2)
    n = 1 + result.t
    assert np.allclose(result["load.f"], n * 3.0)
    assert np.allclose(result["drive.e"], n * 2.0 * n * 3.0)
    assert np.allclose(result.power_balance(), 0.0, atol=1e-9)


def test_state_dependent_inertia_flow_law_conserves_its_energy():
    """An I with f = p/m (1 + a p²) on a spring: H = p²/(2m) + a p⁴/(4m) + k q²/2 is conserved."""
    inertia = Element("mass", Kind.I, {"flow": as_expr("p/m*(1 + a*p**2)"), "p0": as_expr(1.5)})
    model = build([Zero("node"), inertia, C("spring", stiffness="k")], [("node", "mass"), ("node", "spring")],
                  {"m": 2.0, "a": 0.3, "k": 8.0})
    result = model.simulate(5.0, method="DOP853", rtol=1e-11, atol=1e-13, output_dt=1e-2)
    p, q = result["mass.p"], result["spring.q"]
    energy = p**2 / 4.0 + 0.3 * p**4 / 8.0 + 8.0 * q**2 / 2.0
    assert np.ptp(energy) < 1e-8 * energy[0]
    assert np.allclose(result["mass.f"], p / 2.0 * (1 + 0.3 * p**2))


def test_hardening_spring_law_and_quadratic_damper():
    """C with e = k q + k3 q³ and R with e = c f|f|: the decay dissipates exactly the lost energy."""
    model = build([One("v"), I("mass", inertia=1.0, p0=2.0), C("spring", effort="k*q + k3*q**3"),
                   R("damper", effort="c*f*abs(f)")],
                  [("v", "mass"), ("v", "spring"), ("v", "damper")], {"k": 4.0, "k3": 2.0, "c": 0.5})
    result = model.simulate(4.0, method="DOP853", rtol=1e-11, atol=1e-13, output_dt=1e-3)
    q, p = result["spring.q"], result["mass.p"]
    energy = p**2 / 2 + 4.0 * q**2 / 2 + 2.0 * q**4 / 4
    from scipy.integrate import cumulative_simpson

    dissipated = cumulative_simpson(result["damper.power"], x=result.t, initial=0.0)
    assert np.allclose(energy[0] - energy, dissipated, atol=1e-6)
    assert np.all(np.diff(energy) <= 1e-9)
    assert math.isclose(result["damper.e"][1], 0.5 * result["damper.f"][1] * abs(result["damper.f"][1]), rel_tol=1e-9)
