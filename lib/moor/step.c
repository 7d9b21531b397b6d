/* The fixed-step RK4 integration of the equation of motion, with the
 * radiation memory as a trapezoid sum over the stored accelerations
 * (share/doc/moor.md, "Time stepping"). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "moor.h"
#include "moor_internal.h"
#include "waves.h"

double moor_ramp(double t, double ramp)
{
    if (!(ramp > 0) || t >= ramp)
        return 1;
    return t <= 0 ? 0 : 0.5 * (1 - cos(M_PI * t / ramp));
}

double moor_elevation(const moor_model *m, double t)
{
    double eta = 0;
    for (size_t i = 0; i < m->nwaves; i++)
        eta += m->amplitude[i] * cos(m->omega[i] * t + m->phase[i]);
    return eta;
}

/* X1 + X2 (unramped) at time t into f[6]. */
void moor_wave_load(const moor_model *m, int second_order, double t, double f[6])
{
    memset(f, 0, 6 * sizeof *f);
    if (m->excitation) {
        for (size_t i = 0; i < m->nwaves; i++) {
            double th = m->omega[i] * t + m->phase[i], c = cos(th), s = sin(th);
            const double *X = m->excitation + 12 * i;
            for (int j = 0; j < 6; j++)
                f[j] += m->amplitude[i] * (X[2 * j] * c - X[2 * j + 1] * s);
        }
    }
    if (second_order && m->drift)
        for (int j = 0; j < 6; j++)
            f[j] += hk_slow_drift_force((hk_qtf_form)m->drift_form, m->nwaves, m->amplitude,
                                        m->omega, m->phase, m->drift + j, 6, t);
}

/* ---- 6 x 6 LU with partial pivoting -------------------------------------- */

int moor_lu(double A[36], int piv[6])
{
    for (int k = 0; k < 6; k++) {
        int p = k;
        for (int i = k + 1; i < 6; i++)
            if (fabs(A[6 * i + k]) > fabs(A[6 * p + k]))
                p = i;
        piv[k] = p;
        if (A[6 * p + k] == 0)
            return -1;
        if (p != k)
            for (int j = 0; j < 6; j++) {
                double t = A[6 * k + j];
                A[6 * k + j] = A[6 * p + j];
                A[6 * p + j] = t;
            }
        for (int i = k + 1; i < 6; i++) {
            double l = A[6 * i + k] /= A[6 * k + k];
            for (int j = k + 1; j < 6; j++)
                A[6 * i + j] -= l * A[6 * k + j];
        }
    }
    return 0;
}

void moor_lu_solve(const double LU[36], const int piv[6], double b[6])
{
    for (int k = 0; k < 6; k++) {
        double t = b[k];
        b[k] = b[piv[k]];
        b[piv[k]] = t;
    }
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < i; j++)
            b[i] -= LU[6 * i + j] * b[j];
    for (int i = 5; i >= 0; i--) {
        for (int j = i + 1; j < 6; j++)
            b[i] -= LU[6 * i + j] * b[j];
        b[i] /= LU[6 * i + i];
    }
}

/* ---- the right-hand side --------------------------------------------------- */

typedef struct stepper {
    const moor_model *m;
    const moor_options *opt;
    double LU[36];
    int piv[6];
    double *hist;     /* [nk][6] ring of accelerations a_n, slot n mod nk */
    size_t nhist;     /* ring size (>= 1) */
} stepper;

/* The static and quasi-static loads at motion x, velocity v, time t. */
static void applied_load(const stepper *s, double t, const double x[6], const double v[6],
                         double f[6])
{
    const moor_model *m = s->m;
    moor_wave_load(m, s->opt->second_order, t, f);
    double r = moor_ramp(t, s->opt->ramp);
    for (int i = 0; i < 6; i++)
        f[i] *= r;
    if (m->berth)
        moor_berth_loads(m->berth, m->reference, x, f, NULL, NULL);
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            f[i] -= m->stiffness[6 * i + j] * x[j] + m->damping[6 * i + j] * v[j];
}

/* a = (M + A_inf)^-1 (F(t, x, v) - mu). */
static void acceleration(const stepper *s, double t, const double x[6], const double v[6],
                         const double mu[6], double a[6])
{
    applied_load(s, t, x, v, a);
    for (int i = 0; i < 6; i++)
        a[i] -= mu[i];
    moor_lu_solve(s->LU, s->piv, a);
}

/* mu(t_{n+1}) = sum_{k=1}^{nk-1} w_k L(k dt) a_{n+1-k}, trapezoid weights
 * (dt, ..., dt, dt/2); the k = 0 term vanishes (L(0) = 0), accelerations
 * before t = 0 are zero.  Needs a_n stored. */
static void memory_next(const stepper *s, size_t n, double mu[6])
{
    const moor_model *m = s->m;
    double dt = s->opt->dt;
    memset(mu, 0, 6 * sizeof *mu);
    for (size_t k = 1; k < m->nk && k <= n + 1; k++) {
        double w = k + 1 == m->nk ? 0.5 * dt : dt;
        const double *L = m->kernel + 36 * k;
        const double *a = s->hist + 6 * ((n + 1 - k) % s->nhist);
        for (int i = 0; i < 6; i++) {
            double acc = 0;
            for (int j = 0; j < 6; j++)
                acc += L[6 * i + j] * a[j];
            mu[i] += w * acc;
        }
    }
}

static void axpy(double *out, const double *x, double h, const double *d)
{
    for (int i = 0; i < 6; i++)
        out[i] = x[i] + h * d[i];
}

