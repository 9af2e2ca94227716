"""powerbond's derived dynamics against an independent modified nodal analysis (MNA).

A linear circuit (nodes 1..N plus ground 0; R, L, C branches; optionally one voltage source, an
ideal transformer and a gyrator) is analysed twice:

* here, by MNA: unknowns are the node voltages, the inductor currents, the source current and the
  two port currents of every transformer / gyrator; the descriptor system E·x' = A·x + B·u has the
  circuit's natural frequencies as the finite generalized eigenvalues of (A, E);
* by powerbond, after the standard (Karnopp) conversion to a bond graph: every non-ground node a
  0-junction, every branch a 1-junction between its two node junctions carrying the element
  (the ground junction and its bonds omitted), and ``Model(graph).linearize()``.

The eigenvalues must agree as multisets, the number of states must equal the number of finite
eigenvalues (and, for plain RLC circuits, the graph-theoretic count n_L + n_C − #(C/E loops) −
#(L cutsets)), and where a source drives the circuit the transfer from the source to every
element's effort and flow (DC gain and H(jω)) must agree with MNA's solution.

Zero eigenvalues are compared too: a cutset of capacitors only conserves a charge and a loop of
inductors only a flux, each giving λ = 0 in both descriptions (a semisimple zero, so it is as well
conditioned as the other eigenvalues).

Orientation. A branch [a, b] carries the current i from a to b through the element and the
voltage v = v_a − v_b; in the bond graph the bonds [0_a → 1_br], [1_br → 0_b], [1_br → element]
give the element e = v_a − v_b and f = i. The source branch [m, p] raises the potential by U from
m to p (v_p − v_m = U − R_s·i, i from m to p through the source): bonds [0_m → 1], [Se → 1],
[1 → 0_p] (and [1 → R_s]). A two-port (a, b | c, d) has the primary v1 = v_a − v_b with i1 from a
to b, the secondary v2 = v_c − v_d with i2 leaving the element at c (from d to c through it):
bonds [0_a → 1_p], [1_p → 0_b], [1_p → X], [X → 1_s], [1_s → 0_c], [0_d → 1_s], so that
e_in = v1, f_in = i1, e_out = v2, f_out = i2. TF: v1 = n·v2, i2 = n·i1. GY: v1 = r·i2, v2 = r·i1.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pytest
import scipy.linalg
from scipy.optimize import linear_sum_assignment

from powerbond import Model
from powerbond.errors import ModelError, SimulationError
from powerbond.graph import C, GY, TF, BondGraph, I, One, R, Se, Zero

RTOL = 1e-6
ATOL = 1e-9  # times max(1, max |λ|)
INFINITE = 1e7  # |λ| above this (far above any natural frequency these values give) is infinite


# -- circuits --------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Branch:
    kind: str  # "R", "L", "C"
    name: str
    a: int
    b: int
    value: float


@dataclass(frozen=True)
class Source:
    name: str
    m: int  # minus terminal
    p: int  # plus terminal
    value: float
    series_r: float | None = None  # an internal resistance in series (same 1-junction)


@dataclass(frozen=True)
class TwoPort:
    kind: str  # "TF" or "GY"
    name: str
    a: int
    b: int
    c: int
    d: int
    ratio: float


@dataclass
class Circuit:
    nodes: int
    branches: list[Branch] = field(default_factory=list)
    source: Source | None = None
    twoports: list[TwoPort] = field(default_factory=list)
    ground_direct: frozenset[str] = frozenset()  # branches to ground put straight on the 0-junction

    def add(self, kind: str, a: int, b: int, value: float) -> Branch:
        names = {br.name for br in self.branches}
        count = 1
        while f"{kind}{count}" in names:
            count += 1
        branch = Branch(kind, f"{kind}{count}", a, b, float(value))
        self.branches.append(branch)
        return branch

    def describe(self) -> str:
        parts = [f"{br.name}({br.a},{br.b})={br.value:.4g}" for br in self.branches]
        if self.source:
            s = self.source
            parts.append(f"{s.name}({s.m}->{s.p})={s.value}" + (f"+R{s.series_r:.4g}" if s.series_r else ""))
        parts += [f"{t.name}({t.a},{t.b}|{t.c},{t.d})={t.ratio:.4g}" for t in self.twoports]
        return f"N={self.nodes}: " + " ".join(parts)

    def degree(self) -> np.ndarray:
        deg = np.zeros(self.nodes + 1, dtype=int)
        ends = [(br.a, br.b) for br in self.branches]
        if self.source:
            ends.append((self.source.m, self.source.p))
        for tp in self.twoports:
            ends += [(tp.a, tp.b), (tp.c, tp.d)]
        for a, b in ends:
            deg[a] += 1
            deg[b] += 1
        return deg


def _log_uniform(rng: np.random.Generator, low: float, high: float) -> float:
    return float(np.exp(rng.uniform(np.log(low), np.log(high))))


RANGES = {"R": (1.0, 10.0), "L": (0.1, 1.0), "C": (0.1, 1.0)}


def _value(rng, kind: str) -> float:
    return _log_uniform(rng, *RANGES[kind])


def _pair(rng, nodes: int) -> tuple[int, int]:
    a, b = rng.choice(nodes + 1, size=2, replace=False)
    return int(a), int(b)


def random_circuit(seed: int, *, source: bool = False, twoports: bool = False) -> Circuit:
    """A connected random RLC circuit (seeded); some seeds get a C triangle, a parallel C or an L chain."""
    rng = np.random.default_rng(seed)
    for _ in range(100):
        circuit = _draw(rng, source=source, twoports=twoports)
        if _regular(circuit):
            return circuit
    raise AssertionError(f"seed {seed}: no regular circuit drawn")


def _draw(rng, *, source: bool, twoports: bool) -> Circuit:
    nodes = int(rng.integers(3, 8))
    kinds = ["R", "L", "C"]
    weights = [0.4, 0.3, 0.3]
    circuit = Circuit(nodes)
    pairs = [(k, int(rng.integers(0, k))) for k in range(1, nodes + 1)]  # spanning tree to ground
    pairs += [_pair(rng, nodes) for _ in range(int(rng.integers(1, nodes + 1)))]
    for a, b in pairs:
        if rng.random() < 0.5:
            a, b = b, a
        kind = str(rng.choice(kinds, p=weights))
        circuit.add(kind, a, b, _value(rng, kind))
    # deliberate structures
    if rng.random() < 0.3:  # capacitor triangle (a C loop: one dependent C)
        a, b, c = (int(x) for x in rng.choice(nodes + 1, size=3, replace=False))
        for u, v in ((a, b), (b, c), (c, a)):
            circuit.add("C", u, v, _value(rng, "C"))
    if rng.random() < 0.3:  # a capacitor in parallel with another branch's capacitor
        caps = [br for br in circuit.branches if br.kind == "C"]
        if caps:
            other = caps[int(rng.integers(len(caps)))]
            circuit.add("C", other.b, other.a, _value(rng, "C"))
    if rng.random() < 0.3:  # two inductors in series, nothing else at the middle node (an L cutset)
        index = int(rng.integers(len(circuit.branches)))
        old = circuit.branches.pop(index)
        circuit.nodes += 1
        middle = circuit.nodes
        circuit.add("L", old.a, middle, _value(rng, "L"))
        circuit.add("L", middle, old.b, _value(rng, "L"))
    if twoports:
        chosen = [kind for kind in ("TF", "GY") if rng.random() < 0.6] or [str(rng.choice(["TF", "GY"]))]
        for kind in chosen:
            if True:
                a, b = _pair(rng, circuit.nodes)
                c, d = _pair(rng, circuit.nodes)
                while {c, d} == {a, b}:  # both ports on one node pair: the two-port only pins v_a - v_b
                    c, d = _pair(rng, circuit.nodes)
                low, high = (0.5, 2.0) if kind == "TF" else (0.5, 5.0)
                ratio = _log_uniform(rng, low, high) * (1 if rng.random() < 0.8 else -1)
                circuit.twoports.append(TwoPort(kind, f"{kind}1", a, b, c, d, ratio))
    if source:
        m, p = _pair(rng, circuit.nodes)
        series = _value(rng, "R") if rng.random() < 0.5 else None
        circuit.source = Source("src", m, p, 1.0, series)
    # a node with a single connection would be a dangling branch (and a 0-junction of one bond);
    # every node, ground included, gets at least two
    for node in range(circuit.nodes + 1):  # ground too: a single branch to ground carries nothing
        if circuit.degree()[node] < 2:
            other = int(rng.choice([k for k in range(circuit.nodes + 1) if k != node]))
            kind = str(rng.choice(kinds, p=weights))
            circuit.add(kind, node, other, _value(rng, kind))
    if not any(br.kind in "LC" for br in circuit.branches):
        circuit.add("C", 1, 0, _value(rng, "C"))
    direct = [br.name for br in circuit.branches if 0 in (br.a, br.b) and rng.random() < 0.5]
    circuit.ground_direct = frozenset(direct)
    return circuit


# -- MNA ---------------------------------------------------------------------------------------------
@dataclass
class MNA:
    E: np.ndarray
    A: np.ndarray
    B: np.ndarray  # one column: the source voltage
    column: dict[str, int]  # "v3", "L1", "src", "TF1.1", "TF1.2" -> column of x


def mna(circuit: Circuit) -> MNA:
    n = circuit.nodes
    column = {f"v{k}": k - 1 for k in range(1, n + 1)}
    for br in circuit.branches:
        if br.kind == "L":
            column[br.name] = len(column)
    if circuit.source:
        column[circuit.source.name] = len(column)
    for tp in circuit.twoports:
        column[f"{tp.name}.1"] = len(column)
        column[f"{tp.name}.2"] = len(column)
    size = len(column)
    E, A, B = np.zeros((size, size)), np.zeros((size, size)), np.zeros((size, 1))

    def node_stamp(M, a, b, value):  # value * (v_a - v_b) leaving a, entering b
        for i, si in ((a, 1), (b, -1)):
            for j, sj in ((a, 1), (b, -1)):
                if i and j:
                    M[i - 1, j - 1] += si * sj * value

    def current(k, a, b):  # unknown current x_k from a to b: KCL rows are "0 = -(current leaving)"
        if a:
            A[a - 1, k] -= 1
        if b:
            A[b - 1, k] += 1

    def voltage(row, a, b, scale=1.0):  # scale * (v_a - v_b) in an equation row
        if a:
            A[row, a - 1] += scale
        if b:
            A[row, b - 1] -= scale

    for br in circuit.branches:
        if br.kind == "R":
            node_stamp(A, br.a, br.b, -1.0 / br.value)
        elif br.kind == "C":
            node_stamp(E, br.a, br.b, br.value)
        else:
            k = column[br.name]
            current(k, br.a, br.b)
            E[k, k] = br.value  # L di/dt = v_a - v_b
            voltage(k, br.a, br.b)
    if circuit.source:
        s = circuit.source
        k = column[s.name]
        current(k, s.m, s.p)
        voltage(k, s.p, s.m)  # 0 = v_p - v_m + R_s i - U
        A[k, k] = s.series_r or 0.0
        B[k, 0] = -1.0
    for tp in circuit.twoports:
        k1, k2 = column[f"{tp.name}.1"], column[f"{tp.name}.2"]
        current(k1, tp.a, tp.b)
        current(k2, tp.d, tp.c)
        if tp.kind == "TF":  # v1 = n v2, i2 = n i1
            voltage(k1, tp.a, tp.b)
            voltage(k1, tp.c, tp.d, -tp.ratio)
            A[k2, k2], A[k2, k1] = 1.0, -tp.ratio
        else:  # v1 = r i2, v2 = r i1
            voltage(k1, tp.a, tp.b)
            A[k1, k2] = -tp.ratio
            voltage(k2, tp.c, tp.d)
            A[k2, k1] = -tp.ratio
    return MNA(E, A, B, column)


def _regular(circuit: Circuit) -> bool:
    """det(sE − A) is not identically zero (the circuit is well posed)."""
    system = mna(circuit)
    return all(np.linalg.matrix_rank(s * system.E - system.A) == len(system.E) for s in (0.37 + 1.3j, -2.1 + 0.4j))


def mna_eigenvalues(system: MNA) -> np.ndarray:
    alpha, beta = scipy.linalg.eig(system.A, system.E, right=False, homogeneous_eigvals=True)
    scale = np.maximum(np.abs(alpha), np.abs(beta))
    finite = np.abs(beta) > 1e-10 * scale
    values = alpha[finite] / beta[finite]
    return values[np.abs(values) < INFINITE]


def expected_order(circuit: Circuit) -> int:
    """n_L + n_C − #(loops of capacitors and the ideal source) − #(cutsets of inductors only)."""
    def rank(branches):
        if not branches:
            return 0
        M = np.zeros((circuit.nodes, len(branches)))
        for j, (a, b) in enumerate(branches):
            if a:
                M[a - 1, j] += 1
            if b:
                M[b - 1, j] -= 1
        return np.linalg.matrix_rank(M)

    ends = {kind: [(br.a, br.b) for br in circuit.branches if br.kind == kind] for kind in "RLC"}
    capacitive = list(ends["C"])
    others = ends["R"] + ends["C"]
    if circuit.source:
        pair = (circuit.source.m, circuit.source.p)
        others.append(pair)
        if not circuit.source.series_r:
            capacitive.append(pair)
    c_loops = len(capacitive) - rank(capacitive)
    l_cutsets = circuit.nodes - rank(others)
    return len(ends["L"]) + len(ends["C"]) - c_loops - l_cutsets


