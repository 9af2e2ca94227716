"""Derived state equations against hand derivations (the half car, the gear pair, a resistor loop)."""

import numpy as np
import pytest
import sympy

from powerbond import BondGraph, I, Model, One, R, Se, Zero, load
from powerbond.equations import derive_equations
from powerbond.modelfile import load_graph


def _values(graph):
    from powerbond.graph import resolve_parameters

    return resolve_parameters(graph.parameters)


def _numeric(expr, mapping):
    return float(expr.xreplace({sympy.Symbol(k, real=True): v for k, v in mapping.items()}))


def test_half_car_matches_hand_derivation():
    """body.p' = F_f + F_r, body_J.p' = b F_f - a F_r, spring_f.q' = u_f - (v + b w), spring_r.q' = u_r - (v - a w)."""
    graph, _ = load_graph("examples/half_car.yaml")
    equations = derive_equations(graph).state_equations()
    rng = np.random.default_rng(1)
    params = _values(graph)
    for _ in range(5):
        point = dict(params)
        point.update({"spring_f.q": rng.normal(), "spring_r.q": rng.normal(), "body.p": rng.normal() * 100,
                      "body_J.p": rng.normal() * 10, "road_f.f": rng.normal(), "road_r.f": rng.normal()})
        m, J, a, b = params["m"], params["J"], params["a"], params["b"]
        v, w = point["body.p"] / m, point["body_J.p"] / J
        qdot_f = point["road_f.f"] - (v + b * w)
        qdot_r = point["road_r.f"] - (v - a * w)
        F_f = params["k_f"] * point["spring_f.q"] + params["c_f"] * qdot_f
        F_r = params["k_r"] * point["spring_r.q"] + params["c_r"] * qdot_r
        expected = {"spring_f.q": qdot_f, "spring_r.q": qdot_r, "body.p": F_f + F_r, "body_J.p": b * F_f - a * F_r}
        for name, value in expected.items():
            assert _numeric(equations[name], point) == pytest.approx(value, rel=1e-12, abs=1e-12)


def test_gear_pair_effective_inertia():
    """J_out eliminated: J_in.p' = (J1 T0 - n^2 b p) / (J1 + n^2 J2)."""
    graph, _ = load_graph("examples/gear_pair.yaml")
    equations = derive_equations(graph)
    assert equations.dependent == ("J_out",)
    params = _values(graph)
    (expr,) = equations.state_equations().values()
    p = 0.37
    J1, J2, n, b, T0 = (params[k] for k in ("J1", "J2", "n", "b", "T0"))
    expected = (J1 * T0 - n**2 * b * p) / (J1 + n**2 * J2)
    assert _numeric(expr, {**params, "J_in.p": p, "motor.e": T0}) == pytest.approx(expected, rel=1e-12)


def test_resistor_loop_is_reported_and_solved():
    """Node voltage V = R2 (U - R1 i) / (R1 + R2); L di/dt = V - R3 i."""
    graph, _ = load_graph("examples/resistor_loop.yaml")
    equations = derive_equations(graph)
    assert len(equations.loops) == 1 and equations.loops[0].method == "symbolic"
    assert {"r1", "r2"} <= set(equations.loops[0].elements)
    params = _values(graph)
    (expr,) = equations.state_equations().values()
    i = 0.3
    U, R1, R2, R3, L = (params[k] for k in ("U", "R1", "R2", "R3", "L"))
    V = R2 * (U - R1 * i) / (R1 + R2)
    assert _numeric(expr, {**params, "coil.p": i * L, "source.e": U}) == pytest.approx(V - R3 * i, rel=1e-12)


def test_nonlinear_resistor_needed_inverted_is_solved_numerically_and_reported():
    """A quadratic damper e = c f |f| that receives an effort: inverted at run time."""
    graph = BondGraph("quadratic")
    graph.parameter("c", 2.0)
    for element in (Se("u", 8.0), Zero("n"), R("damper", effort="c*f*abs(f)"), One("branch"), I("m", inertia=1.0),
                    R("r", resistance=1.0)):
        graph.add(element)
    for tail, head in (("u", "n"), ("n", "damper"), ("n", "branch"), ("branch", "m"), ("branch", "r")):
        graph.connect(tail, head)
    equations = derive_equations(graph)
    assert equations.inverted == {"damper": "numeric"}
    assert equations.program.implicit_blocks


@pytest.mark.parametrize("law, how", [("k*f + k3*f**3", "numeric"), ("k*f + 1", "symbolic"),
                                       ("k*exp(f) - k", "symbolic"), ("k*f*abs(f)", "numeric")])
def test_law_inversion_symbolic_only_where_the_inverse_is_unique(law, how):
    """A resistor given as an effort law that receives its effort: the law is inverted."""
    graph = BondGraph("inverse")
    graph.parameter("k", 3.0)
    graph.parameter("k3", 0.5)
    for element in (Se("u", 1.0), Zero("n"), R("r", effort=law), R("rr", resistance=1.0)):
        graph.add(element)
    for tail, head in (("u", "n"), ("n", "r"), ("n", "rr")):
        graph.connect(tail, head)
    assert derive_equations(graph).inverted == {"r": how}


def test_flow_law_is_used_as_written_when_the_resistor_receives_effort():
    graph = BondGraph("as_written")
    graph.parameter("k", 3.0)
    for element in (Se("u", 1.0), Zero("n"), R("r", flow="e/k"), R("rr", resistance=1.0)):
        graph.add(element)
    for tail, head in (("u", "n"), ("n", "r"), ("n", "rr")):
        graph.connect(tail, head)
    equations = derive_equations(graph)
    assert equations.inverted == {}
    assert Model(graph).simulate(1.0, method="rk4", dt=0.1)["r.f"][-1] == pytest.approx(1.0 / 3.0)


def test_equations_text_names_elements_like_seed_fig_3_5():
    model = load("examples/half_car.yaml")
    text = model.equations_text()
    assert "d(body.p)/dt" in text and "d(spring_f.q)/dt" in text and "road_f.f =" in text
    assert "\\dot" in model.equations_text(latex=True)


def test_a_loop_through_a_sign_compiles_and_reaches_its_closed_form():
    """The resistor loop with an offset in R1 (e = R1 f + E sign f, a diode's forward drop): the loop
    is nonlinear, solved by Newton, and its Jacobian holds sign()'s slope — zero, not the DiracDelta
    sympy gives (the code printer has none: a reduced car whose removal closed such a loop failed to
    compile). Steady state: i = (U − E) / (R1 (1 + R3/R2) + R3)."""
    from pathlib import Path

    from powerbond.modelfile import loads_graph

    text = Path("examples/resistor_loop.yaml").read_text().replace(
        "r1:     {type: R, resistance: R1}", "r1:     {type: R, effort: \"R1*f + E*sign(f)\"}").replace(
        "  L: 0.1 ", "  E: 0.7\n  L: 0.1 ")
    graph, settings = loads_graph(text, source="diode_loop.yaml")
    assert derive_equations(graph).loops[0].method != "symbolic"
    result = Model(graph, settings=settings).simulate(0.2, method="rk4", dt=1e-4)
    U, E, R1, R2, R3, L = 12.0, 0.7, 10.0, 20.0, 5.0, 0.1
    assert result["coil.f"][-1] == pytest.approx((U - E) / (R1 * (1 + R3 / R2) + R3), rel=1e-6)
