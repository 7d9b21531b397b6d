/* moor_internal.h -- shared between the files of lib/moor; not installed. */
#ifndef HYDROKIT_MOOR_INTERNAL_H
#define HYDROKIT_MOOR_INTERNAL_H

#include "moor.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* 0.5 (1 - cos(pi t / ramp)) for t < ramp, else 1. */
double moor_ramp(double t, double ramp);
/* Incident elevation at the origin (unramped). */
double moor_elevation(const moor_model *m, double t);
/* X1 + X2 at time t, unramped. */
void moor_wave_load(const moor_model *m, int second_order, double t, double f[6]);
/* X1 and X2 apart, unramped. */
void moor_wave_parts(const moor_model *m, int second_order, double t, double f1[6],
                     double f2[6]);
/* In-place LU of a 6 x 6 row-major matrix; -1 when singular. */
int moor_lu(double A[36], int piv[6]);
void moor_lu_solve(const double LU[36], const int piv[6], double b[6]);
/* moor_berth_loads; with fixed = 1 a line with a pretension pulls with
 * exactly it (the equilibrium where the pretensions hold). */
void moor_berth_loads_fixed(const moor_berth *b, const double ref[3], const double x[6],
                            int fixed, double f[6], double *tension, double *fender_force);

#endif
