"""The exact Jacobian through implicit blocks (equations/jacobian.py: the implicit function theorem)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.optimize import brentq

import powerbond
from powerbond.codegen import compile_program
from powerbond.codegen.layout import build_layout
from powerbond.equations.jacobian import forward_jacobian
from powerbond.equations.program import Assign, BlockSensitivity, ImplicitBlock, Program

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("POWERBOND_CACHE_DIR", str(tmp_path / "cache"))


def cubic_spring_program() -> Program:
    """x' = -u - y, y' = w x with u + u^3 = k x: J = [[-k / (1 + 3 u^2), -1], [w, 0]] by hand."""
    t, x, y, k, w, s, u = sp.symbols("t x y k w s u", real=True)
    block = ImplicitBlock(unknowns=(u,), inner=(), residuals=(u + u**3 - s,), jacobian=((1 + 3 * u**2,),),
                          label="cubic spring")
    steps = [Assign(s, k * x), block]
    derivatives = [-u - y, w * x]
    jacobian_steps, entries = forward_jacobian(steps, derivatives, [x, y])
    assert any(isinstance(step, BlockSensitivity) for step in jacobian_steps)
    return Program(time=t, states=(x, y), parameters=(k, w), steps=tuple(steps), derivatives=tuple(derivatives),
                   outputs=(u,), jacobian_steps=tuple(jacobian_steps), jacobian=tuple(entries))


@pytest.mark.parametrize("backend", ["c", "python"])
def test_a_blocks_unknown_has_the_slope_of_the_implicit_function(cache, backend):
    system = compile_program(cubic_spring_program(), key="cubic-ift", backend=backend)
    assert system.exact_jacobian
    for x in (0.7, -2.5, 1e-3):
        u = brentq(lambda v: v + v**3 - 1.8 * x, -10, 10, xtol=1e-15)
        want = [[-1.8 / (1 + 3 * u**2), -1.0], [0.4, 0.0]]
        np.testing.assert_allclose(system.jacobian(0.0, [x, 0.2], [1.8, 0.4]), want, rtol=1e-12, atol=1e-15)


def central_differences(system, x, p) -> np.ndarray:
    """∂f/∂x column by column, each state moved by ±1e-6 of its size (this test's own)."""
    jacobian = np.zeros((len(x), len(x)))
    for j in range(len(x)):
        h = 1e-6 * max(abs(x[j]), 1.0)
        up, down = np.array(x, dtype=float), np.array(x, dtype=float)
        up[j] += h
        down[j] -= h
        jacobian[:, j] = (system.rhs(0.0, up, p) - system.rhs(0.0, down, p)) / (2 * h)
    return jacobian


def test_the_planetary_gearboxs_hold_block_jacobian_equals_central_differences_whatever_is_held(cache):
    """The four-speed planetary (five clutches and bands, the converter's lock-up: one 6-unknown block
    of holds) at a state off rest, with each clutch stuck and slipping in turn."""
    model = powerbond.load(EXAMPLES / "planetary_upshift.yaml")
    system = model.compiled()
    assert system.exact_jacobian and system.block_labels
    values = model.parameter_values()
    p = model.runtime_parameters(system, values)
    rng = np.random.default_rng(7)
    x = model.initial_state(system.state_names, values) + rng.normal(0.0, 0.3, system.n_states)
    stuck = [i for i, name in enumerate(system.parameter_names) if name.endswith(".stuck")]
    assert len(stuck) >= 5
    for held in [[], *([i] for i in stuck), stuck[:2]]:
        q = np.array(p)
        q[stuck] = 0.0
        q[held] = 1.0
        exact, numeric = system.jacobian(0.0, x, q), central_differences(system, x, q)
        scale = np.abs(numeric).max(axis=1, keepdims=True) + 1e-12   # each row by its largest entry
        np.testing.assert_allclose(exact / scale, numeric / scale, atol=1e-6)


def two_block_program() -> Program:
    """Two linear blocks, k u1 + u2 = x, u1 - u2 = y (J = [[k, 1], [1, -1]]: a parameter alone) and
    x w1 + w2 = 1, w1 - w2 = y (J = [[x, 1], [1, -1]]: a state), x' = u1 + w1, y' = u2 + w2: with the
    LU a linear block keeps (runtime.c pb_newton_linear: a key, k, and a Jacobian compared bit for
    bit, x) the solutions follow k and x, and each block's kept LU and warm start stay its own. A stale
    LU would not show in the numbers (the linear Newton's check hands it to the damped Newton), so the
    compiled backend's kept Jacobians and key are read back from its work buffer too."""
    t, x, y, k, u1, u2, w1, w2 = sp.symbols("t x y k u1 u2 w1 w2", real=True)
    one = sp.Integer(1)
    keyed = ImplicitBlock(unknowns=(u1, u2), inner=(), residuals=(k * u1 + u2 - x, u1 - u2 - y),
                          jacobian=((k, one), (one, -one)), label="keyed")
    compared = ImplicitBlock(unknowns=(w1, w2), inner=(), residuals=(x * w1 + w2 - 1, w1 - w2 - y),
                             jacobian=((x, one), (one, -one)), label="compared")
    assert keyed.is_linear() and compared.is_linear()
    steps = [keyed, compared]
    derivatives = [u1 + w1, u2 + w2]
    jacobian_steps, entries = forward_jacobian(steps, derivatives, [x, y])
    return Program(time=t, states=(x, y), parameters=(k,), steps=tuple(steps), derivatives=tuple(derivatives),
                   outputs=(u1, u2, w1, w2), jacobian_steps=tuple(jacobian_steps), jacobian=tuple(entries))


@pytest.mark.parametrize("backend", ["c", "python"])
def test_a_linear_blocks_kept_lu_follows_its_parameters_and_states(cache, backend):
    system = compile_program(two_block_program(), key="two-blocks", backend=backend)
    for x, y, k in [(1.0, 2.0, 3.0), (1.0, 2.0, 3.0), (1.0, 2.0, -2.0), (0.3, 2.0, -2.0), (0.3, 2.0, 3.0),
                    (1.0, 2.0, 3.0)]:
        u = np.linalg.solve([[k, 1.0], [1.0, -1.0]], [x, y])
        w = np.linalg.solve([[x, 1.0], [1.0, -1.0]], [1.0, y])
        np.testing.assert_allclose(system.rhs(0.0, [x, y], [k]), u + w, rtol=1e-13)
        if backend == "c":  # layout.py: flag, the Jacobian factored, its LU, pivots, keys
            keyed, compared = build_layout(two_block_program()).blocks
            work = system._work
            assert keyed.keys == (0,) and compared.keys is None
            assert list(work[keyed.cache:keyed.cache + 5]) == [1.0, k, 1.0, 1.0, -1.0]
            assert work[keyed.cache + 1 + 8 + 2] == k
            assert list(work[compared.cache:compared.cache + 5]) == [1.0, x, 1.0, 1.0, -1.0]
