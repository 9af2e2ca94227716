/* powerbond C runtime: pasted into every generated translation unit after the PB_* size macros and
 * the prototypes of the generated pb_*_impl functions (so gcc can inline them into the loops).
 *
 * Contents: scalar helpers (pb_sign, pb_mod), table lookups, a dense LU with partial pivoting, the
 * damped Newton solver used by implicit blocks, and the fixed-step integrators (classic RK4 and the
 * linearly implicit Euler x+ = x + h (I - h J)^-1 f(x)) with event location. No global mutable
 * state: everything lives on the stack, in malloc'd scratch freed before return, or in the caller's
 * work buffer; discrete variables live in the caller's parameter vector, which events change.
 *
 * Status codes: 0 ok; k > 0 implicit block k-1 did not converge; PB_ERR_NONFINITE the state became
 * non-finite or |x| >= 1e150; PB_ERR_SINGULAR (I - hJ) singular; PB_ERR_NOMEM malloc failed;
 * PB_ERR_METHOD unknown method; PB_ERR_ZENO events kept firing without time advancing.
 */
#define PB_ERR_NONFINITE (-1)
#define PB_ERR_SINGULAR (-2)
#define PB_ERR_NOMEM (-3)
#define PB_ERR_METHOD (-4)
#define PB_ERR_ZENO (-5)
#define PB_ZENO_LIMIT 100
/* events firing less than this (relative) time apart do not advance time: 2x the location tolerance */
#define PB_EVENT_STALL 2e-13
#define PB_EVENT_INITIAL 2
#define PB_EVENT_FROM_ZERO 3
#define PB_EVENT_SETTLED 4
#define PB_EVENT_AFTER 5
#define PB_SLIP_ZERO 1e-9   /* equations/program.py SLIP_ZERO */
#define PB_STATE_LIMIT 1e150
#define PB_NEWTON_MAXIT 50
#define PB_NEWTON_RTOL 1e-12
#define PB_NEWTON_ATOL 1e-14
#define PB_NEWTON_ROUNDING 1e-14

static inline double pb_sign(double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : v); }

/* Floored modulo (result has the sign of b), as sympy's Mod. */
static inline double pb_mod(double a, double b) {
    double r = fmod(a, b);
    if (r != 0.0 && ((r < 0.0) != (b < 0.0))) r += b;
    return r;
}

static inline double pb_heaviside(double v, double half) { return v > 0.0 ? 1.0 : (v < 0.0 ? 0.0 : half); }

static inline double pb_clamp(double t, double lo, double hi) { return t < lo ? lo : (t > hi ? hi : t); }

/* ---- tables (data at p[off], see equations/lookup.py) -------------------------------------------
 * 1-D: n, x[n], v[n]; 2-D: nx, ny, x[nx], y[ny], v[nx*ny] row-major. Linear, clamped at the ends:
 * the slopes are those of the cell, 0 outside the axis. */
static inline int pb_cell(const double *axis, int n, double u, double *s, int *inside) {
    *inside = 1;
    if (u != u) { *s = u; return 0; }
    if (u <= axis[0]) { *s = 0.0; *inside = u == axis[0]; return 0; }
    if (u >= axis[n - 1]) { *s = 1.0; *inside = 0; return n - 2; }
    /* the cell lo with axis[lo] <= u < axis[lo + 1]: first the cell an even axis would have (one
     * probe on a time trace sampled at a fixed rate), then bisection inside what is left */
    int lo = 0, hi = n - 1;
    int guess = (int)((u - axis[0]) / (axis[n - 1] - axis[0]) * (double)(n - 1));
    if (guess > 0 && guess < n - 1) {
        if (axis[guess] <= u) lo = guess; else hi = guess;
        if (lo == guess && axis[guess + 1] > u) hi = guess + 1;
        else if (hi == guess && axis[guess - 1] <= u) lo = guess - 1;
    }
    while (hi - lo > 1) { int mid = (lo + hi) / 2; if (axis[mid] <= u) lo = mid; else hi = mid; }
    *s = (u - axis[lo]) / (axis[lo + 1] - axis[lo]);
    return lo;
}

static double pb_lookup1(const double *p, double off, double u) {
    const int n = (int)p[(int)off];
    const double *x = p + (int)off + 1, *v = x + n;
    double s; int in;
    int i = pb_cell(x, n, u, &s, &in);
    return v[i] + s * (v[i + 1] - v[i]);
}

static double pb_slope1(const double *p, double off, double u) {
    const int n = (int)p[(int)off];
    const double *x = p + (int)off + 1, *v = x + n;
    double s; int in;
    int i = pb_cell(x, n, u, &s, &in);
    if (u != u) return u;
    return in ? (v[i + 1] - v[i]) / (x[i + 1] - x[i]) : 0.0;
}

/* 2-D: the corner values of the cell of (u, w), its fractions and sizes; which = 0 value, 1 d/du, 2 d/dw, 3 d2/dudw */
static double pb_table2(const double *p, double off, double u, double w, int which) {
    const int o = (int)off, nx = (int)p[o], ny = (int)p[o + 1];
    const double *x = p + o + 2, *y = x + nx, *v = y + ny;
    double s, r; int in_u, in_w;
    int i = pb_cell(x, nx, u, &s, &in_u), j = pb_cell(y, ny, w, &r, &in_w);
    double v00 = v[i * ny + j], v01 = v[i * ny + j + 1], v10 = v[(i + 1) * ny + j], v11 = v[(i + 1) * ny + j + 1];
    double dx = x[i + 1] - x[i], dy = y[j + 1] - y[j];
    if (which != 0 && (u != u || w != w)) return u + w;
    switch (which) {
    case 0: return (1.0 - s) * ((1.0 - r) * v00 + r * v01) + s * ((1.0 - r) * v10 + r * v11);
    case 1: return in_u ? ((1.0 - r) * (v10 - v00) + r * (v11 - v01)) / dx : 0.0;
    case 2: return in_w ? ((1.0 - s) * (v01 - v00) + s * (v11 - v10)) / dy : 0.0;
    default: return in_u && in_w ? (v11 - v10 - v01 + v00) / (dx * dy) : 0.0;
    }
}
static double pb_lookup2(const double *p, double off, double u, double w) { return pb_table2(p, off, u, w, 0); }
static double pb_lookup2_du(const double *p, double off, double u, double w) { return pb_table2(p, off, u, w, 1); }
static double pb_lookup2_dw(const double *p, double off, double u, double w) { return pb_table2(p, off, u, w, 2); }
static double pb_lookup2_duw(const double *p, double off, double u, double w) { return pb_table2(p, off, u, w, 3); }

/* In-place LU of the row-major n x n matrix A with partial pivoting (piv[k] = row swapped with k).
 * A pivot with |pivot| <= reg is replaced by +-reg (reg > 0: tiny regularisation); with reg == 0
 * an exactly zero pivot returns -1. */
static int pb_lu(int n, double *A, int *piv, double reg) {
    for (int k = 0; k < n; ++k) {
        int r = k;
        double best = fabs(A[k * n + k]);
        for (int i = k + 1; i < n; ++i) {
            double v = fabs(A[i * n + k]);
            if (v > best) { best = v; r = i; }
        }
        piv[k] = r;
        if (r != k)
            for (int j = 0; j < n; ++j) { double s = A[k * n + j]; A[k * n + j] = A[r * n + j]; A[r * n + j] = s; }
        double d = A[k * n + k];
        if (!(fabs(d) > reg)) {
            if (reg <= 0.0) return -1;
            d = A[k * n + k] = (d < 0.0 ? -reg : reg);
        }
        for (int i = k + 1; i < n; ++i) {
            double m = A[i * n + k] / d;
            A[i * n + k] = m;
            if (m != 0.0)
                for (int j = k + 1; j < n; ++j) A[i * n + j] -= m * A[k * n + j];
        }
    }
    return 0;
}

/* Solve (LU) z = b in place in b: every row swap first (pb_lu swaps whole rows, multipliers
 * included), then forward and back substitution. */
static void pb_lu_solve(int n, const double *LU, const int *piv, double *b) {
    for (int k = 0; k < n; ++k)
        if (piv[k] != k) { double s = b[k]; b[k] = b[piv[k]]; b[piv[k]] = s; }
    for (int i = 1; i < n; ++i) {
        double s = b[i];
        for (int k = 0; k < i; ++k) s -= LU[i * n + k] * b[k];
        b[i] = s;
    }
    for (int k = n - 1; k >= 0; --k) {
        double s = b[k];
        for (int j = k + 1; j < n; ++j) s -= LU[k * n + j] * b[j];
        b[k] = s / LU[k * n + k];
    }
}

/* The off-diagonal non-zeros of an LU (n x n, row-major) row by row, columns increasing: row i's
 * multipliers are cols[rows[i] .. split[i]), its U entries cols[split[i] .. rows[i + 1]).
 * pat: rows (n + 1), split (n), cols (up to n (n - 1)). */
