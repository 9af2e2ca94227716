"""The stepping API (simulation/stepper.py): one C call per host step, against closed forms and
against ``Model.simulate`` with the same fixed step and piecewise-constant inputs."""

import math
from pathlib import Path

import numpy as np
import pytest

from powerbond import load
from powerbond.codegen.compile import find_compiler
from powerbond.errors import ModelError, SimulationError
from powerbond.graph import Table

pytestmark = pytest.mark.skipif(find_compiler() is None, reason="the stepper needs a C compiler")

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"

RC = """\
name: rc_in
parameters: {Rv: 1000, Cv: 1.0e-4}
inputs:
  u: {t: [0, 1], values: [0, 0]}
elements:
  src: {type: Se, effort: u}
  loop: {type: '1'}
  r: {type: R, resistance: Rv}
  cap: {type: C, compliance: Cv}
bonds:
  - [src, loop]
  - [loop, r]
  - [loop, cap]
"""

MSD = """\
name: msd_in
parameters: {m: 2.0, k: 50.0, c: 1.5}
inputs:
  force: {t: [0, 1], values: [0, 0]}
elements:
  push: {type: Se, effort: force}
  v: {type: '1'}
  mass: {type: I, inertia: m}
  spring: {type: C, stiffness: k}
  damper: {type: R, resistance: c}
bonds:
  - [push, v]
  - [v, mass]
  - [v, spring]
  - [v, damper]
"""


def model_of(tmp_path, text, name="model.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return load(path)


def clutch_with_input(tmp_path):
    """examples/clutch.yaml with the engine torque an input: stick-slip events and a breakpoint (t_step)."""
    text = (EXAMPLES / "clutch.yaml").read_text()
    assert "{type: Se, effort: T1}" in text
    text = text.replace("{type: Se, effort: T1}", "{type: Se, effort: torque_in}")
    text = text.replace("elements:\n", "inputs:\n  torque_in: {t: [0, 1], values: [10, 10]}\nelements:\n", 1)
    return model_of(tmp_path, text, "clutch_in.yaml")


def held_table(name, host_dt, values):
    """The table ``simulate`` reads for inputs held over host steps k*host_dt..(k+1)*host_dt: value
    u[k-1] up to and at k*host_dt, u[k] from the next double on (a step's evaluations lie strictly
    inside it; the outputs at its end see the old value, as the stepper's do)."""
    axis, vals = [0.0], [values[0]]
    for k in range(1, len(values)):
        t = k * host_dt
        axis += [t, math.nextafter(t, math.inf)]
        vals += [values[k - 1], values[k]]
    axis.append(len(values) * host_dt)
    vals.append(values[-1])
    return Table.of(name, axis, vals)


def test_rc_step_input_matches_closed_form(tmp_path):
    model = model_of(tmp_path, RC)
    stepper = model.stepper(dt=1e-4, method="rk4", substeps=4)
    assert stepper.input_names == ("u",) and stepper.host_dt == pytest.approx(4e-4)
    for _ in range(50):  # zero input: nothing moves
        assert stepper.step({"u": 0.0})["cap.e"] == 0.0
    t_on = stepper.t
    times, voltages = [], []
    for _ in range(1000):
        out = stepper.step({"u": 5.0})
        times.append(stepper.t)
        voltages.append(out["cap.e"])
    exact = 5.0 * (1 - np.exp(-(np.array(times) - t_on) / 0.1))
    assert np.max(np.abs(np.array(voltages) - exact)) < 1e-10
    assert stepper.state["cap.q"] == pytest.approx(1e-4 * voltages[-1], rel=1e-14)


def test_mass_spring_damper_force_step_euler_si(tmp_path):
    """m x'' + c x' + k x = F: x -> F/k; euler-si (first order) to its O(dt) error."""
    m, k, c, force = 2.0, 50.0, 1.5, 3.0
    stepper = model_of(tmp_path, MSD).stepper(dt=1e-5, method="euler-si", substeps=10)
    xs, ts = [], []
    for _ in range(2000):
        stepper.step([force])
        xs.append(stepper.state["spring.q"])
        ts.append(stepper.t)
    t = np.array(ts)
    wn, zeta = math.sqrt(k / m), c / (2 * math.sqrt(k * m))
    wd = wn * math.sqrt(1 - zeta**2)
    exact = force / k * (1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t)))
    assert np.max(np.abs(np.array(xs) - exact)) < 2e-4 * force / k


