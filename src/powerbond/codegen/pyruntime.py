"""Runtime of the Python backend (no sympy): helpers the generated source calls (table lookups
included), damped Newton for implicit blocks, finite-difference jacobian, the events and the
fixed-step loops with event location (RK4, semi-implicit Euler; in ``pyfixed``).

It mirrors ``runtime.c`` step for step so both backends give the same trajectories. Arithmetic
exceptions of the generated code (``math.sqrt(-1)``, overflow, division by zero) become NaN results,
as IEEE arithmetic in C would give, so the integrators detect them as a blow-up.
"""

from __future__ import annotations

import math

import numpy as np

from powerbond.codegen.compiled import ERR_METHOD, ERR_NONFINITE, ERR_SINGULAR, ERR_ZENO
from powerbond.codegen.pylookup import (pb_lookup1, pb_lookup2, pb_lookup2_du, pb_lookup2_duw, pb_lookup2_dw,
                                       pb_slope1)

NAN, INF = math.nan, math.inf
STATE_LIMIT = 1e150
NEWTON_MAXIT, NEWTON_RTOL, NEWTON_ATOL = 50, 1e-12, 1e-14
#: a residual within this share of the size of its terms J u is at rounding level (runtime.c)
NEWTON_ROUNDING = 1e-14
ARITH_ERRORS = (ArithmeticError, ValueError)


def _sign(v):
    return 1.0 if v > 0.0 else (-1.0 if v < 0.0 else v)


def _mod(a, b):
    r = math.fmod(a, b)
    if r != 0.0 and ((r < 0.0) != (b < 0.0)):
        r += b
    return r


def _pow(a, b):
    try:
        return math.pow(a, b)
    except OverflowError:
        return INF
    except ValueError:
        return NAN


def _fmin(a, b):
    return b if a != a else (a if b != b else (a if a < b else b))


def _fmax(a, b):
    return b if a != a else (a if b != b else (a if a > b else b))


def _floor(v):
    return float(math.floor(v)) if math.isfinite(v) else v


def _ceil(v):
    return float(math.ceil(v)) if math.isfinite(v) else v


def _heaviside(v, half):
    return 1.0 if v > 0.0 else (0.0 if v < 0.0 else half)


def _xor(*conditions):
    return sum(1 for c in conditions if c) % 2 == 1


def _sum(first, *rest):
    """``first + rest[0] + …`` left to right, as the C expression adds."""
    for term in rest:
        first += term
    return first


def _product(first, *rest):
    for factor in rest:
        first *= factor
    return first


# ---- tables (data at p[off], see codegen/data.py), as runtime.c ---------------------------------
def _norm(r):
    return math.sqrt(sum(v * v for v in r))


def _eval(f, ctx, u, want_jac):
    try:
        return f(*ctx, u, want_jac)
    except ARITH_ERRORS:
        return [NAN] * len(u), None


def _lu(A, reg):
    """In-place LU with partial pivoting of a list-of-lists, as ``pb_lu``: the pivot row is the first
    with the strictly largest magnitude; a pivot with ``|pivot| <= reg`` becomes ±reg when reg > 0,
    and with ``reg <= 0`` an exactly zero (or NaN) pivot returns ``None`` (singular)."""
    n = len(A)
    piv = list(range(n))
    for k in range(n):
        r = k
        best = abs(A[k][k])
        for i in range(k + 1, n):
            v = abs(A[i][k])
            if v > best:
                best, r = v, i
        piv[k] = r
        if r != k:
            A[k], A[r] = A[r], A[k]
        d = A[k][k]
        if not abs(d) > reg:
            if reg <= 0.0:
                return None
            d = A[k][k] = -reg if d < 0.0 else reg
        rowk = A[k]
        for i in range(k + 1, n):
            rowi = A[i]
            m = rowi[k] / d
            rowi[k] = m
            if m != 0.0:
                for j in range(k + 1, n):
                    rowi[j] -= m * rowk[j]
    return piv


def _lu_scaled(A):
    """``_lu`` with the pivots regularised to 1e-13 of the largest entry (``pb_lu_scaled``: a linear
    block's Newton, a block's slopes); None where A holds a non-finite entry."""
    scale = max((abs(v) for row in A for v in row), default=0.0)
    if not math.isfinite(scale):
        return None
    return _lu(A, 1e-13 * (scale if scale > 0.0 else 1.0))


