"""Standalone C: ``powerbond export c MODEL --out DIR`` (docs/export.md).

``export_c(model, out_dir, dt=…, method=…, substeps=…)`` writes, for a model named NAME (made a C
identifier):

* ``NAME.c``: the generated model code (codegen/c_source.py) with the fixed C runtime it needs (no
  batches, so no threads), the model's default parameter vector and initial state as constants,
  and the API of ``NAME.h`` on top of ``pb_stepper_start``/``pb_stepper_step`` (runtime.c): one
  ``NAME_step`` is one host step of ``substeps`` integration steps of ``dt``, events and stick–slip
  inside, inputs held, exactly the steps of :class:`powerbond.simulation.stepper.Stepper`;
* ``NAME.h``: the API (no other header than ``<stddef.h>``);
* ``main.c``: an example that reads the inputs from a CSV file (one row per host step, a column per
  input named as the model's input, a ``t``/``time`` column ignored) and writes ``t``, the states
  and the outputs as CSV (``%.17g``: the doubles exactly);
* ``Makefile``: ``make`` builds ``NAME`` (the example) with ``cc -O2 -std=c99`` and ``-lm``; nothing
  of Python.

The parameters are those of the model after ``params`` (evaluated: a parameter defined from others
keeps its value when one of them is set in C); the initial states are evaluated once, here.
"""

from __future__ import annotations

import re
from pathlib import Path

from powerbond.codegen.c_printer import float_literal
from powerbond.codegen.c_source import CSourceWriter, runtime_text
from powerbond.codegen.compiled import FIXED_METHODS
from powerbond.errors import ModelError, Problem

BATCH_MARKER = "/* ---- batches -----"


def c_identifier(name: str) -> str:
    """``name`` as a C identifier (other characters become ``_``; a leading digit gets ``m_``)."""
    ident = re.sub(r"[^0-9A-Za-z_]", "_", name) or "model"
    return "m_" + ident if ident[0].isdigit() else ident


def _c_string(text: str) -> str:
    escaped = "".join(ch if 32 <= ord(ch) < 127 and ch not in '"\\' else f"\\{ord(ch) & 0xFF:03o}"
                      for ch in text)
    return f'"{escaped}"'


def _array(kind: str, name: str, items: list[str], per_line: int = 4) -> str:
    items = items or ["0"]
    rows = [", ".join(items[i:i + per_line]) for i in range(0, len(items), per_line)]
    return f"{kind} {name}[{len(items)}] = {{\n    " + ",\n    ".join(rows) + "\n};\n"


def model_source(program) -> str:
    """The generated C of ``program`` with the runtime but its batch section (threads)."""
    source = CSourceWriter(program).source()
    runtime = runtime_text()
    start = runtime.index(BATCH_MARKER)
    batch = runtime[start:]
    if batch not in source:
        raise RuntimeError("the generated source does not hold the runtime's batch section")
    return source.replace(batch, "/* (the runtime's batches are left out of a standalone export) */\n")


def step_settings(model, *, dt: float | None, method: str | None, substeps: int) -> tuple[float, str, int]:
    """The exported loop's step [s], fixed-step method and sub-steps: given, else the model file's
    (its method if fixed-step, else ``euler-si``; its step, else 1 ms), checked as the stepper's."""
    from powerbond.simulation.stepper import check_step

    settings = model.settings
    if method is None:
        method = settings.method if str(settings.method or "").lower() in FIXED_METHODS else "euler-si"
    if dt is None:
        dt = settings.dt if settings.dt is not None else 1e-3
    return check_step(dt, method, substeps)


