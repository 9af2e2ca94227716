"""Model Exchange export, FMI 2.0 and 3.0 (export/fmi2_me.py, fmi3_me.py, ``export_fmu(kind="me"|"both")``), checked with fmpy:
the descriptions validate, and fmpy's CVode run of the ME FMU gives ``model.simulate``'s trajectories
with a variable-step method at a tight tolerance (LSODA, rtol 1e-10) — the shifts of the two-speed
gearbox (state events with guards and assignments) and the road inputs of the half car (time
events at the breakpoints) included. Stick–slip friction is refused."""

from pathlib import Path

import numpy as np
import pytest

from powerbond import load
from powerbond.codegen.compile import find_compiler
from powerbond.errors import ModelError

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from powerbond.export.fmu import export_fmu  # noqa: E402

pytestmark = pytest.mark.skipif(find_compiler() is None, reason="no C compiler")

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
#: fmpy's CVode at rtol 1e-10 (absolute 1e-10: nominals 1) against LSODA at rtol 1e-10: they agree to
#: about 1e-8 relative here; the bound allows for other machines.
REL = 1e-6


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    return tmp_path_factory.mktemp("fmu_me")


@pytest.fixture(scope="module", params=["2", "3"])
def me_fmus(folder, request):
    fmus = {"fmi": request.param}
    for name in ("dc_motor", "pi_speed", "half_car", "two_speed_gearbox"):
        fmus[name] = export_fmu(load(EXAMPLES / f"{name}.yaml"), folder / request.param / f"{name}.fmu",
                                kind="me", fmi=request.param)
    return fmus


@pytest.mark.parametrize("name", ["dc_motor", "pi_speed", "half_car", "two_speed_gearbox"])
def test_validates(me_fmus, name):
    assert validate_fmu(str(me_fmus[name])) == []


def test_description(me_fmus):
    md = read_model_description(str(me_fmus["two_speed_gearbox"]))
    assert md.modelExchange is not None and md.coSimulation is None
    assert md.modelExchange.modelIdentifier == "two_speed_gearbox"
    assert md.numberOfEventIndicators == 2
    assert md.numberOfContinuousStates == 1
    by_name = {v.name: v for v in md.modelVariables}
    der = by_name["der(vehicle.p)"]
    assert der.derivative is by_name["vehicle.p"]
    assert [u.variable.name for u in md.derivatives] == ["der(vehicle.p)"]
    if me_fmus["fmi"] == "3":   # FMI 3.0 names its event indicators: each event's condition
        assert md.fmiVersion == "3.0"
        assert [u.variable.name for u in md.eventIndicators] == [f"{name}.indicator"
                                                                 for name in load(EXAMPLES / "two_speed_gearbox.yaml").compiled().event_names]


def compare(model, fmu, t_end, output_dt):
    names = list(model.compiled().state_names)
    ref = model.simulate(t_end, method="LSODA", rtol=1e-10, atol=1e-12, output_dt=output_dt)
    res = simulate_fmu(str(fmu), stop_time=t_end, output_interval=output_dt, relative_tolerance=1e-10,
                       record_events=False, output=names)
    assert np.array_equal(np.asarray(ref.t), res["time"])
    for name in names:
        a, b = np.asarray(ref[name]), res[name]
        scale = max(np.max(np.abs(a)), 1e-12)
        assert np.max(np.abs(a - b)) <= REL * scale, name
    return ref, res


def test_dc_motor_against_lsoda(me_fmus):
    compare(load(EXAMPLES / "dc_motor.yaml"), me_fmus["dc_motor"], 0.5, 1e-3)


def test_half_car_against_lsoda(me_fmus):
    """The road inputs switch on and off at breakpoints: time events (nextEventTime)."""
    compare(load(EXAMPLES / "half_car.yaml"), me_fmus["half_car"], 3.0, 1e-3)


def test_gearbox_events_against_lsoda(me_fmus):
    """State events with guards and assignments: the upshift at v_up in first gear, the downshift
    at v_down in second after the torque drops at t_coast = 20 s (a time event)."""
    model = load(EXAMPLES / "two_speed_gearbox.yaml")
    ref, _ = compare(model, me_fmus["two_speed_gearbox"], 40.0, 0.01)
    res = simulate_fmu(str(me_fmus["two_speed_gearbox"]), stop_time=40.0, output_interval=0.01,
                       relative_tolerance=1e-10, record_events=False, output=["gear", "vehicle.f"])
    gear = res["gear"]
    assert set(gear) == {1.0, 2.0}
    assert np.array_equal(gear, np.asarray(ref["gear"]))
    # the closed form (docs/events.md): the upshift at -(m/c) ln(1 - v_up c / F1), F1 = T0 i1 / r_w
    t_up = -(1000.0 / 100.0) * np.log(1 - 15.0 * 100.0 / (200.0 * 10.0 / 0.3))
    first_second = res["time"][np.argmax(gear == 2.0)]
    assert t_up <= first_second < t_up + 0.01 + 1e-9


