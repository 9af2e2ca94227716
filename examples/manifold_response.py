"""Seed 003's finding on the intake manifold (§IV): the pressure answers a throttle-flow step about
40 % faster in the adiabatic manifold than in the isothermal one (docs/control-oriented.md §13).

    python examples/manifold_response.py [--out docs/figures/manifold_adiabatic_isothermal.png]

The polytropic manifold (intake_manifold_polytropic.yaml: V_m = 2.5 L) between a throttle flow
stepping 10 % up at 10 ms and a speed-density port flow W_o = c p / T (c = eta_v V_d w / (4 pi R),
the sedan's 2.0 L engine at 200 rad/s), the incoming air and the walls at 310 K: K_h = 0 is the
adiabatic manifold, K_h = 1e5 holds the air at the wall's temperature (isothermal). By hand, from
the linearised balances: tau_iso = V / (R c), tau_ad = V / (kappa R c) = tau_iso / kappa.
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

import numpy as np

PARTS = Path(__file__).resolve().parent.parent / "src" / "powerbond" / "vehicles" / "parts"
V_M, R_AIR, KAPPA = 0.0025, 287.05, 1.4
C_PORT = 0.95 * 0.002 * 200.0 / (4 * math.pi * R_AIR)   # [kg K/(s Pa)]: W_o = C_PORT p / T
T_AIR, P_0, T_STEP = 310.0, 40000.0, 0.01
W_0 = C_PORT * P_0 / T_AIR                               # the steady flow at P_0 [kg/s]


def rig_text(K_h: float, *, step: float = 1.1, dt: float = 2e-5) -> str:
    return f"""name: manifold_rig
parameters: {{W0: {W_0!r}, W1: {W_0 * step!r}, c: {C_PORT!r}, t_step: {T_STEP}}}
signals:
  w_in: "W0 if t < t_step else W1"
submodels:
  m: {{file: {PARTS / 'intake_manifold_polytropic.yaml'}, parameters: {{K_h: {K_h}, T_a: {T_AIR}, T_w: {T_AIR},
       T_start: {T_AIR}, p_start: {P_0}}}, signals: {{inflow: w_in}}}}
elements:
  throttle: {{type: Sf, flow: w_in}}
  port: {{type: R, flow: "c*e/m.temperature"}}
bonds: [[throttle, m.inlet], [m.outlet, port]]
simulation: {{t_end: 0.6, method: rk4, dt: {dt}, output_dt: 1.0e-4}}
"""


def response(K_h: float) -> tuple[np.ndarray, np.ndarray, float]:
    """Time, pressure and the pressure's time constant (63.2 % of its step) after the flow step."""
    import powerbond

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "rig.yaml"
        path.write_text(rig_text(K_h))
        result = powerbond.load(path).simulate()
    t, p = np.asarray(result.t), np.asarray(result["m.pressure"])
    before, after = p[np.searchsorted(t, T_STEP) - 1], p[-1]
    crossed = np.argmax(p >= before + (1 - math.exp(-1)) * (after - before))
    return t, p, float(t[crossed] - T_STEP)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="manifold_adiabatic_isothermal.png")
    args = parser.parse_args(argv)
    tau_iso = V_M / (R_AIR * C_PORT)
    runs = {"adiabatic (K_h = 0)": response(0.0), "isothermal (K_h = 1e5)": response(1e5)}
    for label, (_, _, tau) in runs.items():
        print(f"{label}: tau = {tau * 1e3:.2f} ms")
    (_, _, tau_ad), (_, _, tau_is) = runs.values()
    print(f"by hand: tau_iso = V/(R c) = {tau_iso * 1e3:.2f} ms, tau_ad = tau_iso/kappa = {tau_iso / KAPPA * 1e3:.2f} ms")
    print(f"isothermal / adiabatic = {tau_is / tau_ad:.3f} (the seed: the adiabatic pressure response 40 % faster)")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axis = plt.subplots(figsize=(6.5, 3.6))
    for label, (t, p, tau) in runs.items():
        axis.plot((t - T_STEP) * 1e3, (p - P_0) / (p[-1] - P_0), label=f"{label}: τ = {tau * 1e3:.1f} ms")
    axis.axhline(1 - math.exp(-1), color="0.7", lw=0.8)
    axis.set_xlim(-10, 300)
    axis.set_xlabel("time after a 10 % throttle-flow step [ms]")
    axis.set_ylabel("manifold pressure, share of its step")
    axis.set_title("polytropic manifold (seed 003): adiabatic against isothermal")
    axis.legend(loc="lower right")
    figure.tight_layout()
    figure.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