static void pb_lu_pattern(int n, const double *LU, int *pat) {
    int *rows = pat, *split = pat + n + 1, *cols = pat + 2 * n + 1, q = 0;
    for (int i = 0; i < n; ++i) {
        rows[i] = q;
        for (int j = 0; j < i; ++j) if (LU[i * n + j] != 0.0) cols[q++] = j;
        split[i] = q;
        for (int j = i + 1; j < n; ++j) if (LU[i * n + j] != 0.0) cols[q++] = j;
    }
    rows[n] = q;
}

/* pb_lu_solve over the pattern: the same operations in the same order, less those with an exact
 * zero factor (the same result for finite values). */
static void pb_lu_solve_sparse(int n, const double *LU, const int *piv, const int *pat, double *b) {
    const int *rows = pat, *split = pat + n + 1, *cols = pat + 2 * n + 1;
    for (int k = 0; k < n; ++k)
        if (piv[k] != k) { double s = b[k]; b[k] = b[piv[k]]; b[piv[k]] = s; }
    for (int i = 1; i < n; ++i) {
        double s = b[i];
        for (int q = rows[i]; q < split[i]; ++q) s -= LU[i * n + cols[q]] * b[cols[q]];
        b[i] = s;
    }
    for (int k = n - 1; k >= 0; --k) {
        double s = b[k];
        for (int q = split[k]; q < rows[k + 1]; ++q) s -= LU[k * n + cols[q]] * b[cols[q]];
        b[k] = s / LU[k * n + k];
    }
}

/* Context of one implicit-block evaluation: time, states, parameters and captured earlier locals. */
typedef struct { double t; const double *x; const double *p; const double *c; } pb_ctx;
/* r = residuals(u); when Jb != NULL also Jb = d r / d u (row-major). */
typedef void (*pb_resfun)(const pb_ctx *ctx, const double *u, double *r, double *Jb);

static double pb_norm2(int n, const double *v) {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += v[i] * v[i];
    return sqrt(s);
}

/* Damped Newton on r(u) = 0, u warm-started by the caller and overwritten with the solution.
 * Converged when every |du_i| <= RTOL |u_i| + ATOL (or r == 0). Returns 0 or 1 (failure). */
static int pb_newton_damped(int n, double *u, pb_resfun f, const pb_ctx *ctx) {
    double r[PB_BLOCK_MAX], rt[PB_BLOCK_MAX], du[PB_BLOCK_MAX], ut[PB_BLOCK_MAX], J[PB_BLOCK_MAX * PB_BLOCK_MAX];
    int piv[PB_BLOCK_MAX];
    f(ctx, u, r, J);
    double norm = pb_norm2(n, r);
    for (int it = 0; it < PB_NEWTON_MAXIT; ++it) {
        if (!isfinite(norm)) return 1;
        if (norm == 0.0) return 0;
        double scale = 0.0;
        for (int i = 0; i < n * n; ++i) { double a = fabs(J[i]); if (a > scale) scale = a; }
        if (!isfinite(scale)) return 1;
        /* rounding: every residual within PB_NEWTON_ROUNDING of the size of its terms J u. Converged then
         * with this step: an unknown near zero beside large ones (a slipping clutch's hold beside a
         * stuck one's) cannot meet RTOL |u| + ATOL, and the line search stalls on the rounding noise. */
        int rounding = 1;
        for (int i = 0; i < n && rounding; ++i) {
            double terms = 0.0;
            for (int j = 0; j < n; ++j) terms += fabs(J[i * n + j] * u[j]);
            if (fabs(r[i]) > PB_NEWTON_ROUNDING * terms + PB_NEWTON_ATOL) rounding = 0;
        }
        if (pb_lu(n, J, piv, 1e-13 * (scale > 0.0 ? scale : 1.0)) != 0) return 1;
        for (int i = 0; i < n; ++i) du[i] = -r[i];
        pb_lu_solve(n, J, piv, du);
        int small = 1;
        for (int i = 0; i < n; ++i) {
            if (!isfinite(du[i])) return 1;
            if (fabs(du[i]) > PB_NEWTON_RTOL * fabs(u[i]) + PB_NEWTON_ATOL) small = 0;
        }
        if (small || rounding) { for (int i = 0; i < n; ++i) u[i] += du[i]; return 0; }
        double lam = 1.0, nt = 0.0;
        int accepted = 0;
        for (int ls = 0; ls < 40; ++ls, lam *= 0.5) {
            for (int i = 0; i < n; ++i) ut[i] = u[i] + lam * du[i];
            f(ctx, ut, rt, NULL);
            nt = pb_norm2(n, rt);
            if (isfinite(nt) && nt <= (1.0 - 1e-4 * lam) * norm) { accepted = 1; break; }
        }
        if (!accepted) return 1;
        for (int i = 0; i < n; ++i) u[i] = ut[i];
        if (nt == 0.0) return 0;
        f(ctx, u, r, J);
        norm = pb_norm2(n, r);
    }
    return 1;
}

/* One unknown where Newton failed (a law with zero slope at the guess, like c f |f| at f = 0):
 * widen a bracket around the guess until r changes sign, then regula falsi (Illinois). */
static int pb_scalar_bracket(double *u, pb_resfun f, const pb_ctx *ctx) {
    double a = *u, fa, b = *u, fb = 0.0;
    f(ctx, &a, &fa, NULL);
    if (!isfinite(fa)) return 1;
    if (fa == 0.0) return 0;
    double step = 1e-6 * (fabs(a) > 1.0 ? fabs(a) : 1.0);
    int found = 0;
    for (int k = 0; k < 1100 && !found; ++k, step *= 2.0) {
        for (int side = -1; side <= 1 && !found; side += 2) {
            b = a + side * step;
            f(ctx, &b, &fb, NULL);
            if (isfinite(fb) && (fb > 0.0) != (fa > 0.0)) found = 1;
        }
        if (!isfinite(step)) break;
    }
    if (!found) return 1;
    int last = 0;
    for (int it = 0; it < 400; ++it) {
        double c = (a * fb - b * fa) / (fb - fa), fc;
        if (!(c > fmin(a, b) && c < fmax(a, b))) c = 0.5 * (a + b);
        f(ctx, &c, &fc, NULL);
        if (!isfinite(fc)) return 1;
        if (fc == 0.0 || fabs(b - a) <= 4e-16 * fabs(c) + 1e-300) { *u = c; return 0; }
        if ((fc > 0.0) == (fb > 0.0)) { b = c; fb = fc; if (last == 1) fa *= 0.5; last = 1; }
        else { a = c; fa = fc; if (last == -1) fb *= 0.5; last = -1; }
    }
    *u = 0.5 * (a + b);
    return 0;
}

/* Newton first; a one-unknown block that Newton cannot solve falls back to the bracket. */
static int pb_newton(int n, double *u, pb_resfun f, const pb_ctx *ctx) {
    double guess = n == 1 ? u[0] : 0.0;
    if (pb_newton_damped(n, u, f, ctx) == 0) return 0;
    if (n != 1) return 1;
    u[0] = guess;
    return pb_scalar_bracket(u, f, ctx);
}

/* pb_lu with its pivots regularised to 1e-13 of A's largest entry (a linear block's Newton, the
 * block's slopes in the Jacobian); 1 where A holds a non-finite entry. */
static int pb_lu_scaled(int n, double *A, int *piv) {
    double scale = 0.0;
    for (int i = 0; i < n * n; ++i) { double a = fabs(A[i]); if (a > scale) scale = a; }
    if (!isfinite(scale)) return 1;
    return pb_lu(n, A, piv, 1e-13 * (scale > 0.0 ? scale : 1.0));
}

/* A block whose Jacobian does not depend on its unknowns (linear in them, as the frictions' holds
 * are): Newton's course on it, its first two iterations, the second on the first's LU (the Jacobian
 * is the same there), without evaluating and factoring the Jacobian again. Any other course (a
 * step the line search would shorten, a third iteration) is left to pb_newton from the warm start.
 * cache (layout.lu_cache_size doubles: a flag, the Jacobian last factored, its LU, the pivots, the
 * keys' values) keeps the last LU: a Jacobian equal to it bit for bit (the holds' depends on the
 * parameters and the stuck flags only) takes it instead of a new one, the same numbers; a Jacobian
 * that reads the parameters p[keys[0..n_keys)] alone (keys not NULL) is not evaluated again while
 * they keep the values it was made with. */
