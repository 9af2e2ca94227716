"""powerbond.modelfile: bad model files give one ModelError naming every culprit and its line.

``tests/bad_models/*.yaml`` holds one fault per file (``three_faults.yaml`` several). Each file says
what the error must contain in ``# expect: <substring>`` comments: the first line always has one,
and further ones may follow at the end of the file (so that they do not move the model's lines).
"""

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from powerbond.errors import ModelError
from powerbond.modelfile import load_graph, loads_graph

BAD = Path(__file__).resolve().parent / "bad_models"
FILES = sorted(BAD.glob("*.yaml"))

GOOD = """\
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


def expectations(path: Path) -> list[str]:
    return [line.split(":", 1)[1].strip() for line in path.read_text().splitlines() if line.startswith("# expect:")]


def problems_of(text: str) -> ModelError:
    with pytest.raises(ModelError) as caught:
        loads_graph(text)
    return caught.value


def test_the_corpus_is_there():
    assert len(FILES) >= 20
    for path in FILES:
        assert path.read_text().startswith("# expect: "), path.name


@pytest.mark.parametrize("path", FILES, ids=[path.stem for path in FILES])
def test_bad_model(path):
    with pytest.raises(ModelError) as caught:
        load_graph(path)
    text = str(caught.value)
    assert caught.value.source == str(path)
    assert text.startswith(str(path))
    for expected in expectations(path):
        assert expected in text
    assert "Traceback" not in text


def test_three_faults_are_reported_at_once():
    with pytest.raises(ModelError) as caught:
        load_graph(BAD / "three_faults.yaml")
    found = {(p.line, p.where) for p in caught.value.problems}
    assert {(10, "element 'body'"), (11, "element 'spring', stiffness"), (17, "bond 4 [wheel, dampr]")} <= found
    # the bond to 'body' (whose type is unknown) is not also reported as dangling
    assert not any("'body' is not an element" in p.message for p in caught.value.problems)


@pytest.mark.parametrize("name, count", [("unknown_kind", 1), ("dangling_bond", 1), ("unknown_parameter", 1),
                                         ("bad_syntax", 1), ("parameter_cycle", 1), ("duplicate_element", 1)])
def test_one_fault_is_one_problem(name, count):
    with pytest.raises(ModelError) as caught:
        load_graph(BAD / f"{name}.yaml")
    assert len(caught.value.problems) == count, str(caught.value)


def test_problems_are_in_line_order():
    error = problems_of(GOOD.replace("inertia: m", "inertia: mm").replace("m: 2", "m: [2]"))
    lines = [p.line for p in error.problems]
    assert lines == sorted(lines) and lines[0] == 2


def test_duplicate_law_in_an_element():
    error = problems_of(GOOD.replace("mass: {type: I, inertia: m}", "mass:\n    type: I\n    inertia: m\n    inertia: 3"))
    assert "line 9: element 'mass', inertia: given twice (first on line 8)" in str(error)


def test_duplicate_section():
    error = problems_of(GOOD + "parameters:\n  k: 1\n")
    assert "line 10: section 'parameters': given twice (first on line 1)" in str(error)


def test_unknown_kind_lists_the_known_kinds():
    error = problems_of(GOOD.replace("type: 1}", "type: 2}"))
    assert "line 5: element 'j': unknown element type '2'" in str(error)
    assert "known: Se, Sf, MSe, MSf, I, C, R, TF, GY, MTF, MGY, 0, 1" in str(error)


def test_a_bad_parameter_does_not_also_make_its_users_unknown():
    error = problems_of(GOOD.replace("m: 2", "m: 2 +* 3"))
    assert len(error.problems) == 1 and error.problems[0].where == "parameter 'm'"


def test_non_finite_number():
    error = problems_of(GOOD.replace("m: 2", "m: .inf"))
    assert "line 2: parameter 'm': a parameter must be a finite number, not .inf" in str(error)
    error = problems_of(GOOD.replace("m: 2", "m: 1" + "0" * 400) + "simulation: {t_end: 1" + "0" * 400 + "}\n")
    assert "line 2: parameter 'm': a parameter must be a finite number" in str(error)
    assert "simulation setting 't_end': must be a positive number" in str(error)


@pytest.mark.parametrize("section, value, message", [
    ("parameters", "[1, 2]", "section 'parameters': must be a mapping"),
    ("elements", "hello", "section 'elements': must be a mapping"),
    ("bonds", "{a: b}", "section 'bonds': must be a list of [tail, head] pairs"),
    ("simulation", "fast", "section 'simulation': must be a mapping of settings"),
    ("name", "[a]", "section 'name': the model's name must be text"),
    ("description", "{a: 1}", "section 'description': must be text"),
])
def test_sections_of_the_wrong_shape(section, value, message):
    if f"{section}:" in GOOD:  # the section given in the wrong shape, its good body moved aside
        error = problems_of(GOOD.replace(f"{section}:", f"{section}: {value}\nold_{section}:"))
    else:
        error = problems_of(GOOD + f"{section}: {value}\n")
    assert message in str(error)


def test_missing_elements_section():
    error = problems_of("name: nothing\n")
    assert "the model has no 'elements' section" in str(error)


@pytest.mark.parametrize("value, message", [
    ("-1", "must be a positive number, not -1"), ("abc", "must be a positive number, not text ('abc')"),
    ("true", "must be a positive number, not a boolean (true)"), ("nan", "must be a positive number, not nan"),
])
def test_bad_numeric_settings(value, message):
    error = problems_of(GOOD + f"simulation:\n  dt: {value}\n")
    assert f"line 11: simulation setting 'dt': {message}" in str(error)


def test_bad_method_setting():
    error = problems_of(GOOD + "simulation:\n  method: 4\n")
    assert "simulation setting 'method': must be a name as text, not a number (4)" in str(error)


def test_unsafe_yaml_tags_are_refused():
    error = problems_of(GOOD.replace("m: 2", "m: !!python/object/apply:os.system ['ls']"))
    assert "line 2" in str(error) and "tag" in str(error)
    error = problems_of(GOOD.replace("m: 2", "m: !!python/name:os.system ''"))
    assert "line 2" in str(error)


def test_recursive_alias_is_a_problem_not_a_crash():
    error = problems_of(GOOD + "simulation: &s [*s]\n")
    assert "alias refers to itself" in str(error)


def test_merge_keys_are_a_problem():
    error = problems_of(GOOD.replace("mass: {type: I, inertia: m}", "mass: {<<: {type: I}, inertia: m}"))
    assert "merge keys" in str(error)


def test_bond_with_a_null_end():
    error = problems_of(GOOD.replace("- [j, mass]", "- [j, ~]"))
    assert "line 9: bond 2: a bond joins two element names, not null" in str(error)


def test_non_utf8_file(tmp_path):
    path = tmp_path / "latin.yaml"
    path.write_bytes(GOOD.encode() + b"# caf\xe9\n")
    with pytest.raises(ModelError, match="not UTF-8"):
        load_graph(path)


def test_bad_yaml_character():
    error = problems_of(GOOD + "name: \x07bell\n")
    assert "YAML" in str(error)


TOKENS = list("ab01:-[]{}, \n'\"#&*!|>%@`.=()+/tI") + ["type", "elements", "bonds", "parameters", "  ", "- ", "\n  "]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(TOKENS), max_size=60).map("".join))
def test_any_text_gives_a_graph_or_a_model_error(text):
    try:
        loads_graph(text)
    except ModelError:
        pass


@settings(max_examples=200, deadline=None)
@given(st.integers(min_value=0, max_value=len(GOOD) - 1), st.sampled_from(list(":-[]{}, \n'\"&*!|>0")))
def test_one_changed_character_never_crashes(position, character):
    try:
        loads_graph(GOOD[:position] + character + GOOD[position + 1:])
    except ModelError:
        pass


def test_deeply_nested_yaml_is_a_problem_not_a_crash():
    error = problems_of("simulation: " + "[" * 3000 + "]" * 3000 + "\n")
    assert "nested too deeply" in str(error)


def test_long_parameter_chain_and_several_cycles():
    chain = "".join(f"  p{i}: p{i + 1}\n" for i in range(2000)) + "  p2000: 1\n  x: y\n  y: x\n  z: 2*z\n"
    error = problems_of(GOOD.replace("  m: 2\n", "  m: 2\n" + chain))
    cycles = [p for p in error.problems if "cycle" in p.message]
    assert [p.where for p in cycles] == ["parameter 'x'", "parameter 'z'"]
    assert "x -> y -> x" in cycles[0].message and "z -> z" in cycles[1].message