# -- the bond graph -----------------------------------------------------------------------------------
def bond_graph(circuit: Circuit) -> BondGraph:
    g = BondGraph(name="mna")
    for k in range(1, circuit.nodes + 1):
        g.add(Zero(f"n{k}"))

    def node(k):
        return f"n{k}" if k else None

    def series(junction: str, a: int, b: int):  # current from a to b through the 1-junction
        g.add(One(junction))
        if a:
            g.connect(node(a), junction)
        if b:
            g.connect(junction, node(b))

    for br in circuit.branches:
        element = {"R": lambda: R(br.name, resistance=br.value),
                   "L": lambda: I(br.name, inertia=br.value),
                   "C": lambda: C(br.name, compliance=br.value)}[br.kind]()
        g.add(element)
        if br.name in circuit.ground_direct:
            if br.a:
                g.connect(node(br.a), br.name)
            else:  # current from ground to b: the element's bond points out of n_b ... reversed
                g.connect(node(br.b), br.name)
            continue
        series(f"j_{br.name}", br.a, br.b)
        g.connect(f"j_{br.name}", br.name)
    if circuit.source:
        s = circuit.source
        g.add(Se(s.name, s.value))
        series(f"j_{s.name}", s.m, s.p)
        g.connect(s.name, f"j_{s.name}")
        if s.series_r:
            g.add(R(f"R_{s.name}", resistance=s.series_r))
            g.connect(f"j_{s.name}", f"R_{s.name}")
    for tp in circuit.twoports:
        g.add((TF if tp.kind == "TF" else GY)(tp.name, tp.ratio))
        series(f"j_{tp.name}_1", tp.a, tp.b)
        g.connect(f"j_{tp.name}_1", tp.name)
        series(f"j_{tp.name}_2", tp.d, tp.c)
        g.connect(tp.name, f"j_{tp.name}_2")
    return g


