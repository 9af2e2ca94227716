"""Fixed-step loops of the Python backend, mirroring ``pb_integrate`` in ``runtime.c`` line by line.

Between consecutive stops ``ta < tb``: ``n = ceil(len/dt - 1e-9)`` equal steps; inside a step from
``a`` to ``b`` the right-hand side sees time clamped to ``[nextafter(a, +inf), nextafter(b, -inf)]``.

* RK4: ``x+ = x + h/6 (k1 + 2 k2 + 2 k3 + k4)``;
* semi-implicit Euler: ``x+ = x + h (I - h J(t, x))^-1 f(t, x)`` (the LU of ``pb_lu``), a step taken
  as 2^d equal steps, d the fewest halvings (to six) whose every step has det(I - h J) > 0;
* ROS2: ``W k1 = f(a, x) + gamma h f_t``, ``W k2 = f(b, x + h k1) - 2 k1 - gamma h f_t``,
  ``x+ = x + h (3/2 k1 + 1/2 k2)``, ``f_t = (f(b, x) - f(a, x)) / h``, ``W = I - gamma h J(a, x)``
  held over steps, ``gamma = 1 + 1/sqrt(2)``; the quadratures by the trapezoid of ``f`` at the
  step's ends; a step taken as 2^d equal steps, d the fewest halvings (to six) whose every step has
  ``|x+ - (x + h k1)| <= |h k1|/2 + 0.02 max(|x|, scale) + 1e-9`` in each state (``pb_split``), the
  d of a step's first try held over its event location (both methods);
* mixed (seed 002): ``(I - h J_SS) k_S = f_S``, ``k_N = f_N``, ``x+ = x + h k``, S the states with
  ``h |J_ii| >= 1/2`` or an exchange ``J_ij J_ji < 0`` with ``h^2 |J_ij J_ji| >= 1/400``
  (docs/conventions.md §8).

Events (``pb_advance``): the initial events fire in order at the start. Event k fires when its
condition crosses zero in its direction within a step while its guard holds at the step's start
and at the crossing; the crossing is located by regula falsi (Illinois) on the time, each trial a
fresh step from the step's start, the step then ends at the bracket's far side, the events fire in
declaration order and the step goes on from there; a split ROS2 step that crossed is taken again
as its pieces, each a step of its own (docs/conventions.md §6). More than ``ZENO_LIMIT`` firings in
a row without time advancing give ``ERR_ZENO``.
"""

from __future__ import annotations

import math

from powerbond.codegen.compiled import ERR_METHOD, ERR_NONFINITE, ERR_SINGULAR, ERR_ZENO, INITIAL
from powerbond.equations.program import AFTER_EVENT, FROM_ZERO, SETTLED, SLIP_ZERO
from powerbond.codegen.pyruntime import _lu, _lu_solve

STATE_LIMIT = 1e150
ZENO_LIMIT = 100
#: The bits of a stop's flag (PB_STOP_ROW, PB_STOP_BREAK in runtime.c): a row there; a breakpoint
#: there, where the held W is dropped.
STOP_ROW, STOP_BREAK = 1, 2
#: Events closer than this (relative) time do not advance time (PB_EVENT_STALL in runtime.c).
EVENT_STALL = 2e-13
#: ROS2's gamma, 1 + 1/sqrt(2) (PB_ROS2_GAMMA in runtime.c).
ROS2_GAMMA = 1.7071067811865475
#: Steps one LU of ROS2's W serves (PB_ROS2_REUSE).
ROS2_REUSE = 4
#: ROS2's split test (PB_ROS2_SPLITS, PB_ROS2_SPLIT_RTOL, PB_ROS2_SPLIT_ATOL in runtime.c).
ROS2_SPLITS, ROS2_SPLIT_RTOL, ROS2_SPLIT_ATOL = 6, 0.02, 1e-9


def _finite(x) -> bool:
    return all(abs(v) < STATE_LIMIT for v in x)


class Held:
    """The LU of ROS2's W kept over steps (``PB_SCRATCH_HELD`` in runtime.c): made for step ``h``
    (0: none), served ``age`` steps; ``scale``: the largest |x_i| of the run's accepted steps so far
    (``PB_SCRATCH_SCALE``); ``forced``/``used``: the halvings a ROS2 step must take (-1: as its split
    test finds) and those the last one took (``PB_SCRATCH_SPLIT``)."""

    __slots__ = ("h", "age", "lu", "piv", "scale", "forced", "used")

    def __init__(self):
        self.drop()
        self.scale, self.forced, self.used = [], -1, 0

    def drop(self) -> None:
        self.h, self.age, self.lu, self.piv = 0.0, 0, None, None

    def rescale(self, x) -> None:
        """The scales after an accepted ROS2 step (``pb_rescale``)."""
        self.scale = [_fmax(s, abs(v)) for s, v in zip(self.scale, x)]