static int pb_newton_linear(int n, double *u, pb_resfun f, const pb_ctx *ctx, double *cache, const int *keys,
                            int n_keys) {
    double r[PB_BLOCK_MAX], du[PB_BLOCK_MAX], u0[PB_BLOCK_MAX], fresh[PB_BLOCK_MAX * PB_BLOCK_MAX];
    double *held = cache + 1, *A = cache + 1 + n * n, *pivots = cache + 1 + 2 * n * n, *values = pivots + n;
    int piv[PB_BLOCK_MAX], keyed = keys != NULL && cache[0] == 1.0;
    for (int k = 0; keyed && k < n_keys; ++k) keyed = values[k] == ctx->p[keys[k]];
    const double *J = keyed ? held : fresh;
    for (int i = 0; i < n; ++i) u0[i] = u[i];
    f(ctx, u, r, keyed ? NULL : fresh);
    double norm = pb_norm2(n, r);
    if (!isfinite(norm)) return pb_newton(n, u, f, ctx);
    if (norm == 0.0) return 0;
    if (keyed || (cache[0] == 1.0 && memcmp(held, fresh, sizeof(double) * (size_t)(n * n)) == 0)) {
        for (int i = 0; i < n; ++i) piv[i] = (int)pivots[i];
    } else {
        cache[0] = 0.0;
        for (int i = 0; i < n * n; ++i) A[i] = fresh[i];
        if (pb_lu_scaled(n, A, piv) != 0) return pb_newton(n, u, f, ctx);
        for (int i = 0; i < n * n; ++i) held[i] = fresh[i];
        for (int i = 0; i < n; ++i) pivots[i] = (double)piv[i];
        for (int k = 0; keys != NULL && k < n_keys; ++k) values[k] = ctx->p[keys[k]];
        cache[0] = 1.0;
    }
    for (int it = 0; it < 2; ++it) {
        int rounding = 1, small = 1;
        for (int i = 0; i < n && rounding; ++i) {
            double terms = 0.0;
            for (int j = 0; j < n; ++j) terms += fabs(J[i * n + j] * u[j]);
            if (fabs(r[i]) > PB_NEWTON_ROUNDING * terms + PB_NEWTON_ATOL) rounding = 0;
        }
        for (int i = 0; i < n; ++i) du[i] = -r[i];
        pb_lu_solve(n, A, piv, du);
        int finite = 1;
        for (int i = 0; i < n; ++i) {
            if (!isfinite(du[i])) finite = 0;
            else if (fabs(du[i]) > PB_NEWTON_RTOL * fabs(u[i]) + PB_NEWTON_ATOL) small = 0;
        }
        if (!finite) break;
        if (small || rounding) { for (int i = 0; i < n; ++i) u[i] += du[i]; return 0; }
        if (it > 0) break;
        for (int i = 0; i < n; ++i) u[i] += du[i];
        f(ctx, u, r, NULL);
        double nt = pb_norm2(n, r);
        if (!(isfinite(nt) && nt <= (1.0 - 1e-4) * norm)) break;
        if (nt == 0.0) return 0;
    }
    for (int i = 0; i < n; ++i) u[i] = u0[i];
    return pb_newton(n, u, f, ctx);
}

/* ---- finite-difference jacobian (used when the program has no exact one) --------------------- */
static int pb_jacobian_fd(double t, const double *x, const double *p, double *J, double *work) {
    double xp[PB_NXA], fp[PB_NXA], fm[PB_NXA];
    for (int i = 0; i < PB_NX; ++i) xp[i] = x[i];
    for (int j = 0; j < PB_NX; ++j) {
        double h = 6.0554544523933395e-06 * (fabs(x[j]) > 1.0 ? fabs(x[j]) : 1.0); /* cbrt(eps) */
        volatile double xh = x[j] + h;
        h = xh - x[j];
        xp[j] = x[j] + h;
        int rc = pb_rhs_impl(t, xp, p, fp, work);
        xp[j] = x[j] - h;
        rc |= pb_rhs_impl(t, xp, p, fm, work);
        xp[j] = x[j];
        if (rc) return rc;
        for (int i = 0; i < PB_NX; ++i) J[i * PB_NX + j] = (fp[i] - fm[i]) / (2.0 * h);
    }
    return 0;
}

/* ---- fixed-step integrators ------------------------------------------------------------------ */
#define PB_METHOD_LAST 3 /* 0 rk4, 1 euler-si, 2 ros2, 3 mixed */
#define PB_ROS2_GAMMA 1.7071067811865475 /* 1 + 1/sqrt(2) */
/* ROS2 keeps the LU of W for PB_ROS2_REUSE steps of the same length (to 1e-6) within one stretch
 * between stops (the outputs, breakpoints, a host step's ends) and until an event fires:
 * s[PB_SCRATCH_HELD] is the step length the LU in s + 6 NX was made for (0: none),
 * s[PB_SCRATCH_HELD + 1] the steps it has served. */
#define PB_ROS2_REUSE 4
#define PB_SCRATCH_HELD (6 * PB_NX + PB_NX * PB_NX)
/* s[PB_SCRATCH_SPLIT]: the halvings a ROS2 or semi-implicit Euler step must take (-1: as its split
 * test finds, pb_split), s[PB_SCRATCH_SPLIT + 1] the halvings the last step took; s[PB_SCRATCH_SCALE + i]: the largest
 * |x_i| of the run's accepted steps so far (the split test's scale, pb_rescale) */
#define PB_SCRATCH_SPLIT (PB_SCRATCH_HELD + 2)
#define PB_SCRATCH_SCALE (PB_SCRATCH_SPLIT + 2)
#define PB_SCRATCH_SIZE (PB_SCRATCH_SCALE + PB_NX)
/* the integer scratch: the pivots (PB_NXA), then the LU's pattern (pb_lu_pattern) */
#define PB_ISCRATCH_SIZE (PB_NXA + PB_NXA * PB_NXA + 2 * PB_NXA + 2)
static void pb_drop_jacobian(double *s) { s[PB_SCRATCH_HELD] = 0.0; s[PB_SCRATCH_HELD + 1] = 0.0; }
/* a run's scratch at its start: no LU held, the states' scales |x| */
static void pb_scratch_start(double *s, const double *x) {
    pb_drop_jacobian(s);
    s[PB_SCRATCH_SPLIT] = -1.0;
    s[PB_SCRATCH_SPLIT + 1] = 0.0;
    for (int i = 0; i < PB_NX; ++i) s[PB_SCRATCH_SCALE + i] = fabs(x[i]);
}
/* the scales after an accepted step (pb_advance): held over a step's trials, so that the trial steps
 * of an event's location and the step to the crossing split alike; ROS2's alone (the only method
 * that reads them), and without fmax, a libm call per state unless gcc may assume no NaN */
static void pb_rescale(int method, double *s, const double *x) {
    if (method != 2) return;
    double *scale = s + PB_SCRATCH_SCALE;
    for (int i = 0; i < PB_NX; ++i) {
        double a = fabs(x[i]);
        if (a > scale[i]) scale[i] = a;
    }
}
/* W = I - c J over the leading PB_NXF block (the quadratures' rows and columns dropped), J the
 * PB_NX x PB_NX Jacobian in A, compacted in place; then its LU (euler-si: c = h; ros2: gamma h). */
static int pb_w_lu(double c, double *A, int *piv) {
    for (int i = 0; i < PB_NXF; ++i)
        for (int j = 0; j < PB_NXF; ++j) A[i * PB_NXF + j] = (i == j ? 1.0 : 0.0) - c * A[i * PB_NX + j];
    return pb_lu(PB_NXF, A, piv, 0.0) != 0 ? PB_ERR_SINGULAR : 0;
}

static int pb_finite_state(const double *x) {
    for (int i = 0; i < PB_NX; ++i)
        if (!(fabs(x[i]) < PB_STATE_LIMIT)) return 0;
    return 1;
}

/* One ROS2 or semi-implicit Euler step from ta to tb (pb_step's methods 2 and 1) as 2^d equal steps,
 * d the halvings: those s[PB_SCRATCH_SPLIT] forces, or else the fewest (to PB_ROS2_SPLITS) whose
 * every step passes the method's split test (docs/conventions.md §8).
 * ROS2: |x+ - (x + h k1)| <= |h k1| / 2 + rtol max(|x|, scale) + atol in each state (its
 * second-order correction within half its first-order change and a share of its scale, pb_rescale):
 * a step that fails it had a W that missed a nonlinearity inside it (a manifold filling from choked
 * flow to ambient within one step at a wide-open-throttle tip-in).
 * Semi-implicit Euler: det(I - h J) > 0; below zero a real mode grows faster than 1/h (a clutch
 * engaging on its Stribeck curve) and (I - h J)^-1 turns its sign: the step throws the state the
 * wrong way.
 * pb_advance forces the halvings of a step's first try on its event location's trial steps and on
 * the step to the crossing, so that the state is a continuous function of the step's end there.
 * Split steps hold no LU from before and leave none. x is overwritten only on success. */
#define PB_ROS2_SPLITS 6
#define PB_ROS2_SPLIT_RTOL 0.02
#define PB_ROS2_SPLIT_ATOL 1e-9
static int pb_ros2_once(double ta, double tb, double *x, const double *p, double *work, double *s, int *piv, int *smooth);
static int pb_euler_si_once(double ta, double tb, double *x, const double *p, double *work, double *s, int *piv,
                            int *smooth);
