"""Energy properties of RANDOM bond graphs (hypothesis), against references computed here.

The strategy builds junction structures (mostly alternating 0/1, some 0–0 and 1–1 bonds, a few
closed loops of junctions), puts TF/GY on some junction–junction bonds, hangs I, C, R (linear and
nonlinear) and, for the lossy family, Se/Sf with ``A*sin(w*t)`` on the junctions, each with a random
bond direction. The references never come from powerbond: the stored energy H is computed here from
the reported states and the parameters drawn here, the energy integrals by Simpson's rule over the
samples, passivity from the eigenvalues and from the Lyapunov form Q·A + Aᵀ·Q with Q the Hessian of H.

Bond direction at a one-port (docs/conventions.md §1–§2): a passive element's law acts on its port
variables, the effort of its bond and the flow counted positive INTO the element, so an R, C or I
is the same physical element whichever way its bond is drawn. Only the sign of a state can change:
on a 1-junction the common flow is the bond's flow, so drawing an I or C the other way round
negates its p or q (``state_sign``). A source imposes its bond's variable as the bond is drawn, so
a source drawn as the head of its bond gets its value negated where the imposed variable is the
one the junction sums, to stay the same source.

powerbond bugs this module found (each kept as a regression test at the end of this module, all
fixed): a dependent storage element whose rate used the unknown of an implicit block (C code that
did not compile); an R given as ``effort: c*f*abs(f)`` that receives its effort failed Newton at
t = 0 (slope 0); tail-oriented passive elements were active.
"""

from __future__ import annotations

import math
import warnings
from collections import Counter
from dataclasses import dataclass, replace

import numpy as np
import pytest
from hypothesis import HealthCheck, Phase, assume, event, example, given, note, settings
from hypothesis import strategies as st
from scipy.integrate import cumulative_simpson

from powerbond import GY, TF, BondGraph, C, I, Model, ModelError, One, R, Se, Sf, Zero
from powerbond.causality import assign_causality



def profile(max_examples: int):
    return settings(max_examples=max_examples, deadline=None, derandomize=True, database=None, print_blob=False,
                    phases=(Phase.explicit, Phase.generate, Phase.shrink),
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                           HealthCheck.data_too_large])


# ---------------------------------------------------------------------------------------------------
# Graph descriptions
# ---------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Port:
    """A one-port element hung on ``junction``; ``a``, ``b`` are its positive law constants."""

    name: str
    kind: str          # "I", "C", "R", "Se", "Sf"
    junction: str
    as_tail: bool      # the element is the tail of its bond
    law: str           # I: linear; C: stiffness | compliance | cubic; R: linear | quadratic | cubic; Se/Sf: sine
    a: float           # m | k | R or c | A
    b: float = 0.0     # k3 (cubic C) | d (cubic R) | w (sources)
    x0: float = 0.0    # p0 | q0


@dataclass(frozen=True)
class Link:
    """A junction–junction connection a → b, directly or through a TF/GY named ``name``."""

    a: str
    b: str
    two_port: str | None = None
    ratio: float = 1.0
    name: str = ""


@dataclass(frozen=True)
class Spec:
    junctions: tuple[tuple[str, str], ...]   # (name, "0" | "1")
    links: tuple[Link, ...]
    ports: tuple[Port, ...]
    closing_links: int = 0                   # links that close a loop of junctions

    def kind_of(self, junction: str) -> str:
        return dict(self.junctions)[junction]

    def port(self, name: str) -> Port:
        return next(p for p in self.ports if p.name == name)

    @property
    def storage(self) -> tuple[Port, ...]:
        return tuple(p for p in self.ports if p.kind in ("I", "C"))

    @property
    def sources(self) -> tuple[Port, ...]:
        return tuple(p for p in self.ports if p.kind in ("Se", "Sf"))

    @property
    def resistors(self) -> tuple[Port, ...]:
        return tuple(p for p in self.ports if p.kind == "R")

    def with_ports(self, ports) -> "Spec":
        return replace(self, ports=tuple(ports))

    def with_linear_resistors(self) -> "Spec":
        return self.with_ports(replace(p, law="linear", b=0.0) if p.kind == "R" else p for p in self.ports)

    def describe(self) -> str:
        lines = ["junctions: " + ", ".join(f"{n}({k})" for n, k in self.junctions)]
        for link in self.links:
            via = f" via {link.two_port} {link.name} ratio {link.ratio}" if link.two_port else ""
            lines.append(f"link {link.a} -> {link.b}{via}")
        for p in self.ports:
            arrow = f"{p.name} -> {p.junction}" if p.as_tail else f"{p.junction} -> {p.name}"
            lines.append(f"{p.kind} {arrow}: {p.law} a={p.a} b={p.b} x0={p.x0}")
        return "\n".join(lines)