def branch_sign(circuit: Circuit, br: Branch) -> int:
    """+1 where the bond graph element sees (v_a − v_b, i from a to b), −1 where it sees the reverse."""
    return -1 if br.name in circuit.ground_direct and br.a == 0 else 1


# -- comparison --------------------------------------------------------------------------------------
def assert_same_spectrum(actual: np.ndarray, expected: np.ndarray, label: str) -> None:
    actual, expected = np.asarray(actual, dtype=complex), np.asarray(expected, dtype=complex)
    assert len(actual) == len(expected), f"{label}: {len(actual)} eigenvalues vs MNA {len(expected)}\n" \
        f"powerbond {np.sort_complex(actual)}\nMNA {np.sort_complex(expected)}"
    if not len(actual):
        return
    cost = np.abs(actual[:, None] - expected[None, :])
    rows, cols = linear_sum_assignment(cost)
    scale = max(1.0, float(np.max(np.abs(expected))))
    bad = [(actual[r], expected[c]) for r, c in zip(rows, cols)
           if abs(actual[r] - expected[c]) > RTOL * abs(expected[c]) + ATOL * scale]
    assert not bad, f"{label}: mismatched eigenvalues (powerbond, MNA): {bad}\n" \
        f"powerbond {np.sort_complex(actual)}\nMNA {np.sort_complex(expected)}"


