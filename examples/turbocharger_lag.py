"""Seed 002's turbocharger (turbocharger.yaml) on a test rig: turbo lag after a step of the exhaust
flow, with the wastegate shut and half open (docs/turbocharger.md).

    python examples/turbocharger_lag.py [--out docs/figures/turbocharger_lag.png]

The rig: the compressor feeds a 3 L boost volume at 320 K drained by a speed-density port,
W = c p_2 (c = 4e-7 kg/(s Pa): an engine's intake at a fixed speed); the turbine takes a 2 L exhaust
volume at T_3 = 1100 K fed a given exhaust flow. At t = 0.5 s the exhaust flow steps from
0.03 to 0.14 kg/s (a tip-in's exhaust, the engine's speed held). The shaft needs about a second to
follow: its inertia against the small surplus of the turbine's power over the compressor's.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

PART = Path(__file__).resolve().parent.parent / "src" / "powerbond" / "vehicles" / "parts" / "turbocharger.yaml"
R_AIR = 287.05
STEP = "0.03 if t < 0.5 else 0.14"      # the exhaust flow [kg/s]


def rig(folder: Path, *, exhaust_flow: float | str, wastegate: float = 0.0, port: float = 4.0e-7,
        p_boost: float = 101325.0, p_exhaust: float = 104000.0, w_start: float = 2000.0, t_3: float = 1100.0):
    """The turbocharger between the boost volume (W = ``port`` p_2 out of it) and the exhaust volume
    fed ``exhaust_flow`` [kg/s] (a number or an expression of t), as a loaded :class:`powerbond.Model`."""
    import powerbond

    text = f"""name: turbo_rig
parameters: {{T_3: {t_3!r}, V_b: 0.003, V_x: 0.002, T_b: 320, c_port: {port!r}, R_air: {R_AIR!r}}}
signals:
  exhaust_flow: "{exhaust_flow}"
submodels:
  tc: {{file: {PART}, parameters: {{w_start: {w_start!r}}}, signals: {{exhaust_temperature: T_3, wastegate: {wastegate!r}}}}}
elements:
  boost: {{type: '0'}}
  boost_air: {{type: C, stiffness: R_air*T_b/V_b, q0: {p_boost!r}*V_b/(R_air*T_b)}}
  engine_port: {{type: R, flow: c_port*e}}
  exhaust: {{type: '0'}}
  exhaust_gas: {{type: C, stiffness: 287*T_3/V_x, q0: {p_exhaust!r}*V_x/(287*T_3)}}
  exhaust_feed: {{type: Sf, flow: exhaust_flow}}
bonds: [[tc.compressor_outlet, boost], [boost, boost_air], [boost, engine_port], [exhaust_feed, exhaust],
        [exhaust, exhaust_gas], [exhaust, tc.turbine_inlet]]
simulation: {{t_end: 1}}
"""
    path = folder / "turbo_rig.yaml"
    path.write_text(text, encoding="utf-8")
    return powerbond.load(path)


def lag_runs() -> dict[float, object]:
    """The step with the wastegate shut (0) and half open (0.5): {opening: result}, each started
    at its steady state before the step (a 3 s run-in at the low flow)."""
    runs = {}
    with tempfile.TemporaryDirectory() as folder:
        for opening in (0.0, 0.5):
            settle = rig(Path(folder), exhaust_flow=0.03, wastegate=opening).simulate(3.0, method="ros2", dt=1e-3,
                                                                                     output_dt=3.0)
            w_0 = float(settle["tc.speed"][-1])
            p_2 = float(settle["tc.compressor_ratio"][-1]) * 101325
            p_3 = float(settle["tc.turbine_ratio"][-1]) * 104000
            model = rig(Path(folder), exhaust_flow=STEP, wastegate=opening, w_start=w_0, p_boost=p_2, p_exhaust=p_3)
            runs[opening] = model.simulate(4.0, method="ros2", dt=1e-3, output_dt=0.01)
    return runs


def rise_time(result, name: str, share: float = 0.9) -> float:
    """Seconds after the step until ``name`` has covered ``share`` of its change."""
    t, y = np.asarray(result["t"]), np.asarray(result[name])
    before, after = y[np.searchsorted(t, 0.5) - 1], y[-1]
    reached = np.flatnonzero((t > 0.5) & ((y - before) >= share * (after - before)))
    return float(t[reached[0]] - 0.5)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="turbocharger_lag.png")
    options = parser.parse_args()
    runs = lag_runs()
    for opening, result in runs.items():
        print(f"wastegate {opening:.1f}: shaft {float(result['tc.speed'][0]):.0f} -> {float(result['tc.speed'][-1]):.0f} rad/s, "
              f"boost ratio {float(result['tc.compressor_ratio'][0]):.3f} -> {float(result['tc.compressor_ratio'][-1]):.3f}, "
              f"90 % of the boost after {rise_time(result, 'tc.compressor_ratio'):.2f} s, "
              f"of the exhaust pressure after {rise_time(result, 'tc.turbine_ratio'):.3f} s")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    for opening, result in runs.items():
        t = np.asarray(result["t"])
        label = f"wastegate {opening:.1f}"
        axes[0].plot(t, np.asarray(result["tc.speed"]) * 60 / (2 * np.pi) / 1000, label=label)
        axes[1].plot(t, result["tc.compressor_ratio"], label=label)
        axes[2].plot(t, result["tc.turbine_ratio"], label=label)
    axes[0].set(ylabel="shaft [1000 rpm]", title="Turbo lag: the exhaust flow steps from 0.03 to 0.14 kg/s at 0.5 s")
    axes[1].set(ylabel="boost p_2 / p_0")
    axes[2].set(ylabel="exhaust p_3 / p_4", xlabel="t [s]")
    axes[0].legend()
    figure.tight_layout()
    figure.savefig(options.out, dpi=110)
    print(f"wrote {options.out}")


if __name__ == "__main__":
    main()
