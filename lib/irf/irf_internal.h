/* irf_internal.h -- shared between the files of lib/irf; not installed. */
#ifndef HYDROKIT_IRF_INTERNAL_H
#define HYDROKIT_IRF_INTERNAL_H

#include <stddef.h>

#include "hdb.h"
#include "irf.h"

#define IRF_PI 3.14159265358979323846

/* Ratio of successive tail nodes and how far the tail goes, as multiples of
 * the highest frequency. */
#define IRF_TAIL_RATIO 1.05
#define IRF_TAIL_REACH 1000.0
/* An entry is negligible below this fraction of the diagonal scale. */
#define IRF_NEGLIGIBLE 1e-6
/* Relative errors are taken against at least this fraction of the
 * geometric mean of the two diagonal scales. */
#define IRF_ERROR_FLOOR 1e-3
/* Memory length: |K| stays below this fraction of its peak afterwards. */
#define IRF_MEMORY_LEVEL 0.01

/* The inputs, borrowed from the input set. */
typedef struct irf_input {
    size_t nw, m, mm;          /* frequencies, modes, m * m */
    const double *w;           /* [nw] */
    const double *A, *B;       /* [nw][m][m] */
    const double *ainf;        /* [m][m] or NULL */
    size_t nb;                 /* headings (0 without excitation) */
    const double *heading;     /* [nb] */
    const double *X;           /* [nb][nw][m] complex as pairs, or NULL */
} irf_input;

/* The frequency nodes the integrals run over: 0, the input frequencies, and
 * (tail fit) a geometric extension above the highest. */
typedef struct irf_grid {
    size_t nx, next;   /* nodes in all, of them in the extension */
    double *x;         /* owned [nx] */
} irf_grid;

/* What the tail treatment did, per entry: exponent n of B ~ c / w^n, or 0
 * where B was cut off. */
typedef struct irf_tail_info {
    double *n;          /* owned [mm] */
    size_t nfit, ncut, npoints;
    double nmin, nmax;
} irf_tail_info;

typedef struct irf_result {
    size_t nt, mm, m;
    double dt;
    double *t;          /* [nt] */
    double *K, *L, *LA; /* [nt][mm], the data of kernel_rec */
    /* irf/K, irf/L, irf/L_added_mass, computed in place; NULL once handed
     * to the output set (K, L, LA then stay valid as long as it lives) */
    hdb_record *kernel_rec[3];
    double *ainf;       /* [mm] the A_inf used */
    int ainf_estimated;
    double *ainf_spread; /* [m] relative spread of the Ogilvie estimate, diagonal */
    double ogilvie_lo, ogilvie_hi;
    size_t ogilvie_n;
    double *memory, *ldiff, *berr, *aerr; /* [mm] */
    unsigned char *negligible;            /* [mm] */
    double *Brec, *Arec;                  /* [nw][mm] reconstructed B and A - A_inf */
    irf_tail_info tail;
    char dt_rule[160], tmax_rule[200];
    /* excitation */
    size_t nte;
    double *te, *Ke;    /* [nte], [nb][nte][m] */
    /* state space */
    size_t ss_nmax;
    long long *ss_order; /* [mm] */
    double *ss_a, *ss_b, *ss_c, *ss_err; /* [mm][n][n], [mm][n], [mm][n], [mm] */
    double *ss_step;    /* [mm] Hankel step of the fit */
} irf_result;

void irf_result_free(irf_result *r);

/* One product with a shared table: out[j*nf + e] = alpha * int f_e(x)
 * cos(x y_j) dx (or sin when sine), f [nx][nf]. */
typedef struct irf_filon_job {
    int sine;
    const double *f;
    size_t nf;      /* 0: skipped */
    double *out;    /* [ny][nf] */
    double alpha;
} irf_filon_job;

/* irf_filon for several functions and kinds at once: the cosine and sine
 * tables are built once per block of points and applied to every job. */
int irf_filon_jobs(const double *x, size_t nx, const double *y, size_t ny,
                   const irf_filon_job *jobs, size_t njobs, hk_error *err);

/* irf_filon with the cosine integral taken of fc and the sine integral of
 * fs (both [nx][nf]), sharing one trigonometric table. */
int irf_filon_pair(const double *x, size_t nx, const double *fc, const double *fs, size_t nf,
                   const double *y, size_t ny, double *cos_out, double *sin_out, hk_error *err);

int irf_grid_build(irf_grid *g, const irf_input *in, int tail, hk_error *err);
void irf_grid_free(irf_grid *g);
/* B at the grid nodes ([nx][mm]), with 0 at w = 0 and the tail; fills tail
 * info.  bw: the same for B / w (B_0 / w_0 at w = 0). */
int irf_tail_damping(const irf_grid *g, const irf_input *in, int tail, double *bx,
                     double *bw, irf_tail_info *info, hk_error *err);
/* A - A_inf at the grid nodes (A(w_0) - A_inf at w = 0, the tail -K(0) / w^2
 * above) is linear in A_inf and K(0), which are known only after the
 * transforms: it is ax[k][e] - A_inf[e] shapes[k][0] + K_e(0) shapes[k][1]
 * with ax ([nx][mm]) the data (0 on the tail), shapes ([nx][2]) 1 on the
 * data nodes and -1/w^2 on the tail. */
void irf_tail_added_mass(const irf_grid *g, const irf_input *in, double *ax, double *shapes);

int irf_excitation(const irf_input *in, irf_result *r, hk_error *err);
int irf_summary(const irf_result *r, const irf_input *in, const irf_options *opt,
                irf_report *rep, hk_error *err);
int irf_state_space(irf_result *r, double tol, int max_order, hk_error *err);
int irf_records(irf_result *r, const irf_input *in, const irf_options *opt, hdb_set *out,
                hk_error *err);
int irf_report_add(irf_report *rep, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
