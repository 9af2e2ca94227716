"""Seed 003 §IV: "the pressure response p is 40 % faster for the adiabatic than the isothermal
manifold" — the polytropic manifold part against the linearised balances by hand
(examples/manifold_response.py: tau_iso = V/(R c), tau_ad = tau_iso / kappa)."""

import math
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "examples"))
import manifold_response as rig  # noqa: E402


def test_adiabatic_pressure_answers_kappa_times_faster():
    tau_iso = rig.V_M / (rig.R_AIR * rig.C_PORT)
    _, _, tau_ad = rig.response(0.0)
    _, _, tau_is = rig.response(1e5)
    assert tau_ad == pytest.approx(tau_iso / rig.KAPPA, rel=0.01)
    assert tau_is == pytest.approx(tau_iso, rel=0.01)
    assert tau_is / tau_ad == pytest.approx(1.4, rel=0.01)          # the seed's 40 %


def test_both_settle_at_the_same_pressure():
    """Inflow air and walls at the same temperature: p = W T / c in either case."""
    for K_h in (0.0, 1e5):
        _, p, _ = rig.response(K_h)
        assert p[-1] == pytest.approx(rig.W_0 * 1.1 * rig.T_AIR / rig.C_PORT, rel=2e-3)
        assert p[0] == pytest.approx(rig.P_0, rel=1e-9)
        assert math.isfinite(p.max())
