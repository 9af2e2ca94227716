"""The FMI 3.0 Co-Simulation wrapper of an exported model (``powerbond export fmu --fmi 3``).

As export/fmi2.py, on the FMI 3.0 API: ``NAME_fmi3.c`` includes ``NAME.c`` and implements
``fmi3InstantiateCoSimulation``, ``fmi3EnterInitializationMode`` / ``fmi3ExitInitializationMode``
(then Step Mode: no event mode, ``hasEventMode="false"``), ``fmi3DoStep`` (one
``pb_stepper_step(method, t, t + h, dt)``, sub-stepped as the FMI 2.0 one), ``fmi3Get/SetFloat64``,
``fmi3Reset``, ``fmi3Terminate``, ``fmi3FreeInstance``, the FMU state functions. Every other function
of the standard is generated from the installed ``fmi3FunctionTypes.h`` as a stub: the typed getters
and setters accept only an empty list (there are no such variables), the rest return
``fmi3Error`` (or NULL for the Model Exchange and Scheduled Execution instantiation).

It is compiled against the FMI 3.0 standard's headers (fmpy's ``c-code``); there is no fallback of
own typedefs for FMI 3.0.
"""

from __future__ import annotations

import re
from pathlib import Path

from .fmi2 import KIND_CODES, POWER, STATE_HELPERS, _int_array
from .model_description import unit_definitions, variable_attributes

IMPLEMENTED = {
    "fmi3GetVersion", "fmi3SetDebugLogging", "fmi3InstantiateCoSimulation", "fmi3FreeInstance",
    "fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3Terminate", "fmi3Reset",
    "fmi3GetFloat64", "fmi3SetFloat64", "fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize", "fmi3SerializeFMUState", "fmi3DeserializeFMUState", "fmi3EnterStepMode",
    "fmi3DoStep",
}