def _lu_solve(LU, piv, b):
    """Solve (LU) z = b in place, as ``pb_lu_solve``: every row swap first (the factors' rows were
    swapped whole), then forward and back substitution."""
    n = len(b)
    for k in range(n):
        if piv[k] != k:
            b[k], b[piv[k]] = b[piv[k]], b[k]
    for k in range(n):
        for i in range(k + 1, n):
            b[i] -= LU[i][k] * b[k]
    for k in range(n - 1, -1, -1):
        s = b[k]
        for j in range(k + 1, n):
            s -= LU[k][j] * b[j]
        b[k] = s / LU[k][k]
    return b


def _newton(f, ctx, u):
    """Newton, then for one unknown the bracket fallback; returns ``(u, converged)`` (as runtime.c)."""
    solved, ok = _newton_damped(f, ctx, u)
    if ok or len(u) != 1:
        return solved, ok
    return _scalar_bracket(f, ctx, float(u[0]))


def _newton_linear(f, ctx, u):
    """A block whose Jacobian does not depend on its unknowns: Newton's first two iterations, the
    second on the first's LU, else ``_newton`` from the warm start (runtime.c pb_newton_linear)."""
    u0, u = list(u), list(u)
    r, J = _eval(f, ctx, u, True)
    norm = _norm(r)
    if not math.isfinite(norm) or J is None:
        return _newton(f, ctx, u0)
    if norm == 0.0:
        return u, True
    J = [list(map(float, row)) for row in J]
    A = [list(row) for row in J]
    try:
        piv = _lu_scaled(A)
    except ARITH_ERRORS:
        return _newton(f, ctx, u0)
    if piv is None:
        return _newton(f, ctx, u0)
    for it in range(2):
        rounding = all(abs(ri) <= NEWTON_ROUNDING * sum(abs(a * uj) for a, uj in zip(row, u)) + NEWTON_ATOL
                       for ri, row in zip(r, J))
        try:
            du = _lu_solve(A, piv, [-v for v in r])
        except ARITH_ERRORS:
            break
        if not all(math.isfinite(d) for d in du):
            break
        if rounding or all(abs(d) <= NEWTON_RTOL * abs(ui) + NEWTON_ATOL for d, ui in zip(du, u)):
            return [ui + d for ui, d in zip(u, du)], True
        if it > 0:
            break
        u = [ui + d for ui, d in zip(u, du)]
        r, _ = _eval(f, ctx, u, False)
        nt = _norm(r)
        if not (math.isfinite(nt) and nt <= (1.0 - 1e-4) * norm):
            break
        if nt == 0.0:
            return u, True
    return _newton(f, ctx, u0)


def _scalar_bracket(f, ctx, a):
    """Widen a bracket around ``a`` until r changes sign, then regula falsi (Illinois), as runtime.c."""
    def r(v):
        value = _eval(f, ctx, [v], False)[0][0]
        return value if math.isfinite(value) else NAN

    fa = r(a)
    if not math.isfinite(fa):
        return [a], False
    if fa == 0.0:
        return [a], True
    step = 1e-6 * max(abs(a), 1.0)
    b = fb = None
    while math.isfinite(step) and b is None:
        for side in (-1.0, 1.0):
            candidate = a + side * step
            value = r(candidate)
            if math.isfinite(value) and (value > 0.0) != (fa > 0.0):
                b, fb = candidate, value
                break
        step *= 2.0
    if b is None:
        return [a], False
    last = 0
    for _ in range(400):
        c = (a * fb - b * fa) / (fb - fa)
        if not (min(a, b) < c < max(a, b)):
            c = 0.5 * (a + b)
        fc = r(c)
        if not math.isfinite(fc):
            return [c], False
        if fc == 0.0 or abs(b - a) <= 4e-16 * abs(c) + 1e-300:
            return [c], True
        if (fc > 0.0) == (fb > 0.0):
            b, fb = c, fc
            if last == 1:
                fa *= 0.5
            last = 1
        else:
            a, fa = c, fc
            if last == -1:
                fb *= 0.5
            last = -1
    return [0.5 * (a + b)], True