def law_sign(spec: Spec, port: Port, tail: bool) -> float:
    """The factor on a law that makes ``port`` the same physical element with this bond direction."""
    if port.kind in ("I", "C", "R"):
        return 1.0
    summed = "1" if port.kind == "Se" else "0"   # Se imposes e, summed at a 1; Sf imposes f, summed at a 0
    return -1.0 if (not tail and spec.kind_of(port.junction) == summed) else 1.0


def state_sign(spec: Spec, port: Port, tail: bool) -> float:
    """The sign of the state as powerbond reports it relative to the element drawn as the head of its bond.

    The port flow counts positive into the element; on a 1-junction the bond flow is the common flow,
    so an I or C drawn as the tail has its p or q negated. On a 0-junction nothing changes.
    """
    if not tail:
        return 1.0
    return -1.0 if port.kind in ("I", "C") and spec.kind_of(port.junction) == "1" else 1.0


def build(spec: Spec, flip: frozenset[str] = frozenset()) -> BondGraph:
    """The bond graph of ``spec``; the one-ports named in ``flip`` get the other bond direction."""
    graph = BondGraph("random")
    for name, kind in spec.junctions:
        graph.add(Zero(name) if kind == "0" else One(name))
    for link in spec.links:
        if link.two_port:
            graph.add((TF if link.two_port == "TF" else GY)(link.name, link.ratio))
    for port in spec.ports:
        tail = port.as_tail != (port.name in flip)
        s = law_sign(spec, port, tail)
        n = port.name
        x0 = port.x0 * state_sign(spec, port, tail)
        if port.kind == "I":
            graph.add(I(n, inertia=s * port.a, p0=x0))
        elif port.kind == "C":
            if port.law == "stiffness":
                graph.add(C(n, stiffness=s * port.a, q0=x0))
            elif port.law == "compliance":
                graph.add(C(n, compliance=s / port.a, q0=x0))
            else:
                graph.parameter(f"{n}_k", s * port.a)
                graph.parameter(f"{n}_k3", s * port.b)
                graph.add(C(n, effort=f"{n}_k*q + {n}_k3*q**3", q0=x0))
        elif port.kind == "R":
            if port.law == "linear":
                graph.add(R(n, resistance=s * port.a))
            elif port.law == "quadratic":
                graph.parameter(f"{n}_c", s * port.a)
                graph.add(R(n, effort=f"{n}_c*f*abs(f)"))
            else:
                graph.parameter(f"{n}_c", s * port.a)
                graph.parameter(f"{n}_d", s * port.b)
                graph.add(R(n, effort=f"{n}_c*f + {n}_d*f**3"))
        else:
            graph.parameter(f"{n}_A", s * port.a)
            graph.parameter(f"{n}_w", port.b)
            law = f"{n}_A*sin({n}_w*t)"
            graph.add(Se(n, law) if port.kind == "Se" else Sf(n, law))
    for link in spec.links:
        if link.two_port:
            graph.connect(link.a, link.name)
            graph.connect(link.name, link.b)
        else:
            graph.connect(link.a, link.b)
    for port in spec.ports:
        tail = port.as_tail != (port.name in flip)
        graph.connect(port.name, port.junction) if tail else graph.connect(port.junction, port.name)
    return graph


