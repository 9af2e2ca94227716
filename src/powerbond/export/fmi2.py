"""The FMI 2.0 Co-Simulation wrapper of an exported model (``powerbond export fmu``, docs/export.md).

``wrapper_source(prefix, variables, guid)`` is the C text of ``NAME_fmi2.c``: it includes the
standalone export ``NAME.c`` (export/c.py, unchanged) into the same translation unit, so it reaches
the instance's buffers and the runtime's ``pb_stepper_step`` directly, and implements the FMI 2.0
common and Co-Simulation functions on top:

* ``fmi2DoStep(t, h)`` is one ``pb_stepper_step(method, t, t + h, dt)``: the model's breakpoints
  inside split the step and each piece takes ``ceil(len/dt - 1e-9)`` equal steps (events and
  stick–slip inside), the inputs held over it — exactly the steps ``model.simulate(dt=dt,
  output_dt=h)`` takes between two output times; a communication step that is a multiple of ``dt``
  is ``h/dt`` steps of ``dt`` (the stepper's ``substeps``), one that is not is ``ceil(h/dt)`` equal
  steps of ``h/ceil(h/dt) < dt`` (never a step longer than ``dt``, no step of a few ulps);
* ``fmi2Get/SetReal`` by value reference through the tables ``pbf_kind`` / ``pbf_index``
  (parameter, input, output, state, discrete variable);
* ``fmi2Get/SetFMUstate`` and the serialisation copy the instance (plain data);
* the Model Exchange functions are not exported (a CS-only FMU), the Integer, Boolean and String
  accessors accept only empty lists (there are no such variables), input and output derivatives and
  ``fmi2CancelStep`` return ``fmi2Error`` (not supported: the capability flags say so).

The FMI types come from the standard's headers when compiled with ``-DPB_FMI2_STANDARD_HEADERS`` and
their folder on the include path (fmpy's ``c-code``: the export does so when fmpy is installed, which
type-checks every definition against the standard's prototypes); otherwise from the compatible
typedefs below (written from the FMI 2.0 specification, section 2.1), so ``sources/`` builds alone.
"""

from __future__ import annotations

KIND_CODES = {"parameter": 0, "input": 1, "output": 2, "state": 3, "discrete": 4, "derivative": 5, "power": 6,
              "indicator": 7}

TYPES = r"""
#ifdef PB_FMI2_STANDARD_HEADERS
#include "fmi2Functions.h"
#else
/* The FMI 2.0 types (compatible with fmi2TypesPlatform.h and fmi2FunctionTypes.h of the standard). */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
#define fmi2True 1
#define fmi2False 0
#define fmi2TypesPlatform "default"
#define fmi2Version "2.0"
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);
typedef struct {
    const fmi2CallbackLogger logger;
    const fmi2CallbackAllocateMemory allocateMemory;
    const fmi2CallbackFreeMemory freeMemory;
    const fmi2StepFinished stepFinished;
    const fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;
#endif
#if defined(_WIN32)
#define PBF_EXPORT __declspec(dllexport)
#elif defined(__GNUC__)
#define PBF_EXPORT __attribute__((visibility("default")))
#else
#define PBF_EXPORT
#endif
"""

#: The FMU state's C, FMI 2.0 and 3.0 alike (after ``pbf_data``): a state is a copy of the instance's
#: data, whose ``size`` field tells a serialised state of this FMU. 0 ok, 1 not one of its states,
#: 2 out of memory.
STATE_HELPERS = r"""
static int pbf_state_get(const pbf_data *d, void **state) {
    pbf_data *copy = (pbf_data *)(*state ? *state : malloc(sizeof(pbf_data)));
    if (!copy) return 2;
    memcpy(copy, d, sizeof(pbf_data));
    *state = copy;
    return 0;
}

static int pbf_state_read(const void *bytes, size_t size, void **state) {
    pbf_data check;
    if (size != sizeof(pbf_data)) return 1;
    memcpy(&check, bytes, sizeof check);
    if (check.size != sizeof(pbf_data)) return 1;
    return pbf_state_get(&check, state);
}
"""

