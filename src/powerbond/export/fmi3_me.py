"""FMI 3.0 Model Exchange on top of the FMI 3.0 Co-Simulation wrapper (``export_fmu(fmi=3, kind="me"|"both")``).

The same model of Model Exchange as FMI 2.0's (export/fmi2_me.py: the continuous states are the
model's states, their derivatives the right-hand side, event indicator k event k's condition, the
events fired at an event mode by the runtime's rule against the last event mode, the breakpoints
time events; stick–slip friction refused), on the FMI 3.0 API: ``fmi3InstantiateModelExchange``,
``fmi3EnterEventMode``, ``fmi3UpdateDiscreteStates``, ``fmi3EnterContinuousTimeMode``,
``fmi3CompletedIntegratorStep``, ``fmi3SetTime``, ``fmi3Set/GetContinuousStates``,
``fmi3GetContinuousStateDerivatives``, ``fmi3GetEventIndicators``,
``fmi3GetNominalsOfContinuousStates`` and the two counts. After ``fmi3ExitInitializationMode`` a
Model Exchange instance is in event mode (the standard's state machine). FMI 3.0 names its event
indicators as variables: ``NAME.indicator`` (kind 7), each its event's condition.
"""

from __future__ import annotations

from .fmi2_me import ME_EVENTS

#: The functions this module implements (no stub is generated for them).
IMPLEMENTED = {
    "fmi3InstantiateModelExchange", "fmi3EnterEventMode", "fmi3UpdateDiscreteStates", "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep", "fmi3SetTime", "fmi3SetContinuousStates", "fmi3GetContinuousStates",
    "fmi3GetContinuousStateDerivatives", "fmi3GetEventIndicators", "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators", "fmi3GetNumberOfContinuousStates",
}