/* One RK4 step from (t_n, x, v) with mu_n in mu; leaves mu_{n+1} in mu. */
static void rk4_step(stepper *s, size_t n, double x[6], double v[6], double mu[6])
{
    double dt = s->opt->dt, t = (double)n * dt;
    double a1[6], a2[6], a3[6], a4[6], x2[6], v2[6], x3[6], v3[6], x4[6], v4[6];
    double mu1[6], mid[6];
    acceleration(s, t, x, v, mu, a1);
    memcpy(s->hist + 6 * (n % s->nhist), a1, sizeof a1);
    memory_next(s, n, mu1);
    for (int i = 0; i < 6; i++)
        mid[i] = 0.5 * (mu[i] + mu1[i]);
    axpy(x2, x, 0.5 * dt, v);
    axpy(v2, v, 0.5 * dt, a1);
    acceleration(s, t + 0.5 * dt, x2, v2, mid, a2);
    axpy(x3, x, 0.5 * dt, v2);
    axpy(v3, v, 0.5 * dt, a2);
    acceleration(s, t + 0.5 * dt, x3, v3, mid, a3);
    axpy(x4, x, dt, v3);
    axpy(v4, v, dt, a3);
    acceleration(s, t + dt, x4, v4, mu1, a4);
    for (int i = 0; i < 6; i++) {
        x[i] += dt / 6 * (v[i] + 2 * v2[i] + 2 * v3[i] + v4[i]);
        v[i] += dt / 6 * (a1[i] + 2 * a2[i] + 2 * a3[i] + a4[i]);
        mu[i] = mu1[i];
    }
}

/* ---- the run ---------------------------------------------------------------- */

static int result_alloc(moor_result *r, size_t nt, size_t nl, size_t nf, hk_error *err)
{
    memset(r, 0, sizeof *r);
    r->nt = nt;
    r->nlines = nl;
    r->nfenders = nf;
    r->time = malloc(nt * sizeof *r->time);
    r->motion = malloc(6 * nt * sizeof *r->motion);
    r->elevation = malloc(nt * sizeof *r->elevation);
    r->tension = malloc((nl ? nl : 1) * nt * sizeof *r->tension);
    r->fender_force = malloc((nf ? nf : 1) * nt * sizeof *r->fender_force);
    if (!r->time || !r->motion || !r->elevation || !r->tension || !r->fender_force) {
        moor_result_free(r);
        return hk_fail(err, HK_ENOMEM, "out of memory for %zu time steps", nt);
    }
    return HK_OK;
}

void moor_result_free(moor_result *r)
{
    free(r->time);
    free(r->motion);
    free(r->elevation);
    free(r->tension);
    free(r->fender_force);
    r->time = r->motion = r->elevation = r->tension = r->fender_force = NULL;
}

static void sample(const moor_model *m, double ramp, moor_result *r, size_t n, double t,
                   const double x[6])
{
    r->time[n] = t;
    memcpy(r->motion + 6 * n, x, 6 * sizeof *x);
    r->elevation[n] = 0;
    if (m->nwaves)
        r->elevation[n] = moor_ramp(t, ramp) * moor_elevation(m, t);
    if (m->berth) {
        double f[6] = {0};
        moor_berth_loads(m->berth, m->reference, x, f, r->tension + r->nlines * n,
                         r->fender_force + r->nfenders * n);
    }
}

static int check_options(const moor_options *opt, hk_error *err)
{
    if (!(opt->dt > 0) || !isfinite(opt->dt))
        return hk_fail(err, HK_EINVAL, "time step %g: must be positive", opt->dt);
    if (!(opt->duration >= opt->dt) || !isfinite(opt->duration))
        return hk_fail(err, HK_EINVAL, "duration %g s: must be at least one step (%g s)",
                       opt->duration, opt->dt);
    if (!(opt->ramp >= 0) || !isfinite(opt->ramp))
        return hk_fail(err, HK_EINVAL, "ramp %g s: must be >= 0", opt->ramp);
    if (opt->duration / opt->dt > 1e9)
        return hk_fail(err, HK_EINVAL, "more than 1e9 time steps");
    return HK_OK;
}

int moor_run(const moor_model *m, const moor_options *opt, const double start[6],
             moor_result *res, hk_error *err)
{
    int rc = check_options(opt, err);
    if (rc)
        return rc;
    stepper s = {.m = m, .opt = opt};
    memcpy(s.LU, m->mass, sizeof s.LU);
    if (moor_lu(s.LU, s.piv))
        return hk_fail(err, HK_EINVAL, "the mass matrix M + A_inf is singular");
    size_t nt = (size_t)floor(opt->duration / opt->dt + 1e-9) + 1;
    s.nhist = m->nk > 0 ? m->nk : 1;
    s.hist = calloc(6 * s.nhist, sizeof *s.hist);
    if (!s.hist)
        return hk_fail(err, HK_ENOMEM, "out of memory for the acceleration history");
    rc = result_alloc(res, nt, m->berth ? m->berth->nlines : 0,
                      m->berth ? m->berth->nfenders : 0, err);
    if (rc) {
        free(s.hist);
        return rc;
    }
    double x[6], v[6] = {0}, mu[6] = {0};
    memcpy(x, start, sizeof x);
    for (size_t n = 0; n < nt; n++) {
        sample(m, opt->ramp, res, n, (double)n * opt->dt, x);
        if (n + 1 < nt)
            rk4_step(&s, n, x, v, mu);
    }
    free(s.hist);
    for (size_t i = 0; i < 6 * nt; i++)
        if (!isfinite(res->motion[i])) {
            size_t n = i / 6;
            moor_result_free(res);
            return hk_fail(err, HK_EINVAL,
                           "the motion is not finite from t = %g s (mode %zu): the time "
                           "step may be too large for the stiffness",
                           (double)n * opt->dt, i % 6 + 1);
        }
    return HK_OK;
}
