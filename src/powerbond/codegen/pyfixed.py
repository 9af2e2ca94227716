"""Fixed-step loops of the Python backend, mirroring ``pb_integrate`` in ``runtime.c``.

Between consecutive stops ``ta < tb``: ``n = ceil(len/dt - 1e-9)`` equal steps; inside a step from
``a`` to ``b`` the right-hand side sees time clamped to ``[nextafter(a, +inf), nextafter(b, -inf)]``.

* RK4: ``x+ = x + h/6 (k1 + 2 k2 + 2 k3 + k4)``;
* semi-implicit Euler: ``x+ = x + h (I - h J(t, x))^-1 f(t, x)``.
"""

from __future__ import annotations

import math

import numpy as np

from powerbond.codegen.compiled import ERR_METHOD, ERR_NONFINITE, ERR_SINGULAR

STATE_LIMIT = 1e150


def _finite(x) -> bool:
    return all(abs(v) < STATE_LIMIT for v in x)


def _step(mod, method, ta, tb, x, p, work):
    """One step; returns ``(status, new_x)``."""
    h = tb - ta
    lo, hi = math.nextafter(ta, math.inf), math.nextafter(tb, -math.inf)
    if lo > hi:
        lo = hi = 0.5 * (ta + tb)
    if method == 0:
        tm = min(max(ta + 0.5 * h, lo), hi)
        k1, s = mod.rhs_list(lo, x, p, work)
        if s:
            return s, x
        k2, s = mod.rhs_list(tm, [xi + 0.5 * h * k for xi, k in zip(x, k1)], p, work)
        if s:
            return s, x
        k3, s = mod.rhs_list(tm, [xi + 0.5 * h * k for xi, k in zip(x, k2)], p, work)
        if s:
            return s, x
        k4, s = mod.rhs_list(hi, [xi + h * k for xi, k in zip(x, k3)], p, work)
        if s:
            return s, x
        xn = [xi + (h / 6.0) * (a + 2.0 * b + 2.0 * c + d) for xi, a, b, c, d in zip(x, k1, k2, k3, k4)]
    elif method == 1:
        f, s = mod.rhs_list(lo, x, p, work)
        if s:
            return s, x
        J, s = mod.jac_array(lo, x, p, work)
        if s:
            return s, x
        A = np.eye(len(x)) - h * J
        try:
            with np.errstate(all="ignore"):
                z = np.linalg.solve(A, np.asarray(f, dtype=float))
        except np.linalg.LinAlgError:
            return ERR_SINGULAR, x
        xn = [xi + h * zi for xi, zi in zip(x, z.tolist())]
    else:
        return ERR_METHOD, x
    if not _finite(xn):
        return ERR_NONFINITE, x
    return 0, xn


def integrate_python(mod, code, stops, flags, dt, x_arr, p_arr, work_arr, out_x, out_y):
    """Same contract as ``pb_integrate``: returns ``(status, n_written, fail_t)``; ``x_arr`` ends at the last good state."""
    x, p, work = x_arr.tolist(), p_arr.tolist(), work_arr.tolist()
    stops = stops.tolist()
    k, status = 0, 0
    fail_t = stops[0] if stops else 0.0

    def row(t):
        nonlocal k
        out_x[k, :] = x
        y, s = mod.out_list(t, x, p, work)
        out_y[k, :] = y
        if not s:
            k += 1
        return s

    try:
        if not stops:
            return 0, 0, 0.0
        if code not in (0, 1):
            status = ERR_METHOD
            return status, 0, fail_t
        if not _finite(x):
            status = ERR_NONFINITE
            return status, 0, fail_t
        if flags[0] and (status := row(stops[0])):
            return status, k, fail_t
        for s in range(len(stops) - 1):
            ta, tb = stops[s], stops[s + 1]
            length = tb - ta
            if length > 0.0:
                n = max(1, math.ceil(length / dt - 1e-9))
                for i in range(n):
                    a = ta + length * (i / n)
                    b = tb if i + 1 == n else ta + length * ((i + 1) / n)
                    status, x = _step(mod, code, a, b, x, p, work)
                    if status:
                        fail_t = a
                        return status, k, fail_t
            fail_t = tb
            if flags[s + 1] and (status := row(tb)):
                return status, k, fail_t
        return 0, k, fail_t
    finally:
        x_arr[:] = x
        work_arr[:] = work