BODY = r"""
enum { PBF_INSTANTIATED, PBF_INIT, PBF_STEP, PBF_TERMINATED, PBF_ERROR };

typedef struct {
    size_t size;
    @P@_instance m;
    double time;
    int mode, dirty;
} pbf_data;

typedef struct {
    pbf_data d;
    fmi3LogMessageCallback logger;
    fmi3InstanceEnvironment env;
    int logging;
} pbf_component;

static fmi3Status pbf_fail(pbf_component *c, const char *message) {
    if (c && c->logger) c->logger(c->env, fmi3Error, "logStatusError", message);
    return fmi3Error;
}
@STATE@
PBF_EXPORT const char *fmi3GetVersion(void) { return fmi3Version; }

PBF_EXPORT fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                                          const fmi3String categories[]) {
    pbf_component *c = (pbf_component *)instance;
    (void)nCategories; (void)categories;
    if (!c) return fmi3Error;
    c->logging = loggingOn ? 1 : 0;
    return fmi3OK;
}

PBF_EXPORT fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
        fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
        fmi3Boolean earlyReturnAllowed, const fmi3ValueReference requiredIntermediateVariables[],
        size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
        fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback intermediateUpdate) {
    (void)instanceName; (void)resourcePath; (void)visible; (void)earlyReturnAllowed;
    (void)requiredIntermediateVariables; (void)nRequiredIntermediateVariables; (void)intermediateUpdate;
    if (!instantiationToken || strcmp(instantiationToken, PBF_GUID) != 0) {
        if (logMessage) logMessage(instanceEnvironment, fmi3Error, "logStatusError", "wrong instantiation token");
        return NULL;
    }
    if (eventModeUsed) {
        if (logMessage) logMessage(instanceEnvironment, fmi3Error, "logStatusError", "this FMU has no event mode");
        return NULL;
    }
    pbf_component *c = (pbf_component *)calloc(1, sizeof(pbf_component));
    if (!c) return NULL;
    c->logger = logMessage;
    c->env = instanceEnvironment;
    c->logging = loggingOn ? 1 : 0;
    c->d.size = sizeof(pbf_data);
    if (@P@_init(&c->d.m) != 0) { pbf_fail(c, "the initial events failed"); free(c); return NULL; }
    c->d.mode = PBF_INSTANTIATED;
    return (fmi3Instance)c;
}

PBF_EXPORT void fmi3FreeInstance(fmi3Instance instance) { free(instance); }

static fmi3Status pbf_restart(pbf_component *c) {
    int rc = @P@_reset(&c->d.m);
    c->d.time = c->d.m.t0;
    c->d.dirty = 0;
    if (rc != 0) { c->d.mode = PBF_ERROR; return pbf_fail(c, @P@_status_message(rc)); }
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined,
        fmi3Float64 tolerance, fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    pbf_component *c = (pbf_component *)instance;
    (void)toleranceDefined; (void)tolerance; (void)stopTimeDefined; (void)stopTime;
    if (!c) return fmi3Error;
    if (c->d.mode != PBF_INSTANTIATED) return pbf_fail(c, "fmi3EnterInitializationMode: not instantiated");
    if (!isfinite(startTime)) return pbf_fail(c, "fmi3EnterInitializationMode: the start time is not finite");
    c->d.m.t0 = startTime;
    c->d.mode = PBF_INIT;
    return pbf_restart(c);
}

PBF_EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (c->d.mode != PBF_INIT) return pbf_fail(c, "fmi3ExitInitializationMode: not in initialization mode");
    fmi3Status status = pbf_restart(c);
    if (status == fmi3OK) c->d.mode = PBF_STEP;
    return status;
}

PBF_EXPORT fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    return c->d.mode == PBF_STEP ? fmi3OK : pbf_fail(c, "fmi3EnterStepMode: no event mode in this FMU");
}

PBF_EXPORT fmi3Status fmi3Terminate(fmi3Instance instance) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    c->d.mode = PBF_TERMINATED;
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3Reset(fmi3Instance instance) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (@P@_init(&c->d.m) != 0) { c->d.mode = PBF_ERROR; return pbf_fail(c, "fmi3Reset: the initial events failed"); }
    c->d.time = 0.0;
    c->d.dirty = 0;
    c->d.mode = PBF_INSTANTIATED;
    return fmi3OK;
}

static int pbf_refresh(pbf_component *c) {
    if (!c->d.dirty) return 0;
    if (c->d.mode == PBF_INIT) return pbf_restart(c) == fmi3OK ? 0 : -1;
    if (c->d.mode != PBF_STEP) return 0;
    double work[PB_NWORK + 1];
    memcpy(work, c->d.m.work, sizeof work);
    @P@_write_inputs(&c->d.m);
    int rc = pb_outputs_impl(c->d.time, c->d.m.x, c->d.m.p, c->d.m.y, work);
    if (rc == 0) c->d.dirty = 0;
    return rc;
}

PBF_EXPORT fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                     size_t nValueReferences, fmi3Float64 values[], size_t nValues) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (nValues != nValueReferences) return pbf_fail(c, "fmi3GetFloat64: every variable is a scalar");
    if (nValueReferences > 0 && c->d.dirty && pbf_refresh(c) != 0) return pbf_fail(c, "fmi3GetFloat64: the outputs failed");
    for (size_t i = 0; i < nValueReferences; ++i) {
        const fmi3ValueReference vr = valueReferences[i];
        if (vr == PBF_NVR) { values[i] = c->d.time; continue; }  /* time, the independent variable */
        if (vr >= PBF_NVR) return pbf_fail(c, "fmi3GetFloat64: unknown value reference");
        const int j = pbf_index[vr];
        switch (pbf_kind[vr]) {
        case 0: case 4: values[i] = c->d.m.p[j]; break;
        case 1: values[i] = c->d.m.u[j]; break;
        case 2: values[i] = c->d.m.y[j]; break;
        case 6: values[i] = pbf_power(c->d.m.y, j, pbf_pair[vr]); break;
        default: values[i] = c->d.m.x[j]; break;
        }
    }
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                     size_t nValueReferences, const fmi3Float64 values[], size_t nValues) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (nValues != nValueReferences) return pbf_fail(c, "fmi3SetFloat64: every variable is a scalar");
    for (size_t i = 0; i < nValueReferences; ++i) {
        const fmi3ValueReference vr = valueReferences[i];
        if (vr >= PBF_NVR) return pbf_fail(c, "fmi3SetFloat64: unknown value reference");
        const int kind = pbf_kind[vr], j = pbf_index[vr];
        if (kind == 0) c->d.m.p[j] = values[i];
        else if (kind == 1) c->d.m.u[j] = values[i];
        else return pbf_fail(c, "fmi3SetFloat64: not settable (an output, a state or a discrete variable)");
        c->d.dirty = 1;
    }
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    pbf_component *c = (pbf_component *)instance;
    if (!c || !FMUState) return fmi3Error;
    return pbf_state_get(&c->d, FMUState) ? pbf_fail(c, "fmi3GetFMUState: out of memory") : fmi3OK;
}

PBF_EXPORT fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) {
    pbf_component *c = (pbf_component *)instance;
    if (!c || !FMUState) return fmi3Error;
    memcpy(&c->d, FMUState, sizeof(pbf_data));
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    (void)instance;
    if (FMUState && *FMUState) { free(*FMUState); *FMUState = NULL; }
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState, size_t *size) {
    (void)FMUState;
    if (!instance || !size) return fmi3Error;
    *size = sizeof(pbf_data);
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState, fmi3Byte serializedState[], size_t size) {
    pbf_component *c = (pbf_component *)instance;
    if (!c || !FMUState || !serializedState) return fmi3Error;
    if (size < sizeof(pbf_data)) return pbf_fail(c, "fmi3SerializeFMUState: the buffer is too small");
    memcpy(serializedState, FMUState, sizeof(pbf_data));
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size,
                                              fmi3FMUState *FMUState) {
    pbf_component *c = (pbf_component *)instance;
    if (!c || !serializedState || !FMUState) return fmi3Error;
    switch (pbf_state_read(serializedState, size, FMUState)) {
    case 0: return fmi3OK;
    case 1: return pbf_fail(c, "fmi3DeserializeFMUState: not a state of this FMU");
    default: return pbf_fail(c, "fmi3DeserializeFMUState: out of memory");
    }
}

PBF_EXPORT fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
        fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
        fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn,
        fmi3Float64 *lastSuccessfulTime) {
    pbf_component *c = (pbf_component *)instance;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!c) return fmi3Error;
    if (eventHandlingNeeded) *eventHandlingNeeded = fmi3False;
    if (terminateSimulation) *terminateSimulation = fmi3False;
    if (earlyReturn) *earlyReturn = fmi3False;
    if (lastSuccessfulTime) *lastSuccessfulTime = c->d.time;
    if (c->d.mode != PBF_STEP) return pbf_fail(c, "fmi3DoStep: not in step mode");
    const double ta = currentCommunicationPoint, h = communicationStepSize;
    if (!(h > 0.0) || !isfinite(h) || !isfinite(ta)) return pbf_fail(c, "fmi3DoStep: the communication step must be finite and > 0");
    if (fabs(ta - c->d.time) > 1e-9 * (fabs(c->d.time) > 1.0 ? fabs(c->d.time) : 1.0))
        return pbf_fail(c, "fmi3DoStep: the communication point is not the FMU's time");
    const double tb = ta + h;
    double fail_t;
    @P@_instance *m = &c->d.m;
    @P@_write_inputs(m);
    int rc = pb_stepper_step(m->method, ta, tb, m->dt, m->x, m->p, m->work, m->g, m->y, &m->n_events, &fail_t);
    m->status = rc;
    if (rc != 0) {
        char message[300];
        snprintf(message, sizeof message, "fmi3DoStep from t = %.17g s: %s; the FMU is left at t = %.17g s",
                 ta, @P@_status_message(rc), ta);
        return pbf_fail(c, message);
    }
    c->d.time = tb;
    c->d.dirty = 0;
    if (lastSuccessfulTime) *lastSuccessfulTime = tb;
    return fmi3OK;
}
"""

