"""FMU export (export/fmu.py, ``powerbond export fmu``): FMI 2.0 Co-Simulation, checked with fmpy —
the description validates, and fmpy's runs equal the native stepper's / ``model.simulate``'s with
the same fixed step, for communication steps that are multiples of ``--dt`` and ones that are not."""

import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from powerbond import load
from powerbond.cli import main
from powerbond.codegen.compile import find_compiler

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from powerbond.export.fmu import export_fmu, fmi2_header_folder  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_stepper import clutch_with_input, held_table  # noqa: E402

pytestmark = pytest.mark.skipif(find_compiler() is None, reason="no C compiler")

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
TOL = 1e-12  # they agree bit for bit here (the same generated code, runtime, steps and times)


@pytest.fixture(scope="module")
def pi_model():
    return load(EXAMPLES / "pi_speed.yaml")


@pytest.fixture(scope="module")
def pi_fmu(pi_model, tmp_path_factory):
    return export_fmu(pi_model, tmp_path_factory.mktemp("fmu") / "pi_speed.fmu", dt=1e-3, method="rk4")


@pytest.fixture(scope="module")
def pi_fmu3(pi_model, tmp_path_factory):
    return export_fmu(pi_model, tmp_path_factory.mktemp("fmu3") / "pi_speed.fmu", fmi=3, dt=1e-3, method="rk4")


BOTH = pytest.mark.parametrize("which", ["pi_fmu", "pi_fmu3"])


def step_input(name, t_switch, before, after, h, n):
    """A piecewise-constant fmpy input signal on the communication grid k*h: ``before`` up to
    ``t_switch``, ``after`` from it on. A row at every communication point, so that fmpy's linear
    interpolation returns the values exactly (between two rows it may be an ulp off: 10.000000000000002)."""
    rows = []
    for k in range(n + 1):
        t = k * h
        if t == t_switch:
            rows += [(t, before), (t, after)]
        else:
            rows.append((t, before if t < t_switch else after))
    return np.array(rows, dtype=[("time", np.float64), (name, np.float64)])


def worst(result, reference: dict, names) -> float:
    """The largest difference, relative to max(1, |the reference's largest value|), over ``names``."""
    out = 0.0
    for name in names:
        ref = np.asarray(reference[name], dtype=float)
        out = max(out, float(np.max(np.abs(result[name] - ref)) / max(1.0, float(np.max(np.abs(ref))))))
    return out


def test_description_validates_and_lists_the_variables(pi_model, pi_fmu):
    assert validate_fmu(str(pi_fmu)) == []
    md = read_model_description(str(pi_fmu))
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == "pi_speed"
    assert md.coSimulation.canHandleVariableCommunicationStepSize is True
    assert md.modelExchange is None
    refs = [v.valueReference for v in md.modelVariables]
    assert len(set(refs)) == len(refs)
    names = [v.name for v in md.modelVariables]
    assert len(set(names)) == len(names)
    by = {v.name: v for v in md.modelVariables}
    for name, value in pi_model.parameter_values().items():
        assert by[name].causality == "parameter" and by[name].variability == "tunable"
        assert float(by[name].start) == value
    assert by["w_ref"].causality == "input" and float(by["w_ref"].start) == 0.0
    system = pi_model.compiled()
    outputs = [n for n in system.output_names if n != "w_ref"]  # w_ref is the input itself
    assert [v.name for v in md.modelVariables if v.causality == "output"] == outputs
    assert [v.name for v in md.modelVariables if v.causality == "local"] == list(system.state_names)
    assert [u.variable.name for u in md.outputs] == outputs
    assert md.defaultExperiment.stepSize == "0.001"
    with zipfile.ZipFile(pi_fmu) as z:
        files = set(z.namelist())
        assert {"modelDescription.xml", "sources/pi_speed.c", "sources/pi_speed.h", "sources/pi_speed_fmi2.c",
                "binaries/linux64/pi_speed.so"} <= files
        binary = z.read("binaries/linux64/pi_speed.so")
    assert b"libpython" not in binary and b"Py_Initialize" not in binary
    assert md.buildConfigurations[0].sourceFileSets[0].sourceFiles == ["pi_speed_fmi2.c"]


