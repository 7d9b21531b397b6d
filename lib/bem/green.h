/*
 * green.h -- the free-surface Green functions of lib/bem (internal header).
 *
 * G(x; xi) is the potential at the field point x of a unit source at xi in
 * water of depth h (h = INFINITY for deep water) with the linearised free
 * surface at z = 0, normalised so that G ~ 1/r near the source:
 *
 *     lap G = -4 pi delta(x - xi),
 *     dG/dz - nu G = 0 on z = 0, nu = omega^2 / g,
 *     dG/dz = 0 on z = -h,
 *     outgoing waves for the time factor e^{+i omega t} of
 *     share/doc/conventions.md, so G ~ e^{-i k R} / sqrt(R) far away.
 *
 * The functions return the part of G that the solver does not integrate
 * analytically over a panel: the wave part
 *
 *     Gw = G - 1/r                     (deep water),
 *     Gw = G - 1/r - 1/r_b             (finite depth),
 *
 * with r = |x - xi| and r_b the distance from x to the sea-bed image of xi,
 * (xi_x, xi_y, -2h - xi_z).  Gw still holds the free-surface image 1/r_1
 * (r_1 to (xi_x, xi_y, -xi_z)); bem_green_surface_image gives it so that a
 * caller may integrate it over panels as well and subtract it.  grad is the
 * gradient of Gw with respect to the field point x.  Both points must be in
 * the fluid (-h <= z <= 0).
 *
 * Nothing here allocates except the finite-depth context, which belongs to
 * the caller (bem_green_fd_free).  Accuracy and methods: share/doc/bem.md.
 */
#ifndef HYDROKIT_BEM_GREEN_H
#define HYDROKIT_BEM_GREEN_H

#include <complex.h>

#include "hdb.h"

/* Real root k of omega^2 / g = k tanh(k h) (k = nu for h = INFINITY). */
double bem_wavenumber(double omega, double g, double h);

/* Deep water, nu = omega^2 / g > 0 (green_deep.c). */
void bem_green_deep(double nu, const double x[3], const double xi[3], double complex *gw,
                    double complex grad[3]);

/* Finite depth (green_finite.c).  The context holds what depends on nu and
 * h only (the wavenumber, the roots of the evanescent modes, tables). */
typedef struct bem_green_fd bem_green_fd;
int bem_green_fd_new(double nu, double h, bem_green_fd **out, hk_error *err);
void bem_green_fd_free(bem_green_fd *ctx);
void bem_green_finite(const bem_green_fd *ctx, const double x[3], const double xi[3],
                      double complex *gw, double complex grad[3]);

/* The same with the gradients in both points, at the cost of one call:
 * gx with respect to x (as grad above), gxi with respect to xi. */
void bem_green_finite_pair(const bem_green_fd *ctx, const double x[3], const double xi[3],
                           double complex *gw, double complex gx[3], double complex gxi[3]);

/* G itself, Gw + 1/r + 1/r_b, with its gradients in both points: for
 * points far apart, where nothing is integrated analytically, John's
 * series without the subtractions. */
void bem_green_finite_whole_pair(const bem_green_fd *ctx, const double x[3], const double xi[3],
                                 double complex *g, double complex gx[3], double complex gxi[3]);

/* What G needs of one point's depth z at the context's frequency: the
 * propagating mode's cosh and the evanescent modes' cos and sin of
 * k_m (z + h).  A caller that evaluates many pairs among the same points
 * computes it once per point (bem_green_fd_point) and hands it to the _at
 * forms below, which then give the same numbers as the forms without,
 * bit for bit.  Plain data, no allocation. */
enum { BEM_FD_POINT_MODES = 12 };
typedef struct bem_fd_point {
    double a, az;                        /* 2 e^{-k0 h} cosh k0(z+h), (da/dz) / a */
    int nm;                              /* modes filled */
    double cs[BEM_FD_POINT_MODES][2];    /* cos, sin of k_m (z + h) */
} bem_fd_point;
void bem_green_fd_point(const bem_green_fd *ctx, double z, bem_fd_point *out);

/* bem_green_finite_pair and _whole_pair with px, pxi from
 * bem_green_fd_point at x[2] and xi[2] of the same context. */
void bem_green_finite_pair_at(const bem_green_fd *ctx, const double x[3], const bem_fd_point *px,
                              const double xi[3], const bem_fd_point *pxi, double complex *gw,
                              double complex gx[3], double complex gxi[3]);
void bem_green_finite_whole_pair_at(const bem_green_fd *ctx, const double x[3],
                                    const bem_fd_point *px, const double xi[3],
                                    const bem_fd_point *pxi, double complex *g,
                                    double complex gx[3], double complex gxi[3]);

/* 1/r_1 and its gradient with respect to x: the free-surface image. */
double bem_green_surface_image(const double x[3], const double xi[3], double grad[3]);

#endif /* HYDROKIT_BEM_GREEN_H */