def _w_lu(J, n, c):
    """``(A, piv)``: the LU of W = I - c J over the leading n states (``pb_w_lu``); piv None if singular."""
    A = [[(1.0 if i == j else 0.0) - c * float(v) for j, v in enumerate(row[:n])] for i, row in enumerate(J.tolist()[:n])]
    return A, _lu(A, 0.0)


def _step(mod, method, ta, tb, x, p, work, held):
    """One step (``pb_step``); returns ``(status, new_x)`` (``x`` itself is never changed)."""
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
    elif method in (1, 2):
        return _split(mod, method, ta, tb, x, p, work, held)
    elif method == 3:
        f, s = mod.rhs_list(lo, x, p, work)
        if s:
            return s, x
        J, s = mod.jac_array(lo, x, p, work)
        if s:
            return s, x
        J = J.tolist()
        n = mod.nxf
        stiff = [i for i in range(n) if i in mod.stiff_named or h * abs(J[i][i]) >= 0.5
                 or any(j != i and J[i][j] * J[j][i] < 0.0 and h * h * -(J[i][j] * J[j][i]) >= 2.5e-3 for j in range(n))]
        k = [float(v) for v in f]
        if stiff:
            A = [[(1.0 if a == b else 0.0) - h * float(J[i][j]) for b, j in enumerate(stiff)] for a, i in enumerate(stiff)]
            piv = _lu(A, 0.0)
            if piv is None:
                return ERR_SINGULAR, x
            for i, v in zip(stiff, _lu_solve(A, piv, [k[i] for i in stiff])):
                k[i] = v
        xn = [xi + h * ki for xi, ki in zip(x, k)]
    else:
        return ERR_METHOD, x
    if not _finite(xn):
        return ERR_NONFINITE, x
    return 0, xn


def _split(mod, method, ta, tb, x, p, work, held):
    """One ROS2 (method 2) or semi-implicit Euler (1) step as 2^d equal steps (``pb_split``): d is
    ``held.forced`` (>= 0) or the fewest halvings, to :data:`ROS2_SPLITS`, whose every step passes the
    method's split test (:func:`_ros2_once`, :func:`_euler_si_once`); split steps hold no LU from
    before and leave none. ``(status, new_x)``."""
    once = _ros2_once if method == 2 else _euler_si_once
    forced = held.forced
    d = forced if forced >= 0 else 0
    while True:
        n = 1 << d
        smooth, xm = True, list(x)
        if d > 0:
            held.drop()
        for j in range(n):
            a = ta + (tb - ta) * (j / n)
            b = tb if j + 1 == n else ta + (tb - ta) * ((j + 1) / n)
            rc, xm, smooth = once(mod, a, b, xm, p, work, held)
            final = forced >= 0 or d >= ROS2_SPLITS
            if rc == ERR_NONFINITE and not final:  # a blown-up try is split too
                smooth = False
                break
            if rc:
                return rc, x
            if final:
                smooth = True
            if not smooth:
                break
        if smooth:
            break
        d += 1
    if d > 0:
        held.drop()
    held.used = d
    return 0, xm


def _lu_negative(A, piv) -> bool:
    """Whether the determinant of the LU's matrix is negative (``pb_lu_negative``)."""
    negative = False
    for k, row in enumerate(A):
        negative ^= (row[k] < 0.0) ^ (piv[k] != k)
    return negative


def _euler_si_once(mod, ta, tb, x, p, work, held):
    """One plain semi-implicit Euler step, ``x+ = x + h (I - h J)^-1 f(ta, x)`` over the states (the
    quadratures after them take f): ``(status, new_x, smooth)``, smooth whether det(I - h J) > 0
    (``pb_euler_si_once``)."""
    h = tb - ta
    lo, hi = math.nextafter(ta, math.inf), math.nextafter(tb, -math.inf)
    if lo > hi:
        lo = 0.5 * (ta + tb)
    f, s = mod.rhs_list(lo, x, p, work)
    if s:
        return s, x, True
    J, s = mod.jac_array(lo, x, p, work)
    if s:
        return s, x, True
    n = mod.nxf
    A, piv = _w_lu(J, n, h)
    if piv is None:
        return ERR_SINGULAR, x, True
    z = _lu_solve(A, piv, [float(v) for v in f[:n]]) + [float(v) for v in f[n:]]
    xn = [xi + h * zi for xi, zi in zip(x, z)]
    if not _finite(xn):
        return ERR_NONFINITE, x, True
    return 0, xn, not _lu_negative(A, piv)


