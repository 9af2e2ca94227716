"""Simulation results: time, states, and per element its effort, flow and power (into the element).

Columns (docs/conventions.md §1): ``t``; every storage element's state (``body.p``, ``spring.q``;
dependent storage elements too, computed from the imposed variable); the signals, discrete
variables and friction elements' ``stuck``/``hold``; for every one-port element
``NAME.e``, ``NAME.f`` and ``NAME.power`` (e·f oriented into the element: a source that delivers
power shows negative power, so the one-port powers sum to zero at every sample); optionally every
bond's ``bondN.e``, ``bondN.f`` and ``bondN.power`` (tail → head). A run asked for some columns
only (``Model.simulate(outputs=...)``) keeps the states and the outputs those columns need
(:meth:`Result.kept_outputs`); its :meth:`Result.columns` are the ones it can give.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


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

    def _resolve(self, name: str):
        """How column ``name`` is read: the name of a stored column (``t``, a state, an output), or
        ``(sign, effort, flow)`` for a power; None where this result has no such column."""
        if name == "t" or name in self._state_index or name in self._output_index:
            return name
        stem, _, variable = name.rpartition(".")
        if variable == "power" and stem in self.power_sign:
            return self.power_sign[stem], f"{stem}.e", f"{stem}.f"
        if stem.startswith("bond") and stem[4:].isdigit() and variable in ("e", "f", "power"):
            number = int(stem[4:])
            if number in self.bond_alias and variable != "power":
                return self._resolve(f"{self.bond_alias[number]}.{variable}")
            if variable == "power" and 1 <= number <= self.n_bonds:
                return 1, f"{stem}.e", f"{stem}.f"
        return None

    def _find(self, name: str) -> np.ndarray | None:
        """Column ``name``'s values, None where this result has no such column."""
        source = self._resolve(name)
        if source is None:
            return None
        if isinstance(source, str):
            if source == "t":
                return self.t
            if source in self._state_index:
                return self.states[:, self._state_index[source]]
            return self.outputs[:, self._output_index[source]]
        sign, effort, flow = source
        effort, flow = self._find(effort), self._find(flow)
        return None if effort is None or flow is None else sign * effort * flow

    def _outputs_of(self, name: str) -> set[str] | None:
        """The outputs column ``name`` is computed from (none for ``t`` and the states); None: no such column."""
        source = self._resolve(name)
        if isinstance(source, str):
            return {source} & self._output_index.keys()
        if source is None:
            return None
        parts = [self._outputs_of(part) for part in source[1:]]
        return None if None in parts else set().union(*parts)

    def kept_outputs(self, wanted) -> list[int]:
        """The indices into ``output_names`` of the outputs the columns ``wanted`` need, in their order
        (``Model.simulate(outputs=...)`` asks a result of every output, with no rows, before the run);
        :class:`~powerbond.errors.ModelError` naming the columns that are none of this result's."""
        kept, unknown = set(), []
        for name in wanted:
            needs = self._outputs_of(name)
            if needs is None:
                unknown.append(name)
            else:
                kept |= needs
        if unknown:
            import difflib

            from powerbond.errors import ModelError, Problem

            known = self.columns(bonds=True)

            def hint(name: str) -> str:
                close = difflib.get_close_matches(name, known, n=1)
                return f" (did you mean '{close[0]}'?)" if close else ""

            raise ModelError([Problem("no such column: the columns are the states, the signals and NAME.e, NAME.f, "
                                      f"NAME.power of the one-port elements{hint(name)}", where=f"column '{name}'")
                              for name in unknown])
        return sorted(self._output_index[name] for name in kept)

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