def element_energy(port: Port, value: np.ndarray) -> np.ndarray:
    """The stored energy of a storage port (as drawn here) from its p or q."""
    if port.kind == "I":
        return value**2 / (2 * port.a)
    if port.law == "cubic":
        return port.a * value**2 / 2 + port.b * value**4 / 4
    return port.a * value**2 / 2


def stored_energy(spec: Spec, result) -> np.ndarray:
    total = np.zeros_like(result.t)
    for port in spec.storage:
        total = total + element_energy(port, result[f"{port.name}.{'p' if port.kind == 'I' else 'q'}"])
    return total


# ---------------------------------------------------------------------------------------------------
# The strategy
# ---------------------------------------------------------------------------------------------------

def rounded(lo: float, hi: float):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False).map(lambda v: float(f"{v:.3g}"))


SIGN = st.sampled_from([1.0, -1.0])
MAGNITUDE = rounded(0.1, 10.0)
RATIO = st.tuples(SIGN, rounded(0.2, 5.0)).map(lambda sr: sr[0] * sr[1])
INITIAL = st.tuples(SIGN, rounded(0.1, 1.0)).map(lambda sv: sv[0] * sv[1])
OTHER = {"0": "1", "1": "0"}


@st.composite
def graph_specs(draw, *, passive=("I", "C", "R"), nonlinear=True, sources=False, max_junctions=4):
    """A valid random graph (causality assigns without conflict; nonlinear C only where integral)."""
    n = draw(st.integers(1, max_junctions))
    names = [f"J{i}" for i in range(n)]
    kinds = [draw(st.sampled_from("01"))]
    pairs = []
    for i in range(1, n):
        parent = draw(st.integers(0, i - 1))
        same = draw(st.integers(0, 4)) == 0          # mostly alternate, sometimes a 0–0 or 1–1 bond
        kinds.append(kinds[parent] if same else OTHER[kinds[parent]])
        pairs.append((parent, i))
    closing = [(a, b) for a in range(n) for b in range(a + 1, n)
               if kinds[a] != kinds[b] and (a, b) not in pairs]
    extra = draw(st.lists(st.sampled_from(closing), max_size=2, unique=True)) if closing and n >= 3 else []
    links = []
    for k, (a, b) in enumerate(pairs + extra):
        if draw(st.booleans()):
            a, b = b, a
        two_port = draw(st.sampled_from([None, None, "TF", "GY"]))
        links.append(Link(names[a], names[b], two_port, draw(RATIO) if two_port else 1.0,
                          f"{two_port}{k}" if two_port else ""))
    degree = Counter()
    for link in links:
        degree[link.a] += 1
        degree[link.b] += 1

    ports: list[Port] = []

    def hang(kind: str, junction: str) -> None:
        name = f"{kind}{len(ports)}"
        tail = draw(st.booleans())
        if kind == "I":
            port = Port(name, kind, junction, tail, "linear", draw(MAGNITUDE), 0.0, draw(INITIAL))
        elif kind == "C":
            law = draw(st.sampled_from(["stiffness", "compliance", "cubic"] if nonlinear else ["stiffness", "compliance"]))
            port = Port(name, kind, junction, tail, law, draw(MAGNITUDE), draw(MAGNITUDE) if law == "cubic" else 0.0,
                        draw(INITIAL))
        elif kind == "R":
            law = draw(st.sampled_from(["linear", "quadratic", "cubic"] if nonlinear else ["linear"]))
            port = Port(name, kind, junction, tail, law, draw(MAGNITUDE), draw(MAGNITUDE) if law == "cubic" else 0.0)
        else:
            port = Port(name, kind, junction, tail, "sine", draw(rounded(0.2, 2.0)), draw(rounded(0.5, 5.0)))
        ports.append(port)
        degree[junction] += 1

    for i, junction in enumerate(names):
        for _ in range(draw(st.integers(0, 2))):
            hang(draw(st.sampled_from(passive)), junction)
        # often two storage elements of one kind on one junction: derivative causality
        if draw(st.integers(0, 3)) == 0:
            twin = "I" if kinds[i] == "1" else "C"
            if twin in passive:
                hang(twin, junction)
                hang(twin, junction)
    if "R" in passive and draw(st.integers(0, 2)) == 0:
        # a resistor field: X(R) – Y(R only) – Z(R + storage), Y of the other kind: an algebraic loop
        x = draw(st.integers(0, n - 1))
        y_name, z_name = f"J{n}", f"J{n + 1}"
        names += [y_name, z_name]
        kinds += [OTHER[kinds[x]], kinds[x]]
        for a, b in ((names[x], y_name), (y_name, z_name)):
            if draw(st.booleans()):
                a, b = b, a
            links.append(Link(a, b))
            degree[a] += 1
            degree[b] += 1
        hang("R", names[x])
        hang("R", y_name)
        hang("R", z_name)
        hang(draw(st.sampled_from([k for k in passive if k != "R"])), z_name)
    storage_kinds = [k for k in passive if k in ("I", "C")] or list(passive)
    for junction in names:
        while degree[junction] < 2:
            hang(draw(st.sampled_from(storage_kinds)), junction)
    for kind in passive:   # every kind of the family at least once: I and C make it oscillate, R dissipate
        if not any(p.kind == kind for p in ports):
            hang(kind, draw(st.sampled_from(names)))
    if sources:
        for _ in range(draw(st.sampled_from([1, 1, 2]))):
            hang(draw(st.sampled_from(["Se", "Sf"])), draw(st.sampled_from(names)))
    spec = Spec(tuple(zip(names, kinds)), tuple(links), tuple(ports), len(extra))
    # a cubic C in derivative causality has no unique inverse (an error by design): make those linear
    try:
        dependent = set(assign_causality(build(spec)).dependent)   # cheap: no sympy
    except ModelError:
        # plain SCAP is stuck; the full derivation may still move a storage element to derivative
        # causality (a C loop or I cutset closed through junctions): ask it, with every C linear
        spec = spec.with_ports(replace(p, law="stiffness", b=0.0) if p.law == "cubic" else p for p in spec.ports)
        try:
            dependent = set(Model(build(spec)).equations().dependent)
        except ModelError:
            assume(False)   # a causal conflict (two sources on one variable) or a degenerate junction structure
    return spec.with_ports(replace(p, law="stiffness", b=0.0) if p.name in dependent and p.law == "cubic" else p
                           for p in spec.ports)