def native_pi(model, host_dt, n, u, substeps, params=None):
    """The stepper's outputs and states after each host step (and at t = 0), as a dict of arrays."""
    stepper = model.stepper(dt=host_dt / substeps, method="rk4", substeps=substeps, inputs=[u[0]], params=params)
    rows = [dict(stepper.outputs, **stepper.state, time=stepper.t)]
    for k in range(n):
        stepper.step([u[k]])
        rows.append(dict(stepper.outputs, **stepper.state, time=stepper.t))
    return {key: np.array([row[key] for row in rows]) for key in rows[0]}


def pi_columns(model):
    system = model.compiled()
    return [n for n in system.output_names if n != "w_ref"] + list(system.state_names)


@BOTH
def test_communication_step_a_multiple_of_dt_equals_the_stepper(pi_model, which, request):
    pi_fmu = request.getfixturevalue(which)
    """h = 2 dt: each doStep is two rk4 steps of dt, as stepper(dt, substeps=2); a w_ref step at 0.02 s."""
    h, n = 2e-3, 100
    columns = pi_columns(pi_model)
    result = simulate_fmu(str(pi_fmu), stop_time=n * h, output_interval=h, output=columns,
                          input=step_input("w_ref", 10 * h, 0.0, 10.0, h, n))
    assert len(result) == n + 1
    u = np.where(np.arange(n) < 10, 0.0, 10.0)
    reference = native_pi(pi_model, h, n, u, substeps=2)
    assert np.max(np.abs(result["time"] - reference["time"])) < 1e-15
    assert worst(result, reference, columns) <= TOL
    assert reference["rotor.f"][-1] > 1.0  # it moved


@BOTH
def test_communication_step_not_a_multiple_of_dt_equals_simulate(pi_model, which, request):
    pi_fmu = request.getfixturevalue(which)
    """h = 2.5 dt: each doStep is ceil(2.5) = 3 equal steps of h/3, as simulate(dt, output_dt=h) takes
    between two output times."""
    h, n = 2.5e-3, 80
    columns = pi_columns(pi_model)
    result = simulate_fmu(str(pi_fmu), stop_time=n * h, output_interval=h, output=columns,
                          input=step_input("w_ref", 10 * h, 0.0, 10.0, h, n))
    u = np.where(np.arange(n) < 10, 0.0, 10.0)
    run = pi_model.simulate(n * h, method="rk4", dt=1e-3, output_dt=h, inputs={"w_ref": held_table("w_ref", h, u)})
    assert len(run.t) == n + 1
    assert worst(result, {name: run[name] for name in columns}, columns) <= TOL
    # the same as the stepper with three sub-steps of h/3 (its integration step)
    assert worst(result, native_pi(pi_model, h, n, u, substeps=3), columns) <= TOL


@BOTH
def test_parameter_set_through_fmpy_changes_the_run_as_simulate(pi_model, which, request):
    pi_fmu = request.getfixturevalue(which)
    h, n = 2e-3, 60
    columns = pi_columns(pi_model)
    u = np.full(n, 10.0)
    result = simulate_fmu(str(pi_fmu), stop_time=n * h, output_interval=h, output=columns,
                          start_values={"kp": 8.0, "w_ref": 10.0})
    table = held_table("w_ref", h, u)
    run = pi_model.simulate(n * h, method="rk4", dt=1e-3, output_dt=h, params={"kp": 8.0}, inputs={"w_ref": table})
    default = pi_model.simulate(n * h, method="rk4", dt=1e-3, output_dt=h, inputs={"w_ref": table})
    assert worst(result, {name: run[name] for name in columns}, columns) <= TOL
    assert np.max(np.abs(run["rotor.f"] - default["rotor.f"])) > 0.1  # kp matters