def _ros2_once(mod, ta, tb, x, p, work, held):
    """One plain ROS2 step: ``(status, new_x, smooth)``, smooth whether ``|x+ - (x + h k1)| <= |h k1|/2
    + ROS2_SPLIT_RTOL max(|x|, scale) + ROS2_SPLIT_ATOL`` in every state (``pb_ros2_once``)."""
    h = tb - ta
    lo, hi = math.nextafter(ta, math.inf), math.nextafter(tb, -math.inf)
    if lo > hi:
        lo = hi = 0.5 * (ta + tb)
    f, s = mod.rhs_list(lo, x, p, work)
    if s:
        return s, x, True
    n = mod.nxf
    fb, s = mod.rhs_list(hi, x, p, work)
    if s:
        return s, x, True
    gh = ROS2_GAMMA * h
    ft = [gh * (float(b) - float(a)) / (hi - lo) if hi > lo else 0.0 for a, b in zip(f[:n], fb[:n])]
    if held.lu is None or not abs(h - held.h) <= 1e-14 * _fmax(1.0, abs(tb)) or held.age >= ROS2_REUSE:  # runtime.c
        held.drop()
        J, s = mod.jac_array(lo, x, p, work)
        if s:
            return s, x, True
        A, piv = _w_lu(J, n, gh)
        if piv is None:
            return ERR_SINGULAR, x, True
        held.h, held.age, held.lu, held.piv = h, 0, A, piv
    held.age += 1
    k1 = _lu_solve(held.lu, held.piv, [float(v) + d for v, d in zip(f[:n], ft)])
    xt = [xi + h * k for xi, k in zip(x, k1)]
    f2, s = mod.rhs_list(hi, xt + list(x[n:]), p, work)
    if s:
        return s, x, True
    k2 = _lu_solve(held.lu, held.piv, [float(v) - (2.0 * k + d) for v, k, d in zip(f2[:n], k1, ft)])
    xn = [xi + h * (1.5 * a + 0.5 * c) for xi, a, c in zip(x[:n], k1, k2)]
    smooth = all(abs(b - c) <= 0.5 * abs(c - a) + ROS2_SPLIT_RTOL * _fmax(abs(a), sc) + ROS2_SPLIT_ATOL
                 for a, b, c, sc in zip(x, xn, xt, held.scale))
    if n < len(x):  # the quadratures: the trapezoid of f at the step's ends
        f3, s = mod.rhs_list(hi, xn + list(x[n:]), p, work)
        if s:
            return s, x, smooth
        xn += [xi + 0.5 * h * (float(a) + float(c)) for xi, a, c in zip(x[n:], f[n:], f3[n:])]
    if not _finite(xn):
        return ERR_NONFINITE, x, smooth
    return 0, xn, smooth


def _crossed(direction, ga, gb) -> bool:
    if direction == 1:
        return ga < 0.0 and gb >= 0.0
    if direction == -1:
        return ga > 0.0 and gb <= 0.0
    if direction == 0:
        return (ga < 0.0 and gb >= 0.0) or (ga > 0.0 and gb <= 0.0)
    if direction in (FROM_ZERO, SETTLED):
        return ((ga < 0.0 and gb >= 0.0) or (ga <= 0.0 and gb > 0.0)
                or (direction == FROM_ZERO and ga <= SLIP_ZERO < gb))
    return False