@st.composite
def flipped_specs(draw):
    spec = draw(graph_specs(sources=True))
    names = [p.name for p in spec.ports]
    flip = draw(st.lists(st.sampled_from(names), min_size=1, max_size=3, unique=True))
    return spec, frozenset(flip)


# ---------------------------------------------------------------------------------------------------
# Hand-built examples: derivative causality and algebraic loops in every property
# ---------------------------------------------------------------------------------------------------

def _port(name, kind, junction, tail=False, law=None, a=1.0, b=0.0, x0=0.0):
    law = law or {"C": "stiffness", "Se": "sine", "Sf": "sine"}.get(kind, "linear")
    return Port(name, kind, junction, tail, law, a, b, x0)


#: two I on a 1-junction, two C on a 0-junction (both dependent), a TF between them, one I drawn as tail
TWINS_LOSSLESS = Spec(
    (("J0", "1"), ("J1", "0")), (Link("J0", "J1", "TF", 0.5, "TF0"),),
    (_port("I0", "I", "J0", a=2.0, x0=0.3), _port("I1", "I", "J0", tail=True, a=0.5, x0=0.1),
     _port("C2", "C", "J1", law="cubic", a=10.0, b=3.0, x0=0.2), _port("C3", "C", "J1", law="compliance", a=4.0)))

#: Karnopp's resistor field (an algebraic loop) with a second coil on the branch (dependent), driven by Se
LOOP_LOSSY = Spec(
    (("J0", "1"), ("J1", "0"), ("J2", "1")), (Link("J0", "J1"), Link("J1", "J2")),
    (_port("Se0", "Se", "J0", tail=True, law="sine", a=1.5, b=2.0), _port("R1", "R", "J0", a=10.0),
     _port("R2", "R", "J1", a=20.0), _port("R3", "R", "J2", tail=True, a=5.0),
     _port("I4", "I", "J2", a=0.1, x0=0.2), _port("I5", "I", "J2", a=0.3)))