ME_BODY = ME_EVENTS + r"""
/* ---- Model Exchange (FMI 3.0) ------------------------------------------------------------------ */
static int pbf_me_refresh(pbf_component *c) {
    @P@_instance *m = &c->d.m;
    @P@_write_inputs(m);
    int rc = pb_outputs_impl(c->d.time, m->x, m->p, m->y, m->work);
    if (rc == 0) rc = pb_rhs_impl(c->d.time, m->x, m->p, c->d.dx, m->work);
    if (rc == 0 && PB_NEVENT > 0) {
        double g[2 * PB_NEA];
        rc = pb_events_impl(c->d.time, m->x, m->p, g, m->work);
        for (int k = 0; rc == 0 && k < PB_NEVENT; ++k) c->d.z[k] = pb_event_direction[k] == PB_EVENT_INITIAL ? 1.0 : g[k];
    }
    if (rc == 0) c->d.dirty = 0;
    return rc;
}

static int pbf_me_mode(pbf_component *c) { return c->d.me && (c->d.mode == PBF_EVENT || c->d.mode == PBF_CONT); }

PBF_EXPORT fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
        fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment,
        fmi3LogMessageCallback logMessage) {
    (void)instanceName; (void)resourcePath; (void)visible;
    if (!instantiationToken || strcmp(instantiationToken, PBF_GUID) != 0) {
        if (logMessage) logMessage(instanceEnvironment, fmi3Error, "logStatusError", "wrong instantiation token");
        return NULL;
    }
    pbf_component *c = (pbf_component *)calloc(1, sizeof(pbf_component));
    if (!c) return NULL;
    c->logger = logMessage;
    c->env = instanceEnvironment;
    c->logging = loggingOn ? 1 : 0;
    c->d.size = sizeof(pbf_data);
    c->d.me = 1;
    if (@P@_init(&c->d.m) != 0) { pbf_fail(c, "the initial events failed"); free(c); return NULL; }
    c->d.mode = PBF_INSTANTIATED;
    return (fmi3Instance)c;
}

PBF_EXPORT fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (!pbf_me_mode(c)) return pbf_fail(c, "fmi3EnterEventMode: not a Model Exchange instance after initialization");
    c->d.mode = PBF_EVENT;
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
        fmi3Boolean *terminateSimulation, fmi3Boolean *nominalsOfContinuousStatesChanged,
        fmi3Boolean *valuesOfContinuousStatesChanged, fmi3Boolean *nextEventTimeDefined, fmi3Float64 *nextEventTime) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (!c->d.me || c->d.mode != PBF_EVENT) return pbf_fail(c, "fmi3UpdateDiscreteStates: not in event mode");
    int changed;
    double next;
    int rc = pbf_me_events(&c->d, &changed, &next);
    if (rc) {
        char message[300];
        snprintf(message, sizeof message, "fmi3UpdateDiscreteStates at t = %.17g s: %s", c->d.time, @P@_status_message(rc));
        return pbf_fail(c, message);
    }
    if (discreteStatesNeedUpdate) *discreteStatesNeedUpdate = fmi3False;
    if (terminateSimulation) *terminateSimulation = fmi3False;
    if (nominalsOfContinuousStatesChanged) *nominalsOfContinuousStatesChanged = fmi3False;
    if (valuesOfContinuousStatesChanged) *valuesOfContinuousStatesChanged = changed ? fmi3True : fmi3False;
    if (nextEventTimeDefined) *nextEventTimeDefined = next < HUGE_VAL ? fmi3True : fmi3False;
    if (nextEventTime) *nextEventTime = next < HUGE_VAL ? next : 0.0;
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (!pbf_me_mode(c)) return pbf_fail(c, "fmi3EnterContinuousTimeMode: not a Model Exchange instance after initialization");
    c->d.mode = PBF_CONT;
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                                  fmi3Boolean *enterEventMode, fmi3Boolean *terminateSimulation) {
    pbf_component *c = (pbf_component *)instance;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!c || !enterEventMode || !terminateSimulation) return fmi3Error;
    if (!c->d.me || c->d.mode != PBF_CONT) return pbf_fail(c, "fmi3CompletedIntegratorStep: not in continuous-time mode");
    *enterEventMode = fmi3False;
    *terminateSimulation = fmi3False;
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (!c->d.me) return pbf_fail(c, "fmi3SetTime: a Co-Simulation instance");
    if (!isfinite(time)) return pbf_fail(c, "fmi3SetTime: the time is not finite");
    c->d.time = time;
    c->d.dirty = 1;
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 continuousStates[], size_t nContinuousStates) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (!c->d.me) return pbf_fail(c, "fmi3SetContinuousStates: a Co-Simulation instance");
    if (nContinuousStates != (size_t)PB_NX || (nContinuousStates > 0 && !continuousStates))
        return pbf_fail(c, "fmi3SetContinuousStates: wrong number of states");
    for (size_t i = 0; i < nContinuousStates; ++i) c->d.m.x[i] = continuousStates[i];
    c->d.dirty = 1;
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 continuousStates[], size_t nContinuousStates) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (nContinuousStates != (size_t)PB_NX || (nContinuousStates > 0 && !continuousStates))
        return pbf_fail(c, "fmi3GetContinuousStates: wrong number of states");
    for (size_t i = 0; i < nContinuousStates; ++i) continuousStates[i] = c->d.m.x[i];
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[], size_t nContinuousStates) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (!c->d.me) return pbf_fail(c, "fmi3GetContinuousStateDerivatives: a Co-Simulation instance");
    if (nContinuousStates != (size_t)PB_NX || (nContinuousStates > 0 && !derivatives))
        return pbf_fail(c, "fmi3GetContinuousStateDerivatives: wrong number of states");
    if (c->d.dirty && pbf_refresh(c) != 0) {
        char message[300];
        snprintf(message, sizeof message, "fmi3GetContinuousStateDerivatives at t = %.17g s: the model failed", c->d.time);
        return pbf_fail(c, message);
    }
    for (size_t i = 0; i < nContinuousStates; ++i) derivatives[i] = c->d.dx[i];
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[], size_t nEventIndicators) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (!c->d.me) return pbf_fail(c, "fmi3GetEventIndicators: a Co-Simulation instance");
    if (nEventIndicators != (size_t)PB_NEVENT || (nEventIndicators > 0 && !eventIndicators))
        return pbf_fail(c, "fmi3GetEventIndicators: wrong number of event indicators");
    if (PB_NEVENT == 0) return fmi3OK;
    if (c->d.dirty && pbf_refresh(c) != 0) return pbf_fail(c, "fmi3GetEventIndicators: the event functions failed");
    for (size_t k = 0; k < nEventIndicators; ++k) eventIndicators[k] = c->d.z[k];
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[], size_t nContinuousStates) {
    pbf_component *c = (pbf_component *)instance;
    if (!c) return fmi3Error;
    if (nContinuousStates != (size_t)PB_NX || (nContinuousStates > 0 && !nominals))
        return pbf_fail(c, "fmi3GetNominalsOfContinuousStates: wrong number of states");
    for (size_t i = 0; i < nContinuousStates; ++i) nominals[i] = 1.0;
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *nEventIndicators) {
    if (!instance || !nEventIndicators) return fmi3Error;
    *nEventIndicators = (size_t)PB_NEVENT;
    return fmi3OK;
}

PBF_EXPORT fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *nContinuousStates) {
    if (!instance || !nContinuousStates) return fmi3Error;
    *nContinuousStates = (size_t)PB_NX;
    return fmi3OK;
}
"""

