"""Model-file sections ``ports`` and ``submodels`` (to be filled in)."""

from __future__ import annotations


def ports_section(node, build) -> None:
    raise NotImplementedError


def submodels_section(node, build) -> None:
    raise NotImplementedError