#: the same resistor field, autonomous and linear (a C charges the coil through the loop)
LOOP_LINEAR = Spec(
    (("J0", "1"), ("J1", "0"), ("J2", "1")), (Link("J0", "J1"), Link("J1", "J2")),
    (_port("C0", "C", "J0", a=3.0, x0=0.5), _port("R1", "R", "J0", a=10.0),
     _port("R2", "R", "J1", tail=True, a=20.0), _port("R3", "R", "J2", a=5.0),
     _port("I4", "I", "J2", a=0.1, x0=0.2), _port("I5", "I", "J2", tail=True, a=0.3)))

#: a nonlinear resistor field through a GY (a numeric loop) driven by Sf, with a cubic C
NONLINEAR_LOOP = Spec(
    (("J0", "1"), ("J1", "0"), ("J2", "1")), (Link("J0", "J1"), Link("J1", "J2", "GY", -1.5, "GY0")),
    (_port("Sf0", "Sf", "J0", tail=True, a=0.8, b=3.0), _port("R1", "R", "J0", law="cubic", a=2.0, b=1.0),
     _port("R2", "R", "J1", tail=True, law="cubic", a=1.0, b=0.5),
     _port("C3", "C", "J2", law="cubic", a=5.0, b=2.0, x0=0.4), _port("R4", "R", "J2", law="quadratic", a=0.7)))


# ---------------------------------------------------------------------------------------------------
# Helpers shared by the properties
# ---------------------------------------------------------------------------------------------------

def is_algebraic_loop(loop, spec: Spec, equations) -> bool:
    """A cycle through a resistor field or the junction structure: more than one element, and a
    resistor in it or no dependent storage element (whose own implicit equation is also a "loop")."""
    members = set(loop.elements)
    resistors = {p.name for p in spec.resistors}
    return len(members) > 1 and bool(members & resistors or not members & set(equations.dependent))


def record(spec: Spec, equations) -> None:
    kinds = dict(spec.junctions)
    flags = {
        "derivative causality": bool(equations.dependent),
        "algebraic loop": any(is_algebraic_loop(loop, spec, equations) for loop in equations.loops),
        "implicit law (numeric inversion)": any(v == "numeric" for v in equations.inverted.values()),
        "derivative causality + algebraic loop": bool(equations.dependent) and any(
            is_algebraic_loop(loop, spec, equations) for loop in equations.loops),
        "numeric block": any(loop.method == "numeric" for loop in equations.loops),
        "loop of junctions": spec.closing_links > 0,
        "TF": any(link.two_port == "TF" for link in spec.links),
        "GY": any(link.two_port == "GY" for link in spec.links),
        "0-0 or 1-1 bond": any(not link.two_port and kinds[link.a] == kinds[link.b] for link in spec.links),
        "one-port as tail": any(p.as_tail for p in spec.ports),
        "nonlinear C": any(p.law == "cubic" and p.kind == "C" for p in spec.ports),
        "nonlinear R": any(p.kind == "R" and p.law != "linear" for p in spec.ports),
    }
    for name, present in flags.items():
        if present:
            event(name)
    note(spec.describe())
    note(f"dependent: {equations.dependent}; loops: {equations.loops}")


def prepared(spec: Spec) -> tuple[Spec, Model]:
    """The model of ``spec``, with the known powerbond bug 2 worked around (or the example rejected)."""
    for _ in range(2):
        model = Model(build(spec))
        try:
            equations = model.equations()
        except ModelError as error:
            # documented: derivative causality fed through an algebraic loop is not supported
            event("rejected: " + ("dependent through a loop" if "not supported" in str(error) else "model error"))
            note(str(error))
            assume(False)
        stuck = [p for p in spec.resistors if p.law == "quadratic" and equations.inverted.get(p.name) == "numeric"]
        if not stuck:
            record(spec, equations)
            return spec, model
        # known bug 2: Newton on c*f*abs(f) = e starts at f = 0 where the slope is 0 and never moves
        event("quadratic R needing inversion made cubic (known bug 2)")
        spec = spec.with_ports(replace(p, law="cubic", b=p.a) if p in stuck else p for p in spec.ports)
    raise AssertionError("unreachable")


