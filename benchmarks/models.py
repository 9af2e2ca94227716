"""The benchmark models: the half car of ``examples/half_car.yaml`` and a chain of N mass–spring–damper cells, built with powerbond's Python API.

Cell ``i`` (1-based) is a 1-junction ``v{i}`` (the velocity of mass ``i``) carrying the mass
``mass{i}`` (I, inertia ``m``) and the damper ``damper{i}`` (R, resistance ``c``, to ground). A
0-junction ``s{i}`` between masses ``i`` and ``i + 1`` carries the spring ``spring{i}`` (C,
stiffness ``k``); the last spring ``spring{N}`` sits between the last mass and ground, i.e. on
the last 1-junction directly. A force source ``force`` (Se, ``F0*sin(w*t)``) drives mass 1.

Equations (used by the hand-written C reference in ``hand_c.py``), with ``v_i = p_i / m``::

    p_i' = k q_{i-1} − k q_i − c v_i (+ F0 sin(w t) for i = 1, no k q_0 term)
    q_i' = v_i − v_{i+1}              (v_{N+1} = 0: the last spring is grounded)

The chain has ``2 N`` states: ``mass{i}.p`` and ``spring{i}.q``.

A model is named by a small JSON-able *spec* so that subprocesses can rebuild it:
``{"kind": "file", "path": "examples/half_car.yaml"}`` or ``{"kind": "chain", "n": 250}``.
"""

from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
HALF_CAR = REPO / "examples" / "half_car.yaml"
#: Parameter order of the hand-written half car in ``hand_rk4.c``.
HALF_CAR_PARAMETERS = ("m", "J", "a", "b", "k_f", "c_f", "k_r", "c_r", "h", "l", "v", "t_r")
#: State order of the hand-written half car (the same names powerbond gives its states).
HALF_CAR_STATES = ("spring_f.q", "spring_r.q", "body.p", "body_J.p")

#: Parameter values of the chain (SI units): mass [kg], stiffness [N/m], damping [N s/m],
#: force amplitude [N] and angular frequency [rad/s].
CHAIN_PARAMETERS = {"m": 1.0, "k": 1000.0, "c": 0.5, "F0": 10.0, "w": 3.0}


def build_chain_graph(n_cells: int):
    """The bond graph of ``n_cells`` mass–spring–damper cells (``2 n_cells`` states)."""
    from powerbond.graph import C, I, One, R, Se, Zero
    from powerbond.graph import BondGraph

    if n_cells < 1:
        raise ValueError(f"a chain needs at least one cell, not {n_cells}")
    graph = BondGraph(name=f"chain{n_cells}")
    for name, value in CHAIN_PARAMETERS.items():
        graph.parameter(name, value)
    graph.add(Se("force", "F0*sin(w*t)"))
    for i in range(1, n_cells + 1):
        graph.add(One(f"v{i}"))
        graph.add(I(f"mass{i}", inertia="m"))
        graph.add(R(f"damper{i}", resistance="c"))
        graph.add(C(f"spring{i}", stiffness="k"))
        graph.connect(f"v{i}", f"mass{i}")
        graph.connect(f"v{i}", f"damper{i}")
        if i < n_cells:
            graph.add(Zero(f"s{i}"))
            graph.connect(f"v{i}", f"s{i}")
            graph.connect(f"s{i}", f"spring{i}")
            graph.connect(f"s{i}", f"v{i + 1}")
        else:
            graph.connect(f"v{i}", f"spring{i}")
    graph.connect("force", "v1")
    return graph


def build_chain_model(n_cells: int):
    """A :class:`powerbond.Model` of the chain (not yet derived or compiled)."""
    from powerbond import Model

    return Model(build_chain_graph(n_cells))


def chain_state_order(n_cells: int) -> list[str]:
    """State names in the order of the hand-written C reference: p_1 … p_N, then q_1 … q_N."""
    return [f"mass{i}.p" for i in range(1, n_cells + 1)] + [f"spring{i}.q" for i in range(1, n_cells + 1)]


def half_car_spec() -> dict:
    return {"kind": "file", "path": str(HALF_CAR)}


def chain_spec(n_cells: int) -> dict:
    return {"kind": "chain", "n": int(n_cells)}


def spec_label(spec: dict) -> str:
    """A short name for tables: ``half car`` or ``chain N=250``."""
    if spec["kind"] == "chain":
        return f"chain N={spec['n']}"
    return Path(spec["path"]).stem.replace("_", " ")


def spec_states(spec: dict) -> int | None:
    """The number of states when known without deriving (chains: 2 N)."""
    return 2 * spec["n"] if spec["kind"] == "chain" else None


def load_model(spec: dict):
    """The :class:`powerbond.Model` a spec names."""
    if spec["kind"] == "chain":
        return build_chain_model(spec["n"])
    if spec["kind"] == "file":
        import powerbond

        return powerbond.load(spec["path"])
    raise ValueError(f"unknown model spec {spec!r}")