def check_spectrum(circuit: Circuit, *, count: bool = True):
    model = Model(bond_graph(circuit))
    linear = model.linearize()
    system = mna(circuit)
    expected = mna_eigenvalues(system)
    label = circuit.describe()
    assert len(linear.states) == len(expected), f"{label}: {len(linear.states)} states {linear.states}, " \
        f"MNA has {len(expected)} finite eigenvalues; dependent {model.equations().dependent}"
    storage = sum(1 for br in circuit.branches if br.kind in "LC")
    assert len(linear.states) + len(model.equations().dependent) == storage
    if count and not circuit.twoports:
        assert len(linear.states) == expected_order(circuit), label
    assert_same_spectrum(linear.eigenvalues(), expected, label)
    return model, linear, system


def mna_response(circuit: Circuit, system: MNA, s: complex) -> dict[str, complex]:
    """Every one-port element's effort and flow per unit source voltage, at the complex frequency s."""
    if s == 0:
        x = np.linalg.solve(-system.A, system.B[:, 0])
    else:
        x = np.linalg.solve(s * system.E - system.A, system.B[:, 0])

    def v(k):
        return x[k - 1] if k else 0.0

    out = {}
    for br in circuit.branches:
        sign = branch_sign(circuit, br)
        e = v(br.a) - v(br.b)
        f = {"R": e / br.value, "C": s * br.value * e, "L": x[system.column[br.name]] if br.kind == "L" else 0}[br.kind]
        out[f"{br.name}.e"], out[f"{br.name}.f"] = sign * e, sign * f
    src = circuit.source
    i = x[system.column[src.name]]
    out[f"{src.name}.e"], out[f"{src.name}.f"] = 1.0, i
    if src.series_r:
        out[f"R_{src.name}.e"], out[f"R_{src.name}.f"] = src.series_r * i, i
    return out