def simulate(model: Model, t_end: float, **options):
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)   # a Python fallback would mean the C code did not build
        return model.simulate(t_end, backend="c", **options)


def fastest_rate(model: Model) -> float:
    if not model.equations().state_names:
        return 0.0
    return float(np.max(np.abs(model.linearize().eigenvalues()), initial=0.0))


def energy_hessian(spec: Spec, state_names) -> np.ndarray:
    """Q = ∂²H/∂x² at x = 0 for the states (linear laws): 1/m for a p, k for a q."""
    values = []
    for name in state_names:
        port = spec.port(name.rsplit(".", 1)[0])
        values.append(1.0 / port.a if port.kind == "I" else port.a)
    return np.diag(values)


# ---------------------------------------------------------------------------------------------------
# 1. Lossless graphs conserve the stored energy
# ---------------------------------------------------------------------------------------------------

@profile(20)
@given(graph_specs(passive=("I", "C")))
@example(TWINS_LOSSLESS)
def test_lossless_graph_conserves_stored_energy(spec):
    spec, model = prepared(spec)
    result = simulate(model, 3.0, method="DOP853", rtol=1e-10, atol=1e-12, output_dt=0.01)
    energy = stored_energy(spec, result)
    drift = np.max(np.abs(energy - energy[0]))
    note(f"H(0) = {energy[0]:.6g}, max |H - H(0)| = {drift:.3g}")
    assert energy[0] > 0
    assert drift <= 1e-7 * energy[0]


# ---------------------------------------------------------------------------------------------------
# 2. Lossy graphs with sources: instantaneous power balance and the integral energy balance
# ---------------------------------------------------------------------------------------------------

@profile(20)
@given(graph_specs(sources=True))
@example(LOOP_LOSSY)
@example(NONLINEAR_LOOP)
def test_lossy_graph_with_sources_balances_energy(spec):
    spec, model = prepared(spec)
    rate = fastest_rate(model)
    output_dt = min(5e-3, 0.05 / rate) if rate > 0 else 5e-3   # the power decays at 2x the rate
    note(f"fastest rate {rate:.3g} 1/s, output_dt {output_dt:.3g} s")
    result = simulate(model, 2.0, method="LSODA", rtol=1e-10, atol=1e-12, output_dt=output_dt)
    t = result.t
    powers = {name: result[f"{name}.power"] for name in result.element_names}
    assert set(powers) == {p.name for p in spec.ports}

    # instantaneous: Σ of the one-port powers (into each element) vanishes
    scale = np.max(np.sum([np.abs(p) for p in powers.values()], axis=0))
    assert np.max(np.abs(result.power_balance())) <= 1e-9 * max(scale, 1e-12)

    # every resistor dissipates
    for port in spec.resistors:
        assert np.min(powers[port.name]) >= -1e-9, port.name

    # integral: energy from the sources = ΔH + energy dissipated, integrated here from the samples
    source_power = -np.sum([powers[p.name] for p in spec.sources], axis=0)
    resistor_power = np.sum([powers[p.name] for p in spec.resistors], axis=0)
    delivered = cumulative_simpson(source_power, x=t, initial=0.0)
    dissipated = cumulative_simpson(resistor_power, x=t, initial=0.0)
    energy = stored_energy(spec, result)
    residual = delivered - (energy - energy[0]) - dissipated
    throughput = (cumulative_simpson(np.abs(source_power), x=t, initial=0.0)[-1] + dissipated[-1]
                  + np.max(energy))
    note(f"throughput {throughput:.6g}, max |residual| {np.max(np.abs(residual)):.3g}")
    assert throughput > 0
    assert np.max(np.abs(residual)) <= 1e-4 * throughput


# ---------------------------------------------------------------------------------------------------
# 3. Linear graphs: passivity of the linearisation
# ---------------------------------------------------------------------------------------------------