_TYPEDEF = re.compile(r"typedef\s+([\w\s\*]+?)\s*\b(fmi3\w+)TYPE\s*\((.*?)\);", re.S)


def stubs(header_folder: Path, implemented=IMPLEMENTED) -> str:
    """Every function of ``fmi3FunctionTypes.h`` not in ``implemented``, as a stub of the same signature."""
    text = (header_folder / "fmi3FunctionTypes.h").read_text()
    out = []
    for ret, name, args in _TYPEDEF.findall(text):
        if name in implemented:
            continue
        ret = " ".join(ret.split())
        args = " ".join(args.split())
        if ret == "void":
            body = ""
        elif ret == "fmi3Instance":
            body = "return NULL;"
        elif ret == "fmi3Status" and "nValueReferences" in args:
            body = "return nValueReferences == 0 ? fmi3OK : fmi3Error;"
        elif ret == "fmi3Status":
            body = "return fmi3Error;"
        else:
            raise RuntimeError(f"fmi3FunctionTypes.h: {name} returns {ret}: no stub for that")
        out.append(f"PBF_EXPORT {ret} {name}({args}) {{ {body} }}")
    return "/* not supported: generated stubs of fmi3FunctionTypes.h */\n" + "\n".join(out) + "\n"


def wrapper_source(prefix: str, variables, token: str, header_folder: Path, *, kind: str = "cs") -> str:
    """The C text of ``PREFIX_fmi3.c``: Co-Simulation, with Model Exchange added for ``kind`` ``me``
    (only) or ``both`` (export/fmi3_me.py)."""
    from . import fmi3_me

    kinds = [KIND_CODES[v.kind] for v in variables]
    indices = [int(v.index) for v in variables]
    head = (f"/* {prefix}_fmi3.c: the FMI 3.0 Co-Simulation interface of {prefix} (powerbond export fmu --fmi 3).\n"
            f" *   cc -shared -fPIC -O2 -std=c99 -fvisibility=hidden -I<folder of fmi3Functions.h> -o {prefix}.so {prefix}_fmi3.c -lm */\n"
            "#include <stdio.h>\n#include <stdlib.h>\n#include <string.h>\n#include <math.h>\n"
            '#include "fmi3Functions.h"\n'
            "#if defined(__GNUC__)\n#define PBF_EXPORT __attribute__((visibility(\"default\")))\n#else\n#define PBF_EXPORT\n#endif\n")
    tables = (f'#include "{prefix}.c"\n\n'
              f'#define PBF_GUID "{token}"\n'
              f"#define PBF_NVR {len(variables)}u\n"
              + _int_array("pbf_kind", kinds, "unsigned char") + _int_array("pbf_index", indices, "int")
              + _int_array("pbf_pair", [int(v.pair) for v in variables], "int") + POWER)
    implemented = IMPLEMENTED | (fmi3_me.IMPLEMENTED if kind != "cs" else set())
    text = head + tables + BODY.replace("@STATE@", STATE_HELPERS).replace("@P@", prefix) + stubs(header_folder, implemented)
    return text if kind == "cs" else fmi3_me.me_source3(text, prefix, allow_cs=kind == "both")


