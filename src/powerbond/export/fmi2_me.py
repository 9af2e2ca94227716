"""FMI 2.0 Model Exchange on top of the Co-Simulation wrapper (``export_fmu(kind="me"|"both")``, docs/export.md).

``me_source(cs_text, allow_cs=…)`` turns the C text of ``NAME_fmi2.c`` (export/fmi2.py) into one that
also (``both``) or only (``me``) implements Model Exchange, with the generated model functions of
``NAME.c`` (codegen): the right-hand side ``pb_rhs_impl`` (implicit blocks solved by its Newton,
warm-started from the instance's work buffer), the outputs, the event functions ``pb_events_impl``
(``g[k]`` event k's condition, ``g[NEA + k]`` its guard) and ``pb_event_apply_impl``, the breakpoints.

* The continuous states are the model's states (``x``), their derivatives ``der(NAME)`` the RHS.
* Event indicator k is event k's condition ``g[k]`` (an initial event, applied once at the start,
  gives the constant 1). In event mode the event functions are evaluated at the current point and
  event k fires when, against their values at the end of the last event mode, its condition crossed
  in its direction and its guard held at both — the fixed-step runtime's rule (``pb_armed``) with the
  last event as the step's start; the events fired apply in declaration order, once per event mode.
* The breakpoints ``b(p)`` (input tables' knots, time-switched expressions) are time events:
  ``nextEventTime`` is the first breakpoint after the current time.
* Stick–slip friction (lock, unlock, reverse events) is refused at export (fmu.check_model_exchange).
"""

from __future__ import annotations

from powerbond.errors import ModelError, Problem

#: event_directions of the friction's lock / unlock / reverse (runtime.c PB_EVENT_FROM_ZERO, SETTLED, AFTER).
FRICTION_DIRECTIONS = {3: "lock (from zero)", 4: "unlock", 5: "reverse"}
INITIAL = 2

ME_TYPES = r"""
#ifndef PB_FMI2_STANDARD_HEADERS
typedef struct {
    fmi2Boolean newDiscreteStatesNeeded;
    fmi2Boolean terminateSimulation;
    fmi2Boolean nominalsOfContinuousStatesChanged;
    fmi2Boolean valuesOfContinuousStatesChanged;
    fmi2Boolean nextEventTimeDefined;
    fmi2Real nextEventTime;
} fmi2EventInfo;
#endif
#define PBF_EVENT 10   /* Model Exchange: event mode */
#define PBF_CONT 11    /* Model Exchange: continuous-time mode */
"""

#: Event mode, FMI 2.0 and 3.0 alike (``pbf_data`` with ``m``, ``time``, ``zprev``, ``dirty``).
ME_EVENTS = r"""
/* The events of an event mode at d->time: event k fires when, against the event functions at the
 * end of the last event mode (d->zprev), its condition crossed in its direction and its guard holds
 * at both (the runtime's pb_armed); those fired apply in declaration order. *changed: an assignment
 * changed a state; *next: the first breakpoint after the time (HUGE_VAL: none). The model's status. */
static int pbf_me_events(pbf_data *d, int *changed, double *next) {
    @P@_instance *m = &d->m;
    const double t = d->time;
    int rc = 0;
    *changed = 0;
    *next = HUGE_VAL;
    @P@_write_inputs(m);
    if (PB_NEVENT > 0) {
        double gb[2 * PB_NEA], x_before[PB_NXA];
        int fired[PB_NEA], n_fired = 0;
        if ((rc = pb_events_impl(t, m->x, m->p, gb, m->work))) return rc;
        for (int k = 0; k < PB_NEVENT; ++k)
            if (pb_event_direction[k] != PB_EVENT_INITIAL && d->zprev[PB_NEA + k] != 0.0 && gb[PB_NEA + k] != 0.0
                && pb_crossed(pb_event_direction[k], d->zprev[k], gb[k]))
                fired[n_fired++] = k;
        memcpy(x_before, m->x, sizeof(double) * PB_NX);
        for (int j = 0; j < n_fired; ++j) {
            if ((rc = pb_event_apply_impl(fired[j], t, m->x, m->p, m->work))) return rc;
            m->n_events += 1;
        }
        if (!pb_finite_state(m->x)) return PB_ERR_NONFINITE;
        for (int i = 0; i < PB_NX; ++i) if (m->x[i] != x_before[i]) *changed = 1;
        if (n_fired && (rc = pb_events_impl(t, m->x, m->p, gb, m->work))) return rc;
        memcpy(d->zprev, gb, sizeof(double) * 2 * PB_NEA);
        memcpy(m->g, gb, sizeof(double) * 2 * PB_NEA);
    }
    if (PB_NBREAK > 0) {
        double bps[PB_NBREAK + 1];
        const double after = t + 1e-12 * (fabs(t) > 1.0 ? fabs(t) : 1.0);
        int nb = pb_breakpoints(m->p, bps);
        for (int i = 0; i < nb; ++i)
            if (isfinite(bps[i]) && bps[i] > after && bps[i] < *next) *next = bps[i];
    }
    d->dirty = 1;
    return 0;
}
"""

