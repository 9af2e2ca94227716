"""Model-file sections ``tables``, ``inputs``, ``signals``, ``discrete`` and ``events`` (to be filled in)."""

from __future__ import annotations


def tables_section(node, build) -> None:
    raise NotImplementedError


def inputs_section(node, build) -> None:
    raise NotImplementedError


def signals_section(node, build) -> None:
    raise NotImplementedError


def discrete_section(node, build) -> None:
    raise NotImplementedError


def events_section(node, build) -> None:
    raise NotImplementedError