def export_c(model, out_dir, *, dt: float | None = None, method: str | None = None, substeps: int = 1,
             params: dict[str, float] | None = None, name: str | None = None) -> list[Path]:
    """Write ``NAME.c``, ``NAME.h``, ``main.c`` and ``Makefile`` into ``out_dir`` (created); returns
    their paths. ``dt`` [s] the integration step (default the model's fixed step, else 1 ms),
    ``method`` ``rk4``, ``euler-si``, ``ros2`` or ``mixed`` (default the model's if fixed-step, else ``euler-si``),
    ``substeps`` integration steps per host step (``NAME_step``). Bad input is a ModelError."""
    from powerbond.simulation.stepper import default_inputs, held_parameters

    dt, method, substeps = step_settings(model, dt=dt, method=method, substeps=substeps)
    prefix = c_identifier(name or model.name)
    system = model.compiled()
    program = model.equations().program
    values = model.parameter_values(params)
    p, slot_a, slot_b = held_parameters(model, system, values)
    if system.law_checks:
        system.check_laws(p)
    u0 = default_inputs(model)
    for a, b, value in zip(slot_a, slot_b, u0):
        p[a] = p[b] = value
    x0 = model.initial_state(system.state_names, values)
    names = system.parameter_names
    discrete = [names.index(n) for n in system.discrete_names if n in names]
    tunable = [0 if n.startswith(("input:", "table:")) or n in system.discrete_names else 1 for n in names]
    inputs = tuple(model.graph.inputs)

    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ModelError(Problem(f"cannot create the folder: {error.strerror or error}", f"--out {out}")) from None
    header = _header(prefix, model, system, inputs, len(p), dt, method, substeps)
    body = model_source(program) + "\n" + _api(prefix, system, inputs, p, x0, slot_a, discrete, tunable, dt,
                                               FIXED_METHODS[method], substeps)
    files = {f"{prefix}.h": header, f"{prefix}.c": body, "main.c": _main(prefix), "Makefile": _makefile(prefix)}
    written = []
    for filename, text in files.items():
        path = out / filename
        path.write_text(text, encoding="utf-8")
        written.append(path)
    return written


def _header(prefix, model, system, inputs, n_p_all, dt, method, substeps) -> str:
    P = prefix.upper()
    lines = [
        f"/* {prefix}.h: the standalone C of the powerbond model '{_comment(model.name)}' (powerbond export c). */",
        f"#ifndef {P}_H",
        f"#define {P}_H",
        "#include <stddef.h>",
        "",
        f"#define {P}_N_STATES {system.n_states}",
        f"#define {P}_N_OUTPUTS {system.n_outputs}",
        f"#define {P}_N_INPUTS {len(inputs)}",
        f"#define {P}_N_PARAMETERS {system.n_parameters}   /* the named entries of the parameter vector */",
        f"#define {P}_N_EVENTS {len(system.event_names)}",
        f"#define {P}_RK4 0",
        f"#define {P}_EULER_SI 1",
        f"#define {P}_METHOD {FIXED_METHODS[method]}   /* the default: {method} */",
        f"#define {P}_DT {float_literal(dt)}   /* the default integration step [s] */",
        f"#define {P}_SUBSTEPS {substeps}   /* the default integration steps per host step */",
        "",
        "/* Names in the order of the arrays the functions read and write (the model's CSV columns). */",
        f"extern const char *const {prefix}_state_names[];",
        f"extern const char *const {prefix}_output_names[];",
        f"extern const char *const {prefix}_input_names[];",
        f"extern const char *const {prefix}_parameter_names[];",
        "",
        f"typedef struct {prefix}_instance {prefix}_instance;",
        "",
        "/* A new instance (malloc): default parameters, inputs at their defaults, the default method and",
        " * step, reset (t = 0, the initial events applied). NULL when out of memory or the initial events fail. */",
        f"{prefix}_instance *{prefix}_new(void);",
        f"void {prefix}_free({prefix}_instance *m);",
        "/* The same on storage of the caller's (size_t {prefix}_instance_size(void) bytes); returns the status. */",
        f"size_t {prefix}_instance_size(void);",
        f"int {prefix}_init({prefix}_instance *m);",
        "/* t = 0, the states at their initial values, the discrete variables at theirs, the Newton warm",
        " * starts zero, the initial events applied, the outputs at t = 0; the parameters and inputs set are",
        " * kept. Returns 0 or a status (below). */",
        f"int {prefix}_reset({prefix}_instance *m);",
        "/* The method (RK4 / EULER_SI), the integration step dt [s] > 0 and substeps >= 1; then a reset. */",
        f"int {prefix}_set_step({prefix}_instance *m, int method, double dt, int substeps);",
        "/* One host step (substeps steps of dt, events inside, the inputs held): 0, or a status and the",
        " * instance as it was before the call. */",
        f"int {prefix}_step({prefix}_instance *m);",
        f"double {prefix}_time(const {prefix}_instance *m);",
        f"const char *{prefix}_status_message(int status);",
        "",
        "/* Parameters by index (0 .. N_PARAMETERS-1) or by name: 0, or -1 for no such parameter, -2 for an",
        " * entry not settable (a table's or input's offset, a discrete variable: events set those). A new",
        " * value takes effect from the next step (the outputs at the current time are not recomputed). */",
        f"int {prefix}_parameter_index(const char *name);",
        f"int {prefix}_set_parameter({prefix}_instance *m, int index, double value);",
        f"int {prefix}_get_parameter(const {prefix}_instance *m, int index, double *value);",
        f"int {prefix}_set_parameter_by_name({prefix}_instance *m, const char *name, double value);",
        f"int {prefix}_get_parameter_by_name(const {prefix}_instance *m, const char *name, double *value);",
        "",
        "/* Inputs (held over the next host steps): by index, all at once (N_INPUTS values), by name. */",
        f"int {prefix}_input_index(const char *name);",
        f"int {prefix}_set_input({prefix}_instance *m, int index, double value);",
        f"void {prefix}_set_inputs({prefix}_instance *m, const double *u);",
        f"int {prefix}_set_input_by_name({prefix}_instance *m, const char *name, double value);",
        "",
        "/* The outputs (N_OUTPUTS) and states (N_STATES) at the current time. set_states replaces the",
        " * states and recomputes the outputs and event functions there (0, or a status). */",
        f"void {prefix}_get_outputs(const {prefix}_instance *m, double *y);",
        f"void {prefix}_get_states(const {prefix}_instance *m, double *x);",
        f"int {prefix}_set_states({prefix}_instance *m, const double *x);",
        f"int {prefix}_output_index(const char *name);",
        f"int {prefix}_state_index(const char *name);",
        f"int {prefix}_n_events(const {prefix}_instance *m);   /* events fired since the reset */",
        "",
        f"#endif /* {P}_H */",
        "",
    ]
    return "\n".join(lines)