ME_BODY = ME_EVENTS + r"""
/* ---- Model Exchange ---------------------------------------------------------------------------- */
static int pbf_me_refresh(pbf_component *c) {
    @P@_instance *m = &c->d.m;
    @P@_write_inputs(m);
    int rc = pb_outputs_impl(c->d.time, m->x, m->p, m->y, m->work);
    if (rc == 0) rc = pb_rhs_impl(c->d.time, m->x, m->p, c->d.dx, m->work);
    if (rc == 0) c->d.dirty = 0;
    return rc;
}

static int pbf_me_mode(pbf_component *c) {
    return c->d.me && (c->d.mode == PBF_EVENT || c->d.mode == PBF_CONT);
}

PBF_EXPORT fmi2Status fmi2EnterEventMode(fmi2Component comp) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (!pbf_me_mode(c)) return pbf_fail(c, "fmi2EnterEventMode: not a Model Exchange instance after initialization");
    c->d.mode = PBF_EVENT;
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component comp, fmi2EventInfo *info) {
    pbf_component *c = (pbf_component *)comp;
    if (!c || !info) return fmi2Error;
    if (!c->d.me || c->d.mode != PBF_EVENT) return pbf_fail(c, "fmi2NewDiscreteStates: not in event mode");
    int changed;
    double next;
    int rc = pbf_me_events(&c->d, &changed, &next);
    if (rc) {
        char message[300];
        snprintf(message, sizeof message, "fmi2NewDiscreteStates at t = %.17g s: %s", c->d.time, @P@_status_message(rc));
        return pbf_fail(c, message);
    }
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = changed ? fmi2True : fmi2False;
    info->nextEventTimeDefined = next < HUGE_VAL ? fmi2True : fmi2False;
    info->nextEventTime = next < HUGE_VAL ? next : 0.0;
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component comp) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (!pbf_me_mode(c)) return pbf_fail(c, "fmi2EnterContinuousTimeMode: not a Model Exchange instance after initialization");
    c->d.mode = PBF_CONT;
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component comp, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                                  fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation) {
    pbf_component *c = (pbf_component *)comp;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!c || !enterEventMode || !terminateSimulation) return fmi2Error;
    if (!c->d.me || c->d.mode != PBF_CONT) return pbf_fail(c, "fmi2CompletedIntegratorStep: not in continuous-time mode");
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2SetTime(fmi2Component comp, fmi2Real time) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (!c->d.me) return pbf_fail(c, "fmi2SetTime: a Co-Simulation instance");
    if (!isfinite(time)) return pbf_fail(c, "fmi2SetTime: the time is not finite");
    c->d.time = time;
    c->d.dirty = 1;
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component comp, const fmi2Real x[], size_t nx) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (!c->d.me) return pbf_fail(c, "fmi2SetContinuousStates: a Co-Simulation instance");
    if (nx != (size_t)PB_NX || (nx > 0 && !x)) return pbf_fail(c, "fmi2SetContinuousStates: wrong number of states");
    for (size_t i = 0; i < nx; ++i) c->d.m.x[i] = x[i];
    c->d.dirty = 1;
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component comp, fmi2Real x[], size_t nx) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (nx != (size_t)PB_NX || (nx > 0 && !x)) return pbf_fail(c, "fmi2GetContinuousStates: wrong number of states");
    for (size_t i = 0; i < nx; ++i) x[i] = c->d.m.x[i];
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2GetDerivatives(fmi2Component comp, fmi2Real dx[], size_t nx) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (!c->d.me) return pbf_fail(c, "fmi2GetDerivatives: a Co-Simulation instance");
    if (nx != (size_t)PB_NX || (nx > 0 && !dx)) return pbf_fail(c, "fmi2GetDerivatives: wrong number of states");
    @P@_instance *m = &c->d.m;
    @P@_write_inputs(m);
    double d[PB_NXA];
    int rc = pb_rhs_impl(c->d.time, m->x, m->p, d, m->work);
    if (rc) {
        char message[300];
        snprintf(message, sizeof message, "fmi2GetDerivatives at t = %.17g s: %s", c->d.time, @P@_status_message(rc));
        return pbf_fail(c, message);
    }
    for (size_t i = 0; i < nx; ++i) dx[i] = d[i];
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component comp, fmi2Real z[], size_t ni) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (!c->d.me) return pbf_fail(c, "fmi2GetEventIndicators: a Co-Simulation instance");
    if (ni != (size_t)PB_NEVENT || (ni > 0 && !z)) return pbf_fail(c, "fmi2GetEventIndicators: wrong number of event indicators");
    if (PB_NEVENT == 0) return fmi2OK;
    @P@_instance *m = &c->d.m;
    @P@_write_inputs(m);
    double g[2 * PB_NEA];
    int rc = pb_events_impl(c->d.time, m->x, m->p, g, m->work);
    if (rc) return pbf_fail(c, "fmi2GetEventIndicators: the event functions failed");
    for (size_t k = 0; k < ni; ++k) z[k] = pb_event_direction[k] == PB_EVENT_INITIAL ? 1.0 : g[k];
    return fmi2OK;
}

PBF_EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component comp, fmi2Real x_nominal[], size_t nx) {
    pbf_component *c = (pbf_component *)comp;
    if (!c) return fmi2Error;
    if (nx != (size_t)PB_NX || (nx > 0 && !x_nominal)) return pbf_fail(c, "fmi2GetNominalsOfContinuousStates: wrong number of states");
    for (size_t i = 0; i < nx; ++i) x_nominal[i] = 1.0;
    return fmi2OK;
}
"""

