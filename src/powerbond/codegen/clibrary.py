"""The C backend of :class:`~powerbond.codegen.compiled.CompiledSystem`: a generated library's
``pb_*`` functions called through cffi (ABI mode) on numpy buffers."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from powerbond.codegen.compiled import DIMENSIONS


class CLibrary:
    """The C backend: thin cffi ABI-mode calls on numpy buffers (the signatures parsed once per cache:
    codegen/ffi.py)."""

    def __init__(self, path: Path):
        from powerbond.codegen.ffi import interface

        self._ffi = ffi = interface(path.parent)
        self._lib = ffi.dlopen(str(path))
        self._path = path

    def _d(self, a: np.ndarray):
        return self._ffi.from_buffer("double[]", a)

    def dimensions(self) -> tuple[int, ...]:
        out = self._ffi.new("int[]", len(DIMENSIONS))
        return tuple(out[0:min(self._lib.pb_dimensions(out), len(DIMENSIONS))])

    def description(self) -> str:
        return self._ffi.string(self._lib.pb_description()).decode("ascii", "replace")

    def rhs(self, t, x, p, dx, work):
        return self._lib.pb_rhs(t, self._d(x), self._d(p), self._d(dx), self._d(work))

    def outputs(self, t, x, p, y, work):
        return self._lib.pb_outputs(t, self._d(x), self._d(p), self._d(y), self._d(work))

    def jacobian(self, t, x, p, J, work):
        return self._lib.pb_jacobian(t, self._d(x), self._d(p), self._d(J), self._d(work))

    def breakpoints(self, p, out):
        return self._lib.pb_breakpoints(self._d(p), self._d(out))

    def events(self, t, x, p, g, work):
        return self._lib.pb_events(t, self._d(x), self._d(p), self._d(g), self._d(work))

    def event_apply(self, k, t, x, p, work):
        return self._lib.pb_event_apply(k, t, self._d(x), self._d(p), self._d(work))

    def has_batch(self) -> bool:
        try:
            self._lib.pb_batch
        except AttributeError:  # a library built before batches (not loaded: FORMAT_VERSION)
            return False
        return True

    def batch(self, code, times, dt, heads, p_base, x0, skip, variables, metric_var, metric_red, metrics,
              series_var, series, status, fail_t, n_events, threads, control):
        ffi = self._ffi

        def i(a):
            return ffi.from_buffer("int[]", a)

        return self._lib.pb_batch(code, len(times), self._d(times), dt, heads.shape[0], heads.shape[1],
                                  self._d(heads), len(p_base), self._d(p_base), self._d(x0), i(skip),
                                  len(variables.a), variables.n_step, i(variables.a), i(variables.b),
                                  self._d(variables.scale), len(metric_var), i(metric_var), i(metric_red),
                                  self._d(metrics), len(series_var), i(series_var), self._d(series),
                                  series.shape[1], i(status), self._d(fail_t), i(n_events), threads, i(control))

    def has_stepper(self) -> bool:
        try:
            self._lib.pb_stepper_step
        except AttributeError:  # a library built before the stepper (not loaded: FORMAT_VERSION)
            return False
        return True

    def stepper_calls(self, x, p, work, g, y):
        """``(start(t0), step(method, ta, tb, dt))`` bound to these buffers (cffi pointers made
        once: a host step is one C call and no allocation); each returns ``(status, fail_t)``;
        ``events[0]`` counts the events fired."""
        ffi, lib = self._ffi, self._lib
        bx, bp, bw, bg, by = (ffi.from_buffer("double[]", a) for a in (x, p, work, g, y))
        n_log, fail_t = ffi.new("int *"), ffi.new("double *")
        step_c, start_c = lib.pb_stepper_step, lib.pb_stepper_start

        def start(t0):
            return start_c(t0, bx, bp, bw, bg, by, n_log), t0

        def step(method, ta, tb, dt):
            return step_c(method, ta, tb, dt, bx, bp, bw, bg, by, n_log, fail_t), fail_t[0]

        return start, step, n_log

    def integrate(self, code, stops, flags, dt, x, p, work, out_x, out_y, keep, log_t, log_k):
        ffi = self._ffi
        fail_t = ffi.new("double *")
        n_written = ffi.new("int *")
        n_log = ffi.new("int *")
        status = self._lib.pb_integrate(code, len(stops), self._d(stops), ffi.from_buffer("int[]", flags), dt,
                                        self._d(x), self._d(p), self._d(work), self._d(out_x), self._d(out_y),
                                        *keep_arguments(ffi, keep), fail_t, n_written, self._d(log_t),
                                        ffi.from_buffer("int[]", log_k), len(log_t), n_log)
        return status, n_written[0], fail_t[0], n_log[0]


def keep_arguments(ffi, keep: np.ndarray | None) -> tuple:
    """``keep, n_keep`` of pb_integrate: NULL for every output, else the indices (a non-NULL pointer
    with n_keep 0 for none)."""
    if keep is None:
        return ffi.NULL, -1
    return (ffi.from_buffer("int[]", keep) if keep.size else ffi.new("int[1]")), int(keep.size)