class _Events:
    """The event machinery of one run (``pb_armed``, ``pb_locate``, ``pb_advance``, the log)."""

    def __init__(self, mod, method, p, work, log_t, log_k):
        self.mod, self.method, self.p, self.work = mod, method, p, work
        self.held = Held()
        self.directions = mod.directions
        self.n, self.nea = mod.n_events, mod.nea
        self.log_t, self.log_k, self.cap, self.count = log_t, log_k, len(log_t), 0

    def record(self, t, k) -> None:
        if self.count < self.cap:
            self.log_t[self.count] = t
            self.log_k[self.count] = k
        self.count += 1

    def armed(self, k, ga, gb) -> bool:
        d = self.directions[k]
        return d != INITIAL and ga[self.nea + k] != 0.0 and _crossed(d, ga[k], gb[k])

    def start(self, t0, x):
        """The initial events, in order, at ``t0``; then ``(status, g)`` there (``pb_start_events``)."""
        mod, p, work = self.mod, self.p, self.work
        for k in range(self.n):
            if self.directions[k] != INITIAL:
                continue
            rc = mod.apply_list(k, t0, x, p, work)
            if rc:
                return rc, None
            self.record(t0, k)
        if not self.n:
            return 0, [0.0] * (2 * self.nea)
        g, rc = mod.events_list(t0, x, p, work)
        return rc, g

    def settle(self, t, x, g):
        """``pb_settle``: fire the unlocks and reverses left inconsistent after a firing; ``(status, g)``."""
        for _ in range(self.n + 1):
            k = next((k for k in range(self.n) if self.directions[k] in (SETTLED, AFTER_EVENT) and g[self.nea + k] != 0.0
                      and g[k] > 0.0), None)
            if k is None:
                return 0, g
            rc = self.mod.apply_list(k, t, x, self.p, self.work)
            if rc:
                return rc, g
            self.record(t, k)
            g, rc = self.mod.events_list(t, x, self.p, self.work)
            if rc:
                return rc, g
        return ERR_ZENO, g

    def locate(self, k, a, xa, glo, hi, ghi):
        """``(status, t)``: the crossing of event k in (a, hi], the far side of a bracket of width
        <= 1e-13 max(1, |t|)."""
        mod, p, work, direction = self.mod, self.p, self.work, self.directions[k]
        lo, side, it = a, 0, 0
        while it < 200 and hi - lo > 1e-13 * _fmax(1.0, abs(hi)):
            it += 1
            try:
                tm = hi - ghi * (hi - lo) / (ghi - glo)
            except ZeroDivisionError:
                tm = math.nan
            if not (tm > lo and tm < hi):
                tm = 0.5 * (lo + hi)
            rc, xt = _step(mod, self.method, a, tm, xa, p, work, self.held)
            if rc:
                return rc, hi
            gt, rc = mod.events_list(tm, xt, p, work)
            if rc:
                return rc, hi
            gm = gt[k]
            if _crossed(direction, glo, gm):
                hi, ghi = tm, gm
                if side == -1:
                    glo *= 0.5
                side = -1
            else:
                lo, glo = tm, gm
                if side == 1:
                    ghi *= 0.5
                side = 1
        return 0, hi

    def advance(self, ta, tb, x, g):
        """Advance the list ``x`` from ``ta`` to ``tb`` in place, handling the events inside; ``g``
        (updated in place) holds the event functions at ``(ta, x)``. Returns the status."""
        mod, method, p, work = self.mod, self.method, self.p, self.work
        if self.n == 0:
            rc, xn = _step(mod, method, ta, tb, x, p, work, self.held)
            if not rc:
                x[:] = xn
                if method == 2:
                    self.held.rescale(x)
            return rc
        def step_from(a, t, xa):
            """x = one step from (a, xa) to t; returns (the event functions there, status)."""
            rc, xn = _step(mod, method, a, t, xa, p, work, self.held)
            if rc:
                return None, rc
            x[:] = xn
            return mod.events_list(t, x, p, work)

        stalled, pieces, piece = 0, 0, 0
        a = piece_a = ta
        while a < tb:
            # a crossing in a step ROS2 split into 2^d pieces: the pieces as steps of their own (pb_advance)
            b = tb if pieces == 0 or piece + 1 >= pieces else piece_a + (tb - piece_a) * ((piece + 1) / pieces)
            xa = list(x)
            self.held.forced = -1
            gb, rc = step_from(a, b, xa)
            if rc:
                return rc
            self.held.forced = self.held.used  # ROS2: this try's halvings serve the trials (pb_advance)
            crossed = any(self.armed(k, g, gb) for k in range(self.n))
            if crossed and method == 2 and self.held.age > 1:
                # a crossing after a ROS2 step on a held LU: step again on the Jacobian at (a, xa), as
                # every trial step of locate does, with its own halvings (pb_advance in runtime.c)
                self.held.drop()
                self.held.forced = -1
                gb, rc = step_from(a, b, xa)
                if rc:
                    return rc
                self.held.forced = self.held.used
                crossed = any(self.armed(k, g, gb) for k in range(self.n))
            if not crossed:  # nothing crossed: the step stands
                g[:] = gb
                if method == 2:
                    self.held.rescale(x)
                if pieces:
                    piece += 1
                a = b
                continue
            if pieces == 0 and self.held.used > 0:  # a split step crossed: its pieces
                pieces, piece, piece_a = 1 << self.held.used, 0, a
                x[:] = xa
                continue
            t_hit = b
            for k in range(self.n):
                if not self.armed(k, g, gb):
                    continue
                rc, tk = self.locate(k, a, xa, g[k], b, gb[k])
                if rc:
                    return rc
                if tk < t_hit:
                    t_hit = tk
            if t_hit < b:  # an event before b: step again, to the crossing
                gb, rc = step_from(a, t_hit, xa)
                if rc:
                    return rc
            fired = [k for k in range(self.n) if self.armed(k, g, gb) and gb[self.nea + k] != 0.0]
            for k in fired:
                rc = mod.apply_list(k, t_hit, x, p, work)
                if rc:
                    return rc
                if not _finite(x):
                    return ERR_NONFINITE
                self.record(t_hit, k)
            if fired:
                self.held.drop()
                gb, rc = mod.events_list(t_hit, x, p, work)
                if rc:
                    return rc
                rc, gb = self.settle(t_hit, x, gb)
                if rc:
                    return rc
            if fired or t_hit < b:  # time must advance past events, fired or not (runtime.c)
                stalled = 0 if t_hit - a > EVENT_STALL * max(1.0, abs(t_hit)) else stalled + 1
                if stalled > ZENO_LIMIT:
                    return ERR_ZENO
            g[:] = gb
            if method == 2:
                self.held.rescale(x)
            if pieces and not fired and t_hit == b:
                piece += 1
            else:
                pieces = 0
            a = t_hit
        self.held.forced = -1
        return 0


