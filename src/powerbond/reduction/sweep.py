"""``powerbond reduce``: MORA at one or several thresholds, each reduced model written, loaded back,
simulated and compared with the complete one under the same scenario. A switched variable whose
ripple is at most ``average_below`` of the activity is replaced by its mean in every reduced model
(:mod:`powerbond.reduction.averaging`)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from powerbond.errors import ModelError, Problem, SimulationError
from powerbond.graph import Kind

from .averaging import average, judged_activity
from .compare import agreement, operation_count, timed_run
from .mora import breaking_removal, reduce_model
from .report import Row, summary_text, write_report


@dataclass
class Sweep:
    """What ``reduce_sweep`` did: the complete model's row, one row per threshold, the printed summary."""

    complete: Row
    rows: list[Row]
    summary: str
    report: Path | None


def default_outputs(model, kept: set[str]) -> list[str]:
    """The flow of every kept I element and the effort of every kept C element."""
    outputs = []
    for name, element in model.graph.elements.items():
        if name in kept and element.kind is Kind.I:
            outputs.append(f"{name}.f")
        elif name in kept and element.kind is Kind.C:
            outputs.append(f"{name}.e")
    return outputs


def output_path(out: Path, keep: float, *, several: bool) -> Path:
    """``reduced.yaml``, or ``reduced_0.98.yaml`` when several thresholds are written."""
    return out.with_name(f"{out.stem}_{keep:g}{out.suffix or '.yaml'}") if several else out


def reduce_sweep(model, *, keeps, pinned=(), outputs=None, out: Path, report: Path | None = None,
                 t_end: float | None = None, settings: dict, average_below: float = 1e-3) -> Sweep:
    """Reduce ``model`` at every threshold of ``keeps``; ``settings`` are ``Model.simulate``'s options."""
    from powerbond.modelfile.writer import dumps_graph
    from powerbond.simulation.model import load

    activity, averagings, _ = judged_activity(model, t_end, threshold=average_below, settings=settings)
    averaged = [a.variable for a in averagings if a.applied]
    seconds, complete_run = timed_run(model, t_end, **settings)
    ranked = [name for name, _, _ in activity.elements]
    complete = Row(1.0, "complete", 1.0, (), len(model.graph.elements), len(model.equations().state_names),
                   operation_count(model.equations().program), seconds)
    reductions = [reduce_model(model, activity, keep=keep, pinned=pinned) for keep in keeps]
    kept_everywhere = set(ranked).difference(*[set(r.removed) for r in reductions])
    chosen = list(outputs) if outputs else default_outputs(model, kept_everywhere)
    missing = [name for name in chosen if name not in complete_run.columns(bonds=True)]
    if missing:
        raise ModelError([Problem(f"no such signal of {model.name} (e.g. {', '.join(complete_run.columns()[1:8])})",
                                  f"--outputs {name}") for name in missing])
    rows, runs = [], {"complete": complete_run}
    for reduction in reductions:
        path = output_path(out, reduction.keep, several=len(keeps) > 1)
        graph = average(reduction.graph, averaged) if averaged else reduction.graph
        header = "\n".join([reduction.graph.description, *(a.line() for a in averagings if a.applied),
                             "Written by powerbond reduce; removal and averaging rules: docs/conventions.md §7."])
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(dumps_graph(graph, model.settings, header=header), encoding="utf-8")
        row = Row(reduction.keep, str(path), reduction.retained, reduction.removed, len(reduction.graph.elements),
                  0, 0, float("nan"))
        rows.append(row)
        try:
            reduced = load(path)
            row.states = len(reduced.equations().state_names)
            row.operations = operation_count(reduced.equations().program)
            row.seconds, run = timed_run(reduced, t_end, **settings)
        except (ModelError, SimulationError) as error:
            row.error = str(error).splitlines()[0]
            culprit = breaking_removal(model.graph, reduction.removed) if isinstance(error, ModelError) else None
            if culprit:
                row.error += f" (it broke when {culprit} was removed)"
            continue
        runs[str(path)] = run
        row.agreements = [agreement(name, complete_run[name], run[name]) for name in chosen
                          if name in run.columns(bonds=True)]
    written = write_report(report, model.name, complete, rows, runs, chosen, pinned,
                           reductions[0].protected if reductions else (), averagings) if report else None
    summary = summary_text(model.name, complete, rows, pinned, reductions[0].protected if reductions else (),
                           averagings)
    return Sweep(complete, rows, summary, written)
