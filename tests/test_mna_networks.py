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
        count = sum(1 for br in self.branches if br.kind == kind) + 1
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
                low, high = (0.5, 2.0) if kind == "TF" else (0.5, 5.0)
                ratio = _log_uniform(rng, low, high) * (1 if rng.random() < 0.8 else -1)
                circuit.twoports.append(TwoPort(kind, f"{kind}1", a, b, c, d, ratio))
    if source:
        m, p = _pair(rng, circuit.nodes)
        series = _value(rng, "R") if rng.random() < 0.5 else None
        circuit.source = Source("src", m, p, 1.0, series)
    # a node with a single connection would be a dangling branch (and a 0-junction of one bond)
    for node in range(1, circuit.nodes + 1):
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
        f"MNA has {len(expected)} finite eigenvalues; dependent {model.equations.dependent}"
    storage = sum(1 for br in circuit.branches if br.kind in "LC")
    assert len(linear.states) + len(model.equations.dependent) == storage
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


# -- random circuits ----------------------------------------------------------------------------------
PLAIN_SEEDS = list(range(30))
TWOPORT_SEEDS = list(range(100, 110))


@pytest.mark.parametrize("seed", PLAIN_SEEDS)
def test_random_rlc_spectrum(seed):
    check_spectrum(random_circuit(seed, source=seed % 3 == 0))


@pytest.mark.parametrize("seed", TWOPORT_SEEDS)
def test_random_twoport_spectrum(seed):
    circuit = random_circuit(seed, twoports=True, source=seed % 2 == 0)
    assert circuit.twoports
    check_spectrum(circuit)