# (old text, new text) edits of the FMI 3.0 Co-Simulation wrapper (export/fmi3.py BODY, @P@ replaced)
_EDITS = [
    ("    int mode, dirty;\n} pbf_data;\n",
     "    int mode, dirty;\n"
     "    int me;                          /* a Model Exchange instance */\n"
     "    double zprev[2 * PB_NEA];        /* ME: the event functions at the end of the last event mode */\n"
     "    double dx[PB_NXA];               /* ME: the derivatives at (time, x) */\n"
     "    double z[PB_NEA];                /* ME: the event indicators at (time, x) */\n"
     "} pbf_data;\n"),
    ("enum { PBF_INSTANTIATED, PBF_INIT, PBF_STEP, PBF_TERMINATED, PBF_ERROR };\n",
     "enum { PBF_INSTANTIATED, PBF_INIT, PBF_STEP, PBF_TERMINATED, PBF_ERROR, PBF_EVENT, PBF_CONT };\n"),
    ("    if (eventModeUsed) {\n",
     "    if (!PBF_ALLOW_CS) {\n"
     "        if (logMessage) logMessage(instanceEnvironment, fmi3Error, \"logStatusError\",\n"
     "                                   \"this FMU implements Model Exchange only\");\n"
     "        return NULL;\n"
     "    }\n"
     "    if (eventModeUsed) {\n"),
    ("    if (status == fmi3OK) c->d.mode = PBF_STEP;\n",
     "    if (status == fmi3OK) {\n"
     "        c->d.mode = c->d.me ? PBF_EVENT : PBF_STEP;\n"
     "        memcpy(c->d.zprev, c->d.m.g, sizeof c->d.zprev);\n"
     "        if (c->d.me) c->d.dirty = 1;\n"
     "    }\n"),
    ("static int pbf_refresh(pbf_component *c) {\n    if (!c->d.dirty) return 0;\n"
     "    if (c->d.mode == PBF_INIT) return pbf_restart(c) == fmi3OK ? 0 : -1;\n",
     "static int pbf_me_refresh(pbf_component *c);\n"
     "static int pbf_refresh(pbf_component *c) {\n    if (!c->d.dirty) return 0;\n"
     "    if (c->d.mode == PBF_INIT) {\n"
     "        if (pbf_restart(c) != fmi3OK) return -1;\n"
     "        return c->d.me ? pbf_me_refresh(c) : 0;\n    }\n"
     "    if (c->d.me) return pbf_me_refresh(c);\n"),
    ("        case 2: values[i] = c->d.m.y[j]; break;\n",
     "        case 2: values[i] = c->d.m.y[j]; break;\n"
     "        case 5: values[i] = c->d.dx[j]; break;\n"
     "        case 7: values[i] = c->d.z[j]; break;\n"),
]


def me_source3(cs_text: str, prefix: str, *, allow_cs: bool) -> str:
    """The FMI 3.0 wrapper text with Model Exchange added (``allow_cs``: Co-Simulation kept too);
    ``cs_text`` is export/fmi3.py's, built with this module's functions left out of the stubs."""
    text = cs_text
    for old, new in _EDITS:
        if text.count(old) != 1:
            raise RuntimeError(f"the FMI 3.0 wrapper changed: cannot add Model Exchange at {old.strip()[:60]!r}")
        text = text.replace(old, new)
    marker = "/* not supported: generated stubs of fmi3FunctionTypes.h */"
    head = f"#define PBF_ALLOW_CS {1 if allow_cs else 0}\n"
    text = text.replace("\nenum { PBF_INSTANTIATED", "\n" + head + "enum { PBF_INSTANTIATED", 1)
    return text.replace(marker, ME_BODY.replace("@P@", prefix) + marker, 1)