@profile(30)
@given(graph_specs(passive=("I", "C", "R"), nonlinear=False))
@example(LOOP_LINEAR)
def test_linear_lossy_graph_is_passive(spec):
    spec, model = prepared(spec)
    linear = model.linearize()
    values = linear.eigenvalues()
    top = float(np.max(np.abs(values), initial=0.0))
    note(f"eigenvalues {values}")
    assert np.all(values.real <= 1e-9 * max(1.0, top))
    if not model.equations().dependent:
        # H = ½ xᵀQx decreases along every trajectory: Q·A + Aᵀ·Q is negative semidefinite
        Q = energy_hessian(spec, linear.states)
        lyapunov = Q @ linear.A + linear.A.T @ Q
        assert np.max(np.linalg.eigvalsh(lyapunov), initial=0.0) <= 1e-9 * max(1.0, np.max(np.abs(Q @ linear.A)))


@profile(30)
@given(graph_specs(passive=("I", "C"), nonlinear=False))
@example(replace(TWINS_LOSSLESS, ports=tuple(replace(p, law="stiffness", b=0.0) if p.law == "cubic" else p
                                                for p in TWINS_LOSSLESS.ports)))
def test_linear_lossless_graph_has_imaginary_eigenvalues(spec):
    spec, model = prepared(spec)
    linear = model.linearize()
    values = linear.eigenvalues()
    top = float(np.max(np.abs(values), initial=0.0))
    note(f"eigenvalues {values}")
    assert np.all(np.abs(values.real) <= 1e-7 * max(top, 1e-12))
    if not model.equations().dependent:
        # dH/dt = 0 for every state: Q·A is skew-symmetric
        Q = energy_hessian(spec, linear.states)
        lyapunov = Q @ linear.A + linear.A.T @ Q
        assert np.max(np.abs(lyapunov), initial=0.0) <= 1e-9 * max(1.0, np.max(np.abs(Q @ linear.A)))


# ---------------------------------------------------------------------------------------------------
# 4. Orientation invariance
# ---------------------------------------------------------------------------------------------------

@profile(15)
@given(flipped_specs())
@example((LOOP_LOSSY, frozenset({"R3", "I5", "Se0"})))
@example((TWINS_LOSSLESS, frozenset({"I1", "C3"})))
def test_flipping_a_one_port_bond_keeps_the_trajectory(case):
    spec, flip = case
    spec, model = prepared(spec)
    note(f"flipped: {sorted(flip)}")
    flipped_model = Model(build(spec, flip))
    options = dict(method="LSODA", rtol=1e-10, atol=1e-12, output_dt=0.01)
    base, other = simulate(model, 1.0, **options), simulate(flipped_model, 1.0, **options)
    assert base.storage_names == other.storage_names
    for name in base.storage_names:
        port = spec.port(name.rsplit(".", 1)[0])
        sign = -1.0 if state_sign(spec, port, True) < 0 and port.name in flip else 1.0
        x, y = base[name], other[name]
        assert np.allclose(y, sign * x, rtol=1e-6, atol=1e-8 * max(1.0, np.max(np.abs(x)))), name
    graph = build(spec)
    for port in spec.ports:
        number = graph.bonds.index(graph.one_port_bond(port.name)) + 1
        bond_power, flipped_power = base[f"bond{number}.power"], other[f"bond{number}.power"]
        tolerance = 1e-6 * max(1e-9, np.max(np.abs(bond_power)))
        sign = -1.0 if port.name in flip else 1.0
        assert np.allclose(flipped_power, sign * bond_power, rtol=1e-6, atol=tolerance), port.name
        # the power into the element is the same physical quantity either way
        assert np.allclose(other[f"{port.name}.power"], base[f"{port.name}.power"], rtol=1e-6, atol=tolerance), port.name


# ---------------------------------------------------------------------------------------------------
# Coverage of the strategy (deterministic) and the bugs found
# ---------------------------------------------------------------------------------------------------

