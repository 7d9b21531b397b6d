/* ssmodal.h -- real modal state-space models of one kernel (statespace.c,
 * ssmodal.c); not installed.
 *
 * A model of order n is a set of poles: real ones s (a 1 x 1 block s, b = 1)
 * and pairs s +- i w (a 2 x 2 block [s w; -w s], b = (1, 0)), so that
 *   c e^{a t} b = sum over blocks of c_k e^{s t}  or
 *                 c_k e^{s t} cos(w t) - c_{k+1} e^{s t} sin(w t),
 * linear in c. */
#ifndef HYDROKIT_SSMODAL_H
#define HYDROKIT_SSMODAL_H

#include <stddef.h>

/* Poles of one model: for a pair, re[k] = re[k+1] = s, im[k] = w > 0,
 * im[k+1] = -w and pair[k] = 1, pair[k+1] = 0; pair[k] = 0, im[k] = 0 for
 * a real pole. */
typedef struct ss_poles {
    size_t n;
    double *re, *im;
    unsigned char *pair;
} ss_poles;

/* Samples y_i = k[i * stride] (i < n) of a kernel at times i h. */
typedef struct ss_samples {
    size_t n, stride;
    double h;
    const double *k;
} ss_samples;

/* Scratch for fitting models of order up to nmax on up to np samples. */
typedef struct ss_modal_work {
    size_t nmax, np;
    double *phi, *qr, *rhs, *res, *res2, *jac;   /* [np][nmax], [np]... */
    double *jtj, *grad, *theta, *trial, *coef, *coef2;
    double *re, *im;                             /* trial poles */
    double *z;                                   /* [4 nmax] running exponentials */
    unsigned char *pair;
} ss_modal_work;

int ss_modal_alloc(ss_modal_work *w, size_t nmax, size_t np);
void ss_modal_free(ss_modal_work *w);

/* Least-squares c (into coef, [n]) of the model with poles p to the
 * samples; returns the sum of squared residuals (INFINITY when the basis
 * is singular). */
double ss_fit_residues(ss_modal_work *w, const ss_poles *p, const ss_samples *y, double *coef);

/* Moves the poles p (kept stable: s < 0) to lower the least-squares
 * residual on the samples (variable projection, Levenberg-Marquardt,
 * at most max_iter steps).  Returns the final sum of squares. */
double ss_refine_poles(ss_modal_work *w, ss_poles *p, const ss_samples *y, int max_iter);

/* Sum of squared differences between the model (poles p, residues coef)
 * and the samples, evaluated point by point (any number of samples). */
double ss_model_misfit(ss_modal_work *w, const ss_poles *p, const double *coef,
                       const ss_samples *y);

#endif