# (old text, new text) edits of the Co-Simulation wrapper (export/fmi2.py BODY, after @P@ is replaced)
_EDITS = [
    ("    int mode, dirty;                 /* dirty: an input or parameter set since the outputs were computed */\n",
     "    int mode, dirty;                 /* dirty: an input, parameter, time or state set since the outputs were computed */\n"
     "    int me;                          /* a Model Exchange instance */\n"
     "    double zprev[2 * PB_NEA];        /* ME: the event functions at the end of the last event mode */\n"
     "    double dx[PB_NXA];               /* ME: the derivatives at (time, x) */\n"),
    ("    if (fmuType != fmi2CoSimulation) {\n",
     "    if (!(fmuType == fmi2ModelExchange || (PBF_ALLOW_CS && fmuType == fmi2CoSimulation))) {\n"),
    ('"this FMU implements Co-Simulation only"', "PBF_TYPES_MESSAGE"),
    ("    c->d.mode = PBF_INSTANTIATED;\n    c->d.time = 0.0;\n    return (fmi2Component)c;\n",
     "    c->d.mode = PBF_INSTANTIATED;\n    c->d.time = 0.0;\n    c->d.me = fmuType == fmi2ModelExchange;\n"
     "    return (fmi2Component)c;\n"),
    ("    if (status == fmi2OK) c->d.mode = PBF_STEP;\n",
     "    if (status == fmi2OK) {\n"
     "        c->d.mode = c->d.me ? PBF_EVENT : PBF_STEP;\n"
     "        memcpy(c->d.zprev, c->d.m.g, sizeof c->d.zprev);\n"
     "        if (c->d.me) c->d.dirty = 1;\n"
     "    }\n"),
    ("static int pbf_refresh(pbf_component *c) {\n    if (!c->d.dirty) return 0;\n    if (c->d.mode == PBF_INIT) {\n"
     "        if (pbf_restart(c, \"the initial events\") != fmi2OK) return -1;\n        return 0;\n    }\n",
     "static int pbf_me_refresh(pbf_component *c);\n"
     "static int pbf_refresh(pbf_component *c) {\n    if (!c->d.dirty) return 0;\n    if (c->d.mode == PBF_INIT) {\n"
     "        if (pbf_restart(c, \"the initial events\") != fmi2OK) return -1;\n"
     "        return c->d.me ? pbf_me_refresh(c) : 0;\n    }\n"
     "    if (c->d.me) return pbf_me_refresh(c);\n"),
    ("        case 2: value[i] = c->d.m.y[j]; break;\n",
     "        case 2: value[i] = c->d.m.y[j]; break;\n        case 5: value[i] = c->d.dx[j]; break;\n"),
]


def me_source(cs_text: str, prefix: str, *, allow_cs: bool) -> str:
    """The wrapper text with Model Exchange added (``allow_cs``: Co-Simulation kept too)."""
    text = cs_text
    for old, new in _EDITS:
        if text.count(old) != 1:
            raise RuntimeError(f"the FMI 2.0 wrapper changed: cannot add Model Exchange at {old.strip()[:60]!r}")
        text = text.replace(old, new)
    marker = "\nenum { PBF_INSTANTIATED"
    types_message = ('"this FMU implements Model Exchange and Co-Simulation"' if allow_cs
                     else '"this FMU implements Model Exchange only"')
    head = (ME_TYPES + f"#define PBF_ALLOW_CS {1 if allow_cs else 0}\n"
            f"#define PBF_TYPES_MESSAGE {types_message}\n")
    text = text.replace(marker, "\n" + head + marker, 1)
    return text + ME_BODY.replace("@P@", prefix)


def check_model_exchange(model, system) -> None:
    """A ModelError naming what Model Exchange cannot honour: the friction's stick–slip events."""
    bad = [f"{name} ({FRICTION_DIRECTIONS[d]})" for name, d in zip(system.event_names, system.event_directions)
           if d in FRICTION_DIRECTIONS]
    if bad:
        raise ModelError(Problem(
            f"Model Exchange: the model has stick-slip friction, whose lock and unlock are decided inside the "
            f"fixed-step runtime (events {', '.join(bad)}); export it as Co-Simulation (--kind cs)", "--kind"))
