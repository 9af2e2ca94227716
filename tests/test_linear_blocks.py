"""Implicit blocks linear in their unknowns (the frictions' holds): recognised symbolically
(ImplicitBlock.is_linear), solved by Newton's two iterations on one Jacobian (runtime.c
pb_newton_linear, pyruntime._newton_linear), and the result the damped Newton's: the holds of two
clutches in a gear against the lever by hand, the two backends alike."""

import re
from pathlib import Path

import numpy as np
import pytest

import powerbond
from powerbond.codegen.c_source import c_source
from powerbond.codegen.python_backend import python_source
from powerbond.equations.program import ImplicitBlock
from powerbond.modelfile import loads_graph

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
CALL = re.compile(r"pb_newton_linear\(\d+, u, pb_block")   # a block solved so (the runtime defines it anyway)

# a loop whose law no inversion solves: the node voltage from R1 f + V_T tanh(f / I_0) (a limiter)
NONLINEAR_LOOP = """
name: limiter_loop
parameters: {U: 12.0, R1: 10.0, R2: 20.0, L: 0.1}
elements:
  source: {type: Se, effort: U}
  series: {type: '1'}
  r1:     {type: R, effort: "R1*f + 0.5*tanh(f/0.1)"}
  node:   {type: '0'}
  r2:     {type: R, effort: "R2*f + 0.5*tanh(f/0.1)"}
  branch: {type: '1'}
  coil:   {type: I, inertia: L}
bonds:
  - [source, series]
  - [series, r1]
  - [series, node]
  - [node, r2]
  - [node, branch]
  - [branch, coil]
"""


def blocks(model):
    return [step for step in model.equations().program.steps if isinstance(step, ImplicitBlock)]


def test_the_holds_of_a_gear_set_are_a_linear_block_and_a_tanh_loop_is_not():
    planetary = powerbond.load(EXAMPLES / "planetary_engagement.yaml")
    (holds,) = blocks(planetary)
    assert holds.is_linear()
    program = planetary.equations().program
    assert CALL.search(c_source(program)) and "u, ok = _newton_linear(_block" in python_source(program)
    graph, _ = loads_graph(NONLINEAR_LOOP)
    loop = powerbond.Model(graph)
    assert blocks(loop) and not any(block.is_linear() for block in blocks(loop))
    assert not CALL.search(c_source(loop.equations().program))


@pytest.mark.parametrize("backend", ["c", "python"])
def test_the_linear_solve_holds_first_gear_as_the_lever_gives(backend):
    """The park/drive engagement held at the stall (examples/planetary_engagement.yaml): the turbine
    stopped, forward clutch and low/reverse held; the lever of 1st gear (gearbox_planetary.yaml,
    h = 1.889) puts the turbine's stall torque T_t through F and the output's reaction 1 + h times
    it, the difference h T_t on L (the case); every member at rest, so no open pack drags: the
    holds against those by hand."""
    model = powerbond.load(EXAMPLES / "planetary_engagement.yaml")
    result = model.simulate(2.5, method="rk4", dt=1e-3, output_dt=0.05, backend=backend)
    h = 1.889
    stall = 2.0 * 4e-3 * 80.0 ** 2                  # TR(0) c(0) w_i^2 (torque_converter.yaml)
    turbine = np.asarray(result["gearbox.input_speed"])
    assert abs(turbine[-1]) < 1e-6
    assert float(result["gearbox.forward.stuck"][-1]) == float(result["gearbox.low_reverse.stuck"][-1]) == 1.0
    assert abs(float(result["gearbox.forward.hold"][-1])) == pytest.approx(stall, rel=1e-4)
    assert abs(float(result["gearbox.low_reverse.hold"][-1])) == pytest.approx(h * stall, rel=1e-4)