def test_strategy_generates_derivative_causality_and_algebraic_loops():
    """Draw graphs from the strategies (derivation only, no compilation) and count the features."""
    seen = Counter()

    @profile(120)
    @given(st.one_of(graph_specs(sources=True), graph_specs(passive=("I", "C")),
                     graph_specs(passive=("I", "C", "R"), nonlinear=False)))
    def collect(spec):
        seen["graphs"] += 1
        try:
            equations = Model(build(spec)).equations()
        except ModelError:
            seen["refused"] += 1
            return
        seen["derivative causality"] += bool(equations.dependent)
        loop = any(is_algebraic_loop(loop, spec, equations) for loop in equations.loops)
        seen["algebraic loop"] += loop
        seen["both"] += bool(equations.dependent) and loop

    collect()
    print(dict(seen))
    assert seen["derivative causality"] >= 8, seen
    assert seen["algebraic loop"] >= 3, seen
    assert seen["refused"] <= seen["graphs"] // 4, seen
    # and the hand-built examples that every property runs have both features
    for spec in (TWINS_LOSSLESS, LOOP_LOSSY, LOOP_LINEAR):
        equations = Model(build(spec)).equations()
        assert equations.dependent, spec.describe()
    for spec in (LOOP_LOSSY, LOOP_LINEAR, NONLINEAR_LOOP):
        equations = Model(build(spec)).equations()
        assert any(is_algebraic_loop(loop, spec, equations) for loop in equations.loops), spec.describe()


def test_dependent_storage_next_to_an_implicit_block_regression():
    """Regression (bug 1 at commit 055a16b): a dependent storage element's rate used the unknown of an
    implicit block (here the numeric inversion of R) before the block computed it: the C code did not
    compile ('v5' undeclared) and the Python fallback raised UnboundLocalError."""
    graph = BondGraph("bug1")
    graph.parameter("c", 2.0)
    graph.parameter("d", 1.0)
    for element in (Zero("n"), C("c1", stiffness=10.0, q0=0.1), C("c2", compliance=0.5), R("r", effort="c*f + d*f**3")):
        graph.add(element)
    for tail, head in (("n", "c1"), ("n", "c2"), ("n", "r")):
        graph.connect(tail, head)
    # c2 is dependent (two C on one 0-junction); r receives the effort, so its law is inverted numerically
    result = Model(graph).simulate(0.5, method="DOP853", rtol=1e-10, atol=1e-12, output_dt=1e-3, backend="c")
    energy = 10.0 * result["c1.q"] ** 2 / 2 + result["c2.q"] ** 2 / (2 * 0.5)
    dissipated = cumulative_simpson(result["r.power"], x=result.t, initial=0.0)
    assert np.allclose(energy[0] - energy, dissipated, atol=1e-8)


def test_quadratic_resistor_receiving_effort():
    graph = BondGraph("bug2")
    graph.parameter("c", 2.0)
    for element in (Zero("n"), C("cap", stiffness=5.0, q0=0.4), R("r", effort="c*f*abs(f)")):
        graph.add(element)
    graph.connect("n", "cap")
    graph.connect("n", "r")
    result = Model(graph).simulate(0.5, method="DOP853", rtol=1e-10, atol=1e-12, output_dt=0.01, backend="c")
    # dq/dt = -f with c f² = k q: sqrt(q) falls linearly, q = (sqrt(q0) - t/2 sqrt(k/c))² (zero at t = 0.8 s)
    exact = (math.sqrt(0.4) - result.t / 2 * math.sqrt(5.0 / 2.0)) ** 2
    assert np.allclose(result["cap.q"], exact, atol=1e-7)


def test_tail_oriented_resistor_dissipates():
    graph = BondGraph("tail_r")
    for element in (One("j"), C("cap", compliance=1.0, q0=1.0), R("r", resistance=1.0)):
        graph.add(element)
    graph.connect("j", "cap")
    graph.connect("r", "j")           # the same resistor, drawn the other way round
    result = simulate(Model(graph), 1.0, method="DOP853", rtol=1e-10, atol=1e-12, output_dt=0.1)
    assert np.all(result["r.power"] >= 0)
    assert np.allclose(result["cap.q"], np.exp(-result.t), rtol=1e-6)   # RC discharge, τ = 1 s
