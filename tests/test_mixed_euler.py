"""Seed 002's mixed Euler (docs/conventions.md §8) against hand calculations: the stiff states
semi-implicit, the rest explicit, the split chosen from the Jacobian against the step."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from powerbond.codegen import compile_program
from powerbond.equations.program import Program
from powerbond.simulation.integrate import integrate

t = sp.Symbol("t")


@pytest.fixture(autouse=True)
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("POWERBOND_CACHE_DIR", str(tmp_path / "cache"))


def linear(matrix, key, backend):
    """x' = M x with the exact Jacobian M."""
    n = len(matrix)
    xs = sp.symbols(f"x0:{n}")
    derivatives = tuple(sum(sp.Float(matrix[i][j]) * xs[j] for j in range(n)) for i in range(n))
    jacobian = tuple((i, j, sp.Float(matrix[i][j])) for i in range(n) for j in range(n) if matrix[i][j])
    prog = Program(time=t, states=xs, parameters=(), steps=(), derivatives=derivatives, outputs=(), jacobian=jacobian)
    return compile_program(prog, key=key, backend=backend)


@pytest.mark.parametrize("backend", ["c", "python"])
def test_the_stiff_state_implicit_the_slow_one_explicit(backend):
    """x1' = -1000 x1 (h |J| = 10: stiff), x2' = -x2 (h |J| = 0.01: explicit): after n steps of h,
    x1 = (1 + 1000 h)^-n and x2 = (1 - h)^n (the semi-implicit Euler would give (1 + h)^-n)."""
    system = linear([[-1000.0, 0.0], [0.0, -1.0]], "mixed-split", backend)
    h, n = 0.01, 50
    run = integrate(system, x0=[1.0, 1.0], params=[], t_end=n * h, method="mixed", dt=h, output_dt=n * h)
    assert run.success
    assert run.x[-1, 0] == pytest.approx((1 + 1000 * h) ** -n, rel=1e-12)
    assert run.x[-1, 1] == pytest.approx((1 - h) ** n, rel=1e-12)
    semi = integrate(system, x0=[1.0, 1.0], params=[], t_end=n * h, method="euler-si", dt=h, output_dt=n * h)
    assert semi.x[-1, 1] == pytest.approx((1 + h) ** -n, rel=1e-12)


@pytest.mark.parametrize("backend", ["c", "python"])
def test_a_fast_oscillation_goes_implicit(backend):
    """x' = w y, y' = -w x with w h = 0.1 (>= 1/20): both states semi-implicit, the amplitude falls
    by (1 + w^2 h^2)^-1/2 a step; with w h = 0.02 both explicit, it grows by (1 + w^2 h^2)^1/2."""
    h, n = 0.01, 40
    for w, factor in ((10.0, (1 + 0.01) ** -0.5), (2.0, (1 + 0.0004) ** 0.5)):
        system = linear([[0.0, w], [-w, 0.0]], f"mixed-osc-{w:g}", backend)
        run = integrate(system, x0=[1.0, 0.0], params=[], t_end=n * h, method="mixed", dt=h, output_dt=n * h)
        assert run.success
        assert math.hypot(*run.x[-1]) == pytest.approx(factor**n, rel=1e-12)


def test_backends_agree():
    runs = [integrate(linear([[-1000.0, 5.0], [2.0, -1.0]], "mixed-agree", be), x0=[1.0, 1.0], params=[],
                      t_end=1.0, method="mixed", dt=0.01, output_dt=0.1) for be in ("c", "python")]
    np.testing.assert_allclose(runs[0].x, runs[1].x, rtol=0, atol=1e-15)


TWO_RC = """name: two_rc
parameters: {R1: 1.0, C1: 1.0e-3, R2: 1.0, C2: 1.0}
elements:
  fast: {type: '1'}
  r1: {type: R, resistance: R1}
  c1: {type: C, compliance: C1, q0: 1.0e-3}
  slow: {type: '1'}
  r2: {type: R, resistance: R2}
  c2: {type: C, compliance: C2, q0: 1.0}
bonds: [[fast, r1], [fast, c1], [slow, r2], [slow, c2]]
simulation: {t_end: 0.5, method: mixed, dt: 0.01, output_dt: 0.5, stiff: [c2.q]}
"""


@pytest.mark.parametrize("backend", ["c", "python"])
def test_states_the_model_names_stiff_go_implicit(tmp_path, backend):
    """Two RC discharges, q' = -q / (R C): the fast one (h / RC = 10) chosen stiff by the rule, the
    slow one (h / RC = 0.01) because the file names it: after n steps both are (1 + h / RC)^-n of their
    start (explicit Euler would give the slow one (1 - h)^n)."""
    import powerbond

    path = tmp_path / "two_rc.yaml"
    path.write_text(TWO_RC)
    result = powerbond.load(path).simulate(backend=backend)
    assert result["c1.q"][-1] == pytest.approx(1e-3 * 11.0 ** -50, rel=1e-12)
    assert result["c2.q"][-1] == pytest.approx(1.01 ** -50, rel=1e-12)
    plain = tmp_path / "plain.yaml"
    plain.write_text(TWO_RC.replace(", stiff: [c2.q]", ""))
    assert powerbond.load(plain).simulate(backend=backend)["c2.q"][-1] == pytest.approx(0.99 ** 50, rel=1e-12)


def test_an_unknown_stiff_state_is_named(tmp_path):
    from click.testing import CliRunner

    from powerbond.cli import main

    path = tmp_path / "bad.yaml"
    path.write_text(TWO_RC.replace("stiff: [c2.q]", "stiff: [c3.q]"))
    outcome = CliRunner().invoke(main, ["simulate", str(path)])
    assert outcome.exit_code == 2 and "Traceback" not in outcome.output
    assert "simulation setting 'stiff': no such state: c3.q (states: c1.q, c2.q)" in outcome.output