@pytest.mark.parametrize("method", ["rk4", "euler-si", "ros2", "mixed"])
def test_trajectory_equals_simulate_with_held_inputs(tmp_path, method):
    model = model_of(tmp_path, RC)
    dt, substeps, n = 2.5e-4, 2, 400
    host_dt = dt * substeps
    u = np.random.default_rng(3).uniform(-5, 5, n)
    stepper = model.stepper(dt=dt, method=method, substeps=substeps, inputs={"u": u[0]})
    rows = [stepper.outputs[name] for name in stepper.output_names]
    y = [np.array(rows)] + [stepper.step(np.array([value])) for value in u]
    y = np.array(y)
    result = model.simulate(n * host_dt, method=method, dt=dt, output_dt=host_dt,
                            inputs={"u": held_table("u", host_dt, u)})
    assert len(result.t) == n + 1
    for j, name in enumerate(stepper.output_names):
        assert np.max(np.abs(result[name] - y[:, j])) <= 1e-12 * max(1.0, np.max(np.abs(y[:, j]))), name
    assert stepper.state_array[0] == pytest.approx(result["cap.q"][-1], abs=1e-15)


@pytest.mark.parametrize("method, t_step", [("rk4", 6.0), ("euler-si", 6.0), ("rk4", 6.0021), ("euler-si", 6.0021), ("ros2", 6.0), ("ros2", 6.0021), ("mixed", 6.0021)])
def test_events_and_stick_slip_equal_simulate(tmp_path, method, t_step):
    """The clutch (slips, locks, slips again after the load step at a breakpoint, on a host-step
    boundary or inside a host step) with its engine torque an input changed now and then: the
    stepper's states equal simulate's to 1e-12."""
    model = clutch_with_input(tmp_path)
    params = {"t_step": t_step}
    dt, substeps, n = 1e-3, 5, 1800
    host_dt = dt * substeps
    torque = np.where(np.arange(n) < 900, 10.0, 12.0)
    torque[1200:1300] = 8.0
    stepper = model.stepper(dt=dt, method=method, substeps=substeps, inputs=[torque[0]], params=params)
    states = [stepper.state_array]
    for value in torque:
        stepper.step([value])
        states.append(stepper.state_array)
    states = np.array(states)
    model.compiled().reset_work()
    result = model.simulate(n * host_dt, method=method, dt=dt, output_dt=host_dt, params=params,
                            inputs={"torque_in": held_table("torque_in", host_dt, torque)})
    assert stepper.n_events >= 3  # the start, the lock, the unlock at least
    fired = [name for _, name in result.events]
    assert len(fired) == stepper.n_events
    for j, name in enumerate(stepper.state_names):
        scale = max(1.0, np.max(np.abs(result[name])))
        assert np.max(np.abs(result[name] - states[:, j])) <= 1e-12 * scale, name