@pytest.mark.parametrize("fmi", [2, 3])
def test_events_stick_slip_and_a_breakpoint_inside_a_communication_step(tmp_path, fmi):
    """The clutch (euler-si, slip, lock, slip after the load step at t_step = 6.0021 s, which falls
    inside a communication step) with its torque an input: fmpy's run equals simulate's."""
    model = clutch_with_input(tmp_path)
    fmu = export_fmu(model, tmp_path / "clutch.fmu", fmi=fmi, dt=1e-3, method="euler-si")
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu))
    assert {v.name: v.variability for v in md.modelVariables}["clutch.stuck"] == "discrete"
    h, n = 2.5e-3, 3200
    columns = ["J_in.p", "J_out.p", "clutch.e", "clutch.stuck"]
    result = simulate_fmu(str(fmu), stop_time=n * h, output_interval=h, output=columns,
                          start_values={"t_step": 6.0021}, input=step_input("torque_in", 800 * h, 10.0, 12.0, h, n))
    u = np.where(np.arange(n) < 800, 10.0, 12.0)
    model.compiled().reset_work()
    run = model.simulate(n * h, method="euler-si", dt=1e-3, output_dt=h, params={"t_step": 6.0021},
                         inputs={"torque_in": held_table("torque_in", h, u)})
    reference = {name: run[name] for name in columns[:3]}
    assert worst(result, reference, columns[:3]) <= TOL
    stuck = result["clutch.stuck"]
    assert stuck.min() != stuck.max()  # it locked and slipped again


def test_reset_fmu_state_and_bad_calls(pi_fmu, tmp_path):
    md = read_model_description(str(pi_fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    folder = fmpy.extract(str(pi_fmu), str(tmp_path / "x"))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier="pi_speed", instanceName="one")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr["w_ref"]], [10.0])
    assert fmu.getReal([vr["error"]]) == [10.0]  # the outputs at t = 0 see the input set
    fmu.exitInitializationMode()

    def run(t0, steps, h=1e-3):
        out = []
        for k in range(steps):
            fmu.doStep(t0 + k * h, h)
            out.append(fmu.getReal([vr["rotor.p"], vr["integral"], vr["command"]]))
        return np.array(out)

    first = run(0.0, 5)
    state = fmu.getFMUstate()
    serialized = fmu.serializeFMUstate(state)
    after = run(5e-3, 5)
    fmu.setFMUstate(state)
    assert np.array_equal(run(5e-3, 5), after)  # bit-identical from the saved state
    fmu.setFMUstate(fmu.deSerializeFMUstate(serialized))
    assert np.array_equal(run(5e-3, 5), after)
    fmu.freeFMUstate(state)
    with pytest.raises(Exception):
        fmu.doStep(0.5, 1e-3)  # not the FMU's time
    with pytest.raises(Exception):
        fmu.doStep(10e-3, 0.0)  # not a positive step
    with pytest.raises(Exception):
        fmu.setReal([vr["rotor.p"]], [1.0])  # a state is not settable
    with pytest.raises(Exception):
        fmu.getReal([10_000])
    fmu.setReal([vr["w_ref"]], [0.0])  # direct feedthrough: error = w_ref - w at once
    w = fmu.getReal([vr["rotor.f"]])[0]
    assert fmu.getReal([vr["error"]])[0] == -w
    fmu.reset()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr["w_ref"]], [10.0])
    fmu.exitInitializationMode()
    assert np.array_equal(run(0.0, 5), first)  # a reset starts over
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.skipif(fmi2_header_folder() is None, reason="fmpy's FMI headers are not installed")
def test_own_typedefs_build_the_same_binary_behaviour(pi_model, pi_fmu, tmp_path):
    """sources/ build alone too (the wrapper's own FMI typedefs, no standard header): same run."""
    own = export_fmu(pi_model, tmp_path / "own.fmu", dt=1e-3, method="rk4", headers="own")
    assert validate_fmu(str(own)) == []
    a = simulate_fmu(str(pi_fmu), stop_time=0.1, output_interval=2e-3, start_values={"w_ref": 5.0})
    b = simulate_fmu(str(own), stop_time=0.1, output_interval=2e-3, start_values={"w_ref": 5.0})
    assert a.tobytes() == b.tobytes()


