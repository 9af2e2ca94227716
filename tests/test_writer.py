"""The model-file writer: every shipped example (flattened) written and read back is the same model."""

from pathlib import Path

import numpy as np
import pytest

import powerbond
from powerbond.modelfile import load_graph, loads_graph
from powerbond.modelfile.writer import dumps_graph

ROOT = Path(__file__).parent.parent
#: the examples, and the vehicle parts (drivers have no elements and no bonds)
EXAMPLES = sorted((ROOT / "examples").glob("*.yaml")) + sorted((ROOT / "src/powerbond/vehicles/parts").glob("*.yaml"))


def content(graph):
    return (graph.canonical(), {k: str(v) for k, v in graph.parameters.items()},
            {n: (t.axes, t.values) for n, t in {**graph.tables, **graph.inputs}.items()},
            {n: (s.expr, s.state, s.initial) for n, s in graph.signals.items()},
            {n: str(d.initial) for n, d in graph.discrete.items()}, dict(graph.ports), graph.description)


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_written_and_read_back_is_the_same_model(path):
    graph, settings = load_graph(path)
    text = dumps_graph(graph, settings, header="a header\nof two lines")
    assert text.startswith("# a header\n# of two lines\n")
    again, settings_again = loads_graph(text)
    assert content(again)[:-2] == content(graph)[:-2] and settings_again == settings
    assert {k: (p.element, p.domain) for k, p in again.ports.items()} == \
        {k: (p.element, p.domain) for k, p in graph.ports.items()}


def test_numbers_survive_exactly(tmp_path):
    graph, settings = load_graph("examples/pi_speed.yaml")
    graph.parameter("tiny", 1e-5)
    graph.parameter("odd", 0.1 + 0.2)
    path = tmp_path / "copy.yaml"
    path.write_text(dumps_graph(graph, settings))
    model = powerbond.load(path)
    values = model.parameter_values()
    assert values["tiny"] == 1e-5 and values["odd"] == 0.1 + 0.2
    a = powerbond.load("examples/pi_speed.yaml").simulate()
    b = model.simulate()
    assert np.array_equal(a["rotor.f"], b["rotor.f"])
