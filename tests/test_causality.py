"""Causality assignment: SCAP order, integral preference, derivative causality, conflicts named."""

import pytest

from powerbond import BondGraph, C, I, ModelError, One, R, Se, Sf, TF, Zero
from powerbond.causality import assign_causality
from powerbond.modelfile import load_graph


def chain(*elements, bonds):
    return BondGraph.from_parts("test", elements, bonds)


def test_half_car_all_storage_integral():
    graph, _ = load_graph("examples/half_car.yaml")
    causality = assign_causality(graph)
    for name in ("spring_f", "spring_r", "body", "body_J"):
        assert causality.element_causality[name] == "integral"
    assert causality.dependent == ()
    # a flow source sets its flow: the junction sets the effort on its bond
    assert causality.effort_from[0] == "front"
    # the dampers receive the strut's flow and give back effort
    assert causality.element_causality["damper_f"] == "effort out (flow in)"


def test_two_masses_on_one_junction_gives_one_dependent():
    graph = chain(Se("push", 1.0), One("x"), I("m1", inertia=1.0), I("m2", inertia=2.0),
                  bonds=[("push", "x"), ("x", "m1"), ("x", "m2")])
    causality = assign_causality(graph)
    assert causality.element_causality["m1"] == "integral"
    assert causality.element_causality["m2"] == "derivative"
    assert causality.dependent == ("m2",)


def test_gear_pair_output_inertia_is_dependent():
    graph, _ = load_graph("examples/gear_pair.yaml")
    assert assign_causality(graph).dependent == ("J_out",)


def test_two_flow_sources_on_one_junction_is_a_conflict_naming_both():
    graph = chain(Sf("a", 1.0), Sf("b", 2.0), One("j"), R("r", resistance=1.0),
                  bonds=[("a", "j"), ("b", "j"), ("j", "r")])
    with pytest.raises(ModelError) as error:
        assign_causality(graph)
    text = str(error.value)
    assert "'a'" in text and "'b'" in text and "1-junction 'j'" in text


def test_two_effort_sources_on_one_zero_junction_is_a_conflict():
    graph = chain(Se("u1", 1.0), Se("u2", 2.0), Zero("n"), C("c", compliance=1.0),
                  bonds=[("u1", "n"), ("u2", "n"), ("n", "c")])
    with pytest.raises(ModelError, match=r"effort is imposed by both 'u1' and 'u2'"):
        assign_causality(graph)


def test_effort_source_on_a_capacitor_makes_it_dependent():
    graph = chain(Se("u", 1.0), Zero("n"), C("c", compliance=1.0), R("r", resistance=1.0),
                  bonds=[("u", "n"), ("n", "c"), ("n", "r")])
    causality = assign_causality(graph)
    assert causality.dependent == ("c",)
    assert causality.element_causality["r"] == "flow out (effort in)"


def test_every_junction_has_exactly_one_strong_bond_on_a_transformer_chain():
    graph = chain(Se("u", 1.0), One("a"), TF("t", 2.0), One("b"), I("m", inertia=1.0), R("r", resistance=1.0),
                  bonds=[("u", "a"), ("a", "t"), ("t", "b"), ("b", "m"), ("a", "r")])
    causality = assign_causality(graph)
    for junction in ("a", "b"):
        strong = [b for b in graph.bonds_of(junction) if causality.effort_from[b.index] == junction]
        assert len(strong) == 1
    first, second = graph.two_port_bonds("t")
    assert (causality.effort_from[first.index] == "t") != (causality.effort_from[second.index] == "t")