def model_description3(*, model_name: str, identifier: str, variables, description: str, version: str,
                       step_size: float, t_end: float | None, kind: str = "cs") -> str:
    """The FMI 3.0 description (``kind`` ``cs``, ``me`` or ``both``); with Model Exchange the states'
    ``der(NAME)`` (``derivative`` their state's value reference) as ContinuousStateDerivatives and the
    events' ``NAME.indicator`` as EventIndicators."""
    import hashlib
    import uuid
    from xml.sax.saxutils import quoteattr

    rows = []
    for vr, var in enumerate(variables):
        attrs = variable_attributes(var, vr)
        if var.kind == "input":
            attrs.pop("initial", None)
        if var.unit:
            attrs["unit"] = var.unit
        if var.start is not None:
            attrs["start"] = repr(float(var.start))
        if var.derivative is not None:
            attrs["derivative"] = str(var.derivative - 1)   # the state's value reference
        rows.append("    <Float64 " + " ".join(f"{k}={quoteattr(v)}" for k, v in attrs.items()) + "/>")
    outputs = [vr for vr, var in enumerate(variables) if var.kind in ("output", "power")]
    derivatives = [vr for vr, var in enumerate(variables) if var.kind == "derivative"]
    indicators = [vr for vr, var in enumerate(variables) if var.kind == "indicator"]
    structure = ["  <ModelStructure>"]
    structure += [f'    <Output valueReference="{vr}"/>' for vr in outputs]
    structure += [f'    <ContinuousStateDerivative valueReference="{vr}"/>' for vr in derivatives]
    states = [vr for vr, var in enumerate(variables) if var.kind == "state"] if kind != "cs" else []
    structure += [f'    <InitialUnknown valueReference="{vr}"/>' for vr in sorted(outputs + states + derivatives)]
    structure += [f'    <EventIndicator valueReference="{vr}"/>' for vr in indicators]
    structure.append("  </ModelStructure>")
    me_element = [f"  <ModelExchange modelIdentifier={quoteattr(identifier)} canGetAndSetFMUState=\"true\""
                  ' canSerializeFMUState="true" providesDirectionalDerivatives="false"'
                  ' providesAdjointDerivatives="false" needsCompletedIntegratorStep="false"/>'] if kind != "cs" else []
    experiment = 'startTime="0.0"' + (f' stopTime="{float(t_end)!r}"' if t_end else "") + f' stepSize="{float(step_size)!r}"'

    def text(token: str) -> str:
        return "\n".join([
            '<?xml version="1.0" encoding="UTF-8"?>',
            f'<fmiModelDescription fmiVersion="3.0" modelName={quoteattr(model_name)} instantiationToken={quoteattr(token)}'
            f" description={quoteattr(description)} generationTool={quoteattr('powerbond ' + version)}"
            ' variableNamingConvention="flat">',
            *me_element,
            *([] if kind == "me" else [
            f"  <CoSimulation modelIdentifier={quoteattr(identifier)} canHandleVariableCommunicationStepSize=\"true\""
            ' canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false"'
            ' providesAdjointDerivatives="false" providesIntermediateUpdate="false" hasEventMode="false"'
            ' canReturnEarlyAfterIntermediateUpdate="false" maxOutputDerivativeOrder="0"/>']),
            *unit_definitions(variables),
            "  <LogCategories>",
            '    <Category name="logStatusError" description="errors: a failed step, a bad call"/>',
            "  </LogCategories>",
            f"  <DefaultExperiment {experiment}/>",
            "  <ModelVariables>",
            f'    <Float64 name="time" valueReference="{len(variables)}" causality="independent"'
            ' variability="continuous" description="the simulation time [s]"/>',
            *rows,
            "  </ModelVariables>",
            *structure,
            "</fmiModelDescription>",
            "",
        ])

    digest = hashlib.sha256(text("").encode("utf-8")).hexdigest()
    token = "{" + str(uuid.UUID(digest[:32])) + "}"
    return text(token), token


def build_description(identifier: str, source: str) -> str:
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<fmiBuildDescription fmiVersion="3.0">\n'
            f'  <BuildConfiguration modelIdentifier="{identifier}">\n'
            "    <SourceFileSet>\n"
            f'      <SourceFile name="{source}"/>\n'
            "    </SourceFileSet>\n  </BuildConfiguration>\n</fmiBuildDescription>\n")
