"""``simulation:`` section of a model file → :class:`SimulationSettings`.

Every setting is optional (``None`` means "the simulator's default"). Times and tolerances are
positive finite numbers; ``method`` is the solver's name as text (the simulator checks the name);
``stiff`` a list of state names the mixed Euler always takes implicitly (docs/conventions.md §8;
the compiled model checks the names).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import Mapping

from powerbond.errors import Problem

from .yaml_nodes import Map, Node, Scalar, Seq, describe

#: The settings that are positive numbers.
NUMBERS = ("t_end", "dt", "output_dt", "rtol", "atol")
#: The settings that are text.
TEXTS = ("method",)
#: The settings that are lists of names.
NAME_LISTS = ("stiff",)


@dataclass(frozen=True)
class SimulationSettings:
    """Simulation settings given in a model file; ``None`` where the file does not say."""

    t_end: float | None = None
    dt: float | None = None
    method: str | None = None
    output_dt: float | None = None
    rtol: float | None = None
    atol: float | None = None
    stiff: tuple[str, ...] | None = None
    #: The line each given setting is on (for messages); not part of equality.
    lines: Mapping[str, int] = field(default_factory=dict, compare=False, repr=False)

    def given(self) -> dict[str, float | str]:
        """The settings the file gives, by name (those that are not ``None``)."""
        return {f.name: getattr(self, f.name) for f in fields(self)
                if f.name != "lines" and getattr(self, f.name) is not None}


def parse_settings(node: Node) -> tuple[SimulationSettings, list[Problem]]:
    """The settings in a ``simulation:`` mapping node, and every problem with them."""
    problems: list[Problem] = []
    if not isinstance(node, Map):
        problems.append(Problem(f"must be a mapping of settings ({', '.join(NUMBERS + TEXTS)}), not {describe(node)}",
                                "section 'simulation'", node.line))
        return SimulationSettings(), problems
    values: dict[str, float | str] = {}
    lines: dict[str, int] = {}
    for first, again in node.duplicates():
        problems.append(Problem(f"given twice (first on line {first.line})", f"simulation setting '{again.key}'",
                                again.line))
    for entry in node.unique():
        where = f"simulation setting '{entry.key}'"
        if entry.key in NUMBERS:
            number, message = _positive(entry.value)
            if message:
                problems.append(Problem(message, where, entry.value.line))
            else:
                values[entry.key] = number
        elif entry.key in TEXTS:
            value = entry.value
            if isinstance(value, Scalar) and isinstance(value.value, str) and value.value.strip():
                values[entry.key] = value.value.strip()
            else:
                problems.append(Problem(f"must be a name as text, not {describe(value)}", where, value.line))
        elif entry.key in NAME_LISTS:
            value = entry.value
            items = list(value.items) if isinstance(value, Seq) else None
            if items is None or not all(isinstance(item, Scalar) and isinstance(item.value, str) and item.value.strip()
                                        for item in items):
                problems.append(Problem(f"must be a list of state names, not {describe(value)}", where, value.line))
            else:
                values[entry.key] = tuple(item.value.strip() for item in items)
        else:
            known = ", ".join(NUMBERS + TEXTS + NAME_LISTS)
            problems.append(Problem(f"unknown setting (known: {known})", where, entry.line))
            continue
        lines[entry.key] = entry.line
    return SimulationSettings(**values, lines=lines), problems


def _positive(node: Node) -> tuple[float | None, str | None]:
    """``(number, None)`` for a positive finite number, else ``(None, message)``.

    Text that reads as a number is accepted, since YAML 1.1 reads ``1e-6`` as text.
    """
    number = None
    if isinstance(node, Scalar) and (node.is_number or isinstance(node.value, str)):
        try:
            number = float(node.value)
        except ValueError:
            number = None
        except OverflowError:  # an int beyond any float
            number = math.inf
    if number is None:
        return None, f"must be a positive number, not {describe(node)}"
    if not math.isfinite(number) or number <= 0:
        return None, f"must be a positive number, not {node.text}"
    return number, None