def _api(prefix, system, inputs, p, x0, slot_a, discrete, tunable, dt, method_code, substeps) -> str:
    P = prefix.upper()
    n_all = len(p)
    nu = max(len(inputs), 1)
    parts = [
        f"/* ---- {prefix}.h: the API (powerbond export c) ------------------------------------------------ */",
        "#include <stdio.h>",
        f'#include "{prefix}.h"',
        f"#define {P}_NP_ALL {n_all}",
        f"#define {P}_NUA {nu}",
        _array("static const double", f"{prefix}_p_default", [float_literal(v) for v in p]),
        _array("static const double", f"{prefix}_x_default", [float_literal(v) for v in x0]),
        _array("static const int", f"{prefix}_input_slot", [str(int(s)) for s in slot_a]),
        _array("static const int", f"{prefix}_discrete", [str(i) for i in discrete]),
        _array("static const int", f"{prefix}_tunable", [str(v) for v in tunable]),
        _array("const char *const", f"{prefix}_state_names", [_c_string(n) for n in system.state_names] or ['""'], 1),
        _array("const char *const", f"{prefix}_output_names", [_c_string(n) for n in system.output_names] or ['""'], 1),
        _array("const char *const", f"{prefix}_input_names", [_c_string(n) for n in inputs] or ['""'], 1),
        _array("const char *const", f"{prefix}_parameter_names", [_c_string(n) for n in system.parameter_names] or ['""'], 1),
        f"#define {P}_N_DISCRETE {len(discrete)}",
        "",
        f"struct {prefix}_instance {{",
        "    double t0, dt;",
        "    long k;",
        "    int method, substeps, n_events, status;",
        f"    double p[{P}_NP_ALL], x[PB_NXA], work[PB_NWORK + 1], g[2 * PB_NEA], y[PB_NYA], u[{P}_NUA];",
        "};",
        "",
        f"static int {prefix}_find(const char *const *names, int n, const char *name) {{",
        "    for (int i = 0; i < n; ++i) if (strcmp(names[i], name) == 0) return i;",
        "    return -1;",
        "}",
        f"size_t {prefix}_instance_size(void) {{ return sizeof({prefix}_instance); }}",
        f"int {prefix}_init({prefix}_instance *m) {{",
        "    memset(m, 0, sizeof *m);",
        f"    memcpy(m->p, {prefix}_p_default, sizeof(double) * {P}_NP_ALL);",
        f"    for (int i = 0; i < {P}_N_INPUTS; ++i) m->u[i] = m->p[{prefix}_input_slot[i]];",
        f"    m->t0 = 0.0; m->dt = {P}_DT; m->method = {P}_METHOD; m->substeps = {P}_SUBSTEPS;",
        f"    return {prefix}_reset(m);",
        "}",
        f"{prefix}_instance *{prefix}_new(void) {{",
        f"    {prefix}_instance *m = ({prefix}_instance *)malloc(sizeof({prefix}_instance));",
        f"    if (m && {prefix}_init(m) != 0) {{ free(m); m = NULL; }}",
        "    return m;",
        "}",
        f"void {prefix}_free({prefix}_instance *m) {{ free(m); }}",
        f"static void {prefix}_write_inputs({prefix}_instance *m) {{",
        f"    for (int i = 0; i < {P}_N_INPUTS; ++i) m->p[{prefix}_input_slot[i]] = m->p[{prefix}_input_slot[i] + 1] = m->u[i];",
        "}",
        f"int {prefix}_reset({prefix}_instance *m) {{",
        "    m->k = 0; m->n_events = 0;",
        f"    for (int i = 0; i < {P}_N_DISCRETE; ++i) m->p[{prefix}_discrete[i]] = {prefix}_p_default[{prefix}_discrete[i]];",
        f"    memcpy(m->x, {prefix}_x_default, sizeof(double) * PB_NXA);",
        "    memset(m->work, 0, sizeof m->work);",
        "    memset(m->g, 0, sizeof m->g);",
        f"    {prefix}_write_inputs(m);",
        "    m->status = pb_stepper_start(m->t0, m->x, m->p, m->work, m->g, m->y, &m->n_events);",
        "    return m->status;",
        "}",
        f"int {prefix}_set_step({prefix}_instance *m, int method, double dt, int substeps) {{",
        "    if (method < 0 || method > PB_METHOD_LAST || !(dt > 0.0) || !isfinite(dt) || substeps < 1) return PB_ERR_METHOD;",
        "    m->method = method; m->dt = dt; m->substeps = substeps;",
        f"    return {prefix}_reset(m);",
        "}",
        f"double {prefix}_time(const {prefix}_instance *m) {{ return m->t0 + (double)m->k * ((double)m->substeps * m->dt); }}",
        f"int {prefix}_step({prefix}_instance *m) {{",
        "    const double host = (double)m->substeps * m->dt;",
        "    const double ta = m->t0 + (double)m->k * host, tb = m->t0 + (double)(m->k + 1) * host;",
        "    double fail_t;",
        f"    {prefix}_write_inputs(m);",
        "    int rc = pb_stepper_step(m->method, ta, tb, m->dt, m->x, m->p, m->work, m->g, m->y, &m->n_events, &fail_t);",
        "    if (rc == 0) m->k += 1;",
        "    m->status = rc;",
        "    return rc;",
        "}",
        f"const char *{prefix}_status_message(int status) {{",
        "    switch (status) {",
        '    case 0: return "ok";',
        '    case PB_ERR_NONFINITE: return "the state became non-finite (or |x| >= 1e150): the solution blew up";',
        '    case PB_ERR_SINGULAR: return "the matrix I - h J of the semi-implicit Euler step is singular";',
        '    case PB_ERR_NOMEM: return "out of memory";',
        '    case PB_ERR_METHOD: return "unknown integration method or bad step";',
        '    case PB_ERR_ZENO: return "events kept firing without time advancing (chattering)";',
        '    default: return status > 0 ? "Newton iteration did not converge in an implicit block" : "failure";',
        "    }",
        "}",
        f"int {prefix}_parameter_index(const char *name) {{ return {prefix}_find({prefix}_parameter_names, {P}_N_PARAMETERS, name); }}",
        f"int {prefix}_set_parameter({prefix}_instance *m, int index, double value) {{",
        f"    if (index < 0 || index >= {P}_N_PARAMETERS) return -1;",
        f"    if (!{prefix}_tunable[index]) return -2;",
        "    m->p[index] = value;",
        "    return 0;",
        "}",
        f"int {prefix}_get_parameter(const {prefix}_instance *m, int index, double *value) {{",
        f"    if (index < 0 || index >= {P}_N_PARAMETERS) return -1;",
        "    *value = m->p[index];",
        "    return 0;",
        "}",
        f"int {prefix}_set_parameter_by_name({prefix}_instance *m, const char *name, double value) {{",
        f"    return {prefix}_set_parameter(m, {prefix}_parameter_index(name), value);",
        "}",
        f"int {prefix}_get_parameter_by_name(const {prefix}_instance *m, const char *name, double *value) {{",
        f"    return {prefix}_get_parameter(m, {prefix}_parameter_index(name), value);",
        "}",
        f"int {prefix}_input_index(const char *name) {{ return {prefix}_find({prefix}_input_names, {P}_N_INPUTS, name); }}",
        f"int {prefix}_set_input({prefix}_instance *m, int index, double value) {{",
        f"    if (index < 0 || index >= {P}_N_INPUTS) return -1;",
        "    m->u[index] = value;",
        "    return 0;",
        "}",
        f"void {prefix}_set_inputs({prefix}_instance *m, const double *u) {{",
        f"    for (int i = 0; i < {P}_N_INPUTS; ++i) m->u[i] = u[i];",
        "}",
        f"int {prefix}_set_input_by_name({prefix}_instance *m, const char *name, double value) {{",
        f"    return {prefix}_set_input(m, {prefix}_input_index(name), value);",
        "}",
        f"void {prefix}_get_outputs(const {prefix}_instance *m, double *y) {{ for (int i = 0; i < PB_NY; ++i) y[i] = m->y[i]; }}",
        f"void {prefix}_get_states(const {prefix}_instance *m, double *x) {{ for (int i = 0; i < PB_NX; ++i) x[i] = m->x[i]; }}",
        f"int {prefix}_set_states({prefix}_instance *m, const double *x) {{",
        "    for (int i = 0; i < PB_NX; ++i) m->x[i] = x[i];",
        f"    const double t = {prefix}_time(m);",
        f"    {prefix}_write_inputs(m);",
        "    int rc = PB_NEVENT ? pb_events_impl(t, m->x, m->p, m->g, m->work) : 0;",
        "    if (rc == 0) rc = pb_outputs_impl(t, m->x, m->p, m->y, m->work);",
        "    return rc;",
        "}",
        f"int {prefix}_output_index(const char *name) {{ return {prefix}_find({prefix}_output_names, {P}_N_OUTPUTS, name); }}",
        f"int {prefix}_state_index(const char *name) {{ return {prefix}_find({prefix}_state_names, {P}_N_STATES, name); }}",
        f"int {prefix}_n_events(const {prefix}_instance *m) {{ return m->n_events; }}",
        "",
    ]
    return "\n".join(parts)