def powerbond_response(linear, s: complex) -> dict[str, complex]:
    n = len(linear.states)
    (column,) = [k for k, name in enumerate(linear.inputs) if name == "src"]
    if s == 0:
        x = np.linalg.solve(-linear.A, linear.B[:, column])
    else:
        x = np.linalg.solve(s * np.eye(n) - linear.A, linear.B[:, column])
    y = linear.C @ x + linear.D[:, column]
    return dict(zip(linear.outputs, y))


def assert_same_response(circuit: Circuit, linear, system: MNA, s: complex) -> None:
    got, want = powerbond_response(linear, s), mna_response(circuit, system, s)
    scale = max(1.0, max(abs(w) for w in want.values()))
    bad = {name: (got[name], w) for name, w in want.items() if abs(got[name] - w) > 1e-7 * scale}
    assert not bad, f"{circuit.describe()} at s={s}: (powerbond, MNA) {bad}"


# -- the MNA itself, and powerbond, against closed forms ------------------------------------------------
def test_closed_form_rlc():
    """C from node 1 to ground, R from 1 to 2, L from 2 to ground: L·C·λ² + R·C·λ + 1 = 0."""
    c, r, l = 0.4, 2.0, 0.3
    circuit = circuit_of(2, [("C", 1, 0, c), ("R", 1, 2, r), ("L", 2, 0, l)])
    expected = np.roots([l * c, r * c, 1.0])
    assert_same_spectrum(mna_eigenvalues(mna(circuit)), expected, "MNA")
    _, linear, _ = check_spectrum(circuit)
    assert_same_spectrum(linear.eigenvalues(), expected, "powerbond")


@pytest.mark.parametrize("n", [2.5, -0.7])
def test_closed_form_transformer(n):
    """C on the primary, R on the secondary: the R appears as n²·R, λ = −1/(n²·R·C)."""
    c, r = 0.4, 3.0
    circuit = circuit_of(2, [("C", 1, 0, c), ("R", 2, 0, r)], twoports=[TwoPort("TF", "TF1", 1, 0, 2, 0, n)])
    assert_same_spectrum(mna_eigenvalues(mna(circuit)), [-1 / (n * n * r * c)], "MNA")
    check_spectrum(circuit)


def test_closed_form_gyrator():
    """R on the primary, C on the secondary: the C appears as an inductance r²·C, λ = −R/(r²·C)."""
    c, r, ratio = 0.4, 3.0, 1.7
    circuit = circuit_of(2, [("R", 1, 0, r), ("C", 2, 0, c)], twoports=[TwoPort("GY", "GY1", 1, 0, 2, 0, ratio)])
    assert_same_spectrum(mna_eigenvalues(mna(circuit)), [-r / (ratio**2 * c)], "MNA")
    check_spectrum(circuit)


