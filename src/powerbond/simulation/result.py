"""Simulation results: time, states, and per element its effort, flow and power (into the element).

Columns (docs/conventions.md §1): ``t``; every storage element's state (``body.p``, ``spring.q``;
dependent storage elements too, computed from the imposed variable); the signals, discrete
variables and friction elements' ``stuck``/``hold``; for every one-port element
``NAME.e``, ``NAME.f`` and ``NAME.power`` (e·f oriented into the element: a source that delivers
power shows negative power, so the one-port powers sum to zero at every sample); optionally every
bond's ``bondN.e``, ``bondN.f`` and ``bondN.power`` (tail → head). A run asked for some columns
only (``Model.simulate(outputs=...)``) keeps the states and the outputs those columns need
(:func:`kept_outputs`); its :meth:`Result.columns` are the ones it can give.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


def kept_outputs(wanted, *, output_names, state_names) -> list[int]:
    """The indices into ``output_names`` that the columns ``wanted`` need, in ``output_names``' order:
    an output itself, ``NAME.power`` its ``NAME.e`` and ``NAME.f``, a state (``t`` too) none.
    :class:`~powerbond.errors.ModelError` naming the columns that are none of these."""
    index = {name: i for i, name in enumerate(output_names)}
    known = set(state_names) | {"t"}
    kept, unknown = set(), []
    for name in wanted:
        stem, _, variable = name.rpartition(".")
        if name in index:
            kept.add(index[name])
        elif variable == "power" and f"{stem}.e" in index and f"{stem}.f" in index:
            kept.update((index[f"{stem}.e"], index[f"{stem}.f"]))
        elif name not in known:
            unknown.append(name)
    if unknown:
        import difflib

        from powerbond.errors import ModelError, Problem

        def hint(name: str) -> str:
            powers = [f"{output[:-2]}.power" for output in index if output.endswith(".e")]
            close = difflib.get_close_matches(name, [*index, *powers, *known], n=1)
            return f" (did you mean '{close[0]}'?)" if close else ""

        raise ModelError([Problem("no such column: the columns are the states, the signals and NAME.e, NAME.f, "
                                  f"NAME.power of the one-port elements{hint(name)}", where=f"column '{name}'")
                          for name in unknown])
    return sorted(kept)


@dataclass
class Result:
    t: np.ndarray
    states: np.ndarray
    outputs: np.ndarray
    state_names: tuple[str, ...]
    output_names: tuple[str, ...]
    storage_names: tuple[str, ...]
    element_names: tuple[str, ...]
    method: str
    power_sign: dict[str, int] = field(default_factory=dict)
    bond_alias: dict[int, str] = field(default_factory=dict)
    n_bonds: int = 0
    success: bool = True
    message: str = ""
    #: Signals, signal states, discrete variables, friction ``NAME.stuck``/``NAME.direction``/``NAME.hold``.
    signal_names: tuple[str, ...] = ()
    #: The events that fired: (time [s], name), in order.
    events: tuple[tuple[float, str], ...] = ()
    #: False where the run kept only the outputs some columns need (``Model.simulate(outputs=...)``).
    all_outputs: bool = True

    def event_times(self, name: str) -> np.ndarray:
        """The times [s] at which event ``name`` fired."""
        return np.array([t for t, fired in self.events if fired == name], dtype=float)

    def __post_init__(self):
        self._state_index = {name: i for i, name in enumerate(self.state_names)}
        self._output_index = {name: i for i, name in enumerate(self.output_names)}

    def __getitem__(self, name: str) -> np.ndarray:
        values = self._find(name)
        if values is None:
            kept = "" if self.all_outputs else "; this run kept only the outputs asked for"
            raise KeyError(f"no signal '{name}' (signals: {', '.join(self.columns()[:20])}, …{kept})")
        return values

    def has(self, name: str) -> bool:
        """Whether this result gives column ``name`` (a run that kept some outputs only lacks the others)."""
        return self._find(name) is not None

    def _find(self, name: str) -> np.ndarray | None:
        """Column ``name``'s values, None where this result has no such column."""
        if name == "t":
            return self.t
        if name in self._state_index:
            return self.states[:, self._state_index[name]]
        if name in self._output_index:
            return self.outputs[:, self._output_index[name]]
        stem, _, variable = name.rpartition(".")
        product = None
        if variable == "power" and stem in self.power_sign:
            product, sign = (f"{stem}.e", f"{stem}.f"), self.power_sign[stem]
        elif stem.startswith("bond") and stem[4:].isdigit() and variable in ("e", "f", "power"):
            number = int(stem[4:])
            if number in self.bond_alias and variable != "power":
                return self._find(f"{self.bond_alias[number]}.{variable}")
            if variable == "power" and 1 <= number <= self.n_bonds:
                product, sign = (f"{stem}.e", f"{stem}.f"), 1
        if product is None:
            return None
        effort, flow = (self._find(part) for part in product)
        return None if effort is None or flow is None else sign * effort * flow

    def columns(self, *, bonds: bool = False) -> list[str]:
        names = ["t", *self.storage_names, *self.signal_names]
        for element in self.element_names:
            names += [f"{element}.e", f"{element}.f", f"{element}.power"]
        if bonds:
            for number in range(1, self.n_bonds + 1):
                names += [f"bond{number}.e", f"bond{number}.f", f"bond{number}.power"]
        if self.all_outputs:
            return names
        return [name for name in names if self.has(name)]

    def to_dataframe(self, *, bonds: bool = False, columns: list[str] | None = None):
        """Every column (with ``bonds`` the bonds' too), or ``t`` and the ``columns`` named."""
        import pandas as pd

        names = self.columns(bonds=bonds) if columns is None else ["t", *(name for name in columns if name != "t")]
        return pd.DataFrame({name: self[name] for name in names})

    def write(self, path: str | Path, *, bonds: bool = False, columns: list[str] | None = None,
              first: tuple[str, ...] = ()) -> Path:
        """Write CSV (``.csv``) or Parquet (``.parquet``) of :meth:`to_dataframe`'s columns; the columns
        ``first`` lead, in that order."""
        path = Path(path)
        frame = self.to_dataframe(bonds=bonds, columns=columns)
        if first:
            leading = [name for name in first if name in frame.columns]
            frame = frame[leading + [name for name in frame.columns if name not in leading]]
        if path.suffix.lower() == ".parquet":
            frame.to_parquet(path, index=False)
        elif path.suffix.lower() == ".csv":
            frame.to_csv(path, index=False, float_format="%.10g")
        else:
            raise ValueError(f"unknown output format '{path.suffix}' for {path}: use .csv or .parquet")
        return path

    def power_balance(self) -> np.ndarray:
        """Σ of the one-port powers at every sample [W]: zero for a correct bond graph."""
        return np.sum([self[f"{name}.power"] for name in self.element_names], axis=0)
