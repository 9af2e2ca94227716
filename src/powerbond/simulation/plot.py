"""Plots of results (matplotlib, non-interactive backend): chosen signals against time."""

from __future__ import annotations

from pathlib import Path

from powerbond.errors import ModelError

from .result import Result


def plot_result(result: Result, path: str | Path, *, signals: list[str] | None = None, title: str = "") -> Path:
    """Write a PNG (or any matplotlib format by suffix) with one panel per signal, stacked."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    signals = list(signals or result.storage_names)
    unknown = [name for name in signals if name not in result.columns(bonds=True)]
    if unknown:
        raise ModelError(f"--signals: no signal {', '.join(map(repr, unknown))} "
                         f"(signals: {', '.join(result.columns()[1:])})")
    figure, axes = plt.subplots(len(signals), 1, sharex=True, figsize=(8, 1.8 + 1.6 * len(signals)), squeeze=False)
    for axis, name in zip(axes[:, 0], signals):
        axis.plot(result.t, result[name], lw=1.2)
        axis.set_ylabel(name, fontsize=8)
        axis.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    if title:
        axes[0, 0].set_title(title)
    figure.tight_layout()
    path = Path(path)
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path


def bode_plot(frequencies_hz, magnitude, phase_deg, path, *, title: str = ""):
    """Magnitude (log-log) and phase [deg] over frequency [Hz], written to ``path``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    top.loglog(frequencies_hz, magnitude)
    top.set_ylabel("|H|")
    top.grid(alpha=0.3, which="both")
    bottom.semilogx(frequencies_hz, phase_deg)
    bottom.set_ylabel("phase [deg]")
    bottom.set_xlabel("frequency [Hz]")
    bottom.grid(alpha=0.3, which="both")
    top.set_title(title)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