static int pb_split(int method, double ta, double tb, double *x, const double *p, double *work, double *s, int *piv) {
    const int forced = (int)s[PB_SCRATCH_SPLIT];
    double xm[PB_NXA];
    int d = forced >= 0 ? forced : 0, rc;
    for (;;) {
        const int n = 1 << d;
        int smooth = 1;
        for (int i = 0; i < PB_NX; ++i) xm[i] = x[i];
        if (d > 0) pb_drop_jacobian(s);
        for (int j = 0; j < n && smooth; ++j) {
            double a = ta + (tb - ta) * ((double)j / (double)n), b = j + 1 == n ? tb : ta + (tb - ta) * ((double)(j + 1) / (double)n);
            rc = method == 2 ? pb_ros2_once(a, b, xm, p, work, s, piv, &smooth)
                             : pb_euler_si_once(a, b, xm, p, work, s, piv, &smooth);
            const int final = forced >= 0 || d >= PB_ROS2_SPLITS;
            if (rc == PB_ERR_NONFINITE && !final) { smooth = 0; continue; }  /* a blown-up try is split too */
            if (rc) return rc;
            if (final) smooth = 1;
        }
        if (smooth) break;
        ++d;
    }
    if (d > 0) pb_drop_jacobian(s);
    s[PB_SCRATCH_SPLIT + 1] = (double)d;
    for (int i = 0; i < PB_NX; ++i) x[i] = xm[i];
    return 0;
}

/* Whether det of the LU's matrix (pb_lu's row swaps in piv) is negative. */
static int pb_lu_negative(int n, const double *LU, const int *piv) {
    int negative = 0;
    for (int k = 0; k < n; ++k) negative ^= (LU[k * n + k] < 0.0) ^ (piv[k] != k);
    return negative;
}

/* One plain semi-implicit Euler step (pb_split): (I - h J) k = f over the states but the quadratures
 * (pb_w_lu), which take k = f(x) (forward Euler: an activity never falls); *smooth: det(I - h J) > 0. */
static int pb_euler_si_once(double ta, double tb, double *x, const double *p, double *work, double *s, int *piv,
                            int *smooth) {
    const double h = tb - ta;
    double lo = nextafter(ta, HUGE_VAL), hi = nextafter(tb, -HUGE_VAL);
    if (lo > hi) lo = 0.5 * (ta + tb);
    double *k1 = s, *xn = s + 5 * PB_NX, *A = s + 6 * PB_NX;
    int rc;
    if ((rc = pb_rhs_impl(lo, x, p, k1, work))) return rc;
    if ((rc = pb_jacobian_impl(lo, x, p, A, work))) return rc;
    if ((rc = pb_w_lu(h, A, piv))) return rc;
    *smooth = !pb_lu_negative(PB_NXF, A, piv);
    pb_lu_solve(PB_NXF, A, piv, k1);
    for (int i = 0; i < PB_NX; ++i) xn[i] = x[i] + h * k1[i];
    if (!pb_finite_state(xn)) return PB_ERR_NONFINITE;
    for (int i = 0; i < PB_NX; ++i) x[i] = xn[i];
    return 0;
}

/* One plain ROS2 step (pb_split); *smooth: whether it passes the split test. */
static int pb_ros2_once(double ta, double tb, double *x, const double *p, double *work, double *s, int *piv, int *smooth) {
    double h = tb - ta;
    double lo = nextafter(ta, HUGE_VAL), hi = nextafter(tb, -HUGE_VAL);
    if (lo > hi) lo = hi = 0.5 * (ta + tb);
    double *k1 = s, *k2 = s + PB_NX, *k4 = s + 3 * PB_NX, *xt = s + 4 * PB_NX, *xn = s + 5 * PB_NX;
    int rc;
    /* ROS2 (Verwer et al. 1999) over the leading PB_NXF states, W = I - gamma h J:
     *   W k1 = f(ta, x) + gamma h f_t,  W k2 = f(tb, x + h k1) - 2 k1 - gamma h f_t,
     *   x+ = x + h (3/2 k1 + 1/2 k2),  f_t = (f(tb, x) - f(ta, x)) / h;
     * order 2 for any W (a W-method), L-stable with gamma = 1 + 1/sqrt(2); without f_t a stiff
     * state driven by a time signal would lag it by (1 - 1/(2 gamma)) h. The quadratures
     * take the trapezoid of f(ta, x) and f(tb, x+): at the stage point x + h k1 a stiff state
     * (a manifold at wide-open throttle) is far from its path, and so the powers read there. */
    double *A = s + 6 * PB_NX, *held = s + PB_SCRATCH_HELD, *scale = s + PB_SCRATCH_SCALE;
    const double gh = PB_ROS2_GAMMA * h;
    if ((rc = pb_rhs_impl(lo, x, p, k1, work))) return rc;
    if ((rc = pb_rhs_impl(hi, x, p, k4, work))) return rc;
    for (int i = 0; i < PB_NXF; ++i) k4[i] = hi > lo ? gh * (k4[i] - k1[i]) / (hi - lo) : 0.0; /* gamma h df/dt */
    /* the held LU serves a step of the same length to the rounding of the times only: the trial steps
     * of an event's location, a hair apart, each take their own W (a W of a neighbour's length made
     * the located state differ from the bracket's by 1e-6 of a step's change); none held (0), a new
     * one, however short the step (a trial step's sixth halving can be shorter than that rounding) */
    if (!(held[0] > 0.0) || !(fabs(h - held[0]) <= 1e-14 * fmax(1.0, fabs(tb))) || held[1] >= PB_ROS2_REUSE) {
        held[0] = 0.0;
        if ((rc = pb_jacobian_impl(lo, x, p, A, work))) return rc;
        if ((rc = pb_w_lu(gh, A, piv))) return rc;
        pb_lu_pattern(PB_NXF, A, piv + PB_NXA);
        held[0] = h;
        held[1] = 0.0;
    }
    held[1] += 1.0;
    for (int i = 0; i < PB_NXF; ++i) k1[i] += k4[i];
    pb_lu_solve_sparse(PB_NXF, A, piv, piv + PB_NXA, k1);
    for (int i = 0; i < PB_NXF; ++i) xt[i] = x[i] + h * k1[i];
    for (int i = PB_NXF; i < PB_NX; ++i) xt[i] = x[i];
    if ((rc = pb_rhs_impl(hi, xt, p, k2, work))) return rc;
    for (int i = 0; i < PB_NXF; ++i) k2[i] -= 2.0 * k1[i] + k4[i];
    pb_lu_solve_sparse(PB_NXF, A, piv, piv + PB_NXA, k2);
    for (int i = 0; i < PB_NXF; ++i) xn[i] = x[i] + h * (1.5 * k1[i] + 0.5 * k2[i]);
    *smooth = 1;
    for (int i = 0; i < PB_NXF && *smooth; ++i)
        *smooth = fabs(xn[i] - xt[i]) <= 0.5 * fabs(xt[i] - x[i]) + PB_ROS2_SPLIT_RTOL * fmax(fabs(x[i]), scale[i])
                                         + PB_ROS2_SPLIT_ATOL;
    if (PB_NXF < PB_NX) { /* the quadratures: the trapezoid of f at the step's ends */
        for (int i = PB_NXF; i < PB_NX; ++i) xn[i] = x[i];
        if ((rc = pb_rhs_impl(hi, xn, p, k4, work))) return rc;
        for (int i = PB_NXF; i < PB_NX; ++i) xn[i] = x[i] + 0.5 * h * (k1[i] + k4[i]);
    }
    if (!pb_finite_state(xn)) return PB_ERR_NONFINITE;
    for (int i = 0; i < PB_NX; ++i) x[i] = xn[i];
    return 0;
}

/* One step of length h from ta to tb; x is overwritten only on success. s: PB_SCRATCH_SIZE doubles.
 * The last PB_NX - PB_NXF states are quadratures nothing reads (activities): the RK4 stages skip them. */
