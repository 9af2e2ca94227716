"""Seed 002's turbocharged 1.8 L engine (engine_turbo.yaml) on a dyno: the full-load curve and a
tip-in at 2500 rpm against the naturally aspirated engine.yaml (docs/turbocharger.md).

    python examples/engine_turbo_dyno.py [--out docs/figures/engine_turbo_dyno.png]

The dyno holds the crank at a speed (a flow source on the engine's shaft) and reads the torque it
takes (the source's effort). Full load: the pedal at 1 from the start, the torque after 6 s (the
turbocharger settled). Tip-in: at 2500 rpm the pedal steps from 0.15 to 1 at 1 s.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np

PARTS = Path(__file__).resolve().parent.parent / "src" / "powerbond" / "vehicles" / "parts"
RPM = np.pi / 30


def dyno(folder: Path, *, rpm: float, pedal: str | float, engine: str = "engine_turbo.yaml", t_end: float = 6.0,
         dt: float = 1e-3, output_dt: float = 0.01):
    """``engine`` held at ``rpm`` with the pedal ``pedal`` (a number or an expression of t), run
    ``t_end`` s by ROS2 at ``dt``: the result; ``brake.e`` is the engine's torque [N m]."""
    import powerbond

    w = rpm * RPM
    text = f"""name: dyno
submodels:
  engine: {{file: {PARTS / engine}, parameters: {{core.w_start: {w!r}}}, signals: {{throttle: "{pedal}"}}}}
elements:
  brake: {{type: Sf, flow: {w!r}}}
bonds: [[engine.shaft, brake]]
simulation: {{t_end: 1}}
"""
    path = folder / "dyno.yaml"
    path.write_text(text, encoding="utf-8")
    return powerbond.load(path).simulate(t_end, method="ros2", dt=dt, output_dt=output_dt)


def full_load(speeds_rpm) -> list[tuple[float, float, object]]:
    """(rpm, torque [N m], result) at full pedal, each after 6 s."""
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for rpm in speeds_rpm:
            result = dyno(Path(folder), rpm=rpm, pedal=1.0, output_dt=0.5)
            rows.append((rpm, float(result["brake.e"][-1]), result))
    return rows


TIP_IN = "0.15 if t < 1 else 1"


def tip_ins() -> dict[str, object]:
    """The tip-in at 2500 rpm, turbocharged and naturally aspirated: {part: result}."""
    with tempfile.TemporaryDirectory() as folder:
        return {engine: dyno(Path(folder), rpm=2500, pedal=TIP_IN, engine=engine, t_end=5.0)
                for engine in ("engine_turbo.yaml", "engine.yaml")}


def torque_rise(result, share: float = 0.9) -> float:
    """Seconds after the tip-in until the torque has covered ``share`` of its rise."""
    t, torque = np.asarray(result["t"]), np.asarray(result["brake.e"])
    before, after = torque[np.searchsorted(t, 1.0) - 1], torque[-1]
    return float(t[np.flatnonzero((t > 1.0) & (torque - before >= share * (after - before)))[0]] - 1.0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="engine_turbo_dyno.png")
    options = parser.parse_args()
    curve = full_load([1500, 2000, 2500, 3000, 4000, 5000, 6000, 6800])
    for rpm, torque, result in curve:
        print(f"{rpm:5.0f} rpm: {torque:6.1f} N m, {torque * rpm * RPM / 1000:6.1f} kW, boost "
              f"{float(result['engine.boost_pressure'][-1]) / 1000:.1f} kPa, wastegate {float(result['engine.wastegate'][-1]):.2f}")
    runs = tip_ins()
    for engine, result in runs.items():
        print(f"tip-in at 2500 rpm, {engine}: {float(result['brake.e'][90]):.0f} -> {float(result['brake.e'][-1]):.0f} N m, "
              f"90 % of the rise after {torque_rise(result):.2f} s")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    rpm = np.array([row[0] for row in curve])
    torque = np.array([row[1] for row in curve])
    left.plot(rpm, torque, "o-", label="torque [N m]")
    left.plot(rpm, torque * rpm * RPM / 1000, "s-", label="power [kW]")
    left.axhline(225, color="k", linestyle=":", linewidth=0.8)
    left.axhline(160, color="k", linestyle=":", linewidth=0.8)
    left.set(xlabel="engine speed [rpm]", title="engine_turbo.yaml at full load (seed 002: 225 N m, 160 kW)")
    left.legend()
    for engine, result in runs.items():
        right.plot(result["t"], result["brake.e"], label=engine)
    right.set(xlabel="t [s]", ylabel="torque [N m]", title="tip-in at 2500 rpm (pedal 0.15 → 1 at 1 s)")
    right.legend()
    figure.tight_layout()
    figure.savefig(options.out, dpi=110)
    print(f"wrote {options.out}")


if __name__ == "__main__":
    main()
