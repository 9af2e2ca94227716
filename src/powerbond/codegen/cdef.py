"""The C signatures of a generated library, for ``cffi.FFI().cdef`` (importable without sympy)."""

CDEF = """
int pb_dimensions(int *out);
const char *pb_description(void);
int pb_rhs(double t, const double *x, const double *p, double *dx, double *work);
int pb_outputs(double t, const double *x, const double *p, double *y, double *work);
int pb_jacobian(double t, const double *x, const double *p, double *J, double *work);
int pb_breakpoints(const double *p, double *out);
int pb_events(double t, const double *x, const double *p, double *g, double *work);
int pb_event_apply(int k, double t, double *x, double *p, double *work);
int pb_integrate(int method, int n_stops, const double *stops, const int *is_output, double dt_max, double *x,
                 double *p, double *work, double *out_x, double *out_y, const int *keep, int n_keep,
                 double *fail_t, int *n_written, double *log_t, int *log_k, int log_cap, int *n_log);
int pb_batch(int method, int n_times, const double *times, double dt_max, int n_sets, int n_head,
             const double *heads, int n_p, const double *p_base, const double *x0, const int *skip, int n_vars,
             int n_step_vars, const int *var_a, const int *var_b, const double *var_scale, int n_metrics,
             const int *metric_var, const int *metric_red, double *metrics, int n_series, const int *series_var,
             double *series, int n_rows, int *status, double *fail_t, int *n_events, int n_threads, int *control);
int pb_stepper_start(double t0, double *x, double *p, double *work, double *g, double *y, int *n_log);
int pb_stepper_step(int method, double ta, double tb, double dt, double *x, double *p, double *work, double *g,
                    double *y, int *n_log, double *fail_t);
"""