@pytest.mark.parametrize("fmi", ["2", "3"])
def test_both_kinds_in_one_fmu(folder, fmi):
    """``both``: one FMU with the two elements; its Co-Simulation runs as the CS-only FMU does."""
    model = load(EXAMPLES / "dc_motor.yaml")
    both = export_fmu(model, folder / f"both{fmi}" / "dc_motor.fmu", kind="both", dt=1e-4, method="rk4", fmi=fmi)
    cs = export_fmu(model, folder / f"cs{fmi}" / "dc_motor.fmu", kind="cs", dt=1e-4, method="rk4", fmi=fmi)
    assert validate_fmu(str(both)) == []
    md = read_model_description(str(both))
    assert md.modelExchange is not None and md.coSimulation is not None
    names = list(model.compiled().state_names)
    a = simulate_fmu(str(both), fmi_type="CoSimulation", stop_time=0.1, output_interval=1e-3, output=names)
    b = simulate_fmu(str(cs), fmi_type="CoSimulation", stop_time=0.1, output_interval=1e-3, output=names)
    for name in names:
        assert np.array_equal(a[name], b[name])
    me = simulate_fmu(str(both), fmi_type="ModelExchange", stop_time=0.5, output_interval=1e-3,
                      relative_tolerance=1e-10, record_events=False, output=names)
    ref = model.simulate(0.5, method="LSODA", rtol=1e-10, atol=1e-12, output_dt=1e-3)
    for name in names:
        assert np.max(np.abs(me[name] - np.asarray(ref[name]))) <= REL * np.max(np.abs(np.asarray(ref[name])))


def test_low_level_calls(folder, tmp_path):
    """Through fmpy's FMU2Model: the ME functions, the derivatives against the states' der variables,
    errors for a wrong number of states; an ME-only FMU does not instantiate as Co-Simulation."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Model, FMU2Slave

    path = str(export_fmu(load(EXAMPLES / "dc_motor.yaml"), folder / "low" / "dc_motor.fmu", kind="me"))
    md = read_model_description(path)
    unzipped = extract(path, str(tmp_path / "dc"))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="dc_motor")
    with pytest.raises(Exception):
        slave.instantiate()
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="dc_motor")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    info = fmu.newDiscreteStates()
    assert not info[0] and not info[4]   # no new discrete states needed, no time event
    fmu.enterContinuousTimeMode()
    n = md.numberOfContinuousStates
    from ctypes import c_double
    x = (c_double * n)(*[0.3, -0.2][:n])
    fmu.setContinuousStates(x, n)
    fmu.setTime(0.01)
    dx = (c_double * n)()
    fmu.getDerivatives(dx, n)
    by_name = {v.name: v.valueReference for v in md.modelVariables}
    model = load(EXAMPLES / "dc_motor.yaml")
    ders = fmu.getReal([by_name[f"der({s})"] for s in model.compiled().state_names])
    assert list(dx) == ders
    assert fmu.getReal([by_name[s] for s in model.compiled().state_names]) == list(x)
    with pytest.raises(Exception):
        fmu.setContinuousStates((c_double * (n + 1))(), n + 1)
    fmu.terminate()
    fmu.freeInstance()


def test_friction_is_refused(folder):
    model = load(EXAMPLES / "clutch.yaml")
    for kind in ("me", "both"):
        with pytest.raises(ModelError, match="stick-slip friction.*clutch.lock"):
            export_fmu(model, folder / f"clutch_{kind}.fmu", kind=kind)


def test_fmi3_model_exchange_only_does_not_instantiate_as_co_simulation(folder, tmp_path):
    from fmpy import extract
    from fmpy.fmi3 import FMU3Slave

    path = str(export_fmu(load(EXAMPLES / "dc_motor.yaml"), folder / "only3" / "dc_motor.fmu", kind="me", fmi=3))
    md = read_model_description(path)
    slave = FMU3Slave(guid=md.instantiationToken, unzipDirectory=extract(path, str(tmp_path / "dc3")),
                      modelIdentifier="dc_motor")
    with pytest.raises(Exception):
        slave.instantiate()