def test_deterministic_and_reset(tmp_path):
    model = clutch_with_input(tmp_path)
    u = np.random.default_rng(7).uniform(5, 15, 600)

    def run(stepper):
        return np.array([stepper.step([value]) for value in u])

    first = model.stepper(dt=1e-3, method="euler-si", substeps=2)
    initial_state, initial_outputs = first.state, first.outputs
    a = run(first)
    assert first.t == pytest.approx(600 * 2e-3) and first.steps == 600
    first.reset()
    assert first.t == 0.0 and first.steps == 0
    assert first.state == initial_state and first.outputs == initial_outputs
    assert first.parameter("clutch.stuck") == model.stepper(dt=1e-3, substeps=2).parameter("clutch.stuck")
    b = run(first)
    c = run_other = run(model.stepper(dt=1e-3, method="euler-si", substeps=2))
    assert a.tobytes() == b.tobytes() == c.tobytes()  # bit-identical
    assert run_other.shape == (600, len(first.output_names))


def test_reset_with_params_state_and_inputs(tmp_path):
    stepper = model_of(tmp_path, RC).stepper(dt=1e-4, method="rk4")
    stepper.reset(params={"Cv": 2e-4}, state={"cap.q": 1e-4}, inputs={"u": 1.0})
    assert stepper.state == {"cap.q": 1e-4} and stepper.inputs == {"u": 1.0}
    assert stepper.outputs["cap.e"] == pytest.approx(0.5)
    out = stepper.step()  # the input held
    assert out["u"] == 1.0 and out["cap.e"] > 0.5  # charging towards 1 V
    stepper.reset()
    assert stepper.state == {"cap.q": 0.0} and stepper.inputs == {"u": 0.0}
    stepper.reset(state=np.array([3e-4]))
    assert stepper.outputs["cap.e"] == pytest.approx(3.0)


def test_array_and_dict_forms(tmp_path):
    stepper = model_of(tmp_path, RC).stepper(dt=1e-4, method="rk4", substeps=2)
    as_dict = stepper.step({"u": 2.0})
    assert list(as_dict) == list(stepper.output_names)
    stepper.reset()
    as_array = stepper.step(np.array([2.0]))
    assert isinstance(as_array, np.ndarray) and as_array.shape == (len(stepper.output_names),)
    assert as_array.tolist() == list(as_dict.values())


def test_bad_input_is_a_model_error_naming_it(tmp_path):
    model = model_of(tmp_path, RC)
    stepper = model.stepper(dt=1e-4, method="rk4")
    with pytest.raises(ModelError, match="input 'voltage'"):
        stepper.step({"voltage": 1.0})
    with pytest.raises(ModelError, match="inputs.*2 values.*1 inputs"):
        stepper.step(np.array([1.0, 2.0]))
    with pytest.raises(ModelError, match="input 'u'.*finite"):
        stepper.step({"u": float("nan")})
    with pytest.raises(ModelError, match="input 'u'.*finite"):
        stepper.step([float("inf")])
    for bad in (0.0, -1e-3, float("nan"), "fast"):
        with pytest.raises(ModelError, match="dt"):
            model.stepper(dt=bad)
    with pytest.raises(ModelError, match="substeps"):
        model.stepper(dt=1e-3, substeps=0)
    with pytest.raises(ModelError, match="method.*'trapezoid'.*mixed"):
        model.stepper(dt=1e-3, method="trapezoid")
    with pytest.raises(ModelError, match="state 'cap.x'"):
        stepper.reset(state={"cap.x": 1.0})
    with pytest.raises(ModelError, match="state"):
        stepper.reset(state=[1.0, 2.0])
    with pytest.raises(ModelError, match="Rx"):
        stepper.reset(params={"Rx": 1.0})
    assert stepper.t == 0.0  # nothing stepped
    with pytest.raises(ModelError, match="parameter 'nope'"):
        stepper.parameter("nope")


def test_failed_step_raises_and_leaves_the_stepper(tmp_path):
    model = load(EXAMPLES / "unstable.yaml")
    stepper = model.stepper(dt=0.05, method="rk4", substeps=4)
    before = None
    with pytest.raises(SimulationError):
        for _ in range(100_000):
            before = (stepper.t, stepper.state_array)
            stepper.step()
    assert stepper.t == before[0]
    assert np.array_equal(stepper.state_array, before[1])
