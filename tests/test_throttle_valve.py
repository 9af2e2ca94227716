"""throttle_valve.yaml (a throttle between two volumes, engine_turbo.yaml's) against the
compressible-orifice law written here: choked, subsonic, reversed, and linear below PR_lin where it
meets the orifice law's value at its ends."""

import math
from pathlib import Path

import numpy as np
import pytest

import powerbond

PART = Path(__file__).resolve().parent.parent / "src" / "powerbond" / "vehicles" / "parts" / "throttle_valve.yaml"


def orifice(p_u, p_d, *, area, T_u, C_d=0.8, R=287.05, g=1.4):
    """W = sign(p_u - p_d) C_d A p_hi / sqrt(R T_u) Psi(p_lo / p_hi), Heywood's Psi (App. C)."""
    high, low = max(p_u, p_d), min(p_u, p_d)
    x = low / high
    if x <= (2 / (g + 1)) ** (g / (g - 1)):
        psi = math.sqrt(g) * (2 / (g + 1)) ** ((g + 1) / (2 * (g - 1)))
    else:
        psi = math.sqrt(2 * g / (g - 1) * (x ** (2 / g) - x ** ((g + 1) / g)))
    return math.copysign(C_d * area * high / math.sqrt(R * T_u) * psi, p_u - p_d)


def flow(tmp_path, p_u, p_d, *, throttle=0.3, T_u=320.0):
    text = f"""name: valve_rig
submodels:
  valve: {{file: {PART}, signals: {{throttle: {throttle!r}, upstream_pressure: {p_u!r}, upstream_temperature: {T_u!r}}}}}
elements:
  upstream: {{type: Se, effort: {p_u!r}}}
  downstream: {{type: '0'}}
  volume: {{type: C, stiffness: 1.0e12, q0: {p_d / 1.0e12!r}}}
bonds: [[upstream, valve.inlet], [valve.outlet, downstream], [downstream, volume]]
simulation: {{t_end: 1}}
"""
    path = tmp_path / "valve.yaml"
    path.write_text(text, encoding="utf-8")
    result = powerbond.load(path).simulate(1e-9, method="rk4", dt=1e-9, output_dt=1e-9)
    return float(np.asarray(result["valve.plate.f"])[0]), float(np.asarray(result["valve.area"])[0])


@pytest.mark.parametrize("p_u, p_d", [(150000, 40000), (150000, 120000), (100000, 140000), (150000, 149000)])
def test_the_flow_is_the_compressible_orifice_law(tmp_path, p_u, p_d):
    """Choked at 40/150 kPa, subsonic at 120/150, reversed at 140/100 (the manifold above the boost:
    p_hi = p_d), at 1 kPa of drop on the orifice law (outside the linear band, 0.5 %)."""
    got, area = flow(tmp_path, p_u, p_d)
    assert got == pytest.approx(orifice(p_u, p_d, area=area, T_u=320.0), rel=1e-12)


def test_below_pr_lin_the_flow_is_linear_and_meets_the_law_at_its_end(tmp_path):
    """Within PR 1.005 the flow is C_d A p_hi Psi(1/PR_lin) (PR - 1) / ((PR_lin - 1) sqrt(R T_u)),
    PR = p_hi / p_lo (its slope finite at zero flow): at half the drop p_hi (PR - 1) is
    (p_d + e/2)/(p_d + e) / 2 of the band's end, where it equals the orifice law."""
    p_d = 150000.0
    edge = p_d * 1.005 - 1e-6
    at_edge, area = flow(tmp_path, edge, p_d)
    half, _ = flow(tmp_path, p_d + (edge - p_d) / 2, p_d)
    assert at_edge == pytest.approx(orifice(edge, p_d, area=area, T_u=320.0), rel=1e-6)
    drop = edge - p_d
    assert half == pytest.approx(at_edge / 2 * (p_d + drop / 2) / (p_d + drop), rel=1e-9)