def _main(prefix: str) -> str:
    P = prefix.upper()
    return f'''/* main.c: drive {prefix} from a CSV of inputs (powerbond export c).
 *
 *   ./{prefix} [INPUTS.csv|-] [OUTPUTS.csv]
 *
 * INPUTS (default stdin): a header naming columns, one row per host step; a column named as an input
 * of the model sets it for that host step (held over it); a column t or time is ignored; any other
 * column is an error. The first row's inputs also give the outputs at t = 0. OUTPUTS (default stdout):
 * t, the states, the outputs; the first row at t = 0, then one row after each host step (%.17g).
 * Exit status: 0 ok, 1 a step failed (the rows so far are written), 2 bad input. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "{prefix}.h"

#define LINE_CAP 1048576
#define FIELD_CAP 4096

static int split(char *line, char **fields) {{
    int n = 0;
    size_t len = strlen(line);
    while (len > 0 && (line[len - 1] == '\\n' || line[len - 1] == '\\r')) line[--len] = '\\0';
    char *start = line;
    for (;;) {{
        char *comma = strchr(start, ',');
        if (n < FIELD_CAP) fields[n++] = start;
        if (!comma) break;
        *comma = '\\0';
        start = comma + 1;
    }}
    for (int i = 0; i < n; ++i) {{  /* trim blanks and quotes */
        char *f = fields[i];
        while (*f == ' ' || *f == '\\t' || *f == '"') ++f;
        char *e = f + strlen(f);
        while (e > f && (e[-1] == ' ' || e[-1] == '\\t' || e[-1] == '"')) *--e = '\\0';
        fields[i] = f;
    }}
    return n;
}}

static void write_row(FILE *out, const {prefix}_instance *m) {{
    double x[{P}_N_STATES + 1], y[{P}_N_OUTPUTS + 1];
    {prefix}_get_states(m, x);
    {prefix}_get_outputs(m, y);
    fprintf(out, "%.17g", {prefix}_time(m));
    for (int i = 0; i < {P}_N_STATES; ++i) fprintf(out, ",%.17g", x[i]);
    for (int i = 0; i < {P}_N_OUTPUTS; ++i) fprintf(out, ",%.17g", y[i]);
    fputc('\\n', out);
}}

int main(int argc, char **argv) {{
    FILE *in = stdin, *out = stdout;
    if (argc > 1 && strcmp(argv[1], "-") != 0 && !(in = fopen(argv[1], "r"))) {{
        fprintf(stderr, "{prefix}: cannot read %s\\n", argv[1]);
        return 2;
    }}
    if (argc > 2 && !(out = fopen(argv[2], "w"))) {{
        fprintf(stderr, "{prefix}: cannot write %s\\n", argv[2]);
        return 2;
    }}
    char *line = (char *)malloc(LINE_CAP);
    char **fields = (char **)malloc(sizeof(char *) * FIELD_CAP);
    int *column = (int *)malloc(sizeof(int) * FIELD_CAP);
    {prefix}_instance *m = {prefix}_new();
    if (!line || !fields || !column || !m) {{
        fprintf(stderr, "{prefix}: out of memory, or the initial events failed\\n");
        return 1;
    }}
    if (!fgets(line, LINE_CAP, in)) {{
        fprintf(stderr, "{prefix}: no header line\\n");
        return 2;
    }}
    int n_columns = split(line, fields);
    for (int c = 0; c < n_columns; ++c) {{
        column[c] = -1;
        if (strcmp(fields[c], "t") == 0 || strcmp(fields[c], "time") == 0) continue;
        column[c] = {prefix}_input_index(fields[c]);
        if (column[c] < 0) {{
            fprintf(stderr, "{prefix}: column '%s' is not an input of the model (inputs:", fields[c]);
            for (int i = 0; i < {P}_N_INPUTS; ++i) fprintf(stderr, " %s", {prefix}_input_names[i]);
            fprintf(stderr, ")\\n");
            return 2;
        }}
    }}
    fprintf(out, "t");
    for (int i = 0; i < {P}_N_STATES; ++i) fprintf(out, ",%s", {prefix}_state_names[i]);
    for (int i = 0; i < {P}_N_OUTPUTS; ++i) fprintf(out, ",%s", {prefix}_output_names[i]);
    fputc('\\n', out);
    long row = 0;
    while (fgets(line, LINE_CAP, in)) {{
        if (line[0] == '\\n' || line[0] == '\\r' || line[0] == '\\0') continue;
        int n = split(line, fields);
        if (n != n_columns) {{
            fprintf(stderr, "{prefix}: row %ld has %d fields, the header %d\\n", row + 2, n, n_columns);
            return 2;
        }}
        for (int c = 0; c < n; ++c) {{
            if (column[c] < 0) continue;
            char *end;
            double v = strtod(fields[c], &end);
            if (end == fields[c] || *end != '\\0') {{
                fprintf(stderr, "{prefix}: row %ld, column %d: not a number: '%s'\\n", row + 2, c + 1, fields[c]);
                return 2;
            }}
            {prefix}_set_input(m, column[c], v);
        }}
        if (row == 0) {{
            int rc = {prefix}_reset(m);  /* the outputs at t = 0 with the first row's inputs */
            if (rc) {{ fprintf(stderr, "{prefix}: at the start: %s\\n", {prefix}_status_message(rc)); return 1; }}
            write_row(out, m);
        }}
        int rc = {prefix}_step(m);
        if (rc) {{
            fprintf(stderr, "{prefix}: host step from t = %g s: %s\\n", {prefix}_time(m), {prefix}_status_message(rc));
            return 1;
        }}
        write_row(out, m);
        ++row;
    }}
    if (out != stdout) fclose(out);
    {prefix}_free(m);
    free(line); free(fields); free(column);
    return 0;
}}
'''


def _makefile(prefix: str) -> str:
    return (f"# Builds the example {prefix} (main.c + {prefix}.c) with a C99 compiler; nothing of Python.\n"
            "CC ?= cc\n"
            "CFLAGS ?= -O2 -std=c99\n"
            "LDLIBS = -lm\n\n"
            f"all: {prefix}\n\n"
            f"{prefix}: main.o {prefix}.o\n"
            f"\t$(CC) $(CFLAGS) -o $@ main.o {prefix}.o $(LDLIBS)\n\n"
            f"main.o: main.c {prefix}.h\n"
            "\t$(CC) $(CFLAGS) -c main.c\n\n"
            f"{prefix}.o: {prefix}.c {prefix}.h\n"
            f"\t$(CC) $(CFLAGS) -c {prefix}.c\n\n"
            f"lib{prefix}.a: {prefix}.o\n"
            "\tar rcs $@ $^\n\n"
            "clean:\n"
            f"\trm -f {prefix} main.o {prefix}.o lib{prefix}.a\n\n"
            ".PHONY: all clean\n")


def _comment(text: str) -> str:
    clean = "".join(ch if 32 <= ord(ch) < 127 else "?" for ch in str(text))
    return clean.replace("*/", "* /").replace("/*", "/ *")
