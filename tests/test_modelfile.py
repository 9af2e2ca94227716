"""powerbond.modelfile: good model files load into the right graph and settings."""

from pathlib import Path

import pytest

from powerbond.errors import ModelError
from powerbond.expr import parse
from powerbond.graph import Kind
from powerbond.modelfile import SimulationSettings, load_graph, loads_graph

ROOT = Path(__file__).resolve().parents[1]
HALF_CAR = ROOT / "examples" / "half_car.yaml"

SMALL = """\
name: small
parameters:
  m: 2
elements:
  push: {type: Se, effort: "10*sin(t)"}
  j:    {type: 1}
  mass: {type: I, inertia: m}
bonds:
  - [push, j]
  - [j, mass]
"""


def line_of(text: str, fragment: str) -> int:
    """The 1-based line of ``text`` that first contains ``fragment``."""
    return next(number for number, line in enumerate(text.splitlines(), start=1) if fragment in line)


@pytest.fixture(scope="module")
def half_car():
    return load_graph(HALF_CAR)


def test_half_car_counts(half_car):
    graph, settings = half_car
    assert graph.name == "half_car"
    assert len(graph.elements) == 16
    assert len(graph.bonds) == 16
    assert len(graph.parameters) == 12
    assert graph.problems() == []
    assert settings == SimulationSettings()


def test_half_car_kinds(half_car):
    graph, _ = half_car
    kinds = {name: element.kind for name, element in graph.elements.items()}
    assert kinds["road_f"] is Kind.SF and kinds["road_r"] is Kind.SF
    assert kinds["front"] is Kind.ZERO and kinds["rear"] is Kind.ZERO
    assert all(kinds[n] is Kind.ONE for n in ("strut_f", "strut_r", "heave", "pitch"))
    assert kinds["spring_f"] is Kind.C and kinds["damper_f"] is Kind.R
    assert kinds["lever_f"] is Kind.TF and kinds["lever_r"] is Kind.TF
    assert kinds["body"] is Kind.I and kinds["body_J"] is Kind.I


def test_half_car_laws_and_parameters(half_car):
    graph, _ = half_car
    assert graph.elements["lever_r"].law("ratio") == parse("-1/a")
    assert graph.elements["body"].law("inertia") == parse("m")
    assert graph.elements["spring_f"].law("stiffness") == parse("k_f")
    assert graph.parameters["t_r"] == parse("(a + b) / v")
    assert graph.parameters["m"].names() == frozenset()
    assert {"h", "v", "l", "t", "t_r"} <= graph.elements["road_r"].law("flow").names() | {"t"}


def test_half_car_lines(half_car):
    graph, _ = half_car
    text = HALF_CAR.read_text()
    for name in ("road_f", "front", "lever_r", "body_J"):
        assert graph.elements[name].line == line_of(text, f"  {name}:")
    assert graph.parameter_lines["t_r"] == line_of(text, "  t_r:")
    assert graph.bonds[0].line == line_of(text, "- [road_f, front]")
    assert graph.bonds[-1].line == line_of(text, "- [pitch, body_J]")
    assert (graph.bonds[-1].tail, graph.bonds[-1].head) == ("pitch", "body_J")


def test_loads_small_model():
    graph, settings = loads_graph(SMALL)
    assert list(graph.elements) == ["push", "j", "mass"]
    assert graph.elements["j"].kind is Kind.ONE  # ``type: 1`` as a YAML int
    assert [(b.tail, b.head) for b in graph.bonds] == [("push", "j"), ("j", "mass")]
    assert settings.given() == {}


def test_type_zero_as_int_is_the_zero_junction():
    text = SMALL.replace("j:    {type: 1}", "j:    {type: 0}")
    graph, _ = loads_graph(text)
    assert graph.elements["j"].kind is Kind.ZERO


def test_block_style_elements_and_numbers():
    text = """\
elements:
  push:
    type: Se
    effort: 12.5
  j:
    type: '0'
  store:
    type: C
    compliance: 1e-3
    q0: 0.01
bonds:
  - - push
    - j
  - [j, store]
"""
    graph, _ = loads_graph(text, source="models/tank-1.yaml")
    assert graph.name == "tank-1"  # the default name is the file's stem
    assert graph.elements["store"].line == 7
    assert graph.elements["push"].law("effort") == parse("12.5")
    assert graph.elements["store"].law("compliance") == parse("1e-3")
    assert graph.bonds[0].line == 12


def test_names_that_yaml_would_read_as_booleans_stay_names():
    text = "elements:\n  on: {type: Se, effort: 1}\n  off: {type: '1'}\n  yes: {type: I, inertia: 1}\n" \
           "bonds:\n  - [on, off]\n  - [off, yes]\n"
    graph, _ = loads_graph(text)
    assert list(graph.elements) == ["on", "off", "yes"]
    assert [(b.tail, b.head) for b in graph.bonds] == [("on", "off"), ("off", "yes")]


def test_default_name_for_a_string():
    graph, _ = loads_graph(SMALL.replace("name: small\n", ""))
    assert graph.name == "model"


def test_description_is_accepted():
    graph, _ = loads_graph("description: a mass pushed by a force\n" + SMALL)
    assert graph.name == "small"


def test_simulation_settings():
    text = SMALL + "simulation:\n  t_end: 2\n  dt: 0.001\n  method: rk4\n  output_dt: 0.01\n" \
                   "  rtol: 1e-6\n  atol: 1.0e-9\n"
    _, settings = loads_graph(text)
    assert settings == SimulationSettings(t_end=2.0, dt=0.001, method="rk4", output_dt=0.01, rtol=1e-6, atol=1e-9)
    assert settings.lines["t_end"] == line_of(text, "t_end")
    assert settings.given()["method"] == "rk4"
    assert isinstance(settings.t_end, float)


def test_settings_are_frozen():
    _, settings = loads_graph(SMALL + "simulation: {t_end: 1}\n")
    with pytest.raises(AttributeError):
        settings.t_end = 2  # type: ignore[misc]


def test_sections_in_any_order():
    text = "bonds:\n  - [push, j]\n  - [j, mass]\n" + SMALL.split("bonds:")[0]
    graph, _ = loads_graph(text)
    assert len(graph.bonds) == 2 and graph.elements["mass"].law("inertia") == parse("m")


def test_parameters_are_not_evaluated():
    # 1/z is infinite for the default z = 0, but an override may change z: only the model evaluates.
    text = SMALL.replace("  m: 2\n", "  z: 0\n  m: 1/z\n")
    graph, _ = loads_graph(text)
    assert graph.parameters["m"] == parse("1/z")


def test_missing_file_names_the_path(tmp_path):
    path = tmp_path / "nowhere.yaml"
    with pytest.raises(ModelError) as caught:
        load_graph(path)
    assert str(path) in str(caught.value) and "no such file" in str(caught.value)
    assert caught.value.source == str(path)


def test_a_directory_is_not_a_model(tmp_path):
    with pytest.raises(ModelError, match="directory"):
        load_graph(tmp_path)


def test_load_graph_accepts_str_paths(tmp_path):
    path = tmp_path / "small.yaml"
    path.write_text(SMALL)
    graph, _ = load_graph(str(path))
    assert graph.name == "small"


def test_description_is_kept_on_the_graph():
    graph, _ = loads_graph("name: x\ndescription: a two-element test\n"
                           "elements: {a: {type: Se, effort: 1}, r: {type: R, resistance: 1}}\nbonds: [[a, r]]\n")
    assert graph.description == "a two-element test"