def test_closed_form_divider_dc():
    """src (1 V, ground → 1), R1 from 1 to 2, R2 ‖ C from 2 to ground, L from 1 to 2 ... at DC the L
    shorts R1: v2 = 1, the source current 1/R2."""
    circuit = circuit_of(2, [("R", 1, 2, 2.0), ("R", 2, 0, 5.0), ("C", 2, 0, 0.3), ("L", 1, 2, 0.4)],
                         source=Source("src", 0, 1, 1.0))
    system = mna(circuit)
    response = mna_response(circuit, system, 0)
    assert response["src.f"] == pytest.approx(1 / 5.0) and response["C1.e"] == pytest.approx(1.0)
    check_transfer(circuit)


# -- random circuits ----------------------------------------------------------------------------------
PLAIN_SEEDS = list(range(30)) + list(range(420, 450))
TWOPORT_SEEDS = list(range(100, 110)) + list(range(300, 328)) + list(range(329, 336))

# Known limitation (docs/conventions.md §3.2): a dependent storage element whose imposed variable
# depends on another dependent element's output (here through a gyrator and a capacitor loop) is
# refused with a message naming it, rather than differentiated twice.
LIMITATION = "derivative causality chained through another dependent element (not supported)"


@pytest.mark.xfail(strict=True, raises=ModelError, reason=LIMITATION)
@pytest.mark.parametrize("seed, twoports", [(328, True), (513, False)])
def test_chained_derivative_causality_is_refused_clearly(seed, twoports):
    check_spectrum(random_circuit(seed, twoports=twoports, source=seed % 2 == 0))


@pytest.mark.parametrize("seed", PLAIN_SEEDS)
def test_random_rlc_spectrum(seed):
    check_spectrum(random_circuit(seed, source=seed % 3 == 0))


@pytest.mark.parametrize("seed", TWOPORT_SEEDS)
def test_random_twoport_spectrum(seed):
    circuit = random_circuit(seed, twoports=True, source=seed % 2 == 0)
    assert circuit.twoports
    check_spectrum(circuit)


FREQUENCIES = (0, 0.7j, 3.1j, 1 - 2j)


def check_transfer(circuit: Circuit, frequencies=FREQUENCIES) -> None:
    """DC gain (−C·A⁻¹·B + D) and H(s) = C(sI − A)⁻¹B + D of every element's e and f against MNA."""
    _, linear, system = check_spectrum(circuit)
    assert np.linalg.cond(linear.A) < 1e10 and np.linalg.cond(system.A) < 1e10, "no DC operating point"
    for s in frequencies:
        assert_same_response(circuit, linear, system, s)


# random driven circuits with an invertible A (no capacitor-only cutset, no inductor-only loop)
# (seed, with two-ports); 208 and 301 have a dependent storage element whose rate the source does not reach
@pytest.mark.parametrize("seed, twoports", [(208, False), (212, False), (217, False), (221, False),
                                            (301, True), (313, True), (314, True), (317, True)])
def test_random_transfer(seed, twoports):
    check_transfer(random_circuit(seed, source=True, twoports=twoports))


def test_random_transfer_dependent_capacitor():
    # C1 across the ideal source is dependent too; its flow c1·dU/dt is improper (no D can hold it), so
    # DC only
    check_transfer(random_circuit(207, source=True), frequencies=(0,))


def test_random_transfer_dependent_twoport():
    check_transfer(random_circuit(309, source=True, twoports=True))


# -- named cases ----------------------------------------------------------------------------------------
def circuit_of(nodes: int, branches, *, source=None, twoports=(), direct=()) -> Circuit:
    circuit = Circuit(nodes, source=source, twoports=list(twoports), ground_direct=frozenset(direct))
    for kind, a, b, value in branches:
        circuit.add(kind, a, b, value)
    return circuit