BODY = r"""
enum { PBF_INSTANTIATED, PBF_INIT, PBF_STEP, PBF_TERMINATED, PBF_ERROR };

typedef struct {
    size_t size;                     /* sizeof(pbf_data): checks a serialised state */
    @P@_instance m;
    double time;                     /* the current communication point */
    int mode, dirty;                 /* dirty: an input or parameter set since the outputs were computed */
} pbf_data;

typedef struct {
    pbf_data d;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    int logging;
    char name[256];
} pbf_component;

static void pbf_log(pbf_component *c, fmi2Status status, const char *message) {
    if (c && c->logger && (c->logging || status >= fmi2Error))
        c->logger(c->env, c->name, status, status >= fmi2Error ? "logStatusError" : "logAll", "%s", message);
}

static fmi2Status pbf_fail(pbf_component *c, const char *message) {
    pbf_log(c, fmi2Error, message);
    return fmi2Error;
}
@STATE@
PBF_EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
PBF_EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

PBF_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean loggingOn, size_t nCategories,
                                          const fmi2String categories[]) {
    pbf_component *c = (pbf_component *)comp;
    (void)nCategories; (void)categories;
    if (!c) return fmi2Error;
    c->logging = loggingOn ? 1 : 0;
    return fmi2OK;
}

PBF_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                                         fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                                         fmi2Boolean visible, fmi2Boolean loggingOn) {
    (void)fmuResourceLocation; (void)visible;
    if (!functions) return NULL;  /* its memory functions are not used (canNotUseMemoryManagementFunctions) */
    if (fmuType != fmi2CoSimulation) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "this FMU implements Co-Simulation only");
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, PBF_GUID) != 0) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "wrong GUID %s (this FMU: %s)", fmuGUID ? fmuGUID : "(null)", PBF_GUID);
        return NULL;
    }
    pbf_component *c = (pbf_component *)calloc(1, sizeof(pbf_component));
    if (!c) return NULL;
    memset(c, 0, sizeof *c);
    c->logger = functions->logger;
    c->env = functions->componentEnvironment;
    c->logging = loggingOn ? 1 : 0;
    strncpy(c->name, instanceName ? instanceName : "@P@", sizeof c->name - 1);
    c->d.size = sizeof(pbf_data);
    if (@P@_init(&c->d.m) != 0) {
        pbf_log(c, fmi2Error, "the initial events failed");
        free(c);
        return NULL;
    }
    c->d.mode = PBF_INSTANTIATED;
    c->d.time = 0.0;
    return (fmi2Component)c;
}

PBF_EXPORT void fmi2FreeInstance(fmi2Component comp) {
    pbf_component *c = (pbf_component *)comp;
    free(c);
}

PBF_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                                          fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    pbf_component *c = (pbf_component *)comp;
    (void)toleranceDefined; (void)tolerance; (void)stopTimeDefined; (void)stopTime;
    if (!c) return fmi2Error;
    if (c->d.mode != PBF_INSTANTIATED) return pbf_fail(c, "fmi2SetupExperiment: only after fmi2Instantiate or fmi2Reset");
    if (!isfinite(startTime)) return pbf_fail(c, "fmi2SetupExperiment: the start time is not finite");
    c->d.m.t0 = startTime;
    c->d.time = startTime;
    return fmi2OK;
}

static fmi2Status pbf_restart(pbf_component *c, const char *where) {
    int rc = @P@_reset(&c->d.m);
    c->d.time = c->d.m.t0;
    c->d.dirty = 0;
    if (rc != 0) {
        char message[300];
        snprintf(message, sizeof message, "%s: %s", where, @P@_status_message(rc));
        c->d.mode = PBF_ERROR;
        return pbf_fail(c, message);
    }
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component comp) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (c->d.mode != PBF_INSTANTIATED) return pbf_fail(c, "fmi2EnterInitializationMode: not instantiated");
    c->d.mode = PBF_INIT;
    return pbf_restart(c, "the initial events");
}

PBF_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component comp) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (c->d.mode != PBF_INIT) return pbf_fail(c, "fmi2ExitInitializationMode: not in initialization mode");
    fmi2Status status = pbf_restart(c, "the initial events");
    if (status == fmi2OK) c->d.mode = PBF_STEP;
    return status;
}

PBF_EXPORT fmi2Status fmi2Terminate(fmi2Component comp) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    c->d.mode = PBF_TERMINATED;
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2Reset(fmi2Component comp) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (@P@_init(&c->d.m) != 0) { c->d.mode = PBF_ERROR; return pbf_fail(c, "fmi2Reset: the initial events failed"); }
    c->d.time = 0.0;
    c->d.dirty = 0;
    c->d.mode = PBF_INSTANTIATED;
    return fmi2OK;
}

/* The outputs at the current time after an input or a parameter was set (direct feedthrough): computed
 * on a copy of the work buffer, so the Newton warm starts the next step starts from are untouched. */
static int pbf_refresh(pbf_component *c) {
    if (!c->d.dirty) return 0;
    if (c->d.mode == PBF_INIT) {
        if (pbf_restart(c, "the initial events") != fmi2OK) return -1;
        return 0;
    }
    double work[PB_NWORK + 1];
    memcpy(work, c->d.m.work, sizeof work);
    @P@_write_inputs(&c->d.m);
    int rc = pb_outputs_impl(c->d.time, c->d.m.x, c->d.m.p, c->d.m.y, work);
    if (rc) return rc;
    c->d.dirty = 0;
    return 0;
}

PBF_EXPORT fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return pbf_fail(c, "fmi2GetReal: NULL arrays");
    if (nvr > 0 && c->d.dirty && pbf_refresh(c) != 0) return pbf_fail(c, "fmi2GetReal: the outputs failed");
    for (size_t i = 0; i < nvr; ++i) {
        if (vr[i] >= PBF_NVR) return pbf_fail(c, "fmi2GetReal: unknown value reference");
        const int j = pbf_index[vr[i]];
        switch (pbf_kind[vr[i]]) {
        case 0: case 4: value[i] = c->d.m.p[j]; break;
        case 1: value[i] = c->d.m.u[j]; break;
        case 2: value[i] = c->d.m.y[j]; break;
        case 6: value[i] = pbf_power(c->d.m.y, j, pbf_pair[vr[i]]); break;
        default: value[i] = c->d.m.x[j]; break;
        }
    }
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (nvr > 0 && (!vr || !value)) return pbf_fail(c, "fmi2SetReal: NULL arrays");
    for (size_t i = 0; i < nvr; ++i) {
        if (vr[i] >= PBF_NVR) return pbf_fail(c, "fmi2SetReal: unknown value reference");
        const int kind = pbf_kind[vr[i]], j = pbf_index[vr[i]];
        if (kind == 0) {
            if (c->d.mode != PBF_INSTANTIATED && c->d.mode != PBF_INIT && !PBF_TUNABLE)
                return pbf_fail(c, "fmi2SetReal: a fixed parameter is set only before initialization");
            c->d.m.p[j] = value[i];
        } else if (kind == 1) {
            c->d.m.u[j] = value[i];
        } else {
            return pbf_fail(c, "fmi2SetReal: not settable (an output, a state or a discrete variable)");
        }
        c->d.dirty = 1;
    }
    return fmi2OK;
}

#define PBF_NO_VARIABLES(FN, T, CONST)                                                                  \
    PBF_EXPORT fmi2Status FN(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, CONST T value[]) { \
        (void)vr; (void)value;                                                                         \
        if (!comp) return fmi2Error;                                                                   \
        return nvr == 0 ? fmi2OK : pbf_fail((pbf_component *)comp, #FN ": this FMU has no such variables"); \
    }
PBF_NO_VARIABLES(fmi2GetInteger, fmi2Integer, )
PBF_NO_VARIABLES(fmi2GetBoolean, fmi2Boolean, )
PBF_NO_VARIABLES(fmi2GetString, fmi2String, )
PBF_NO_VARIABLES(fmi2SetInteger, fmi2Integer, const)
PBF_NO_VARIABLES(fmi2SetBoolean, fmi2Boolean, const)
PBF_NO_VARIABLES(fmi2SetString, fmi2String, const)

PBF_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *state) {
    pbf_component *c = (pbf_component *)comp;
    if (!c || !state) return fmi2Error;
    return pbf_state_get(&c->d, state) ? pbf_fail(c, "fmi2GetFMUstate: out of memory") : fmi2OK;
}

PBF_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate state) {
    pbf_component *c = (pbf_component *)comp;
    if (!c || !state) return fmi2Error;
    memcpy(&c->d, state, sizeof(pbf_data));
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *state) {
    (void)comp;
    if (state && *state) { free(*state); *state = NULL; }
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate state, size_t *size) {
    (void)state;
    if (!comp || !size) return fmi2Error;
    *size = sizeof(pbf_data);
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
    pbf_component *c = (pbf_component *)comp;
    if (!c || !state || !bytes) return fmi2Error;
    if (size < sizeof(pbf_data)) return pbf_fail(c, "fmi2SerializeFMUstate: the buffer is too small");
    memcpy(bytes, state, sizeof(pbf_data));
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state) {
    pbf_component *c = (pbf_component *)comp;
    if (!c || !bytes || !state) return fmi2Error;
    switch (pbf_state_read(bytes, size, state)) {
    case 0: return fmi2OK;
    case 1: return pbf_fail(c, "fmi2DeSerializeFMUstate: not a state of this FMU");
    default: return pbf_fail(c, "fmi2DeSerializeFMUstate: out of memory");
    }
}

PBF_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                                   const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                                   const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
    (void)vUnknown_ref; (void)nUnknown; (void)vKnown_ref; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    return pbf_fail((pbf_component *)comp, "fmi2GetDirectionalDerivative: not supported (providesDirectionalDerivative=false)");
}

PBF_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                                                  const fmi2Integer order[], const fmi2Real value[]) {
    (void)vr; (void)order; (void)value;
    if (!comp) return fmi2Error;
    return nvr == 0 ? fmi2OK : pbf_fail((pbf_component *)comp, "fmi2SetRealInputDerivatives: not supported (maxOutputDerivativeOrder=0, inputs held)");
}

PBF_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                                                   const fmi2Integer order[], fmi2Real value[]) {
    (void)vr; (void)order; (void)value;
    if (!comp) return fmi2Error;
    return nvr == 0 ? fmi2OK : pbf_fail((pbf_component *)comp, "fmi2GetRealOutputDerivatives: not supported");
}

PBF_EXPORT fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                                 fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    pbf_component *c = (pbf_component *)comp;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!c) return fmi2Error;
    if (c->d.mode != PBF_STEP) return pbf_fail(c, "fmi2DoStep: not in step mode (call fmi2ExitInitializationMode)");
    const double ta = currentCommunicationPoint, h = communicationStepSize;
    if (!(h > 0.0) || !isfinite(h) || !isfinite(ta)) return pbf_fail(c, "fmi2DoStep: the communication step must be finite and > 0");
    if (fabs(ta - c->d.time) > 1e-9 * (fabs(c->d.time) > 1.0 ? fabs(c->d.time) : 1.0)) {
        char message[200];
        snprintf(message, sizeof message, "fmi2DoStep: the communication point %.17g is not the FMU's time %.17g", ta, c->d.time);
        return pbf_fail(c, message);
    }
    const double tb = ta + h;
    double fail_t;
    @P@_instance *m = &c->d.m;
    @P@_write_inputs(m);
    int rc = pb_stepper_step(m->method, ta, tb, m->dt, m->x, m->p, m->work, m->g, m->y, &m->n_events, &fail_t);
    m->status = rc;
    if (rc != 0) {
        char message[300];
        snprintf(message, sizeof message, "fmi2DoStep from t = %.17g s (failed at %.17g s): %s; the FMU is left at t = %.17g s",
                 ta, fail_t, @P@_status_message(rc), ta);
        return pbf_fail(c, message);
    }
    c->d.time = tb;
    c->d.dirty = 0;
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2CancelStep(fmi2Component comp) {
    return pbf_fail((pbf_component *)comp, "fmi2CancelStep: fmi2DoStep is synchronous, there is nothing to cancel");
}

PBF_EXPORT fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *value) {
    (void)s; (void)value;
    return comp ? fmi2Discard : fmi2Error;
}

PBF_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value) {
    pbf_component *c = (pbf_component *)comp;
    if (!c || !value) return fmi2Error;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = c->d.time;
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Integer *value) {
    (void)s; (void)value;
    return comp ? fmi2Discard : fmi2Error;
}

PBF_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value) {
    if (!comp || !value) return fmi2Error;
    if (s != fmi2Terminated) return fmi2Discard;
    *value = fmi2False;
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s, fmi2String *value) {
    (void)s; (void)value;
    return comp ? fmi2Discard : fmi2Error;
}
"""


