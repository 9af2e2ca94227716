"""Seed 000 ch. 2's proper-modeling findings on the fuel delivery system, measured.

    python examples/fuel_findings.py [--plot fuel_findings.png]

The complete model (examples/fuel_system.yaml, parameters sourced in docs/fuel-system.md and not
tuned to these results) runs its start-up and tip-in scenario with the activity quadratures; MORA
then reduces it as the seed did:

* the 99 % model, nothing pinned (the seed: it loses the regulator damping B_R and its rail
  pressure differential and return flow acquire a "high-frequency infection");
* the regulator damping B_R alone removed (the seed's mechanism for that infection);
* the 98 % model with B_R pinned (the seed: fuel rail resistance and regulator mass go, pressure and
  flow transients still match);
* the 97 % model with B_R pinned, and the regulator spring k_R alone removed (the seed: dropping
  k_R loses the rail-pressure overshoot).

Measured per model: the spectral power above 50 Hz of the rail pressure differential and of the
return flow over 0.5–2 s as a multiple of the complete model's, the overshoot of the rail pressure
differential after the fill (largest value over 0.05–1 s above its idle value, the mean over
0.8–1 s), and the NRMSE of both against the complete model.
"""

from __future__ import annotations

import argparse
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import powerbond
from powerbond.reduction import reduce_model, remove_elements
from powerbond.reduction.compare import agreement

MODEL = Path(__file__).with_name("fuel_system.yaml")
OUTPUTS = ("rail_dp", "return_flow")
DAMPING, SPRING, MASS = "regulator.damping", "regulator.spring", "regulator.mass"
HIGH_FREQUENCY = 50.0  # [Hz]


@dataclass
class Finding:
    """One model of the experiment and what it shows."""

    label: str
    removed: tuple[str, ...]
    high_frequency: dict[str, float]    # spectral power above 50 Hz / the complete model's
    overshoot: float                    # [Pa]
    nrmse: dict[str, float]
    result: object


def high_frequency_power(result, name: str, *, start: float = 0.5) -> float:
    """Σ |FFT|² above 50 Hz of ``name`` over t ≥ start (mean removed, Hann window)."""
    t, y = np.asarray(result["t"]), np.asarray(result[name], dtype=float)
    y = y[t >= start] - y[t >= start].mean()
    spectrum = np.fft.rfft(y * np.hanning(len(y)))
    frequency = np.fft.rfftfreq(len(y), t[1] - t[0])
    return float(np.sum(np.abs(spectrum[frequency > HIGH_FREQUENCY]) ** 2))


def overshoot(result) -> float:
    """Largest rail pressure differential over 0.05–1 s above its idle value (mean over 0.8–1 s) [Pa]."""
    t, y = np.asarray(result["t"]), np.asarray(result["rail_dp"])
    return float(y[(t >= 0.05) & (t < 1.0)].max() - y[(t >= 0.8) & (t < 1.0)].mean())


def experiment(model=None) -> list[Finding]:
    """The complete model and the five reduced ones, each run and measured."""
    model = model or powerbond.load(MODEL)
    activity = model.activity()
    variants = [("complete", ()),
                ("MORA 99 %", reduce_model(model, activity, keep=0.99).removed),
                ("without B_R", (DAMPING,)),
                ("MORA 98 %, B_R pinned", reduce_model(model, activity, keep=0.98, pinned=[DAMPING]).removed),
                ("MORA 97 %, B_R pinned", reduce_model(model, activity, keep=0.97, pinned=[DAMPING]).removed),
                ("without k_R", (SPRING,))]
    complete = model.simulate()
    reference = {name: high_frequency_power(complete, name) for name in OUTPUTS}
    findings = []
    for label, removed in variants:
        variant = model if not removed else powerbond.Model(remove_elements(model.graph, removed),
                                                            settings=model.settings)
        result = complete if not removed else variant.simulate()
        findings.append(Finding(
            label, tuple(removed),
            {name: high_frequency_power(result, name) / reference[name] for name in OUTPUTS},
            overshoot(result),
            {name: agreement(name, complete[name], result[name]).nrmse for name in OUTPUTS},
            result))
    return findings


def table(findings: list[Finding]) -> str:
    lines = [f"{'model':24s} {'HF rail_dp':>11s} {'HF return':>10s} {'overshoot [kPa]':>16s} "
             f"{'NRMSE rail_dp':>14s} {'NRMSE return':>13s}  removed"]
    for f in findings:
        shown = ", ".join(f.removed) if len(f.removed) <= 3 else f"{len(f.removed)} elements"
        lines.append(f"{f.label:24s} {f.high_frequency['rail_dp']:11.3g} {f.high_frequency['return_flow']:10.3g} "
                     f"{f.overshoot / 1e3:16.1f} {f.nrmse['rail_dp']:14.4f} {f.nrmse['return_flow']:13.4f}  "
                     f"{shown or '-'}")
    return "\n".join(lines)


def plot(findings: list[Finding], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for f in [*findings[1:], findings[0]]:  # the complete model drawn last, on top
        t = np.asarray(f.result["t"])
        style = {"color": "black", "lw": 1.4} if f is findings[0] else {"lw": 0.9}
        axes[0].plot(t, np.asarray(f.result["rail_dp"]) / 1e3, label=f.label, **style)
        axes[1].plot(t, np.asarray(f.result["return_flow"]) * 6e4, **style)
    axes[0].set_ylabel("rail pressure differential [kPa]")
    axes[0].set_ylim(250, 380)
    axes[1].set_ylabel("return flow [L/min]")
    axes[1].set_xlabel("t [s]")
    axes[0].legend(fontsize=8, ncol=2)
    figure.tight_layout()
    figure.savefig(path, dpi=110)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", type=Path, help="write the traces of every model to this PNG")
    options = parser.parse_args()
    findings = experiment()
    print(table(findings))
    for f in findings[1:]:
        print(f"{f.label}: removed {', '.join(f.removed)}")
    if options.plot:
        plot(findings, options.plot)
        print(f"figure → {options.plot}")


if __name__ == "__main__":
    main()
