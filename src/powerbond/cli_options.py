"""The command line's option types: every number and every file to write is checked once, here,
while the options are read, before a model is loaded, compiled or run.

A bad value is refused by click with exit code 2 and one message naming the option::

    Error: Invalid value for '--dt': -0.001 is not a positive finite number

Numbers: :data:`FINITE` (any finite float), :data:`POSITIVE` (a positive finite float: times [s],
steps [s], tolerances, frequencies [Hz]), :class:`Share` (a fraction in (0, 1) or (0, 1]),
:class:`Count` (an int between a least and a largest value, e.g. ``bode --points`` up to
:data:`MAX_FREQUENCY_POINTS`). Names: :class:`MethodName` (an integration method). Files:
:class:`OutputFile` (a file to write, with its allowed suffixes) and :class:`OutputFolder`; both
check that the target can be written (a missing parent folder is fine when it can be created) and
:func:`writable` creates the missing folders when the result is written, so refused input never
leaves anything behind. Whether a step advances time and how many output rows a run gives depend
on the model's end time: ``Model.simulate`` checks those (``powerbond.simulation.integrate.run_problems``).
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import click

#: The most frequencies ``bode --points`` computes (each is one complex linear solve).
MAX_FREQUENCY_POINTS = 100_000
#: What a plot can be written as (matplotlib's formats, by suffix).
PLOT_SUFFIXES = (".png", ".svg", ".pdf", ".eps", ".ps", ".jpg", ".jpeg")
#: What ``draw`` writes (graphviz's formats; .dot and .gv are the graph's source text).
DRAWING_SUFFIXES = (".png", ".svg", ".pdf", ".dot", ".gv")
TABLE_SUFFIXES = (".csv",)
SERIES_SUFFIXES = (".csv", ".parquet")
MODEL_SUFFIXES = (".yaml", ".yml")
JSON_SUFFIXES = (".json",)


def _number(param_type: click.ParamType, value, param, ctx) -> float:
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    try:
        return float(str(value).strip())
    except ValueError:
        param_type.fail(f"{value!r} is not a number", param, ctx)


class FiniteFloat(click.ParamType):
    """A finite float (not nan, not ±inf)."""

    name = "number"

    def convert(self, value, param, ctx) -> float:
        number = _number(self, value, param, ctx)
        if not math.isfinite(number):
            self.fail(f"{value} is not a finite number", param, ctx)
        return number


class PositiveFloat(click.ParamType):
    """A positive finite float (zero is refused, never read as "unset")."""

    name = "positive number"

    def convert(self, value, param, ctx) -> float:
        number = _number(self, value, param, ctx)
        if not (math.isfinite(number) and number > 0):
            self.fail(f"{value} is not a positive finite number", param, ctx)
        return number


class Share(click.ParamType):
    """A fraction: in (0, 1], or in (0, 1) with ``closed=False``."""

    name = "share"

    def __init__(self, *, closed: bool = True):
        self.closed = closed

    def convert(self, value, param, ctx) -> float:
        number = _number(self, value, param, ctx)
        if not (0 < number <= 1 if self.closed else 0 < number < 1):
            self.fail(f"{value} is not a share in (0, 1{']' if self.closed else ')'}", param, ctx)
        return number


class Count(click.ParamType):
    """A whole number from ``least`` to ``most``."""

    name = "count"

    def __init__(self, *, least: int, most: int):
        self.least, self.most = least, most

    def convert(self, value, param, ctx) -> int:
        if isinstance(value, int) and not isinstance(value, bool):
            number = value
        else:
            try:
                number = int(str(value).strip())
            except ValueError:
                self.fail(f"{value!r} is not a whole number", param, ctx)
        if not self.least <= number <= self.most:
            self.fail(f"{value} is outside {self.least} to {self.most:,} (the limit)", param, ctx)
        return number


class MethodName(click.ParamType):
    """An integration method's name (case-insensitive): rk4, euler-si, ros2, mixed, LSODA, RK45, DOP853, Radau, BDF."""

    name = "method"

    def convert(self, value, param, ctx) -> str:
        from powerbond.simulation.integrate import METHODS

        text = str(value).strip()
        if text.lower() not in {method.lower() for method in METHODS}:
            self.fail(f"{value!r} is not a method (methods: {', '.join(METHODS)})", param, ctx)
        return text


def _folder_problem(folder: Path) -> str | None:
    """Why files cannot be written into ``folder``, or None. A folder that does not exist yet must
    be creatable in the nearest existing folder above it. Tried, not guessed from permission bits
    (root, read-only mounts): a temporary file (or folder) is made there and removed at once."""
    import tempfile

    existing = folder
    while not existing.exists():
        if existing.parent == existing:
            return f"folder {folder} cannot be created"
        existing = existing.parent
    if not existing.is_dir():
        return f"{existing} is a file, not a folder"
    try:
        if existing == folder:
            with tempfile.TemporaryFile(dir=existing):
                pass
        else:
            with tempfile.TemporaryDirectory(dir=existing):
                pass
    except OSError as error:
        return f"folder {existing} is not writable ({error.strerror or error})"
    return None


def _file_problem(path: Path) -> str | None:
    """Why the existing regular file ``path`` cannot be written (opened to append, nothing written), or None."""
    if not path.is_file():
        return None
    try:
        with open(path, "ab"):
            pass
    except OSError as error:
        return f"exists and is not writable ({error.strerror or error})"
    return None


class OutputFile(click.ParamType):
    """A file to write: its suffix one of ``suffixes`` (any when empty); the file, where it exists,
    writable; its folder writable or creatable (:func:`writable` creates it)."""

    name = "file"

    def __init__(self, *suffixes: str):
        self.suffixes = tuple(suffix.lower() for suffix in suffixes)

    def convert(self, value, param, ctx) -> str:
        path = Path(os.fspath(value)).expanduser()
        text = str(path) if os.fspath(value) else ""
        if self.suffixes and path.suffix.lower() not in self.suffixes:
            shown = f"'{path.suffix}'" if path.suffix else "no suffix"
            self.fail(f"{text!r} has {shown}; write a {', '.join(self.suffixes)} file", param, ctx)
        if path.is_dir():
            self.fail(f"{text!r} is a folder, not a file", param, ctx)
        problem = _file_problem(path) or _folder_problem(path.absolute().parent)
        if problem:
            self.fail(f"{text!r}: {problem}", param, ctx)
        return text


class OutputFolder(click.ParamType):
    """A folder to write files into: existing and writable, or creatable."""

    name = "folder"

    def convert(self, value, param, ctx) -> str:
        text = str(Path(os.fspath(value)).expanduser())
        problem = _folder_problem(Path(text).absolute())
        if problem:
            self.fail(f"{text!r}: {problem}", param, ctx)
        return text


def writable(path: str | os.PathLike) -> str:
    """``path`` after creating its missing parent folders (checked by :class:`OutputFile`)."""
    from powerbond.errors import ModelError

    try:
        Path(path).absolute().parent.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ModelError(f"{os.fspath(path)}: cannot create its folder ({error.strerror or error})") from None
    return os.fspath(path)


FINITE = FiniteFloat()
POSITIVE = PositiveFloat()
METHOD = MethodName()
