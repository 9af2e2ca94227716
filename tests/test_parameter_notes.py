"""Parameters with a declared unit and description (docs/model-files.md): loaded, carried into a
parent through a submodel, written back, refused when malformed, and shown in an exported FMU."""

import pytest
from click.testing import CliRunner

import powerbond
from powerbond.cli import main
from powerbond.codegen.compile import find_compiler
from powerbond.modelfile import loads_graph
from powerbond.modelfile.writer import dumps_graph

MASS_SPRING = """name: notes
parameters:
  m: {value: 2.0, unit: kg, description: "the mass"}
  k: {value: "25 * m", unit: N/m}
  c: 1.5
elements:
  v: {type: '1'}
  mass: {type: I, inertia: m}
  spring: {type: C, stiffness: k, q0: 0.1}
  damper: {type: R, resistance: c}
bonds: [[v, mass], [v, spring], [v, damper]]
simulation: {t_end: 1, method: rk4, dt: 0.001}
"""


@pytest.fixture
def model_file(tmp_path):
    path = tmp_path / "notes.yaml"
    path.write_text(MASS_SPRING)
    return path


def test_declared_and_plain_parameters_load_alike(model_file):
    model = powerbond.load(model_file)
    assert model.graph.parameter_notes == {"m": ("kg", "the mass"), "k": ("N/m", "")}
    assert model.parameter_values() == {"m": 2.0, "k": 50.0, "c": 1.5}


def test_the_writer_writes_them_back(model_file):
    graph, _ = loads_graph(model_file.read_text())
    again, _ = loads_graph(dumps_graph(graph))
    assert again.parameter_notes == graph.parameter_notes
    assert {name: str(expr) for name, expr in again.parameters.items()} == \
        {name: str(expr) for name, expr in graph.parameters.items()}


def test_a_submodel_carries_them_into_its_parent(model_file, tmp_path):
    parent = tmp_path / "parent.yaml"
    parent.write_text("name: parent\nsubmodels:\n  front: {file: notes.yaml, parameters: {c: 3}}\nbonds: []\n")
    graph = powerbond.load(parent).graph
    assert graph.parameter_notes["front.m"] == ("kg", "the mass")
    assert "front.c" not in graph.parameter_notes


def test_malformed_declarations_name_the_parameter_and_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(MASS_SPRING.replace('m: {value: 2.0, unit: kg, description: "the mass"}',
                                       "m: {value: 2.0, units: kg}")
                   .replace('k: {value: "25 * m", unit: N/m}', "k: {unit: N/m}")
                   .replace("c: 1.5", "c: {value: 1.5, unit: 5}"))
    outcome = CliRunner().invoke(main, ["check", str(bad)])
    assert outcome.exit_code == 2 and "Traceback" not in outcome.output
    assert "line 3: parameter 'm', units: unknown key" in outcome.output
    assert "line 4: parameter 'k': a declared parameter needs its value" in outcome.output
    assert "line 5: parameter 'c', unit: must be printable text" in outcome.output


@pytest.mark.skipif(find_compiler() is None, reason="no C compiler")
@pytest.mark.parametrize("fmi", ["2", "3"])
def test_an_fmu_shows_units_and_descriptions(model_file, tmp_path, fmi):
    fmpy = pytest.importorskip("fmpy")
    from fmpy.validation import validate_fmu

    out = tmp_path / "notes.fmu"
    outcome = CliRunner().invoke(main, ["export", "fmu", str(model_file), "--out", str(out), "--fmi", fmi])
    assert outcome.exit_code == 0, outcome.output
    assert validate_fmu(str(out)) == []
    by = {v.name: v for v in fmpy.read_model_description(str(out)).modelVariables}
    assert (by["m"].unit, by["m"].description) == ("kg", "the mass")
    assert by["k"].unit == "N/m" and by["c"].unit is None