def test_cli(tmp_path):
    runner = CliRunner()
    out = tmp_path / "pi.fmu"
    done = runner.invoke(main, ["export", "fmu", str(EXAMPLES / "pi_speed.yaml"), "--out", str(out), "--dt", "5e-4",
                                "--substeps", "4", "--set", "kp=6"])
    assert done.exit_code == 0, done.output
    assert f"wrote {out}" in done.output
    md = read_model_description(str(out))
    assert md.defaultExperiment.stepSize == "0.002"
    assert {v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter"}["kp"] == 6.0
    out3 = tmp_path / "pi3.fmu"
    done = runner.invoke(main, ["export", "fmu", str(EXAMPLES / "pi_speed.yaml"), "--out", str(out3), "--fmi", "3"])
    assert done.exit_code == 0, done.output
    md3 = read_model_description(str(out3))
    assert md3.fmiVersion == "3.0" and md3.coSimulation.canHandleVariableCommunicationStepSize is True
    with zipfile.ZipFile(out3) as z:
        assert {"binaries/x86_64-linux/pi_speed.so", "sources/buildDescription.xml", "sources/pi_speed_fmi3.c"} <= set(z.namelist())
    for bad in (["no_such_model.yaml", "--out", str(tmp_path / "x.fmu")],
                [str(EXAMPLES / "pi_speed.yaml"), "--out", str(tmp_path / "x.fmu"), "--dt", "0"],
                [str(EXAMPLES / "pi_speed.yaml"), "--out", str(tmp_path / "x.fmu"), "--dt", "-1e-3"],
                [str(EXAMPLES / "pi_speed.yaml"), "--out", str(tmp_path / "x.fmu"), "--fmi", "4"],
                [str(EXAMPLES / "clutch.yaml"), "--out", str(tmp_path / "x.fmu"), "--kind", "me"],   # friction
                [str(EXAMPLES / "clutch.yaml"), "--out", str(tmp_path / "x.fmu"), "--kind", "me", "--fmi", "3"],
                [str(EXAMPLES / "pi_speed.yaml"), "--out", str(tmp_path / "x.fmu"), "--set", "nope=1"]):
        done = runner.invoke(main, ["export", "fmu", *bad])
        assert done.exit_code == 2, (bad, done.output)
    assert not (tmp_path / "x.fmu").exists()


@pytest.mark.parametrize("path, dt", [("examples/clutch.yaml", 1e-3), ("examples/dc_motor.yaml", 1e-4),
                                      ("examples/half_car.yaml", 1e-3), ("examples/backlash.yaml", 1e-4),
                                      ("examples/two_speed_gearbox.yaml", 1e-3),
                                      ("src/powerbond/vehicles/sedan.yaml", 1.25e-3)])
@pytest.mark.parametrize("fmi", [2, 3])
def test_examples_validate_and_equal_the_stepper(path, dt, fmi, tmp_path):
    """Each example as an FMU (euler-si): no problem for fmpy's validation, and 200 communication
    steps of 2 dt (its default inputs held) equal the stepper's outputs and states."""
    model = load(Path(__file__).resolve().parent.parent / path)
    fmu = export_fmu(model, tmp_path / "model.fmu", fmi=fmi, dt=dt, method="euler-si", substeps=2)
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu))
    readable = [v.name for v in md.modelVariables if v.causality in ("output", "local")]
    n, h = 200, 2 * dt
    result = simulate_fmu(str(fmu), stop_time=n * h, output_interval=h, output=readable)
    model.compiled().reset_work()
    stepper = model.stepper(dt=dt, method="euler-si", substeps=2)
    rows = [dict(stepper.outputs, **stepper.state)]
    for _ in range(n):
        stepper.step()
        rows.append(dict(stepper.outputs, **stepper.state))
    reference = {name: [row[name] for row in rows] for name in readable}
    assert len(result) == n + 1
    assert worst(result, reference, readable) <= TOL


def test_a_failed_step_is_an_error_and_leaves_the_fmu_where_it_was(tmp_path):
    """examples/unstable.yaml blows up: the doStep that fails returns fmi2Error (fmpy raises), the FMU
    keeps its time and states from before that step, and they are the stepper's."""
    from fmpy.fmi2 import fmi2LastSuccessfulTime

    model = load(EXAMPLES / "unstable.yaml")
    fmu_path = export_fmu(model, tmp_path / "unstable.fmu", dt=1e-2, method="rk4")
    md = read_model_description(str(fmu_path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(fmu_path), str(tmp_path / "x")),
                    modelIdentifier="unstable", instanceName="u")
    fmu.instantiate(callbacks=None)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    stepper = model.stepper(dt=1e-2, method="rk4", substeps=10)
    h, k = 0.1, 0
    with pytest.raises(Exception):
        while k < 100:
            fmu.doStep(k * h, h)
            stepper.step()
            k += 1
    assert 0 < k < 100
    assert fmu.getRealStatus(fmi2LastSuccessfulTime) == k * h == pytest.approx(stepper.t)
    assert fmu.getReal([vr["cap.q"]]) == [stepper.state["cap.q"]]
    fmu.freeInstance()