def _int_array(name: str, values: list[int], ctype: str) -> str:
    values = values or [0]
    rows = [", ".join(str(v) for v in values[i:i + 16]) for i in range(0, len(values), 16)]
    return f"static const {ctype} {name}[{len(values)}] = {{\n    " + ",\n    ".join(rows) + "\n};\n"


#: A one-port's power from its e and f among the outputs (kind 6; FMI 2.0 and 3.0 alike).
POWER = ("static inline double pbf_power(const double *y, int e, int pair) {\n"
         "    return (pair > 0 ? 1.0 : -1.0) * y[e] * y[(pair > 0 ? pair : -pair) - 1];\n}\n")


def wrapper_source(prefix: str, variables, guid: str, *, tunable: bool = True) -> str:
    """The C text of ``PREFIX_fmi2.c`` for ``variables`` (in value-reference order: each with
    ``kind`` in KIND_CODES and ``index`` into that kind's buffer) and the FMU's ``guid``."""
    kinds = [KIND_CODES[v.kind] for v in variables]
    indices = [int(v.index) for v in variables]
    head = (f"/* {prefix}_fmi2.c: the FMI 2.0 Co-Simulation interface of {prefix} (powerbond export fmu).\n"
            f" * Build (one translation unit: it includes {prefix}.c):\n"
            f" *   cc -shared -fPIC -O2 -std=c99 -fvisibility=hidden -o {prefix}.so {prefix}_fmi2.c -lm\n"
            " * (add -DPB_FMI2_STANDARD_HEADERS -I<folder of fmi2Functions.h> to use the standard's headers). */\n"
            "#include <stdio.h>\n#include <stdlib.h>\n#include <string.h>\n#include <math.h>\n")
    tables = (f'#include "{prefix}.c"\n\n'
              f'#define PBF_GUID "{guid}"\n'
              f"#define PBF_NVR {len(variables)}u\n"
              f"#define PBF_TUNABLE {1 if tunable else 0}\n"
              "/* per value reference: 0 parameter (p), 1 input (u), 2 output (y), 3 state (x), 4 discrete (p),\n"
              " * 6 a one-port's power: sign * y[index] * y[|pair| - 1] (pair's sign) */\n"
              + _int_array("pbf_kind", kinds, "unsigned char") + _int_array("pbf_index", indices, "int")
              + _int_array("pbf_pair", [int(v.pair) for v in variables], "int") + POWER)
    return head + TYPES + tables + BODY.replace("@STATE@", STATE_HELPERS).replace("@P@", prefix)