NAMED = {
    # three capacitors in a triangle of ungrounded nodes, each node loaded by a resistor: one C dependent
    "capacitor_loop": circuit_of(3, [("C", 1, 2, 0.5), ("C", 2, 3, 0.3), ("C", 3, 1, 0.2),
                                     ("R", 1, 0, 2.0), ("R", 2, 0, 3.0), ("R", 3, 0, 5.0), ("L", 1, 3, 0.7)]),
    # the same triangle closed through ground
    "capacitor_loop_grounded": circuit_of(2, [("C", 1, 2, 0.5), ("C", 2, 0, 0.3), ("C", 0, 1, 0.2),
                                              ("R", 1, 0, 2.0), ("R", 2, 0, 3.0), ("L", 1, 2, 0.7)],
                                          direct=("R1",)),
    # L1 and L2 in series, nothing else at their middle node 2: one I dependent
    "inductor_cutset": circuit_of(3, [("C", 1, 0, 0.4), ("R", 1, 0, 2.0), ("L", 1, 2, 0.3), ("L", 2, 3, 0.7),
                                      ("R", 3, 0, 4.0), ("C", 3, 0, 0.25)], direct=("C1", "R2")),
    # the subnetwork {2, 3} (two resistors in parallel) hangs on L1 and L2 only: a cutset of two inductors
    # that is not a series chain
    "inductor_cutset_mesh": circuit_of(3, [("C", 1, 0, 0.4), ("R", 1, 0, 2.0), ("L", 1, 2, 0.3), ("R", 2, 3, 1.5),
                                           ("R", 3, 2, 2.5), ("L", 3, 0, 0.7)]),
    # Wheatstone bridge R1..R5 fed through L1 from the capacitor C1: an algebraic loop
    "resistor_bridge": circuit_of(4, [("C", 4, 0, 0.5), ("L", 4, 1, 0.2), ("R", 1, 2, 1.0), ("R", 1, 3, 2.0),
                                      ("R", 2, 0, 3.0), ("R", 3, 0, 4.0), ("R", 2, 3, 5.0)]),
    # two capacitors in parallel from node 1 to ground: one dependent
    "capacitor_parallel": circuit_of(2, [("C", 1, 0, 0.4), ("C", 1, 0, 0.15), ("R", 1, 0, 2.0), ("L", 1, 2, 0.3),
                                         ("R", 2, 0, 4.0)], direct=("C2",)),
    # two capacitors in parallel between two ungrounded nodes
    "capacitor_parallel_floating": circuit_of(2, [("C", 1, 2, 0.4), ("C", 1, 2, 0.15), ("R", 1, 0, 2.0),
                                                  ("R", 2, 0, 4.0), ("L", 1, 0, 0.3)]),
    # a primary inductor in series with a TF whose secondary has an inductor in series: one I dependent
    "transformer_dependent": circuit_of(4, [("L", 3, 1, 0.2), ("L", 2, 4, 0.9), ("R", 4, 0, 3.0)],
                                        source=Source("src", 0, 3, 1.0, 1.5),
                                        twoports=[TwoPort("TF", "TF1", 1, 0, 2, 0, 2.5)]),
    # a driven RC primary coupled by a TF (negative ratio: a sign error shows) to an L–(R ‖ C) secondary
    "transformer_coupled": circuit_of(3, [("C", 1, 0, 0.6), ("L", 2, 3, 0.45), ("R", 3, 0, 2.5), ("C", 3, 0, 0.2)],
                                      source=Source("src", 0, 1, 1.0, 1.3),
                                      twoports=[TwoPort("TF", "TF1", 1, 0, 2, 0, -1.6)]),
    # an armature (R, L) driving a gyrator whose other side is an inertia (C) with friction (R): dc motor
    "gyrator_motor": circuit_of(3, [("R", 1, 2, 1.2), ("L", 2, 0, 0.05), ("C", 3, 0, 0.4), ("R", 3, 0, 8.0)],
                                source=Source("src", 0, 1, 1.0),
                                twoports=[TwoPort("GY", "GY1", 2, 0, 3, 0, 0.8)], direct=("C1",)),
}

EXPECTED_STATES = {"capacitor_loop": 3, "capacitor_loop_grounded": 3, "inductor_cutset": 3,
                   "inductor_cutset_mesh": 2, "resistor_bridge": 2, "capacitor_parallel": 2,
                   "capacitor_parallel_floating": 2, "transformer_dependent": 1, "gyrator_motor": 2,
                   "transformer_coupled": 3}