def test_fmi3_reset_state_and_bad_calls(pi_fmu3, tmp_path):
    from fmpy.fmi3 import FMU3Slave

    md = read_model_description(str(pi_fmu3))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    assert md.modelVariables[0].name == "time" and md.modelVariables[0].causality == "independent"
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(pi_fmu3), str(tmp_path / "x")),
                    modelIdentifier="pi_speed", instanceName="three")
    fmu.instantiate()
    fmu.enterInitializationMode(startTime=0.0)
    fmu.setFloat64([vr["w_ref"]], [10.0])
    assert fmu.getFloat64([vr["error"]]) == [10.0]
    fmu.exitInitializationMode()

    def run(t0, steps, h=1e-3):
        out = []
        for k in range(steps):
            fmu.doStep(t0 + k * h, h)
            out.append(fmu.getFloat64([vr["time"], vr["rotor.p"], vr["integral"], vr["command"]]))
        return np.array(out)

    first = run(0.0, 5)
    assert first[-1, 0] == pytest.approx(5e-3)
    state = fmu.getFMUState()
    serialized = fmu.serializeFMUState(state)
    after = run(5e-3, 5)
    fmu.setFMUState(state)
    assert np.array_equal(run(5e-3, 5), after)
    fmu.setFMUState(fmu.deserializeFMUState(serialized))
    assert np.array_equal(run(5e-3, 5), after)
    fmu.freeFMUState(state)
    with pytest.raises(Exception):
        fmu.doStep(0.5, 1e-3)
    with pytest.raises(Exception):
        fmu.setFloat64([vr["rotor.p"]], [1.0])
    fmu.reset()
    fmu.enterInitializationMode(startTime=0.0)
    fmu.setFloat64([vr["w_ref"]], [10.0])
    fmu.exitInitializationMode()
    assert np.array_equal(run(0.0, 5), first)
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize("fmi", [2, 3])
def test_powers_are_outputs_and_balance(pi_model, tmp_path, fmi):
    """``--powers``: every one-port's NAME.power an output, e·f into the element as the results'
    column; the one-port powers sum to zero at every communication point (power conservation at the
    junctions), and each equals model.simulate's column at the same step."""
    out = tmp_path / "pi_powers.fmu"
    outcome = CliRunner().invoke(main, ["export", "fmu", str(EXAMPLES / "pi_speed.yaml"), "--out", str(out),
                                        "--fmi", str(fmi), "--dt", "1e-3", "--method", "rk4", "--powers"])
    assert outcome.exit_code == 0, outcome.output
    assert validate_fmu(str(out)) == []
    md = read_model_description(str(out))
    powers = [v.name for v in md.modelVariables if v.name.endswith(".power")]
    one_ports = [name for name, e in pi_model.graph.elements.items() if e.kind.is_one_port]
    assert sorted(powers) == sorted(f"{name}.power" for name in one_ports)
    assert all(v.causality == "output" for v in md.modelVariables if v.name in powers)
    h, n = 1e-3, 200
    result = simulate_fmu(str(out), stop_time=n * h, output_interval=h, output=powers,
                          input=step_input("w_ref", 10 * h, 0.0, 10.0, h, n))
    total = np.sum([result[name] for name in powers], axis=0)
    scale = max(np.max(np.abs(result[name])) for name in powers)
    assert scale > 1.0 and np.max(np.abs(total)) < 1e-9 * scale
    native = pi_model.simulate(n * h, method="rk4", dt=h, output_dt=h,
                               inputs={"w_ref": held_table("w_ref", h, np.where(np.arange(n) < 10, 0.0, 10.0))})
    for name in powers:
        np.testing.assert_allclose(result[name], native[name], rtol=0, atol=1e-9 * scale)