def _newton_damped(f, ctx, u):
    """Damped Newton on r(u) = 0 from the warm start ``u``; returns ``(u, converged)``."""
    u = list(u)
    n = len(u)
    r, J = _eval(f, ctx, u, True)
    norm = _norm(r)
    for _ in range(NEWTON_MAXIT):
        if not math.isfinite(norm) or J is None:
            return u, False
        if norm == 0.0:
            return u, True
        scale = max(abs(v) for row in J for v in row)
        if not math.isfinite(scale):
            return u, False
        J = [list(map(float, row)) for row in J]
        rounding = all(abs(ri) <= NEWTON_ROUNDING * sum(abs(a * uj) for a, uj in zip(row, u)) + NEWTON_ATOL
                       for ri, row in zip(r, J))
        try:
            piv = _lu(J, 1e-13 * (scale if scale > 0.0 else 1.0))
            du = _lu_solve(J, piv, [-v for v in r])
        except ARITH_ERRORS:
            return u, False
        if not all(math.isfinite(d) for d in du):
            return u, False
        if rounding or all(abs(d) <= NEWTON_RTOL * abs(ui) + NEWTON_ATOL for d, ui in zip(du, u)):
            return [ui + d for ui, d in zip(u, du)], True
        lam, accepted, nt = 1.0, False, 0.0
        for _ls in range(40):
            ut = [ui + lam * d for ui, d in zip(u, du)]
            rt, _ = _eval(f, ctx, ut, False)
            nt = _norm(rt)
            if math.isfinite(nt) and nt <= (1.0 - 1e-4 * lam) * norm:
                accepted = True
                break
            lam *= 0.5
        if not accepted:
            return u, False
        u = ut
        if nt == 0.0:
            return u, True
        r, J = _eval(f, ctx, u, True)
        norm = _norm(r)
    return u, n == 0


NAMESPACE = {"math": math, "nan": NAN, "inf": INF, "_sign": _sign, "_mod": _mod, "_pow": _pow, "_fmin": _fmin,
             "_fmax": _fmax, "_sum": _sum, "_product": _product, "_floor": _floor, "_ceil": _ceil, "_heaviside": _heaviside, "_xor": _xor,
             "_newton": _newton, "_newton_linear": _newton_linear, "_lu_scaled": _lu_scaled, "_lu_solve": _lu_solve, "pb_lookup1": pb_lookup1, "pb_slope1": pb_slope1, "pb_lookup2": pb_lookup2,
             "pb_lookup2_du": pb_lookup2_du, "pb_lookup2_dw": pb_lookup2_dw, "pb_lookup2_duw": pb_lookup2_duw}