def _fmax(a, b):
    return b if a != a else (a if b != b else (a if a > b else b))


def integrate_python(mod, code, stops, flags, dt, x_arr, p_arr, work_arr, out_x, out_y, keep, log_t, log_k):
    """Same contract as ``pb_integrate`` (a row holds every output, or those ``keep`` lists): returns
    ``(status, n_written, fail_t, n_log)``; ``x_arr`` ends at the last good state, ``p_arr`` holds
    the discrete variables as the events left them and the events are logged in ``log_t``/``log_k`` (up to their length; ``n_log`` counts them all)."""
    x, p, work = x_arr.tolist(), p_arr.tolist(), work_arr.tolist()
    stops = stops.tolist()
    flags = flags.tolist()
    events = _Events(mod, code, p, work, log_t, log_k)
    events.held.scale = [abs(v) for v in x]
    k, status = 0, 0
    fail_t = stops[0] if stops else 0.0

    keep = None if keep is None else keep.tolist()

    def row(t):
        nonlocal k
        out_x[k, :] = x
        s = 0
        if keep is None or keep:
            y, s = mod.out_list(t, x, p, work)
            out_y[k, :] = y if keep is None else [y[i] for i in keep]
        if not s:
            k += 1
        return s

    try:
        if not stops:
            return 0, 0, 0.0, 0
        if code not in (0, 1, 2, 3):
            return ERR_METHOD, 0, fail_t, 0
        if not _finite(x):
            return ERR_NONFINITE, 0, fail_t, 0
        status, g = events.start(stops[0], x)
        if status:
            return status, k, fail_t, events.count
        if flags[0] & STOP_ROW and (status := row(stops[0])):
            return status, k, fail_t, events.count
        for s in range(len(stops) - 1):
            ta, tb = stops[s], stops[s + 1]
            length = tb - ta
            if flags[s] & STOP_BREAK:  # an expression may switch there (as pb_integrate)
                events.held.drop()
            if length > 0.0:
                n = max(1, math.ceil(length / dt - 1e-9))
                for i in range(n):
                    a = ta + length * (i / n)
                    b = tb if i + 1 == n else ta + length * ((i + 1) / n)
                    status = events.advance(a, b, x, g)
                    if status:
                        return status, k, a, events.count
            fail_t = tb
            if flags[s + 1] & STOP_ROW and (status := row(tb)):
                return status, k, fail_t, events.count
        return 0, k, fail_t, events.count
    finally:
        x_arr[:] = x
        p_arr[:] = p
        work_arr[:] = work
