"""Model files: YAML text → a checked :class:`~powerbond.graph.BondGraph` and :class:`SimulationSettings`.

>>> graph, settings = load_graph("examples/half_car.yaml")   # doctest: +SKIP

Every problem in a file (YAML syntax, unknown kinds, bad expressions, dangling bonds, port counts,
unknown names, parameter cycles, …) is reported at once in one :class:`~powerbond.errors.ModelError`,
each problem naming its element, bond, parameter or section and its line in the file.
"""

from .loader import SECTIONS, load_graph, loads_graph
from .settings import SimulationSettings

__all__ = ["SECTIONS", "SimulationSettings", "load_graph", "loads_graph"]