@pytest.mark.parametrize("name", list(NAMED))
def test_named_spectrum(name):
    circuit = NAMED[name]
    model, linear, _ = check_spectrum(circuit)
    assert len(linear.states) == EXPECTED_STATES[name]
    equations = model.equations()
    if name in ("capacitor_loop", "capacitor_loop_grounded", "capacitor_parallel", "capacitor_parallel_floating"):
        assert len(equations.dependent) == 1 and equations.dependent[0].startswith("C")
    if name in ("inductor_cutset", "inductor_cutset_mesh", "transformer_dependent"):
        assert len(equations.dependent) == 1 and equations.dependent[0].startswith("L")
    if name == "resistor_bridge":
        assert equations.loops and not equations.dependent


@pytest.mark.parametrize("name", [
    "gyrator_motor",
    "transformer_coupled",
    "transformer_dependent",
])
def test_named_transfer(name):
    check_transfer(NAMED[name])


# -- regressions: minimal cases of bugs this comparison found (all fixed) --------------------------------------------------------------
def _graph(elements, bonds) -> BondGraph:
    return BondGraph.from_parts("repro", elements, bonds)


def test_repro_floating_parallel_capacitors():
    """Ca ∥ Cb between two ungrounded nodes n1, n2, each loaded by a resistor to ground.

    One state, Cb dependent, λ = −1/((Ra + Rb)(ca + cb)). powerbond gives both C integral causality
    (the parallel pair is only seen once n1 or n2 has an effort, which comes later from a resistor),
    needs an arbitrary bond choice, and builds a one-unknown loop with a zero Jacobian.
    """
    ca, cb, ra, rb = 0.4, 0.15, 2.0, 4.0
    g = _graph([Zero("n1"), Zero("n2"), One("ja"), One("jb"), C("Ca", compliance=ca), C("Cb", compliance=cb),
                R("Ra", resistance=ra), R("Rb", resistance=rb)],
               [("n1", "ja"), ("ja", "n2"), ("ja", "Ca"), ("n1", "jb"), ("jb", "n2"), ("jb", "Cb"),
                ("n1", "Ra"), ("n2", "Rb")])
    model = Model(g)
    linear = model.linearize()
    assert model.equations().dependent == ("Cb",)
    np.testing.assert_allclose(linear.eigenvalues(), [-1 / ((ra + rb) * (ca + cb))], rtol=1e-9)


def _complete_resistor_graph(nodes: int) -> Circuit:
    """Resistors between every pair of ``nodes`` nodes (ground included), L1–L2 in series through an
    extra node (L2 dependent: an inductor cutset) and C1 on node 2."""
    circuit = Circuit(nodes)
    pairs = [(a, b) for a in range(nodes) for b in range(a + 1, nodes)]
    for (a, b), value in zip(pairs, np.linspace(1.0, 3.0, len(pairs))):
        circuit.add("R", a, b, float(value))
    circuit.add("L", 1, nodes, 0.3)
    circuit.add("L", nodes, 0, 0.5)
    circuit.add("C", 2, 0, 0.4)
    return circuit


@pytest.mark.parametrize("nodes", [5, 6])
def test_dependent_storage_next_to_a_resistor_loop(nodes):
    """5 nodes: a 3-unknown loop, solved symbolically; 6 nodes: a 4-unknown numeric block whose unknowns
    the dependent L2's rate uses (once a bug: L2's steps came before the block and the C did not compile)."""
    model, _, _ = check_spectrum(_complete_resistor_graph(nodes))
    assert model.equations().dependent == ("L2",)


def test_repro_dependent_capacitor_input_matrix():
    """Se –(1: R)– 0: Ca ∥ Cb. q̇a = ca/(ca + cb)·(U − qa/ca)/R: A = −1/(R(ca + cb)), B = ca/(R(ca + cb)).

    powerbond's state equation is −0.25·Ca.q + src.e/2 − 0.375: right at src.e = 1, but the source's
    value is substituted as a constant in the dependent Cb's flow, so ∂/∂src.e (B) is wrong.
    """
    ca, cb, r = 0.5, 1.5, 2.0
    g = _graph([Se("src", 1.0), One("j"), R("R1", resistance=r), Zero("n"), C("Ca", compliance=ca),
                C("Cb", compliance=cb)],
               [("src", "j"), ("j", "R1"), ("j", "n"), ("n", "Ca"), ("n", "Cb")])
    linear = Model(g).linearize()
    np.testing.assert_allclose(linear.A, [[-1 / (r * (ca + cb))]], rtol=1e-12)
    np.testing.assert_allclose(linear.B, [[ca / (r * (ca + cb))]], rtol=1e-12)
