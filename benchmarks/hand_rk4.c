/* Hand-written classic RK4 references for the benchmarks (benchmarks/run_benchmarks.py).
 *
 * The same equations powerbond derives for examples/half_car.yaml and for the mass–spring–damper
 * chain of benchmarks/models.py, integrated with the same method: fixed steps t_i = i dt, RK4 with
 * k1 at the start of the step, k2 and k3 at the midpoint, k4 at the end, the state stored every
 * `every` steps (row 0 is the initial state). Like powerbond, the right-hand side sees time clamped
 * into the open step (nextafter of its ends), so a condition such as t <= l/v switches exactly at a
 * step boundary that falls on the discontinuity. Unlike powerbond, nothing else is computed: no
 * outputs (efforts, flows, powers), no finiteness check, no breakpoint bookkeeping.
 *
 * Built with the same compiler and flags as powerbond's generated code (-O2 -fPIC -shared -std=c99).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.141592653589793

/* ---- half car ---------------------------------------------------------------------------------
 * x = [q_f, q_r, p (body momentum), L (pitch momentum)]; par as in examples/half_car.yaml:
 * m, J, a, b, k_f, c_f, k_r, c_r, h, l, v, t_r. */
typedef struct { double m, J, a, b, k_f, c_f, k_r, c_r, h, l, v, t_r; } half_car_par;

static inline void half_car_rhs(double t, const double *x, const half_car_par *P, double *dx) {
    double v = x[2] / P->m;          /* heave velocity */
    double w = x[3] / P->J;          /* pitch rate */
    double u_f = (t <= P->l / P->v) ? P->h * PI * P->v / P->l * cos(PI * P->v * t / P->l) : 0.0;
    double u_r = (t >= P->t_r && t <= P->t_r + P->l / P->v)
                     ? P->h * PI * P->v / P->l * cos(PI * P->v * (t - P->t_r) / P->l) : 0.0;
    double dq_f = u_f - (v + P->b * w);
    double dq_r = u_r - (v - P->a * w);
    double F_f = P->k_f * x[0] + P->c_f * dq_f;
    double F_r = P->k_r * x[1] + P->c_r * dq_r;
    dx[0] = dq_f;
    dx[1] = dq_r;
    dx[2] = F_f + F_r;
    dx[3] = P->b * F_f - P->a * F_r;
}

/* n_steps RK4 steps of dt from x (4 doubles, overwritten with the final state); out gets
 * n_steps / every + 1 rows of 4. Returns 0. */
int half_car_rk4(const double *par, long n_steps, double dt, long every, double *x, double *out) {
    half_car_par P;
    memcpy(&P, par, sizeof P);
    double k1[4], k2[4], k3[4], k4[4], xt[4];
    long row = 0;
    memcpy(out, x, sizeof k1);
    for (long s = 0; s < n_steps; ++s) {
        double ta = (double)s * dt, tb = (double)(s + 1) * dt;
        double lo = nextafter(ta, HUGE_VAL), hi = nextafter(tb, -HUGE_VAL), tm = ta + 0.5 * dt;
        half_car_rhs(lo, x, &P, k1);
        for (int i = 0; i < 4; ++i) xt[i] = x[i] + 0.5 * dt * k1[i];
        half_car_rhs(tm, xt, &P, k2);
        for (int i = 0; i < 4; ++i) xt[i] = x[i] + 0.5 * dt * k2[i];
        half_car_rhs(tm, xt, &P, k3);
        for (int i = 0; i < 4; ++i) xt[i] = x[i] + dt * k3[i];
        half_car_rhs(hi, xt, &P, k4);
        for (int i = 0; i < 4; ++i) x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        if ((s + 1) % every == 0) memcpy(out + 4 * ++row, x, sizeof k1);
    }
    return 0;
}

/* ---- chain of n mass-spring-damper cells -------------------------------------------------------
 * x = [p_1 .. p_n, q_1 .. q_n] (mass momenta, spring deflections); par = m, k, c, F0, w.
 * p_i' = k q_{i-1} - k q_i - c v_i (+ F0 sin(w t) instead of k q_0 for i = 1), q_i' = v_i - v_{i+1},
 * v_i = p_i / m, v_{n+1} = 0 (the last spring is grounded). */
static inline void chain_rhs(int n, double t, const double *x, const double *par, double *dx) {
    const double m = par[0], k = par[1], c = par[2], F0 = par[3], w = par[4];
    const double *P = x, *Q = x + n;
    double *dP = dx, *dQ = dx + n;
    double v = P[0] / m;
    for (int i = 0; i < n; ++i) {
        double v_next = (i + 1 < n) ? P[i + 1] / m : 0.0;
        double left = (i == 0) ? F0 * sin(w * t) : k * Q[i - 1];
        dP[i] = left - k * Q[i] - c * v;
        dQ[i] = v - v_next;
        v = v_next;
    }
}

/* As half_car_rk4 for the 2 n states of the chain. Returns 0, or -3 if out of memory. */
int chain_rk4(int n, const double *par, long n_steps, double dt, long every, double *x, double *out) {
    const int nx = 2 * n;
    double *k1 = (double *)malloc(sizeof(double) * 5 * (size_t)nx);
    if (!k1) return -3;
    double *k2 = k1 + nx, *k3 = k2 + nx, *k4 = k3 + nx, *xt = k4 + nx;
    long row = 0;
    memcpy(out, x, sizeof(double) * (size_t)nx);
    for (long s = 0; s < n_steps; ++s) {
        double ta = (double)s * dt, tb = (double)(s + 1) * dt, tm = ta + 0.5 * dt;
        chain_rhs(n, ta, x, par, k1);
        for (int i = 0; i < nx; ++i) xt[i] = x[i] + 0.5 * dt * k1[i];
        chain_rhs(n, tm, xt, par, k2);
        for (int i = 0; i < nx; ++i) xt[i] = x[i] + 0.5 * dt * k2[i];
        chain_rhs(n, tm, xt, par, k3);
        for (int i = 0; i < nx; ++i) xt[i] = x[i] + dt * k3[i];
        chain_rhs(n, tb, xt, par, k4);
        for (int i = 0; i < nx; ++i) x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        if ((s + 1) % every == 0) memcpy(out + (size_t)nx * (size_t)++row, x, sizeof(double) * (size_t)nx);
    }
    free(k1);
    return 0;
}