static int pb_step(int method, double ta, double tb, double *restrict x, const double *p, double *work, double *restrict s,
                   int *piv) {
    double h = tb - ta;
    double lo = nextafter(ta, HUGE_VAL), hi = nextafter(tb, -HUGE_VAL);
    if (lo > hi) lo = hi = 0.5 * (ta + tb);
    double *k1 = s, *k2 = s + PB_NX, *k3 = s + 2 * PB_NX, *k4 = s + 3 * PB_NX, *xt = s + 4 * PB_NX, *xn = s + 5 * PB_NX;
    int rc;
    if (method == 0) {
        double tm = pb_clamp(ta + 0.5 * h, lo, hi);
        if ((rc = pb_rhs_impl(lo, x, p, k1, work))) return rc;
        for (int i = 0; i < PB_NXF; ++i) xt[i] = x[i] + 0.5 * h * k1[i];
        if ((rc = pb_rhs_impl(tm, xt, p, k2, work))) return rc;
        for (int i = 0; i < PB_NXF; ++i) xt[i] = x[i] + 0.5 * h * k2[i];
        if ((rc = pb_rhs_impl(tm, xt, p, k3, work))) return rc;
        for (int i = 0; i < PB_NXF; ++i) xt[i] = x[i] + h * k3[i];
        if ((rc = pb_rhs_impl(hi, xt, p, k4, work))) return rc;
        for (int i = 0; i < PB_NX; ++i) xn[i] = x[i] + (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    } else if (method == 1 || method == 2) {
        return pb_split(method, ta, tb, x, p, work, s, piv);
    } else if (method == 3) {
        /* mixed Euler (seed 002): the stiff states S semi-implicit, the rest explicit,
         *   (I - h J_SS) k_S = f_S(ta, x),  k_N = f_N(ta, x),  x+ = x + h k;
         * state i is stiff where h |J_ii| >= 1/2 (a time constant under two steps) or where it and a
         * state j exchange energy, J_ij J_ji < 0, at h^2 |J_ij J_ji| >= 1/400 (an oscillation of
         * omega h >= 1/20: explicit Euler would grow it by omega^2 h / 2 per second, more than a
         * light damping takes out); chosen anew each step from the Jacobian at (ta, x), besides
         * those the model names (pb_stiff_named). */
        double *A = s + 6 * PB_NX;
        int *stiff = piv + PB_NXA, m = 0;
        if ((rc = pb_rhs_impl(lo, x, p, k1, work))) return rc;
        if ((rc = pb_jacobian_impl(lo, x, p, A, work))) return rc;
        for (int i = 0; i < PB_NXF; ++i) {
            int is_stiff = pb_stiff_named[i] || h * fabs(A[i * PB_NX + i]) >= 0.5;
            for (int j = 0; j < PB_NXF && !is_stiff; ++j) {
                double product = A[i * PB_NX + j] * A[j * PB_NX + i];
                is_stiff = j != i && product < 0.0 && h * h * -product >= 2.5e-3;
            }
            if (is_stiff) stiff[m++] = i;
        }
        for (int a = 0; a < m; ++a)  /* I - h J_SS, compacted in place */
            for (int b = 0; b < m; ++b)
                A[a * m + b] = (a == b ? 1.0 : 0.0) - h * A[stiff[a] * PB_NX + stiff[b]];
        for (int a = 0; a < m; ++a) k2[a] = k1[stiff[a]];
        if (m > 0) {
            if (pb_lu(m, A, piv, 0.0) != 0) return PB_ERR_SINGULAR;
            pb_lu_solve(m, A, piv, k2);
        }
        for (int a = 0; a < m; ++a) k1[stiff[a]] = k2[a];
        for (int i = 0; i < PB_NX; ++i) xn[i] = x[i] + h * k1[i];
    } else {
        return PB_ERR_METHOD;
    }
    if (!pb_finite_state(xn)) return PB_ERR_NONFINITE;
    for (int i = 0; i < PB_NX; ++i) x[i] = xn[i];
    return 0;
}

/* Row k: the state, and every output (keep NULL) or the n_keep outputs y[keep[i]] (none computed,
 * and so no implicit block checked at the row, when n_keep is 0). */
static int pb_write_row(int k, double t, const double *x, const double *p, double *work, double *out_x, double *out_y,
                        const int *keep, int n_keep) {
    for (int i = 0; i < PB_NX; ++i) out_x[(long)k * PB_NX + i] = x[i];
    if (keep && n_keep <= 0) return 0;
    double y[PB_NYA];
    int rc = pb_outputs_impl(t, x, p, y, work);
    if (!keep)
        for (int i = 0; i < PB_NY; ++i) out_y[(long)k * PB_NY + i] = y[i];
    else
        for (int i = 0; i < n_keep; ++i) out_y[(long)k * n_keep + i] = y[keep[i]];
    return rc;
}

/* ---- events ------------------------------------------------------------------------------------
 * g[k] is event k's condition, g[PB_NEA + k] its guard (non-zero: holds). Event k fires when its
 * condition crosses zero in pb_event_direction[k] (+1 from < 0 to >= 0, -1 from > 0 to <= 0, 0
 * either) within a step while its guard holds at the step's start and at the crossing. The crossing
 * is located by regula falsi (Illinois) on the time, each trial point a fresh step of the same
 * method from the step's start; the step then ends at the bracket's far side (the condition has
 * crossed), the events fire in declaration order, and the step goes on from there. A friction's
 * lock (PB_EVENT_FROM_ZERO) and unlock (PB_EVENT_SETTLED) rise from exactly zero too; after any
 * firing an unlock (and a friction's reverse, PB_EVENT_AFTER, which never fires at a crossing) also
 * fires at once where its guard holds and its condition is above zero (pb_settle). */
typedef struct { double *t; int *k; int cap; int n; } pb_log;

static int pb_crossed(int direction, double ga, double gb) {
    if (direction == 1) return ga < 0.0 && gb >= 0.0;
    if (direction == -1) return ga > 0.0 && gb <= 0.0;
    if (direction == 0) return (ga < 0.0 && gb >= 0.0) || (ga > 0.0 && gb <= 0.0);
    if (direction == PB_EVENT_FROM_ZERO || direction == PB_EVENT_SETTLED)
        return (ga < 0.0 && gb >= 0.0) || (ga <= 0.0 && gb > 0.0)
               || (direction == PB_EVENT_FROM_ZERO && ga <= PB_SLIP_ZERO && gb > PB_SLIP_ZERO);
    return 0;
}

/* After events at t: fire every unlock or reverse left inconsistent (guard holding, condition > 0),
 * again until none is; g is refreshed. */
static int pb_settle(double t, double *x, double *p, double *work, double *g, pb_log *log) {
    int rc;
    for (int round = 0; round <= PB_NEVENT; ++round) {
        int k = 0;
        while (k < PB_NEVENT && !((pb_event_direction[k] == PB_EVENT_SETTLED || pb_event_direction[k] == PB_EVENT_AFTER)
                                  && g[PB_NEA + k] != 0.0 && g[k] > 0.0)) ++k;
        if (k == PB_NEVENT) return 0;
        if ((rc = pb_event_apply_impl(k, t, x, p, work))) return rc;
        if (log->n < log->cap) { log->t[log->n] = t; log->k[log->n] = k; }
        log->n++;
        if ((rc = pb_events_impl(t, x, p, g, work))) return rc;
    }
    return PB_ERR_ZENO;
}

static int pb_armed(int k, const double *ga, const double *gb) {
    return pb_event_direction[k] != PB_EVENT_INITIAL && ga[PB_NEA + k] != 0.0 && pb_crossed(pb_event_direction[k], ga[k], gb[k]);
}

/* The crossing time of event k in (a, hi]: the far side of a bracket of width <= 1e-13 max(1, |t|). */
static int pb_locate(int method, int k, double a, const double *xa, double glo, double hi, double ghi, double *p,
                     double *work, double *s, int *piv, double *xt, double *gt, double *t_hit) {
    double lo = a;
    int side = 0, rc, direction = pb_event_direction[k];
    for (int it = 0; it < 200 && hi - lo > 1e-13 * fmax(1.0, fabs(hi)); ++it) {
        double tm = hi - ghi * (hi - lo) / (ghi - glo);
        if (!(tm > lo && tm < hi)) tm = 0.5 * (lo + hi);
        for (int i = 0; i < PB_NX; ++i) xt[i] = xa[i];
        if ((rc = pb_step(method, a, tm, xt, p, work, s, piv))) return rc;
        if ((rc = pb_events_impl(tm, xt, p, gt, work))) return rc;
        double gm = gt[k];
        if (pb_crossed(direction, glo, gm)) { hi = tm; ghi = gm; if (side == -1) glo *= 0.5; side = -1; }
        else { lo = tm; glo = gm; if (side == 1) ghi *= 0.5; side = 1; }
    }
    *t_hit = hi;
    return 0;
}

/* x = one step of the method from (a, xa) to t; gb = the event functions there. */
static int pb_step_from(int method, double a, double t, const double *xa, double *x, double *p, double *work,
                        double *s, int *piv, double *gb) {
    int rc;
    for (int i = 0; i < PB_NX; ++i) x[i] = xa[i];
    if ((rc = pb_step(method, a, t, x, p, work, s, piv))) return rc;
    return pb_events_impl(t, x, p, gb, work);
}

/* Advance x from ta to tb, handling the events inside; g holds the event functions at (ta, x).
 * A crossing in a step ROS2 split into 2^d pieces: the pieces are taken as steps of their own, each
 * with its own location (else every trial step of the location would take 2^d pieces); an event
 * fired inside a piece ends them, and the rest of the step is a step again. */
static int pb_advance(int method, double ta, double tb, double *x, double *p, double *work, double *s, int *piv,
                      double *g, pb_log *log) {
    if (PB_NEVENT == 0) {
        int rc = pb_step(method, ta, tb, x, p, work, s, piv);
        if (!rc) pb_rescale(method, s, x);
        return rc;
    }
    double xa[PB_NXA], xt[PB_NXA], gb[2 * PB_NEA], gt[2 * PB_NEA];
    int fired[PB_NEA], rc, stalled = 0, pieces = 0, piece = 0;
    double a = ta, piece_a = ta;
    while (a < tb) {
        const double b = pieces == 0 || piece + 1 >= pieces ? tb
                         : piece_a + (tb - piece_a) * ((double)(piece + 1) / (double)pieces);
        for (int i = 0; i < PB_NX; ++i) xa[i] = x[i];
        s[PB_SCRATCH_SPLIT] = -1.0;
        if ((rc = pb_step_from(method, a, b, xa, x, p, work, s, piv, gb))) return rc;
        /* ROS2: the halvings this try took serve the re-step, the trial steps and the step to the
         * crossing (pb_split: the state a continuous function of the step's end) */
        s[PB_SCRATCH_SPLIT] = s[PB_SCRATCH_SPLIT + 1];
        int any = 0;
        for (int k = 0; k < PB_NEVENT && !any; ++k) any = pb_armed(k, g, gb);
        if (any && method == 2 && s[PB_SCRATCH_HELD + 1] > 1.0) {
            /* a crossing after a ROS2 step on a held LU: step again on the Jacobian at (a, xa), the
             * one every trial step of pb_locate takes, so that the crossing is one of a continuous
             * map of the time (a W-method's result depends on its W: a lock found by the held W
             * and missed by the fresh one would lock a clutch still slipping), with the halvings its
             * own split test finds */
            pb_drop_jacobian(s);
            s[PB_SCRATCH_SPLIT] = -1.0;
            if ((rc = pb_step_from(method, a, b, xa, x, p, work, s, piv, gb))) return rc;
            s[PB_SCRATCH_SPLIT] = s[PB_SCRATCH_SPLIT + 1];
            any = 0;
            for (int k = 0; k < PB_NEVENT && !any; ++k) any = pb_armed(k, g, gb);
        }
        if (!any) { /* nothing crossed: the step stands */
            for (int k = 0; k < 2 * PB_NEA; ++k) g[k] = gb[k];
            pb_rescale(method, s, x);
            if (pieces) ++piece;
            a = b;
            continue;
        }
        if (pieces == 0 && s[PB_SCRATCH_SPLIT + 1] > 0.0) { /* a split step crossed: its pieces */
            pieces = 1 << (int)s[PB_SCRATCH_SPLIT + 1];
            piece = 0;
            piece_a = a;
            for (int i = 0; i < PB_NX; ++i) x[i] = xa[i];
            continue;
        }
        double t_hit = b;
        for (int k = 0; k < PB_NEVENT; ++k) {
            if (!pb_armed(k, g, gb)) continue;
            double tk;
            if ((rc = pb_locate(method, k, a, xa, g[k], b, gb[k], p, work, s, piv, xt, gt, &tk))) return rc;
            if (tk < t_hit) t_hit = tk;
        }
        if (t_hit < b)  /* an event before b: step again, to the crossing */
            if ((rc = pb_step_from(method, a, t_hit, xa, x, p, work, s, piv, gb))) return rc;
        int n_fired = 0;
        for (int k = 0; k < PB_NEVENT; ++k)
            if (pb_armed(k, g, gb) && gb[PB_NEA + k] != 0.0) fired[n_fired++] = k;
        for (int j = 0; j < n_fired; ++j) {
            if ((rc = pb_event_apply_impl(fired[j], t_hit, x, p, work))) return rc;
            if (!pb_finite_state(x)) return PB_ERR_NONFINITE;
            if (log->n < log->cap) { log->t[log->n] = t_hit; log->k[log->n] = fired[j]; }
            log->n++;
        }
        if (n_fired) {
            pb_drop_jacobian(s);
            if ((rc = pb_events_impl(t_hit, x, p, gb, work))) return rc;
            if ((rc = pb_settle(t_hit, x, p, work, gb, log))) return rc;
        }
        if (n_fired || t_hit < b) {
            /* time must advance past events, fired or not (a crossing located over and over whose
             * final step does not cross would otherwise creep on by 1e-13 s a loop) */
            stalled = t_hit - a > PB_EVENT_STALL * fmax(1.0, fabs(t_hit)) ? 0 : stalled + 1;
            if (stalled > PB_ZENO_LIMIT) return PB_ERR_ZENO;
        }
        for (int k = 0; k < 2 * PB_NEA; ++k) g[k] = gb[k];
        pb_rescale(method, s, x);
        if (pieces && !n_fired && t_hit == b) ++piece;
        else pieces = 0;
        a = t_hit;
    }
    s[PB_SCRATCH_SPLIT] = -1.0;
    return 0;
}

/* The initial events, in order, at t0; then the event functions there. */
static int pb_start_events(double t0, double *x, double *p, double *work, double *g, pb_log *log) {
    int rc;
    for (int k = 0; k < PB_NEVENT; ++k) {
        if (pb_event_direction[k] != PB_EVENT_INITIAL) continue;
        if ((rc = pb_event_apply_impl(k, t0, x, p, work))) return rc;
        if (log->n < log->cap) { log->t[log->n] = t0; log->k[log->n] = k; }
        log->n++;
    }
    return PB_NEVENT ? pb_events_impl(t0, x, p, g, work) : 0;
}

/* is_output's bits at a stop: a row there; a breakpoint there (the held W is dropped: an expression
 * may switch at it). */
#define PB_STOP_ROW 1
#define PB_STOP_BREAK 2

/* Whole fixed-step run: between consecutive stops ceil(len/dt_max) equal steps; rows at stops
 * flagged PB_STOP_ROW in is_output, each the state and the outputs (every one for keep NULL, else the
 * n_keep listed in keep); a ROS2 W held over a stop without PB_STOP_BREAK serves the steps after it.
 * Events change x and the discrete entries of p (the caller's copy) and are logged (time, index)
 * up to log_cap entries; *n_log counts them all. On failure: returns the code, *fail_t = time of
 * the last good state left in x. */
int pb_integrate(int method, int n_stops, const double *stops, const int *is_output, double dt_max, double *x,
                 double *p, double *work, double *out_x, double *out_y, const int *keep, int n_keep,
                 double *fail_t, int *n_written, double *log_t, int *log_k, int log_cap, int *n_log) {
    int k = 0, rc = 0;
    double g[2 * PB_NEA];
    pb_log log = {log_t, log_k, log_cap, 0};
    *n_written = 0;
    *n_log = 0;
    *fail_t = n_stops > 0 ? stops[0] : 0.0;
    if (n_stops <= 0) return 0;
    if (method < 0 || method > PB_METHOD_LAST) return PB_ERR_METHOD;
    double *s = (double *)malloc(sizeof(double) * (size_t)PB_SCRATCH_SIZE);
    int *piv = (int *)malloc(sizeof(int) * (size_t)PB_ISCRATCH_SIZE);
    if (!s || !piv) { free(s); free(piv); return PB_ERR_NOMEM; }
    pb_scratch_start(s, x);
    if (!pb_finite_state(x)) { rc = PB_ERR_NONFINITE; goto done; }
    if ((rc = pb_start_events(stops[0], x, p, work, g, &log))) goto done;
    if (is_output[0] & PB_STOP_ROW) {
        if ((rc = pb_write_row(k, stops[0], x, p, work, out_x, out_y, keep, n_keep))) goto done;
        *n_written = ++k;
    }
    for (int sidx = 0; sidx + 1 < n_stops; ++sidx) {
        double ta = stops[sidx], tb = stops[sidx + 1], len = tb - ta;
        if (is_output[sidx] & PB_STOP_BREAK) pb_drop_jacobian(s); /* an expression may switch there */
        if (len > 0.0) {
            double r = ceil(len / dt_max - 1e-9);
            long n = r < 1.0 ? 1 : (long)r;
            for (long i = 0; i < n; ++i) {
                double a = ta + len * ((double)i / (double)n);
                double b = (i + 1 == n) ? tb : ta + len * ((double)(i + 1) / (double)n);
                if ((rc = pb_advance(method, a, b, x, p, work, s, piv, g, &log))) { *fail_t = a; goto done; }
            }
        }
        *fail_t = tb;
        if (is_output[sidx + 1] & PB_STOP_ROW) {
            if ((rc = pb_write_row(k, tb, x, p, work, out_x, out_y, keep, n_keep))) goto done;
            *n_written = ++k;
        }
    }
done:
    *n_log = log.n;
    free(s);
    free(piv);
    return rc;
}

/* ---- stepping (simulation/stepper.py, export/c.py) ---------------------------------------------
 * A host drives the fixed-step loop one host step per call. pb_stepper_start applies the initial
 * events at t0 (as pb_integrate), then writes the event functions g (2 PB_NEA doubles, the caller
 * keeps them between calls) and the outputs y at (t0, x). pb_stepper_step advances from ta to tb:
 * the breakpoints b(p) strictly inside (ta, tb) split the host step (duplicates merged) and each
 * piece takes ceil(len/dt - 1e-9) equal steps of pb_advance (events and stick-slip inside), exactly
 * as pb_integrate between two stops; then y at tb. The inputs are whatever p holds (held over the
 * host step). *n_log counts the events fired (added to). A failed step leaves x, the named entries
 * of p (PB_NP: the discrete variables), work and g as they were before the call; *fail_t is the
 * time of the last good sub-step. */
int pb_stepper_start(double t0, double *x, double *p, double *work, double *g, double *y, int *n_log) {
    pb_log log = {NULL, NULL, 0, 0};
    int rc;
    if (!pb_finite_state(x)) return PB_ERR_NONFINITE;
    rc = pb_start_events(t0, x, p, work, g, &log);
    *n_log += log.n;
    if (rc) return rc;
    return pb_outputs_impl(t0, x, p, y, work);
}

int pb_stepper_step(int method, double ta, double tb, double dt, double *x, double *p, double *work, double *g,
                    double *y, int *n_log, double *fail_t) {
    double s[PB_SCRATCH_SIZE], x_keep[PB_NXA], p_keep[PB_NP + 1], w_keep[PB_NWORK + 1],
        g_keep[2 * PB_NEA], stops[PB_NBREAK + 2], bps[PB_NBREAK + 1];
    int piv[PB_ISCRATCH_SIZE], rc = 0, n_stops = 0;
    pb_log log = {NULL, NULL, 0, 0};
    *fail_t = ta;
    if (method < 0 || method > PB_METHOD_LAST) return PB_ERR_METHOD;
    pb_scratch_start(s, x);
    memcpy(x_keep, x, sizeof(double) * PB_NX);
    memcpy(p_keep, p, sizeof(double) * PB_NP);
    memcpy(w_keep, work, sizeof(double) * PB_NWORK);
    memcpy(g_keep, g, sizeof(double) * 2 * PB_NEA);
    stops[n_stops++] = ta;
    if (PB_NBREAK > 0) {
        int nb = pb_breakpoints(p, bps), m = 0;
        for (int i = 0; i < nb; ++i)
            if (isfinite(bps[i]) && bps[i] > ta && bps[i] < tb) bps[m++] = bps[i];
        for (int i = 1; i < m; ++i) {
            double b = bps[i];
            int j = i - 1;
            while (j >= 0 && bps[j] > b) { bps[j + 1] = bps[j]; --j; }
            bps[j + 1] = b;
        }
        for (int i = 0; i < m; ++i)
            if (bps[i] != stops[n_stops - 1]) stops[n_stops++] = bps[i];
    }
    stops[n_stops++] = tb;
    for (int sidx = 0; sidx + 1 < n_stops; ++sidx) {
        double a0 = stops[sidx], b0 = stops[sidx + 1], len = b0 - a0;
        if (!(len > 0.0)) continue;
        pb_drop_jacobian(s);
        double r = ceil(len / dt - 1e-9);
        long n = r < 1.0 ? 1 : (long)r;
        for (long i = 0; i < n; ++i) {
            double a = a0 + len * ((double)i / (double)n);
            double b = (i + 1 == n) ? b0 : a0 + len * ((double)(i + 1) / (double)n);
            if ((rc = pb_advance(method, a, b, x, p, work, s, piv, g, &log))) { *fail_t = a; goto failed; }
        }
    }
    if ((rc = pb_outputs_impl(tb, x, p, y, work))) { *fail_t = tb; goto failed; }
    *n_log += log.n;
    return 0;
failed:
    memcpy(x, x_keep, sizeof(double) * PB_NX);
    memcpy(p, p_keep, sizeof(double) * PB_NP);
    memcpy(work, w_keep, sizeof(double) * PB_NWORK);
    memcpy(g, g_keep, sizeof(double) * 2 * PB_NEA);
    return rc;
}

/* ---- batches -----------------------------------------------------------------------------------
 * pb_batch runs n_sets parameter sets through the fixed-step loop of pb_integrate, spread over
 * n_threads POSIX threads (the calling thread is one of them), each claiming the next set not yet
 * run: the sets' results are written at their own index, so the order never depends on the threads.
 * Set i starts from x0[i*NX..] with p = p_base whose first n_head entries are heads[i*n_head..];
 * its own breakpoints pb_breakpoints(p) are merged into the output times (as integrate.py merges
 * them: those finite and strictly inside the run, duplicates merged), and between two stops it takes
 * ceil(len/dt_max) equal steps exactly as pb_integrate does, with the Newton warm starts at zero.
 * After every step (and at the start) it evaluates its variables: variable v is
 * var_scale[v] * val[var_a[v]] * (var_b[v] >= 0 ? val[var_b[v]] : 1), val = [x (NX), y (NY)]
 * (the outputs only when a variable reads them), and folds them into the metrics: metric m reduces
 * variable metric_var[m] by metric_red[m] (PB_RED_*: the integral, mean and rms by the trapezoidal
 * rule over the steps; the mean and rms divided by the run's length; min, max, max_abs propagate a
 * NaN). At the output stops it writes series[(i*n_rows + row)*n_series + s] = variable series_var[s].
 * status[i] gets pb_integrate's code (fail_t[i] the time of the last good state, n_events[i] the
 * events fired); sets with skip[i] != 0 are not run and nothing of theirs is written. control[0]
 * non-zero (set by another thread) stops the batch before the next set; control[1] counts the sets
 * done. Returns 0, or PB_ERR_NOMEM / PB_ERR_METHOD before any set ran. */
#include <pthread.h>

#define PB_RED_FINAL 0
#define PB_RED_MIN 1
#define PB_RED_MAX 2
#define PB_RED_MAX_ABS 3
#define PB_RED_MEAN 4
#define PB_RED_RMS 5
#define PB_RED_INTEGRAL 6
#define PB_BATCH_MAX_THREADS 256
#define PB_BATCH_PAD 16 /* doubles (128 bytes) before and after a thread's buffers */

typedef struct {
    int method, n_times, n_rows;
    const double *times;
    double dt_max;
    int n_sets, n_head, n_p;
    const double *heads, *p_base, *x0;
    const int *skip;
    int n_vars, n_step_vars; /* the first n_step_vars are those the metrics read */
    const int *var_a, *var_b;
    const double *var_scale;
    int n_metrics;
    const int *metric_var, *metric_red;
    double *metrics;
    int n_series;
    const int *series_var;
    double *series;
    int *status;
    double *fail_t;
    int *n_events;
    volatile int *control;
    int y_metrics, y_series; /* the metrics / the series read an output */
    int next;
    pthread_mutex_t lock;
} pb_batch_job;

/* One thread's buffers. */
typedef struct {
    double *p, *x, *work, *s, *stops, *bps, *val, *v, *acc, *prev;
    int *piv, *is_out;
    double *block;
    int *iblock;
} pb_batch_scratch;

static void pb_batch_free(pb_batch_scratch *w) { free(w->block); free(w->iblock); }

static int pb_batch_alloc(const pb_batch_job *job, pb_batch_scratch *w) {
    size_t n_stops = (size_t)job->n_times + PB_NBREAK + 1;
    size_t n_s = (size_t)PB_SCRATCH_SIZE;
    size_t sizes[10] = {(size_t)job->n_p + 1, PB_NXA, (size_t)PB_NWORK + 1, n_s, n_stops, PB_NBREAK + 1,
                        (size_t)(PB_NX + PB_NY + 1), (size_t)job->n_vars + 1, (size_t)job->n_metrics + 1,
                        (size_t)job->n_metrics + 1};
    size_t total = 2 * PB_BATCH_PAD;
    for (int k = 0; k < 10; ++k) total += sizes[k];
    w->block = (double *)malloc(sizeof(double) * total);
    w->iblock = (int *)malloc(sizeof(int) * ((size_t)PB_ISCRATCH_SIZE + n_stops));
    if (!w->block || !w->iblock) { pb_batch_free(w); return PB_ERR_NOMEM; }
    double **slots[10] = {&w->p, &w->x, &w->work, &w->s, &w->stops, &w->bps, &w->val, &w->v, &w->acc, &w->prev};
    double *at = w->block + PB_BATCH_PAD; /* no cache line shared with another thread's buffers */
    for (int k = 0; k < 10; ++k) { *slots[k] = at; at += sizes[k]; }
    w->piv = w->iblock;
    w->is_out = w->iblock + PB_ISCRATCH_SIZE;
    return 0;
}

/* The output times merged with the set's breakpoints (as np.union1d; is_out PB_STOP_ROW where
 * np.isin(stops, times), PB_STOP_BREAK where np.isin(stops, breakpoints)). */
static int pb_batch_stops(const pb_batch_job *job, const double *p, double *bps, double *stops, int *is_out) {
    const double *times = job->times;
    const int n_times = job->n_times;
    const double t0 = times[0], t1 = times[n_times - 1];
    int m = 0;
    if (PB_NBREAK > 0) {
        int nb = pb_breakpoints(p, bps);
        for (int i = 0; i < nb; ++i)
            if (isfinite(bps[i]) && bps[i] > t0 && bps[i] < t1) bps[m++] = bps[i];
        for (int i = 1; i < m; ++i) { /* insertion sort: a few breakpoints */
            double b = bps[i];
            int j = i - 1;
            while (j >= 0 && bps[j] > b) { bps[j + 1] = bps[j]; --j; }
            bps[j + 1] = b;
        }
    }
    int n = 0, i = 0, j = 0;
    while (i < n_times || j < m) {
        double value;
        int out;
        if (j >= m || (i < n_times && times[i] <= bps[j])) { value = times[i++]; out = PB_STOP_ROW; }
        else { value = bps[j++]; out = PB_STOP_BREAK; }
        if (n > 0 && stops[n - 1] == value) { is_out[n - 1] |= out; continue; }
        stops[n] = value;
        is_out[n] = out;
        ++n;
    }
    return n;
}

/* The first n_v variables at (t, x): val = [x, y] (y when with_y), then v. */
static int pb_batch_values(const pb_batch_job *job, pb_batch_scratch *w, double t, int with_y, int n_v) {
    int rc = 0;
    for (int i = 0; i < PB_NX; ++i) w->val[i] = w->x[i];
    if (with_y) {
        double y[PB_NYA];
        rc = pb_outputs_impl(t, w->x, w->p, y, w->work);
        for (int i = 0; i < PB_NY; ++i) w->val[PB_NX + i] = y[i];
    }
    for (int k = 0; k < n_v; ++k) {
        double v = job->var_scale[k] * w->val[job->var_a[k]];
        if (job->var_b[k] >= 0) v *= w->val[job->var_b[k]];
        w->v[k] = v;
    }
    return rc;
}

/* Fold the variables into the metrics: h = 0 at the start (initialises them), else the step's length. */
static void pb_batch_fold(const pb_batch_job *job, pb_batch_scratch *w, double h, int first) {
    for (int m = 0; m < job->n_metrics; ++m) {
        const double v = w->v[job->metric_var[m]];
        double *acc = &w->acc[m];
        switch (job->metric_red[m]) {
        case PB_RED_MIN: if (first || (*acc == *acc && !(v >= *acc))) *acc = v; break;
        case PB_RED_MAX: if (first || (*acc == *acc && !(v <= *acc))) *acc = v; break;
        case PB_RED_MAX_ABS: if (first || (*acc == *acc && !(fabs(v) <= *acc))) *acc = fabs(v); break;
        case PB_RED_MEAN:
        case PB_RED_INTEGRAL: *acc = first ? 0.0 : *acc + 0.5 * h * (w->prev[m] + v); break;
        case PB_RED_RMS: *acc = first ? 0.0 : *acc + 0.5 * h * (w->prev[m] * w->prev[m] + v * v); break;
        default: *acc = v; break; /* PB_RED_FINAL */
        }
        w->prev[m] = v;
    }
}

static void pb_batch_row(const pb_batch_job *job, const pb_batch_scratch *w, int set, int row) {
    double *out = job->series + ((size_t)set * (size_t)job->n_rows + (size_t)row) * (size_t)job->n_series;
    for (int s = 0; s < job->n_series; ++s) out[s] = w->v[job->series_var[s]];
}

/* Set `set` from its start to the end (pb_integrate's loop); returns its status. */
static int pb_batch_run(const pb_batch_job *job, pb_batch_scratch *w, int set, double *fail_t, int *n_log) {
    double g[2 * PB_NEA];
    pb_log log = {NULL, NULL, 0, 0};
    int rc = 0, row = 0;
    memcpy(w->p, job->p_base, sizeof(double) * (size_t)job->n_p);
    memcpy(w->p, job->heads + (size_t)set * (size_t)job->n_head, sizeof(double) * (size_t)job->n_head);
    memcpy(w->x, job->x0 + (size_t)set * PB_NX, sizeof(double) * PB_NX);
    memset(w->work, 0, sizeof(double) * (PB_NWORK + 1));
    pb_scratch_start(w->s, w->x);
    const int n_stops = pb_batch_stops(job, w->p, w->bps, w->stops, w->is_out);
    const double *stops = w->stops;
    const int y_all = job->y_metrics || job->y_series;
    *fail_t = stops[0];
    if (!pb_finite_state(w->x)) { rc = PB_ERR_NONFINITE; goto done; }
    if ((rc = pb_start_events(stops[0], w->x, w->p, w->work, g, &log))) goto done;
    const int first_row = w->is_out[0] & PB_STOP_ROW;
    if ((rc = pb_batch_values(job, w, stops[0], job->y_metrics || (first_row && job->y_series),
                              first_row ? job->n_vars : job->n_step_vars))) goto done;
    pb_batch_fold(job, w, 0.0, 1);
    if (first_row) pb_batch_row(job, w, set, row++);
    for (int sidx = 0; sidx + 1 < n_stops; ++sidx) {
        double ta = stops[sidx], tb = stops[sidx + 1], len = tb - ta;
        const int is_row = w->is_out[sidx + 1] & PB_STOP_ROW;
        if (w->is_out[sidx] & PB_STOP_BREAK) pb_drop_jacobian(w->s);
        double sampled = -HUGE_VAL; /* the time at which w->v was last computed with the outputs a row needs */
        if (len > 0.0) {
            double r = ceil(len / job->dt_max - 1e-9);
            long n = r < 1.0 ? 1 : (long)r;
            for (long i = 0; i < n; ++i) {
                double a = ta + len * ((double)i / (double)n);
                double b = (i + 1 == n) ? tb : ta + len * ((double)(i + 1) / (double)n);
                if ((rc = pb_advance(job->method, a, b, w->x, w->p, w->work, w->s, w->piv, g, &log))) { *fail_t = a; goto done; }
                const int last = is_row && i + 1 == n;
                if ((rc = pb_batch_values(job, w, b, job->y_metrics || (last && job->y_series),
                                          last ? job->n_vars : job->n_step_vars))) { *fail_t = b; goto done; }
                pb_batch_fold(job, w, b - a, 0);
                if (last) sampled = b;
            }
        }
        *fail_t = tb;
        if (is_row) {
            if (sampled != tb && (rc = pb_batch_values(job, w, tb, y_all, job->n_vars))) goto done;
            pb_batch_row(job, w, set, row++);
        }
    }
done:
    *n_log = log.n;
    if (rc == 0) {
        const double span = stops[n_stops - 1] - stops[0];
        for (int m = 0; m < job->n_metrics; ++m) {
            double value = w->acc[m];
            if (job->metric_red[m] == PB_RED_MEAN) value = value / span;
            else if (job->metric_red[m] == PB_RED_RMS) value = sqrt(value / span);
            job->metrics[(size_t)set * (size_t)job->n_metrics + m] = value;
        }
    }
    return rc;
}

static void *pb_batch_worker(void *arg) {
    pb_batch_job *job = (pb_batch_job *)arg;
    pb_batch_scratch w;
    if (pb_batch_alloc(job, &w) != 0) return NULL; /* the other threads (the caller's at least) go on */
    for (size_t k = 0; k < (size_t)(PB_NX + PB_NY + 1); ++k) w.val[k] = 0.0;
    for (;;) {
        pthread_mutex_lock(&job->lock);
        int set = job->control[0] ? job->n_sets : job->next;
        while (set < job->n_sets && job->skip[set]) ++set;
        job->next = set + 1;
        pthread_mutex_unlock(&job->lock);
        if (set >= job->n_sets) break;
        double fail_t;
        int n_log;
        int rc = pb_batch_run(job, &w, set, &fail_t, &n_log);
        job->fail_t[set] = fail_t;
        job->n_events[set] = n_log;
        job->status[set] = rc;
        pthread_mutex_lock(&job->lock);
        job->control[1] += 1;
        pthread_mutex_unlock(&job->lock);
    }
    pb_batch_free(&w);
    return NULL;
}

int pb_batch(int method, int n_times, const double *times, double dt_max, int n_sets, int n_head,
             const double *heads, int n_p, const double *p_base, const double *x0, const int *skip, int n_vars,
             int n_step_vars, const int *var_a, const int *var_b, const double *var_scale, int n_metrics,
             const int *metric_var, const int *metric_red, double *metrics, int n_series, const int *series_var,
             double *series, int n_rows, int *status, double *fail_t, int *n_events, int n_threads, int *control) {
    if (method < 0 || method > PB_METHOD_LAST) return PB_ERR_METHOD;
    if (n_sets <= 0 || n_times <= 0) return 0;
    pb_batch_job job;
    memset(&job, 0, sizeof job);
    job.method = method; job.n_times = n_times; job.n_rows = n_rows; job.times = times; job.dt_max = dt_max;
    job.n_sets = n_sets; job.n_head = n_head; job.n_p = n_p; job.heads = heads; job.p_base = p_base; job.x0 = x0;
    job.skip = skip; job.n_vars = n_vars; job.n_step_vars = n_step_vars; job.var_a = var_a; job.var_b = var_b;
    job.var_scale = var_scale; job.n_metrics = n_metrics; job.metric_var = metric_var; job.metric_red = metric_red;
    job.metrics = metrics; job.n_series = n_series; job.series_var = series_var; job.series = series;
    job.status = status; job.fail_t = fail_t; job.n_events = n_events; job.control = (volatile int *)control;
    for (int m = 0; m < n_metrics; ++m)
        if (var_a[metric_var[m]] >= PB_NX || var_b[metric_var[m]] >= PB_NX) job.y_metrics = 1;
    for (int s = 0; s < n_series; ++s)
        if (var_a[series_var[s]] >= PB_NX || var_b[series_var[s]] >= PB_NX) job.y_series = 1;
    if (pthread_mutex_init(&job.lock, NULL) != 0) return PB_ERR_NOMEM;
    if (n_threads > PB_BATCH_MAX_THREADS) n_threads = PB_BATCH_MAX_THREADS;
    if (n_threads > n_sets) n_threads = n_sets;
    pthread_t threads[PB_BATCH_MAX_THREADS];
    int started = 0;
    for (int k = 1; k < n_threads; ++k) {
        if (pthread_create(&threads[started], NULL, pb_batch_worker, &job) != 0) break; /* fewer threads */
        ++started;
    }
    pb_batch_worker(&job); /* this thread too */
    for (int k = 0; k < started; ++k) pthread_join(threads[k], NULL);
    pthread_mutex_destroy(&job.lock);
    /* sets no thread could run for want of memory (every thread failed to allocate) */
    return job.next < n_sets && !job.control[0] ? PB_ERR_NOMEM : 0;
}
