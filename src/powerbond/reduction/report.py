"""The reduction report: a Markdown summary with one overlay figure per compared output."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Row:
    """One reduced model beside the complete one."""

    keep: float
    path: str
    retained: float
    removed: tuple[str, ...]
    elements: int
    states: int
    operations: int
    seconds: float
    agreements: list = field(default_factory=list)
    error: str = ""


def summary_text(name: str, complete: Row, rows: list[Row], pinned, protected, averagings=()) -> str:
    """The printed table: complete model first, one line per threshold; then the switched variables
    every reduced model averages."""
    lines = [f"{name}: MORA reduction (pinned: {', '.join(pinned) or 'none'}"
             + (f"; used by expressions, kept: {', '.join(protected)}" if protected else "") + ")",
             f"{'model':<24} {'retained':>9} {'elements':>9} {'states':>7} {'ops':>7} {'time [s]':>9}  removed"]
    for row in [complete, *rows]:
        label = "complete" if row is complete else row.path
        lines.append(f"{label:<24} {row.retained:>9.4f} {row.elements:>9d} {row.states:>7d} {row.operations:>7d} "
                     f"{row.seconds:>9.4f}  {', '.join(row.removed) or '-'}")
        if row.error:
            lines.append(f"  failed: {row.error}")
        for a in row.agreements:
            lines.append(f"  {a.output:<22} NRMSE {a.nrmse:.3g}  R² {a.r2:.6f}  max error {a.max_error:.3g}")
    lines += [f"every reduced model: {averaging.line()}" for averaging in averagings]
    return "\n".join(lines)


def write_report(directory: Path, name: str, complete: Row, rows: list[Row], runs: dict, outputs: list[str],
                 pinned, protected, averagings=()) -> Path:
    """``directory/report.md`` and ``directory/<output>.png`` (complete vs each reduced model)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory.mkdir(parents=True, exist_ok=True)
    text = [f"# MORA reduction of {name}", "",
            f"Pinned: {', '.join(pinned) or 'none'}." + (f" Kept because expressions use them: {', '.join(protected)}."
                                                        if protected else ""), "",
            *(f"Every reduced model: {averaging.line()}." for averaging in averagings), "",
            "| model | retained activity | elements | states | operations | simulation [s] | removed |",
            "|---|---|---|---|---|---|---|"]
    for row in [complete, *rows]:
        label = "complete" if row is complete else f"`{row.path}`"
        text.append(f"| {label} | {row.retained:.4f} | {row.elements} | {row.states} | {row.operations} | "
                    f"{row.seconds:.4f} | {', '.join(row.removed) or '–'} |")
    text += ["", "| model | output | NRMSE | R² | max error |", "|---|---|---|---|---|"]
    for row in rows:
        text += [f"| `{row.path}` | {a.output} | {a.nrmse:.3g} | {a.r2:.6f} | {a.max_error:.3g} |"
                 for a in row.agreements]
        if row.error:
            text.append(f"| `{row.path}` | failed: {row.error} | | | |")
    for output in outputs:
        figure, axes = plt.subplots(figsize=(8, 3.5))
        complete_run = runs["complete"]
        axes.plot(complete_run.t, complete_run[output], label="complete", color="black", linewidth=1.5)
        for row in rows:
            run = runs.get(row.path)
            if run is not None:
                axes.plot(run.t, run[output], label=f"{row.keep:g}", linewidth=1.0, linestyle="--")
        axes.set_xlabel("t [s]")
        axes.set_ylabel(output)
        axes.legend(fontsize=8)
        axes.grid(alpha=0.3)
        figure.tight_layout()
        picture = f"{output.replace('.', '_')}.png"
        figure.savefig(directory / picture, dpi=110)
        plt.close(figure)
        text += ["", f"![{output}]({picture})"]
    path = directory / "report.md"
    path.write_text("\n".join(text) + "\n", encoding="utf-8")
    return path
