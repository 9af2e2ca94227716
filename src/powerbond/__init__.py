"""powerbond: energy-based (bond graph) modeling of vehicles and powertrains.

>>> import powerbond
>>> model = powerbond.load("examples/half_car.yaml")
>>> result = model.simulate(10.0)
>>> frame = result.to_dataframe()

Heavy libraries (sympy, scipy, pandas, matplotlib) are imported only when used.
"""

from __future__ import annotations

from importlib import import_module

__version__ = "0.1.0"

_EXPORTS = {
    "load": "powerbond.simulation.model",
    "Model": "powerbond.simulation.model",
    "Result": "powerbond.simulation.result",
    "BondGraph": "powerbond.graph",
    "Element": "powerbond.graph",
    "Kind": "powerbond.graph",
    "Se": "powerbond.graph",
    "Sf": "powerbond.graph",
    "I": "powerbond.graph",
    "C": "powerbond.graph",
    "R": "powerbond.graph",
    "TF": "powerbond.graph",
    "GY": "powerbond.graph",
    "Zero": "powerbond.graph",
    "One": "powerbond.graph",
    "ModelError": "powerbond.errors",
    "SimulationError": "powerbond.errors",
    "Problem": "powerbond.errors",
}

__all__ = sorted(_EXPORTS) + ["__version__"]


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'powerbond' has no attribute {name!r}")
    value = getattr(import_module(module), name)
    globals()[name] = value
    return value


def __dir__():
    return __all__