class PythonModule:
    """Executes generated source (see ``python_backend``) and offers the backend calls of ``CompiledSystem``."""

    def __init__(self, source: str, meta: dict):
        namespace = dict(NAMESPACE, __builtins__={})
        code = compile(source, "<powerbond generated>", "exec")
        exec(code, namespace)  # safe: generated from validated expression trees, no user text
        self._rhs, self._out, self._jac = namespace["rhs"], namespace["outputs"], namespace["jacobian"]
        self._bp = namespace["breakpoints"]
        self._events, self._apply = namespace["events"], namespace["event_apply"]
        self._fail = namespace["event_fail"]
        self.nx, self.ny = int(meta["n_states"]), int(meta["n_outputs"])
        #: the states before the quadratures (PB_NXF)
        self.nxf = self.nx - int(meta.get("n_quadratures", 0))
        #: the states the mixed Euler always takes implicitly (pb_stiff_named)
        self.stiff_named = frozenset(int(i) for i in meta.get("stiff_states", ()))
        #: pb_event_direction: +1 rising, -1 falling, 0 both, 2 (INITIAL) applied once at the start
        self.directions = tuple(int(d) for d in namespace["EVENT_DIRECTIONS"])
        self.n_events = len(self.directions)
        self.nea = max(self.n_events, 1)
        self._dimensions = tuple(int(n) for n in namespace["DIMENSIONS"])
        self._description = str(namespace.get("DESCRIPTION", ""))

    def description(self) -> str:
        """The digest of the metadata the module was generated with (appended by ``compile``)."""
        return self._description

    def dimensions(self) -> tuple[int, ...]:
        """The counts the generated module reports about itself (``compiled.DIMENSIONS``)."""
        return self._dimensions

    # list-level calls (work is a list, updated in place)
    def rhs_list(self, t, x, p, work):
        dx = [0.0] * self.nx
        try:
            status = self._rhs(t, x, p, dx, work)
        except ARITH_ERRORS:
            return [NAN] * self.nx, 0
        return dx, status

    def out_list(self, t, x, p, work):
        y = [0.0] * self.ny
        try:
            status = self._out(t, x, p, y, work)
        except ARITH_ERRORS:
            return [NAN] * self.ny, 0
        return y, status

    def events_list(self, t, x, p, work):
        """``(g, status)``: conditions ``g[:n]`` and guards ``g[NEA:NEA + n]`` (NaN after an arithmetic error)."""
        g = [0.0] * (2 * self.nea)
        try:
            status = self._events(t, x, p, g, work)
        except ARITH_ERRORS:
            return [NAN] * (2 * self.nea), 0
        return g, status

    def apply_list(self, k, t, x, p, work):
        """Event ``k``'s assignments on the lists ``x`` and ``p`` (its targets NaN after an arithmetic error)."""
        try:
            return self._apply(k, t, x, p, work)
        except ARITH_ERRORS:
            self._fail(k, x, p)
            return 0

    def jac_array(self, t, x, p, work):
        n = self.nx
        if self._jac is not None:
            J = [0.0] * (n * n)
            try:
                status = self._jac(t, x, p, J, work)
            except ARITH_ERRORS:
                return np.full((n, n), NAN), 0
            return np.array(J).reshape(n, n), status
        J = np.empty((n, n))
        xp = list(x)
        for j in range(n):
            h = 6.0554544523933395e-06 * max(abs(x[j]), 1.0)
            h = (x[j] + h) - x[j]
            xp[j] = x[j] + h
            fp, s1 = self.rhs_list(t, xp, p, work)
            xp[j] = x[j] - h
            fm, s2 = self.rhs_list(t, xp, p, work)
            xp[j] = x[j]
            if s1 or s2:
                return J, s1 or s2
            J[:, j] = (np.array(fp) - np.array(fm)) / (2.0 * h)
        return J, 0

    # array-level calls used by CompiledSystem
    def _call(self, fn, t, x, p, out, work):
        w = work.tolist()
        vals, status = fn(t, x.tolist(), p.tolist(), w)
        out[:] = np.asarray(vals, dtype=float).reshape(-1)
        work[:] = w
        return status

    def rhs(self, t, x, p, dx, work):
        return self._call(self.rhs_list, t, x, p, dx, work)

    def outputs(self, t, x, p, y, work):
        return self._call(self._out_or_empty, t, x, p, y, work)

    def _out_or_empty(self, t, x, p, work):
        return self.out_list(t, x, p, work)

    def jacobian(self, t, x, p, J, work):
        return self._call(self.jac_array, t, x, p, J, work)

    def breakpoints(self, p, out):
        vals = [0.0] * len(out)
        n = self._bp(p.tolist(), vals)
        out[:n] = vals[:n]
        return n

    def events(self, t, x, p, g, work):
        w = work.tolist()
        vals, status = self.events_list(t, x.tolist(), p.tolist(), w)
        n = min(len(g), len(vals))
        g[:n] = vals[:n]
        work[:] = w
        return status

    def event_apply(self, k, t, x, p, work):
        """In place on the float64 arrays ``x`` and ``p`` (as ``pb_event_apply``)."""
        xl, pl, w = x.tolist(), p.tolist(), work.tolist()
        status = self.apply_list(int(k), t, xl, pl, w)
        x[:] = xl
        p[:] = pl
        work[:] = w
        return status

    def integrate(self, code, stops, flags, dt, x, p, work, out_x, out_y, keep, log_t, log_k):
        """``pb_integrate``: returns ``(status, n_written, fail_t, n_log)``; ``x`` and ``p`` change in place."""
        from powerbond.codegen.pyfixed import integrate_python

        return integrate_python(self, code, stops, flags, dt, x, p, work, out_x, out_y, keep, log_t, log_k)


__all__ = ["PythonModule", "ERR_METHOD", "ERR_NONFINITE", "ERR_SINGULAR", "ERR_ZENO", "STATE_LIMIT", "pb_lookup1",
           "pb_slope1", "pb_lookup2", "pb_lookup2_du", "pb_lookup2_dw", "pb_lookup2_duw"]
